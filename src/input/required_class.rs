//! A design code's class as the input names it (Sétra's class and comfort
//! level, the UK NA's bridge class): parsed, or an error naming the field
//! and the allowed classes.

use crate::error::Error;

/// A design code's required class, field `field`: `given` read by `parse`,
/// or an error naming the field and the `allowed` classes (what is given not
/// being "a `kind`").
pub(super) fn required_class<T>(
    field: &str,
    given: Option<&str>,
    parse: impl Fn(&str) -> Option<T>,
    kind: &str,
    allowed: &str,
) -> Result<T, Error> {
    match given {
        None => Err(Error::input(field, format!("required: one of {allowed}"))),
        Some(text) => parse(text).ok_or_else(|| {
            Error::input(
                field,
                format!("\"{text}\" is not a {kind}: allowed {allowed}"),
            )
        }),
    }
}
