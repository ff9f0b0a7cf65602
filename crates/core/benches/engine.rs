//! Benchmarks of the kick engine (paper Section 3): one motion cycle of each controller in the
//! middle of a kick, and one whole simulated kick.
#![allow(clippy::panic, missing_docs, clippy::unwrap_used)]

use criterion::{BatchSize, Criterion, black_box, criterion_group, criterion_main};
use kick_core::KickRequest;
use kick_core::engine::{ControllerKind, KickEngine, KickParams, Phase};
use kick_core::estimation::SensorReading;
use kick_core::robot::RobotModel;
use kick_core::sim::simulate;
use nalgebra::Vector3;

/// An engine stepped with perfect readings until the ball-contact phase, and the next reading.
fn mid_kick(model: &RobotModel, controller: ControllerKind) -> (KickEngine, SensorReading) {
    let params = KickParams {
        controller,
        ..KickParams::default()
    };
    let mut engine = KickEngine::new(model, &params, &KickRequest::default()).unwrap();
    let mut q = engine.stand().q;
    loop {
        let out = engine
            .step(&SensorReading {
                q,
                gyro: Vector3::zeros(),
                ..Default::default()
            })
            .unwrap();
        q = out.q_cmd;
        if out.phase == Phase::BallContact {
            break;
        }
    }
    (
        engine,
        SensorReading {
            q,
            gyro: Vector3::new(0.01, -0.02, 0.0),
            ..Default::default()
        },
    )
}

fn bench_engine(c: &mut Criterion) {
    let model = RobotModel::nao_v6();
    for (name, controller) in [
        ("preview", ControllerKind::Preview),
        ("lqr", ControllerKind::Lqr),
    ] {
        let (engine, reading) = mid_kick(&model, controller);
        c.bench_function(&format!("cycle/{name}"), |b| {
            b.iter_batched(
                || engine.clone(),
                |mut e| e.step(black_box(&reading)).unwrap(),
                BatchSize::SmallInput,
            );
        });
    }
    for (name, controller) in [
        ("preview", ControllerKind::Preview),
        ("lqr", ControllerKind::Lqr),
    ] {
        let params = KickParams {
            controller,
            ..KickParams::default()
        };
        let request = KickRequest::default();
        // Construction alone: plan, stand posture, controller design and (preview) rehearsal.
        c.bench_function(&format!("new/{name}"), |b| {
            b.iter(|| KickEngine::new(black_box(&model), &params, &request).unwrap());
        });
        c.bench_function(&format!("kick/{name}"), |b| {
            b.iter(|| simulate(black_box(&model), &params, &request, 1).unwrap());
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30);
    targets = bench_engine
}
criterion_main!(benches);
