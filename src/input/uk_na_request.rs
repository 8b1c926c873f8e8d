//! `codes.uk_na` of the input: the UK NA check's request (NA.2.44), every
//! field validated with the one range checker.

use crate::error::{AllOk, Error, Errors, Range};
use crate::guidelines::uk_na::{
    self, k3_for_height, GivenEffectiveSpans, Loading, UkNaClass, UkNaRequest, CROWD_DENSITY_RANGE,
    HEIGHT_RANGE, JOGGERS_RANGE, K1_RANGE, K2_RANGE, K3_RANGE, K4_RANGE, MAX_GIVEN_EFFECTIVE_SPANS,
    WALKERS_RANGE,
};
use serde::Deserialize;

/// `codes.uk_na` as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawUkNa {
    class: Option<String>,
    k1: Option<f64>,
    k2: Option<f64>,
    k3: Option<f64>,
    k4: Option<f64>,
    height_m: Option<f64>,
    jogging: Option<bool>,
    walkers: Option<f64>,
    joggers: Option<f64>,
    crowd_density_ped_m2: Option<f64>,
    effective_spans_m: Option<Vec<Option<f64>>>,
}

/// `codes.uk_na`: the class (required); k₁-k₄ (1.0 each by default), k₃
/// given or read from `height_m` by Table NA.11 (not both); the jogging case
/// (on by default, NA.2.44.2(3)); the project's group sizes and crowd
/// density in place of the class's (NA.2.44.2(2)); the effective spans
/// given per mode (NA.2.44.4; each against its bridge's span in
/// `input::check_given_effective_spans`); each in its range.
pub(super) fn validate(raw: RawUkNa) -> Result<UkNaRequest, Errors> {
    let class = super::required_class::required_class(
        "codes.uk_na.class",
        raw.class.as_deref(),
        UkNaClass::parse,
        "UK NA bridge class",
        "\"A\", \"B\", \"C\", \"D\" (Table NA.7)",
    );
    let factor = |field: &str, range: Range, value: Option<f64>| match value {
        None => Ok(uk_na::FACTOR_DEFAULT),
        v => range.check(&format!("codes.uk_na.{field}"), v),
    };
    let (class, k1, k2, k3, k4, height, overrides, effective_spans) = (
        class,
        factor("k1", K1_RANGE, raw.k1),
        factor("k2", K2_RANGE, raw.k2),
        k3_of(raw.k3, raw.height_m),
        factor("k4", K4_RANGE, raw.k4),
        HEIGHT_RANGE.check_optional("codes.uk_na.height_m", raw.height_m),
        loading_overrides(raw.walkers, raw.joggers, raw.crowd_density_ped_m2),
        given_effective_spans(raw.effective_spans_m),
    )
        .all_ok()?;
    let class_loading = Loading::of_class(class);
    let (walkers, joggers, density) = overrides;
    Ok(UkNaRequest {
        class,
        loading: Loading {
            walkers: walkers.unwrap_or(class_loading.walkers),
            joggers: joggers.unwrap_or(class_loading.joggers),
            crowd_density_ped_m2: density.unwrap_or(class_loading.crowd_density_ped_m2),
        },
        jogging: raw.jogging.unwrap_or(true),
        k1,
        k2,
        k3,
        k3_height_m: height,
        k4,
        effective_spans_m: effective_spans,
    })
}

/// `codes.uk_na.effective_spans_m`: S_eff \[m\] by mode index, `null` where
/// the mode's shape gives it; at most one per mode the input may have.
fn given_effective_spans(given: Option<Vec<Option<f64>>>) -> Result<GivenEffectiveSpans, Error> {
    let mut spans = [None; MAX_GIVEN_EFFECTIVE_SPANS];
    let given = given.unwrap_or_default();
    if given.len() > MAX_GIVEN_EFFECTIVE_SPANS {
        return Err(Error::input(
            "codes.uk_na.effective_spans_m",
            format!(
                "{} values given: allowed at most {MAX_GIVEN_EFFECTIVE_SPANS}, one per mode of bridge.modes (null: S_eff from the mode's shape)",
                given.len()
            ),
        ));
    }
    spans[..given.len()].copy_from_slice(&given);
    Ok(spans)
}

/// k₃: given (`codes.uk_na.k3`), or Table NA.11's band of `height_m`, 1.0
/// by default; both given is an error.
fn k3_of(k3: Option<f64>, height_m: Option<f64>) -> Result<f64, Error> {
    match (k3, height_m) {
        (Some(_), Some(_)) => Err(Error::input(
            "codes.uk_na.height_m",
            "give k3 or height_m, not both: height_m sets k3 by Table NA.11 (> 8 m 0.7, 4-8 m 1.0, < 4 m 1.1)",
        )),
        (None, Some(h)) if HEIGHT_RANGE.contains(h) => Ok(k3_for_height(h)),
        (None, Some(_)) => Ok(uk_na::FACTOR_DEFAULT), // the height's own check reports it
        (k3, None) => match k3 {
            None => Ok(uk_na::FACTOR_DEFAULT),
            v => K3_RANGE.check("codes.uk_na.k3", v),
        },
    }
}

/// The project's walking and jogging group sizes and crowd density, each
/// where given (NA.2.44.2(2)).
#[allow(clippy::type_complexity)]
fn loading_overrides(
    walkers: Option<f64>,
    joggers: Option<f64>,
    density: Option<f64>,
) -> Result<(Option<u32>, Option<u32>, Option<f64>), Errors> {
    let count = |field: &str, range: Range, value: Option<f64>| {
        value
            .map(|v| {
                range
                    .check_whole(&format!("codes.uk_na.{field}"), Some(v))
                    .map(|n| n as u32)
            })
            .transpose()
    };
    (
        count("walkers", WALKERS_RANGE, walkers),
        count("joggers", JOGGERS_RANGE, joggers),
        CROWD_DENSITY_RANGE.check_optional("codes.uk_na.crowd_density_ped_m2", density),
    )
        .all_ok()
}
