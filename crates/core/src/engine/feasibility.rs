//! Whether the kick leg can follow the planned foot path within its joint limits, checked before
//! the kick starts.

use super::{EngineError, KickParams, Phase, smoothstep};
use crate::Foot;
use crate::robot::ik::{IkError, IkMode, ankle_from_sole, leg_ik_with_hip_yaw_pitch};
use crate::robot::joint::JointId;
use crate::robot::kinematics::Pose;
use crate::robot::model::RobotModel;
use crate::robot::posture::Stance;
use crate::trajectory::KickPlan;
use nalgebra::{Rotation3, Translation3};

/// The phase in which the kick clock `s` lies, for messages.
pub(super) fn phase_at(plan: &KickPlan, s: f64) -> Phase {
    let u = plan.spline.breakpoints();
    match u.iter().skip(1).position(|b| s < *b) {
        Some(i) => Phase::ALL[1 + i],
        None => Phase::LowerFoot,
    }
}

/// Checks that the kick leg can follow the whole foot path (spline and lowering, sampled every
/// cycle) within its joint limits, with the torso where the lean over the support foot puts it and
/// the support leg's HipYawPitch angle.
pub(super) fn check_kick_leg(
    model: &RobotModel,
    lean: &Stance,
    support: Foot,
    plan: &KickPlan,
    params: &KickParams,
) -> Result<(), EngineError> {
    let (lower_duration, dt) = (params.lower_duration, params.cycle_time);
    let kick = support.other();
    let torso_from_support = lean.support_from_torso(support).inverse();
    let hyp = lean.q[JointId::leg(support)[0]];
    let (start, end) = (plan.reference_points[0], plan.reference_points[5]);
    let total = plan.duration() + lower_duration;
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let n = (total / dt).ceil() as usize;
    for k in 0..=n {
        #[allow(clippy::cast_precision_loss)]
        let s = (k as f64 * dt).min(total);
        let p = if s <= plan.duration() {
            plan.evaluate(s).position
        } else {
            end + (start - end) * smoothstep((s - plan.duration()) / lower_duration)
        };
        let sole = Pose::from_parts(Translation3::from(p), Rotation3::identity());
        let target = ankle_from_sole(model, &(torso_from_support * sole));
        let phase = phase_at(plan, s).name();
        let airborne = p.z > 0.01;
        let tolerance_of = |joint: JointId| {
            let ankle = matches!(
                joint,
                JointId::LAnklePitch
                    | JointId::LAnkleRoll
                    | JointId::RAnklePitch
                    | JointId::RAnkleRoll
            );
            if airborne && ankle {
                params.airborne_sole_tilt
            } else {
                params.joint_limit_tolerance
            }
        };
        match leg_ik_with_hip_yaw_pitch(model, kick, &target, hyp, IkMode::Strict) {
            Ok(_) => {}
            Err(IkError::JointLimit {
                joint,
                value,
                lower,
                upper,
            }) if value < lower - tolerance_of(joint) || value > upper + tolerance_of(joint) => {
                return Err(EngineError::KickLegLimit {
                    time: s,
                    phase,
                    joint,
                    angle_deg: value.to_degrees(),
                    lower_deg: lower.to_degrees(),
                    upper_deg: upper.to_degrees(),
                });
            }
            Err(IkError::JointLimit { .. }) => {
                // The first violation is within its tolerance: check every joint of the clamped
                // solution against its own tolerance.
                let clamped_free = crate::robot::ik::leg_ik_with_hip_yaw_pitch_unlimited(
                    model, kick, &target, hyp,
                );
                for (k, id) in JointId::leg(kick).iter().enumerate() {
                    let j = model.joint(*id);
                    let v = clamped_free[k];
                    let tol = tolerance_of(*id);
                    if v < j.lower - tol || v > j.upper + tol {
                        return Err(EngineError::KickLegLimit {
                            time: s,
                            phase,
                            joint: *id,
                            angle_deg: v.to_degrees(),
                            lower_deg: j.lower.to_degrees(),
                            upper_deg: j.upper.to_degrees(),
                        });
                    }
                }
            }
            Err(reason) => {
                return Err(EngineError::KickLegReach {
                    time: s,
                    phase,
                    reason,
                });
            }
        }
    }
    Ok(())
}
