//! `kick plan`: the kick-foot trajectory planner.

use anyhow::{Result, bail};
use clap::Args;
use kick_core::display::{Num, clip};
use kick_core::engine::Adaptation;
use kick_core::trajectory::PointConstruction;
use kick_core::{Foot, KickPlan, KickRequest, PlannerParams, plan};
use nalgebra::Vector2;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::PathBuf;

/// The kick request on the command line (shared by `kick plan` and `kick simulate`).
#[derive(Args, Debug)]
pub struct RequestArgs {
    /// Ball centre X,Y in the support-foot frame, m, each within ±1 m (e.g. 0.17,-0.1).
    #[arg(long, value_parser = parse_pair, allow_hyphen_values = true)]
    pub ball: [f64; 2],
    /// Kick direction, degrees, −180 … 180 (0 = +x, positive towards +y).
    #[arg(long, allow_hyphen_values = true)]
    pub direction: f64,
    /// Duration T of the kick-foot motion (strike-out to lowered foot), s, 0 < T ≤ 10.
    #[arg(long, allow_hyphen_values = true)]
    pub duration: f64,
    /// Requested kick-foot speed v along the kick direction while it meets the ball (the contact
    /// segment r2 → r3), m/s, 0 < v ≤ 10. The foot's speed at first touch differs (`plan` reports
    /// it as the contact speed).
    #[arg(long, allow_hyphen_values = true)]
    pub speed: f64,
    /// The kicking foot: right or left (the other foot supports).
    #[arg(long, default_value = "right")]
    pub foot: Foot,
}

impl RequestArgs {
    /// The request in SI units (the direction converted from degrees), after checking every
    /// value in the units it was typed in.
    ///
    /// # Errors
    /// A value outside its range, named by its flag with the valid range.
    pub fn request(&self) -> Result<KickRequest> {
        let [x, y] = self.ball;
        for (name, v) in [("x", x), ("y", y)] {
            if !(v.is_finite() && v.abs() <= 1.0) {
                bail!(
                    "--ball {name} = {} m: expected a finite position within ±1 m of the support foot",
                    Num(v)
                );
            }
        }
        if !(self.direction.is_finite() && self.direction.abs() <= 180.0) {
            bail!(
                "--direction = {}°: expected −180° … 180°",
                Num(self.direction)
            );
        }
        if !(self.duration.is_finite() && self.duration > 0.0 && self.duration <= 10.0) {
            bail!(
                "--duration = {} s: expected 0 < T ≤ 10 s",
                Num(self.duration)
            );
        }
        if !(self.speed.is_finite() && self.speed > 0.0 && self.speed <= 10.0) {
            bail!("--speed = {} m/s: expected 0 < v ≤ 10 m/s", Num(self.speed));
        }
        Ok(KickRequest {
            ball: Vector2::new(x, y),
            direction: self.direction.to_radians(),
            duration: self.duration,
            speed: self.speed,
            kick_foot: self.foot,
        })
    }
}

/// Smallest sample interval of `kick plan`, s.
pub const MIN_PLAN_DT: f64 = 1e-4;
/// Largest sample interval of `kick plan`, s.
pub const MAX_PLAN_DT: f64 = 0.1;

/// Arguments of `kick plan`.
#[derive(Args, Debug)]
pub struct PlanArgs {
    /// The kick request.
    #[command(flatten)]
    pub request: RequestArgs,
    /// Sample interval of the trajectory in the JSON/CSV output, s, 0.0001 … 0.1 (at most
    /// 100 001 samples for T ≤ 10 s).
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
    pub dt: f64,
    /// Kick parameters as JSON (missing fields take defaults; see `kick defaults`); the planner
    /// uses its `planner` part.
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Write one JSON object instead of the summary (SI units: m, s, rad; see `kick schema`).
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Write the sampled trajectory as CSV instead of the summary: t (s), position, velocity and
    /// acceleration of the kick ankle (m, m/s, m/s²), and whether the sample is within reach.
    #[arg(long)]
    pub csv: bool,
    /// Write the output to this file instead of standard output.
    #[arg(long, short)]
    pub output: Option<PathBuf>,
    /// Robot version: v6 (default) or v5 (the planner geometry follows from its stand posture).
    #[arg(long = "robot", default_value = "v6")]
    pub robot: kick_core::robot::NaoVersion,
    /// Only the paper's planner (Section 2): no kick-leg joint-limit, reach and foot-clearance
    /// checks, no adaptation. By default the plan is the one the engine would execute: checked,
    /// and adapted if the request as given cannot be executed (the changes are listed).
    #[arg(long)]
    pub planner_only: bool,
}

/// Parses "X,Y" into two finite-or-not numbers (the ranges are checked by
/// [`RequestArgs::request`]); a long argument is not echoed whole.
///
/// # Errors
/// Not two comma-separated numbers.
pub fn parse_pair(s: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let [x, y] = parts.as_slice() else {
        return Err(format!(
            "expected X,Y (two numbers separated by a comma), got {:?}",
            clip(s, 40)
        ));
    };
    let num = |t: &str| {
        t.parse::<f64>()
            .map_err(|e| format!("{:?} is not a number: {e}", clip(t, 40)))
    };
    Ok([num(x)?, num(y)?])
}

/// The planner parameters for a kick-parameter file (defaults for missing fields), with the
/// planner geometry derived from the stand posture exactly as the engine does.
///
/// # Errors
/// As [`crate::simulate::load_params`], or a stand posture the planner geometry cannot be
/// derived from.
pub fn load_params(
    path: Option<&PathBuf>,
    version: kick_core::robot::NaoVersion,
) -> Result<PlannerParams> {
    let params = crate::simulate::load_params(path, version)?;
    let model = kick_core::robot::RobotModel::nao(version);
    kick_core::engine::planner_params(&model, &params).map_err(|e| anyhow::anyhow!("{e}"))
}

/// One trajectory sample in the JSON output.
#[derive(Serialize)]
struct SampleOut {
    t: f64,
    p: [f64; 3],
    v: [f64; 3],
    a: [f64; 3],
    reachable: bool,
}

/// The JSON document of `kick plan --json` (SI units, support-foot frame).
#[derive(Serialize)]
struct PlanOut {
    kick_foot: Foot,
    support_foot: Foot,
    ball: [f64; 2],
    direction: f64,
    requested_speed: f64,
    speed: f64,
    speed_reduced: bool,
    duration: f64,
    reference_points: [[f64; 3]; 6],
    durations: [f64; 5],
    knots: [f64; 10],
    de_boor_points: [[f64; 3]; 8],
    contact_point: [f64; 2],
    contact_parameter: f64,
    ball_contact_origin: [f64; 3],
    hip: [f64; 3],
    reach_centre: [f64; 3],
    reach_radius: f64,
    max_distance: f64,
    max_distance_time: f64,
    contact_time: f64,
    contact_speed: f64,
    early_contact: bool,
    free_run: f64,
    min_height: f64,
    strike_out: PointConstruction,
    swing_out: PointConstruction,
    strike_out_pull: f64,
    circle_centre: [f64; 2],
    circle_radius: f64,
    unreachable_intervals: Vec<[f64; 2]>,
    /// What the engine changed of the request to make it executable (empty: nothing).
    adaptations: Vec<Adaptation>,
    /// The fastest kick-leg joint along the path (absent with `--planner-only`).
    #[serde(skip_serializing_if = "Option::is_none")]
    peak_joint_speed: Option<kick_core::engine::PeakJointSpeed>,
    /// The hardest-working motor while the kick foot is in the air (absent with
    /// `--planner-only`).
    #[serde(skip_serializing_if = "Option::is_none")]
    peak_joint_torque: Option<kick_core::engine::PeakJointTorque>,
    samples: Vec<SampleOut>,
}

fn v3(v: &nalgebra::Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// The JSON document of `kick plan --json` for plan `p` with its `adaptations`, sampled every
/// `dt` (s), before the numbers are cleaned.
///
/// # Errors
/// Not reachable for a plan (plain numbers and strings); reported rather than assumed.
pub fn plan_json(p: &KickPlan, adaptations: &[Adaptation], dt: f64) -> Result<serde_json::Value> {
    Ok(serde_json::to_value(plan_out(p, adaptations, dt))?)
}

fn plan_out(p: &KickPlan, adaptations: &[Adaptation], dt: f64) -> PlanOut {
    PlanOut {
        adaptations: adaptations.to_vec(),
        peak_joint_speed: None,
        peak_joint_torque: None,
        kick_foot: p.request.kick_foot,
        support_foot: p.request.kick_foot.other(),
        ball: [p.request.ball.x, p.request.ball.y],
        direction: p.request.direction,
        requested_speed: p.requested_speed,
        speed: p.speed,
        speed_reduced: p.speed_reduced,
        duration: p.duration(),
        reference_points: p.reference_points.map(|r| v3(&r)),
        durations: p.durations,
        knots: p.spline.paper_knots(),
        de_boor_points: p.spline.de_boor_points().map(|d| v3(&d)),
        contact_point: [p.contact.point.x, p.contact.point.y],
        contact_parameter: p.contact.parameter,
        ball_contact_origin: v3(&p.ball_contact_origin),
        hip: v3(&p.hip),
        reach_centre: v3(&p.reach_centre),
        reach_radius: p.reach_radius,
        max_distance: p.max_distance,
        max_distance_time: p.max_distance_time,
        contact_time: p.contact_time,
        contact_speed: p.contact_speed,
        early_contact: p.early_contact,
        free_run: p.free_run(),
        min_height: p.min_height,
        strike_out: p.strike_out,
        swing_out: p.swing_out,
        strike_out_pull: p.strike_out_pull,
        circle_centre: [p.circle_centre.x, p.circle_centre.y],
        circle_radius: p.circle_radius,
        unreachable_intervals: p
            .unreachable_intervals()
            .into_iter()
            .map(|(a, b)| [a, b])
            .collect(),
        samples: p
            .samples(dt)
            .map(|s| SampleOut {
                t: s.t,
                p: v3(&s.point.position),
                v: v3(&s.point.velocity),
                a: v3(&s.point.acceleration),
                reachable: s.reachable,
            })
            .collect(),
    }
}

fn construction(c: PointConstruction) -> String {
    let mut notes = Vec::new();
    if c.line_missed_circle {
        notes.push("line missed the circle");
    }
    if c.clamped {
        notes.push("clamped to distance limits");
    }
    if c.pulled_back {
        notes.push("pulled back from the support leg");
    }
    if c.within_margin {
        notes.push("still within the support-leg margin");
    }
    if c.pulled_into_reach {
        notes.push("pulled towards the kick hip into the leg's reach");
    }
    if c.edited {
        notes.push("moved by a direct edit");
    }
    if notes.is_empty() {
        "on the strike-out circle".to_owned()
    } else {
        notes.join(", ")
    }
}

fn summary(p: &KickPlan, adaptations: &[Adaptation]) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let r = &p.request;
    let _ = writeln!(
        s,
        "{} kick, ball ({:.3}, {:.3}) m, direction {:.1}°, T = {:.3} s (support-foot frame of the {} foot)",
        r.kick_foot,
        r.ball.x,
        r.ball.y,
        r.direction.to_degrees(),
        p.duration(),
        r.kick_foot.other()
    );
    if adaptations.iter().any(Adaptation::changes_request) {
        let _ = writeln!(
            s,
            "ADAPTED: {}; the engine changed:",
            kick_core::engine::adapt::why_changed(adaptations)
        );
        for a in adaptations.iter().filter(|a| a.changes_request()) {
            let _ = writeln!(s, "  {a}");
        }
    }
    for a in adaptations.iter().filter(|a| !a.changes_request()) {
        let _ = writeln!(s, "{a}");
    }
    let lowered = adaptations.iter().any(|a| {
        matches!(
            a,
            Adaptation::SpeedLowered { .. } | Adaptation::SpeedLoweredForServos { .. }
        )
    });
    if p.speed_reduced {
        let _ = writeln!(
            s,
            "speed: requested {:.3} m/s, REDUCED to {:.4} m/s {}",
            p.requested_speed,
            p.speed,
            if lowered {
                "(adapted, above)"
            } else {
                "to keep the foot within reach"
            }
        );
    } else {
        let _ = writeln!(s, "speed: {:.3} m/s (as requested)", p.speed);
    }
    let _ = writeln!(
        s,
        "contact: t = {:.4} s, foot speed {:.3} m/s, contour point ({:.1}, {:.1}) mm, free run \
         {:.1} mm on the contact segment before the ball{}",
        p.contact_time,
        p.contact_speed,
        p.contact.point.x * 1e3,
        p.contact.point.y * 1e3,
        p.free_run() * 1e3,
        if p.early_contact {
            " — WARNING: the foot meets the ball before the contact segment"
        } else {
            ""
        }
    );
    let _ = writeln!(
        s,
        "reach: max ankle–hip distance {:.4} m at t = {:.4} s (limit {:.4} m)",
        p.max_distance, p.max_distance_time, p.reach_radius
    );
    let _ = writeln!(s, "strike-out s1: {}", construction(p.strike_out));
    let _ = writeln!(s, "swing-out  s2: {}", construction(p.swing_out));
    let _ = writeln!(s, "lowest sole height: {:.4} m", p.min_height);
    let _ = writeln!(s, "reference points (m) and durations (s):");
    for (i, r) in p.reference_points.iter().enumerate() {
        let dur = p
            .durations
            .get(i)
            .map_or(String::new(), |d| format!("   Δ{i} = {d:.4}"));
        let _ = writeln!(s, "  r{i} = ({:8.4}, {:8.4}, {:8.4}){dur}", r.x, r.y, r.z);
    }
    let _ = writeln!(s, "de Boor points (m):");
    for (i, d) in p.spline.de_boor_points().iter().enumerate() {
        let _ = writeln!(s, "  d{i} = ({:8.4}, {:8.4}, {:8.4})", d.x, d.y, d.z);
    }
    s
}

/// Checks a sample interval of `kick plan --dt` (s).
///
/// # Errors
/// Outside [`MIN_PLAN_DT`] … [`MAX_PLAN_DT`], or not a number.
pub fn check_dt(dt: f64) -> Result<()> {
    if !(dt.is_finite() && (MIN_PLAN_DT..=MAX_PLAN_DT).contains(&dt)) {
        bail!(
            "--dt = {} s: expected a sample interval of 0.0001 … 0.1 s",
            Num(dt)
        );
    }
    Ok(())
}

/// Runs `kick plan`.
///
/// # Errors
/// Invalid arguments or parameters, or a request the planner refuses (reported on stderr, and as
/// `{"error": …}` on stdout with `--json`).
pub fn run(args: &PlanArgs) -> Result<()> {
    check_dt(args.dt)?;
    let request = args.request.request()?;
    if let Some(path) = &args.output {
        crate::output::to_file(path)?;
    }
    let (p, adaptations, peak) = if args.planner_only {
        let params = load_params(args.params.as_ref(), args.robot)?;
        (plan(&request, &params)?, Vec::new(), None)
    } else {
        let params = crate::simulate::load_params(args.params.as_ref(), args.robot)?;
        let model = kick_core::robot::RobotModel::nao(args.robot);
        let x = kick_core::engine::plan_kick(&model, &params, &request)
            .map_err(|e| crate::refusal::Refusal::new(&model, &params, &request, &e))?;
        (
            x.plan,
            x.adaptations,
            Some((x.peak_joint_speed, x.peak_joint_torque)),
        )
    };
    if args.json {
        let mut out = plan_out(&p, &adaptations, args.dt);
        out.peak_joint_speed = peak.map(|p| p.0);
        out.peak_joint_torque = peak.map(|p| p.1);
        crate::output::line(&crate::output::json_line(&out)?)?;
    } else if args.csv {
        crate::output::stdout(&csv(&p, args.dt))?;
    } else {
        let mut text = summary(&p, &adaptations);
        if let Some((peak, torque)) = peak {
            let _ = writeln!(
                text,
                "fastest kick-leg joint: {} at {:.2} × its velocity limit (t = {:.3} s; \
                 the torso held in the lean)",
                peak.joint.name(),
                peak.ratio,
                peak.time
            );
            let _ = writeln!(
                text,
                "hardest-working motor in the air: {} at {:.2} N·m, {:.2} × its effort limit \
                 (t = {:.3} s; inverse dynamics, the torso held in the lean)",
                torque.joint.name(),
                torque.torque.abs(),
                torque.ratio,
                torque.time
            );
        }
        crate::output::stdout(&text)?;
    }
    Ok(())
}

/// The sampled trajectory as CSV (header with each column's SI unit + one row per sample).
fn csv(p: &KickPlan, dt: f64) -> String {
    use crate::output::csv_number as n;
    let mut out =
        String::from("t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,ax_m_s2,ay_m_s2,az_m_s2,reachable\n");
    for s in p.samples(dt) {
        let (r, v, a) = (s.point.position, s.point.velocity, s.point.acceleration);
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{}",
            n(s.t),
            n(r.x),
            n(r.y),
            n(r.z),
            n(v.x),
            n(v.y),
            n(v.z),
            n(a.x),
            n(a.y),
            n(a.z),
            u8::from(s.reachable)
        );
    }
    out
}
