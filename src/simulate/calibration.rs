//! The calibrated M-GESM of a simulated density (see
//! [`crate::spectral::calibrated`]): the M-GESM of Eq 15, 19-21 evaluated with
//! the simulation's own step frequencies — their Gaussian fit, and their
//! histogram — for comparison with the Table 4 M-GESM and the simulated
//! response.

use crate::bridge::Mode;
use crate::signal::histogram::Histogram;
use crate::spectral::calibrated::{
    gaussian_acceleration_variance_m2_s4, histogram_acceleration_variance_m2_s4, HistogramStepPdf,
};
use crate::spectral::GaussianStepPdf;
use serde::Serialize;

/// M-GESM with the simulated Gaussian fit (mean, std) as p_N.
#[derive(Debug, Clone, Serialize)]
pub struct CalibratedGaussian {
    pub mean_step_hz: f64,
    pub std_step_hz: f64,
    /// Eq 19 [m/s²].
    pub sigma_m_s2: f64,
    /// Eq 20-21 with the M-GESM peak factor [m/s²].
    pub a_max_m_s2: f64,
}

/// M-GESM with the simulated histogram (0.01-Hz bins) as p_N.
#[derive(Debug, Clone, Serialize)]
pub struct CalibratedHistogram {
    /// Eq 19 [m/s²].
    pub sigma_m_s2: f64,
    /// Eq 20-21 with the M-GESM peak factor [m/s²].
    pub a_max_m_s2: f64,
}

/// Both calibrated variants for one mode and density.
#[derive(Debug, Clone, Serialize)]
pub struct CalibratedMgesm {
    pub gaussian: CalibratedGaussian,
    pub histogram: CalibratedHistogram,
}

/// The histogram's bins as a pdf [1/Hz] (mass outside the bins, normally
/// none between 0.5 and 3.5 Hz, is left out).
pub fn histogram_pdf(histogram: &Histogram) -> HistogramStepPdf {
    HistogramStepPdf {
        lower_hz: histogram.lower,
        bin_width_hz: histogram.bin_width,
        density_per_hz: (0..histogram.counts.len())
            .map(|i| histogram.density(i))
            .collect(),
    }
}

/// The calibrated M-GESM of `mode` for the force scale (αG)² Np ½⟨φ²⟩
/// `scale_n2` \[N²\] and the M-GESM peak factor `peak_factor`, from the
/// simulated step frequencies `histogram` (None when it is empty).
pub fn calibrated_mgesm(
    mode: &Mode,
    scale_n2: f64,
    peak_factor: f64,
    histogram: &Histogram,
) -> Option<CalibratedMgesm> {
    let fit = histogram.gaussian_fit()?;
    let pdf = GaussianStepPdf {
        mean_hz: fit.mean,
        std_hz: fit.std,
    };
    let gaussian_sigma = gaussian_acceleration_variance_m2_s4(mode, scale_n2, pdf).sqrt();
    let histogram_sigma =
        histogram_acceleration_variance_m2_s4(mode, scale_n2, &histogram_pdf(histogram)).sqrt();
    Some(CalibratedMgesm {
        gaussian: CalibratedGaussian {
            mean_step_hz: fit.mean,
            std_step_hz: fit.std,
            sigma_m_s2: gaussian_sigma,
            a_max_m_s2: peak_factor * gaussian_sigma,
        },
        histogram: CalibratedHistogram {
            sigma_m_s2: histogram_sigma,
            a_max_m_s2: peak_factor * histogram_sigma,
        },
    })
}
