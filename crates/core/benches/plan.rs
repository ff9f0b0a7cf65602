//! Benchmarks of the kick-foot trajectory planner (paper Section 2).
#![allow(clippy::panic, missing_docs, clippy::unwrap_used)]

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use kick_core::{KickRequest, PlannerParams, plan};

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

criterion_group!(benches, bench_plan);
criterion_main!(benches);
