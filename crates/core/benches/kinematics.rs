//! Benchmarks of the NAO kinematics: forward kinematics of all links + COM, and one leg's IK.
#![allow(clippy::panic, missing_docs, clippy::unwrap_used)]

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use kick_core::Foot;
use kick_core::robot::{
    IkMode, KinematicsData, RobotModel, StandParams, forward_kinematics, leg_ik, legs_ik,
    stand_posture,
};

fn bench_kinematics(c: &mut Criterion) {
    let model = RobotModel::nao_v6();
    let stand = stand_posture(&model, &StandParams::default()).unwrap();
    let mut data = KinematicsData::new();
    c.bench_function("fk/all_links_and_com", |b| {
        b.iter(|| forward_kinematics(black_box(&model), black_box(&stand.q), &mut data));
    });
    forward_kinematics(&model, &stand.q, &mut data);
    let left = data.torso_from_link[RobotModel::ankle_link(Foot::Left)];
    let right = data.torso_from_link[RobotModel::ankle_link(Foot::Right)];
    c.bench_function("ik/one_leg", |b| {
        b.iter(|| {
            leg_ik(
                black_box(&model),
                Foot::Left,
                black_box(&left),
                IkMode::Strict,
            )
        });
    });
    c.bench_function("ik/both_legs", |b| {
        b.iter(|| {
            legs_ik(
                black_box(&model),
                black_box(&left),
                black_box(&right),
                Foot::Left,
                IkMode::Strict,
            )
        });
    });
}

criterion_group!(benches, bench_kinematics);
criterion_main!(benches);
