//! The remedies part of the assessment input: `target`, `pedestrian_mass`
//! (with `pedestrian_mass_kg`) and each mode's `tmd`, parsed and checked by
//! field into [`Remedies`]. Unknown fields are refused, as everywhere in the
//! input.

use crate::bridge::{Direction, Footbridge, Mode};
use crate::error::{Error, Range};
use crate::guidelines::hivoss::classes::ComfortClass;
use crate::remedies::pedestrian_mass::{self, PedestrianMassResult, PEDESTRIAN_MASS_KG};
use crate::remedies::tmd::{TuningPoint, MAX_FREQUENCY_RATIO};
use crate::remedies::{
    DamperRequest, PedestrianMass, PedestrianMassRule, Remedies, Target, Tuning,
};
use serde::Deserialize;

/// `target`: exactly one of a comfort class or a limit.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawTarget {
    comfort_class: Option<String>,
    a_limit_m_s2: Option<f64>,
    lateral_a_limit_m_s2: Option<f64>,
}

/// `bridge.modes\[i\].tmd`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawTmd {
    mass_ratio: Option<f64>,
    position_m: Option<f64>,
    /// A name or `{frequency_ratio, damping_ratio}`.
    tuning: Option<serde_json::Value>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTuningPoint {
    frequency_ratio: Option<f64>,
    damping_ratio: Option<f64>,
}

pub const TARGET_LIMIT_RANGE: Range = Range::open_closed(0.0, 10.0, "m/s²");
/// A damper below 0.1 % of the modal mass does nothing; above 20 % it is a second structure.
pub const TMD_MASS_RATIO_RANGE: Range = Range::closed(0.001, 0.2, "");
/// A damper tuned below half or above twice the mode's frequency is not tuned to it.
pub const TMD_FREQUENCY_RATIO_RANGE: Range = Range::closed(0.5, MAX_FREQUENCY_RATIO, "");
/// Relative to the damper's own frequency; optimal tunings lie between 0.02 and 0.3.
pub const TMD_DAMPING_RATIO_RANGE: Range = Range::closed(0.001, 0.9, "");
pub const PEDESTRIAN_MASS_RANGE: Range = Range::open_closed(0.0, 200.0, "kg");
/// Smallest |φ(x_T)| a damper may sit at: nearer a node it does nothing.
pub const MIN_SHAPE_AT_DAMPER: f64 = 0.05;

impl super::AssessInput {
    /// `mode` as every method uses it at `density_ped_m2` \[ped/m²\]: loaded with
    /// the crowd's mass where the input's `pedestrian_mass` includes it, and
    /// what the report says of it (`None` when the input has no `pedestrian_mass`).
    pub fn loaded_mode(
        &self,
        mode: &Mode,
        density_ped_m2: f64,
    ) -> (Mode, Option<PedestrianMassResult>) {
        match &self.remedies.pedestrian_mass {
            None => (mode.clone(), None),
            Some(option) => {
                let (used, result) =
                    pedestrian_mass::loaded_mode(&self.bridge, mode, density_ped_m2, option);
                (used, Some(result))
            }
        }
    }
}

/// The raw remedies of one document, taken out of it before the rest is validated.
pub(super) struct RawRemedies {
    pub target: Option<RawTarget>,
    pub pedestrian_mass: Option<String>,
    pub pedestrian_mass_kg: Option<f64>,
    pub dampers: Vec<Option<RawTmd>>,
}

/// Checks the remedies against the validated `bridge`.
pub(super) fn validate(raw: RawRemedies, bridge: &Footbridge) -> Result<Remedies, Error> {
    let target = raw.target.map(validate_target).transpose()?;
    let pedestrian_mass =
        match (raw.pedestrian_mass, raw.pedestrian_mass_kg) {
            (None, None) => None,
            (None, Some(_)) => return Err(Error::input(
                "pedestrian_mass_kg",
                "given without pedestrian_mass: add \"pedestrian_mass\": \"include\" or \"auto\"",
            )),
            (Some(rule), mass) => {
                let rule = PedestrianMassRule::parse(&rule).ok_or_else(|| {
                    Error::input(
                        "pedestrian_mass",
                        format!(
                        "\"{rule}\" is not an option: allowed \"exclude\", \"include\", \"auto\""
                    ),
                    )
                })?;
                let mass_per_pedestrian_kg = match mass {
                    None => PEDESTRIAN_MASS_KG,
                    m => PEDESTRIAN_MASS_RANGE.check("pedestrian_mass_kg", m)?,
                };
                Some(PedestrianMass {
                    rule,
                    mass_per_pedestrian_kg,
                })
            }
        };
    let dampers = raw
        .dampers
        .into_iter()
        .enumerate()
        .map(|(i, tmd)| {
            tmd.map(|t| validate_tmd(&format!("bridge.modes[{i}].tmd"), t, bridge, i))
                .transpose()
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Remedies {
        target,
        dampers,
        pedestrian_mass,
    })
}

fn validate_target(raw: RawTarget) -> Result<Target, Error> {
    match (raw.comfort_class, raw.a_limit_m_s2) {
        (Some(class), None) => {
            if raw.lateral_a_limit_m_s2.is_some() {
                return Err(Error::input(
                    "target.lateral_a_limit_m_s2",
                    "the comfort class gives the lateral limit too: give it with \"a_limit_m_s2\" only",
                ));
            }
            let parsed = match class.as_str() {
                "CL1" => Some(ComfortClass::CL1),
                "CL2" => Some(ComfortClass::CL2),
                "CL3" => Some(ComfortClass::CL3),
                _ => None,
            };
            parsed.and_then(Target::of_comfort_class).ok_or_else(|| {
                Error::input(
                    "target.comfort_class",
                    format!("\"{class}\" is not a comfort class with a limit: allowed \"CL1\", \"CL2\", \"CL3\""),
                )
            })
        }
        (None, limit @ Some(_)) => {
            let vertical = TARGET_LIMIT_RANGE.check("target.a_limit_m_s2", limit)?;
            let lateral = raw
                .lateral_a_limit_m_s2
                .map(|l| TARGET_LIMIT_RANGE.check("target.lateral_a_limit_m_s2", Some(l)))
                .transpose()?;
            Ok(Target::of_limits(vertical, lateral))
        }
        _ => Err(Error::input(
            "target",
            "give exactly one of { \"comfort_class\": \"CL1\" | \"CL2\" | \"CL3\" } or { \"a_limit_m_s2\": x } (with \"lateral_a_limit_m_s2\": y for lateral modes)",
        )),
    }
}

fn validate_tmd(
    at: &str,
    raw: RawTmd,
    bridge: &Footbridge,
    mode_index: usize,
) -> Result<DamperRequest, Error> {
    let mass_ratio = TMD_MASS_RATIO_RANGE.check(&format!("{at}.mass_ratio"), raw.mass_ratio)?;
    let position_field = format!("{at}.position_m");
    let position_m =
        Range::closed(0.0, bridge.length_m, "m").check(&position_field, raw.position_m)?;
    let shape = bridge.modes[mode_index]
        .shape
        .value(position_m, bridge.length_m);
    if shape.abs() < MIN_SHAPE_AT_DAMPER {
        return Err(Error::input(
            position_field,
            format!(
                "the mode shape is {shape:.3} there (|φ| < {MIN_SHAPE_AT_DAMPER}): a damper at a node does nothing; place it near an antinode"
            ),
        ));
    }
    let tuning_field = format!("{at}.tuning");
    let tuning = match raw.tuning {
        None => {
            return Err(Error::input(
                tuning_field,
                "required: \"den_hartog\", \"warburton\", \"crowd\" or { \"frequency_ratio\": .., \"damping_ratio\": .. }",
            ))
        }
        Some(serde_json::Value::String(name)) => match name.as_str() {
            "den_hartog" => Tuning::DenHartog,
            "warburton" => Tuning::Warburton,
            "crowd" if bridge.modes[mode_index].direction == Direction::Lateral => {
                return Err(Error::input(
                    tuning_field,
                    "\"crowd\" minimises the M-GESM σ, which is vertical: a lateral mode's damper takes \"den_hartog\", \"warburton\" or { \"frequency_ratio\": .., \"damping_ratio\": .. }",
                ))
            }
            "crowd" => Tuning::Crowd,
            _ => {
                return Err(Error::input(
                    tuning_field,
                    format!("\"{name}\" is not a tuning: allowed \"den_hartog\", \"warburton\", \"crowd\" or {{ \"frequency_ratio\": .., \"damping_ratio\": .. }}"),
                ))
            }
        },
        Some(value @ serde_json::Value::Object(_)) => {
            let point: RawTuningPoint = serde_path_to_error::deserialize(value).map_err(|e| {
                let path = e.path().to_string();
                let field = if path.is_empty() || path == "." {
                    tuning_field.clone()
                } else {
                    format!("{tuning_field}.{path}")
                };
                Error::input(field, e.inner().to_string())
            })?;
            Tuning::Given(TuningPoint {
                frequency_ratio: TMD_FREQUENCY_RATIO_RANGE.check(
                    &format!("{tuning_field}.frequency_ratio"),
                    point.frequency_ratio,
                )?,
                damping_ratio: TMD_DAMPING_RATIO_RANGE.check(
                    &format!("{tuning_field}.damping_ratio"),
                    point.damping_ratio,
                )?,
            })
        }
        Some(_) => {
            return Err(Error::input(
                tuning_field,
                "must be \"den_hartog\", \"warburton\", \"crowd\" or { \"frequency_ratio\": .., \"damping_ratio\": .. }",
            ))
        }
    };
    Ok(DamperRequest {
        mass_ratio,
        position_m,
        tuning,
    })
}
