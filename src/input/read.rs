//! Reading an input document's JSON into its raw types, serde's failures as
//! errors by field. A value of the wrong kind (a string where a number goes,
//! an unknown key) fails the reading where it is; every such value is named
//! by setting it aside (its key removed, a list entry made null) and reading
//! the document again, so one call names each of them beside the checks of
//! the values. Not here: the ranges and the meaning of the values (that is
//! `input`'s validation).

use crate::error::{Error, Errors};
use serde::de::DeserializeOwned;
use serde_json::Value;
use serde_path_to_error::{Path, Segment};

/// Most values of the wrong kind one document gets named (each costs a
/// reading of the document); past them the reading stops.
pub const MAX_SET_ASIDE: usize = 100;

/// A failure of serde as an input error: at its path, or `(document)` for a
/// syntax error without a place (a truncated document) or a failure at the top.
pub(super) fn path_error(e: &serde_path_to_error::Error<serde_json::Error>) -> Error {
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

/// `T` read from `document`, naming every value of the wrong kind in it:
/// `T` the document less those values, with their errors in the order of
/// the text (none when it reads at once). `Err` when a failure has no value
/// to set aside (a failure at the top, or one that setting aside made), or
/// past [`MAX_SET_ASIDE`]: the errors so far.
pub(super) fn read_naming_each<T: DeserializeOwned>(
    mut document: Value,
) -> Result<(T, Option<Errors>), Errors> {
    let mut named: Option<Errors> = None;
    loop {
        let failure = match serde_path_to_error::deserialize::<_, T>(&document) {
            Ok(raw) => return Ok((raw, named)),
            Err(failure) => failure,
        };
        let error = path_error(&failure);
        let placed = error.field != "(document)";
        let errors = match named {
            None => Errors::from(error),
            // a null left where a value was set aside fails again at the same place
            Some(errors) if errors.iter().any(|e| e.field == error.field) => return Err(errors),
            Some(mut errors) => {
                errors.push(error);
                errors
            }
        };
        if !placed || errors.count() > MAX_SET_ASIDE || !set_aside(&mut document, failure.path()) {
            return Err(errors);
        }
        named = Some(errors);
    }
}

/// The errors of a document's values of the wrong kind, then the errors of
/// checking the rest (`checked`) less those on the same fields (a value set
/// aside is missing to the checks).
pub(super) fn with_checks<T>(
    named: Option<Errors>,
    checked: Result<T, Errors>,
) -> Result<T, Errors> {
    let Some(named) = named else {
        return checked;
    };
    match checked {
        Ok(_) => Err(named),
        Err(more) => Err(joined(named, more)),
    }
}

/// `first`, then those of `more` on other fields than the ones `first` names.
pub(super) fn joined(first: Errors, more: Errors) -> Errors {
    let fields: Vec<String> = first.iter().map(|e| e.field.clone()).collect();
    let mut all = first;
    for error in more {
        if !fields.contains(&error.field) {
            all.push(error);
        }
    }
    all
}

/// Takes the value at `path` out of `document`: the key from its object, a
/// list entry made null; false if there is none (or it is null already).
fn set_aside(document: &mut Value, path: &Path) -> bool {
    let segments: Vec<&Segment> = path.iter().collect();
    let Some((last, parents)) = segments.split_last() else {
        return false;
    };
    let mut node = document;
    for segment in parents {
        let child = match (segment, node) {
            (Segment::Map { key }, Value::Object(map)) => map.get_mut(key),
            (Segment::Seq { index }, Value::Array(list)) => list.get_mut(*index),
            _ => None,
        };
        let Some(child) = child else {
            return false;
        };
        node = child;
    }
    match (last, node) {
        (Segment::Map { key }, Value::Object(map)) => map.shift_remove(key).is_some(),
        (Segment::Seq { index }, Value::Array(list)) => match list.get_mut(*index) {
            Some(entry) if !entry.is_null() => {
                *entry = Value::Null;
                true
            }
            _ => false,
        },
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::AllOk;
    use serde::Deserialize;
    use serde_json::json;

    #[derive(Debug, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Raw {
        a: Option<f64>,
        list: Option<Vec<Option<f64>>>,
        kinds: Option<Vec<u8>>,
    }

    fn fields(errors: &Errors) -> Vec<&str> {
        errors.fields()
    }

    #[test]
    fn a_document_that_reads_has_no_errors() {
        let (raw, named) = read_naming_each::<Raw>(json!({"a": 1, "list": [2, null]})).unwrap();
        assert_eq!(raw.a, Some(1.0));
        assert_eq!(raw.list, Some(vec![Some(2.0), None]));
        assert!(named.is_none());
    }

    #[test]
    fn every_value_of_the_wrong_kind_is_named_in_text_order() {
        // a string for a number, a string in a list of numbers, an unknown key: three
        // readings fail, each value is set aside, the fourth reads
        let document = json!({"list": [1, "two", 3], "a": "x", "b": 5});
        let (raw, named) = read_naming_each::<Raw>(document).unwrap();
        let named = named.unwrap();
        assert_eq!(fields(&named), ["list[1]", "a", "b"]);
        assert_eq!(
            named.first().message,
            "invalid type: string \"two\", expected f64"
        );
        assert!(named
            .iter()
            .last()
            .unwrap()
            .message
            .starts_with("unknown field `b`"));
        assert_eq!(
            raw,
            Raw {
                a: None,
                list: Some(vec![Some(1.0), None, Some(3.0)]),
                kinds: None
            }
        );
    }

    #[test]
    fn an_entry_that_cannot_be_null_stops_the_reading() {
        // kinds[0] is made null, which a u8 cannot be either: the reading stops there
        let errors = read_naming_each::<Raw>(json!({"kinds": ["x"], "a": "y"})).unwrap_err();
        assert_eq!(fields(&errors), ["kinds[0]"]);
        let errors = read_naming_each::<Raw>(json!([1])).unwrap_err();
        assert_eq!(fields(&errors), ["(document)"]);
    }

    #[test]
    fn past_the_most_set_aside_the_reading_stops() {
        let list: Vec<Value> = (0..MAX_SET_ASIDE + 10).map(|_| json!("x")).collect();
        let errors = read_naming_each::<Raw>(json!({ "list": list })).unwrap_err();
        assert_eq!(errors.count(), MAX_SET_ASIDE + 1);
    }

    #[test]
    fn the_checks_of_the_rest_follow_except_on_fields_set_aside() {
        let named = Some(Errors::from(Error::input("a", "invalid type")));
        let checked = vec![
            Err::<(), _>(Error::input("a", "required")),
            Err(Error::input("c", "out of range")),
        ]
        .all_ok();
        let errors = with_checks(named, checked).unwrap_err();
        assert_eq!(fields(&errors), ["a", "c"]);
        assert_eq!(errors.first().message, "invalid type");
        assert_eq!(with_checks(None, Ok(1)), Ok(1));
        let named = Some(Errors::from(Error::input("a", "invalid type")));
        assert_eq!(with_checks(named, Ok(1)).unwrap_err().fields(), ["a"]);
    }
}
