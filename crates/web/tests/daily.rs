//! The app as a kick engineer's daily tool (egui_kittest, headless wgpu): undo and redo, the
//! reset that can be taken back, keyboard shortcuts, the message list (severity order, UI units,
//! never clipped, proposed values applied by a button, refusals next to their field), the
//! designer that fits, and text contrast.

// Restored values are compared exactly: undo and reset give back the very same numbers.
#![allow(clippy::float_cmp)]

mod support;

use egui::{Key, Modifiers};
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use kick_core::Foot;
use kick_studio::design::Design;
use kick_studio::messages::{Fix, Severity};
use nalgebra::Vector2;

#[test]
fn undo_and_redo_take_back_a_whole_drag_and_bring_it_again() {
    let mut harness = support::app(0.0);
    let start = harness.state().design;
    assert!(!harness.state().can_undo());
    let from = {
        let app = harness.state();
        app.designer.transform().to_screen(&app.design.request.ball)
    };
    support::drag(&mut harness, from, from + egui::vec2(-15.0, -10.0), 5);
    let dragged = harness.state().design;
    assert_ne!(dragged, start);
    // One drag, one step: Ctrl+Z brings the ball back where it was before the drag.
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(harness.state().design, start);
    assert!(harness.state().can_redo());
    harness.get_by_label_contains("Undone");
    // Ctrl+Shift+Z redoes it; the plan follows.
    harness.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    harness.run();
    assert_eq!(harness.state().design, dragged);
    assert_eq!(
        harness.state().outcome.plan().map(|p| p.request.ball),
        Some(dragged.request.ball)
    );
    // The menu buttons do the same.
    harness.get_by_label("Undo").click();
    harness.run();
    assert_eq!(harness.state().design, start);
    harness.get_by_label("Redo").click();
    harness.run();
    assert_eq!(harness.state().design, dragged);
    // Ctrl+Y redoes too.
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Y);
    harness.run();
    assert_eq!(harness.state().design, dragged);
}

#[test]
fn a_reset_keeps_what_it_does_not_name_and_can_be_undone() {
    let mut harness = support::app(0.0);
    let mut edited = harness.state().design;
    edited.request.ball = Vector2::new(0.18, -0.07);
    edited.params.kick_height = 0.045;
    harness.state_mut().propose(edited, "test");
    harness.run();
    harness.get_by_label("Reset").click();
    harness.run();
    harness.get_by_label("Reset the kick request").click();
    harness.run();
    let reset = harness.state().design;
    assert_eq!(reset.request, Design::default().request);
    assert_eq!(
        reset.params.kick_height, 0.045,
        "the planner parameters stay"
    );
    harness.get_by_label_contains("Ctrl+Z (or Undo) brings your design back");
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(harness.state().design, edited);
    harness.get_by_label("Reset").click();
    harness.run();
    harness.get_by_label("Reset the whole design").click();
    harness.run();
    assert_eq!(harness.state().design, Design::default());
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run();
    assert_eq!(harness.state().design, edited);
}

#[test]
fn keyboard_shortcuts_play_step_seek_fit_and_show_their_sheet() {
    let mut harness = support::app(1.0);
    assert!(!harness.state().animation.playing);
    harness.key_press(Key::Space);
    harness.step();
    assert!(harness.state().animation.playing);
    harness.key_press(Key::Space);
    harness.step();
    assert!(!harness.state().animation.playing);
    // → and ← step one sample of the series and pause.
    harness.state_mut().animation.time = 1.0;
    harness.key_press(Key::ArrowRight);
    harness.step();
    let t1 = harness.state().animation.time;
    harness.key_press(Key::ArrowRight);
    harness.step();
    let t2 = harness.state().animation.time;
    // One sample of the series.
    let samples = &harness.state().outcome.runs()[0].samples;
    let k = samples.partition_point(|s| s.t <= t1 + 1e-9) - 1;
    assert_eq!((samples[k].t, samples[k + 1].t), (t1, t2));
    harness.key_press(Key::ArrowLeft);
    harness.step();
    assert!((harness.state().animation.time - t1).abs() < 1e-9);
    harness.key_press(Key::End);
    harness.step();
    let end = harness.state().animation.time;
    assert!((end - harness.state().duration()).abs() < 1e-12 && end > 3.0);
    harness.key_press(Key::Home);
    harness.step();
    assert_eq!(harness.state().animation.time, 0.0);
    // F fits the designer after the user zoomed far out.
    harness.state_mut().designer.view.scale = 300.0;
    harness.state_mut().designer.user_view = true;
    harness.key_press(Key::F);
    harness.run();
    let scale = harness.state().designer.view.scale;
    assert!(scale > 2.0 * 300.0, "{scale}");
    // ? opens the sheet, Esc closes it.
    harness.event(egui::Event::Text("?".to_owned()));
    harness.run();
    assert!(harness.state().shortcuts_open);
    harness.get_by_label("Keyboard shortcuts");
    harness.get_by_label("Ctrl+Shift+Z, Ctrl+Y");
    harness.key_press(Key::Escape);
    harness.run();
    assert!(!harness.state().shortcuts_open);
}

#[test]
fn the_default_design_opens_without_warnings() {
    // The paper's default kick at 1 m/s, the torso rolled over the support foot, leaves the
    // leg's reach (eq. 7): the one warning is the speed the planner reduced, with a button that
    // asks for it; applied, the design opens clean.
    let mut harness = support::app(0.0);
    let messages = harness.state().messages();
    let warnings: Vec<_> = messages
        .iter()
        .filter(|m| m.severity < Severity::Done)
        .collect();
    assert_eq!(warnings.len(), 1, "{messages:#?}");
    assert!(
        warnings[0]
            .text
            .contains("Speed reduced from 1.000 to 0.840 m/s"),
        "{messages:#?}"
    );
    let Some(Fix::Speed(v)) = warnings[0].fix else {
        panic!("no speed to apply: {messages:#?}");
    };
    assert!(v < 0.9 && v > 0.8, "{v}");
    let mut d = harness.state().design;
    d.request.speed = v;
    harness.state_mut().propose(d, "test");
    harness.run();
    let messages = harness.state().messages();
    assert!(
        messages.iter().all(|m| m.severity >= Severity::Done),
        "{messages:#?}"
    );
    // The verdict of the simulation is there, as a fact.
    assert!(
        messages
            .iter()
            .any(|m| m.text.contains("cart-table preview, physics")),
        "{messages:#?}"
    );
}

#[test]
fn messages_read_in_millimetres_and_a_ball_on_the_foot_is_told_so() {
    let mut harness = support::app(0.0);
    let mut d = harness.state().design;
    d.request.ball = Vector2::new(0.0257, -0.105);
    harness.state_mut().propose(d, "designer");
    harness.run();
    let messages = harness.state().messages();
    let first = &messages[0];
    assert_eq!(first.severity, Severity::Error);
    assert!(
        first
            .text
            .contains("ball at (25.7, −105) mm overlaps the kick foot"),
        "{}",
        first.text
    );
    assert!(!first.text.contains(" m "), "{}", first.text);
    // In the list and in the Plan section.
    assert!(
        harness
            .query_all_by_label_contains("overlaps the kick foot in the start pose")
            .count()
            >= 1
    );
}

#[test]
fn a_proposed_value_is_applied_by_its_button() {
    let mut harness = support::app(0.0);
    let mut d = harness.state().design;
    d.request.duration = 0.15;
    harness.state_mut().propose(d, "duration T");
    harness.run();
    assert!(harness.state().outcome.plan().is_none());
    let button = harness.get_by_label_contains("use T = ");
    let label = button.accesskit_node().label().unwrap_or_default();
    button.click();
    harness.run();
    let t = harness.state().design.request.duration;
    assert_eq!(label, format!("use T = {t:.2} s"));
    // The duration is no longer what stands in the way.
    assert!(t > 0.15, "{t}");
    let still = harness
        .state()
        .outcome
        .plan
        .as_ref()
        .err()
        .map(ToString::to_string);
    assert!(
        !still.as_deref().unwrap_or("").contains("too short"),
        "{still:?}"
    );
}

#[test]
fn a_refused_value_is_explained_next_to_its_field() {
    let mut harness = support::app(0.0);
    let design = harness.state().design;
    let mut d = design;
    d.request.speed = -3.0;
    harness.state_mut().propose(d, "speed v");
    harness.run();
    assert_eq!(harness.state().design, design);
    // Under the field, and in the message list.
    let reason = "invalid kick request: speed = -3 m/s: expected 0 < v ≤ 10 m/s";
    harness.get_by_label(&format!("refused: the design is invalid: {reason}"));
    harness.get_by_label_contains("speed v: value refused");
    // The next accepted edit clears it.
    let mut ok = design;
    ok.request.speed = 0.9;
    harness.state_mut().propose(ok, "speed v");
    harness.run();
    assert!(
        harness
            .query_by_label_contains("refused: the design")
            .is_none()
    );
}

/// The message labels' rectangles lie above the views (none is cut by the designer), at the
/// small window size too, and the ones that do not fit are behind a button.
fn assert_messages_whole(harness: &egui_kittest::Harness<'_, kick_studio::KickStudio>) {
    let app = harness.state();
    let messages = app.messages();
    let designer_top = app.designer.rect.top();
    let mut shown = 0;
    for m in &messages {
        if let Some(node) = harness.query_by_label(&m.text) {
            let r = node.rect();
            assert!(
                r.bottom() <= designer_top + 0.5,
                "{:?} ends at {} below the designer's top {designer_top}",
                m.text,
                r.bottom()
            );
            shown += 1;
        }
    }
    if shown < messages.len() {
        harness.get_by_label_contains("more message");
    }
}

#[test]
fn messages_are_never_clipped_at_1024_by_700() {
    let mut harness = support::app_sized(egui::vec2(1024.0, 700.0), 0.0);
    // The case: the left foot at T = 2.0 s; then many at once (adapted, reduced speed…).
    let mut d = harness.state().design;
    d.request.kick_foot = Foot::Left;
    d.request.ball.y = -d.request.ball.y;
    d.request.duration = 2.0;
    harness.state_mut().propose(d, "duration T");
    harness.run();
    assert_messages_whole(&harness);
    let mut d = harness.state().design;
    d.request.direction = 50f64.to_radians();
    d.request.speed = 2.5;
    d.request.duration = 1.2;
    harness.state_mut().propose(d, "speed v");
    harness.run();
    let mut bad = harness.state().design;
    bad.request.speed = 1e6;
    harness.state_mut().propose(bad, "speed v");
    harness.run();
    assert!(harness.state().messages().len() >= 3);
    assert_messages_whole(&harness);
}

#[test]
fn the_designer_fits_itself_to_a_new_foot_unless_the_user_zoomed() {
    let mut harness = support::app(0.0);
    harness.get_by_label("left").click();
    harness.run();
    harness.run();
    let app = harness.state();
    assert_eq!(app.design.request.kick_foot, Foot::Left);
    let rect = app.designer.rect;
    let t = app.designer.transform();
    let ball = t.to_screen(&app.design.request.ball);
    let handle = app.designer.handle_position(&app.design);
    assert!(
        rect.contains(ball) && rect.contains(handle),
        "{rect:?} {ball:?} {handle:?}"
    );
    // After the user zoomed, switching back keeps their view.
    harness.state_mut().designer.view.scale = 2000.0;
    harness.state_mut().designer.user_view = true;
    harness.get_by_label("right").click();
    harness.run();
    harness.run();
    assert_eq!(harness.state().designer.view.scale, 2000.0);
}

#[test]
fn snapshots_at_three_window_sizes() {
    let mut results = egui_kittest::SnapshotResults::new();
    for (name, size) in [
        ("app_1024x700", egui::vec2(1024.0, 700.0)),
        ("app_1920x1080", egui::vec2(1920.0, 1080.0)),
        ("app_2560x1440", egui::vec2(2560.0, 1440.0)),
    ] {
        let mut harness = support::app_sized(size, 1.45);
        results.add(harness.try_snapshot_options(name, &support::snapshot_options()));
    }
}

/// The width of the parameter panel, points: where the designer beside it begins.
fn panel_width(harness: &egui_kittest::Harness<'_, kick_studio::KickStudio>) -> f32 {
    harness.get_by_label("designer top view").rect().left()
}

#[test]
fn the_parameter_panel_keeps_its_width_whatever_it_shows() {
    let mut harness = support::app(0.0);
    let width = panel_width(&harness);
    assert!(width > 250.0, "{width}");
    let default = harness.state().design;
    let mut states = Vec::new();
    // A refused kick, a value refused under its field, the left foot with a long kick the
    // balance refuses, the overlay, the servo plant and the planner parameters opened.
    let mut far = default;
    far.request.ball = Vector2::new(0.3, -0.1);
    states.push(("refused kick", far));
    let mut left = default;
    left.request.kick_foot = Foot::Left;
    left.request.ball.y = -left.request.ball.y;
    left.request.duration = 2.0;
    states.push(("left foot, T = 2 s", left));
    for (what, design) in states {
        harness.state_mut().design = design;
        harness.run();
        assert_eq!(panel_width(&harness), width, "{what}");
    }
    let mut bad = harness.state().design;
    bad.request.speed = -3.0;
    harness.state_mut().propose(bad, "speed v");
    harness.run();
    harness.get_by_label_contains("refused: the design is invalid");
    assert_eq!(panel_width(&harness), width, "a refused value");
    harness.state_mut().ui.overlay = true;
    harness.run();
    assert_eq!(panel_width(&harness), width, "overlay");
    harness.get_by_label("servo model").click();
    harness.run();
    assert_eq!(panel_width(&harness), width, "servo plant");
    harness.get_by_label_contains("Planner parameters").click();
    harness.run();
    assert_eq!(panel_width(&harness), width, "planner parameters opened");
}
