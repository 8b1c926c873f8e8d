//! The paper's crowd scenario (Section 3.1): a deck L × B preceded by a
//! starting area 10 L long and B wide, 10 ρ B L pedestrians, walls on both
//! sides, everyone walking towards +x; or the steady scenario beside it
//! ([`super::steady`]), a ring that holds ρ from the start. Not where the
//! walkers start (see [`super::placement`]) nor the motion (see [`super::model`]).

use super::model::Corridor;
use crate::error::{Error, Range};
use serde::{Deserialize, Serialize};

/// Length of the starting area as a multiple of the deck length (paper §3.1).
pub const START_AREA_FACTOR: f64 = 10.0;
/// A track starts this far before the deck entrance \[m\]: at the fastest
/// desired speed (2.05 m/s) 5 s of walking is 10.25 m, so the 5-s moving
/// average of speed is warm when the pedestrian steps on the deck.
pub const RECORD_BEFORE_DECK_M: f64 = 12.0;

/// Where the walkers come from (`traffic.crowd.scenario`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ScenarioKind {
    /// The paper's §3.1: 10ρBL walkers from a starting area 10L long, the
    /// statistics over T_full.
    #[default]
    Paper,
    /// A ring holding ρ from the start, recorded after a warm-up over a
    /// window as long as the paper's T_full ([`super::steady`]).
    Steady,
}

impl ScenarioKind {
    /// The scenario of a name, or an error naming `field` and the allowed values.
    pub fn from_name(field: &str, name: Option<&str>) -> Result<Self, Error> {
        match name {
            Some("paper") => Ok(ScenarioKind::Paper),
            Some("steady") => Ok(ScenarioKind::Steady),
            _ => Err(Error::input(field, "allowed: \"paper\" or \"steady\"")),
        }
    }
}

/// One crowd cell of the paper's study: deck length, width and density.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrowdScenario {
    /// Deck length L \[m\].
    pub deck_length_m: f64,
    /// Deck width B, also of the starting area and the run-out \[m\].
    pub deck_width_m: f64,
    /// Crowd density ρ [ped/m²].
    pub density_ped_m2: f64,
    /// The paper's scenario or the steady one.
    pub kind: ScenarioKind,
}

/// Decks and densities the crowd model is built and calibrated for.
pub const CROWD_LENGTH_RANGE: Range = Range::closed(5.0, 500.0, "m");
pub const CROWD_WIDTH_RANGE: Range = Range::closed(1.0, 10.0, "m");
pub const CROWD_DENSITY_RANGE: Range = Range::closed(0.001, 2.5, "ped/m²");

impl CrowdScenario {
    /// Validates the ranges the model supports (the error names the field).
    pub fn new(deck_length_m: f64, deck_width_m: f64, density_ped_m2: f64) -> Result<Self, Error> {
        let check = |field: &str, value: f64, range: Range| {
            if range.contains(value) {
                Ok(())
            } else {
                Err(Error::input(
                    field,
                    format!(
                        "{value} is out of range for the crowd model: allowed {}",
                        range.describe()
                    ),
                ))
            }
        };
        check("bridge.length_m", deck_length_m, CROWD_LENGTH_RANGE)?;
        check("bridge.width_m", deck_width_m, CROWD_WIDTH_RANGE)?;
        check("densities_ped_m2", density_ped_m2, CROWD_DENSITY_RANGE)?;
        let scenario = CrowdScenario {
            deck_length_m,
            deck_width_m,
            density_ped_m2,
            kind: ScenarioKind::Paper,
        };
        if scenario.pedestrians() > 200_000 {
            return Err(Error::input(
                "densities_ped_m2",
                format!(
                    "{} pedestrians (10ρBL) is more than the crowd model's 200000",
                    scenario.pedestrians()
                ),
            ));
        }
        if scenario.pedestrians() < 1 {
            return Err(Error::input(
                "densities_ped_m2",
                "10ρBL rounds to no pedestrian",
            ));
        }
        Ok(scenario)
    }

    /// The same cell in scenario `kind`.
    pub fn with_kind(self, kind: ScenarioKind) -> Self {
        CrowdScenario { kind, ..self }
    }

    /// Number of pedestrians of the paper's scenario, 10 ρ B L rounded (paper §3.1).
    pub fn pedestrians(&self) -> usize {
        (START_AREA_FACTOR * self.density_ped_m2 * self.deck_width_m * self.deck_length_m).round()
            as usize
    }

    /// Np = ρ B L, the mean number on the deck (paper §3.1).
    pub fn deck_pedestrians(&self) -> f64 {
        self.density_ped_m2 * self.deck_width_m * self.deck_length_m
    }

    /// The walkway between the walls: starting area, deck and run-out are all B wide.
    pub fn corridor(&self) -> Corridor {
        Corridor {
            width_m: self.deck_width_m,
        }
    }

    /// Length of the starting area \[m\].
    pub fn start_area_length_m(&self) -> f64 {
        START_AREA_FACTOR * self.deck_length_m
    }
}
