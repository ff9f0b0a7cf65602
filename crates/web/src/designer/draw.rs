//! The designer's drawing of the kick in the top view: soles, support polygon, strike-out
//! circle, reach at kick height, kick hip, contact, de Boor points, the spline (red out of
//! reach), the rejected curve of a lowered speed and the reference points (edited ones marked).

use super::labels::Labels;
use super::{Transform, sole_outline};
use crate::design::{Design, start_for};
use crate::view3d::palette;
use egui::{Align2, Color32, FontId, Pos2, Rect, Shape, Stroke, Vec2};
use kick_core::bspline::KickSpline;
use kick_core::robot::RobotModel;
use kick_core::trajectory::{breakpoints, segment_durations};
use kick_core::{KickPlan, PlannerParams};
use nalgebra::{Vector2, Vector3};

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

pub(super) fn polygon(t: &Transform, points: &[Vector2<f64>], offset: &Vector2<f64>) -> Vec<Pos2> {
    points.iter().map(|p| t.to_screen(&(p + offset))).collect()
}

pub(super) fn dashed_closed(painter: &egui::Painter, mut points: Vec<Pos2>, stroke: Stroke) {
    if let Some(first) = points.first().copied() {
        points.push(first);
    }
    painter.extend(Shape::dashed_line(&points, stroke, 6.0, 4.0));
}

pub(super) fn circle_points(t: &Transform, centre: &Vector2<f64>, radius: f64) -> Vec<Pos2> {
    (0..96)
        .map(|k| {
            let a = std::f64::consts::TAU * f64::from(k) / 96.0;
            t.to_screen(&(centre + Vector2::new(a.cos(), a.sin()) * radius))
        })
        .collect()
}

/// Draws everything of the top view but the ball, its handle and the marks.
pub(super) fn draw(
    painter: &egui::Painter,
    t: &Transform,
    design: &Design,
    plan: Option<&KickPlan>,
    model: &RobotModel,
    dark: bool,
    slowed_for_servos: bool,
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
    // Labels of points are placed last, clear of each other and of the markers.
    let mut labels = Labels::default();
    labels.marker(hip, 6.0);
    labels.marker(t.to_screen(&design.request.ball), 4.0);
    let Some(plan) = plan else {
        labels.place(painter, hip, "kick hip", &font, grey);
        return;
    };
    // (label anchor, text, font, colour) of the rejected curve, placed last.
    let mut rejected_label: Vec<(Pos2, String, FontId, Color32)> = Vec::new();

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
    labels.marker(t.to_screen(&contact), 4.0);
    let contact_label = (
        t.to_screen(&(contact + tangent)),
        "contact".to_owned(),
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
    for p in &de_boor {
        painter.rect_filled(
            Rect::from_center_size(*p, Vec2::splat(6.0)),
            0.0,
            palette::DE_BOOR,
        );
        labels.marker(*p, 3.0);
    }
    // d0 = d1 and d6 = d7 coincide: label once.
    let de_boor_labels: Vec<_> = de_boor
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != 1 && *i != 7)
        .map(|(i, p)| {
            (
                *p,
                format!("d{i}"),
                FontId::proportional(10.0),
                palette::DE_BOOR,
            )
        })
        .collect();

    // At a speed eq. 7 reduced, the rejected curve of the requested speed, faint (Fig. 2, left);
    // not where the engine lowered the speed for the servos (that curve is within the reach).
    if let Some(rejected) =
        requested_speed_curve(plan, &design.params).filter(|_| !slowed_for_servos)
    {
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
        rejected_label.push((
            t.to_screen(&far.xy()),
            format!("rejected: {:.2} m/s leaves the reach", plan.requested_speed),
            font.clone(),
            palette::UNREACHABLE.gamma_multiply(0.8),
        ));
    }
    // The spline, red where the ankle would be out of reach.
    draw_reach_coloured(painter, t, &plan.spline, plan, 2.5, 1.0);

    // The six reference points; the draggable ones (r1, r4, r5) larger, the edited ones ringed
    // in the handle's yellow and labelled so.
    let mut pending: Vec<(Pos2, String, FontId, Color32)> = Vec::new();
    for (i, r) in plan.reference_points.iter().enumerate() {
        let p = t.to_screen(&r.xy());
        let edit = crate::edits::Edit::of_point(i);
        let edited = edit.is_some_and(|e| e.is_edited(design));
        if edited {
            painter.circle_stroke(p, 8.0, Stroke::new(2.0, palette::EDITED));
        }
        painter.circle(
            p,
            if edit.is_some() { 5.0 } else { 4.0 },
            Color32::WHITE,
            Stroke::new(2.0, palette::TRAJECTORY),
        );
        labels.marker(p, if edited { 8.0 } else { 5.0 });
        pending.push((
            p,
            if edited {
                format!("r{i} edited")
            } else {
                format!("r{i}")
            },
            font.clone(),
            match (edited, dark) {
                (true, true) => palette::EDITED,
                (true, false) => palette::EDITED_ON_LIGHT,
                (false, _) => palette::TRAJECTORY,
            },
        ));
    }
    // The reference points' labels first, then the de Boor points', the contact, the hip and
    // the rejected curve's.
    pending.extend(de_boor_labels);
    pending.push(contact_label);
    pending.push((hip, "kick hip".to_owned(), font.clone(), grey));
    pending.extend(rejected_label);
    for (at, text, font, colour) in &pending {
        labels.place(painter, *at, text, font, *colour);
    }
}
