//! `kick schema`: every field of every JSON output with its unit and meaning, and the fields
//! that may be absent (null) with the reason. A test runs the commands and checks that each
//! field they write is listed here and each field listed here is written, so the schema cannot
//! go stale.
//!
//! Conventions: SI units (m, s, rad, m/s, N, N·m); positions in the support-foot frame (origin on
//! the ground below the support ankle, x forward, y left, z up) unless a field says otherwise;
//! `[]` marks the elements of a list of lists or objects (a list of numbers, such as a position
//! [x, y, z], is one field), `<joint>` a key per joint (Aldebaran's names); names in
//! snake_case, and so are the values of `kind`, `phase`, `end`, `controller` and the feet.

use anyhow::Result;
use clap::Args;
use serde::Serialize;
use std::fmt::Write as _;

/// The table: one line per field, tab-separated: output, path, unit, when it is null, meaning
/// ("-" for none); lines starting with `#` are comments.
const TABLE: &str = include_str!("schema.tsv");

/// One field of a JSON output.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Field {
    /// The command whose JSON holds it: "plan", "simulate", "zmp" or "error" (every command).
    pub output: &'static str,
    /// Its path, e.g. `summary.physics.min_cop_margin`.
    pub path: &'static str,
    /// Unit ("m", "s", "rad", "deg", "m/s", "N", "N·m", "1" for ratios and counts, "bool",
    /// "text"; empty for an object).
    pub unit: &'static str,
    /// What it is.
    pub meaning: &'static str,
    /// When it is null, and why (empty: never null).
    pub null_when: &'static str,
}

/// Every field of every JSON output, from [`TABLE`].
///
/// # Errors
/// A line of the table without its five columns (a defect of the build, reported, not assumed).
pub fn fields() -> Result<Vec<Field>> {
    let none = |s: &'static str| if s == "-" { "" } else { s };
    TABLE
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|line| {
            let cols: Vec<&'static str> = line.split('\t').collect();
            let [output, path, unit, null_when, meaning] = cols.as_slice() else {
                anyhow::bail!("schema.tsv: {} columns in {line:?}, expected 5", cols.len());
            };
            Ok(Field {
                output,
                path,
                unit: none(unit),
                meaning,
                null_when: none(null_when),
            })
        })
        .collect()
}

/// Arguments of `kick schema`.
#[derive(Args, Debug)]
pub struct SchemaArgs {
    /// Write the schema as JSON (a list of {output, path, unit, meaning, null_when}).
    #[arg(long)]
    pub json: bool,
}

/// Runs `kick schema`.
///
/// # Errors
/// The output cannot be written.
pub fn run(args: &SchemaArgs) -> Result<()> {
    let fields = fields()?;
    if args.json {
        return Ok(crate::output::line(&serde_json::to_string(&fields)?)?);
    }
    let mut text = String::from(
        "JSON outputs of kick (SI units; positions in the support-foot frame: origin on the \
         ground below the support ankle, x forward, y left, z up; [] a list element, <joint> one \
         key per joint):\n",
    );
    let mut output = "";
    for field in &fields {
        if field.output != output {
            output = field.output;
            let _ = write!(text, "\n{output}:\n");
        }
        let _ = write!(
            text,
            "  {:<44} {:<9} {}",
            field.path, field.unit, field.meaning
        );
        if !field.null_when.is_empty() {
            let _ = write!(text, " (null when {})", field.null_when);
        }
        text.push('\n');
    }
    Ok(crate::output::stdout(&text)?)
}
