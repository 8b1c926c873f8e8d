//! What the commands write: a report as indented JSON, a file in `--out`.

use footbridge_crowd::error::Error;
use std::path::Path;

/// Writes `text` to `dir/name`: the path written, or an error naming `--out`.
pub fn write(dir: &Path, name: &str, text: &str) -> Result<String, Error> {
    let path = dir.join(name);
    std::fs::write(&path, text)
        .map_err(|e| Error::io("--out", format!("cannot write {}: {e}", path.display())))?;
    Ok(path.display().to_string())
}

/// `value` as indented JSON.
pub fn to_json(value: &impl serde::Serialize) -> Result<String, Error> {
    serde_json::to_string_pretty(value).map_err(|e| Error::internal("(report)", e.to_string()))
}
