//! The NAO H25 robot model: kinematic tree, inertial parameters, limits, feet.
//!
//! The model is immutable; algorithms take it by reference together with a separate, preallocated
//! workspace (Pinocchio's model/data split).
//!
//! Frames (Aldebaran / URDF conventions, `nao-model.md` §1): the torso frame has x forward, y left,
//! z up, HeadYaw 126.5 mm above its origin and the hip joints 85 mm below. In the zero pose (legs
//! straight, arms pointing forward) every link frame is parallel to the torso and sits at its
//! joint's origin; joint `j` rotates link `j + 1` about a fixed axis of its parent's frame. A
//! link's COM and inertia (about the COM) are given in its own frame.

use super::joint::{JOINT_COUNT, JointId, LINK_COUNT};
use crate::Foot;
use crate::contour::FootContour;
use crate::geometry::convex_hull;
use nalgebra::{Matrix3, Unit, Vector2, Vector3};
use serde::{Deserialize, Serialize};

/// Hardware version of the robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum NaoVersion {
    /// NAO H25 V5 (Aldebaran URDF V50 values).
    V5,
    /// NAO H25 V6 (V5 with the V6 head and V6 motor speeds).
    #[default]
    V6,
}

impl std::str::FromStr for NaoVersion {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "v5" | "5" => Ok(Self::V5),
            "v6" | "6" => Ok(Self::V6),
            _ => Err(format!("unknown NAO version {s:?}: expected v5 or v6")),
        }
    }
}

/// The direction of a joint axis, for specialised rotation code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum AxisKind {
    /// ±x.
    X(i8),
    /// ±y.
    Y(i8),
    /// ±z.
    Z(i8),
    /// Any other direction.
    General,
}

impl AxisKind {
    /// Classifies a unit axis.
    #[must_use]
    pub fn of(a: &Vector3<f64>) -> Self {
        let sign = |v: f64| if v > 0.0 { 1 } else { -1 };
        if a.y == 0.0 && a.z == 0.0 {
            Self::X(sign(a.x))
        } else if a.x == 0.0 && a.z == 0.0 {
            Self::Y(sign(a.y))
        } else if a.x == 0.0 && a.y == 0.0 {
            Self::Z(sign(a.z))
        } else {
            Self::General
        }
    }
}

/// One revolute joint.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Joint {
    /// Which joint.
    pub id: JointId,
    /// Index of the parent link (0 = torso).
    pub parent: usize,
    /// Position of the joint (= child link frame origin) in the parent link frame, m.
    pub origin: Vector3<f64>,
    /// Unit rotation axis in the parent (and child) frame.
    pub axis: Unit<Vector3<f64>>,
    /// Lower position limit, rad.
    pub lower: f64,
    /// Upper position limit, rad.
    pub upper: f64,
    /// Velocity limit, rad/s.
    pub velocity_limit: f64,
    /// Effort limit, N·m (URDF value).
    pub effort: f64,
    /// Stall torque of the joint's motor at the joint (motor stall torque × gear ratio), N·m:
    /// the most its servo can exert, briefly ([`stall_torque`]).
    pub stall_torque: f64,
    /// Whether the axis is a coordinate axis (derived from `axis`).
    pub axis_kind: AxisKind,
}

/// One rigid link.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Link {
    /// URDF link name.
    pub name: &'static str,
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in the link frame, m.
    pub com: Vector3<f64>,
    /// Inertia tensor about the COM in link-frame axes, kg·m².
    pub inertia: Matrix3<f64>,
}

/// The NAO robot model.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RobotModel {
    /// Hardware version.
    pub version: NaoVersion,
    /// Joints in [`JointId`] order.
    pub joints: [Joint; JOINT_COUNT],
    /// Links: 0 is the torso, link `j + 1` is moved by joint `j`.
    pub links: [Link; LINK_COUNT],
    /// Height of the ankle (AnkleRoll axis) above the sole, m.
    pub foot_height: f64,
    /// Thigh length (HipPitch → KneePitch), m.
    pub thigh_length: f64,
    /// Tibia length (KneePitch → AnklePitch), m.
    pub tibia_length: f64,
    /// Lateral offset of each hip joint from the torso origin, m.
    pub hip_offset_y: f64,
    /// Height of the hip joints below the torso origin, m.
    pub hip_offset_z: f64,
    /// Sole outline of the left foot (sole frame, counter-clockwise, m); right foot: y mirrored.
    pub sole_outline: Vec<Vector2<f64>>,
    /// Support polygon of the left foot: the convex hull of the sole outline (counter-clockwise).
    pub support_polygon: Vec<Vector2<f64>>,
    /// The foot-front contour used by the kick planner.
    pub foot_contour: FootContour,
    /// Σ link masses, cached at construction (the model is not modified afterwards).
    mass: f64,
}

/// Builds a symmetric inertia tensor from (xx, yy, zz, xy, xz, yz).
fn inertia(xx: f64, yy: f64, zz: f64, xy: f64, xz: f64, yz: f64) -> Matrix3<f64> {
    Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
}

fn mm(x: f64, y: f64, z: f64) -> Vector3<f64> {
    Vector3::new(x, y, z) / 1000.0
}

/// (joint, parent link, axis, origin mm, lower°, upper°, URDF velocity rad/s, URDF effort N·m).
type JointRow = (JointId, usize, [f64; 3], [f64; 3], f64, f64, f64, f64);
/// (link name, mass kg, COM mm, inertia about COM kg·m² as xx yy zz xy xz yz).
type LinkRow = (&'static str, f64, [f64; 3], [f64; 6]);

const H: f64 = std::f64::consts::FRAC_1_SQRT_2;

// Kinematic chain, axes, limits, velocities and efforts: Aldebaran URDF V50
// (ros-naoqi/nao_robot, nao_description/urdf/naoV50_generated_urdf/nao.urdf), as tabulated in
// `nao-model.md` §3; the position limits are Aldebaran's joint table, which differs from the URDF
// only in RKneePitch (−5.90° … 121.47°; the URDF copied the left side) and the RAnkleRoll upper
// limit (22.80°), `nao-model.md` §4.
// Numbers exactly as printed in the sources, to compare digit by digit.
#[allow(clippy::unreadable_literal)]
#[rustfmt::skip]
const JOINT_TABLE: [JointRow; JOINT_COUNT] = [
    (JointId::HeadYaw,        0,  [0.0, 0.0, 1.0], [0.0, 0.0, 126.5],     -119.5, 119.5, 8.26797, 1.547),
    (JointId::HeadPitch,      1,  [0.0, 1.0, 0.0], [0.0, 0.0, 0.0],       -38.5, 29.5,   7.19407, 1.532),
    (JointId::LShoulderPitch, 0,  [0.0, 1.0, 0.0], [0.0, 98.0, 100.0],    -119.5, 119.5, 8.26797, 1.329),
    (JointId::LShoulderRoll,  3,  [0.0, 0.0, 1.0], [0.0, 0.0, 0.0],       -18.0, 76.0,   7.19407, 1.7835),
    (JointId::LElbowYaw,      4,  [1.0, 0.0, 0.0], [105.0, 15.0, 0.0],    -119.5, 119.5, 8.26797, 1.547),
    (JointId::LElbowRoll,     5,  [0.0, 0.0, 1.0], [0.0, 0.0, 0.0],       -88.5, -2.0,   7.19407, 1.532),
    (JointId::LWristYaw,      6,  [1.0, 0.0, 0.0], [55.95, 0.0, 0.0],     -104.5, 104.5, 24.6229, 0.4075),
    (JointId::LHipYawPitch,   0,  [0.0, H, -H],    [0.0, 50.0, -85.0],    -65.62, 42.44, 4.16174, 3.348),
    (JointId::LHipRoll,       8,  [1.0, 0.0, 0.0], [0.0, 0.0, 0.0],       -21.74, 45.29, 4.16174, 3.348),
    (JointId::LHipPitch,      9,  [0.0, 1.0, 0.0], [0.0, 0.0, 0.0],       -88.0, 27.73,  6.40239, 3.023),
    (JointId::LKneePitch,     10, [0.0, 1.0, 0.0], [0.0, 0.0, -100.0],    -5.29, 121.04, 6.40239, 3.023),
    (JointId::LAnklePitch,    11, [0.0, 1.0, 0.0], [0.0, 0.0, -102.9],    -68.15, 52.86, 6.40239, 3.023),
    (JointId::LAnkleRoll,     12, [1.0, 0.0, 0.0], [0.0, 0.0, 0.0],       -22.79, 44.06, 4.16174, 3.348),
    (JointId::RHipYawPitch,   0,  [0.0, H, H],     [0.0, -50.0, -85.0],   -65.62, 42.44, 4.16174, 3.348),
    (JointId::RHipRoll,       14, [1.0, 0.0, 0.0], [0.0, 0.0, 0.0],       -45.29, 21.74, 4.16174, 3.348),
    (JointId::RHipPitch,      15, [0.0, 1.0, 0.0], [0.0, 0.0, 0.0],       -88.0, 27.73,  6.40239, 3.0226),
    (JointId::RKneePitch,     16, [0.0, 1.0, 0.0], [0.0, 0.0, -100.0],    -5.90, 121.47, 6.40239, 3.0226),
    (JointId::RAnklePitch,    17, [0.0, 1.0, 0.0], [0.0, 0.0, -102.9],    -67.97, 53.40, 6.40239, 3.0226),
    (JointId::RAnkleRoll,     18, [1.0, 0.0, 0.0], [0.0, 0.0, 0.0],       -44.06, 22.80, 4.16174, 3.348),
    (JointId::RShoulderPitch, 0,  [0.0, 1.0, 0.0], [0.0, -98.0, 100.0],   -119.5, 119.5, 8.26797, 1.329),
    (JointId::RShoulderRoll,  20, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0],       -76.0, 18.0,   7.19407, 1.783),
    (JointId::RElbowYaw,      21, [1.0, 0.0, 0.0], [105.0, -15.0, 0.0],   -119.5, 119.5, 8.26797, 1.547),
    (JointId::RElbowRoll,     22, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0],       2.0, 88.5,     7.19407, 1.532),
    (JointId::RWristYaw,      23, [1.0, 0.0, 0.0], [55.95, 0.0, 0.0],     -104.5, 104.5, 24.6229, 0.4075),
];

// Masses, COMs (link frame) and inertias about the COM: Aldebaran URDF V50 (BSD-3), as tabulated
// in `nao-model.md` §3 and `nao_v5_links.csv`; identical to B-Human's H25V5 calibration for every
// link but the head.
// Numbers exactly as printed in the sources, to compare digit by digit.
#[allow(clippy::unreadable_literal)]
#[rustfmt::skip]
const LINK_TABLE_V5: [LinkRow; LINK_COUNT] = [
    ("torso",       1.04956, [-4.13, 0.00, 43.42],  [0.003084, 0.002884, 0.001592, 1.431e-05, -3.302e-05, -2.708e-05]),
    ("Neck",        0.07842, [-0.01, 0.00, -27.42], [1.603e-05, 1.704e-05, 5.534e-06, 1.57e-09, 3.163e-09, -5.295e-08]),
    ("Head",        0.60533, [-1.12, 0.00, 52.58],  [0.0009578, 0.0008168, 0.000985, 8.788e-06, 5.337e-06, -2.996e-05]),
    ("LShoulder",   0.09304, [-1.65, -26.63, 0.14], [1.83e-05, 1.39e-05, 2.019e-05, 2.06e-06, 1.888e-09, -3.666e-07]),
    ("LBicep",      0.15777, [24.55, 5.63, 3.30],   [8.718e-05, 0.0002747, 0.0002418, -2.534e-05, -1.421e-05, 4.714e-07]),
    ("LElbow",      0.06483, [-27.44, 0.00, -0.14], [5.596e-06, 2.662e-05, 2.763e-05, 4.21e-09, 2.922e-07, -1.84e-09]),
    ("LForeArm",    0.07761, [25.56, 2.81, 0.76],   [2.467e-05, 3.838e-05, 3.597e-05, 3.232e-06, 1.582e-06, 1.392e-07]),
    ("l_wrist",     0.18533, [34.34, -0.88, 3.08],  [6.865e-05, 0.0001358, 0.0001332, 1.155e-07, -2.873e-06, 2.675e-06]),
    ("LPelvis",     0.06981, [-7.81, -11.14, 26.61], [2.341e-05, 4.764e-05, 4.97e-05, 1.079e-06, -1.76e-06, 2.761e-06]),
    ("LHip",        0.14053, [-15.49, 0.29, -5.15], [2.384e-05, 6.082e-05, 5.437e-05, -6.536e-07, 7.129e-06, -2.141e-07]),
    ("LThigh",      0.38968, [1.38, 2.21, -53.73],  [0.0005098, 0.0004654, 0.0003011, 2.113e-06, 5.641e-05, -7.91e-06]),
    ("LTibia",      0.30142, [4.53, 2.25, -49.36],  [0.0004462, 0.0003881, 0.0001855, 3.706e-06, -3.09e-05, 6.02e-06]),
    ("LAnklePitch", 0.13416, [0.45, 0.29, 6.85],    [3.22e-05, 6.794e-05, 5.483e-05, -8.832e-09, 4.275e-06, 2.848e-07]),
    ("l_ankle",     0.17184, [25.42, 3.30, -32.39], [8.729e-05, 0.000353, 0.0004128, 8.719e-06, -2.106e-06, 3.735e-07]),
    ("RPelvis",     0.06981, [-7.81, 11.14, 26.61], [3.188e-05, 5.184e-05, 5.397e-05, -1.072e-06, -1.773e-06, -7.007e-06]),
    ("RHip",        0.14053, [-15.49, -0.29, -5.15], [2.385e-05, 6.082e-05, 5.437e-05, 6.121e-07, 7.102e-06, 2.124e-07]),
    ("RThigh",      0.38968, [1.38, -2.21, -53.73], [0.0005106, 0.0004665, 0.0003013, -2.028e-06, 5.699e-05, 7.096e-06]),
    ("RTibia",      0.30142, [4.53, -2.25, -49.36], [0.0004469, 0.0003877, 0.0001837, -3.969e-06, -3.94e-05, -5e-06]),
    ("RAnklePitch", 0.13416, [0.45, -0.29, 6.85],   [3.22e-05, 6.799e-05, 5.487e-05, 4.683e-08, 4.288e-06, -2.711e-07]),
    ("r_ankle",     0.17184, [25.42, -3.30, -32.39], [8.715e-05, 0.0003522, 0.0004121, -8.54e-06, -2.352e-06, -4.817e-07]),
    ("RShoulder",   0.09304, [-1.65, 26.63, 0.14],  [1.83e-05, 1.39e-05, 2.019e-05, -2.06e-06, 1.888e-09, 3.666e-07]),
    ("RBicep",      0.15777, [24.55, -5.63, 3.30],  [0.0001034, 0.0002708, 0.0002545, 5.488e-05, -1.326e-05, 9.167e-06]),
    ("RElbow",      0.06483, [-27.44, 0.00, -0.14], [5.596e-06, 2.662e-05, 2.763e-05, 4.21e-09, 2.922e-07, -1.84e-09]),
    ("RForeArm",    0.07761, [25.56, -2.81, 0.76],  [2.473e-05, 3.847e-05, 3.593e-05, -3.242e-06, 9.065e-07, -1.388e-07]),
    ("r_wrist",     0.18533, [34.34, 0.88, 3.08],   [6.865e-05, 0.0001358, 0.0001332, 1.132e-05, -2.873e-06, 3.68e-06]),
];

// V6 head: B-Human 2025 `massCalibration.cfg` mass and COM, inertia about the COM derived from
// B-Human's origin-referenced values by the parallel-axis theorem (`nao-model.md` §3, "V6
// differences").
// Numbers exactly as printed in the sources, to compare digit by digit.
#[allow(clippy::unreadable_literal)]
const HEAD_V6: LinkRow = (
    "Head",
    0.65937,
    [1.09, 1.46, 57.19],
    [7.718e-4, 6.812e-4, 7.147e-4, 4.77e-6, 9.66e-6, -1.87e-5],
);

// V6 velocity limits, rad/s: no-load motor speed 8700 rpm (NAO6 datasheet H25600, 10/2024) over
// the gear ratio, `nao-model.md` §4 ("derived, no-load, no gear efficiency"). Derate under load.
fn velocity_limit_v6(id: JointId) -> f64 {
    use JointId as J;
    match id {
        J::LHipYawPitch
        | J::RHipYawPitch
        | J::LHipRoll
        | J::RHipRoll
        | J::LAnkleRoll
        | J::RAnkleRoll => 4.53,
        J::LHipPitch
        | J::RHipPitch
        | J::LKneePitch
        | J::RKneePitch
        | J::LAnklePitch
        | J::RAnklePitch => 6.96,
        J::HeadYaw | J::LElbowYaw | J::RElbowYaw => 7.46,
        J::HeadPitch | J::LShoulderRoll | J::RShoulderRoll | J::LElbowRoll | J::RElbowRoll => 6.47,
        J::LShoulderPitch | J::RShoulderPitch => 7.94,
        J::LWristYaw | J::RWristYaw => 17.4,
    }
}

/// The stall torque at joint `id` of the NAO V6, N·m. Legs: the NAO6 datasheet (H25600,
/// 10/2024) gives 65 mN·m motor stall torque for the leg motors (types 1 and 5), × the gear
/// ratios 201.3 (HipYawPitch, HipRoll, AnkleRoll) and 130.85 (HipPitch, KneePitch, AnklePitch):
/// 13.1 and 8.5 N·m (`nao-model.md` §4, derived, no gear efficiency). Head and arms: the
/// datasheet's figures for their smaller motors are not in the sources, so their stall torque is
/// taken as 2.8 × the URDF effort, the ratio of the pitch joints (8.5 / 3.023) — an estimate.
/// The V5 model uses the same values.
#[must_use]
pub fn stall_torque(id: JointId, urdf_effort: f64) -> f64 {
    use JointId as J;
    match id {
        J::LHipYawPitch
        | J::RHipYawPitch
        | J::LHipRoll
        | J::RHipRoll
        | J::LAnkleRoll
        | J::RAnkleRoll => 0.065 * 201.3,
        J::LHipPitch
        | J::RHipPitch
        | J::LKneePitch
        | J::RKneePitch
        | J::LAnklePitch
        | J::RAnklePitch => 0.065 * 130.85,
        _ => 2.8 * urdf_effort,
    }
}

// Sole outline of the left foot, mm, counter-clockwise from the inner front: B-Human 2025
// `robotDimensions.cfg` `soleShape` (`nao-model.md` §5). Origin on the sole below AnkleRoll.
// Numbers exactly as printed in the sources, to compare digit by digit.
#[allow(clippy::unreadable_literal)]
#[rustfmt::skip]
const SOLE_OUTLINE_MM: [[f64; 2]; 20] = [
    [8.97, -33.18], [57.7, -38.77], [73.95, -37.29], [87.65, -31.48], [96.87, -18.8],
    [99.42, -10.15], [98.99, 8.69], [94.0, 24.18], [84.54, 36.1], [65.68, 46.15],
    [49.91, 48.18], [9.56, 38.81], [-8.42, 39.54], [-21.99, 47.58], [-31.25, 50.02],
    [-49.05, 37.6], [-50.72, -21.38], [-42.62, -30.6], [-32.97, -34.35], [-9.01, -32.72],
];

/// Ankle height above the sole: Aldebaran FootHeight = B-Human `footHeight` = 45.19 mm (the URDF
/// sole frames sit at 45.11 mm; `nao-model.md` §2).
pub const FOOT_HEIGHT: f64 = 0.045_19;

impl RobotModel {
    /// The NAO H25 of the given version.
    #[must_use]
    pub fn nao(version: NaoVersion) -> Self {
        let joints = JOINT_TABLE.map(|(id, parent, axis, origin, lo, hi, vel, effort)| Joint {
            id,
            parent,
            origin: mm(origin[0], origin[1], origin[2]),
            axis: Unit::new_normalize(Vector3::new(axis[0], axis[1], axis[2])),
            axis_kind: AxisKind::of(&Vector3::new(axis[0], axis[1], axis[2])),
            lower: lo.to_radians(),
            upper: hi.to_radians(),
            velocity_limit: match version {
                NaoVersion::V5 => vel,
                NaoVersion::V6 => velocity_limit_v6(id),
            },
            effort,
            stall_torque: stall_torque(id, effort),
        });
        let mut rows = LINK_TABLE_V5;
        if version == NaoVersion::V6 {
            rows[JointId::HeadPitch.child_link()] = HEAD_V6;
        }
        let links = rows.map(|(name, mass, c, i)| Link {
            name,
            mass,
            com: mm(c[0], c[1], c[2]),
            inertia: inertia(i[0], i[1], i[2], i[3], i[4], i[5]),
        });
        let sole_outline: Vec<Vector2<f64>> = SOLE_OUTLINE_MM
            .iter()
            .map(|[x, y]| Vector2::new(*x, *y) / 1000.0)
            .collect();
        let support_polygon = convex_hull(&sole_outline);
        Self {
            version,
            joints,
            links,
            foot_height: FOOT_HEIGHT,
            thigh_length: 0.1,
            tibia_length: 0.1029,
            hip_offset_y: 0.05,
            hip_offset_z: 0.085,
            sole_outline,
            support_polygon,
            foot_contour: FootContour::nao(),
            mass: links.iter().map(|l| l.mass).sum(),
        }
    }

    /// The default robot, a NAO V6.
    #[must_use]
    pub fn nao_v6() -> Self {
        Self::nao(NaoVersion::V6)
    }

    /// The joint `id`.
    #[must_use]
    pub const fn joint(&self, id: JointId) -> &Joint {
        &self.joints[id.index()]
    }

    /// Total mass, kg.
    #[must_use]
    pub const fn total_mass(&self) -> f64 {
        self.mass
    }

    /// Index of the ankle link (the foot) of `foot`.
    #[must_use]
    pub const fn ankle_link(foot: Foot) -> usize {
        match foot {
            Foot::Left => JointId::LAnkleRoll.child_link(),
            Foot::Right => JointId::RAnkleRoll.child_link(),
        }
    }

    /// The outline of `foot`'s solid seen from above, in its own sole frame (counter-clockwise,
    /// m): the convex hull of the support polygon and of the front contour the planner uses
    /// (17 samples). The physics plant's foot solids and the planner's foot-collision check use
    /// it.
    #[must_use]
    pub fn foot_outline(&self, foot: Foot) -> Vec<Vector2<f64>> {
        let mut points = self.support_polygon_of(foot);
        let contour = self.foot_contour.for_foot(foot);
        for k in 0..=16 {
            points.push(contour.position(f64::from(k) / 16.0));
        }
        convex_hull(&points)
    }

    /// The support polygon of `foot` in its own sole frame (counter-clockwise).
    #[must_use]
    pub fn support_polygon_of(&self, foot: Foot) -> Vec<Vector2<f64>> {
        match foot {
            Foot::Left => self.support_polygon.clone(),
            Foot::Right => {
                // Mirroring reverses the orientation; reverse again to stay counter-clockwise.
                let mut p: Vec<_> = self
                    .support_polygon
                    .iter()
                    .map(|v| Vector2::new(v.x, -v.y))
                    .collect();
                p.reverse();
                p
            }
        }
    }

    /// Leg reach: thigh + tibia, m.
    #[must_use]
    pub fn leg_length(&self) -> f64 {
        self.thigh_length + self.tibia_length
    }

    /// Whether `q[j]` lies within joint `j`'s limits (± `tol`) for every joint.
    #[must_use]
    pub fn within_limits(&self, q: &super::Joints, tol: f64) -> bool {
        self.joints
            .iter()
            .all(|j| q[j.id] >= j.lower - tol && q[j.id] <= j.upper + tol)
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    clippy::needless_range_loop,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss
)]
mod tests {
    use super::*;
    use crate::geometry::polygon_area;

    #[test]
    fn masses_match_the_facts() {
        // nao-model.md §3: V5 URDF sum 5.3054 kg, V6 (B-Human 2025) 5.3594 kg.
        assert!((RobotModel::nao(NaoVersion::V5).total_mass() - 5.3054).abs() < 5e-5);
        assert!((RobotModel::nao_v6().total_mass() - 5.3594).abs() < 5e-5);
    }

    #[test]
    fn tree_is_ordered_and_axes_are_unit() {
        let m = RobotModel::nao_v6();
        for (j, joint) in m.joints.iter().enumerate() {
            assert_eq!(joint.id.index(), j);
            assert!(joint.parent <= j, "parent of {} comes later", joint.id);
            assert!((joint.axis.norm() - 1.0).abs() < 1e-15);
            assert!(joint.lower < joint.upper);
            assert!(joint.velocity_limit > 0.0);
        }
        // the leg chains: HYP → HipRoll → HipPitch → Knee → AnklePitch → AnkleRoll
        for leg in [JointId::LEFT_LEG, JointId::RIGHT_LEG] {
            for w in leg.windows(2) {
                assert_eq!(m.joint(w[1]).parent, w[0].child_link());
            }
        }
    }

    #[test]
    fn support_polygon_is_the_hull_of_the_sole() {
        // nao-model.md §5: outline area 11 213 mm², hull of 15 points with area 11 861 mm².
        let m = RobotModel::nao_v6();
        assert!((polygon_area(&m.sole_outline) * 1e6 - 11_213.0).abs() < 1.0);
        assert_eq!(m.support_polygon.len(), 15);
        assert!((polygon_area(&m.support_polygon) * 1e6 - 11_861.0).abs() < 1.0);
        let right = m.support_polygon_of(Foot::Right);
        assert!((polygon_area(&right) - polygon_area(&m.support_polygon)).abs() < 1e-15);
    }

    #[test]
    fn inertias_are_physical() {
        let m = RobotModel::nao_v6();
        for l in &m.links {
            assert!(l.mass > 0.0);
            let e = l.inertia.symmetric_eigenvalues();
            assert!(e.iter().all(|v| *v > 0.0), "{}: {e}", l.name);
            // triangle inequality of the principal moments
            let (a, b, c) = (e[0], e[1], e[2]);
            assert!(a + b >= c && b + c >= a && a + c >= b, "{}", l.name);
        }
    }
}
