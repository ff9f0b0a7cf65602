//! Helpers shared by the app tests: a headless wgpu harness around the real app, pointer drags,
//! and the snapshot options.

// Each test binary uses some of the helpers.
#![allow(dead_code)]

use egui::{Event, Modifiers, PointerButton, Pos2, Vec2};
use egui_kittest::{Harness, SnapshotOptions};
use kick_studio::KickStudio;
use nalgebra::Vector2;

/// The window size of the app tests, points.
pub const SIZE: Vec2 = Vec2::new(1400.0, 900.0);

/// The app as `KickStudio::new` builds it (wgpu renderer, no storage, no URL), paused at
/// `time` with the frame-cost line hidden so that frames are deterministic, and without a
/// per-frame simulation budget.
pub fn app(time: f64) -> Harness<'static, KickStudio> {
    app_stepping(time, 0.25)
}

/// [`app`] with frames `step_dt` seconds apart (kittest's default is 0.25 s, close to egui's
/// 0.3 s double-click delay: tests that double-click step faster).
pub fn app_stepping(time: f64, step_dt: f32) -> Harness<'static, KickStudio> {
    let mut harness = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(step_dt)
        .wgpu()
        .build_eframe(|cc| KickStudio::new(cc));
    // Each edit is simulated to the end in its frame, so that `Harness::run` settles.
    harness.state_mut().simulation_budget = None;
    pause(&mut harness, time);
    harness
}

/// The app at another window size (points), paused at `time`.
pub fn app_sized(size: Vec2, time: f64) -> Harness<'static, KickStudio> {
    let mut harness = Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(|cc| KickStudio::new(cc));
    harness.state_mut().simulation_budget = None;
    pause(&mut harness, time);
    harness
}

/// Proposes the left-foot kick of the plot tests: ball (0.16, 0.06) m, kicked at −20° (its
/// kick leg holds LAnkleRoll at its limit), shows `plot` and pauses at 1.6 s.
pub fn left_kick(harness: &mut Harness<'_, KickStudio>, plot: kick_studio::plots::PlotKind) {
    let mut d = harness.state().design;
    d.request.kick_foot = kick_core::Foot::Left;
    d.request.ball = Vector2::new(0.16, 0.06);
    d.request.direction = (-20f64).to_radians();
    harness.state_mut().propose(d, "test");
    harness.state_mut().ui.plot = plot;
    pause(harness, 1.6);
}

/// Stops the animation at `time` and hides the timing line, then lets the UI settle.
pub fn pause(harness: &mut Harness<'_, KickStudio>, time: f64) {
    let app = harness.state_mut();
    app.animation.playing = false;
    app.animation.time = time;
    app.ui.show_stats = false;
    harness.run();
}

/// An app at t = 0 with the default design's kick moved to `ball` (m), `direction_deg` and
/// duration T = `duration` (s), planned and paused at t = 0.
pub fn app_with_kick(
    ball: Vector2<f64>,
    direction_deg: f64,
    duration: f64,
) -> Harness<'static, KickStudio> {
    let mut harness = app(0.0);
    let mut d = harness.state().design;
    d.request.ball = ball;
    d.request.direction = direction_deg.to_radians();
    d.request.duration = duration;
    harness.state_mut().propose(d, "test");
    pause(&mut harness, 0.0);
    harness
}

/// Drags with the primary button from `from` to `to` in `steps` moves, one frame each.
pub fn drag(harness: &mut Harness<'_, KickStudio>, from: Pos2, to: Pos2, steps: u16) {
    drag_held(harness, from, to, steps);
    release(harness, to);
}

/// Presses the primary button at `from` and moves to `to` in `steps` frames, keeping it held.
pub fn drag_held(harness: &mut Harness<'_, KickStudio>, from: Pos2, to: Pos2, steps: u16) {
    harness.event(Event::PointerMoved(from));
    harness.step();
    harness.event(Event::PointerButton {
        pos: from,
        button: PointerButton::Primary,
        pressed: true,
        modifiers: Modifiers::NONE,
    });
    harness.step();
    for k in 1..=steps {
        let p = from + (to - from) * (f32::from(k) / f32::from(steps));
        harness.event(Event::PointerMoved(p));
        harness.step();
    }
}

/// Releases the primary button at `at` and runs the app until it settles.
pub fn release(harness: &mut Harness<'_, KickStudio>, at: Pos2) {
    harness.event(Event::PointerButton {
        pos: at,
        button: PointerButton::Primary,
        pressed: false,
        modifiers: Modifiers::NONE,
    });
    harness.run();
}

/// Snapshot options for the app views: software rasterisers (lavapipe, llvmpipe) differ in
/// anti-aliasing of the 3D view, so allow small per-pixel differences and a few hundred pixels.
pub fn snapshot_options() -> SnapshotOptions {
    SnapshotOptions::new().threshold(2.0).max_failed_pixels(400)
}
