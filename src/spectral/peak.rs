//! Expected peak of a stationary Gaussian response (Davenport 1964): Eq 20-21.

/// Eq 21 peak factor g = √(2 ln 2νT) + 0.5772/√(2 ln 2νT), with ν ≈ n_j \[Hz\] and
/// T = N L / v_m \[s\]. Davenport's formula needs 2 ln 2νT ≥ 1; below that (tiny
/// spans or very low frequencies) it is held at 1 and `clamped` is true.
pub fn davenport_peak_factor(upcrossing_rate_hz: f64, duration_s: f64) -> (f64, bool) {
    let x = 2.0 * (2.0 * upcrossing_rate_hz * duration_s).ln();
    let clamped = x.is_nan() || x < 1.0;
    let x = if clamped { 1.0 } else { x };
    let root = x.sqrt();
    (root + 0.5772 / root, clamped)
}

/// T of Eq 21: the time N crossings of the span take at the mean speed \[s\].
pub fn observation_time_s(crossings: f64, length_m: f64, mean_speed_m_s: f64) -> f64 {
    crossings * length_m / mean_speed_m_s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn de_gasperi_at_low_density() {
        // T = 10·60/1.336738 = 448.855 s; 2νT = 2·2.17·448.855 = 1948.03; ln = 7.57456;
        // √(15.1491) = 3.89218; g = 3.89218 + 0.5772/3.89218 = 4.04048
        let t = observation_time_s(10.0, 60.0, 1.336738);
        let (g, clamped) = davenport_peak_factor(2.17, t);
        assert!(!clamped);
        assert!((g - 4.04048).abs() < 1e-4);
    }

    #[test]
    fn clamps_below_validity() {
        let (g, clamped) = davenport_peak_factor(0.1, 1.0);
        assert!(clamped);
        assert!((g - 1.5772).abs() < 1e-12);
    }
}
