//! The lane choice of one agent: candidate lateral lanes around it, the best
//! by expected speed less the cost of the offset (overtaking), and from it
//! the preferred velocity and whether the agent is stuck behind the walker
//! ahead.

use super::scan::{ScanReach, MAX_LANES};
use super::SocialForce;
use crate::crowd::model::Intent;
use crate::numeric::select::{clamped, larger, smaller};

/// How far below its pace a walker's lane must hold it before it presses the
/// walker ahead [m/s] (a margin, so a walker only just closing up does not).
pub const STUCK_MARGIN_M_S: f64 = 0.05;

/// The candidate lanes y + jδ, j = −k..=k, of one agent, stored at slot
/// j + k, with the free gap the neighbour scan finds in each.
#[derive(Debug, Clone, Copy)]
pub(super) struct Lanes {
    /// Lateral position of each lane \[m\].
    y: [f64; MAX_LANES],
    /// Whether the lane is inside the walls (the current one always is).
    ok: [bool; MAX_LANES],
    /// Free gap to the nearest agent ahead whose disc overlaps the lane,
    /// at most the lookahead \[m\].
    pub gap: [f64; MAX_LANES],
}

impl Lanes {
    /// No lane placed yet, every gap `lookahead_m` (built in place: a
    /// perceive step makes one per agent).
    #[inline(always)]
    pub fn new(lookahead_m: f64) -> Self {
        Lanes {
            y: [0.0; MAX_LANES],
            ok: [false; MAX_LANES],
            gap: [lookahead_m; MAX_LANES],
        }
    }

    /// Places the lanes around an agent at `y_m` on a walkway `b` wide, for
    /// discs of radius `r`.
    #[inline(always)]
    pub fn place_around(&mut self, y_m: f64, reach: &ScanReach, lane_step_m: f64, r: f64, b: f64) {
        let k = reach.k;
        for (slot, (ly, ok)) in self
            .y
            .iter_mut()
            .zip(self.ok.iter_mut())
            .enumerate()
            .take(reach.lanes)
        {
            *ly = y_m + (slot as f64 - k as f64) * lane_step_m;
            *ok = slot == k || (*ly >= r && *ly <= b - r);
        }
    }
}

impl SocialForce {
    /// min(s/T, v): the speed the following rule allows in a lane of free gap
    /// `gap_m` for a walker of pace `pace_m_s` [m/s].
    #[inline(always)]
    fn expected_speed(&self, gap_m: f64, pace_m_s: f64) -> f64 {
        smaller(larger(gap_m, 0.0) / self.params.time_gap_s, pace_m_s)
    }

    /// The slot of the best lane for a walker at `y_m` of pace `pace_m_s`:
    /// the current lane, then +δ, −δ, +2δ, −2δ, … by expected speed less
    /// `lane_change_cost_per_s`·|offset| (the first of equally good lanes wins).
    #[inline]
    pub(super) fn choose_lane(&self, lanes: &Lanes, pace_m_s: f64, y_m: f64) -> usize {
        let k = self.reach.k;
        let mut best = k;
        let mut best_utility = self.expected_speed(lanes.gap[k], pace_m_s);
        for c in 1..self.reach.lanes {
            let slot = if c % 2 == 1 {
                k + c.div_ceil(2)
            } else {
                k - c / 2
            };
            if !lanes.ok[slot] {
                continue;
            }
            let u = self.expected_speed(lanes.gap[slot], pace_m_s)
                - self.params.lane_change_cost_per_s * (lanes.y[slot] - y_m).abs();
            if u > best_utility {
                best = slot;
                best_utility = u;
            }
        }
        best
    }

    /// The preferred velocity towards lane `best` of a walker at `y_m` of
    /// pace `pace_m_s`: lateral g·(y_c − y), at most a fraction of the pace;
    /// forward min(pace, s₀/T) within the pace. With it the wish the walker
    /// presses the walker ahead with: its pace when held more than
    /// [`STUCK_MARGIN_M_S`] below it in its own lane with no better lane, else 0.
    #[inline]
    pub(super) fn preferred_velocity(
        &self,
        lanes: &Lanes,
        best: usize,
        pace_m_s: f64,
        y_m: f64,
    ) -> (Intent, f64) {
        let p = &self.params;
        let k = self.reach.k;
        let w_max = p.max_lateral_speed_fraction * pace_m_s;
        let w_pref = clamped(p.lateral_gain_per_s * (lanes.y[best] - y_m), -w_max, w_max);
        let own_lane = self.expected_speed(lanes.gap[k], pace_m_s);
        let u_pref = smaller(
            own_lane,
            larger(pace_m_s * pace_m_s - w_pref * w_pref, 0.0).sqrt(),
        );
        let stuck = best == k && own_lane < pace_m_s - STUCK_MARGIN_M_S;
        let intent = Intent {
            u_pref_m_s: u_pref,
            w_pref_m_s: w_pref,
            gap_ahead_m: lanes.gap[k],
            pace_m_s,
        };
        (intent, if stuck { pace_m_s } else { 0.0 })
    }
}
