//! `kick`: plan, simulate and export NAO kicks from the shell (JSON and CSV out).
//!
//! Every quantity is in SI units in the support-foot frame (origin on the ground below the support
//! ankle, x forward, y left, z up); angles on the command line are in degrees.
//!
//! Exit status: 0 done; 1 the input was refused (out of range, infeasible, an unreadable or
//! invalid file) or an output could not be written; 2 the command line cannot be parsed. Errors go
//! to standard error as `error: …`; with `--json` (and always for `zmp` and `defaults`) also to
//! standard output as `{"error": "…", "kind": "refused" | "usage"}`. A refused kick adds
//! `hint: …` (where the ball could be instead) and `"suggested_ball": [x, y]`.

use kick_cli::refusal::Refusal;
use kick_cli::{coverage, model, output, plan, schema, simulate, study, zmp};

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
    /// Every field of every JSON output: unit, meaning, and when it may be null.
    Schema(schema::SchemaArgs),
    /// Monte Carlo kick studies on the physics plant under realistic variation (the paper's
    /// Fig. 5 with --study fig5): launch direction and distance per cell, fall rate, share
    /// balanced; sensitivity to each source of variation.
    Study(study::StudyArgs),
}

/// Arguments of `kick defaults`.
#[derive(clap::Args, Debug)]
struct DefaultsArgs {
    /// Robot version: v6 (default) or v5 (its 10 ms cycle).
    #[arg(long = "robot", default_value = "v6")]
    robot: kick_core::robot::NaoVersion,
}

/// Exit status of a refused input (a value out of range, an infeasible kick, an unreadable or
/// invalid file) or an output that could not be written.
const EXIT_REFUSED: u8 = 1;
/// Exit status of a command line that cannot be parsed (unknown flag, missing argument, a value
/// of the wrong type).
const EXIT_USAGE: u8 = 2;
/// The longest error message echoed, in characters (a 10 MB argument is not echoed back whole).
const MAX_MESSAGE_CHARS: usize = 300;

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Plan(args) => plan::run(&args),
        Command::Model(args) => model::run(&args),
        Command::Simulate(args) => simulate::run(&args),
        Command::Zmp(args) => zmp::run(&args),
        Command::Coverage(args) => coverage::run(&args),
        Command::Schema(args) => schema::run(&args),
        Command::Study(args) => study::run(&args),
        Command::Defaults(args) => {
            let params = kick_core::engine::KickParams::defaults_for(args.robot);
            output::line(&serde_json::to_string_pretty(&params)?)?;
            Ok(())
        }
    }
}

/// Whether errors go to standard output as JSON as well: with `--json`, and for the commands
/// whose output is always JSON (`zmp`, `defaults`).
fn wants_json_errors(args: &[std::ffi::OsString]) -> bool {
    args.iter().skip(1).any(|a| a == "--json")
        || args
            .iter()
            .skip(1)
            .find(|a| !a.to_string_lossy().starts_with('-'))
            .is_some_and(|a| a == "zmp" || a == "defaults")
}

/// Reports an error: `error: …` on standard error and, for JSON output,
/// `{"error": message, "kind": "usage"|"refused"}` on standard output.
fn report(message: &str, kind: &str, json: bool) {
    report_refusal(message, kind, None, json);
}

/// [`report`], with a refused kick's hint (`hint: …` on standard error) and suggested ball
/// (`"suggested_ball": [x, y]` in the JSON).
fn report_refusal(message: &str, kind: &str, refusal: Option<&Refusal>, json: bool) {
    let message = kick_core::display::clip(message.trim(), MAX_MESSAGE_CHARS);
    eprintln!("error: {message}");
    if let Some(hint) = refusal.and_then(|r| r.hint.as_ref()) {
        eprintln!("hint: {hint}");
    }
    if json {
        let mut doc = serde_json::json!({ "error": message, "kind": kind });
        if let Some(b) = refusal.and_then(|r| r.suggested_ball) {
            doc["suggested_ball"] = serde_json::json!([b.x, b.y]);
        }
        // Nothing more can be reported if standard output is gone.
        let _ = output::line(&doc.to_string());
    }
}

fn main() -> ExitCode {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    let json = wants_json_errors(&args);
    let cli = match Cli::try_parse_from(&args) {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                let _ = e.print();
                return ExitCode::from(EXIT_USAGE);
            }
            // clap's first line is the reason; its usage lines follow on standard error.
            let rendered = e.render().to_string();
            let reason = rendered
                .lines()
                .next()
                .unwrap_or("invalid command line")
                .trim_start_matches("error: ");
            let usage = rendered
                .lines()
                .find(|l| l.starts_with("Usage:"))
                .unwrap_or("");
            report(&format!("{reason}\n{usage}"), "usage", json);
            return ExitCode::from(EXIT_USAGE);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            report_refusal(&format!("{e:#}"), "refused", e.downcast_ref(), json);
            ExitCode::from(EXIT_REFUSED)
        }
    }
}
