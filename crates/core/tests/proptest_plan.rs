//! Property tests: the planner never panics and gives finite output or an error, for any f64.
#![allow(clippy::panic, missing_docs, clippy::unwrap_used)]

use kick_core::{Foot, KickRequest, PlannerParams, plan};
use nalgebra::Vector2;
use proptest::prelude::*;

/// Any f64, with the special values well represented.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -2.0..2.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::MIN_POSITIVE),
        1 => Just(1e300),
        2 => any::<f64>(),
    ]
}

fn foot() -> impl Strategy<Value = Foot> {
    prop_oneof![Just(Foot::Left), Just(Foot::Right)]
}

fn check(request: &KickRequest, params: &PlannerParams) {
    match plan(request, params) {
        Ok(p) => {
            assert!(p.speed.is_finite() && p.speed > 0.0 && p.speed <= request.speed);
            assert!(p.max_distance.is_finite() && p.max_distance <= p.reach_radius + 1e-12);
            assert!(p.contact_speed.is_finite() && p.contact_time.is_finite());
            // the free run's sign says whether the foot meets the ball before its segment
            let run = p.free_run();
            assert!(run.is_finite(), "{run}");
            assert!(run > -1e-9 || p.early_contact, "{run}");
            assert!(run <= 0.0 || !p.early_contact, "{run}");
            assert!(p.durations.iter().all(|d| d.is_finite() && *d > 0.0));
            assert!(
                p.spline
                    .de_boor_points()
                    .iter()
                    .all(|d| d.iter().all(|c| c.is_finite()))
            );
            for s in p.samples(0.05) {
                assert!(s.point.position.iter().all(|c| c.is_finite()));
                assert!(s.point.velocity.iter().all(|c| c.is_finite()));
                assert!(s.point.acceleration.iter().all(|c| c.is_finite()));
                assert!(s.reachable);
            }
            let _ = p.unreachable_intervals();
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn arbitrary_requests_never_panic(
        x in any_f64(), y in any_f64(), dir in any_f64(), t in any_f64(), v in any_f64(), f in foot()
    ) {
        let r = KickRequest { ball: Vector2::new(x, y), direction: dir, duration: t, speed: v, kick_foot: f };
        check(&r, &PlannerParams::default());
    }

    #[test]
    fn plausible_requests_never_panic(
        x in 0.1..0.3f64, y in -0.15..0.15f64, dir in -100.0..100.0f64,
        t in 0.3..2.0f64, v in 0.05..4.0f64, f in foot()
    ) {
        let r = KickRequest { ball: Vector2::new(x, y), direction: dir.to_radians(), duration: t, speed: v, kick_foot: f };
        check(&r, &PlannerParams::default());
        // With the strike-out pulled into reach (the adaptations' second pass).
        let pulled = PlannerParams { strike_out_into_reach: true, ..PlannerParams::default() };
        check(&r, &pulled);
        if let Ok(p) = plan(&r, &pulled) {
            prop_assert!(p.strike_out_pull.is_finite() && p.strike_out_pull >= 0.0);
            prop_assert!(!p.early_contact || p.strike_out_pull == 0.0);
        }
    }

    #[test]
    fn arbitrary_parameters_never_panic(
        radius in any_f64(), height in any_f64(), l1 in any_f64(), l2 in any_f64(),
        reach in any_f64(), circle in any_f64(), margin in any_f64(), vmin in any_f64(),
        hx in any_f64(), hz in any_f64(), pull in any::<bool>(),
    ) {
        let mut p = PlannerParams {
            ball_radius: radius,
            kick_height: height,
            lambda_before: l1,
            lambda_after: l2,
            reach_radius: reach,
            circle_radius: circle,
            support_leg_margin: margin,
            min_speed: vmin,
            strike_out_into_reach: pull,
            ..PlannerParams::default()
        };
        p.hip.x = hx;
        p.hip.z = hz;
        check(&KickRequest::default(), &p);
    }

    #[test]
    fn plausible_parameters_never_panic(
        radius in 0.02..0.1f64, height in 0.005..0.1f64, l in 0.01..0.2f64,
        reach in 0.1..0.3f64, circle in 0.02..0.3f64, dir in -90.0..90.0f64, v in 0.1..3.0f64
    ) {
        let mut p = PlannerParams::default().with_ball_radius(radius);
        p.kick_height = height;
        p.lambda_before = l;
        p.lambda_after = l;
        p.reach_radius = reach;
        p.circle_radius = circle;
        let r = KickRequest { direction: dir.to_radians(), speed: v, ..KickRequest::default() };
        check(&r, &p);
    }
}
