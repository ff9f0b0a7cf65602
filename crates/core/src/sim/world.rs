//! The physics world as plain data: its parameters ([`PhysicsParams`]) and what a physics plant
//! reports — a [`WorldSample`] every cycle and a [`PhysicsSummary`] of verdicts taken at every
//! substep. The physics engine itself lives in the `kick-physics` crate, so this crate stays free
//! of it; these types let the simulator, the command line and the app carry its results.
//!
//! Frames: the **world frame** is the support-foot frame at the start of the kick (origin on the
//! ground below the support ankle, x forward, y left, z up); the support foot may move in it
//! (slip, tilt), which is what the verdicts watch. SI units (m, s, rad, N), except the ball's
//! launch direction and direction error, which are in degrees (the `--direction` convention).

use crate::robot::joint::JointId;
use nalgebra::{Vector2, Vector3};
use serde::{Deserialize, Serialize};

/// Which head and arm joints the physics world simulates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UpperBody {
    /// Welded to the torso while the engine holds them still or only raises the support arm
    /// (arm mode `hold`, the default), articulated when the arms counter-rotate.
    #[default]
    Auto,
    /// Always welded: the head and arms are one rigid body with the torso (their masses, COMs
    /// and inertias included), their servos assumed perfectly stiff. A welded body follows the
    /// commanded angles kinematically: where they change, the torso takes the composite mass
    /// properties at the new angles (the links' own reaction forces left out).
    Rigid,
    /// Always articulated: every joint is a simulated servo.
    Articulated,
}

/// The joint servos of the physics plant: NAO position control as a DC motor behind a gear,
/// driven by a saturating proportional controller,
///
/// τ = τ_stall · clamp(k (u − θ), −1, 1) − (τ_stall / ω₀) · θ̇,
///
/// with k τ_stall = `stiffness` the position gain, τ_stall the motor's stall torque at the joint
/// and ω₀ its no-load speed at the joint (the model's velocity limit): the second term is the
/// back-EMF, which makes ω₀ the largest speed the servo can reach and lets the torque fall
/// linearly with speed. The rotor's reflected inertia J_rotor·N² (N = ω_motor/ω₀ the gear ratio)
/// adds to each joint's inertia.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ServoParams {
    /// Position gain k·τ_stall, N·m/rad. Default 200 (stiff: 0.43° of deflection per 1.5 N·m of
    /// load, the support knee's torque in single support; also the MuJoCo check).
    pub stiffness: f64,
    /// Fraction of the stall torque the controller may command (the NAO's joint "stiffness"
    /// setting limits the motor current), (0, 1]. Default 1.
    pub torque_scale: f64,
    /// Rotor inertia J_rotor of each motor, kg·m². Default 1e-7 (1 g·cm²): typical of coreless
    /// DC motors of the NAO's 22 mm size class (catalogue values 0.5 … 1.5 g·cm²; the NAO
    /// datasheet gives none). Reflected through the gear it is 4.1e-3 kg·m² at a roll joint
    /// (N = 201.3) and 1.7e-3 kg·m² at a pitch joint (N = 130.85).
    pub rotor_inertia: f64,
    /// No-load motor speed, rad/s. Default 911.1 (8700 rpm, NAO6 datasheet): with the joint's
    /// no-load speed ω₀ (the model's velocity limit) it gives the gear ratio N = ω_motor/ω₀.
    pub motor_speed: f64,
}

impl Default for ServoParams {
    fn default() -> Self {
        Self {
            stiffness: 200.0,
            torque_scale: 1.0,
            rotor_inertia: 1e-7,
            motor_speed: 8700.0 * std::f64::consts::TAU / 60.0,
        }
    }
}

/// The feet's collision shapes and contact with the carpet.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FootParams {
    /// Height of each foot's solid above its sole, m. Default 0.030: the foot collision box of
    /// B-Human's SimRobot NAO V6 model (`NaoV6H25.rsi3`: 150 × 75 × 30 mm, bottom on the sole),
    /// `nao-model.md` §5.
    pub solid_height: f64,
    /// Radius of the contact spheres at the support-polygon vertices under each sole, m.
    /// Default 0.001 (points, as far as the contact solver is concerned).
    pub contact_radius: f64,
    /// Sole–carpet friction coefficient. Default 1.0 (rubber soles on SPL carpet are commonly
    /// taken as 0.8 … 1.2; 1.0 is also MuJoCo's default).
    pub friction: f64,
}

impl Default for FootParams {
    fn default() -> Self {
        Self {
            solid_height: 0.030,
            contact_radius: 0.001,
            friction: 1.0,
        }
    }
}

/// The ball (its radius is the planner's `ball_radius`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BallParams {
    /// Mass, kg. Default 0.045 (B-Human's SimRobot SPL ball; `nao-model.md` §6). The inertia is
    /// that of a solid sphere, 2/5·m·r².
    pub mass: f64,
    /// Coefficient of restitution of the ball on the carpet and on the foot, [0, 1]. Default 0.5
    /// (a soft foam ball; its rebound from a 0.2 m drop is e²·0.2 m).
    pub restitution: f64,
    /// Ball–carpet and ball–foot friction coefficient. Default 0.3 (SimRobot `Ball2016SPL`).
    pub friction: f64,
    /// Rolling deceleration on the carpet, m/s². Default 0.30 (B-Human `ballSpecification.cfg`
    /// since 2022). Modelled as a rolling-resistance couple of magnitude (7/5)·m·r·a against
    /// the ball's spin while it touches the ground, so a rolling ball slows by exactly a.
    pub rolling_deceleration: f64,
}

impl Default for BallParams {
    fn default() -> Self {
        Self {
            mass: 0.045,
            restitution: 0.5,
            friction: 0.3,
            rolling_deceleration: 0.30,
        }
    }
}

/// The contact solver.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContactParams {
    /// Natural frequency of the contact constraints with the ground, Hz (the engine's contact
    /// softness). Default 60 (rapier's default for contacts with fixed bodies).
    pub natural_frequency: f64,
    /// Damping ratio of the contact constraints. Default 10 (rapier's default: no bounce).
    pub damping_ratio: f64,
    /// Solver iterations per substep. Default 1.
    pub solver_iterations: usize,
}

impl Default for ContactParams {
    fn default() -> Self {
        Self {
            natural_frequency: 60.0,
            damping_ratio: 10.0,
            solver_iterations: 1,
        }
    }
}

/// Every parameter of the physics plant (the encoder and gyro noise, the command delay and the
/// cycle come from [`crate::engine::PlantParams`] and [`crate::engine::KickParams`], shared with
/// the servo plant).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PhysicsParams {
    /// Longest physics substep, s; each engine cycle is split into ⌈ΔT / substep⌉ equal
    /// substeps, and every verdict is taken at every substep. Default 0.001.
    pub substep: f64,
    /// Time the robot stands in the world holding its start posture before the kick begins, so
    /// that the contacts and servos have settled, s. Default 0.2.
    pub settle_time: f64,
    /// How long the ball is followed after the robot has finished, at most, s. Default 30.
    pub ball_time: f64,
    /// Which head and arm joints are simulated. Default auto.
    pub upper_body: UpperBody,
    /// Joint servos.
    pub servo: ServoParams,
    /// Feet.
    pub foot: FootParams,
    /// Ball.
    pub ball: BallParams,
    /// Contact solver.
    pub contact: ContactParams,
}

impl Default for PhysicsParams {
    fn default() -> Self {
        Self {
            substep: 0.001,
            settle_time: 0.2,
            ball_time: 30.0,
            upper_body: UpperBody::Auto,
            servo: ServoParams::default(),
            foot: FootParams::default(),
            ball: BallParams::default(),
            contact: ContactParams::default(),
        }
    }
}

impl PhysicsParams {
    /// Checks every parameter: (path, value, valid, what would be valid) of the first bad one.
    ///
    /// # Errors
    /// The parameter's path (e.g. `"physics.servo.stiffness"`), its value and the valid range.
    pub fn validate(&self) -> Result<(), (&'static str, f64, &'static str)> {
        #[allow(clippy::cast_precision_loss)]
        let checks: [(&'static str, f64, bool, &'static str); 15] = [
            (
                "physics.substep",
                self.substep,
                (1e-4..=1e-3).contains(&self.substep),
                "0.1 ms ≤ substep ≤ 1 ms",
            ),
            (
                "physics.settle_time",
                self.settle_time,
                (0.0..=5.0).contains(&self.settle_time),
                "0 ≤ t ≤ 5 s",
            ),
            (
                "physics.ball_time",
                self.ball_time,
                (0.0..=120.0).contains(&self.ball_time),
                "0 ≤ t ≤ 120 s",
            ),
            (
                "physics.servo.stiffness",
                self.servo.stiffness,
                self.servo.stiffness > 0.0 && self.servo.stiffness <= 5000.0,
                "0 < k ≤ 5000 N·m/rad",
            ),
            (
                "physics.servo.torque_scale",
                self.servo.torque_scale,
                self.servo.torque_scale > 0.0 && self.servo.torque_scale <= 1.0,
                "0 < scale ≤ 1",
            ),
            (
                "physics.servo.rotor_inertia",
                self.servo.rotor_inertia,
                (0.0..=1e-4).contains(&self.servo.rotor_inertia),
                "0 ≤ J ≤ 1e-4 kg·m²",
            ),
            (
                "physics.servo.motor_speed",
                self.servo.motor_speed,
                self.servo.motor_speed >= 10.0 && self.servo.motor_speed <= 10_000.0,
                "10 ≤ ω ≤ 10000 rad/s",
            ),
            (
                "physics.foot.solid_height",
                self.foot.solid_height,
                (0.005..=0.1).contains(&self.foot.solid_height),
                "5 mm ≤ h ≤ 100 mm",
            ),
            (
                "physics.foot.contact_radius",
                self.foot.contact_radius,
                (1e-4..=0.005).contains(&self.foot.contact_radius),
                "0.1 mm ≤ r ≤ 5 mm",
            ),
            (
                "physics.foot.friction",
                self.foot.friction,
                (0.0..=5.0).contains(&self.foot.friction),
                "0 ≤ μ ≤ 5",
            ),
            (
                "physics.ball.mass",
                self.ball.mass,
                self.ball.mass >= 0.001 && self.ball.mass <= 5.0,
                "1 g ≤ m ≤ 5 kg",
            ),
            (
                "physics.ball.restitution",
                self.ball.restitution,
                (0.0..=1.0).contains(&self.ball.restitution),
                "0 ≤ e ≤ 1",
            ),
            (
                "physics.ball.friction",
                self.ball.friction,
                (0.0..=5.0).contains(&self.ball.friction),
                "0 ≤ μ ≤ 5",
            ),
            (
                "physics.ball.rolling_deceleration",
                self.ball.rolling_deceleration,
                (0.0..=10.0).contains(&self.ball.rolling_deceleration),
                "0 ≤ a ≤ 10 m/s²",
            ),
            (
                "physics.contact.natural_frequency",
                self.contact.natural_frequency,
                self.contact.natural_frequency >= 1.0 && self.contact.natural_frequency <= 1000.0,
                "1 ≤ f ≤ 1000 Hz",
            ),
        ];
        for (name, value, ok, expected) in checks {
            if !(value.is_finite() && ok) {
                return Err((name, value, expected));
            }
        }
        if !(self.contact.damping_ratio.is_finite()
            && (0.0..=100.0).contains(&self.contact.damping_ratio))
        {
            return Err((
                "physics.contact.damping_ratio",
                self.contact.damping_ratio,
                "0 ≤ ζ ≤ 100",
            ));
        }
        if !(1..=16).contains(&self.contact.solver_iterations) {
            #[allow(clippy::cast_precision_loss)]
            return Err((
                "physics.contact.solver_iterations",
                self.contact.solver_iterations as f64,
                "1 … 16",
            ));
        }
        Ok(())
    }
}

/// The physics world at one engine cycle (world frame, SI units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WorldSample {
    /// Ball centre, m.
    pub ball_position: Vector3<f64>,
    /// Measured centre of pressure of all ground contacts on the ground plane, m (`None` while
    /// the ground carries less than 1 % of the robot's weight).
    pub cop: Option<Vector2<f64>>,
    /// Each foot's centre of pressure (left, right), m (`None` while it carries nothing).
    pub foot_cop: [Option<Vector2<f64>>; 2],
    /// Each foot's vertical ground force (left, right), N.
    pub foot_force: [f64; 2],
    /// The eight force-sensitive resistors, N: left foot front-left, front-right, rear-left,
    /// rear-right, then the right foot in the same order (NAO's order and positions,
    /// `nao-model.md` §5).
    pub fsr: [f64; 8],
    /// Total vertical ground force, N.
    pub ground_force: f64,
    /// Torso origin, m.
    pub torso_position: Vector3<f64>,
    /// Torso orientation as roll, pitch, yaw (z-y-x Euler angles), rad.
    pub torso_rotation: Vector3<f64>,
    /// Support-sole origin, m (it starts at the world origin).
    pub support_sole_position: Vector3<f64>,
    /// Support-sole orientation as roll, pitch, yaw, rad.
    pub support_sole_rotation: Vector3<f64>,
}

/// One point of the ball's path (world frame).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BallPathPoint {
    /// Time, s (kick time; beyond the robot's last cycle while the ball still rolls).
    pub t: f64,
    /// Ball centre, m.
    pub position: Vector3<f64>,
}

/// The ball's flight, from the first touch of the kick foot to rest.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BallOutcome {
    /// When the kick foot first touched the ball, s (kick time).
    pub contact_time: f64,
    /// Ball velocity when it left the foot, [x, y, z] m/s (world frame).
    pub launch_velocity: [f64; 3],
    /// Its horizontal speed, m/s.
    pub launch_speed: f64,
    /// Direction of the horizontal launch velocity, degrees in the support-foot frame
    /// (0 = +x, positive toward +y: the `--direction` convention).
    pub launch_direction: f64,
    /// Launch direction minus demanded direction, degrees in (−180, 180].
    pub direction_error: f64,
    /// Where the ball came to rest, [x, y] m.
    pub rest_position: [f64; 2],
    /// Distance from its start to its rest position, m.
    pub distance: f64,
    /// Whether it stopped within `physics.ball_time` (otherwise `rest_position` is where it was
    /// then).
    pub stopped: bool,
    /// The contact normal at the first touch, from the foot into the ball (unit, world frame).
    pub contact_normal: [f64; 3],
    /// Velocity of the foot's contact point at the first touch, [x, y, z] m/s (world frame).
    pub foot_velocity_at_contact: [f64; 3],
    /// The launch the impulse model predicts from that normal and velocity
    /// ([`crate::impact::launch_velocity`] with the ball's restitution and friction), m/s.
    pub predicted_launch_velocity: [f64; 3],
    /// Its horizontal direction, degrees (the `launch_direction` convention).
    pub predicted_launch_direction: f64,
    /// Its horizontal speed, m/s.
    pub predicted_launch_speed: f64,
    /// How many separate times the kick foot touched the ball while the robot ran: more than one
    /// when the foot catches up with the ball it launched (the ball slides on the carpet and slows
    /// while the foot still speeds up) and pushes it again.
    pub touches: usize,
    /// Ball velocity when it left the foot for the last time, [x, y, z] m/s (world frame; equal to
    /// `launch_velocity` after a single touch).
    pub last_launch_velocity: [f64; 3],
    /// Its horizontal speed, m/s.
    pub last_launch_speed: f64,
    /// Its horizontal direction, degrees (the `launch_direction` convention).
    pub last_launch_direction: f64,
}

/// The physics plant's verdicts, each taken at every substep (world frame, SI units). After a
/// fall only the ball is still followed: the other verdicts are those up to the fall.
#[allow(clippy::struct_excessive_bools)] // independent verdicts, named as the issue names them
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PhysicsSummary {
    /// The torso tilted more than 45° or sank below half its stand height.
    pub fell: bool,
    /// When, s (`None`: it did not fall).
    pub fall_time: Option<f64>,
    /// A support-sole vertex rose more than 2 mm above the ground, or the support sole tilted more
    /// than 2°.
    pub support_sole_lifted: bool,
    /// When it first did, s.
    pub lift_time: Option<f64>,
    /// Largest tilt of the support sole against the ground, rad.
    pub max_support_sole_tilt: f64,
    /// Largest horizontal displacement of the support sole's origin from its start (slip), m.
    pub max_support_sole_slip: f64,
    /// Largest rotation of the support sole about the vertical from its start, rad.
    pub max_support_sole_yaw: f64,
    /// Smallest signed distance of the measured centre of pressure to the support polygon of the
    /// soles on the ground (both soles' hull while the kick sole carries at least 1 % of the
    /// weight, the support sole otherwise, at their poses in the world), m; negative: outside. Substeps without ground force count as −(support-polygon size).
    pub min_cop_margin: f64,
    /// When it occurred, s.
    pub min_cop_margin_time: f64,
    /// When the ground first carried less than 1 % of the robot's weight during the kick (the
    /// robot bounced or jumped off the ground: there is no centre of pressure, and such substeps
    /// count as −(support-polygon size) in `min_cop_margin`), s; `None` if it never did.
    #[serde(default)]
    pub vertical_force_vanished: Option<f64>,
    /// The kick foot's FSR sum when the engine starts lifting it (the first cycle of the
    /// strike-out), N; `None` if it never did before the robot fell (or the run ended).
    pub kick_foot_load_at_lift_off: Option<f64>,
    /// The robot's weight m·g, N (for the share of it that `kick_foot_load_at_lift_off` is).
    pub weight: f64,
    /// Smallest distance between the two feet's solids, m; negative when they touched.
    pub min_foot_clearance: f64,
    /// When it occurred, s.
    pub min_foot_clearance_time: f64,
    /// When the engine began lifting the kick foot (the first cycle of the strike-out), s
    /// (`None`: the kick did not get that far).
    pub kick_foot_lift_start: Option<f64>,
    /// When the kick sole left the ground: the first substep of the swing in which none of its
    /// points touched it, s (`None`: it never left the ground). The lift-off takes a few
    /// substeps after `kick_foot_lift_start`, while the sole's last load comes off.
    pub kick_foot_off_ground_time: Option<f64>,
    /// The kick foot touched the ground during the swing (strike-out to retraction) after it had
    /// risen clear of it (every sole vertex more than 2 mm up: the lift-off's last grazes within
    /// that millimetre or two are part of the lift-off), or never left it.
    pub kick_foot_ground_contact: bool,
    /// When it first touched the ground after rising clear, s (`None`: it did not, or it never
    /// left the ground).
    pub kick_foot_ground_contact_time: Option<f64>,
    /// Largest |τ| / effort limit over joints and substeps (τ the motor torque; the effort limit
    /// the model's, i.e. the URDF's).
    pub peak_torque_ratio: f64,
    /// The joint where it occurred.
    pub peak_torque_joint: JointId,
    /// When, s.
    pub peak_torque_time: f64,
    /// Largest |θ̇| / no-load speed over joints and substeps.
    pub peak_velocity_ratio: f64,
    /// Largest servo tracking error |u − θ| over joints and substeps, rad: u the target the
    /// servo holds in that substep (the engine's command after the command delay), θ the joint
    /// angle at its end. A few tenths of a degree hold a load against the servo's stiffness; a
    /// joint whose command runs faster than its motor can turn (near its no-load speed the
    /// motor's torque vanishes) falls behind by degrees, and the kick foot leaves its planned
    /// path.
    pub max_tracking_error: f64,
    /// The joint where it occurred.
    pub max_tracking_error_joint: JointId,
    /// When, s.
    pub max_tracking_error_time: f64,
    /// Whether that error saturated its servo: |u − θ| ≥ τ_max / stiffness, the error at which
    /// the controller commands the motor's full torque (for the default stiffness 2.4° at a pitch
    /// joint, 3.8° at a roll joint), so the joint could not follow its command.
    pub max_tracking_error_saturated: bool,
    /// The ball's flight (`None`: the kick foot never touched it).
    pub ball: Option<BallOutcome>,
    /// Substeps simulated (including the settling before the kick).
    pub substeps: usize,
    /// Substep length, s.
    pub substep: f64,
    /// Whether the head and arms were simulated as servos (otherwise welded to the torso).
    pub upper_body_articulated: bool,
}

impl PhysicsSummary {
    /// The physics verdict in one word: the robot stayed up with the support sole flat and the
    /// centre of pressure inside the support polygon at every substep.
    #[must_use]
    pub fn stable(&self) -> bool {
        !self.fell && !self.support_sole_lifted && self.min_cop_margin >= 0.0
    }
}
