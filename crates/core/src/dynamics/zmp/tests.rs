use super::*;
use crate::robot::kinematics::{KinematicsData, forward_kinematics};
use crate::robot::posture::{StandParams, stand_posture};
use crate::test_util::Rng;
use nalgebra::{Matrix3, Point3};

fn random_state(rng: &mut Rng, model: &RobotModel, speed: f64) -> JointState {
    let mut s = JointState::default();
    for j in &model.joints {
        let mid = 0.5 * (j.lower + j.upper);
        let half = 0.4 * (j.upper - j.lower);
        s.q[j.id] = rng.uniform(mid - half, mid + half);
        s.qd[j.id] = rng.uniform(-speed, speed);
        s.qdd[j.id] = rng.uniform(-10.0 * speed, 10.0 * speed);
    }
    s.q.couple_hip_yaw_pitch();
    s.qd.couple_hip_yaw_pitch();
    s.qdd.couple_hip_yaw_pitch();
    s
}

#[test]
fn static_zmp_is_the_com_projection() {
    let model = RobotModel::nao_v6();
    let mut ws = ZmpWorkspace::new(&model);
    let mut rng = Rng::new(1);
    let mg = model.total_mass() * GRAVITY;
    for support in [Foot::Left, Foot::Right] {
        for _ in 0..50 {
            let mut s = random_state(&mut rng, &model, 0.0);
            s.qd = Joints::ZERO;
            s.qdd = Joints::ZERO;
            let r = zmp(&model, &mut ws, support, &s).unwrap();
            let p = r.zmp.unwrap();
            assert!((p - r.com.xy()).norm() < 1e-14, "{p} vs {}", r.com.xy());
            assert!((r.force - Vector3::new(0.0, 0.0, mg)).norm() < 1e-12);
            assert!((r.zmp_cart_table - p).norm() < 1e-14);
            // the COM agrees with the re-rooted forward kinematics
            let mut kin = KinematicsData::new();
            forward_kinematics(&model, &s.q, &mut kin);
            let c = kin.com_in_support(&model, support);
            assert!((c - r.com).norm() < 1e-14);
        }
    }
}

#[test]
fn classical_and_spatial_sums_agree() {
    let model = RobotModel::nao_v6();
    let mut ws = ZmpWorkspace::new(&model);
    let mut rng = Rng::new(2);
    let mut d = ZmpDerivatives::default();
    for support in [Foot::Left, Foot::Right] {
        for _ in 0..50 {
            let s = random_state(&mut rng, &model, 2.0);
            let a = zmp(&model, &mut ws, support, &s).unwrap();
            let b = zmp_with_derivatives(&model, &mut ws, support, &s, &mut d).unwrap();
            assert!((a.force - b.force).norm() < 1e-11 * a.force.norm());
            assert!((a.moment - b.moment).norm() < 1e-11 * a.force.norm());
        }
    }
}

/// Central differences of the wrench with respect to one degree of freedom's q, q̇ or q̈.
fn fd(
    model: &RobotModel,
    ws: &mut ZmpWorkspace,
    support: Foot,
    s: &JointState,
    dof: usize,
    which: usize,
    h: f64,
) -> (Force, Option<Vector2<f64>>) {
    let joint = DOF_JOINTS[dof];
    let eval = |ws: &mut ZmpWorkspace, delta: f64| {
        let mut t = *s;
        let v = match which {
            0 => &mut t.q,
            1 => &mut t.qd,
            _ => &mut t.qdd,
        };
        v[joint] += delta;
        if joint == JointId::LHipYawPitch {
            v[JointId::RHipYawPitch] += delta;
        }
        zmp(model, ws, support, &t).unwrap()
    };
    let (p, m) = (eval(ws, h), eval(ws, -h));
    let w = Force {
        moment: (p.moment - m.moment) / (2.0 * h),
        force: (p.force - m.force) / (2.0 * h),
    };
    let z = match (p.zmp, m.zmp) {
        (Some(a), Some(b)) => Some((a - b) / (2.0 * h)),
        _ => None,
    };
    (w, z)
}

#[test]
fn derivatives_match_central_differences() {
    let model = RobotModel::nao_v6();
    let mut ws = ZmpWorkspace::new(&model);
    let mut rng = Rng::new(3);
    let mut d = ZmpDerivatives::default();
    let mut checked = 0;
    for support in [Foot::Left, Foot::Right] {
        for _ in 0..10 {
            let s = random_state(&mut rng, &model, 3.0);
            let r = zmp_with_derivatives(&model, &mut ws, support, &s, &mut d).unwrap();
            if r.force.z < 5.0 {
                continue; // keep the quotient well conditioned for the ZMP comparison
            }
            for dof in 0..DOF_COUNT {
                for which in 0..3 {
                    let h = 1e-6;
                    let (w, z) = fd(&model, &mut ws, support, &s, dof, which, h);
                    let (aw, az) = match which {
                        0 => (d.wrench_d_q[dof], d.d_q[dof]),
                        1 => (d.wrench_d_qd[dof], d.d_qd[dof]),
                        _ => (d.wrench_d_qdd[dof], d.d_qdd[dof]),
                    };
                    let scale = 1e-3 + w.force.norm() + w.moment.norm();
                    let err = (aw.force - w.force).norm() + (aw.moment - w.moment).norm();
                    assert!(
                        err < 1e-6 * scale.max(1.0),
                        "{support} {} d/d{}: analytic {:?} fd {:?}",
                        DOF_JOINTS[dof],
                        ["q", "qd", "qdd"][which],
                        aw,
                        w
                    );
                    let z = z.unwrap();
                    let zs = 1e-4 + z.norm();
                    assert!(
                        (az - z).norm() < 1e-6 * zs.max(1e-2),
                        "zmp {} {which}: {az} vs {z}",
                        DOF_JOINTS[dof]
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 600, "{checked}");
}

#[test]
fn momentum_balance_along_a_trajectory() {
    // q(t) = q0 + q1 t + q2 t²: compare the wrench with the rate of change of the total momentum
    // computed from link positions and orientations by finite differences in time.
    let model = RobotModel::nao_v6();
    let mut ws = ZmpWorkspace::new(&model);
    let mut rng = Rng::new(4);
    let support = Foot::Right;
    let base = random_state(&mut rng, &model, 1.5);
    let q_at = |t: f64| {
        let mut q = Joints::ZERO;
        for j in JointId::ALL {
            q[j] = base.q[j] + base.qd[j] * t + 0.5 * base.qdd[j] * t * t;
        }
        q
    };
    // Link COM positions and rotations in the support frame at time t.
    let links_at = |t: f64| {
        let mut data = KinematicsData::new();
        forward_kinematics(&model, &q_at(t), &mut data);
        let x = data.support_from_torso(&model, support);
        let mut out = [(Vector3::zeros(), Matrix3::identity()); LINK_COUNT];
        for i in 0..LINK_COUNT {
            let pose = x * data.torso_from_link[i];
            out[i] = (
                (x * Point3::from(data.link_com[i])).coords,
                *pose.rotation.matrix(),
            );
        }
        out
    };
    // Momentum (linear, angular about the origin) at time t from finite differences of poses.
    let momentum_at = |t: f64| {
        let h = 1e-5;
        let (a, b) = (links_at(t - h), links_at(t + h));
        let mid = links_at(t);
        let mut p = Vector3::zeros();
        let mut l = Vector3::zeros();
        for (i, link) in model.links.iter().enumerate() {
            let v = (b[i].0 - a[i].0) / (2.0 * h);
            let rdot = (b[i].1 - a[i].1) / (2.0 * h);
            let r = mid[i].1;
            let w_hat = rdot * r.transpose();
            let w = Vector3::new(w_hat[(2, 1)], w_hat[(0, 2)], w_hat[(1, 0)]);
            let i_world = r * link.inertia * r.transpose();
            p += v * link.mass;
            l += mid[i].0.cross(&(v * link.mass)) + i_world * w;
        }
        (p, l)
    };
    let t = 0.0;
    let dt = 1e-4;
    let (p1, l1) = momentum_at(t + dt);
    let (p0, l0) = momentum_at(t - dt);
    let dp = (p1 - p0) / (2.0 * dt);
    let dl = (l1 - l0) / (2.0 * dt);
    let g = Vector3::new(0.0, 0.0, -GRAVITY);
    let mut gravity_moment = Vector3::zeros();
    let mid = links_at(t);
    for (i, link) in model.links.iter().enumerate() {
        gravity_moment += mid[i].0.cross(&(g * link.mass));
    }
    let expected_force = dp - g * model.total_mass();
    let expected_moment = dl - gravity_moment;
    let r = zmp(&model, &mut ws, support, &JointState { q: q_at(t), ..base }).unwrap();
    assert!(
        (r.force - expected_force).norm() < 1e-4 * r.force.norm(),
        "{} vs {expected_force}",
        r.force
    );
    assert!(
        (r.moment - expected_moment).norm() < 1e-4 * r.force.norm(),
        "{} vs {expected_moment}",
        r.moment
    );
}

#[test]
fn lifting_foot_has_no_zmp() {
    let model = RobotModel::nao_v6();
    let mut ws = ZmpWorkspace::new(&model);
    let stand = stand_posture(&model, &StandParams::default()).unwrap();
    let mut s = JointState::at_rest(stand.q);
    let mut found = false;
    for sign in [-1.0, 1.0] {
        // a violent support-knee acceleration drops the body faster than gravity
        s.qdd[JointId::LKneePitch] = sign * 400.0;
        let r = zmp(&model, &mut ws, Foot::Left, &s).unwrap();
        if r.force.z <= 0.0 {
            assert!(r.zmp.is_none());
            found = true;
        } else {
            assert!(r.zmp.is_some());
        }
    }
    assert!(found);
}

#[test]
fn invalid_states_are_refused() {
    let model = RobotModel::nao_v6();
    let mut ws = ZmpWorkspace::new(&model);
    let mut s = JointState::default();
    s.qd[JointId::LHipRoll] = f64::NAN;
    let e = zmp(&model, &mut ws, Foot::Left, &s).unwrap_err();
    assert!(e.to_string().contains("velocity of LHipRoll"), "{e}");
    let mut s = JointState::default();
    s.q[JointId::RHipYawPitch] = 0.1;
    let e = zmp(&model, &mut ws, Foot::Left, &s).unwrap_err();
    assert!(matches!(e, DynamicsError::Decoupled { .. }), "{e}");
}

#[test]
fn dof_indices() {
    assert_eq!(DOF_JOINTS.len(), 23);
    assert_eq!(
        dof_index(JointId::RHipYawPitch),
        dof_index(JointId::LHipYawPitch)
    );
    for (k, j) in DOF_JOINTS.iter().enumerate() {
        assert_eq!(dof_index(*j), k);
        assert_ne!(*j, JointId::RHipYawPitch);
    }
}

#[test]
fn masked_derivatives_equal_the_full_ones() {
    let model = RobotModel::nao_v6();
    let mut ws = ZmpWorkspace::new(&model);
    let mut rng = Rng::new(31);
    let s = random_state(&mut rng, &model, 2.0);
    let (mut all, mut some) = (ZmpDerivatives::default(), ZmpDerivatives::default());
    zmp_with_derivatives(&model, &mut ws, Foot::Left, &s, &mut all).unwrap();
    let mask = DofMask::of(&[
        JointId::LHipRoll,
        JointId::LAnklePitch,
        JointId::RHipYawPitch,
    ]);
    zmp_with_derivatives_of(&model, &mut ws, Foot::Left, &s, mask, &mut some).unwrap();
    for d in 0..DOF_COUNT {
        if mask.contains(d) {
            assert_eq!(all.d_q[d], some.d_q[d]);
            assert_eq!(all.d_qdd[d], some.d_qdd[d]);
        } else {
            assert_eq!(some.d_q[d], Vector2::zeros());
        }
    }
    assert!(mask.contains(dof_index(JointId::LHipYawPitch)));
}
