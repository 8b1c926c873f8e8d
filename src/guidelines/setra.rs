//! Sétra/AFGC 2006, *Footbridges: assessment of vibrational behaviour of
//! footbridges under pedestrian loading*, vertical comfort check (§2 of the
//! guide): the footbridge class and the mode's frequency range select a load
//! case (Table 2.5); the case's crowd, a uniformly distributed harmonic load
//! following the sign of the mode shape, gives the steady resonant peak
//! acceleration at the antinode, judged against the comfort level the owner
//! requires.
//!
//! Readings decided for this project (`DESIGN.md`, "Decided readings for the
//! codes"): the loaded deck carries 70 kg per pedestrian; ψ is read at the
//! loaded frequency; a mode's frequency range is the riskier of its empty and
//! loaded frequencies; a frequency on a range boundary takes the riskier range.
//! A lateral mode goes to the lateral check ([`super::setra_lateral`]).

use super::verdict::{significant, Verdict, VerdictResult};
use crate::bridge::{Direction, Footbridge, Mode};
use crate::numeric::interpolate::piecewise_linear_zero_outside;
use serde::Serialize;

/// Mass of one pedestrian on the loaded deck \[kg\] (Sétra 2006 §2.4, Stage 4: the loaded deck; 700 N/m² at 1 ped/m²).
pub const PEDESTRIAN_MASS_KG: f64 = 70.0;

/// First-harmonic vertical force of one pedestrian \[N\] (Sétra 2006 §2.4, Stage 4, Cases 1 and 2).
pub const FIRST_HARMONIC_FORCE_N: f64 = 280.0;

/// Second-harmonic vertical force of one pedestrian \[N\] (Sétra 2006 §2.4, Stage 4, Case 3).
pub const SECOND_HARMONIC_FORCE_N: f64 = 70.0;

/// Sétra's footbridge class (§2.1, Stage 1), the owner's choice: I urban, very heavy
/// traffic; II urban/suburban, large crowds at times; III normal use, occasional
/// crowds; IV seldom used (no calculation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum SetraClass {
    I,
    II,
    III,
    IV,
}

impl SetraClass {
    /// The class named `text` ("I" to "IV").
    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "I" => Some(SetraClass::I),
            "II" => Some(SetraClass::II),
            "III" => Some(SetraClass::III),
            "IV" => Some(SetraClass::IV),
            _ => None,
        }
    }

    /// The crowd density of the class's load cases [ped/m²] (Sétra 2006 §2.4,
    /// Stage 4, Cases 1-3): 0.5 for III, 0.8 for II, 1.0 for I; none for IV.
    pub fn density_ped_m2(self) -> Option<f64> {
        match self {
            SetraClass::I => Some(1.0),
            SetraClass::II => Some(0.8),
            SetraClass::III => Some(0.5),
            SetraClass::IV => None,
        }
    }

    /// Every class, I (the most demanding) first.
    pub const ALL: [SetraClass; 4] = [
        SetraClass::I,
        SetraClass::II,
        SetraClass::III,
        SetraClass::IV,
    ];

    /// What the class stands for (§2.1, Stage 1), in a word or two: I urban, very heavy
    /// traffic (dense crowds); II urban or suburban, heavy traffic, at times loaded over
    /// the whole deck; III standard use, at times crossed by large groups; IV seldom used.
    pub fn description(self) -> &'static str {
        match self {
            SetraClass::I => "very heavy traffic",
            SetraClass::II => "heavy traffic",
            SetraClass::III => "standard use",
            SetraClass::IV => "seldom used",
        }
    }
}

/// Sétra's comfort levels for vertical peak acceleration (§2.2, Stage 2):
/// maximum ≤ 0.5, mean ≤ 1.0, minimum ≤ 2.5 m/s², above: unacceptable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ComfortLevel {
    Maximum,
    Mean,
    Minimum,
    Unacceptable,
}

impl ComfortLevel {
    /// A required level named `text` ("maximum", "mean", "minimum").
    pub fn parse_required(text: &str) -> Option<Self> {
        match text {
            "maximum" => Some(ComfortLevel::Maximum),
            "mean" => Some(ComfortLevel::Mean),
            "minimum" => Some(ComfortLevel::Minimum),
            _ => None,
        }
    }

    /// The level's upper limit of vertical peak acceleration [m/s²] (§2.2); ∞ for unacceptable.
    pub fn limit_m_s2(self) -> f64 {
        match self {
            ComfortLevel::Maximum => 0.5,
            ComfortLevel::Mean => 1.0,
            ComfortLevel::Minimum => 2.5,
            ComfortLevel::Unacceptable => f64::INFINITY,
        }
    }

    /// The level a vertical peak acceleration `a_max_m_s2` [m/s²] reaches (§2.2, limits inclusive).
    pub fn of_acceleration(a_max_m_s2: f64) -> Self {
        [
            ComfortLevel::Maximum,
            ComfortLevel::Mean,
            ComfortLevel::Minimum,
        ]
        .into_iter()
        .find(|level| a_max_m_s2 <= level.limit_m_s2())
        .unwrap_or(ComfortLevel::Unacceptable)
    }

    /// The level's name as the report writes it.
    pub fn name(self) -> &'static str {
        match self {
            ComfortLevel::Maximum => "maximum",
            ComfortLevel::Mean => "mean",
            ComfortLevel::Minimum => "minimum",
            ComfortLevel::Unacceptable => "unacceptable",
        }
    }
}

/// One Sétra class as data: its name, what it stands for and its crowd density (none for IV).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ClassOption {
    pub name: SetraClass,
    pub description: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub density_ped_m2: Option<f64>,
}

/// One comfort level the owner may require, with its limit [m/s²].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ComfortOption {
    pub name: ComfortLevel,
    pub upper_m_s2: f64,
}

/// What the Sétra check offers an owner: the classes (§2.1), the comfort
/// levels that can be required (§2.2) and the default one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SetraOptions {
    pub classes: Vec<ClassOption>,
    pub comfort_levels: Vec<ComfortOption>,
    pub default_required_comfort: ComfortLevel,
}

/// The comfort level required when the input names none.
pub const DEFAULT_REQUIRED_COMFORT: ComfortLevel = ComfortLevel::Mean;

/// The Sétra choices as data, for a boundary to offer (the page's selects).
pub fn options() -> SetraOptions {
    SetraOptions {
        classes: SetraClass::ALL
            .into_iter()
            .map(|name| ClassOption {
                name,
                description: name.description(),
                density_ped_m2: name.density_ped_m2(),
            })
            .collect(),
        comfort_levels: [
            ComfortLevel::Maximum,
            ComfortLevel::Mean,
            ComfortLevel::Minimum,
        ]
        .into_iter()
        .map(|name| ComfortOption {
            name,
            upper_m_s2: name.limit_m_s2(),
        })
        .collect(),
        default_required_comfort: DEFAULT_REQUIRED_COMFORT,
    }
}

/// What the owner asks of the Sétra check: the class and the comfort level required.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SetraRequest {
    pub class: SetraClass,
    /// Maximum, mean (the default) or minimum.
    pub required_comfort: ComfortLevel,
}

/// Sétra's load cases (§2.4): 1 sparse and dense crowd (1st harmonic), 2 very
/// dense crowd (1st harmonic), 3 the 2nd harmonic of a crowd.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LoadCase {
    One,
    Two,
    Three,
}

impl LoadCase {
    pub fn number(self) -> u8 {
        match self {
            LoadCase::One => 1,
            LoadCase::Two => 2,
            LoadCase::Three => 3,
        }
    }

    /// The harmonic of the walking force the case represents (1, or 2 for Case 3).
    pub fn harmonic(self) -> u8 {
        match self {
            LoadCase::Three => 2,
            _ => 1,
        }
    }
}

/// Vertical frequency range of `frequency_hz` (Sétra 2006 §2.3, Stage 3):
/// 1 = 1.7-2.1 Hz (maximum risk of resonance), 2 = 1.0-1.7 and 2.1-2.6 Hz
/// (medium), 3 = 2.6-5.0 Hz (low), 4 = below 1.0 or above 5.0 Hz (negligible).
/// A frequency on a boundary takes the riskier (lower-numbered) range.
pub fn frequency_range(frequency_hz: f64) -> u8 {
    if (1.7..=2.1).contains(&frequency_hz) {
        1
    } else if (1.0..=2.6).contains(&frequency_hz) {
        2
    } else if frequency_hz > 2.6 && frequency_hz <= 5.0 {
        3
    } else {
        4
    }
}

/// The load case Table 2.5 (Sétra 2006) requires for `class` in frequency
/// `range` (1-4): class III: Case 1 in range 1; class II: Case 1 in ranges 1-2,
/// Case 3 in range 3; class I: Case 2 in ranges 1-2, Case 3 in range 3;
/// range 4 and class IV: none.
pub fn required_load_case(class: SetraClass, range: u8) -> Option<LoadCase> {
    match (class, range) {
        (SetraClass::III, 1) => Some(LoadCase::One),
        (SetraClass::II, 1 | 2) => Some(LoadCase::One),
        (SetraClass::I, 1 | 2) => Some(LoadCase::Two),
        (SetraClass::II | SetraClass::I, 3) => Some(LoadCase::Three),
        _ => None,
    }
}

/// Sétra's reduction coefficient ψ for the first harmonic of walking [-]
/// (§2.4, Stage 4, vertical): 0 below 1.0 Hz, rising linearly to 1 at
/// 1.7 Hz, 1 to 2.1 Hz, falling to 0 at 2.6 Hz, 0 above. Not HiVOSS's ψ
/// ([`super::hivoss_sdof::reduction_coefficient`]), whose corners differ.
pub fn psi_first_harmonic(frequency_hz: f64) -> f64 {
    const CORNERS: [(f64, f64); 4] = [(1.0, 0.0), (1.7, 1.0), (2.1, 1.0), (2.6, 0.0)];
    piecewise_linear_zero_outside(&CORNERS, frequency_hz)
}

/// Sétra's reduction coefficient ψ for the second harmonic of walking [-]
/// (§2.4, Stage 4, vertical): 0 below 2.6 Hz, rising linearly to 1 at
/// 3.4 Hz, 1 to 4.2 Hz, falling to 0 at 5.0 Hz, 0 above.
pub fn psi_second_harmonic(frequency_hz: f64) -> f64 {
    const CORNERS: [(f64, f64); 4] = [(2.6, 0.0), (3.4, 1.0), (4.2, 1.0), (5.0, 0.0)];
    piecewise_linear_zero_outside(&CORNERS, frequency_hz)
}

/// Modal mass of the deck loaded by a crowd of `density_ped_m2` at 70 kg per
/// pedestrian \[kg\]: M + d·70·B·∫φ²dx (Sétra 2006 §2.4; φ normalised to
/// max |φ| = 1, as `modal_mass_kg` is).
pub fn loaded_modal_mass_kg(bridge: &Footbridge, mode: &Mode, density_ped_m2: f64) -> f64 {
    let square_integral_m = mode.shape.mean_square() * bridge.length_m;
    mode.modal_mass_kg + density_ped_m2 * PEDESTRIAN_MASS_KG * bridge.width_m * square_integral_m
}

/// Natural frequency of the loaded deck \[Hz\]: f·√(M/M_loaded) (stiffness unchanged).
pub fn loaded_frequency_hz(
    frequency_hz: f64,
    modal_mass_kg: f64,
    loaded_modal_mass_kg: f64,
) -> f64 {
    frequency_hz * (modal_mass_kg / loaded_modal_mass_kg).sqrt()
}

/// Equivalent number of pedestrians of Case 1 (sparse and dense crowd, Sétra
/// 2006 §2.4) [-]: 10.8·√(ξ·N), N the pedestrians on the deck.
pub fn equivalent_pedestrians_sparse(damping_ratio: f64, pedestrians: f64) -> f64 {
    10.8 * (damping_ratio * pedestrians).sqrt()
}

/// Equivalent number of pedestrians of Case 2 (very dense crowd, Sétra 2006
/// §2.4) [-]: 1.85·√N.
pub fn equivalent_pedestrians_dense(pedestrians: f64) -> f64 {
    1.85 * pedestrians.sqrt()
}

/// Amplitude of the uniformly distributed load of a case [N/m²]:
/// d·F·(N_eq/N)·ψ, i.e. Case 1 d·280·10.8·√(ξ/N)·ψ, Case 2 d·280·1.85·√(1/N)·ψ,
/// Case 3 the same with 70 N and the 2nd-harmonic ψ (Sétra 2006
/// §2.4 Cases 1-3). Applied with the sign of the mode shape.
pub fn load_n_m2(
    density_ped_m2: f64,
    force_n: f64,
    equivalent_pedestrians: f64,
    pedestrians: f64,
    psi: f64,
) -> f64 {
    density_ped_m2 * force_n * (equivalent_pedestrians / pedestrians) * psi
}

/// Steady resonant peak acceleration at the antinode [m/s²] of a load
/// `load_n_m2` [N/m²] that follows the sign of the mode:
/// a_max = p·B·∫|φ|dx / (2ξ·M_loaded).
pub fn peak_acceleration_m_s2(
    load_n_m2: f64,
    width_m: f64,
    shape_abs_integral_m: f64,
    damping_ratio: f64,
    loaded_modal_mass_kg: f64,
) -> f64 {
    load_n_m2 * width_m * shape_abs_integral_m / (2.0 * damping_ratio * loaded_modal_mass_kg)
}

/// One load case's numbers for one mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseResult {
    pub case: u8,
    pub harmonic: u8,
    pub density_ped_m2: f64,
    /// N = d·B·L.
    pub pedestrians: f64,
    /// N_eq: 10.8·√(ξN) (Cases 1, 3 for class II) or 1.85·√N (Cases 2, 3 for class I).
    pub equivalent_pedestrians: f64,
    pub loaded_frequency_hz: f64,
    pub loaded_modal_mass_kg: f64,
    pub psi: f64,
    pub load_n_m2: f64,
    pub a_max_m_s2: f64,
    pub comfort: ComfortLevel,
}

/// The Sétra check of one mode: its frequency range, the case Table 2.5
/// requires (none or one), the verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SetraResult {
    pub class: SetraClass,
    pub required_comfort: ComfortLevel,
    /// The riskier of the empty and loaded frequencies' ranges (the empty one's for class IV).
    pub frequency_range: u8,
    /// The class's crowd density, at which the deck is loaded (absent for class IV).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub density_ped_m2: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub loaded_frequency_hz: Option<f64>,
    pub cases: Vec<CaseResult>,
    /// The lateral lock-in limit (lateral modes only: 0.10 m/s², Sétra 2006 §2.2).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lock_in_limit_m_s2: Option<f64>,
    pub verdict: Verdict,
}

impl SetraResult {
    /// The largest peak acceleration of the cases computed [m/s²], the one the
    /// verdict judges; `None` when no case was required.
    pub fn governing_a_max_m_s2(&self) -> Option<f64> {
        self.cases.iter().map(|c| c.a_max_m_s2).reduce(f64::max)
    }
}

/// The Sétra 2006 check of `mode` of `bridge` for `request`: the vertical
/// check below, or the lateral one ([`super::setra_lateral::assess_mode`]) for
/// a lateral mode.
pub fn assess_mode(bridge: &Footbridge, mode: &Mode, request: &SetraRequest) -> SetraResult {
    if mode.direction == Direction::Lateral {
        return super::setra_lateral::assess_mode(bridge, mode, request);
    }
    let class = request.class;
    let empty_range = frequency_range(mode.frequency_hz);
    let mut result = SetraResult {
        class,
        required_comfort: request.required_comfort,
        frequency_range: empty_range,
        density_ped_m2: None,
        loaded_frequency_hz: None,
        cases: Vec::new(),
        lock_in_limit_m_s2: None,
        verdict: Verdict::new(
            VerdictResult::NotRequired,
            "class IV (seldom used footbridge): Sétra 2006 §2.1 requires no dynamic calculation",
        ),
    };
    let Some(density) = class.density_ped_m2() else {
        return result;
    };
    let loaded_mass = loaded_modal_mass_kg(bridge, mode, density);
    let loaded_frequency = loaded_frequency_hz(mode.frequency_hz, mode.modal_mass_kg, loaded_mass);
    let range = empty_range.min(frequency_range(loaded_frequency));
    result.frequency_range = range;
    result.density_ped_m2 = Some(density);
    result.loaded_frequency_hz = Some(loaded_frequency);
    let frequencies = format!(
        "{} Hz empty, {} Hz loaded at {density} ped/m²",
        significant(mode.frequency_hz),
        significant(loaded_frequency)
    );

    let Some(case) = required_load_case(class, range) else {
        let why = if range == 4 {
            "negligible risk of resonance"
        } else {
            "class III is checked in range 1 only"
        };
        result.verdict = Verdict::new(
            VerdictResult::NotRequired,
            format!(
                "frequency range {range} ({frequencies}): {why}; Sétra 2006 Table 2.5 requires no calculation"
            ),
        );
        return result;
    };

    let pedestrians = bridge.pedestrians(density);
    let equivalent = match (case, class) {
        (LoadCase::One, _) | (LoadCase::Three, SetraClass::II) => {
            equivalent_pedestrians_sparse(mode.damping_ratio, pedestrians)
        }
        _ => equivalent_pedestrians_dense(pedestrians),
    };
    let (force, psi) = match case {
        LoadCase::Three => (
            SECOND_HARMONIC_FORCE_N,
            psi_second_harmonic(loaded_frequency),
        ),
        _ => (FIRST_HARMONIC_FORCE_N, psi_first_harmonic(loaded_frequency)),
    };
    let load = load_n_m2(density, force, equivalent, pedestrians, psi);
    let a_max = peak_acceleration_m_s2(
        load,
        bridge.width_m,
        mode.shape.abs_integral_m(bridge.length_m),
        mode.damping_ratio,
        loaded_mass,
    );
    result.cases.push(CaseResult {
        case: case.number(),
        harmonic: case.harmonic(),
        density_ped_m2: density,
        pedestrians,
        equivalent_pedestrians: equivalent,
        loaded_frequency_hz: loaded_frequency,
        loaded_modal_mass_kg: loaded_mass,
        psi,
        load_n_m2: load,
        a_max_m_s2: a_max,
        comfort: ComfortLevel::of_acceleration(a_max),
    });
    let required = request.required_comfort;
    result.verdict = Verdict::against_limit(a_max, required.limit_m_s2(), |a, sign, limit| {
        format!(
            "Case {}: {a} m/s² {sign} {limit} m/s² ({} comfort required)",
            case.number(),
            required.name()
        )
    });
    result
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bridge::ModeShape;
    use std::f64::consts::PI;

    /// The Sétra guide's worked example (annex): simply supported Warren-truss
    /// footbridge, L 38.85 m, B 2.5 m, ξ 0.6 %, 2.16 Hz empty, 1 456 kg/m so
    /// M = 1456·38.85/2 = 28 282.8 kg for the half-sine.
    fn warren_truss() -> (Footbridge, Mode) {
        let mode = Mode {
            direction: crate::bridge::Direction::Vertical,
            frequency_hz: 2.16,
            modal_mass_kg: 28_283.0,
            damping_ratio: 0.006,
            shape: ModeShape::Sine { half_waves: 1 },
        };
        let bridge = Footbridge {
            mass_per_m_kg: None,
            length_m: 38.85,
            width_m: 2.5,
            modes: vec![mode.clone()],
        };
        (bridge, mode)
    }

    fn close(a: f64, b: f64, tolerance: f64) -> bool {
        (a - b).abs() <= tolerance
    }

    #[test]
    fn psi_first_harmonic_corners() {
        assert_eq!(psi_first_harmonic(0.99), 0.0);
        assert_eq!(psi_first_harmonic(1.0), 0.0);
        // halfway up the ramp: (1.35 − 1.0)/0.7 = 0.5
        assert!(close(psi_first_harmonic(1.35), 0.5, 1e-12));
        assert_eq!(psi_first_harmonic(1.7), 1.0);
        assert_eq!(psi_first_harmonic(1.9), 1.0);
        assert_eq!(psi_first_harmonic(2.1), 1.0);
        // halfway down: 1 − (2.35 − 2.1)/0.5 = 0.5
        assert!(close(psi_first_harmonic(2.35), 0.5, 1e-12));
        assert_eq!(psi_first_harmonic(2.6), 0.0);
        assert_eq!(psi_first_harmonic(3.0), 0.0);
        // not HiVOSS's: at 1.2 Hz HiVOSS gives 0 (its ramp starts at 1.25), Sétra 0.2/0.7
        assert!(close(psi_first_harmonic(1.2), 0.2 / 0.7, 1e-12));
    }

    #[test]
    fn psi_second_harmonic_corners() {
        assert_eq!(psi_second_harmonic(2.6), 0.0);
        // (3.0 − 2.6)/0.8 = 0.5
        assert!(close(psi_second_harmonic(3.0), 0.5, 1e-12));
        assert_eq!(psi_second_harmonic(3.4), 1.0);
        assert_eq!(psi_second_harmonic(4.2), 1.0);
        // 1 − (4.6 − 4.2)/0.8 = 0.5
        assert!(close(psi_second_harmonic(4.6), 0.5, 1e-12));
        assert_eq!(psi_second_harmonic(5.0), 0.0);
        assert_eq!(psi_second_harmonic(2.0), 0.0);
        assert_eq!(psi_second_harmonic(5.5), 0.0);
    }

    #[test]
    fn ranges_and_their_boundaries_take_the_riskier_side() {
        assert_eq!(frequency_range(0.99), 4);
        assert_eq!(frequency_range(1.0), 2);
        assert_eq!(frequency_range(1.69), 2);
        assert_eq!(frequency_range(1.7), 1);
        assert_eq!(frequency_range(2.1), 1);
        assert_eq!(frequency_range(2.11), 2);
        assert_eq!(frequency_range(2.6), 2);
        assert_eq!(frequency_range(2.61), 3);
        assert_eq!(frequency_range(5.0), 3);
        assert_eq!(frequency_range(5.01), 4);
    }

    #[test]
    fn table_2_5_case_selection() {
        use LoadCase::*;
        use SetraClass::*;
        let expected = [
            (I, [Some(Two), Some(Two), Some(Three), None]),
            (II, [Some(One), Some(One), Some(Three), None]),
            (III, [Some(One), None, None, None]),
            (IV, [None, None, None, None]),
        ];
        for (class, cases) in expected {
            for (range, case) in (1..=4).zip(cases) {
                assert_eq!(
                    required_load_case(class, range),
                    case,
                    "{class:?} range {range}"
                );
            }
        }
    }

    #[test]
    fn hand_numbers_class_ii() {
        // N = 0.8·2.5·38.85 = 77.7; N_eq = 10.8·√(0.006·77.7) = 10.8·0.682789 = 7.374124
        let (bridge, mode) = warren_truss();
        let n = bridge.pedestrians(0.8);
        assert!(close(n, 77.7, 1e-9));
        let n_eq = equivalent_pedestrians_sparse(0.006, n);
        assert!(close(n_eq, 7.374124, 1e-5));
        // p = 0.8·280·7.374124/77.7 = 21.2588 N/m² (= 280·N_eq/S, S = 97.125 m²)
        let p = load_n_m2(0.8, 280.0, n_eq, n, 1.0);
        assert!(close(p, 21.2588, 1e-3));
        // M_loaded = 28 283 + 0.8·70·2.5·(38.85/2) = 28 283 + 2 719.5 = 31 002.5 kg
        let m = loaded_modal_mass_kg(&bridge, &mode, 0.8);
        assert!(close(m, 31_002.5, 1e-6));
        // f = 2.16·√(28 283/31 002.5) = 2.16·0.955134 = 2.063090 Hz
        assert!(close(
            loaded_frequency_hz(2.16, 28_283.0, m),
            2.063090,
            1e-5
        ));
        // a = 21.2588·2.5·(2·38.85/π)/(2·0.006·31 002.5) = 1314.47/372.03 = 3.5332
        let a = peak_acceleration_m_s2(p, 2.5, 2.0 * 38.85 / PI, 0.006, m);
        assert!(close(a, 3.5332, 1e-3), "{a}");
    }

    #[test]
    fn dense_equivalent_pedestrians() {
        // class I: N = 97.125, N_eq = 1.85·√97.125 = 1.85·9.855202 = 18.232124
        assert!(close(equivalent_pedestrians_dense(97.125), 18.232124, 1e-5));
    }

    #[test]
    fn published_warren_truss_example_within_one_percent() {
        // Sétra 2006 annex: 2.91 (class III, Case 1), 3.53 (class II, Case 1), 8.55 m/s² (class I, Case 2)
        let (bridge, mode) = warren_truss();
        for (class, case, published) in [
            (SetraClass::III, 1, 2.91),
            (SetraClass::II, 1, 3.53),
            (SetraClass::I, 2, 8.55),
        ] {
            let request = SetraRequest {
                class,
                required_comfort: ComfortLevel::Mean,
            };
            let result = assess_mode(&bridge, &mode, &request);
            // 2.16 Hz empty is range 2; loaded (2.10, 2.06, 2.04 Hz) it is range 1
            assert_eq!(result.frequency_range, 1, "{class:?}");
            assert_eq!(result.cases.len(), 1);
            let c = &result.cases[0];
            assert_eq!(c.case, case);
            assert_eq!(c.psi, 1.0);
            assert!(
                (c.a_max_m_s2 / published - 1.0).abs() < 0.01,
                "{class:?}: {} vs {published}",
                c.a_max_m_s2
            );
            assert_eq!(c.comfort, ComfortLevel::Unacceptable);
            assert_eq!(result.verdict.result, VerdictResult::Fail);
        }
        let ii = assess_mode(
            &bridge,
            &mode,
            &SetraRequest {
                class: SetraClass::II,
                required_comfort: ComfortLevel::Mean,
            },
        );
        assert_eq!(
            ii.verdict.reason,
            "Case 1: 3.53 m/s² > 1.0 m/s² (mean comfort required)"
        );
    }

    #[test]
    fn not_required_for_class_iv_range_4_and_class_iii_outside_range_1() {
        let (bridge, mode) = warren_truss();
        let request = |class| SetraRequest {
            class,
            required_comfort: ComfortLevel::Mean,
        };
        let iv = assess_mode(&bridge, &mode, &request(SetraClass::IV));
        assert_eq!(iv.verdict.result, VerdictResult::NotRequired);
        assert!(iv.cases.is_empty());
        let stiff = Mode {
            frequency_hz: 6.0,
            ..mode.clone()
        };
        // loaded at 1.0 ped/m²: 6.0·0.944830 = 5.67 Hz, still range 4
        let r = assess_mode(&bridge, &stiff, &request(SetraClass::I));
        assert_eq!(r.frequency_range, 4);
        assert_eq!(r.verdict.result, VerdictResult::NotRequired);
        let range_3 = Mode {
            frequency_hz: 3.6,
            ..mode.clone()
        };
        let iii = assess_mode(&bridge, &range_3, &request(SetraClass::III));
        assert_eq!(iii.frequency_range, 3);
        assert_eq!(iii.verdict.result, VerdictResult::NotRequired);
        // class II in range 3: Case 3 with the 2nd harmonic at the loaded frequency
        let ii = assess_mode(&bridge, &range_3, &request(SetraClass::II));
        assert_eq!(ii.cases[0].case, 3);
        assert_eq!(ii.cases[0].harmonic, 2);
        // 3.6·0.955134 = 3.4385 Hz: ψ₂ = 1; p = 0.8·70·7.374124/77.7 = 5.31469 N/m²
        assert_eq!(ii.cases[0].psi, 1.0);
        assert!(close(ii.cases[0].load_n_m2, 5.31469, 1e-4));
    }

    #[test]
    fn options_serialise_as_the_boundaries_hand_them_out() {
        let json = serde_json::to_value(options()).unwrap();
        assert_eq!(json["classes"].as_array().unwrap().len(), 4);
        assert_eq!(json["classes"][1]["name"], "II");
        assert_eq!(json["classes"][1]["density_ped_m2"], 0.8);
        assert!(json["classes"][3].get("density_ped_m2").is_none());
        assert_eq!(
            json["comfort_levels"],
            serde_json::json!([
                {"name": "maximum", "upper_m_s2": 0.5},
                {"name": "mean", "upper_m_s2": 1.0},
                {"name": "minimum", "upper_m_s2": 2.5},
            ])
        );
        assert_eq!(json["default_required_comfort"], "mean");
    }

    #[test]
    fn comfort_levels_inclusive() {
        assert_eq!(ComfortLevel::of_acceleration(0.5), ComfortLevel::Maximum);
        assert_eq!(ComfortLevel::of_acceleration(0.51), ComfortLevel::Mean);
        assert_eq!(ComfortLevel::of_acceleration(2.5), ComfortLevel::Minimum);
        assert_eq!(
            ComfortLevel::of_acceleration(2.51),
            ComfortLevel::Unacceptable
        );
    }
}
