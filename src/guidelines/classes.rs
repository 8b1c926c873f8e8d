//! HiVOSS comfort classes (vertical acceleration limits) and traffic classes
//! (design densities).

use serde::{Deserialize, Serialize};

/// HiVOSS comfort class for vertical acceleration: CL1 maximum comfort
/// (≤ 0.5 m/s²), CL2 medium (≤ 1.0), CL3 minimum (≤ 2.5), CL4 unacceptable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum ComfortClass {
    CL1,
    CL2,
    CL3,
    CL4,
}

/// Upper acceleration limits of CL1, CL2, CL3 [m/s²].
pub const COMFORT_LIMITS_M_S2: [f64; 3] = [0.5, 1.0, 2.5];

impl ComfortClass {
    /// The class a peak vertical acceleration `a_max_m_s2` [m/s²] falls in.
    pub fn of_acceleration(a_max_m_s2: f64) -> Self {
        match a_max_m_s2 {
            a if a <= COMFORT_LIMITS_M_S2[0] => ComfortClass::CL1,
            a if a <= COMFORT_LIMITS_M_S2[1] => ComfortClass::CL2,
            a if a <= COMFORT_LIMITS_M_S2[2] => ComfortClass::CL3,
            _ => ComfortClass::CL4,
        }
    }
}

/// HiVOSS traffic classes: TC1 very weak (15 pedestrians on the deck), TC2
/// weak 0.2, TC3 dense 0.5, TC4 very dense 1.0, TC5 exceptionally dense 1.5 ped/m².
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TrafficClass {
    TC1,
    TC2,
    TC3,
    TC4,
    TC5,
}

impl TrafficClass {
    /// Design density [ped/m²] on a deck of area `deck_area_m2` [m²].
    pub fn density_ped_m2(self, deck_area_m2: f64) -> f64 {
        match self {
            TrafficClass::TC1 => 15.0 / deck_area_m2,
            TrafficClass::TC2 => 0.2,
            TrafficClass::TC3 => 0.5,
            TrafficClass::TC4 => 1.0,
            TrafficClass::TC5 => 1.5,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn class_boundaries_are_inclusive() {
        assert_eq!(ComfortClass::of_acceleration(0.5), ComfortClass::CL1);
        assert_eq!(ComfortClass::of_acceleration(0.500_001), ComfortClass::CL2);
        assert_eq!(ComfortClass::of_acceleration(1.0), ComfortClass::CL2);
        assert_eq!(ComfortClass::of_acceleration(2.5), ComfortClass::CL3);
        assert_eq!(ComfortClass::of_acceleration(2.6), ComfortClass::CL4);
    }

    #[test]
    fn tc1_is_fifteen_pedestrians() {
        // 15 / (60 · 2.7) = 0.092593 ped/m²
        assert!((TrafficClass::TC1.density_ped_m2(162.0) - 0.0925926).abs() < 1e-6);
    }
}
