//! Simulation of a whole balanced kick: the engine against a simulated plant, cycle by cycle.
//!
//! Each cycle at t_k: the plant is sensed, the engine computes its command, the true ZMP of the
//! plant's true motion (q, q̇, q̈ at t_k) is computed by inverse dynamics and checked against the
//! support polygon (the convex hull of both soles while both feet are down, the support sole
//! otherwise), the command is sent and the plant advances to t_{k+1}. The servo plant also hands
//! over its states at the end of every substep (at most 1 ms apart), and the true ZMP and the
//! vertical ground force are checked there too: "balanced" holds at every instant, not only at the
//! cycles. Where the vertical force f_z ≤ 0 no ZMP exists — the motion would pull the support foot
//! off the ground — and the kick is not balanced, whatever the margins elsewhere; below 1 % of the
//! weight ([`VANISHED_FORCE_SHARE`]) the ZMP runs off towards infinity and counts alike. The run ends
//! when the engine reaches [`Phase::Done`] (or after `max_time`).

pub mod noise;
pub mod plant;
pub mod world;

use crate::Foot;
use crate::dynamics::{GRAVITY, JointState, ZmpWorkspace, zmp};
use crate::engine::{
    ControllerKind, EngineError, KickEngine, KickParams, Phase, PhaseEnd, PhaseRecord,
};
use crate::geometry::{convex_hull, convex_margin};
use crate::robot::joint::{JointId, Joints};
use crate::robot::kinematics::{KinematicsData, leg_forward_kinematics};
use crate::robot::model::RobotModel;
use crate::trajectory::{KickPlan, KickRequest};
use nalgebra::{Vector2, Vector3};
use plant::{Plant, ServoPlant};
use serde::{Deserialize, Serialize};
use world::{BallPathPoint, PhysicsSummary, WorldSample};

/// One recorded cycle (support-foot frame, SI units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimSample {
    /// Time, s.
    pub t: f64,
    /// Phase.
    pub phase: Phase,
    /// Command sent this cycle.
    pub q_cmd: Joints,
    /// True joint angles.
    pub q_true: Joints,
    /// True joint velocities.
    pub qd_true: Joints,
    /// True joint accelerations.
    pub qdd_true: Joints,
    /// Estimated joint angles.
    pub q_est: Joints,
    /// True ZMP (inverse dynamics of the true motion); `None` if the foot would lift.
    pub zmp_true: Option<Vector2<f64>>,
    /// ZMP of the estimated motion.
    pub zmp_est: Option<Vector2<f64>>,
    /// Demanded ZMP.
    pub zmp_ref: Vector2<f64>,
    /// Cart-table ZMP of the true motion (c − c_z/g·c̈).
    pub zmp_cart_table: Vector2<f64>,
    /// True whole-body COM.
    pub com: Vector3<f64>,
    /// True kick-sole position.
    pub kick_foot_position: Vector3<f64>,
    /// True kick-sole orientation (roll, pitch, yaw), rad.
    pub kick_foot_rotation: Vector3<f64>,
    /// Signed distance of the true ZMP to the edge of the support polygon (negative: outside), m;
    /// `None` where no ZMP exists (the vertical ground force vanished).
    pub support_margin: Option<f64>,
    /// True vertical moment on the support foot, N·m.
    pub vertical_moment: f64,
    /// Whether both feet are down.
    pub double_support: bool,
    /// Whether inverse kinematics or a joint limit clamped this cycle's command.
    pub ik_clamped: bool,
    /// The physics world (physics plant only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub world: Option<WorldSample>,
}

/// A joint the engine held at one of its limits during a kick.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointAtLimit {
    /// The joint.
    pub joint: JointId,
    /// Cycles in which its command was at the limit.
    pub cycles: usize,
    /// First such cycle, s.
    pub first: f64,
    /// Last such cycle, s.
    pub last: f64,
}

/// The outcome of a simulated kick.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimSummary {
    /// The balancer.
    pub controller: ControllerKind,
    /// The kicking foot.
    pub kick_foot: Foot,
    /// The kick ended and stayed balanced: on the servo plant the true ZMP stayed inside the
    /// support polygon in every cycle; on the physics plant the robot did not fall, the support
    /// sole stayed flat and the measured centre of pressure inside the support polygon at every
    /// substep ([`PhysicsSummary::stable`]).
    pub balanced: bool,
    /// Smallest signed distance of the true ZMP to the support-polygon edge over every instant
    /// checked (every cycle, and on the servo plant every substep between them), m. Instants
    /// without a ZMP (`vertical_force_vanished`) are not in it.
    pub min_margin: f64,
    /// When it occurred, s.
    pub min_margin_time: f64,
    /// The true ZMP was checked at least this often, s (the servo plant's substep; the cycle
    /// time on the physics plant, which checks its own centre of pressure at every substep).
    pub margin_interval: f64,
    /// Smallest vertical ground force of the welded-sole inverse dynamics, N.
    pub min_vertical_force: f64,
    /// When the vertical ground force first vanished (f_z below [`VANISHED_FORCE_SHARE`] of the
    /// weight: the motion would lift the robot off its support foot), s; `None` if it never
    /// did.
    pub vertical_force_vanished: Option<f64>,
    /// RMS of |ZMP_true − ZMP_ref|, m.
    pub rms_tracking_error: f64,
    /// Largest |ZMP_true − ZMP_ref|, m.
    pub max_tracking_error: f64,
    /// Total time from the stand to the end, s.
    pub total_time: f64,
    /// Phases with durations and how each ended.
    pub phases: Vec<PhaseRecord>,
    /// Requested kick-foot speed, m/s.
    pub requested_speed: f64,
    /// Speed the planner used, m/s.
    pub speed: f64,
    /// Whether the planner reduced the speed.
    pub speed_reduced: bool,
    /// What the engine changed of the request to make it executable
    /// ([`crate::engine::adapt`]); empty if it ran the request as given.
    #[serde(default)]
    pub adaptations: Vec<crate::engine::Adaptation>,
    /// Planned foot speed at ball contact, m/s.
    pub planned_contact_speed: f64,
    /// When the true foot contour first touched the ball, s (`None`: it never did).
    pub contact_time: Option<f64>,
    /// True foot speed then, m/s (0 without contact).
    pub contact_speed: f64,
    /// Largest |vertical moment| on the support foot, N·m.
    pub max_vertical_moment: f64,
    /// Cycles in which inverse kinematics or joint limits clamped the command.
    pub clamped_cycles: usize,
    /// The joints the engine held at a limit (the commands clamped), in the order they were
    /// first held: which, how many cycles, first and last time.
    #[serde(default)]
    pub joints_at_limit: Vec<JointAtLimit>,
    /// Largest tilt of the commanded kick sole from the horizontal while the kick foot is off
    /// the ground, rad (0: flat), and when, s.
    #[serde(default)]
    pub max_kick_sole_tilt: f64,
    /// When the largest tilt was commanded, s.
    #[serde(default)]
    pub max_kick_sole_tilt_time: f64,
    /// The largest commanded joint speed |q_cmd(k) − q_cmd(k−1)| / ΔT over the joint's velocity
    /// limit (≤ 1: the commands are within what the servos can follow).
    pub peak_command_velocity_ratio: f64,
    /// The joint of that peak.
    pub peak_command_velocity_joint: JointId,
    /// When it was commanded, s.
    pub peak_command_velocity_time: f64,
    /// Motion cycles simulated (one sample each).
    pub cycles: usize,
    /// The physics plant's verdicts, taken at every substep (`None` on the servo plant, which
    /// does not check them).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub physics: Option<PhysicsSummary>,
}

/// A simulated kick.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Simulation {
    /// The kick-foot plan.
    pub plan: KickPlan,
    /// The summary.
    pub summary: SimSummary,
    /// Every cycle.
    pub samples: Vec<SimSample>,
    /// The parameters used.
    pub params: KickParams,
    /// Support polygon while both feet are down (support frame, counter-clockwise).
    pub double_support_polygon: Vec<Vector2<f64>>,
    /// Support polygon of the support sole.
    pub single_support_polygon: Vec<Vector2<f64>>,
    /// The ball's path to its rest (physics plant only), world frame.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub ball_path: Vec<BallPathPoint>,
}

impl Simulation {
    /// A fingerprint of the run: FNV-1a (64 bit) over the bits of every cycle's time, true joint
    /// angles and velocities and, on the physics plant, the world (ball, centre of pressure,
    /// torso pose), then the ball's path. Equal digests mean bit-identical runs, e.g. natively and
    /// in the browser (`kick simulate --digest`).
    #[must_use]
    pub fn digest(&self) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let mut eat = |v: f64| {
            for b in v.to_bits().to_le_bytes() {
                h ^= u64::from(b);
                h = h.wrapping_mul(0x0000_0100_0000_01b3);
            }
        };
        for s in &self.samples {
            eat(s.t);
            s.q_true
                .0
                .iter()
                .chain(s.qd_true.0.iter())
                .for_each(|v| eat(*v));
            if let Some(w) = &s.world {
                w.ball_position.iter().for_each(|v| eat(*v));
                let cop = w.cop.unwrap_or(Vector2::new(f64::NAN, f64::NAN));
                cop.iter().for_each(|v| eat(*v));
                w.torso_position
                    .iter()
                    .chain(w.torso_rotation.iter())
                    .for_each(|v| eat(*v));
            }
        }
        for p in &self.ball_path {
            eat(p.t);
            p.position.iter().for_each(|v| eat(*v));
        }
        h
    }
}

/// Roll, pitch, yaw (z-y-x Euler angles) of a rotation, the same on every target.
fn rpy(r: &nalgebra::Rotation3<f64>) -> Vector3<f64> {
    crate::math::rpy(r)
}

/// Simulates `request` with `params` on `model` against the servo plant, noise seeded by `seed`.
///
/// # Errors
/// [`EngineError`] if the kick cannot be planned or the controller designed.
pub fn simulate(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
    seed: u64,
) -> Result<Simulation, EngineError> {
    Simulator::new(model, params, request, seed)?.run_to_end()
}

/// Like [`simulate`] with any [`Plant`].
///
/// # Errors
/// As [`simulate`].
pub fn simulate_with(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
    plant: &mut dyn Plant,
) -> Result<Simulation, EngineError> {
    Simulator::with_plant(model, params, request, plant)?.run_to_end()
}

/// A simulation that can be advanced a few cycles at a time, so that an interactive caller (the
/// app, at 60 frames per second) can spread one kick over several frames and show it growing.
/// Running it to the end gives exactly what [`simulate`] gives: the same cycles in the same order.
///
/// The sample buffer is reserved for the longest possible run up front; [`Simulator::step`]
/// does not allocate.
pub struct Simulator<P: Plant> {
    engine: KickEngine,
    plant: P,
    ws: ZmpWorkspace,
    /// Leg kinematics of the true posture (for the kick sole's pose).
    kin: KinematicsData,
    samples: Vec<SimSample>,
    double: Vec<Vector2<f64>>,
    single: Vec<Vector2<f64>>,
    max_cycles: usize,
    finished: bool,
    /// The checks between the cycles.
    instants: InstantChecks,
}

/// The share of the robot's weight below which the vertical ground force counts as vanished
/// (1 %, about 0.5 N on the NAO; the physics plant's threshold for its centre of pressure alike).
pub const VANISHED_FORCE_SHARE: f64 = 0.01;

/// The balance checks at every instant (cycles and substeps).
#[derive(Clone, Copy, Debug)]
struct InstantChecks {
    /// (smallest margin, when), m, s.
    margin: (f64, f64),
    /// (smallest vertical force, when), N, s.
    force: (f64, f64),
    /// First instant without a ZMP, s.
    vanished: Option<f64>,
    /// The vertical ground force below which the ZMP is not taken, N: [`VANISHED_FORCE_SHARE`]
    /// of the robot's weight.
    least_force: f64,
    /// Longest interval between two checks, s.
    interval: f64,
    /// (largest tilt of the commanded kick sole while the kick foot is off the ground, when),
    /// rad, s.
    tilt: (f64, f64),
}

impl InstantChecks {
    /// Checks the instant `t` with vertical ground force `force` (N) and ZMP margin `margin`
    /// (m; `None` without a ZMP). Below `least_force` the ZMP p = (moment ⨯ ẑ)/f_z is not a
    /// point the sole can carry: it runs off to ±∞ as f_z → 0 (a margin of −9·10⁷ mm was
    /// reported as a kick's smallest), so that instant counts as the force having vanished.
    fn check(&mut self, t: f64, force: f64, margin: Option<f64>) {
        if force < self.force.0 {
            self.force = (force, t);
        }
        match margin {
            Some(m) if force >= self.least_force => {
                if m < self.margin.0 {
                    self.margin = (m, t);
                }
            }
            _ => {
                self.vanished.get_or_insert(t);
            }
        }
    }
}

impl Simulator<ServoPlant> {
    /// A simulation of `request` with `params` on `model` against the servo plant, noise seeded
    /// by `seed`; no cycle has run yet.
    ///
    /// # Errors
    /// [`EngineError`] if the kick cannot be planned or the controller designed.
    pub fn new(
        model: &RobotModel,
        params: &KickParams,
        request: &KickRequest,
        seed: u64,
    ) -> Result<Self, EngineError> {
        let plant = ServoPlant::new(model, &params.plant, params.cycle_time, seed);
        Self::with_plant(model, params, request, plant)
    }
}

impl<P: Plant> Simulator<P> {
    /// Like [`Simulator::new`] with any [`Plant`] (reset to the engine's stand posture here).
    ///
    /// # Errors
    /// As [`Simulator::new`].
    pub fn with_plant(
        model: &RobotModel,
        params: &KickParams,
        request: &KickRequest,
        mut plant: P,
    ) -> Result<Self, EngineError> {
        let engine = KickEngine::new(model, params, request)?;
        let support = engine.support();
        let kick = support.other();
        plant.reset(&engine.stand().q, support);
        let single = model.support_polygon_of(support);
        let start = engine.plan().reference_points[0].xy();
        let mut both: Vec<Vector2<f64>> = single.clone();
        both.extend(model.support_polygon_of(kick).iter().map(|p| p + start));
        let double = convex_hull(&both);

        // The run ends at Done, or after twice the settle timeout beyond the nominal phases.
        let dt = params.cycle_time;
        let nominal: f64 = engine.phase_plan().durations.iter().sum();
        let max_time = nominal + 2.0 * params.settle_timeout + 1.0;
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let max_cycles = ((max_time / dt).ceil() as usize + 1).min(100_000);
        Ok(Self {
            engine,
            plant,
            ws: ZmpWorkspace::new(model),
            kin: KinematicsData::new(),
            samples: Vec::with_capacity(max_cycles),
            double,
            single,
            max_cycles,
            finished: false,
            instants: InstantChecks {
                margin: (f64::INFINITY, 0.0),
                force: (f64::INFINITY, 0.0),
                vanished: None,
                least_force: VANISHED_FORCE_SHARE * model.total_mass() * GRAVITY,
                interval: dt,
                tilt: (0.0, 0.0),
            },
        })
    }

    /// Runs up to `cycles` more cycles; returns whether the simulation has ended.
    ///
    /// # Errors
    /// [`EngineError`] from the engine or the inverse dynamics of a cycle (the simulation then
    /// counts as ended).
    pub fn step(&mut self, cycles: usize) -> Result<bool, EngineError> {
        for _ in 0..cycles {
            if self.finished {
                break;
            }
            if let Err(e) = self.cycle() {
                self.finished = true;
                return Err(e);
            }
        }
        Ok(self.finished)
    }

    /// One cycle: sense, command, true ZMP, record, advance the plant.
    fn cycle(&mut self) -> Result<(), EngineError> {
        let support = self.engine.support();
        let reading = self.plant.sense();
        let truth: JointState = *self.plant.state();
        let out = self.engine.step(&reading)?;
        let model_ref = self.engine.model();
        let r = zmp(model_ref, &mut self.ws, support, &truth)?;
        // Both legs' forward kinematics of the true posture give the kick sole's pose.
        let kin = &mut self.kin;
        leg_forward_kinematics(model_ref, &truth.q, support, kin);
        leg_forward_kinematics(model_ref, &truth.q, support.other(), kin);
        let support_from_torso = kin.support_from_torso(model_ref, support);
        let kick_sole = support_from_torso * kin.torso_from_sole(model_ref, support.other());
        let double_support = out.phase.double_support();
        if !double_support {
            // The commanded kick sole's tilt: the angle of its normal from the vertical.
            leg_forward_kinematics(model_ref, &out.q_cmd, support, kin);
            leg_forward_kinematics(model_ref, &out.q_cmd, support.other(), kin);
            let cmd_sole = kin.support_from_torso(model_ref, support)
                * kin.torso_from_sole(model_ref, support.other());
            let normal_z = cmd_sole.rotation.matrix()[(2, 2)].clamp(-1.0, 1.0);
            let tilt = crate::math::acos(normal_z);
            if tilt > self.instants.tilt.0 {
                self.instants.tilt = (tilt, out.time);
            }
        }
        let polygon = if double_support {
            &self.double
        } else {
            &self.single
        };
        let support_margin = r.zmp.map(|p| convex_margin(polygon, &p));
        self.instants.check(out.time, r.force.z, support_margin);
        self.samples.push(SimSample {
            t: out.time,
            phase: out.phase,
            q_cmd: out.q_cmd,
            q_true: truth.q,
            qd_true: truth.qd,
            qdd_true: truth.qdd,
            q_est: out.estimate.q,
            zmp_true: r.zmp,
            zmp_est: out.zmp_estimated,
            zmp_ref: out.zmp_reference,
            zmp_cart_table: r.zmp_cart_table,
            com: r.com,
            kick_foot_position: kick_sole.translation.vector,
            kick_foot_rotation: rpy(&kick_sole.rotation),
            support_margin,
            vertical_moment: r.moment.z,
            double_support,
            ik_clamped: out.ik_clamped,
            world: self.plant.world(),
        });
        if out.finished || self.samples.len() >= self.max_cycles {
            self.finished = true;
        } else {
            self.plant.command(&out.q_cmd);
            self.plant.advance(out.phase);
            // Between the cycles: the plant's substep states, against the polygon of this phase.
            let (states, h) = self.plant.substep_states();
            if !states.is_empty() {
                self.instants.interval = h;
            }
            let model = self.engine.model();
            for (k, state) in states.iter().enumerate() {
                let r = zmp(model, &mut self.ws, support, state)?;
                #[allow(clippy::cast_precision_loss)]
                let t = out.time + h * (k + 1) as f64;
                let m = r.zmp.map(|p| convex_margin(polygon, &p));
                self.instants.check(t, r.force.z, m);
            }
        }
        Ok(())
    }

    /// Whether the simulation has ended (the engine finished, the cycle limit was reached, or a
    /// cycle failed).
    #[must_use]
    pub const fn is_finished(&self) -> bool {
        self.finished
    }

    /// The cycles recorded so far.
    #[must_use]
    pub fn samples(&self) -> &[SimSample] {
        &self.samples
    }

    /// The engine (plan, phase plan, parameters, current phase).
    #[must_use]
    pub const fn engine(&self) -> &KickEngine {
        &self.engine
    }

    /// An estimate of the fraction simulated so far: the simulated time over the nominal phase
    /// durations (the settle phases may take longer), at most 0.99 until the run ends, then 1.
    #[must_use]
    pub fn progress(&self) -> f64 {
        if self.finished {
            return 1.0;
        }
        let nominal: f64 = self.engine.phase_plan().durations.iter().sum();
        let t = self.samples.last().map_or(0.0, |s| s.t);
        if nominal > 0.0 {
            (t / nominal).clamp(0.0, 0.99)
        } else {
            0.0
        }
    }

    /// Runs the remaining cycles and returns the whole simulation.
    ///
    /// # Errors
    /// As [`Simulator::step`].
    pub fn run_to_end(mut self) -> Result<Simulation, EngineError> {
        while !self.step(usize::MAX)? {}
        Ok(self.into_simulation())
    }

    /// The simulation as far as it has run (a partial one if it has not ended: its summary then
    /// covers the recorded cycles only and `balanced` is false).
    #[must_use]
    pub fn into_simulation(self) -> Simulation {
        self.into_parts().0
    }

    /// The plant (e.g. to read what a physics plant recorded).
    #[must_use]
    pub const fn plant(&self) -> &P {
        &self.plant
    }

    /// The plant, mutable (e.g. to let a physics plant settle in slices before the first cycle).
    pub const fn plant_mut(&mut self) -> &mut P {
        &mut self.plant
    }

    /// Like [`Simulator::into_simulation`], also giving the plant back.
    #[must_use]
    pub fn into_parts(mut self) -> (Simulation, P) {
        if self.finished && self.engine.finished() {
            self.plant.finish();
        }
        let summary = summarise(
            &self.engine,
            &self.samples,
            &self.instants,
            self.plant.physics_summary().as_ref(),
        );
        let ball_path = self.plant.ball_path().to_vec();
        (
            Simulation {
                plan: *self.engine.plan(),
                summary,
                samples: self.samples,
                params: *self.engine.params(),
                double_support_polygon: self.double,
                single_support_polygon: self.single,
                ball_path,
            },
            self.plant,
        )
    }
}

/// The joints whose command sits at a limit in cycles where the IK clamped (module
/// documentation of [`SimSummary::joints_at_limit`]).
fn joints_at_limit(model: &RobotModel, samples: &[SimSample]) -> Vec<JointAtLimit> {
    let mut out: Vec<JointAtLimit> = Vec::new();
    for s in samples.iter().filter(|s| s.ik_clamped) {
        for joint in &model.joints {
            let q = s.q_cmd[joint.id];
            let tol = 1e-9;
            if q <= joint.lower + tol || q >= joint.upper - tol {
                if let Some(a) = out.iter_mut().find(|a| a.joint == joint.id) {
                    a.cycles += 1;
                    a.last = s.t;
                } else {
                    out.push(JointAtLimit {
                        joint: joint.id,
                        cycles: 1,
                        first: s.t,
                        last: s.t,
                    });
                }
            }
        }
    }
    out
}

fn summarise(
    engine: &KickEngine,
    samples: &[SimSample],
    instants: &InstantChecks,
    physics: Option<&PhysicsSummary>,
) -> SimSummary {
    let plan = engine.plan();
    let (mut sum2, mut count, mut max_err, mut max_nz) = (0.0, 0usize, 0.0f64, 0.0f64);
    for s in samples {
        if let Some(p) = s.zmp_true {
            let err = (p - s.zmp_ref).norm();
            sum2 += err * err;
            count += 1;
            max_err = max_err.max(err);
        }
        max_nz = max_nz.max(s.vertical_moment.abs());
    }
    #[allow(clippy::cast_precision_loss)]
    let n = count.max(1) as f64;
    // No instant checked (an empty run): nothing was outside.
    let min_margin = if instants.margin.0.is_finite() {
        instants.margin
    } else {
        (0.0, 0.0)
    };
    // The commanded joint speeds against the velocity limits.
    let mut peak_velocity = (0.0, JointId::HeadYaw, 0.0);
    let dt = engine.params().cycle_time;
    for w in samples.windows(2) {
        for joint in &engine.model().joints {
            let v = (w[1].q_cmd[joint.id] - w[0].q_cmd[joint.id]).abs() / dt;
            let ratio = v / joint.velocity_limit;
            if ratio > peak_velocity.0 {
                peak_velocity = (ratio, joint.id, w[1].t);
            }
        }
    }
    let min_force = if instants.force.0.is_finite() {
        instants.force
    } else {
        (0.0, 0.0)
    };
    // The first touch of the true kick-foot contour with the ball (top view, as in the planner),
    // and the true foot speed there (central difference).
    let kick = plan.request.kick_foot;
    let contour = engine.params().planner.contour.for_foot(kick);
    let outward = match kick {
        Foot::Right => 1.0,
        Foot::Left => -1.0,
    };
    let radius = engine.params().planner.ball_radius;
    let touch = samples.windows(3).find(|w| {
        let clearance = crate::trajectory::contour_clearance(
            &contour,
            outward,
            &w[1].kick_foot_position.xy(),
            &plan.request.ball,
            radius,
        );
        !w[1].double_support && clearance <= 0.0
    });
    let contact_time = touch.map(|w| w[1].t);
    let contact_speed = touch.map_or(0.0, |w| {
        ((w[2].kick_foot_position - w[0].kick_foot_position) / (w[2].t - w[0].t)).norm()
    });
    let mut phases = engine.phase_log().to_vec();
    if let Some(last) = samples.last()
        && phases.last().is_none_or(|p| p.phase != Phase::Done)
        && engine.phase() != Phase::Done
    {
        // The run hit the time limit inside a phase.
        phases.push(PhaseRecord {
            phase: engine.phase(),
            start: last.t,
            duration: 0.0,
            end: PhaseEnd::Timeout,
        });
    }
    let balanced = engine.finished()
        && physics.map_or(
            min_margin.0 >= 0.0 && instants.vanished.is_none(),
            PhysicsSummary::stable,
        );
    SimSummary {
        controller: engine.params().controller,
        kick_foot: plan.request.kick_foot,
        balanced,
        min_margin: min_margin.0,
        min_margin_time: min_margin.1,
        margin_interval: instants.interval,
        min_vertical_force: min_force.0,
        vertical_force_vanished: instants.vanished,
        rms_tracking_error: (sum2 / n).sqrt(),
        max_tracking_error: max_err,
        total_time: samples.last().map_or(0.0, |s| s.t),
        phases,
        requested_speed: plan.requested_speed,
        speed: plan.speed,
        speed_reduced: plan.speed_reduced,
        adaptations: engine.adaptations().to_vec(),
        planned_contact_speed: plan.contact_speed,
        contact_time,
        contact_speed,
        max_vertical_moment: max_nz,
        clamped_cycles: engine.ik_clamped_cycles(),
        joints_at_limit: joints_at_limit(engine.model(), samples),
        max_kick_sole_tilt: instants.tilt.0,
        max_kick_sole_tilt_time: instants.tilt.1,
        peak_command_velocity_ratio: peak_velocity.0,
        peak_command_velocity_joint: peak_velocity.1,
        peak_command_velocity_time: peak_velocity.2,
        cycles: samples.len(),
        physics: physics.copied(),
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    clippy::needless_range_loop,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss
)]
mod tests;
