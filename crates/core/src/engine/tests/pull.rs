//! The strike-out pulled into the leg's reach ([`Adaptation::StrikeOutPulledIntoReach`]), the
//! adaptations' second pass.

use super::*;

fn request(x: f64, y: f64, degrees: f64) -> KickRequest {
    KickRequest {
        ball: Vector2::new(x, y),
        direction: degrees.to_radians(),
        duration: 0.9,
        ..KickRequest::default()
    }
}

fn pull_of(kick: &ExecutablePlan) -> Option<f64> {
    kick.adaptations.iter().find_map(|a| match *a {
        Adaptation::StrikeOutPulledIntoReach { by } => Some(by),
        _ => None,
    })
}

/// A 75° kick across the body whose strike-out lies beyond the reach wherever the other knobs
/// put it (the torso upright) is executed with its strike-out pulled towards the kick hip: the
/// adaptation names how far, the plan says so, and the foot meets the ball on its contact
/// segment. Kicks the first pass executes never carry the pull. With the default roll of the
/// torso the kick hip rises and the strike-out is reached without the pull.
#[test]
fn a_strike_out_beyond_reach_is_pulled_in_where_no_other_change_works() {
    let model = RobotModel::nao_v6();
    let params = upright();
    let across = request(0.18, -0.06, 75.0);
    let rolled = plan_kick(&model, &KickParams::default(), &across).unwrap();
    assert!(pull_of(&rolled).is_none(), "{:?}", rolled.adaptations);
    assert!(matches!(
        rolled.adaptations.first(),
        Some(Adaptation::TorsoRolledToReach { .. })
    ));
    let kick = plan_kick(&model, &params, &across).unwrap();
    let by = pull_of(&kick).unwrap_or_else(|| panic!("{:?}", kick.adaptations));
    assert!(
        by > 0.0 && (by - kick.plan.strike_out_pull).abs() < 1e-15,
        "{by}"
    );
    assert!(kick.plan.strike_out.pulled_into_reach && !kick.plan.early_contact);
    let r1 = (kick.plan.reference_points[1] - kick.plan.reach_centre).norm();
    let inside = kick.plan.reach_radius - crate::trajectory::REACH_PULL_MARGIN;
    assert!((r1 - inside).abs() < 1e-9, "{r1}");
    assert!(
        kick.adaptations[0]
            .to_string()
            .contains("mm nearer the kick hip"),
        "{}",
        kick.adaptations[0]
    );
    // The mirror image for the left foot, alike.
    let left = plan_kick(&model, &params, &across.mirrored()).unwrap();
    assert!((pull_of(&left).unwrap() - by).abs() < 1e-12);
    // As given its strike-out is out of reach.
    assert!(matches!(
        plan_as_requested(&model, &params, &across),
        Err(EngineError::Plan(PlanError::ReferencePointOutOfReach {
            index: 1,
            ..
        }))
    ));
    // The default kick and the paper's 25° kick are found in the first pass: no pull.
    for r in [KickRequest::default(), request(0.17, -0.10, 25.0)] {
        let kick = plan_kick(&model, &params, &r).unwrap();
        assert!(pull_of(&kick).is_none() && !kick.plan.strike_out.pulled_into_reach);
    }
}

/// The paper's 50° kick with the ball in front of the kick foot: its strike-out on the circle is
/// 4.7 mm beyond the reach even at the shortest strike-out; pulled in, the kick is executed as
/// far as the kick leg goes — with the NAO's AnkleRoll 22.8° outwards it needs 43.1° to keep the
/// sole flat at r₂, so with the default allowance of 20° of sole tilt in the air it is refused
/// (naming the joint), and with 23° it is executed with the pull and the ankle at its limit —
/// all with the torso upright. With the default roll of the torso (the kick hip higher) the
/// ankle needs less: it is executed within the default allowance, pulled a little less, at the
/// requested speed.
#[test]
fn the_paper_50_degree_kick_is_executed_with_its_strike_out_pulled_where_the_ankle_allows() {
    let model = RobotModel::nao_v6();
    let paper = request(0.17, -0.10, 50.0);
    let rolled = plan_kick(&model, &KickParams::default(), &paper).unwrap();
    assert!(
        pull_of(&rolled).is_some_and(|by| by > 0.01 && by < 0.02),
        "{:?}",
        rolled.adaptations
    );
    assert_eq!(
        rolled
            .adaptations
            .iter()
            .filter(|a| a.changes_request())
            .count(),
        1,
        "{:?}",
        rolled.adaptations
    );
    assert!((rolled.plan.speed - 1.0).abs() < 1e-12 && !rolled.plan.early_contact);
    let params = upright();
    assert!(plan_kick(&model, &params, &paper).is_err());
    let tilted = KickParams {
        airborne_sole_tilt: 0.40,
        ..upright()
    };
    let kick = plan_kick(&model, &tilted, &paper).unwrap();
    assert!(pull_of(&kick).is_some_and(|by| by > 0.015 && by < 0.03));
    assert!(kick.adaptations.iter().any(|a| matches!(
        a,
        Adaptation::AnkleHeldAtLimit {
            joint: JointId::RAnkleRoll,
            ..
        }
    )));
    // The request itself is kept: no other change of the request.
    assert_eq!(
        kick.adaptations
            .iter()
            .filter(|a| a.changes_request())
            .count(),
        1,
        "{:?}",
        kick.adaptations
    );
    assert!(!kick.plan.early_contact && kick.plan.speed > 0.9);
}
