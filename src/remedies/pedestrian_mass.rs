//! The pedestrians' own mass on a mode: the crowd at density ρ on a deck of
//! width B adds the modal mass ΔM = ρ·B·m_p·∫φ²dx (m_p = 70 kg per pedestrian
//! unless given), which lowers the natural frequency to f·√(M/(M + ΔM)).
//! `exclude` (the default, the paper's numbers), `include`, or `auto`:
//! HiVOSS's rule, included where ΔM exceeds 5 % of M.
//!
//! The damping ratio is kept as given: the loaded mode has mass M + ΔM,
//! frequency f·√(M/(M + ΔM)) and the same ξ (the pedestrians bring damping
//! of their own; keeping the dashpot instead would lower ξ by the same
//! √(M/(M + ΔM))).

use crate::bridge::{Footbridge, Mode};
use serde::Serialize;

/// Mass of one pedestrian \[kg\] in every code and in this option.
pub const PEDESTRIAN_MASS_KG: f64 = 70.0;
/// HiVOSS's rule: the crowd's mass counts where ΔM exceeds this fraction of M.
pub const AUTO_FRACTION: f64 = 0.05;

/// Whether the pedestrians' mass is added to the mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PedestrianMassRule {
    Exclude,
    Include,
    /// Included where ΔM > 5 % of M (HiVOSS).
    Auto,
}

impl PedestrianMassRule {
    /// The rule named `text` ("exclude", "include", "auto").
    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "exclude" => Some(PedestrianMassRule::Exclude),
            "include" => Some(PedestrianMassRule::Include),
            "auto" => Some(PedestrianMassRule::Auto),
            _ => None,
        }
    }

    /// Whether the crowd's modal mass `added_kg` is added to a mode of
    /// modal mass `modal_mass_kg` \[kg\].
    pub fn includes(self, added_kg: f64, modal_mass_kg: f64) -> bool {
        match self {
            PedestrianMassRule::Exclude => false,
            PedestrianMassRule::Include => true,
            PedestrianMassRule::Auto => added_kg > AUTO_FRACTION * modal_mass_kg,
        }
    }
}

/// The pedestrian-mass option of an assessment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PedestrianMass {
    pub rule: PedestrianMassRule,
    /// m_p \[kg\].
    pub mass_per_pedestrian_kg: f64,
}

/// ΔM = ρ·B·m_p·∫₀ᴸφ²dx \[kg\]: the crowd's modal mass (`density_ped_m2` ρ
/// \[ped/m²\], `width_m` B \[m\], `mass_per_pedestrian_kg` m_p \[kg\],
/// `shape_square_integral_m` ∫φ²dx \[m\], L/2 for a sine mode).
pub fn modal_mass_kg(
    density_ped_m2: f64,
    width_m: f64,
    mass_per_pedestrian_kg: f64,
    shape_square_integral_m: f64,
) -> f64 {
    density_ped_m2 * width_m * mass_per_pedestrian_kg * shape_square_integral_m
}

/// f·√(M/(M + ΔM)) \[Hz\]: the frequency of a mode of `frequency_hz` and
/// `modal_mass_kg` carrying `added_kg` more modal mass (stiffness unchanged).
pub fn loaded_frequency_hz(frequency_hz: f64, modal_mass_kg: f64, added_kg: f64) -> f64 {
    frequency_hz * (modal_mass_kg / (modal_mass_kg + added_kg)).sqrt()
}

/// What the report says of the pedestrians' mass at one density.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PedestrianMassResult {
    /// ΔM \[kg\].
    pub pedestrian_modal_mass_kg: f64,
    /// f·√(M/(M + ΔM)) \[Hz\], whether or not the methods used it.
    pub loaded_frequency_hz: f64,
    /// Whether every method used the loaded mode.
    pub pedestrian_mass_included: bool,
}

/// The mode the methods use at `density_ped_m2` under `option` (loaded or
/// not), and what the report says of it.
pub fn loaded_mode(
    bridge: &Footbridge,
    mode: &Mode,
    density_ped_m2: f64,
    option: &PedestrianMass,
) -> (Mode, PedestrianMassResult) {
    let square_integral = mode.shape.mean_square() * bridge.length_m;
    let added = modal_mass_kg(
        density_ped_m2,
        bridge.width_m,
        option.mass_per_pedestrian_kg,
        square_integral,
    );
    let loaded_frequency = loaded_frequency_hz(mode.frequency_hz, mode.modal_mass_kg, added);
    let included = option.rule.includes(added, mode.modal_mass_kg);
    let used = if included {
        Mode {
            frequency_hz: loaded_frequency,
            modal_mass_kg: mode.modal_mass_kg + added,
            ..mode.clone()
        }
    } else {
        mode.clone()
    };
    (
        used,
        PedestrianMassResult {
            pedestrian_modal_mass_kg: added,
            loaded_frequency_hz: loaded_frequency,
            pedestrian_mass_included: included,
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bridge::ModeShape;

    fn bridge(length_m: f64, width_m: f64, mass: f64) -> (Footbridge, Mode) {
        let mode = Mode {
            frequency_hz: 2.0,
            modal_mass_kg: mass,
            damping_ratio: 0.005,
            shape: ModeShape::Sine { half_waves: 1 },
            direction: crate::bridge::Direction::Vertical,
        };
        (
            Footbridge {
                length_m,
                width_m,
                modes: vec![mode.clone()],
                mass_per_m_kg: None,
            },
            mode,
        )
    }

    #[test]
    fn sine_mode_by_hand() {
        // De Gasperi at 1.5 ped/m²: ∫φ² = L/2 = 30 m, ΔM = 1.5·2.7·70·30 = 8505 kg;
        // f = 2.17·√(51000/59505) = 2.17·0.925781 = 2.008945 Hz
        let (b, _) = bridge(60.0, 2.7, 51_000.0);
        let mode = Mode {
            frequency_hz: 2.17,
            ..b.modes[0].clone()
        };
        let option = PedestrianMass {
            rule: PedestrianMassRule::Include,
            mass_per_pedestrian_kg: 70.0,
        };
        let (used, result) = loaded_mode(&b, &mode, 1.5, &option);
        assert!((result.pedestrian_modal_mass_kg - 8505.0).abs() < 1e-9);
        assert!((result.loaded_frequency_hz - 2.008_945).abs() < 1e-6);
        assert!(result.pedestrian_mass_included);
        assert_eq!(used.modal_mass_kg, 59_505.0);
        assert_eq!(used.frequency_hz, result.loaded_frequency_hz);
        assert_eq!(used.damping_ratio, 0.005);
    }

    #[test]
    fn auto_switches_at_exactly_five_percent() {
        // L 50, B 2, ρ 0.5, 70 kg: ΔM = 0.5·2·70·25 = 1750 kg, 5 % of 35 000 kg
        let option = PedestrianMass {
            rule: PedestrianMassRule::Auto,
            mass_per_pedestrian_kg: 70.0,
        };
        let at = |mass: f64| {
            let (b, m) = bridge(50.0, 2.0, mass);
            loaded_mode(&b, &m, 0.5, &option).1
        };
        let exactly = at(35_000.0);
        assert_eq!(exactly.pedestrian_modal_mass_kg, 1750.0);
        assert!(!exactly.pedestrian_mass_included, "5 % is not above 5 %");
        assert!(at(34_999.999).pedestrian_mass_included);
        assert!(!at(35_000.001).pedestrian_mass_included);
        // the loaded frequency is reported either way: 2·√(35000/36750) = 1.951800
        assert!((exactly.loaded_frequency_hz - 1.951_800).abs() < 1e-6);
    }

    #[test]
    fn exclude_keeps_the_mode() {
        let (b, m) = bridge(60.0, 2.7, 51_000.0);
        let option = PedestrianMass {
            rule: PedestrianMassRule::Exclude,
            mass_per_pedestrian_kg: 70.0,
        };
        let (used, result) = loaded_mode(&b, &m, 1.5, &option);
        assert_eq!(used, m);
        assert!(!result.pedestrian_mass_included);
    }
}
