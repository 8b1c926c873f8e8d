//! The `chart` key of a `simulate` request (`{from_hz, to_hz, points}`)
//! and the modes a Monte Carlo design chart can sweep: a lateral mode only
//! without the walkers' feedback ([`super::chart`]).

use crate::assess::ChartRange;
use crate::bridge::{Direction, Mode};
use crate::error::{object_of, AllOk, Error, Errors};
use crate::warning::mode_number;

/// The `chart` key: `{from_hz, to_hz, points}` (every field named in its error).
pub fn parse_chart(value: Option<serde_json::Value>) -> Result<Option<ChartRange>, Errors> {
    let Some(value) = value else {
        return Ok(None);
    };
    let map = object_of(
        Some(&value),
        "chart",
        &["from_hz", "to_hz", "points"],
        "must be an object: { \"from_hz\": 1, \"to_hz\": 5, \"points\": 400 }",
        "unknown field: allowed `from_hz`, `to_hz`, `points`",
    )?;
    let number = |key: &str| {
        map.get(key)
            .ok_or_else(|| Error::input(format!("chart.{key}"), "required"))
            .and_then(|v| {
                v.as_f64()
                    .ok_or_else(|| Error::input(format!("chart.{key}"), "must be a number"))
            })
    };
    let points = number("points").and_then(|p| {
        crate::error::whole_number("chart.points", p)
            .map(|p| usize::try_from(p).unwrap_or(usize::MAX))
    });
    let (from_hz, to_hz, points) = (number("from_hz"), number("to_hz"), points).all_ok()?;
    let field = |short: &str| match short {
        "from" => "chart.from_hz".to_string(),
        "to" => "chart.to_hz".to_string(),
        other => format!("chart.{other}"),
    };
    ChartRange::new_all(from_hz, to_hz, points)
        .map(Some)
        .map_err(|errors| errors.map(|e| Error::input(field(&e.field), e.message)))
}

/// With a chart, every lateral mode of `modes` without the walkers'
/// feedback `feedback_n_s_m` (the chart filters a modal force that must not
/// depend on the response).
pub fn check_chart_modes(
    chart: Option<ChartRange>,
    modes: &[Mode],
    feedback_n_s_m: f64,
) -> Result<(), Error> {
    let lateral = modes.iter().position(|m| m.direction == Direction::Lateral);
    match (chart, lateral) {
        (Some(_), Some(index)) if feedback_n_s_m != 0.0 => Err(Error::input(
            "chart",
            format!(
                "mode {} is lateral and lateral_feedback_n_s_m is {feedback_n_s_m} N·s/m: with the walkers' feedback its modal force depends on its response, so one run's force cannot be swept over frequencies; set lateral_feedback_n_s_m to 0 or leave out chart",
                mode_number(index)
            ),
        )),
        _ => Ok(()),
    }
}
