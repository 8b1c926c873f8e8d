//! Statistics over Monte Carlo runs: mean, sample standard deviation, the
//! standard error of the mean, percentiles, and the peak of a time history.

/// Mean of `values` (0 for none).
pub fn mean(values: &[f64]) -> f64 {
    if values.is_empty() {
        0.0
    } else {
        values.iter().sum::<f64>() / values.len() as f64
    }
}

/// Sample standard deviation (n − 1 in the denominator; 0 for fewer than two).
pub fn sample_std(values: &[f64]) -> f64 {
    if values.len() < 2 {
        return 0.0;
    }
    let m = mean(values);
    let ss: f64 = values.iter().map(|v| (v - m) * (v - m)).sum();
    (ss / (values.len() - 1) as f64).sqrt()
}

/// Standard error of the mean: s / √n.
pub fn standard_error(values: &[f64]) -> f64 {
    if values.is_empty() {
        0.0
    } else {
        sample_std(values) / (values.len() as f64).sqrt()
    }
}

/// Percentile `p` ∈ [0, 100] with linear interpolation between order
/// statistics (position p/100·(n − 1), as numpy's default); 0 for none.
pub fn percentile(values: &[f64], p: f64) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let position = (p.clamp(0.0, 100.0) / 100.0) * (sorted.len() - 1) as f64;
    let lower = position.floor() as usize;
    let upper = (lower + 1).min(sorted.len() - 1);
    let t = position - lower as f64;
    sorted[lower] * (1.0 - t) + sorted[upper] * t
}

/// Peak of a time history: max |x| (0 for none).
pub fn max_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// Mean square about the mean (population variance; 0 for none).
pub fn variance(values: &[f64]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    let m = mean(values);
    values.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / values.len() as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_values() {
        let v = [2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0];
        assert_eq!(mean(&v), 5.0);
        assert_eq!(variance(&v), 4.0); // the textbook population example
        assert!((sample_std(&v) - (32.0_f64 / 7.0).sqrt()).abs() < 1e-12);
        assert!((standard_error(&v) - (32.0_f64 / 7.0 / 8.0).sqrt()).abs() < 1e-12);
        // position 0.95·7 = 6.65 → 7 + 0.65·(9 − 7) = 8.3
        assert!((percentile(&v, 95.0) - 8.3).abs() < 1e-12);
        assert_eq!(percentile(&v, 0.0), 2.0);
        assert_eq!(max_abs(&[1.0, -3.0, 2.0]), 3.0);
    }
}
