//! EN 1990:2002/A1:2005, Annex A2, A2.4.3.2(2): the recommended largest
//! accelerations of any part of a footbridge deck for the comfort of
//! pedestrians. Not a check the tool makes (the annex leaves the method to
//! the project): limits a remedy's target may take.

use serde::Serialize;

/// Vertical vibrations \[m/s²\].
pub const VERTICAL_A_LIMIT_M_S2: f64 = 0.7;
/// Horizontal vibrations in normal use \[m/s²\].
pub const LATERAL_A_LIMIT_M_S2: f64 = 0.2;
/// Horizontal vibrations in exceptional crowd conditions \[m/s²\].
pub const LATERAL_CROWD_A_LIMIT_M_S2: f64 = 0.4;

/// The annex's limits as data, for a boundary to offer as target presets.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct En1990Limits {
    pub vertical_a_limit_m_s2: f64,
    pub lateral_a_limit_m_s2: f64,
    pub lateral_crowd_a_limit_m_s2: f64,
}

/// [`VERTICAL_A_LIMIT_M_S2`], [`LATERAL_A_LIMIT_M_S2`] and [`LATERAL_CROWD_A_LIMIT_M_S2`].
pub fn options() -> En1990Limits {
    En1990Limits {
        vertical_a_limit_m_s2: VERTICAL_A_LIMIT_M_S2,
        lateral_a_limit_m_s2: LATERAL_A_LIMIT_M_S2,
        lateral_crowd_a_limit_m_s2: LATERAL_CROWD_A_LIMIT_M_S2,
    }
}
