//! The assessment report: what `assess` and `chart` return, serialised with
//! the field names the CLI, the page and the tests share.

use crate::bridge::Direction;
use crate::error::Error;
use crate::guidelines::hivoss::classes::{ComfortClass, TrafficClass};
use crate::guidelines::lock_in::LockInResult;
use crate::guidelines::setra::{ComfortLevel, SetraResult};
use crate::guidelines::uk_na::damper::UkNaWithDamper;
use crate::guidelines::uk_na::lateral::LateralStabilityWithDamper;
use crate::guidelines::uk_na::UkNaResult;
use crate::remedies::pedestrian_mass::PedestrianMassResult;
use crate::remedies::required_damping::RequiredDamping;
use crate::remedies::tmd::{DamperReport, SdofWithDamper, SpectralWithDamper, Stroke};
use crate::remedies::Target;
use serde::Serialize;

/// `assess` output: per mode, per density, every method.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub modes: Vec<ModeReport>,
    /// Every distinct warning of the results, once.
    pub warnings: Vec<String>,
    /// The target the required damping is solved for, when the input gives one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub target: Option<Target>,
}

#[derive(Debug, Clone, Serialize)]
pub struct ModeReport {
    pub index: usize,
    pub frequency_hz: f64,
    pub modal_mass_kg: f64,
    pub damping_ratio: f64,
    pub shape: String,
    /// `lateral` for a lateral mode; left out for a vertical one (the default).
    #[serde(skip_serializing_if = "Direction::is_vertical")]
    pub direction: Direction,
    pub results: Vec<DensityResult>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spectra: Option<ModeSpectra>,
    /// The design codes' checks of this mode, when the input asks for any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub codes: Option<ModeCodes>,
    /// The tuned mass damper on this mode, when the input sets one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tmd: Option<DamperReport>,
}

/// Each requested design code's check of one mode, with its verdict.
#[derive(Debug, Clone, Serialize)]
pub struct ModeCodes {
    /// Sétra 2006, vertical or lateral as the mode is (with its required
    /// damping and the damper's effect when the input asks for them).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub setra: Option<SetraCheck>,
    /// UK NA to BS EN 1991-2, NA.2.44: vertical, or NA.2.44.7 for a lateral
    /// mode (with its required damping and the damper's effect when the input
    /// asks for them).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub uk_na: Option<UkNaCheck>,
}

/// The Sétra check, with what the remedies add to it: nothing unless the
/// input has a `target` (the required damping) or a damper (`with_tmd`).
#[derive(Debug, Clone, Serialize)]
pub struct SetraCheck {
    #[serde(flatten)]
    pub check: SetraResult,
    /// The damping that meets the target, when the input gives one and Sétra requires a case.
    #[serde(flatten)]
    pub required_damping: Option<RequiredDamping>,
    /// With the mode's damper: the case's largest 2-DOF steady-state response and equivalent damping.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub with_tmd: Option<SetraWithDamper>,
}

/// Lock-in of a lateral mode, with what the remedies add to it: with a
/// `target`, the damping at which the crowd is the critical number; with a
/// damper, the critical number at the equivalent damping ratio.
#[derive(Debug, Clone, Serialize)]
pub struct LockInCheck {
    #[serde(flatten)]
    pub result: LockInResult,
    /// ξ_L of [`crate::guidelines::lock_in::critical_damping_ratio`], or why there is none.
    #[serde(flatten)]
    pub required_damping: Option<RequiredDamping>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub with_tmd: Option<LockInWithDamper>,
}

/// `results[j].lock_in.with_tmd`: Dallard's critical number at the
/// equivalent damping ratio of structure and damper.
#[derive(Debug, Clone, Serialize)]
pub struct LockInWithDamper {
    pub critical_pedestrians: f64,
    pub stable: bool,
    /// ξ_eq = 1/(2·M·max|H_a|).
    pub equivalent_damping_ratio: f64,
}

/// The UK NA check, with what the remedies add to it: nothing unless the
/// input has a `target` (the required damping) or a damper (`with_tmd`).
#[derive(Debug, Clone, Serialize)]
pub struct UkNaCheck {
    #[serde(flatten)]
    pub check: UkNaResult,
    /// The damping that meets the target, when the input gives one and the
    /// check computed a case (searched up to the end of Figure NA.9).
    #[serde(flatten)]
    pub required_damping: Option<RequiredDamping>,
    /// With the mode's damper: a vertical mode's loads at the frequency where
    /// the mode with its damper responds most; a lateral mode's stability at
    /// the equivalent damping ratio.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub with_tmd: Option<UkNaDamped>,
}

/// `modes[i].codes.uk_na.with_tmd`, as the mode's direction has it.
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum UkNaDamped {
    Vertical(UkNaWithDamper),
    Lateral(LateralStabilityWithDamper),
}

/// `modes[i].codes.setra.with_tmd`.
#[derive(Debug, Clone, Serialize)]
pub struct SetraWithDamper {
    pub a_max_m_s2: f64,
    /// ξ_eq = 1/(2·M_loaded·max|H_a|), structure and damper together.
    pub equivalent_damping_ratio: f64,
    /// Sétra's comfort level of `a_max_m_s2`.
    pub comfort: ComfortLevel,
}

#[derive(Debug, Clone, Serialize)]
pub struct DensityResult {
    pub density_ped_m2: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub traffic_class: Option<TrafficClass>,
    /// Np = ρ B L.
    pub pedestrians: f64,
    /// v_m of Eq 11 [m/s].
    pub mean_speed_m_s: f64,
    /// The crowd's modal mass and the loaded frequency, when the input has `pedestrian_mass`.
    #[serde(flatten)]
    pub pedestrian_mass: Option<PedestrianMassResult>,
    /// HiVOSS SDOF: vertical, or lateral (35 N, the lateral ψ and classes) for a lateral mode.
    pub hivoss_sdof: SdofResult,
    /// Vertical modes only (Table 1 is vertical): absent for a lateral mode.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hivoss_rs: Option<ResponseSpectraResult>,
    /// Vertical modes only (the coherence is vertical): absent for a lateral mode.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gesm: Option<GesmResult>,
    /// Vertical modes only (Table 4 is vertical): absent for a lateral mode.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mgesm: Option<MgesmResult>,
    /// Lateral modes only: lock-in after Dallard et al. (2001).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lock_in: Option<LockInCheck>,
    /// The damper's stroke under the M-GESM force, when the mode has a damper.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tmd_stroke: Option<Stroke>,
    pub warnings: Vec<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct SdofResult {
    pub a_max_m_s2: f64,
    /// The paper's printed Eq 23 (ψ omitted), as its Figures 9 and 11 show.
    pub a_max_without_psi_m_s2: f64,
    pub psi: f64,
    pub equivalent_pedestrians_per_m2: f64,
    /// The vertical comfort class, or the lateral one for a lateral mode.
    pub comfort_class: ComfortClass,
    /// Lateral modes only: a_max > 0.1 m/s², whatever the class.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lock_in_risk: Option<bool>,
    /// The damping that meets the target, when the input gives one.
    #[serde(flatten)]
    pub required_damping: Option<RequiredDamping>,
    /// With the mode's damper: its largest steady-state response and equivalent damping.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub with_tmd: Option<SdofWithDamper>,
}

#[derive(Debug, Clone, Serialize)]
pub struct ResponseSpectraResult {
    pub a_max_m_s2: f64,
    pub sigma_m_s2: f64,
    pub peak_factor: f64,
    pub comfort_class: ComfortClass,
    /// The damping that meets the target, when the input gives one.
    #[serde(flatten)]
    pub required_damping: Option<RequiredDamping>,
    /// With the mode's damper: Eq 24-25 at the equivalent damping ratio of structure and damper.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub with_tmd: Option<SdofWithDamper>,
}

#[derive(Debug, Clone, Serialize)]
pub struct GesmResult {
    pub a_max_m_s2: f64,
    pub sigma_m_s2: f64,
    pub peak_factor: f64,
    pub mean_step_hz: f64,
    pub std_step_hz: f64,
    /// χ of Eq 14 \[m²\].
    pub admittance_m2: f64,
    /// C of Eq 12 [1/m].
    pub coherence_decay_per_m: f64,
    pub modal_force_variance_n2: f64,
    pub comfort_class: ComfortClass,
    /// The damping that meets the target, when the input gives one.
    #[serde(flatten)]
    pub required_damping: Option<RequiredDamping>,
    /// With the mode's damper, through the exact 2-DOF transfer function.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub with_tmd: Option<SpectralWithDamper>,
}

#[derive(Debug, Clone, Serialize)]
pub struct MgesmResult {
    pub a_max_m_s2: f64,
    pub sigma_m_s2: f64,
    pub peak_factor: f64,
    pub mean_step_hz: f64,
    pub std_step_hz: f64,
    pub modal_force_variance_n2: f64,
    pub comfort_class: ComfortClass,
    /// The damping that meets the target, when the input gives one.
    #[serde(flatten)]
    pub required_damping: Option<RequiredDamping>,
    /// With the mode's damper, through the exact 2-DOF transfer function.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub with_tmd: Option<SpectralWithDamper>,
}

/// One-sided spectra of one mode on a shared frequency grid (`--spectra`).
#[derive(Debug, Clone, Serialize)]
pub struct ModeSpectra {
    pub frequency_hz: Vec<f64>,
    pub densities: Vec<DensitySpectra>,
}

#[derive(Debug, Clone, Serialize)]
pub struct DensitySpectra {
    pub density_ped_m2: f64,
    pub gesm: MethodSpectra,
    pub mgesm: MethodSpectra,
}

#[derive(Debug, Clone, Serialize)]
pub struct MethodSpectra {
    /// p_N(n) [1/Hz].
    pub step_pdf_per_hz: Vec<f64>,
    /// S_F(n) [N²/Hz].
    pub modal_force_psd_n2_per_hz: Vec<f64>,
    /// S_a(n) at the antinode [(m/s²)²/Hz].
    pub acceleration_psd_m2_s4_per_hz: Vec<f64>,
    /// S_a(n) with the mode's damper, |H_a|²·S_F (2-DOF), when it has one [(m/s²)²/Hz].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub acceleration_psd_with_tmd_m2_s4_per_hz: Option<Vec<f64>>,
}

/// `chart` output: a_max of every method against the swept natural frequency.
#[derive(Debug, Clone, Serialize)]
pub struct ChartReport {
    pub frequency_hz: Vec<f64>,
    pub modes: Vec<ChartMode>,
    pub warnings: Vec<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct ChartMode {
    pub index: usize,
    pub modal_mass_kg: f64,
    pub damping_ratio: f64,
    pub shape: String,
    /// `lateral` for a lateral mode; left out for a vertical one.
    #[serde(skip_serializing_if = "Direction::is_vertical")]
    pub direction: Direction,
    pub densities: Vec<ChartDensity>,
    /// The design codes' curves, when the input asks for codes.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub codes: Option<ChartCodes>,
}

/// Each requested design code's governing a_max at every swept frequency
/// [m/s²] (each code takes its own crowd from its class, so the curves do not
/// depend on the input's densities): Sétra the case Table 2.5 requires, UK NA
/// the largest of its walking group, jogging group and crowd; 0 where the code
/// requires no calculation. `uk_na_m_s2` is absent when the UK NA check is
/// `incomplete` (a log decrement above Figure NA.9; the chart's warnings say so).
#[derive(Debug, Clone, Serialize)]
pub struct ChartCodes {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub setra_m_s2: Option<Vec<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub uk_na_m_s2: Option<Vec<f64>>,
}

#[derive(Debug, Clone, Serialize)]
pub struct ChartDensity {
    pub density_ped_m2: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub traffic_class: Option<TrafficClass>,
    pub hivoss_sdof_m_s2: Vec<f64>,
    pub hivoss_sdof_without_psi_m_s2: Vec<f64>,
    /// Empty (and left out) for a lateral mode, as the next two.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub hivoss_rs_m_s2: Vec<f64>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub gesm_m_s2: Vec<f64>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub mgesm_m_s2: Vec<f64>,
}

/// Every distinct item (a warning), once, in first-seen order.
pub fn distinct<'a>(items: impl Iterator<Item = &'a String>) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for item in items {
        if !out.contains(item) {
            out.push(item.clone());
        }
    }
    out
}

/// Serialises `report` to a JSON value and refuses any non-finite number
/// (serde_json writes NaN and ±∞ as null; no field of ours is ever null: an
/// optional value, such as a required damping ratio that does not exist, is
/// left out and its reason put beside it), so neither boundary can hand a
/// user NaN or infinity.
pub fn to_checked_value(report: &impl Serialize) -> Result<serde_json::Value, Error> {
    let value = serde_json::to_value(report)
        .map_err(|e| Error::internal("(report)", format!("could not serialise: {e}")))?;
    match find_null(&value, &mut String::new()) {
        Some(path) => Err(Error::internal(
            path,
            "the computation produced a non-finite number for this input",
        )),
        None => Ok(value),
    }
}

/// Serialises `report` to compact JSON text with the same refusal of
/// non-finite numbers as [`to_checked_value`], without building the
/// intermediate value (the browser boundary's fast path): the text is scanned
/// for a `null` outside strings, and only then is the field looked up.
pub fn to_checked_json(report: &impl Serialize) -> Result<String, Error> {
    let text = serde_json::to_string(report)
        .map_err(|e| Error::internal("(report)", format!("could not serialise: {e}")))?;
    if has_null_literal(&text) {
        // names the field (and, should the scan be wrong, returns the value's text)
        return to_checked_value(report).map(|value| value.to_string());
    }
    Ok(text)
}

/// Whether JSON text holds a `null` literal: outside strings, `n` starts nothing else.
fn has_null_literal(json: &str) -> bool {
    let mut in_string = false;
    let mut escaped = false;
    for byte in json.bytes() {
        match (in_string, escaped, byte) {
            (true, true, _) => escaped = false,
            (true, false, b'\\') => escaped = true,
            (true, false, b'"') => in_string = false,
            (true, false, _) => {}
            (false, _, b'"') => in_string = true,
            (false, _, b'n') => return true,
            (false, _, _) => {}
        }
    }
    false
}

fn find_null(value: &serde_json::Value, path: &mut String) -> Option<String> {
    use serde_json::Value;
    match value {
        Value::Null => Some(path.clone()),
        Value::Array(items) => items.iter().enumerate().find_map(|(i, v)| {
            let len = path.len();
            path.push_str(&format!("[{i}]"));
            let found = find_null(v, path);
            path.truncate(len);
            found
        }),
        Value::Object(map) => map.iter().find_map(|(k, v)| {
            let len = path.len();
            if !path.is_empty() {
                path.push('.');
            }
            path.push_str(k);
            let found = find_null(v, path);
            path.truncate(len);
            found
        }),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize)]
    struct Sample {
        note: String,
        values: Vec<f64>,
    }

    #[test]
    fn checked_json_refuses_non_finite_numbers_by_field() {
        let bad = Sample {
            note: "x".into(),
            values: vec![1.0, f64::NAN],
        };
        let error = to_checked_json(&bad).unwrap_err();
        assert_eq!(error.field, "values[1]");
        let infinite = Sample {
            note: "x".into(),
            values: vec![f64::INFINITY],
        };
        assert_eq!(to_checked_json(&infinite).unwrap_err().field, "values[0]");
    }

    #[test]
    fn checked_json_passes_null_inside_strings() {
        let good = Sample {
            note: "null \\\"null\\\" n".into(),
            values: vec![0.5],
        };
        let text = to_checked_json(&good).unwrap();
        assert_eq!(text, serde_json::to_string(&good).unwrap());
        assert_eq!(to_checked_value(&good).unwrap().to_string(), text);
    }
}
