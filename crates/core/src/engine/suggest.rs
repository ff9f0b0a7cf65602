//! Where the ball could be: for a request the engine cannot execute as asked, the nearest ball
//! position from which it executes the same kick — direction, duration, speed and foot as
//! requested — what a robot's behaviour gets by walking up to the ball for that kick.
//!
//! The search: the points p = p_ball + (i, j)·[`BALL_SEARCH_STEP`] with i² + j² ≤ n² for
//! n = ⌊[`BALL_SEARCH_RADIUS`] / step⌋ (i along x, j along y, support-foot frame), tried in order
//! of i² + j², ties by the lower i, then the lower j, so the answer is deterministic; the first
//! whose kick the engine executes without changing the request ([`plan_as_requested`]: leaning
//! forward and an ankle held at its limit are allowed — they change how the kick is executed, not
//! the kick) is the answer. The default grid has 197 points; each costs at most two attempts of
//! the request (0.1–1 ms natively), not the search of the adaptations.

use super::{EngineError, KickParams, adapt, plan_as_requested};
use crate::robot::model::RobotModel;
use crate::trajectory::KickRequest;
use crate::trajectory::PlanError;
use nalgebra::Vector2;

/// Grid step of the search, m (10 mm: about the spread of a robot's ball perception at 0.2 m).
pub const BALL_SEARCH_STEP: f64 = 0.01;
/// How far from the requested ball the search looks, m.
pub const BALL_SEARCH_RADIUS: f64 = 0.08;

/// The offsets (i, j) of the search grid in the order they are tried (module documentation).
#[must_use]
pub fn ball_search_offsets() -> Vec<(i32, i32)> {
    // 0.08 / 0.01 = 8 grid steps; the cast of a small positive constant is exact.
    #[allow(clippy::cast_possible_truncation)]
    let n = (BALL_SEARCH_RADIUS / BALL_SEARCH_STEP).round() as i32;
    let mut offsets = Vec::new();
    for i in -n..=n {
        for j in -n..=n {
            if i * i + j * j <= n * n {
                offsets.push((i * i + j * j, i, j));
            }
        }
    }
    offsets.sort_unstable();
    offsets.into_iter().map(|(_, i, j)| (i, j)).collect()
}

/// The ball of `request` moved by the grid offset (i, j).
#[must_use]
pub fn offset_ball(request: &KickRequest, (i, j): (i32, i32)) -> Vector2<f64> {
    request.ball + Vector2::new(f64::from(i), f64::from(j)) * BALL_SEARCH_STEP
}

/// Whether the engine executes `request` as requested ([`plan_as_requested`]).
#[must_use]
pub fn executable_as_requested(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
) -> bool {
    plan_as_requested(model, params, request).is_ok()
}

/// Whether moving the ball may cure `error`: a refusal of the kick's geometry (reach, kick-leg
/// limits, the feet too close, no feasible speed, the ball on a foot), not invalid parameters.
#[must_use]
pub fn ball_may_help(error: &EngineError) -> bool {
    adapt::adaptable(error)
        || matches!(error, EngineError::Plan(PlanError::BallOverlapsFoot { .. }))
}

/// The nearest ball position (module documentation) from which the engine executes the kick of
/// `request` as requested; `request.ball` itself when it does.
///
/// # Errors
/// When no point of the grid works, with the engine's reason for the requested ball.
pub fn nearest_executable_ball(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
) -> Result<Vector2<f64>, NoBallPosition> {
    let mut first_error = None;
    for offset in ball_search_offsets() {
        let ball = offset_ball(request, offset);
        match plan_as_requested(model, params, &KickRequest { ball, ..*request }) {
            Ok(_) => return Ok(ball),
            Err(e) => {
                first_error.get_or_insert(e);
            }
        }
    }
    Err(NoBallPosition { first_error })
}

/// No ball position within [`BALL_SEARCH_RADIUS`] of the requested one gives a kick the engine
/// executes as requested.
#[derive(Debug, thiserror::Error)]
#[error(
    "no ball within {radius_mm:.0} mm of the requested one can be kicked as requested{}",
    first_error.as_ref().map(|e| format!(" ({e})")).unwrap_or_default(),
    radius_mm = BALL_SEARCH_RADIUS * 1e3
)]
pub struct NoBallPosition {
    /// The engine's reason for the requested ball.
    pub first_error: Option<EngineError>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_search_grid_is_a_disc_in_order_of_distance() {
        let o = ball_search_offsets();
        assert_eq!(o.len(), 197);
        assert_eq!(o[0], (0, 0));
        assert!(
            o.windows(2)
                .all(|w| w[0].0 * w[0].0 + w[0].1 * w[0].1 <= w[1].0 * w[1].0 + w[1].1 * w[1].1)
        );
        assert!(o.iter().all(|&(i, j)| i * i + j * j <= 64));
        // Ties: the lower x offset first, then the lower y.
        assert_eq!(&o[1..5], &[(-1, 0), (0, -1), (0, 1), (1, 0)]);
    }

    #[test]
    fn an_executable_ball_is_its_own_answer_and_a_refused_one_moves() {
        let model = RobotModel::nao_v6();
        let params = KickParams::default();
        let request = KickRequest::default();
        assert_eq!(
            nearest_executable_ball(&model, &params, &request).unwrap(),
            request.ball
        );
        // The paper's 50° kick with the ball in front of the kick foot: its strike-out point
        // lies beyond the leg's reach; a ball further inwards works.
        let far = KickRequest {
            direction: 50f64.to_radians(),
            duration: 0.9,
            ..KickRequest::default()
        };
        assert!(!executable_as_requested(&model, &params, &far));
        let ball = nearest_executable_ball(&model, &params, &far).unwrap();
        assert!(executable_as_requested(
            &model,
            &params,
            &KickRequest { ball, ..far }
        ));
        let moved = (ball - far.ball).norm();
        assert!(
            moved > 0.0 && moved <= BALL_SEARCH_RADIUS + 1e-12,
            "{moved}"
        );
        // Every nearer grid point is refused or needs the request changed.
        let nearer = ball_search_offsets()
            .into_iter()
            .map(|o| offset_ball(&far, o))
            .take_while(|b| (b - far.ball).norm() < moved - 1e-9);
        for b in nearer {
            assert!(!executable_as_requested(
                &model,
                &params,
                &KickRequest { ball: b, ..far }
            ));
        }
    }

    #[test]
    fn a_ball_nowhere_near_reach_has_no_position() {
        let model = RobotModel::nao_v6();
        let request = KickRequest {
            ball: Vector2::new(0.45, -0.1),
            ..KickRequest::default()
        };
        let e = nearest_executable_ball(&model, &KickParams::default(), &request).unwrap_err();
        assert!(e.first_error.is_some());
        assert!(e.to_string().contains("within 80 mm"), "{e}");
    }
}
