//! Trailing moving average of a uniformly sampled signal.

/// Trailing moving average over `window` samples: output k is the mean of
/// input k+1−window ..= k (fewer at the start, where the window is not yet
/// full). `window` = 0 is treated as 1. Written into `out` (cleared first) so
/// callers can reuse the buffer.
pub fn trailing_into(input: &[f64], window: usize, out: &mut Vec<f64>) {
    let window = window.max(1);
    out.clear();
    out.reserve(input.len());
    let mut sum = 0.0;
    for (k, &x) in input.iter().enumerate() {
        sum += x;
        if k >= window {
            sum -= input[k - window];
        }
        out.push(sum / (k + 1).min(window) as f64);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramp_average() {
        // window 3 over 0,1,2,3,4: 0, 0.5, 1, 2, 3
        let mut out = Vec::new();
        trailing_into(&[0.0, 1.0, 2.0, 3.0, 4.0], 3, &mut out);
        assert_eq!(out, vec![0.0, 0.5, 1.0, 2.0, 3.0]);
    }

    #[test]
    fn constant_is_unchanged() {
        let mut out = Vec::new();
        trailing_into(&[1.3; 40], 25, &mut out);
        assert!(out.iter().all(|&v| (v - 1.3).abs() < 1e-12));
    }
}
