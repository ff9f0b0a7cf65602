use super::*;
use crate::robot::kinematics::{KinematicsData, forward_kinematics};
use crate::test_util::Rng;

fn random_legs(rng: &mut Rng, model: &RobotModel) -> Joints {
    let mut q = Joints::ZERO;
    for foot in [Foot::Left, Foot::Right] {
        for id in JointId::leg(foot) {
            let j = model.joint(id);
            // keep the knee bent a little so the solution branch θ₃ ≥ 0 is the one generated
            let lo = if matches!(id, JointId::LKneePitch | JointId::RKneePitch) {
                0.05
            } else {
                j.lower
            };
            q[id] = rng.uniform(lo, j.upper);
        }
    }
    q.couple_hip_yaw_pitch();
    q
}

/// Position error (m) and rotation error (rad; ‖R_a − R_b‖_F/√2, which equals the rotation angle
/// to first order and, unlike acos of the trace, stays accurate for tiny angles).
fn pose_error(a: &Pose, b: &Pose) -> (f64, f64) {
    let dp = (a.translation.vector - b.translation.vector).norm();
    let dr = (a.rotation.matrix() - b.rotation.matrix()).norm() / 2f64.sqrt();
    (dp, dr)
}

#[test]
fn fk_ik_round_trip_on_random_poses() {
    let model = RobotModel::nao_v6();
    let mut data = KinematicsData::new();
    let mut rng = Rng::new(7);
    let mut checked = 0;
    for _ in 0..5000 {
        let q = random_legs(&mut rng, &model);
        forward_kinematics(&model, &q, &mut data);
        let left = data.torso_from_link[RobotModel::ankle_link(Foot::Left)];
        let right = data.torso_from_link[RobotModel::ankle_link(Foot::Right)];
        let sol = legs_ik(&model, &left, &right, Foot::Left, IkMode::Strict).unwrap();
        assert!(sol.hip_yaw_pitch_conflict.abs() < 1e-9);
        let mut q2 = Joints::ZERO;
        sol.write(&mut q2);
        for id in JointId::LEFT_LEG.iter().chain(&JointId::RIGHT_LEG) {
            assert!(
                (q2[*id] - q[*id]).abs() < 1e-9,
                "{id}: {} vs {}",
                q2[*id],
                q[*id]
            );
        }
        let mut data2 = KinematicsData::new();
        forward_kinematics(&model, &q2, &mut data2);
        for foot in [Foot::Left, Foot::Right] {
            let l = RobotModel::ankle_link(foot);
            let (dp, dr) = pose_error(&data.torso_from_link[l], &data2.torso_from_link[l]);
            assert!(dp < 1e-9 && dr < 1e-9, "{foot}: {dp} m {dr} rad");
        }
        checked += 1;
    }
    assert_eq!(checked, 5000);
}

#[test]
fn conflicting_hip_yaw_pitch_keeps_position_and_sole_normal() {
    let model = RobotModel::nao_v6();
    let mut rng = Rng::new(11);
    let mut data = KinematicsData::new();
    for _ in 0..500 {
        let mut q = random_legs(&mut rng, &model);
        q[JointId::RHipYawPitch] = rng.uniform(-0.6, 0.3); // decoupled on purpose
        forward_kinematics(&model, &q, &mut data);
        let left = data.torso_from_link[RobotModel::ankle_link(Foot::Left)];
        let right = data.torso_from_link[RobotModel::ankle_link(Foot::Right)];
        for priority in [Foot::Left, Foot::Right] {
            let Ok(sol) = legs_ik(&model, &left, &right, priority, IkMode::Strict) else {
                continue; // the imposed angle may push the other leg beyond its limits
            };
            let mut q2 = Joints::ZERO;
            sol.write(&mut q2);
            assert_eq!(q2[JointId::LHipYawPitch], q2[JointId::RHipYawPitch]);
            let mut d2 = KinematicsData::new();
            forward_kinematics(&model, &q2, &mut d2);
            let (exact, other) = (priority, priority.other());
            let l = RobotModel::ankle_link(exact);
            let (dp, dr) = pose_error(&data.torso_from_link[l], &d2.torso_from_link[l]);
            assert!(dp < 1e-9 && dr < 1e-9);
            let l = RobotModel::ankle_link(other);
            let (a, b) = (&data.torso_from_link[l], &d2.torso_from_link[l]);
            assert!((a.translation.vector - b.translation.vector).norm() < 1e-9);
            let (na, nb) = (a.rotation * Vector3::z(), b.rotation * Vector3::z());
            assert!((na - nb).norm() < 1e-9, "sole normal");
            // the remaining difference is a rotation about the sole normal by yaw_error
            let yaw = match other {
                Foot::Left => sol.left.yaw_error,
                Foot::Right => sol.right.yaw_error,
            };
            let rel = a.rotation.inverse() * b.rotation;
            let expected_rel = Rotation3::from_axis_angle(&Vector3::z_axis(), -yaw);
            assert!(
                (rel.matrix() - expected_rel.matrix()).norm() < 1e-9,
                "{rel} vs yaw {yaw}"
            );
            let expected = q[JointId::leg(other)[0]] - q[JointId::leg(exact)[0]];
            assert!((sol.hip_yaw_pitch_conflict - expected).abs() < 1e-9);
        }
    }
}

#[test]
fn targets_beyond_reach_are_errors_not_nan() {
    let model = RobotModel::nao_v6();
    let reach = model.leg_length();
    let hip = Vector3::new(0.0, 0.05, -0.085);
    for (dir, extra) in [
        (Vector3::new(0.0, 0.0, -1.0), 1e-7),
        (Vector3::new(0.3, 0.1, -1.0), 1e-4),
    ] {
        let p = hip + dir.normalize() * (reach + extra);
        let target = Pose::from_parts(Translation3::from(p), Rotation3::identity());
        let e = leg_ik(&model, Foot::Left, &target, IkMode::Strict).unwrap_err();
        assert!(matches!(e, IkError::Unreachable { .. }), "{e}");
        let c = leg_ik(&model, Foot::Left, &target, IkMode::Clamp).unwrap();
        assert!(c.clamped && c.angles.iter().all(|a| a.is_finite()));
    }
    let nan = Pose::from_parts(
        Translation3::new(f64::NAN, 0.0, -0.2),
        Rotation3::identity(),
    );
    assert!(matches!(
        leg_ik(&model, Foot::Right, &nan, IkMode::Clamp),
        Err(IkError::NonFinite { .. })
    ));
}

#[test]
fn joint_limits_are_enforced() {
    let model = RobotModel::nao_v6();
    // a foot pitched 80° up needs AnklePitch beyond −68°
    let target = Pose::from_parts(
        Translation3::new(0.0, 0.05, -0.25),
        Rotation3::from_axis_angle(&Vector3::y_axis(), -80f64.to_radians()),
    );
    let e = leg_ik(&model, Foot::Left, &target, IkMode::Strict).unwrap_err();
    assert!(
        matches!(
            e,
            IkError::JointLimit {
                joint: JointId::LAnklePitch,
                ..
            }
        ),
        "{e}"
    );
    let c = leg_ik(&model, Foot::Left, &target, IkMode::Clamp).unwrap();
    assert!(c.clamped);
    let j = model.joint(JointId::LAnklePitch);
    assert!((c.angles[4] - j.lower).abs() < 1e-15);
}

#[test]
fn left_and_right_ik_mirror_each_other() {
    let model = RobotModel::nao_v6();
    let mut rng = Rng::new(3);
    let mut data = KinematicsData::new();
    let mirror = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0));
    for _ in 0..200 {
        let q = random_legs(&mut rng, &model);
        forward_kinematics(&model, &q, &mut data);
        let left = data.torso_from_link[RobotModel::ankle_link(Foot::Left)];
        // mirror the pose: p → Mp, R → M R M
        let m = Pose::from_parts(
            Translation3::from(mirror * left.translation.vector),
            Rotation3::from_matrix_unchecked(mirror * left.rotation.matrix() * mirror),
        );
        let (Ok(a), Ok(b)) = (
            leg_ik(&model, Foot::Left, &left, IkMode::Strict),
            leg_ik(&model, Foot::Right, &m, IkMode::Strict),
        ) else {
            continue; // the right leg's limits differ slightly (RKneePitch, RAnkleRoll)
        };
        for (k, id) in JointId::LEFT_LEG.into_iter().enumerate() {
            assert!(
                (b.angles[k] - a.angles[k] * id.mirror_sign()).abs() < 1e-12,
                "{id}"
            );
        }
    }
}
