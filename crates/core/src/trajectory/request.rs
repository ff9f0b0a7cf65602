//! The kick request: ball, direction, duration, speed, kicking foot.

use super::PlanError;
use crate::foot::Foot;
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// The longest kick-foot trajectory duration T a request may ask for, s.
pub const MAX_DURATION: f64 = 10.0;

/// A kick request (support-foot frame of the support foot, SI units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct KickRequest {
    /// Ball centre on the ground plane p_ball, m.
    pub ball: Vector2<f64>,
    /// Kick direction, rad, from +x towards +y; −π … π.
    pub direction: f64,
    /// Duration T of the kick-foot motion, s.
    pub duration: f64,
    /// Kick-foot speed v at the ball, m/s.
    pub speed: f64,
    /// The kicking foot; the other one supports.
    pub kick_foot: Foot,
}

impl Default for KickRequest {
    /// A straight right-foot kick at v = 1 m/s at a ball 0.17 m ahead in front of the kick foot
    /// (as in the paper's Section 4; a ball in front of the gap between the feet makes the kick
    /// foot pass over the support foot, 10 mm above its top). T = 1.2 s rather than the paper's 0.9 s: with today's 50 mm ball
    /// the contact (Δ₂) and return (Δ₄ = 4‖r₅ − r₄‖/v) segments take most of 0.9 s and leave about
    /// 0.1 s for the strike-out, whose accelerations then unbalance the robot.
    fn default() -> Self {
        Self {
            ball: Vector2::new(0.17, -0.10),
            direction: 0.0,
            duration: 1.2,
            speed: 1.0,
            kick_foot: Foot::Right,
        }
    }
}

impl KickRequest {
    /// A request whose direction is given as a (not necessarily unit) vector in the ground plane.
    ///
    /// # Errors
    /// [`PlanError::ZeroDirection`] for a zero vector, [`PlanError::InvalidRequest`] for NaN.
    pub fn with_direction_vector(
        ball: Vector2<f64>,
        direction: Vector2<f64>,
        duration: f64,
        speed: f64,
        kick_foot: Foot,
    ) -> Result<Self, PlanError> {
        if !(direction.x.is_finite() && direction.y.is_finite()) {
            return Err(PlanError::InvalidRequest {
                field: "direction",
                value: if direction.x.is_finite() {
                    direction.y
                } else {
                    direction.x
                },
                expected: "a finite vector",
            });
        }
        if direction.norm() < 1e-12 {
            return Err(PlanError::ZeroDirection {
                x: direction.x,
                y: direction.y,
            });
        }
        Ok(Self {
            ball,
            direction: crate::math::atan2(direction.y, direction.x),
            duration,
            speed,
            kick_foot,
        })
    }

    /// The unit kick direction d.
    #[must_use]
    pub fn direction_vector(&self) -> Vector2<f64> {
        {
            let (sin, cos) = libm::sincos(self.direction);
            Vector2::new(cos, sin)
        }
    }

    /// Checks that every field is finite and in range.
    ///
    /// # Errors
    /// [`PlanError::InvalidRequest`] naming the field.
    pub fn validate(&self) -> Result<(), PlanError> {
        let check = |field, value: f64, lo: f64, hi: f64, expected| {
            if value.is_finite() && value > lo && value <= hi {
                Ok(())
            } else {
                Err(PlanError::InvalidRequest {
                    field,
                    value,
                    expected,
                })
            }
        };
        check(
            "ball.x",
            self.ball.x,
            // −1 m itself is allowed (the bound of `check` is exclusive below).
            -1.0 - 1e-12,
            1.0,
            "within ±1 m of the support foot",
        )?;
        check(
            "ball.y",
            self.ball.y,
            -1.0 - 1e-12,
            1.0,
            "within ±1 m of the support foot",
        )?;
        check(
            "direction",
            self.direction,
            // −π itself is allowed (the bound of `check` is exclusive below).
            -std::f64::consts::PI - 1e-12,
            std::f64::consts::PI,
            "−π … π rad (−180° … 180°)",
        )?;
        check("duration", self.duration, 0.0, MAX_DURATION, "0 < T ≤ 10 s")?;
        check("speed", self.speed, 0.0, 10.0, "0 < v ≤ 10 m/s")?;
        Ok(())
    }

    /// The request mirrored left ↔ right (y → −y, direction → −direction, other foot).
    #[must_use]
    pub fn mirrored(&self) -> Self {
        Self {
            ball: Vector2::new(self.ball.x, -self.ball.y),
            direction: -self.direction,
            kick_foot: self.kick_foot.other(),
            ..*self
        }
    }
}
