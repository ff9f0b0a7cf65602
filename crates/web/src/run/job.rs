//! The engine's simulations of a design, run to the end or a few cycles per frame, and their
//! conversion to the app's series.

use super::preview::kinematic_preview;
use super::{
    Controller, NOISE_SEED, Phase, PlantChoice, RobotSetup, RunError, RunRequest, RunSample,
    RunSource, SimulatedKick, WorldView,
};
use kick_core::KickPlan;
use kick_core::engine::{ControllerKind, KickParams, Phase as EnginePhase};
use kick_core::sim::plant::ServoPlant;
use kick_core::sim::world::PhysicsSummary;
use kick_core::sim::{Simulation, Simulator};
use kick_physics::PhysicsPlant;
use nalgebra::{Rotation3, Translation3, Vector2};
use web_time::{Duration, Instant};

/// A simulation on either plant.
enum Run {
    /// On the servo model.
    Servo(Box<Simulator<ServoPlant>>),
    /// On the physics plant (settling first, in slices).
    Physics(Box<Simulator<PhysicsPlant>>),
}

impl Run {
    /// Runs a slice of work: settling substeps or engine cycles (`None`: one cycle or a
    /// settling slice of the physics, [`CYCLES_PER_CHECK`] servo cycles). Ok(true) once ended.
    fn slice(&mut self) -> Result<bool, String> {
        match self {
            Self::Servo(sim) => sim.step(CYCLES_PER_CHECK).map_err(|e| e.to_string()),
            Self::Physics(sim) => {
                if !sim.plant_mut().settle(SETTLE_SUBSTEPS_PER_CHECK) {
                    return Ok(false);
                }
                if !sim.step(1).map_err(|e| e.to_string())? {
                    return Ok(false);
                }
                // The robot has finished; the ball rolls on to its rest.
                Ok(!sim.engine().finished() || sim.plant_mut().roll_ball(ROLL_STEPS_PER_CHECK))
            }
        }
    }

    fn cycles(&self) -> usize {
        match self {
            Self::Servo(sim) => sim.samples().len(),
            Self::Physics(sim) => sim.samples().len(),
        }
    }

    fn progress(&self) -> f64 {
        match self {
            Self::Servo(sim) => sim.progress(),
            Self::Physics(sim) => sim.progress(),
        }
    }

    fn into_simulation(self) -> Simulation {
        match self {
            Self::Servo(sim) => sim.into_simulation(),
            Self::Physics(sim) => sim.into_simulation(),
        }
    }
}

/// Substeps of the physics plant's settling between two looks at the clock (about 2 ms natively).
const SETTLE_SUBSTEPS_PER_CHECK: usize = 20;

/// Steps of the ball's roll to rest (the ball alone) between two looks at the clock (about 1 ms
/// natively).
const ROLL_STEPS_PER_CHECK: usize = 400;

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

/// Servo-model cycles simulated between two looks at the clock in [`SimulationJob::advance`]
/// (about 0.1 ms natively, 0.5 ms in the browser); the physics plant is checked after every
/// cycle (about 1.2 ms natively).
const CYCLES_PER_CHECK: usize = 8;

/// The simulations of one design in progress, advanced within a time budget per frame so that
/// the app stays interactive while the engine runs every cycle of the kick (and of the overlay).
/// Gives exactly the runs of [`simulate`].
pub struct SimulationJob {
    /// The plan the fallback preview shows.
    plan: KickPlan,
    /// The simulations still to run or running, in order (primary first).
    pending: Vec<(Controller, Result<Run, String>)>,
    /// The finished runs, in order.
    done: Vec<SimulatedKick>,
    /// Total time spent in [`SimulationJob::advance`], ms.
    spent_ms: f64,
    /// Cycles simulated so far (all controllers).
    cycles: usize,
    /// How long the last slice took.
    last_slice: Duration,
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
                let params = design.kick_params(kind);
                (controller, start(setup, &params, design, request.plant))
            })
            .collect();
        Self {
            plan: *plan,
            pending,
            done: Vec::new(),
            spent_ms: t0.elapsed().as_secs_f64() * 1e3,
            cycles: 0,
            last_slice: Duration::ZERO,
        }
    }

    /// Runs slices of work — servo cycles, or the physics plant's settling, cycles and the ball's
    /// roll — while `budget` lasts (`None`: to the end), stopping before a slice that would
    /// overrun it but running at least one per call. Returns the runs once all are finished (as
    /// [`simulate`] does), `None` while some remain.
    pub fn advance(
        &mut self,
        setup: &RobotSetup,
        budget: Option<Duration>,
    ) -> Option<Result<Vec<SimulatedKick>, RunError>> {
        let t0 = Instant::now();
        let mut sliced = false;
        let out = loop {
            let Some((controller, first)) = self.pending.first_mut() else {
                break Some(Ok(std::mem::take(&mut self.done)));
            };
            // Stop when the next slice (taken to cost what the last one did) would overrun the
            // budget — a physics cycle is 1–4 ms, a good part of a frame — but run one slice in
            // every call, so that the job always progresses.
            if budget.is_some_and(|b| sliced && t0.elapsed() + self.last_slice >= b) {
                break None;
            }
            sliced = true;
            let controller = *controller;
            // Ok(true): this simulation ended; Err: it failed.
            let slice_start = Instant::now();
            let status = match first {
                Ok(run) => {
                    let before = run.cycles();
                    let slice = run.slice();
                    self.cycles += run.cycles() - before;
                    slice
                }
                Err(e) => Err(e.clone()),
            };
            self.last_slice = slice_start.elapsed();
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
            .map_or(0.0, Run::progress);
        #[allow(clippy::cast_precision_loss)]
        let fraction = (self.done.len() as f64 + running) / total as f64;
        fraction
    }
}

/// A simulation of `design` with `params` on `plant`, no cycle run yet (the physics plant still
/// to settle).
fn start(
    setup: &RobotSetup,
    params: &KickParams,
    design: &crate::design::Design,
    plant: PlantChoice,
) -> Result<Run, String> {
    match plant {
        PlantChoice::Servo => Simulator::new(&setup.model, params, &design.request, NOISE_SEED)
            .map(|sim| Run::Servo(Box::new(sim)))
            .map_err(|e| e.to_string()),
        PlantChoice::Physics => {
            let mut physics = PhysicsPlant::new(&setup.model, params, &design.request, NOISE_SEED)
                .map_err(|e| e.to_string())?;
            physics.defer_settling(true);
            Simulator::with_plant(&setup.model, params, &design.request, physics)
                .map(|sim| Run::Physics(Box::new(sim)))
                .map_err(|e| e.to_string())
        }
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
            world: s.world.map(|w| WorldView {
                cop: w.cop,
                ball: w.ball_position,
                torso: kick_core::robot::Pose::from_parts(
                    Translation3::from(w.torso_position),
                    Rotation3::from_euler_angles(
                        w.torso_rotation.x,
                        w.torso_rotation.y,
                        w.torso_rotation.z,
                    ),
                ),
                ground_force: w.ground_force,
            }),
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
    let note = match &s.physics {
        Some(p) => physics_note(controller, p, s.clamped_cycles, s.cycles),
        None => format!(
            "{}, servo model (physics not checked): {} (smallest ZMP margin {:.1} mm at {:.2} s, \
             checked every {:.0} ms), ZMP tracking RMS {:.1} mm / max {:.1} mm, {} of {} cycles \
             clamped",
            controller.label(),
            match (s.balanced, s.vertical_force_vanished) {
                (true, _) => "balanced".to_owned(),
                (false, Some(t)) =>
                    format!("NOT balanced: the vertical ground force vanished at {t:.2} s"),
                (false, None) => "NOT balanced: the ZMP left the support polygon".to_owned(),
            },
            s.min_margin * 1e3,
            s.min_margin_time,
            s.margin_interval * 1e3,
            s.rms_tracking_error * 1e3,
            s.max_tracking_error * 1e3,
            s.clamped_cycles,
            s.cycles
        ),
    };
    SimulatedKick {
        source: RunSource::Simulation(controller),
        plant: Some(if s.physics.is_some() {
            PlantChoice::Physics
        } else {
            PlantChoice::Servo
        }),
        physics: s.physics,
        digest: Some(sim.digest()),
        ball_path: sim.ball_path.iter().map(|p| p.position).collect(),
        note: Some(note),
        support: s.kick_foot.other(),
        samples,
        phases,
        kick_start,
        single_support_polygon: sim.single_support_polygon.clone(),
        double_support_polygon: sim.double_support_polygon.clone(),
        joints_at_limit: s.joints_at_limit.clone(),
    }
}

/// The physics verdict in one line: the outcome first (fell, sole lifted, or stable with its CoP
/// margin), then the ball.
#[must_use]
pub fn physics_note(
    controller: Controller,
    p: &PhysicsSummary,
    clamped: usize,
    cycles: usize,
) -> String {
    let outcome = if let Some(t) = p.fall_time {
        format!("FELL at {t:.2} s")
    } else if let Some(t) = p.lift_time {
        format!(
            "the support sole LIFTED at {t:.2} s (tilt up to {:.1}°)",
            p.max_support_sole_tilt.to_degrees()
        )
    } else if let Some(t) = p.vertical_force_vanished {
        format!(
            "the ground force VANISHED at {t:.2} s (the robot bounced or jumped off the ground)"
        )
    } else if p.min_cop_margin < 0.0 {
        format!(
            "the centre of pressure LEFT the support polygon ({:.1} mm at {:.2} s)",
            p.min_cop_margin * 1e3,
            p.min_cop_margin_time
        )
    } else {
        format!(
            "stayed up, centre of pressure at least {:.1} mm inside (at {:.2} s)",
            p.min_cop_margin * 1e3,
            p.min_cop_margin_time
        )
    };
    let ball = p.ball.map_or("the ball was not touched".to_owned(), |b| {
        let again = if b.touches > 1 {
            format!(
                " (the foot hit it {} times, the last sent it at {:.2} m/s)",
                b.touches, b.last_launch_speed
            )
        } else {
            String::new()
        };
        format!(
            "ball launched at {:.2} m/s toward {:.1}° (error {:+.1}°){again}, {} {:.2} m away",
            b.launch_speed,
            b.launch_direction,
            b.direction_error,
            if b.stopped { "rests" } else { "still rolling" },
            b.distance
        )
    });
    let scuff = match (p.kick_foot_off_ground_time, p.kick_foot_ground_contact) {
        (None, true) => " and NEVER left the ground",
        (Some(_), true) => " and TOUCHED the ground again during the swing",
        _ => "",
    };
    let lag = format!(
        "{} up to {:.1}° behind its command{}",
        p.max_tracking_error_joint.name(),
        p.max_tracking_error.to_degrees(),
        if p.max_tracking_error_saturated {
            " (servo saturated)"
        } else {
            ""
        }
    );
    let lift = p.kick_foot_load_at_lift_off.map_or_else(
        || "the kick foot was never lifted".to_owned(),
        |load| format!("kick foot carried {load:.1} N at lift-off"),
    );
    format!(
        "{}, physics: {outcome}; {lift}{scuff}; feet {:.1} mm apart at least; peak torque {:.1}× \
         the effort limit; {lag}; {ball}; {clamped} of {cycles} cycles clamped",
        controller.label(),
        p.min_foot_clearance * 1e3,
        p.peak_torque_ratio
    )
}
