//! `codes` of the input: the design codes asked for, each code's request
//! validated by name (Sétra's class and comfort level, AASHTO's and EN
//! 1995-2 Annex B's none, AISC Design Guide 11's setting; the UK NA's in
//! `uk_na_request`), every field named in its error.

use super::required_class::required_class;
use crate::error::{AllOk, Error, Errors};
use crate::guidelines::aashto::AashtoRequest;
use crate::guidelines::aisc_dg11::{AiscDg11Request, Setting};
use crate::guidelines::en1995_2::En1995Request;
use crate::guidelines::setra::{self, ComfortLevel, SetraClass, SetraRequest};
use crate::guidelines::DesignCodes;
use serde::Deserialize;

/// `codes` as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCodes {
    setra: Option<RawSetra>,
    uk_na: Option<super::uk_na_request::RawUkNa>,
    aashto: Option<RawAashto>,
    en1995_2: Option<RawEn1995>,
    aisc_dg11: Option<RawAiscDg11>,
}

/// `codes.aashto`: no options (`{}`).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAashto {}

/// `codes.setra` as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSetra {
    class: Option<String>,
    required_comfort: Option<String>,
}

/// `codes.en1995_2`: no options (`{}`); ζ is each mode's.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawEn1995 {}

/// `codes.aisc_dg11`: `setting`, `"outdoor"` (the default) or `"indoor"`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAiscDg11 {
    setting: Option<String>,
}

/// `codes.aisc_dg11`: the setting, outdoor by default.
fn validate_aisc_dg11(raw: RawAiscDg11) -> Result<AiscDg11Request, Error> {
    let Some(text) = raw.setting else {
        return Ok(AiscDg11Request::default());
    };
    Setting::parse(&text)
        .map(|setting| AiscDg11Request { setting })
        .ok_or_else(|| {
            Error::input(
                "codes.aisc_dg11.setting",
                format!("\"{text}\" is not a setting: allowed \"outdoor\", \"indoor\""),
            )
        })
}

/// `codes`: the design codes asked for, each validated by name (absent: none).
pub(super) fn validate_codes(raw: Option<RawCodes>) -> Result<DesignCodes, Errors> {
    let Some(raw) = raw else {
        return Ok(DesignCodes::default());
    };
    let (setra, uk_na, aisc_dg11) = (
        raw.setra.map(validate_setra).transpose(),
        raw.uk_na.map(super::uk_na_request::validate).transpose(),
        raw.aisc_dg11.map(validate_aisc_dg11).transpose(),
    )
        .all_ok()?;
    Ok(DesignCodes {
        setra,
        uk_na,
        aashto: raw.aashto.map(|RawAashto {}| AashtoRequest),
        en1995_2: raw.en1995_2.map(|RawEn1995 {}| En1995Request),
        aisc_dg11,
    })
}

/// `codes.setra`: the class (required) and the comfort level required (mean by default).
fn validate_setra(raw: RawSetra) -> Result<SetraRequest, Errors> {
    let class = required_class(
        "codes.setra.class",
        raw.class.as_deref(),
        SetraClass::parse,
        "Sétra class",
        "\"I\", \"II\", \"III\", \"IV\"",
    );
    let required_comfort = match raw.required_comfort.as_deref() {
        None => Ok(setra::DEFAULT_REQUIRED_COMFORT),
        Some(text) => ComfortLevel::parse_required(text).ok_or_else(|| {
            Error::input(
                "codes.setra.required_comfort",
                format!(
                    "\"{text}\" is not a Sétra comfort level: allowed \"maximum\", \"mean\", \"minimum\""
                ),
            )
        }),
    };
    let (class, required_comfort) = (class, required_comfort).all_ok()?;
    Ok(SetraRequest {
        class,
        required_comfort,
    })
}
