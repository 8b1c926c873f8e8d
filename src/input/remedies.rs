//! The remedies part of the assessment input: `target`, `pedestrian_mass`
//! (with `pedestrian_mass_kg`) and each mode's `tmd`, parsed and checked by
//! field into [`Remedies`]. Unknown fields are refused, as everywhere in the
//! input.

use crate::bridge::{Direction, Footbridge, Mode};
use crate::error::{AllOk, Error, Errors, Range};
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

/// Checks the remedies, every error gathered: the target and the
/// pedestrians' mass always, the dampers against the validated `bridge`
/// (`None` when it had errors: a damper's position and tuning need the span
/// and the mode's shape and direction, so the dampers are then not checked
/// and the document fails on the bridge's error).
pub(super) fn validate(raw: RawRemedies, bridge: Option<&Footbridge>) -> Result<Remedies, Errors> {
    let target = raw.target.map(validate_target).transpose();
    let pedestrian_mass = validate_pedestrian_mass(raw.pedestrian_mass, raw.pedestrian_mass_kg);
    let dampers = match bridge {
        None => Ok(Vec::new()),
        Some(bridge) => raw
            .dampers
            .into_iter()
            .enumerate()
            .map(|(i, tmd)| {
                tmd.map(|t| validate_tmd(&format!("bridge.modes[{i}].tmd"), t, bridge, i))
                    .transpose()
            })
            .collect::<Vec<_>>()
            .all_ok(),
    };
    let (target, pedestrian_mass, dampers) = (target, pedestrian_mass, dampers).all_ok()?;
    Ok(Remedies {
        target,
        dampers,
        pedestrian_mass,
    })
}

/// `pedestrian_mass` (the rule) and `pedestrian_mass_kg` (with a rule only).
fn validate_pedestrian_mass(
    rule: Option<String>,
    mass: Option<f64>,
) -> Result<Option<PedestrianMass>, Errors> {
    let rule =
        match (rule, mass) {
            (None, None) => return Ok(None),
            (None, Some(_)) => return Err(Error::input(
                "pedestrian_mass_kg",
                "given without pedestrian_mass: add \"pedestrian_mass\": \"include\" or \"auto\"",
            )
            .into()),
            (Some(rule), _) => rule,
        };
    let (rule, mass) = (
        PedestrianMassRule::parse(&rule).ok_or_else(|| {
            Error::input(
                "pedestrian_mass",
                format!("\"{rule}\" is not an option: allowed \"exclude\", \"include\", \"auto\""),
            )
        }),
        PEDESTRIAN_MASS_RANGE.check_optional("pedestrian_mass_kg", mass),
    )
        .all_ok()?;
    Ok(Some(PedestrianMass {
        rule,
        mass_per_pedestrian_kg: mass.unwrap_or(PEDESTRIAN_MASS_KG),
    }))
}

fn validate_target(raw: RawTarget) -> Result<Target, Errors> {
    match (raw.comfort_class, raw.a_limit_m_s2) {
        (Some(class), None) => {
            let no_lateral = match raw.lateral_a_limit_m_s2 {
                None => Ok(()),
                Some(_) => Err(Error::input(
                    "target.lateral_a_limit_m_s2",
                    "the comfort class gives the lateral limit too: give it with \"a_limit_m_s2\" only",
                )),
            };
            let parsed = match class.as_str() {
                "CL1" => Some(ComfortClass::CL1),
                "CL2" => Some(ComfortClass::CL2),
                "CL3" => Some(ComfortClass::CL3),
                _ => None,
            };
            let target = parsed.and_then(Target::of_comfort_class).ok_or_else(|| {
                Error::input(
                    "target.comfort_class",
                    format!("\"{class}\" is not a comfort class with a limit: allowed \"CL1\", \"CL2\", \"CL3\""),
                )
            });
            let ((), target) = (no_lateral, target).all_ok()?;
            Ok(target)
        }
        (None, limit @ Some(_)) => {
            let (vertical, lateral) = (
                TARGET_LIMIT_RANGE.check("target.a_limit_m_s2", limit),
                TARGET_LIMIT_RANGE
                    .check_optional("target.lateral_a_limit_m_s2", raw.lateral_a_limit_m_s2),
            )
                .all_ok()?;
            Ok(Target::of_limits(vertical, lateral))
        }
        _ => Err(Error::input(
            "target",
            "give exactly one of { \"comfort_class\": \"CL1\" | \"CL2\" | \"CL3\" } or { \"a_limit_m_s2\": x } (with \"lateral_a_limit_m_s2\": y for lateral modes)",
        )
        .into()),
    }
}

/// A mode's damper: its mass ratio, position (its check of the shape there
/// runs when the position is in the span) and tuning, every error gathered.
fn validate_tmd(
    at: &str,
    raw: RawTmd,
    bridge: &Footbridge,
    mode_index: usize,
) -> Result<DamperRequest, Errors> {
    let mode = &bridge.modes[mode_index];
    let (mass_ratio, position_m, tuning) = (
        TMD_MASS_RATIO_RANGE.check(&format!("{at}.mass_ratio"), raw.mass_ratio),
        validate_position(&format!("{at}.position_m"), raw.position_m, bridge, mode),
        validate_tuning(&format!("{at}.tuning"), raw.tuning, mode.direction),
    )
        .all_ok()?;
    Ok(DamperRequest {
        mass_ratio,
        position_m,
        tuning,
    })
}

/// A damper's `position_m` \[m\]: in the span, and not at a node of `mode`.
fn validate_position(
    field: &str,
    position_m: Option<f64>,
    bridge: &Footbridge,
    mode: &Mode,
) -> Result<f64, Error> {
    let position_m = Range::closed(0.0, bridge.length_m, "m").check(field, position_m)?;
    let shape = mode.shape.value(position_m, bridge.length_m);
    if shape.abs() < MIN_SHAPE_AT_DAMPER {
        return Err(Error::input(
            field,
            format!(
                "the mode shape is {shape:.3} there (|φ| < {MIN_SHAPE_AT_DAMPER}): a damper at a node does nothing; place it near an antinode"
            ),
        ));
    }
    Ok(position_m)
}

/// A damper's `tuning`: a name (not `crowd` on a lateral mode) or a given
/// point, whose two ratios are checked together.
fn validate_tuning(
    tuning_field: &str,
    raw: Option<serde_json::Value>,
    direction: Direction,
) -> Result<Tuning, Errors> {
    let tuning = match raw {
        None => {
            return Err(Error::input(
                tuning_field,
                "required: \"den_hartog\", \"warburton\", \"crowd\" or { \"frequency_ratio\": .., \"damping_ratio\": .. }",
            )
            .into())
        }
        Some(serde_json::Value::String(name)) => match name.as_str() {
            "den_hartog" => Tuning::DenHartog,
            "warburton" => Tuning::Warburton,
            "crowd" if direction == Direction::Lateral => {
                return Err(Error::input(
                    tuning_field,
                    "\"crowd\" minimises the M-GESM σ, which is vertical: a lateral mode's damper takes \"den_hartog\", \"warburton\" or { \"frequency_ratio\": .., \"damping_ratio\": .. }",
                )
                .into())
            }
            "crowd" => Tuning::Crowd,
            _ => {
                return Err(Error::input(
                    tuning_field,
                    format!("\"{name}\" is not a tuning: allowed \"den_hartog\", \"warburton\", \"crowd\" or {{ \"frequency_ratio\": .., \"damping_ratio\": .. }}"),
                )
                .into())
            }
        },
        Some(value @ serde_json::Value::Object(_)) => {
            let point: RawTuningPoint = serde_path_to_error::deserialize(value).map_err(|e| {
                let path = e.path().to_string();
                let field = if path.is_empty() || path == "." {
                    tuning_field.to_string()
                } else {
                    format!("{tuning_field}.{path}")
                };
                Error::input(field, e.inner().to_string())
            })?;
            let (frequency_ratio, damping_ratio) = (
                TMD_FREQUENCY_RATIO_RANGE.check(
                    &format!("{tuning_field}.frequency_ratio"),
                    point.frequency_ratio,
                ),
                TMD_DAMPING_RATIO_RANGE.check(
                    &format!("{tuning_field}.damping_ratio"),
                    point.damping_ratio,
                ),
            )
                .all_ok()?;
            Tuning::Given(TuningPoint {
                frequency_ratio,
                damping_ratio,
            })
        }
        Some(_) => {
            return Err(Error::input(
                tuning_field,
                "must be \"den_hartog\", \"warburton\", \"crowd\" or { \"frequency_ratio\": .., \"damping_ratio\": .. }",
            )
            .into())
        }
    };
    Ok(tuning)
}
