//! The operational model: how the agents move in one time step, read only
//! from the frozen current generation (so the update order does not change
//! the physics and a seed gives one result). One small trait, one implementation: a
//! social-force crowd after Helbing & Molnár (1995) with the two additions the
//! paper's MassMotion has (§3.1, Table 3): a desired speed limited by the
//! density around the agent (a fundamental diagram: Weidmann 1993, the form of Eq 11;
//! MassMotion used Fruin 1971), and a lane choice that lets fast
//! walkers overtake where the width allows.

use super::grid::CellGrid;
use super::params::CrowdParams;
use crate::numeric::portable_exp;
use crate::numeric::select::{clamped, larger, smaller};

/// One agent's kinematic state [m, m/s].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AgentState {
    pub x: f64,
    pub y: f64,
    pub vx: f64,
    pub vy: f64,
    /// The density the agent perceives [ped/m²]: the window count relaxed with
    /// time constant `density_memory_s`; negative before the first step.
    pub density_ped_m2: f64,
    /// The pace the agent pressed the walker ahead with in its last step
    /// [m/s]: its desired pace while stuck behind that walker, else 0.
    pub wish_m_s: f64,
}

/// The walkway: a strip of width B between two walls at y = 0 and y = B.
#[derive(Debug, Clone, Copy)]
pub struct Corridor {
    pub width_m: f64,
}

/// One step's pair interactions as seen by one agent: the sums of the
/// repulsion accelerations and of the contact pushes [m/s², m].
#[derive(Debug, Clone, Copy, Default)]
pub struct PairSums {
    pub fx: f64,
    pub fy: f64,
    pub push_x: f64,
    pub push_y: f64,
}

/// What an agent decides from its surroundings before it moves: its
/// preferred velocity [m/s], the free gap in its lane [m] and the density it
/// perceives [ped/m²].
#[derive(Debug, Clone, Copy, Default)]
pub struct Intent {
    pub u_pref_m_s: f64,
    pub w_pref_m_s: f64,
    pub gap_ahead_m: f64,
    pub density_ped_m2: f64,
    /// The pace the agent wants [m/s]: density-limited, raised by pressure
    /// from behind; its speed never exceeds it or v⁰, whichever is larger.
    pub pace_m_s: f64,
    /// The pace it presses the walker ahead with [m/s] (0 when not stuck).
    pub wish_m_s: f64,
}

/// Moves the agents one step in two passes, both reading only the frozen
/// current generation (and `grid`, built from it), so the update order does
/// not change the physics:
/// 1. [`Self::perceive`] for every agent: its [`Intent`], and the pair
///    interactions it is the rear partner of, added to both partners' sums
///    (each pair is evaluated once);
/// 2. [`Self::advance`] for every agent: its next state from its intent and
///    its completed sums.
pub trait OperationalModel: Sync {
    /// Intent of agent `id` (state `me`, desired speed `desired_speed_m_s`);
    /// adds its pairs' terms to `sums[id]` and `sums[partner]`.
    fn perceive(
        &self,
        id: u32,
        me: AgentState,
        desired_speed_m_s: f64,
        grid: &CellGrid,
        sums: &mut [PairSums],
    ) -> Intent;

    /// Next state of an agent from its intent and pair sums; `noise` two
    /// independent zero-mean, unit-variance numbers for this agent and step.
    fn advance(
        &self,
        me: AgentState,
        desired_speed_m_s: f64,
        intent: Intent,
        sums: PairSums,
        noise: [f64; 2],
    ) -> AgentState;
}

/// Two uniform numbers of unit variance from (seed, agent, step) by a
/// counter-based hash (SplitMix64): the fluctuation of agent `id` at `step`
/// does not depend on the order in which agents are updated.
pub fn fluctuation(seed: u64, id: u32, step: u64) -> [f64; 2] {
    let mix = |mut z: u64| {
        z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    };
    let h = mix(seed ^ mix((id as u64) << 32 ^ step));
    let unit = |bits: u64| (bits >> 11) as f64 / (1u64 << 53) as f64; // [0, 1)
    let s3 = 3f64.sqrt();
    [s3 * (2.0 * unit(h) - 1.0), s3 * (2.0 * unit(mix(h)) - 1.0)]
}

/// ⌊x⌋ for |x| < 2¹⁰ without a libm call (truncation of a positive number).
#[inline(always)]
fn floor_small(x: f64) -> i32 {
    (x + 1024.0) as i32 - 1024
}

/// The decays e^{−a/ℓ} and e^{−(S−a)/ℓ} from the two walls of a point a
/// from one of them, S the span between the two reference lines [-]: one
/// exponential per call, as the second is e^{−S/ℓ} / e^{−a/ℓ}; taken from
/// the nearer wall, whose decay is at least e^{−S/2ℓ}, and 0 for the far wall
/// where that underflows.
#[derive(Debug, Clone, Copy)]
pub struct TwoWallDecay {
    per_range_m: f64,
    span_m: f64,
    across: f64,
}

impl TwoWallDecay {
    pub fn new(range_m: f64, span_m: f64) -> Self {
        TwoWallDecay {
            per_range_m: 1.0 / range_m,
            span_m,
            across: portable_exp::exp(-span_m / range_m),
        }
    }

    /// (e^{−a/ℓ}, e^{−(S−a)/ℓ}) for 0 ≤ a ≤ S.
    #[inline]
    pub fn at(&self, a_m: f64) -> (f64, f64) {
        let other_m = self.span_m - a_m;
        let near = portable_exp::exp(-smaller(a_m, other_m) * self.per_range_m);
        let far = if near > 0.0 { self.across / near } else { 0.0 };
        if a_m <= other_m {
            (near, far)
        } else {
            (far, near)
        }
    }
}

/// Factor on the desired speed of a walker whose disc has the wall decays
/// e^{−c₁/ℓ}, e^{−c₂/ℓ} (c the clearances to the two walls):
/// 1 − κ (e^{−c₁/ℓ} + e^{−c₂/ℓ}) [-] (paper §3.2: slower walking in a narrow
/// corridor than in the wide spaces of the fundamental diagrams; κ and ℓ
/// calibrated against Table 4).
#[inline]
pub fn wall_factor(kappa: f64, decays: (f64, f64)) -> f64 {
    1.0 - kappa * (decays.0 + decays.1)
}

/// How far below its pace a walker's lane must hold it before it presses the
/// walker ahead [m/s] (a margin, so a walker only just closing up does not).
pub const STUCK_MARGIN_M_S: f64 = 0.05;

/// Most candidate lanes on each side (bounds the stack array of lane gaps).
pub const MAX_LANE_CANDIDATES: usize = 8;

/// The social-force crowd of this project (parameters in [`CrowdParams`]).
///
/// For agent i with desired speed v⁰ᵢ:
/// 0. walls: v⁰ᵢ × [`wall_factor`] of its disc's clearances to the two walls
///    (slower in a narrow corridor; this slowed v⁰ᵢ is meant below);
/// 1. local density ρᵢ = (neighbours in a window of area A: a band of width
///    min(B, b_max) across the walkway, A/width long, centred on the agent) / A;
///    desired speed vᵢ = v⁰ᵢ when alone in it or ρᵢ < ρ_free, else min(v⁰ᵢ, V(ρᵢ)·fᵢ), at least
///    f_min·v⁰ᵢ (ρᵢ relaxed in time over `density_memory_s`: perception of a crowd, not
///    of every step's count), with the speed limit V(ρ) = V_f {1 − exp[−γ(1/ρ − 1/ρ_jam)]}
///    (Weidmann 1993, the form of Eq 11): a dense neighbourhood caps everyone's
///    speed, so speeds equalise as the crowd thickens (paper §3.2, Table 4 std);
///    fᵢ is 1 on a narrow walkway and `own_pace_factor` on a
///    wider one (some own pace survives where others can pass);
///    pressure from behind: the strongest wish w of a follower stuck in its
///    path within `pressure_gap_m` behind raises vᵢ to vᵢ + λ_B(ρᵢ)(w − vᵢ)
///    (`pressure_yield_at`), at most max(vᵢ, c_B·V(ρᵢ)), c_B 1
///    on a narrow walkway (the wish is last step's, from the frozen generation);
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
/// Steps 1-3 and the pair terms of 4 are [`OperationalModel::perceive`]; the
/// walls, the fluctuation, the integration and 5 are [`OperationalModel::advance`].
pub struct SocialForce {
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
    /// The model for one walkway (`params` validated).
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
        }
    }

    /// fᵢ = min[1 + β_B (v⁰ᵢ/v_ref − 1), ceiling], the share of a walker's
    /// own pace that survives in a crowd on this walkway, as a factor of the
    /// density limit V(ρ) [-] (`desired_speed_m_s` v⁰ᵢ, wall-slowed, [m/s]).
    fn own_pace_factor(&self, desired_speed_m_s: f64) -> f64 {
        let p = &self.params;
        smaller(
            1.0 + self.own_pace_share * (desired_speed_m_s / p.own_pace_reference_m_s - 1.0),
            p.own_pace_ceiling,
        )
    }

    /// λ_B(ρ) = min[1, λ_B + w(B)·g·max(ρ − ρ_onset, 0)], how far a pressed
    /// walker yields on this walkway at perceived density `rho` [ped/m²] [-]
    /// (λ itself on a narrow walkway).
    fn pressure_yield_at(&self, rho: f64) -> f64 {
        smaller(
            self.pressure_yield
                + self.pressure_yield_growth_m2
                    * larger(rho - self.params.pressure_growth_onset_ped_m2, 0.0),
            1.0,
        )
    }
}

impl OperationalModel for SocialForce {
    #[inline]
    fn perceive(
        &self,
        id: u32,
        me: AgentState,
        desired_speed_m_s: f64,
        grid: &CellGrid,
        sums: &mut [PairSums],
    ) -> Intent {
        let p = &self.params;
        let r = p.body_radius_m;
        let d = 2.0 * r;
        let b = self.corridor.width_m;
        let dt = p.time_step_s;
        let k = p.lane_candidates.min(MAX_LANE_CANDIDATES);
        let lanes = 2 * k + 1;
        // candidate lanes y + jδ, j = −k..=k, stored at slot j + k
        let mut lane_y = [0.0f64; 2 * MAX_LANE_CANDIDATES + 1];
        let mut lane_ok = [false; 2 * MAX_LANE_CANDIDATES + 1];
        let mut gap = [p.lookahead_m; 2 * MAX_LANE_CANDIDATES + 1];
        for (slot, (ly, ok)) in lane_y
            .iter_mut()
            .zip(lane_ok.iter_mut())
            .enumerate()
            .take(lanes)
        {
            *ly = me.y + (slot as f64 - k as f64) * p.lane_step_m;
            *ok = slot == k || (*ly >= r && *ly <= b - r);
        }
        let lanes_per_m = 1.0 / p.lane_step_m;
        let lane_span = d * lanes_per_m;
        let lateral_reach = k as f64 * p.lane_step_m + d;
        // density window: a band of width min(B, band_max) around the agent
        // (inside the walls), long enough that its area is density_area_m2
        let band = smaller(p.density_band_max_m, b);
        let band_lo = clamped(me.y - 0.5 * band, 0.0, b - band);
        let band_hi = band_lo + band;
        let half_length = 0.5 * p.density_area_m2 / band;
        let cutoff = d + 3.0 * p.repulsion_range_m;
        let cutoff2 = cutoff * cutoff;
        let (inv_sigma, strength) = (
            1.0 / p.repulsion_range_m,
            p.repulsion_strength_m2_s2 / p.repulsion_range_m,
        );
        // the window holds the agent itself (its band always contains its y)
        let count = grid
            .count_in_box(me.x - half_length, me.x + half_length, band_lo, band_hi)
            .saturating_sub(1);
        let mut mine = PairSums::default();
        // lanes look from d behind to the lookahead; pairs from the rear
        // partner, so to `cutoff` ahead
        let ahead = larger(cutoff, p.lookahead_m + d);
        let press_reach = -(d + p.pressure_gap_m);
        // the strongest wish of a close follower in my path (pressure from behind)
        let mut pressed = 0.0f64;
        // a follower in my path within the pressure gap presses with its wish
        let press = |wish: f32, dx: f64, dy: f64| {
            if dx < 0.0 && dx > press_reach && dy.abs() < d {
                wish as f64
            } else {
                0.0
            }
        };
        let reach_y = larger(cutoff, lateral_reach);
        let (rear_weight, lookahead) = (p.rear_weight, p.lookahead_m);
        // view weight c + (1 − c)(1 + cos)/2: c behind, 1 straight ahead
        let half_front = (1.0 - rear_weight) * 0.5;
        // followers further behind than the main box reaches
        for column in grid.slices_further_behind(me.x, me.y, -press_reach, d, d) {
            for n in column {
                pressed = larger(pressed, press(n.wish_m_s, n.x - me.x, n.y - me.y));
            }
        }
        for column in grid.near_slices(me.x, me.y, d, ahead, reach_y) {
            for n in column {
                if n.id == id {
                    continue;
                }
                let (dx, dy) = (n.x - me.x, n.y - me.y);
                let dist2 = dx * dx + dy * dy;
                // the pair once, by its rear partner (the smaller id if abreast;
                // the partner sees exactly −dx)
                if dist2 < cutoff2 && (dx > 0.0 || (dx == 0.0 && n.id > id)) {
                    let dist = dist2.sqrt();
                    let inv_dist = if dist > 1e-9 { 1.0 / dist } else { 1e9 };
                    // unit vector from the neighbour towards me; walking direction is +x,
                    // so the neighbour is ahead of me (cos_view > 0) and I am behind it
                    let (ex, ey) = (-dx * inv_dist, -dy * inv_dist);
                    let cos_view = dx * inv_dist;
                    let base = strength * portable_exp::exp(-dist * inv_sigma);
                    let on_me = base * (rear_weight + half_front * (1.0 + cos_view));
                    let on_it = base * (rear_weight + half_front * (1.0 - cos_view));
                    let other = &mut sums[n.id as usize];
                    mine.fx += on_me * ex;
                    mine.fy += on_me * ey;
                    other.fx -= on_it * ex;
                    other.fy -= on_it * ey;
                    let surface = dist - d;
                    if surface < 0.0 {
                        let half = 0.5 * -surface;
                        mine.push_x += half * ex;
                        mine.push_y += half * ey;
                        other.push_x -= half * ex;
                        other.push_y -= half * ey;
                    }
                }
                pressed = larger(pressed, press(n.wish_m_s, dx, dy));
                if dx > -d && dx < lookahead + d {
                    // the current lane is blocked by those ahead; another lane also
                    // by anyone alongside in it (no sidestep into a neighbour):
                    // lane j where |dy − jδ| < d, the slots strictly between
                    // dy/δ − d/δ + k and dy/δ + d/δ + k
                    let free = dx - d;
                    let centre = dy * lanes_per_m + k as f64;
                    let first = (floor_small(centre - lane_span) + 1).clamp(0, lanes as i32);
                    let end = (-floor_small(-(centre + lane_span))).clamp(0, lanes as i32);
                    let (first, end) = (first as usize, end.max(first) as usize);
                    for (slot, g) in (first..end).zip(&mut gap[first..end]) {
                        if (slot != k || dx > 0.0) && free < *g {
                            *g = free;
                        }
                    }
                }
            }
        }
        let own = &mut sums[id as usize];
        own.fx += mine.fx;
        own.fy += mine.fy;
        own.push_x += mine.push_x;
        own.push_y += mine.push_y;
        // 0. walls close by slow a walker down
        let desired_speed_m_s = if p.wall_slowdown > 0.0 {
            desired_speed_m_s * wall_factor(p.wall_slowdown, self.slowdown_decay.at(me.y - r))
        } else {
            desired_speed_m_s
        };
        // 1. density-limited desired speed (Fruin)
        let instant = count as f64 / p.density_area_m2;
        let rho = if me.density_ped_m2 < 0.0 {
            instant
        } else {
            me.density_ped_m2
                + smaller(dt / p.density_memory_s, 1.0) * (instant - me.density_ped_m2)
        };
        let free_flow =
            (count == 0 && rho < 1.0 / p.density_area_m2) || rho < p.free_flow_density_ped_m2;
        let limit = if free_flow {
            desired_speed_m_s // alone, or a crowd thin enough to walk freely
        } else if rho <= 1.0 / p.jam_density_ped_m2 {
            p.free_speed_limit_m_s
        } else {
            p.free_speed_limit_m_s
                * (1.0
                    - portable_exp::exp(
                        -p.weidmann_gamma_ped_m2 * (1.0 / rho - 1.0 / p.jam_density_ped_m2),
                    ))
        };
        // own pace in a crowd: the limit scaled by 1 + β_B (v⁰ᵢ/v_ref − 1),
        // at most the ceiling (in free flow the limit is v⁰ᵢ itself, which no
        // factor may change); pressure may pull past V(ρ) on a wide walkway
        let own_pace = if self.own_pace_share > 0.0 && !free_flow {
            self.own_pace_factor(desired_speed_m_s)
        } else {
            1.0
        };
        let pull_cap = if free_flow {
            limit
        } else {
            self.pull_cap_factor * limit
        };
        let own_v_des = smaller(
            desired_speed_m_s,
            larger(own_pace * limit, p.min_speed_factor * desired_speed_m_s),
        );
        // pressure from behind: a close follower stuck in my path who wants to
        // go faster pulls my pace a fraction λ_B(ρ) of the way to its wish,
        // never past the pull cap (in free flow, never past my own pace)
        let v_des = if pressed > own_v_des {
            let pulled = own_v_des + self.pressure_yield_at(rho) * (pressed - own_v_des);
            smaller(pulled, larger(pull_cap, own_v_des))
        } else {
            own_v_des
        };
        // 2. lane choice: the current lane, then +δ, −δ, +2δ, −2δ, … (the
        // first of equally good lanes wins)
        let expected = |slot: usize| smaller(larger(gap[slot], 0.0) / p.time_gap_s, v_des);
        let mut best = k;
        let mut best_utility = expected(k);
        for c in 1..lanes {
            let slot = if c % 2 == 1 {
                k + c.div_ceil(2)
            } else {
                k - c / 2
            };
            if !lane_ok[slot] {
                continue;
            }
            let u = expected(slot) - p.lane_change_cost_per_s * (lane_y[slot] - me.y).abs();
            if u > best_utility {
                best = slot;
                best_utility = u;
            }
        }
        // 3. preferred velocity
        let w_max = p.max_lateral_speed_fraction * v_des;
        let w_pref = clamped(p.lateral_gain_per_s * (lane_y[best] - me.y), -w_max, w_max);
        let u_pref = smaller(
            expected(k),
            larger(v_des * v_des - w_pref * w_pref, 0.0).sqrt(),
        );
        // stuck: held below its pace in its lane, with no better lane to take
        let stuck = best == k && expected(k) < v_des - STUCK_MARGIN_M_S;
        let wish = if stuck { v_des } else { 0.0 };
        Intent {
            u_pref_m_s: u_pref,
            w_pref_m_s: w_pref,
            gap_ahead_m: gap[k],
            density_ped_m2: rho,
            pace_m_s: v_des,
            wish_m_s: wish,
        }
    }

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
        AgentState {
            x,
            y,
            vx,
            vy,
            density_ped_m2: intent.density_ped_m2,
            wish_m_s: intent.wish_m_s,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::crowd::grid::Neighbour;

    /// The two wall decays from one exponential agree with two direct ones
    /// (libm) across the walkway, and the far wall's is 0, not NaN, where
    /// e^{−S/ℓ} underflows (a 100-m span at ℓ 0.05 m: e^{−2000}).
    #[test]
    fn two_wall_decays_match_two_exponentials() {
        for (range_m, span_m) in [(0.2, 2.7), (0.5, 1.14), (0.5, 4.14), (0.05, 1.5)] {
            let decay = TwoWallDecay::new(range_m, span_m);
            for i in 0..=100 {
                let a = span_m * i as f64 / 100.0;
                let (left, right) = decay.at(a);
                let (want_left, want_right) =
                    ((-a / range_m).exp(), (-(span_m - a) / range_m).exp());
                assert!((left - want_left).abs() <= 1e-14 * want_left, "{a}: {left}");
                assert!(
                    (right - want_right).abs() <= 1e-14 * want_right,
                    "{a}: {right}"
                );
            }
        }
        let wide = TwoWallDecay::new(0.05, 100.0);
        let (left, right) = wide.at(0.1);
        assert!((left - (-2.0f64).exp()).abs() < 1e-15 && right == 0.0);
        assert_eq!(wide.at(50.0), (0.0, 0.0));
        // 100 − 99.9 = 0.1 to within 1.5e-14
        let (left, right) = wide.at(99.9);
        assert!(left == 0.0 && (right - (-2.0f64).exp()).abs() < 1e-13);
    }

    /// Each pair's repulsion reaches both partners exactly once, with the
    /// Helbing–Molnár magnitude (V⁰/σ) e^{−r/σ} times the view weight:
    /// abreast (dx = 0) the weight is c + (1 − c)/2 for both; one behind the
    /// other, 1 for the one behind (cos = 1) and c for the one ahead.
    #[test]
    fn pair_repulsion_once_on_both_partners() {
        let params = CrowdParams::default();
        let corridor = Corridor { width_m: 2.7 };
        let model = SocialForce::new(params, corridor);
        let strength = params.repulsion_strength_m2_s2 / params.repulsion_range_m;
        let c = params.rear_weight;
        for (a, b, weights) in [
            (
                (10.0, 1.0),
                (10.0, 1.5),
                (c + 0.5 * (1.0 - c), c + 0.5 * (1.0 - c)),
            ),
            ((10.0, 1.35), (10.5, 1.35), (1.0, c)),
        ] {
            let agents = [
                Neighbour {
                    x: a.0,
                    y: a.1,
                    id: 0,
                    wish_m_s: 0.0,
                },
                Neighbour {
                    x: b.0,
                    y: b.1,
                    id: 1,
                    wish_m_s: 0.0,
                },
            ];
            let mut grid = CellGrid::new(1.0);
            grid.build(corridor.width_m, &agents);
            let mut sums = [PairSums::default(); 2];
            for n in &agents {
                let me = AgentState {
                    x: n.x,
                    y: n.y,
                    ..AgentState::default()
                };
                model.perceive(n.id, me, 1.35, &grid, &mut sums);
            }
            let dist = ((b.0 - a.0) * (b.0 - a.0) + (b.1 - a.1) * (b.1 - a.1)).sqrt();
            let base = strength * (-dist / params.repulsion_range_m).exp();
            let on_a = (sums[0].fx.powi(2) + sums[0].fy.powi(2)).sqrt();
            let on_b = (sums[1].fx.powi(2) + sums[1].fy.powi(2)).sqrt();
            assert!(
                (on_a - base * weights.0).abs() < 1e-12,
                "{on_a} vs {}",
                base * weights.0
            );
            assert!(
                (on_b - base * weights.1).abs() < 1e-12,
                "{on_b} vs {}",
                base * weights.1
            );
            // pushed apart along the line of centres: a away from b
            let along = (sums[0].fx * (a.0 - b.0) + sums[0].fy * (a.1 - b.1)) / dist;
            assert!((along - on_a).abs() < 1e-12);
        }
    }

    /// Pace of a leader of v⁰ 0.8 m/s with one follower behind it in its
    /// path, the follower's free gap `gap_m` and its pressing wish `wish_m_s`.
    fn leader_pace(params: CrowdParams, gap_m: f64, wish_m_s: f32) -> f64 {
        pace_with_follower(params, 1.5, 0.8, gap_m, wish_m_s)
    }

    /// The same for a walker of v⁰ `desired_m_s` on a walkway `width_m` wide.
    fn pace_with_follower(
        params: CrowdParams,
        width_m: f64,
        desired_m_s: f64,
        gap_m: f64,
        wish_m_s: f32,
    ) -> f64 {
        let corridor = Corridor { width_m };
        let model = SocialForce::new(params, corridor);
        let d = 2.0 * params.body_radius_m;
        let (leader_x, y) = (20.0, 0.75);
        let agents = [
            Neighbour {
                x: leader_x,
                y,
                id: 0,
                wish_m_s: 0.0,
            },
            Neighbour {
                x: leader_x - d - gap_m,
                y,
                id: 1,
                wish_m_s,
            },
        ];
        let mut grid = CellGrid::new(1.0);
        grid.build(corridor.width_m, &agents);
        let mut sums = [PairSums::default(); 2];
        let me = AgentState {
            x: leader_x,
            y,
            vx: desired_m_s,
            density_ped_m2: -1.0,
            ..AgentState::default()
        };
        model
            .perceive(0, me, desired_m_s, &grid, &mut sums)
            .pace_m_s
    }

    /// A crowd of one neighbour 0.56 m behind in a 4-m² window (ρ 0.25,
    /// counted as a crowd), V_f 1 m/s so the limit binds: V(0.25) =
    /// 1 − e^{−1.8 (4 − 1/5.4)} = 1 − e^{−6.8667} = 0.998958 m/s; no wall
    /// slowdown.
    fn wide_test_crowd() -> CrowdParams {
        CrowdParams {
            density_area_m2: 4.0,
            free_flow_density_ped_m2: 0.0,
            wall_slowdown: 0.0,
            free_speed_limit_m_s: 1.0,
            ..CrowdParams::default()
        }
    }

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

    /// β 1, v_ref 1.32, ceiling 1.2 on B 4.5 (w 1): a walker of v⁰ 0.8 m/s
    /// wants V·(1 + (0.8/1.32 − 1)) = 0.998958 · 0.606061 = 0.605429 m/s and
    /// one of 1.8 m/s V·min(1.363636, 1.2) = 1.198750; on B 3.6 (w 0.5, β_B
    /// 0.5) one of 0.9 m/s 0.998958 · (1 − 0.5 · (1 − 0.9/1.32)) = 0.840033;
    /// on B 2.7 (w 0) one limit for all, the fast one min(1.8, 0.998958); in
    /// free flow (the default 40-m² window: ρ 0.025 < ρ_free) the limit is v⁰
    /// itself.
    #[test]
    fn own_pace_survives_in_a_crowd_on_a_wide_walkway_only() {
        let crowd = wide_test_crowd();
        assert!((pace_with_follower(crowd, 4.5, 0.8, 0.2, 0.0) - 0.605429).abs() < 1e-6);
        assert!((pace_with_follower(crowd, 4.5, 1.8, 0.2, 0.0) - 1.198750).abs() < 1e-6);
        assert!((pace_with_follower(crowd, 3.6, 0.9, 0.2, 0.0) - 0.840033).abs() < 1e-6);
        assert!((pace_with_follower(crowd, 2.7, 1.8, 0.2, 0.0) - 0.998958).abs() < 1e-6);
        let free = CrowdParams {
            wall_slowdown: 0.0,
            ..CrowdParams::default()
        };
        assert_eq!(pace_with_follower(free, 4.5, 0.8, 0.2, 0.0), 0.8);
    }

    /// Own pace off (β 0), v⁰ 0.8 m/s under its limit 0.998958: on B 4.5 a
    /// follower wishing 1 m/s pulls it to 0.8 + λ_wide 0.6 · 0.2 = 0.92, with
    /// the growth from ρ 0 to 0.8 + min(1, 0.6 + 1 · 0.25) · 0.2 = 0.97; one
    /// wishing 2 m/s no further than the pull cap 1.5 · 0.998958 = 1.498437
    /// (0.8 + 0.6 · 1.2 = 1.52 would be past it). On B 3.6: λ_B 0.45 + 0.5 ·
    /// 0.15 = 0.525, 0.8 + 0.525 · 0.2 = 0.905, cap 1.25 · 0.998958 =
    /// 1.248698. On B 2.7 the narrow λ 0.45: 0.89, cap V itself.
    #[test]
    fn pressure_yields_more_and_pulls_further_on_a_wide_walkway() {
        let crowd = CrowdParams {
            own_pace_share: 0.0,
            ..wide_test_crowd()
        };
        assert!((pace_with_follower(crowd, 4.5, 0.8, 0.2, 1.0) - 0.92).abs() < 1e-6);
        let growing = CrowdParams {
            pressure_growth_onset_ped_m2: 0.0,
            ..crowd
        };
        assert!((pace_with_follower(growing, 4.5, 0.8, 0.2, 1.0) - 0.97).abs() < 1e-6);
        assert!((pace_with_follower(crowd, 4.5, 0.8, 0.2, 2.0) - 1.498437).abs() < 1e-6);
        assert!((pace_with_follower(crowd, 3.6, 0.8, 0.2, 1.0) - 0.905).abs() < 1e-6);
        assert!((pace_with_follower(crowd, 3.6, 0.8, 0.2, 2.0) - 1.248698).abs() < 1e-6);
        assert!((pace_with_follower(crowd, 2.7, 0.8, 0.2, 1.0) - 0.89).abs() < 1e-6);
        assert!((pace_with_follower(crowd, 2.7, 0.8, 0.2, 2.0) - 0.998958).abs() < 1e-6);
    }

    #[test]
    fn a_stuck_follower_presses_the_leader_a_fraction_of_the_way() {
        // one neighbour in a 2-m² window: ρ 0.5 ped/m², counted as a crowd
        // (free-flow density 0), V(0.5) = 1.34 (1 − e^{−1.8 (2 − 1/5.4)}) =
        // 1.34 (1 − 0.0381) = 1.289 m/s, above both paces; no wall slowdown
        let crowd = CrowdParams {
            density_area_m2: 2.0,
            free_flow_density_ped_m2: 0.0,
            wall_slowdown: 0.0,
            ..CrowdParams::default()
        };
        let lambda = crowd.pressure_yield;
        // wish 1.2 from 0.3 m behind: 0.8 + λ (1.2 − 0.8)
        let pressed = leader_pace(crowd, 0.3, 1.2);
        assert!((pressed - (0.8 + lambda * 0.4)).abs() < 1e-6, "{pressed}");
        assert!(pressed > 0.8);
        // a follower wanting more than V(ρ) pulls the pace no further than V(ρ):
        // 0.8 + λ (2.0 − 0.8) with λ 1 would be 2.0; V(0.5) = 1.289
        let full = CrowdParams {
            pressure_yield: 1.0,
            ..crowd
        };
        assert!((leader_pace(full, 0.3, 2.0) - 1.289).abs() < 1e-3);
        // no pressure from a follower further back than the pressure gap,
        // from one that is not stuck (wish 0), or in free flow
        assert!((leader_pace(crowd, crowd.pressure_gap_m + 0.1, 1.2) - 0.8).abs() < 1e-12);
        assert!((leader_pace(crowd, 0.3, 0.0) - 0.8).abs() < 1e-12);
        let free = CrowdParams {
            wall_slowdown: 0.0,
            ..CrowdParams::default()
        };
        assert!((leader_pace(free, 0.3, 1.2) - 0.8).abs() < 1e-12);
    }

    #[test]
    fn fluctuation_is_unit_variance_and_reproducible() {
        let (mut s, mut s2, n) = (0.0, 0.0, 200_000);
        for step in 0..n {
            let [a, _] = fluctuation(7, 3, step);
            s += a;
            s2 += a * a;
        }
        let mean = s / n as f64;
        assert!(mean.abs() < 0.01);
        assert!((s2 / n as f64 - 1.0).abs() < 0.01);
        assert_eq!(fluctuation(1, 2, 3), fluctuation(1, 2, 3));
        assert_ne!(fluctuation(1, 2, 3), fluctuation(1, 3, 3));
    }
}
