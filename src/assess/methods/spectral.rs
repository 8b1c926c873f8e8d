//! What GESM and M-GESM share: the response σ of Eq 19 under a modal force
//! psd, the Eq 20-21 peak factor, the response through the damper's exact
//! 2-DOF transfer function, and the peak factor's warning.

use crate::assess::method::MethodInput;
use crate::guidelines::hivoss::classes::ComfortClass;
use crate::remedies::damper::DamperOnMode;
use crate::remedies::tmd::SpectralWithDamper;
use crate::report::Warning;
use crate::spectral::{peak, response, ModalForceSpectrum};

/// σ of Eq 19 \[m/s²\] under `force` with the mode's damping ratio `xi`.
pub fn sigma_m_s2(at: &MethodInput, force: &ModalForceSpectrum, xi: f64) -> f64 {
    response::acceleration_variance_m2_s4(&at.damped(xi), force).sqrt()
}

/// g·σ of Eq 19-21 \[m/s²\] under `force` with the mode's damping ratio `xi`.
pub fn a_max_m_s2(at: &MethodInput, force: &ModalForceSpectrum, xi: f64) -> f64 {
    sigma_m_s2(at, force, xi) * peak_factor(at)
}

/// The Eq 21 peak factor g at the mode's frequency over the load's T.
pub fn peak_factor(at: &MethodInput) -> f64 {
    peak::davenport_peak_factor(at.mode.frequency_hz, at.load.observation_time_s).0
}

/// σ and g·σ through the damper's 2-DOF transfer function under `force`.
pub fn with_damper(
    at: &MethodInput,
    force: &ModalForceSpectrum,
    damper: &DamperOnMode,
) -> SpectralWithDamper {
    let sigma = damper.system.acceleration_variance_m2_s4(force).sqrt();
    let a = peak_factor(at) * sigma;
    SpectralWithDamper {
        sigma_m_s2: sigma,
        a_max_m_s2: a,
        comfort_class: ComfortClass::of_acceleration(a),
    }
}

/// The warning when 2νT is too small for Davenport's formula.
pub fn peak_factor_warnings(at: &MethodInput, mode_index: usize) -> Vec<Warning> {
    let f = at.mode.frequency_hz;
    let t = at.load.observation_time_s;
    let (_, clamped) = peak::davenport_peak_factor(f, t);
    if !clamped {
        return Vec::new();
    }
    vec![Warning::of_mode(
        "peak_factor_clamped",
        mode_index,
        format!(
            "Peak factor (Eq 21): 2νT = {:.3} is too small for Davenport's formula; g held at its value for 2 ln 2νT = 1",
            2.0 * f * t
        ),
    )]
}
