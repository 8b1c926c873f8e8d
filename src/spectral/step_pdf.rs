//! The probability density p_N(n) of pedestrian step frequency used by both
//! spectral models (Gaussian, as in Eq 9 and 15).

use std::f64::consts::PI;

/// A Gaussian step-frequency pdf with mean `mean_hz` and standard deviation `std_hz`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussianStepPdf {
    pub mean_hz: f64,
    pub std_hz: f64,
}

impl GaussianStepPdf {
    /// p_N(n) [1/Hz].
    #[inline]
    pub fn density_per_hz(&self, frequency_hz: f64) -> f64 {
        let z = (frequency_hz - self.mean_hz) / self.std_hz;
        (-0.5 * z * z).exp() / (self.std_hz * (2.0 * PI).sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peak_value() {
        // 1/(σ√(2π)) with σ = 0.1: 3.989423
        let pdf = GaussianStepPdf {
            mean_hz: 1.8,
            std_hz: 0.1,
        };
        assert!((pdf.density_per_hz(1.8) - 3.989_422_804).abs() < 1e-8);
    }
}
