//! Analytic inverse kinematics of the NAO legs, honouring the shared HipYawPitch motor.
//!
//! One leg: HipYawPitch (axis a = C·(0, 0, ∓1), C = Rₓ(±π/4), left/right) → HipRoll (x) →
//! HipPitch (y) → thigh l₁ → KneePitch (y) → tibia l₂ → AnklePitch (y) → AnkleRoll (x) → ankle.
//! Given the ankle pose (R, p) in the torso frame and the hip joint h, with p_h = p − h:
//!
//! 1. knee: ‖p_h‖² = l₁² + l₂² + 2 l₁ l₂ cos θ₃, θ₃ ∈ [0, π];
//! 2. ankle: v = Rᵀ p_h = Rₓ(−θ₅) R_y(−θ₄) w with w = (l₁ sin θ₃, 0, −l₂ − l₁ cos θ₃), so with
//!    σ = sign v_z (the branch |θ₅| < π/2): θ₅ = atan2(σv_y, σv_z) and θ₄ = arg w − arg u,
//!    u = (vₓ, 0, σ√(v_y² + v_z²)), arg(x, z) = atan2(x, z);
//! 3. hip: N = Cᵀ R Rₓ(−θ₅) R_y(−θ₃ − θ₄) = R_z(∓θ₀) Rₓ(θ₁ ∓ π/4) R_y(θ₂) (C commutes with Rₓ),
//!    a z-x-y Euler decomposition.
//!
//! Both legs share one HipYawPitch motor (q_RHYP ≡ q_LHYP). When the two feet ask for different
//! HipYawPitch angles, the foot with priority gets its exact solution and the other leg is solved
//! with that angle fixed: its ankle **position** and its **sole normal** are still exact (hip roll
//! and pitch from the position, ankle pitch and roll from a y-x-z decomposition of the remaining
//! rotation), and only its yaw about the sole normal deviates; the deviation is reported.

use super::joint::{JointId, Joints};
use super::kinematics::{Pose, axis_rotation};
use super::model::RobotModel;
use crate::Foot;
use crate::display::Num;
use nalgebra::{Matrix3, Rotation3, Translation3, Vector3};
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_4};

/// What to do with a target outside the reach or joint limits.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum IkMode {
    /// Return an error.
    #[default]
    Strict,
    /// Clamp to the nearest feasible value and flag the result.
    Clamp,
}

/// Errors of the leg inverse kinematics.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum IkError {
    /// The target pose has NaN or infinite entries.
    #[error("{foot} ankle target is not finite")]
    NonFinite {
        /// Which leg.
        foot: Foot,
    },
    /// The ankle is farther from (or closer to) the hip than the leg can stretch (or fold).
    #[error(
        "{foot} ankle target is {} m from the hip joint; the leg reaches {min:.5} m to {max:.5} m", Num(*.distance)
    )]
    Unreachable {
        /// Which leg.
        foot: Foot,
        /// Hip–ankle distance asked for, m.
        distance: f64,
        /// Shortest reach |l₁ − l₂|, m.
        min: f64,
        /// Longest reach l₁ + l₂, m.
        max: f64,
    },
    /// A joint angle of the solution violates its limits.
    #[error(
        "{joint} would have to be {} rad, outside its limits {lower:.4} … {upper:.4} rad", Num(*.value)
    )]
    JointLimit {
        /// The joint.
        joint: JointId,
        /// The angle required, rad.
        value: f64,
        /// Lower limit, rad.
        lower: f64,
        /// Upper limit, rad.
        upper: f64,
    },
}

/// The six angles of one leg (HipYawPitch, HipRoll, HipPitch, KneePitch, AnklePitch, AnkleRoll).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LegSolution {
    /// Joint angles, rad, hip to ankle.
    pub angles: [f64; 6],
    /// Whether reach or limits were clamped ([`IkMode::Clamp`] only).
    pub clamped: bool,
    /// Rotation about the sole normal by which the achieved foot differs from the target, rad
    /// (non-zero only when the HipYawPitch angle was imposed).
    pub yaw_error: f64,
}

/// Result of solving both legs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LegsSolution {
    /// Left leg.
    pub left: LegSolution,
    /// Right leg.
    pub right: LegSolution,
    /// HipYawPitch angle the non-priority foot would have needed minus the one used, rad.
    pub hip_yaw_pitch_conflict: f64,
}

impl LegsSolution {
    /// Writes both legs into `q` (RHipYawPitch = LHipYawPitch).
    pub fn write(&self, q: &mut Joints) {
        for (j, a) in JointId::LEFT_LEG.iter().zip(self.left.angles) {
            q[*j] = a;
        }
        for (j, a) in JointId::RIGHT_LEG.iter().zip(self.right.angles) {
            q[*j] = a;
        }
    }

    /// Whether either leg was clamped.
    #[must_use]
    pub fn clamped(&self) -> bool {
        self.left.clamped || self.right.clamped
    }
}

/// Rotation about x by `a`, rad.
fn rot_x(a: f64) -> Rotation3<f64> {
    let (s, c) = crate::math::sin_cos(a);
    Rotation3::from_matrix_unchecked(Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c))
}

/// Rotation about y by `a`, rad.
fn rot_y(a: f64) -> Rotation3<f64> {
    let (s, c) = crate::math::sin_cos(a);
    Rotation3::from_matrix_unchecked(Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c))
}

/// Wraps an angle to (−π, π].
fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    // The callers pass differences of two atan2 values, within (−2π, 2π): one add at most,
    // without the library call of `rem_euclid` (fmod).
    if a > PI && a <= 3.0 * PI {
        return a - TAU;
    }
    if a <= -PI && a > -3.0 * PI {
        return a + TAU;
    }
    if a.abs() <= PI {
        return a;
    }
    let w = a.rem_euclid(TAU);
    if w > PI { w - TAU } else { w }
}

/// Hip joint position and ±1 side factor of `foot` in the torso frame.
fn hip(model: &RobotModel, foot: Foot) -> Vector3<f64> {
    Vector3::new(
        0.0,
        foot.lateral_sign() * model.hip_offset_y,
        -model.hip_offset_z,
    )
}

/// The knee angle θ₃ ≥ 0 for hip–ankle distance `d`.
fn knee(model: &RobotModel, foot: Foot, d: f64, mode: IkMode) -> Result<(f64, bool), IkError> {
    let (l1, l2) = (model.thigh_length, model.tibia_length);
    let (min, max) = ((l1 - l2).abs(), l1 + l2);
    let c = (d * d - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
    let tol = 1e-12;
    if (-1.0 - tol..=1.0 + tol).contains(&c) {
        return Ok((crate::math::acos(c.clamp(-1.0, 1.0)), false));
    }
    match mode {
        IkMode::Strict => Err(IkError::Unreachable {
            foot,
            distance: d,
            min,
            max,
        }),
        IkMode::Clamp => Ok((crate::math::acos(c.clamp(-1.0, 1.0)), true)),
    }
}

/// Checks or clamps the six angles against the joint limits.
fn limit(
    model: &RobotModel,
    foot: Foot,
    angles: &mut [f64; 6],
    mode: IkMode,
) -> Result<bool, IkError> {
    let mut clamped = false;
    let tol = 1e-9;
    for (a, id) in angles.iter_mut().zip(JointId::leg(foot)) {
        let j = model.joint(id);
        if *a < j.lower - tol || *a > j.upper + tol {
            match mode {
                IkMode::Strict => {
                    return Err(IkError::JointLimit {
                        joint: id,
                        value: *a,
                        lower: j.lower,
                        upper: j.upper,
                    });
                }
                IkMode::Clamp => {
                    *a = a.clamp(j.lower, j.upper);
                    clamped = true;
                }
            }
        }
    }
    Ok(clamped)
}

fn check_finite(foot: Foot, target: &Pose) -> Result<(), IkError> {
    let finite = target.translation.vector.iter().all(|v| v.is_finite())
        && target.rotation.matrix().iter().all(|v| v.is_finite());
    if finite {
        Ok(())
    } else {
        Err(IkError::NonFinite { foot })
    }
}

/// Exact inverse kinematics of one leg for the ankle (AnkleRoll link) pose `torso_from_ankle`.
///
/// # Errors
/// [`IkError::NonFinite`]; in [`IkMode::Strict`] also [`IkError::Unreachable`] and
/// [`IkError::JointLimit`].
pub fn leg_ik(
    model: &RobotModel,
    foot: Foot,
    torso_from_ankle: &Pose,
    mode: IkMode,
) -> Result<LegSolution, IkError> {
    check_finite(foot, torso_from_ankle)?;
    let (l1, l2) = (model.thigh_length, model.tibia_length);
    let r = torso_from_ankle.rotation;
    let p_h = torso_from_ankle.translation.vector - hip(model, foot);
    let d = p_h.norm();
    let (t3, mut clamped) = knee(model, foot, d, mode)?;
    // Ankle angles from the hip position seen from the foot.
    let v = r.inverse() * p_h;
    // Of the two branches (θ₅, u_z) and (θ₅ + π, −u_z) take the one with |θ₅| < π/2 (the
    // AnkleRoll range is within ±45°): cos θ₅ = v_z/u_z > 0, so u_z has the sign of v_z.
    let sz = if v.z < 0.0 { -1.0 } else { 1.0 };
    let t5 = crate::math::atan2(sz * v.y, sz * v.z);
    let (ux, uz) = (v.x, sz * crate::math::hypot(v.y, v.z));
    let (st3, ct3) = crate::math::sin_cos(t3);
    let (wx, wz) = (l1 * st3, -l2 - l1 * ct3);
    let t4 = wrap(crate::math::atan2(wx, wz) - crate::math::atan2(ux, uz));
    // Hip angles: N = Cᵀ R Rₓ(−θ₅) R_y(−θ₃ − θ₄) = R_z(a) Rₓ(b) R_y(c).
    let side = foot.lateral_sign(); // left +1: C = Rₓ(π/4), a = −θ₀, b = θ₁ − π/4
    // Cᵀ = Rₓ(−side·π/4), written out (cos = 1/√2, sin = −side/√2).
    let (cs, sn) = (FRAC_1_SQRT_2, -side * FRAC_1_SQRT_2);
    let c_t =
        Rotation3::from_matrix_unchecked(Matrix3::new(1.0, 0.0, 0.0, 0.0, cs, -sn, 0.0, sn, cs));
    let n = (c_t * r * rot_x(-t5) * rot_y(-(t3 + t4))).into_inner();
    let b = crate::math::asin(n[(2, 1)].clamp(-1.0, 1.0));
    let c = crate::math::atan2(-n[(2, 0)], n[(2, 2)]);
    let a = crate::math::atan2(-n[(0, 1)], n[(1, 1)]);
    let t0 = -side * a;
    let t1 = b + side * FRAC_PI_4;
    let mut angles = [t0, t1, c, t3, t4, t5];
    clamped |= limit(model, foot, &mut angles, mode)?;
    Ok(LegSolution {
        angles,
        clamped,
        yaw_error: 0.0,
    })
}

/// Inverse kinematics of one leg with the HipYawPitch angle `hyp` imposed: ankle position and sole
/// normal exact, the remaining yaw about the sole normal reported as `yaw_error`.
///
/// # Errors
/// As [`leg_ik`].
pub fn leg_ik_with_hip_yaw_pitch(
    model: &RobotModel,
    foot: Foot,
    torso_from_ankle: &Pose,
    hyp: f64,
    mode: IkMode,
) -> Result<LegSolution, IkError> {
    let (mut angles, mut clamped, yaw_error) =
        solve_with_hip_yaw_pitch(model, foot, torso_from_ankle, hyp, mode)?;
    clamped |= limit(model, foot, &mut angles, mode)?;
    Ok(LegSolution {
        angles,
        clamped,
        yaw_error,
    })
}

/// The angles of [`leg_ik_with_hip_yaw_pitch`] without applying the joint limits (reach is still
/// clamped); for reporting how far a target lies beyond the limits. Non-finite or unreachable
/// targets give the clamped-reach solution's angles.
#[must_use]
pub fn leg_ik_with_hip_yaw_pitch_unlimited(
    model: &RobotModel,
    foot: Foot,
    torso_from_ankle: &Pose,
    hyp: f64,
) -> [f64; 6] {
    solve_with_hip_yaw_pitch(model, foot, torso_from_ankle, hyp, IkMode::Clamp)
        .map_or([f64::NAN; 6], |(a, _, _)| a)
}

/// The geometric solution with HipYawPitch imposed: (angles, reach clamped, yaw error).
fn solve_with_hip_yaw_pitch(
    model: &RobotModel,
    foot: Foot,
    torso_from_ankle: &Pose,
    hyp: f64,
    mode: IkMode,
) -> Result<([f64; 6], bool, f64), IkError> {
    check_finite(foot, torso_from_ankle)?;
    let (l1, l2) = (model.thigh_length, model.tibia_length);
    let axis = model.joint(JointId::leg(foot)[0]).axis;
    let r_hyp_t = axis_rotation(&axis, hyp).inverse();
    let p = r_hyp_t * (torso_from_ankle.translation.vector - hip(model, foot));
    let r = r_hyp_t * torso_from_ankle.rotation;
    let (t3, clamped) = knee(model, foot, p.norm(), mode)?;
    // p = Rₓ(θ₁) R_y(θ₂) k, k = (−l₂ sin θ₃, 0, −l₁ − l₂ cos θ₃); the branch with cos θ₁ > 0
    // (HipRoll is within ±46°), so m_z = Rₓ(−θ₁)p · ẑ has the sign of p_z.
    let sz = if p.z < 0.0 { -1.0 } else { 1.0 };
    let t1 = crate::math::atan2(-sz * p.y, sz * p.z);
    let (mx, mz) = (p.x, sz * crate::math::hypot(p.y, p.z));
    let (st3, ct3) = crate::math::sin_cos(t3);
    let (kx, kz) = (-l2 * st3, -l1 - l2 * ct3);
    let t2 = wrap(crate::math::atan2(mx, mz) - crate::math::atan2(kx, kz));
    // Q = (Rₓ(θ₁) R_y(θ₂ + θ₃))ᵀ R = R_y(θ₄) Rₓ(θ₅) R_z(e).
    let q: Matrix3<f64> = ((rot_x(t1) * rot_y(t2 + t3)).inverse() * r).into_inner();
    let t4 = crate::math::atan2(q[(0, 2)], q[(2, 2)]);
    let t5 = crate::math::asin((-q[(1, 2)]).clamp(-1.0, 1.0));
    let yaw_error = crate::math::atan2(q[(1, 0)], q[(1, 1)]);
    Ok(([hyp, t1, t2, t3, t4, t5], clamped, yaw_error))
}

/// Both legs for the ankle poses `torso_from_left_ankle` and `torso_from_right_ankle`.
///
/// If both exact solutions agree on HipYawPitch (within 1e-9 rad) both are exact; otherwise the
/// `priority` foot keeps its exact solution and the other is solved with its HipYawPitch angle
/// ([`leg_ik_with_hip_yaw_pitch`]). Aldebaran's own rule is "LHipYawPitch always takes the
/// priority"; for kicks the support foot should have it.
///
/// # Errors
/// As [`leg_ik`], for either leg.
pub fn legs_ik(
    model: &RobotModel,
    torso_from_left_ankle: &Pose,
    torso_from_right_ankle: &Pose,
    priority: Foot,
    mode: IkMode,
) -> Result<LegsSolution, IkError> {
    let (first, other, first_target, other_target) = match priority {
        Foot::Left => (
            Foot::Left,
            Foot::Right,
            torso_from_left_ankle,
            torso_from_right_ankle,
        ),
        Foot::Right => (
            Foot::Right,
            Foot::Left,
            torso_from_right_ankle,
            torso_from_left_ankle,
        ),
    };
    let a = leg_ik(model, first, first_target, mode)?;
    let free = leg_ik(model, other, other_target, mode)?;
    let conflict = free.angles[0] - a.angles[0];
    let b = if conflict.abs() <= 1e-9 {
        LegSolution {
            angles: {
                let mut x = free.angles;
                x[0] = a.angles[0];
                x
            },
            ..free
        }
    } else {
        leg_ik_with_hip_yaw_pitch(model, other, other_target, a.angles[0], mode)?
    };
    let (left, right) = match priority {
        Foot::Left => (a, b),
        Foot::Right => (b, a),
    };
    Ok(LegsSolution {
        left,
        right,
        hip_yaw_pitch_conflict: conflict,
    })
}

/// The ankle pose for a sole pose (the ankle is `foot_height` above the sole, same orientation).
#[must_use]
pub fn ankle_from_sole(model: &RobotModel, torso_from_sole: &Pose) -> Pose {
    torso_from_sole * Translation3::new(0.0, 0.0, model.foot_height)
}

/// Both legs for a torso pose relative to the support sole and a kick-sole pose in the same
/// support-foot frame (both feet given as sole frames). The support foot has priority.
///
/// # Errors
/// As [`legs_ik`].
pub fn stance_ik(
    model: &RobotModel,
    support: Foot,
    support_from_torso: &Pose,
    support_from_kick_sole: &Pose,
    mode: IkMode,
) -> Result<LegsSolution, IkError> {
    let torso_from_support = support_from_torso.inverse();
    let support_ankle = ankle_from_sole(model, &torso_from_support);
    let kick_ankle = ankle_from_sole(model, &(torso_from_support * support_from_kick_sole));
    let (left, right) = match support {
        Foot::Left => (support_ankle, kick_ankle),
        Foot::Right => (kick_ankle, support_ankle),
    };
    legs_ik(model, &left, &right, support, mode)
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    clippy::needless_range_loop,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss
)]
mod tests;
