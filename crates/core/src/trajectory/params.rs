//! The planner's geometry and tuning, and their defaults from the robot model.

use super::PlanError;
use crate::contour::FootContour;
use crate::foot::Foot;
use crate::robot::RobotModel;
use crate::robot::posture::{
    PostureError, Stance, StandParams, lean_posture, lean_target, stand_posture,
};
use nalgebra::{Vector2, Vector3};
use serde::{Deserialize, Serialize};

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
    /// Largest share of T the retraction r₄ → r₅ may take: Δ₄ = min(4‖r₅ − r₄‖/v, share·T).
    /// Default 1/3, as the original engine capped it. The paper's Δ₄ alone (0.53 s for the
    /// default kick's 0.13 m back at v/4) leaves a T 0.9 s kick 0.26 s for the strike-out, the
    /// approach and the swing-out together, whose accelerations then push the centre of pressure
    /// to the sole's edges (measured on the physics plant); 1 gives the paper's formula.
    pub retract_share_max: f64,
    /// Lateral position (y) of the support leg's sagittal plane, m. Default 0 (above the support
    /// sole origin).
    pub support_leg_y: f64,
    /// s₁ and s₂ keep at least this lateral distance from the support leg plane, m. Default 0.005.
    pub support_leg_margin: f64,
    /// Smallest kick-foot speed the speed reduction may choose, m/s. Default 0.1.
    pub min_speed: f64,
    /// The foot-front contour (right foot).
    pub contour: FootContour,
    /// Direct edit of r₁ (strike-out): its offset from the constructed s₁ in the ground plane,
    /// m. Default zero: as constructed (Fig. 1b). The designer's drag of r₁ sets it.
    pub strike_out_offset: Vector2<f64>,
    /// Direct edit of r₄ (swing-out): its offset from the constructed s₂ in the ground plane, m.
    /// Default zero.
    pub swing_out_offset: Vector2<f64>,
    /// Direct edit of r₅ (the end pose of the spline, from which the foot is lowered back to
    /// r₀): its offset from r₀ + end_raise·ẑ, m. Default zero.
    pub end_offset: Vector3<f64>,
    /// Step 2, rule 4 (not in the paper; [`crate::trajectory::pull_into_reach`]): a constructed
    /// strike-out r₁ beyond the leg's reach sphere is pulled horizontally towards the kick hip,
    /// [`crate::trajectory::REACH_PULL_MARGIN`] inside the sphere, instead of refusing the kick.
    /// Default false: the construction of Fig. 1b. The engine's adaptation sets it where nothing
    /// else makes the kick executable ([`crate::engine::Adaptation::StrikeOutPulledIntoReach`]).
    pub strike_out_into_reach: bool,
}

/// The largest offset of a directly edited reference point from its construction, per axis, m.
pub const MAX_POINT_OFFSET: f64 = 0.2;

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
        let lean = lean_posture(model, &stand, Foot::Left, &lean_target(Foot::Left), 0.0)?;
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
    pub(crate) fn from_constants() -> Self {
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
            retract_share_max: 1.0 / 3.0,
            support_leg_y: 0.0,
            support_leg_margin: 0.005,
            min_speed: 0.1,
            contour: FootContour::nao(),
            strike_out_offset: Vector2::zeros(),
            swing_out_offset: Vector2::zeros(),
            end_offset: Vector3::zeros(),
            strike_out_into_reach: false,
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
        positive(
            "retract_share_max",
            self.retract_share_max,
            1.0,
            "0 < share ≤ 1 (of the duration T)",
        )?;
        non_negative(
            "support_leg_margin",
            self.support_leg_margin,
            1.0,
            "0 ≤ margin ≤ 1 m",
        )?;
        positive("min_speed", self.min_speed, 10.0, "0 < v_min ≤ 10 m/s")?;
        for (name, v) in [
            ("strike_out_offset.x", self.strike_out_offset.x),
            ("strike_out_offset.y", self.strike_out_offset.y),
            ("swing_out_offset.x", self.swing_out_offset.x),
            ("swing_out_offset.y", self.swing_out_offset.y),
            ("end_offset.x", self.end_offset.x),
            ("end_offset.y", self.end_offset.y),
            ("end_offset.z", self.end_offset.z),
        ] {
            if !(v.is_finite() && v.abs() <= MAX_POINT_OFFSET) {
                return Err(PlanError::InvalidParameter {
                    name,
                    value: v,
                    expected: "an offset within ±0.2 m of the constructed point",
                });
            }
        }
        let end_height = self.start.z + self.end_raise + self.end_offset.z;
        if end_height < 0.0 {
            return Err(PlanError::InvalidParameter {
                name: "end_offset.z",
                value: self.end_offset.z,
                expected: "r5 on or above the ground: end_offset.z ≥ −(start.z + end_raise)",
            });
        }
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
            strike_out_offset: Vector2::new(self.strike_out_offset.x, -self.strike_out_offset.y),
            swing_out_offset: Vector2::new(self.swing_out_offset.x, -self.swing_out_offset.y),
            end_offset: m3(self.end_offset),
            ..*self
        }
    }

    /// Whether reference point `index` (0 … 5) is edited directly: r₁, r₄ or r₅ with a non-zero
    /// offset.
    #[must_use]
    pub fn point_edited(&self, index: usize) -> bool {
        match index {
            1 => self.strike_out_offset != Vector2::zeros(),
            4 => self.swing_out_offset != Vector2::zeros(),
            5 => self.end_offset != Vector3::zeros(),
            _ => false,
        }
    }
}
