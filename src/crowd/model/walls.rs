//! The walls' effect at a distance: the exponential decays from the two walls
//! of a point on the walkway, and the wall slowdown of the desired speed.

use crate::numeric::portable_exp;
use crate::numeric::select::smaller;

/// The decays e^{−a/ℓ} and e^{−(S−a)/ℓ} from the two walls of a point a
/// from one of them, S the span between the two reference lines [-]: one
/// exponential per call, as the second is e^{−S/ℓ} / e^{−a/ℓ}; taken from
/// the nearer wall, whose decay is at least e^{−S/2ℓ}, and 0 for the far wall
/// where that underflows.
#[derive(Debug, Clone, Copy)]
pub struct TwoWallDecay {
    per_range_m: f64,
    span_m: f64,
    across: f64,
}

impl TwoWallDecay {
    /// The decays of range ℓ = `range_m` \[m\] across a span S = `span_m` \[m\].
    pub fn new(range_m: f64, span_m: f64) -> Self {
        TwoWallDecay {
            per_range_m: 1.0 / range_m,
            span_m,
            across: portable_exp::exp(-span_m / range_m),
        }
    }

    /// (e^{−a/ℓ}, e^{−(S−a)/ℓ}) for 0 ≤ a ≤ S.
    #[inline]
    pub fn at(&self, a_m: f64) -> (f64, f64) {
        let other_m = self.span_m - a_m;
        let near = portable_exp::exp(-smaller(a_m, other_m) * self.per_range_m);
        let far = if near > 0.0 { self.across / near } else { 0.0 };
        if a_m <= other_m {
            (near, far)
        } else {
            (far, near)
        }
    }
}

/// Factor on the desired speed of a walker whose disc has the wall decays
/// e^{−c₁/ℓ}, e^{−c₂/ℓ} (c the clearances to the two walls):
/// 1 − κ (e^{−c₁/ℓ} + e^{−c₂/ℓ}) [-] (paper §3.2: slower walking in a narrow
/// corridor than in the wide spaces of the fundamental diagrams; κ and ℓ
/// calibrated against Table 4).
#[inline]
pub fn wall_factor(kappa: f64, decays: (f64, f64)) -> f64 {
    1.0 - kappa * (decays.0 + decays.1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The two wall decays from one exponential agree with two direct ones
    /// (libm) across the walkway, and the far wall's is 0, not NaN, where
    /// e^{−S/ℓ} underflows (a 100-m span at ℓ 0.05 m: e^{−2000}).
    #[test]
    fn two_wall_decays_match_two_exponentials() {
        for (range_m, span_m) in [(0.2, 2.7), (0.5, 1.14), (0.5, 4.14), (0.05, 1.5)] {
            let decay = TwoWallDecay::new(range_m, span_m);
            for i in 0..=100 {
                let a = span_m * i as f64 / 100.0;
                let (left, right) = decay.at(a);
                let (want_left, want_right) =
                    ((-a / range_m).exp(), (-(span_m - a) / range_m).exp());
                assert!((left - want_left).abs() <= 1e-14 * want_left, "{a}: {left}");
                assert!(
                    (right - want_right).abs() <= 1e-14 * want_right,
                    "{a}: {right}"
                );
            }
        }
        let wide = TwoWallDecay::new(0.05, 100.0);
        let (left, right) = wide.at(0.1);
        assert!((left - (-2.0f64).exp()).abs() < 1e-15 && right == 0.0);
        assert_eq!(wide.at(50.0), (0.0, 0.0));
        // 100 − 99.9 = 0.1 to within 1.5e-14
        let (left, right) = wide.at(99.9);
        assert!(left == 0.0 && (right - (-2.0f64).exp()).abs() < 1e-13);
    }
}
