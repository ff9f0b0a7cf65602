//! The app, headless on wgpu (egui_kittest): start-up, designer drags, plot selection, refused
//! edits and imports, and snapshots of the main views (`UPDATE_SNAPSHOTS=1` rewrites them).
#![allow(clippy::float_cmp)] // values passed through unchanged must compare exactly

mod support;

use egui_kittest::kittest::Queryable as _;
use kick_core::Foot;
use kick_core::engine::SearchStage;
use kick_studio::ball_search::SearchState;
use kick_studio::design::Design;
use kick_studio::plots::PlotKind;
use kick_studio::run::{Controller, RunSource};
use nalgebra::Vector2;

/// Whether two values are the same, NaN included (the ZMP of a falling robot is NaN where the
/// vertical ground force vanishes): compared by their debug text, which prints every bit.
fn same<T: std::fmt::Debug + ?Sized>(a: &T, b: &T) -> bool {
    format!("{a:?}") == format!("{b:?}")
}

#[test]
fn starts_with_the_default_design_and_its_simulation() {
    let harness = support::app(0.0);
    let app = harness.state();
    assert_eq!(app.design, Design::default());
    assert!(app.has_3d(), "the wgpu renderer was not set up");
    let plan = app.outcome.plan().expect("the default kick is feasible");
    // The torso rolled over the support foot (upright its hip would work at 0.96 × its effort
    // limit), its speed reduced to stay within the leg's reach (eq. 7), and the notice line
    // says so.
    assert!(plan.speed_reduced && plan.speed < 0.9 * plan.requested_speed);
    assert!(matches!(
        app.outcome.adaptations.first(),
        Some(kick_core::engine::Adaptation::TorsoRolled { .. })
    ));
    harness.get_by_label_contains("Speed reduced from 1.000 to 0.840 m/s");
    let runs = app.outcome.runs();
    assert_eq!(runs.len(), 1);
    let run = &runs[0];
    assert_eq!(run.source, RunSource::Simulation(Controller::Preview));
    assert!(run.duration() > plan.duration());
    assert!(run.phases.len() >= 8, "{:?}", run.phases);
    assert!(run.samples.iter().all(|s| s.zmp_ref.is_some()));
    // The series are labelled as what they are, in the 3D header and next to the plots.
    let label = run.label();
    assert!(label.contains("physics plant"), "{label}");
    assert_eq!(harness.query_all_by_label(&label).count(), 2);
    // The physics verdict is in the notices.
    harness.get_by_label_contains("cart-table preview, physics: ");
    assert!(run.physics.is_some() && run.ball_path.len() > 100);
    assert!(run.samples.iter().all(|s| s.world.is_some()));
    harness.get_by_label("Kick request");
    harness.get_by_label("designer top view");
    harness.get_by_label("3D view");
    // The plan's effort: the fastest joint and the hardest-working motor, as the engine found them.
    let (speed, torque) = harness.state().outcome.effort.expect("an executed plan");
    harness.get_by_label(&format!(
        "{} {:.2}× its speed limit",
        speed.joint.name(),
        speed.ratio
    ));
    harness.get_by_label_contains(&format!(
        "{} {:.2} N·m",
        torque.joint.name(),
        torque.torque.abs()
    ));
    assert!(torque.ratio > 0.5 && torque.ratio < 2.0, "{torque:?}");
}

#[test]
fn dragging_the_ball_moves_it_and_replans() {
    let mut harness = support::app(0.0);
    let before = harness.state().outcome.plan().copied().expect("feasible");
    let (from, scale) = {
        let app = harness.state();
        let t = app.designer.transform();
        (
            t.to_screen(&app.design.request.ball),
            app.designer.view.scale,
        )
    };
    assert!(
        harness.state().designer.rect.contains(from),
        "the ball is off-screen"
    );
    // 20 points to the left on screen is 20/scale metres towards +y; 13 up is +x.
    let to = from + egui::vec2(-20.0, -13.0);
    support::drag(&mut harness, from, to, 5);
    let app = harness.state();
    let ball = app.design.request.ball;
    let expected = before.request.ball + Vector2::new(13.0, 20.0) / f64::from(scale);
    assert!(
        (ball - expected).norm() < 2e-4,
        "ball {ball} expected {expected}"
    );
    // The plan followed the ball: new contact origin and reference points, same direction.
    let after = app.outcome.plan().expect("still feasible");
    assert_eq!(after.request.ball, ball);
    let moved = after.ball_contact_origin - before.ball_contact_origin;
    assert!((moved.xy() - (ball - before.request.ball)).norm() < 1e-9);
    assert_ne!(after.reference_points[2], before.reference_points[2]);
    assert_eq!(after.request.direction, before.request.direction);
    // The URL fragment (web) encodes the new ball in mm.
    let fragment = app.design.to_fragment();
    let decoded = Design::from_fragment(&fragment).expect("the fragment reads back");
    assert!((decoded.request.ball - ball).norm() < 1e-9, "{fragment}");
}

#[test]
fn a_ball_grabbed_off_centre_keeps_its_offset() {
    let mut harness = support::app(0.0);
    let (centre, ball, scale) = {
        let app = harness.state();
        let t = app.designer.transform();
        (
            t.to_screen(&app.design.request.ball),
            app.design.request.ball,
            app.designer.view.scale,
        )
    };
    let from = centre + egui::vec2(15.0, 10.0);
    support::drag(&mut harness, from, from + egui::vec2(0.0, -24.0), 4);
    let moved = harness.state().design.request.ball - ball;
    let expected = Vector2::new(24.0, 0.0) / f64::from(scale);
    assert!(
        (moved - expected).norm() < 2e-4,
        "moved {moved}, expected {expected}"
    );
}

#[test]
fn dragging_the_direction_handle_turns_the_kick() {
    let mut harness = support::app(0.0);
    let (from, ball) = {
        let app = harness.state();
        let t = app.designer.transform();
        (
            app.designer.handle_position(&app.design),
            t.to_screen(&app.design.request.ball),
        )
    };
    assert!(
        harness.state().designer.rect.contains(from),
        "the handle is off-screen"
    );
    // Move the handle to the upper left of the ball: 30° towards +y (left; screen up is +x).
    let rect_before = harness.state().designer.rect;
    let r = from.distance(ball);
    let (sin, cos) = 30f32.to_radians().sin_cos();
    let to = ball + egui::vec2(-sin, -cos) * r;
    support::drag_held(&mut harness, from, to, 6);
    // The designer did not move during the drag (the messages above keep their height while the
    // pointer is down, even when the kick under the handle has other messages).
    assert_eq!(harness.state().designer.rect, rect_before);
    support::release(&mut harness, to);
    let app = harness.state();
    let direction = app.design.request.direction.to_degrees();
    assert!((direction - 30.0).abs() < 1.0, "{direction}");
    let plan = app.outcome.plan().expect("a 30° kick is feasible");
    assert!((plan.direction.y.atan2(plan.direction.x).to_degrees() - direction).abs() < 1e-9);
}

#[test]
fn dragging_the_background_pans_the_designer_only() {
    let mut harness = support::app(0.0);
    let (design, centre) = (harness.state().design, harness.state().designer.view.centre);
    let rect = harness.state().designer.rect;
    let from = rect.left_bottom() + egui::vec2(40.0, -40.0);
    support::drag(&mut harness, from, from + egui::vec2(30.0, 0.0), 3);
    let app = harness.state();
    assert_eq!(app.design, design);
    assert!(
        (app.designer.view.centre[1] - centre[1] - 30.0 / f64::from(app.designer.view.scale)).abs()
            < 1e-6
    );
}

#[test]
fn plot_selection_switches_the_plots() {
    let mut harness = support::app(1.5);
    harness.get_by_label(PlotKind::Zmp.heading());
    for kind in [
        PlotKind::Com,
        PlotKind::KickLegJoints,
        PlotKind::FootSpeed,
        PlotKind::Zmp,
    ] {
        harness.get_by_label(kind.label()).click();
        harness.run();
        assert_eq!(harness.state().ui.plot, kind);
        harness.get_by_label(kind.heading());
        for other in PlotKind::ALL.iter().filter(|k| **k != kind) {
            assert!(
                harness.query_by_label(other.heading()).is_none(),
                "{other:?} still shown"
            );
        }
    }
}

#[test]
fn the_controller_switch_re_simulates_and_overlays() {
    let mut harness = support::app(0.0);
    let preview = harness.state().outcome.runs()[0].clone();
    // One switch, in the balance panel.
    assert_eq!(harness.query_all_by_label("LQR").count(), 1);
    harness
        .query_all_by_label("LQR")
        .next()
        .expect("the LQR switch")
        .click();
    harness.run();
    let app = harness.state();
    assert_eq!(app.ui.controller, Controller::Lqr);
    let runs = app.outcome.runs();
    assert_eq!(runs.len(), 1);
    assert_eq!(runs[0].source, RunSource::Simulation(Controller::Lqr));
    assert!(!same(&runs[0].samples, &preview.samples));
    let label = runs[0].label();
    assert_eq!(harness.query_all_by_label(&label).count(), 2);

    harness.get_by_label("overlay both controllers").click();
    harness.run();
    let runs = harness.state().outcome.runs();
    assert_eq!(runs.len(), 2);
    assert_eq!(runs[0].source, RunSource::Simulation(Controller::Lqr));
    assert_eq!(runs[1].source, RunSource::Simulation(Controller::Preview));
    assert!(
        same(&runs[1].samples, &preview.samples),
        "the simulation is deterministic"
    );
}

#[test]
fn the_kinematic_preview_stands_in_when_the_engine_refuses() {
    // A kick the planner accepts but the engine refuses (the kick leg cannot follow it within
    // its joint limits): far out to the side, kicked outwards.
    let setup = kick_studio::run::RobotSetup::nao_v6().unwrap();
    let mut refused = None;
    'search: for lateral_mm in [60, 80, 100, 120, 140] {
        for deg in [-90, -75, -60, 60, 75, 90] {
            let mut design = Design::default();
            design.request.ball = Vector2::new(0.15, -f64::from(lateral_mm) * 1e-3);
            design.request.direction = f64::from(deg).to_radians();
            let Ok(plan) = kick_core::plan(&design.request, &design.params) else {
                continue;
            };
            let params = kick_core::engine::KickParams {
                planner: design.params,
                derive_planner_geometry: false,
                ..Default::default()
            };
            if kick_core::engine::KickEngine::new(&setup.model, &params, &design.request).is_err() {
                refused = Some((design, plan));
                break 'search;
            }
        }
    }
    let (design, plan) = refused.expect("some planned kick is refused by the engine");
    let runs = kick_studio::run::simulate(
        &setup,
        &design,
        &plan,
        &kick_studio::run::RunRequest::default(),
    )
    .unwrap();
    assert_eq!(runs.len(), 1);
    assert_eq!(runs[0].source, RunSource::KinematicPreview);
    let note = runs[0].note.as_deref().unwrap_or_default();
    assert!(note.contains("refused this kick"), "{note}");

    // The app shows it, labelled, with the controller switch disabled.
    let mut harness = support::app(0.0);
    harness.state_mut().design = design;
    harness.run();
    let app = harness.state();
    assert_eq!(app.outcome.runs()[0].source, RunSource::KinematicPreview);
    assert_eq!(
        harness
            .query_all_by_label(RunSource::KinematicPreview.label())
            .count(),
        2
    );
    harness.get_by_label_contains(
        "The engine refuses this kick (its violation is drawn in the designer): ",
    );
    // The designer draws the violation on the planner's curve, and says what it is.
    let refusal = harness
        .state()
        .outcome
        .refusal
        .clone()
        .expect("the engine's refusal is kept for the designer");
    assert!(
        matches!(
            refusal,
            kick_core::engine::EngineError::KickLegLimit { .. }
                | kick_core::engine::EngineError::FeetCollide { .. }
                | kick_core::engine::EngineError::KickLegReach { .. }
        ),
        "{refusal}"
    );
    support::pause(&mut harness, 0.0);
    harness.snapshot_options("app_refused", &support::snapshot_options());
}

#[test]
fn a_budgeted_simulation_spreads_over_frames_and_gives_the_same_runs() {
    let mut harness = support::app(0.0);
    let before = harness.state().outcome.runs()[0].clone();
    harness.state_mut().simulation_budget = Some(std::time::Duration::from_millis(1));
    harness.state_mut().ui.overlay = true;
    let mut design = harness.state().design;
    design.request.ball.x -= 0.01;
    harness.state_mut().design = design;
    harness.step();
    // The moved kick's speed is lowered for the servos, a search of a few plans spread over
    // frames like the simulation (in an unoptimised build it outlasts the first frame).
    let mut searching = 0;
    while harness.state().plan_search_progress().is_some() {
        harness.step();
        searching += 1;
        assert!(searching < 100, "the plan search does not finish");
    }
    {
        let app = harness.state();
        // The plan follows at once; the views keep the previous runs until the new ones are done.
        assert_eq!(
            app.outcome.plan().unwrap().request.ball,
            design.request.ball
        );
        assert!(app.outcome.runs_are_stale());
        assert!(same(&app.outcome.runs()[0].samples, &before.samples));
        assert!(app.simulation_progress().is_some());
    }
    harness.step();
    // In the 3D header and next to the plots.
    assert_eq!(
        harness
            .query_all_by_label_contains("simulating the new design")
            .count(),
        2
    );
    let mut frames: u32 = 2;
    while harness.state().outcome.runs_are_stale() {
        harness.step();
        frames += 1;
        assert!(frames < 2000, "the simulation does not finish");
    }
    assert!(frames > 3, "{frames} frames: the budget was not applied");
    let app = harness.state();
    assert!(app.simulation_progress().is_none());
    // One engine slice per frame (egui may run a frame's UI twice, for a sizing pass), but
    // for the frame after the edit: the physics plant waits while a design is being edited.
    assert!(
        app.stats.simulate_frames + 1 >= frames,
        "{}",
        app.stats.simulate_frames
    );
    let setup = kick_studio::run::RobotSetup::nao_v6().unwrap();
    let plan = kick_core::plan(&design.request, &design.params).unwrap();
    let request = kick_studio::run::RunRequest {
        controller: Controller::Preview,
        overlay: true,
        plant: kick_studio::run::PlantChoice::Physics,
    };
    let expected = kick_studio::run::simulate(&setup, &design, &plan, &request).unwrap();
    assert!(same(app.outcome.runs(), expected.as_slice()));
    assert_eq!(
        app.stats.simulate_cycles,
        expected.iter().map(|r| r.samples.len()).sum::<usize>()
    );
}

#[test]
fn the_physics_waits_while_the_ball_is_dragged_and_simulates_the_design_let_go_of() {
    let mut harness = support::app(0.0);
    harness.state_mut().simulation_budget = Some(kick_studio::app::SIMULATION_BUDGET);
    let (from, scale) = {
        let app = harness.state();
        (
            app.designer.transform().to_screen(&app.design.request.ball),
            app.designer.view.scale,
        )
    };
    // 20 points towards the kick hip (+y) and 10 forward, held.
    let to = from + egui::vec2(-20.0, -10.0);
    support::drag_held(&mut harness, from, to, 5);
    {
        let app = harness.state();
        let moved = app.design.request.ball - Design::default().request.ball;
        assert!(
            (moved - Vector2::new(10.0, 20.0) / f64::from(scale)).norm() < 2e-4,
            "{moved}"
        );
        // The plan follows the pointer; no physics run has started for any design of the drag.
        assert_eq!(
            app.outcome.plan().unwrap().request.ball,
            app.design.request.ball
        );
        assert!(app.outcome.runs_are_stale());
        assert!(app.simulation_progress().is_none());
    }
    harness.event(egui::Event::PointerButton {
        pos: to,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    let mut frames = 0;
    while harness.state().outcome.runs_are_stale() {
        harness.step();
        frames += 1;
        assert!(frames < 2000, "the simulation does not finish");
    }
    // One physics run, of the design let go of.
    let app = harness.state();
    assert!(frames > 3, "{frames} frames: the budget was not applied");
    let setup = kick_studio::run::RobotSetup::nao_v6().unwrap();
    let plan = app.outcome.plan().unwrap();
    let expected =
        kick_studio::run::simulate(&setup, &app.design, plan, &app.outcome.request).unwrap();
    assert!(same(app.outcome.runs(), expected.as_slice()));
    assert_eq!(
        app.stats.simulate_cycles,
        expected.iter().map(|r| r.samples.len()).sum::<usize>()
    );
}

#[test]
fn a_drag_over_refused_designs_searches_for_a_nearby_kick_in_frame_slices() {
    // 50° at the default ball with the torso upright (the balance setting "torso roll" at 0°)
    // is refused after the whole search of the adaptations (864 candidates, about 20 ms
    // natively, some 3 × that in the browser): a drag frame must not run it.
    let mut harness = support::app(0.0);
    let mut d = harness.state().design;
    d.request.direction = 50f64.to_radians();
    d.request.duration = 0.9;
    d.balance.torso_roll = 0.0;
    harness.state_mut().propose(d, "test");
    support::pause(&mut harness, 0.0);
    harness.state_mut().simulation_budget = Some(kick_studio::app::SIMULATION_BUDGET);
    let from = {
        let app = harness.state();
        assert!(app.outcome.plan().is_none());
        app.designer.transform().to_screen(&app.design.request.ball)
    };
    // 2 points inward (+y) and 2 back, held: refused at every position on the way, after
    // the whole search (a ball 30 mm inward is the nearest that works).
    let to = from + egui::vec2(-2.0, 2.0);
    support::drag_held(&mut harness, from, to, 5);
    {
        let app = harness.state();
        let Some(SearchStage::Adapting { tried, all }) = app.plan_search_progress() else {
            panic!("the search of the adaptations still runs");
        };
        assert!(
            tried < all,
            "{tried} of {all} candidates in the drag's frame"
        );
        assert!(app.ball_search().is_none());
        assert!(app.simulation_progress().is_none());
        harness.get_by_label_contains("Looking for a nearby kick the engine can execute");
    }
    harness.event(egui::Event::PointerButton {
        pos: to,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    let mut frames = 0;
    while harness.state().plan_search_progress().is_some() {
        harness.step();
        frames += 1;
        assert!(frames < 100, "the search does not finish");
    }
    let app = harness.state();
    let setup = kick_studio::run::RobotSetup::nao_v6().unwrap();
    let params = app
        .design
        .kick_params(kick_core::engine::ControllerKind::Preview);
    let expected = kick_core::engine::plan_kick(&setup.model, &params, &app.design.request);
    assert!(expected.is_err(), "{:?}", app.design.request.ball);
    assert_eq!(app.outcome.plan.as_ref().err(), expected.as_ref().err());
    harness.get_by_label_contains("Infeasible request");
}

#[test]
fn the_kick_foot_switch_mirrors_the_design() {
    let mut harness = support::app(0.0);
    harness.get_by_label("left").click();
    harness.run();
    let app = harness.state();
    assert_eq!(app.design.request.kick_foot, Foot::Left);
    assert!(app.design.request.ball.y > 0.0);
    assert_eq!(app.outcome.runs()[0].support, Foot::Right);
}

#[test]
fn balance_settings_retune_the_simulation() {
    let mut harness = support::app(0.0);
    // The panel shows the controller tuning and the cycle time.
    for label in ["cycle time ΔT", "preview N", "LQR β pitch", "LQR horizon k"] {
        harness.get_by_label(label);
    }
    let before = harness.state().outcome.runs()[0].clone();
    assert!((before.samples[1].t - before.samples[0].t - 0.012).abs() < 1e-9);
    // A 10 ms cycle: the simulation is re-run with it.
    let mut d = harness.state().design;
    d.balance.cycle_time = 0.010;
    harness.state_mut().propose(d, "cycle time ΔT");
    harness.run();
    let run = harness.state().outcome.runs()[0].clone();
    assert_eq!(harness.state().design.balance.cycle_time, 0.010);
    assert!((run.samples[1].t - run.samples[0].t - 0.010).abs() < 1e-9);
    assert!(run.source.is_simulation());
    // A different preview weight changes the motion.
    let mut d = harness.state().design;
    d.balance.preview.r_jerk = 1e-7;
    harness.state_mut().propose(d, "preview R");
    harness.run();
    let softer = harness.state().outcome.runs()[0].clone();
    assert_ne!(softer.samples, run.samples);
    // Out of range: refused with the engine's reason, the design kept.
    let kept = harness.state().design;
    let mut bad = kept;
    bad.balance.lqr.horizon = 0;
    harness.state_mut().propose(bad, "LQR horizon k");
    harness.run();
    let app = harness.state();
    assert_eq!(app.design, kept);
    let notice = app.notice.as_ref().expect("a notice");
    assert!(
        notice.error && notice.text.contains("horizon"),
        "{}",
        notice.text
    );
    // The URL fragment carries the settings.
    assert!(app.design.to_fragment().contains("b.cycle=10"));
}

#[test]
fn invalid_values_are_refused_with_the_reason() {
    let mut harness = support::app(0.0);
    let design = harness.state().design;
    let mut bad = design;
    bad.params.kick_height = -0.005;
    harness.state_mut().propose(bad, "kick height");
    harness.run();
    let app = harness.state();
    assert_eq!(app.design, design, "the invalid value was applied");
    let notice = app.notice.as_ref().expect("a notice");
    assert!(
        notice.error && notice.text.contains("kick_height"),
        "{}",
        notice.text
    );
    harness.get_by_label_contains("value refused");
}

#[test]
fn infeasible_requests_show_the_engine_error() {
    let mut harness = support::app(0.0);
    let mut d = harness.state().design;
    d.request.duration = 0.15;
    harness.state_mut().propose(d, "duration");
    harness.run();
    let app = harness.state();
    assert_eq!(app.design.request.duration, 0.15);
    let error = app
        .outcome
        .plan
        .as_ref()
        .expect_err("T = 0.15 s is too short")
        .to_string();
    assert!(error.contains("too short"), "{error}");
    harness.get_by_label(&format!("Infeasible request: {error}"));
}

#[test]
fn speed_reduction_is_reported() {
    let mut harness = support::app(0.0);
    let mut d = harness.state().design;
    d.request.duration = 1.2;
    d.request.speed = 2.5;
    harness.state_mut().propose(d, "speed");
    harness.run();
    let plan = harness
        .state()
        .outcome
        .plan()
        .copied()
        .expect("feasible at a lower speed");
    assert!(plan.speed_reduced && plan.speed < 2.5);
    harness.get_by_label_contains("Speed reduced from 2.500 to");
}

#[test]
fn malformed_imports_are_refused_and_the_design_kept() {
    let mut harness = support::app(0.0);
    let design = harness.state().design;
    harness.state_mut().import(
        "broken.json",
        "{\"format\": \"kick-studio-design\", \"version\": 1",
    );
    harness.run();
    assert_eq!(harness.state().design, design);
    harness.get_by_label_contains("broken.json was refused, the current design is kept");

    let mut other = design;
    other.request.ball = Vector2::new(0.18, -0.06);
    harness.state_mut().import("good.json", &other.to_json());
    harness.run();
    assert_eq!(harness.state().design, other);
}

#[test]
fn snapshot_default_design() {
    let mut harness = support::app(1.45);
    harness.snapshot_options("app_default", &support::snapshot_options());
}

#[test]
fn snapshot_left_kick_com_plot() {
    let mut harness = support::app(0.0);
    support::left_kick(&mut harness, PlotKind::Com);
    harness.snapshot_options("app_left_kick_com", &support::snapshot_options());
}

#[test]
fn snapshot_reduced_speed_foot_speed_plot() {
    let mut harness = support::app(0.0);
    let mut d = harness.state().design;
    d.request.direction = 30f64.to_radians();
    d.request.duration = 1.2;
    d.request.speed = 2.5;
    harness.state_mut().propose(d, "test");
    harness.state_mut().ui.plot = PlotKind::FootSpeed;
    support::pause(&mut harness, 1.3);
    harness.snapshot_options("app_reduced_speed", &support::snapshot_options());
}

#[test]
fn the_app_simulates_the_default_kick_bit_for_bit_as_the_command_line_does() {
    // The browser test compares the wasm app's digest with `kick simulate --digest` of the
    // default kick; natively the two must agree already.
    let setup = kick_studio::run::RobotSetup::nao_v6().unwrap();
    let design = Design::default();
    let plan = kick_core::plan(&design.request, &design.params).unwrap();
    let app_runs = kick_studio::run::simulate(
        &setup,
        &design,
        &plan,
        &kick_studio::run::RunRequest::default(),
    )
    .unwrap();
    let model = kick_core::robot::RobotModel::nao_v6();
    let params = kick_core::engine::KickParams::default();
    let request = kick_core::KickRequest::default();
    let plant = kick_physics::PhysicsPlant::new(&model, &params, &request, 1).unwrap();
    let cli = kick_core::sim::Simulator::with_plant(&model, &params, &request, plant)
        .unwrap()
        .run_to_end()
        .unwrap();
    assert_eq!(app_runs[0].digest, Some(cli.digest()));
}

#[test]
fn an_adapted_kick_says_what_the_engine_changed() {
    // A kick 30° outwards whose strike-out would swing the kick foot back too close to the
    // support foot: the engine shortens the strike-out, and the notice line says so. (With the
    // paper's retraction time uncapped; the default third of T leaves the strike-out time to
    // clear the support foot.)
    let mut harness = support::app(0.0);
    let mut d = harness.state().design;
    d.params.retract_share_max = 1.0;
    d.request.ball = Vector2::new(0.17, -0.08);
    d.request.direction = (-30f64).to_radians();
    d.request.duration = 0.9;
    harness.state_mut().propose(d, "test");
    support::pause(&mut harness, 0.0);
    let app = harness.state();
    assert!(
        app.outcome
            .adaptations
            .iter()
            .any(|a| matches!(a, kick_core::engine::Adaptation::StrikeOutShortened { .. })),
        "{:?}",
        app.outcome.adaptations
    );
    assert!(app.outcome.refusal.is_none());
    // The simulated kick is the adapted one: its series exist, from the engine.
    assert!(app.outcome.runs()[0].source.is_simulation());
    harness.get_by_label_contains("Adapted: the request as given cannot be executed");
    harness.get_by_label_contains("strike-out shortened");
}

#[test]
fn a_ball_beyond_the_default_kicks_reach_is_kicked_with_a_shorter_push() {
    // 30 mm further ahead than the default ball: with the paper's push of λ₂ = 55 mm past the
    // ball, r₃ would be 0.2015 m from the kick hip (the reach is 0.1928 m); the engine shortens
    // the push instead of refusing, and the notice line says so.
    let mut harness = support::app_with_kick(Vector2::new(0.20, -0.10), 0.0, 0.9);
    let app = harness.state();
    assert!(app.outcome.refusal.is_none());
    assert!(
        app.outcome.adaptations.iter().any(|a| matches!(
            a,
            kick_core::engine::Adaptation::PushShortened { from, to } if to < from
        )),
        "{:?}",
        app.outcome.adaptations
    );
    harness.get_by_label_contains("Adapted: the request as given cannot be executed");
    harness.get_by_label_contains("push after the ball shortened");
    support::pause(&mut harness, 1.3);
    harness.snapshot_options("app_push_shortened", &support::snapshot_options());
}

#[test]
fn a_strike_out_beyond_reach_is_pulled_in_and_the_notice_line_says_so() {
    // 75° across the body at (0.18, −0.06) m, the torso upright (rolled, the kick hip higher,
    // the leg reaches it): wherever the other changes put the strike-out, it lies beyond the
    // leg's reach; the engine pulls it towards the kick hip, last of all.
    let mut harness = support::app_with_kick(Vector2::new(0.18, -0.06), 75.0, 0.9);
    let mut d = harness.state().design;
    d.balance.torso_roll = 0.0;
    harness.state_mut().propose(d, "test");
    support::pause(&mut harness, 0.0);
    let app = harness.state();
    assert!(app.outcome.refusal.is_none());
    assert!(
        app.outcome.adaptations.iter().any(|a| matches!(
            a,
            kick_core::engine::Adaptation::StrikeOutPulledIntoReach { by } if *by > 0.0
        )),
        "{:?}",
        app.outcome.adaptations
    );
    harness.get_by_label_contains("strike-out pulled into the leg's reach");
    support::pause(&mut harness, 1.3);
    harness.snapshot_options("app_strike_out_pulled", &support::snapshot_options());
}

/// A kick too short for the servos: T 0.4 s towards 30° at (0.17, −0.08) m is executable as
/// requested, but its kick leg would move at 1.7 × its velocity limit away from the ball. The
/// engine stretches T (longer durations until one is slow enough, then a bisection); the app tries them a frame slice at a time, showing the kick at its
/// requested T and saying what it is looking for, then the stretched kick — the same as
/// `plan_kick`'s — with the notice line's reason.
#[test]
fn a_too_fast_design_is_stretched_over_frames_and_says_why() {
    let setup = kick_studio::run::RobotSetup::nao_v6().unwrap();
    let mut harness = support::app(0.0);
    let mut d = harness.state().design;
    d.request.ball = Vector2::new(0.17, -0.08);
    d.request.direction = 30f64.to_radians();
    d.request.duration = 0.4;
    let params = d.kick_params(kick_core::engine::ControllerKind::Preview);
    let expected = kick_core::engine::plan_kick(&setup.model, &params, &d.request).unwrap();
    assert!(
        expected.plan.duration() > 0.45,
        "{}",
        expected.plan.duration()
    );
    harness.state_mut().simulation_budget = Some(std::time::Duration::from_micros(1));
    harness.state_mut().idle_budget = None;
    harness.state_mut().design = d;
    harness.step();
    let mut frames = 1;
    while let Some(stage) = harness.state().plan_search_progress() {
        let SearchStage::Stretching { tried, all, .. } = stage else {
            panic!("executable as requested: no adaptation is searched ({stage:?})");
        };
        assert!(tried < all, "{tried} of {all}");
        // Meanwhile: the kick at its requested T, nothing simulated.
        let app = harness.state();
        let plan = app.outcome.plan.as_ref().unwrap();
        assert!((plan.duration() - 0.4).abs() < 1e-12);
        assert!(app.simulation_progress().is_none());
        harness.get_by_label_contains("Looking for a lower speed or a longer T");
        harness.step();
        frames += 1;
        assert!(frames < 50, "the stretch does not finish");
    }
    // The request and the first longer T in the first frame, the others in the next ones.
    assert!(frames >= 2, "{frames} frames: the budget was not applied");
    let app = harness.state();
    assert_eq!(app.outcome.plan.as_ref().ok(), Some(&expected.plan));
    assert_eq!(app.outcome.adaptations, expected.adaptations);
    harness.get_by_label_contains("Adapted: as requested the kick leg would move faster");
    harness.get_by_label_contains("duration stretched");
    // The speed at the ball is kept: no reduction to propose.
    assert!((expected.plan.speed - 1.0).abs() < 1e-12 && !expected.plan.speed_reduced);
    assert!(
        harness
            .query_by_label_contains("Speed reduced from")
            .is_none()
    );
    // The stretched kick simulated, at the ball.
    harness.state_mut().simulation_budget = None;
    support::pause(&mut harness, 1.75);
    assert!(harness.state().outcome.runs()[0].source.is_simulation());
    harness.snapshot_options("app_duration_stretched", &support::snapshot_options());
}

/// An outward kick whose strike-out swings the kick foot in beside the support foot at once:
/// the raise over it, no faster than `foot_raise_speed`, cannot lift the foot there in time at
/// T 0.9 s, so the engine finds a nearby kick at a longer T and says so. Simulated on the
/// physics plant, the ball leaves where it was asked to (with the former 60 ms fade-in the
/// lagging knee met the ball in the wind-up and sent it at −0.4°).
#[test]
fn a_foot_that_cannot_rise_in_time_is_given_a_longer_duration_and_kicks_where_asked() {
    let setup = kick_studio::run::RobotSetup::nao_v6().unwrap();
    let mut harness = support::app(0.0);
    let mut d = harness.state().design;
    d.request.ball = Vector2::new(0.17, -0.10);
    d.request.direction = (-45f64).to_radians();
    d.request.duration = 0.9;
    let params = d.kick_params(kick_core::engine::ControllerKind::Preview);
    let expected = kick_core::engine::plan_kick(&setup.model, &params, &d.request).unwrap();
    harness.state_mut().design = d;
    support::pause(&mut harness, 3.0);
    let app = harness.state();
    assert_eq!(app.outcome.plan.as_ref().ok(), Some(&expected.plan));
    assert_eq!(app.outcome.adaptations, expected.adaptations);
    harness.get_by_label_contains("Adapted: the request as given cannot be executed");
    harness.get_by_label_contains("duration stretched to rise clear of the support foot");
    let runs = app.outcome.runs();
    let ball = runs[0]
        .physics
        .as_ref()
        .and_then(|p| p.ball.as_ref())
        .expect("the physics plant kicked the ball");
    assert!(
        ball.direction_error.abs() < 5.0,
        "launched toward {}°",
        ball.launch_direction
    );
    harness.snapshot_options("app_raise_stretched", &support::snapshot_options());
}

#[test]
fn links_and_design_files_are_refused_in_the_units_of_the_ui_and_the_design_kept() {
    let mut harness = support::app(0.0);
    let design = harness.state().design;
    for (fragment, says) in [
        (
            "v=1&ball=1e9,-50",
            "1e9 is out of range: expected −1000 … 1000 mm",
        ),
        (
            "v=1&dir=1e9",
            "1e9 is out of range: expected degrees, |dir| ≤ 1e6",
        ),
        ("v=1&T=-1", "-1 is out of range: expected 0 < T ≤ 10 s"),
        (
            "v=1&speed=1e6",
            "1e6 is out of range: expected 0 < v ≤ 10 m/s",
        ),
        ("v=1&foot=middle", "unknown foot \"middle\""),
        ("v=1&p.kick_height=abc", "not a finite number"),
        ("v=1&bogus=1", "unknown key"),
        ("v=2", "unsupported version"),
    ] {
        harness.state_mut().open_link(fragment);
        harness.run();
        assert_eq!(harness.state().design, design, "{fragment}");
        harness.get_by_label_contains("The link's design was refused, the current design is kept");
        harness.get_by_label_contains(says);
    }
    // A 10 MB link is refused without being echoed whole.
    harness
        .state_mut()
        .open_link(&format!("v=1&foot={}", "x".repeat(10_000_000)));
    harness.run();
    assert_eq!(harness.state().design, design);
    harness.get_by_label_contains("more than the 8192 a design link may have");
    // A valid link opens its design.
    harness
        .state_mut()
        .open_link("v=1&foot=right&ball=180,-60&dir=10&T=1.2&speed=1");
    harness.run();
    let opened = harness.state().design;
    assert!((opened.request.ball - Vector2::new(0.18, -0.06)).norm() < 1e-12);
    assert!((opened.request.direction - 10f64.to_radians()).abs() < 1e-12);
    harness.get_by_label_contains("Opened the design of the link.");

    // Angles beyond ±180° are read as the direction they point in, and say so: a link's
    // dir=1000 is −80°, a file's 15 rad is 139.4°.
    harness.state_mut().open_link("v=1&dir=1000");
    harness.run();
    let wrapped = harness.state().design.request.direction.to_degrees();
    assert!((wrapped + 80.0).abs() < 1e-9, "{wrapped}");
    let mut file: serde_json::Value = serde_json::from_str(&opened.to_json()).unwrap();
    file["design"]["request"]["direction"] = serde_json::json!(15.0);
    harness
        .state_mut()
        .import("radians.json", &file.to_string());
    harness.run();
    let read = harness.state().design.request.direction.to_degrees();
    assert!((read - 139.4).abs() < 0.05, "{read}");
    harness.get_by_label_contains("its direction 859.4° was read as 139.4°");
    harness.state_mut().import("opened.json", &opened.to_json());
    harness.run();
    assert_eq!(harness.state().design, opened);
    harness
        .state_mut()
        .import("huge.json", &" ".repeat(2 << 20));
    harness.run();
    assert_eq!(harness.state().design, opened);
    harness.get_by_label_contains("more than the 1048576 a design file may have");
}

#[test]
fn the_robustness_panel_runs_a_study_in_frame_slices_that_can_be_stopped() {
    let mut harness = support::app(0.0);
    harness.state_mut().simulation_budget = Some(std::time::Duration::from_millis(8));
    harness.get_by_label("Run 30 kicks").scroll_to_me();
    harness.run();
    harness.get_by_label("Run 30 kicks").click();
    harness.step();
    harness.step();
    let mut frames = 0_u32;
    while harness.state().robustness().unwrap().count().0 < 3 {
        harness.step();
        frames += 1;
        assert!(frames < 50_000, "the study does not advance");
    }
    // About 0.8 s of physics per kick in slices of at most 8 ms: many frames, never one long one.
    assert!(frames > 30, "{frames} frames for 3 kicks");
    harness.get_by_label_contains("running: ");
    harness.get_by_label("Stop").click();
    harness.step();
    harness.step();
    harness.get_by_label("prediction error").scroll_to_me();
    for _ in 0..30 {
        harness.step();
    }
    harness.snapshot_options("app_robustness", &support::snapshot_options());
    let r = harness.state().robustness().unwrap();
    assert!(!r.running());
    let (done, all) = r.count();
    assert!(done >= 3 && all == 30, "{done} of {all}");
    harness.get_by_label_contains(&format!("stopped after {done} of 30 kicks"));
    // The balls came to rest ahead of the robot, roughly straight on for the default kick.
    let rests = r.rest_positions();
    assert_eq!(rests.len(), r.stats().n);
    assert!(
        rests.iter().all(|p| p.x > 1.0 && p.y.abs() < 0.5 * p.x),
        "{rests:?}"
    );
    // A new design keeps the kicks, marked as the earlier design's.
    let mut design = harness.state().design;
    design.request.ball.x += 0.005;
    harness.state_mut().design = design;
    harness.step();
    harness.step();
    harness.get_by_label_contains("for an earlier design");
    harness.get_by_label("Run 30 kicks");
}

/// A refused design proposes where the ball could be: the paper's 50° kick with the ball in
/// front of the kick foot, the torso upright, is out of the leg's reach (the default roll of the
/// torso reaches it); the refusal's button moves the ball to the
/// nearest position from which the engine kicks as designed — searched a few points per frame
/// with a budget, the same answer as without — and the moved design is planned as requested.
#[test]
fn a_refused_design_offers_the_nearest_ball_that_works() {
    let setup = kick_studio::run::RobotSetup::nao_v6().unwrap();
    let mut design = Design::default();
    design.request.ball = Vector2::new(0.17, -0.10);
    design.request.direction = 50f64.to_radians();
    design.request.duration = 0.9;
    let rolled = design.kick_params(kick_core::engine::ControllerKind::Preview);
    assert!(kick_core::engine::plan_kick(&setup.model, &rolled, &design.request).is_ok());
    design.balance.torso_roll = 0.0;
    let params = design.kick_params(kick_core::engine::ControllerKind::Preview);
    assert!(kick_core::engine::plan_kick(&setup.model, &params, &design.request).is_err());
    let expected =
        kick_core::engine::suggest::nearest_executable_ball(&setup.model, &params, &design.request)
            .unwrap();
    assert_ne!(expected, design.request.ball);

    let mut harness = support::app(0.0);
    harness.state_mut().simulation_budget = Some(std::time::Duration::from_micros(1));
    // The same budget when the app falls idle (no input for 20 frames) as while it is used.
    harness.state_mut().idle_budget = None;
    harness.state_mut().design = design;
    harness.step();
    // First the engine's search for a nearby executable kick, a few candidates per frame at
    // this budget; it finds none, so its answer is the refusal of the request as given.
    let mut frames = 1;
    while let Some(SearchStage::Adapting { tried, all }) = harness.state().plan_search_progress() {
        assert!(tried < all && all == 864, "{tried} of {all}");
        assert!(harness.state().ball_search().is_none());
        harness.get_by_label_contains("Looking for a nearby kick the engine can execute");
        harness.step();
        frames += 1;
        assert!(frames < 2000, "the plan search does not finish");
    }
    assert!(
        frames > 2,
        "{frames} frames: the plan search's budget was not applied"
    );
    assert_eq!(
        harness.state().outcome.plan.as_ref().err(),
        kick_core::engine::plan_kick(&setup.model, &params, &design.request)
            .err()
            .as_ref()
    );
    // One point per frame at this budget: still searching after the first frame.
    assert_eq!(
        harness.state().ball_search().unwrap().state(),
        SearchState::Searching
    );
    let mut frames = 1;
    while harness.state().ball_search().unwrap().state() == SearchState::Searching {
        harness.step();
        frames += 1;
        assert!(frames < 300, "the search does not finish");
    }
    assert!(frames > 2, "{frames} frames: the budget was not applied");
    assert_eq!(
        harness.state().ball_search().unwrap().state(),
        SearchState::Found(expected)
    );
    harness.step();
    support::pause(&mut harness, 0.0);
    harness.snapshot_options("app_ball_suggestion", &support::snapshot_options());
    let label = format!(
        "move the ball to ({:.0}, {:.0}) mm",
        expected.x * 1e3,
        expected.y * 1e3
    );
    harness.get_by_label(&label).click();
    // The click is applied in the next frame and planned in the one after (the simulation runs
    // on in budgeted frames).
    harness.step();
    harness.step();
    let app = harness.state();
    assert_eq!(app.design.request.ball, expected);
    assert!(app.outcome.plan().is_some());
    assert!(app.outcome.adaptations.iter().all(|a| !a.changes_request()));
    assert!(app.ball_search().is_none());
}

/// A design whose ball no nearby position helps says so instead of proposing a move.
#[test]
fn a_ball_far_out_of_reach_has_no_position_to_propose() {
    let mut harness = support::app(0.0);
    harness.state_mut().simulation_budget = None;
    let mut design = Design::default();
    design.request.ball = Vector2::new(0.4, -0.1);
    harness.state_mut().design = design;
    harness.run();
    assert_eq!(
        harness.state().ball_search().unwrap().state(),
        SearchState::NoneNearby
    );
    harness.get_by_label_contains("No ball within 80 mm of this one can be kicked as designed");
    assert!(
        harness
            .query_by_label_contains("move the ball to (")
            .is_none()
    );
}

/// Once nobody has touched the app for a while the simulation of the design let go of gets most
/// of each frame (what the UI leaves of 30 ms instead of 13 ms), so that its result comes sooner;
/// the first input gives the frames back to the UI. The runs are the same either way.
#[test]
fn an_idle_app_gives_the_simulation_most_of_each_frame() {
    use kick_studio::app::{
        IDLE_AFTER_FRAMES, IDLE_FRAME_TARGET, IDLE_SIMULATION_BUDGET, MIN_SIMULATION_BUDGET,
        SIMULATION_BUDGET,
    };
    let mut harness = support::app(0.0);
    harness.state_mut().simulation_budget = Some(SIMULATION_BUDGET);
    assert_eq!(harness.state().idle_budget, Some(IDLE_SIMULATION_BUDGET));
    let mut design = harness.state().design;
    design.request.ball.x -= 0.01;
    harness.state_mut().design = design;
    // The edit's frame has input (in the app an edit always comes with some).
    harness.event(egui::Event::PointerMoved(egui::pos2(300.0, 300.0)));
    harness.step();
    let mut frames = 0_u32;
    assert!(harness.state().outcome.runs_are_stale());
    assert!(!harness.state().is_idle());
    while harness.state().outcome.runs_are_stale() {
        harness.step();
        frames += 1;
        let app = harness.state();
        assert_eq!(app.is_idle(), frames >= IDLE_AFTER_FRAMES, "frame {frames}");
        if app.is_idle() {
            let rest = std::time::Duration::from_secs_f64(app.stats.ui_avg_ms.max(0.0) / 1e3);
            assert_eq!(
                app.frame_share(SIMULATION_BUDGET),
                IDLE_FRAME_TARGET
                    .saturating_sub(rest)
                    .clamp(MIN_SIMULATION_BUDGET, IDLE_SIMULATION_BUDGET)
            );
        }
        assert!(frames < 5000, "the simulation does not finish");
    }
    assert!(
        frames > IDLE_AFTER_FRAMES,
        "{frames} frames: finished before the app was idle"
    );
    let app = harness.state();
    let setup = kick_studio::run::RobotSetup::nao_v6().unwrap();
    let expected = kick_studio::run::simulate(
        &setup,
        &app.design,
        app.outcome.plan().unwrap(),
        &app.outcome.request,
    )
    .unwrap();
    assert!(same(app.outcome.runs(), expected.as_slice()));
    // A pointer move: in use again.
    harness.event(egui::Event::PointerMoved(egui::pos2(300.0, 300.0)));
    harness.step();
    assert!(!harness.state().is_idle());
}
