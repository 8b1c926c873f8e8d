//! The paper's Modified GESM (Section 3.3): Eq 15 with a Gaussian step-frequency
//! pdf whose mean and standard deviation come from the crowd simulations of
//! Table 4, by density ρ and deck width B.

use crate::numeric::interpolate::{bracket, mix};
use crate::spectral::GaussianStepPdf;

/// Densities of Table 4 [ped/m²].
pub const TABLE4_DENSITIES: [f64; 4] = [0.3, 0.7, 1.1, 1.5];
/// Widths of Table 4 \[m\].
pub const TABLE4_WIDTHS: [f64; 3] = [1.5, 2.7, 4.5];
/// Table 4, mean step frequency n_m \[Hz\]: rows by width, columns by density.
pub const TABLE4_MEAN_HZ: [[f64; 4]; 3] = [
    [1.6509, 1.5920, 1.5425, 1.4631],
    [1.7894, 1.6732, 1.5822, 1.4831],
    [1.8166, 1.7027, 1.5789, 1.4455],
];
/// Table 4, standard deviation of step frequency n_std \[Hz\].
pub const TABLE4_STD_HZ: [[f64; 4]; 3] = [
    [0.0931, 0.0697, 0.0518, 0.0382],
    [0.1042, 0.0949, 0.0704, 0.0462],
    [0.1133, 0.1005, 0.0966, 0.0892],
];

/// The M-GESM step-frequency pdf at (ρ, B), and warnings when the point lies
/// outside Table 4 and was clamped to its edge.
pub fn step_pdf(density_ped_m2: f64, width_m: f64) -> (GaussianStepPdf, Vec<String>) {
    let by_density = bracket(&TABLE4_DENSITIES, density_ped_m2);
    let by_width = bracket(&TABLE4_WIDTHS, width_m);
    let bilinear = |table: &[[f64; 4]; 3]| {
        let rows: Vec<f64> = table.iter().map(|row| mix(row, by_density)).collect();
        mix(&rows, by_width)
    };
    let mut warnings = Vec::new();
    if by_density.clamped {
        warnings.push(format!(
            "M-GESM: density {density_ped_m2} ped/m² is outside Table 4 (0.3-1.5); \
             step-frequency statistics clamped to the nearest edge"
        ));
    }
    if by_width.clamped {
        warnings.push(format!(
            "M-GESM: width {width_m} m is outside Table 4 (1.5-4.5 m); \
             step-frequency statistics clamped to the nearest edge"
        ));
    }
    let pdf = GaussianStepPdf {
        mean_hz: bilinear(&TABLE4_MEAN_HZ),
        std_hz: bilinear(&TABLE4_STD_HZ),
    };
    (pdf, warnings)
}

/// Eq 15 generalised to any mode shape: the constant multiplying p_N(n) in
/// S_F(n) = (αG)² Np ½⟨φ²⟩ p_N(n) \[N²\]; ½⟨φ²⟩ = ¼ for a sine mode.
pub fn modal_force_psd_scale_n2(
    force_amplitude_n: f64,
    pedestrians: f64,
    mean_square_shape: f64,
) -> f64 {
    force_amplitude_n * force_amplitude_n * pedestrians * 0.5 * mean_square_shape
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_cells_are_exact() {
        let (pdf, warnings) = step_pdf(1.1, 2.7);
        assert_eq!(pdf.mean_hz, 1.5822);
        assert_eq!(pdf.std_hz, 0.0704);
        assert!(warnings.is_empty());
    }

    #[test]
    fn bilinear_between_cells() {
        // ρ = 0.5 midway 0.3-0.7, B = 2.1 midway 1.5-2.7:
        // mean = ¼(1.6509 + 1.5920 + 1.7894 + 1.6732) = 1.676375
        let (pdf, warnings) = step_pdf(0.5, 2.1);
        assert!((pdf.mean_hz - 1.676375).abs() < 1e-12);
        assert!(warnings.is_empty());
    }

    #[test]
    fn clamps_with_warning() {
        let (pdf, warnings) = step_pdf(2.0, 6.0);
        assert_eq!(pdf.mean_hz, 1.4455);
        assert_eq!(warnings.len(), 2);
    }

    #[test]
    fn sine_mode_scale_is_a_quarter() {
        // (280)²·48.6/4 = 952 560 N²
        assert!((modal_force_psd_scale_n2(280.0, 48.6, 0.5) - 952_560.0).abs() < 1e-6);
    }
}
