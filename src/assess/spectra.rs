//! The one-sided spectra of a vertical mode (`--spectra`): for each density
//! the step pdf, the modal force psd and the acceleration psd of GESM and
//! M-GESM on one grid, with the acceleration psd through the damper's 2-DOF
//! transfer function beside the bare one when the mode has a damper.

use super::LoadModel;
use crate::bridge::Mode;
use crate::remedies::pedestrian_mass::PedestrianMassResult;
use crate::remedies::Damper;
use crate::report::{DensitySpectra, MethodSpectra, ModeSpectra};
use crate::spectral::{response, GaussianStepPdf, ModalForceSpectrum};

/// The step pdfs' reach: five standard deviations either side of the mean.
const PDF_REACH_STD: f64 = 5.0;

/// The spectra of every density (`loads`, each with the mode the methods
/// use there, `used`) on a grid around the empty `mode`'s resonance.
pub fn mode_spectra(
    mode: &Mode,
    loads: &[LoadModel],
    used: &[(Mode, Option<PedestrianMassResult>)],
    damper: Option<&Damper>,
) -> ModeSpectra {
    let reach = |p: &GaussianStepPdf| {
        (
            p.mean_hz - PDF_REACH_STD * p.std_hz,
            p.mean_hz + PDF_REACH_STD * p.std_hz,
        )
    };
    let (lowest, highest) = loads.iter().fold((f64::MAX, 0.0_f64), |(lo, hi), l| {
        let (g_lo, g_hi) = reach(&l.gesm.step_pdf);
        let (m_lo, m_hi) = reach(&l.mgesm.step_pdf);
        (lo.min(g_lo).min(m_lo), hi.max(g_hi).max(m_hi))
    });
    let grid = response::plot_grid_hz(mode, lowest, highest);
    ModeSpectra {
        densities: loads
            .iter()
            .zip(used)
            .map(|(load, (mode, _))| density_spectra(load, mode, damper, &grid))
            .collect(),
        frequency_hz: grid,
    }
}

/// One density's spectra on `grid_hz` for `mode` (as the methods use it).
fn density_spectra(
    load: &LoadModel,
    mode: &Mode,
    damper: Option<&Damper>,
    grid_hz: &[f64],
) -> DensitySpectra {
    let system = damper.map(|d| d.device.on(mode));
    let method = |force: &ModalForceSpectrum| MethodSpectra {
        step_pdf_per_hz: grid_hz
            .iter()
            .map(|&n| force.step_pdf.density_per_hz(n))
            .collect(),
        modal_force_psd_n2_per_hz: grid_hz.iter().map(|&n| force.psd_n2_per_hz(n)).collect(),
        acceleration_psd_m2_s4_per_hz: grid_hz
            .iter()
            .map(|&n| response::acceleration_psd(mode, force, n))
            .collect(),
        acceleration_psd_with_tmd_m2_s4_per_hz: system.map(|s| {
            grid_hz
                .iter()
                .map(|&n| s.acceleration_transfer(n).norm_sqr() * force.psd_n2_per_hz(n))
                .collect()
        }),
    };
    DensitySpectra {
        density_ped_m2: load.load.density_ped_m2,
        gesm: method(&load.gesm),
        mgesm: method(&load.mgesm),
    }
}
