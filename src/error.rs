//! Input errors as values: the field path that is wrong and what is allowed.
//! Both boundaries (CLI, wasm) print these; nothing panics on bad input.

use serde::Serialize;
use std::fmt;

/// A rejected input: `field` is a JSON path such as `bridge.modes[0].damping_ratio`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InputError {
    pub field: String,
    pub message: String,
}

impl InputError {
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        InputError {
            field: field.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for InputError {}

/// The error envelope both boundaries emit: `{"error": {"field": ..., "message": ...}}`.
#[derive(Debug, Serialize)]
pub struct ErrorEnvelope<'a> {
    pub error: &'a InputError,
}
