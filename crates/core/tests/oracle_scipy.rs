//! The kick spline against scipy's `make_interp_spline` (committed fixture, see
//! `scripts/fixtures/bspline_scipy.py`).
#![allow(
    clippy::panic,
    missing_docs,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::float_cmp
)]

use kick_core::bspline::KickSpline;
use nalgebra::Vector3;
use serde::Deserialize;

#[derive(Deserialize)]
struct Fixture {
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    name: String,
    breakpoints: [f64; 6],
    points: [[f64; 3]; 6],
    knots: [f64; 12],
    de_boor: [[f64; 3]; 8],
    t: Vec<f64>,
    position: Vec<[f64; 3]>,
    velocity: Vec<[f64; 3]>,
    acceleration: Vec<[f64; 3]>,
}

fn v(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

#[test]
fn spline_matches_scipy() {
    let text = include_str!("fixtures/bspline_scipy.json");
    let fixture: Fixture = serde_json::from_str(text).unwrap();
    assert!(fixture.cases.len() >= 5);
    for case in &fixture.cases {
        let points = case.points.map(v);
        let spline = KickSpline::interpolate(&case.breakpoints, &points).unwrap();
        assert_eq!(spline.knots(), &case.knots, "{}", case.name);
        let scale = points
            .iter()
            .map(nalgebra::Matrix::norm)
            .fold(1.0, f64::max);
        for (d, expected) in spline.de_boor_points().iter().zip(&case.de_boor) {
            assert!(
                (d - v(*expected)).norm() < 1e-11 * scale,
                "{}: {d} vs {expected:?}",
                case.name
            );
        }
        for (i, &t) in case.t.iter().enumerate() {
            let p = spline.evaluate(t);
            let f = spline.evaluate_fast(t);
            for (got, want, what, tol) in [
                (p.position, case.position[i], "position", 1e-12),
                (f.position, case.position[i], "position (power form)", 1e-12),
                (p.velocity, case.velocity[i], "velocity", 1e-10),
                (p.acceleration, case.acceleration[i], "acceleration", 1e-8),
            ] {
                let want = v(want);
                let err = (got - want).norm() / want.norm().max(1.0);
                assert!(
                    err < tol,
                    "{} {what} at t = {t}: {got} vs {want} ({err:e})",
                    case.name
                );
            }
        }
    }
}
