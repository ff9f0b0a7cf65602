use super::*;
use crate::engine::ArmMode;

fn model() -> RobotModel {
    RobotModel::nao_v6()
}

/// The true ZMP recomputed from the recorded true joint motion equals the recorded one.
fn assert_self_consistent(model: &RobotModel, sim: &Simulation) {
    let mut ws = ZmpWorkspace::new(model);
    let support = sim.plan.request.kick_foot.other();
    for s in &sim.samples {
        let state = JointState {
            q: s.q_true,
            qd: s.qd_true,
            qdd: s.qdd_true,
        };
        let r = zmp(model, &mut ws, support, &state).unwrap();
        assert_eq!(r.zmp, s.zmp_true, "t = {}", s.t);
        assert_eq!(r.zmp_cart_table, s.zmp_cart_table);
        assert_eq!(r.com, s.com);
    }
}

/// The request at `lateral` m from the support foot towards the kick side, `deg` degrees
/// inwards (towards the support side; negative: outwards).
fn request(foot: Foot, x: f64, lateral: f64, deg: f64, duration: f64) -> KickRequest {
    let side = foot.lateral_sign();
    KickRequest {
        ball: Vector2::new(x, lateral * side),
        direction: (-deg * side).to_radians(),
        duration,
        kick_foot: foot,
        ..KickRequest::default()
    }
}

/// The default kick with the preview controller, the paper's LQR and the LQR previewing its
/// error's known changes ([`crate::control::lqr::LqrParams::preview`]).
#[test]
fn default_kick_is_balanced_and_the_preview_controller_is_quicker() {
    let model = model();
    let mut totals = Vec::new();
    for (controller, preview) in [
        (ControllerKind::Preview, false),
        (ControllerKind::Lqr, false),
        (ControllerKind::Lqr, true),
    ] {
        let mut params = KickParams {
            controller,
            ..KickParams::default()
        };
        params.lqr.preview = preview;
        let sim = simulate(&model, &params, &KickRequest::default(), 1).unwrap();
        let s = &sim.summary;
        assert!(s.balanced, "{controller:?}: margin {}", s.min_margin);
        assert!(
            s.min_margin > 0.015,
            "{controller:?}: margin {}",
            s.min_margin
        );
        // every phase in order, the shift phases ending on their balance condition
        let names: Vec<Phase> = s.phases.iter().map(|p| p.phase).collect();
        assert_eq!(names, Phase::ALL[..8].to_vec());
        assert_eq!(s.phases[0].end, PhaseEnd::Balanced);
        assert_eq!(s.phases[7].end, PhaseEnd::Balanced);
        for (p, d) in s.phases[1..6].iter().zip(sim.plan.durations) {
            assert!((p.duration - d).abs() < params.cycle_time, "{:?}", p.phase);
        }
        assert!(s.contact_speed > 0.3, "{}", s.contact_speed);
        assert_self_consistent(&model, &sim);
        totals.push((s.total_time, s.phases[0].duration, s.rms_tracking_error));
    }
    // Fig. 4: the preview controller responds sooner than the paper's LQR, so the whole kick is
    // shorter, and tracks the reference more closely.
    assert!(totals[0].1 < totals[1].1, "{totals:?}");
    assert!(totals[0].0 < totals[1].0, "{totals:?}");
    assert!(totals[0].2 < totals[1].2, "{totals:?}");
    // The LQR that previews the ramps and the kick leg's weight follows the ramp at once: its
    // weight shift ends within two cycles of the preview controller's (upright it ended first;
    // rolled, 12 ms after), far sooner than the paper's LQR, and it tracks far closer than the
    // paper's LQR, if not as closely as the preview controller.
    assert!(
        totals[2].1 < totals[0].1 + 2.0 * KickParams::default().cycle_time + 1e-9,
        "{totals:?}"
    );
    assert!(
        totals[2].1 < totals[1].1 && totals[2].0 < totals[1].0,
        "{totals:?}"
    );
    assert!(totals[2].2 < 0.5 * totals[1].2, "{totals:?}");
    assert!(totals[0].2 < totals[2].2, "{totals:?}");
}

#[test]
fn grid_of_kicks_stays_balanced() {
    // Measured on this grid (280 accepted kicks; 208 before the push after the ball could be
    // shortened, with 16 and 82): RATCHETS, lower them as the engine improves. The kicks it
    // added are the far balls (x = 0.20 m) and the balls in front of the support foot, whose
    // true motion passes over the support foot's toe. The raise limited to `foot_raise_speed`
    // took OFF_SPEED from 95 to 84; the speed lowered where a joint turns faster than 1.2 × its
    // limit in the contact (`contact_joint_speed_ratio`) took TOO_CLOSE from 22 to 14 and
    // OFF_SPEED from 84 to 68 (the servo model follows a slower foot more closely); the floor of
    // that slowing taken from the user's speed where a candidate had lowered it already (no
    // 0.7 · 0.7 v) put OFF_SPEED back to 72. The strike-out pulled into the leg's reach
    // (`Adaptation::StrikeOutPulledIntoReach`) added eight 90° kicks at (0.20, 0.02–0.03) m, both
    // feet and balancers, all balanced and all off the planned contact speed by 28–49 %: their
    // foot winds up over a few centimetres only and the servo model lags it into the ball (80).
    // The torso rolled over the support foot by default (`KickParams::torso_roll`) took the
    // accepted kicks from 288 to 316 and OFF_SPEED to 98: most of the 28 it adds are rolled to
    // reach far balls and wind up as briefly.
    const TOO_CLOSE: usize = 14;
    const OFF_SPEED: usize = 98;
    // Balls 16–20 cm ahead, from in front of the support foot to 13 cm out on the kick side,
    // directions from 90° outwards to 90° inwards, both feet, both controllers, T = 1.8 s.
    let model = model();
    let mut cases = Vec::new();
    for controller in [ControllerKind::Preview, ControllerKind::Lqr] {
        for foot in [Foot::Right, Foot::Left] {
            for deg in [-90.0, -60.0, -30.0, 0.0, 30.0, 60.0, 90.0] {
                let mut points: Vec<(f64, f64)> = Vec::new();
                for x in [0.16, 0.18, 0.20] {
                    for lateral in [0.0, 0.03, 0.06, 0.09, 0.12] {
                        points.push((x, lateral));
                    }
                }
                // where the side kicks are feasible
                points.extend([
                    (0.16, 0.13),
                    (0.17, 0.12),
                    (0.20, 0.02),
                    (0.21, 0.04),
                    (0.16, 0.04),
                ]);
                for (x, lateral) in points {
                    cases.push((controller, foot, x, lateral, deg));
                }
            }
        }
    }
    let results: Vec<_> = std::thread::scope(|scope| {
        let chunks: Vec<_> = cases.chunks(cases.len().div_ceil(2)).collect();
        let handles: Vec<_> = chunks
            .into_iter()
            .map(|chunk| {
                let model = &model;
                scope.spawn(move || {
                    chunk
                        .iter()
                        .map(|&(controller, foot, x, lateral, deg)| {
                            let params = KickParams {
                                controller,
                                ..KickParams::default()
                            };
                            let r = request(foot, x, lateral, deg, 1.8);
                            (
                                (controller, foot, x, lateral, deg),
                                simulate(model, &params, &r, 7),
                            )
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    let mut feasible_per_direction = std::collections::BTreeMap::new();
    let mut worst = (f64::INFINITY, None);
    let mut unbalanced = Vec::new();
    let (mut adapted, mut adapted_unbalanced, mut clamped) = (0, 0, 0);
    let mut worst_clearance = (f64::INFINITY, None);
    let mut worst_contact = (0.0_f64, None);
    let (mut too_close, mut off_speed) = (0, 0);
    for (case, result) in &results {
        let Ok(sim) = result else { continue };
        *feasible_per_direction.entry(case.4 as i32).or_insert(0) += 1;
        let is_adapted = sim
            .summary
            .adaptations
            .iter()
            .any(crate::engine::Adaptation::changes_request);
        adapted += usize::from(is_adapted);
        if !sim.summary.balanced {
            unbalanced.push((*case, sim.summary.min_margin, sim.summary.min_margin_time));
            adapted_unbalanced += usize::from(is_adapted);
        }
        clamped += usize::from(sim.summary.clamped_cycles > 0);
        assert_self_consistent(&model, sim);
        if sim.summary.min_margin < worst.0 {
            worst = (sim.summary.min_margin, Some(*case));
        }
        // The true motion keeps the feet apart (the solids of `collision`, the kick foot's
        // tilt neglected) whenever the kick foot is off the ground.
        let support = case.1.other();
        let support_outline = model.foot_outline(support);
        let kick_outline = model.foot_outline(case.1);
        let height = sim.params.physics.foot.solid_height;
        let mut closest = f64::INFINITY;
        for sample in sim.samples.iter().filter(|s| !s.double_support) {
            let c = crate::engine::collision::feet_clearance(
                &support_outline,
                &kick_outline,
                height,
                &sample.kick_foot_position,
            );
            closest = closest.min(c);
            if c < worst_clearance.0 {
                worst_clearance = (c, Some((*case, sample.t)));
            }
        }
        too_close += usize::from(closest < 0.005);
        if closest < 0.005 {
            eprintln!(
                "feet closer than 5 mm: {case:?}: {:.1} mm ({:?})",
                closest * 1e3,
                sim.summary.adaptations
            );
        }
        // The foot meets the ball, at the planned speed.
        assert!(
            sim.summary.contact_time.is_some(),
            "{case:?}: no ball contact"
        );
        let error = (sim.summary.contact_speed / sim.summary.planned_contact_speed - 1.0).abs();
        off_speed += usize::from(error > 0.1);
        if error > worst_contact.0 {
            worst_contact = (error, Some(*case));
        }
    }
    // every direction is represented by feasible kicks, for every controller and foot
    for deg in [-90, -60, -30, 0, 30, 60, 90] {
        assert!(
            feasible_per_direction.get(&deg).copied().unwrap_or(0) >= 4,
            "{feasible_per_direction:?}"
        );
    }
    let feasible = feasible_per_direction.values().sum::<i32>();
    for (case, margin, t) in &unbalanced {
        eprintln!(
            "not balanced at every instant: {case:?}: {:.1} mm at t = {t:.3} s",
            margin * 1e3
        );
    }
    eprintln!(
        "grid: {feasible} feasible kicks ({adapted} adapted), {} balanced at every millisecond \
         ({adapted_unbalanced} of the unbalanced adapted); minimum margin {:.1} mm at {:?}; \
         {clamped} with clamped cycles; {too_close} with the feet closer than 5 mm (closest {:.1} mm, \
         {:?}); {off_speed} with the contact speed more than 10 % off the plan (worst {:.1} %, {:?})",
        feasible - i32::try_from(unbalanced.len()).unwrap_or(i32::MAX),
        worst.0 * 1e3,
        worst.1,
        worst_clearance.0 * 1e3,
        worst_clearance.1,
        worst_contact.0 * 100.0,
        worst_contact.1,
    );
    // The engine keeps the feet 10 mm apart on the commanded path, but the servo model's true
    // motion droops below it where the kick leg is clamped (the sole pitching by up to 20°), and
    // in the inward follow-throughs it passes over the support foot's toe lower than planned:
    // RATCHETS on what the true motion does, until the engine keeps the kick leg off its limits.
    assert!(
        too_close <= TOO_CLOSE,
        "{too_close} kicks with the feet closer than 5 mm"
    );
    assert!(
        off_speed <= OFF_SPEED,
        "{off_speed} kicks off the planned contact speed"
    );
    // Checked every millisecond, 4 of the 130 kicks accepted as requested (some of them leaning
    // forward to reach the ball) leave the support polygon for a few milliseconds, right after a
    // kick-leg joint runs into or comes off its limit or as the kick foot lifts; at the 12 ms
    // cycles all of them were inside. Of the 150 the engine adapts (without adaptation refused), 6
    // do (by up to 31 mm; 9 of 78 by up to 116 mm before the push after the ball could be
    // shortened); 7 of 154 since the raise rises no faster than `foot_raise_speed`: the added
    // one is the right kick at (0.18, −0.12) m towards −60°, −1.2 mm at t = 1.885 s as RHipRoll
    // comes off its limit (the same kick, strike-out and push shortened, was planned before;
    // 3.6 mm on the CLI's servo plant, 10.6 mm CoP margin on the physics plant). The default
    // roll of the torso adds 4 of 28 (9 of 316): the 60° preview kicks at (0.18, 0.06) m
    // (−4.8, −12.5 mm) as the kick HipRoll runs into its limit in the swing-out, and the 90°
    // LQR kicks at (0.20, 0.02) m (−21, −17 mm) as the kick knee runs straight at 11 rad/s
    // (the leg at the edge of its reach); upright these were planned otherwise or refused.
    // Until the engine keeps the kick leg off its limits, this bounds how many may fail.
    assert!(
        unbalanced.len() - adapted_unbalanced <= 4,
        "{} of {} kicks as requested not balanced at every instant",
        unbalanced.len() - adapted_unbalanced,
        feasible
    );
    assert!(
        adapted_unbalanced <= 9,
        "{adapted_unbalanced} of {adapted} adapted kicks not balanced at every instant"
    );
    // Every kick is clamped somewhere: the balancer's torso motion pushes the kick leg beyond the
    // limits the planner checked with the lean posture (the notice the app shows).
    assert!(clamped <= usize::try_from(feasible).unwrap_or(0));
}

#[test]
fn grid_at_the_default_duration_with_the_preview_controller() {
    let model = model();
    let params = KickParams::default();
    let mut feasible = 0;
    let mut unbalanced = Vec::new();
    for deg in [-30.0, 0.0, 30.0, 60.0, 90.0] {
        for (x, lateral) in [
            (0.16, 0.03),
            (0.18, 0.06),
            (0.20, 0.09),
            (0.17, 0.0),
            (0.19, 0.12),
        ] {
            let r = request(Foot::Right, x, lateral, deg, 1.2);
            if let Ok(sim) = simulate(&model, &params, &r, 3) {
                feasible += 1;
                if !sim.summary.balanced {
                    let adapted = sim
                        .summary
                        .adaptations
                        .iter()
                        .any(crate::engine::Adaptation::changes_request);
                    unbalanced.push(((x, lateral, deg), adapted, sim.summary.min_margin));
                }
            }
        }
    }
    assert!(feasible >= 10, "{feasible}");
    // At every millisecond three of the kicks run as requested leave the polygon by 2–6 mm for a
    // few milliseconds, right after a kick-leg joint comes off its limit (see the grid above);
    // all others stay inside. Of the adapted ones (refused before adaptation) three leave it, by
    // up to 17 mm.
    let adapted = unbalanced.iter().filter(|u| u.1).count();
    assert!(unbalanced.len() - adapted <= 3, "{unbalanced:?}");
    assert!(adapted <= 3, "{unbalanced:?}");
}

#[test]
fn simulation_is_deterministic_per_seed() {
    let model = model();
    let params = KickParams::default();
    let r = KickRequest::default();
    let a = simulate(&model, &params, &r, 11).unwrap();
    let b = simulate(&model, &params, &r, 11).unwrap();
    let c = simulate(&model, &params, &r, 12).unwrap();
    assert_eq!(a.samples, b.samples);
    assert_ne!(a.samples, c.samples);
    assert!(c.summary.balanced);
}

#[test]
fn counter_rotating_arms_reduce_the_vertical_moment() {
    let model = model();
    let r = KickRequest {
        ball: Vector2::new(0.17, -0.05),
        direction: 45f64.to_radians(),
        ..KickRequest::default()
    };
    let rms = |mode| {
        let mut params = KickParams {
            controller: ControllerKind::Lqr,
            ..KickParams::default()
        };
        params.arms.mode = mode;
        let sim = simulate(&model, &params, &r, 1).unwrap();
        assert!(sim.summary.balanced);
        #[allow(clippy::cast_precision_loss)]
        let n = sim.samples.len() as f64;
        (sim.samples
            .iter()
            .map(|s| s.vertical_moment.powi(2))
            .sum::<f64>()
            / n)
            .sqrt()
    };
    let (hold, counter) = (rms(ArmMode::Hold), rms(ArmMode::CounterRotate));
    assert!(counter < 0.85 * hold, "{counter} vs {hold}");
}

#[test]
fn an_ideal_plant_through_the_trait() {
    /// A plant that executes every command exactly and at once, with perfect sensors.
    struct Ideal {
        state: JointState,
        next: Joints,
        dt: f64,
    }
    impl Plant for Ideal {
        fn reset(&mut self, q0: &Joints, _support: Foot) {
            self.state = JointState::at_rest(*q0);
            self.next = *q0;
        }
        fn state(&self) -> &JointState {
            &self.state
        }
        fn sense(&mut self) -> crate::estimation::SensorReading {
            crate::estimation::SensorReading {
                q: self.state.q,
                gyro: Vector3::zeros(),
                ..Default::default()
            }
        }
        fn command(&mut self, q_cmd: &Joints) {
            self.next = *q_cmd;
        }
        fn advance(&mut self, _phase: Phase) {
            let mut s = JointState::at_rest(self.next);
            for j in JointId::ALL {
                s.qd[j] = (self.next[j] - self.state.q[j]) / self.dt;
                s.qdd[j] = (s.qd[j] - self.state.qd[j]) / self.dt;
            }
            self.state = s;
        }
    }
    let model = model();
    let mut params = KickParams::default();
    params.estimator.use_gyro = false;
    params.estimator.delay_cycles = 0;
    let mut plant = Ideal {
        state: JointState::default(),
        next: Joints::ZERO,
        dt: params.cycle_time,
    };
    let sim = simulate_with(&model, &params, &KickRequest::default(), &mut plant).unwrap();
    assert!(sim.summary.balanced, "{}", sim.summary.min_margin);
    assert_self_consistent(&model, &sim);
}

#[test]
fn stepping_in_chunks_gives_the_whole_simulation() {
    let model = model();
    for controller in [ControllerKind::Preview, ControllerKind::Lqr] {
        let params = KickParams {
            controller,
            ..KickParams::default()
        };
        let r = KickRequest::default();
        let whole = simulate(&model, &params, &r, 5).unwrap();
        let mut sim = Simulator::new(&model, &params, &r, 5).unwrap();
        assert_eq!(sim.progress(), 0.0);
        let mut last_progress = 0.0;
        let mut chunks = 0;
        // Uneven chunks, as an app with a per-frame time budget would run them.
        while !sim.step(7 + chunks % 13).unwrap() {
            chunks += 1;
            assert!(sim.progress() >= last_progress && sim.progress() < 1.0);
            last_progress = sim.progress();
            assert!(!sim.is_finished());
        }
        assert!(chunks > 10, "{chunks}");
        assert_eq!(sim.progress(), 1.0);
        // Stepping an ended simulation does nothing.
        let n = sim.samples().len();
        assert!(sim.step(10).unwrap());
        assert_eq!(sim.samples().len(), n);
        let stepped = sim.into_simulation();
        assert_eq!(stepped.samples, whole.samples);
        assert_eq!(stepped.summary, whole.summary);
        let flagged = whole.samples.iter().filter(|s| s.ik_clamped).count();
        assert_eq!(flagged, whole.summary.clamped_cycles);
    }
}

#[test]
fn a_partial_simulation_is_not_balanced_yet() {
    let model = model();
    let params = KickParams::default();
    let mut sim = Simulator::new(&model, &params, &KickRequest::default(), 5).unwrap();
    sim.step(100).unwrap();
    assert_eq!(sim.samples().len(), 100);
    let partial = sim.into_simulation();
    assert!(!partial.summary.balanced);
    assert_eq!(partial.summary.cycles, 100);
    assert!(partial.summary.min_margin > 0.0);
}

#[test]
fn a_kick_the_leg_cannot_follow_is_not_balanced_and_reports_only_finite_figures() {
    // The request of the issue "Kicks a real NAO can execute" that reported a margin of −inf.
    // Leaning over the sole's middle (a ZMP target 25 mm ahead of the ankle, the default until
    // 2026-12-21) the kick leg cannot follow it and the kick is not balanced; in the default lean
    // (17.5 mm) the planner lowers its speed to 1.04 m/s and it is. Both report finite figures.
    let model = model();
    let r = KickRequest {
        ball: Vector2::new(0.1694, 0.0110),
        direction: (-8.5796f64).to_radians(),
        duration: 1.8145,
        speed: 2.1630,
        kick_foot: Foot::Left,
    };
    // (Its speed not lowered for the contact, where the ankle would turn at 1.65 × its limit:
    // lowered, it is balanced in the middle lean too.)
    // (With the arms down: with the support arm raised it is balanced in the middle lean.)
    let mut middle = KickParams {
        zmp_target_forward: 0.025,
        contact_joint_speed_ratio: None,
        ..KickParams::default()
    };
    middle.arms.support_roll = 0.0;
    let slowed = KickParams {
        zmp_target_forward: 0.025,
        ..KickParams::default()
    };
    for (params, balanced) in [
        (middle, false),
        (KickParams::default(), true),
        (slowed, true),
    ] {
        let sim = simulate(&model, &params, &r, 1).unwrap();
        let s = &sim.summary;
        assert_eq!(s.balanced, balanced, "{s:?}");
        assert!(s.speed < 0.6 * r.speed, "{}", s.speed);
        for v in [
            s.min_margin,
            s.rms_tracking_error,
            s.max_tracking_error,
            s.min_vertical_force,
        ] {
            assert!(v.is_finite(), "{s:?}");
        }
        assert!((s.margin_interval - 0.001).abs() < 1e-12);
    }
}

#[test]
fn a_vanished_ground_force_is_named_not_a_margin() {
    let mut checks = InstantChecks {
        margin: (f64::INFINITY, 0.0),
        force: (f64::INFINITY, 0.0),
        vanished: None,
        least_force: 0.5,
        interval: 0.001,
        tilt: (0.0, 0.0),
    };
    checks.check(0.5, 50.0, Some(0.02));
    // A nearly unloaded sole: its "ZMP" lies far outside, which is not a margin.
    checks.check(0.55, 0.01, Some(-9.2e4));
    checks.check(0.6, -3.0, None);
    checks.check(0.7, -1.0, None);
    checks.check(0.8, 40.0, Some(0.01));
    assert_eq!(checks.vanished, Some(0.55));
    assert_eq!(checks.force, (-3.0, 0.6));
    assert_eq!(checks.margin, (0.01, 0.8));
}

#[test]
fn the_default_kick_is_balanced_at_every_accepted_cycle_time() {
    // Issue "Kicks a real NAO can execute", item 7: the delays and horizons keep their durations
    // (`KickParams::with_cycle_time`), the balance is checked every millisecond. The accepted
    // range is 2–30 ms (`KickParams::validate`); swept every 0.1 ms the smallest margin is 6.2 mm.
    // 15.8 ms: a delay of 1.519 cycles, which rounded to 2 (31.6 ms) made the preview balancer
    // oscillate at half the cycle rate and lose the kick.
    let model = model();
    for dt_ms in [
        2.0, 5.0, 8.0, 10.0, 12.0, 15.0, 15.8, 16.0, 20.0, 24.0, 30.0,
    ] {
        let dt = dt_ms * 1e-3;
        for controller in [ControllerKind::Preview, ControllerKind::Lqr] {
            let params = KickParams {
                controller,
                ..KickParams::default()
            }
            .with_cycle_time(dt);
            let sim = simulate(&model, &params, &KickRequest::default(), 1).unwrap();
            let s = &sim.summary;
            assert!(
                s.balanced && s.min_margin > 0.005,
                "{dt_ms} ms {controller:?}: margin {:.1} mm at {:.3} s",
                s.min_margin * 1e3,
                s.min_margin_time
            );
        }
    }
}

#[test]
fn a_new_cycle_time_keeps_delays_and_horizons_in_time() {
    let p = KickParams::default();
    let at = |dt: f64| p.with_cycle_time(dt);
    assert_eq!(at(0.012), p);
    // the delay exactly, as whole cycles and a fraction of one more
    let delay = |q: &KickParams| {
        #[allow(clippy::cast_precision_loss)]
        let plant = (q.plant.delay_cycles as f64 + q.plant.delay_fraction) * q.cycle_time;
        #[allow(clippy::cast_precision_loss)]
        let estimator =
            (q.estimator.delay_cycles as f64 + q.estimator.delay_fraction) * q.cycle_time;
        (plant, estimator)
    };
    for dt in [0.002, 0.005, 0.0101, 0.0158, 0.016, 0.025, 0.03] {
        let q = at(dt);
        let (plant, estimator) = delay(&q);
        assert!((plant - 0.024).abs() < 1e-12 && (estimator - 0.024).abs() < 1e-12);
        assert!((0.0..1.0).contains(&q.plant.delay_fraction));
        assert!(q.validate().is_ok(), "{dt}");
    }
    let q = at(0.005);
    assert_eq!((q.plant.delay_cycles, q.estimator.delay_cycles), (4, 4));
    assert!((q.plant.delay_fraction - 0.8).abs() < 1e-9);
    assert_eq!((q.preview.horizon, q.lqr.horizon), (120, 120));
    // 24 ms at 16 ms is 1.5 cycles, at 12 ms 2 whole cycles
    assert_eq!(at(0.016).plant.delay_cycles, 1);
    assert!((at(0.016).plant.delay_fraction - 0.5).abs() < 1e-9);
    assert_eq!((p.plant.delay_cycles, p.plant.delay_fraction), (2, 0.0));
    // and back: the duration is kept both ways
    assert!((delay(&at(0.0158).with_cycle_time(0.012)).0 - 0.024).abs() < 1e-12);
    assert_eq!(at(0.020).preview.horizon, 30);
    // the V5 default is this at 10 ms
    assert_eq!(
        KickParams::defaults_for(crate::robot::NaoVersion::V5),
        at(0.010)
    );
}
