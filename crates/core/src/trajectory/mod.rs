//! The kick-foot trajectory planner (paper Section 2).
//!
//! Given a kick request — ball position p_ball and kick direction d in the support-foot frame,
//! duration T and kick-foot speed v at the ball — the planner builds the kick-foot sole trajectory
//! B(t), t ∈ [0, T], in the support-foot frame (origin on the ground below the support ankle,
//! x forward, y left, z up; metres, seconds):
//!
//! 1. [`contact_point`]: the ball contact point on the foot-front contour (eq. 3) and the kick-foot
//!    origin b at contact, b + C_foot(s_bc) = p_ball.
//! 2. [`strike_and_swing_points`]: strike-out s₁ and swing-out s₂ where the kick line b + τ·d meets
//!    the strike-out circle (Fig. 1b), with the documented fall-backs; [`reference_points`]:
//!    r₀ = start, r₁ = s₁, r₂ = b − λ₁d, r₃ = b + λ₂d, r₄ = s₂, r₅ = end.
//! 3. [`segment_durations`]: Δ₂ = (λ₁ + λ₂)/v, Δ₄ = 4‖r₅ − r₄‖/v, Δ₀, Δ₁, Δ₃ ∝ √‖r_{i+1} − rᵢ‖
//!    summing to T − Δ₂ − Δ₄ (centripetal); [`breakpoints`] (eq. 6); the clamped cubic B-spline
//!    ([`KickSpline`], eqs. 4–5).
//! 4. [`max_reach_distance`] over the whole curve and, if the curve leaves the reach sphere,
//!    [`max_feasible_speed`]: the largest v′ ≤ v whose curve stays inside (eq. 7), found by a
//!    bracketing root search on D(v) − d_max.
//!
//! All computations run in a canonical frame for a **right-foot** kick (support foot left, kick
//! side −y); a left-foot kick is planned by mirroring the request (y → −y) and mirroring the result
//! back, so left and right kicks are exact mirror images.
//!
//! Reach is measured for the ankle, which sits `foot_height` above the sole origin because the
//! foot is not rotated: ‖B(t) + h_foot·ẑ − p_hip‖ ≤ d_max, i.e. the sole origin stays inside the
//! sphere of radius d_max around the reach centre p_hip − h_foot·ẑ.

mod contact;
mod error;
mod kick_plan;
mod params;
mod points;
mod reach;
mod request;
mod speed;
mod timing;

use crate::bspline::{POINTS, SEGMENTS};
use crate::contour::Contact;
use crate::foot::Foot;
use nalgebra::{Unit, Vector2, Vector3};

use contact::{bisect, contact_instant};
pub use contact::{contact_point, contour_clearance};
pub use error::PlanError;
pub use kick_plan::{KickPlan, PointConstruction, TrajectorySample};
pub use params::{
    MAX_POINT_OFFSET, NAO_BUMPER_HEIGHT, NAO_FOOT_HEIGHT, NAO_LEG_LENGTH, PlannerParams,
};
use points::check_ball_clear_of_feet;
pub use points::{REACH_PULL_MARGIN, pull_into_reach, reference_points, strike_and_swing_points};
pub use reach::max_reach_distance;
use reach::min_height;
pub use request::{KickRequest, MAX_DURATION};
pub use speed::SPEED_TOLERANCE;
use speed::{Geometry, illinois, max_feasible_speed};
use timing::durations_from_chords;
pub use timing::{breakpoints, segment_durations};

/// Roles of the reference points r₀ … r₅, for messages.
const POINT_NAMES: [&str; POINTS] = [
    "start",
    "strike-out",
    "before the ball",
    "after the ball",
    "swing-out",
    "end",
];

/// Plans the kick-foot trajectory for `request` with `params` (all of paper Section 2).
///
/// # Errors
/// Any [`PlanError`]: invalid request or parameters, a direction the contour cannot kick in,
/// T too short, a ball or reference point out of reach, or no feasible speed.
pub fn plan(request: &KickRequest, params: &PlannerParams) -> Result<KickPlan, PlanError> {
    request.validate()?;
    params.validate()?;
    let canonical = match request.kick_foot {
        Foot::Right => *request,
        Foot::Left => request.mirrored(),
    };
    let plan = plan_canonical(&canonical, params).map_err(|e| match request.kick_foot {
        Foot::Right => e,
        Foot::Left => e.mirrored(),
    })?;
    Ok(match request.kick_foot {
        Foot::Right => plan,
        Foot::Left => mirror_plan(&plan, request),
    })
}

fn plan_canonical(request: &KickRequest, params: &PlannerParams) -> Result<KickPlan, PlanError> {
    let d = Unit::new_normalize(request.direction_vector());
    check_ball_clear_of_feet(request, params)?;
    let (contact, b) = contact_point(&params.contour, &request.ball, &d)?;
    let (mut s1, mut strike_out, s2, mut swing_out) = strike_and_swing_points(&b, &d, params);
    strike_out.edited = params.point_edited(1);
    swing_out.edited = params.point_edited(4);
    let centre = params.reach_centre();
    let reach = params.reach_radius;
    // Rule 4, where allowed: a constructed strike-out beyond the reach is pulled into it; a
    // point the user placed stays where it was put (and is refused there if out of reach). Its
    // distance before, for the refusal if the pulled kick meets the ball early.
    let mut unpulled = None;
    if params.strike_out_into_reach
        && !strike_out.edited
        && let Some(pulled) = pull_into_reach(&s1, params.kick_height, &centre, reach)
    {
        let distance = (Vector3::new(s1.x, s1.y, params.kick_height) - centre).norm();
        unpulled = Some((distance, (pulled - s1).norm()));
        s1 = pulled;
        strike_out.pulled_into_reach = true;
    }
    let points = reference_points(&b, &d, &s1, &s2, params);

    // Speed-independent reachability of the reference points themselves.
    // The contact segment first: if it is out of reach, the ball is.
    for index in [2, 3, 0, 1, 4, 5] {
        let distance = (points[index] - centre).norm();
        if distance > reach {
            return Err(if index == 2 || index == 3 {
                PlanError::BallOutOfReach {
                    x: request.ball.x,
                    y: request.ball.y,
                    which: if index == 2 {
                        "r2 (before the ball)"
                    } else {
                        "r3 (after the ball)"
                    },
                    distance,
                    reach,
                }
            } else {
                PlanError::ReferencePointOutOfReach {
                    index,
                    name: POINT_NAMES[index],
                    distance,
                    reach,
                }
            });
        }
    }

    let mut chords = [0.0; SEGMENTS];
    for (i, c) in chords.iter_mut().enumerate() {
        *c = (points[i + 1] - points[i]).norm();
        if *c < 1e-4 {
            return Err(PlanError::DegenerateGeometry {
                index: i,
                next: i + 1,
                distance: *c,
            });
        }
    }
    let geo = Geometry {
        points,
        chords,
        duration: request.duration,
        centre,
        params,
    };
    let first = geo.at_speed(request.speed)?;
    let (speed, chosen) = if first.max_distance > reach {
        max_feasible_speed(&geo, request.speed, &first)?
    } else {
        (request.speed, first)
    };

    let b3 = Vector3::new(b.x, b.y, params.kick_height);
    let contact_time = contact_instant(
        &chosen.spline,
        &params.contour.for_foot(Foot::Right),
        &request.ball,
        params.ball_radius,
    );
    let contact_speed = chosen.spline.evaluate_fast(contact_time).velocity.norm();
    let min_height = min_height(&chosen.spline);
    let early_contact = contact_time < chosen.spline.breakpoints()[2] - 1e-9;
    // A pulled strike-out that makes the foot meet the ball before its contact segment gives a kick
    // that does not go where it was asked to: the point is out of reach, as constructed.
    if early_contact && let Some((distance, _)) = unpulled {
        return Err(PlanError::ReferencePointOutOfReach {
            index: 1,
            name: POINT_NAMES[1],
            distance,
            reach,
        });
    }

    Ok(KickPlan {
        request: *request,
        direction: d.into_inner(),
        requested_speed: request.speed,
        speed,
        speed_reduced: speed < request.speed,
        contact,
        ball_contact_origin: b3,
        reference_points: points,
        strike_out,
        swing_out,
        strike_out_pull: unpulled.map_or(0.0, |(_, moved)| moved),
        durations: chosen.durations,
        spline: chosen.spline,
        hip: params.hip,
        reach_centre: centre,
        reach_radius: reach,
        max_distance: chosen.max_distance,
        max_distance_time: chosen.max_distance_time,
        contact_time,
        contact_speed,
        circle_centre: params.circle_centre,
        circle_radius: params.circle_radius,
        min_height,
        early_contact,
    })
}

/// Mirrors a canonical (right-kick) plan to the left-kick frame of `request`.
fn mirror_plan(plan: &KickPlan, request: &KickRequest) -> KickPlan {
    let m2 = |v: Vector2<f64>| Vector2::new(v.x, -v.y);
    let m3 = |v: Vector3<f64>| Vector3::new(v.x, -v.y, v.z);
    let mut points = plan.reference_points;
    for p in &mut points {
        *p = m3(*p);
    }
    let spline = plan.spline.mirrored_y();
    KickPlan {
        request: *request,
        direction: m2(plan.direction),
        contact: Contact {
            parameter: plan.contact.parameter,
            point: m2(plan.contact.point),
            tangent: m2(plan.contact.tangent),
        },
        ball_contact_origin: m3(plan.ball_contact_origin),
        reference_points: points,
        spline,
        hip: m3(plan.hip),
        reach_centre: m3(plan.reach_centre),
        circle_centre: m2(plan.circle_centre),
        ..*plan
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    clippy::needless_range_loop,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss
)]
mod tests;
