//! Direct editing of the trajectory (egui_kittest, headless wgpu): r1 dragged in the top view,
//! the kick plane and r5 in the side view; each edit re-plans at once, is marked, is one undo
//! step, and is taken back one by one (double click on it or its reset button).

mod support;

use egui::{Key, Modifiers, Pos2};
use egui_kittest::kittest::Queryable as _;
use kick_studio::edits::{Edit, default_kick_height, edits};
use nalgebra::Vector2;

/// Two clicks at `at`, one frame each.
fn double_click(harness: &mut egui_kittest::Harness<'_, kick_studio::KickStudio>, at: Pos2) {
    harness.event(egui::Event::PointerMoved(at));
    harness.step();
    for pressed in [true, false, true, false] {
        harness.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: Modifiers::NONE,
        });
        harness.step();
    }
    harness.run();
}

#[test]
fn dragging_r1_moves_it_by_the_drag_and_marks_it_edited() {
    let mut harness = support::app_stepping(0.0, 0.05);
    let (from, r1, scale) = {
        let app = harness.state();
        let r1 = app.outcome.plan().unwrap().reference_points[1];
        (
            app.designer.transform().to_screen(&r1.xy()),
            r1,
            f64::from(app.designer.view.scale),
        )
    };
    // 20 points up (forward, +x) and 10 to the left (+y).
    support::drag(&mut harness, from, from + egui::vec2(-10.0, -20.0), 4);
    let app = harness.state();
    let expected = Vector2::new(20.0, 10.0) / scale;
    let offset = app.design.params.strike_out_offset;
    assert!((offset - expected).norm() < 2e-4, "{offset} vs {expected}");
    let moved = app.outcome.plan().unwrap().reference_points[1] - r1;
    assert!(
        (moved.xy() - offset).norm() < 1e-12,
        "the plan follows the edit"
    );
    assert_eq!(edits(&app.design), vec![Edit::StrikeOut]);
    // The ball and the direction did not move.
    assert_eq!(
        app.design.request,
        kick_studio::design::Design::default().request
    );
    // Listed with its reset button beside the plan.
    harness.get_by_label(Edit::StrikeOut.label());
    harness.snapshot_options("app_edited_r1", &support::snapshot_options());
    // One undo step.
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert!(edits(&harness.state().design).is_empty());
    harness.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    harness.run();
    assert_eq!(edits(&harness.state().design), vec![Edit::StrikeOut]);
    // A double click on the edited point takes the edit back.
    let at = {
        let app = harness.state();
        let r1 = app.outcome.plan().unwrap().reference_points[1];
        app.designer.transform().to_screen(&r1.xy())
    };
    double_click(&mut harness, at);
    assert!(edits(&harness.state().design).is_empty());
}

#[test]
fn the_kick_plane_is_dragged_in_the_side_view_and_reset_by_its_button() {
    let mut harness = support::app_stepping(0.0, 0.05);
    let from = harness
        .state()
        .side_view
        .plane_handle
        .expect("the default kick has a kick plane");
    let h0 = harness.state().design.params.kick_height;
    support::drag(&mut harness, from, from + egui::vec2(0.0, -12.0), 4);
    let app = harness.state();
    let h = app.design.params.kick_height;
    assert!(h > h0 + 0.003, "{h} after {h0}");
    let plan = app.outcome.plan().unwrap();
    for r in &plan.reference_points[1..5] {
        assert!((r.z - h).abs() < 1e-12, "r1 … r4 on the new plane");
    }
    assert_eq!(edits(&app.design), vec![Edit::KickHeight]);
    harness.get_by_label("reset height").click();
    harness.run();
    let app = harness.state();
    assert_eq!(
        app.design.params.kick_height.to_bits(),
        default_kick_height(app.design.params.ball_radius).to_bits()
    );
    assert!(edits(&app.design).is_empty());
}

#[test]
fn r5_is_dragged_in_the_side_view_and_still_checked() {
    let mut harness = support::app_stepping(0.0, 0.05);
    let (from, r5, handle) = {
        let app = harness.state();
        (
            app.side_view.end_handle.expect("the default kick has r5"),
            app.outcome.plan().unwrap().reference_points[5],
            app.side_view.plane_handle.unwrap(),
        )
    };
    // The side view's scale: the plane handle sits at the kick height, r5 at its own height.
    let plan = *harness.state().outcome.plan().unwrap();
    let scale = f64::from(from.y - handle.y) / (plan.reference_points[2].z - r5.z);
    support::drag(&mut harness, from, from + egui::vec2(-15.0, -9.0), 3);
    let app = harness.state();
    let moved = app.outcome.plan().unwrap().reference_points[5] - r5;
    let expected = nalgebra::Vector3::new(-15.0 / scale, 0.0, 9.0 / scale);
    assert!((moved - expected).norm() < 3e-4, "{moved} vs {expected}");
    assert_eq!(edits(&app.design), vec![Edit::End]);
    // Far out of reach: the planner refuses, naming the point, and the design is kept.
    let mut far = app.design;
    Edit::End.set_offset(&mut far, nalgebra::Vector3::new(-0.2, 0.0, 0.0));
    harness.state_mut().propose(far, "test");
    harness.run();
    let app = harness.state();
    let refused = app.outcome.plan.as_ref().err().map(ToString::to_string);
    assert!(
        refused
            .as_deref()
            .is_some_and(|e| e.contains("r5") || e.contains("end")),
        "{refused:?} {:?} {:?}",
        app.design.params.end_offset,
        app.outcome.plan().map(|p| p.reference_points[5])
    );
    // A double click on the edited r5 takes it back.
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    let at = harness.state().side_view.end_handle.unwrap();
    double_click(&mut harness, at);
    assert!(edits(&harness.state().design).is_empty());
}

#[test]
fn a_drag_survives_a_message_appearing_in_the_middle_of_it() {
    // Moving r1 of this kick makes the engine hold an ankle at its limit part of the way: a
    // message appears above the designer during the drag. The drag goes on to the end (the
    // designer's id does not depend on the widgets before it).
    let mut harness = support::app_stepping(0.0, 0.05);
    let mut d = harness.state().design;
    d.request.ball = Vector2::new(0.175, -0.045);
    harness.state_mut().propose(d, "test");
    harness.run();
    let (from, scale) = {
        let app = harness.state();
        let r1 = app.outcome.plan().unwrap().reference_points[1];
        (
            app.designer.transform().to_screen(&r1.xy()),
            f64::from(app.designer.view.scale),
        )
    };
    support::drag(&mut harness, from, from + egui::vec2(-8.0, -15.0), 8);
    let offset = harness.state().design.params.strike_out_offset;
    let expected = Vector2::new(15.0, 8.0) / scale;
    assert!((offset - expected).norm() < 2e-4, "{offset} vs {expected}");
}

#[test]
fn a_view_moving_under_a_held_drag_does_not_move_the_point_and_a_zoom_mid_drag_keeps_it_following()
{
    // What is dragged follows the pointer's motion on the screen: when the view moves under a
    // pointer held still (a line of messages appearing above the designer, a fit to a kick found
    // meanwhile: both seen in the browser) the point stays; after a zoom it follows the pointer's
    // further motion at the new scale.
    let mut harness = support::app_stepping(0.0, 0.05);
    let (from, scale) = {
        let app = harness.state();
        let r1 = app.outcome.plan().unwrap().reference_points[1];
        (
            app.designer.transform().to_screen(&r1.xy()),
            f64::from(app.designer.view.scale),
        )
    };
    let mid = from + egui::vec2(-5.0, -10.0);
    support::drag_held(&mut harness, from, mid, 2);
    let before = harness.state().design.params.strike_out_offset;
    let expected = Vector2::new(10.0, 5.0) / scale;
    assert!((before - expected).norm() < 2e-4, "{before} vs {expected}");
    // The view moves 20 mm under the pointer held still.
    {
        let designer = &mut harness.state_mut().designer;
        designer.user_view = true;
        designer.view.centre[0] += 0.02;
    }
    harness.step();
    let after = harness.state().design.params.strike_out_offset;
    assert!((after - before).norm() < 1e-9, "{after} vs {before}");
    // A zoom by 2 (about the view's centre), then 10 + 20 points more.
    harness.state_mut().designer.view.scale *= 2.0;
    harness.step();
    let end = mid + egui::vec2(-10.0, -20.0);
    for k in 1..=4u8 {
        let p = mid + (end - mid) * (f32::from(k) / 4.0);
        harness.event(egui::Event::PointerMoved(p));
        harness.step();
    }
    support::release(&mut harness, end);
    let offset = harness.state().design.params.strike_out_offset;
    let expected = before + Vector2::new(20.0, 10.0) / (2.0 * scale);
    assert!((offset - expected).norm() < 2e-4, "{offset} vs {expected}");
}
