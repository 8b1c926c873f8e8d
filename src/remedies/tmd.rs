//! Tuned mass dampers: the request (mass ratio, position, tuning), the
//! classical optimal tunings (Den Hartog 1956 for a harmonic force,
//! Warburton 1982 for a white-noise force, both on an undamped structure),
//! the numerical tuning to the crowd's spectrum, the designed damper's
//! physical parameters, and its equivalent damping ratio.
//!
//! Conventions: the effective mass ratio is μ = m_T·φ(x_T)²/M; the frequency
//! ratio is f_T/f₁ with f₁ the empty mode's frequency; the damper's damping
//! ratio is relative to its own frequency, ζ = c/(2·m_T·ω_T) (relative to the
//! structure's frequency it would be (1 + μ) times smaller at Den Hartog's
//! tuning, for the same dashpot).

use crate::bridge::Mode;
use crate::guidelines::hivoss::classes::ComfortClass;
use crate::numeric::minimise::nelder_mead;
use crate::remedies::two_dof::TwoDof;
use serde::Serialize;
use std::f64::consts::PI;

/// How the damper is tuned.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tuning {
    /// Den Hartog's optimum for a harmonic force.
    DenHartog,
    /// Warburton's optimum for a white-noise force.
    Warburton,
    /// The (f, ζ) minimising the largest M-GESM σ over the input's densities.
    Crowd,
    /// Given by the user.
    Given(TuningPoint),
}

impl Tuning {
    /// The tuning's name in the input and the report.
    pub fn name(&self) -> &'static str {
        match self {
            Tuning::DenHartog => "den_hartog",
            Tuning::Warburton => "warburton",
            Tuning::Crowd => "crowd",
            Tuning::Given(_) => "given",
        }
    }
}

/// A damper's frequency ratio f_T/f₁ and damping ratio ζ (relative to its own frequency).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TuningPoint {
    pub frequency_ratio: f64,
    pub damping_ratio: f64,
}

/// A tuned mass damper requested on a mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DamperRequest {
    /// m_T/M \[-\], M the mode's modal mass.
    pub mass_ratio: f64,
    /// x_T \[m\] from the start of the deck.
    pub position_m: f64,
    pub tuning: Tuning,
}

/// μ = m_T·φ(x_T)²/M \[-\]: the effective mass ratio of a damper of
/// `mass_ratio` m_T/M placed where the mode shape is `shape_at_damper`.
pub fn effective_mass_ratio(mass_ratio: f64, shape_at_damper: f64) -> f64 {
    mass_ratio * shape_at_damper * shape_at_damper
}

/// Den Hartog (1956): f_T/f₁ = 1/(1 + μ), ζ = √(3μ/(8(1 + μ))) for a harmonic
/// force on an undamped structure (the fixed-point tuning; peak
/// amplification √(1 + 2/μ)).
pub fn den_hartog(mass_ratio: f64) -> TuningPoint {
    let mu = mass_ratio;
    TuningPoint {
        frequency_ratio: 1.0 / (1.0 + mu),
        damping_ratio: (3.0 * mu / (8.0 * (1.0 + mu))).sqrt(),
    }
}

/// Warburton (1982): f_T/f₁ = √(1 + μ/2)/(1 + μ),
/// ζ = √(μ(1 + 3μ/4)/(4(1 + μ)(1 + μ/2))), the minimum displacement variance
/// of an undamped structure under a white-noise force.
pub fn warburton(mass_ratio: f64) -> TuningPoint {
    let mu = mass_ratio;
    TuningPoint {
        frequency_ratio: (1.0 + 0.5 * mu).sqrt() / (1.0 + mu),
        damping_ratio: (mu * (1.0 + 0.75 * mu) / (4.0 * (1.0 + mu) * (1.0 + 0.5 * mu))).sqrt(),
    }
}

/// Frequency ratios a tuning may take (0, 2] and damping ratios (0, 1).
pub const MAX_FREQUENCY_RATIO: f64 = 2.0;

/// The tuning minimising `objective` (a response measure of the structure
/// with the damper, e.g. the largest M-GESM σ): a deterministic coarse grid
/// of 13 frequency ratios (0.70-1.30) × 8 damping ratios (0.005-0.5,
/// log-spaced), then Nelder–Mead in (ln r, ln ζ) from the best grid point
/// to 1e-6 in both (relative in r and ζ). Ratios outside (0, 2] × (0, 1) are refused (+∞).
pub fn optimise(mut objective: impl FnMut(TuningPoint) -> f64) -> TuningPoint {
    let mut value = |p: [f64; 2]| {
        let (r, zeta) = (p[0].exp(), p[1].exp());
        if r > MAX_FREQUENCY_RATIO || zeta >= 1.0 {
            return f64::INFINITY;
        }
        objective(TuningPoint {
            frequency_ratio: r,
            damping_ratio: zeta,
        })
    };
    let mut best = ([0.0, (0.05_f64).ln()], f64::INFINITY);
    for i in 0..13 {
        let r = 0.70 + 0.05 * f64::from(i);
        for j in 0..8 {
            let zeta = 0.005 * 100.0_f64.powf(f64::from(j) / 7.0);
            let p = [r.ln(), zeta.ln()];
            let v = value(p);
            if v < best.1 {
                best = (p, v);
            }
        }
    }
    let (p, _) = nelder_mead(&mut value, best.0, [0.02, 0.2], 1e-6, 600);
    TuningPoint {
        frequency_ratio: p[0].exp(),
        damping_ratio: p[1].exp(),
    }
}

/// ξ_eq = 1/(2·M·max|H_a|) \[-\]: the damping ratio of a bare mode of modal
/// mass `modal_mass_kg` whose resonant peak equals the 2-DOF system's
/// largest |H_a| `peak_transfer_m_s2_per_n` (structural damping included).
/// An approximation: the two peaks of the 2-DOF system are replaced by one
/// resonance of the same height.
pub fn equivalent_damping_ratio(modal_mass_kg: f64, peak_transfer_m_s2_per_n: f64) -> f64 {
    1.0 / (2.0 * modal_mass_kg * peak_transfer_m_s2_per_n)
}

/// A damper designed for a mode: its physical mass, place, frequency and
/// damping, which stay fixed whatever the crowd on the deck.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TunedMassDamper {
    /// m_T \[kg\].
    pub mass_kg: f64,
    /// x_T \[m\].
    pub position_m: f64,
    /// φ(x_T) \[-\].
    pub shape_at_damper: f64,
    /// f_T \[Hz\].
    pub frequency_hz: f64,
    /// ζ \[-\].
    pub damping_ratio: f64,
}

impl TunedMassDamper {
    /// The damper of `request` on the empty `mode`, tuned to `tuning`, where
    /// the mode shape is `shape_at_damper`.
    pub fn new(
        mode: &Mode,
        request: &DamperRequest,
        shape_at_damper: f64,
        tuning: TuningPoint,
    ) -> Self {
        TunedMassDamper {
            mass_kg: request.mass_ratio * mode.modal_mass_kg,
            position_m: request.position_m,
            shape_at_damper,
            frequency_hz: tuning.frequency_ratio * mode.frequency_hz,
            damping_ratio: tuning.damping_ratio,
        }
    }

    /// The 2-DOF system of this damper on `mode` (the empty or the loaded
    /// mode: μ and r follow its mass and frequency).
    pub fn on(&self, mode: &Mode) -> TwoDof {
        let mu = self.mass_kg * self.shape_at_damper * self.shape_at_damper / mode.modal_mass_kg;
        TwoDof::new(
            mode,
            mu,
            self.frequency_hz,
            self.damping_ratio,
            self.shape_at_damper,
        )
    }

    /// k_T = m_T·ω_T² \[N/m\].
    pub fn stiffness_n_m(&self) -> f64 {
        let omega = 2.0 * PI * self.frequency_hz;
        self.mass_kg * omega * omega
    }

    /// c_T = 2·ζ·m_T·ω_T \[N·s/m\].
    pub fn dashpot_n_s_m(&self) -> f64 {
        2.0 * self.damping_ratio * self.mass_kg * 2.0 * PI * self.frequency_hz
    }

    /// The report of this damper on the empty `mode`, tuned by `tuning`.
    pub fn report(&self, mode: &Mode, tuning: &Tuning) -> DamperReport {
        let system = self.on(mode);
        let (peak, _) = system.peak_acceleration_transfer();
        DamperReport {
            tuning: tuning.name(),
            mass_kg: self.mass_kg,
            position_m: self.position_m,
            effective_mass_ratio: system.mass_ratio,
            frequency_hz: self.frequency_hz,
            frequency_ratio: system.frequency_ratio,
            damping_ratio: self.damping_ratio,
            stiffness_n_m: self.stiffness_n_m(),
            dashpot_n_s_m: self.dashpot_n_s_m(),
            peak_transfer_m_s2_per_n: peak,
        }
    }
}

/// `modes\[i\].tmd` in the report: the designed damper on the empty mode.
#[derive(Debug, Clone, Serialize)]
pub struct DamperReport {
    /// "den_hartog", "warburton", "crowd" or "given".
    pub tuning: &'static str,
    pub mass_kg: f64,
    pub position_m: f64,
    /// μ = m_T·φ(x_T)²/M.
    pub effective_mass_ratio: f64,
    pub frequency_hz: f64,
    /// f_T/f₁.
    pub frequency_ratio: f64,
    /// ζ = c/(2·m_T·ω_T), relative to the damper's own frequency.
    pub damping_ratio: f64,
    pub stiffness_n_m: f64,
    pub dashpot_n_s_m: f64,
    /// The largest |H_a| over frequency of structure + damper \[(m/s²)/N\].
    pub peak_transfer_m_s2_per_n: f64,
}

/// `results\[j\].gesm.with_tmd`, `results\[j\].mgesm.with_tmd`.
#[derive(Debug, Clone, Serialize)]
pub struct SpectralWithDamper {
    pub sigma_m_s2: f64,
    pub a_max_m_s2: f64,
    pub comfort_class: ComfortClass,
}

/// `results\[j\].hivoss_sdof.with_tmd`.
#[derive(Debug, Clone, Serialize)]
pub struct SdofWithDamper {
    pub a_max_m_s2: f64,
    /// ξ_eq of [`equivalent_damping_ratio`] (structure and damper together).
    pub equivalent_damping_ratio: f64,
    pub comfort_class: ComfortClass,
}

/// `results\[j\].tmd_stroke`: the damper's displacement relative to the deck
/// under the M-GESM force.
#[derive(Debug, Clone, Serialize)]
pub struct Stroke {
    pub rms_m: f64,
    /// rms × the Eq 21 peak factor.
    pub peak_m: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::quadrature;

    #[test]
    fn closed_forms_by_hand() {
        // μ 0.02: Den Hartog 1/1.02 = 0.980392, √(0.06/8.16) = 0.085749;
        // Warburton √1.01/1.02 = 0.985282, √(0.02·1.015/(4·1.02·1.01)) = 0.070187
        let d = den_hartog(0.02);
        assert!((d.frequency_ratio - 0.980_392).abs() < 1e-6);
        assert!((d.damping_ratio - 0.085_749).abs() < 1e-6);
        let w = warburton(0.02);
        assert!((w.frequency_ratio - 0.985_282).abs() < 1e-6);
        assert!((w.damping_ratio - 0.070_187).abs() < 1e-6);
    }

    /// ∫₀^∞ |X/X_st|² dg of an undamped unit structure with the damper: the
    /// displacement variance under a unit white-noise force, up to a constant.
    /// Panels of 0.005 over \[0, 3\] (the peaks are ≥ 0.02 wide) and the tail
    /// through g = 3/t.
    fn white_noise_variance(mu: f64, p: TuningPoint) -> f64 {
        let mode = crate::remedies::two_dof::tests::mode(1.0, 1.0, 0.0);
        let system = TwoDof::new(&mode, mu, p.frequency_ratio, p.damping_ratio, 1.0);
        let body = quadrature::uniform(0.0, 3.0, 600, |g| {
            system.displacement_amplification(g).powi(2)
        });
        let tail = quadrature::uniform(1e-9, 1.0, 20, |t| {
            system.displacement_amplification(3.0 / t).powi(2) * 3.0 / (t * t)
        });
        body + tail
    }

    #[test]
    fn warburton_is_the_numerical_white_noise_optimum() {
        // the minimiser `crowd` uses, on the white-noise displacement
        // variance, finds Warburton's closed form to 3 digits
        for mu in [0.01, 0.02, 0.05] {
            let found = optimise(|p| white_noise_variance(mu, p));
            let closed = warburton(mu);
            assert!(
                (found.frequency_ratio / closed.frequency_ratio - 1.0).abs() < 5e-4,
                "μ {mu}: f {} vs {}",
                found.frequency_ratio,
                closed.frequency_ratio
            );
            assert!(
                (found.damping_ratio / closed.damping_ratio - 1.0).abs() < 5e-4,
                "μ {mu}: ζ {} vs {}",
                found.damping_ratio,
                closed.damping_ratio
            );
        }
    }

    #[test]
    fn physical_parameters_by_hand() {
        // De Gasperi 51 000 kg, 2.17 Hz, μ 0.02 at the antinode, Den Hartog:
        // m_T = 1020 kg, f_T = 2.17/1.02 = 2.127451 Hz, ω_T = 13.367169 rad/s,
        // k_T = 1020·13.367169² = 182 254.8 N/m, c_T = 2·0.085749·1020·13.367169 = 2338.3 N·s/m
        let mode = crate::remedies::two_dof::tests::mode(2.17, 51_000.0, 0.005);
        let request = DamperRequest {
            mass_ratio: 0.02,
            position_m: 30.0,
            tuning: Tuning::DenHartog,
        };
        let damper = TunedMassDamper::new(&mode, &request, 1.0, den_hartog(0.02));
        assert!((damper.mass_kg - 1020.0).abs() < 1e-9);
        assert!((damper.frequency_hz - 2.127_451).abs() < 1e-6);
        assert!((damper.stiffness_n_m() / 182_254.8 - 1.0).abs() < 1e-5);
        assert!((damper.dashpot_n_s_m() / 2338.3 - 1.0).abs() < 1e-4);
        // off the antinode the effective ratio falls with φ²: φ 0.5 → μ 0.005
        assert!((effective_mass_ratio(0.02, 0.5) - 0.005).abs() < 1e-15);
    }
}
