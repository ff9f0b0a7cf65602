//! The support arm raised sideways while on one foot ([`crate::engine::ArmParams::support_roll`]).

use super::*;

/// The support arm is raised sideways with the weight shift, held through the kick and lowered
/// over the shift back: the support ShoulderRoll's command rises smoothly (no step larger than
/// the half-cosine ramp's steepest, π/2 · roll · ΔT / D), stands at the stand's angle + roll
/// while the kick foot moves, and ends at the stand's; the kick-side arm never moves.
#[test]
fn the_support_arm_is_raised_through_the_kick_and_lowered_after_it() {
    let model = RobotModel::nao_v6();
    let mut params = KickParams::default();
    params.arms.support_roll = 60f64.to_radians();
    let roll = params.arms.support_roll;
    for request in paper_sideways_kicks() {
        let kick_foot = request.kick_foot;
        let mut sim = Simulator::new(&model, &params, &request, 1).unwrap();
        while !sim.step(100).unwrap() {}
        let simulation = sim.into_simulation();
        let (support_roll, sign, kick_roll) = match kick_foot {
            Foot::Right => (JointId::LShoulderRoll, 1.0, JointId::RShoulderRoll),
            Foot::Left => (JointId::RShoulderRoll, -1.0, JointId::LShoulderRoll),
        };
        let stand = simulation.samples[0].q_cmd;
        let step_max =
            std::f64::consts::FRAC_PI_2 * roll * params.cycle_time / params.shift_duration * 1.001;
        let mut raised_in_kick = 0;
        for pair in simulation.samples.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            let step = (b.q_cmd[support_roll] - a.q_cmd[support_roll]).abs();
            assert!(step <= step_max, "{kick_foot}: {step} rad at t = {}", b.t);
            assert!((b.q_cmd[kick_roll] - stand[kick_roll]).abs() < 1e-12);
            if b.phase.spline_segment().is_some() {
                let raised = stand[support_roll] + sign * roll;
                assert!(
                    (b.q_cmd[support_roll] - raised).abs() < 1e-9,
                    "{kick_foot}: {} at t = {}",
                    b.q_cmd[support_roll],
                    b.t
                );
                raised_in_kick += 1;
            }
        }
        assert!(raised_in_kick > 50, "{raised_in_kick}");
        let last = simulation.samples.last().unwrap();
        assert!(
            (last.q_cmd[support_roll] - stand[support_roll]).abs() < 1e-9,
            "{kick_foot}: ends at {}",
            last.q_cmd[support_roll]
        );
    }
}

/// A support-arm raise beyond the ShoulderRoll's range from the stand is refused by name.
#[test]
fn a_support_arm_raise_beyond_the_joint_range_is_refused() {
    let model = RobotModel::nao_v6();
    let mut params = KickParams::default();
    params.arms.support_roll = 70f64.to_radians();
    let e = plan_kick(&model, &params, &KickRequest::default()).unwrap_err();
    assert!(e.to_string().contains("arms.support_roll"), "{e}");
    params.arms.support_roll = 68f64.to_radians() - 1e-6;
    assert!(plan_kick(&model, &params, &KickRequest::default()).is_ok());
}

/// The support arm is raised where it helps: the paper's 25° kick, whose support hip would work
/// beyond its effort limit with the arms down (planned, by inverse dynamics), raises it and works
/// less; a ball beside the kick foot that the kick leg cannot reach with the arms down is reached
/// with the arm raised (the torso leans less far, the kick hip further out); the straight kick
/// at T 1.8 s, planned at 0.93 × the effort limit, keeps the arms down (the default kick, at
/// 0.96 ×, is above [`super::super::prepare::ROLL_ABOVE_TORQUE_RATIO`] and raises it). The engine raises the arm exactly where the plan says.
#[test]
fn the_support_arm_is_raised_where_the_support_hip_or_the_kick_leg_needs_it() {
    let model = RobotModel::nao_v6();
    let mut params = KickParams::default();
    params.arms.support_roll = params::SUPPORT_ROLL;
    let roll = params.arms.support_roll;
    let cases = [
        (Vector2::new(0.17, -0.10), 25.0_f64, 0.9, "hip"),
        (Vector2::new(0.14, -0.16), 0.0, 0.9, "reach"),
        (Vector2::new(0.17, -0.10), 0.0, 1.8, "none"),
    ];
    for (ball, direction, duration, why) in cases {
        let request = KickRequest {
            ball,
            direction: direction.to_radians(),
            duration,
            ..KickRequest::default()
        };
        let kick = plan_kick(&model, &params, &request).unwrap();
        let raised = kick.adaptations.iter().find(|a| {
            matches!(
                a,
                Adaptation::SupportArmRaised { .. } | Adaptation::SupportArmRaisedToReach { .. }
            )
        });
        match (why, raised) {
            (
                "hip",
                Some(&Adaptation::SupportArmRaised {
                    to,
                    ratio_from,
                    ratio_to,
                    ..
                }),
            ) => {
                assert!((to - roll).abs() < 1e-15);
                assert!(
                    ratio_from > 1.0 && ratio_to < ratio_from,
                    "{ratio_from} → {ratio_to}"
                );
                assert!((kick.peak_joint_torque.ratio - ratio_to).abs() < 1e-12);
            }
            ("reach", Some(&Adaptation::SupportArmRaisedToReach { to })) => {
                assert!((to - roll).abs() < 1e-15);
                let down = KickParams {
                    arms: ArmParams {
                        support_roll: 0.0,
                        ..params.arms
                    },
                    ..params
                };
                assert!(plan_as_requested(&model, &down, &request).is_err());
            }
            ("none", None) => {}
            _ => panic!("{why}: {:?}", kick.adaptations),
        }
        assert!(raised.is_none_or(|a| !a.changes_request()));
        let mut sim = Simulator::new(&model, &params, &request, 1).unwrap();
        while !sim.step(100).unwrap() {}
        let simulation = sim.into_simulation();
        let stand = simulation.samples[0].q_cmd[JointId::LShoulderRoll];
        let highest = simulation
            .samples
            .iter()
            .map(|s| s.q_cmd[JointId::LShoulderRoll] - stand)
            .fold(0.0, f64::max);
        let expected = if raised.is_some() { roll } else { 0.0 };
        assert!((highest - expected).abs() < 1e-9, "{why}: {highest} rad");
    }
}
