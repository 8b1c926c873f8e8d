//! The assessment input: JSON → validated domain values, or the [`Errors`]
//! of every bad field, each naming the field and the allowed range. Every
//! number is checked for presence, finiteness and range here, so the physics
//! never sees bad data. A value of the wrong kind (a string for a number, an
//! unknown key) is named too, and the rest checked without it (`read`); a
//! document that is not JSON is one error.

use crate::bridge::{Direction, Footbridge, Mode, ModeShape};
use crate::error::{AllOk, Error, Errors, Range};
use crate::guidelines::hivoss::classes::TrafficClass;
use crate::guidelines::uk_na;
use crate::guidelines::DesignCodes;
use crate::pedestrian::JAM_DENSITY_PED_M2;
use crate::remedies::Remedies;
use serde::Deserialize;

pub mod beam;
mod code_requests;
mod constants;
mod read;
pub mod remedies;
mod required_class;
pub mod shape_csv;
mod uk_na_request;

pub use constants::{Constants, PeakFactorModel, RgesmCoherence};

/// The paper's four densities, used when the input names none [ped/m²].
pub const DEFAULT_DENSITIES_PED_M2: [f64; 4] = [0.3, 0.7, 1.1, 1.5];

/// Limits on list sizes (keep a request's cost bounded).
pub const MAX_MODES: usize = 20;
// every mode can be given its UK NA effective span
const _: () = assert!(MAX_MODES <= uk_na::MAX_GIVEN_EFFECTIVE_SPANS);
pub const MAX_DENSITIES: usize = 100;
pub const MAX_SHAPE_SAMPLES: usize = 1001;

/// One crowd density to assess, and the traffic class it came from, if any.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadCase {
    pub density_ped_m2: f64,
    pub traffic_class: Option<TrafficClass>,
}

/// A validated assessment request.
#[derive(Debug, Clone, PartialEq)]
pub struct AssessInput {
    pub bridge: Footbridge,
    pub loads: Vec<LoadCase>,
    pub constants: Constants,
    /// The design codes to check every mode against (none unless `codes` is given).
    pub codes: DesignCodes,
    /// Target, dampers and pedestrian mass (none unless the input asks).
    pub remedies: Remedies,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInput {
    bridge: Option<RawBridge>,
    densities_ped_m2: Option<Vec<Option<f64>>>,
    traffic_classes: Option<Vec<TrafficClass>>,
    force_amplitude_n: Option<f64>,
    separation_m: Option<f64>,
    peak_crossings: Option<f64>,
    lock_in_coefficient_n_s_m: Option<f64>,
    peak_factor: Option<String>,
    rgesm_coherence: Option<String>,
    codes: Option<code_requests::RawCodes>,
    target: Option<remedies::RawTarget>,
    pedestrian_mass: Option<String>,
    pedestrian_mass_kg: Option<f64>,
    /// The calculation's title and reference (the page's Save writes them, its calc sheet prints
    /// them): read so that a saved file is an input; the assessment does not use them.
    #[allow(dead_code)]
    project: Option<RawProject>,
}

/// `project`: `{ "title": "...", "reference": "..." }`, both optional text.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
struct RawProject {
    title: Option<String>,
    reference: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBridge {
    length_m: Option<f64>,
    width_m: Option<f64>,
    mass_per_m_kg: Option<f64>,
    modes: Option<Vec<RawMode>>,
    beam: Option<beam::RawBeam>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMode {
    frequency_hz: Option<f64>,
    modal_mass_kg: Option<f64>,
    damping_ratio: Option<f64>,
    shape: Option<RawShape>,
    direction: Option<String>,
    tmd: Option<remedies::RawTmd>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawShape {
    sine_half_waves: Option<u32>,
    samples: Option<Vec<Option<f64>>>,
}

// Lower bounds beyond "positive" come from the physics and keep every result
// finite: a footbridge shorter than 1 m, lighter than 1 kg or damped less
// than 0.01 % is not one; a mode below 0.1 Hz (a period over 10 s) is no
// footbridge mode a walker excites (the slowest lateral modes of long spans
// are near 0.3 Hz); a pedestrian keeps more than 0.1 m from the next (ε of
// the GESM's coherence, Eq 9 and 12; bodies are 0.3-0.5 m wide); a peak
// factor observed over less than a hundredth of a crossing means nothing.
pub const LENGTH_RANGE: Range = Range::closed(1.0, 2000.0, "m");
pub const WIDTH_RANGE: Range = Range::closed(0.1, 50.0, "m");
pub const FREQUENCY_RANGE: Range = Range::closed(0.1, 50.0, "Hz");
pub const MASS_RANGE: Range = Range::closed(1.0, 1e10, "kg");
pub const DAMPING_RANGE: Range = Range::closed(1e-4, 0.2, "");
pub const DENSITY_RANGE: Range = Range::open(0.0, JAM_DENSITY_PED_M2, "ped/m²");
pub const FORCE_RANGE: Range = Range::open_closed(0.0, 5000.0, "N");
pub const SEPARATION_RANGE: Range = Range::closed(0.1, 100.0, "m");
pub const CROSSINGS_RANGE: Range = Range::closed(0.01, 1000.0, "");
/// k of lock-in (Dallard et al. 2001 measured about 300 N·s/m; below 1 N·s/m
/// a walker adds no damping worth the name, and N_L overflows).
pub const LOCK_IN_COEFFICIENT_RANGE: Range = Range::closed(1.0, 2000.0, "N·s/m");
/// The deck's mass per metre (the UK NA lateral check's m_bridge).
pub const MASS_PER_M_RANGE: Range = Range::closed(1.0, 1e7, "kg/m");
/// UK NA comfort factors (NA.2.44.6): k₁ site usage, k₂ route redundancy, k₃ height, k₄ exposure.
pub use crate::guidelines::uk_na::{
    K1_RANGE as UK_NA_K1_RANGE, K2_RANGE as UK_NA_K2_RANGE, K3_RANGE as UK_NA_K3_RANGE,
    K4_RANGE as UK_NA_K4_RANGE,
};

/// Parses and validates an assessment request from JSON text: the first error.
pub fn parse_assess_json(text: &str) -> Result<AssessInput, Error> {
    Ok(parse_assess_json_all(text)?)
}

/// Parses and validates an assessment request from JSON text: every error
/// (the values of the wrong kind first, the first of them with its line and
/// column in the text, then the checks of the rest).
pub fn parse_assess_json_all(text: &str) -> Result<AssessInput, Errors> {
    let mut de = serde_json::Deserializer::from_str(text);
    let failure = match serde_path_to_error::deserialize::<_, RawInput>(&mut de) {
        Ok(raw) => {
            de.end()
                .map_err(|e| Error::input("(document)", format!("invalid JSON: {e}")))?;
            return validate(raw);
        }
        Err(failure) => read::path_error(&failure),
    };
    match serde_json::from_str::<serde_json::Value>(text) {
        Ok(value) if failure.field != "(document)" => match parse_assess_value_all(value) {
            Ok(_) => Err(failure.into()),
            Err(errors) => Err(read::joined(failure.into(), errors)),
        },
        _ => Err(failure.into()),
    }
}

/// Parses and validates an assessment request from an already parsed JSON value: the first error.
pub fn parse_assess_value(value: serde_json::Value) -> Result<AssessInput, Error> {
    Ok(parse_assess_value_all(value)?)
}

/// Parses and validates an assessment request from an already parsed JSON
/// value: every error (the values of the wrong kind first, in the order of
/// the document, then the checks of the rest).
pub fn parse_assess_value_all(value: serde_json::Value) -> Result<AssessInput, Errors> {
    let (raw, wrong_kind) = read::read_naming_each::<RawInput>(value)?;
    read::with_checks(wrong_kind, validate(raw))
}

/// Every field of `raw` checked, every error gathered in the schema's order:
/// the bridge, the constants, the loads, the codes, the remedies. Skipped
/// while a field they need is bad (the document fails on that field's error):
/// `traffic_classes` (their densities need the deck's area, `bridge.length_m`
/// × `bridge.width_m`), the UK NA lateral check's need of
/// `bridge.mass_per_m_kg` (the bridge and `codes`), and the dampers
/// `bridge.modes[i].tmd` (the bridge: the span, the mode's shape and direction).
fn validate(mut raw: RawInput) -> Result<AssessInput, Errors> {
    let raw_remedies = remedies::RawRemedies {
        target: raw.target.take(),
        pedestrian_mass: raw.pedestrian_mass.take(),
        pedestrian_mass_kg: raw.pedestrian_mass_kg.take(),
        dampers: raw
            .bridge
            .as_mut()
            .and_then(|b| b.modes.as_mut())
            .map(|modes| modes.iter_mut().map(|m| m.tmd.take()).collect())
            .unwrap_or_default(),
    };
    let deck_area_m2 = raw.bridge.as_ref().and_then(deck_area_m2);
    let bridge = validate_bridge(raw.bridge.take());
    let constants = validate_constants(&raw);
    let loads = validate_loads(raw.densities_ped_m2, raw.traffic_classes, deck_area_m2);
    let codes = code_requests::validate_codes(raw.codes);
    let (lateral_bridge_mass, effective_spans) = match (&bridge, &codes) {
        (Ok(bridge), Ok(codes)) => (
            check_lateral_bridge_mass(bridge, codes),
            check_given_effective_spans(bridge, codes),
        ),
        _ => (Ok(()), Ok(())),
    };
    let remedies = remedies::validate(raw_remedies, bridge.as_ref().ok());
    let (bridge, constants, loads, codes, (), (), remedies) = (
        bridge,
        constants,
        loads,
        codes,
        lateral_bridge_mass,
        effective_spans,
        remedies,
    )
        .all_ok()?;
    Ok(AssessInput {
        bridge,
        loads,
        constants,
        codes,
        remedies,
    })
}

/// `force_amplitude_n`, `separation_m`, `peak_crossings`,
/// `lock_in_coefficient_n_s_m`, `peak_factor` and `rgesm_coherence`, each
/// its default when absent.
fn validate_constants(raw: &RawInput) -> Result<Constants, Errors> {
    let (force, separation, crossings, lock_in, peak_factor, coherence) = (
        FORCE_RANGE.check_optional("force_amplitude_n", raw.force_amplitude_n),
        SEPARATION_RANGE.check_optional("separation_m", raw.separation_m),
        CROSSINGS_RANGE.check_optional("peak_crossings", raw.peak_crossings),
        LOCK_IN_COEFFICIENT_RANGE
            .check_optional("lock_in_coefficient_n_s_m", raw.lock_in_coefficient_n_s_m),
        constants::parse_optional(
            "peak_factor",
            raw.peak_factor.as_deref(),
            &constants::PEAK_FACTOR_CHOICES,
        ),
        constants::parse_optional(
            "rgesm_coherence",
            raw.rgesm_coherence.as_deref(),
            &constants::RGESM_COHERENCE_CHOICES,
        ),
    )
        .all_ok()?;
    let defaults = Constants::default();
    Ok(Constants {
        force_amplitude_n: force.unwrap_or(defaults.force_amplitude_n),
        separation_m: separation.unwrap_or(defaults.separation_m),
        peak_crossings: crossings.unwrap_or(defaults.peak_crossings),
        lock_in_coefficient_n_s_m: lock_in.unwrap_or(defaults.lock_in_coefficient_n_s_m),
        peak_factor: peak_factor.unwrap_or(defaults.peak_factor),
        rgesm_coherence: coherence.unwrap_or(defaults.rgesm_coherence),
    })
}

/// The UK NA lateral check (NA.2.44.7) needs the deck's mass per metre: a
/// sine mode gives it as 2M/L, a sampled lateral mode needs
/// `bridge.mass_per_m_kg` when the check applies to it.
fn check_lateral_bridge_mass(bridge: &Footbridge, codes: &DesignCodes) -> Result<(), Error> {
    let (Some(uk_na), None) = (codes.uk_na, bridge.mass_per_m_kg) else {
        return Ok(());
    };
    let needing = bridge.modes.iter().position(|mode| {
        mode.direction == Direction::Lateral
            && matches!(mode.shape, ModeShape::Sampled { .. })
            && uk_na::lateral::needs_bridge_mass(mode, &uk_na)
    });
    match needing {
        None => Ok(()),
        Some(i) => Err(Error::input(
            "bridge.mass_per_m_kg",
            format!(
                "required: bridge.modes[{i}] is a sampled lateral mode and the UK NA lateral check \
                 (NA.2.44.7) needs the deck's mass per metre [kg/m] (2M/L is derived for sine modes only)"
            ),
        )),
    }
}

/// `codes.uk_na.effective_spans_m` against the bridge: given only for modes
/// it has, each in (0, S/0.637] (the largest S_eff a shape can have, λ =
/// 0.637·S_eff/S at most 1; NA.2.44.4-NA.2.44.5).
fn check_given_effective_spans(bridge: &Footbridge, codes: &DesignCodes) -> Result<(), Errors> {
    let Some(uk_na) = codes.uk_na else {
        return Ok(());
    };
    let range = uk_na::given_effective_span_range(bridge.length_m);
    let errors = uk_na
        .effective_spans_m
        .iter()
        .enumerate()
        .filter_map(|(i, given)| given.map(|span| (i, span)))
        .filter_map(|(i, span)| {
            let field = format!("codes.uk_na.effective_spans_m[{i}]");
            if i >= bridge.modes.len() {
                Some(Error::input(
                    field,
                    format!(
                        "given for bridge.modes[{i}], which the bridge does not have (modes 0 to {}): one value per mode, null where S_eff comes from the mode's shape",
                        bridge.modes.len() - 1
                    ),
                ))
            } else if !range.contains(span) {
                Some(Error::input(
                    field,
                    format!(
                        "{span} is out of range: allowed (0, S/0.637] = (0, {:.4}] m for the {} m span (λ = 0.637·S_eff/S at most 1)",
                        range.max, bridge.length_m
                    ),
                ))
            } else {
                None
            }
        })
        .collect();
    Errors::from_vec(errors).map_or(Ok(()), Err)
}

/// The deck's area L·B \[m²\] when both are good (the traffic classes' densities
/// need it; L the beam's deck when `bridge.beam` is given).
fn deck_area_m2(raw: &RawBridge) -> Option<f64> {
    let length_m = match &raw.beam {
        Some(beam) => beam::deck_length_m(beam)?,
        None => raw.length_m.filter(|&l| LENGTH_RANGE.contains(l))?,
    };
    let width_m = raw.width_m.filter(|&w| WIDTH_RANGE.contains(w))?;
    Some(length_m * width_m)
}

/// `bridge`: its span, width, mass per metre and typed modes, or its width
/// and `beam` (`input::beam`).
fn validate_bridge(raw: Option<RawBridge>) -> Result<Footbridge, Errors> {
    let mut raw = raw.ok_or_else(|| {
        Error::input(
            "bridge",
            "required: { length_m, width_m, modes: [...] } or { width_m, beam: {...} }",
        )
    })?;
    if let Some(raw_beam) = raw.beam.take() {
        return beam::validate_beam_bridge(raw, raw_beam);
    }
    let (length_m, width_m, mass_per_m_kg, modes) = (
        LENGTH_RANGE.check("bridge.length_m", raw.length_m),
        WIDTH_RANGE.check("bridge.width_m", raw.width_m),
        MASS_PER_M_RANGE.check_optional("bridge.mass_per_m_kg", raw.mass_per_m_kg),
        validate_modes(raw.modes),
    )
        .all_ok()?;
    Ok(Footbridge {
        mass_per_m_kg,
        length_m,
        width_m,
        modes,
    })
}

/// `bridge.modes`: 1 to [`MAX_MODES`] modes, each checked.
fn validate_modes(raw: Option<Vec<RawMode>>) -> Result<Vec<Mode>, Errors> {
    let raw_modes = raw.ok_or_else(|| {
        Error::input(
            "bridge.modes",
            "required: a list of 1 to 20 modes (vertical or lateral), or bridge.beam to derive them",
        )
    })?;
    if raw_modes.is_empty() || raw_modes.len() > MAX_MODES {
        return Err(Error::input(
            "bridge.modes",
            format!("{} modes given: allowed 1 to {MAX_MODES}", raw_modes.len()),
        )
        .into());
    }
    raw_modes
        .into_iter()
        .enumerate()
        .map(|(i, m)| validate_mode(&format!("bridge.modes[{i}]"), m))
        .collect::<Vec<_>>()
        .all_ok()
}

fn validate_mode(at: &str, raw: RawMode) -> Result<Mode, Errors> {
    let direction = match raw.direction.as_deref() {
        None => Ok(Direction::Vertical),
        Some(text) => Direction::parse(text).ok_or_else(|| {
            Error::input(
                format!("{at}.direction"),
                format!("\"{text}\" is not a mode direction: allowed \"vertical\", \"lateral\""),
            )
        }),
    };
    let (direction, frequency_hz, modal_mass_kg, damping_ratio, shape) = (
        direction,
        FREQUENCY_RANGE.check(&format!("{at}.frequency_hz"), raw.frequency_hz),
        MASS_RANGE.check(&format!("{at}.modal_mass_kg"), raw.modal_mass_kg),
        DAMPING_RANGE.check(&format!("{at}.damping_ratio"), raw.damping_ratio),
        validate_shape(&format!("{at}.shape"), raw.shape),
    )
        .all_ok()?;
    Ok(Mode {
        direction,
        frequency_hz,
        modal_mass_kg,
        damping_ratio,
        shape,
    })
}

/// A mode's `shape`: a sine or samples; the all-zero check of the samples
/// runs when every sample is a number.
fn validate_shape(at: &str, raw: Option<RawShape>) -> Result<ModeShape, Errors> {
    let Some(raw) = raw else {
        return Ok(ModeShape::Sine { half_waves: 1 });
    };
    match (raw.sine_half_waves, raw.samples) {
        (Some(k), None) => {
            if (1..=20).contains(&k) {
                Ok(ModeShape::Sine { half_waves: k })
            } else {
                Err(Error::input(
                    format!("{at}.sine_half_waves"),
                    format!("{k} is out of range: allowed integers 1 to 20"),
                )
                .into())
            }
        }
        (None, Some(samples)) => {
            let field = format!("{at}.samples");
            if samples.len() < 3 || samples.len() > MAX_SHAPE_SAMPLES {
                return Err(Error::input(
                    field,
                    format!(
                        "{} values given: allowed 3 to {MAX_SHAPE_SAMPLES} (stations from x = 0 to x = L)",
                        samples.len()
                    ),
                )
                .into());
            }
            let any_number = Range::open(f64::NEG_INFINITY, f64::INFINITY, "");
            let values = samples
                .into_iter()
                .enumerate()
                .map(|(i, v)| any_number.check(&format!("{field}[{i}]"), v))
                .collect::<Vec<_>>()
                .all_ok()?;
            if values.iter().all(|v| *v == 0.0) {
                return Err(Error::input(
                    field,
                    "all values are zero: the mode shape needs a non-zero value",
                )
                .into());
            }
            Ok(ModeShape::sampled_normalised(&values))
        }
        _ => Err(Error::input(
            at,
            "give exactly one of { \"sine_half_waves\": k } or { \"samples\": [...] }",
        )
        .into()),
    }
}

/// `densities_ped_m2` or `traffic_classes` (the paper's four densities when
/// neither is given), each entry checked; the traffic classes' densities
/// need the deck's area: without it (a bad length or width, which fails the
/// document) they are not checked and give no load.
fn validate_loads(
    densities: Option<Vec<Option<f64>>>,
    classes: Option<Vec<TrafficClass>>,
    deck_area_m2: Option<f64>,
) -> Result<Vec<LoadCase>, Errors> {
    match (densities, classes) {
        (Some(_), Some(_)) => Err(Error::input(
            "traffic_classes",
            "give densities_ped_m2 or traffic_classes, not both",
        )
        .into()),
        (None, None) => Ok(DEFAULT_DENSITIES_PED_M2
            .iter()
            .map(|&d| LoadCase {
                density_ped_m2: d,
                traffic_class: None,
            })
            .collect()),
        (Some(list), None) => {
            check_count("densities_ped_m2", list.len())?;
            list.into_iter()
                .enumerate()
                .map(|(i, d)| {
                    DENSITY_RANGE
                        .check(&format!("densities_ped_m2[{i}]"), d)
                        .map(|d| LoadCase {
                            density_ped_m2: d,
                            traffic_class: None,
                        })
                })
                .collect::<Vec<_>>()
                .all_ok()
        }
        (None, Some(list)) => {
            check_count("traffic_classes", list.len())?;
            let Some(deck_area_m2) = deck_area_m2 else {
                return Ok(Vec::new());
            };
            list.into_iter()
                .enumerate()
                .map(|(i, tc)| {
                    let d = tc.density_ped_m2(deck_area_m2);
                    DENSITY_RANGE
                        .check(&format!("traffic_classes[{i}]"), Some(d))
                        .map(|d| LoadCase {
                            density_ped_m2: d,
                            traffic_class: Some(tc),
                        })
                })
                .collect::<Vec<_>>()
                .all_ok()
        }
    }
}

fn check_count(field: &str, len: usize) -> Result<(), Error> {
    if len == 0 || len > MAX_DENSITIES {
        return Err(Error::input(
            field,
            format!("{len} entries given: allowed 1 to {MAX_DENSITIES}"),
        ));
    }
    Ok(())
}
