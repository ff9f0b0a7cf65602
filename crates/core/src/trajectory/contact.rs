//! Step 1 (eq. 3): the ball contact point on the foot contour, the contour's clearance from the
//! ball, and the first touch of the moving foot.

use super::{PlanError, illinois};
use crate::bezier::CubicBezier;
use crate::bspline::{KickSpline, PolySegment};
use crate::contour::{Contact, FootContour};
use nalgebra::{Unit, Vector2};

/// Bisection for a sign change of `f` on [a, b] to 1e-12 s.
pub(super) fn bisect(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let fa_pos = f(a) > 0.0;
    for _ in 0..60 {
        let m = 0.5 * (a + b);
        if (f(m) > 0.0) == fa_pos {
            a = m;
        } else {
            b = m;
        }
        if b - a < 1e-12 {
            break;
        }
    }
    0.5 * (a + b)
}

/// Step 1 (eq. 3): the ball contact point on the right-foot contour for the unit direction `d`,
/// and the kick-foot origin b = p_ball − C_foot(s_bc) (ground plane, canonical frame).
///
/// # Errors
/// [`PlanError::Contour`] if the contour does not face `d`.
pub fn contact_point(
    contour: &FootContour,
    ball: &Vector2<f64>,
    d: &Unit<Vector2<f64>>,
) -> Result<(Contact, Vector2<f64>), PlanError> {
    let contact = contour.contact(d)?;
    Ok((contact, ball - contact.point))
}

/// Signed clearance between a ball (centre `ball`, radius `radius`) and a foot-front contour
/// placed with its sole origin at `origin` (ground plane, m): the distance from the ball centre to
/// the nearest contour point minus the radius, negative when the ball penetrates the contour or its
/// centre lies behind it (on the inner side of the outward normal at the nearest point).
/// `outward` is +1 for a clockwise contour (the right foot) and −1 for a counter-clockwise one.
///
/// The nearest point is found by sampling s at 12 points and refining the best one by safeguarded
/// Newton iteration on (C(s) − p)·Ċ(s) = 0.
#[must_use]
pub fn contour_clearance(
    curve: &CubicBezier<2>,
    outward: f64,
    origin: &Vector2<f64>,
    ball: &Vector2<f64>,
    radius: f64,
) -> f64 {
    const N: u32 = 12;
    let rel = ball - origin;
    let cubic = curve.power_form();
    let mut best = (f64::INFINITY, 0.0);
    for k in 0..=N {
        let s = f64::from(k) / f64::from(N);
        let d2 = (cubic.position(s) - rel).norm_squared();
        if d2 < best.0 {
            best = (d2, s);
        }
    }
    let h = 1.0 / f64::from(N);
    let (lo, hi) = ((best.1 - h).max(0.0), (best.1 + h).min(1.0));
    let mut s = best.1;
    for _ in 0..20 {
        let (c, t, a) = cubic.derivatives(s);
        let p = c - rel;
        let g = p.dot(&t);
        let dg = t.norm_squared() + p.dot(&a);
        if dg <= 0.0 {
            break;
        }
        let next = (s - g / dg).clamp(lo, hi);
        let done = (next - s).abs() < 1e-14;
        s = next;
        if done {
            break;
        }
    }
    let (nearest, t, _) = cubic.derivatives(s);
    let normal = Vector2::new(-t.y, t.x) * outward;
    let d = (rel - nearest).norm();
    // Behind the contour: only meaningful where the nearest point is an interior one.
    let behind = s > 1e-9 && s < 1.0 - 1e-9 && (rel - nearest).dot(&normal) < 0.0;
    if behind { -d - radius } else { d - radius }
}

/// The time at which the moving foot-front contour first touches the ball (seen from above, the
/// paper's two-body collision model): the first t with clearance(t) ≤ 0, where clearance is
/// [`contour_clearance`] of the contour at B_xy(t). Each segment is sampled 16 times (skipping
/// samples where the foot is farther than r_ball plus the contour's extent), and the first sign
/// change is refined by the Illinois method to 1e-10 s. If the foot never touches the ball (the
/// curve bends around it), the time of closest approach is returned.
pub(super) fn contact_instant(
    spline: &KickSpline,
    curve: &CubicBezier<2>,
    ball: &Vector2<f64>,
    radius: f64,
) -> f64 {
    let extent = curve
        .points
        .iter()
        .map(nalgebra::Matrix::norm)
        .fold(0.0, f64::max);
    let clearance = |seg: &PolySegment, t: f64| {
        let origin = seg.position(t).xy();
        if (ball - origin).norm() > radius + extent {
            (ball - origin).norm() - radius - extent
        } else {
            contour_clearance(curve, 1.0, &origin, ball, radius)
        }
    };
    let mut closest = (f64::INFINITY, spline.end());
    for seg in spline.segments() {
        let n = 16;
        let (mut prev_t, mut prev_c) = (seg.start, f64::INFINITY);
        for k in 0..=n {
            let t = seg.start + seg.duration() * f64::from(k) / f64::from(n);
            let c = clearance(seg, t);
            if c <= 0.0 {
                if k == 0 || !prev_c.is_finite() {
                    return t;
                }
                return illinois(&|x| clearance(seg, x), prev_t, prev_c, t, c, 1e-10);
            }
            if c < closest.0 {
                closest = (c, t);
            }
            (prev_t, prev_c) = (t, c);
        }
    }
    closest.1
}
