//! The desired pace of one agent from what its scan found: its desired speed
//! slowed near the walls, limited by the density it perceives (Weidmann's
//! law, the form of Eq 11) with some own pace on a wide walkway, and raised
//! by pressure from a close follower stuck behind it.

use super::scan::Surroundings;
use super::SocialForce;
use crate::crowd::model::wall_factor;
use crate::numeric::portable_exp;
use crate::numeric::select::{larger, smaller};

/// The pace an agent wants this step, and the density it perceived.
#[derive(Debug, Clone, Copy)]
pub(super) struct Pace {
    /// Perceived density ρ [ped/m²].
    pub density_ped_m2: f64,
    /// Desired pace v [m/s].
    pub pace_m_s: f64,
}

/// The density speed limit at perceived density ρ, and whether the crowd is
/// thin enough to walk freely.
#[derive(Debug, Clone, Copy)]
struct Limit {
    free_flow: bool,
    speed_m_s: f64,
}

impl SocialForce {
    /// The desired pace of an agent at lateral position `y_m`, desired speed
    /// `desired_speed_m_s`, with the `around` of its scan and the density it
    /// perceived last step (`before`, none on its first step).
    #[inline]
    pub(super) fn desired_pace(
        &self,
        y_m: f64,
        desired_speed_m_s: f64,
        around: Surroundings,
        before: Option<f64>,
    ) -> Pace {
        let desired = self.wall_slowed(desired_speed_m_s, y_m);
        let rho = self.perceived_density(around.count, before);
        let limit = self.density_limit(around.count, rho, desired);
        let own = self.own_pace(desired, limit);
        Pace {
            density_ped_m2: rho,
            pace_m_s: self.pressed_pace(own, around.pressed, rho, limit),
        }
    }

    /// v⁰ × [`wall_factor`] of the disc's clearances to the two walls:
    /// walls close by slow a walker down.
    #[inline]
    fn wall_slowed(&self, desired_speed_m_s: f64, y_m: f64) -> f64 {
        let p = &self.params;
        if p.wall_slowdown > 0.0 {
            let decays = self.slowdown_decay.at(y_m - p.body_radius_m);
            desired_speed_m_s * wall_factor(p.wall_slowdown, decays)
        } else {
            desired_speed_m_s
        }
    }

    /// The window count over its area, relaxed towards over
    /// `density_memory_s` from last step's perception [ped/m²].
    #[inline]
    fn perceived_density(&self, count: u32, before: Option<f64>) -> f64 {
        let p = &self.params;
        let instant = count as f64 / p.density_area_m2;
        match before {
            None => instant,
            Some(rho) => rho + smaller(p.time_step_s / p.density_memory_s, 1.0) * (instant - rho),
        }
    }

    /// The desired speed itself when alone or below the free-flow density,
    /// else V(ρ) = V_f {1 − exp[−γ(1/ρ − 1/ρ_jam)]} (V_f at or below 1/ρ_jam).
    #[inline]
    fn density_limit(&self, count: u32, rho: f64, desired_speed_m_s: f64) -> Limit {
        let p = &self.params;
        let free_flow =
            (count == 0 && rho < 1.0 / p.density_area_m2) || rho < p.free_flow_density_ped_m2;
        let speed_m_s = if free_flow {
            desired_speed_m_s
        } else if rho <= 1.0 / p.jam_density_ped_m2 {
            p.free_speed_limit_m_s
        } else {
            p.free_speed_limit_m_s
                * (1.0
                    - portable_exp::exp(
                        -p.weidmann_gamma_ped_m2 * (1.0 / rho - 1.0 / p.jam_density_ped_m2),
                    ))
        };
        Limit {
            free_flow,
            speed_m_s,
        }
    }

    /// min(v⁰, max(fᵢ·limit, f_min·v⁰)): the limit scaled by the own-pace
    /// factor in a crowd (in free flow the limit is v⁰ itself, which no
    /// factor may change), never below the floor [m/s].
    #[inline]
    fn own_pace(&self, desired_speed_m_s: f64, limit: Limit) -> f64 {
        let own_pace = if self.own_pace_share > 0.0 && !limit.free_flow {
            self.own_pace_factor(desired_speed_m_s)
        } else {
            1.0
        };
        smaller(
            desired_speed_m_s,
            larger(
                own_pace * limit.speed_m_s,
                self.params.min_speed_factor * desired_speed_m_s,
            ),
        )
    }

    /// Pressure from behind: a close follower stuck in my path who wants to
    /// go faster (`pressed`) pulls my pace `own` a fraction λ_B(ρ) of the way
    /// to its wish, never past the pull cap c_B·V(ρ) (in free flow, never
    /// past my own pace) [m/s].
    #[inline]
    fn pressed_pace(&self, own: f64, pressed: f64, rho: f64, limit: Limit) -> f64 {
        if pressed > own {
            let pull_cap = if limit.free_flow {
                limit.speed_m_s
            } else {
                self.pull_cap_factor * limit.speed_m_s
            };
            let pulled = own + self.pressure_yield_at(rho) * (pressed - own);
            smaller(pulled, larger(pull_cap, own))
        } else {
            own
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

#[cfg(test)]
mod tests {
    use crate::crowd::grid::{CellGrid, Neighbour};
    use crate::crowd::model::{AgentState, Corridor, OperationalModel, PairSums, SocialForce};
    use crate::crowd::params::CrowdParams;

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
        let mut model = SocialForce::new(params, corridor);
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
        model.start(agents.len());
        let me = AgentState {
            x: leader_x,
            y,
            vx: desired_m_s,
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
}
