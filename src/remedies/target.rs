//! The acceleration a remedy is designed for: a HiVOSS comfort class's upper
//! limit (CL1 0.5, CL2 1.0, CL3 2.5 m/s²) or a limit given in m/s² (EN 1990
//! A2 recommends 0.7 m/s² for vertical vibration).

use crate::guidelines::classes::{ComfortClass, COMFORT_LIMITS_M_S2};
use serde::Serialize;

/// A peak-acceleration limit \[m/s²\], and the comfort class it came from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Target {
    pub a_limit_m_s2: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub comfort_class: Option<ComfortClass>,
}

impl Target {
    /// The upper limit of `class` \[m/s²\]; `None` for CL4, which has none.
    pub fn of_comfort_class(class: ComfortClass) -> Option<Target> {
        let limit = match class {
            ComfortClass::CL1 => COMFORT_LIMITS_M_S2[0],
            ComfortClass::CL2 => COMFORT_LIMITS_M_S2[1],
            ComfortClass::CL3 => COMFORT_LIMITS_M_S2[2],
            ComfortClass::CL4 => return None,
        };
        Some(Target {
            a_limit_m_s2: limit,
            comfort_class: Some(class),
        })
    }

    /// A limit given in m/s².
    pub fn of_limit(a_limit_m_s2: f64) -> Target {
        Target {
            a_limit_m_s2,
            comfort_class: None,
        }
    }

    /// Whether a peak acceleration `a_max_m_s2` \[m/s²\] meets the target (≤, as
    /// the comfort classes' limits are inclusive).
    pub fn is_met_by(&self, a_max_m_s2: f64) -> bool {
        a_max_m_s2 <= self.a_limit_m_s2
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comfort_class_limits() {
        assert_eq!(
            Target::of_comfort_class(ComfortClass::CL2)
                .unwrap()
                .a_limit_m_s2,
            1.0
        );
        assert_eq!(
            Target::of_comfort_class(ComfortClass::CL1)
                .unwrap()
                .a_limit_m_s2,
            0.5
        );
        assert!(Target::of_comfort_class(ComfortClass::CL4).is_none());
        // inclusive, as CL2's 1.0 is
        assert!(Target::of_limit(0.7).is_met_by(0.7));
        assert!(!Target::of_limit(0.7).is_met_by(0.700_001));
    }
}
