//! UK National Annex to BS EN 1991-2 (NA+A1:2020), clause NA.2.44.7: the
//! lateral stability of a lateral mode under a crowd. The pedestrian mass
//! damping parameter D = m_bridge·ξ / m_pedestrians, m_pedestrians =
//! ρ·b·70 kg/m with the class's crowd density (Table NA.7, not capped), is
//! compared with the boundary D_crit(f) of Figure NA.11: below it the mode is
//! unstable (lock-in). The check applies to lateral modes of 1.5 Hz and below
//! (NA.2.44.7; 1.5 Hz itself is checked, the conservative reading). The
//! figure's test data cover 0.5-1.1 Hz: outside them the curve is an
//! extrapolation and the verdict says so. Figure NA.11 is read from its
//! digitisation ([`super::figures::d_crit`], `lateral_stability_boundary`,
//! 0.2-1.8 Hz, reading accuracy about 0.02); below 0.2 Hz the check is
//! `incomplete`.
//!
//! m_bridge is the deck's mass per metre (`bridge.mass_per_m_kg`); without
//! it, a sine mode gives it as 2M/L (the modal mass of a uniform deck for φ
//! normalised to 1, M = m·L/2), with a warning that says so. A sampled shape
//! needs it given (the input parser asks for it).

use super::figures::d_crit;
use super::types::{LateralStability, UkNaClass, UkNaRequest, UkNaResult};
use crate::bridge::{Footbridge, Mode, ModeShape};
use crate::guidelines::verdict::{significant, Verdict, VerdictResult};
use serde::Serialize;

/// Lateral modes at or below this frequency need the stability check \[Hz\] (NA.2.44.7).
pub const LATERAL_CHECK_UP_TO_HZ: f64 = 1.5;

/// Mass of one pedestrian \[kg\] in m_pedestrians (NA.2.44.7).
pub const PEDESTRIAN_MASS_KG: f64 = 70.0;

/// The frequencies Figure NA.11's test data cover \[Hz\]; outside, the curve is an extrapolation.
pub const TEST_DATA_FROM_HZ: f64 = 0.5;
pub const TEST_DATA_TO_HZ: f64 = 1.1;

/// m_pedestrians = ρ·b·70 \[kg/m\] (NA.2.44.7), ρ the class's crowd density
/// (not capped), b the deck width.
pub fn pedestrian_mass_per_m_kg(density_ped_m2: f64, width_m: f64) -> f64 {
    density_ped_m2 * width_m * PEDESTRIAN_MASS_KG
}

/// The pedestrian mass damping parameter D = m_bridge·ξ / m_pedestrians [-] (NA.2.44.7).
pub fn pedestrian_mass_damping_parameter(
    mass_per_m_kg: f64,
    damping_ratio: f64,
    pedestrian_mass_per_m_kg: f64,
) -> f64 {
    mass_per_m_kg * damping_ratio / pedestrian_mass_per_m_kg
}

/// m_bridge \[kg/m\] and whether it was derived: the given
/// `bridge.mass_per_m_kg`, else 2M/L for a sine mode; `None` for a sampled
/// shape without it.
pub fn bridge_mass_per_m_kg(bridge: &Footbridge, mode: &Mode) -> Option<(f64, bool)> {
    match (bridge.mass_per_m_kg, &mode.shape) {
        (Some(m), _) => Some((m, false)),
        (None, ModeShape::Sine { .. }) => Some((2.0 * mode.modal_mass_kg / bridge.length_m, true)),
        (None, ModeShape::Sampled { .. }) => None,
    }
}

/// The damping ratio at which D reaches D_crit, ξ = D_crit·m_pedestrians /
/// m_bridge [-]: NA.2.44.7's D = m_bridge·ξ / m_pedestrians ≥ D_crit solved
/// for ξ (the smallest damping at which the mode is stable).
pub fn stable_damping_ratio(stability: &LateralStability) -> f64 {
    stability.d_crit * stability.pedestrian_mass_per_m_kg / stability.mass_per_m_kg
}

/// `modes[i].codes.uk_na.with_tmd` of a lateral mode: the NA.2.44.7 check at
/// the equivalent damping ratio of structure and damper.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LateralStabilityWithDamper {
    /// ξ_eq = 1/(2·M·max|H_a|), structure and damper together.
    pub equivalent_damping_ratio: f64,
    /// D = m_bridge·ξ_eq / m_pedestrians.
    pub pedestrian_mass_damping_parameter: f64,
    /// D ≥ D_crit.
    pub stable: bool,
    pub verdict: Verdict,
}

/// Whether `request` needs m_bridge for lateral `mode`: its class has a crowd
/// and the mode is at or below 1.5 Hz (what the input parser checks).
pub fn needs_bridge_mass(mode: &Mode, class: UkNaClass) -> bool {
    class.crowd_density_ped_m2() > 0.0 && mode.frequency_hz <= LATERAL_CHECK_UP_TO_HZ
}

/// The UK NA check of lateral `mode` of `bridge`: the vertical checks
/// `not_required`, the stability check of NA.2.44.7 as the verdict.
pub fn assess_mode(bridge: &Footbridge, mode: &Mode, request: &UkNaRequest) -> UkNaResult {
    let class = request.class;
    let mut result = UkNaResult::unchecked(class, bridge, mode);
    result.vertical_checks = Some(Verdict::new(
        VerdictResult::NotRequired,
        "lateral mode: the vertical checks of NA.2.44.4-NA.2.44.6 (groups, crowd, a_limit) apply to vertical modes",
    ));
    let f = mode.frequency_hz;
    if f > LATERAL_CHECK_UP_TO_HZ {
        result.verdict = Verdict::new(
            VerdictResult::NotRequired,
            format!(
                "lateral mode at {} Hz is above 1.5 Hz: NA.2.44.7 checks lateral stability up to 1.5 Hz",
                significant(f)
            ),
        );
        return result;
    }
    let density = class.crowd_density_ped_m2();
    if density == 0.0 {
        result.verdict = Verdict::new(
            VerdictResult::NotRequired,
            "class A has no crowd (Table NA.7, 0 ped/m²): no lateral stability check (NA.2.44.7)",
        );
        return result;
    }
    let Some((mass_per_m, derived)) = bridge_mass_per_m_kg(bridge, mode) else {
        result.verdict = Verdict::new(
            VerdictResult::Incomplete,
            "a sampled lateral mode needs bridge.mass_per_m_kg for D (NA.2.44.7)",
        );
        return result;
    };
    if derived {
        result.warnings.push(format!(
            "UK NA lateral (NA.2.44.7): m_bridge = 2M/L = {} kg/m, derived from the sine mode's modal mass (bridge.mass_per_m_kg not given)",
            significant(mass_per_m)
        ));
    }
    let Some(critical) = d_crit(f) else {
        result.verdict = Verdict::new(
            VerdictResult::Incomplete,
            format!(
                "{} Hz is below 0.2 Hz, the edge of Figure NA.11 as digitised: D_crit is not given there",
                significant(f)
            ),
        );
        return result;
    };
    let pedestrian_mass = pedestrian_mass_per_m_kg(density, bridge.width_m);
    let d = pedestrian_mass_damping_parameter(mass_per_m, mode.damping_ratio, pedestrian_mass);
    let stability = LateralStability {
        mass_per_m_kg: mass_per_m,
        pedestrian_mass_per_m_kg: pedestrian_mass,
        pedestrian_mass_damping_parameter: d,
        d_crit: critical,
        stable: d >= critical,
        extrapolated: !(TEST_DATA_FROM_HZ..=TEST_DATA_TO_HZ).contains(&f),
    };
    result.lateral_stability = Some(stability);
    result.verdict = stability_verdict(&stability, f);
    result
}

/// `pass` if `stability` is stable at `frequency_hz`, else `fail` (lock-in),
/// saying where Figure NA.11 is an extrapolation.
fn stability_verdict(stability: &LateralStability, frequency_hz: f64) -> Verdict {
    let (result_word, sign, outcome) = if stability.stable {
        (VerdictResult::Pass, "≥", "stable")
    } else {
        (VerdictResult::Fail, "<", "unstable (lock-in)")
    };
    let mut reason = format!(
        "lateral stability: D = {} {sign} D_crit {} at {} Hz (Figure NA.11): {outcome}",
        significant(stability.pedestrian_mass_damping_parameter),
        significant(stability.d_crit),
        significant(frequency_hz)
    );
    if stability.extrapolated {
        reason
            .push_str("; outside the figure's 0.5-1.1 Hz test data the curve is an extrapolation");
    }
    Verdict::new(result_word, reason)
}

#[cfg(test)]
mod tests {
    use super::super::types::tests::{close, request};
    use super::*;
    use crate::bridge::Direction;
    use crate::guidelines::fixtures::{deck_of, half_sine};

    /// L 50 m, b 2.5 m, a lateral half-sine at `f`, ξ 0.5 %, m 1 000 kg/m given.
    fn deck(f: f64, mass_per_m: Option<f64>) -> (Footbridge, Mode) {
        let mode = half_sine(Direction::Lateral, f, 25_000.0, 0.005);
        let bridge = Footbridge {
            mass_per_m_kg: mass_per_m,
            ..deck_of(50.0, 2.5, &mode)
        };
        (bridge, mode)
    }

    #[test]
    fn hand_case_d_0_0357_class_c_is_unstable() {
        // m 1 000 kg/m, ξ 0.5 %, class C (0.8 ped/m²), b 2.5 m:
        // m_ped = 0.8·2.5·70 = 140 kg/m; D = 1000·0.005/140 = 0.035714
        assert!(close(pedestrian_mass_per_m_kg(0.8, 2.5), 140.0, 1e-12));
        assert!(close(
            pedestrian_mass_damping_parameter(1000.0, 0.005, 140.0),
            0.035714,
            1e-6
        ));
        let (bridge, mode) = deck(1.0, Some(1000.0));
        let r = assess_mode(&bridge, &mode, &request(UkNaClass::C));
        let s = r.lateral_stability.unwrap();
        assert!(close(
            s.pedestrian_mass_damping_parameter,
            5.0 / 140.0,
            1e-12
        ));
        assert_eq!(s.mass_per_m_kg, 1000.0);
        assert_eq!(s.pedestrian_mass_per_m_kg, 140.0);
        // at 1.0 Hz D_crit = 0.34 > 0.0357: unstable, inside the test data
        assert_eq!(s.d_crit, 0.34);
        assert!(!s.stable);
        assert!(!s.extrapolated);
        assert_eq!(r.verdict.result, VerdictResult::Fail);
        assert_eq!(
            r.verdict.reason,
            "lateral stability: D = 0.0357 < D_crit 0.34 at 1.0 Hz (Figure NA.11): unstable (lock-in)"
        );
        assert_eq!(
            r.vertical_checks.unwrap().result,
            VerdictResult::NotRequired
        );
        assert!(r.k_walking.is_none() && r.a_limit_m_s2.is_none() && r.crowd.is_none());
        assert!(r.warnings.is_empty());
    }

    #[test]
    fn heavy_deck_is_stable_and_class_d_is_not_capped() {
        // m 10 000 kg/m: D = 10 000·0.005/140 = 0.357 ≥ 0.34: stable
        let (bridge, mode) = deck(1.0, Some(10_000.0));
        let r = assess_mode(&bridge, &mode, &request(UkNaClass::C));
        assert_eq!(r.verdict.result, VerdictResult::Pass);
        assert!(r.lateral_stability.unwrap().stable);
        // class D: 1.5 ped/m² (not capped at 1.0): m_ped = 1.5·2.5·70 = 262.5 kg/m;
        // D = 50/262.5 = 0.190476 < 0.34
        let d = assess_mode(&bridge, &mode, &request(UkNaClass::D));
        let s = d.lateral_stability.unwrap();
        assert!(close(s.pedestrian_mass_per_m_kg, 262.5, 1e-12));
        assert!(close(
            s.pedestrian_mass_damping_parameter,
            50.0 / 262.5,
            1e-12
        ));
        assert_eq!(d.verdict.result, VerdictResult::Fail);
    }

    #[test]
    fn sine_mass_derived_extrapolation_and_triggers() {
        // no mass given: 2M/L = 2·25 000/50 = 1 000 kg/m, with a warning
        let (bridge, mode) = deck(1.3, None);
        let r = assess_mode(&bridge, &mode, &request(UkNaClass::C));
        let s = r.lateral_stability.unwrap();
        assert_eq!(s.mass_per_m_kg, 1000.0);
        assert!(
            r.warnings[0].contains("2M/L = 1000 kg/m"),
            "{:?}",
            r.warnings
        );
        // 1.3 Hz: D_crit 0.16, outside 0.5-1.1 Hz: extrapolated, said in the verdict
        assert_eq!(s.d_crit, 0.16);
        assert!(s.extrapolated);
        assert!(r.verdict.reason.ends_with("the curve is an extrapolation"));
        // 1.5 Hz is checked, 1.6 Hz is not required; class A has no crowd
        assert!(assess_mode(
            &deck(1.5, None).0,
            &deck(1.5, None).1,
            &request(UkNaClass::C)
        )
        .lateral_stability
        .is_some());
        let high = assess_mode(
            &deck(1.6, None).0,
            &deck(1.6, None).1,
            &request(UkNaClass::C),
        );
        assert_eq!(high.verdict.result, VerdictResult::NotRequired);
        let a = assess_mode(&bridge, &mode, &request(UkNaClass::A));
        assert_eq!(a.verdict.result, VerdictResult::NotRequired);
        // below the digitised figure: incomplete, never a guess
        let slow = assess_mode(
            &deck(0.15, None).0,
            &deck(0.15, None).1,
            &request(UkNaClass::C),
        );
        assert_eq!(slow.verdict.result, VerdictResult::Incomplete);
        assert!(slow.lateral_stability.is_none());
        // a sampled shape without the mass per metre
        let sampled = Mode {
            shape: ModeShape::sampled_normalised(&[0.0, 1.0, 0.0]),
            ..mode.clone()
        };
        assert_eq!(bridge_mass_per_m_kg(&bridge, &sampled), None);
        assert!(needs_bridge_mass(&sampled, UkNaClass::B));
        assert!(!needs_bridge_mass(&sampled, UkNaClass::A));
    }
}
