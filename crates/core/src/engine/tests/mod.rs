use super::*;
use crate::estimation::SensorReading;
use crate::sim::Simulator;
use crate::trajectory::PlanError;

mod arms;

/// The paper's 25° kicks (T 0.9 s, v 1 m/s, the ball 0.17 m ahead of the kick foot): right at
/// 25° and left at −25°, whose support hip works beyond its effort limit upright with the arms
/// down.
fn paper_sideways_kicks() -> [KickRequest; 2] {
    [
        (Foot::Right, Vector2::new(0.17, -0.10), 25.0_f64),
        (Foot::Left, Vector2::new(0.17, 0.10), -25.0),
    ]
    .map(|(kick_foot, ball, direction)| KickRequest {
        ball,
        direction: direction.to_radians(),
        duration: 0.9,
        kick_foot,
        ..KickRequest::default()
    })
}

/// The engine's defaults with the torso upright on one foot (the paper's,
/// [`KickParams::torso_roll`] 0): for the tests of the speed and torque mechanisms on the
/// default kick, which the default roll plans differently (rolled, its support hip works at
/// 0.76 × instead of 0.96 × and eq. 7 sets its speed).
fn upright() -> KickParams {
    KickParams {
        torso_roll: 0.0,
        ..KickParams::default()
    }
}
mod lqr_preview;
mod pull;
mod torso_roll;

#[test]
fn engine_starts_in_the_stand_posture() {
    let model = RobotModel::nao_v6();
    let e = KickEngine::new(&model, &KickParams::default(), &KickRequest::default()).unwrap();
    assert_eq!(e.phase(), Phase::ShiftToSupport);
    assert_eq!(e.support(), Foot::Left);
    assert!((e.stand().com.z - 0.26).abs() < 1e-9);
    // the planner geometry follows the stand posture
    assert!((e.plan().reference_points[0] - Vector3::new(0.0, -0.1, 0.0)).norm() < 1e-9);
}

#[test]
fn infeasible_kicks_and_parameters_are_refused_with_reasons() {
    let model = RobotModel::nao_v6();
    // a side kick far out on the kick side needs the ankle beyond its limit
    let r = KickRequest {
        ball: Vector2::new(0.17, -0.02),
        direction: (-50f64).to_radians(),
        ..KickRequest::default()
    };
    let e = KickEngine::new(&model, &KickParams::default(), &r).unwrap_err();
    assert!(matches!(e, EngineError::KickLegLimit { .. }), "{e}");
    assert!(e.to_string().contains("would need"), "{e}");
    let p = KickParams {
        cycle_time: f64::NAN,
        ..KickParams::default()
    };
    let e = KickEngine::new(&model, &p, &KickRequest::default()).unwrap_err();
    assert!(e.to_string().contains("cycle_time"), "{e}");
    let mut p = KickParams::default();
    p.lqr.horizon = 0;
    p.controller = ControllerKind::Lqr;
    let e = KickEngine::new(&model, &p, &KickRequest::default()).unwrap_err();
    assert!(e.to_string().contains("lqr.horizon"), "{e}");
    let mut p = KickParams::default();
    p.preview.r_jerk = -1.0;
    let e = KickEngine::new(&model, &p, &KickRequest::default()).unwrap_err();
    assert!(e.to_string().contains("r_jerk"), "{e}");
}

#[test]
fn non_finite_sensor_readings_are_errors() {
    let model = RobotModel::nao_v6();
    let mut e = KickEngine::new(&model, &KickParams::default(), &KickRequest::default()).unwrap();
    let mut reading = SensorReading {
        q: e.stand().q,
        gyro: Vector3::zeros(),
        ..Default::default()
    };
    assert!(e.step(&reading).is_ok());
    reading.q[JointId::LKneePitch] = f64::NAN;
    assert!(matches!(e.step(&reading), Err(EngineError::Dynamics(_))));
}

#[test]
fn phase_ending_early_keeps_the_preview_in_step() {
    // Feed perfect readings of the commanded posture: the shift phase ends on balance soon after
    // its ramp, and from then on the kick foot follows the spline on the kick clock.
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    let mut e = KickEngine::new(&model, &params, &KickRequest::default()).unwrap();
    let mut q = e.stand().q;
    let mut first_kick_cycle = None;
    for k in 0..400 {
        let out = e
            .step(&SensorReading {
                q,
                gyro: Vector3::zeros(),
                ..Default::default()
            })
            .unwrap();
        q = out.q_cmd;
        if out.phase == Phase::StrikeOut && first_kick_cycle.is_none() {
            first_kick_cycle = Some(k);
            // the foot target of the first kick cycle is the spline one cycle in
            let expected = e.plan().evaluate(params.cycle_time).position;
            assert!((out.kick_foot_target - expected).norm() < 1e-12);
        }
        if out.finished {
            break;
        }
    }
    assert!(e.finished());
    let log = e.phase_log();
    assert_eq!(log[0].phase, Phase::ShiftToSupport);
    assert!(log[0].duration < params.shift_duration + params.settle_timeout);
    assert!(first_kick_cycle.is_some());
}

#[test]
fn multibody_correction_is_zero_outside_the_kick() {
    let c = MultibodyCorrection {
        dt: 0.01,
        delta: vec![
            Vector2::new(0.0, 0.0),
            Vector2::new(0.01, -0.02),
            Vector2::new(0.03, 0.0),
        ],
    };
    assert_eq!(c.at(None), Vector2::zeros());
    assert_eq!(c.at(Some(-0.01)), Vector2::zeros());
    assert!((c.at(Some(0.015)) - Vector2::new(0.02, -0.01)).norm() < 1e-15);
    assert_eq!(c.at(Some(0.02)), Vector2::new(0.03, 0.0));
    assert_eq!(c.at(Some(0.5)), Vector2::zeros());
}

#[test]
fn a_refused_kick_is_adapted_and_says_what_changed() {
    // A kick 30° outwards with the ball a little inside the kick foot: its strike-out swings the
    // kick foot back beside the support foot, closer than the 10 mm clearance, so the kick as
    // requested is refused; with the strike-out shortened it is not. (With the paper's
    // retraction time uncapped: the default third of T leaves the strike-out time to clear it.)
    let model = RobotModel::nao_v6();
    let mut params = KickParams::default();
    params.planner.retract_share_max = 1.0;
    // (The geometry of the arms-down lean: with the support arm raised the torso stays nearer
    // the middle, and this strike-out first turns the kick hip beyond its roll limit.)
    params.arms.support_roll = 0.0;
    let r = KickRequest {
        ball: Vector2::new(0.17, -0.08),
        direction: (-30f64).to_radians(),
        duration: 0.9,
        speed: 1.0,
        kick_foot: Foot::Right,
    };
    let strict = KickParams {
        adapt: false,
        ..params
    };
    let e = KickEngine::new(&model, &strict, &r).unwrap_err();
    assert!(matches!(e, EngineError::FeetCollide { .. }), "{e}");
    assert!(adapt::adaptable(&e), "{e}");
    let ExecutablePlan {
        plan,
        adaptations,
        peak_joint_speed,
        peak_joint_torque,
        raise,
        clearance,
    } = plan_kick(&model, &params, &r).unwrap();
    assert!(peak_joint_speed.ratio > 0.0 && peak_joint_speed.ratio.is_finite());
    assert!(peak_joint_torque.ratio > 0.0 && peak_joint_torque.ratio.is_finite());
    // The raise and the clearance are those of the plan it returns, and the feet clear.
    let support = r.kick_foot.other();
    assert_eq!(
        raise,
        collision::raise_for_clearance(&model, &params, &plan, support)
    );
    assert_eq!(
        clearance,
        collision::path_clearance(&model, &params, &plan, &raise, support)
    );
    assert!(
        clearance.clearance >= params.foot_clearance,
        "{clearance:?}"
    );
    let changes: Vec<_> = adaptations.iter().filter(|a| a.changes_request()).collect();
    assert!(!changes.is_empty(), "{adaptations:?}");
    // The adapted plan is the one the engine executes, for the same ball and direction, and it
    // keeps the foot within the reach sphere.
    let engine = KickEngine::new(&model, &params, &r).unwrap();
    assert_eq!(engine.adaptations(), adaptations.as_slice());
    assert_eq!(engine.plan().spline, plan.spline);
    assert_eq!(plan.request.ball, r.ball);
    assert_eq!(plan.request.direction, r.direction);
    assert!(plan.max_distance <= plan.reach_radius + 1e-9);
    // It still meets the ball on its contact segment.
    assert!(!plan.early_contact);
    assert!(
        changes
            .iter()
            .any(|a| matches!(a, Adaptation::StrikeOutShortened { .. })),
        "{changes:?}"
    );
    // Every change is a real one, and each is named in words.
    for a in &changes {
        let text = a.to_string();
        assert!(text.contains("instead of"), "{text}");
    }
    // A kick that needs no adaptation has none that changes the request (the paper's 25° kick;
    // the default kick is stretched for speed).
    let as_given = KickRequest {
        direction: 25f64.to_radians(),
        duration: 0.9,
        ..KickRequest::default()
    };
    let none = plan_kick(&model, &KickParams::default(), &as_given)
        .unwrap()
        .adaptations;
    assert!(none.iter().all(|a| !a.changes_request()), "{none:?}");
    // Refusals no change can cure stay refusals: a ball overlapping the kick foot.
    let overlap = KickRequest {
        ball: Vector2::new(0.05, -0.1),
        ..KickRequest::default()
    };
    let e = plan_kick(&model, &KickParams::default(), &overlap).unwrap_err();
    assert!(
        matches!(e, EngineError::Plan(PlanError::BallOverlapsFoot { .. })),
        "{e}"
    );
}

#[test]
fn a_ball_on_a_foot_is_refused_as_on_the_foot_not_as_out_of_reach() {
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    // On the kick foot, behind its front contour (where the planner's contour check cannot see
    // it): the (25.7, −105) mm, for both feet; on the support foot; beside the heel.
    for (foot, ball, which) in [
        (Foot::Right, Vector2::new(0.0257, -0.105), "kick"),
        (Foot::Left, Vector2::new(0.0257, 0.105), "kick"),
        (Foot::Right, Vector2::new(0.02, 0.0), "support"),
        (Foot::Right, Vector2::new(-0.03, -0.16), "kick"),
    ] {
        let request = KickRequest {
            kick_foot: foot,
            ball,
            ..KickRequest::default()
        };
        let e = plan_kick(&model, &params, &request).unwrap_err();
        let EngineError::Plan(PlanError::BallOverlapsFoot {
            foot: f,
            clearance,
            x,
            y,
            ..
        }) = e
        else {
            panic!("{ball:?} {foot:?}: {e}");
        };
        assert_eq!((f, x, y), (which, ball.x, ball.y));
        assert!(clearance < 0.0, "{clearance}");
    }
    // Just clear of the kick foot's outline (beside it, ball radius + 1 mm): not this refusal.
    let outline = model.foot_outline(Foot::Right);
    let outer = outline.iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
    let beside = KickRequest {
        ball: Vector2::new(0.0, -0.1 + outer - 0.051),
        ..KickRequest::default()
    };
    let r = plan_kick(&model, &params, &beside);
    assert!(
        !matches!(
            r,
            Err(EngineError::Plan(PlanError::BallOverlapsFoot { .. }))
        ),
        "{r:?}"
    );
}

#[test]
fn a_joint_speed_limit_lowers_the_speed_or_refuses() {
    let model = RobotModel::nao_v6();
    let free = plan_kick(&model, &KickParams::default(), &KickRequest::default()).unwrap();
    let peak = free.peak_joint_speed.ratio;
    assert!(peak > 0.5 && peak < 3.0, "{peak}");
    // A limit just below the planned peak: the engine lowers the speed (or shortens the swing)
    // until the fastest joint is within it, and says so.
    let limit = 0.9 * peak;
    let params = KickParams {
        max_joint_speed_ratio: Some(limit),
        ..KickParams::default()
    };
    let limited = plan_kick(&model, &params, &KickRequest::default()).unwrap();
    assert!(limited.peak_joint_speed.ratio <= limit, "{limited:?}");
    assert!(
        limited.adaptations.iter().any(Adaptation::changes_request),
        "{:?}",
        limited.adaptations
    );
    // Without adaptation the same limit refuses the kick, naming the joint and its ratio.
    let strict = KickParams {
        adapt: false,
        ..params
    };
    let e = plan_kick(&model, &strict, &KickRequest::default()).unwrap_err();
    assert!(matches!(e, EngineError::KickLegTooFast { .. }), "{e}");
    assert!(e.to_string().contains("velocity limit"), "{e}");
    // Out-of-range limits are refused.
    let bad = KickParams {
        max_joint_speed_ratio: Some(f64::NAN),
        ..KickParams::default()
    };
    assert!(plan_kick(&model, &bad, &KickRequest::default()).is_err());
}

#[test]
fn a_too_fast_wind_up_stretches_the_duration_and_keeps_the_contact() {
    let model = RobotModel::nao_v6();
    // An outward kick: the foot winds up beside the support foot, 95 mm inward of its start,
    // within Δ₀ = 0.26 s; with the former raise over the support foot (v_r = 2 m/s: a 60 ms
    // fade-in, 42 mm at ~1 m/s) the knee would move at 2.3 × its velocity limit. (With the
    // default raise speed the search stretches T for the raise instead: the test below.)
    // (The geometry of the arms-down lean: with the support arm raised the torso stays nearer
    // the middle, and this strike-out first turns the kick hip beyond its roll limit.)
    let mut former = KickParams {
        foot_raise_speed: 2.0,
        ..KickParams::default()
    };
    former.arms.support_roll = 0.0;
    let request = KickRequest {
        ball: Vector2::new(0.17, -0.10),
        direction: (-45f64).to_radians(),
        duration: 0.9,
        ..KickRequest::default()
    };
    let never = KickParams {
        stretch_joint_speed_ratio: None,
        ..former
    };
    let fast = plan_kick(&model, &never, &request).unwrap();
    assert!(
        fast.peak_joint_speed.ratio > 2.0,
        "{:?}",
        fast.peak_joint_speed
    );
    assert!((fast.plan.duration() - 0.9).abs() < 1e-12);
    let bound = KickParams::default().stretch_joint_speed_ratio.unwrap();
    let kick = plan_kick(&model, &former, &request).unwrap();
    let Some(&Adaptation::DurationStretched {
        from,
        to,
        ratio_from,
        ratio_to,
        speed_from,
        speed_to,
    }) = kick
        .adaptations
        .iter()
        .find(|a| matches!(a, Adaptation::DurationStretched { .. }))
    else {
        panic!("not stretched: {:?}", kick.adaptations);
    };
    assert!((from - 0.9).abs() < 1e-12 && to > from && to <= adapt::STRETCH_MAX * from);
    assert!(
        (kick.plan.duration() - to).abs() < 1e-9,
        "{}",
        kick.plan.duration()
    );
    assert!(
        (ratio_from - fast.peak_joint_speed.ratio).abs() < 1e-12,
        "{ratio_from}"
    );
    // Slower than as requested, still above the bound: the next longer T would take the speed
    // at the ball below the floor (eq. 7).
    assert!(ratio_to < ratio_from && ratio_to > bound, "{ratio_to}");
    let p = kick.peak_joint_speed;
    assert!(
        p.ratio >= ratio_to && !is_in_contact(&kick.plan, p.time),
        "{p:?}"
    );
    // Only T changed: the same points; the speed at the ball as eq. 7 gives it on the longer
    // curve, no less than the floor, and the contact segment run at it.
    for (a, b) in kick
        .plan
        .reference_points
        .iter()
        .zip(&fast.plan.reference_points)
    {
        assert!((a - b).norm() < 1e-9, "{a} {b}");
    }
    assert!(
        (speed_from - fast.plan.speed).abs() < 1e-12 && (speed_to - kick.plan.speed).abs() < 1e-12
    );
    assert!(speed_to <= speed_from && speed_to >= adapt::SLOWEST * speed_from * (1.0 - 1e-9));
    let contact = kick.plan.durations[2] * kick.plan.speed;
    assert!(
        (contact - fast.plan.durations[2] * fast.plan.speed).abs() < 1e-9,
        "{contact}"
    );
    assert!(kick.plan.durations[0] > fast.plan.durations[0]);
    // The change is reported as one of the request, and why.
    assert!(Adaptation::changes_request(&kick.adaptations[0]));
    assert!(adapt::why_changed(&kick.adaptations).contains("faster than its servos"));
    // The request as requested (what the ball suggestion looks for) is not stretched.
    let as_requested = plan_as_requested(&model, &former, &request).unwrap();
    assert!((as_requested.plan.duration() - 0.9).abs() < 1e-12);
    // A kick whose joints stay within the bound once slower: the 80° kick at the ball the
    // engine suggests for it (RHipRoll, 1.64 × in the approach).
    let side = KickRequest {
        ball: Vector2::new(0.17, -0.05),
        direction: 80f64.to_radians(),
        duration: 0.9,
        ..KickRequest::default()
    };
    let kick = plan_kick(&model, &former, &side).unwrap();
    let Some(&Adaptation::DurationStretched { to, ratio_to, .. }) = kick
        .adaptations
        .iter()
        .find(|a| matches!(a, Adaptation::DurationStretched { .. }))
    else {
        panic!("not stretched: {:?}", kick.adaptations);
    };
    assert!(ratio_to <= bound && to > 0.9, "{ratio_to} {to}");
    // The default kick (upright): its fastest joint away from the ball within the stretch's
    // bound, not stretched; its kick ankle in the contact at 1.35 × its limit, so its speed is lowered
    // until the contact's fastest joint is within `contact_joint_speed_ratio` — the fastest
    // such speed, to the bisection's resolution.
    let params = upright();
    let contact_bound = params.contact_joint_speed_ratio.unwrap();
    let default = plan_kick(&model, &params, &KickRequest::default()).unwrap();
    assert!(
        !default
            .adaptations
            .iter()
            .any(|a| matches!(a, Adaptation::DurationStretched { .. })),
        "{:?}",
        default.adaptations
    );
    let Some(&Adaptation::SpeedLoweredForServos {
        from,
        to,
        joint,
        ratio_from,
        ratio_to,
        ..
    }) = default.adaptations.first()
    else {
        panic!("not slowed: {:?}", default.adaptations);
    };
    assert_eq!(joint, JointId::RAnklePitch);
    assert!(
        ratio_from > 1.3 && ratio_to <= contact_bound,
        "{ratio_from} {ratio_to}"
    );
    assert!((from - 1.0).abs() < 1e-12 && to < from && to >= adapt::SLOWEST * from);
    assert!((default.plan.speed - to).abs() < 1e-12);
    // The plan answers the request; the lower speed shows as a reduction.
    assert!(default.plan.speed_reduced && (default.plan.requested_speed - 1.0).abs() < 1e-12);
    assert!(adapt::why_changed(&default.adaptations).contains("faster than its servos"));
    let in_contact_at = |speed: f64| {
        let r = KickRequest {
            speed,
            ..KickRequest::default()
        };
        match prepare::as_requested(&model, &params, &r) {
            Ok(prepare::AsRequested::Executable(e)) => e.prepared.peak_speed_in_contact.ratio,
            _ => panic!("the default kick at {speed} m/s is not executable"),
        }
    };
    assert!((in_contact_at(to) - ratio_to).abs() < 1e-9);
    assert!(in_contact_at(to + stretch::BISECTION_END * from) > contact_bound);
    // Without the bound, as requested.
    let free = KickParams {
        contact_joint_speed_ratio: None,
        ..params
    };
    let as_given = plan_kick(&model, &free, &KickRequest::default()).unwrap();
    assert!(
        !as_given.adaptations.iter().any(Adaptation::changes_request),
        "{:?}",
        as_given.adaptations
    );
    // Bounds below 1 (within the velocity limit is the least a stretch can promise) and
    // non-finite ones are refused.
    for bad in [0.5, f64::NAN, f64::INFINITY] {
        let p = KickParams {
            stretch_joint_speed_ratio: Some(bad),
            ..KickParams::default()
        };
        let e = plan_kick(&model, &p, &request).unwrap_err();
        assert!(e.to_string().contains("stretch_joint_speed_ratio"), "{e}");
    }
}

#[test]
fn a_foot_that_cannot_rise_in_time_gets_a_longer_duration() {
    let model = RobotModel::nao_v6();
    // The outward −45° kick at the paper's ball: its strike-out swings the kick foot in beside
    // the support foot within a few tens of milliseconds, where it must be 42 mm up. A raise
    // that rises no faster than v_r = 0.3 m/s cannot get there at T 0.9 s; the search finds a
    // nearby kick at a longer T, whose knee stays near its velocity limit.
    let request = KickRequest {
        ball: Vector2::new(0.17, -0.10),
        direction: (-45f64).to_radians(),
        duration: 0.9,
        ..KickRequest::default()
    };
    // (The geometry of the arms-down lean: with the support arm raised the torso stays nearer
    // the middle, and this strike-out first turns the kick hip beyond its roll limit.)
    let mut params = KickParams::default();
    params.arms.support_roll = 0.0;
    let kick = plan_kick(&model, &params, &request).unwrap();
    let Some(&Adaptation::DurationStretchedForRaise {
        from,
        to,
        speed_from,
        speed_to,
    }) = kick
        .adaptations
        .iter()
        .find(|a| matches!(a, Adaptation::DurationStretchedForRaise { .. }))
    else {
        panic!("not stretched for the raise: {:?}", kick.adaptations);
    };
    assert!((from - 0.9).abs() < 1e-12, "{from}");
    assert!(
        adapt::RAISE_STRETCH
            .iter()
            .any(|f| (to - f * from).abs() < 1e-12),
        "{to}"
    );
    assert!(
        (kick.plan.duration() - to).abs() < 1e-9,
        "{}",
        kick.plan.duration()
    );
    assert!(
        speed_to <= speed_from + 1e-12 && speed_to >= adapt::SLOWEST * speed_from * (1.0 - 1e-9)
    );
    assert!((speed_to - kick.plan.speed).abs() < 1e-12);
    // No stretch for speed is needed after it: the raise was what made the wind-up too fast.
    assert!(
        !kick
            .adaptations
            .iter()
            .any(|a| matches!(a, Adaptation::DurationStretched { .. })),
        "{:?}",
        kick.adaptations
    );
    assert!(
        kick.peak_joint_speed.ratio < 1.5,
        "{:?}",
        kick.peak_joint_speed
    );
    // The feet clear, and the raise rises no faster than v_r.
    assert!(
        kick.clearance.clearance >= params.foot_clearance,
        "{:?}",
        kick.clearance
    );
    let steepest = kick
        .raise
        .lift
        .windows(2)
        .map(|w| (w[1] - w[0]).abs() / kick.raise.step)
        .fold(0.0, f64::max);
    assert!(steepest <= params.foot_raise_speed * 1.01, "{steepest} m/s");
    // Reported as a change of a request that cannot be executed as given.
    assert!(adapt::why_changed(&kick.adaptations).contains("cannot be executed"));
    let text = kick
        .adaptations
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join("; ");
    assert!(text.contains("rise clear of the support foot"), "{text}");
    // The request as given (what the ball suggestion looks for) is refused: the feet collide.
    let e = plan_as_requested(&model, &params, &request).unwrap_err();
    assert!(matches!(e, EngineError::FeetCollide { .. }), "{e}");
    // Out-of-range raise speeds are refused, naming the field.
    for bad in [0.0, -0.3, 0.01, 6.0, f64::NAN, f64::INFINITY] {
        let p = KickParams {
            foot_raise_speed: bad,
            ..KickParams::default()
        };
        let e = plan_kick(&model, &p, &request).unwrap_err();
        assert!(e.to_string().contains("foot_raise_speed"), "{e}");
    }
}

/// Whether the kick clock `s` lies in the ball contact (Δ₂) of `plan`.
fn is_in_contact(plan: &KickPlan, s: f64) -> bool {
    // u₀ = 0, u₁ after the strike-out, u₂ after the approach, u₃ after the contact.
    let u = plan.spline.breakpoints();
    s >= u[2] && s < u[3]
}

#[test]
fn a_torque_limit_lowers_the_speed_or_refuses() {
    let model = RobotModel::nao_v6();
    let free = plan_kick(&model, &upright(), &KickRequest::default()).unwrap();
    let peak = free.peak_joint_torque;
    // The support leg's HipRoll holds the body in the lean over the support foot, near its
    // effort limit; the kick leg's swing adds to it.
    assert_eq!(peak.joint, JointId::LHipRoll, "{peak:?}");
    assert!(peak.ratio > 0.8 && peak.ratio < 1.2, "{peak:?}");
    assert!((peak.torque.abs() - peak.ratio * model.joint(JointId::LHipRoll).effort).abs() < 1e-12);
    // Just below the planned peak the engine lowers the speed until it is within the limit.
    let limit = 0.99 * peak.ratio;
    let params = KickParams {
        max_torque_ratio: Some(limit),
        ..upright()
    };
    let limited = plan_kick(&model, &params, &KickRequest::default()).unwrap();
    assert!(limited.peak_joint_torque.ratio <= limit, "{limited:?}");
    assert!(limited.plan.speed < free.plan.speed);
    assert!(
        limited.adaptations.iter().any(Adaptation::changes_request),
        "{:?}",
        limited.adaptations
    );
    // Holding the lean alone needs more than 0.8 × the effort limit: nothing helps, the kick is
    // refused naming the joint, its torque and the limit.
    let params = KickParams {
        max_torque_ratio: Some(0.8),
        ..upright()
    };
    let e = plan_kick(&model, &params, &KickRequest::default()).unwrap_err();
    assert!(
        matches!(
            e,
            EngineError::KickTooStrong {
                joint: JointId::LHipRoll,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("effort limit"), "{e}");
    // A generous limit changes nothing.
    let params = KickParams {
        max_torque_ratio: Some(2.0),
        ..upright()
    };
    assert_eq!(
        plan_kick(&model, &params, &KickRequest::default()).unwrap(),
        free
    );
    for bad in [f64::NAN, 0.0, 11.0] {
        let params = KickParams {
            max_torque_ratio: Some(bad),
            ..upright()
        };
        assert!(plan_kick(&model, &params, &KickRequest::default()).is_err());
    }
}

/// 19 cm ahead, 15° inwards: beyond the leg's reach in the default lean (ZMP target 17.5 mm
/// ahead of the ankle), within it leaning over the sole's middle.
fn just_beyond_reach() -> KickRequest {
    KickRequest {
        ball: Vector2::new(0.19, -0.08),
        direction: 15f64.to_radians(),
        duration: 0.9,
        speed: 1.0,
        kick_foot: Foot::Right,
    }
}

#[test]
fn a_ball_just_beyond_reach_is_kicked_leaning_forward_as_requested() {
    let model = RobotModel::nao_v6();
    let r = just_beyond_reach();
    let strict = KickParams {
        adapt: false,
        ..KickParams::default()
    };
    let e = KickEngine::new(&model, &strict, &r).unwrap_err();
    assert!(adapt::adaptable(&e), "{e}");
    // Leaning forward is the subject; the duration stretch and the speed lowered for the
    // contact would change the request, so they are off here.
    let params = KickParams {
        stretch_joint_speed_ratio: None,
        contact_joint_speed_ratio: None,
        ..KickParams::default()
    };
    let engine = KickEngine::new(&model, &params, &r).unwrap();
    let to = params.zmp_target_forward + adapt::LEAN_FORWARD;
    assert_eq!(
        engine.adaptations()[0],
        Adaptation::LeanedForward {
            from: params.zmp_target_forward,
            to
        }
    );
    // How the kick is executed, not what was asked for.
    assert!(!engine.adaptations().iter().any(Adaptation::changes_request));
    assert_eq!(engine.plan().request, r);
    // The engine balances over the forward target, with the plan of that lean.
    assert!((engine.phases.target_zmp.x - to).abs() < 1e-15);
    let leaning = KickParams {
        zmp_target_forward: to,
        ..params
    };
    let direct = KickEngine::new(&model, &leaning, &r).unwrap();
    assert_eq!(direct.plan().spline, engine.plan().spline);
    assert!(
        engine.adaptations()[0]
            .to_string()
            .contains("25.0 mm instead of 17.5 mm")
    );
}

#[test]
fn leaning_forward_moves_a_given_planner_geometry_with_the_lean() {
    // The app's designs hold the planner geometry derived once for the default lean
    // (`derive_planner_geometry` false): leaning forward must move their kick hip as well, so
    // that the same request is kicked as with the geometry derived.
    let model = RobotModel::nao_v6();
    let r = just_beyond_reach();
    let derived = KickParams::default();
    let given = KickParams {
        planner: planner_params(&model, &derived).unwrap(),
        derive_planner_geometry: false,
        ..derived
    };
    let a = KickEngine::new(&model, &derived, &r).unwrap();
    let b = KickEngine::new(&model, &given, &r).unwrap();
    assert!(matches!(
        b.adaptations()[0],
        Adaptation::LeanedForward { .. }
    ));
    assert_eq!(a.adaptations(), b.adaptations());
    assert!((a.plan().hip - b.plan().hip).norm() < 1e-12);
    assert_eq!(a.plan().reference_points, b.plan().reference_points);
}

#[test]
fn an_unstable_or_non_finite_unload_gain_is_refused_by_name() {
    for bad in [-0.01, 0.2, f64::NAN, f64::INFINITY] {
        let mut params = KickParams::default();
        params.handover.unload_gain = bad;
        let e = params.validate().unwrap_err();
        assert_eq!(e.name, "handover.unload_gain", "{bad}");
        assert!(e.to_string().contains("unstable"), "{e}");
    }
    let mut params = KickParams::default();
    params.handover.unload_gain = 0.0;
    assert!(
        params.validate().is_ok(),
        "0 is the lift after the ramp alone"
    );
}

/// A kick stretched for its raise and then for its joint speed stays within one stretch's bounds
/// of the user's request: T at most `STRETCH_MAX` × the requested T, the speed at the ball at
/// least `SLOWEST` of the speed planned at the requested T — the second kick's speed lowered for
/// its contact as well. (The second stretch used to start from the first one's longer T: two
/// such kicks ended at 2.66 and 2.51 × T.)
#[test]
fn two_stretches_together_stay_within_one_stretchs_bounds() {
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    for (ball, direction) in [
        (Vector2::new(0.16, -0.12), -15.0_f64),
        (Vector2::new(0.20, -0.16), -45.0),
    ] {
        let request = KickRequest {
            ball,
            direction: direction.to_radians(),
            duration: 0.35,
            ..KickRequest::default()
        };
        let kick = plan_kick(&model, &params, &request);
        let Ok(kick) = kick else {
            panic!("{ball:?} {direction}°: {kick:?}");
        };
        let speed_at_t = kick.adaptations.iter().find_map(|a| match *a {
            Adaptation::DurationStretchedForRaise { speed_from, .. } => Some(speed_from),
            _ => None,
        });
        let Some(speed_at_t) = speed_at_t else {
            panic!("{ball:?} {direction}°: not stretched for the raise");
        };
        assert!(
            kick.adaptations
                .iter()
                .any(|a| matches!(a, Adaptation::DurationStretched { .. })),
            "{ball:?} {direction}°: not stretched for speed"
        );
        let (t, v) = (kick.plan.duration(), kick.plan.speed);
        assert!(
            t <= request.duration * adapt::STRETCH_MAX * (1.0 + 1e-9),
            "{ball:?} {direction}°: T {t} s"
        );
        assert!(
            v >= speed_at_t * adapt::SLOWEST * (1.0 - 1e-9),
            "{ball:?} {direction}°: {v} m/s of {speed_at_t}"
        );
    }
}

/// A candidate that lowers the speed itself (`SpeedLowered`) and then still turns a kick-leg
/// joint too fast in the ball contact is slowed for the servos no lower than `SLOWEST` of the
/// user's requested speed: every lowering of the speed together stays within the one floor.
/// (The slowing used to start its floor from the candidate's speed: 0.70 m/s lowered to 0.67
/// m/s for a 1 m/s request, and 0.85 to 0.65 m/s; and the raise stretch of a candidate at
/// 0.85 m/s took the last ball's kick to 0.70 · 0.85 m/s.)
#[test]
fn a_candidates_lowered_speed_is_not_slowed_below_the_users_floor() {
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    let mut lowered_by_candidate = 0;
    let mut then_for_servos = 0;
    for (ball, direction) in [
        (Vector2::new(0.20, -0.05), 75.0_f64),
        (Vector2::new(0.21, -0.04), 75.0),
        (Vector2::new(0.15, -0.04), 60.0),
        (Vector2::new(0.22, -0.10), -45.0),
        (Vector2::new(0.22, -0.04), 75.0),
        (Vector2::new(0.22, -0.07), -30.0),
    ] {
        let request = KickRequest {
            ball,
            direction: direction.to_radians(),
            duration: 0.9,
            ..KickRequest::default()
        };
        let kick = plan_kick(&model, &params, &request);
        let Ok(kick) = kick else {
            panic!("{ball:?}: {kick:?}");
        };
        if kick
            .adaptations
            .iter()
            .any(|a| matches!(a, Adaptation::SpeedLowered { .. }))
        {
            lowered_by_candidate += 1;
            if kick
                .adaptations
                .iter()
                .any(|a| matches!(a, Adaptation::SpeedLoweredForServos { .. }))
            {
                then_for_servos += 1;
            }
        }
        let v = kick.plan.speed;
        assert!(
            v >= request.speed * adapt::SLOWEST * (1.0 - 1e-9),
            "{ball:?}: {v} m/s for a {} m/s request: {:?}",
            request.speed,
            kick.adaptations
        );
        assert!((kick.plan.requested_speed - request.speed).abs() < 1e-12);
    }
    assert!(lowered_by_candidate > 0, "no candidate lowered the speed");
    assert!(
        then_for_servos > 0,
        "no candidate's kick was slowed for the servos"
    );
}
