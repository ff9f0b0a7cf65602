//! The side view (x–z): the kick-foot path seen from the kick side, with the soles of both feet
//! (the foot solids from the sole up to their height), the ball, the kick plane, the reference
//! points, the engine's raise for foot clearance, the lowering back to the start and the lowest
//! clearance between the feet marked.
//!
//! The kick plane (its handle at the right end of the plane) and r₅ are dragged here: the
//! plane's height sets [`kick_core::PlannerParams::kick_height`], r₅ its
//! [`kick_core::PlannerParams::end_offset`] in x and z. A double click on an edited handle takes
//! the edit back.
//!
//! Screen: x forward points right, z up points up, one scale for both (the path's true shape).

use crate::design::Design;
use crate::edits::Edit;
use crate::view3d::palette;
use egui::{Align2, Color32, FontId, Pos2, Rect, Shape, Stroke, Vec2};
use kick_core::KickPlan;
use kick_core::engine::FootRaise;
use kick_core::engine::collision::FootClearance;
use kick_core::robot::RobotModel;
use nalgebra::{Vector2, Vector3};

/// Pick radius of the side view's handles, screen points.
const PICK: f32 = 9.0;
/// Margin around the drawing, screen points.
const MARGIN: f32 = 14.0;

/// What the side view shows besides the design.
#[derive(Clone, Copy)]
pub struct SideInput<'a> {
    /// The plan (`None`: the request is infeasible; only the feet and the ball are drawn).
    pub plan: Option<&'a KickPlan>,
    /// The robot (foot outlines).
    pub model: &'a RobotModel,
    /// Height of the foot solids above their soles, m.
    pub solid_height: f64,
    /// The engine's raise of the kick foot over the spline for foot clearance.
    pub raise: Option<&'a FootRaise>,
    /// The lowest clearance between the feet along the commanded path.
    pub clearance: Option<&'a FootClearance>,
    /// The kick sole at the animation time, m.
    pub foot_now: Option<Vector3<f64>>,
}

/// The side view's state.
#[derive(Clone, Debug)]
pub struct SideView {
    /// The screen rectangle of the last frame (tests and the e2e driver).
    pub rect: Rect,
    /// The handle being dragged.
    pub drag: Option<Edit>,
    /// The kick plane handle's screen position in the last frame (tests and the e2e driver).
    pub plane_handle: Option<Pos2>,
    /// r₅'s screen position in the last frame.
    pub end_handle: Option<Pos2>,
    /// The view while a drag lasts (the drawing does not rescale under the pointer).
    frozen: Option<SideTransform>,
    /// The (x, z) where the drag started, m, and the edit's offset then (kick frame), m.
    grab: (Vector2<f64>, Vector3<f64>),
}

impl Default for SideView {
    fn default() -> Self {
        Self {
            rect: Rect::from_min_size(Pos2::ZERO, Vec2::new(400.0, 120.0)),
            drag: None,
            plane_handle: None,
            end_handle: None,
            frozen: None,
            grab: (Vector2::zeros(), Vector3::zeros()),
        }
    }
}

/// Maps (x, z) in the support-foot frame (m) to the screen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SideTransform {
    /// The screen point of (x0, z0).
    origin: Pos2,
    /// (x0, z0), m.
    low: Vector2<f64>,
    /// Screen points per metre.
    scale: f32,
}

impl SideTransform {
    /// The screen point of (x, z).
    #[must_use]
    #[allow(clippy::cast_possible_truncation, reason = "screen coordinates")]
    pub fn to_screen(&self, x: f64, z: f64) -> Pos2 {
        Pos2::new(
            self.origin.x + ((x - self.low.x) as f32) * self.scale,
            self.origin.y - ((z - self.low.y) as f32) * self.scale,
        )
    }

    /// (x, z) of a screen point, m.
    #[must_use]
    pub fn to_world(&self, p: Pos2) -> Vector2<f64> {
        Vector2::new(
            self.low.x + f64::from((p.x - self.origin.x) / self.scale),
            self.low.y + f64::from((self.origin.y - p.y) / self.scale),
        )
    }
}

/// The x extent of an outline shifted by `x`, m.
fn x_extent(outline: &[Vector2<f64>], x: f64) -> (f64, f64) {
    outline
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.x + x), hi.max(p.x + x))
        })
}

/// The kick plane handle: at the kick height, 12 mm beyond the forward-most of r₁ … r₄.
fn plane_handle(plan: &KickPlan) -> Vector2<f64> {
    let x = plan.reference_points[1..5]
        .iter()
        .map(|r| r.x)
        .fold(f64::NEG_INFINITY, f64::max);
    Vector2::new(x + 0.012, plan.reference_points[2].z)
}

impl SideView {
    /// The transform fitting the feet, the ball and the path into `rect`.
    fn fit(rect: Rect, design: &Design, input: &SideInput<'_>) -> SideTransform {
        let kick = design.request.kick_foot;
        let (sx0, sx1) = x_extent(&input.model.foot_outline(kick.other()), 0.0);
        let start = input.plan.map_or(0.0, |p| p.reference_points[0].x);
        let (kx0, kx1) = x_extent(&input.model.foot_outline(kick), start);
        let r = design.params.ball_radius;
        let (mut x0, mut x1) = (sx0.min(kx0), sx1.max(kx1));
        x0 = x0.min(design.request.ball.x - r);
        x1 = x1.max(design.request.ball.x + r);
        let mut z1 = (2.0 * r).max(input.solid_height);
        if let Some(plan) = input.plan {
            for k in 0..=100u16 {
                let p = plan
                    .evaluate(plan.duration() * f64::from(k) / 100.0)
                    .position;
                x0 = x0.min(p.x);
                x1 = x1.max(p.x);
                z1 = z1.max(p.z + input.solid_height);
            }
            let handle = plane_handle(plan);
            x1 = x1.max(handle.x);
        }
        let (x0, x1, z0, z1) = (x0 - 0.01, x1 + 0.01, -0.004, z1 + 0.012);
        // Room for the caption line at the top.
        let inner = rect
            .shrink(MARGIN)
            .with_min_y(rect.top() + 2.0 * MARGIN + 4.0);
        #[allow(clippy::cast_possible_truncation, reason = "screen scale")]
        let (width, height) = ((x1 - x0) as f32, (z1 - z0) as f32);
        let scale = (inner.width() / width)
            .min(inner.height() / height)
            .max(1.0);
        // Centred across, on the bottom.
        let spare = (inner.width() - width * scale).max(0.0) / 2.0;
        SideTransform {
            origin: Pos2::new(inner.left() + spare, inner.bottom()),
            low: Vector2::new(x0, z0),
            scale,
        }
    }

    /// The edit under screen point `at`: the kick plane handle or r₅.
    fn handle_at(t: &SideTransform, plan: Option<&KickPlan>, at: Pos2) -> Option<Edit> {
        let plan = plan?;
        let handle = plane_handle(plan);
        let r5 = plan.reference_points[5];
        if t.to_screen(handle.x, handle.y).distance(at) <= PICK {
            Some(Edit::KickHeight)
        } else if t.to_screen(r5.x, r5.z).distance(at) <= PICK {
            Some(Edit::End)
        } else {
            None
        }
    }

    /// Shows the side view of `design`; edits it when a handle is dragged.
    pub fn ui(&mut self, ui: &mut egui::Ui, design: &mut Design, input: &SideInput<'_>) {
        let (rect, response) = super::canvas(ui, Vec2::new(64.0, 48.0), "designer side view");
        self.rect = rect;
        let t = match (self.drag, self.frozen) {
            (Some(_), Some(frozen)) => frozen,
            _ => Self::fit(rect, design, input),
        };
        self.input(ui, &response, &t, design, input.plan);
        self.plane_handle = input.plan.map(|p| {
            let h = plane_handle(p);
            t.to_screen(h.x, h.y)
        });
        self.end_handle = input.plan.map(|p| {
            let r5 = p.reference_points[5];
            t.to_screen(r5.x, r5.z)
        });
        let painter = ui.painter_at(rect);
        let dark = ui.visuals().dark_mode;
        painter.rect_filled(rect, 0.0, super::canvas_background(dark));
        draw_side(&painter, &t, rect, design, input, dark);
        super::fitting_text(
            &painter,
            rect.left_top() + Vec2::new(6.0, 4.0),
            Align2::LEFT_TOP,
            rect.width() - 12.0,
            &[
                "side view (x–z) · drag the kick plane's handle or r5 · double-click an edited one to reset it",
                "side view (x–z) · drag the kick plane or r5",
                "side view (x–z)",
            ],
            &FontId::proportional(11.0),
            ui.visuals().weak_text_color(),
        );
    }

    fn input(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        t: &SideTransform,
        design: &mut Design,
        plan: Option<&KickPlan>,
    ) {
        if response.drag_started_by(egui::PointerButton::Primary)
            && let Some(pos) = response.interact_pointer_pos()
        {
            let start = ui.input(|i| i.pointer.press_origin()).unwrap_or(pos);
            self.drag = Self::handle_at(t, plan, start);
            if let Some(edit) = self.drag {
                self.grab = (t.to_world(start), edit.offset(design));
                self.frozen = Some(*t);
            }
        }
        if response.dragged()
            && let (Some(edit), Some(pos)) = (self.drag, response.interact_pointer_pos())
        {
            let moved = t.to_world(pos) - self.grab.0;
            let offset = match edit {
                Edit::KickHeight => self.grab.1 + Vector3::new(0.0, 0.0, moved.y),
                _ => self.grab.1 + Vector3::new(moved.x, 0.0, moved.y),
            };
            edit.set_offset(design, offset);
        }
        if response.drag_stopped() {
            self.drag = None;
            self.frozen = None;
        }
        if response.double_clicked()
            && let Some(edit) = response
                .interact_pointer_pos()
                .and_then(|at| Self::handle_at(t, plan, at))
                .filter(|e| e.is_edited(design))
        {
            edit.reset(design);
        }
    }
}

/// A foot solid seen from the side: [x0, x1] × [z, z + h].
fn solid(t: &SideTransform, (x0, x1): (f64, f64), z: f64, h: f64) -> Rect {
    Rect::from_two_pos(t.to_screen(x0, z), t.to_screen(x1, z + h))
}

#[allow(clippy::too_many_lines, reason = "one drawing, in order")]
fn draw_side(
    painter: &egui::Painter,
    t: &SideTransform,
    rect: Rect,
    design: &Design,
    input: &SideInput<'_>,
    dark: bool,
) {
    let font = FontId::proportional(11.0);
    let ink = if dark {
        Color32::from_gray(220)
    } else {
        Color32::from_gray(30)
    };
    let grey = if dark {
        Color32::from_gray(150)
    } else {
        Color32::from_gray(95)
    };
    let kick = design.request.kick_foot;
    let h = input.solid_height;
    // Ground and a 50 mm grid along x, 20 mm along z.
    let (left, right) = (
        t.to_world(rect.left_top()).x,
        t.to_world(rect.right_top()).x,
    );
    let grid = if dark {
        Color32::from_gray(45)
    } else {
        Color32::from_gray(225)
    };
    // Labels ("x −350") far enough apart for their text.
    let label_step = super::label_step_mm(t.scale, 42.0);
    #[allow(clippy::cast_possible_truncation, reason = "grid index")]
    for k in ((left / 0.05).floor() as i32)..=((right / 0.05).ceil() as i32) {
        let x = f64::from(k) * 0.05;
        let top = t.to_screen(x, 0.2);
        let bottom = t.to_screen(x, 0.0);
        painter.line_segment(
            [Pos2::new(top.x, rect.top()), bottom],
            Stroke::new(1.0, grid),
        );
        if i64::from(k) * 50 % label_step == 0 {
            painter.text(
                bottom + Vec2::new(2.0, 2.0),
                Align2::LEFT_TOP,
                format!("x {}", k * 50),
                FontId::proportional(9.5),
                grey,
            );
        }
    }
    // z labels every 20 mm, or 40 or 100 mm when the view is too low for their text.
    let every = [1, 2, 5]
        .into_iter()
        .find(|k| f64::from(*k) * 0.02 * f64::from(t.scale) >= 13.0)
        .unwrap_or(5);
    for k in (every..=5).step_by(usize::try_from(every).unwrap_or(1)) {
        let z = f64::from(k) * 0.02;
        let y = t.to_screen(0.0, z).y;
        if y < rect.top() + 2.0 * MARGIN {
            break;
        }
        painter.line_segment(
            [Pos2::new(rect.left(), y), Pos2::new(rect.right(), y)],
            Stroke::new(1.0, grid),
        );
        painter.text(
            Pos2::new(rect.left() + 2.0, y - 1.0),
            Align2::LEFT_BOTTOM,
            format!("z {} mm", k * 20),
            FontId::proportional(9.5),
            grey,
        );
    }
    let ground = t.to_screen(0.0, 0.0).y;
    painter.line_segment(
        [
            Pos2::new(rect.left(), ground),
            Pos2::new(rect.right(), ground),
        ],
        Stroke::new(1.5, grey),
    );

    // The support foot's solid and the kick foot's at the start.
    let support = solid(
        t,
        x_extent(&input.model.foot_outline(kick.other()), 0.0),
        0.0,
        h,
    );
    painter.rect_filled(support, 1.0, palette::SUPPORT.gamma_multiply(0.3));
    painter.rect_stroke(
        support,
        1.0,
        Stroke::new(1.5, palette::SUPPORT),
        egui::StrokeKind::Inside,
    );
    painter.text(
        support.left_top() + Vec2::new(-3.0, 0.0),
        Align2::RIGHT_TOP,
        format!("feet ({:.0} mm solids)", h * 1e3),
        font.clone(),
        palette::SUPPORT,
    );
    let kick_outline = input.model.foot_outline(kick);

    // The ball.
    let r = design.params.ball_radius;
    let ball = t.to_screen(design.request.ball.x, r);
    painter.circle(
        ball,
        t.scale * f64_to_f32(r),
        palette::BALL.gamma_multiply(if dark { 0.18 } else { 0.5 }),
        Stroke::new(1.5, ink),
    );
    let Some(plan) = input.plan else {
        return;
    };
    let r0 = plan.reference_points[0];
    let start = solid(t, x_extent(&kick_outline, r0.x), r0.z, h);
    painter.rect_stroke(
        start,
        1.0,
        Stroke::new(1.5, palette::KICK),
        egui::StrokeKind::Inside,
    );

    // The kick plane of r1 … r4, with its handle.
    let plane_z = plan.reference_points[2].z;
    let x_lo = plan.reference_points[1..5]
        .iter()
        .map(|p| p.x)
        .fold(f64::INFINITY, f64::min);
    let handle = plane_handle(plan);
    let edited_plane = Edit::KickHeight.is_edited(design);
    let edit_colour = if dark {
        palette::EDITED
    } else {
        palette::EDITED_ON_LIGHT
    };
    painter.extend(Shape::dashed_line(
        &[
            t.to_screen(x_lo - 0.01, plane_z),
            t.to_screen(handle.x, handle.y),
        ],
        Stroke::new(1.0, grey),
        5.0,
        3.0,
    ));
    let hp = t.to_screen(handle.x, handle.y);
    painter.rect(
        Rect::from_center_size(hp, Vec2::splat(10.0)),
        2.0,
        palette::EDITED,
        Stroke::new(1.5, Color32::from_gray(40)),
        egui::StrokeKind::Inside,
    );
    painter.text(
        hp + Vec2::new(8.0, 0.0),
        Align2::LEFT_CENTER,
        format!(
            "kick plane {:.1} mm{}",
            plane_z * 1e3,
            if edited_plane { " (edited)" } else { "" }
        ),
        font.clone(),
        if edited_plane { edit_colour } else { grey },
    );

    // The spline, and the commanded path where the engine raises it for clearance.
    let n = 200u16;
    let at = |k: u16| plan.duration() * f64::from(k) / f64::from(n);
    let spline: Vec<Pos2> = (0..=n)
        .map(|k| {
            let p = plan.evaluate(at(k)).position;
            t.to_screen(p.x, p.z)
        })
        .collect();
    painter.add(Shape::line(spline, Stroke::new(2.0, palette::TRAJECTORY)));
    if let Some(raise) = input.raise.filter(|r| r.max() > 0.0) {
        let raised: Vec<Pos2> = (0..=n)
            .map(|k| {
                let p = plan.evaluate(at(k)).position;
                t.to_screen(p.x, p.z + raise.at(at(k)))
            })
            .collect();
        painter.extend(Shape::dashed_line(
            &raised,
            Stroke::new(1.5, palette::KICK),
            5.0,
            3.0,
        ));
        let top = (0..=n)
            .max_by(|a, b| raise.at(at(*a)).total_cmp(&raise.at(at(*b))))
            .unwrap_or(0);
        let p = plan.evaluate(at(top)).position;
        painter.text(
            t.to_screen(p.x, p.z + raise.at(at(top))) + Vec2::new(0.0, -4.0),
            Align2::CENTER_BOTTOM,
            format!("raised {:.1} mm for clearance", raise.max() * 1e3),
            font.clone(),
            palette::KICK,
        );
    }
    // The lowering from r5 back to the start.
    let r5 = plan.reference_points[5];
    painter.extend(Shape::dashed_line(
        &[t.to_screen(r5.x, r5.z), t.to_screen(r0.x, r0.z)],
        Stroke::new(1.0, grey),
        3.0,
        3.0,
    ));

    // The lowest clearance between the feet along the commanded path.
    if let Some(c) = input.clearance {
        let at_closest = solid(t, x_extent(&kick_outline, c.kick_sole.x), c.kick_sole.z, h);
        let colour = if c.clearance < 0.0 {
            palette::UNREACHABLE
        } else {
            palette::KICK
        };
        painter.rect_stroke(
            at_closest,
            1.0,
            Stroke::new(1.0, colour.gamma_multiply(0.8)),
            egui::StrokeKind::Inside,
        );
        let mark = t.to_screen(c.kick_sole.x, c.kick_sole.z);
        painter.circle_filled(mark, 3.0, colour);
        let mm = c.clearance * 1e3;
        super::fitting_text(
            painter,
            rect.right_top() + Vec2::new(-6.0, 18.0),
            Align2::RIGHT_TOP,
            rect.width() - 12.0,
            &[
                &format!(
                    "feet closest: {mm:.1} mm apart (commanded, {}; kick foot dashed)",
                    c.phase.label()
                ),
                &format!("feet closest: {mm:.1} mm ({})", c.phase.label()),
                &format!("feet {mm:.1} mm"),
            ],
            &font,
            colour,
        );
    }

    // The reference points; r5 is a handle, ringed when edited.
    for (i, p) in plan.reference_points.iter().enumerate() {
        let s = t.to_screen(p.x, p.z);
        let edited = Edit::of_point(i).is_some_and(|e| e.is_edited(design));
        if edited {
            painter.circle_stroke(s, 8.0, Stroke::new(2.0, palette::EDITED));
        }
        let handle = i == 5;
        painter.circle(
            s,
            if handle { 5.0 } else { 3.5 },
            if handle {
                palette::EDITED
            } else {
                Color32::WHITE
            },
            Stroke::new(1.5, palette::TRAJECTORY),
        );
        // r1 … r4 share the plane: their labels alternate above and below it.
        let above = i % 2 == 1 || i == 0;
        painter.text(
            s + Vec2::new(0.0, if above { -6.0 } else { 6.0 }),
            if above {
                Align2::CENTER_BOTTOM
            } else {
                Align2::CENTER_TOP
            },
            if edited {
                format!("r{i} edited")
            } else {
                format!("r{i}")
            },
            font.clone(),
            if edited {
                edit_colour
            } else {
                palette::TRAJECTORY
            },
        );
    }
    if let Some(now) = input.foot_now {
        painter.circle_stroke(
            t.to_screen(now.x, now.z),
            5.0,
            Stroke::new(2.0, palette::KICK),
        );
    }
}

#[allow(clippy::cast_possible_truncation, reason = "screen lengths")]
const fn f64_to_f32(v: f64) -> f32 {
    v as f32
}
