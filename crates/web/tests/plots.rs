//! The plots (egui_kittest, headless wgpu): the legend strip below the data whose entries hide
//! and show their series, the overlay of both controllers (one legend entry per series, the
//! controllers told apart by line style, both verdicts side by side), COM z on its own axis,
//! the joint plot's limits and clamp bands, and the foot-speed plot's planned against simulated
//! contact.

mod support;

use egui_kittest::kittest::Queryable as _;
use kick_studio::plots::PlotKind;
use kick_studio::run::Controller;

#[test]
fn a_legend_entry_hides_and_shows_its_series() {
    let mut harness = support::app(1.0);
    assert!(harness.state().plot_hidden.is_empty());
    harness.get_by_label("ZMP estimate").click();
    harness.run();
    assert!(harness.state().plot_hidden.contains("ZMP estimate"));
    // The entry stays (drawn struck through), so that it can be clicked again.
    harness.get_by_label("ZMP estimate").click();
    harness.run();
    assert!(harness.state().plot_hidden.is_empty());
}

#[test]
fn the_overlay_shares_one_legend_and_shows_both_verdicts() {
    let mut harness = support::app(1.0);
    harness.get_by_label("overlay both controllers").click();
    harness.run();
    let runs = harness.state().outcome.runs();
    assert_eq!(runs.len(), 2);
    let notes: Vec<String> = runs
        .iter()
        .map(|r| r.note.clone().expect("a simulation has a verdict"))
        .collect();
    // One legend entry for both controllers' centre of pressure.
    assert_eq!(
        harness
            .query_all_by_label("CoP (measured, physics)")
            .count(),
        1
    );
    // Both verdicts, side by side, named by controller and line style.
    for (note, style) in notes.iter().zip(["solid", "dashed"]) {
        let wanted = format!("{style} line: {note}");
        assert!(
            harness
                .query_all_by_label_contains(&wanted)
                .next()
                .is_some(),
            "no verdict {wanted:?}"
        );
    }
    // The 3D view names both: the chosen controller solid, the other dashed.
    harness.get_by_label("solid: cart-table preview · dashed: LQR, physics plant");
    harness.state_mut().ui.controller = Controller::Lqr;
    harness.run();
    harness.get_by_label("solid: LQR · dashed: cart-table preview, physics plant");
    harness.snapshot_options("app_overlay", &support::snapshot_options());
}

#[test]
fn the_foot_speed_plot_explains_planned_against_simulated_contact() {
    let mut harness = support::app(1.0);
    harness.get_by_label(PlotKind::FootSpeed.label()).click();
    harness.run();
    let app = harness.state();
    let contact = app.outcome.runs()[0]
        .physics
        .and_then(|p| p.ball)
        .expect("the default kick hits the ball")
        .contact_time;
    // The explanation names the simulated contact instant (the physics plant's, not the plan's).
    harness.get_by_label_contains("is the commanded trajectory's");
    harness.get_by_label_contains(&format!("met the ball at t = {contact:.3} s"));
    for entry in ["contact (plan)", "contact (simulated)", "requested speed"] {
        harness.get_by_label(entry);
    }
}

#[test]
fn the_joint_plot_marks_limits_and_the_joints_held_at_them() {
    let mut harness = support::app(0.0);
    support::left_kick(&mut harness, PlotKind::KickLegJoints);
    let run = &harness.state().outcome.runs()[0];
    assert!(
        !run.joints_at_limit.is_empty(),
        "this kick holds LAnkleRoll at its limit"
    );
    for entry in ["limits", "held at a limit", "LAnkleRoll", "LKneePitch"] {
        harness.get_by_label(entry);
    }
    harness.snapshot_options("app_joints", &support::snapshot_options());
}
