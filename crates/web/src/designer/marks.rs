//! What the designer marks on the plan besides the design: where a refused kick breaks a rule,
//! the physics plant's launch and the ball's rest, the plan's predicted launch, the rest
//! positions of a robustness study's balls, and where the ball of a refused kick could be.

use super::draw::{circle_points, dashed_closed, polygon};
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

/// The unit screen vector of the ground direction `angle` (rad from the support frame's x
/// axis, counter-clockwise seen from above) at `at`: through the view's transform, so that 0°
/// (forward) points up on the screen as the x axis does.
fn screen_direction(t: &Transform, at: Vector2<f64>, angle: f64) -> Vec2 {
    let ahead = at + Vector2::new(angle.cos(), angle.sin()) * 0.1;
    (t.to_screen(&ahead) - t.to_screen(&at)).normalized()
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
    let direction = screen_direction(t, ball, outcome.launch_direction.to_radians());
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
    text_inside(
        painter,
        start + direction * length * 0.8 - direction.rot90() * 10.0,
        Align2::LEFT_CENTER,
        format!(
            "launched {:.1}° ({:+.1}°), {:.2} m/s; rests {:.2} m away",
            outcome.launch_direction,
            outcome.direction_error,
            outcome.launch_speed,
            outcome.distance
        ),
        11.0,
        palette::LAUNCH,
    );
}

/// Paints `text` at `at` (by `anchor`), moved into the painter's clip rectangle (below its top
/// band of axis labels) where it would leave it.
fn text_inside(
    painter: &egui::Painter,
    at: egui::Pos2,
    anchor: Align2,
    text: String,
    size: f32,
    colour: egui::Color32,
) {
    let galley = painter.layout_no_wrap(text, FontId::proportional(size), colour);
    let rect = anchor.anchor_size(at, galley.size());
    let room = painter.clip_rect();
    let room =
        egui::Rect::from_min_max(room.min + Vec2::new(4.0, 18.0), room.max - Vec2::splat(4.0));
    let dx = (room.left() - rect.left()).max(0.0) + (room.right() - rect.right()).min(0.0);
    let dy = (room.top() - rect.top()).max(0.0) + (room.bottom() - rect.bottom()).min(0.0);
    painter.galley(rect.min + Vec2::new(dx, dy), galley, colour);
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
    let d = screen_direction(t, ball, direction_deg.to_radians());
    let stroke = Stroke::new(1.5, palette::PREDICTED);
    let end = start + d * length * 1.25;
    painter.add(Shape::dashed_line(&[start, end], stroke, 5.0, 3.0));
    painter.circle_filled(end, 2.5, palette::PREDICTED);
    text_inside(
        painter,
        start + d * length * 0.8 - d.rot90() * 10.0 + Vec2::new(0.0, 14.0),
        Align2::LEFT_CENTER,
        format!("predicted {direction_deg:.1}°"),
        10.0,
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
        text_inside(
            painter,
            at,
            Align2::CENTER_CENTER,
            format!(
                "{} balls at rest about {:.1} m away (robustness study; zoom out)",
                rests.len(),
                mean.norm()
            ),
            10.0,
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

/// Where the ball of a refused kick could be ([`crate::ball_search`]): the ball's outline there,
/// dashed, an arrow from the ball to it and what it means; `dark` picks the text colour.
pub(super) fn draw_suggested_ball(
    painter: &egui::Painter,
    t: &Transform,
    from: &Vector2<f64>,
    to: &Vector2<f64>,
    radius: f64,
    dark: bool,
) {
    let colour = if dark {
        palette::EDITED
    } else {
        palette::EDITED_ON_LIGHT
    };
    let stroke = Stroke::new(1.5, colour);
    dashed_closed(painter, circle_points(t, to, radius), stroke);
    let (a, b) = (t.to_screen(from), t.to_screen(to));
    if a.distance(b) > 4.0 {
        painter.arrow(a, b - a, Stroke::new(1.0, colour));
    }
    text_inside(
        painter,
        b + Vec2::new(0.0, t.len(radius) + 4.0),
        Align2::CENTER_TOP,
        "the kick as designed works from here".to_owned(),
        11.0,
        colour,
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::designer::DesignerView;

    #[test]
    fn a_ground_direction_points_on_the_screen_as_the_axes_do() {
        let t = Transform {
            rect: egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(400.0, 300.0)),
            view: DesignerView::default(),
        };
        let ball = Vector2::new(0.17, -0.1);
        // Forward (x) is up on the screen, left (y) is left.
        let up = screen_direction(&t, ball, 0.0);
        assert!((up - Vec2::new(0.0, -1.0)).length() < 1e-6, "{up:?}");
        let left = screen_direction(&t, ball, std::f64::consts::FRAC_PI_2);
        assert!((left - Vec2::new(-1.0, 0.0)).length() < 1e-6, "{left:?}");
        // 45° to the left: up and left.
        let diagonal = screen_direction(&t, ball, std::f64::consts::FRAC_PI_4);
        let h = std::f32::consts::FRAC_1_SQRT_2;
        assert!(
            (diagonal - Vec2::new(-h, -h)).length() < 1e-5,
            "{diagonal:?}"
        );
    }
}
