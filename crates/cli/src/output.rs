//! Where a command's output goes (standard output, or the file of `-o/--output`), written without
//! panicking when the reader goes away (`kick … | head`), and numbers written for people and
//! parsers alike (no `-0`, no 40-digit decimals).

use anyhow::{Context, Result};
use std::fs::File;
use std::io::{ErrorKind, Write};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};

/// The file of `-o/--output`, once opened.
static OUTPUT_FILE: OnceLock<Mutex<File>> = OnceLock::new();

/// Sends every later [`stdout`]/[`line`] to `path` (created or truncated now, so an unwritable path
/// is refused before any work).
///
/// # Errors
/// The file cannot be created.
pub fn to_file(path: &Path) -> Result<()> {
    let file = File::create(path).with_context(|| format!("cannot write {}", path.display()))?;
    // A second call (not made by the commands) keeps the first file.
    let _ = OUTPUT_FILE.set(Mutex::new(file));
    Ok(())
}

/// Checks that `path` can be written by creating it now (empty), so that a run does not end with
/// an unwritable path after its work and its other outputs.
///
/// # Errors
/// The file cannot be created.
pub fn check_writable(path: &PathBuf) -> Result<()> {
    File::create(path)
        .map(drop)
        .with_context(|| format!("cannot write {}", path.display()))
}

/// Writes `text` to the output. A closed pipe ends the output quietly (Ok); other write errors
/// are returned.
///
/// # Errors
/// Any I/O error except a broken pipe.
pub fn stdout(text: &str) -> std::io::Result<()> {
    if let Some(file) = OUTPUT_FILE.get() {
        let mut file = file
            .lock()
            .map_err(|_| std::io::Error::other("the output file lock is poisoned"))?;
        return file.write_all(text.as_bytes()).and_then(|()| file.flush());
    }
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == ErrorKind::BrokenPipe => Ok(()),
        r => r,
    }
}

/// Writes `text` and a newline to the output (see [`stdout`]).
///
/// # Errors
/// Any I/O error except a broken pipe.
pub fn line(text: &str) -> std::io::Result<()> {
    stdout(&format!("{text}\n"))
}

/// Magnitudes below this are written as 0 (rounding residue such as 3.7e-32 m, and −0).
pub const ZERO_BELOW: f64 = 1e-12;

/// `x` as written in CSV: 0 for |x| < [`ZERO_BELOW`] (and for −0), the shortest decimal that reads
/// back as `x` for 1e-6 ≤ |x| < 1e15, scientific notation (`1.5e-9`) outside; empty for a missing
/// or non-finite value (which the outputs do not contain; see `kick schema`).
#[must_use]
pub fn csv_number(x: f64) -> String {
    if !x.is_finite() {
        return String::new();
    }
    let x = clean(x);
    if x == 0.0 {
        "0".to_owned()
    } else if (1e-6..1e15).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// `x` with rounding residue removed: 0 for |x| < [`ZERO_BELOW`] (and for −0).
#[must_use]
pub fn clean(x: f64) -> f64 {
    if x.abs() < ZERO_BELOW { 0.0 } else { x }
}

/// `value` with every number cleaned ([`clean`]): what the JSON outputs write.
pub fn clean_json(value: &mut serde_json::Value) {
    use serde_json::Value;
    match value {
        Value::Number(n) => {
            if let Some(x) = n.as_f64()
                && !n.is_i64()
                && !n.is_u64()
                && let Some(c) = serde_json::Number::from_f64(clean(x))
            {
                *n = c;
            }
        }
        Value::Array(items) => items.iter_mut().for_each(clean_json),
        Value::Object(map) => map.values_mut().for_each(clean_json),
        _ => {}
    }
}

/// `value` as one line of JSON with its numbers cleaned ([`clean_json`]).
///
/// # Errors
/// `value` cannot be represented as JSON (a map with non-string keys).
pub fn json_line<T: serde::Serialize>(value: &T) -> Result<String> {
    let mut v = serde_json::to_value(value)?;
    clean_json(&mut v);
    Ok(v.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_without_residue_or_negative_zero() {
        assert_eq!(csv_number(-0.0), "0");
        assert_eq!(csv_number(3.69e-32), "0");
        assert_eq!(csv_number(0.1935), "0.1935");
        assert_eq!(csv_number(-25.5), "-25.5");
        assert_eq!(csv_number(1.5e-9), "1.5e-9");
        assert_eq!(csv_number(2e20), "2e20");
        assert_eq!(csv_number(f64::NAN), "");
        let mut v = serde_json::json!({"a": -0.0, "b": [3.69e-32, 1.25], "c": 7});
        clean_json(&mut v);
        assert_eq!(v.to_string(), r#"{"a":0.0,"b":[0.0,1.25],"c":7}"#);
    }
}
