//! Histograms of step frequencies with a Gaussian fit (paper Section 3.2,
//! Figure 3): fixed bins, running sums for the moment (maximum-likelihood)
//! fit, mergeable across Monte Carlo runs.

use serde::{Deserialize, Serialize};

/// A fixed-bin histogram with the sums of a Gaussian moment fit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Histogram {
    pub lower: f64,
    pub bin_width: f64,
    pub counts: Vec<u64>,
    /// Values below `lower` or at/above the last bin's upper edge (still in the fit).
    pub outside: u64,
    pub count: u64,
    pub sum: f64,
    pub sum_squares: f64,
}

/// A Gaussian fitted by moments: mean and (population) standard deviation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussianFit {
    pub mean: f64,
    pub std: f64,
}

impl Histogram {
    /// `bins` bins of `bin_width` from `lower` (bins ≥ 1, bin_width > 0).
    pub fn new(lower: f64, bin_width: f64, bins: usize) -> Self {
        Histogram {
            lower,
            bin_width,
            counts: vec![0; bins.max(1)],
            outside: 0,
            count: 0,
            sum: 0.0,
            sum_squares: 0.0,
        }
    }

    #[inline]
    pub fn add(&mut self, x: f64) {
        self.count += 1;
        self.sum += x;
        self.sum_squares += x * x;
        let position = (x - self.lower) / self.bin_width;
        if position >= 0.0 && position < self.counts.len() as f64 {
            self.counts[position as usize] += 1;
        } else {
            self.outside += 1;
        }
    }

    /// Adds `other`'s counts and sums (same bins, else only the sums merge and
    /// its binned counts count as outside).
    pub fn merge(&mut self, other: &Histogram) {
        if self.lower == other.lower
            && self.bin_width == other.bin_width
            && self.counts.len() == other.counts.len()
        {
            self.counts
                .iter_mut()
                .zip(&other.counts)
                .for_each(|(a, b)| *a += b);
            self.outside += other.outside;
        } else {
            self.outside += other.count;
        }
        self.count += other.count;
        self.sum += other.sum;
        self.sum_squares += other.sum_squares;
    }

    /// Moment fit (the Gaussian maximum-likelihood estimate), None if empty.
    pub fn gaussian_fit(&self) -> Option<GaussianFit> {
        if self.count == 0 {
            return None;
        }
        let n = self.count as f64;
        let mean = self.sum / n;
        let variance = (self.sum_squares / n - mean * mean).max(0.0);
        Some(GaussianFit {
            mean,
            std: variance.sqrt(),
        })
    }

    /// Centre of bin `i`.
    pub fn bin_centre(&self, i: usize) -> f64 {
        self.lower + (i as f64 + 0.5) * self.bin_width
    }

    /// Empirical density of bin `i` [1/unit]: count / (total · width).
    pub fn density(&self, i: usize) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            self.counts[i] as f64 / (self.count as f64 * self.bin_width)
        }
    }

    /// Indices of the first and last non-empty bins.
    pub fn occupied_range(&self) -> Option<(usize, usize)> {
        let first = self.counts.iter().position(|&c| c > 0)?;
        let last = self.counts.iter().rposition(|&c| c > 0)?;
        Some((first, last))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_counted() {
        // 1.0, 1.2, 1.2, 1.6 in bins of 0.25 from 1.0: [1.0,1.25) holds 3, [1.5,1.75) 1.
        // mean 1.25; squares 1, 1.44, 1.44, 2.56 → mean 1.61; var 1.61 − 1.5625 = 0.0475.
        let mut h = Histogram::new(1.0, 0.25, 4);
        for x in [1.0, 1.2, 1.2, 1.6] {
            h.add(x);
        }
        assert_eq!(h.counts, vec![3, 0, 1, 0]);
        let fit = h.gaussian_fit().unwrap();
        assert!((fit.mean - 1.25).abs() < 1e-12);
        assert!((fit.std - 0.0475_f64.sqrt()).abs() < 1e-12);
        assert!((h.density(0) - 3.0).abs() < 1e-12); // 3 / (4 · 0.25)
        assert_eq!(h.occupied_range(), Some((0, 2)));
        let mut merged = Histogram::new(1.0, 0.25, 4);
        merged.add(5.0);
        merged.merge(&h);
        assert_eq!((merged.count, merged.outside), (5, 1));
    }
}
