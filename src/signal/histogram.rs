//! Histograms of step frequencies with a Gaussian fit (paper Section 3.2,
//! Figure 3): fixed bins, running sums for the moment (maximum-likelihood)
//! fit, mergeable across Monte Carlo runs. The named bin sets
//! ([`BinSet::STEP_FREQUENCY_RESPONSE`], [`BinSet::STEP_FREQUENCY_TABLE4`])
//! are the two the project uses; each says what happens to a value outside.

use serde::{Deserialize, Serialize};

/// What a histogram does with a value outside its bins (the value is in the
/// moment fit either way).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutOfRange {
    /// Counted in [`Histogram::outside`], in no bin.
    #[default]
    CountOutside,
    /// Counted in the first or last bin.
    ClampToEndBins,
}

impl OutOfRange {
    fn is_count_outside(&self) -> bool {
        *self == OutOfRange::CountOutside
    }
}

/// A histogram's bins: lower edge, width, count and the out-of-range rule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BinSet {
    pub lower: f64,
    pub bin_width: f64,
    pub bins: usize,
    pub out_of_range: OutOfRange,
}

impl BinSet {
    /// Step frequencies of the time-domain engine's walkers on the deck:
    /// 0.01 Hz from 0.5 to 3.5 Hz, values outside counted apart.
    pub const STEP_FREQUENCY_RESPONSE: BinSet = BinSet {
        lower: 0.5,
        bin_width: 0.01,
        bins: 300,
        out_of_range: OutOfRange::CountOutside,
    };
    /// Step frequencies of the crowd study (Table 4, Figure 3): 0.01 Hz from
    /// 0.8 to 2.6 Hz, values outside in the end bins.
    pub const STEP_FREQUENCY_TABLE4: BinSet = BinSet {
        lower: 0.8,
        bin_width: 0.01,
        bins: 180,
        out_of_range: OutOfRange::ClampToEndBins,
    };
}

/// A fixed-bin histogram with the sums of a Gaussian moment fit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Histogram {
    pub lower: f64,
    pub bin_width: f64,
    pub counts: Vec<u64>,
    /// Values below `lower` or at/above the last bin's upper edge that no bin
    /// holds (still in the fit).
    pub outside: u64,
    pub count: u64,
    pub sum: f64,
    pub sum_squares: f64,
    /// The rule for values outside the bins (absent in JSON: counted outside).
    #[serde(default, skip_serializing_if = "OutOfRange::is_count_outside")]
    pub out_of_range: OutOfRange,
}

/// A Gaussian fitted by moments: mean and (population) standard deviation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussianFit {
    pub mean: f64,
    pub std: f64,
}

impl Histogram {
    /// `bins` bins of `bin_width` from `lower` (bins ≥ 1, bin_width > 0),
    /// values outside counted apart.
    pub fn new(lower: f64, bin_width: f64, bins: usize) -> Self {
        Histogram {
            lower,
            bin_width,
            counts: vec![0; bins.max(1)],
            outside: 0,
            count: 0,
            sum: 0.0,
            sum_squares: 0.0,
            out_of_range: OutOfRange::CountOutside,
        }
    }

    /// An empty histogram over a named bin set.
    pub fn with_bins(bins: BinSet) -> Self {
        Histogram {
            out_of_range: bins.out_of_range,
            ..Histogram::new(bins.lower, bins.bin_width, bins.bins)
        }
    }

    /// Adds one value to the sums and to its bin (or per [`OutOfRange`]).
    #[inline]
    pub fn add(&mut self, x: f64) {
        self.count += 1;
        self.sum += x;
        self.sum_squares += x * x;
        let position = (x - self.lower) / self.bin_width;
        let bins = self.counts.len();
        if position >= 0.0 && position < bins as f64 {
            self.counts[position as usize] += 1;
        } else if self.out_of_range == OutOfRange::ClampToEndBins && !position.is_nan() {
            let end = if position < 0.0 { 0 } else { bins - 1 };
            self.counts[end] += 1;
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

    /// Mean of every value added (0 when empty).
    pub fn mean(&self) -> f64 {
        self.gaussian_fit().map_or(0.0, |fit| fit.mean)
    }

    /// Population standard deviation of every value added (0 when empty).
    pub fn std(&self) -> f64 {
        self.gaussian_fit().map_or(0.0, |fit| fit.std)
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

    #[test]
    fn clamping_bins_hold_every_value() {
        // the Table 4 set: bins of 0.01 Hz from 0.8 Hz, 180 of them (to 2.6 Hz)
        let mut h = Histogram::with_bins(BinSet::STEP_FREQUENCY_TABLE4);
        for x in [0.5, 0.805, 2.595, 3.0] {
            h.add(x);
        }
        assert_eq!((h.counts[0], h.counts[179], h.outside), (2, 2, 0));
        let mut apart = Histogram::with_bins(BinSet::STEP_FREQUENCY_RESPONSE);
        apart.add(0.4);
        apart.add(3.5); // the upper edge of the last bin is outside
        assert_eq!((apart.outside, apart.counts.iter().sum::<u64>()), (2, 0));
    }

    #[test]
    fn default_rule_is_absent_from_json() {
        let h = Histogram::new(0.5, 0.01, 3);
        let json = serde_json::to_string(&h).unwrap();
        assert!(!json.contains("out_of_range"));
        let back: Histogram = serde_json::from_str(&json).unwrap();
        assert_eq!(back, h);
        let clamped = Histogram::with_bins(BinSet::STEP_FREQUENCY_TABLE4);
        let json = serde_json::to_string(&clamped).unwrap();
        assert!(json.contains(r#""out_of_range":"clamp_to_end_bins""#));
    }
}
