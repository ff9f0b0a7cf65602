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
use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Shape, Stroke, Vec2};
use kick_core::bspline::KickSpline;
use kick_core::engine::EngineError;
use kick_core::robot::RobotModel;
use kick_core::sim::world::BallOutcome;
use kick_core::trajectory::{breakpoints, segment_durations};
use kick_core::{Foot, KickPlan, PlannerParams};
use nalgebra::{Vector2, Vector3};

mod marks;
use marks::{draw_study, draw_violation, launch_marks, predicted_mark};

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
    /// ball keeps this offset to the pointer instead of jumping under it.
    pub grab_offset: Vector2<f64>,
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
            points.extend(plan.reference_points.iter().map(|p| p.xy()));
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
        } = *marks;
        let size = ui.available_size().max(Vec2::new(64.0, 64.0));
        let (rect, response) = ui.allocate_exact_size(size, Sense::click_and_drag());
        response.widget_info(|| {
            egui::WidgetInfo::labeled(egui::Role::Canvas, true, "designer top view")
        });
        self.rect = rect;
        if self.fit_pending {
            self.fit(design, plan, model);
        }
        self.handle_input(ui, &response, design);
        let t = self.transform();
        let painter = ui.painter_at(rect);
        let dark = ui.visuals().dark_mode;
        painter.rect_filled(
            rect,
            0.0,
            if dark {
                Color32::from_gray(24)
            } else {
                Color32::from_gray(250)
            },
        );
        self.grid(&painter, &t, dark);
        draw(&painter, &t, design, plan, model, dark);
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
        painter.text(
            rect.left_bottom() + Vec2::new(6.0, -6.0),
            Align2::LEFT_BOTTOM,
            format!(
                "support-foot frame · ball ({:.1}, {:.1}) mm · direction {:.1}° · drag the ball or the yellow handle; drag elsewhere to pan, scroll to zoom",
                r.ball.x * 1e3,
                r.ball.y * 1e3,
                r.direction.to_degrees()
            ),
            FontId::proportional(11.0),
            ui.visuals().weak_text_color(),
        );
        response
    }

    fn handle_input(&mut self, ui: &egui::Ui, response: &egui::Response, design: &mut Design) {
        let t = self.transform();
        if response.drag_started_by(egui::PointerButton::Primary)
            && let Some(pos) = response.interact_pointer_pos()
        {
            // The pointer may have moved a little before the drag was recognised.
            let start = ui.input(|i| i.pointer.press_origin()).unwrap_or(pos);
            let ball = t.to_screen(&design.request.ball);
            let radius = t.len(design.params.ball_radius).max(PICK_RADIUS);
            self.drag = if start.distance(self.handle_position(design)) <= PICK_RADIUS {
                DragTarget::Direction
            } else if start.distance(ball) <= radius {
                self.grab_offset = design.request.ball - t.to_world(start);
                DragTarget::Ball
            } else {
                DragTarget::None
            };
        }
        if response.dragged()
            && let Some(pos) = response.interact_pointer_pos()
        {
            match self.drag {
                DragTarget::Ball => {
                    let p = t.to_world(pos) + self.grab_offset;
                    // Round to 0.1 mm: the grid of the numbers shown.
                    design.request.ball = p.map(|v| (v * 1e4).round() / 1e4);
                }
                DragTarget::Direction => {
                    let d = t.to_world(pos) - design.request.ball;
                    if d.norm() > 1e-4 {
                        let angle = d.y.atan2(d.x).to_degrees();
                        design.request.direction = ((angle * 10.0).round() / 10.0).to_radians();
                    }
                }
                DragTarget::None => {
                    self.user_view = true;
                    let delta = response.drag_delta();
                    self.view.centre[0] += f64::from(delta.y / self.view.scale);
                    self.view.centre[1] += f64::from(delta.x / self.view.scale);
                }
            }
        }
        if response.drag_stopped() {
            self.drag = DragTarget::None;
        }
        if response.double_clicked() {
            self.request_fit();
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0
                && let Some(pointer) = response.hover_pos()
            {
                self.user_view = true;
                let before = t.to_world(pointer);
                self.view.scale = (self.view.scale * (scroll * 0.002).exp()).clamp(300.0, 20_000.0);
                let after = self.transform().to_world(pointer);
                self.view.centre[0] += before.x - after.x;
                self.view.centre[1] += before.y - after.y;
            }
        }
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
            if major && s > rect.top() + 24.0 {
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
            if major && s > rect.left() + 60.0 {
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

/// The curve the planner rejected when it lowered the speed (paper Fig. 2, left): the spline through
/// the same reference points with the durations of the requested speed, or `None` if the speed was
/// not reduced. Built from the engine's own construction steps (`segment_durations`,
/// `breakpoints`, `KickSpline::interpolate`).
#[must_use]
pub fn requested_speed_curve(plan: &KickPlan, params: &PlannerParams) -> Option<KickSpline> {
    if !plan.speed_reduced {
        return None;
    }
    let durations = segment_durations(
        &plan.reference_points,
        plan.request.duration,
        plan.requested_speed,
        params,
    )
    .ok()?;
    let u = breakpoints(&durations, plan.request.duration);
    KickSpline::interpolate(&u, &plan.reference_points).ok()
}

/// Draws a spline's ground projection, red where the sole origin is out of the reach sphere.
fn draw_reach_coloured(
    painter: &egui::Painter,
    t: &Transform,
    spline: &KickSpline,
    plan: &KickPlan,
    width: f32,
    fade: f32,
) {
    let n = 300u16;
    let total = spline.end();
    let mut prev: Option<Pos2> = None;
    for k in 0..=n {
        let time = total * f64::from(k) / f64::from(n);
        let position = spline.evaluate_fast(time).position;
        let p = t.to_screen(&position.xy());
        let bad = (position - plan.reach_centre).norm() > plan.reach_radius + 1e-12;
        if let Some(q) = prev {
            let colour = if bad {
                palette::UNREACHABLE
            } else {
                palette::TRAJECTORY
            };
            painter.line_segment([q, p], Stroke::new(width, colour.gamma_multiply(fade)));
        }
        prev = Some(p);
    }
}

fn polygon(t: &Transform, points: &[Vector2<f64>], offset: &Vector2<f64>) -> Vec<Pos2> {
    points.iter().map(|p| t.to_screen(&(p + offset))).collect()
}

fn dashed_closed(painter: &egui::Painter, mut points: Vec<Pos2>, stroke: Stroke) {
    if let Some(first) = points.first().copied() {
        points.push(first);
    }
    painter.extend(Shape::dashed_line(&points, stroke, 6.0, 4.0));
}

fn circle_points(t: &Transform, centre: &Vector2<f64>, radius: f64) -> Vec<Pos2> {
    (0..96)
        .map(|k| {
            let a = std::f64::consts::TAU * f64::from(k) / 96.0;
            t.to_screen(&(centre + Vector2::new(a.cos(), a.sin()) * radius))
        })
        .collect()
}

fn draw(
    painter: &egui::Painter,
    t: &Transform,
    design: &Design,
    plan: Option<&KickPlan>,
    model: &RobotModel,
    dark: bool,
) {
    let kick = design.request.kick_foot;
    let support = kick.other();
    let ink = if dark {
        Color32::from_gray(220)
    } else {
        Color32::from_gray(30)
    };
    let font = FontId::proportional(11.0);

    // The support sole and its support polygon (the convex hull).
    let zero = Vector2::zeros();
    let sole = polygon(t, &sole_outline(model, support), &zero);
    painter.add(Shape::convex_polygon(
        polygon(t, &model.support_polygon_of(support), &zero),
        palette::SUPPORT.gamma_multiply(0.18),
        Stroke::NONE,
    ));
    painter.add(Shape::closed_line(sole, Stroke::new(1.5, palette::SUPPORT)));
    dashed_closed(
        painter,
        polygon(t, &model.support_polygon_of(support), &zero),
        Stroke::new(1.0, palette::SUPPORT),
    );
    painter.text(
        t.to_screen(&Vector2::new(-0.06, 0.0)),
        Align2::CENTER_TOP,
        format!("support ({support})"),
        font.clone(),
        palette::SUPPORT,
    );

    // The kick sole at the start.
    let start = plan.map_or_else(
        || start_for(&design.params, kick).xy(),
        |p| p.reference_points[0].xy(),
    );
    let kick_sole = sole_outline(model, kick);
    painter.add(Shape::closed_line(
        polygon(t, &kick_sole, &start),
        Stroke::new(1.5, palette::KICK),
    ));
    painter.text(
        t.to_screen(&(start + Vector2::new(-0.06, 0.0))),
        Align2::CENTER_TOP,
        format!("kick ({kick})"),
        font.clone(),
        palette::KICK,
    );

    let grey = if dark {
        Color32::from_gray(150)
    } else {
        Color32::from_gray(95)
    };
    // The strike-out circle (Fig. 1b), the reach at kick height and the kick hip: the plan's,
    // or without a plan the parameters' (mirrored for a left kick), so that a refused kick still
    // shows where the ball can go.
    let mirror = |v: Vector3<f64>| Vector3::new(v.x, v.y * -kick.lateral_sign(), v.z);
    let p = &design.params;
    let (circle_centre, circle_radius, reach_centre, reach_radius, hip, kick_z) = plan.map_or_else(
        || {
            let c = mirror(Vector3::new(p.circle_centre.x, p.circle_centre.y, 0.0));
            (
                c.xy(),
                p.circle_radius,
                mirror(p.reach_centre()),
                p.reach_radius,
                mirror(p.hip),
                p.kick_height,
            )
        },
        |plan| {
            (
                plan.circle_centre,
                plan.circle_radius,
                plan.reach_centre,
                plan.reach_radius,
                plan.hip,
                plan.reference_points[2].z,
            )
        },
    );
    dashed_closed(
        painter,
        circle_points(t, &circle_centre, circle_radius),
        Stroke::new(1.0, grey),
    );
    // Label the circle on its outer side (away from the support foot).
    let side = -kick.other().lateral_sign();
    let label_at = circle_centre + Vector2::new(-0.5, 0.866 * side) * circle_radius;
    painter.text(
        t.to_screen(&label_at),
        if side > 0.0 {
            Align2::RIGHT_CENTER
        } else {
            Align2::LEFT_CENTER
        },
        "strike-out circle",
        font.clone(),
        grey,
    );
    let h = kick_z - reach_centre.z;
    let reach2 = reach_radius * reach_radius - h * h;
    if reach2 > 0.0 {
        let points = circle_points(t, &reach_centre.xy(), reach2.sqrt());
        painter.extend(Shape::dotted_line(
            &[points.as_slice(), &points[..1]].concat(),
            palette::UNREACHABLE.gamma_multiply(0.6),
            5.0,
            1.0,
        ));
    }
    let hip = t.to_screen(&hip.xy());
    painter.line_segment(
        [hip - Vec2::splat(5.0), hip + Vec2::splat(5.0)],
        Stroke::new(1.5, grey),
    );
    painter.line_segment(
        [hip + Vec2::new(-5.0, 5.0), hip + Vec2::new(5.0, -5.0)],
        Stroke::new(1.5, grey),
    );
    // Below the cross, clear of the reference points' labels beside the curve.
    painter.text(
        hip + Vec2::new(0.0, 8.0),
        Align2::CENTER_TOP,
        "kick hip",
        font.clone(),
        grey,
    );
    let Some(plan) = plan else {
        return;
    };

    // The kick sole at ball contact (b), its front contour and the contact point with its tangent.
    let b = plan.ball_contact_origin.xy();
    dashed_closed(
        painter,
        polygon(t, &kick_sole, &b),
        Stroke::new(1.0, palette::KICK.gamma_multiply(0.8)),
    );
    let contour = design.params.contour.for_foot(kick);
    let contour_points: Vec<Pos2> = (0..=40)
        .map(|k| t.to_screen(&(b + contour.position(f64::from(k) / 40.0))))
        .collect();
    painter.add(Shape::line(contour_points, Stroke::new(2.0, palette::KICK)));
    let contact = b + plan.contact.point;
    let tangent = plan.contact.tangent.normalize() * 0.03;
    painter.line_segment(
        [
            t.to_screen(&(contact - tangent)),
            t.to_screen(&(contact + tangent)),
        ],
        Stroke::new(1.5, ink),
    );
    painter.circle_filled(t.to_screen(&contact), 3.5, ink);
    painter.text(
        t.to_screen(&(contact + tangent)),
        Align2::LEFT_CENTER,
        " contact",
        font.clone(),
        ink,
    );

    // de Boor points and their control polygon.
    let de_boor: Vec<Pos2> = plan
        .spline
        .de_boor_points()
        .iter()
        .map(|p| t.to_screen(&p.xy()))
        .collect();
    painter.extend(Shape::dashed_line(
        &de_boor,
        Stroke::new(1.0, palette::DE_BOOR.gamma_multiply(0.8)),
        4.0,
        3.0,
    ));
    for (i, p) in de_boor.iter().enumerate() {
        painter.rect_filled(
            Rect::from_center_size(*p, Vec2::splat(6.0)),
            0.0,
            palette::DE_BOOR,
        );
        // d0 = d1 and d6 = d7 coincide: label once.
        if i != 1 && i != 7 {
            painter.text(
                *p + Vec2::new(5.0, 4.0),
                Align2::LEFT_TOP,
                format!("d{i}"),
                FontId::proportional(10.0),
                palette::DE_BOOR,
            );
        }
    }

    // At a reduced speed, the rejected curve of the requested speed, faint (Fig. 2, left).
    if let Some(rejected) = requested_speed_curve(plan, &design.params) {
        draw_reach_coloured(painter, t, &rejected, plan, 1.5, 0.45);
        // Label it where it is farthest out of reach.
        let (far, _) = (0..=200u16)
            .map(|k| {
                let p = rejected
                    .evaluate_fast(rejected.end() * f64::from(k) / 200.0)
                    .position;
                (p, (p - plan.reach_centre).norm())
            })
            .fold((plan.reach_centre, 0.0), |best, x| {
                if x.1 > best.1 { x } else { best }
            });
        painter.text(
            t.to_screen(&far.xy()),
            Align2::LEFT_TOP,
            format!(
                " rejected: {:.2} m/s leaves the reach",
                plan.requested_speed
            ),
            font.clone(),
            palette::UNREACHABLE.gamma_multiply(0.8),
        );
    }
    // The spline, red where the ankle would be out of reach.
    draw_reach_coloured(painter, t, &plan.spline, plan, 2.5, 1.0);

    // The six reference points.
    for (i, r) in plan.reference_points.iter().enumerate() {
        let p = t.to_screen(&r.xy());
        painter.circle(
            p,
            4.0,
            Color32::WHITE,
            Stroke::new(2.0, palette::TRAJECTORY),
        );
        painter.text(
            p + Vec2::new(-6.0, -4.0),
            Align2::RIGHT_BOTTOM,
            format!("r{i}"),
            font.clone(),
            palette::TRAJECTORY,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kick_core::{KickRequest, plan};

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
