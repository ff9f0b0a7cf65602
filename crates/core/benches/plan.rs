//! Benchmarks of the kick-foot trajectory planner (paper Section 2).
#![allow(clippy::panic, missing_docs, clippy::unwrap_used)]

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use kick_core::engine::{KickParams, PlanProgress, PlanSearch, plan_kick};
use kick_core::robot::RobotModel;
use kick_core::{KickRequest, PlannerParams, plan};
use nalgebra::Vector2;

fn bench_plan(c: &mut Criterion) {
    let params = PlannerParams::default();
    let feasible = KickRequest::default();
    assert!(!plan(&feasible, &params).unwrap().speed_reduced);
    c.bench_function("plan/feasible", |b| {
        b.iter(|| plan(black_box(&feasible), black_box(&params)));
    });
    let fast = KickRequest {
        speed: 3.0,
        ..feasible
    };
    assert!(plan(&fast, &params).unwrap().speed_reduced);
    c.bench_function("plan/speed_reduction", |b| {
        b.iter(|| plan(black_box(&fast), black_box(&params)));
    });
}

/// The plan the engine executes (`plan_kick`): the planner, the kick-leg and foot-clearance
/// checks and, when the request cannot be executed as given, the search for the nearest kick
/// that can (what the app runs for every edit).
fn bench_plan_kick(c: &mut Criterion) {
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    let feasible = KickRequest::default();
    c.bench_function("plan_kick/as_requested", |b| {
        b.iter(|| plan_kick(&model, black_box(&params), black_box(&feasible)));
    });
    // A ball 35 mm further ahead and 55 mm further in, as in a drag of the ball in the app: the
    // robot leans forward and the kick plane is raised.
    let adapted = KickRequest {
        ball: Vector2::new(0.205, -0.045),
        ..feasible
    };
    assert!(
        plan_kick(&model, &params, &adapted)
            .unwrap()
            .adaptations
            .iter()
            .any(kick_core::engine::Adaptation::changes_request)
    );
    c.bench_function("plan_kick/adapted", |b| {
        b.iter(|| plan_kick(&model, black_box(&params), black_box(&adapted)));
    });
    // The paper's 50° kick with the torso upright (the default roll executes it).
    let upright = KickParams {
        torso_roll: 0.0,
        ..params
    };
    let refused = KickRequest {
        direction: 50f64.to_radians(),
        duration: 0.9,
        ..feasible
    };
    assert!(plan_kick(&model, &upright, &refused).is_err());
    c.bench_function("plan_kick/refused_after_search", |b| {
        b.iter(|| plan_kick(&model, black_box(&upright), black_box(&refused)));
    });
    // What the app's frame pays for that refused request before the search goes on in the
    // frame's share: the request as given (two attempts), the search set up.
    assert!(matches!(
        PlanSearch::start(&model, &upright, &refused),
        PlanProgress::Pending(_)
    ));
    c.bench_function("plan_kick/refused_as_requested", |b| {
        b.iter(|| PlanSearch::start(&model, black_box(&upright), black_box(&refused)));
    });
    // A kick too short for the servos (T 0.4 s, its kick leg at 1.7 × its velocity limit away
    // from the ball): executable as given, then stretched twice (the whole search, and what the
    // app's frame pays before the longer durations are tried in the frame's share).
    let too_fast = KickRequest {
        ball: Vector2::new(0.17, -0.08),
        direction: 30f64.to_radians(),
        duration: 0.4,
        ..feasible
    };
    assert!(
        plan_kick(&model, &params, &too_fast)
            .unwrap()
            .adaptations
            .iter()
            .any(|a| matches!(a, kick_core::engine::Adaptation::DurationStretched { .. }))
    );
    c.bench_function("plan_kick/stretched", |b| {
        b.iter(|| plan_kick(&model, black_box(&params), black_box(&too_fast)));
    });
    c.bench_function("plan_kick/stretched_as_requested", |b| {
        b.iter(|| PlanSearch::start(&model, black_box(&params), black_box(&too_fast)));
    });
    // An outward kick whose foot swings in beside the support foot at once: the raise cannot
    // lift it there in time at T 0.9 s; found among the candidates at a longer T.
    let raise = KickRequest {
        direction: (-45f64).to_radians(),
        duration: 0.9,
        ..feasible
    };
    assert!(
        plan_kick(&model, &params, &raise)
            .unwrap()
            .adaptations
            .iter()
            .any(|a| matches!(
                a,
                kick_core::engine::Adaptation::DurationStretchedForRaise { .. }
            ))
    );
    c.bench_function("plan_kick/stretched_for_raise", |b| {
        b.iter(|| plan_kick(&model, black_box(&params), black_box(&raise)));
    });
}

criterion_group!(benches, bench_plan, bench_plan_kick);
criterion_main!(benches);
