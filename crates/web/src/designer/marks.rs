//! What the designer marks on the plan besides the design: where a refused kick breaks a rule,
//! the physics plant's launch and the ball's rest, the plan's predicted launch, and the rest
//! positions of a robustness study's balls.

use super::draw::polygon;
use super::{Transform, sole_outline};
use crate::view3d::palette;
use egui::{Align2, FontId, Shape, Stroke, Vec2};
use kick_core::KickPlan;
use kick_core::engine::EngineError;
use kick_core::robot::RobotModel;
use kick_core::sim::world::BallOutcome;
use nalgebra::Vector2;

/// Where the kick the engine refuses breaks a rule, drawn on the planner's curve like the reach
/// violation: the kick foot's solid where it comes too close to the support foot (with the
/// clearance), or the point of the path where a kick-leg joint would leave its limits (with the
/// joint, the angle it would need and its range).
pub(super) fn draw_violation(
    painter: &egui::Painter,
    t: &Transform,
    plan: &KickPlan,
    model: &RobotModel,
    refusal: &EngineError,
) {
    let red = palette::UNREACHABLE;
    let font = FontId::proportional(11.0);
    let (at, label) = match *refusal {
        EngineError::FeetCollide {
            clearance_mm,
            required_mm,
            x_mm,
            y_mm,
            z_mm,
            time,
            ..
        } => {
            let sole = Vector2::new(x_mm, y_mm) * 1e-3;
            let outline = sole_outline(model, plan.request.kick_foot);
            painter.add(Shape::closed_line(
                polygon(t, &outline, &sole),
                Stroke::new(2.0, red),
            ));
            (
                sole,
                format!(
                    " feet {clearance_mm:.1} mm apart at t = {time:.2} s, {z_mm:.0} mm up (need \
                     {required_mm:.0} mm)"
                ),
            )
        }
        EngineError::KickLegLimit {
            time,
            joint,
            angle_deg,
            lower_deg,
            upper_deg,
            ..
        } => (
            plan.evaluate(time.min(plan.duration())).position.xy(),
            format!(
                " {} would need {angle_deg:.1}° (range {lower_deg:.1}° … {upper_deg:.1}°) at t = \
                 {time:.2} s",
                joint.name()
            ),
        ),
        EngineError::KickLegTooFast {
            time, joint, ratio, ..
        } => (
            plan.evaluate(time.min(plan.duration())).position.xy(),
            format!(
                " {} would need {ratio:.2} × its velocity limit at t = {time:.2} s",
                joint.name()
            ),
        ),
        EngineError::KickLegReach { time, .. } => (
            plan.evaluate(time.min(plan.duration())).position.xy(),
            format!(" the kick leg cannot reach here (t = {time:.2} s)"),
        ),
        _ => return,
    };
    let p = t.to_screen(&at);
    painter.circle(p, 6.0, red.gamma_multiply(0.5), Stroke::new(2.0, red));
    painter.text(
        p + Vec2::new(8.0, 0.0),
        Align2::LEFT_CENTER,
        label,
        font,
        red,
    );
}

/// The physics plant's ball outcome in the top view: the launch direction as an arrow from the
/// ball (beside the demanded one, the handle), a dashed line towards where the ball came to
/// rest, its rest point (when in view) and a label.
pub(super) fn launch_marks(
    painter: &egui::Painter,
    t: &Transform,
    ball: Vector2<f64>,
    outcome: &BallOutcome,
    length: f32,
) {
    let start = t.to_screen(&ball);
    let angle = outcome.launch_direction.to_radians();
    // Screen y points down, the support frame's y to the left (up on the screen).
    #[allow(clippy::cast_possible_truncation)]
    let direction = Vec2::new(angle.cos() as f32, -(angle.sin() as f32));
    let stroke = Stroke::new(2.5, palette::LAUNCH);
    painter.arrow(start, direction * length * 1.4, stroke);
    let rest = Vector2::new(outcome.rest_position[0], outcome.rest_position[1]);
    let rest_screen = t.to_screen(&rest);
    painter.add(Shape::dashed_line(
        &[start, rest_screen],
        Stroke::new(1.2, palette::LAUNCH),
        6.0,
        4.0,
    ));
    painter.circle_stroke(rest_screen, 6.0, Stroke::new(2.0, palette::LAUNCH));
    painter.text(
        start + direction * length * 1.45 + Vec2::new(4.0, 0.0),
        Align2::LEFT_CENTER,
        format!(
            "launched {:.1}° ({:+.1}°), {:.2} m/s; rests {:.2} m away",
            outcome.launch_direction,
            outcome.direction_error,
            outcome.launch_speed,
            outcome.distance
        ),
        FontId::proportional(11.0),
        palette::LAUNCH,
    );
}

/// The launch the plan predicts ([`kick_core::impact::planned_launch`], degrees): a dashed arrow
/// from the ball, drawn at once for every edit, before any simulation.
pub(super) fn predicted_mark(
    painter: &egui::Painter,
    t: &Transform,
    ball: Vector2<f64>,
    direction_deg: f64,
    length: f32,
) {
    let start = t.to_screen(&ball);
    let angle = direction_deg.to_radians();
    #[allow(clippy::cast_possible_truncation)]
    let d = Vec2::new(angle.cos() as f32, -(angle.sin() as f32));
    let stroke = Stroke::new(1.5, palette::PREDICTED);
    let end = start + d * length * 1.25;
    painter.add(Shape::dashed_line(&[start, end], stroke, 5.0, 3.0));
    painter.circle_filled(end, 2.5, palette::PREDICTED);
    painter.text(
        end + Vec2::new(4.0, 12.0),
        Align2::LEFT_CENTER,
        format!("predicted {direction_deg:.1}°"),
        FontId::proportional(10.0),
        palette::PREDICTED,
    );
}

/// The rest positions of a robustness study's balls: a dot each, and their mean with a cross.
pub(super) fn draw_study(painter: &egui::Painter, t: &Transform, rests: &[Vector2<f64>]) {
    if rests.is_empty() {
        return;
    }
    for p in rests {
        painter.circle(
            t.to_screen(p),
            3.0,
            palette::STUDY.gamma_multiply(0.6),
            Stroke::new(1.0, palette::STUDY),
        );
    }
    let mean = rests.iter().sum::<Vector2<f64>>() / rests.len() as f64;
    let m = t.to_screen(&mean);
    let clip = painter.clip_rect();
    if !clip.contains(m) {
        // The balls rest metres away: say where, at the edge toward them.
        let at = clip.shrink(16.0).clamp(m);
        painter.text(
            at,
            Align2::CENTER_CENTER,
            format!(
                "{} balls at rest about {:.1} m away (robustness study; zoom out)",
                rests.len(),
                mean.norm()
            ),
            FontId::proportional(10.0),
            palette::STUDY,
        );
        return;
    }
    let stroke = Stroke::new(2.0, palette::STUDY);
    painter.line_segment([m - Vec2::new(7.0, 0.0), m + Vec2::new(7.0, 0.0)], stroke);
    painter.line_segment([m - Vec2::new(0.0, 7.0), m + Vec2::new(0.0, 7.0)], stroke);
    painter.text(
        m + Vec2::new(9.0, 9.0),
        Align2::LEFT_TOP,
        format!("{} balls at rest (robustness study)", rests.len()),
        FontId::proportional(10.0),
        palette::STUDY,
    );
}
