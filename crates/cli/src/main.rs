//! `kick`: plan, simulate and export NAO kicks from the shell (JSON and CSV out).
//!
//! Every quantity is in SI units in the support-foot frame (origin on the ground below the support
//! ankle, x forward, y left, z up); angles on the command line are in degrees.

mod coverage;
mod model;
mod output;
mod plan;
mod plot;
mod simulate;
mod zmp;

use anyhow::Result;
use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Kick Studio on the command line: design, balance and simulate kicks for the NAO.
#[derive(Parser, Debug)]
#[command(name = "kick", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Plan the kick-foot trajectory (paper Section 2): reference points, B-spline, reachability.
    Plan(plan::PlanArgs),
    /// Simulate the whole balanced kick (paper Section 3) against the simulated robot.
    Simulate(simulate::SimulateArgs),
    /// Export the robot model as URDF or JSON.
    Model(model::ModelArgs),
    /// Inverse-dynamics ZMP, ground wrench and ZMP derivatives of joint states (JSON in, JSON out).
    Zmp(zmp::ZmpArgs),
    /// Print the default kick parameters as JSON (a starting point for --params).
    Defaults(DefaultsArgs),
    /// Run a grid of kick requests: the share balanced on both plants with both controllers, and
    /// why the others are refused or fail (the coverage benchmark).
    Coverage(coverage::CoverageArgs),
}

/// Arguments of `kick defaults`.
#[derive(clap::Args, Debug)]
struct DefaultsArgs {
    /// Robot version: v6 (default) or v5 (its 10 ms cycle).
    #[arg(long = "robot", default_value = "v6")]
    robot: kick_core::robot::NaoVersion,
}

/// An error already reported to the user (message printed); only the exit code remains.
#[derive(Debug)]
pub struct Reported;

impl std::fmt::Display for Reported {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("reported")
    }
}

impl std::error::Error for Reported {}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Plan(args) => plan::run(&args),
        Command::Model(args) => model::run(&args),
        Command::Simulate(args) => simulate::run(&args),
        Command::Zmp(args) => zmp::run(&args),
        Command::Coverage(args) => coverage::run(&args),
        Command::Defaults(args) => {
            let params = kick_core::engine::KickParams::defaults_for(args.robot);
            output::line(&serde_json::to_string_pretty(&params)?)?;
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.is::<Reported>() => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
