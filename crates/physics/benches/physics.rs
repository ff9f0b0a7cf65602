//! Speed of the physics plant: the default kick (preview controller, T 1.2 s, v 1 m/s) simulated
//! whole on the physics plant — settling, every 1 ms substep, the ball to rest — and one engine
//! cycle of standing (12 substeps).
#![allow(missing_docs, clippy::unwrap_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use kick_core::Foot;
use kick_core::engine::{KickParams, Phase};
use kick_core::robot::model::RobotModel;
use kick_core::robot::posture::{StandParams, stand_posture};
use kick_core::sim::Simulator;
use kick_core::sim::plant::Plant;
use kick_core::trajectory::KickRequest;
use kick_physics::PhysicsPlant;
use std::hint::black_box;

fn physics(c: &mut Criterion) {
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    let request = KickRequest::default();
    let mut group = c.benchmark_group("physics");
    group.sample_size(10);
    group.bench_function("default_kick", |b| {
        b.iter(|| {
            let plant = PhysicsPlant::new(&model, &params, &request, 1).unwrap();
            let sim = Simulator::with_plant(&model, &params, &request, plant)
                .unwrap()
                .run_to_end()
                .unwrap();
            black_box(sim.summary.physics)
        });
    });
    let stand = stand_posture(&model, &StandParams::default()).unwrap();
    let mut plant = PhysicsPlant::new(&model, &params, &request, 1).unwrap();
    plant.reset(&stand.q, Foot::Left);
    group.sample_size(50);
    group.bench_function("standing_cycle", |b| {
        b.iter(|| {
            plant.command(&stand.q);
            plant.advance(Phase::ShiftToSupport);
            black_box(plant.state().q);
        });
    });
    group.finish();
}

criterion_group!(benches, physics);
criterion_main!(benches);
