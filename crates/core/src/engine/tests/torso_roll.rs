//! The torso rolled over the support foot while on one foot ([`crate::engine::KickParams::torso_roll`]).

use super::*;
use crate::robot::kinematics::{KinematicsData, leg_forward_kinematics};
use crate::robot::posture::torso_roll_towards;

/// The torso's orientation over the support sole in the commanded posture `q`.
fn support_from_torso_rotation(
    model: &RobotModel,
    q: &Joints,
    support: Foot,
    kin: &mut KinematicsData,
) -> nalgebra::Rotation3<f64> {
    leg_forward_kinematics(model, q, support, kin);
    kin.support_from_torso(model, support).rotation
}

/// Where the support hip would work beyond its effort limit upright (the paper's ±25° kicks),
/// the engine rolls the torso over the support foot, with either balancer: the commanded
/// torso stands at R_stand · Rₓ(∓φ) while the kick foot moves, the roll's steps are no larger
/// than the half-cosine ramp's steepest (π/2 · φ · ΔT / D), the kick ends upright, and the plan
/// names the roll with a lower planned peak torque, at most the effort limit.
#[test]
fn the_torso_rolls_over_the_support_foot_where_the_support_hip_needs_it() {
    let model = RobotModel::nao_v6();
    let roll = 0.12;
    let mut kin = KinematicsData::new();
    for controller in [ControllerKind::Preview, ControllerKind::Lqr] {
        let params = KickParams {
            torso_roll: roll,
            controller,
            ..KickParams::default()
        };
        for request in paper_sideways_kicks() {
            let kick_foot = request.kick_foot;
            let planned = plan_kick(&model, &params, &request).unwrap();
            let named = planned.adaptations.iter().find_map(|a| match *a {
                Adaptation::TorsoRolled {
                    to,
                    ratio_from,
                    ratio_to,
                    ..
                } => Some((to, ratio_from, ratio_to)),
                _ => None,
            });
            let Some((to, from, now)) = named else {
                panic!("{kick_foot} {controller:?}: {:?}", planned.adaptations);
            };
            assert!((to - roll).abs() < 1e-15);
            assert!(from > 1.0 && now < from && now <= 1.0, "{from} → {now}");
            let support = kick_foot.other();
            let mut sim = Simulator::new(&model, &params, &request, 1).unwrap();
            while !sim.step(100).unwrap() {}
            let simulation = sim.into_simulation();
            let stand = support_from_torso_rotation(
                &model,
                &simulation.samples[0].q_cmd,
                support,
                &mut kin,
            );
            let rolled = stand * torso_roll_towards(support, roll);
            let relative_roll = |q: &Joints, kin: &mut KinematicsData| {
                let r = stand.inverse() * support_from_torso_rotation(&model, q, support, kin);
                crate::math::rpy(&r).x
            };
            let step_max = std::f64::consts::FRAC_PI_2 * roll * params.cycle_time
                / params.shift_duration
                * 1.05;
            let mut previous = 0.0;
            let mut rolled_in_kick = 0;
            for s in &simulation.samples {
                let now = relative_roll(&s.q_cmd, &mut kin);
                assert!(
                    (now - previous).abs() <= step_max,
                    "{kick_foot} {controller:?}: {now} after {previous} at t = {}",
                    s.t
                );
                previous = now;
                if s.phase.spline_segment().is_some() {
                    let r = support_from_torso_rotation(&model, &s.q_cmd, support, &mut kin);
                    // (the roll-pitch-yaw norm: `Rotation3::angle`'s unclamped acos is NaN
                    // for a trace a rounding above 3)
                    let off = crate::math::rpy(&(rolled.inverse() * r)).norm();
                    assert!(
                        off < 2e-3,
                        "{kick_foot} {controller:?}: {off} rad at t = {}",
                        s.t
                    );
                    rolled_in_kick += 1;
                }
            }
            assert!(rolled_in_kick > 50, "{rolled_in_kick}");
            // The roll's sign: the torso's top towards the support foot.
            let up = rolled * Vector3::z();
            assert!(up.y * support.lateral_sign() > 0.1 * roll, "{up}");
            assert!(
                previous.abs() < 1e-6,
                "{kick_foot} {controller:?}: ends at {previous}"
            );
        }
    }
}

/// Where the upright torso's support hip works well within its limit (the straight kick at
/// T 1.8 s, planned at 0.93 ×, below [`crate::engine::prepare::ROLL_ABOVE_TORQUE_RATIO`]), the
/// parameter changes nothing: the same commands, bit for bit, as without it. The default kick
/// (T 1.2 s, 0.96 ×) is rolled.
#[test]
fn the_torso_stays_upright_where_the_support_hip_does_not_need_the_roll() {
    let model = RobotModel::nao_v6();
    let request = KickRequest {
        duration: 1.8,
        ..KickRequest::default()
    };
    let run = |params: &KickParams| {
        let mut sim = Simulator::new(&model, params, &request, 1).unwrap();
        while !sim.step(100).unwrap() {}
        sim.into_simulation()
            .samples
            .iter()
            .map(|s| s.q_cmd)
            .collect::<Vec<_>>()
    };
    let rolled = KickParams {
        torso_roll: 0.12,
        ..KickParams::default()
    };
    let planned = plan_kick(&model, &rolled, &request).unwrap();
    assert!(
        !planned
            .adaptations
            .iter()
            .any(|a| matches!(a, Adaptation::TorsoRolled { .. })),
        "{:?}",
        planned.adaptations
    );
    assert_eq!(run(&rolled), run(&KickParams::default()));
}

/// A roll outside 0 … 0.2 rad, or not a number, is refused naming the parameter and the range.
#[test]
fn a_torso_roll_out_of_range_is_refused() {
    let model = RobotModel::nao_v6();
    for roll in [-0.01, 0.25, f64::NAN, f64::INFINITY] {
        let params = KickParams {
            torso_roll: roll,
            ..KickParams::default()
        };
        let e = KickEngine::new(&model, &params, &KickRequest::default()).unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("torso_roll") && text.contains("0.2 rad"),
            "{text}"
        );
    }
}
