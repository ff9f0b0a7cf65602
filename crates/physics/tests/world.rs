//! The physics world against the engine's model, at rest, and for determinism.
#![allow(clippy::unwrap_used, clippy::expect_used, missing_docs)]
#![allow(clippy::cast_precision_loss)]

use kick_core::Foot;
use kick_core::engine::{KickParams, Phase};
use kick_core::robot::joint::{JointId, Joints};
use kick_core::robot::kinematics::{KinematicsData, forward_kinematics};
use kick_core::robot::model::RobotModel;
use kick_core::robot::posture::{StandParams, lean_posture, stand_posture};
use kick_core::sim::Simulator;
use kick_core::sim::plant::Plant;
use kick_core::sim::world::UpperBody;
use kick_core::trajectory::KickRequest;
use kick_physics::PhysicsPlant;
use kick_physics::plant::GRAVITY;

fn stand_plant(upper: UpperBody) -> (RobotModel, Joints, PhysicsPlant) {
    let model = RobotModel::nao_v6();
    let stand = stand_posture(&model, &StandParams::default()).unwrap();
    let mut params = KickParams::default();
    params.physics.upper_body = upper;
    let plant = PhysicsPlant::new(&model, &params, &KickRequest::default(), 3).unwrap();
    (model, stand.q, plant)
}

/// At reset, every link sits where the engine's forward kinematics puts it (support sole at the
/// world origin), articulated or welded.
#[test]
fn links_start_where_the_model_puts_them() {
    for upper in [UpperBody::Articulated, UpperBody::Rigid] {
        let (model, q, _) = stand_plant(upper);
        let mut params = KickParams::default();
        params.physics.settle_time = 0.0;
        params.physics.upper_body = upper;
        let mut plant = PhysicsPlant::new(&model, &params, &KickRequest::default(), 3).unwrap();
        plant.reset(&q, Foot::Left);
        let mut kin = KinematicsData::new();
        forward_kinematics(&model, &q, &mut kin);
        let support_from_torso = kin.support_from_torso(&model, Foot::Left);
        let poses = plant.link_poses().unwrap();
        for (l, pose) in poses.iter().enumerate() {
            let expected = support_from_torso * kin.torso_from_link[l];
            assert!(
                (pose.translation.vector - expected.translation.vector).norm() < 1e-9,
                "{upper:?} link {l}: {} vs {}",
                pose.translation.vector,
                expected.translation.vector
            );
            assert!((pose.rotation.matrix() - expected.rotation.matrix()).norm() < 1e-9);
        }
        // and the joint state reads the posture back
        for j in JointId::ALL {
            assert!((plant.state().q[j] - q[j]).abs() < 1e-9, "{j}");
        }
    }
}

/// Standing 5 s holding the stand posture: the centre of pressure is the ground projection of the
/// COM within 1 mm and the ground carries m·g within 0.5 %.
#[test]
fn standing_still_the_cop_is_below_the_com_and_the_ground_carries_the_weight() {
    for upper in [UpperBody::Rigid, UpperBody::Articulated] {
        let (model, q, mut plant) = stand_plant(upper);
        plant.reset(&q, Foot::Left);
        let cycles = 417; // 5 s of 12 ms cycles
        for _ in 0..cycles {
            plant.command(&q);
            plant.advance(Phase::ShiftToSupport);
        }
        let w = plant.world().unwrap();
        let cop = w.cop.unwrap();
        let com = plant.com();
        let weight = model.total_mass() * GRAVITY;
        assert!(
            (cop - com.xy()).norm() < 1e-3,
            "{upper:?}: CoP {cop} vs COM {}",
            com.xy()
        );
        assert!(
            (w.ground_force - weight).abs() < 0.005 * weight,
            "{upper:?}: {} N vs {weight} N",
            w.ground_force
        );
        let fsr: f64 = w.fsr.iter().sum();
        assert!((fsr - w.ground_force).abs() < 1e-9);
        let s = plant.physics_summary().unwrap();
        assert!(!s.fell && !s.support_sole_lifted, "{s:?}");
        assert!(s.min_cop_margin > 0.02, "{}", s.min_cop_margin);
        // Holding the stance takes a fraction of a degree of servo deflection (the support
        // knee's 1.5 N·m at 200 N·m/rad: 0.43°), far from saturating any servo.
        assert!(
            s.max_tracking_error < 0.5_f64.to_radians() && !s.max_tracking_error_saturated,
            "{upper:?}: {}° at {}",
            s.max_tracking_error.to_degrees(),
            s.max_tracking_error_joint
        );
    }
}

/// A welded arm follows its command: standing, the left arm raised sideways 60° over a second
/// (as the engine raises the support arm, `ArmParams::support_roll`), the welded upper body's
/// COM moves with it — the CoP comes to rest under the COM the engine's forward kinematics gives
/// the raised posture (within 1 mm), as it does with the arm articulated, and 3 mm or more away
/// from where it stood with the arm down.
#[test]
fn a_welded_arm_raised_moves_the_com_as_the_articulated_arm_does() {
    let mut rest = Vec::new();
    for upper in [UpperBody::Rigid, UpperBody::Articulated] {
        let (model, q, mut plant) = stand_plant(upper);
        plant.reset(&q, Foot::Left);
        let mut raised = q;
        let cycles = 417; // 5 s of 12 ms cycles, the raise in the first 84 (1 s)
        for k in 0..cycles {
            let f = (f64::from(k) / 84.0).min(1.0);
            raised[JointId::LShoulderRoll] = q[JointId::LShoulderRoll] + 60_f64.to_radians() * f;
            plant.command(&raised);
            plant.advance(Phase::ShiftToSupport);
        }
        let cop = plant.world().unwrap().cop.unwrap();
        let mut kin = KinematicsData::new();
        forward_kinematics(&model, &raised, &mut kin);
        let support_from_torso = kin.support_from_torso(&model, Foot::Left);
        let com_raised = (support_from_torso * nalgebra::Point3::from(kin.com)).coords;
        forward_kinematics(&model, &q, &mut kin);
        let com_down =
            (kin.support_from_torso(&model, Foot::Left) * nalgebra::Point3::from(kin.com)).coords;
        assert!(
            (cop - com_raised.xy()).norm() < 1e-3,
            "{upper:?}: CoP {cop} vs the raised posture's COM {}",
            com_raised.xy()
        );
        assert!(
            (cop - com_down.xy()).norm() > 3e-3,
            "{upper:?}: CoP {cop}, the arm-down COM {}",
            com_down.xy()
        );
        rest.push(cop);
    }
    assert!((rest[0] - rest[1]).norm() < 1e-3, "{rest:?}");
}

/// The servo tracking error names a joint commanded faster than its motor can turn: the default
/// kick's ankle pitch, which keeps the kick sole flat while the leg swings through the ball at
/// 1.3–1.5 × the joint's no-load speed (the plan's fastest joint), falls degrees behind and
/// saturates its servo; the error is that of the joint at that time, and a saturated servo's
/// error is at least τ_max / stiffness.
#[test]
fn a_joint_commanded_faster_than_its_motor_falls_behind() {
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    let request = KickRequest::default();
    let plant = PhysicsPlant::new(&model, &params, &request, 1).unwrap();
    let mut sim = Simulator::with_plant(&model, &params, &request, plant).unwrap();
    while !sim.step(50).unwrap() {}
    let simulation = sim.into_simulation();
    let p = simulation.summary.physics.unwrap();
    assert_eq!(p.max_tracking_error_joint, JointId::RAnklePitch, "{p:?}");
    assert!(p.max_tracking_error_saturated, "{p:?}");
    let saturation =
        model.joint(JointId::RAnklePitch).stall_torque / params.physics.servo.stiffness;
    assert!(p.max_tracking_error >= saturation, "{p:?}");
    assert!(p.max_tracking_error < 0.5, "{p:?}");
    // Behind its command while the kick foot swings (strike-out to retraction), not at rest.
    let phase = simulation
        .samples
        .iter()
        .rev()
        .find(|s| s.t <= p.max_tracking_error_time)
        .map(|s| s.phase)
        .unwrap();
    assert!(phase.spline_segment().is_some(), "{phase:?}");
}

/// The same seed gives the same bits; another seed other sensor noise.
#[test]
fn the_physics_kick_is_deterministic() {
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    let request = KickRequest::default();
    let run = |seed| {
        let plant = PhysicsPlant::new(&model, &params, &request, seed).unwrap();
        let mut sim = Simulator::with_plant(&model, &params, &request, plant).unwrap();
        sim.step(60).unwrap();
        sim.into_simulation()
    };
    let (a, b, c) = (run(7), run(7), run(8));
    assert_eq!(a.samples, b.samples);
    assert_ne!(a.samples, c.samples);
}

/// Issue "Kicks a real NAO can execute", item 2: the kick foot is unloaded before it lifts (≤ 5 %
/// of the weight on its FSRs) and gently (no jump of the measured centre of pressure over 10 mm
/// from one cycle to the next from the second half of the weight shift, where the kick foot's load
/// comes off, to the lift). With the lift after the ramp alone (`unload_gain` 0) the same kick
/// fails the second: 24 mm. (The shift's first cycles swing the CoP up to 30 mm towards the kick
/// foot whatever the unloading: to accelerate the COM over the support foot the ZMP must first
/// move away from it.)
#[test]
fn the_kick_foot_is_unloaded_gently_before_it_lifts() {
    let model = RobotModel::nao_v6();
    let weight = model.total_mass() * GRAVITY;
    let request = KickRequest::default();
    let shift = |gain: f64| {
        let mut params = KickParams::default();
        params.handover.unload_gain = gain;
        let plant = PhysicsPlant::new(&model, &params, &request, 1).unwrap();
        let mut sim = Simulator::with_plant(&model, &params, &request, plant).unwrap();
        let mut samples = Vec::new();
        // Cycle by cycle until the first cycle of the strike-out.
        loop {
            assert!(
                !sim.step(1).unwrap(),
                "the kick ended before its strike-out"
            );
            let s = *sim.samples().last().unwrap();
            let lifted = s.phase != Phase::ShiftToSupport;
            samples.push(s);
            if lifted {
                break;
            }
        }
        let cop = |s: &kick_core::sim::SimSample| s.world.as_ref().unwrap().cop.unwrap();
        let ramp = params.shift_duration;
        let shifting: Vec<_> = samples
            .iter()
            .filter(|s| s.phase == Phase::ShiftToSupport && s.t >= 0.5 * ramp)
            .collect();
        let jump = shifting
            .windows(2)
            .map(|w| (cop(w[1]) - cop(w[0])).norm())
            .fold(0.0, f64::max);
        let last = samples.last().unwrap().world.as_ref().unwrap();
        let kick = usize::from(request.kick_foot == Foot::Right);
        (jump, last.foot_force[kick] / weight)
    };
    let (jump, load) = shift(KickParams::default().handover.unload_gain);
    assert!(jump < 0.010, "CoP jump {:.1} mm", jump * 1e3);
    assert!(
        load <= 0.05,
        "kick-foot load at lift-off {:.1} %",
        load * 100.0
    );
    let (jump_after_ramp, _) = shift(0.0);
    assert!(jump_after_ramp > 0.010, "{:.1} mm", jump_after_ramp * 1e3);
}

/// The kick foot is levelled by its encoders while it is lowered (`HandoverParams::level_gain`)
/// and touches down flat; after the touchdown it is pressed down and turned flat on its FSRs
/// until it carries the share of the weight the ZMP reference gives it (`load_gain`,
/// `flatten_gain`): the weight shifts back onto a flat foot and the shift ends balanced, not by
/// its timeout. Without them the foot lands on its outer edge, rolled by 1°, stays a millimetre
/// up on it, and the LQR's shift back ends late.
#[test]
fn the_weight_shifts_back_onto_the_flat_kick_foot() {
    use kick_core::engine::{ControllerKind, PhaseEnd};
    let model = RobotModel::nao_v6();
    let weight = model.total_mass() * GRAVITY;
    let request = KickRequest::default();
    let kick = usize::from(request.kick_foot == Foot::Right);
    let run = |controller: ControllerKind, gains: Option<(f64, f64, f64)>| {
        let mut params = KickParams {
            controller,
            ..KickParams::default()
        };
        if let Some((load, flatten, level)) = gains {
            params.handover.load_gain = load;
            params.handover.flatten_gain = flatten;
            params.handover.level_gain = level;
        }
        let plant = PhysicsPlant::new(&model, &params, &request, 1).unwrap();
        let mut sim = Simulator::with_plant(&model, &params, &request, plant).unwrap();
        while !sim.step(50).unwrap() {}
        let s = sim.into_simulation();
        let back = *s
            .summary
            .phases
            .iter()
            .find(|p| p.phase == Phase::ShiftBack)
            .unwrap();
        let last = s.samples.last().unwrap();
        let load = last.world.as_ref().unwrap().foot_force[kick] / weight;
        let touchdown = s
            .samples
            .iter()
            .find(|x| x.phase == Phase::ShiftBack)
            .unwrap();
        (
            back,
            load,
            last.kick_foot_rotation,
            touchdown.kick_foot_rotation,
        )
    };
    let ramp = KickParams::default().shift_duration;
    for controller in [ControllerKind::Preview, ControllerKind::Lqr] {
        let (back, load, rotation, landed) = run(controller, None);
        assert!(
            landed.x.abs() < 0.3_f64.to_radians(),
            "{controller:?}: kick foot landed rolled {:.2}°",
            landed.x.to_degrees()
        );
        assert_eq!(back.end, PhaseEnd::Balanced, "{controller:?}: {back:?}");
        // Well before its timeout (the ramp + `settle_timeout`, 1 s).
        assert!(back.duration < ramp + 0.75, "{controller:?}: {back:?}");
        assert!((0.3..=0.7).contains(&load), "{controller:?}: load {load}");
        assert!(
            rotation.x.abs() < 0.3_f64.to_radians(),
            "{controller:?}: kick foot rolled {:.2}°",
            rotation.x.to_degrees()
        );
    }
    let (with_them, ..) = run(ControllerKind::Lqr, None);
    let (back, _, rotation, landed) = run(ControllerKind::Lqr, Some((0.0, 0.0, 0.0)));
    // (The paper's LQR, `lqr.preview` false, times out; the previewing one settles late.)
    assert!(
        back.end == PhaseEnd::Timeout || back.duration > with_them.duration + 0.5,
        "{back:?} against {with_them:?}"
    );
    assert!(rotation.x.abs() > 0.5_f64.to_radians(), "{rotation}");
    assert!(landed.x.abs() > 0.8_f64.to_radians(), "{landed}");
}

/// The kick foot's lift-off and the swing's ground contact are told apart: the default kick's
/// sole leaves the ground a few substeps after the engine begins lifting it (its last newtons
/// coming off its inner edge) and does not touch the ground again until it is lowered; a spline
/// that ends on the ground (no end raise) sets the retracting sole down during the swing. A sole
/// that grazes the ground once more within the first millimetre of its lift-off (the 60° kick at
/// (0.19, −0.06) m, T 0.9 s: 0.9 N, 2 ms after it left, its lowest vertex 0.9 mm up) has not
/// touched it "in the swing": only a touch after every sole vertex was 2 mm up counts.
#[test]
fn the_kick_foot_lifts_off_and_swings_clear_of_the_ground() {
    let model = RobotModel::nao_v6();
    let run = |request: &KickRequest, end_raise: Option<f64>| {
        let mut params = KickParams::default();
        if let Some(h) = end_raise {
            params.planner.end_raise = h;
        }
        let plant = PhysicsPlant::new(&model, &params, request, 1).unwrap();
        let mut sim = Simulator::with_plant(&model, &params, request, plant).unwrap();
        while !sim.step(50).unwrap() {}
        let simulation = sim.into_simulation();
        let retract = simulation
            .summary
            .phases
            .iter()
            .find(|p| p.phase == Phase::Retract)
            .map(|p| (p.start, p.start + p.duration));
        (simulation.summary.physics.unwrap(), retract)
    };
    let (p, _) = run(&KickRequest::default(), None);
    let start = p.kick_foot_lift_start.unwrap();
    let off = p.kick_foot_off_ground_time.unwrap();
    assert!(
        off >= start && off - start < 0.1,
        "lift-off {start} → {off}"
    );
    assert!(!p.kick_foot_ground_contact, "{p:?}");
    assert_eq!(p.kick_foot_ground_contact_time, None);
    let (low, retract) = run(&KickRequest::default(), Some(0.0));
    let (retract_start, retract_end) = retract.unwrap();
    let touch = low.kick_foot_ground_contact_time.unwrap();
    assert!(
        low.kick_foot_off_ground_time.is_some() && low.kick_foot_ground_contact,
        "{low:?}"
    );
    assert!(
        (retract_start..=retract_end).contains(&touch),
        "touched at {touch} s, retraction {retract_start}…{retract_end} s"
    );
    let grazing = KickRequest {
        ball: nalgebra::Vector2::new(0.19, -0.06),
        direction: 60.0_f64.to_radians(),
        duration: 0.9,
        speed: 1.0,
        ..KickRequest::default()
    };
    let (graze, _) = run(&grazing, None);
    assert!(graze.kick_foot_off_ground_time.is_some(), "{graze:?}");
    assert!(!graze.kick_foot_ground_contact, "{graze:?}");
}

/// A kick whose foot sweeps past the support foot within rapier's prediction distance keeps the
/// support sole down: the 50° kick at (0.17, −0.07) m (the Fig. 5 study's placement), whose kick
/// foot passes 10 mm from the support foot. With rapier's contact recycling on, the two feet's
/// kept contact points pushed them apart with up to 170 N while they were 10.7 mm apart, and the
/// support sole lifted in the retraction (ARCHITECTURE.md, "Physics").
#[test]
fn a_kick_foot_sweeping_past_the_support_foot_does_not_push_it() {
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    let request = KickRequest {
        ball: nalgebra::Vector2::new(0.17, -0.07),
        direction: 50.0_f64.to_radians(),
        duration: 0.9,
        speed: 1.0,
        ..KickRequest::default()
    };
    let plant = PhysicsPlant::new(&model, &params, &request, 1).unwrap();
    let mut sim = Simulator::with_plant(&model, &params, &request, plant).unwrap();
    while !sim.step(50).unwrap() {}
    let p = sim.into_simulation().summary.physics.unwrap();
    assert!(p.min_foot_clearance > 0.005, "{p:?}");
    assert!(!p.fell && !p.support_sole_lifted, "{p:?}");
    assert!(p.max_support_sole_tilt < 1f64.to_radians(), "{p:?}");
    let ball = p.ball.unwrap();
    assert!(ball.direction_error.abs() < 3.0, "{ball:?}");
}

/// Servos far too stiff for the 1 ms substep (5000 N·m/rad, 25 times the NAO's) make the legs
/// ring until the robot bounces off the ground. The summary says that the ground force vanished
/// and when — there is no centre of pressure then, so no margin to report — instead of a margin
/// that was never measured; the default kick, which stays on the ground, has no such instant.
#[test]
fn a_robot_that_bounces_off_the_ground_is_told_so() {
    let model = RobotModel::nao_v6();
    let request = KickRequest::default();
    let run = |params: &KickParams| {
        let plant = PhysicsPlant::new(&model, params, &request, 1).unwrap();
        Simulator::with_plant(&model, params, &request, plant)
            .unwrap()
            .run_to_end()
            .unwrap()
            .summary
    };
    let nominal = run(&KickParams::default());
    let p = nominal.physics.unwrap();
    assert_eq!(p.vertical_force_vanished, None, "{p:?}");
    // (At the speed lowered for the servos, 0.88 m/s, the default kick rings only at its very
    // end; at the requested 1 m/s its stop after the ball sets the legs ringing mid-kick.)
    let mut params = KickParams {
        contact_joint_speed_ratio: None,
        ..KickParams::default()
    };
    params.physics.servo.stiffness = 5000.0;
    let ringing = run(&params);
    let p = ringing.physics.unwrap();
    let t = p
        .vertical_force_vanished
        .expect("the ground force vanished");
    assert!(t > 0.0 && t <= ringing.total_time, "{p:?}");
    assert!(!p.stable() && !ringing.balanced, "{p:?}");
    // Such substeps count as the support polygon's size outside it (the sole is ~0.1 m long).
    assert!(p.min_cop_margin < -0.05, "{p:?}");
}

/// A robot whose servos cannot hold it (1 mN·m/rad) collapses during the weight shift: its
/// verdicts are those up to the fall, and a lift-off that never happened has no load — not the
/// load of a foot lying on the floor when the engine, unaware, begins the strike-out.
#[test]
fn a_robot_that_falls_before_the_kick_has_no_lift_off() {
    let model = RobotModel::nao_v6();
    let request = KickRequest::default();
    let mut params = KickParams::default();
    params.physics.servo.stiffness = 0.001;
    let plant = PhysicsPlant::new(&model, &params, &request, 1).unwrap();
    let summary = Simulator::with_plant(&model, &params, &request, plant)
        .unwrap()
        .run_to_end()
        .unwrap()
        .summary;
    let p = summary.physics.unwrap();
    let fall = p.fall_time.expect("it falls");
    let strike_out = summary
        .phases
        .iter()
        .find(|r| r.phase == Phase::StrikeOut)
        .map(|r| r.start)
        .unwrap();
    assert!(fall < strike_out, "{fall} {strike_out}");
    assert_eq!(p.kick_foot_load_at_lift_off, None, "{p:?}");
    assert_eq!(p.kick_foot_lift_start, None, "{p:?}");
    assert!(!p.kick_foot_ground_contact, "{p:?}");
}

/// Turning the torso moves nothing that stands: on both feet, the torso rolled 0.12 rad over the
/// left foot (`KickParams::torso_roll`) over a second with the COM kept over its place, the soles
/// stay where they stood (within 0.1 mm) and so does the COM (within 0.5 mm). rapier integrates the
/// free root's COM velocity as its origin's; before the plant corrected that
/// (`robot::keep_root_com_on_its_velocity`) the whole robot slid 7.6 mm sideways (5.3 mm with the
/// head and arms articulated), whatever the friction.
#[test]
fn turning_the_torso_does_not_slide_the_robot() {
    for upper in [UpperBody::Rigid, UpperBody::Articulated] {
        let (model, q, mut plant) = stand_plant(upper);
        let stand = stand_posture(&model, &StandParams::default()).unwrap();
        let still = stand.com_in(Foot::Left).xy();
        let rolled = lean_posture(&model, &stand, Foot::Left, &still, 0.12).unwrap();
        plant.reset(&q, Foot::Left);
        let com_start = plant.com();
        let n = 84; // 1 s of 12 ms cycles, then 0.6 s held
        for k in 0..=n + 50 {
            let u = f64::from(k.min(n)) / f64::from(n);
            let f = (1.0 - (std::f64::consts::PI * u).cos()) / 2.0;
            let mut cmd = Joints::ZERO;
            for j in JointId::ALL {
                cmd[j] = q[j] + f * (rolled.q[j] - q[j]);
            }
            plant.command(&cmd);
            plant.advance(Phase::ShiftToSupport);
        }
        let w = plant.world().unwrap();
        assert!(
            (w.torso_rotation.x + 0.12).abs() < 0.02,
            "{upper:?}: torso roll {}",
            w.torso_rotation.x
        );
        let slide = w.support_sole_position.xy().norm();
        assert!(slide < 1e-4, "{upper:?}: the sole slid {slide} m");
        let com = plant.com();
        assert!(
            (com - com_start).xy().norm() < 5e-4,
            "{upper:?}: COM {com} from {com_start}"
        );
    }
}
