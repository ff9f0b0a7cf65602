//! The inverse-dynamics ZMP against pinocchio (committed fixture, see
//! `scripts/fixtures/zmp_pinocchio.py`): ground wrench, ZMP and COM to 1e-9, and the joint
//! torques (pinocchio's RNEA with the ground wrench on the support ankle) to 1e-9 N·m.
#![allow(missing_docs, clippy::panic, clippy::unwrap_used, clippy::float_cmp)]

use kick_core::Foot;
use kick_core::dynamics::{
    GRAVITY, JointState, ZmpWorkspace, joint_torques, shared_hip_yaw_pitch, zmp,
};
use kick_core::robot::{JointId, Joints, RobotModel};
use nalgebra::Vector3;
use serde::Deserialize;
use std::collections::HashMap;

#[derive(Deserialize)]
struct Fixture {
    gravity: f64,
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    support: Foot,
    q: HashMap<String, f64>,
    qd: HashMap<String, f64>,
    qdd: HashMap<String, f64>,
    force: [f64; 3],
    moment: [f64; 3],
    zmp: Option<[f64; 2]>,
    com: [f64; 3],
    torque: HashMap<String, f64>,
}

fn fixture() -> Fixture {
    serde_json::from_str(include_str!("fixtures/zmp_pinocchio.json")).unwrap()
}

fn state_of(case: &Case) -> JointState {
    let mut state = JointState::default();
    for (map, target) in [
        (&case.q, &mut state.q),
        (&case.qd, &mut state.qd),
        (&case.qdd, &mut state.qdd),
    ] {
        assert_eq!(map.len(), 24);
        for (name, value) in map {
            target[JointId::from_name(name).unwrap()] = *value;
        }
    }
    state
}

#[test]
fn joint_torques_match_pinocchio() {
    let fixture = fixture();
    let model = RobotModel::nao_v6();
    let mut ws = ZmpWorkspace::new(&model);
    let mut largest: f64 = 0.0;
    for (k, case) in fixture.cases.iter().enumerate() {
        let state = state_of(case);
        let mut tau = Joints::ZERO;
        let r = joint_torques(&model, &mut ws, case.support, &state, &mut tau).unwrap();
        // the same wrench as `zmp` gives
        let z = zmp(&model, &mut ws, case.support, &state).unwrap();
        assert!((r.force - z.force).norm() < 1e-12 * (1.0 + z.force.norm()));
        assert!((r.moment - z.moment).norm() < 1e-12 * (1.0 + z.force.norm()));
        assert_eq!(case.torque.len(), 24);
        for (name, expected) in &case.torque {
            let id = JointId::from_name(name).unwrap();
            largest = largest.max(expected.abs());
            assert!(
                (tau[id] - expected).abs() < 1e-9 * (1.0 + expected.abs()),
                "case {k} ({:?} support): {name} {} vs pinocchio {expected}",
                case.support,
                tau[id]
            );
        }
        let mut motor = tau;
        shared_hip_yaw_pitch(&mut motor);
        let shared = case.torque["LHipYawPitch"] + case.torque["RHipYawPitch"];
        assert!((motor[JointId::LHipYawPitch] - shared).abs() < 1e-9 * (1.0 + shared.abs()));
        assert_eq!(motor[JointId::RHipYawPitch], 0.0);
    }
    // the cases exercise torques well beyond the rounding scale
    assert!(largest > 5.0, "{largest}");
}

#[test]
fn zmp_matches_pinocchio() {
    let fixture = fixture();
    assert_eq!(fixture.gravity, GRAVITY);
    assert!(fixture.cases.len() >= 20);
    let model = RobotModel::nao_v6();
    let mut ws = ZmpWorkspace::new(&model);
    for (k, case) in fixture.cases.iter().enumerate() {
        let state = state_of(case);
        let r = zmp(&model, &mut ws, case.support, &state).unwrap();
        let scale = r.force.norm();
        let f = Vector3::from(case.force);
        let n = Vector3::from(case.moment);
        assert!(
            (r.force - f).norm() < 1e-9 * scale,
            "case {k}: force {} vs {f}",
            r.force
        );
        assert!(
            (r.moment - n).norm() < 1e-9 * scale,
            "case {k}: moment {} vs {n}",
            r.moment
        );
        assert!(
            (r.com - Vector3::from(case.com)).norm() < 1e-12,
            "case {k}: com"
        );
        match (r.zmp, case.zmp) {
            (Some(p), Some(e)) => {
                let tol =
                    1e-9 * (1.0 + p.norm()) * (model.total_mass() * GRAVITY / r.force.z).max(1.0);
                assert!(
                    (p.x - e[0]).abs() < tol && (p.y - e[1]).abs() < tol,
                    "case {k}: zmp {p} vs {e:?}"
                );
            }
            (None, None) => {}
            (a, b) => panic!("case {k}: zmp {a:?} vs {b:?}"),
        }
    }
}
