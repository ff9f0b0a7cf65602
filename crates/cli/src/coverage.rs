//! `kick coverage`: how many of a grid of kick requests give a kick that is balanced on both
//! plants with both controllers, and why the others are refused or fail.
//!
//! The grid (defaults: the coverage benchmark of the "kicks a real NAO can execute" issue): ball
//! x 0.12 … 0.24 m in 10 mm steps, ball y = the kick foot's start y ± 60 mm in 10 mm steps,
//! directions −45° … 90° in 15° steps (for the left foot the mirror image: y and the direction
//! negated, so that a direction "outwards" means the same for both feet), both feet, T 0.9 and
//! 1.2 s, v 1 m/s. A request whose ball overlaps a foot in the start pose is not counted. Every
//! other request is planned by the engine (with its adaptations); an accepted kick is simulated
//! on the servo plant with the preview controller and the LQR, then on the physics plant with
//! both; the first run that is not balanced decides the request's outcome (later runs are
//! skipped, so the runs counted for each verdict are the ones that got that far).

use anyhow::{Context, Result, bail};
use clap::Args;
use kick_core::engine::EngineError;
use kick_core::engine::{ControllerKind, KickEngine, KickParams};
use kick_core::robot::{NaoVersion, RobotModel};
use kick_core::sim::Simulator;
use kick_core::sim::simulate;
use kick_core::trajectory::PlanError;
use kick_core::{Foot, KickRequest};
use kick_physics::PhysicsPlant;
use nalgebra::Vector2;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::IsTerminal as _;
use std::path::PathBuf;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A range FROM:TO:STEP of numbers, both ends included.
#[derive(Clone, Copy, Debug)]
pub struct Steps {
    from: f64,
    to: f64,
    step: f64,
}

impl Steps {
    /// How many values [`Steps::values`] gives.
    fn count(self) -> usize {
        let n = ((self.to - self.from) / self.step + 1e-9).floor();
        // parse_steps bounds n by 10 000.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let n = n.clamp(0.0, 1e6) as usize;
        n + 1
    }

    /// The values from, from + step, … up to `to` (within 1e-9 of a step).
    fn values(self) -> Vec<f64> {
        let mut v = Vec::new();
        let mut k = 0.0_f64;
        loop {
            let x = self.step.mul_add(k, self.from);
            if x > self.to + 1e-9 * self.step {
                break;
            }
            v.push(x);
            k += 1.0;
        }
        v
    }
}

/// Parses FROM:TO:STEP (or a single number).
fn parse_steps(s: &str) -> Result<Steps, String> {
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|e| format!("{:?} is not a number: {e}", kick_core::display::clip(t, 40)))
    };
    let parts: Vec<&str> = s.split(':').collect();
    let steps = match parts.as_slice() {
        [x] => {
            let x = num(x)?;
            Steps {
                from: x,
                to: x,
                step: 1.0,
            }
        }
        [a, b, c] => Steps {
            from: num(a)?,
            to: num(b)?,
            step: num(c)?,
        },
        _ => {
            return Err(format!(
                "expected FROM:TO:STEP or one number, got {:?}",
                kick_core::display::clip(s, 40)
            ));
        }
    };
    if !(steps.from.is_finite() && steps.to.is_finite() && steps.step.is_finite()) {
        return Err(format!("{s:?}: the numbers must be finite"));
    }
    if steps.step <= 0.0 || steps.to < steps.from {
        return Err(format!("{s:?}: need STEP > 0 and TO ≥ FROM"));
    }
    if (steps.to - steps.from) / steps.step > 10_000.0 {
        return Err(format!("{s:?}: more than 10 000 values"));
    }
    Ok(steps)
}

/// The most requests one coverage run may have (the default grid has 6 760).
pub const MAX_REQUESTS: usize = 1_000_000;

/// A comma-separated list of durations, s.
#[derive(Clone, Debug)]
pub struct Durations(Vec<f64>);

/// Parses a comma-separated list of numbers.
fn parse_list(s: &str) -> Result<Durations, String> {
    s.split(',')
        .map(|t| {
            let x = t
                .trim()
                .parse::<f64>()
                .map_err(|e| format!("{t:?} is not a number: {e}"))?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(format!("{t:?} is not finite"))
            }
        })
        .take(1001)
        .collect::<Result<Vec<f64>, String>>()
        .and_then(|v| {
            if v.len() > 1000 {
                Err("more than 1000 durations".to_owned())
            } else {
                Ok(Durations(v))
            }
        })
}

/// Which plants the accepted kicks are run on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Plants {
    /// The servo plant, then the physics plant.
    Both,
    /// The servo plant only (much faster than the physics plant).
    Servo,
    /// None: only whether the engine accepts the request.
    None,
}

/// Arguments of `kick coverage`.
#[derive(Args, Debug)]
pub struct CoverageArgs {
    /// Ball x, m: FROM:TO:STEP.
    #[arg(long, value_parser = parse_steps, default_value = "0.12:0.24:0.01")]
    pub x: Steps,
    /// Ball y relative to the kick foot's start y (mirrored for the left foot: positive is
    /// outwards), m: FROM:TO:STEP.
    #[arg(long, value_parser = parse_steps, default_value = "-0.06:0.06:0.01", allow_hyphen_values = true)]
    pub dy: Steps,
    /// Kick directions, degrees (for the left foot negated: positive is inwards): FROM:TO:STEP.
    #[arg(long, value_parser = parse_steps, default_value = "-45:90:15", allow_hyphen_values = true)]
    pub directions: Steps,
    /// Durations T, s (comma-separated).
    #[arg(long, value_parser = parse_list, default_value = "0.9,1.2")]
    pub durations: Durations,
    /// Kick-foot speed v, m/s.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub speed: f64,
    /// The kicking feet: right, left or both.
    #[arg(long, default_value = "both")]
    pub feet: FeetArg,
    /// Which plants to run the accepted kicks on.
    #[arg(long, value_enum, default_value = "both")]
    pub plants: Plants,
    /// Robot version.
    #[arg(long = "robot", default_value = "v6")]
    pub robot: NaoVersion,
    /// Kick parameters as JSON (missing fields take the robot's defaults).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Worker threads (default: the number of cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Write one CSV row per request to this file.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Seed of the simulated sensor noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

/// The kicking feet of the grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FeetArg {
    /// Right-foot kicks.
    Right,
    /// Left-foot kicks.
    Left,
    /// Both.
    Both,
}

/// What became of one request.
#[derive(Clone, Debug)]
enum Outcome {
    /// The ball overlaps a foot in the start pose: not counted.
    Excluded,
    /// The engine refused it.
    Refused(String),
    /// Accepted; `None` if balanced in every run, else the first run that was not.
    Ran {
        failed: Option<&'static str>,
        adapted: Vec<String>,
        servo_margin_mm: Option<f64>,
        cop_margin_mm: Option<f64>,
        /// The largest |launch direction − demanded direction| over the physics runs, degrees.
        ball_error_deg: Option<f64>,
    },
}

/// One request of the grid and its outcome.
#[derive(Clone, Debug)]
struct Row {
    request: KickRequest,
    outcome: Outcome,
}

fn grid(args: &CoverageArgs, params: &KickParams, model: &RobotModel) -> Result<Vec<KickRequest>> {
    let planner = kick_core::engine::planner_params(model, params)?;
    // The canonical (right-kick) start y; a left kick starts at its mirror image.
    let start_y = planner.start.y;
    let feet: &[Foot] = match args.feet {
        FeetArg::Right => &[Foot::Right],
        FeetArg::Left => &[Foot::Left],
        FeetArg::Both => &[Foot::Right, Foot::Left],
    };
    // Bounded work: the grid's size before it is built.
    let size = feet.len()
        * args.durations.0.len()
        * args.x.count()
        * args.dy.count()
        * args.directions.count();
    if size > MAX_REQUESTS {
        bail!(
            "the grid has {size} requests, more than the {MAX_REQUESTS} one run may have: use \
             coarser steps"
        );
    }
    let mut out = Vec::with_capacity(size);
    for &foot in feet {
        let side = match foot {
            Foot::Right => 1.0,
            Foot::Left => -1.0,
        };
        for &duration in &args.durations.0 {
            for x in args.x.values() {
                for dy in args.dy.values() {
                    for direction in args.directions.values() {
                        // dy > 0 is outwards (away from the support foot): −y for the right foot.
                        out.push(KickRequest {
                            ball: Vector2::new(x, side * (start_y - dy)),
                            direction: side * direction.to_radians(),
                            duration,
                            speed: args.speed,
                            kick_foot: foot,
                        });
                    }
                }
            }
        }
    }
    if out.len() > 200_000 {
        bail!("the grid has {} requests; at most 200 000", out.len());
    }
    Ok(out)
}

/// The verdict of an accepted kick whose foot meets the ball before its contact segment.
const EARLY_CONTACT: &str = "early contact (the foot meets the ball before its contact segment)";

/// The runs of an accepted kick, in order: (label, plant is physics, controller).
const RUNS: [(&str, bool, ControllerKind); 4] = [
    ("servo/preview", false, ControllerKind::Preview),
    ("servo/lqr", false, ControllerKind::Lqr),
    ("physics/preview", true, ControllerKind::Preview),
    ("physics/lqr", true, ControllerKind::Lqr),
];

fn evaluate(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
    plants: Plants,
    seed: u64,
) -> Outcome {
    let engine = match KickEngine::new(model, params, request) {
        Ok(e) => e,
        Err(EngineError::Plan(PlanError::BallOverlapsFoot { .. })) => return Outcome::Excluded,
        Err(e) => return Outcome::Refused(e.reason()),
    };
    if engine.plan().early_contact {
        // Accepted with a warning, but it would not kick where it was asked to.
        return Outcome::Ran {
            failed: Some(EARLY_CONTACT),
            adapted: Vec::new(),
            servo_margin_mm: None,
            cop_margin_mm: None,
            ball_error_deg: None,
        };
    }
    let adapted = engine
        .adaptations()
        .iter()
        .map(ToString::to_string)
        .collect();
    let mut servo_margin_mm: Option<f64> = None;
    let mut cop_margin_mm: Option<f64> = None;
    let mut ball_error_deg: Option<f64> = None;
    let runs = match plants {
        Plants::None => 0,
        Plants::Servo => 2,
        Plants::Both => 4,
    };
    let mut failed = None;
    for &(label, physics, controller) in &RUNS[..runs] {
        let p = KickParams {
            controller,
            ..*params
        };
        let sim = if physics {
            PhysicsPlant::new(model, &p, request, seed)
                .ok()
                .and_then(|plant| Simulator::with_plant(model, &p, request, plant).ok())
                .and_then(|s| s.run_to_end().ok())
        } else {
            simulate(model, &p, request, seed).ok()
        };
        let Some(sim) = sim else {
            failed = Some(label);
            break;
        };
        let s = &sim.summary;
        if let Some(ph) = &s.physics {
            let m = ph.min_cop_margin * 1e3;
            cop_margin_mm = Some(cop_margin_mm.map_or(m, |c| c.min(m)));
            let e = ph.ball.map_or(180.0, |b| b.direction_error.abs());
            ball_error_deg = Some(ball_error_deg.map_or(e, |c| c.max(e)));
        } else {
            let m = s.min_margin * 1e3;
            servo_margin_mm = Some(servo_margin_mm.map_or(m, |c| c.min(m)));
        }
        if !s.balanced {
            failed = Some(label);
            break;
        }
    }
    Outcome::Ran {
        failed,
        adapted,
        servo_margin_mm,
        cop_margin_mm,
        ball_error_deg,
    }
}

#[allow(clippy::cast_precision_loss)]
fn percent(n: usize, of: usize) -> f64 {
    if of == 0 {
        0.0
    } else {
        100.0 * n as f64 / of as f64
    }
}

fn report(rows: &[Row], plants: Plants) -> String {
    let counted: Vec<&Row> = rows
        .iter()
        .filter(|r| !matches!(r.outcome, Outcome::Excluded))
        .collect();
    let n = counted.len();
    let mut refused: BTreeMap<String, usize> = BTreeMap::new();
    let mut failed: BTreeMap<&str, usize> = BTreeMap::new();
    let mut adaptations: BTreeMap<String, usize> = BTreeMap::new();
    let (mut accepted, mut good, mut adapted) = (0, 0, 0);
    let mut ball_errors: Vec<f64> = Vec::new();
    for r in &counted {
        match &r.outcome {
            Outcome::Excluded => {}
            Outcome::Refused(why) => *refused.entry(why.clone()).or_default() += 1,
            Outcome::Ran {
                failed: f,
                adapted: a,
                ..
            } => {
                accepted += 1;
                // How the kick is executed (sole tilted, leaned forward) is not a change of it.
                if a.iter()
                    .any(|k| !k.starts_with("sole tilted") && !k.starts_with("leaned forward"))
                {
                    adapted += 1;
                }
                for kind in a {
                    let key = kind.split(':').next().unwrap_or(kind).to_owned();
                    *adaptations.entry(key).or_default() += 1;
                }
                if f.is_none()
                    && let Outcome::Ran {
                        ball_error_deg: Some(e),
                        ..
                    } = &r.outcome
                {
                    ball_errors.push(*e);
                }
                match f {
                    None => good += 1,
                    Some(label) => *failed.entry(label).or_default() += 1,
                }
            }
        }
    }
    let mut out = String::new();
    let excluded = rows.len() - n;
    let _ = writeln!(
        out,
        "requests: {} ({excluded} with the ball overlapping a foot not counted), counted {n}",
        rows.len()
    );
    let _ = writeln!(
        out,
        "accepted by the engine: {accepted} ({:.1} %), {adapted} of them adapted (the request changed)",
        percent(accepted, n)
    );
    let verdict = match plants {
        Plants::Both => "balanced on both plants with both controllers",
        Plants::Servo => "balanced on the servo plant with both controllers",
        Plants::None => "accepted (no simulation run)",
    };
    let _ = writeln!(
        out,
        "{verdict}: {} ({:.1} %)",
        if plants == Plants::None {
            accepted
        } else {
            good
        },
        percent(
            if plants == Plants::None {
                accepted
            } else {
                good
            },
            n
        )
    );
    if !ball_errors.is_empty() {
        ball_errors.sort_by(f64::total_cmp);
        let within = ball_errors.iter().filter(|e| **e <= 5.0).count();
        let _ = writeln!(
            out,
            "  their ball on the physics plant: direction error median {:.1}°, within 5° in {within} \
             ({:.1} % of them)",
            ball_errors[ball_errors.len() / 2],
            percent(within, ball_errors.len())
        );
    }
    if !refused.is_empty() {
        let _ = writeln!(out, "refused:");
        let mut v: Vec<_> = refused.into_iter().collect();
        v.sort_by(|a, b| b.1.cmp(&a.1).then_with(|| a.0.cmp(&b.0)));
        for (why, k) in v {
            let _ = writeln!(out, "  {k:>5} ({:>5.1} %)  {why}", percent(k, n));
        }
    }
    if !failed.is_empty() {
        let _ = writeln!(
            out,
            "accepted but not balanced (the first run that failed):"
        );
        if let Some(k) = failed.get(EARLY_CONTACT) {
            let _ = writeln!(out, "  {k:>5} ({:>5.1} %)  {EARLY_CONTACT}", percent(*k, n));
        }
        for (label, _, _) in RUNS {
            if let Some(k) = failed.get(label) {
                let _ = writeln!(out, "  {k:>5} ({:>5.1} %)  {label}", percent(*k, n));
            }
        }
    }
    if !adaptations.is_empty() {
        let _ = writeln!(out, "adaptations (a kick may have several):");
        for (kind, k) in adaptations {
            let _ = writeln!(out, "  {k:>5}  {kind}");
        }
    }
    out
}

fn csv(rows: &[Row]) -> String {
    let mut out = String::from(
        "foot,duration_s,speed_mps,ball_x_m,ball_y_m,direction_deg,outcome,reason,adaptations,\
         servo_min_margin_mm,physics_min_cop_margin_mm,physics_ball_direction_error_deg\n",
    );
    for r in rows {
        let q = &r.request;
        let (outcome, reason, adapted, sm, cm, be) = match &r.outcome {
            Outcome::Excluded => ("excluded", String::new(), String::new(), None, None, None),
            Outcome::Refused(why) => ("refused", why.clone(), String::new(), None, None, None),
            Outcome::Ran {
                failed,
                adapted,
                servo_margin_mm,
                cop_margin_mm,
                ball_error_deg,
            } => (
                if failed.is_some() {
                    "unbalanced"
                } else {
                    "balanced"
                },
                failed.map(str::to_owned).unwrap_or_default(),
                adapted.join("; "),
                *servo_margin_mm,
                *cop_margin_mm,
                *ball_error_deg,
            ),
        };
        let opt = |v: Option<f64>| v.map(|m| format!("{m:.2}")).unwrap_or_default();
        let _ = writeln!(
            out,
            "{},{},{},{:.4},{:.4},{:.1},{outcome},\"{reason}\",\"{adapted}\",{},{},{}",
            q.kick_foot.name(),
            q.duration,
            q.speed,
            q.ball.x,
            q.ball.y,
            q.direction.to_degrees(),
            opt(sm),
            opt(cm),
            opt(be),
        );
    }
    out
}

/// Runs `kick coverage`.
///
/// # Errors
/// Invalid arguments or parameters, or an unwritable CSV file.
pub fn run(args: &CoverageArgs) -> Result<()> {
    let params = crate::simulate::load_params(args.params.as_ref(), args.robot)?;
    let model = RobotModel::nao(args.robot);
    let requests = grid(args, &params, &model)?;
    if let Some(path) = &args.csv {
        crate::output::check_writable(path)?;
    }
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, usize::from))
        .clamp(1, 64);
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Outcome>>> = Mutex::new(vec![None; requests.len()]);
    let done = AtomicUsize::new(0);
    let total = requests.len();
    // The count goes to a terminal only: piped or redirected, stderr stays for errors.
    let progress = std::io::stderr().is_terminal();
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(request) = requests.get(i) else {
                        break;
                    };
                    let outcome = evaluate(&model, &params, request, args.plants, args.seed);
                    if let Ok(mut r) = results.lock() {
                        r[i] = Some(outcome);
                    }
                    let k = done.fetch_add(1, Ordering::Relaxed) + 1;
                    if progress && (k.is_multiple_of(100) || k == total) {
                        eprint!("\r{k} / {total} requests");
                    }
                }
            });
        }
    });
    if progress {
        eprintln!();
    }
    let results = results
        .into_inner()
        .map_err(|_| anyhow::anyhow!("a worker thread panicked"))?;
    let rows: Vec<Row> = requests
        .into_iter()
        .zip(results)
        .map(|(request, outcome)| Row {
            request,
            outcome: outcome.unwrap_or_else(|| Outcome::Refused("not evaluated".to_owned())),
        })
        .collect();
    if let Some(path) = &args.csv {
        std::fs::write(path, csv(&rows))
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    crate::output::stdout(&report(&rows, args.plants))?;
    Ok(())
}
