//! "A simulated kick": the time series that the 3D animation, the timeline and the plots consume.
//!
//! This module is the seam between the app and the engine's balanced-kick simulation.
//! [`simulate`] runs `kick_core::sim::simulate` for the chosen [`Controller`] (and the other one
//! for an overlay) and converts each result to a [`SimulatedKick`] ([`from_simulation`]). If the
//! engine refuses a kick, the series fall back to a **kinematic preview** of the plan
//! ([`kinematic_preview`]), labelled as such: the torso moved by interpolation from the stand
//! posture to the engine's lean posture and held there, the kick foot on the planned spline, the
//! legs from `stance_ik`, and as ZMPs the static COM projection and the cart-table ZMP
//! p = c − (c_z/g)·c̈ (paper eq. 17) by finite differences. Nothing balances in the preview.
//!
//! Frames: everything is in the support-foot frame of the support foot (origin on the ground
//! below the support ankle, x forward, y left, z up), SI units.

use kick_core::engine::EngineError;
use kick_core::engine::{ControllerKind, KickParams, Phase as EnginePhase};
use kick_core::robot::posture::lean_target;
use kick_core::robot::{
    IkMode, JointId, Joints, KinematicsData, Pose, PostureError, RobotModel, Stance, StandParams,
    forward_kinematics, lean_posture, stance_ik, stand_posture,
};
use kick_core::sim::plant::ServoPlant;
use kick_core::sim::{Simulation, Simulator};
use kick_core::{Foot, KickPlan};
use nalgebra::{Translation3, Vector2, Vector3};
use serde::Serialize;
use std::fmt::Write as _;
use web_time::{Duration, Instant};

/// Gravity, m/s².
pub const GRAVITY: f64 = 9.81;
/// Sample period of the kinematic preview, s.
pub const PREVIEW_DT: f64 = 0.01;
/// Time the preview takes to shift the torso from the stand to the lean posture (and back), s.
/// A choice of the preview, not of the engine.
pub const PREVIEW_SHIFT: f64 = 0.8;
/// Time the preview takes to lower the kick foot from r5 back to r0 after the spline, s.
pub const PREVIEW_LOWER: f64 = 0.25;
/// Rest before and after the motion, so that the plots show the steady states, s.
pub const PREVIEW_REST: f64 = 0.2;

/// The balance controller of a simulation (paper Sections 3.2 and 3.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, serde::Deserialize, Default)]
pub enum Controller {
    /// Cart-table preview controller (Section 3.3).
    #[default]
    Preview,
    /// LQR on the coupled hip/ankle joint pairs (Section 3.2).
    Lqr,
}

impl Controller {
    /// Both controllers, in UI order.
    pub const ALL: [Self; 2] = [Self::Preview, Self::Lqr];

    /// Name for the UI.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::Preview => "cart-table preview",
            Self::Lqr => "LQR",
        }
    }
}

/// Where a [`SimulatedKick`] comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunSource {
    /// Kinematic replay of the plan; no balance simulation.
    KinematicPreview,
    /// The engine's balanced-kick simulation with this controller.
    Simulation(Controller),
}

impl RunSource {
    /// The label the UI shows next to every view of the series.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::KinematicPreview => {
                "kinematic preview (the balance simulation refused this kick)"
            }
            Self::Simulation(Controller::Preview) => "simulation: cart-table preview controller",
            Self::Simulation(Controller::Lqr) => "simulation: LQR controller",
        }
    }

    /// Whether the series come from a balance simulation.
    #[must_use]
    pub const fn is_simulation(self) -> bool {
        matches!(self, Self::Simulation(_))
    }
}

/// A named phase of the kick motion.
#[derive(Clone, Debug, PartialEq)]
pub struct Phase {
    /// Name for the UI.
    pub name: &'static str,
    /// Start time, s.
    pub start: f64,
    /// End time, s.
    pub end: f64,
}

/// One instant of a simulated kick (support-foot frame, SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSample {
    /// Time, s.
    pub t: f64,
    /// Joint angles of the robot (q_true in a simulation), rad.
    pub q: Joints,
    /// Whole-body COM, m.
    pub com: Vector3<f64>,
    /// The ZMP on the ground (zmp_true in a simulation; the static COM projection in the preview), m.
    pub zmp: Vector2<f64>,
    /// The ZMP of the cart-table model, c − (c_z/g)·c̈, m.
    pub zmp_cart_table: Vector2<f64>,
    /// The estimated ZMP (simulation only), m.
    pub zmp_est: Option<Vector2<f64>>,
    /// The ZMP reference (simulation only), m.
    pub zmp_ref: Option<Vector2<f64>>,
    /// Commanded kick-foot sole origin, m.
    pub kick_sole: Vector3<f64>,
    /// Commanded kick-foot speed, m/s.
    pub foot_speed: f64,
    /// The leg IK had to clamp a joint to its limit: the kick foot is not exactly at
    /// `kick_sole` (or not flat).
    pub ik_clamped: bool,
    /// Both feet are on the ground (the support polygon is then
    /// [`SimulatedKick::double_support_polygon`]).
    pub double_support: bool,
}

/// A simulated kick: everything the animation, timeline and plots show.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulatedKick {
    /// Preview or simulation.
    pub source: RunSource,
    /// A one-line summary (simulation: balanced, margins, tracking) or why the simulation was
    /// not available.
    pub note: Option<String>,
    /// The support foot (the frame of every position).
    pub support: Foot,
    /// Samples at increasing times, the first at t = 0.
    pub samples: Vec<RunSample>,
    /// Phases, in order, covering [0, duration].
    pub phases: Vec<Phase>,
    /// When the kick-foot trajectory (plan time 0) starts, s.
    pub kick_start: f64,
    /// The support polygon of the support foot alone (support-foot frame).
    pub single_support_polygon: Vec<Vector2<f64>>,
    /// The support polygon while both feet are down: the convex hull of both soles.
    pub double_support_polygon: Vec<Vector2<f64>>,
}

impl SimulatedKick {
    /// Total duration, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.samples.last().map_or(0.0, |s| s.t)
    }

    /// Number of samples where the leg IK had to clamp a joint.
    #[must_use]
    pub fn clamped_samples(&self) -> usize {
        self.samples.iter().filter(|s| s.ik_clamped).count()
    }

    /// The first and last time at which the IK clamped, if it did.
    #[must_use]
    pub fn clamped_span(&self) -> Option<(f64, f64)> {
        let mut clamped = self.samples.iter().filter(|s| s.ik_clamped);
        let first = clamped.next()?.t;
        Some((first, clamped.next_back().map_or(first, |s| s.t)))
    }

    /// The sample at or before `t` (clamped to the series).
    #[must_use]
    pub fn sample_at(&self, t: f64) -> Option<&RunSample> {
        let i = self.samples.partition_point(|s| s.t <= t);
        self.samples.get(i.saturating_sub(1))
    }

    /// The phase containing `t`.
    #[must_use]
    pub fn phase_at(&self, t: f64) -> Option<&Phase> {
        self.phases
            .iter()
            .find(|p| t >= p.start && t < p.end)
            .or_else(|| self.phases.last().filter(|p| t >= p.end))
    }

    /// The joint trajectory as CSV: `t` then every joint angle (rad), the COM and both ZMPs (m).
    #[must_use]
    pub fn to_csv(&self) -> String {
        let mut out = format!(
            "# {}\n# support foot: {}\nt",
            self.source.label(),
            self.support
        );
        for j in JointId::ALL {
            out.push(',');
            out.push_str(j.name());
        }
        out.push_str(",com_x,com_y,com_z,zmp_x,zmp_y,zmp_cart_table_x,zmp_cart_table_y\n");
        for s in &self.samples {
            let _ = write!(out, "{:.4}", s.t);
            for v in s.q.0 {
                let _ = write!(out, ",{v:.6}");
            }
            for v in [
                s.com.x,
                s.com.y,
                s.com.z,
                s.zmp.x,
                s.zmp.y,
                s.zmp_cart_table.x,
                s.zmp_cart_table.y,
            ] {
                let _ = write!(out, ",{v:.6}");
            }
            out.push('\n');
        }
        out
    }

    /// The joint trajectory as JSON: source, support foot, joint names, and per sample `t`, `q`
    /// (rad, joint order), `com`, `zmp`, `zmp_cart_table` (m).
    #[must_use]
    pub fn to_json(&self) -> String {
        #[derive(Serialize)]
        struct Row {
            t: f64,
            q: [f64; kick_core::robot::JOINT_COUNT],
            com: [f64; 3],
            zmp: [f64; 2],
            zmp_cart_table: [f64; 2],
        }
        #[derive(Serialize)]
        struct File<'a> {
            source: &'a str,
            support_foot: Foot,
            joints: Vec<&'static str>,
            samples: Vec<Row>,
        }
        let file = File {
            source: self.source.label(),
            support_foot: self.support,
            joints: JointId::ALL.iter().map(|j| j.name()).collect(),
            samples: self
                .samples
                .iter()
                .map(|s| Row {
                    t: s.t,
                    q: s.q.0,
                    com: [s.com.x, s.com.y, s.com.z],
                    zmp: [s.zmp.x, s.zmp.y],
                    zmp_cart_table: [s.zmp_cart_table.x, s.zmp_cart_table.y],
                })
                .collect(),
        };
        serde_json::to_string_pretty(&file).unwrap_or_else(|_| "{}".to_owned())
    }
}

/// Errors of making the time series.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    /// The robot cannot take the stand or lean posture.
    #[error("robot posture: {0}")]
    Posture(#[from] PostureError),
}

/// The robot and the postures every run starts from, computed once.
#[derive(Clone, Debug)]
pub struct RobotSetup {
    /// The robot model.
    pub model: RobotModel,
    /// The stand posture (default [`StandParams`]).
    pub stand: Stance,
    /// The lean over the left foot (index 0) and over the right foot (index 1).
    pub lean: [Stance; 2],
}

/// The stand posture as a sample in the sole frame of `support` (shown when there is no plan).
#[must_use]
pub fn stand_sample(setup: &RobotSetup, support: Foot) -> RunSample {
    let com = setup.stand.com_in(support);
    RunSample {
        t: 0.0,
        q: setup.stand.q,
        com,
        zmp: com.xy(),
        zmp_cart_table: com.xy(),
        zmp_est: None,
        zmp_ref: None,
        kick_sole: setup.stand.sole_in(support, support.other()),
        foot_speed: 0.0,
        ik_clamped: false,
        double_support: true,
    }
}

impl RobotSetup {
    /// The NAO V6 with the engine's default stand and leans.
    ///
    /// # Errors
    /// [`RunError::Posture`] if a posture cannot be taken.
    pub fn nao_v6() -> Result<Self, RunError> {
        let model = RobotModel::nao_v6();
        let stand = stand_posture(&model, &StandParams::default())?;
        let lean = [
            lean_posture(&model, &stand, Foot::Left, &lean_target(Foot::Left))?,
            lean_posture(&model, &stand, Foot::Right, &lean_target(Foot::Right))?,
        ];
        Ok(Self { model, stand, lean })
    }

    /// The lean over `support`.
    #[must_use]
    pub fn lean_over(&self, support: Foot) -> &Stance {
        match support {
            Foot::Left => &self.lean[0],
            Foot::Right => &self.lean[1],
        }
    }
}

/// What [`simulate`] should produce.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct RunRequest {
    /// The controller to simulate.
    pub controller: Controller,
    /// Also simulate the other controller, for an overlay.
    pub overlay: bool,
}

/// The seed of the simulated sensor noise: fixed, so that a design always gives the same run.
pub const NOISE_SEED: u64 = 1;

/// The series for `design` (planned as `plan`): the first entry is the one the animation shows,
/// further entries are overlays (dashed in the plots). The engine's simulation with
/// `request.controller` (and the other controller if `request.overlay`); the kinematic preview,
/// with a note saying why, if the engine refuses the kick. All at once; [`SimulationJob`] spreads
/// the same work over frames.
///
/// # Errors
/// [`RunError`] if the robot cannot take the postures of the preview.
pub fn simulate(
    setup: &RobotSetup,
    design: &crate::design::Design,
    plan: &KickPlan,
    request: &RunRequest,
) -> Result<Vec<SimulatedKick>, RunError> {
    let mut job = SimulationJob::new(setup, design, plan, request);
    loop {
        if let Some(done) = job.advance(setup, None) {
            return done;
        }
    }
}

/// Cycles simulated between two looks at the clock in [`SimulationJob::advance`] (about 0.1 ms
/// natively, 0.5 ms in the browser).
const CYCLES_PER_CHECK: usize = 8;

/// The simulations of one design in progress, advanced within a time budget per frame so that
/// the app stays interactive while the engine runs every cycle of the kick (and of the overlay).
/// Gives exactly the runs of [`simulate`].
pub struct SimulationJob {
    /// The plan the fallback preview shows.
    plan: KickPlan,
    /// The simulations still to run or running, in order (primary first).
    pending: Vec<(Controller, Result<Simulator<ServoPlant>, EngineError>)>,
    /// The finished runs, in order.
    done: Vec<SimulatedKick>,
    /// Total time spent in [`SimulationJob::advance`], ms.
    spent_ms: f64,
    /// Cycles simulated so far (all controllers).
    cycles: usize,
}

impl SimulationJob {
    /// Prepares the simulations of `design` (planned as `plan`) for `request`: builds the engines
    /// (this designs the controllers and rehearses the kick, a few ms) but runs no cycle.
    #[must_use]
    pub fn new(
        setup: &RobotSetup,
        design: &crate::design::Design,
        plan: &KickPlan,
        request: &RunRequest,
    ) -> Self {
        let t0 = Instant::now();
        let mut controllers = vec![request.controller];
        if request.overlay {
            controllers.extend(Controller::ALL.iter().filter(|c| **c != request.controller));
        }
        let pending = controllers
            .into_iter()
            .map(|controller| {
                let kind = match controller {
                    Controller::Preview => ControllerKind::Preview,
                    Controller::Lqr => ControllerKind::Lqr,
                };
                let params = KickParams {
                    planner: design.params,
                    // The user's planner geometry as edited (its defaults already come from the
                    // stand).
                    derive_planner_geometry: false,
                    // The design's cycle time and controller tuning.
                    ..design.balance.kick_params(kind)
                };
                let sim = Simulator::new(&setup.model, &params, &design.request, NOISE_SEED);
                (controller, sim)
            })
            .collect();
        Self {
            plan: *plan,
            pending,
            done: Vec::new(),
            spent_ms: t0.elapsed().as_secs_f64() * 1e3,
            cycles: 0,
        }
    }

    /// Runs cycles, a few at a time, while `budget` lasts (`None`: to the end; a budget already
    /// used up runs none). Returns the runs once all are finished (as [`simulate`] does), `None`
    /// while some remain.
    pub fn advance(
        &mut self,
        setup: &RobotSetup,
        budget: Option<Duration>,
    ) -> Option<Result<Vec<SimulatedKick>, RunError>> {
        let t0 = Instant::now();
        let out = loop {
            let Some((controller, first)) = self.pending.first_mut() else {
                break Some(Ok(std::mem::take(&mut self.done)));
            };
            if budget.is_some_and(|b| t0.elapsed() >= b) {
                break None;
            }
            let controller = *controller;
            // Ok(true): this simulation ended; Err: it failed.
            let status = match first {
                Ok(sim) => {
                    let before = sim.samples().len();
                    let step = sim.step(CYCLES_PER_CHECK);
                    self.cycles += sim.samples().len() - before;
                    step.map_err(|e| e.to_string())
                }
                Err(e) => Err(e.to_string()),
            };
            match status {
                Ok(false) => {}
                Ok(true) => {
                    if let (_, Ok(sim)) = self.pending.remove(0) {
                        self.done
                            .push(from_simulation(&sim.into_simulation(), controller));
                    }
                }
                Err(e) => {
                    let _failed = self.pending.remove(0);
                    if self.done.is_empty() {
                        // The primary run failed: show the kinematic preview, saying why.
                        self.pending.clear();
                        break Some(Ok(kinematic_preview_with_note(
                            setup, &self.plan, controller, &e,
                        )));
                    }
                    // An overlay that fails is left out; the primary run is shown.
                }
            }
        };
        self.spent_ms += t0.elapsed().as_secs_f64() * 1e3;
        out
    }

    /// Total time spent on this job so far (engine construction and cycles), ms.
    #[must_use]
    pub const fn spent_ms(&self) -> f64 {
        self.spent_ms
    }

    /// Cycles simulated so far, all controllers together.
    #[must_use]
    pub const fn cycles(&self) -> usize {
        self.cycles
    }

    /// An estimate of the fraction done, in [0, 1].
    #[must_use]
    pub fn progress(&self) -> f64 {
        let total = self.done.len() + self.pending.len();
        if total == 0 {
            return 1.0;
        }
        let running = self
            .pending
            .first()
            .and_then(|(_, s)| s.as_ref().ok())
            .map_or(0.0, Simulator::progress);
        #[allow(clippy::cast_precision_loss)]
        let fraction = (self.done.len() as f64 + running) / total as f64;
        fraction
    }
}

/// The kinematic preview of `plan`, with a note that the `controller`'s simulation refused it.
fn kinematic_preview_with_note(
    setup: &RobotSetup,
    plan: &KickPlan,
    controller: Controller,
    reason: &str,
) -> Vec<SimulatedKick> {
    let mut preview = kinematic_preview(setup, plan);
    preview.note = Some(format!(
        "the balance simulation ({}) refused this kick: {reason}",
        controller.label()
    ));
    vec![preview]
}

/// Converts the engine's simulation to the app's series: the true joint angles, COM and ZMP
/// (inverse dynamics; NaN where the support foot would lift), the estimated and reference ZMP,
/// the cart-table ZMP, the true kick-sole position (its speed by central differences) and the
/// phases.
#[must_use]
pub fn from_simulation(sim: &Simulation, controller: Controller) -> SimulatedKick {
    let nan = Vector2::new(f64::NAN, f64::NAN);
    let mut samples: Vec<RunSample> = sim
        .samples
        .iter()
        .map(|s| RunSample {
            t: s.t,
            q: s.q_true,
            com: s.com,
            zmp: s.zmp_true.unwrap_or(nan),
            zmp_cart_table: s.zmp_cart_table,
            zmp_est: s.zmp_est,
            zmp_ref: Some(s.zmp_ref),
            kick_sole: s.kick_foot_position,
            foot_speed: 0.0,
            ik_clamped: s.ik_clamped,
            double_support: s.double_support,
        })
        .collect();
    let n = samples.len();
    for i in 0..n {
        let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
        let dt = samples[b].t - samples[a].t;
        if dt > 0.0 {
            samples[i].foot_speed = (samples[b].kick_sole - samples[a].kick_sole).norm() / dt;
        }
    }
    let phases: Vec<Phase> = sim
        .summary
        .phases
        .iter()
        .map(|p| Phase {
            name: p.phase.label(),
            start: p.start,
            end: p.start + p.duration,
        })
        .collect();
    let kick_start = sim
        .summary
        .phases
        .iter()
        .find(|p| p.phase == EnginePhase::StrikeOut)
        .map_or(0.0, |p| p.start);
    let s = &sim.summary;
    let note = format!(
        "{}: {} (smallest ZMP margin {:.1} mm at {:.2} s), ZMP tracking RMS {:.1} mm / max {:.1} mm, {} of {} cycles clamped",
        controller.label(),
        if s.balanced {
            "balanced"
        } else {
            "NOT balanced: the ZMP left the support polygon"
        },
        s.min_margin * 1e3,
        s.min_margin_time,
        s.rms_tracking_error * 1e3,
        s.max_tracking_error * 1e3,
        s.clamped_cycles,
        s.cycles
    );
    SimulatedKick {
        source: RunSource::Simulation(controller),
        note: Some(note),
        support: s.kick_foot.other(),
        samples,
        phases,
        kick_start,
        single_support_polygon: sim.single_support_polygon.clone(),
        double_support_polygon: sim.double_support_polygon.clone(),
    }
}

/// Quintic smoothstep 10s³ − 15s⁴ + 6s⁵ on [0, 1] (zero velocity and acceleration at both ends).
fn smoothstep(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * s * (10.0 + s * (-15.0 + 6.0 * s))
}

/// Derivative of [`smoothstep`] with respect to s.
fn smoothstep_rate(s: f64) -> f64 {
    if (0.0..=1.0).contains(&s) {
        30.0 * s * s * (1.0 - s) * (1.0 - s)
    } else {
        0.0
    }
}

/// The kinematic preview of `plan` (module documentation): rest, shift to the lean, the kick-foot
/// spline, lowering r5 → r0, shift back, rest; every [`PREVIEW_DT`].
#[must_use]
pub fn kinematic_preview(setup: &RobotSetup, plan: &KickPlan) -> SimulatedKick {
    let model = &setup.model;
    let support = plan.request.kick_foot.other();
    let stand_torso = setup.stand.support_from_torso(support);
    let lean_torso = setup.lean_over(support).support_from_torso(support);
    let r0 = plan.reference_points[0];
    let r5 = plan.reference_points[5];
    let kick_t = plan.duration();

    let mut t0 = 0.0;
    let mut phases = Vec::with_capacity(6);
    for (name, length) in [
        ("stand", PREVIEW_REST),
        ("shift weight onto the support foot", PREVIEW_SHIFT),
        ("kick-foot trajectory", kick_t),
        ("lower the kick foot", PREVIEW_LOWER),
        ("shift weight back", PREVIEW_SHIFT),
        ("stand", PREVIEW_REST),
    ] {
        phases.push(Phase {
            name,
            start: t0,
            end: t0 + length,
        });
        t0 += length;
    }
    let total = t0;
    let kick_start = phases[2].start;

    // Truncation intended: a small positive count.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let steps = (total / PREVIEW_DT).round().max(1.0) as usize;
    let mut samples = Vec::with_capacity(steps + 1);
    let mut data = KinematicsData::new();
    for k in 0..=steps {
        let t = (k as f64 * PREVIEW_DT).min(total);
        // Torso shift fraction and kick-foot sole origin (+ speed) at t.
        let (shift, kick_sole, foot_speed) = if t < phases[1].start {
            (0.0, r0, 0.0)
        } else if t < phases[2].start {
            let s = (t - phases[1].start) / PREVIEW_SHIFT;
            (smoothstep(s), r0, 0.0)
        } else if t < phases[3].start {
            let p = plan.evaluate(t - kick_start);
            (1.0, p.position, p.velocity.norm())
        } else if t < phases[4].start {
            let s = (t - phases[3].start) / PREVIEW_LOWER;
            let p = r5 + (r0 - r5) * smoothstep(s);
            let v = (r0 - r5).norm() * smoothstep_rate(s) / PREVIEW_LOWER;
            (1.0, p, v)
        } else {
            let s = (t - phases[4].start) / PREVIEW_SHIFT;
            (1.0 - smoothstep(s), r0, 0.0)
        };
        let translation = stand_torso.translation.vector
            + (lean_torso.translation.vector - stand_torso.translation.vector) * shift;
        let support_from_torso =
            Pose::from_parts(Translation3::from(translation), lean_torso.rotation);
        let support_from_kick_sole = Pose::from_parts(
            Translation3::from(kick_sole),
            nalgebra::Rotation3::identity(),
        );
        let mut q = setup.stand.q;
        let solution = stance_ik(
            model,
            support,
            &support_from_torso,
            &support_from_kick_sole,
            IkMode::Clamp,
        );
        // Clamp mode fails only for non-finite targets, which a valid plan does not produce;
        // keep the previous legs then.
        let ik_clamped = if let Ok(solution) = solution {
            solution.write(&mut q);
            solution.clamped()
        } else {
            if let Some(prev) = samples.last() {
                let prev: &RunSample = prev;
                q = prev.q;
            }
            true
        };
        forward_kinematics(model, &q, &mut data);
        let com = data.com_in_support(model, support);
        samples.push(RunSample {
            t,
            q,
            com,
            zmp: com.xy(),
            zmp_cart_table: com.xy(),
            zmp_est: None,
            zmp_ref: None,
            kick_sole,
            foot_speed,
            ik_clamped,
            double_support: t < phases[2].start || t >= phases[4].start,
        });
    }
    cart_table_zmp(&mut samples);
    let single = model.support_polygon_of(support);
    let mut both = single.clone();
    both.extend(
        model
            .support_polygon_of(support.other())
            .iter()
            .map(|p| p + r0.xy()),
    );
    SimulatedKick {
        source: RunSource::KinematicPreview,
        note: None,
        support,
        samples,
        phases,
        kick_start,
        single_support_polygon: single,
        double_support_polygon: kick_core::geometry::convex_hull(&both),
    }
}

/// Fills `zmp_cart_table` = c_xy − (c_z/g)·c̈_xy with c̈ by central second differences of the COM
/// (one-sided at the ends, where the preview is at rest).
fn cart_table_zmp(samples: &mut [RunSample]) {
    let n = samples.len();
    if n < 3 {
        return;
    }
    let coms: Vec<Vector3<f64>> = samples.iter().map(|s| s.com).collect();
    for i in 0..n {
        let j = i.clamp(1, n - 2);
        let h0 = samples[j].t - samples[j - 1].t;
        let h1 = samples[j + 1].t - samples[j].t;
        if !(h0 > 0.0 && h1 > 0.0) {
            continue;
        }
        // Non-uniform second difference (the last step may be shorter).
        let acc = 2.0 * ((coms[j + 1] - coms[j]) / h1 - (coms[j] - coms[j - 1]) / h0) / (h0 + h1);
        let c = coms[i];
        samples[i].zmp_cart_table = c.xy() - acc.xy() * (c.z / GRAVITY);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kick_core::{KickRequest, PlannerParams, plan};

    fn preview(request: &KickRequest) -> SimulatedKick {
        let setup = RobotSetup::nao_v6().unwrap();
        let plan = plan(request, &PlannerParams::default()).unwrap();
        kinematic_preview(&setup, &plan)
    }

    #[test]
    fn preview_follows_the_plan_and_leans_over_the_support_foot() {
        let request = KickRequest::default();
        let run = preview(&request);
        let setup = RobotSetup::nao_v6().unwrap();
        let plan = plan(&request, &PlannerParams::default()).unwrap();
        assert_eq!(run.source, RunSource::KinematicPreview);
        assert_eq!(run.support, Foot::Left);
        // The default strike-out asks for more ankle pitch than the NAO has with a flat foot
        // (about −83° against the −68° limit), so the IK clamps there and only there.
        let (first, last) = run.clamped_span().unwrap();
        let strike_out = plan.spline.breakpoints()[1] + run.kick_start;
        assert!(first > run.kick_start && first < strike_out, "{first}");
        assert!(
            last < plan.spline.breakpoints()[2] + run.kick_start,
            "{last}"
        );
        // At rest the static and the cart-table ZMP agree with the stand COM.
        let first = &run.samples[0];
        assert!((first.zmp - first.zmp_cart_table).norm() < 1e-9);
        // During the kick the COM stays at the lean target over the support foot, and FK of the
        // solved legs puts the kick sole on the spline.
        let mut data = KinematicsData::new();
        let target = lean_target(Foot::Left);
        let kick = |s: &&RunSample| s.t > run.kick_start && s.t < run.kick_start + plan.duration();
        assert!(
            run.samples
                .iter()
                .filter(kick)
                .filter(|s| !s.ik_clamped)
                .count()
                > 70
        );
        for s in run.samples.iter().filter(kick).filter(|s| !s.ik_clamped) {
            forward_kinematics(&setup.model, &s.q, &mut data);
            let sole = data.support_from_torso(&setup.model, Foot::Left)
                * data.torso_from_sole(&setup.model, Foot::Right);
            let expected = plan.evaluate(s.t - run.kick_start).position;
            assert!(
                (sole.translation.vector - expected).norm() < 1e-9,
                "t = {}",
                s.t
            );
            assert!((s.kick_sole - expected).norm() < 1e-12);
            // The swinging leg moves the COM a little, the torso is held.
            assert!((s.com.xy() - target).norm() < 0.03, "{}", s.com);
        }
        // The motion starts and ends in the stand: zero cart-table correction there.
        let last = run.samples.last().unwrap();
        assert!((last.zmp - last.zmp_cart_table).norm() < 1e-6);
        assert!((run.duration() - run.phases.last().unwrap().end).abs() < 1e-9);
    }

    #[test]
    fn cart_table_zmp_is_exact_for_a_parabola() {
        // c_x(t) = t², c_z = 0.25 → c̈_x = 2, p_x = t² − 0.25·2/g.
        let mut samples: Vec<RunSample> = (0..10)
            .map(|k| {
                let t = f64::from(k) * 0.01;
                RunSample {
                    t,
                    q: Joints::ZERO,
                    com: Vector3::new(t * t, 0.0, 0.25),
                    zmp: Vector2::zeros(),
                    zmp_cart_table: Vector2::zeros(),
                    zmp_est: None,
                    zmp_ref: None,
                    kick_sole: Vector3::zeros(),
                    foot_speed: 0.0,
                    ik_clamped: false,
                    double_support: true,
                }
            })
            .collect();
        cart_table_zmp(&mut samples);
        for s in &samples {
            let expected = s.t * s.t - 0.25 * 2.0 / GRAVITY;
            assert!((s.zmp_cart_table.x - expected).abs() < 1e-9);
        }
    }

    #[test]
    fn left_kick_is_the_mirror_image() {
        let right = preview(&KickRequest::default());
        let left = preview(&KickRequest::default().mirrored());
        assert_eq!(left.support, Foot::Right);
        // The V6 head's COM is 1.46 mm off the mid-plane, so the robot is not exactly symmetric:
        // the COMs agree to a fraction of a millimetre, the kick feet exactly.
        assert_eq!(right.samples.len(), left.samples.len());
        for (a, b) in right.samples.iter().zip(&left.samples) {
            assert!((a.com.x - b.com.x).abs() < 5e-4 && (a.com.y + b.com.y).abs() < 5e-4);
            assert!((a.kick_sole.x - b.kick_sole.x).abs() < 1e-12);
            assert!((a.kick_sole.y + b.kick_sole.y).abs() < 1e-12);
        }
    }

    #[test]
    fn exports_have_a_row_per_sample() {
        let run = preview(&KickRequest::default());
        let csv = run.to_csv();
        let rows = csv.lines().filter(|l| !l.starts_with('#')).count();
        assert_eq!(rows, run.samples.len() + 1);
        assert!(csv.contains("LHipYawPitch"));
        let json: serde_json::Value = serde_json::from_str(&run.to_json()).unwrap();
        assert_eq!(json["samples"].as_array().unwrap().len(), run.samples.len());
    }
}
