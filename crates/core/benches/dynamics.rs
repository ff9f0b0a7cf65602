//! Benchmarks of the inverse-dynamics ZMP (paper Section 3.1): alone and with all derivatives;
//! and the joint torques of the same pass.
#![allow(clippy::panic, missing_docs, clippy::unwrap_used)]

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use kick_core::Foot;
use kick_core::dynamics::{
    JointState, ZmpDerivatives, ZmpWorkspace, joint_torques, zmp, zmp_with_derivatives,
};
use kick_core::robot::{JointId, Joints, RobotModel, StandParams, stand_posture};

fn bench_dynamics(c: &mut Criterion) {
    let model = RobotModel::nao_v6();
    let stand = stand_posture(&model, &StandParams::default()).unwrap();
    let mut state = JointState::at_rest(stand.q);
    for (k, j) in JointId::ALL.into_iter().enumerate() {
        let x = (k as f64 * 0.37).sin();
        state.qd[j] = 0.8 * x;
        state.qdd[j] = 5.0 * (k as f64 * 0.91).cos();
    }
    state.qd.couple_hip_yaw_pitch();
    state.qdd.couple_hip_yaw_pitch();
    let mut ws = ZmpWorkspace::new(&model);
    let mut d = ZmpDerivatives::default();
    c.bench_function("zmp/alone", |b| {
        b.iter(|| zmp(black_box(&model), &mut ws, Foot::Left, black_box(&state)));
    });
    let mut tau = Joints::ZERO;
    c.bench_function("zmp/joint_torques", |b| {
        b.iter(|| {
            joint_torques(
                black_box(&model),
                &mut ws,
                Foot::Left,
                black_box(&state),
                &mut tau,
            )
        });
    });
    c.bench_function("zmp/with_all_derivatives", |b| {
        b.iter(|| {
            zmp_with_derivatives(
                black_box(&model),
                &mut ws,
                Foot::Left,
                black_box(&state),
                &mut d,
            )
        });
    });
}

criterion_group!(benches, bench_dynamics);
criterion_main!(benches);
