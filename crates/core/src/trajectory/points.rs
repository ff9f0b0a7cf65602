//! Step 2 (Fig. 1b): strike-out and swing-out points on the strike-out circle, the six reference
//! points, and the ball's clearance from both feet in the start pose.

use super::{KickRequest, PlanError, PlannerParams, PointConstruction, contour_clearance};
use crate::bspline::POINTS;
use crate::foot::Foot;
use nalgebra::{Unit, Vector2, Vector3};

/// Step 2 (Fig. 1b): strike-out s₁ and swing-out s₂ on the kick line b + τ·d (canonical frame).
///
/// Rules, in order:
/// 1. τ± = (c − b)·d ± √(r² − δ²) where δ is the distance of the circle centre c from the line;
///    if the line misses the circle (δ > r) both become the closest approach τ₀ = (c − b)·d.
/// 2. s₁ = b + τ₁d with τ₁ = τ₋ clamped so that the strike-out distance −λ₁ − τ₁ lies in
///    [strike_out_min, strike_out_max]; s₂ = b + τ₂d with τ₂ = τ₊ clamped so that the
///    follow-through τ₂ − λ₂ lies in [follow_through_min, follow_through_max].
/// 3. Support-leg keep-out: the kick foot (canonical: kick side −y) must keep
///    y ≤ support_leg_y − margin. A point beyond is pulled back along the line towards the contact
///    segment until it meets the bound, but not closer than the minimum distance of rule 2
///    (then `within_margin` is reported).
#[must_use]
pub fn strike_and_swing_points(
    b: &Vector2<f64>,
    d: &Unit<Vector2<f64>>,
    params: &PlannerParams,
) -> (
    Vector2<f64>,
    PointConstruction,
    Vector2<f64>,
    PointConstruction,
) {
    let (l1, l2) = (params.lambda_before, params.lambda_after);
    let rel = params.circle_centre - b;
    let tau0 = rel.dot(d);
    let delta2 = rel.norm_squared() - tau0 * tau0;
    let r2 = params.circle_radius * params.circle_radius;
    let (tau_minus, tau_plus, missed) = if delta2 <= r2 {
        let h = (r2 - delta2).max(0.0).sqrt();
        (tau0 - h, tau0 + h, false)
    } else {
        (tau0, tau0, true)
    };
    let y_limit = params.support_leg_y - params.support_leg_margin;
    let construct = |tau: f64, lo: f64, hi: f64, towards_contact: f64| {
        // Rule 2: the distance limits.
        let mut c = PointConstruction {
            line_missed_circle: missed,
            ..PointConstruction::default()
        };
        let mut tau = tau;
        if tau < lo || tau > hi {
            tau = tau.clamp(lo, hi);
            c.clamped = true;
        }
        // Rule 3: moving τ towards the contact segment (sign `towards_contact`) lowers y when
        // d.y·towards_contact < 0; pull back until y = y_limit, but keep the minimum distance.
        let near = if towards_contact > 0.0 { hi } else { lo };
        if b.y + tau * d.y > y_limit && d.y * towards_contact < 0.0 {
            let bound = (y_limit - b.y) / d.y;
            tau = if towards_contact > 0.0 {
                tau.max(bound).min(near)
            } else {
                tau.min(bound).max(near)
            };
            c.pulled_back = true;
            c.within_margin = b.y + tau * d.y > y_limit + 1e-12;
        }
        (tau, c)
    };
    // Strike-out: τ₁ ∈ [−λ₁ − max, −λ₁ − min], nearer the segment is larger τ.
    let (tau1, c1) = construct(
        tau_minus,
        -l1 - params.strike_out_max,
        -l1 - params.strike_out_min,
        1.0,
    );
    // Swing-out: τ₂ ∈ [λ₂ + min, λ₂ + max], nearer the segment is smaller τ.
    let (tau2, c2) = construct(
        tau_plus,
        l2 + params.follow_through_min,
        l2 + params.follow_through_max,
        -1.0,
    );
    (b + d.into_inner() * tau1, c1, b + d.into_inner() * tau2, c2)
}

/// How far inside the reach sphere [`pull_into_reach`] puts a strike-out point, m: room for the
/// spline, which passes through r₁ with a nonzero velocity and bulges beyond it towards r₂, to
/// stay within reach at the requested speed (at 2 mm eq. 7 slows the pulled kicks or finds no
/// feasible speed: 50.1 % of the coverage grid accepted by the planner with the pull as the
/// construction, 52.4 % at 10 mm, 55.0 % at 20 mm, where more of them meet the ball early).
pub const REACH_PULL_MARGIN: f64 = 0.01;

/// Step 2, rule 4 (not in the paper; applied where
/// [`PlannerParams::strike_out_into_reach`] is set): a strike-out s₁ whose reference point
/// p = (s₁, h) lies beyond the reach sphere ‖p − c‖ ≤ d_max around the reach centre c is moved
/// horizontally towards c until ‖p − c‖ = d_max − m, m = [`REACH_PULL_MARGIN`]:
/// s₁′ = c_xy + (s₁ − c_xy)·ρ/‖s₁ − c_xy‖ with ρ = √((d_max − m)² − (h − c_z)²).
///
/// The paper puts s₁ where the kick line meets the strike-out circle (rule 1), which takes no
/// account of the leg: for a kick across the body from the outside (50° with the right foot at a
/// ball in front of it) the strike-out lies out beside the foot, 4.7 mm beyond the reach even at
/// the shortest strike-out, and the kick is refused although its contact segment is within
/// reach. Pulled in, the foot winds up from nearer its hip and still meets the ball on the
/// contact segment (which is not moved). Points within reach are left where they are: `None`
/// for them, and where no point at the kick height can be within d_max − m.
#[must_use]
pub fn pull_into_reach(
    s: &Vector2<f64>,
    kick_height: f64,
    centre: &Vector3<f64>,
    reach: f64,
) -> Option<Vector2<f64>> {
    let p = Vector3::new(s.x, s.y, kick_height);
    if (p - centre).norm() <= reach {
        return None;
    }
    let target = reach - REACH_PULL_MARGIN;
    let dz = kick_height - centre.z;
    let rho2 = target * target - dz * dz;
    let offset = s - centre.xy();
    let horizontal = offset.norm();
    if rho2 <= 0.0 || horizontal <= f64::EPSILON {
        return None;
    }
    Some(centre.xy() + offset * (rho2.sqrt() / horizontal))
}

/// Step 2: the six reference points r₀ … r₅ (canonical frame):
/// r₀ = start, r₁ = (s₁ + Δ₁, h), r₂ = (b − λ₁d, h), r₃ = (b + λ₂d, h), r₄ = (s₂ + Δ₄, h),
/// r₅ = r₀ + end_raise·ẑ + Δ₅, with h the kick height and Δ₁, Δ₄, Δ₅ the direct edits
/// ([`PlannerParams::strike_out_offset`], [`PlannerParams::swing_out_offset`],
/// [`PlannerParams::end_offset`]; zero unless the user moved the point).
#[must_use]
pub fn reference_points(
    b: &Vector2<f64>,
    d: &Unit<Vector2<f64>>,
    s1: &Vector2<f64>,
    s2: &Vector2<f64>,
    params: &PlannerParams,
) -> [Vector3<f64>; POINTS] {
    let h = params.kick_height;
    let lift = |p: Vector2<f64>| Vector3::new(p.x, p.y, h);
    [
        params.start,
        lift(s1 + params.strike_out_offset),
        lift(b - d.into_inner() * params.lambda_before),
        lift(b + d.into_inner() * params.lambda_after),
        lift(s2 + params.swing_out_offset),
        params.start + Vector3::new(0.0, 0.0, params.end_raise) + params.end_offset,
    ]
}

/// Refuses a ball that overlaps the kick foot (at r₀) or the support foot (at the origin) in the
/// start pose, judged with the foot-front contours (canonical frame: kick foot right, support left).
pub(super) fn check_ball_clear_of_feet(
    request: &KickRequest,
    params: &PlannerParams,
) -> Result<(), PlanError> {
    let kick = params.contour.for_foot(Foot::Right);
    let support = params.contour.for_foot(Foot::Left);
    let r = params.ball_radius;
    for (foot, curve, outward, origin) in [
        ("kick", &kick, 1.0, params.start.xy()),
        ("support", &support, -1.0, Vector2::zeros()),
    ] {
        let clearance = contour_clearance(curve, outward, &origin, &request.ball, r);
        if clearance < 0.0 {
            return Err(PlanError::BallOverlapsFoot {
                x: request.ball.x,
                y: request.ball.y,
                foot,
                clearance,
                radius: r,
            });
        }
    }
    Ok(())
}
