//! The exported URDF, parsed back with the `urdf-rs` crate, reproduces the model: inertial data
//! bit for bit, and forward kinematics and COM of an independent tree walk over the parsed joints.
#![allow(clippy::panic, missing_docs, clippy::unwrap_used, clippy::float_cmp)]

use kick_core::Foot;
use kick_core::robot::urdf::{sole_frame_name, to_urdf};
use kick_core::robot::{
    JointId, Joints, KinematicsData, NaoVersion, RobotModel, forward_kinematics,
};
use nalgebra::{Point3, Rotation3, Translation3, Unit, Vector3};
use std::collections::HashMap;

type Pose = nalgebra::IsometryMatrix3<f64>;

/// Link poses in the root frame by walking the parsed URDF tree (nalgebra's axis-angle rotation,
/// independent of the model's own Rodrigues code).
fn urdf_fk(robot: &urdf_rs::Robot, q: &Joints) -> HashMap<String, Pose> {
    let mut poses = HashMap::new();
    poses.insert("torso".to_owned(), Pose::identity());
    let angle = |j: &urdf_rs::Joint| -> f64 {
        if let Some(m) = &j.mimic {
            let src = JointId::from_name(&m.joint).unwrap();
            m.multiplier.unwrap_or(1.0) * q[src] + m.offset.unwrap_or(0.0)
        } else {
            JointId::from_name(&j.name).map_or(0.0, |id| q[id])
        }
    };
    let mut changed = true;
    while changed {
        changed = false;
        for j in &robot.joints {
            if poses.contains_key(&j.child.link) {
                continue;
            }
            let Some(parent) = poses.get(&j.parent.link).copied() else {
                continue;
            };
            assert_eq!(j.origin.rpy.0, [0.0, 0.0, 0.0]);
            let o = j.origin.xyz.0;
            let offset =
                Pose::from_parts(Translation3::new(o[0], o[1], o[2]), Rotation3::identity());
            let motion = match j.joint_type {
                urdf_rs::JointType::Fixed => Pose::identity(),
                urdf_rs::JointType::Revolute => {
                    let a = j.axis.xyz.0;
                    let axis = Unit::new_normalize(Vector3::new(a[0], a[1], a[2]));
                    Pose::from_parts(
                        Translation3::identity(),
                        Rotation3::from_axis_angle(&axis, angle(j)),
                    )
                }
                ref other => panic!("unexpected joint type {other:?}"),
            };
            poses.insert(j.child.link.clone(), parent * offset * motion);
            changed = true;
        }
    }
    poses
}

fn random_q(seed: u64, model: &RobotModel) -> Joints {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut q = Joints::ZERO;
    for j in &model.joints {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        let u = (s >> 11) as f64 / (1u64 << 53) as f64;
        q[j.id] = j.lower + (j.upper - j.lower) * u;
    }
    q.couple_hip_yaw_pitch();
    q
}

#[test]
fn urdf_round_trip_reproduces_the_model() {
    for version in [NaoVersion::V6, NaoVersion::V5] {
        let model = RobotModel::nao(version);
        let text = to_urdf(&model);
        let robot = urdf_rs::read_from_string(&text).unwrap();
        assert_eq!(robot.links.len(), 25 + 2);
        assert_eq!(robot.joints.len(), 24 + 2);
        // inertial data and limits exactly
        for link in &model.links {
            let parsed = robot.links.iter().find(|l| l.name == link.name).unwrap();
            assert_eq!(parsed.inertial.mass.value, link.mass);
            assert_eq!(
                parsed.inertial.origin.xyz.0,
                [link.com.x, link.com.y, link.com.z]
            );
            let i = &parsed.inertial.inertia;
            assert_eq!(i.ixx, link.inertia[(0, 0)]);
            assert_eq!(i.ixy, link.inertia[(0, 1)]);
            assert_eq!(i.iyz, link.inertia[(1, 2)]);
            assert_eq!(i.izz, link.inertia[(2, 2)]);
        }
        for joint in &model.joints {
            let parsed = robot
                .joints
                .iter()
                .find(|j| j.name == joint.id.name())
                .unwrap();
            assert_eq!(parsed.limit.lower, joint.lower);
            assert_eq!(parsed.limit.upper, joint.upper);
            assert_eq!(parsed.limit.velocity, joint.velocity_limit);
            assert_eq!(parsed.mimic.is_some(), joint.id == JointId::RHipYawPitch);
        }
        // forward kinematics and COM over random configurations
        let mut data = KinematicsData::new();
        for seed in 1..=50 {
            let q = random_q(seed, &model);
            forward_kinematics(&model, &q, &mut data);
            let poses = urdf_fk(&robot, &q);
            let mut weighted = Vector3::zeros();
            for (i, link) in model.links.iter().enumerate() {
                let p = poses[link.name];
                let ours = data.torso_from_link[i];
                assert!(
                    (p.translation.vector - ours.translation.vector).norm() < 1e-14,
                    "{}",
                    link.name
                );
                assert!(
                    (p.rotation.matrix() - ours.rotation.matrix()).norm() < 1e-14,
                    "{}",
                    link.name
                );
                let c = robot
                    .links
                    .iter()
                    .find(|l| l.name == link.name)
                    .unwrap()
                    .inertial
                    .origin
                    .xyz
                    .0;
                let m = robot
                    .links
                    .iter()
                    .find(|l| l.name == link.name)
                    .unwrap()
                    .inertial
                    .mass
                    .value;
                weighted += (p * Point3::new(c[0], c[1], c[2])).coords * m;
            }
            let com = weighted / model.total_mass();
            assert!((com - data.com).norm() < 1e-14);
            for foot in [Foot::Left, Foot::Right] {
                let sole = poses[sole_frame_name(foot)];
                let ours = data.torso_from_sole(&model, foot);
                assert!((sole.translation.vector - ours.translation.vector).norm() < 1e-14);
            }
        }
    }
}
