use super::*;
use crate::bspline::KickSpline;
use crate::robot::RobotModel;

fn request(x: f64, y: f64, deg: f64, duration: f64, speed: f64, foot: Foot) -> KickRequest {
    KickRequest {
        ball: Vector2::new(x, y),
        direction: deg.to_radians(),
        duration,
        speed,
        kick_foot: foot,
    }
}

fn default_plan() -> KickPlan {
    plan(&KickRequest::default(), &PlannerParams::default()).unwrap()
}

#[test]
fn default_request_is_feasible_without_reduction() {
    let p = default_plan();
    assert!(!p.speed_reduced, "{p:#?}");
    assert_eq!(p.speed, 1.0);
    assert!(p.max_distance <= p.reach_radius);
}

#[test]
fn the_free_run_before_the_ball_is_lambda_before_less_the_radius_for_straight_kicks() {
    // r₂ = b − λ₁·d and the contour point facing d is at the ball's centre at b: a straight
    // kick's foot first touches the ball λ₁ − r_ball after r₂ (the segment r₂ → r₃ of the C²
    // spline bulges a little off the straight line, so within 1 mm).
    let params = PlannerParams::default();
    let expected = params.lambda_before - params.ball_radius;
    for foot in [Foot::Left, Foot::Right] {
        for (duration, speed) in [(1.2, 1.0), (0.9, 1.0), (0.9, 0.6), (1.5, 0.8)] {
            let r = request(0.17, 0.1 * foot.lateral_sign(), 0.0, duration, speed, foot);
            let p = plan(&r, &params).unwrap();
            let run = p.free_run();
            assert!(
                (run - expected).abs() < 1e-3,
                "{foot:?} T {duration}: {run} m"
            );
            assert!(!p.early_contact);
        }
    }
    // a longer λ₁ lengthens it by as much
    let longer = PlannerParams {
        lambda_before: params.lambda_before + 0.01,
        ..params
    };
    let p = plan(&KickRequest::default(), &longer).unwrap();
    assert!(
        (p.free_run() - expected - 0.01).abs() < 1e-3,
        "{}",
        p.free_run()
    );
}

#[test]
fn spline_passes_through_reference_points_at_knots() {
    for foot in [Foot::Left, Foot::Right] {
        for deg in [-40.0, 0.0, 30.0, 60.0] {
            let r = request(0.17, 0.05 * foot.lateral_sign(), deg, 0.9, 0.8, foot);
            let Ok(p) = plan(&r, &PlannerParams::default()) else {
                continue;
            };
            let u = p.spline.breakpoints();
            for (i, ri) in p.reference_points.iter().enumerate() {
                let e = (p.spline.evaluate(u[i]).position - ri).norm();
                assert!(e < 1e-12, "r{i}: {e}");
            }
            assert!(p.spline.evaluate(0.0).velocity.norm() < 1e-12);
            assert!(p.spline.evaluate(p.duration()).velocity.norm() < 1e-12);
        }
    }
}

#[test]
fn c2_continuity_at_interior_knots() {
    let p = default_plan();
    let u = p.spline.breakpoints();
    for k in 1..SEGMENTS {
        let l = p.spline.evaluate_in_segment(k - 1, u[k]);
        let r = p.spline.evaluate_in_segment(k, u[k]);
        let scale = l.acceleration.norm().max(1.0);
        assert!((l.position - r.position).norm() < 1e-12);
        assert!((l.velocity - r.velocity).norm() < 1e-10);
        assert!((l.acceleration - r.acceleration).norm() < 1e-9 * scale);
    }
}

#[test]
fn durations_follow_the_paper() {
    let params = PlannerParams::default();
    let p = default_plan();
    let d = p.durations;
    let r = &p.reference_points;
    let sum: f64 = d.iter().sum();
    assert!((sum - p.duration()).abs() < 1e-12, "{sum}");
    let v = p.speed;
    assert!((d[2] - (params.lambda_before + params.lambda_after) / v).abs() < 1e-15);
    // The paper's Δ₄ = 4‖r₅ − r₄‖/v (0.53 s here) is capped at a third of T (the original
    // engine's cap) ...
    let retract = 4.0 * (r[5] - r[4]).norm() / v;
    assert!(retract > p.duration() / 3.0, "{retract}");
    assert!((d[4] - p.duration() / 3.0).abs() < 1e-15, "{}", d[4]);
    // ... and is the paper's own without the cap.
    let paper = PlannerParams {
        retract_share_max: 1.0,
        ..PlannerParams::default()
    };
    let uncapped = plan(&KickRequest::default(), &paper).unwrap();
    let r_paper = &uncapped.reference_points;
    let d_paper = uncapped.durations[4];
    assert!((d_paper - 4.0 * (r_paper[5] - r_paper[4]).norm() / uncapped.speed).abs() < 1e-15);
    // centripetal: Δᵢ / √chordᵢ equal for i = 0, 1, 3
    let ratio = |i: usize| d[i] / (r[i + 1] - r[i]).norm().sqrt();
    assert!((ratio(0) - ratio(1)).abs() < 1e-12);
    assert!((ratio(0) - ratio(3)).abs() < 1e-12);
    let knots = p.spline.paper_knots();
    assert_eq!(knots[0], 0.0);
    assert_eq!(knots[2], 0.0);
    assert_eq!(knots[7], p.duration());
    assert_eq!(knots[9], p.duration());
    for i in 1..=5 {
        assert!((knots[i + 2] - knots[i + 1] - d[i - 1]).abs() < 1e-15);
    }
}

#[test]
fn strike_and_swing_points_on_circle_unless_a_rule_applies() {
    let params = PlannerParams {
        strike_out_max: 0.5,
        follow_through_max: 0.5,
        follow_through_min: 0.0001,
        strike_out_min: 0.0,
        ..PlannerParams::default()
    };
    let d = Unit::new_normalize(Vector2::new(1.0, 0.0));
    let b = Vector2::new(0.05, -0.05);
    let (s1, c1, s2, c2) = strike_and_swing_points(&b, &d, &params);
    assert_eq!(c1, PointConstruction::default());
    assert_eq!(c2, PointConstruction::default());
    assert!(((s1 - params.circle_centre).norm() - params.circle_radius).abs() < 1e-12);
    assert!(((s2 - params.circle_centre).norm() - params.circle_radius).abs() < 1e-12);
    // both on the kick line, s1 behind and s2 ahead of b
    assert!((s1 - b).perp(&d).abs() < 1e-15 && (s1 - b).dot(&d) < 0.0);
    assert!((s2 - b).perp(&d).abs() < 1e-15 && (s2 - b).dot(&d) > 0.0);
}

#[test]
fn line_missing_the_circle_uses_the_documented_fallback() {
    let params = PlannerParams::default();
    let d = Unit::new_normalize(Vector2::new(1.0, 0.0));
    // line y = 0.3, far outside the circle around (0.02, −0.05)
    let b = Vector2::new(0.05, 0.3);
    let (s1, c1, s2, c2) = strike_and_swing_points(&b, &d, &params);
    assert!(c1.line_missed_circle && c2.line_missed_circle);
    // closest approach τ0 = −0.03, clamped to the limits
    assert!(((b - s1).norm() - (params.lambda_before + params.strike_out_min)).abs() < 1e-12);
    assert!(((s2 - b).norm() - (params.lambda_after + params.follow_through_min)).abs() < 1e-12);
}

#[test]
fn swing_out_is_pulled_back_from_the_support_leg() {
    let params = PlannerParams::default();
    // 70° inwards (towards +y, the support side of a right kick)
    let d = Unit::new_normalize(Vector2::new(
        20f64.to_radians().sin(),
        70f64.to_radians().sin(),
    ));
    let b = Vector2::new(0.09, -0.06);
    let (_, _, s2, c2) = strike_and_swing_points(&b, &d, &params);
    assert!(c2.pulled_back, "{c2:?}");
    let limit = params.support_leg_y - params.support_leg_margin;
    assert!(s2.y <= limit + 1e-12 || c2.within_margin);
    if !c2.within_margin {
        assert!((s2.y - limit).abs() < 1e-12);
    }
}

#[test]
fn contact_tangent_is_orthogonal_to_direction() {
    for deg in [-80.0, -45.0, 0.0, 25.0, 50.0, 80.0] {
        for foot in [Foot::Left, Foot::Right] {
            let r = request(0.17, 0.05 * foot.lateral_sign(), deg, 0.9, 1.0, foot);
            if let Ok(p) = plan(&r, &PlannerParams::default()) {
                let t = p.contact.tangent.normalize();
                assert!(t.dot(&p.direction).abs() < 1e-9, "{deg} {foot}");
                // b + C_foot(s_bc) = p_ball
                let c = p.ball_contact_origin.xy() + p.contact.point;
                assert!((c - r.ball).norm() < 1e-15);
            }
        }
    }
}

#[test]
fn left_and_right_kicks_mirror_exactly() {
    let params = PlannerParams::default();
    for deg in [-30.0, 0.0, 20.0, 45.0] {
        let right = request(0.17, -0.05, deg, 0.9, 1.2, Foot::Right);
        let left = right.mirrored();
        let (Ok(pr), Ok(pl)) = (plan(&right, &params), plan(&left, &params)) else {
            panic!("both feasible or both not at {deg}");
        };
        assert_eq!(pr.speed, pl.speed);
        assert_eq!(pr.durations, pl.durations);
        for (a, b) in pr.reference_points.iter().zip(&pl.reference_points) {
            assert_eq!(a.x, b.x);
            assert_eq!(a.y, -b.y);
            assert_eq!(a.z, b.z);
        }
        for k in 0..=45 {
            let t = 0.02 * f64::from(k);
            let a = pr.evaluate(t).position;
            let b = pl.evaluate(t).position;
            assert_eq!((a.x, -a.y, a.z), (b.x, b.y, b.z));
        }
        assert_eq!(pr.contact.point.y, -pl.contact.point.y);
    }
}

#[test]
fn reported_max_distance_matches_dense_sampling() {
    let cases = [
        (0.17, -0.05, 10.0, 0.9, 1.0, Foot::Right),
        (0.17, -0.05, 10.0, 1.2, 2.5, Foot::Right),
        (0.17, -0.05, 10.0, 0.75, 1.3, Foot::Right),
        (0.17, -0.05, 10.0, 1.2, 0.8, Foot::Right),
        (0.15, -0.12, -80.0, 1.8, 1.0, Foot::Right),
        (0.16, 0.0, 60.0, 1.2, 1.2, Foot::Right),
        (0.19, 0.07, -30.0, 1.2, 1.5, Foot::Left),
        (0.14, 0.1, 85.0, 1.5, 0.6, Foot::Left),
    ];
    let mut checked = 0;
    for (x, y, deg, duration, speed, foot) in cases {
        let r = request(x, y, deg, duration, speed, foot);
        let Ok(p) = plan(&r, &PlannerParams::default()) else {
            continue;
        };
        checked += 1;
        let n = 100_000;
        let mut dense: f64 = 0.0;
        for k in 0..=n {
            let t = p.duration() * f64::from(k) / f64::from(n);
            dense = dense.max(p.distance_from_hip(t));
        }
        assert!(
            p.max_distance >= dense - 1e-12,
            "{} < {dense}",
            p.max_distance
        );
        assert!(
            p.max_distance - dense < 1e-9,
            "{} vs {dense}",
            p.max_distance
        );
        assert!((p.distance_from_hip(p.max_distance_time) - p.max_distance).abs() < 1e-12);
    }
    assert!(checked >= 6, "only {checked} of the cases planned");
}

#[test]
fn speed_reduction_is_feasible_and_maximal() {
    let params = PlannerParams::default();
    let r = request(0.17, -0.05, 0.0, 1.2, 2.5, Foot::Right);
    let p = plan(&r, &params).unwrap();
    assert!(p.speed_reduced);
    assert!(p.speed < 2.5 && p.speed > params.min_speed);
    assert!(p.max_distance <= p.reach_radius);
    // the request at v′ is feasible without reduction, at v′(1 + 1e-3) it needs a reduction
    let at = |v: f64| plan(&KickRequest { speed: v, ..r }, &params).unwrap();
    let same = at(p.speed);
    assert!(!same.speed_reduced);
    let faster = at(p.speed * (1.0 + 1e-3));
    assert!(faster.speed_reduced);
    // unreachable parts exist at the requested speed, none after the reduction
    assert!(p.unreachable_intervals().is_empty());
}

#[test]
fn unreachable_intervals_bound_the_far_parts() {
    // a reach radius so small that the plan is infeasible at v: build the unreduced plan directly
    let params = PlannerParams::default();
    let r = request(0.17, -0.05, 0.0, 1.2, 2.5, Foot::Right);
    let d = Unit::new_normalize(r.direction_vector());
    let (_, b) = contact_point(&params.contour, &r.ball, &d).unwrap();
    let (s1, _, s2, _) = strike_and_swing_points(&b, &d, &params);
    let points = reference_points(&b, &d, &s1, &s2, &params);
    let durations = segment_durations(&points, r.duration, r.speed, &params).unwrap();
    let spline = KickSpline::interpolate(&breakpoints(&durations, r.duration), &points).unwrap();
    let mut p = default_plan();
    p.spline = spline;
    let intervals = p.unreachable_intervals();
    assert!(!intervals.is_empty());
    for (a, b) in &intervals {
        assert!(b > a);
        assert!((p.distance_from_hip(*a) - p.reach_radius).abs() < 1e-9);
        assert!(p.distance_from_hip(0.5 * (a + b)) > p.reach_radius);
    }
    let samples: Vec<_> = p.samples(0.001).collect();
    for s in &samples {
        let inside = intervals
            .iter()
            .any(|(a, b)| s.t > *a + 1e-9 && s.t < *b - 1e-9);
        if inside {
            assert!(!s.reachable, "t = {}", s.t);
        }
    }
}

#[test]
fn samples_include_both_ends() {
    let p = plan(
        &KickRequest {
            duration: 0.9,
            ..KickRequest::default()
        },
        &PlannerParams::default(),
    )
    .unwrap();
    let s: Vec<_> = p.samples(0.01).collect();
    assert_eq!(s.first().unwrap().t, 0.0);
    assert_eq!(s.last().unwrap().t, 0.9);
    assert_eq!(s.len(), 91);
    let s: Vec<_> = p.samples(0.4).collect();
    assert_eq!(
        s.iter().map(|x| x.t).collect::<Vec<_>>(),
        vec![0.0, 0.4, 0.8, 0.9]
    );
}

#[test]
fn contact_instant_and_speed_are_consistent() {
    let p = default_plan();
    // contact happens inside the contact segment r2 → r3, just after r2 (λ₁ exceeds r_ball by 5 mm)
    let u = p.spline.breakpoints();
    assert!(p.contact_time > u[2] && p.contact_time < u[3], "{p:#?}");
    assert!(!p.early_contact);
    assert!((p.contact_speed - p.evaluate(p.contact_time).velocity.norm()).abs() < 1e-15);
    // the spline is not arc-length parameterised: the speed at contact is only roughly v
    assert!(p.contact_speed > 0.5 * p.speed && p.contact_speed < 2.0 * p.speed);
    // at the contact instant the contour just touches the ball, and not before
    let params = PlannerParams::default();
    let curve = params.contour.for_foot(Foot::Right);
    let clearance = |t: f64| {
        let origin = p.evaluate(t).position.xy();
        contour_clearance(&curve, 1.0, &origin, &p.request.ball, params.ball_radius)
    };
    assert!(
        clearance(p.contact_time).abs() < 1e-8,
        "{}",
        clearance(p.contact_time)
    );
    for k in 0..1000 {
        let t = p.contact_time * f64::from(k) / 1000.0;
        assert!(clearance(t) > 0.0, "touch at {t}");
    }
}

#[test]
fn errors_name_the_problem() {
    let params = PlannerParams::default();
    let base = KickRequest::default();
    let e = plan(
        &KickRequest {
            duration: f64::NAN,
            ..base
        },
        &params,
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            PlanError::InvalidRequest {
                field: "duration",
                ..
            }
        ),
        "{e}"
    );
    let e = plan(
        &KickRequest {
            speed: -1.0,
            ..base
        },
        &params,
    )
    .unwrap_err();
    assert!(e.to_string().contains("speed = -1"), "{e}");
    let e = plan(
        &KickRequest {
            duration: 0.16,
            ..base
        },
        &params,
    )
    .unwrap_err();
    assert!(matches!(e, PlanError::DurationTooShort { .. }), "{e}");
    // Δ₂ = 0.11 s at 1 m/s and Δ₄ capped at T/3: T must exceed 0.11 / (2/3) = 0.165 s.
    assert!(e.to_string().contains("use T > 0.165 s"), "{e}");
    let e = plan(
        &KickRequest {
            ball: Vector2::new(0.45, -0.06),
            ..base
        },
        &params,
    )
    .unwrap_err();
    assert!(matches!(e, PlanError::BallOutOfReach { .. }), "{e}");
    let e = plan(
        &KickRequest {
            direction: 150f64.to_radians(),
            ..base
        },
        &params,
    )
    .unwrap_err();
    assert!(matches!(e, PlanError::Contour(_)), "{e}");
    let e = KickRequest::with_direction_vector(base.ball, Vector2::zeros(), 0.9, 1.0, Foot::Right)
        .unwrap_err();
    assert!(matches!(e, PlanError::ZeroDirection { .. }));
    let bad = PlannerParams {
        reach_radius: f64::INFINITY,
        ..params
    };
    let e = plan(&base, &bad).unwrap_err();
    assert!(
        matches!(
            e,
            PlanError::InvalidParameter {
                name: "reach_radius",
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn no_feasible_speed_is_reported() {
    // a reach radius just above the reference points' distances but a very short duration
    let params = PlannerParams {
        min_speed: 2.3,
        ..PlannerParams::default()
    };
    let r = request(0.17, -0.05, 0.0, 1.2, 2.5, Foot::Right);
    let e = plan(&r, &params).unwrap_err();
    assert!(matches!(e, PlanError::NoFeasibleSpeed { .. }), "{e}");
    assert!(e.to_string().contains("minimum 2.3 m/s"), "{e}");
}

#[test]
fn default_plan_stays_above_ground() {
    let p = default_plan();
    assert!(p.min_height >= -1e-12, "{}", p.min_height);
    let dense = (0..=9000)
        .map(|k| p.evaluate(f64::from(k) * 1e-4).position.z)
        .fold(f64::INFINITY, f64::min);
    assert!((dense - p.min_height).abs() < 1e-9);
}

#[test]
fn defaults_come_from_the_model() {
    let model = RobotModel::nao_v6();
    let from_model = PlannerParams::for_model(&model).unwrap();
    assert_eq!(PlannerParams::default(), from_model);
    assert!((from_model.reach_radius - 0.95 * (0.1 + 0.1029)).abs() < 1e-15);
    assert!((from_model.start - Vector3::new(0.0, -0.1, 0.0)).norm() < 1e-12);
    // the kick hip during the lean: about 0.2 m up, pulled towards the support foot
    let hip = from_model.hip;
    assert!(hip.z > 0.18 && hip.z < 0.24, "{hip}");
    assert!(hip.y > -0.08 && hip.y < -0.03, "{hip}");
    assert_ne!(from_model, PlannerParams::from_constants());
}

#[test]
fn a_left_kick_refusal_names_the_left_kick_ball_and_direction() {
    let params = PlannerParams::default();
    let r = KickRequest {
        ball: Vector2::new(0.17, 0.1),
        direction: (-80f64).to_radians(),
        duration: 0.9,
        speed: 1.0,
        kick_foot: Foot::Left,
    };
    let e = plan(&r, &params).unwrap_err();
    assert!(e.to_string().contains("(0.17, 0.1)"), "{e}");
    let r = KickRequest {
        direction: (-120f64).to_radians(),
        ..r
    };
    let e = plan(&r, &params).unwrap_err();
    assert!(e.to_string().contains("-120.0°"), "{e}");
}

#[test]
fn edited_points_move_by_their_offsets_and_mirror_with_the_kick() {
    let base = default_plan();
    let params = PlannerParams {
        strike_out_offset: Vector2::new(-0.01, 0.012),
        swing_out_offset: Vector2::new(-0.008, -0.006),
        end_offset: Vector3::new(0.01, 0.005, 0.004),
        ..PlannerParams::default()
    };
    let edited = plan(&KickRequest::default(), &params).unwrap();
    let moved = |i: usize| edited.reference_points[i] - base.reference_points[i];
    assert!((moved(1) - Vector3::new(-0.01, 0.012, 0.0)).norm() < 1e-15);
    assert!((moved(4) - Vector3::new(-0.008, -0.006, 0.0)).norm() < 1e-15);
    assert!((moved(5) - params.end_offset).norm() < 1e-15);
    for i in [0, 2, 3] {
        assert_eq!(moved(i), Vector3::zeros(), "r{i} is not edited");
    }
    assert!(edited.strike_out.edited && edited.swing_out.edited);
    assert!(!base.strike_out.edited && !base.swing_out.edited);
    // The spline still passes through every reference point at its knot.
    let u = edited.spline.breakpoints();
    for (i, r) in edited.reference_points.iter().enumerate() {
        assert!((edited.spline.evaluate(u[i]).position - r).norm() < 1e-12);
    }
    // The offsets are canonical (right-foot kick), like every planner parameter: the left kick
    // of the mirrored request is the exact mirror image.
    let right = request(0.17, -0.1, 20.0, 1.2, 1.0, Foot::Right);
    let left = request(0.17, 0.1, -20.0, 1.2, 1.0, Foot::Left);
    let (pr, pl) = (
        plan(&right, &params).unwrap(),
        plan(&left, &params).unwrap(),
    );
    for (a, b) in pr.reference_points.iter().zip(&pl.reference_points) {
        assert!(
            (a.x - b.x).abs() < 1e-12 && (a.y + b.y).abs() < 1e-12 && (a.z - b.z).abs() < 1e-12
        );
    }
}

#[test]
fn edited_points_are_still_checked_and_refused_with_their_range() {
    // Pulled out of the reach sphere: refused as that reference point.
    let far = PlannerParams {
        strike_out_offset: Vector2::new(-0.15, -0.05),
        ..PlannerParams::default()
    };
    let e = plan(&KickRequest::default(), &far).unwrap_err();
    assert!(
        matches!(e, PlanError::ReferencePointOutOfReach { index: 1, .. }),
        "{e}"
    );
    for (params, name) in [
        (
            PlannerParams {
                swing_out_offset: Vector2::new(f64::NAN, 0.0),
                ..PlannerParams::default()
            },
            "swing_out_offset.x",
        ),
        (
            PlannerParams {
                strike_out_offset: Vector2::new(0.0, 0.3),
                ..PlannerParams::default()
            },
            "strike_out_offset.y",
        ),
        (
            PlannerParams {
                end_offset: Vector3::new(0.0, 0.0, -0.02),
                ..PlannerParams::default()
            },
            "end_offset.z",
        ),
    ] {
        let e = plan(&KickRequest::default(), &params).unwrap_err();
        assert!(
            matches!(e, PlanError::InvalidParameter { name: n, .. } if n == name),
            "{e}"
        );
        assert!(e.to_string().contains(name), "{e}");
    }
}

#[test]
fn a_point_beyond_the_reach_is_pulled_horizontally_to_the_margin_inside_it() {
    let centre = Vector3::new(0.013, -0.045, 0.177);
    let reach = 0.1928;
    let h = 0.0401;
    // Beyond: moved along the horizontal ray from the centre, to d_max − margin, height kept.
    let s = Vector2::new(0.0273, -0.1868);
    let pulled = pull_into_reach(&s, h, &centre, reach).unwrap();
    let p = Vector3::new(pulled.x, pulled.y, h);
    assert!(((p - centre).norm() - (reach - REACH_PULL_MARGIN)).abs() < 1e-12);
    let (ray, moved) = (s - centre.xy(), pulled - centre.xy());
    assert!(
        (ray.x * moved.y - ray.y * moved.x).abs() < 1e-15,
        "not on the ray"
    );
    assert!(ray.dot(&moved) > 0.0 && moved.norm() < ray.norm());
    // Within d_max − margin already: left alone; where no point at the kick height can be
    // within reach, or straight below the centre: nothing to pull.
    let inside = centre.xy() + (s - centre.xy()) * 0.5;
    assert_eq!(pull_into_reach(&inside, h, &centre, reach), None);
    assert_eq!(pull_into_reach(&s, centre.z - reach, &centre, reach), None);
    assert_eq!(pull_into_reach(&centre.xy(), h, &centre, 0.1), None);
}

#[test]
fn the_strike_out_of_the_paper_50_degree_kick_is_pulled_into_reach_where_allowed() {
    // The paper's 50° kick at the ball in front of the right foot: on the strike-out circle r₁
    // lies 0.1975 m from the kick hip, beyond the reach 0.1928 m — refused by the construction
    // of Fig. 1b (the default).
    let r = request(0.17, -0.10, 50.0, 0.9, 1.0, Foot::Right);
    let paper = PlannerParams::default();
    let Err(PlanError::ReferencePointOutOfReach {
        index: 1, distance, ..
    }) = plan(&r, &paper)
    else {
        panic!("{:?}", plan(&r, &paper));
    };
    let params = PlannerParams {
        strike_out_into_reach: true,
        ..paper
    };
    let p = plan(&r, &params).unwrap();
    assert!(p.strike_out.pulled_into_reach && !p.swing_out.pulled_into_reach);
    let d1 = (p.reference_points[1] - p.reach_centre).norm();
    assert!(
        (d1 - (p.reach_radius - REACH_PULL_MARGIN)).abs() < 1e-12,
        "{d1}"
    );
    assert!(distance > p.reach_radius && p.strike_out_pull > 0.0);
    assert!(p.max_distance <= p.reach_radius * (1.0 + 1e-9));
    assert!(!p.early_contact);
    // Pulled horizontally: r₁ at the kick height, moved by strike_out_pull towards the hip.
    let unpulled = strike_and_swing_points(
        &p.ball_contact_origin.xy(),
        &Unit::new_normalize(p.direction),
        &params,
    )
    .0;
    let moved = p.reference_points[1].xy() - unpulled;
    assert!((moved.norm() - p.strike_out_pull).abs() < 1e-12);
    assert!(moved.dot(&(p.reach_centre.xy() - unpulled)) > 0.0);
    assert!((p.reference_points[1].z - params.kick_height).abs() < 1e-15);
    // The contact segment is the paper's: r₂ = b − λ₁d, r₃ = b + λ₂d.
    let b = p.ball_contact_origin;
    let d = Vector3::new(p.direction.x, p.direction.y, 0.0);
    assert!((p.reference_points[2] - (b - d * params.lambda_before)).norm() < 1e-12);
    assert!((p.reference_points[3] - (b + d * params.lambda_after)).norm() < 1e-12);
    // The left foot's mirror image is pulled alike.
    let left = plan(&r.mirrored(), &params).unwrap();
    assert!(left.strike_out.pulled_into_reach);
    assert!((left.reference_points[1].y + p.reference_points[1].y).abs() < 1e-12);
    // A point the user placed stays where it was put: refused there.
    let edited = PlannerParams {
        strike_out_offset: Vector2::new(0.0, -0.001),
        ..params
    };
    assert!(matches!(
        plan(&r, &edited),
        Err(PlanError::ReferencePointOutOfReach { index: 1, .. })
    ));
    // Kicks whose strike-out is within reach are constructed as without the rule.
    let default = plan(&KickRequest::default(), &params).unwrap();
    assert!(!default.strike_out.pulled_into_reach && default.strike_out_pull == 0.0);
    assert_eq!(default.reference_points, default_plan().reference_points);
}
