//! Every parameter of the crowd model, its value, unit and source, and its
//! validation by name against an allowed range. Not the model itself
//! (see [`super::model`]).

use crate::error::Error;
use serde::{Deserialize, Serialize};

/// Parameters of the social-force crowd ([`super::model::SocialForce`]).
/// Defaults are the calibrated values (README "Crowd engine"); each field says
/// where its value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CrowdParams {
    /// Body radius r [m]: a disc of 0.36 m diameter, between Fruin's (1971) body
    /// ellipse depth 0.33 m and shoulder breadth 0.46 m, nearer the depth that
    /// sets the spacing in the walking direction (JuPedSim CFSM default 0.2 m; calibrated:
    /// 0.44 m discs jam below ρ 1.5 so the deck never reaches 95 % of ρBL).
    pub body_radius_m: f64,
    /// Mean of the desired-speed Gaussian [m/s] (paper §3.1, MassMotion default profile after Fruin).
    pub desired_speed_mean_m_s: f64,
    /// Standard deviation of the desired-speed Gaussian [m/s] (paper §3.1).
    pub desired_speed_std_m_s: f64,
    /// Lower truncation of desired speed [m/s] (paper §3.1).
    pub desired_speed_min_m_s: f64,
    /// Upper truncation of desired speed [m/s] (paper §3.1).
    pub desired_speed_max_m_s: f64,
    /// Relaxation time τ of the driving term [s] (Helbing & Molnár 1995: 0.5 s).
    pub relaxation_time_s: f64,
    /// Time gap T of the following rule u ≤ s/T, s the free gap ahead in the
    /// agent's corridor [s] (collision-free speed model, Tordeux et al. 2016:
    /// T ≈ 1 s; calibrated: with T ≥ 0.5 s the flow falls with density above
    /// ~1 ped/m², so the deck never fills at ρ 1.5).
    pub time_gap_s: f64,
    /// How far ahead an agent looks for leaders and free lanes [m] (covers the
    /// gap T·v_max needs; calibrated).
    pub lookahead_m: f64,
    /// Area A of the window whose density limits the desired speed [m²]: a band
    /// across the walkway (at most `density_band_max_m` wide) A/width long, so the
    /// estimate is equally noisy on every width (calibrated: 20 m² — 13 m on a
    /// 1.5-m deck — let the Poisson-like density noise of the crowd drive speed
    /// changes, B 1.5 ρ 1.5 std 1.9× Table 4's; 40 m² gives 0.93×, 60 m² 1.15×).
    pub density_area_m2: f64,
    /// Time constant of the perceived density [s]. One time step (0.2 s) is an
    /// instantaneous perception; memories of seconds delay the reaction to a
    /// thickening crowd and make stop-and-go waves (tried: 10 s quadruples the
    /// high-density std of Table 4), so the default is one step.
    pub density_memory_s: f64,
    /// Widest band of that window [m] (on wider decks the window is local laterally).
    pub density_band_max_m: f64,
    /// β: how much of an agent's own pace survives in a crowd on a wide
    /// walkway, its density limit being V(ρ)·min[1 + β_B (v⁰/v_ref − 1),
    /// `own_pace_ceiling`] with β_B = β·w(B) (see `narrow_walkway_m`) [-]
    /// (calibrated, wide walkway only: on B 4.5, one limit for all gave the
    /// crowd half Table 4's spread at ρ 1.1-1.5, ×0.50 and ×0.66 in 100 runs;
    /// on every width, 0.3 and 0.6 lowered n_m at ρ ≥ 1.1 by 0.01-0.07 Hz, and
    /// the narrow decks' spreads were right without it; 0 turns it off).
    pub own_pace_share: f64,
    /// v_ref, the desired speed whose own-pace factor is 1 [m/s] (calibrated:
    /// 1.32, a little below v̄⁰ 1.35, so a dense wide crowd is not faster on
    /// average than the limit V(ρ) makes it).
    pub own_pace_reference_m_s: f64,
    /// Highest own-pace factor [-] (calibrated: 1.2, so the fastest walkers of
    /// a dense wide crowd keep at most 20 % over V(ρ)).
    pub own_pace_ceiling: f64,
    /// Width up to which no own pace survives in a crowd and the walkway-width
    /// terms are off [m]; w(B) = (B − this)/(`wide_walkway_m` − this), clamped
    /// to [0, 1] (calibrated: 2.7, the Table 4 widths 1.5 and 2.7 were within
    /// without the wide terms).
    pub narrow_walkway_m: f64,
    /// Width from which the walkway-width terms are whole, w(B) = 1 [m]
    /// (calibrated: 4.5, the widest Table 4 width; the paper has no width
    /// between 2.7 and 4.5, so the ramp there is an interpolation, measured
    /// against the interpolated Table 4 in the README, "Between the paper's
    /// widths").
    pub wide_walkway_m: f64,
    /// Free speed V_f of the density speed limit V(ρ) = V_f {1 − exp[−γ (1/ρ − 1/ρ_jam)]}
    /// (Weidmann 1993, the form of Eq 11); the desired speed is min(v⁰, V(ρ_local))
    /// [m/s] (Eq 11: 1.34; calibrated against Table 4).
    pub free_speed_limit_m_s: f64,
    /// γ of that law
    /// γ [ped/m²] (Weidmann 1993: 1.913; Eq 11: 0.354 · 5.4 = 1.912).
    pub weidmann_gamma_ped_m2: f64,
    /// Jam density ρ_jam of that law [ped/m²] (Weidmann 1993 and Eq 11: 5.4).
    pub jam_density_ped_m2: f64,
    /// Free-flow density [ped/m²]: below it the perceived crowd does not limit
    /// the desired speed (Fruin 1971, walkway level of service A: 3.25 m² or
    /// more per pedestrian, ρ ≤ 0.31, "sufficient area to select walking speed
    /// freely"); 0 applies the speed limit V(ρ) at every density (calibrated:
    /// Fruin's 0.31. With 0 nobody in a crowd walked faster than V_f = 1.34 m/s,
    /// which cut the step frequencies' upper tail: De Gasperi's 2.17-Hz mode
    /// then responded less at ρ 0.3 than at 0.7, against the paper; with 0.31,
    /// 100 runs before the pressure from behind: a_max 0.340, 0.223, 0.166, 0.117 m/s² at ρ 0.3-1.5, falling;
    /// Table 4 moved only at ρ 0.3, within its tolerances).
    pub free_flow_density_ped_m2: f64,
    /// Floor of the limited desired speed as a fraction of v⁰, so a momentary
    /// local crush does not stop an agent [-].
    pub min_speed_factor: f64,
    /// λ, pressure from behind: how far a walker yields to a close follower
    /// stuck in its path (no better lane) who wants to go faster, its pace
    /// pulled that fraction of the way to the follower's, never past the
    /// density limit V(ρ) (on a wide walkway `pressure_pull_cap_wide` times
    /// it) and never in free flow [-] (0: no pressure;
    /// calibrated: the leader keeping up with the crowd behind it, which
    /// makes a platoon and the walkers ahead settle on one pace. 0.3 brings
    /// the narrow deck's std from ×1.6-1.7 to ×1.0-1.3 of Table 4's, 0.45
    /// with κ 0.25 to ×0.8-1.2 and B 2.7/ρ 1.5 from ×1.3 to ×1.1; 1 locks
    /// every deck onto V(ρ), std ×0.4-0.75 and n_m up to +0.16 Hz).
    pub pressure_yield: f64,
    /// λ on a wide walkway [-]: λ_B = λ + w(B)(this − λ) (calibrated: 0.6;
    /// with the own pace, a wide crowd walking its own paces needs to be
    /// pulled harder behind slow walkers than a narrow one).
    pub pressure_yield_wide: f64,
    /// Growth of λ_B with the perceived density on a wide walkway [m²/ped]:
    /// λ_B(ρ) = min[1, λ_B + w(B)·this·max(ρ − `pressure_growth_onset_ped_m2`, 0)]
    /// (calibrated: 1; without it B 4.5's n_m at ρ 1.5 sat 0.075-0.093 Hz
    /// below ρ 0.7's offset from Table 4 in every setting screened).
    pub pressure_yield_growth_m2: f64,
    /// Density above which λ_B grows [ped/m²] (calibrated: 0.8).
    pub pressure_growth_onset_ped_m2: f64,
    /// How far past V(ρ) the pressure may pull a walker on a wide walkway, as
    /// a factor of V(ρ): 1 + w(B)(this − 1) [-] (calibrated: 1.5; 1 keeps it
    /// at V(ρ) as on the narrow decks).
    pub pressure_pull_cap_wide: f64,
    /// How close behind a follower must be to press: its free gap to the
    /// walker [m] (about T·v at a crowd's pace, so a follower held by its
    /// time gap; calibrated).
    pub pressure_gap_m: f64,
    /// κ of the wall slowdown: the desired speed × (1 − κ Σ_walls e^{−c/ℓ}),
    /// c the disc's clearance to each wall [-] (paper §3.2: slower walking in
    /// a narrow corridor than in the wide spaces where the fundamental
    /// diagrams were measured; calibrated: with the pressure from behind alone
    /// the 1.5-m deck walked 0.05-0.07 Hz fast at ρ 0.3-1.1, and with λ 0.45
    /// it takes 0.25. At 0.25 (ℓ 0.5 m) a walker in the middle of a 1.5-m deck
    /// wants 0.84 v⁰, of a 2.7-m deck 0.95 v⁰, of a 4.5-m deck 0.99 v⁰; 0
    /// turns it off).
    pub wall_slowdown: f64,
    /// ℓ of the wall slowdown: how far from a wall it reaches [m] (calibrated).
    pub wall_slowdown_range_m: f64,
    /// Spacing of the candidate lateral lanes an agent compares when it looks
    /// for a freer path (overtaking) [m] (about a half body width).
    pub lane_step_m: f64,
    /// Number of candidate lanes on each side of the current one [-].
    pub lane_candidates: usize,
    /// Cost of a lateral offset in the lane choice [m/s of expected speed per m
    /// of offset] (calibrated: the reluctance to overtake).
    pub lane_change_cost_per_s: f64,
    /// Gain of the lateral approach to the chosen lane [1/s] (calibrated).
    pub lateral_gain_per_s: f64,
    /// Largest lateral walking speed, as a fraction of the desired speed [-].
    pub max_lateral_speed_fraction: f64,
    /// Strength V⁰ of the agent–agent repulsive potential [m²/s²] (Helbing & Molnár
    /// 1995: 2.1; calibrated lower, the following rule already keeps the spacing).
    pub repulsion_strength_m2_s2: f64,
    /// Range σ of the agent–agent repulsion [m] (Helbing & Molnár 1995: 0.3).
    pub repulsion_range_m: f64,
    /// Weight of interactions from behind (field of view 200°, Helbing & Molnár 1995: c = 0.5) [-].
    pub rear_weight: f64,
    /// Strength U⁰ of the wall repulsion [m²/s²] (Helbing & Molnár 1995: 10;
    /// calibrated: 10 squeezes a 2.7 m deck into ~1.5 m and caps ρ near 1).
    pub wall_repulsion_strength_m2_s2: f64,
    /// Range R of the wall repulsion [m] (Helbing & Molnár 1995: 0.2).
    pub wall_repulsion_range_m: f64,
    /// Amplitude (standard deviation) of the fluctuation acceleration F′ of Eq 27 [m/s²].
    pub fluctuation_m_s2: f64,
    /// Length of walkway simulated beyond the deck end, after which agents
    /// leave [m]: a deck that ended in a sink would empty the density window
    /// of the last metres and speed those walkers up (calibrated: at least
    /// half the density window's length plus the lookahead).
    pub run_out_m: f64,
    /// Integration time step [s] (semi-implicit in the driving term, stable for
    /// dt < τ; a forward step never exceeds the free gap, so 0.2 s — one step per
    /// trajectory sample — keeps overlaps below 15 % of a diameter; tests).
    pub time_step_s: f64,
}

impl Default for CrowdParams {
    fn default() -> Self {
        CrowdParams {
            body_radius_m: 0.18,
            desired_speed_mean_m_s: 1.35,
            desired_speed_std_m_s: 0.25,
            desired_speed_min_m_s: 0.65,
            desired_speed_max_m_s: 2.05,
            relaxation_time_s: 0.5,
            time_gap_s: 0.4,
            lookahead_m: 2.0,
            density_area_m2: 40.0,
            density_band_max_m: 3.0,
            density_memory_s: 0.2,
            own_pace_share: 1.0,
            own_pace_reference_m_s: 1.32,
            own_pace_ceiling: 1.2,
            narrow_walkway_m: 2.7,
            wide_walkway_m: 4.5,
            free_speed_limit_m_s: 1.34,
            weidmann_gamma_ped_m2: 1.8,
            jam_density_ped_m2: 5.4,
            free_flow_density_ped_m2: 0.31,
            min_speed_factor: 0.1,
            pressure_yield: 0.45,
            pressure_yield_wide: 0.6,
            pressure_yield_growth_m2: 1.0,
            pressure_growth_onset_ped_m2: 0.8,
            pressure_pull_cap_wide: 1.5,
            pressure_gap_m: 0.5,
            wall_slowdown: 0.25,
            wall_slowdown_range_m: 0.5,
            lane_step_m: 0.25,
            lane_candidates: 3,
            lane_change_cost_per_s: 2.5,
            lateral_gain_per_s: 1.0,
            max_lateral_speed_fraction: 0.4,
            repulsion_strength_m2_s2: 0.5,
            repulsion_range_m: 0.3,
            rear_weight: 0.5,
            wall_repulsion_strength_m2_s2: 0.3,
            wall_repulsion_range_m: 0.2,
            fluctuation_m_s2: 0.01,
            run_out_m: 30.0,
            time_step_s: 0.2,
        }
    }
}

/// Checks `value` of the field `name` against [min, max].
fn check(name: &str, value: f64, min: f64, max: f64) -> Result<(), Error> {
    if value.is_finite() && value >= min && value <= max {
        Ok(())
    } else {
        Err(Error::input(
            format!("traffic.crowd.{name}"),
            format!("{value} is out of range: allowed [{min}, {max}]"),
        ))
    }
}

impl CrowdParams {
    /// Every parameter against its allowed range; the error names the field.
    pub fn validate(&self) -> Result<(), Error> {
        check("body_radius_m", self.body_radius_m, 0.1, 0.4)?;
        check(
            "desired_speed_mean_m_s",
            self.desired_speed_mean_m_s,
            0.3,
            2.5,
        )?;
        check(
            "desired_speed_std_m_s",
            self.desired_speed_std_m_s,
            0.0,
            1.0,
        )?;
        check(
            "desired_speed_min_m_s",
            self.desired_speed_min_m_s,
            0.1,
            2.5,
        )?;
        check(
            "desired_speed_max_m_s",
            self.desired_speed_max_m_s,
            0.1,
            3.0,
        )?;
        if self.desired_speed_max_m_s <= self.desired_speed_min_m_s
            || self.desired_speed_mean_m_s < self.desired_speed_min_m_s
            || self.desired_speed_mean_m_s > self.desired_speed_max_m_s
        {
            return Err(Error::input(
                "traffic.crowd.desired_speed_max_m_s",
                "need desired_speed_min_m_s ≤ desired_speed_mean_m_s ≤ desired_speed_max_m_s, min < max",
            ));
        }
        check("relaxation_time_s", self.relaxation_time_s, 0.1, 5.0)?;
        check("time_gap_s", self.time_gap_s, 0.2, 3.0)?;
        check("lookahead_m", self.lookahead_m, 1.0, 10.0)?;
        check("density_area_m2", self.density_area_m2, 2.0, 60.0)?;
        check("density_memory_s", self.density_memory_s, 0.2, 60.0)?;
        check("density_band_max_m", self.density_band_max_m, 0.5, 10.0)?;
        check("own_pace_share", self.own_pace_share, 0.0, 1.0)?;
        check(
            "own_pace_reference_m_s",
            self.own_pace_reference_m_s,
            0.5,
            2.5,
        )?;
        check("own_pace_ceiling", self.own_pace_ceiling, 1.0, 3.0)?;
        check("narrow_walkway_m", self.narrow_walkway_m, 0.5, 20.0)?;
        check(
            "wide_walkway_m",
            self.wide_walkway_m,
            self.narrow_walkway_m,
            20.0,
        )?;
        check(
            "weidmann_gamma_ped_m2",
            self.weidmann_gamma_ped_m2,
            0.1,
            10.0,
        )?;
        check("jam_density_ped_m2", self.jam_density_ped_m2, 2.0, 10.0)?;
        check(
            "free_flow_density_ped_m2",
            self.free_flow_density_ped_m2,
            0.0,
            1.0,
        )?;
        check("min_speed_factor", self.min_speed_factor, 0.0, 1.0)?;
        check("pressure_yield", self.pressure_yield, 0.0, 1.0)?;
        check("pressure_yield_wide", self.pressure_yield_wide, 0.0, 1.0)?;
        check(
            "pressure_yield_growth_m2",
            self.pressure_yield_growth_m2,
            0.0,
            10.0,
        )?;
        check(
            "pressure_growth_onset_ped_m2",
            self.pressure_growth_onset_ped_m2,
            0.0,
            5.4,
        )?;
        check(
            "pressure_pull_cap_wide",
            self.pressure_pull_cap_wide,
            1.0,
            3.0,
        )?;
        check("pressure_gap_m", self.pressure_gap_m, 0.0, 2.0)?;
        // κ ≤ 0.4 keeps the factor above 0.2 even against both walls
        check("wall_slowdown", self.wall_slowdown, 0.0, 0.4)?;
        check(
            "wall_slowdown_range_m",
            self.wall_slowdown_range_m,
            0.05,
            2.0,
        )?;
        check("lane_step_m", self.lane_step_m, 0.05, 1.0)?;
        check("lane_candidates", self.lane_candidates as f64, 0.0, 8.0)?;
        check(
            "lane_change_cost_per_s",
            self.lane_change_cost_per_s,
            0.0,
            10.0,
        )?;
        check("lateral_gain_per_s", self.lateral_gain_per_s, 0.1, 10.0)?;
        check(
            "max_lateral_speed_fraction",
            self.max_lateral_speed_fraction,
            0.0,
            1.0,
        )?;
        check(
            "repulsion_strength_m2_s2",
            self.repulsion_strength_m2_s2,
            0.0,
            20.0,
        )?;
        check("repulsion_range_m", self.repulsion_range_m, 0.05, 1.0)?;
        check("rear_weight", self.rear_weight, 0.0, 1.0)?;
        check(
            "wall_repulsion_strength_m2_s2",
            self.wall_repulsion_strength_m2_s2,
            0.0,
            50.0,
        )?;
        check(
            "wall_repulsion_range_m",
            self.wall_repulsion_range_m,
            0.05,
            1.0,
        )?;
        check("run_out_m", self.run_out_m, 0.0, 100.0)?;
        check("fluctuation_m_s2", self.fluctuation_m_s2, 0.0, 2.0)?;
        // stability of the semi-implicit update and of the following rule
        // needs dt well below τ and T
        check("time_step_s", self.time_step_s, 0.01, 0.2)?;
        if self.time_step_s > 0.5 * self.relaxation_time_s.min(self.time_gap_s) {
            return Err(Error::input(
                "traffic.crowd.time_step_s",
                "must be at most half of relaxation_time_s and of time_gap_s",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        assert!(CrowdParams::default().validate().is_ok());
    }

    #[test]
    fn out_of_range_names_the_field() {
        let p = CrowdParams {
            time_gap_s: 9.0,
            ..CrowdParams::default()
        };
        let e = p.validate().unwrap_err();
        assert_eq!(e.field, "traffic.crowd.time_gap_s");
        assert!(e.message.contains("[0.2, 3]"));
    }
}
