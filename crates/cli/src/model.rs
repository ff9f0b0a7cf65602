//! `kick model`: the NAO model as URDF or JSON.

use anyhow::{Context, Result};
use clap::Args;
use kick_core::robot::urdf::{describe, to_urdf};
use kick_core::robot::{NaoVersion, RobotModel};
use std::path::PathBuf;

/// Arguments of `kick model`.
#[derive(Args, Debug)]
#[command(group(clap::ArgGroup::new("format").required(true).args(["urdf", "json"])))]
pub struct ModelArgs {
    /// Write the model as URDF (links with inertials, joint limits, <mimic> for RHipYawPitch,
    /// fixed l_sole/r_sole frames).
    #[arg(long)]
    pub urdf: bool,
    /// Write the model as JSON (joints, links, masses, COMs, inertias, limits, sole polygons).
    #[arg(long)]
    pub json: bool,
    /// Robot version: v6 (default) or v5.
    #[arg(long = "robot", default_value = "v6")]
    pub version: NaoVersion,
    /// Write to this file instead of stdout.
    #[arg(long, short)]
    pub output: Option<PathBuf>,
}

/// Runs `kick model`.
///
/// # Errors
/// If the output cannot be written.
pub fn run(args: &ModelArgs) -> Result<()> {
    let model = RobotModel::nao(args.version);
    let text = if args.urdf {
        to_urdf(&model)
    } else {
        let mut t = serde_json::to_string_pretty(&describe(&model))?;
        t.push('\n');
        t
    };
    match &args.output {
        Some(path) => std::fs::write(path, text)
            .with_context(|| format!("cannot write {}", path.display()))?,
        None => crate::output::stdout(&text)?,
    }
    Ok(())
}
