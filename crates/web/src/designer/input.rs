//! The designer's pointer input: dragging the ball, the direction handle and the editable
//! reference points r₁, r₄ and r₅; panning, zooming, double-click fits (or, on an edited point,
//! resets it).

use super::{Designer, DragTarget, PICK_RADIUS};
use crate::design::Design;
use crate::edits::Edit;
use egui::Pos2;
use kick_core::KickPlan;
use nalgebra::Vector3;

/// Pick radius of a reference point, screen points: smaller than the ball's, so that a point on
/// the ball's edge can still be taken.
const POINT_PICK_RADIUS: f32 = 8.0;

/// The editable reference point (r₁, r₄, r₅) of `plan` within the pick radius of `at`, nearest
/// first.
fn point_at(designer: &Designer, plan: Option<&KickPlan>, at: Pos2) -> Option<Edit> {
    let t = designer.transform();
    let plan = plan?;
    [1, 4, 5]
        .into_iter()
        .map(|i| (i, t.to_screen(&plan.reference_points[i].xy()).distance(at)))
        .filter(|(_, d)| *d <= POINT_PICK_RADIUS)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .and_then(|(i, _)| Edit::of_point(i))
}

impl Designer {
    /// Applies this frame's pointer input to the view and to `design`.
    pub(super) fn handle_input(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        design: &mut Design,
        plan: Option<&KickPlan>,
    ) {
        let t = self.transform();
        if response.drag_started_by(egui::PointerButton::Primary)
            && let Some(pos) = response.interact_pointer_pos()
        {
            // The pointer may have moved a little before the drag was recognised.
            let start = ui.input(|i| i.pointer.press_origin()).unwrap_or(pos);
            let ball = t.to_screen(&design.request.ball);
            let radius = t.len(design.params.ball_radius).max(PICK_RADIUS);
            self.drag_pointer = t.to_world(start);
            self.drag_last = start;
            self.drag = if start.distance(self.handle_position(design)) <= PICK_RADIUS {
                DragTarget::Direction
            } else if let Some(edit) = point_at(self, plan, start) {
                self.grab_offset = t.to_world(start);
                self.grab_point_offset = edit.offset(design);
                DragTarget::Point(edit)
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
            self.drag_pointer += t.to_world(pos) - t.to_world(self.drag_last);
            self.drag_last = pos;
            match self.drag {
                DragTarget::Ball => {
                    let p = self.drag_pointer + self.grab_offset;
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
                DragTarget::Point(edit) => {
                    // The point follows the pointer from where it was grabbed.
                    let moved = self.drag_pointer - self.grab_offset;
                    let offset = self.grab_point_offset + Vector3::new(moved.x, moved.y, 0.0);
                    edit.set_offset(design, offset);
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
            // On an edited point: take the edit back; elsewhere: fit the view.
            match response
                .interact_pointer_pos()
                .or_else(|| response.hover_pos())
                .and_then(|at| point_at(self, plan, at))
                .filter(|edit| edit.is_edited(design))
            {
                Some(edit) => edit.reset(design),
                None => self.request_fit(),
            }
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
}
