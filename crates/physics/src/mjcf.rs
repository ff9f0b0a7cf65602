//! The physics world as a MuJoCo model (MJCF), so that the kick can be replayed in an engine
//! nobody here wrote and opened in MuJoCo's viewer.
//!
//! The MJCF holds what the rapier world holds ([`crate::robot`], [`crate::ball`]):
//! - the same bodies (masses, COMs, full inertias about the COM), joints (axes, origins, limits)
//!   and, when the head and arms are welded, the same rigid upper body (bodies without joints at
//!   their welded angles);
//! - the servo of every simulated joint as a `position` actuator with gain K and force range
//!   ±τ_max, and the back-EMF as the joint's `damping` b = τ_max/ω₀ and the reflected rotor
//!   inertia as its `armature` — τ = clamp(K (u − θ), ±τ_max) − b θ̇, exactly the plant's law
//!   ([`crate::servo`]); RHipYawPitch is tied to LHipYawPitch by a stiff joint equality (time
//!   constant 2 ms) and has no motor;
//! - sole contact spheres at the support-polygon vertices, the foot solids as convex meshes, the
//!   floor plane, and the ball with its friction, a contact damping ratio giving its restitution,
//!   and rolling friction (condim 6) for its rolling deceleration;
//! - collision filters as in rapier: sole points ↔ floor, feet ↔ each other and the ball,
//!   ball ↔ floor;
//! - a keyframe `start` with the robot in its start posture (support sole at the origin) and the
//!   ball on the floor; the joint targets of a kick (`kick simulate --ctrl-csv`) start there.
//!
//! The contact model differs (MuJoCo's soft constraints against rapier's): see ARCHITECTURE.md for
//! what the two engines agree on. Friction uses elliptic cones with `impratio` 10, which makes
//! MuJoCo's soft friction constraints ten times harder than its normal ones, nearer rapier's
//! Coulomb friction: with the default pyramidal cones the rolling friction crept, and a ball
//! rolled at 1 m/s decelerated by 0.26 m/s² instead of the 0.30 m/s² its coefficient gives
//! (1.89 m instead of 1.67 m), with these 1.68 m. The `timestep` is the plant's substep, so
//! that the targets of `kick simulate --ctrl-csv` are one row per step; MuJoCo's ball contact
//! (time constant 5 ms, damping ratio ≈ 0.22 for the restitution 0.5: a contact of about 3 ms)
//! converges at a quarter of it or less (the default kick's launch 1.18, 1.22, 1.26, 1.24,
//! 1.25 m/s at 1, 0.5, 0.25, 0.1, 0.05 ms; rapier's 1.16 m/s at every substep), so the XML's
//! comment says to replay at a tenth.

use crate::ball::rolling_couple;
use crate::plant::GRAVITY;
use crate::robot::{gear_ratio, is_leg};
use kick_core::Foot;
use kick_core::robot::joint::{JointId, Joints};
use kick_core::robot::kinematics::{KinematicsData, Pose, forward_kinematics};
use kick_core::robot::model::RobotModel;
use kick_core::sim::world::PhysicsParams;
use nalgebra::{Matrix3, UnitQuaternion, Vector2, Vector3};
use std::fmt::Write;

/// Everything the MJCF describes.
#[derive(Clone, Copy, Debug)]
pub struct MjcfScene<'a> {
    /// The robot.
    pub model: &'a RobotModel,
    /// The world's parameters.
    pub physics: &'a PhysicsParams,
    /// Ball radius, m.
    pub ball_radius: f64,
    /// Ball position on the ground (world frame), m.
    pub ball: Vector2<f64>,
    /// The start posture.
    pub q0: &'a Joints,
    /// The support foot, whose sole is the world frame at the start.
    pub support: Foot,
    /// Whether the head and arms are simulated (otherwise welded at `q0`).
    pub upper_articulated: bool,
}

/// MuJoCo's ordering of a quaternion, w x y z.
fn wxyz(q: &UnitQuaternion<f64>) -> String {
    format!("{} {} {} {}", q.w, q.i, q.j, q.k)
}

fn xyz(v: &Vector3<f64>) -> String {
    format!("{} {} {}", v.x, v.y, v.z)
}

/// `fullinertia` (about the COM): ixx iyy izz ixy ixz iyz.
fn full_inertia(i: &Matrix3<f64>) -> String {
    format!(
        "{} {} {} {} {} {}",
        i[(0, 0)],
        i[(1, 1)],
        i[(2, 2)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 2)]
    )
}

/// MuJoCo's contact softness for the soles on the floor: time constant 5 ms (five substeps,
/// within MuJoCo's advice of at least two), critically damped. MuJoCo's default, 20 ms, lets the
/// centre of pressure lag the rapier world's by 3 mm RMS in the weight shift; 5 ms brings it to
/// about 1 mm. (rapier's contacts are velocity constraints with a softened position correction.)
const SOLE_SOLREF: &str = "0.005 1";

/// Collision bits (MuJoCo's contype/conaffinity): floor, sole points, left foot, right foot, ball.
const FLOOR: u32 = 1;
const SOLE: u32 = 2;
const LEFT: u32 = 4;
const RIGHT: u32 = 8;
const BALL: u32 = 16;

/// The MJCF of `scene` (module documentation).
#[must_use]
pub fn mjcf(scene: &MjcfScene<'_>) -> String {
    let model = scene.model;
    let physics = scene.physics;
    let mut kin = KinematicsData::new();
    forward_kinematics(model, scene.q0, &mut kin);
    let world_from_torso: Pose = kin.support_from_torso(model, scene.support);
    let simulated = |id: JointId| scene.upper_articulated || is_leg(id);
    let mut x = String::new();
    let _ = writeln!(
        x,
        "<mujoco model=\"nao_{}_kick_studio\">",
        format!("{:?}", model.version).to_lowercase()
    );
    let _ = writeln!(
        x,
        "  <!-- Written by Kick Studio (kick model --mjcf). SI units. The rapier physics plant \
         simulates the same world; see the project's ARCHITECTURE.md. The timestep is the \
         plant's substep, one row of `kick simulate --ctrl-csv` per step; MuJoCo's soft ball \
         contact (about 3 ms long) is resolved only at a quarter of it or less (at 1 ms the \
         default kick's ball leaves 5 % slower than at 0.1 ms): to replay a kick, divide the \
         timestep by 10 and hold each row for 10 steps (scripts/fixtures/physics_mujoco.py). -->"
    );
    let _ = writeln!(x, "  <compiler angle=\"radian\" autolimits=\"true\"/>");
    let _ = writeln!(
        x,
        "  <option timestep=\"{}\" gravity=\"0 0 -{GRAVITY}\" integrator=\"implicitfast\" \
         cone=\"elliptic\" impratio=\"10\"/>",
        physics.substep
    );
    // Foot solids as convex meshes (ankle frame).
    let _ = writeln!(x, "  <asset>");
    for foot in [Foot::Left, Foot::Right] {
        let mut vertices = String::new();
        let mut outline = model.support_polygon_of(foot);
        let contour = model.foot_contour.for_foot(foot);
        for k in 0..=16 {
            outline.push(contour.position(f64::from(k) / 16.0));
        }
        let z0 = -model.foot_height;
        for p in &outline {
            let _ = write!(
                vertices,
                "{} {} {} {} {} {} ",
                p.x,
                p.y,
                z0,
                p.x,
                p.y,
                z0 + physics.foot.solid_height
            );
        }
        let _ = writeln!(
            x,
            "    <mesh name=\"{}_foot_solid\" vertex=\"{}\"/>",
            foot.name(),
            vertices.trim_end()
        );
    }
    let _ = writeln!(x, "  </asset>");
    let _ = writeln!(x, "  <worldbody>");
    let _ = writeln!(
        x,
        "    <geom name=\"floor\" type=\"plane\" size=\"20 20 0.1\" friction=\"{} 0 0\" \
         solref=\"{SOLE_SOLREF}\" contype=\"{FLOOR}\" conaffinity=\"{}\" \
         rgba=\"0.25 0.55 0.3 1\"/>",
        physics.foot.friction,
        SOLE | BALL
    );
    let _ = writeln!(
        x,
        "    <light pos=\"0 0 3\" dir=\"0 0 -1\" directional=\"true\"/>"
    );
    // The robot, body by body in tree order; children nested in their parents.
    let torso_q = UnitQuaternion::from_rotation_matrix(&world_from_torso.rotation);
    let _ = writeln!(
        x,
        "    <body name=\"torso\" pos=\"{}\" quat=\"{}\">",
        xyz(&world_from_torso.translation.vector),
        wxyz(&torso_q)
    );
    let _ = writeln!(x, "      <freejoint name=\"root\"/>");
    write_inertial(&mut x, 6, &model.links[0]);
    write_children(&mut x, scene, 0, 6, &simulated);
    let _ = writeln!(x, "    </body>");
    // The ball.
    let r = scene.ball_radius;
    let ball = &physics.ball;
    let i = 0.4 * ball.mass * r * r;
    // Restitution e of a contact with damping ratio ζ: e = exp(−ζπ/√(1 − ζ²)).
    let ln_e = ball.restitution.max(1e-3).ln();
    let zeta = -ln_e / (std::f64::consts::PI.powi(2) + ln_e * ln_e).sqrt();
    let rolling = rolling_couple(r, ball) / (ball.mass * GRAVITY);
    let _ = writeln!(
        x,
        "    <body name=\"ball\" pos=\"{} {} {r}\">",
        scene.ball.x, scene.ball.y
    );
    let _ = writeln!(x, "      <freejoint name=\"ball\"/>");
    let _ = writeln!(
        x,
        "      <inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{i} {i} {i}\"/>",
        ball.mass
    );
    let _ = writeln!(
        x,
        "      <geom name=\"ball\" type=\"sphere\" size=\"{r}\" condim=\"6\" priority=\"1\" \
         friction=\"{} 0 {rolling}\" solref=\"0.005 {zeta}\" contype=\"{BALL}\" \
         conaffinity=\"{}\" density=\"0\" rgba=\"1 1 1 1\"/>",
        ball.friction,
        FLOOR | LEFT | RIGHT
    );
    let _ = writeln!(x, "    </body>");
    let _ = writeln!(x, "  </worldbody>");
    // One motor for both HipYawPitch joints, rigidly coupled as in rapier: the equality's time
    // constant is the least MuJoCo allows at the 1 ms step (2 timesteps). With MuJoCo's default
    // 20 ms the support leg's RHipYawPitch gave under its load in the left-foot kicks, and the
    // LQR's left straight kick's one-foot CoP parted from rapier's by 7.5 mm RMS (1.8 mm stiff).
    if simulated(JointId::RHipYawPitch) {
        let _ = writeln!(x, "  <equality>");
        let _ = writeln!(
            x,
            "    <joint joint1=\"RHipYawPitch\" joint2=\"LHipYawPitch\" polycoef=\"0 1 0 0 0\" \
             solref=\"0.002 1\"/>"
        );
        let _ = writeln!(x, "  </equality>");
    }
    let _ = writeln!(x, "  <actuator>");
    for j in &model.joints {
        if !simulated(j.id) || j.id == JointId::RHipYawPitch {
            continue;
        }
        let max = physics.servo.torque_scale * j.stall_torque;
        let _ = writeln!(
            x,
            "    <position name=\"{0}\" joint=\"{0}\" kp=\"{1}\" forcerange=\"-{max} {max}\"/>",
            j.id.name(),
            physics.servo.stiffness
        );
    }
    let _ = writeln!(x, "  </actuator>");
    // The start: robot in q0 (support sole at the origin), ball at rest.
    let mut qpos = format!(
        "{} {}",
        xyz(&world_from_torso.translation.vector),
        wxyz(&torso_q)
    );
    for j in &model.joints {
        if simulated(j.id) {
            let _ = write!(qpos, " {}", scene.q0[j.id]);
        }
    }
    let _ = write!(qpos, " {} {} {r} 1 0 0 0", scene.ball.x, scene.ball.y);
    let _ = writeln!(x, "  <keyframe>");
    let _ = writeln!(x, "    <key name=\"start\" qpos=\"{qpos}\"/>");
    let _ = writeln!(x, "  </keyframe>");
    let _ = writeln!(x, "</mujoco>");
    x
}

/// `<inertial>` of `link` at `indent`.
fn write_inertial(x: &mut String, indent: usize, link: &kick_core::robot::model::Link) {
    let _ = writeln!(
        x,
        "{:indent$}<inertial pos=\"{}\" mass=\"{}\" fullinertia=\"{}\"/>",
        "",
        xyz(&link.com),
        link.mass,
        full_inertia(&link.inertia)
    );
}

/// The child bodies of link `parent` (recursively).
fn write_children(
    x: &mut String,
    scene: &MjcfScene<'_>,
    parent: usize,
    indent: usize,
    simulated: &dyn Fn(JointId) -> bool,
) {
    let model = scene.model;
    let physics = scene.physics;
    for j in model.joints.iter().filter(|j| j.parent == parent) {
        let link = &model.links[j.id.child_link()];
        let pad = indent;
        if simulated(j.id) {
            let _ = writeln!(
                x,
                "{:pad$}<body name=\"{}\" pos=\"{}\">",
                "",
                link.name,
                xyz(&j.origin)
            );
            let (damping, armature) = if j.id == JointId::RHipYawPitch {
                (0.0, 0.0)
            } else {
                let max = physics.servo.torque_scale * j.stall_torque;
                let n = gear_ratio(model, j.id, physics);
                (max / j.velocity_limit, physics.servo.rotor_inertia * n * n)
            };
            let _ = writeln!(
                x,
                "{:w$}<joint name=\"{}\" type=\"hinge\" axis=\"{}\" range=\"{} {}\" \
                 damping=\"{damping}\" armature=\"{armature}\"/>",
                "",
                j.id.name(),
                xyz(&j.axis.into_inner()),
                j.lower,
                j.upper,
                w = pad + 2
            );
        } else {
            // Welded at its start angle.
            let rotation =
                kick_core::robot::kinematics::axis_rotation(&j.axis.into_inner(), scene.q0[j.id]);
            let q = UnitQuaternion::from_rotation_matrix(&rotation);
            let _ = writeln!(
                x,
                "{:pad$}<body name=\"{}\" pos=\"{}\" quat=\"{}\">",
                "",
                link.name,
                xyz(&j.origin),
                wxyz(&q)
            );
        }
        write_inertial(x, pad + 2, link);
        for foot in [Foot::Left, Foot::Right] {
            if j.id.child_link() == RobotModel::ankle_link(foot) {
                write_foot(x, scene, foot, pad + 2);
            }
        }
        write_children(x, scene, j.id.child_link(), pad + 2, simulated);
        let _ = writeln!(x, "{:pad$}</body>", "");
    }
}

/// The sole points and solid of `foot`.
fn write_foot(x: &mut String, scene: &MjcfScene<'_>, foot: Foot, pad: usize) {
    let model = scene.model;
    let physics = scene.physics;
    let r = physics.foot.contact_radius;
    for (k, v) in model.support_polygon_of(foot).iter().enumerate() {
        let _ = writeln!(
            x,
            "{:pad$}<geom name=\"{}_sole_{k}\" type=\"sphere\" size=\"{r}\" pos=\"{} {} {}\" \
             friction=\"{} 0 0\" solref=\"{SOLE_SOLREF}\" contype=\"{SOLE}\" conaffinity=\"0\" \
             density=\"0\" group=\"3\"/>",
            "",
            foot.name(),
            v.x,
            v.y,
            -model.foot_height + r,
            physics.foot.friction
        );
    }
    let (own, other) = match foot {
        Foot::Left => (LEFT, RIGHT),
        Foot::Right => (RIGHT, LEFT),
    };
    let _ = writeln!(
        x,
        "{:pad$}<geom name=\"{name}_foot\" type=\"mesh\" mesh=\"{name}_foot_solid\" \
         contype=\"{own}\" conaffinity=\"{affinity}\" density=\"0\" friction=\"{mu} 0 0\" \
         rgba=\"0.85 0.85 0.88 1\"/>",
        "",
        name = foot.name(),
        affinity = other | BALL,
        mu = physics.ball.friction,
    );
}
