//! The assessment input: JSON → validated domain values, or an [`Error`]
//! naming the field and the allowed range. Every number is checked for
//! presence, finiteness and range here, so the physics never sees bad data.

use crate::bridge::{Footbridge, Mode, ModeShape};
use crate::error::{Error, Range};
use crate::guidelines::classes::TrafficClass;
use crate::pedestrian::JAM_DENSITY_PED_M2;
use crate::remedies::Remedies;
use serde::Deserialize;

mod remedies;

/// The paper's four densities, used when the input names none [ped/m²].
pub const DEFAULT_DENSITIES_PED_M2: [f64; 4] = [0.3, 0.7, 1.1, 1.5];

/// Limits on list sizes (keep a request's cost bounded).
pub const MAX_MODES: usize = 20;
pub const MAX_DENSITIES: usize = 100;
pub const MAX_SHAPE_SAMPLES: usize = 1001;

/// Constants of the load models, with the paper's values as defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Constants {
    /// αG: amplitude of one pedestrian's first-harmonic force [N] (280).
    pub force_amplitude_n: f64,
    /// ε: separation distance of the GESM coherence (Eq 9, 12) [m] (4).
    pub separation_m: f64,
    /// N in Eq 21: crossings that make the observation time T (10).
    pub peak_crossings: f64,
}

impl Default for Constants {
    fn default() -> Self {
        Constants {
            force_amplitude_n: 280.0,
            separation_m: 4.0,
            peak_crossings: 10.0,
        }
    }
}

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
    target: Option<remedies::RawTarget>,
    pedestrian_mass: Option<String>,
    pedestrian_mass_kg: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBridge {
    length_m: Option<f64>,
    width_m: Option<f64>,
    modes: Option<Vec<RawMode>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMode {
    frequency_hz: Option<f64>,
    modal_mass_kg: Option<f64>,
    damping_ratio: Option<f64>,
    shape: Option<RawShape>,
    tmd: Option<remedies::RawTmd>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawShape {
    sine_half_waves: Option<u32>,
    samples: Option<Vec<Option<f64>>>,
}

// Lower bounds beyond "positive" keep every result finite: a footbridge
// shorter than 1 m, lighter than 1 kg or damped less than 0.01 % is not one.
pub const LENGTH_RANGE: Range = Range::closed(1.0, 2000.0, "m");
pub const WIDTH_RANGE: Range = Range::closed(0.1, 50.0, "m");
pub const FREQUENCY_RANGE: Range = Range::open_closed(0.0, 50.0, "Hz");
pub const MASS_RANGE: Range = Range::closed(1.0, 1e10, "kg");
pub const DAMPING_RANGE: Range = Range::closed(1e-4, 0.2, "");
pub const DENSITY_RANGE: Range = Range::open(0.0, JAM_DENSITY_PED_M2, "ped/m²");
const FORCE_RANGE: Range = Range::open_closed(0.0, 5000.0, "N");
const SEPARATION_RANGE: Range = Range::open_closed(0.0, 100.0, "m");
const CROSSINGS_RANGE: Range = Range::open_closed(0.0, 1000.0, "");

/// Parses and validates an assessment request from JSON text.
pub fn parse_assess_json(text: &str) -> Result<AssessInput, Error> {
    let mut de = serde_json::Deserializer::from_str(text);
    let raw: RawInput = serde_path_to_error::deserialize(&mut de).map_err(path_error)?;
    de.end()
        .map_err(|e| Error::input("(document)", format!("invalid JSON: {e}")))?;
    validate(raw)
}

/// Parses and validates an assessment request from an already parsed JSON value.
pub fn parse_assess_value(value: serde_json::Value) -> Result<AssessInput, Error> {
    let raw: RawInput = serde_path_to_error::deserialize(value).map_err(path_error)?;
    validate(raw)
}

fn path_error(e: serde_path_to_error::Error<serde_json::Error>) -> Error {
    use serde_json::error::Category;
    let path = e.path().to_string();
    let known_place = !(path.is_empty() || path == "." || path.contains('?'));
    match e.inner().classify() {
        Category::Syntax | Category::Eof | Category::Io => {
            // a number out of range has a place; a truncated document does not
            let field = if known_place && e.inner().classify() == Category::Syntax {
                path
            } else {
                "(document)".to_string()
            };
            Error::input(field, format!("invalid JSON: {}", e.inner()))
        }
        Category::Data if known_place => Error::input(path, e.inner().to_string()),
        Category::Data => Error::input("(document)", e.inner().to_string()),
    }
}

fn validate(mut raw: RawInput) -> Result<AssessInput, Error> {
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
    let bridge = validate_bridge(raw.bridge)?;
    let constants = Constants {
        force_amplitude_n: match raw.force_amplitude_n {
            None => Constants::default().force_amplitude_n,
            v => FORCE_RANGE.check("force_amplitude_n", v)?,
        },
        separation_m: match raw.separation_m {
            None => Constants::default().separation_m,
            v => SEPARATION_RANGE.check("separation_m", v)?,
        },
        peak_crossings: match raw.peak_crossings {
            None => Constants::default().peak_crossings,
            v => CROSSINGS_RANGE.check("peak_crossings", v)?,
        },
    };
    let loads = validate_loads(
        raw.densities_ped_m2,
        raw.traffic_classes,
        bridge.deck_area_m2(),
    )?;
    let remedies = remedies::validate(raw_remedies, &bridge)?;
    Ok(AssessInput {
        bridge,
        loads,
        constants,
        remedies,
    })
}

fn validate_bridge(raw: Option<RawBridge>) -> Result<Footbridge, Error> {
    let raw =
        raw.ok_or_else(|| Error::input("bridge", "required: { length_m, width_m, modes: [...] }"))?;
    let length_m = LENGTH_RANGE.check("bridge.length_m", raw.length_m)?;
    let width_m = WIDTH_RANGE.check("bridge.width_m", raw.width_m)?;
    let raw_modes = raw.modes.ok_or_else(|| {
        Error::input("bridge.modes", "required: a list of 1 to 20 vertical modes")
    })?;
    if raw_modes.is_empty() || raw_modes.len() > MAX_MODES {
        return Err(Error::input(
            "bridge.modes",
            format!("{} modes given: allowed 1 to {MAX_MODES}", raw_modes.len()),
        ));
    }
    let modes = raw_modes
        .into_iter()
        .enumerate()
        .map(|(i, m)| validate_mode(&format!("bridge.modes[{i}]"), m))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Footbridge {
        length_m,
        width_m,
        modes,
    })
}

fn validate_mode(at: &str, raw: RawMode) -> Result<Mode, Error> {
    Ok(Mode {
        frequency_hz: FREQUENCY_RANGE.check(&format!("{at}.frequency_hz"), raw.frequency_hz)?,
        modal_mass_kg: MASS_RANGE.check(&format!("{at}.modal_mass_kg"), raw.modal_mass_kg)?,
        damping_ratio: DAMPING_RANGE.check(&format!("{at}.damping_ratio"), raw.damping_ratio)?,
        shape: validate_shape(&format!("{at}.shape"), raw.shape)?,
    })
}

fn validate_shape(at: &str, raw: Option<RawShape>) -> Result<ModeShape, Error> {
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
                ))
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
                ));
            }
            let any_number = Range::open(f64::NEG_INFINITY, f64::INFINITY, "");
            let values = samples
                .into_iter()
                .enumerate()
                .map(|(i, v)| any_number.check(&format!("{field}[{i}]"), v))
                .collect::<Result<Vec<_>, _>>()?;
            if values.iter().all(|v| *v == 0.0) {
                return Err(Error::input(
                    field,
                    "all values are zero: the mode shape needs a non-zero value",
                ));
            }
            Ok(ModeShape::sampled_normalised(&values))
        }
        _ => Err(Error::input(
            at,
            "give exactly one of { \"sine_half_waves\": k } or { \"samples\": [...] }",
        )),
    }
}

fn validate_loads(
    densities: Option<Vec<Option<f64>>>,
    classes: Option<Vec<TrafficClass>>,
    deck_area_m2: f64,
) -> Result<Vec<LoadCase>, Error> {
    let loads: Vec<LoadCase> = match (densities, classes) {
        (Some(_), Some(_)) => {
            return Err(Error::input(
                "traffic_classes",
                "give densities_ped_m2 or traffic_classes, not both",
            ))
        }
        (None, None) => DEFAULT_DENSITIES_PED_M2
            .iter()
            .map(|&d| LoadCase {
                density_ped_m2: d,
                traffic_class: None,
            })
            .collect(),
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
                .collect::<Result<_, _>>()?
        }
        (None, Some(list)) => {
            check_count("traffic_classes", list.len())?;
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
                .collect::<Result<_, _>>()?
        }
    };
    Ok(loads)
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
