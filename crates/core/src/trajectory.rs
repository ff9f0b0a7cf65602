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

use crate::bezier::CubicBezier;
use crate::bspline::{CurvePoint, KickSpline, POINTS, PolySegment, SEGMENTS, SplineError};
use crate::contour::{Contact, ContourError, FootContour};
use crate::foot::Foot;
use crate::robot::RobotModel;
use crate::robot::posture::{
    PostureError, Stance, StandParams, lean_posture, lean_target, stand_posture,
};
use nalgebra::{Unit, Vector2, Vector3};
use serde::{Deserialize, Serialize};

/// Errors of kick planning. Every variant names the offending value and what would be valid.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlanError {
    /// A request field is NaN, infinite or outside its valid range.
    #[error("invalid kick request: {field} = {value} ({expected})")]
    InvalidRequest {
        /// Field name.
        field: &'static str,
        /// Offending value (SI units).
        value: f64,
        /// What would be valid.
        expected: &'static str,
    },
    /// A planner parameter is NaN, infinite or outside its valid range.
    #[error("invalid planner parameter: {name} = {value} ({expected})")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Offending value (SI units).
        value: f64,
        /// What would be valid.
        expected: &'static str,
    },
    /// The kick direction vector is zero.
    #[error(
        "the kick direction vector ({x}, {y}) is zero: give a non-zero vector in the ground plane"
    )]
    ZeroDirection {
        /// x component.
        x: f64,
        /// y component.
        y: f64,
    },
    /// The foot contour cannot kick in the requested direction.
    #[error(transparent)]
    Contour(#[from] ContourError),
    /// T is too short for the ball-contact and lowering segments at the requested speed.
    #[error(
        "duration T = {duration} s is too short: at {speed} m/s the ball contact ({contact:.4} s) and \
         the lowering ({lowering:.4} s) alone take {needed:.4} s; use T > {needed:.4} s or a higher speed"
    )]
    DurationTooShort {
        /// Requested T, s.
        duration: f64,
        /// Speed used, m/s.
        speed: f64,
        /// Δ₂, s.
        contact: f64,
        /// Δ₄, s.
        lowering: f64,
        /// Δ₂ + Δ₄, s.
        needed: f64,
    },
    /// The ball-contact segment cannot be reached by the kick foot.
    #[error(
        "ball at ({x:.4}, {y:.4}) m is outside the reachable region: the foot would have to be {distance:.4} m \
         from the kick hip at {which}, beyond the reach radius {reach:.4} m; move the ball towards the kick \
         hip (or change the kick direction)"
    )]
    BallOutOfReach {
        /// Ball x, m (support-foot frame).
        x: f64,
        /// Ball y, m.
        y: f64,
        /// Which point: "r2 (before the ball)" or "r3 (after the ball)".
        which: &'static str,
        /// Its ankle–hip distance, m.
        distance: f64,
        /// Reach radius d_max, m.
        reach: f64,
    },
    /// A strike-out/swing-out/start/end reference point is out of reach.
    #[error(
        "reference point r{index} ({name}) is {distance:.4} m from the kick hip, beyond the reach radius \
         {reach:.4} m; reduce the strike-out circle radius or move the ball"
    )]
    ReferencePointOutOfReach {
        /// Index 0…5.
        index: usize,
        /// Its role.
        name: &'static str,
        /// Ankle–hip distance, m.
        distance: f64,
        /// Reach radius, m.
        reach: f64,
    },
    /// The ball overlaps a foot in the start pose.
    #[error(
        "ball at ({x:.4}, {y:.4}) m overlaps the {foot} foot in the start pose (clearance {clearance:.4} m): \
         place it at least {radius:.3} m (one ball radius) in front of the foot contour"
    )]
    BallOverlapsFoot {
        /// Ball x, m.
        x: f64,
        /// Ball y, m.
        y: f64,
        /// "kick" or "support".
        foot: &'static str,
        /// Signed clearance, m (negative: overlap).
        clearance: f64,
        /// Ball radius, m.
        radius: f64,
    },
    /// Two consecutive reference points coincide, which leaves a segment without a duration.
    #[error(
        "reference points r{index} and r{next} are only {distance:.2e} m apart (need ≥ 1e-4 m); \
         change the kick height, start pose or ball position"
    )]
    DegenerateGeometry {
        /// First index.
        index: usize,
        /// Second index.
        next: usize,
        /// Their distance, m.
        distance: f64,
    },
    /// No speed between the minimum and the requested one keeps the curve inside the reach sphere.
    #[error(
        "no feasible kick-foot speed between the minimum {minimum:.3} m/s and the requested {requested:.3} m/s: \
         the trajectory leaves the reach sphere (radius {reach:.4} m) at every speed (at {minimum:.3} m/s it \
         reaches {distance:.4} m); lengthen T or move the ball closer"
    )]
    NoFeasibleSpeed {
        /// Requested v, m/s.
        requested: f64,
        /// Smallest speed tried, m/s.
        minimum: f64,
        /// Largest ankle–hip distance at that speed, m.
        distance: f64,
        /// d_max, m.
        reach: f64,
    },
    /// The spline could not be built (not reachable for validated input; reported, not assumed).
    #[error(transparent)]
    Spline(#[from] SplineError),
}

/// A kick request (support-foot frame of the support foot, SI units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct KickRequest {
    /// Ball centre on the ground plane p_ball, m.
    pub ball: Vector2<f64>,
    /// Kick direction, rad, from +x towards +y.
    pub direction: f64,
    /// Duration T of the kick-foot motion, s.
    pub duration: f64,
    /// Kick-foot speed v at the ball, m/s.
    pub speed: f64,
    /// The kicking foot; the other one supports.
    pub kick_foot: Foot,
}

impl Default for KickRequest {
    /// A straight right-foot kick at v = 1 m/s (as in the paper's Section 4) at a ball in front of
    /// the gap between the feet. T = 1.2 s rather than the paper's 0.9 s: with today's 50 mm ball
    /// the contact (Δ₂) and return (Δ₄ = 4‖r₅ − r₄‖/v) segments take most of 0.9 s and leave about
    /// 0.1 s for the strike-out, whose accelerations then unbalance the robot.
    fn default() -> Self {
        Self {
            ball: Vector2::new(0.17, -0.05),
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
            -1.0,
            1.0,
            "a finite position within 1 m of the support foot",
        )?;
        check(
            "ball.y",
            self.ball.y,
            -1.0,
            1.0,
            "a finite position within 1 m of the support foot",
        )?;
        check(
            "direction",
            self.direction,
            -1e3,
            1e3,
            "a finite angle in radians",
        )?;
        check("duration", self.duration, 0.0, 10.0, "0 < T ≤ 10 s")?;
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

/// Geometry and tuning of the planner, given for a **right-foot** kick in the support-foot frame of
/// the left foot; mirrored automatically for left-foot kicks. SI units. When deserialised, missing
/// fields take their defaults.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlannerParams {
    /// Ball radius, m. Default 0.05 (today's SPL ball, `nao-model.md` §6).
    pub ball_radius: f64,
    /// Height of the sole above the ground at r₁ … r₄ (the strike-out plane), m. Default:
    /// ball radius − 9.9 mm, so that the toe bumpers (9.9 mm above the sole) meet the ball's equator.
    pub kick_height: f64,
    /// λ₁: the contact segment starts λ₁ before b along d, m. Default 1.1 ball radii, so that
    /// λ₁ + λ₂ is "a little more than one diameter of the ball" (paper Section 2); the original
    /// engine used 1.5 radii each, which with today's larger ball makes Δ₂ and the foot path long.
    pub lambda_before: f64,
    /// λ₂: the contact segment ends λ₂ after b along d, m. Default 1.1 ball radii.
    pub lambda_after: f64,
    /// r₀: kick-foot sole origin at the start, m. Default (0, −0.1, 0): feet under the hips,
    /// 2·HipOffsetY = 100 mm apart.
    pub start: Vector3<f64>,
    /// r₅ = r₀ + end_raise·ẑ: the spline ends this high above the start; the engine lowers the
    /// foot the rest of the way. Default 12.5 mm (original).
    pub end_raise: f64,
    /// Kick-leg hip joint during the kick, m. Default: the right hip when the default stand leans
    /// its COM over the left foot ([`PlannerParams::from_model`]).
    pub hip: Vector3<f64>,
    /// Height of the ankle above the sole origin, m. Default 0.04519 (Aldebaran FootHeight).
    pub foot_height: f64,
    /// d_max: largest allowed ankle–hip distance, m. Default 0.95·(thigh + tibia) = 0.192755.
    pub reach_radius: f64,
    /// Centre of the strike-out circle (ground plane), m. Default: the kick hip's ground projection.
    pub circle_centre: Vector2<f64>,
    /// Radius r of the strike-out circle, m.
    pub circle_radius: f64,
    /// Smallest strike-out distance ‖r₂ − s₁‖, m. Default 0.02.
    pub strike_out_min: f64,
    /// Largest strike-out distance ‖r₂ − s₁‖, m. Default 0.07 (the original clipped at 0.085): a
    /// longer swing-back needs large accelerations in the short strike-out the paper's timing
    /// leaves, which disturb the balance and fold the kick leg against its AnklePitch limit.
    pub strike_out_max: f64,
    /// Smallest follow-through ‖s₂ − r₃‖, m. Default 0.01 (the contour already travels λ₂ + r_ball
    /// past its first touch of the ball by r₃).
    pub follow_through_min: f64,
    /// Largest follow-through ‖s₂ − r₃‖, m. Default 0.085.
    pub follow_through_max: f64,
    /// Lateral position (y) of the support leg's sagittal plane, m. Default 0 (above the support
    /// sole origin).
    pub support_leg_y: f64,
    /// s₁ and s₂ keep at least this lateral distance from the support leg plane, m. Default 0.005.
    pub support_leg_margin: f64,
    /// Smallest kick-foot speed the speed reduction may choose, m/s. Default 0.1.
    pub min_speed: f64,
    /// The foot-front contour (right foot).
    pub contour: FootContour,
}

impl Default for PlannerParams {
    fn default() -> Self {
        Self::nao()
    }
}

/// Thigh length 100 mm + tibia length 102.9 mm (`nao-model.md` §2), m.
pub const NAO_LEG_LENGTH: f64 = 0.2029;
/// Ankle height above the sole, 45.19 mm (Aldebaran FootHeight), m.
pub const NAO_FOOT_HEIGHT: f64 = 0.045_19;
/// Height of the toe bumpers above the sole, 9.9 mm (URDF bumper frames), m.
pub const NAO_BUMPER_HEIGHT: f64 = 0.0099;

impl PlannerParams {
    /// The defaults for the NAO V6 ([`PlannerParams::from_model`] with the default stand posture
    /// and its lean over the left foot), computed once and cached.
    #[must_use]
    pub fn nao() -> Self {
        static DEFAULTS: std::sync::OnceLock<PlannerParams> = std::sync::OnceLock::new();
        *DEFAULTS.get_or_init(|| {
            let model = RobotModel::nao_v6();
            Self::for_model(&model).unwrap_or_else(|_| Self::from_constants())
        })
    }

    /// Defaults for `model`: its default stand posture and the lean over the left foot
    /// ([`crate::robot::posture::lean_target`]) give the kick-foot start (the right sole in the
    /// stand) and the kick hip during the kick (the right hip joint in the lean).
    ///
    /// # Errors
    /// A [`PostureError`] if the model cannot take the default postures.
    pub fn for_model(model: &RobotModel) -> Result<Self, PostureError> {
        let stand = stand_posture(model, &StandParams::default())?;
        let lean = lean_posture(model, &stand, Foot::Left, &lean_target(Foot::Left))?;
        Ok(Self::from_model(model, &stand, &lean))
    }

    /// Parameters from a robot model and two postures of a right-foot kick (support foot left):
    /// r₀ is the right sole in `stand`, the kick hip the right hip joint in `lean`, the reach
    /// d_max = 0.95·(thigh + tibia) (original engine), the foot height and front contour the
    /// model's; the strike-out circle is centred below the kick hip.
    #[must_use]
    pub fn from_model(model: &RobotModel, stand: &Stance, lean: &Stance) -> Self {
        let hip = lean.hip_in(model, Foot::Left, Foot::Right);
        Self {
            start: stand.sole_in(Foot::Left, Foot::Right),
            hip,
            foot_height: model.foot_height,
            reach_radius: 0.95 * model.leg_length(),
            circle_centre: hip.xy(),
            contour: model.foot_contour,
            ..Self::from_constants()
        }
    }

    /// The parameters from constants only (NAO dimensions of `nao-model.md`, the hip estimated):
    /// the fall-back of [`PlannerParams::nao`], which the tests show is never taken.
    fn from_constants() -> Self {
        let hip = Vector3::new(0.02, -0.05, 0.19);
        Self {
            ball_radius: 0.05,
            kick_height: 0.05 - NAO_BUMPER_HEIGHT,
            lambda_before: 0.055,
            lambda_after: 0.055,
            start: Vector3::new(0.0, -0.1, 0.0),
            end_raise: 0.0125,
            hip,
            foot_height: NAO_FOOT_HEIGHT,
            reach_radius: 0.95 * NAO_LEG_LENGTH,
            circle_centre: hip.xy(),
            circle_radius: 0.11,
            strike_out_min: 0.02,
            strike_out_max: 0.07,
            follow_through_min: 0.01,
            follow_through_max: 0.085,
            support_leg_y: 0.0,
            support_leg_margin: 0.005,
            min_speed: 0.1,
            contour: FootContour::nao(),
        }
    }

    /// Sets the ball radius and the quantities whose defaults follow it: kick height
    /// (radius − bumper height, at least 5 mm) and λ₁ = λ₂ = 1.1 radii.
    #[must_use]
    pub fn with_ball_radius(mut self, radius: f64) -> Self {
        self.ball_radius = radius;
        self.kick_height = (radius - NAO_BUMPER_HEIGHT).max(0.005);
        self.lambda_before = 1.1 * radius;
        self.lambda_after = 1.1 * radius;
        self
    }

    /// The centre of the reach sphere for the sole origin: p_hip − h_foot·ẑ (canonical frame).
    #[must_use]
    pub fn reach_centre(&self) -> Vector3<f64> {
        self.hip - Vector3::new(0.0, 0.0, self.foot_height)
    }

    /// Checks every parameter for finiteness and range.
    ///
    /// # Errors
    /// [`PlanError::InvalidParameter`] naming the first bad parameter.
    pub fn validate(&self) -> Result<(), PlanError> {
        let finite = |name, v: f64| {
            if v.is_finite() && v.abs() <= 10.0 {
                Ok(())
            } else {
                Err(PlanError::InvalidParameter {
                    name,
                    value: v,
                    expected: "a finite value within ±10",
                })
            }
        };
        let positive = |name, v: f64, hi: f64, expected| {
            if v.is_finite() && v > 0.0 && v <= hi {
                Ok(())
            } else {
                Err(PlanError::InvalidParameter {
                    name,
                    value: v,
                    expected,
                })
            }
        };
        let non_negative = |name, v: f64, hi: f64, expected| {
            if v.is_finite() && (0.0..=hi).contains(&v) {
                Ok(())
            } else {
                Err(PlanError::InvalidParameter {
                    name,
                    value: v,
                    expected,
                })
            }
        };
        positive("ball_radius", self.ball_radius, 0.5, "0 < r ≤ 0.5 m")?;
        positive("kick_height", self.kick_height, 0.5, "0 < h ≤ 0.5 m")?;
        positive("lambda_before", self.lambda_before, 1.0, "0 < λ₁ ≤ 1 m")?;
        positive("lambda_after", self.lambda_after, 1.0, "0 < λ₂ ≤ 1 m")?;
        for (name, v) in [
            ("start.x", self.start.x),
            ("start.y", self.start.y),
            ("start.z", self.start.z),
            ("hip.x", self.hip.x),
            ("hip.y", self.hip.y),
            ("hip.z", self.hip.z),
            ("circle_centre.x", self.circle_centre.x),
            ("circle_centre.y", self.circle_centre.y),
            ("support_leg_y", self.support_leg_y),
        ] {
            finite(name, v)?;
        }
        non_negative("end_raise", self.end_raise, 0.5, "0 ≤ raise ≤ 0.5 m")?;
        non_negative("foot_height", self.foot_height, 0.5, "0 ≤ h ≤ 0.5 m")?;
        positive("reach_radius", self.reach_radius, 2.0, "0 < d_max ≤ 2 m")?;
        positive("circle_radius", self.circle_radius, 2.0, "0 < r ≤ 2 m")?;
        non_negative("strike_out_min", self.strike_out_min, 1.0, "0 ≤ min ≤ 1 m")?;
        positive("strike_out_max", self.strike_out_max, 1.0, "0 < max ≤ 1 m")?;
        positive(
            "follow_through_min",
            self.follow_through_min,
            1.0,
            "0 < min ≤ 1 m (a zero follow-through leaves segment 3 without duration)",
        )?;
        positive(
            "follow_through_max",
            self.follow_through_max,
            1.0,
            "0 < max ≤ 1 m",
        )?;
        non_negative(
            "support_leg_margin",
            self.support_leg_margin,
            1.0,
            "0 ≤ margin ≤ 1 m",
        )?;
        positive("min_speed", self.min_speed, 10.0, "0 < v_min ≤ 10 m/s")?;
        if self.strike_out_min > self.strike_out_max {
            return Err(PlanError::InvalidParameter {
                name: "strike_out_min",
                value: self.strike_out_min,
                expected: "not larger than strike_out_max",
            });
        }
        if self.follow_through_min > self.follow_through_max {
            return Err(PlanError::InvalidParameter {
                name: "follow_through_min",
                value: self.follow_through_min,
                expected: "not larger than follow_through_max",
            });
        }
        Ok(())
    }

    /// The parameters mirrored to the other side (y → −y), for tools that draw them.
    #[must_use]
    pub fn mirrored(&self) -> Self {
        let m3 = |v: Vector3<f64>| Vector3::new(v.x, -v.y, v.z);
        Self {
            start: m3(self.start),
            hip: m3(self.hip),
            circle_centre: Vector2::new(self.circle_centre.x, -self.circle_centre.y),
            support_leg_y: -self.support_leg_y,
            ..*self
        }
    }
}

/// How a strike-out or swing-out point was constructed.
// Four independent facts about one construction, reported as such (not a state machine).
#[allow(clippy::struct_excessive_bools)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct PointConstruction {
    /// The kick line b + τ·d missed the circle: the point of closest approach was used.
    pub line_missed_circle: bool,
    /// The circle point was moved to the strike-out/follow-through distance limits.
    pub clamped: bool,
    /// The point was pulled back along the line to keep the margin to the support leg.
    pub pulled_back: bool,
    /// Even at the minimum distance the point lies within the support-leg margin.
    pub within_margin: bool,
}

/// A complete kick-foot trajectory (support-foot frame of the actual support foot, SI units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct KickPlan {
    /// The request as given.
    pub request: KickRequest,
    /// Unit kick direction d.
    pub direction: Vector2<f64>,
    /// Requested kick-foot speed v, m/s.
    pub requested_speed: f64,
    /// Speed used v′ (≤ v), m/s.
    pub speed: f64,
    /// Whether the speed had to be reduced to keep the curve reachable.
    pub speed_reduced: bool,
    /// The ball contact point on the contour, in the kick foot's sole frame.
    pub contact: Contact,
    /// b: kick-foot sole origin when the contact point is at the ball centre (at kick height), m.
    pub ball_contact_origin: Vector3<f64>,
    /// r₀ … r₅, m.
    pub reference_points: [Vector3<f64>; POINTS],
    /// How s₁ (r₁) was constructed.
    pub strike_out: PointConstruction,
    /// How s₂ (r₄) was constructed.
    pub swing_out: PointConstruction,
    /// Δ₀ … Δ₄, s.
    pub durations: [f64; SEGMENTS],
    /// The kick-foot sole trajectory B(t).
    pub spline: KickSpline,
    /// Kick-leg hip joint, m.
    pub hip: Vector3<f64>,
    /// Centre of the sole's reach sphere, p_hip − h_foot·ẑ, m.
    pub reach_centre: Vector3<f64>,
    /// d_max, m.
    pub reach_radius: f64,
    /// Largest ankle–hip distance over the whole curve, m.
    pub max_distance: f64,
    /// When it occurs, s.
    pub max_distance_time: f64,
    /// When the foot contour first touches the ball surface, s.
    pub contact_time: f64,
    /// ‖Ḃ(contact_time)‖: the actual foot speed at ball contact, m/s.
    pub contact_speed: f64,
    /// Strike-out circle centre (ground plane), m.
    pub circle_centre: Vector2<f64>,
    /// Strike-out circle radius, m.
    pub circle_radius: f64,
    /// Lowest sole height over the curve, m.
    pub min_height: f64,
    /// The foot touches the ball before the contact segment r₂ → r₃ begins (the strike-out
    /// passes through the ball): the kick will not go where it was planned to.
    pub early_contact: bool,
}

/// One sample of the planned trajectory.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrajectorySample {
    /// Time, s.
    pub t: f64,
    /// Position, velocity, acceleration.
    pub point: CurvePoint,
    /// Whether the ankle is within d_max of the hip.
    pub reachable: bool,
}

impl KickPlan {
    /// Duration T, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.spline.end()
    }

    /// Position, velocity and acceleration of the kick-foot sole at `t` (clamped to [0, T]).
    #[must_use]
    pub fn evaluate(&self, t: f64) -> CurvePoint {
        self.spline.evaluate_fast(t)
    }

    /// Ankle–hip distance at `t`, m.
    #[must_use]
    pub fn distance_from_hip(&self, t: f64) -> f64 {
        (self.evaluate(t).position - self.reach_centre).norm()
    }

    /// Samples every `dt` from 0, always including t = T. A non-positive or non-finite `dt` gives
    /// just the two end points.
    pub fn samples(&self, dt: f64) -> impl Iterator<Item = TrajectorySample> + '_ {
        let total = self.duration();
        let steps = if dt.is_finite() && dt > 0.0 {
            // `total / dt` is at most 10 s / tiny dt; cap the sample count at 10⁷.
            let n = (total / dt - 1e-9).ceil().clamp(1.0, 1e7);
            // Truncation is intended: n is a small positive integer value.
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let n = n as usize;
            n
        } else {
            1
        };
        (0..=steps).map(move |k| {
            let t = if k == steps {
                total
            } else {
                (k as f64 * dt).min(total)
            };
            let point = self.evaluate(t);
            TrajectorySample {
                t,
                point,
                reachable: (point.position - self.reach_centre).norm() <= self.reach_radius + 1e-12,
            }
        })
    }

    /// The time intervals [t₀, t₁] in which the ankle is farther than d_max from the hip (for
    /// drawing the unreachable parts), boundaries located to 1e-12 s.
    #[must_use]
    pub fn unreachable_intervals(&self) -> Vec<(f64, f64)> {
        let mut out = Vec::new();
        let r2 = self.reach_radius * self.reach_radius;
        let c = self.reach_centre;
        for seg in self.spline.segments() {
            let f = |t: f64| (seg.position(t) - c).norm_squared() - r2;
            let n = 32;
            let mut prev_t = seg.start;
            let mut prev = f(prev_t);
            let mut open = if prev > 0.0 { Some(prev_t) } else { None };
            for k in 1..=n {
                let t = seg.start + seg.duration() * f64::from(k) / f64::from(n);
                let val = f(t);
                if (prev > 0.0) != (val > 0.0) {
                    let root = bisect(&f, prev_t, t);
                    if val > 0.0 {
                        open = Some(root);
                    } else if let Some(t0) = open.take() {
                        out.push((t0, root));
                    }
                }
                prev_t = t;
                prev = val;
            }
            if let Some(t0) = open {
                out.push((t0, seg.end));
            }
        }
        // Merge intervals that touch at segment boundaries.
        let mut merged: Vec<(f64, f64)> = Vec::with_capacity(out.len());
        for (a, b) in out {
            if let Some(last) = merged.last_mut()
                && (a - last.1).abs() < 1e-12
            {
                last.1 = b;
                continue;
            }
            merged.push((a, b));
        }
        merged
    }

    /// The curve as five Bézier segments (for drawing).
    #[must_use]
    pub fn bezier_segments(&self) -> [CubicBezier<3>; SEGMENTS] {
        self.spline.bezier_segments()
    }
}

/// Bisection for a sign change of `f` on [a, b] to 1e-12 s.
fn bisect(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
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

/// Step 2: the six reference points r₀ … r₅ (canonical frame).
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
        lift(*s1),
        lift(b - d.into_inner() * params.lambda_before),
        lift(b + d.into_inner() * params.lambda_after),
        lift(*s2),
        params.start + Vector3::new(0.0, 0.0, params.end_raise),
    ]
}

/// Step 3: the segment durations Δ₀ … Δ₄ (s) for duration T and speed v:
/// Δ₂ = (λ₁ + λ₂)/v, Δ₄ = 4‖r₅ − r₄‖/v, and Δᵢ = (T − Δ₂ − Δ₄)·√‖r_{i+1} − rᵢ‖ / Σ_{k∈{0,1,3}} √‖r_{k+1} − r_k‖
/// for i ∈ {0, 1, 3} (centripetal parameterisation).
///
/// # Errors
/// [`PlanError::DurationTooShort`] if T ≤ Δ₂ + Δ₄, [`PlanError::DegenerateGeometry`] if two
/// consecutive points are closer than 0.1 mm.
pub fn segment_durations(
    points: &[Vector3<f64>; POINTS],
    duration: f64,
    speed: f64,
    params: &PlannerParams,
) -> Result<[f64; SEGMENTS], PlanError> {
    let mut chord = [0.0; SEGMENTS];
    for (i, c) in chord.iter_mut().enumerate() {
        *c = (points[i + 1] - points[i]).norm();
        if *c < 1e-4 {
            return Err(PlanError::DegenerateGeometry {
                index: i,
                next: i + 1,
                distance: *c,
            });
        }
    }
    durations_from_chords(&chord, duration, speed, params)
}

fn durations_from_chords(
    chord: &[f64; SEGMENTS],
    duration: f64,
    speed: f64,
    params: &PlannerParams,
) -> Result<[f64; SEGMENTS], PlanError> {
    let contact = (params.lambda_before + params.lambda_after) / speed;
    let lowering = 4.0 * chord[4] / speed;
    let rest = duration - contact - lowering;
    // Every centripetal segment needs a positive duration; require at least 1 µs in total.
    if !(rest > 1e-6) {
        return Err(PlanError::DurationTooShort {
            duration,
            speed,
            contact,
            lowering,
            needed: contact + lowering,
        });
    }
    let w = [chord[0].sqrt(), chord[1].sqrt(), chord[3].sqrt()];
    let sum = w[0] + w[1] + w[2];
    Ok([
        rest * w[0] / sum,
        rest * w[1] / sum,
        contact,
        rest * w[2] / sum,
        lowering,
    ])
}

/// Step 3 (eq. 6): breakpoints u₂ … u₇ from the durations; u₇ is set to T exactly.
#[must_use]
pub fn breakpoints(durations: &[f64; SEGMENTS], duration: f64) -> [f64; POINTS] {
    let mut u = [0.0; POINTS];
    for i in 0..SEGMENTS {
        u[i + 1] = u[i] + durations[i];
    }
    u[SEGMENTS] = duration;
    u
}

/// Step 4: the largest distance of the curve from `centre` over [0, T] and when it occurs.
///
/// Per segment: if all four Bézier control points lie within the best distance so far, the
/// segment cannot exceed it (‖x − c‖ is convex, so its maximum over the convex hull is at a
/// vertex) and is skipped. Otherwise g(t) = ‖B(t) − c‖² is sampled at 9 points and every local
/// maximum bracketed by a sign change of g′(t)/2 = (B − c)·Ḃ is refined by safeguarded Newton
/// iteration to 1e-13 s.
#[must_use]
pub fn max_reach_distance(spline: &KickSpline, centre: &Vector3<f64>) -> (f64, f64) {
    let mut best_d2 = (spline.evaluate_fast(0.0).position - centre).norm_squared();
    let mut best_t = 0.0;
    for seg in spline.segments() {
        let bez = crate::bspline::segment_bezier(seg);
        if bez
            .points
            .iter()
            .all(|p| (p - centre).norm_squared() <= best_d2)
        {
            continue;
        }
        let (d2, t) = segment_max_distance(seg, centre);
        if d2 > best_d2 {
            best_d2 = d2;
            best_t = t;
        }
    }
    (best_d2.sqrt(), best_t)
}

/// The largest squared distance of one segment from `centre` (see [`max_reach_distance`]).
///
/// With the segment in power form around its start, B(τ) − c = a₀ + a₁τ + a₂τ² + a₃τ³, the
/// half-derivative of the squared distance is the quintic
/// h(τ) = (B − c)·Ḃ = Σₖ (k/2) gₖ τ^{k−1}, gₖ = Σ_{i+j=k} aᵢ·aⱼ,
/// so sampling and Newton's method work on scalar polynomials (coefficients from ten dot
/// products) instead of vector ones; the distance at a maximum found is evaluated directly.
/// (g₀ = ‖a₀‖² does not enter h.)
fn segment_max_distance(seg: &PolySegment, centre: &Vector3<f64>) -> (f64, f64) {
    const N: u32 = 8;
    let c = &seg.coefficients;
    let a0 = c[0] - centre;
    let (d01, d02, d03) = (a0.dot(&c[1]), a0.dot(&c[2]), a0.dot(&c[3]));
    let (d11, d12, d13) = (c[1].dot(&c[1]), c[1].dot(&c[2]), c[1].dot(&c[3]));
    let (d22, d23, d33) = (c[2].dot(&c[2]), c[2].dot(&c[3]), c[3].dot(&c[3]));
    // h(τ) = Σ hₖ τᵏ, h′(τ) = Σ (k + 1) hₖ₊₁ τᵏ.
    let h = [
        d01,
        2.0 * d02 + d11,
        3.0 * (d03 + d12),
        2.0 * (2.0 * d13 + d22),
        5.0 * d23,
        3.0 * d33,
    ];
    let dh = [h[1], 2.0 * h[2], 3.0 * h[3], 4.0 * h[4], 5.0 * h[5]];
    let horner = |p: &[f64], x: f64| p.iter().rev().fold(0.0, |acc, k| acc * x + k);
    let g = |t: f64| (seg.position(t) - centre).norm_squared();
    let duration = seg.duration();
    let step = duration / f64::from(N);
    let mut best = (g(seg.start), seg.start);
    let end = (g(seg.end), seg.end);
    if end.0 > best.0 {
        best = end;
    }
    let mut prev_tau = 0.0;
    let mut prev_h = horner(&h, 0.0);
    for k in 1..=N {
        let tau = if k == N {
            duration
        } else {
            step * f64::from(k)
        };
        let cur = horner(&h, tau);
        if prev_h > 0.0 && cur <= 0.0 {
            let tm = seg.start + refine_max(&h, &dh, prev_tau, tau);
            let val = g(tm);
            if val > best.0 {
                best = (val, tm);
            }
        }
        prev_tau = tau;
        prev_h = cur;
    }
    best
}

/// Safeguarded Newton iteration for the root of the polynomial h (coefficients from τ⁰ up,
/// derivative `dh`) on [a, b] where it falls from + to −, to 1e-13 s.
fn refine_max(h: &[f64; 6], dh: &[f64; 5], mut a: f64, mut b: f64) -> f64 {
    let horner = |p: &[f64], x: f64| p.iter().rev().fold(0.0, |acc, k| acc * x + k);
    let mut t = 0.5 * (a + b);
    for _ in 0..50 {
        let f = horner(h, t);
        let df = horner(dh, t);
        if f > 0.0 {
            a = t;
        } else {
            b = t;
        }
        let newton = t - f / df;
        let next = if df < 0.0 && newton > a && newton < b {
            newton
        } else {
            0.5 * (a + b)
        };
        if (next - t).abs() < 1e-13 {
            return next;
        }
        t = next;
    }
    t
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
fn contact_instant(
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

/// Illinois (modified regula falsi) root of `f` on [a, b] with f(a) > 0 ≥ f(b), to `tol`.
/// Returns the end of the final bracket where f ≤ 0.
fn illinois(
    f: &impl Fn(f64) -> f64,
    mut a: f64,
    mut fa: f64,
    mut b: f64,
    mut fb: f64,
    tol: f64,
) -> f64 {
    let mut side = 0i8;
    for _ in 0..100 {
        if b - a <= tol {
            break;
        }
        let mut m = b - fb * (b - a) / (fb - fa);
        if !(m > a && m < b) {
            m = 0.5 * (a + b);
        }
        let fm = f(m);
        if fm > 0.0 {
            a = m;
            fa = fm;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        } else {
            b = m;
            fb = fm;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        }
    }
    b
}

/// The root of the parabola x(f) through three points (xᵢ, fᵢ) (inverse quadratic
/// interpolation, as in Brent's method): x = Σᵢ xᵢ Πⱼ≠ᵢ fⱼ/(fⱼ − fᵢ). `None` when two f values
/// coincide or the result is not finite.
// Exact equality is the case to exclude: it makes a denominator zero.
#[allow(clippy::float_cmp)]
fn inverse_quadratic(points: &[(f64, f64); 3]) -> Option<f64> {
    let [(x0, f0), (x1, f1), (x2, f2)] = *points;
    if f0 == f1 || f1 == f2 || f0 == f2 {
        return None;
    }
    let x = x0 * f1 * f2 / ((f0 - f1) * (f0 - f2))
        + x1 * f0 * f2 / ((f1 - f0) * (f1 - f2))
        + x2 * f0 * f1 / ((f2 - f0) * (f2 - f1));
    x.is_finite().then_some(x)
}

/// The part of a plan that depends on the speed: durations, spline and reach.
#[derive(Clone, Copy, Debug)]
struct SpeedPlan {
    durations: [f64; SEGMENTS],
    spline: KickSpline,
    max_distance: f64,
    max_distance_time: f64,
}

/// The speed-independent geometry of a request (canonical frame).
struct Geometry<'a> {
    points: [Vector3<f64>; POINTS],
    chords: [f64; SEGMENTS],
    duration: f64,
    centre: Vector3<f64>,
    params: &'a PlannerParams,
}

impl Geometry<'_> {
    fn at_speed(&self, speed: f64) -> Result<SpeedPlan, PlanError> {
        let durations = durations_from_chords(&self.chords, self.duration, speed, self.params)?;
        let u = breakpoints(&durations, self.duration);
        let spline = KickSpline::interpolate(&u, &self.points)?;
        let (max_distance, max_distance_time) = max_reach_distance(&spline, &self.centre);
        Ok(SpeedPlan {
            durations,
            spline,
            max_distance,
            max_distance_time,
        })
    }
}

/// Relative tolerance of the speed search: the returned v′ is feasible and v′·(1 + 1e-7) lies
/// beyond the feasibility boundary found.
pub const SPEED_TOLERANCE: f64 = 1e-7;

/// Step 4 (eq. 7): the largest speed v′ ∈ [v_min, v] whose curve stays within d_max, when the
/// curve at v does not. D(v) − d_max (D the largest ankle–hip distance, continuous in v) is
/// positive at v; the speed is lowered (first ×0.9, then by secant steps through the last two
/// speeds aimed 10 % past the root, each between ×0.5 and ×0.95) until D ≤ d_max, bounding the
/// root. The bracket is then narrowed to [`SPEED_TOLERANCE`] as in Brent's method: inverse
/// quadratic interpolation through the last three speeds (regula falsi when two residuals
/// coincide, bisection when the estimate leaves the bracket), never closer than half the
/// tolerance to an end, so that an accurate estimate closes the bracket in one more step. Speeds below
/// (λ₁ + λ₂ + 4‖r₅ − r₄‖)/(0.95·T), at which Δ₂ + Δ₄ would leave less than 5 % of T for the
/// other three segments, are not tried.
fn max_feasible_speed(
    geo: &Geometry<'_>,
    requested: f64,
    infeasible: &SpeedPlan,
) -> Result<(f64, SpeedPlan), PlanError> {
    let params = geo.params;
    let reach = params.reach_radius;
    // Below this speed Δ₂ + Δ₄ would take more than 95 % of T.
    let time_floor =
        (params.lambda_before + params.lambda_after + 4.0 * geo.chords[4]) / (0.95 * geo.duration);
    let floor = params.min_speed.max(time_floor);
    let mut hi = (requested, infeasible.max_distance - reach);
    // The evaluation before `hi` (none yet: a copy of it).
    let mut previous = hi;
    let mut lo = None;
    let mut last_plan = *infeasible;
    let mut v = requested;
    let mut step = (v * 0.9).max(floor);
    while v > floor {
        v = step;
        let plan = geo.at_speed(v)?;
        let f = plan.max_distance - reach;
        if f <= 0.0 {
            lo = Some((v, f, plan));
            break;
        }
        // The secant through the last two infeasible speeds, aimed 10 % beyond its root so that
        // it usually lands just inside the feasible side; lowered by 5 % at least and halved at
        // most (×0.9 when the secant does not fall towards a root).
        let slope = (hi.1 - f) / (hi.0 - v);
        let secant = if slope > 0.0 && slope.is_finite() {
            v - 1.1 * f / slope
        } else {
            v * 0.9
        };
        step = secant.clamp(v * 0.5, v * 0.95).max(floor);
        previous = hi;
        hi = (v, f);
        last_plan = plan;
    }
    let Some((mut v_lo, mut f_lo, mut plan_lo)) = lo else {
        return Err(PlanError::NoFeasibleSpeed {
            requested,
            minimum: floor,
            distance: last_plan.max_distance,
            reach,
        });
    };
    let (mut v_hi, mut f_hi) = hi;
    // The last three evaluations (newest first), for inverse quadratic interpolation.
    let mut recent = [(v_lo, f_lo), (v_hi, f_hi), previous];
    for _ in 0..200 {
        let tol = SPEED_TOLERANCE * v_hi;
        if v_hi - v_lo <= tol {
            break;
        }
        let mut vm = inverse_quadratic(&recent)
            .unwrap_or_else(|| v_lo - f_lo * (v_hi - v_lo) / (f_hi - f_lo));
        if !(vm > v_lo && vm < v_hi) {
            vm = 0.5 * (v_lo + v_hi);
        }
        // Never closer than tol/2 to an end (Brent's minimum step): an accurate estimate next to
        // one end then lands just across the root and closes the bracket.
        vm = vm.clamp(v_lo + 0.5 * tol, v_hi - 0.5 * tol);
        let plan = geo.at_speed(vm)?;
        let fm = plan.max_distance - reach;
        recent = [(vm, fm), recent[0], recent[1]];
        if fm <= 0.0 {
            (v_lo, f_lo, plan_lo) = (vm, fm, plan);
        } else {
            (v_hi, f_hi) = (vm, fm);
        }
    }
    Ok((v_lo, plan_lo))
}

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
    let plan = plan_canonical(&canonical, params)?;
    Ok(match request.kick_foot {
        Foot::Right => plan,
        Foot::Left => mirror_plan(&plan, request),
    })
}

fn plan_canonical(request: &KickRequest, params: &PlannerParams) -> Result<KickPlan, PlanError> {
    let d = Unit::new_normalize(request.direction_vector());
    check_ball_clear_of_feet(request, params)?;
    let (contact, b) = contact_point(&params.contour, &request.ball, &d)?;
    let (s1, strike_out, s2, swing_out) = strike_and_swing_points(&b, &d, params);
    let points = reference_points(&b, &d, &s1, &s2, params);
    let centre = params.reach_centre();
    let reach = params.reach_radius;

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

/// Refuses a ball that overlaps the kick foot (at r₀) or the support foot (at the origin) in the
/// start pose, judged with the foot-front contours (canonical frame: kick foot right, support left).
fn check_ball_clear_of_feet(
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

/// Lowest z of the curve: per segment the minimum of the cubic z(t) over the segment (end points
/// and the real roots of ż(t) inside).
fn min_height(spline: &KickSpline) -> f64 {
    let mut lowest = f64::INFINITY;
    for seg in spline.segments() {
        let c = &seg.coefficients;
        lowest = lowest
            .min(seg.position(seg.start).z)
            .min(seg.position(seg.end).z);
        // ż(τ) = c1 + 2 c2 τ + 3 c3 τ²
        let (qa, qb, qc) = (3.0 * c[3].z, 2.0 * c[2].z, c[1].z);
        let mut roots = [f64::NAN; 2];
        if qa.abs() > 1e-300 {
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                let q = -0.5 * (qb + qb.signum() * disc.sqrt());
                roots = [q / qa, if q == 0.0 { f64::NAN } else { qc / q }];
            }
        } else if qb.abs() > 1e-300 {
            roots[0] = -qc / qb;
        }
        for tau in roots {
            if tau.is_finite() && tau > 0.0 && tau < seg.duration() {
                lowest = lowest.min(seg.position(seg.start + tau).z);
            }
        }
    }
    lowest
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
