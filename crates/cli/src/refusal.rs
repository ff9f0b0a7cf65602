//! A kick the engine refuses, with where the ball could be instead: the nearest ball position
//! from which the engine executes the same kick as requested
//! ([`kick_core::engine::suggest::nearest_executable_ball`]).

use kick_core::engine::suggest::{BALL_SEARCH_RADIUS, ball_may_help, nearest_executable_ball};
use kick_core::engine::{EngineError, KickParams};
use kick_core::robot::model::RobotModel;
use kick_core::trajectory::KickRequest;
use nalgebra::Vector2;

/// A refused kick request: the engine's reason and, where one exists, a ball position nearby
/// whose kick the engine executes as requested.
#[derive(Debug)]
pub struct Refusal {
    /// The engine's reason.
    pub reason: String,
    /// The nearest ball position (support-foot frame, m) from which the engine executes the
    /// requested kick as requested, if one lies within [`BALL_SEARCH_RADIUS`].
    pub suggested_ball: Option<Vector2<f64>>,
    /// What to tell the user besides the reason: where the ball could be, or that no ball nearby
    /// helps (`None` when the refusal is not about the kick's geometry).
    pub hint: Option<String>,
}

impl std::fmt::Display for Refusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.reason)
    }
}

impl std::error::Error for Refusal {}

impl Refusal {
    /// The refusal `error` of `request`, with the search for a ball position nearby.
    #[must_use]
    pub fn new(
        model: &RobotModel,
        params: &KickParams,
        request: &KickRequest,
        error: &EngineError,
    ) -> Self {
        // Invalid parameters or an unreachable stand are not cured by moving the ball.
        let geometric = ball_may_help(error);
        let suggested_ball = if geometric {
            nearest_executable_ball(model, params, request).ok()
        } else {
            None
        };
        let kick = format!(
            "toward {:.1}° as requested (T {:.2} s, v {:.2} m/s, {} foot)",
            request.direction.to_degrees(),
            request.duration,
            request.speed,
            request.kick_foot.name()
        );
        let hint = match suggested_ball {
            Some(b) => Some(format!(
                "with the ball at ({:.3}, {:.3}) m, {:.0} mm from the one given, the engine kicks \
                 {kick}",
                b.x,
                b.y,
                (b - request.ball).norm() * 1e3
            )),
            None if geometric => Some(format!(
                "no ball within {:.0} mm of the one given can be kicked {kick}: {}",
                BALL_SEARCH_RADIUS * 1e3,
                other_side(model, params, request).map_or_else(
                    || "move the ball by more than that, or change the direction, the duration \
                        or the speed"
                        .to_owned(),
                    |b| format!(
                        "the ball is on the support foot's side; y is measured from the {} \
                         (support) ankle, positive to the left: with the ball at ({:.3}, {:.3}) \
                         m the engine kicks as requested",
                        request.kick_foot.other().name(),
                        b.x,
                        b.y
                    )
                )
            )),
            None => None,
        };
        Self {
            reason: error.to_string(),
            suggested_ball,
            hint,
        }
    }
}

/// The ball of `request` mirrored to the kick foot's side (y negated) when it lies on the support
/// foot's side (y of the support foot's sign: a ball meant for the other foot, or a sign
/// slipped) and the engine executes the request from there as requested.
fn other_side(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
) -> Option<Vector2<f64>> {
    let on_support_side = request.ball.y * request.kick_foot.lateral_sign() < 0.0;
    let ball = Vector2::new(request.ball.x, -request.ball.y);
    (on_support_side
        && kick_core::engine::suggest::executable_as_requested(
            model,
            params,
            &KickRequest { ball, ..*request },
        ))
    .then_some(ball)
}
