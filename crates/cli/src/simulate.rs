//! `kick simulate`: the whole balanced kick against the simulated robot.

use crate::plot;
use crate::refusal::Refusal;
use crate::simulate_text::summary_lines;
use anyhow::{Context, Result, bail};
use clap::Args;
use kick_core::KickRequest;
use kick_core::engine::{ControllerKind, KickParams};
use kick_core::robot::{JointId, Joints, NaoVersion, RobotModel};
use kick_core::sim::world::WorldSample;
use kick_core::sim::{SimSample, Simulation, Simulator, simulate};
use kick_physics::PhysicsPlant;
use nalgebra::Vector2;
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::PathBuf;

/// The simulated robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PlantKind {
    /// Rigid-body physics (rapier): a free-floating robot on its sole contacts, torque-limited
    /// servos, a ball that flies; every verdict at every 1 ms substep.
    Physics,
    /// The servo model: the support sole welded to the floor, joints following their commands
    /// through delay, lag and velocity limit; the ZMP judged at the cycles.
    Servo,
}

/// Arguments of `kick simulate`.
#[allow(clippy::struct_excessive_bools)] // command-line switches
#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// The kick request.
    #[command(flatten)]
    pub request: crate::plan::RequestArgs,
    /// The balancer: preview (cart-table preview control) or lqr.
    #[arg(long, default_value = "preview")]
    pub controller: ControllerKind,
    /// Motion cycle, s, 0.002 … 0.03 (default: the robot's, 0.012 for the NAO V6, 0.010 for the
    /// V5); the servo delay and the balancers' horizons keep their durations.
    #[arg(long, allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// Robot version: v6 (default) or v5 (its model, and its 10 ms cycle unless --dt or the
    /// parameter file sets one).
    #[arg(long = "robot", default_value = "v6")]
    pub robot: NaoVersion,
    /// Seed of the simulated sensor noise, 0 … 18446744073709551615.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    pub seed: u64,
    /// Kick parameters as JSON (missing fields take the robot's defaults; see `kick defaults`).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Write {summary, parameters, series} as one JSON object (SI units; see `kick schema`).
    #[arg(long, conflicts_with_all = ["csv", "compare"])]
    pub json: bool,
    /// Write the output to this file instead of standard output.
    #[arg(long, short)]
    pub output: Option<PathBuf>,
    /// Write the series as CSV.
    #[arg(long, conflicts_with = "compare")]
    pub csv: bool,
    /// Run both controllers on the same request and print both summaries side by side.
    #[arg(long)]
    pub compare: bool,
    /// Also write an SVG plot of the ZMP-y tracking of both controllers (the paper's Fig. 4).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// The simulated robot: physics (rigid bodies, contacts, ball) or servo (the servo model
    /// with the support sole welded to the floor).
    #[arg(long, value_enum, default_value = "physics")]
    pub plant: PlantKind,
    /// Physics plant: write the world as a MuJoCo model (MJCF) to this file.
    #[arg(long)]
    pub mjcf: Option<PathBuf>,
    /// Physics plant: write the servo targets of every substep as CSV to this file (replay them
    /// as MuJoCo's ctrl on the --mjcf model, from its keyframe "start").
    #[arg(long)]
    pub ctrl_csv: Option<PathBuf>,
    /// Print only the run's digest (16 hex digits): equal digests are bit-identical runs, e.g.
    /// on two machines, or natively and in the browser app.
    #[arg(long, conflicts_with_all = ["json", "csv", "compare"])]
    pub digest: bool,
}

/// Loads kick parameters from a JSON file; missing fields take the defaults of the robot
/// `version` ([`KickParams::defaults_for`]: e.g. the V5's 10 ms cycle).
///
/// # Errors
/// The file cannot be read, is larger than [`MAX_PARAMS_BYTES`], or [`parse_params`] refuses it.
pub fn load_params(path: Option<&PathBuf>, version: NaoVersion) -> Result<KickParams> {
    let defaults = KickParams::defaults_for(version);
    let Some(path) = path else {
        return Ok(defaults);
    };
    let size = std::fs::metadata(path)
        .with_context(|| format!("cannot read parameters {}", path.display()))?
        .len();
    if size > MAX_PARAMS_BYTES {
        bail!(
            "parameters {}: {size} bytes, more than the {MAX_PARAMS_BYTES} a parameter file may have",
            path.display()
        );
    }
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read parameters {}", path.display()))?;
    parse_params(&text, version).with_context(|| format!("parameters {}", path.display()))
}

/// The largest parameter file read, bytes (the defaults take about 4 kB).
pub const MAX_PARAMS_BYTES: u64 = 1 << 20;

/// Kick parameters from JSON text over the defaults of `version`, every field checked: a field
/// of the wrong type or unknown is named by its path (`plant.delay_cycles`), a value out of range
/// with its valid range ([`check_params`]).
///
/// # Errors
/// Not JSON, not an object, a field unknown, of the wrong type or out of range.
pub fn parse_params(text: &str, version: NaoVersion) -> Result<KickParams> {
    let given: Value =
        serde_json::from_str(text).map_err(|e| anyhow::anyhow!("not valid JSON: {e}"))?;
    if !given.is_object() {
        bail!(
            "expected a JSON object of parameters (see `kick defaults`), got {}",
            json_kind(&given)
        );
    }
    let mut merged = serde_json::to_value(KickParams::defaults_for(version))?;
    overlay(&mut merged, given);
    let params: KickParams = serde_path_to_error::deserialize(merged).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        // serde_json's own position refers to the merged document, not to the file: drop it.
        anyhow::anyhow!(
            "{}: {}",
            kick_core::display::clip(&path, 80),
            kick_core::display::short_serde_message(&inner.to_string(), "`kick defaults`")
        )
    })?;
    check_params(&params, version)?;
    Ok(params)
}

/// Every check a parameter set must pass before a kick is planned: the engine's ranges
/// ([`KickParams::validate`]), the planner's, the stand posture's (head and arm angles within
/// their limits, a reachable COM height) and the preview controller's.
///
/// # Errors
/// The first parameter out of range, named by its path with the valid range.
pub fn check_params(params: &KickParams, version: NaoVersion) -> Result<()> {
    params.validate()?;
    params.planner.validate().map_err(|e| match e {
        kick_core::PlanError::InvalidParameter {
            name,
            value,
            expected,
        } => anyhow::anyhow!(
            "invalid kick parameter planner.{name} = {}: {expected}",
            kick_core::display::Num(value)
        ),
        e => e.into(),
    })?;
    let model = RobotModel::nao(version);
    kick_core::robot::posture::stand_posture(&model, &params.stand)?;
    kick_core::control::preview::PreviewGains::design(
        params.cycle_time,
        params.stand.com_height,
        &params.preview,
    )?;
    Ok(())
}

/// The JSON type of `v`, for messages.
fn json_kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// Writes every field of `given` over `base`, recursively for objects (so a file that sets one
/// field of a group keeps the group's other defaults).
fn overlay(base: &mut Value, given: Value) {
    match (base, given) {
        (Value::Object(b), Value::Object(g)) => {
            for (k, v) in g {
                match b.get_mut(&k) {
                    Some(slot) => overlay(slot, v),
                    None => {
                        b.insert(k, v);
                    }
                }
            }
        }
        (slot, v) => *slot = v,
    }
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
    let mut v = json!({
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
    });
    if let (Some(w), Value::Object(map)) = (&s.world, &mut v) {
        map.insert("world".to_owned(), world_json(w));
    }
    v
}

fn world_json(w: &WorldSample) -> Value {
    json!({
        "ball_position": [w.ball_position.x, w.ball_position.y, w.ball_position.z],
        "cop": v2(w.cop),
        "foot_cop": [v2(w.foot_cop[0]), v2(w.foot_cop[1])],
        "foot_force": w.foot_force,
        "fsr": w.fsr,
        "ground_force": w.ground_force,
        "torso_position": [w.torso_position.x, w.torso_position.y, w.torso_position.z],
        "torso_rotation": [w.torso_rotation.x, w.torso_rotation.y, w.torso_rotation.z],
        "support_sole_position": [
            w.support_sole_position.x,
            w.support_sole_position.y,
            w.support_sole_position.z
        ],
        "support_sole_rotation": [
            w.support_sole_rotation.x,
            w.support_sole_rotation.y,
            w.support_sole_rotation.z
        ],
    })
}

/// The CSV columns of the physics world (after the joint columns), each named with its SI unit.
const WORLD_COLUMNS: [&str; 26] = [
    "ball_x_m",
    "ball_y_m",
    "ball_z_m",
    "cop_x_m",
    "cop_y_m",
    "fsr.LFoot.FrontLeft_N",
    "fsr.LFoot.FrontRight_N",
    "fsr.LFoot.RearLeft_N",
    "fsr.LFoot.RearRight_N",
    "fsr.RFoot.FrontLeft_N",
    "fsr.RFoot.FrontRight_N",
    "fsr.RFoot.RearLeft_N",
    "fsr.RFoot.RearRight_N",
    "ground_force_N",
    "torso_x_m",
    "torso_y_m",
    "torso_z_m",
    "torso_roll_rad",
    "torso_pitch_rad",
    "torso_yaw_rad",
    "support_sole_x_m",
    "support_sole_y_m",
    "support_sole_z_m",
    "support_sole_roll_rad",
    "support_sole_pitch_rad",
    "support_sole_yaw_rad",
];

fn csv(sim: &Simulation) -> String {
    let mut out = String::new();
    let mut header = vec![
        "t_s".to_owned(),
        "phase".to_owned(),
        "zmp_true_x_m".to_owned(),
        "zmp_true_y_m".to_owned(),
        "zmp_est_x_m".to_owned(),
        "zmp_est_y_m".to_owned(),
        "zmp_ref_x_m".to_owned(),
        "zmp_ref_y_m".to_owned(),
        "zmp_cart_table_x_m".to_owned(),
        "zmp_cart_table_y_m".to_owned(),
        "com_x_m".to_owned(),
        "com_y_m".to_owned(),
        "com_z_m".to_owned(),
        "kick_foot_x_m".to_owned(),
        "kick_foot_y_m".to_owned(),
        "kick_foot_z_m".to_owned(),
        "kick_foot_roll_rad".to_owned(),
        "kick_foot_pitch_rad".to_owned(),
        "kick_foot_yaw_rad".to_owned(),
        "support_margin_m".to_owned(),
        "vertical_moment_Nm".to_owned(),
        "double_support".to_owned(),
        "ik_clamped".to_owned(),
    ];
    for (prefix, unit) in [
        ("q_cmd", "rad"),
        ("q_true", "rad"),
        ("qd_true", "rad_s"),
        ("qdd_true", "rad_s2"),
        ("q_est", "rad"),
    ] {
        for j in JointId::ALL {
            header.push(format!("{prefix}.{}_{unit}", j.name()));
        }
    }
    let physics = sim.samples.first().is_some_and(|s| s.world.is_some());
    if physics {
        for name in WORLD_COLUMNS {
            header.push(name.to_owned());
        }
    }
    let _ = writeln!(out, "{}", header.join(","));
    let n = crate::output::csv_number;
    let num = |v: Option<f64>| v.map_or(String::new(), n);
    for s in &sim.samples {
        let mut row = vec![
            n(s.t),
            s.phase.name().to_owned(),
            num(s.zmp_true.map(|p| p.x)),
            num(s.zmp_true.map(|p| p.y)),
            num(s.zmp_est.map(|p| p.x)),
            num(s.zmp_est.map(|p| p.y)),
            n(s.zmp_ref.x),
            n(s.zmp_ref.y),
            n(s.zmp_cart_table.x),
            n(s.zmp_cart_table.y),
            n(s.com.x),
            n(s.com.y),
            n(s.com.z),
            n(s.kick_foot_position.x),
            n(s.kick_foot_position.y),
            n(s.kick_foot_position.z),
            n(s.kick_foot_rotation.x),
            n(s.kick_foot_rotation.y),
            n(s.kick_foot_rotation.z),
            num(s.support_margin),
            n(s.vertical_moment),
            u8::from(s.double_support).to_string(),
            u8::from(s.ik_clamped).to_string(),
        ];
        for q in [&s.q_cmd, &s.q_true, &s.qd_true, &s.qdd_true, &s.q_est] {
            for (_, v) in q.iter() {
                row.push(n(v));
            }
        }
        if let Some(w) = &s.world {
            let b = &w.ball_position;
            row.extend([b.x, b.y, b.z].map(n));
            row.push(num(w.cop.map(|p| p.x)));
            row.push(num(w.cop.map(|p| p.y)));
            row.extend(w.fsr.iter().copied().map(n));
            row.push(n(w.ground_force));
            let (p, r) = (&w.torso_position, &w.torso_rotation);
            row.extend([p.x, p.y, p.z, r.x, r.y, r.z].map(n));
            let (p, r) = (&w.support_sole_position, &w.support_sole_rotation);
            row.extend([p.x, p.y, p.z, r.x, r.y, r.z].map(n));
        }
        let _ = writeln!(out, "{}", row.join(","));
    }
    out
}

/// Files a physics run writes besides its output.
#[derive(Clone, Copy, Debug, Default)]
struct Exports<'a> {
    mjcf: Option<&'a PathBuf>,
    ctrl_csv: Option<&'a PathBuf>,
}

/// One simulation on `plant`, writing the physics exports.
fn simulate_on(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
    seed: u64,
    plant: PlantKind,
    exports: Exports<'_>,
) -> Result<Simulation> {
    // A refused kick is told with where the ball could be instead.
    let refusal = |e: kick_core::engine::EngineError| Refusal::new(model, params, request, &e);
    match plant {
        PlantKind::Servo => Ok(simulate(model, params, request, seed).map_err(refusal)?),
        PlantKind::Physics => {
            let mut plant = PhysicsPlant::new(model, params, request, seed)?;
            plant.record_controls(exports.ctrl_csv.is_some());
            let mut simulator =
                Simulator::with_plant(model, params, request, plant).map_err(refusal)?;
            while !simulator.step(usize::MAX)? {}
            let (sim, plant) = simulator.into_parts();
            if let Some(path) = exports.mjcf {
                std::fs::write(path, plant.mjcf())
                    .with_context(|| format!("cannot write {}", path.display()))?;
            }
            if let Some(path) = exports.ctrl_csv {
                std::fs::write(path, plant.controls_csv())
                    .with_context(|| format!("cannot write {}", path.display()))?;
            }
            Ok(sim)
        }
    }
}

/// The parameters from `--params`, `--dt` and `--controller`.
fn prepare_params(args: &SimulateArgs) -> Result<KickParams> {
    let mut params = load_params(args.params.as_ref(), args.robot)?;
    if let Some(dt) = args.dt {
        if !(dt.is_finite() && (0.002..=0.03).contains(&dt)) {
            bail!(
                "--dt = {} s: expected a motion cycle of 0.002 … 0.03 s (where the default kick \
                 balances with both balancers)",
                kick_core::display::Num(dt)
            );
        }
        // The delays and horizons keep their durations (`KickParams::with_cycle_time`).
        params = params.with_cycle_time(dt);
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
    let params = prepare_params(args)?;
    let request = args.request.request()?;
    let model = RobotModel::nao(args.robot);
    if (args.mjcf.is_some() || args.ctrl_csv.is_some()) && args.plant != PlantKind::Physics {
        bail!("--mjcf and --ctrl-csv export the physics world: use them with --plant physics");
    }
    // Every file is created before the work, so an unwritable path is refused up front.
    for path in [&args.plot, &args.mjcf, &args.ctrl_csv]
        .into_iter()
        .flatten()
    {
        crate::output::check_writable(path)?;
    }
    if let Some(path) = &args.output {
        crate::output::to_file(path)?;
    }
    let exports = Exports {
        mjcf: args.mjcf.as_ref(),
        ctrl_csv: args.ctrl_csv.as_ref(),
    };
    if args.json {
        let sim = simulate_on(&model, &params, &request, args.seed, args.plant, exports)?;
        let mut doc = json!({
            "summary": sim.summary,
            "parameters": sim.params,
            "series": sim.samples.iter().map(sample_json).collect::<Vec<_>>(),
        });
        if let Value::Object(map) = &mut doc
            && !sim.ball_path.is_empty()
        {
            map.insert(
                "ball_path".to_owned(),
                sim.ball_path
                    .iter()
                    .map(|p| json!([p.t, p.position.x, p.position.y, p.position.z]))
                    .collect(),
            );
        }
        write_plot(args, &model, &params, &request)?;
        return Ok(crate::output::line(&crate::output::json_line(&doc)?)?);
    }
    if args.compare {
        let mut columns = Vec::new();
        for controller in [ControllerKind::Preview, ControllerKind::Lqr] {
            let p = KickParams {
                controller,
                ..params
            };
            columns.push(summary_lines(
                &simulate_on(
                    &model,
                    &p,
                    &request,
                    args.seed,
                    args.plant,
                    Exports::default(),
                )?
                .summary,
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
    let sim = simulate_on(&model, &params, &request, args.seed, args.plant, exports)?;
    if args.digest {
        crate::output::line(&format!("{:016x}", sim.digest()))?;
        return Ok(());
    }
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
        runs.push(simulate_on(
            model,
            &p,
            request,
            args.seed,
            args.plant,
            Exports::default(),
        )?);
    }
    let svg = plot::fig4_svg(&runs[0], &runs[1]);
    std::fs::write(path, svg).with_context(|| format!("cannot write {}", path.display()))?;
    eprintln!("wrote {}", path.display());
    Ok(())
}
