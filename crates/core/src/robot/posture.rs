//! Stand postures: the start of every kick, and the same stance leaning over one foot.
//!
//! **Stand.** Both soles flat on the ground, each ankle vertically below its hip joint (feet
//! 2·HipOffsetY apart), the torso pitched by θ_t, arms and head in a fixed posture. The only free
//! quantity, the hip height h, is chosen so that the whole-body COM is `com_height` above the
//! ground: c_z(h) is monotonic in h, and the root of c_z(h) − c_z* is bracketed between a deep
//! crouch and the stretched leg and found by the Illinois method to 1e-12 m.
//!
//! **Lean.** The stance with the torso translated horizontally (height and orientation kept, both
//! soles fixed) until the COM's ground projection reaches a target in the support-foot frame, by
//! Newton's method with a finite-difference Jacobian of the 2-D COM position.

use super::ik::{IkError, IkMode, legs_ik};
use super::joint::{JointId, Joints};
use super::kinematics::{KinematicsData, Pose, forward_kinematics};
use super::model::RobotModel;
use crate::Foot;
use crate::display::Num;
use nalgebra::{Matrix2, Rotation3, Translation3, Vector2, Vector3};
use serde::{Deserialize, Serialize};

/// Errors of the posture generators.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PostureError {
    /// A parameter is NaN or infinite or out of range.
    #[error("invalid stand parameter stand.{name} = {}: {expected}", Num(*.value))]
    Invalid {
        /// Parameter.
        name: &'static str,
        /// Value given.
        value: f64,
        /// What would be valid.
        expected: String,
    },
    /// A head or arm angle of the stand posture lies outside its joint's limits.
    #[error(
        "invalid stand parameter stand.upper_body.{joint} = {} rad: outside the joint's limits \
         {lower:.3} … {upper:.3} rad", Num(*.value)
    )]
    UpperBodyLimit {
        /// The joint.
        joint: JointId,
        /// Angle given, rad.
        value: f64,
        /// Lower limit, rad.
        lower: f64,
        /// Upper limit, rad.
        upper: f64,
    },
    /// The legs cannot realise the stance.
    #[error("the stance is not reachable: {0}")]
    Ik(#[from] IkError),
    /// The lean iteration did not converge (the COM target lies too far out).
    #[error(
        "cannot move the COM to ({}, {}) m over the {support} foot: closest reached is {} m away", Num(*.x), Num(*.y), Num(*.error)
    )]
    LeanFailed {
        /// Target x, m.
        x: f64,
        /// Target y, m.
        y: f64,
        /// Support foot.
        support: Foot,
        /// Remaining distance, m.
        error: f64,
    },
}

/// Default COM target of the lean over the support foot, in the support sole frame, m: 17.5 mm in
/// front of the ankle and 8 mm towards the other foot. Forward, the middle of the sole's x range
/// (−50.7 … 99.4 mm) is 24.4 mm, but a kick disturbs the centre of pressure asymmetrically: on the
/// physics plant it reached the toe edge as the kick foot stopped at the end of its swing-out
/// (0.2–3.5 mm left) while the heel kept 24–55 mm during the strike-out, so the target sits 7.5 mm
/// further back — as far as the default kick stays within the leg's reach at its requested speed
/// (at 15 mm the kick hip is so far back that the default kick's speed is lowered to 0.80 m/s). The original engine aimed 3 mm *outwards*; with a translated upright torso and both
/// soles down, the NAO's HipRoll limit (−21.74°) stops the lean at about 3 mm inwards for a COM
/// height of 0.245 m (3 mm outwards at 0.26 m), so the target keeps a margin to that bound (and is
/// 31 mm from the inner sole edge).
#[must_use]
pub fn lean_target(support: Foot) -> Vector2<f64> {
    Vector2::new(0.0175, -0.008 * support.lateral_sign())
}

/// Parameters of the stand posture.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StandParams {
    /// Height of the whole-body COM above the ground, m. Default 0.26: knees bent about 57° (the
    /// original engine's 245 mm bends them 78°, which folds the swinging leg against its ankle
    /// limit during the strike-out and leaves less room to lean over the support foot).
    pub com_height: f64,
    /// Torso pitch, rad (positive leans forward). Default 0.
    pub torso_pitch: f64,
    /// Angles of the head and arm joints (leg entries are ignored). Default: head straight, arms
    /// hanging down close to the body.
    pub upper_body: Joints,
}

impl Default for StandParams {
    fn default() -> Self {
        Self {
            com_height: 0.26,
            torso_pitch: 0.0,
            upper_body: default_upper_body(),
        }
    }
}

/// Head straight, arms down along the body, elbows slightly bent, palms facing the thighs.
#[must_use]
pub fn default_upper_body() -> Joints {
    let mut q = Joints::ZERO;
    q[JointId::LShoulderPitch] = 90f64.to_radians();
    q[JointId::LShoulderRoll] = 8f64.to_radians();
    q[JointId::LElbowYaw] = -90f64.to_radians();
    q[JointId::LElbowRoll] = -10f64.to_radians();
    let m = q.mirrored();
    for j in [
        JointId::RShoulderPitch,
        JointId::RShoulderRoll,
        JointId::RElbowYaw,
        JointId::RElbowRoll,
        JointId::RWristYaw,
    ] {
        q[j] = m[j];
    }
    q
}

/// A whole-body posture with both soles on the ground.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Stance {
    /// All joint angles (RHipYawPitch = LHipYawPitch).
    pub q: Joints,
    /// Torso pose in the frame of the ground midway between the sole origins (x forward, y left).
    pub feet_from_torso: Pose,
    /// Left sole origin in that frame, m.
    pub left_sole: Vector3<f64>,
    /// Right sole origin in that frame, m.
    pub right_sole: Vector3<f64>,
    /// Whole-body COM in that frame, m.
    pub com: Vector3<f64>,
}

impl Stance {
    /// Pose of the torso in the sole frame of `foot`.
    #[must_use]
    pub fn support_from_torso(&self, foot: Foot) -> Pose {
        Translation3::from(-self.sole(foot)) * self.feet_from_torso
    }

    /// Sole origin of `other` in the sole frame of `foot`, m.
    #[must_use]
    pub fn sole_in(&self, foot: Foot, other: Foot) -> Vector3<f64> {
        self.sole(other) - self.sole(foot)
    }

    /// The COM in the sole frame of `foot`, m.
    #[must_use]
    pub fn com_in(&self, foot: Foot) -> Vector3<f64> {
        self.com - self.sole(foot)
    }

    /// The sole origin of `foot` in the frame midway between the soles, m.
    #[must_use]
    pub fn sole(&self, foot: Foot) -> Vector3<f64> {
        match foot {
            Foot::Left => self.left_sole,
            Foot::Right => self.right_sole,
        }
    }

    /// The hip joint of `leg` in the sole frame of `foot`, m.
    #[must_use]
    pub fn hip_in(&self, model: &RobotModel, foot: Foot, leg: Foot) -> Vector3<f64> {
        let hip = Vector3::new(
            0.0,
            leg.lateral_sign() * model.hip_offset_y,
            -model.hip_offset_z,
        );
        (self.support_from_torso(foot) * nalgebra::Point3::from(hip)).coords
    }
}

/// Solves the legs for a torso pose `feet_from_torso` over soles at `left`/`right` (ground frame,
/// soles flat) and returns the stance with its COM.
///
/// # Errors
/// [`PostureError::Ik`] if a leg cannot reach.
pub fn stance_from_torso(
    model: &RobotModel,
    upper_body: &Joints,
    feet_from_torso: &Pose,
    left: &Vector3<f64>,
    right: &Vector3<f64>,
    data: &mut KinematicsData,
) -> Result<Stance, PostureError> {
    let torso_from_feet = feet_from_torso.inverse();
    let ankle = |sole: &Vector3<f64>| {
        torso_from_feet * Translation3::from(sole + Vector3::new(0.0, 0.0, model.foot_height))
    };
    let sol = legs_ik(
        model,
        &ankle(left),
        &ankle(right),
        Foot::Left,
        IkMode::Strict,
    )?;
    let mut q = *upper_body;
    sol.write(&mut q);
    forward_kinematics(model, &q, data);
    let com = (feet_from_torso * nalgebra::Point3::from(data.com)).coords;
    Ok(Stance {
        q,
        feet_from_torso: *feet_from_torso,
        left_sole: *left,
        right_sole: *right,
        com,
    })
}

fn torso_pose(model: &RobotModel, hip_height: f64, pitch: f64, offset: Vector2<f64>) -> Pose {
    let r = crate::robot::kinematics::axis_rotation(&Vector3::y(), pitch);
    let hip_mid = Vector3::new(offset.x, offset.y, hip_height);
    let origin = hip_mid - r * Vector3::new(0.0, 0.0, -model.hip_offset_z);
    Pose::from_parts(Translation3::from(origin), r)
}

/// The stand posture for `params` (module documentation).
///
/// # Errors
/// [`PostureError::Invalid`] for a non-finite or unreachable COM height or torso pitch.
pub fn stand_posture(model: &RobotModel, params: &StandParams) -> Result<Stance, PostureError> {
    if !(params.torso_pitch.is_finite() && params.torso_pitch.abs() <= 0.6) {
        return Err(PostureError::Invalid {
            name: "torso_pitch",
            value: params.torso_pitch,
            expected: "a finite angle within ±0.6 rad".to_owned(),
        });
    }
    // Head and arms within their limits (the leg entries are ignored: the IK sets them).
    for joint in &model.joints {
        let value = params.upper_body[joint.id];
        if !(joint.id.is_leg() || value.is_finite() && value >= joint.lower && value <= joint.upper)
        {
            return Err(PostureError::UpperBodyLimit {
                joint: joint.id,
                value,
                lower: joint.lower,
                upper: joint.upper,
            });
        }
    }
    let mut data = KinematicsData::new();
    let y = model.hip_offset_y;
    let (left, right) = (Vector3::new(0.0, y, 0.0), Vector3::new(0.0, -y, 0.0));
    let at = |h: f64, data: &mut KinematicsData| {
        let pose = torso_pose(model, h, params.torso_pitch, Vector2::zeros());
        stance_from_torso(model, &params.upper_body, &pose, &left, &right, data)
    };
    // Bracket: from a deep crouch (knee ≈ 110°) to the stretched leg (minus 1 µm).
    let l = model.leg_length();
    let h_hi = model.foot_height + l - 1e-6;
    let h_lo = model.foot_height
        + (model.thigh_length.powi(2)
            + model.tibia_length.powi(2)
            + 2.0
                * model.thigh_length
                * model.tibia_length
                * crate::math::sin_cos(110f64.to_radians()).1)
            .sqrt();
    let target = params.com_height;
    let lo_stance = at(h_lo, &mut data)?;
    let hi_stance = at(h_hi, &mut data)?;
    let (f_lo, f_hi) = (lo_stance.com.z - target, hi_stance.com.z - target);
    if !(target.is_finite() && f_lo <= 0.0 && f_hi >= 0.0) {
        return Err(PostureError::Invalid {
            name: "com_height",
            value: target,
            expected: format!(
                "between {:.4} m (deep crouch) and {:.4} m (straight legs) for this torso pitch and upper body",
                lo_stance.com.z, hi_stance.com.z
            ),
        });
    }
    let (mut a, mut fa, mut b, mut fb) = (h_lo, f_lo, h_hi, f_hi);
    let mut best = if fa.abs() < fb.abs() {
        lo_stance
    } else {
        hi_stance
    };
    let mut side = 0i8;
    for _ in 0..100 {
        let mut m = a - fa * (b - a) / (fb - fa);
        if !(m > a && m < b) {
            m = 0.5 * (a + b);
        }
        let s = at(m, &mut data)?;
        let fm = s.com.z - target;
        best = s;
        if fm.abs() < 1e-12 || b - a < 1e-13 {
            break;
        }
        if fm < 0.0 {
            (a, fa) = (m, fm);
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            (b, fb) = (m, fm);
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    Ok(best)
}

/// The torso's roll over `support` by `roll` (rad, ≥ 0 rolls its top towards the support foot),
/// in the torso's own frame: Rₓ(−s·φ) with s = [`Foot::lateral_sign`] (+1 left): a rotation
/// about +x by −φ takes the torso's z axis to (0, sin φ, cos φ), towards +y, the left foot.
/// Rₓ(θ) = [[1, 0, 0], [0, cos θ, −sin θ], [0, sin θ, cos θ]] with sin and cos of
/// [`crate::math::sin_cos`], the same bits on every target (nalgebra's `from_axis_angle` calls
/// the platform's: with the roll on by default the browser's run of the default kick parted from
/// the native one).
#[must_use]
pub fn torso_roll_towards(support: Foot, roll: f64) -> Rotation3<f64> {
    let (s, c) = crate::math::sin_cos(-support.lateral_sign() * roll);
    Rotation3::from_matrix_unchecked(nalgebra::Matrix3::new(
        1.0, 0.0, 0.0, //
        0.0, c, -s, //
        0.0, s, c,
    ))
}

/// `rotation` (a torso orientation) rolled by `roll` (rad) towards `support` about its own x
/// axis: `rotation` · [`torso_roll_towards`]; `rotation` itself, bit for bit, when `roll` is 0.
#[must_use]
pub fn rolled_towards(rotation: &Rotation3<f64>, support: Foot, roll: f64) -> Rotation3<f64> {
    if roll.abs() > 0.0 {
        rotation * torso_roll_towards(support, roll)
    } else {
        *rotation
    }
}

/// The stance `stand` with the torso shifted horizontally so that the COM's ground projection is at
/// `com_target` in the sole frame of `support` (both soles stay where they are), and rolled by
/// `torso_roll` (rad) towards the support foot about its own x axis ([`torso_roll_towards`];
/// 0 keeps the stand's orientation).
///
/// # Errors
/// [`PostureError::LeanFailed`] if the target cannot be reached within 1e-9 m, or an IK error.
pub fn lean_posture(
    model: &RobotModel,
    stand: &Stance,
    support: Foot,
    com_target: &Vector2<f64>,
    torso_roll: f64,
) -> Result<Stance, PostureError> {
    let mut data = KinematicsData::new();
    let mut base = stand.feet_from_torso;
    base.rotation = rolled_towards(&base.rotation, support, torso_roll);
    let target = stand.sole(support).xy() + com_target;
    let at = |shift: Vector2<f64>, data: &mut KinematicsData| {
        let pose = Translation3::new(shift.x, shift.y, 0.0) * base;
        stance_from_torso(
            model,
            &stand.q,
            &pose,
            &stand.left_sole,
            &stand.right_sole,
            data,
        )
    };
    let com_xy = |s: &Stance| s.com.xy();
    // Jacobian of the COM projection w.r.t. the torso shift, central differences (h = 1 mm).
    let h = 1e-3;
    let mut j = Matrix2::zeros();
    for k in 0..2 {
        let mut e = Vector2::zeros();
        e[k] = h;
        let plus = com_xy(&at(e, &mut data)?);
        let minus = com_xy(&at(-e, &mut data)?);
        j.set_column(k, &((plus - minus) / (2.0 * h)));
    }
    let j_inv = j.try_inverse().ok_or(PostureError::LeanFailed {
        x: com_target.x,
        y: com_target.y,
        support,
        error: f64::INFINITY,
    })?;
    let mut shift = j_inv * (target - stand.com.xy());
    let mut stance = at(shift, &mut data)?;
    for _ in 0..50 {
        let err = target - com_xy(&stance);
        if err.norm() < 1e-10 {
            return Ok(stance);
        }
        shift += j_inv * err;
        stance = at(shift, &mut data)?;
    }
    let error = (target - com_xy(&stance)).norm();
    if error < 1e-9 {
        Ok(stance)
    } else {
        Err(PostureError::LeanFailed {
            x: com_target.x,
            y: com_target.y,
            support,
            error,
        })
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    clippy::needless_range_loop,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss
)]
mod tests {
    use super::*;

    #[test]
    fn stand_reaches_the_com_height_with_feet_under_the_hips() {
        let model = RobotModel::nao_v6();
        for (h, pitch) in [(0.245, 0.0), (0.26, 0.1), (0.23, -0.05)] {
            let p = StandParams {
                com_height: h,
                torso_pitch: pitch,
                ..StandParams::default()
            };
            let s = stand_posture(&model, &p).unwrap();
            assert!((s.com.z - h).abs() < 1e-10, "{}", s.com.z);
            assert!(s.q.is_coupled(0.0));
            assert!(model.within_limits(&s.q, 1e-12));
            // ankles below the hips
            for foot in [Foot::Left, Foot::Right] {
                let hip = s.hip_in(&model, foot, foot);
                assert!(hip.xy().norm() < 1e-9, "{foot}: {hip}");
            }
            // symmetric stance: the COM is between the feet
            assert!(s.com.y.abs() < 2e-3, "{}", s.com.y);
        }
    }

    #[test]
    fn unreachable_com_heights_are_refused() {
        let model = RobotModel::nao_v6();
        for h in [0.5, 0.05, f64::NAN] {
            let p = StandParams {
                com_height: h,
                ..StandParams::default()
            };
            let e = stand_posture(&model, &p).unwrap_err();
            assert!(
                matches!(
                    e,
                    PostureError::Invalid {
                        name: "com_height",
                        ..
                    }
                ),
                "{e}"
            );
            if h.is_finite() {
                assert!(e.to_string().contains("between"), "{e}");
            }
        }
    }

    #[test]
    fn lean_puts_the_com_over_the_target() {
        let model = RobotModel::nao_v6();
        let stand = stand_posture(&model, &StandParams::default()).unwrap();
        for support in [Foot::Left, Foot::Right] {
            let target = lean_target(support);
            let lean = lean_posture(&model, &stand, support, &target, 0.0).unwrap();
            let c = lean.com_in(support);
            assert!((c.xy() - target).norm() < 1e-9, "{c}");
            assert!((c.z - stand.com.z).abs() < 0.01);
        }
    }

    /// Rolled by φ, the lean still puts the COM over the target, its torso stands at
    /// R_stand · Rₓ(∓φ) over the support sole (top towards the support foot), and the kick-side
    /// hip rises, the more the further it is rolled.
    #[test]
    fn a_rolled_lean_puts_the_com_over_the_target_with_the_torso_rolled() {
        let model = RobotModel::nao_v6();
        let stand = stand_posture(&model, &StandParams::default()).unwrap();
        for support in [Foot::Left, Foot::Right] {
            let target = lean_target(support);
            let upright = lean_posture(&model, &stand, support, &target, 0.0).unwrap();
            let mut previous_rise = 0.0;
            for roll in [0.05, 0.12, 0.2] {
                let lean = lean_posture(&model, &stand, support, &target, roll).unwrap();
                let c = lean.com_in(support);
                assert!((c.xy() - target).norm() < 1e-9, "{c}");
                let want =
                    stand.support_from_torso(support).rotation * torso_roll_towards(support, roll);
                let got = lean.support_from_torso(support).rotation;
                assert!((want.inverse() * got).angle() < 1e-9);
                assert!((got * Vector3::z()).y * support.lateral_sign() > 0.9 * roll.sin());
                let kick = support.other();
                let rise =
                    lean.hip_in(&model, support, kick).z - upright.hip_in(&model, support, kick).z;
                assert!(rise > previous_rise, "{support} {roll}: {rise} m");
                previous_rise = rise;
            }
        }
    }
}
