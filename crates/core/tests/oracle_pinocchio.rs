//! The inverse-dynamics ZMP against pinocchio (committed fixture, see
//! `scripts/fixtures/zmp_pinocchio.py`): ground wrench, ZMP and COM to 1e-9.
#![allow(missing_docs, clippy::panic, clippy::unwrap_used, clippy::float_cmp)]

use kick_core::Foot;
use kick_core::dynamics::{GRAVITY, JointState, ZmpWorkspace, zmp};
use kick_core::robot::{JointId, RobotModel};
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
}

#[test]
fn zmp_matches_pinocchio() {
    let fixture: Fixture =
        serde_json::from_str(include_str!("fixtures/zmp_pinocchio.json")).unwrap();
    assert_eq!(fixture.gravity, GRAVITY);
    assert!(fixture.cases.len() >= 20);
    let model = RobotModel::nao_v6();
    let mut ws = ZmpWorkspace::new(&model);
    for (k, case) in fixture.cases.iter().enumerate() {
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
