//! Forward kinematics of every link and the whole-body centre of mass.
//!
//! For joint j with parent link p(j), origin oⱼ and unit axis aⱼ (both in the parent frame):
//!
//! ᵗR_{j+1} = ᵗR_{p(j)} · R(aⱼ, qⱼ),  ᵗp_{j+1} = ᵗp_{p(j)} + ᵗR_{p(j)} · oⱼ
//!
//! with R(a, θ) = I + sin θ [a]ₓ + (1 − cos θ) [a]ₓ² (Rodrigues). The whole-body COM is
//! c = Σᵢ mᵢ (ᵗpᵢ + ᵗRᵢ cᵢ) / Σᵢ mᵢ. Everything is first computed in the torso frame (the tree's
//! root) and re-rooted at a sole on request: support_from_link = (torso_from_sole)⁻¹ · torso_from_link.

use super::joint::{JOINT_COUNT, JointId, Joints, LINK_COUNT};
use super::model::{AxisKind, RobotModel};
use crate::Foot;
use nalgebra::{IsometryMatrix3, Matrix3, Rotation3, Translation3, Vector3};

/// A rigid transform with a rotation matrix (nalgebra's `IsometryMatrix3`).
pub type Pose = IsometryMatrix3<f64>;

/// Rotation by `angle` about the unit axis `a` (Rodrigues' formula).
#[must_use]
pub fn axis_rotation(a: &Vector3<f64>, angle: f64) -> Rotation3<f64> {
    Rotation3::from_matrix_unchecked(rodrigues(a, crate::math::sin_cos(angle)))
}

/// The matrix of R(a, θ) = I + sin θ [a]ₓ + (1 − cos θ) [a]ₓ² for (sin θ, cos θ).
fn rodrigues(a: &Vector3<f64>, (s, c): (f64, f64)) -> Matrix3<f64> {
    let k = 1.0 - c;
    let (x, y, z) = (a.x, a.y, a.z);
    Matrix3::new(
        c + k * x * x,
        k * x * y - s * z,
        k * x * z + s * y,
        k * x * y + s * z,
        c + k * y * y,
        k * y * z - s * x,
        k * x * z - s * y,
        k * y * z + s * x,
        c + k * z * z,
    )
}

/// R·R(a, θ) for the joint's axis a, given (sin θ, cos θ), exploiting coordinate axes: for a = x
/// the product keeps the first column and turns the other two, r₁′ = r₁ cos θ + r₂ sin θ,
/// r₂′ = r₂ cos θ − r₁ sin θ (likewise for y and z; θ changes sign for the axis −e).
#[inline]
fn rotate_about(
    r: &Matrix3<f64>,
    joint: &super::model::Joint,
    (sin, cos): (f64, f64),
) -> Rotation3<f64> {
    let turn = |i: usize, j: usize, sign: i8| {
        let s = if sign < 0 { -sin } else { sin };
        let mut out = *r;
        for row in 0..3 {
            let (a, b) = (r[(row, i)], r[(row, j)]);
            out[(row, i)] = a * cos + b * s;
            out[(row, j)] = b * cos - a * s;
        }
        out
    };
    let m = match joint.axis_kind {
        AxisKind::X(sign) => turn(1, 2, sign),
        AxisKind::Y(sign) => turn(2, 0, sign),
        AxisKind::Z(sign) => turn(0, 1, sign),
        AxisKind::General => r * rodrigues(&joint.axis, (sin, cos)),
    };
    Rotation3::from_matrix_unchecked(m)
}

/// The pose of `joint`'s child link from its parent's pose and (sin θ, cos θ) of the joint:
/// ᵗR_child = ᵗR_parent · R(a, θ), ᵗp_child = ᵗp_parent + ᵗR_parent · o.
#[inline]
fn child_pose(parent: &Pose, joint: &super::model::Joint, sin_cos: (f64, f64)) -> Pose {
    let rotation = rotate_about(parent.rotation.matrix(), joint, sin_cos);
    let translation = parent.translation.vector + parent.rotation * joint.origin;
    Pose::from_parts(Translation3::from(translation), rotation)
}

/// Preallocated results of forward kinematics (the "data" of the model/data split).
#[derive(Clone, Debug, PartialEq)]
pub struct KinematicsData {
    /// Pose of every link frame in the torso frame.
    pub torso_from_link: [Pose; LINK_COUNT],
    /// COM of every link in the torso frame, m.
    pub link_com: [Vector3<f64>; LINK_COUNT],
    /// Whole-body COM in the torso frame, m.
    pub com: Vector3<f64>,
}

impl Default for KinematicsData {
    fn default() -> Self {
        Self::new()
    }
}

impl KinematicsData {
    /// A workspace with identity poses.
    #[must_use]
    pub fn new() -> Self {
        Self {
            torso_from_link: [Pose::identity(); LINK_COUNT],
            link_com: [Vector3::zeros(); LINK_COUNT],
            com: Vector3::zeros(),
        }
    }

    /// Pose of the sole frame of `foot` (`foot_height` below the ankle link) in the torso frame.
    #[must_use]
    pub fn torso_from_sole(&self, model: &RobotModel, foot: Foot) -> Pose {
        self.torso_from_link[RobotModel::ankle_link(foot)]
            * Translation3::new(0.0, 0.0, -model.foot_height)
    }

    /// Pose of the torso in the support-foot frame of `foot` (the sole frame).
    #[must_use]
    pub fn support_from_torso(&self, model: &RobotModel, foot: Foot) -> Pose {
        self.torso_from_sole(model, foot).inverse()
    }

    /// Pose of link `link` in the sole frame of `foot`.
    #[must_use]
    pub fn support_from_link(&self, model: &RobotModel, foot: Foot, link: usize) -> Pose {
        self.support_from_torso(model, foot) * self.torso_from_link[link]
    }

    /// Whole-body COM in the sole frame of `foot`, m.
    #[must_use]
    pub fn com_in_support(&self, model: &RobotModel, foot: Foot) -> Vector3<f64> {
        (self.support_from_torso(model, foot) * nalgebra::Point3::from(self.com)).coords
    }
}

/// Forward kinematics of all links and the whole-body COM (torso-rooted), into `data`.
/// No allocation. `q` is used as given: keep RHipYawPitch equal to LHipYawPitch (see
/// [`Joints::couple_hip_yaw_pitch`]) for physically consistent poses.
pub fn forward_kinematics(model: &RobotModel, q: &Joints, data: &mut KinematicsData) {
    let (mut sin, mut cos) = ([0.0; JOINT_COUNT], [0.0; JOINT_COUNT]);
    crate::math::sin_cos_array(&q.0, &mut sin, &mut cos);
    let torso = &model.links[0];
    data.torso_from_link[0] = Pose::identity();
    let mut weighted = torso.com * torso.mass;
    data.link_com[0] = torso.com;
    for (k, joint) in model.joints.iter().enumerate() {
        let pose = child_pose(&data.torso_from_link[joint.parent], joint, (sin[k], cos[k]));
        let child = joint.id.child_link();
        data.torso_from_link[child] = pose;
        let link = &model.links[child];
        let c = pose.translation.vector + pose.rotation * link.com;
        data.link_com[child] = c;
        weighted += c * link.mass;
    }
    data.com = weighted / model.total_mass();
}

/// Forward kinematics of one leg only: the poses of `foot`'s six leg links in the torso frame,
/// into `data.torso_from_link` (the other entries, `link_com` and `com` are left as they are).
/// The same recursion as [`forward_kinematics`] for a quarter of its cost; enough for a sole pose
/// or the support leg's gyro Jacobian.
pub fn leg_forward_kinematics(
    model: &RobotModel,
    q: &Joints,
    foot: Foot,
    data: &mut KinematicsData,
) {
    for id in JointId::leg(foot) {
        let joint = model.joint(id);
        data.torso_from_link[id.child_link()] = child_pose(
            &data.torso_from_link[joint.parent],
            joint,
            crate::math::sin_cos(q[id]),
        );
    }
}

/// Σ mᵢ ᵗcᵢ (kg·m, torso frame) of the links moved by `chain`, a serial chain of joints whose
/// first joint hangs from the torso and each next one from the previous one's link (a leg, an arm,
/// the head). With the torso's own m·c and the other chains this gives the whole-body COM without
/// a full forward-kinematics pass.
#[must_use]
pub fn chain_mass_moment(model: &RobotModel, q: &Joints, chain: &[JointId]) -> Vector3<f64> {
    chain_moment(model, chain, |k| crate::math::sin_cos(q[chain[k]]))
}

/// Σ mᵢ ᵗcᵢ of `chain` with (sin θ, cos θ) of its k-th joint from `sin_cos(k)`.
#[inline]
fn chain_moment(
    model: &RobotModel,
    chain: &[JointId],
    sin_cos: impl Fn(usize) -> (f64, f64),
) -> Vector3<f64> {
    let mut rotation = Matrix3::identity();
    let mut position = Vector3::zeros();
    let mut moment = Vector3::zeros();
    for (k, id) in chain.iter().enumerate() {
        let joint = model.joint(*id);
        position += rotation * joint.origin;
        rotation = *rotate_about(&rotation, joint, sin_cos(k)).matrix();
        let link = &model.links[id.child_link()];
        moment += (position + rotation * link.com) * link.mass;
    }
    moment
}

/// Σ mᵢ ᵗcᵢ of both legs (torso frame), kg·m: [`chain_mass_moment`] of the two leg chains with
/// the twelve sines and cosines computed together ([`crate::math::sin_cos_array`]).
#[must_use]
pub fn legs_mass_moment(model: &RobotModel, q: &Joints) -> Vector3<f64> {
    let legs = [JointId::LEFT_LEG, JointId::RIGHT_LEG];
    let mut angles = [0.0; 12];
    for (k, id) in legs.iter().flatten().enumerate() {
        angles[k] = q[*id];
    }
    let (mut sin, mut cos) = ([0.0; 12], [0.0; 12]);
    crate::math::sin_cos_array(&angles, &mut sin, &mut cos);
    chain_moment(model, &JointId::LEFT_LEG, |k| (sin[k], cos[k]))
        + chain_moment(model, &JointId::RIGHT_LEG, |k| (sin[6 + k], cos[6 + k]))
}

/// The head and arm chains (everything but the legs), in tree order.
pub const UPPER_CHAINS: [&[JointId]; 3] = [
    &[JointId::HeadYaw, JointId::HeadPitch],
    &[
        JointId::LShoulderPitch,
        JointId::LShoulderRoll,
        JointId::LElbowYaw,
        JointId::LElbowRoll,
        JointId::LWristYaw,
    ],
    &[
        JointId::RShoulderPitch,
        JointId::RShoulderRoll,
        JointId::RElbowYaw,
        JointId::RElbowRoll,
        JointId::RWristYaw,
    ],
];

/// Σ mᵢ ᵗcᵢ of the torso, head and arms (torso frame), kg·m.
#[must_use]
pub fn upper_body_mass_moment(model: &RobotModel, q: &Joints) -> Vector3<f64> {
    let torso = &model.links[0];
    let mut m = torso.com * torso.mass;
    for chain in UPPER_CHAINS {
        m += chain_mass_moment(model, q, chain);
    }
    m
}

/// Convenience: the joint angles of `foot`'s leg as a 6-array (hip to ankle).
#[must_use]
pub fn leg_angles(q: &Joints, foot: Foot) -> [f64; 6] {
    JointId::leg(foot).map(|j| q[j])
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
    use crate::robot::model::NaoVersion;

    #[test]
    fn zero_pose_com_matches_the_facts() {
        // nao-model.md §3: V6 (21.22, 0.18, −32.82) mm, V5 (21.18, 0.00, −35.55) mm, torso frame.
        for (version, expected) in [
            (NaoVersion::V6, Vector3::new(21.22, 0.18, -32.82)),
            (NaoVersion::V5, Vector3::new(21.18, 0.00, -35.55)),
        ] {
            let model = RobotModel::nao(version);
            let mut data = KinematicsData::new();
            forward_kinematics(&model, &Joints::ZERO, &mut data);
            let err = (data.com * 1e3 - expected).abs().max();
            assert!(err < 0.1, "{version:?}: {} mm", data.com * 1e3);
        }
    }

    #[test]
    fn zero_pose_geometry() {
        let model = RobotModel::nao_v6();
        let mut data = KinematicsData::new();
        forward_kinematics(&model, &Joints::ZERO, &mut data);
        let sole = data.torso_from_sole(&model, Foot::Left);
        // torso origin 85 + 100 + 102.9 + 45.19 = 333.09 mm above the sole
        assert!((sole.translation.vector - Vector3::new(0.0, 0.05, -0.333_09)).norm() < 1e-12);
        let support = data.support_from_torso(&model, Foot::Right);
        assert!((support.translation.vector - Vector3::new(0.0, 0.05, 0.333_09)).norm() < 1e-12);
        let com = data.com_in_support(&model, Foot::Left);
        assert!((com.z - (0.333_09 + data.com.z)).abs() < 1e-12);
    }

    #[test]
    fn fk_is_mirror_symmetric() {
        let model = RobotModel::nao_v6();
        let mut rng = crate::test_util::Rng::new(5);
        let m = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0));
        let (mut a, mut b) = (KinematicsData::new(), KinematicsData::new());
        for _ in 0..100 {
            let mut q = Joints::ZERO;
            for j in &model.joints {
                q[j.id] = rng.uniform(-1.0, 1.0);
            }
            q.couple_hip_yaw_pitch();
            forward_kinematics(&model, &q, &mut a);
            forward_kinematics(&model, &q.mirrored(), &mut b);
            for id in JointId::ALL {
                let (pa, pb) = (
                    a.torso_from_link[id.child_link()],
                    b.torso_from_link[id.mirrored().child_link()],
                );
                assert!((m * pa.translation.vector - pb.translation.vector).norm() < 1e-15);
                let ra = m * pa.rotation.matrix() * m;
                assert!((ra - pb.rotation.matrix()).norm() < 1e-14, "{id}");
            }
        }
    }

    #[test]
    fn chain_mass_moments_add_up_to_the_com() {
        let model = RobotModel::nao_v6();
        let mut rng = crate::test_util::Rng::new(8);
        let mut data = KinematicsData::new();
        for _ in 0..20 {
            let mut q = Joints::ZERO;
            for j in &model.joints {
                q[j.id] = rng.uniform(j.lower, j.upper);
            }
            q.couple_hip_yaw_pitch();
            forward_kinematics(&model, &q, &mut data);
            let legs = chain_mass_moment(&model, &q, &JointId::LEFT_LEG)
                + chain_mass_moment(&model, &q, &JointId::RIGHT_LEG);
            let total = upper_body_mass_moment(&model, &q) + legs;
            assert!((total / model.total_mass() - data.com).norm() < 1e-15);
            assert!((legs_mass_moment(&model, &q) - legs).norm() < 1e-15);
        }
    }

    #[test]
    fn leg_kinematics_agrees_with_the_whole_body() {
        let model = RobotModel::nao_v6();
        let mut rng = crate::test_util::Rng::new(9);
        let (mut all, mut leg) = (KinematicsData::new(), KinematicsData::new());
        for _ in 0..20 {
            let mut q = Joints::ZERO;
            for j in &model.joints {
                q[j.id] = rng.uniform(j.lower, j.upper);
            }
            forward_kinematics(&model, &q, &mut all);
            for foot in [Foot::Left, Foot::Right] {
                leg_forward_kinematics(&model, &q, foot, &mut leg);
                for id in JointId::leg(foot) {
                    let (a, b) = (
                        all.torso_from_link[id.child_link()],
                        leg.torso_from_link[id.child_link()],
                    );
                    assert!(
                        (a.to_homogeneous() - b.to_homogeneous()).norm() < 1e-15,
                        "{id}"
                    );
                }
            }
        }
    }

    #[test]
    fn rodrigues_matches_nalgebra() {
        let a = Vector3::new(0.0, 1.0, -1.0).normalize();
        for k in -5..=5 {
            let t = 0.37 * f64::from(k);
            let r = axis_rotation(&a, t);
            let n = Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(a), t);
            assert!((r.matrix() - n.matrix()).abs().max() < 1e-15);
        }
    }
}
