//! The designer: a top view of the kick in the support-foot frame (paper Section 2, Fig. 1–2).
//!
//! It draws the soles from the robot model, the support polygon, the strike-out circle, the reach
//! at kick height, the six reference points, the de Boor points with their control polygon, the
//! spline (red where the ankle is out of reach), the contact point with its tangent, the kick hip
//! and the ball with its direction handle. The ball and the handle are dragged with the primary
//! button; dragging elsewhere pans, scrolling zooms, a double click (or F) fits the view to the feet, ball
//! and curve; it also fits itself after a change of foot or a refused kick unless the user has
//! zoomed or panned.
//!
//! Screen: x forward points up, y left points left; a millimetre grid underneath.

use crate::design::{Design, start_for};
use crate::view3d::palette;
use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Vec2};
use kick_core::engine::EngineError;
use kick_core::robot::RobotModel;
use kick_core::sim::world::BallOutcome;
use kick_core::{Foot, KickPlan};
use nalgebra::{Vector2, Vector3};

mod draw;
mod input;

/// A drawing area filling what `ui` has left (at least `min` points), clickable and draggable,
/// named `label` for screen readers and tests. Its id is fixed (made from `label`): an automatic
/// one follows the widgets before it, and a message appearing above in the middle of a drag
/// would end the drag.
pub fn canvas(ui: &mut egui::Ui, min: Vec2, label: &'static str) -> (Rect, egui::Response) {
    let size = ui.available_size().max(min);
    let (rect, _) = ui.allocate_exact_size(size, Sense::hover());
    let response = ui.interact(
        rect,
        egui::Id::unique(("kick-studio canvas", label)),
        Sense::click_and_drag(),
    );
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, label));
    (rect, response)
}

/// The background of the designer's views (and of the caption band under the top view).
#[must_use]
pub fn canvas_background(dark: bool) -> Color32 {
    if dark {
        Color32::from_gray(24)
    } else {
        Color32::from_gray(250)
    }
}

/// Paints the first of `texts` (longest first) that fits in `width` points, or the last one.
pub fn fitting_text(
    painter: &egui::Painter,
    at: Pos2,
    anchor: Align2,
    width: f32,
    texts: &[&str],
    font: &FontId,
    colour: Color32,
) {
    let layout = |t: &str| painter.layout_no_wrap(t.to_owned(), font.clone(), colour);
    let galley = texts
        .iter()
        .map(|t| layout(t))
        .find(|g| g.size().x <= width)
        .or_else(|| texts.last().map(|t| layout(t)));
    if let Some(galley) = galley {
        let rect = anchor.anchor_size(at, galley.size());
        painter.galley(rect.min, galley, colour);
    }
}

/// The spacing of the axis labels, mm: the smallest of 50, 100, 200 and 500 mm that puts two
/// labels at least `min_points` apart at `points_per_metre` (labels closer than that would run
/// into each other in a small window).
#[must_use]
pub fn label_step_mm(points_per_metre: f32, min_points: f32) -> i64 {
    [50, 100, 200, 500]
        .into_iter()
        .find(|mm| {
            #[allow(clippy::cast_precision_loss, reason = "a few hundred mm")]
            let points = *mm as f32 / 1000.0 * points_per_metre;
            points >= min_points
        })
        .unwrap_or(1000)
}
mod labels;
mod marks;
mod side;
use draw::draw;
pub use draw::requested_speed_curve;
use marks::{draw_study, draw_violation, launch_marks, predicted_mark};
pub use side::{SideInput, SideTransform, SideView};

/// Distance of the direction handle from the ball centre, beyond the ball's radius, m.
pub const HANDLE_DISTANCE: f64 = 0.04;
/// Pick radius of the ball and handle, screen points.
const PICK_RADIUS: f32 = 12.0;

/// The designer's view transform (persisted with the UI state).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DesignerView {
    /// Screen points per metre.
    pub scale: f32,
    /// The support-foot-frame point at the centre of the view, m.
    pub centre: [f64; 2],
}

impl Default for DesignerView {
    fn default() -> Self {
        Self {
            scale: 1200.0,
            centre: [0.08, -0.04],
        }
    }
}

/// What is being dragged.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DragTarget {
    /// Nothing (or the view: panning).
    #[default]
    None,
    /// The ball.
    Ball,
    /// The direction handle.
    Direction,
    /// An editable reference point (r₁, r₄, r₅).
    Point(crate::edits::Edit),
}

/// The designer widget's state.
#[derive(Clone, Debug)]
pub struct Designer {
    /// View transform.
    pub view: DesignerView,
    /// The drag in progress.
    pub drag: DragTarget,
    /// The screen rectangle of the last frame (for tests and the e2e driver).
    pub rect: Rect,
    /// Ball centre minus the ground point under the pointer when the ball was grabbed, m: the
    /// ball keeps this offset to the pointer instead of jumping under it. For a reference point:
    /// the ground point where it was grabbed.
    pub grab_offset: Vector2<f64>,
    /// The grabbed reference point's edit offset when it was grabbed (kick frame), m.
    pub grab_point_offset: Vector3<f64>,
    /// Where the pointer is in the world during a drag of the ball or a reference point, m:
    /// where it was grabbed, moved by the pointer's screen motion mapped through the view of
    /// each frame. A view that moves under a pointer held still (the layout above the designer
    /// changes, a fit) does not move what is dragged, and after a zoom in the middle of a drag
    /// it follows the pointer at the new scale.
    pub drag_pointer: Vector2<f64>,
    /// The pointer's screen position at the last frame of that drag, points.
    pub drag_last: Pos2,
    /// The user zoomed or panned since the last fit: automatic fits keep the user's view.
    pub user_view: bool,
    /// A fit was asked for ([`Designer::request_fit`]); done when the designer is next drawn.
    pub fit_pending: bool,
}

impl Default for Designer {
    fn default() -> Self {
        Self {
            view: DesignerView::default(),
            drag: DragTarget::None,
            rect: Rect::from_min_size(Pos2::ZERO, Vec2::splat(400.0)),
            grab_offset: Vector2::zeros(),
            grab_point_offset: Vector3::zeros(),
            drag_pointer: Vector2::zeros(),
            drag_last: Pos2::ZERO,
            user_view: false,
            fit_pending: false,
        }
    }
}

/// Maps between the support-foot frame (m) and the screen (points).
#[derive(Clone, Copy, Debug)]
pub struct Transform {
    rect: Rect,
    view: DesignerView,
}

impl Transform {
    /// Screen position of a ground point.
    #[must_use]
    pub fn to_screen(&self, p: &Vector2<f64>) -> Pos2 {
        let c = self.rect.center();
        #[allow(clippy::cast_possible_truncation)]
        let (dx, dy) = (
            (p.y - self.view.centre[1]) as f32,
            (p.x - self.view.centre[0]) as f32,
        );
        Pos2::new(c.x - dx * self.view.scale, c.y - dy * self.view.scale)
    }

    /// Ground point under a screen position.
    #[must_use]
    pub fn to_world(&self, s: Pos2) -> Vector2<f64> {
        let c = self.rect.center();
        Vector2::new(
            self.view.centre[0] + f64::from((c.y - s.y) / self.view.scale),
            self.view.centre[1] + f64::from((c.x - s.x) / self.view.scale),
        )
    }

    /// A length in metres on screen.
    #[must_use]
    pub fn len(&self, metres: f64) -> f32 {
        #[allow(clippy::cast_possible_truncation)]
        let l = metres as f32 * self.view.scale;
        l
    }
}

/// What the designer marks on the plan besides the design itself.
#[derive(Clone, Copy, Debug, Default)]
pub struct Marks<'a> {
    /// The kick sole now (playback), support-foot frame, m.
    pub foot_now: Option<Vector2<f64>>,
    /// The physics plant's ball outcome.
    pub ball_outcome: Option<&'a BallOutcome>,
    /// Why the engine refuses the planned kick (drawn where it happens).
    pub refusal: Option<&'a EngineError>,
    /// The launch direction the plan predicts, degrees ([`kick_core::impact::planned_launch`]).
    pub predicted_direction: Option<f64>,
    /// Where a robustness study's balls came to rest, support-foot frame, m.
    pub study_rests: &'a [Vector2<f64>],
    /// Where the ball of a refused kick could be ([`crate::ball_search`]), support-foot frame, m.
    pub suggested_ball: Option<Vector2<f64>>,
    /// The engine lowered the speed for the servos
    /// ([`kick_core::engine::Adaptation::SpeedLoweredForServos`]), not eq. 7 for the reach: no
    /// rejected curve to draw.
    pub slowed_for_servos: bool,
}

/// The sole outline of `foot` in its sole frame (from the model's left outline).
#[must_use]
pub fn sole_outline(model: &RobotModel, foot: Foot) -> Vec<Vector2<f64>> {
    model
        .sole_outline
        .iter()
        .map(|p| Vector2::new(p.x, p.y * foot.lateral_sign()))
        .collect()
}

impl Designer {
    /// The transform of the last drawn frame.
    #[must_use]
    pub fn transform(&self) -> Transform {
        Transform {
            rect: self.rect,
            view: self.view,
        }
    }

    /// Asks for a fit of the view on the next frame (the F key, a double click): the user's own
    /// view is given up.
    pub fn request_fit(&mut self) {
        self.user_view = false;
        self.fit_pending = true;
    }

    /// Fits the view to what a designer works on: both feet (the kick foot at the start pose),
    /// the ball and its direction handle, the kick-foot curve and its reference points, with a
    /// margin for their labels (in the last frame's rectangle).
    pub fn fit(&mut self, design: &Design, plan: Option<&KickPlan>, model: &RobotModel) {
        let kick = design.request.kick_foot;
        let kick_origin = start_for(&design.params, kick).xy();
        let mut points: Vec<Vector2<f64>> = model.foot_outline(kick.other());
        points.extend(model.foot_outline(kick).iter().map(|p| p + kick_origin));
        let r = &design.request;
        let radius = design.params.ball_radius;
        for (dx, dy) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
            points.push(r.ball + Vector2::new(dx, dy) * radius);
        }
        points.push(r.ball + r.direction_vector() * (radius + HANDLE_DISTANCE + 0.01));
        if let Some(plan) = plan {
            points.extend(plan.reference_points.iter().map(Vector3::xy));
            let n = 40;
            for k in 0..=n {
                let t = plan.spline.end() * f64::from(k) / f64::from(n);
                points.push(plan.spline.evaluate_fast(t).position.xy());
            }
        }
        let (mut lo, mut hi) = (points[0], points[0]);
        for p in &points {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        // Screen x shows −y, screen y shows −x; 36 points of margin each side for labels.
        let margin = 36.0;
        let w = (self.rect.width() - 2.0 * margin).max(32.0);
        let h = (self.rect.height() - 2.0 * margin).max(32.0);
        #[allow(clippy::cast_possible_truncation)]
        let (ex, ey) = (
            ((hi.x - lo.x) as f32).max(0.02),
            ((hi.y - lo.y) as f32).max(0.02),
        );
        self.view.scale = (w / ey).min(h / ex).clamp(300.0, 20_000.0);
        let centre = (lo + hi) / 2.0;
        self.view.centre = [centre.x, centre.y];
        self.fit_pending = false;
    }

    /// Screen position of the direction handle for `design`.
    #[must_use]
    pub fn handle_position(&self, design: &Design) -> Pos2 {
        let r = &design.request;
        let p = r.ball + r.direction_vector() * (design.params.ball_radius + HANDLE_DISTANCE);
        self.transform().to_screen(&p)
    }

    /// Shows the designer; edits `design` when the ball or handle is dragged. `foot_now` is the
    /// kick-foot sole origin at the animation time, drawn as a marker.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        design: &mut Design,
        plan: Option<&KickPlan>,
        model: &RobotModel,
        marks: &Marks<'_>,
    ) -> egui::Response {
        let Marks {
            foot_now,
            ball_outcome,
            refusal,
            predicted_direction,
            study_rests,
            suggested_ball,
            slowed_for_servos,
        } = *marks;
        let (rect, response) = canvas(ui, Vec2::new(64.0, 64.0), "designer top view");
        self.rect = rect;
        if self.fit_pending {
            self.fit(design, plan, model);
        }
        self.handle_input(ui, &response, design, plan);
        let t = self.transform();
        let painter = ui.painter_at(rect);
        let dark = ui.visuals().dark_mode;
        painter.rect_filled(rect, 0.0, canvas_background(dark));
        self.grid(&painter, &t, dark);
        draw(&painter, &t, design, plan, model, dark, slowed_for_servos);
        if let (Some(plan), Some(refusal)) = (plan, refusal) {
            draw_violation(&painter, &t, plan, model, refusal);
        }
        if let Some(p) = foot_now {
            let s = t.to_screen(&p);
            painter.circle_stroke(s, 5.0, Stroke::new(2.0, palette::KICK));
            painter.line_segment(
                [s - Vec2::new(7.0, 0.0), s + Vec2::new(7.0, 0.0)],
                Stroke::new(1.0, palette::KICK),
            );
        }
        // The ball and its handle on top.
        let r = &design.request;
        let ball = t.to_screen(&r.ball);
        let radius = t.len(design.params.ball_radius);
        painter.circle(
            ball,
            radius,
            palette::BALL.gamma_multiply(if dark { 0.18 } else { 0.5 }),
            Stroke::new(
                if self.drag == DragTarget::Ball {
                    3.0
                } else {
                    1.5
                },
                if dark {
                    Color32::from_gray(230)
                } else {
                    Color32::from_gray(40)
                },
            ),
        );
        let handle = self.handle_position(design);
        let arrow = Stroke::new(2.0, Color32::from_rgb(30, 30, 30).linear_multiply(1.0));
        let arrow = if dark {
            Stroke::new(2.0, Color32::from_gray(220))
        } else {
            arrow
        };
        painter.arrow(ball, handle - ball, arrow);
        draw_study(&painter, &t, study_rests);
        if let Some(to) = suggested_ball {
            marks::draw_suggested_ball(&painter, &t, &r.ball, &to, design.params.ball_radius, dark);
        }
        if let Some(direction) = predicted_direction {
            predicted_mark(&painter, &t, r.ball, direction, handle.distance(ball));
        }
        if let Some(outcome) = ball_outcome {
            launch_marks(&painter, &t, r.ball, outcome, handle.distance(ball));
        }
        painter.circle(
            handle,
            7.0,
            Color32::from_rgb(250, 200, 40),
            Stroke::new(
                if self.drag == DragTarget::Direction {
                    3.0
                } else {
                    1.5
                },
                Color32::from_gray(40),
            ),
        );
        // The caption on its own band along the bottom, over the drawing (the fit keeps a
        // margin wider than the band), so that it never reads as part of it.
        let band = Rect::from_min_max(
            rect.left_bottom() - Vec2::new(0.0, 17.0),
            rect.right_bottom(),
        );
        painter.rect_filled(band, 0.0, canvas_background(dark));
        let where_ = format!(
            "ball ({:.1}, {:.1}) mm · direction {:.1}°",
            r.ball.x * 1e3,
            r.ball.y * 1e3,
            r.direction.to_degrees()
        );
        fitting_text(
            &painter,
            band.left_center() + Vec2::new(6.0, 0.0),
            Align2::LEFT_CENTER,
            band.width() - 12.0,
            &[
                &format!(
                    "support-foot frame · {where_} · drag the ball, the yellow handle or r1, r4, r5; elsewhere to pan, scroll to zoom, F to fit"
                ),
                &format!("{where_} · drag the ball, the handle or r1, r4, r5; F to fit"),
                &where_,
            ],
            &FontId::proportional(11.0),
            ui.visuals().weak_text_color(),
        );
        response
    }

    fn grid(&self, painter: &egui::Painter, t: &Transform, dark: bool) {
        let rect = self.rect;
        let a = t.to_world(rect.left_top());
        let b = t.to_world(rect.right_bottom());
        let (x0, x1) = (a.x.min(b.x), a.x.max(b.x));
        let (y0, y1) = (a.y.min(b.y), a.y.max(b.y));
        let fine = if dark {
            Color32::from_gray(38)
        } else {
            Color32::from_gray(232)
        };
        let coarse = if dark {
            Color32::from_gray(60)
        } else {
            Color32::from_gray(200)
        };
        let label = if dark {
            Color32::from_gray(120)
        } else {
            Color32::from_gray(140)
        };
        // 10 mm lines if they are at least 6 points apart, else 50 mm only.
        let step_mm: i64 = if t.len(0.01) >= 6.0 { 10 } else { 50 };
        // Grid indices of a view at most a few metres wide.
        #[allow(clippy::cast_possible_truncation)]
        let range = |lo: f64, hi: f64| {
            ((lo * 1000.0 / step_mm as f64).floor() as i64)
                ..=((hi * 1000.0 / step_mm as f64).ceil() as i64)
        };
        // Labels far enough apart for their text: x labels stand on their line, y labels
        // ("y −150") side by side.
        let (x_labels, y_labels) = (
            label_step_mm(self.view.scale, 16.0),
            label_step_mm(self.view.scale, 46.0),
        );
        for k in range(x0, x1) {
            let mm = k * step_mm;
            let x = mm as f64 / 1000.0;
            let s = t.to_screen(&Vector2::new(x, 0.0)).y;
            let major = mm % 50 == 0;
            painter.hline(
                rect.x_range(),
                s,
                Stroke::new(1.0, if major { coarse } else { fine }),
            );
            if mm % x_labels == 0 && s > rect.top() + 24.0 {
                painter.text(
                    Pos2::new(rect.left() + 3.0, s - 1.0),
                    Align2::LEFT_BOTTOM,
                    format!("x {mm} mm"),
                    FontId::proportional(10.0),
                    label,
                );
            }
        }
        for k in range(y0, y1) {
            let mm = k * step_mm;
            let y = mm as f64 / 1000.0;
            let s = t.to_screen(&Vector2::new(0.0, y)).x;
            let major = mm % 50 == 0;
            painter.vline(
                s,
                rect.y_range(),
                Stroke::new(1.0, if major { coarse } else { fine }),
            );
            if mm % y_labels == 0 && s > rect.left() + 60.0 {
                painter.text(
                    Pos2::new(s + 2.0, rect.top() + 2.0),
                    Align2::LEFT_TOP,
                    format!("y {mm}"),
                    FontId::proportional(10.0),
                    label,
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kick_core::bspline::KickSpline;

    #[test]
    fn axis_labels_thin_out_when_the_view_is_small() {
        // 1000 points per metre: 50 mm is 50 points.
        assert_eq!(label_step_mm(1000.0, 46.0), 50);
        assert_eq!(label_step_mm(600.0, 46.0), 100);
        assert_eq!(label_step_mm(300.0, 46.0), 200);
        assert_eq!(label_step_mm(100.0, 46.0), 500);
        assert_eq!(label_step_mm(10.0, 46.0), 1000);
    }
    use kick_core::{KickRequest, PlannerParams, plan};

    #[test]
    fn the_rejected_curve_leaves_the_reach_and_the_plan_does_not() {
        let request = KickRequest {
            direction: 30f64.to_radians(),
            duration: 1.2,
            speed: 2.5,
            ..KickRequest::default()
        };
        let params = PlannerParams::default();
        let plan = plan(&request, &params).unwrap();
        assert!(plan.speed_reduced);
        let rejected = requested_speed_curve(&plan, &params).unwrap();
        let outside = |s: &KickSpline| {
            (0..=400).any(|k| {
                let p = s.evaluate_fast(s.end() * f64::from(k) / 400.0).position;
                (p - plan.reach_centre).norm() > plan.reach_radius + 1e-9
            })
        };
        assert!(outside(&rejected));
        assert!(!outside(&plan.spline));
        for (a, b) in rejected.breakpoints().iter().zip(plan.spline.breakpoints()) {
            assert!(a.is_finite() && b.is_finite());
        }
        assert!(
            requested_speed_curve(
                &kick_core::plan(&KickRequest::default(), &params).unwrap(),
                &params
            )
            .is_none()
        );
    }

    #[test]
    fn transform_round_trips() {
        let designer = Designer::default();
        let t = designer.transform();
        let p = Vector2::new(0.123, -0.045);
        assert!((t.to_world(t.to_screen(&p)) - p).norm() < 1e-6);
        // x forward is up, y left is left.
        let up = t.to_screen(&Vector2::new(0.1, 0.0));
        let origin = t.to_screen(&Vector2::zeros());
        let left = t.to_screen(&Vector2::new(0.0, 0.1));
        assert!(up.y < origin.y && left.x < origin.x);
    }
}
