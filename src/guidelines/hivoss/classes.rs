//! HiVOSS comfort classes (vertical and lateral acceleration limits) and
//! traffic classes (design densities), and all of them as data for a boundary
//! to hand out ([`reference_classes`]: the page labels and colours its classes
//! from it).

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

/// Upper lateral acceleration limits of CL1, CL2, CL3 [m/s²] (HiVOSS, lateral
/// comfort classes): CL1 ≤ 0.1, CL2 ≤ 0.3, CL3 ≤ 0.8, CL4 above.
pub const LATERAL_COMFORT_LIMITS_M_S2: [f64; 3] = [0.1, 0.3, 0.8];

/// A lateral peak acceleration above this is flagged as a risk of lock-in
/// \[m/s²\] (HiVOSS: the trigger of synchronous lateral excitation), whatever
/// its lateral comfort class.
pub const LOCK_IN_TRIGGER_M_S2: f64 = 0.1;

impl ComfortClass {
    /// Every comfort class, best first.
    pub const ALL: [ComfortClass; 4] = [
        ComfortClass::CL1,
        ComfortClass::CL2,
        ComfortClass::CL3,
        ComfortClass::CL4,
    ];

    /// The upper acceleration limit of the class [m/s²]; `None` for CL4, which has none.
    pub fn upper_limit_m_s2(self) -> Option<f64> {
        self.limit_in(&COMFORT_LIMITS_M_S2)
    }

    /// The class a peak vertical acceleration `a_max_m_s2` [m/s²] falls in.
    pub fn of_acceleration(a_max_m_s2: f64) -> Self {
        Self::of_limits(&COMFORT_LIMITS_M_S2, a_max_m_s2)
    }

    /// The upper lateral acceleration limit of the class [m/s²]; `None` for CL4.
    pub fn lateral_upper_limit_m_s2(self) -> Option<f64> {
        self.limit_in(&LATERAL_COMFORT_LIMITS_M_S2)
    }

    /// The class a peak lateral acceleration `a_max_m_s2` [m/s²] falls in
    /// (HiVOSS lateral limits, inclusive: 0.1, 0.3, 0.8).
    pub fn of_lateral_acceleration(a_max_m_s2: f64) -> Self {
        Self::of_limits(&LATERAL_COMFORT_LIMITS_M_S2, a_max_m_s2)
    }

    /// The class's entry of `limits` (CL1, CL2, CL3 upper limits); `None` for CL4.
    fn limit_in(self, limits: &[f64; 3]) -> Option<f64> {
        match self {
            ComfortClass::CL1 => Some(limits[0]),
            ComfortClass::CL2 => Some(limits[1]),
            ComfortClass::CL3 => Some(limits[2]),
            ComfortClass::CL4 => None,
        }
    }

    /// The first class whose entry of `limits` holds `a_max_m_s2` (inclusive), else CL4.
    fn of_limits(limits: &[f64; 3], a_max_m_s2: f64) -> Self {
        match a_max_m_s2 {
            a if a <= limits[0] => ComfortClass::CL1,
            a if a <= limits[1] => ComfortClass::CL2,
            a if a <= limits[2] => ComfortClass::CL3,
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

/// What a traffic class puts on the deck: a number of pedestrians whatever
/// the deck's size (TC1), or a density.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DesignTraffic {
    /// Pedestrians on the whole deck.
    Pedestrians(u32),
    /// Pedestrians per square metre of deck [ped/m²].
    DensityPedM2(f64),
}

impl TrafficClass {
    /// Every traffic class, weakest first.
    pub const ALL: [TrafficClass; 5] = [
        TrafficClass::TC1,
        TrafficClass::TC2,
        TrafficClass::TC3,
        TrafficClass::TC4,
        TrafficClass::TC5,
    ];

    /// What the class puts on the deck.
    pub fn design_traffic(self) -> DesignTraffic {
        match self {
            TrafficClass::TC1 => DesignTraffic::Pedestrians(15),
            TrafficClass::TC2 => DesignTraffic::DensityPedM2(0.2),
            TrafficClass::TC3 => DesignTraffic::DensityPedM2(0.5),
            TrafficClass::TC4 => DesignTraffic::DensityPedM2(1.0),
            TrafficClass::TC5 => DesignTraffic::DensityPedM2(1.5),
        }
    }

    /// Design density [ped/m²] on a deck of area `deck_area_m2` \[m²\].
    pub fn density_ped_m2(self, deck_area_m2: f64) -> f64 {
        match self.design_traffic() {
            DesignTraffic::Pedestrians(count) => f64::from(count) / deck_area_m2,
            DesignTraffic::DensityPedM2(density) => density,
        }
    }
}

/// One comfort class as data: `{"name": "CL1", "upper_m_s2": 0.5}`, CL4 without `upper_m_s2`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ComfortClassLimit {
    pub name: ComfortClass,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub upper_m_s2: Option<f64>,
}

/// One traffic class as data: `{"name": "TC1", "pedestrians": 15}` or
/// `{"name": "TC2", "density_ped_m2": 0.2}`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrafficClassLoad {
    pub name: TrafficClass,
    #[serde(flatten)]
    pub design: DesignTraffic,
}

/// The HiVOSS comfort and traffic classes, in their order (best comfort,
/// weakest traffic first), as the boundaries hand them out.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReferenceClasses {
    pub comfort_classes: Vec<ComfortClassLimit>,
    /// The same classes with their lateral limits.
    pub lateral_comfort_classes: Vec<ComfortClassLimit>,
    /// The lateral acceleration above which HiVOSS flags a lock-in risk \[m/s²\].
    pub lateral_lock_in_trigger_m_s2: f64,
    pub traffic_classes: Vec<TrafficClassLoad>,
}

/// Every comfort class, best first, with its upper limit as `upper_of` gives it.
fn class_limits(upper_of: fn(ComfortClass) -> Option<f64>) -> Vec<ComfortClassLimit> {
    ComfortClass::ALL
        .into_iter()
        .map(|name| ComfortClassLimit {
            name,
            upper_m_s2: upper_of(name),
        })
        .collect()
}

/// Every comfort class with its upper limit and every traffic class with
/// what it puts on the deck: the data [`ComfortClass::of_acceleration`] and
/// [`TrafficClass::density_ped_m2`] use.
pub fn reference_classes() -> ReferenceClasses {
    ReferenceClasses {
        comfort_classes: class_limits(ComfortClass::upper_limit_m_s2),
        lateral_comfort_classes: class_limits(ComfortClass::lateral_upper_limit_m_s2),
        lateral_lock_in_trigger_m_s2: LOCK_IN_TRIGGER_M_S2,
        traffic_classes: TrafficClass::ALL
            .into_iter()
            .map(|name| TrafficClassLoad {
                name,
                design: name.design_traffic(),
            })
            .collect(),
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

    #[test]
    fn reference_classes_serialise_as_the_boundaries_hand_them_out() {
        let json = serde_json::to_value(reference_classes()).unwrap();
        assert_eq!(
            json,
            serde_json::json!({
                "comfort_classes": [
                    {"name": "CL1", "upper_m_s2": 0.5},
                    {"name": "CL2", "upper_m_s2": 1.0},
                    {"name": "CL3", "upper_m_s2": 2.5},
                    {"name": "CL4"},
                ],
                "lateral_comfort_classes": [
                    {"name": "CL1", "upper_m_s2": 0.1},
                    {"name": "CL2", "upper_m_s2": 0.3},
                    {"name": "CL3", "upper_m_s2": 0.8},
                    {"name": "CL4"},
                ],
                "lateral_lock_in_trigger_m_s2": 0.1,
                "traffic_classes": [
                    {"name": "TC1", "pedestrians": 15},
                    {"name": "TC2", "density_ped_m2": 0.2},
                    {"name": "TC3", "density_ped_m2": 0.5},
                    {"name": "TC4", "density_ped_m2": 1.0},
                    {"name": "TC5", "density_ped_m2": 1.5},
                ],
            })
        );
    }

    #[test]
    fn the_limits_handed_out_are_those_that_classify() {
        for limit in reference_classes().comfort_classes {
            if let Some(upper) = limit.upper_m_s2 {
                assert_eq!(ComfortClass::of_acceleration(upper), limit.name);
                assert!(ComfortClass::of_acceleration(upper * (1.0 + 1e-12)) > limit.name);
            }
        }
        for limit in reference_classes().lateral_comfort_classes {
            if let Some(upper) = limit.upper_m_s2 {
                assert_eq!(ComfortClass::of_lateral_acceleration(upper), limit.name);
                assert!(ComfortClass::of_lateral_acceleration(upper * (1.0 + 1e-12)) > limit.name);
            }
        }
    }

    #[test]
    fn lateral_class_boundaries_are_inclusive() {
        // HiVOSS lateral: CL1 ≤ 0.1, CL2 ≤ 0.3, CL3 ≤ 0.8, CL4 above
        for (a_m_s2, class) in [
            (0.1, ComfortClass::CL1),
            (0.100_001, ComfortClass::CL2),
            (0.3, ComfortClass::CL2),
            (0.8, ComfortClass::CL3),
            (0.81, ComfortClass::CL4),
        ] {
            assert_eq!(
                ComfortClass::of_lateral_acceleration(a_m_s2),
                class,
                "{a_m_s2}"
            );
        }
        // 0.4 m/s² is CL1 vertically, CL3 laterally
        assert_eq!(ComfortClass::of_acceleration(0.4), ComfortClass::CL1);
        assert_eq!(
            ComfortClass::of_lateral_acceleration(0.4),
            ComfortClass::CL3
        );
    }
}
