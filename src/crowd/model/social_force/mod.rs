//! The social-force crowd of this project after Helbing & Molnár (1995),
//! with the two additions the paper's MassMotion has (§3.1, Table 3): a
//! desired speed limited by the density around the agent (a fundamental
//! diagram: Weidmann 1993, the form of Eq 11; MassMotion used Fruin 1971),
//! and a lane choice that lets fast walkers overtake where the width allows.
//! The model's constants for one walkway, and its two passes composed of the
//! named parts in [`scan`], [`pace`] and [`lanes`].

pub mod lanes;
pub mod memory;
pub mod pace;
pub mod scan;

use self::lanes::Lanes;
use self::memory::SocialForceMemory;
use self::scan::ScanReach;
use super::{AgentState, Corridor, Intent, OperationalModel, PairSums, TwoWallDecay};
use crate::crowd::grid::CellGrid;
use crate::crowd::params::CrowdParams;
use crate::numeric::select::{clamped, larger, smaller};

pub use self::lanes::STUCK_MARGIN_M_S;
pub use self::scan::MAX_LANE_CANDIDATES;

/// The social-force crowd of this project (parameters in [`CrowdParams`]).
///
/// For agent i with desired speed v⁰ᵢ:
/// 0. walls: v⁰ᵢ × [`wall_factor`](super::wall_factor) of its disc's clearances to the two walls
///    (slower in a narrow corridor; this slowed v⁰ᵢ is meant below);
/// 1. local density ρᵢ = (neighbours in a window of area A: a band of width
///    min(B, b_max) across the walkway, A/width long, centred on the agent) / A;
///    desired speed vᵢ = v⁰ᵢ when alone in it or ρᵢ < ρ_free, else min(v⁰ᵢ, V(ρᵢ)·fᵢ), at least
///    f_min·v⁰ᵢ (ρᵢ relaxed in time over `density_memory_s`: perception of a crowd, not
///    of every step's count), with the speed limit V(ρ) = V_f {1 − exp[−γ(1/ρ − 1/ρ_jam)]}
///    (Weidmann 1993, the form of Eq 11): a dense neighbourhood caps everyone's
///    speed, so speeds equalise as the crowd thickens (paper §3.2, Table 4 std);
///    fᵢ is 1 on a narrow walkway and the own-pace factor on a
///    wider one (some own pace survives where others can pass);
///    pressure from behind: the strongest wish w of a follower stuck in its
///    path within `pressure_gap_m` behind raises vᵢ to vᵢ + λ_B(ρᵢ)(w − vᵢ),
///    at most max(vᵢ, c_B·V(ρᵢ)), c_B 1 on a narrow walkway (the wish is last
///    step's, remembered by the model and shown through the grid);
/// 2. lane choice: for lateral offsets 0, ±δ, …, ±Kδ the free gap s_c to the
///    nearest agent ahead whose disc overlaps that lane; expected speed
///    min(vᵢ, s_c/T) minus `lane_change_cost_per_s`·|offset|; the best lane is
///    the lateral target (overtaking); an agent whose best lane is its own and
///    holds it more than [`STUCK_MARGIN_M_S`] below vᵢ is stuck and presses
///    the walker ahead with wish vᵢ;
/// 3. preferred velocity: lateral g·(y_c − y) (at most a fraction of vᵢ),
///    forward min(vᵢ, s₀/T) with s₀ the gap in the current lane;
/// 4. Eq 27: dv/dt = (v_pref − v)/τ + Σ agent repulsion (V⁰/σ) e^{−r_ij/σ} (r_ij the
///    centre distance, weight c behind) + wall repulsion (U⁰/R) e^{−y/R} from each wall (y the
///    centre's distance to it, as in Helbing & Molnár 1995) + fluctuation, integrated
///    semi-implicitly in the driving term: v' = (v + dt(v_pref/τ + F))/(1 + dt/τ);
/// 5. limits: |v'| ≤ max(v⁰ᵢ, vᵢ) (v⁰ᵢ unslowed), no walking backwards, a forward step never longer
///    than the free gap s₀ (so no one walks into the agent ahead), contact
///    overlaps removed by half each (Jacobi projection), walls impenetrable.
///
/// Steps 0-3 and the pair terms of 4 are [`OperationalModel::perceive`]
/// (neighbour scan, desired pace, lane choice, preferred velocity); the
/// walls, the fluctuation, the integration and 5 are [`OperationalModel::advance`].
/// What it remembers of an agent between steps (perceived density, wish) is
/// its own [`SocialForceMemory`].
pub struct SocialForce {
    /// The parameters (validated).
    pub params: CrowdParams,
    corridor: Corridor,
    /// the wall repulsion's decays, from the walls (span B)
    repulsion_decay: TwoWallDecay,
    /// the wall slowdown's decays, from the disc's edge (span B − 2r)
    slowdown_decay: TwoWallDecay,
    /// β_B, the share of one's own pace that survives in a crowd here [-]
    own_pace_share: f64,
    /// λ_B, the pressure yield here below the growth onset [-]
    pressure_yield: f64,
    /// w(B) times the growth of λ_B with the perceived density [m²/ped]
    pressure_yield_growth_m2: f64,
    /// how far past V(ρ) pressure may pull a walker here, × V(ρ) [-]
    pull_cap_factor: f64,
    /// the neighbour scan's reach on this walkway
    reach: ScanReach,
    /// what the model remembers of every agent between steps
    memory: SocialForceMemory,
}

/// w(B), how wide a walkway counts as for the walkway-width terms: 0 up to
/// `narrow_m`, 1 from `wide_m`, linear between [-].
pub fn walkway_wideness(width_m: f64, narrow_m: f64, wide_m: f64) -> f64 {
    if width_m >= wide_m {
        1.0
    } else if width_m <= narrow_m {
        0.0
    } else {
        (width_m - narrow_m) / (wide_m - narrow_m)
    }
}

impl SocialForce {
    /// The model for one walkway (`params` validated), no agent seen yet.
    pub fn new(params: CrowdParams, corridor: Corridor) -> Self {
        let b = corridor.width_m;
        let w = walkway_wideness(b, params.narrow_walkway_m, params.wide_walkway_m);
        SocialForce {
            own_pace_share: w * params.own_pace_share,
            pressure_yield: params.pressure_yield
                + w * (params.pressure_yield_wide - params.pressure_yield),
            pressure_yield_growth_m2: w * params.pressure_yield_growth_m2,
            pull_cap_factor: 1.0 + w * (params.pressure_pull_cap_wide - 1.0),
            params,
            corridor,
            repulsion_decay: TwoWallDecay::new(params.wall_repulsion_range_m, b),
            slowdown_decay: TwoWallDecay::new(
                params.wall_slowdown_range_m,
                b - 2.0 * params.body_radius_m,
            ),
            reach: ScanReach::new(&params, b),
            memory: SocialForceMemory::default(),
        }
    }
}

impl OperationalModel for SocialForce {
    fn start(&mut self, agents: usize) {
        self.memory.start(agents);
    }

    #[inline]
    fn wish_m_s(&self, id: u32) -> f32 {
        self.memory.wish_m_s(id)
    }

    /// Neighbour scan, desired pace, lane choice, preferred velocity.
    #[inline]
    fn perceive(
        &mut self,
        id: u32,
        me: AgentState,
        desired_speed_m_s: f64,
        grid: &CellGrid,
        sums: &mut [PairSums],
    ) -> Intent {
        let p = &self.params;
        let mut lanes = Lanes::new(self.reach.lookahead);
        lanes.place_around(
            me.y,
            &self.reach,
            p.lane_step_m,
            p.body_radius_m,
            self.corridor.width_m,
        );
        let around = self.scan(id, me, grid, sums, &mut lanes.gap);
        let before = self.memory.density_ped_m2(id);
        let pace = self.desired_pace(me.y, desired_speed_m_s, around, before);
        let best = self.choose_lane(&lanes, pace.pace_m_s, me.y);
        let (intent, wish) = self.preferred_velocity(&lanes, best, pace.pace_m_s, me.y);
        self.memory.remember(id, pace.density_ped_m2, wish);
        intent
    }

    /// Walls, fluctuation, Eq 27 semi-implicit in the driving term, limits.
    #[inline]
    fn advance(
        &self,
        me: AgentState,
        desired_speed_m_s: f64,
        intent: Intent,
        sums: PairSums,
        noise: [f64; 2],
    ) -> AgentState {
        let p = &self.params;
        let r = p.body_radius_m;
        let b = self.corridor.width_m;
        let dt = p.time_step_s;
        // 4. walls, fluctuation, Eq 27 semi-implicit in the driving term
        let wall = p.wall_repulsion_strength_m2_s2 / p.wall_repulsion_range_m;
        let (from_left, from_right) = self.repulsion_decay.at(me.y);
        let mut fy = sums.fy + wall * (from_left - from_right);
        let fx = sums.fx + p.fluctuation_m_s2 * noise[0];
        fy += p.fluctuation_m_s2 * noise[1];
        let tau = p.relaxation_time_s;
        let denom = 1.0 + dt / tau;
        let mut vx = (me.vx + dt * (intent.u_pref_m_s / tau + fx)) / denom;
        let mut vy = (me.vy + dt * (intent.w_pref_m_s / tau + fy)) / denom;
        // 5. limits
        vx = larger(vx, 0.0);
        let w_cap = p.max_lateral_speed_fraction * desired_speed_m_s;
        vy = clamped(vy, -w_cap, w_cap);
        let speed = (vx * vx + vy * vy).sqrt();
        let cap = larger(desired_speed_m_s, intent.pace_m_s);
        if speed > cap {
            let s = cap / speed;
            vx *= s;
            vy *= s;
        }
        vx = smaller(vx, larger(intent.gap_ahead_m, 0.0) / dt);
        let x = me.x + dt * vx + clamped(sums.push_x, -0.5 * r, 0.5 * r);
        let mut y = me.y + dt * vy + clamped(sums.push_y, -0.5 * r, 0.5 * r);
        if y < r {
            y = r;
            vy = larger(vy, 0.0);
        } else if y > b - r {
            y = b - r;
            vy = smaller(vy, 0.0);
        }
        AgentState { x, y, vx, vy }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walkway_wideness_ramps_from_the_narrow_to_the_wide_width() {
        assert_eq!(walkway_wideness(1.5, 2.7, 4.5), 0.0);
        assert_eq!(walkway_wideness(2.7, 2.7, 4.5), 0.0);
        assert!((walkway_wideness(3.6, 2.7, 4.5) - 0.5).abs() < 1e-12);
        assert_eq!(walkway_wideness(4.5, 2.7, 4.5), 1.0);
        assert_eq!(walkway_wideness(9.0, 2.7, 4.5), 1.0);
        // a step at one width when both coincide
        assert_eq!(walkway_wideness(3.0, 3.0, 3.0), 1.0);
        assert_eq!(walkway_wideness(2.9, 3.0, 3.0), 0.0);
    }
}
