//! A mode shape from a CSV text, as an FE program exports it: `x_m, phi` per
//! line (stations along the deck, equal or not) or one `phi` per line (equal
//! stations from x = 0 to x = L), `#` comments and one header line allowed,
//! values separated by commas, semicolons, tabs or spaces. The result is the
//! core's sampled shape (`{"samples": [...]}` at equal stations, normalised to
//! max |φ| = 1), so the assessment input keeps one shape format.
//!
//! Stations at unequal spacing are resampled: the piecewise-linear interpolant
//! of the given points, read at [`RESAMPLED_STATIONS`] equal stations (see
//! `docs/mode-shapes.md` for the error this makes). Every failure is an input
//! [`Error`] naming the field and the line, every bad line of a text at once
//! ([`parse_shape_csv_all`]). Not here: the physics of the shape (that is
//! `bridge::ModeShape`) or reading files (the boundaries do).

use crate::error::{AllOk, Error, Errors};
use serde::Serialize;

use super::MAX_SHAPE_SAMPLES;

/// The longest CSV text read \[bytes\] (256 KiB: 1 001 lines of two numbers
/// with 17 digits each take about 40 KiB; comments and headers fit beside).
pub const MAX_SHAPE_CSV_BYTES: usize = 256 * 1024;

/// The fewest stations a shape needs (as `samples`: x = 0, one inside, x = L).
pub const MIN_SHAPE_STATIONS: usize = 3;

/// How far the first x may be from 0 and the last from L, as a share of L
/// (0.1 %: an FE export printed to four digits of a 60 m span, 0.06 m).
pub const END_STATION_TOLERANCE: f64 = 1e-3;

/// How far a station may be from its equal-spacing place, as a share of the
/// spacing, for the stations to count as equal and be used as given.
pub const EQUAL_SPACING_TOLERANCE: f64 = 1e-3;

/// The equal stations unequally spaced points are resampled to: the most the
/// input allows, so the resampling error is the smallest the core can carry
/// (χ of Eq 14 is exact and takes about 2 ms at this size).
pub const RESAMPLED_STATIONS: usize = MAX_SHAPE_SAMPLES;

/// A mode shape read from CSV: the core's equal-station samples and what was done.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeFromCsv {
    /// φ at equal stations from x = 0 to x = L, normalised to max |φ| = 1.
    pub samples: Vec<f64>,
    /// The stations the text gave.
    pub stations: usize,
    /// Whether the text gave x (`x_m, phi`), else `phi` only.
    pub has_x: bool,
    /// Whether the given stations were unequal, so resampled to `samples.len()`.
    pub resampled: bool,
    /// What the reader should know (a skipped header, resampling, stretched ends).
    pub warnings: Vec<String>,
}

impl ShapeFromCsv {
    /// What both boundaries print: `{shape: {samples}, stations, has_x, resampled, warnings}`,
    /// its `shape` the input's `bridge.modes[i].shape` as it is.
    pub fn report(&self) -> ShapeCsvReport<'_> {
        ShapeCsvReport {
            shape: SamplesShape {
                samples: &self.samples,
            },
            stations: self.stations,
            has_x: self.has_x,
            resampled: self.resampled,
            warnings: &self.warnings,
        }
    }
}

/// A [`ShapeFromCsv`] as the boundaries print it.
#[derive(Debug, Serialize)]
pub struct ShapeCsvReport<'a> {
    pub shape: SamplesShape<'a>,
    pub stations: usize,
    pub has_x: bool,
    pub resampled: bool,
    pub warnings: &'a [String],
}

/// The input's sampled shape, `{"samples": [...]}`.
#[derive(Debug, Serialize)]
pub struct SamplesShape<'a> {
    pub samples: &'a [f64],
}

/// The parsed rows of a CSV text: its line numbers and values.
struct Rows {
    lines: Vec<usize>,
    values: Vec<Vec<f64>>,
    header_line: Option<usize>,
}

/// Reads a mode shape from `text` for a deck of span `length_m` \[m\]; errors
/// name `field` (e.g. `bridge.modes[0].shape`) and, for a line, its number:
/// the first error.
pub fn parse_shape_csv(text: &str, length_m: f64, field: &str) -> Result<ShapeFromCsv, Error> {
    Ok(parse_shape_csv_all(text, length_m, field)?)
}

/// [`parse_shape_csv`] with every error: each bad line (and each bad value of
/// it), then, once every line is read, the count of stations, and together
/// the all-zero phi and the stations' ends and order. A text over
/// [`MAX_SHAPE_CSV_BYTES`] is not read; a bad span leaves the stations unchecked.
pub fn parse_shape_csv_all(text: &str, length_m: f64, field: &str) -> Result<ShapeFromCsv, Errors> {
    if text.len() > MAX_SHAPE_CSV_BYTES {
        return Err(Error::input(
            field,
            format!(
                "the CSV text is {} bytes: allowed at most {MAX_SHAPE_CSV_BYTES} (256 KiB)",
                text.len()
            ),
        )
        .into());
    }
    let span = if length_m.is_finite() && length_m > 0.0 {
        Ok(length_m)
    } else {
        Err(Error::input(
            "bridge.length_m",
            "required before a CSV shape: the span L [m] the stations run along",
        ))
    };
    let (length_m, rows) = (span, read_rows(text, field)).all_ok()?;
    let stations = rows.values.len();
    if stations < MIN_SHAPE_STATIONS {
        return Err(Error::input(
            field,
            format!(
                "{stations} stations given: allowed {MIN_SHAPE_STATIONS} to {MAX_SHAPE_SAMPLES} \
                 (lines of `x_m, phi` or of `phi`)"
            ),
        )
        .into());
    }
    let has_x = rows.values[0].len() == 2;
    let phi: Vec<f64> = rows.values.iter().map(|v| v[v.len() - 1]).collect();
    let not_zero = if phi.iter().all(|v| *v == 0.0) {
        Err(Error::input(
            field,
            "all values of phi are zero: the mode shape needs a non-zero value",
        ))
    } else {
        Ok(())
    };
    let mut warnings = Vec::new();
    if let Some(line) = rows.header_line {
        warnings.push(format!("line {line} read as a header"));
    }
    let x = has_x.then(|| {
        let x: Vec<f64> = rows.values.iter().map(|v| v[0]).collect();
        check_stations(&x, &rows.lines, length_m, field, &mut warnings)
    });
    let ((), x) = (not_zero, x.transpose()).all_ok()?;
    let (samples, resampled) = match x {
        Some(x) if !equally_spaced(&x, length_m) => {
            warnings.push(format!(
                "{stations} stations at unequal spacing: resampled to {RESAMPLED_STATIONS} equal \
                 stations of the piecewise-linear shape"
            ));
            (resample_equal(&x, &phi, RESAMPLED_STATIONS), true)
        }
        _ => (phi, false),
    };
    Ok(ShapeFromCsv {
        samples: normalised(&samples),
        stations,
        has_x,
        resampled,
        warnings,
    })
}

/// The rows of `text`: comments and blank lines skipped, one header line (the
/// first content line, if none of its fields is a number) skipped, every row
/// with the same count of values (1 or 2), each a finite number; every bad
/// line's errors, reading stopped after [`MAX_SHAPE_SAMPLES`] lines of values.
fn read_rows(text: &str, field: &str) -> Result<Rows, Errors> {
    let mut rows = Rows {
        lines: Vec::new(),
        values: Vec::new(),
        header_line: None,
    };
    let mut bad = Vec::new();
    let mut value_lines = 0;
    for (index, raw_line) in text.lines().enumerate() {
        let line = index + 1;
        let content = raw_line.split('#').next().unwrap_or("").trim();
        if content.is_empty() {
            continue;
        }
        let at_line = |message: String| Error::input(field, format!("line {line}: {message}"));
        let fields = match split_fields(content) {
            Ok(fields) => fields,
            Err(message) => {
                bad.push(at_line(message));
                value_lines += 1;
                continue;
            }
        };
        let numbers: Vec<Option<f64>> = fields.iter().map(|f| parse_number(f)).collect();
        if value_lines == 0 && rows.header_line.is_none() && numbers.iter().all(Option::is_none) {
            rows.header_line = Some(line);
            continue;
        }
        value_lines += 1;
        match row_values(&fields, &numbers, rows.values.first(), &rows.lines) {
            Ok(values) if value_lines <= MAX_SHAPE_SAMPLES => {
                rows.lines.push(line);
                rows.values.push(values);
            }
            Ok(_) => {}
            Err(messages) => bad.extend(messages.into_iter().map(at_line)),
        }
        if value_lines > MAX_SHAPE_SAMPLES {
            bad.push(at_line(format!(
                "more than {MAX_SHAPE_SAMPLES} stations: allowed {MIN_SHAPE_STATIONS} to {MAX_SHAPE_SAMPLES}"
            )));
            break;
        }
    }
    Errors::from_vec(bad).map_or(Ok(rows), Err)
}

/// The values of one line's `fields` (`numbers` as read), or what is wrong
/// with it: too many values, a count unlike the first row's (`first`, on
/// line `lines[0]`), each value that is not a finite number.
fn row_values(
    fields: &[&str],
    numbers: &[Option<f64>],
    first: Option<&Vec<f64>>,
    lines: &[usize],
) -> Result<Vec<f64>, Vec<String>> {
    if fields.len() > 2 {
        return Err(vec![format!(
            "{} values: give `x_m, phi` or `phi` (decimal commas are not read: use a point)",
            fields.len()
        )]);
    }
    if let Some(first) = first.filter(|first| first.len() != fields.len()) {
        return Err(vec![format!(
            "{} value{} where line {} has {}: every line gives `x_m, phi` or every line `phi`",
            fields.len(),
            if fields.len() == 1 { "" } else { "s" },
            lines[0],
            first.len()
        )]);
    }
    let bad: Vec<String> = fields
        .iter()
        .zip(numbers)
        .filter_map(|(text, number)| match number {
            Some(v) if v.is_finite() => None,
            Some(_) => Some(format!("\"{text}\" is not a finite number")),
            None => Some(format!("\"{text}\" is not a number")),
        })
        .collect();
    if bad.is_empty() {
        Ok(numbers.iter().flatten().copied().collect())
    } else {
        Err(bad)
    }
}

/// The fields of one line: split at commas, semicolons or tabs when it has
/// any (an empty field is an error, one trailing separator is allowed), else
/// at runs of spaces.
fn split_fields(content: &str) -> Result<Vec<&str>, String> {
    let delimited = content.contains([',', ';', '\t']);
    if !delimited {
        return Ok(content.split_whitespace().collect());
    }
    let mut fields: Vec<&str> = content.split([',', ';', '\t']).map(str::trim).collect();
    if fields.len() > 1 && fields.last() == Some(&"") {
        fields.pop();
    }
    if fields.iter().any(|f| f.is_empty()) {
        return Err("an empty value between separators".to_string());
    }
    Ok(fields)
}

/// A field as a number: a decimal or exponent form (`-0.5`, `1e-3`), possibly
/// quoted; `None` for anything else (words, `1,5` was split before).
fn parse_number(field: &str) -> Option<f64> {
    let unquoted = field
        .strip_prefix('"')
        .and_then(|f| f.strip_suffix('"'))
        .unwrap_or(field)
        .trim();
    // Rust also reads "inf" and "NaN"; they are kept so the message can say "not finite"
    unquoted.parse::<f64>().ok()
}

/// The stations `x` \[m\] checked (the first within the tolerance of 0, the
/// last of L, strictly increasing: every error) and stretched to run exactly
/// from 0 to L.
fn check_stations(
    x: &[f64],
    lines: &[usize],
    length_m: f64,
    field: &str,
    warnings: &mut Vec<String>,
) -> Result<Vec<f64>, Errors> {
    let tolerance_m = END_STATION_TOLERANCE * length_m;
    let (first, last) = (x[0], x[x.len() - 1]);
    let mut bad = Vec::new();
    if first.abs() > tolerance_m {
        bad.push(format!(
            "line {}: the first station x = {first} m is not 0 (allowed within ±{tolerance_m} m, \
             0.1 % of L): stations run from 0 to L",
            lines[0]
        ));
    }
    for i in 1..x.len() {
        if x[i] <= x[i - 1] {
            bad.push(format!(
                "line {}: x = {} m is not greater than x = {} m on line {}: stations must increase",
                lines[i],
                x[i],
                x[i - 1],
                lines[i - 1]
            ));
        }
    }
    if (last - length_m).abs() > tolerance_m {
        bad.push(format!(
            "line {}: the last station x = {last} m is not the span L = {length_m} m (allowed \
             within ±{tolerance_m} m, 0.1 % of L)",
            lines[lines.len() - 1]
        ));
    }
    let bad = bad.into_iter().map(|message| Error::input(field, message));
    if let Some(errors) = Errors::from_vec(bad.collect()) {
        return Err(errors);
    }
    if first != 0.0 || last != length_m {
        warnings.push(format!(
            "stations from {first} m to {last} m stretched to run from 0 to L = {length_m} m"
        ));
    }
    Ok(x.iter()
        .map(|xi| (xi - first) * length_m / (last - first))
        .collect())
}

/// Whether every station of `x` (from 0 to L) is within
/// [`EQUAL_SPACING_TOLERANCE`] of a spacing of its equal place.
fn equally_spaced(x: &[f64], length_m: f64) -> bool {
    let spacing = length_m / (x.len() - 1) as f64;
    x.iter()
        .enumerate()
        .all(|(i, xi)| (xi - i as f64 * spacing).abs() <= EQUAL_SPACING_TOLERANCE * spacing)
}

/// The piecewise-linear interpolant of the points (`x` from 0 to L, strictly
/// increasing, `phi`) read at `count` equal stations from 0 to L.
pub fn resample_equal(x: &[f64], phi: &[f64], count: usize) -> Vec<f64> {
    let length_m = x[x.len() - 1];
    let mut segment = 0;
    (0..count)
        .map(|i| {
            let at = length_m * i as f64 / (count - 1) as f64;
            while segment + 2 < x.len() && x[segment + 1] < at {
                segment += 1;
            }
            let (x0, x1) = (x[segment], x[segment + 1]);
            let t = ((at - x0) / (x1 - x0)).clamp(0.0, 1.0);
            phi[segment] * (1.0 - t) + phi[segment + 1] * t
        })
        .collect()
}

/// `values` / max |values| (some value is non-zero).
fn normalised(values: &[f64]) -> Vec<f64> {
    let peak = values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    values.iter().map(|v| v / peak).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const FIELD: &str = "bridge.modes[0].shape";

    fn parse(text: &str, length_m: f64) -> Result<ShapeFromCsv, Error> {
        parse_shape_csv(text, length_m, FIELD)
    }

    fn message(text: &str, length_m: f64) -> String {
        let error = parse(text, length_m).unwrap_err();
        assert_eq!(error.field, FIELD);
        error.message
    }

    #[test]
    fn phi_per_line_is_used_as_given_and_normalised() {
        // 0, 2, 0 at x = 0, 30, 60 m → max |φ| = 2 → 0, 1, 0
        let shape = parse("0\n2\n0\n", 60.0).unwrap();
        assert_eq!(shape.samples, vec![0.0, 1.0, 0.0]);
        assert_eq!(
            (shape.stations, shape.has_x, shape.resampled),
            (3, false, false)
        );
        assert!(shape.warnings.is_empty());
    }

    #[test]
    fn every_separator_comments_and_a_header() {
        let text = "# two-span beam, mode 1\nx_m;phi\n0;0 # left support\n15\t-0.5\n30 , 1,\n45  0.5\n60,0\n";
        let shape = parse(text, 60.0).unwrap();
        assert_eq!(shape.samples, vec![0.0, -0.5, 1.0, 0.5, 0.0]);
        assert!(shape.has_x && !shape.resampled);
        assert_eq!(shape.warnings, vec!["line 2 read as a header".to_string()]);
    }

    #[test]
    fn unequal_stations_are_resampled_piecewise_linearly() {
        // a triangle with its peak at x = 20 m of a 60 m span, given at 0, 20, 60:
        // at an equal station x the interpolant is x/20 (x ≤ 20) or (60 − x)/40; 20 m is no
        // station of 1 001 (spacing 0.06 m), so the resampled peak is the larger of its neighbours',
        // 19.98/20 = 0.999 and 39.96/40 = 0.999, and the samples are normalised by it
        let shape = parse("0,0\n20,1\n60,0\n", 60.0).unwrap();
        assert!(shape.resampled);
        assert_eq!(shape.samples.len(), RESAMPLED_STATIONS);
        let spacing = 60.0 / (RESAMPLED_STATIONS - 1) as f64;
        for (i, value) in shape.samples.iter().enumerate() {
            let x = i as f64 * spacing;
            let expected = if x <= 20.0 {
                x / 20.0
            } else {
                (60.0 - x) / 40.0
            } / 0.999;
            assert!(
                (value - expected).abs() < 1e-12,
                "x = {x}: {value} vs {expected}"
            );
        }
    }

    #[test]
    fn ends_within_the_tolerance_are_stretched_to_the_span() {
        // 0.01 m and 59.97 m on a 60 m span (tolerance 0.06 m): stretched; equal after stretching
        let shape = parse("0.01,0\n29.99,1\n59.97,0\n", 60.0).unwrap();
        assert_eq!(shape.samples, vec![0.0, 1.0, 0.0]);
        assert!(!shape.resampled);
        assert!(shape.warnings[0].contains("stretched"));
    }

    #[test]
    fn errors_name_the_line() {
        assert_eq!(
            message("0\n0.5\n\n# c\n1\n0.5\nabc\n0\n", 60.0),
            "line 7: \"abc\" is not a number"
        );
        assert_eq!(
            message("0\n1\ninf\n", 60.0),
            "line 3: \"inf\" is not a finite number"
        );
        assert!(message("0,0\n30\n60,0\n", 60.0).starts_with("line 2: 1 value where line 1 has 2"));
        assert!(message("0;1,5\n", 60.0).starts_with("line 1: 3 values"));
        assert!(message("0,,1\n", 60.0).starts_with("line 1: an empty value"));
        assert!(message("0,0\n30,1\n30,0.5\n60,0\n", 60.0)
            .starts_with("line 3: x = 30 m is not greater than x = 30 m on line 2"));
        assert!(message("1,0\n30,1\n60,0\n", 60.0)
            .starts_with("line 1: the first station x = 1 m is not 0"));
        assert!(message("0,0\n30,1\n50,0\n", 60.0)
            .starts_with("line 3: the last station x = 50 m is not the span L = 60 m"));
    }

    #[test]
    fn every_bad_line_and_station_is_named_at_once() {
        let messages = |text: &str| -> Vec<String> {
            let errors = parse_shape_csv_all(text, 60.0, FIELD).unwrap_err();
            errors.iter().map(|e| e.message.clone()).collect()
        };
        assert_eq!(
            messages("0\nabc\n1\ninf\n0\n"),
            [
                "line 2: \"abc\" is not a number",
                "line 4: \"inf\" is not a finite number"
            ]
        );
        // all φ zero, the first station 1 m from 0, 30 m twice, the last 10 m short of L = 60 m
        let stations = messages("1,0\n30,0\n30,0\n50,0\n");
        assert_eq!(stations.len(), 4, "{stations:?}");
        assert!(stations[0].starts_with("all values of phi are zero"));
        assert!(stations[1].starts_with("line 1: the first station x = 1 m is not 0"));
        assert!(stations[2].starts_with("line 3: x = 30 m is not greater than x = 30 m on line 2"));
        assert!(
            stations[3].starts_with("line 4: the last station x = 50 m is not the span L = 60 m")
        );
        // no span and a bad line: both; the stations wait for the span
        let errors = parse_shape_csv_all("0,0\nabc,1\n60,0\n", f64::NAN, FIELD).unwrap_err();
        assert_eq!(errors.fields(), ["bridge.length_m", FIELD]);
        // reading stops after 1 001 lines of values, bad ones too: 1 002 lines of three values
        // read, each an error, and the line over the limit a second one
        let bad_lines = "1,2,3\n".repeat(MAX_SHAPE_SAMPLES + 5);
        let errors = parse_shape_csv_all(&bad_lines, 60.0, FIELD).unwrap_err();
        assert_eq!(errors.count(), MAX_SHAPE_SAMPLES + 2);
        assert!(errors
            .iter()
            .last()
            .unwrap()
            .message
            .starts_with("line 1002: more than 1001"));
    }

    #[test]
    fn counts_sizes_and_zeros_are_limited() {
        assert!(message("0\n1\n", 60.0).starts_with("2 stations given: allowed 3 to 1001"));
        assert!(message("x,phi\n", 60.0).starts_with("0 stations given"));
        assert!(message("0\n0\n0\n", 60.0).starts_with("all values of phi are zero"));
        let too_many: String = (0..1002).map(|i| format!("{}\n", i % 7)).collect();
        assert!(message(&too_many, 60.0).starts_with("line 1002: more than 1001 stations"));
        let exactly: String = (0..1001).map(|i| format!("{}\n", i % 7)).collect();
        assert_eq!(parse(&exactly, 60.0).unwrap().samples.len(), 1001);
        let huge = "#".repeat(MAX_SHAPE_CSV_BYTES + 1);
        assert!(message(&huge, 60.0).contains("allowed at most 262144"));
        let error = parse("0\n1\n0\n", f64::NAN).unwrap_err();
        assert_eq!(error.field, "bridge.length_m");
    }
}
