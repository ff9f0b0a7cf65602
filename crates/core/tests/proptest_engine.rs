//! Property tests: the kick engine and the simulation never panic, whatever the request and the
//! parameters; they give a finite result or an error. So do the joint torques, whatever the state.
#![allow(clippy::panic, missing_docs, clippy::unwrap_used)]

use kick_core::dynamics::{JointState, ZmpWorkspace, joint_torques, shared_hip_yaw_pitch};
use kick_core::engine::{ArmMode, ControllerKind, KickParams};
use kick_core::robot::joint::JOINT_COUNT;
use kick_core::robot::{Joints, RobotModel};
use kick_core::sim::simulate;
use kick_core::{Foot, KickRequest};
use nalgebra::Vector2;
use proptest::prelude::*;

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -1.0..1.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(0.0),
        1 => Just(1e9),
        1 => any::<f64>(),
    ]
}

fn check(params: &KickParams, request: &KickRequest) {
    let model = RobotModel::nao_v6();
    match simulate(&model, params, request, 3) {
        Ok(sim) => {
            assert!(!sim.samples.is_empty());
            for s in &sim.samples {
                assert!(s.t.is_finite() && s.q_cmd.is_finite() && s.q_true.is_finite());
                assert!(s.com.iter().all(|c| c.is_finite()));
            }
            assert!(sim.summary.min_margin.is_finite() || !sim.summary.balanced);
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn plausible_kicks_never_panic(
        x in 0.12..0.25f64, y in -0.15..0.15f64, deg in -100.0..100.0f64,
        t in 0.6..2.5f64, v in 0.2..3.0f64, left in any::<bool>(), lqr in any::<bool>(),
        counter in any::<bool>(), dt in prop_oneof![Just(0.010), Just(0.012)],
        torque_limit in prop_oneof![Just(None), (0.5..2.0f64).prop_map(Some)],
    ) {
        let mut params = KickParams {
            cycle_time: dt,
            max_torque_ratio: torque_limit,
            controller: if lqr { ControllerKind::Lqr } else { ControllerKind::Preview },
            ..KickParams::default()
        };
        if counter {
            params.arms.mode = ArmMode::CounterRotate;
        }
        let request = KickRequest {
            ball: Vector2::new(x, y),
            direction: deg.to_radians(),
            duration: t,
            speed: v,
            kick_foot: if left { Foot::Left } else { Foot::Right },
        };
        check(&params, &request);
    }

    #[test]
    fn arbitrary_parameters_never_panic(
        a in any_f64(), b in any_f64(), c in any_f64(), d in any_f64(), e in any_f64(),
        f in any_f64(), g in any_f64(), horizon in 0usize..300, delay in 0usize..30,
    ) {
        let mut params = KickParams {
            shift_duration: a.abs() * 2.0,
            settle_tolerance: b,
            ..KickParams::default()
        };
        params.plant.time_constant = c;
        params.preview.r_jerk = d.abs() * 1e-6;
        params.preview.horizon = horizon;
        params.lqr.horizon = horizon;
        params.stand.com_height = 0.26 + 0.05 * e;
        params.zmp_target_inward = f * 0.02;
        params.plant.gyro_noise = g.abs();
        params.plant.delay_cycles = delay;
        params.estimator.delay_cycles = delay;
        params.controller = if horizon % 2 == 0 { ControllerKind::Lqr } else { ControllerKind::Preview };
        if horizon % 3 == 0 {
            params.max_torque_ratio = Some(e * 3.0);
        }
        check(&params, &KickRequest::default());
    }

    #[test]
    fn joint_torques_are_finite_or_refused(
        q in proptest::collection::vec(any_f64(), JOINT_COUNT),
        qd in proptest::collection::vec(-20.0..20.0f64, JOINT_COUNT),
        qdd in proptest::collection::vec(-500.0..500.0f64, JOINT_COUNT),
        left in any::<bool>(),
    ) {
        let model = RobotModel::nao_v6();
        let mut ws = ZmpWorkspace::new(&model);
        let mut state = JointState::default();
        state.q.0.copy_from_slice(&q);
        state.qd.0.copy_from_slice(&qd);
        state.qdd.0.copy_from_slice(&qdd);
        for v in [&mut state.q, &mut state.qd, &mut state.qdd] {
            v.couple_hip_yaw_pitch();
        }
        let mut tau = Joints::ZERO;
        let support = if left { Foot::Left } else { Foot::Right };
        match joint_torques(&model, &mut ws, support, &state, &mut tau) {
            Ok(r) => {
                shared_hip_yaw_pitch(&mut tau);
                prop_assert!(state.q.is_finite());
                prop_assert!(tau.is_finite(), "{tau:?}");
                prop_assert!(r.force.iter().all(|f| f.is_finite()));
            }
            Err(e) => {
                prop_assert!(!state.q.is_finite());
                prop_assert!(!e.to_string().is_empty());
            }
        }
    }
}
