//! [`PhysicsPlant`]: the robot, the ground and the ball in rapier, behind the engine's
//! [`Plant`] trait, so that the unchanged kick engine runs against it closed loop.
//!
//! Each engine cycle ΔT is split into n = ⌈ΔT / substep⌉ equal substeps h = ΔT / n. At the start
//! of each substep the servos' proportional torques are applied ([`crate::servo`]), the ball's
//! rolling resistance ([`crate::ball`]), and the world is stepped by h; then the joint state, the
//! ground's load ([`crate::ground`]) and every verdict are read. Before the kick the robot stands
//! for `settle_time` holding its start posture (not judged), so the kick starts from rest.
//!
//! The world frame is the support-foot frame at reset; the support foot is free to move in it.

mod export;
mod judge;
mod sensing;

use crate::ball::{BallRoll, BallTrack, rolling_resistance};
use crate::convert::{na_pose, na_rotation, na_vec3};
use crate::ground::GroundReading;
use crate::robot::{BALL, GROUND, RobotBodies, SOLE_POINTS, build, foot_index, groups};
use crate::servo::{CommandQueue, motor_torque};
use crate::verdict::Verdicts;
use kick_core::Foot;
use kick_core::dynamics::JointState;
use kick_core::engine::{ArmMode, KickParams, Phase, PlantParams};
use kick_core::estimation::SensorReading;
use kick_core::robot::joint::{JointId, Joints};
use kick_core::robot::kinematics::{KinematicsData, Pose, forward_kinematics};
use kick_core::robot::model::RobotModel;
use kick_core::sim::noise::Noise;
use kick_core::sim::plant::Plant;
use kick_core::sim::world::{
    BallOutcome, BallPathPoint, PhysicsParams, PhysicsSummary, UpperBody, WorldSample,
};
use kick_core::trajectory::KickRequest;
use nalgebra::{Translation3, Vector2, Vector3};
use rapier3d_f64::glamx::DVec3;
use rapier3d_f64::prelude::{
    ColliderBuilder, ColliderHandle, PhysicsWorld, RigidBodyBuilder, RigidBodyHandle,
};

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.81;

/// Accelerometer position in the torso frame, m (URDF, `nao-model.md` §2).
const IMU: Vector3<f64> = Vector3::new(-0.008, 0.00606, 0.027);

/// A support-sole vertex higher than this above the ground lifts the sole, m.
const LIFT_HEIGHT: f64 = 0.002;
/// A support sole tilted more than this has lifted, rad (2°).
const LIFT_TILT: f64 = 2.0 * std::f64::consts::PI / 180.0;
/// A torso tilted more than this has fallen, rad (45°).
const FALL_TILT: f64 = std::f64::consts::FRAC_PI_4;
/// A contact point carrying more than this touches the ground, N.
const TOUCH_FORCE: f64 = 0.05;

/// Errors of the physics plant.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PhysicsError {
    /// A parameter is out of range.
    #[error("invalid physics parameter {name} = {}: {expected}", kick_core::display::Num(*.value))]
    Parameter {
        /// Its path, e.g. `physics.servo.stiffness`.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What would be valid.
        expected: &'static str,
    },
    /// The robot could not be built (not expected for the NAO model).
    #[error("the physics world could not be built: {0}")]
    Build(String),
}

/// The physics plant (module documentation).
#[allow(clippy::struct_excessive_bools)] // independent switches and states
pub struct PhysicsPlant {
    model: RobotModel,
    physics: PhysicsParams,
    plant: PlantParams,
    cycle: f64,
    substeps: usize,
    h: f64,
    seed: u64,
    noise: Noise,
    ball_start: Vector2<f64>,
    ball_radius: f64,
    demanded_direction: f64,
    upper_articulated: bool,
    /// Whether the MJCF export simulates the head and arms ([`mjcf_upper_articulated`]).
    mjcf_articulated: bool,
    world: PhysicsWorld,
    robot: Option<RobotBodies>,
    ground: Option<ColliderHandle>,
    ball: Option<RigidBodyHandle>,
    ball_collider: Option<ColliderHandle>,
    commands: CommandQueue,
    state: JointState,
    support: Foot,
    /// Kick time of the current state, s.
    time: f64,
    /// The ground's load in the last substep.
    reading: GroundReading,
    /// Torque and speed ratios of every joint in the last substep (diagnostics).
    last_torque: Joints,
    /// The target each servo held in the last substep, rad (for the tracking error).
    last_target: Joints,
    /// Velocity of the IMU point at the start of the cycle (world), m/s.
    imu_velocity: Vector3<f64>,
    /// Specific force at the IMU over the last cycle (torso frame), m/s².
    accelerometer: Vector3<f64>,
    verdicts: Verdicts,
    ball_track: BallTrack,
    ball_path: Vec<BallPathPoint>,
    ball_outcome: Option<BallOutcome>,
    finished: bool,
    /// Torso height above the ground in the stand posture, m.
    stand_torso_height: f64,
    /// The support sole's origin after settling, m.
    support_start: Vector3<f64>,
    substeps_done: usize,
    /// Scratch for support polygons.
    scratch: Vec<Vector2<f64>>,
    hull: Vec<Vector2<f64>>,
    kin: KinematicsData,
    /// The start posture of the last reset.
    q0: Joints,
    /// Record the servo targets of every substep (for a replay in MuJoCo).
    record_controls: bool,
    /// Settle in slices ([`PhysicsPlant::settle`]) instead of in `reset`.
    defer_settling: bool,
    /// Settling substeps still to run.
    settle_pending: usize,
    /// The ball's roll after the robot has finished.
    roll: Option<BallRoll>,
    controls: Vec<ControlRow>,
}

/// The servo targets of one substep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlRow {
    /// Kick time at the start of the substep, s (negative while settling).
    pub t: f64,
    /// The target of every joint, rad (that of a welded or motorless joint is unused).
    pub u: Joints,
}

impl PhysicsPlant {
    /// A physics plant for a kick of `request` with `params` on `model`, sensor noise seeded by
    /// `seed`: cycle ΔT, command delay and sensor noise from `params.plant`, the world from
    /// `params.physics`, the ball (radius `params.planner.ball_radius`) at the request's ball.
    ///
    /// # Errors
    /// [`PhysicsError::Parameter`] for an out-of-range parameter.
    pub fn new(
        model: &RobotModel,
        params: &KickParams,
        request: &KickRequest,
        seed: u64,
    ) -> Result<Self, PhysicsError> {
        params.validate().map_err(|e| PhysicsError::Parameter {
            name: e.name,
            value: e.value,
            expected: e.expected,
        })?;
        let physics = params.physics;
        let cycle = params.cycle_time;
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let substeps = ((cycle / physics.substep - 1e-9).ceil() as usize).max(1);
        #[allow(clippy::cast_precision_loss)]
        let h = cycle / substeps as f64;
        let upper_articulated = upper_body_articulated(params);
        Ok(Self {
            model: model.clone(),
            physics,
            plant: params.plant,
            cycle,
            substeps,
            h,
            seed,
            noise: Noise::new(seed),
            ball_start: request.ball,
            ball_radius: params.planner.ball_radius,
            demanded_direction: request.direction,
            upper_articulated,
            mjcf_articulated: mjcf_upper_articulated(params),
            world: PhysicsWorld::new(),
            robot: None,
            ground: None,
            ball: None,
            ball_collider: None,
            commands: CommandQueue::new(
                params.plant.delay_cycles,
                params.plant.delay_fraction,
                &Joints::ZERO,
            ),
            state: JointState::default(),
            support: request.kick_foot.other(),
            time: 0.0,
            reading: GroundReading::default(),
            last_torque: Joints::ZERO,
            last_target: Joints::ZERO,
            imu_velocity: Vector3::zeros(),
            accelerometer: Vector3::new(0.0, 0.0, GRAVITY),
            verdicts: Verdicts::new(),
            ball_track: BallTrack::default(),
            ball_path: Vec::new(),
            ball_outcome: None,
            finished: false,
            stand_torso_height: 0.0,
            support_start: Vector3::zeros(),
            substeps_done: 0,
            scratch: Vec::with_capacity(64),
            hull: Vec::with_capacity(128),
            kin: KinematicsData::new(),
            q0: Joints::ZERO,
            record_controls: false,
            defer_settling: false,
            settle_pending: 0,
            roll: None,
            controls: Vec::new(),
        })
    }

    /// Whether the robot has fallen (torso tilt or height, at any substep so far).
    #[must_use]
    pub const fn fell(&self) -> bool {
        self.verdicts.fall_time.is_some()
    }

    /// Whether the kick foot has touched the ball and the ball has not left it yet.
    #[must_use]
    pub const fn ball_on_foot(&self) -> bool {
        self.ball_track.touch.is_some() && self.ball_track.launch.is_none()
    }

    /// Puts the ball at `ball` (support-foot frame, m) instead of the request's ball, e.g. where
    /// the robot's perception was off; takes effect at the next [`Plant::reset`] (which
    /// [`kick_core::sim::Simulator::with_plant`] calls).
    ///
    /// # Errors
    /// [`PhysicsError::Parameter`] when a coordinate is not finite or more than 1 m away.
    pub fn set_ball_start(&mut self, ball: Vector2<f64>) -> Result<(), PhysicsError> {
        for (name, value) in [("ball.x", ball.x), ("ball.y", ball.y)] {
            if !(value.is_finite() && value.abs() <= 1.0) {
                return Err(PhysicsError::Parameter {
                    name,
                    value,
                    expected: "a finite coordinate within ±1 m",
                });
            }
        }
        self.ball_start = ball;
        Ok(())
    }

    /// Follows the ball to its rest after the robot has finished, up to `max_steps` steps of the
    /// ball alone; returns whether that is done (what [`Plant::finish`] completes at once, to
    /// spread over frames).
    pub fn roll_ball(&mut self, max_steps: usize) -> bool {
        if self.finished {
            return true;
        }
        if self.roll.is_none() {
            let (Some(ball), Some(_)) = (self.ball, self.robot.as_ref()) else {
                return true;
            };
            let body = &self.world.bodies[ball];
            let start = (
                na_vec3(body.translation()),
                na_vec3(body.linvel()),
                na_vec3(body.angvel()),
            );
            self.roll = Some(BallRoll::new(
                start,
                self.ball_radius,
                &self.physics,
                self.time,
                self.cycle,
            ));
        }
        self.roll
            .as_mut()
            .is_none_or(|roll| roll.roll(max_steps, &mut self.ball_path))
    }

    /// Leaves the settling before the kick to [`PhysicsPlant::settle`] (to spread it over
    /// frames) instead of running it in `reset`; the first cycle runs what is left of it.
    pub fn defer_settling(&mut self, on: bool) {
        self.defer_settling = on;
    }

    /// Runs up to `max_substeps` of the settling before the kick; returns whether it is done.
    pub fn settle(&mut self, max_substeps: usize) -> bool {
        for _ in 0..max_substeps.min(self.settle_pending) {
            let k = self.settle_total() - self.settle_pending;
            #[allow(clippy::cast_precision_loss)]
            let s = (k % self.substeps) as f64 / self.substeps as f64;
            self.substep(s, None);
            self.time += self.h;
            self.settle_pending -= 1;
            if self.settle_pending == 0 {
                self.settled();
            }
        }
        self.settle_pending == 0
    }

    /// Substeps of the whole settling.
    fn settle_total(&self) -> usize {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let n = (self.physics.settle_time / self.h).round() as usize;
        n
    }

    /// The state after settling: the kick's clock starts.
    fn settled(&mut self) {
        self.time = 0.0;
        self.imu_velocity = self.imu_velocity();
        if let Some(robot) = &self.robot {
            self.support_start = self.sole_pose(robot, self.support).translation.vector;
        }
        self.record_ball();
    }

    /// The substep length h, s.
    #[must_use]
    pub const fn substep_length(&self) -> f64 {
        self.h
    }

    /// Substeps per engine cycle.
    #[must_use]
    pub const fn substeps_per_cycle(&self) -> usize {
        self.substeps
    }

    /// Whether the head and arms are simulated (otherwise welded to the torso).
    #[must_use]
    pub const fn upper_body_articulated(&self) -> bool {
        self.upper_articulated
    }

    /// The rapier world (read-only).
    #[must_use]
    pub const fn physics_world(&self) -> &PhysicsWorld {
        &self.world
    }

    /// The robot's whole-body centre of mass in the world (from the physics bodies), m.
    #[must_use]
    pub fn com(&self) -> Vector3<f64> {
        let Some(robot) = &self.robot else {
            return Vector3::zeros();
        };
        let (mut m, mut mc) = (0.0, Vector3::zeros());
        for body in robot
            .joints
            .iter()
            .flatten()
            .map(|j| j.body)
            .chain([robot.torso])
        {
            let b = &self.world.bodies[body];
            m += b.mass();
            mc += na_vec3(b.center_of_mass()) * b.mass();
        }
        if m > 0.0 { mc / m } else { mc }
    }

    /// The pose of every link in the world (welded links at their angles on the torso), for
    /// drawing the robot where the physics has it.
    #[must_use]
    pub fn link_poses(&self) -> Option<[Pose; kick_core::robot::joint::LINK_COUNT]> {
        let robot = self.robot.as_ref()?;
        let mut poses = [Pose::identity(); kick_core::robot::joint::LINK_COUNT];
        poses[0] = na_pose(self.world.bodies[robot.torso].position());
        for joint in &self.model.joints {
            let child = joint.id.child_link();
            poses[child] = match robot.joints[joint.id.index()] {
                Some(j) => na_pose(self.world.bodies[j.body].position()),
                None => {
                    poses[joint.parent]
                        * Translation3::from(joint.origin)
                        * kick_core::robot::kinematics::axis_rotation(
                            &joint.axis.into_inner(),
                            robot.welded[joint.id],
                        )
                }
            };
        }
        Some(poses)
    }

    /// The motor torque of every joint in the last substep, N·m (welded joints: 0).
    #[must_use]
    pub const fn torques(&self) -> &Joints {
        &self.last_torque
    }

    /// The pose of the sole of `foot` in the world.
    fn sole_pose(&self, robot: &RobotBodies, foot: Foot) -> Pose {
        let body = &self.world.bodies[robot.feet[foot_index(foot)].body];
        na_pose(body.position()) * Translation3::new(0.0, 0.0, -self.model.foot_height)
    }

    /// Builds the world: ground, robot at `q0` with the sole of `support` as the world frame,
    /// ball at rest on the ground.
    fn build_world(&mut self, q0: &Joints, support: Foot) -> Result<(), PhysicsError> {
        let mut world = PhysicsWorld::new();
        world.gravity = DVec3::new(0.0, 0.0, -GRAVITY);
        let ip = &mut world.integration_parameters;
        ip.dt = self.h;
        ip.num_solver_iterations = self.physics.contact.solver_iterations;
        // rapier's contact recycling (on by default) keeps a pair's contact points without a new
        // narrow phase while the pair's relative pose has moved less than 5 cm
        // (`contact_recycle_distance` at length unit 1 m), and the solver re-derives their
        // separation from body-fixed anchors along the old normal. For two feet sliding past
        // each other within the prediction distance (20 mm) that separation runs negative while
        // the solids are apart: in the 50° kick at (0.17, −0.07) m a manifold point kept 18.0 mm
        // for 12 substeps while 94–170 N pushed apart two feet 10.7 mm from each other, and the
        // support sole lifted. So every pair gets a fresh narrow phase in every substep.
        ip.contact_recycling = false;
        ip.static_contact_softness.natural_frequency = self.physics.contact.natural_frequency;
        ip.static_contact_softness.damping_ratio = self.physics.contact.damping_ratio;
        ip.contact_softness.natural_frequency = self.physics.contact.natural_frequency;
        ip.contact_softness.damping_ratio = self.physics.contact.damping_ratio;
        // Ground: a fixed slab, top face at z = 0.
        let ground_body =
            world.insert_body(RigidBodyBuilder::fixed().translation(DVec3::new(0.0, 0.0, -0.5)));
        let ground = world.insert_collider(
            ColliderBuilder::cuboid(50.0, 50.0, 0.5)
                .friction(self.physics.foot.friction)
                .restitution(0.0)
                .collision_groups(groups(GROUND, SOLE_POINTS | BALL)),
            Some(ground_body),
        );
        // Robot.
        forward_kinematics(&self.model, q0, &mut self.kin);
        let world_from_torso = self.kin.support_from_torso(&self.model, support);
        let robot = build(
            &mut world,
            &self.model,
            &self.physics,
            q0,
            &world_from_torso,
            self.upper_articulated,
        )
        .map_err(PhysicsError::Build)?;
        self.stand_torso_height = world_from_torso.translation.vector.z;
        // Ball: a solid sphere resting on the ground.
        let r = self.ball_radius;
        let ball = world.insert_body(
            RigidBodyBuilder::dynamic()
                .translation(DVec3::new(self.ball_start.x, self.ball_start.y, r))
                .ccd_enabled(true)
                .can_sleep(false),
        );
        let ball_collider = world.insert_collider(
            crate::ball::ball_collider(r, &self.physics.ball),
            Some(ball),
        );
        self.world = world;
        self.robot = Some(robot);
        self.ground = Some(ground);
        self.ball = Some(ball);
        self.ball_collider = Some(ball_collider);
        Ok(())
    }

    /// Applies the servo torques for fraction `s` of the cycle and records their ratios; the
    /// welded head and arms follow their targets ([`crate::robot::follow_welded`]).
    fn apply_servos(&mut self, s: f64) {
        if let Some(robot) = &mut self.robot {
            let mut welded = robot.welded;
            for id in JointId::ALL {
                if robot.joints[id.index()].is_none() {
                    let joint = self.model.joint(id);
                    welded[id] = self.commands.target(id, s).clamp(joint.lower, joint.upper);
                }
            }
            crate::robot::follow_welded(
                &mut self.world,
                robot,
                &self.model,
                &welded,
                &mut self.kin,
            );
        }
        let Some(robot) = &self.robot else {
            return;
        };
        for body in robot
            .joints
            .iter()
            .flatten()
            .map(|j| j.body)
            .chain([robot.torso])
        {
            self.world.bodies[body].reset_torques(false);
        }
        let servo = &self.physics.servo;
        let mut row = ControlRow {
            t: self.time,
            u: Joints::ZERO,
        };
        for id in JointId::ALL {
            let Some(j) = robot.joints[id.index()] else {
                // A welded joint's target is its angle (a replay that simulates it follows it).
                row.u[id] = robot.welded[id];
                continue;
            };
            if id == JointId::RHipYawPitch {
                continue;
            }
            let joint = self.model.joint(id);
            let max = servo.torque_scale * joint.stall_torque;
            let u = self.commands.target(id, s).clamp(joint.lower, joint.upper);
            row.u[id] = u;
            self.last_target[id] = u;
            let (explicit, total) = motor_torque(
                servo.stiffness,
                u,
                self.state.q[id],
                self.state.qd[id],
                max,
                max / joint.velocity_limit,
            );
            self.last_torque[id] = total;
            let axis = *self.world.bodies[j.parent].rotation() * j.axis * explicit;
            self.world.bodies[j.body].add_torque(axis, false);
            self.world.bodies[j.parent].add_torque(-axis, false);
        }
        if self.record_controls {
            self.controls.push(row);
        }
    }

    /// One substep of length h at fraction `s` of the cycle; `phase` is `None` while settling.
    fn substep(&mut self, s: f64, phase: Option<Phase>) {
        self.apply_servos(s);
        if let (Some(ball), Some(ground), Some(ball_collider)) =
            (self.ball, self.ground, self.ball_collider)
        {
            rolling_resistance(
                &mut self.world,
                ball,
                ground,
                ball_collider,
                self.ball_radius,
                &self.physics.ball,
            );
        }
        if let Some(robot) = &self.robot {
            crate::robot::guard_joint_limits(&mut self.world, robot, &self.model);
        }
        let root = self
            .robot
            .as_ref()
            .map(|robot| crate::robot::root_before_step(&self.world, robot));
        self.world.step();
        if let (Some(robot), Some(root)) = (&mut self.robot, root) {
            crate::robot::keep_root_com_on_its_velocity(&mut self.world, robot, root);
        }
        self.read_state();
        self.read_ground();
        if let Some(phase) = phase {
            self.time += self.h;
            self.substeps_done += 1;
            self.judge(phase);
        }
    }
}

/// Whether the physics world simulates the head and arms for `params` (otherwise they are welded
/// to the torso): [`UpperBody::Auto`] articulates them when the arms counter-rotate.
#[must_use]
pub fn upper_body_articulated(params: &KickParams) -> bool {
    match params.physics.upper_body {
        UpperBody::Auto => params.arms.mode == ArmMode::CounterRotate,
        UpperBody::Rigid => false,
        UpperBody::Articulated => true,
    }
}

/// Whether the engine moves the head or arms for `params`: they counter-rotate, or the support
/// arm is raised ([`kick_core::engine::ArmParams::support_roll`]). A welded upper body then
/// follows the commanded angles kinematically (its composite mass properties updated), and the
/// MJCF export articulates it, so that MuJoCo's replay checks that approximation.
#[must_use]
pub fn upper_body_moves(params: &KickParams) -> bool {
    params.arms.mode == ArmMode::CounterRotate || params.arms.support_roll > 0.0
}

/// Whether the MJCF export (and its replay's control columns) simulate the head and arms: where
/// the physics world does, or where they move ([`upper_body_moves`]).
#[must_use]
pub fn mjcf_upper_articulated(params: &KickParams) -> bool {
    upper_body_articulated(params) || upper_body_moves(params)
}

impl Plant for PhysicsPlant {
    fn reset(&mut self, q0: &Joints, support: Foot) {
        let mut q = *q0;
        q.couple_hip_yaw_pitch();
        self.support = support;
        self.noise = Noise::new(self.seed);
        self.commands.reset(&q);
        self.state = JointState::at_rest(q);
        self.verdicts = Verdicts::new();
        self.ball_track = BallTrack::default();
        self.ball_path.clear();
        self.ball_outcome = None;
        self.roll = None;
        self.finished = false;
        self.substeps_done = 0;
        self.q0 = q;
        self.controls.clear();
        // The settling runs before the kick's t = 0.
        self.time = -self.physics.settle_time;
        if self.build_world(&q, support).is_err() {
            // Not expected for the NAO model; the plant then stays without a world and the
            // simulator sees a robot at rest.
            self.robot = None;
            return;
        }
        // Settle: hold the start posture, not judged.
        self.settle_pending = self.settle_total();
        if self.settle_pending == 0 {
            self.settled();
        } else if !self.defer_settling {
            self.settle(usize::MAX);
        }
    }

    fn state(&self) -> &JointState {
        &self.state
    }

    fn sense(&mut self) -> SensorReading {
        let p = &self.plant;
        let mut q = Joints::ZERO;
        for j in JointId::ALL {
            let mut v = self.state.q[j] + p.encoder_noise * self.noise.normal();
            if p.encoder_resolution > 0.0 {
                v = kick_core::math::round(v / p.encoder_resolution) * p.encoder_resolution;
            }
            q[j] = v;
        }
        q[JointId::RHipYawPitch] = q[JointId::LHipYawPitch];
        let noise = Vector3::new(
            self.noise.normal(),
            self.noise.normal(),
            self.noise.normal(),
        ) * p.gyro_noise;
        let (gyro, fsr) = match &self.robot {
            Some(robot) => {
                let body = &self.world.bodies[robot.torso];
                let r = na_rotation(*body.rotation());
                (
                    r.inverse() * na_vec3(body.angvel()) + noise,
                    Some(self.fsr(robot)),
                )
            }
            None => (noise, None),
        };
        SensorReading {
            q,
            gyro,
            fsr,
            accelerometer: Some(self.accelerometer),
        }
    }

    fn command(&mut self, q_cmd: &Joints) {
        self.commands.push(q_cmd);
    }

    fn advance(&mut self, phase: Phase) {
        if self.robot.is_none() {
            return;
        }
        self.settle(usize::MAX);
        // The lift-off load of a robot lying on the floor says nothing about the kick.
        if phase == Phase::StrikeOut
            && self.verdicts.kick_foot_load_at_lift_off.is_none()
            && self.verdicts.fall_time.is_none()
        {
            let kick = foot_index(self.support.other());
            self.verdicts.kick_foot_load_at_lift_off = Some(self.reading.force[kick]);
            self.verdicts.kick_foot_lift_start = Some(self.time);
        }
        let qd_start = self.state.qd;
        for k in 0..self.substeps {
            #[allow(clippy::cast_precision_loss)]
            let s = k as f64 / self.substeps as f64;
            self.substep(s, Some(phase));
        }
        // The joint accelerations reported are the mean over the cycle: a substep's velocity
        // difference carries every contact impulse of that millisecond, which the inverse
        // dynamics of the true motion (the simulator's `zmp_true`) would turn into spikes of
        // metres.
        for j in JointId::ALL {
            self.state.qdd[j] = (self.state.qd[j] - qd_start[j]) / self.cycle;
        }
        let v = self.imu_velocity();
        if let Some(robot) = &self.robot {
            let r = na_rotation(*self.world.bodies[robot.torso].rotation());
            let a = (v - self.imu_velocity) / self.cycle;
            self.accelerometer = r.inverse() * (a + Vector3::new(0.0, 0.0, GRAVITY));
        }
        self.imu_velocity = v;
        self.record_ball();
    }

    fn world(&self) -> Option<WorldSample> {
        self.sample()
    }

    fn physics_summary(&self) -> Option<PhysicsSummary> {
        self.robot.as_ref()?;
        let v = &self.verdicts;
        let ball = self.ball_outcome.or_else(|| {
            let position = na_vec3(self.world.bodies[self.ball?].translation());
            self.ball_track.outcome(
                &self.ball_start,
                &position.xy(),
                self.demanded_direction,
                false,
                &self.physics.ball,
            )
        });
        Some(PhysicsSummary {
            fell: v.fall_time.is_some(),
            fall_time: v.fall_time,
            support_sole_lifted: v.lift_time.is_some(),
            lift_time: v.lift_time,
            max_support_sole_tilt: v.max_tilt.value,
            max_support_sole_slip: v.max_slip.value,
            max_support_sole_yaw: v.max_yaw.value,
            min_cop_margin: if v.min_cop_margin.value.is_finite() {
                v.min_cop_margin.value
            } else {
                0.0
            },
            min_cop_margin_time: v.min_cop_margin.time,
            vertical_force_vanished: v.vertical_force_vanished,
            kick_foot_load_at_lift_off: v.kick_foot_load_at_lift_off,
            weight: self.model.total_mass() * GRAVITY,
            min_foot_clearance: if v.min_foot_clearance.value.is_finite() {
                v.min_foot_clearance.value
            } else {
                1.0
            },
            min_foot_clearance_time: v.min_foot_clearance.time,
            kick_foot_lift_start: v.kick_foot_lift_start,
            kick_foot_off_ground_time: v.kick_foot_off_ground,
            // A swing whose foot never left the ground touched it all along.
            kick_foot_ground_contact: v.kick_foot_ground_contact.is_some()
                || (v.kick_foot_lift_start.is_some() && v.kick_foot_off_ground.is_none()),
            kick_foot_ground_contact_time: v.kick_foot_ground_contact,
            peak_torque_ratio: v.peak_torque.value,
            peak_torque_joint: v.peak_torque_joint,
            peak_torque_time: v.peak_torque.time,
            peak_velocity_ratio: v.peak_velocity.value,
            max_tracking_error: v.max_tracking_error.value,
            max_tracking_error_joint: v.max_tracking_error_joint,
            max_tracking_error_time: v.max_tracking_error.time,
            max_tracking_error_saturated: v.max_tracking_error.value * self.physics.servo.stiffness
                >= self.physics.servo.torque_scale
                    * self.model.joint(v.max_tracking_error_joint).stall_torque,
            ball,
            substeps: self.substeps_done,
            substep: self.h,
            upper_body_articulated: self.upper_articulated,
        })
    }

    fn finish(&mut self) {
        if self.finished {
            return;
        }
        self.roll_ball(usize::MAX);
        self.finished = true;
        if let Some(roll) = &self.roll {
            self.ball_outcome = self.ball_track.outcome(
                &self.ball_start,
                &roll.position().xy(),
                self.demanded_direction,
                roll.stopped(),
                &self.physics.ball,
            );
        }
    }

    fn ball_path(&self) -> &[BallPathPoint] {
        &self.ball_path
    }
}
