//! A mode's tuned mass damper as the assessment designs it, once per mode
//! per request: the device tuned as asked (Den Hartog's or Warburton's
//! optimum for the empty mode's μ, the crowd's, or as given) and its report
//! on the empty mode; and the damper on the mode a method uses at one
//! density ([`DamperOnMode`]).

use super::tmd::{self, DamperReport, DamperRequest, TunedMassDamper, Tuning};
use super::two_dof::TwoDof;
use crate::bridge::Mode;
use crate::spectral::ModalForceSpectrum;

/// A mode's damper: the device and its report on the empty mode.
#[derive(Debug, Clone)]
pub struct Damper {
    pub device: TunedMassDamper,
    pub report: DamperReport,
}

/// The damper of `request` on the empty `mode` of a deck `length_m` long,
/// tuned as asked. The crowd's tuning makes the largest M-GESM σ over
/// `crowd` (each density's mode as the methods use it, with its M-GESM modal
/// force psd) smallest.
pub fn design(
    mode: &Mode,
    request: &DamperRequest,
    length_m: f64,
    crowd: &[(Mode, &ModalForceSpectrum)],
) -> Damper {
    let shape_at = mode.shape.value(request.position_m, length_m);
    let mu = tmd::effective_mass_ratio(request.mass_ratio, shape_at);
    let tuning = match request.tuning {
        Tuning::DenHartog => tmd::den_hartog(mu),
        Tuning::Warburton => tmd::warburton(mu),
        Tuning::Given(point) => point,
        Tuning::Crowd => tmd::optimise(|point| {
            let device = TunedMassDamper::new(mode, request, shape_at, point);
            crowd
                .iter()
                .map(|(used, force)| device.on(used).acceleration_variance_m2_s4(force))
                .fold(0.0, f64::max)
        }),
    };
    let device = TunedMassDamper::new(mode, request, shape_at, tuning);
    Damper {
        report: device.report(mode, &request.tuning),
        device,
    }
}

/// A damper on the mode a method uses at one density: the 2-DOF system of
/// structure and damper, and its equivalent damping ratio
/// ξ_eq = 1/(2·M·max|H_a|) ([`tmd::equivalent_damping_ratio`]).
#[derive(Debug, Clone, Copy)]
pub struct DamperOnMode {
    pub system: TwoDof,
    pub equivalent_damping_ratio: f64,
}

impl DamperOnMode {
    /// `damper` on `mode` (empty or loaded: μ and r follow its mass and frequency).
    pub fn new(damper: &Damper, mode: &Mode) -> Self {
        let system = damper.device.on(mode);
        let (peak_transfer, _) = system.peak_acceleration_transfer();
        DamperOnMode {
            system,
            equivalent_damping_ratio: tmd::equivalent_damping_ratio(
                mode.modal_mass_kg,
                peak_transfer,
            ),
        }
    }
}
