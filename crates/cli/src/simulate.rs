//! `kick simulate`: the whole balanced kick against the simulated robot.

use crate::Reported;
use crate::plot;
use anyhow::{Context, Result, bail};
use clap::Args;
use kick_core::KickRequest;
use kick_core::engine::{ControllerKind, KickParams, PhaseRecord};
use kick_core::robot::{JointId, Joints, RobotModel};
use kick_core::sim::{SimSample, SimSummary, Simulation, simulate};
use nalgebra::Vector2;
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `kick simulate`.
#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// The kick request.
    #[command(flatten)]
    pub request: crate::plan::RequestArgs,
    /// The balancer: preview (cart-table preview control) or lqr.
    #[arg(long, default_value = "preview")]
    pub controller: ControllerKind,
    /// Motion cycle, s (0.012 for the NAO V6, 0.010 for older NAOs).
    #[arg(long)]
    pub dt: Option<f64>,
    /// Seed of the simulated sensor noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Kick parameters as JSON (missing fields take defaults; see `kick defaults`).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Write {summary, parameters, series} as one JSON object.
    #[arg(long, conflicts_with_all = ["csv", "compare"])]
    pub json: bool,
    /// Write the series as CSV.
    #[arg(long, conflicts_with = "compare")]
    pub csv: bool,
    /// Run both controllers on the same request and print both summaries side by side.
    #[arg(long)]
    pub compare: bool,
    /// Also write an SVG plot of the ZMP-y tracking of both controllers (the paper's Fig. 4).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// Loads kick parameters from a JSON file (defaults for missing fields).
pub fn load_params(path: Option<&PathBuf>) -> Result<KickParams> {
    let Some(path) = path else {
        return Ok(KickParams::default());
    };
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read parameters {}", path.display()))?;
    serde_json::from_str(&text).with_context(|| format!("invalid parameters in {}", path.display()))
}

fn joints_map(q: &Joints) -> Value {
    let mut m = Map::new();
    for (j, v) in q.iter() {
        m.insert(j.name().to_owned(), json!(v));
    }
    Value::Object(m)
}

fn v2(p: Option<Vector2<f64>>) -> Value {
    p.map_or(Value::Null, |p| json!([p.x, p.y]))
}

fn sample_json(s: &SimSample) -> Value {
    json!({
        "t": s.t,
        "phase": s.phase.name(),
        "q_cmd": joints_map(&s.q_cmd),
        "q_true": joints_map(&s.q_true),
        "qd_true": joints_map(&s.qd_true),
        "qdd_true": joints_map(&s.qdd_true),
        "q_est": joints_map(&s.q_est),
        "zmp_true": v2(s.zmp_true),
        "zmp_est": v2(s.zmp_est),
        "zmp_ref": [s.zmp_ref.x, s.zmp_ref.y],
        "zmp_cart_table": [s.zmp_cart_table.x, s.zmp_cart_table.y],
        "com": [s.com.x, s.com.y, s.com.z],
        "kick_foot": {
            "position": [s.kick_foot_position.x, s.kick_foot_position.y, s.kick_foot_position.z],
            "rotation": [s.kick_foot_rotation.x, s.kick_foot_rotation.y, s.kick_foot_rotation.z],
        },
        "support_margin": s.support_margin,
        "vertical_moment": s.vertical_moment,
        "double_support": s.double_support,
        "ik_clamped": s.ik_clamped,
    })
}

fn csv(sim: &Simulation) -> String {
    let mut out = String::new();
    let mut header = vec![
        "t".to_owned(),
        "phase".to_owned(),
        "zmp_true_x".to_owned(),
        "zmp_true_y".to_owned(),
        "zmp_est_x".to_owned(),
        "zmp_est_y".to_owned(),
        "zmp_ref_x".to_owned(),
        "zmp_ref_y".to_owned(),
        "zmp_cart_table_x".to_owned(),
        "zmp_cart_table_y".to_owned(),
        "com_x".to_owned(),
        "com_y".to_owned(),
        "com_z".to_owned(),
        "kick_foot_x".to_owned(),
        "kick_foot_y".to_owned(),
        "kick_foot_z".to_owned(),
        "kick_foot_roll".to_owned(),
        "kick_foot_pitch".to_owned(),
        "kick_foot_yaw".to_owned(),
        "support_margin".to_owned(),
        "vertical_moment".to_owned(),
        "double_support".to_owned(),
        "ik_clamped".to_owned(),
    ];
    for prefix in ["q_cmd", "q_true", "qd_true", "qdd_true", "q_est"] {
        for j in JointId::ALL {
            header.push(format!("{prefix}.{}", j.name()));
        }
    }
    let _ = writeln!(out, "{}", header.join(","));
    let num = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x}"));
    for s in &sim.samples {
        let mut row = vec![
            format!("{}", s.t),
            s.phase.name().to_owned(),
            num(s.zmp_true.map(|p| p.x)),
            num(s.zmp_true.map(|p| p.y)),
            num(s.zmp_est.map(|p| p.x)),
            num(s.zmp_est.map(|p| p.y)),
            format!("{}", s.zmp_ref.x),
            format!("{}", s.zmp_ref.y),
            format!("{}", s.zmp_cart_table.x),
            format!("{}", s.zmp_cart_table.y),
            format!("{}", s.com.x),
            format!("{}", s.com.y),
            format!("{}", s.com.z),
            format!("{}", s.kick_foot_position.x),
            format!("{}", s.kick_foot_position.y),
            format!("{}", s.kick_foot_position.z),
            format!("{}", s.kick_foot_rotation.x),
            format!("{}", s.kick_foot_rotation.y),
            format!("{}", s.kick_foot_rotation.z),
            format!("{}", s.support_margin),
            format!("{}", s.vertical_moment),
            u8::from(s.double_support).to_string(),
            u8::from(s.ik_clamped).to_string(),
        ];
        for q in [&s.q_cmd, &s.q_true, &s.qd_true, &s.qdd_true, &s.q_est] {
            for (_, v) in q.iter() {
                row.push(format!("{v}"));
            }
        }
        let _ = writeln!(out, "{}", row.join(","));
    }
    out
}

fn phases_text(phases: &[PhaseRecord]) -> Vec<String> {
    phases
        .iter()
        .map(|p| {
            format!(
                "{:<17} {:>6.3} s  ({:?})",
                p.phase.name(),
                p.duration,
                p.end
            )
        })
        .collect()
}

/// The summary as lines of text (one column).
fn summary_lines(s: &SimSummary) -> Vec<String> {
    let mut v = vec![
        format!("controller: {}", s.controller.name()),
        format!(
            "balanced: {}",
            if s.balanced {
                "yes".to_owned()
            } else {
                "NO — the true ZMP left the support polygon".to_owned()
            }
        ),
        format!(
            "min ZMP margin: {:.1} mm at t = {:.3} s",
            s.min_margin * 1e3,
            s.min_margin_time
        ),
        format!(
            "ZMP tracking error: RMS {:.1} mm, max {:.1} mm",
            s.rms_tracking_error * 1e3,
            s.max_tracking_error * 1e3
        ),
        format!("total time: {:.3} s ({} cycles)", s.total_time, s.cycles),
        format!(
            "foot speed at contact: {:.3} m/s (planned {:.3} m/s){}",
            s.contact_speed,
            s.planned_contact_speed,
            s.contact_time.map_or(
                " — the foot did not touch the ball".to_owned(),
                |t| format!(" at t = {t:.3} s")
            )
        ),
        if s.speed_reduced {
            format!(
                "speed: requested {:.3} m/s, reduced to {:.3} m/s",
                s.requested_speed, s.speed
            )
        } else {
            format!("speed: {:.3} m/s (as requested)", s.speed)
        },
        format!("max |vertical moment|: {:.3} N·m", s.max_vertical_moment),
        format!("clamped cycles (IK or joint limits): {}", s.clamped_cycles),
        "phases:".to_owned(),
    ];
    v.extend(phases_text(&s.phases).into_iter().map(|l| format!("  {l}")));
    v
}

fn run_one(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
    seed: u64,
) -> Result<Simulation> {
    match simulate(model, params, request, seed) {
        Ok(s) => Ok(s),
        Err(e) => {
            eprintln!("error: {e}");
            Err(Reported.into())
        }
    }
}

/// The parameters from `--params`, `--dt` and `--controller`.
fn prepare_params(args: &SimulateArgs) -> Result<KickParams> {
    let mut params = load_params(args.params.as_ref())?;
    if let Some(dt) = args.dt {
        if !(dt.is_finite() && dt > 0.0) {
            bail!("--dt must be a positive cycle time in seconds, got {dt}");
        }
        params.cycle_time = dt;
    }
    params.controller = args.controller;
    Ok(params)
}

/// Runs `kick simulate`.
///
/// # Errors
/// Invalid arguments or parameters, an infeasible request (reported on stderr, and as
/// `{"error": …}` with `--json`), or an unwritable plot file.
pub fn run(args: &SimulateArgs) -> Result<()> {
    let params = match prepare_params(args) {
        Ok(p) => p,
        Err(e) if args.json => {
            crate::output::line(&json!({ "error": format!("{e:#}") }).to_string())?;
            return Err(e);
        }
        Err(e) => return Err(e),
    };
    let request = args.request.request();
    let model = RobotModel::nao_v6();
    if args.json {
        return match simulate(&model, &params, &request, args.seed) {
            Ok(sim) => {
                let doc = json!({
                    "summary": sim.summary,
                    "parameters": sim.params,
                    "series": sim.samples.iter().map(sample_json).collect::<Vec<_>>(),
                });
                crate::output::line(&doc.to_string())?;
                write_plot(args, &model, &params, &request)
            }
            Err(e) => {
                crate::output::line(&json!({ "error": e.to_string() }).to_string())?;
                eprintln!("error: {e}");
                Err(Reported.into())
            }
        };
    }
    if args.compare {
        let mut columns = Vec::new();
        for controller in [ControllerKind::Preview, ControllerKind::Lqr] {
            let p = KickParams {
                controller,
                ..params
            };
            columns.push(summary_lines(
                &run_one(&model, &p, &request, args.seed)?.summary,
            ));
        }
        let width = columns[0]
            .iter()
            .map(|l| l.chars().count())
            .max()
            .unwrap_or(0)
            + 4;
        let rows = columns[0].len().max(columns[1].len());
        for i in 0..rows {
            let a = columns[0].get(i).map_or("", String::as_str);
            let b = columns[1].get(i).map_or("", String::as_str);
            let pad = width.saturating_sub(a.chars().count());
            crate::output::line(&format!("{a}{}{b}", " ".repeat(pad)))?;
        }
        return write_plot(args, &model, &params, &request);
    }
    let sim = run_one(&model, &params, &request, args.seed)?;
    if args.csv {
        crate::output::stdout(&csv(&sim))?;
    } else {
        for line in summary_lines(&sim.summary) {
            crate::output::line(&line)?;
        }
    }
    write_plot(args, &model, &params, &request)
}

fn write_plot(
    args: &SimulateArgs,
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
) -> Result<()> {
    let Some(path) = &args.plot else {
        return Ok(());
    };
    let mut runs = Vec::new();
    for controller in [ControllerKind::Lqr, ControllerKind::Preview] {
        let p = KickParams {
            controller,
            ..*params
        };
        runs.push(run_one(model, &p, request, args.seed)?);
    }
    let svg = plot::fig4_svg(&runs[0], &runs[1]);
    std::fs::write(path, svg).with_context(|| format!("cannot write {}", path.display()))?;
    eprintln!("wrote {}", path.display());
    Ok(())
}
