//! Whether the kick leg can follow the planned foot path within its joint limits, checked before
//! the kick starts, and how fast and how hard its joints must work for it.

use super::foot_path::{FootRaise, kick_sole_target, lowering_times};
use super::{EngineError, KickParams, Phase};
use crate::Foot;
use crate::robot::ik::{IkError, IkMode, ankle_from_sole, leg_ik_with_hip_yaw_pitch};
use crate::robot::joint::{JointId, Joints};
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

/// An ankle joint of the kick leg held at its limit while the foot is in the air: the sole tilts
/// by up to `excess` there instead of staying flat.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct AnkleHeld {
    pub(super) joint: JointId,
    /// How far beyond its limit the flat sole would need the joint, rad.
    pub(super) excess: f64,
    /// Where, time since the kick foot started moving, s.
    pub(super) time: f64,
}

/// The fastest kick-leg joint along the planned path, relative to its velocity limit.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PeakJointSpeed {
    /// The joint.
    pub joint: JointId,
    /// Its largest speed over its velocity limit (1: at the limit).
    pub ratio: f64,
    /// Where, time since the kick foot started moving, s.
    pub time: f64,
}

/// The joint whose motor works hardest along the planned path, relative to its effort limit.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PeakJointTorque {
    /// The joint (LHipYawPitch for the HipYawPitch motor of both legs).
    pub joint: JointId,
    /// Its motor torque τ, N·m (signed, about the joint axis).
    pub torque: f64,
    /// |τ| over the joint's effort limit (1: at the limit).
    pub ratio: f64,
    /// Where, time since the kick foot started moving, s.
    pub time: f64,
}

/// What the check of the kick leg found, besides a refusal.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct LegCheck {
    /// The airborne ankle held furthest beyond its limit, if any.
    pub(super) held: Option<AnkleHeld>,
    /// The fastest joint of the kick leg (with the torso held in the lean).
    pub(super) peak_speed: PeakJointSpeed,
    /// The same outside the ball contact (Δ₂, whose speed the request sets), which a longer
    /// duration T slows ([`KickParams::stretch_joint_speed_ratio`]).
    pub(super) peak_speed_outside_contact: PeakJointSpeed,
    /// The same in the ball contact (cycles with an end in Δ₂), which only a lower speed at the
    /// ball slows ([`KickParams::contact_joint_speed_ratio`]).
    pub(super) peak_speed_in_contact: PeakJointSpeed,
    /// The commanded kick-leg angles of every cycle (time since the kick foot started moving,
    /// angles, kick foot in the air), for [`peak_torque`].
    pub(super) path: Vec<(f64, [f64; 6], bool)>,
}

/// Checks that the kick leg can follow the whole foot path (spline and lowering, sampled every
/// cycle) within its joint limits, with the torso where the lean over the support foot puts it and
/// the support leg's HipYawPitch angle. Returns the largest tolerated excess of an airborne ankle
/// joint ([`KickParams::airborne_sole_tilt`]), if any.
pub(super) fn check_kick_leg(
    model: &RobotModel,
    lean: &Stance,
    support: Foot,
    plan: &KickPlan,
    raise: &FootRaise,
    params: &KickParams,
) -> Result<LegCheck, EngineError> {
    let dt = params.cycle_time;
    let mut held: Option<AnkleHeld> = None;
    let leg = JointId::leg(support.other());
    let mut previous: Option<[f64; 6]> = None;
    let mut peak = PeakJointSpeed {
        joint: leg[0],
        ratio: 0.0,
        time: 0.0,
    };
    let mut peak_outside_contact = peak;
    let mut peak_in_contact = peak;
    let kick = support.other();
    let torso_from_support = lean.support_from_torso(support).inverse();
    let hyp = lean.q[JointId::leg(support)[0]];
    // The whole commanded path: the highest unloading lift, the spline, the lowering and the
    // touchdown down to its deepest press.
    let (lower, approach, press) = lowering_times(params);
    let total = plan.duration() + lower + approach + press;
    let unload = params.handover.unload_max_height;
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let n = (total / dt).ceil() as usize;
    let mut path = Vec::with_capacity(n + 2);
    for k in 0..=n + 1 {
        #[allow(clippy::cast_precision_loss)]
        let s = k.checked_sub(1).map(|k| (k as f64 * dt).min(total));
        let p = kick_sole_target(plan, params, raise, s, unload);
        let s = s.unwrap_or(0.0);
        let sole = Pose::from_parts(Translation3::from(p), Rotation3::identity());
        let target = ankle_from_sole(model, &(torso_from_support * sole));
        // The speed of this cycle is that of the command's step from the previous cycle: it
        // belongs to the contact if either end lies in it (the step that leaves the contact
        // carries its speed; judging it by its end alone made ρ jump with the cycle phase — a
        // T 0.9 s kick 1 % longer moved 1.08 × to 0.99 ×).
        let in_contact = phase_at(plan, s) == Phase::BallContact
            || phase_at(plan, (s - dt).max(0.0)) == Phase::BallContact;
        let phase = phase_at(plan, s).name();
        let airborne = p.z > 0.01;
        let is_ankle = |joint: JointId| {
            matches!(
                joint,
                JointId::LAnklePitch
                    | JointId::LAnkleRoll
                    | JointId::RAnklePitch
                    | JointId::RAnkleRoll
            )
        };
        let tolerance_of = |joint: JointId| {
            if airborne && is_ankle(joint) {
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
                    let excess = (j.lower - v).max(v - j.upper);
                    if excess > 0.0 && is_ankle(*id) && held.is_none_or(|h| excess > h.excess) {
                        held = Some(AnkleHeld {
                            joint: *id,
                            excess,
                            time: s,
                        });
                    }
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
        // The commanded angles (held at the limits) and their speed since the last cycle; from
        // the first spline cycle on (the unloading lift before it is slow and short).
        let mut angles =
            crate::robot::ik::leg_ik_with_hip_yaw_pitch_unlimited(model, kick, &target, hyp);
        for (a, id) in angles.iter_mut().zip(leg) {
            let j = model.joint(id);
            *a = a.clamp(j.lower, j.upper);
        }
        if k >= 2
            && let Some(prev) = previous
        {
            for (i, id) in leg.iter().enumerate() {
                let ratio = (angles[i] - prev[i]).abs() / dt / model.joint(*id).velocity_limit;
                let here = PeakJointSpeed {
                    joint: *id,
                    ratio,
                    time: s,
                };
                if ratio > peak.ratio {
                    peak = here;
                }
                if !in_contact && ratio > peak_outside_contact.ratio {
                    peak_outside_contact = here;
                }
                if in_contact && ratio > peak_in_contact.ratio {
                    peak_in_contact = here;
                }
            }
        }
        previous = Some(angles);
        path.push((s, angles, p.z > 0.0));
    }
    if let Some(limit) = params.max_joint_speed_ratio
        && peak.ratio > limit
    {
        return Err(EngineError::KickLegTooFast {
            time: peak.time,
            phase: phase_at(plan, peak.time).name(),
            joint: peak.joint,
            ratio: peak.ratio,
            limit,
        });
    }
    Ok(LegCheck {
        held,
        peak_speed: peak,
        peak_speed_outside_contact: peak_outside_contact,
        peak_speed_in_contact: peak_in_contact,
        path,
    })
}

/// The hardest-working motor along the commanded path of `check` while the kick foot is in the
/// air, refused beyond [`KickParams::max_torque_ratio`]: the whole robot in the lean over the
/// support foot with the kick leg at the commanded angles q(t), q̇ and q̈ by central differences
/// over three consecutive cycles, q̇ₖ = (qₖ₊₁ − qₖ₋₁)/2ΔT, q̈ₖ = (qₖ₊₁ − 2qₖ + qₖ₋₁)/ΔT², and
/// the torques by inverse dynamics on the support foot ([`crate::dynamics::joint_torques`], the
/// HipYawPitch motor's by [`crate::dynamics::shared_hip_yaw_pitch`]). The balancer's torso
/// motion is not in it (it is not planned yet); on the ground the kick foot would carry part of
/// the weight, so only airborne cycles count.
pub(super) fn peak_torque(
    model: &RobotModel,
    lean: &Stance,
    support: Foot,
    plan: &KickPlan,
    check: &LegCheck,
    params: &KickParams,
) -> Result<PeakJointTorque, EngineError> {
    let leg = JointId::leg(support.other());
    let dt = params.cycle_time;
    let whole_body = |angles: &[f64; 6]| {
        let mut q = lean.q;
        for (a, id) in angles.iter().zip(leg) {
            q[id] = *a;
        }
        q
    };
    let mut ws = crate::dynamics::ZmpWorkspace::new(model);
    let mut tau = Joints::ZERO;
    let mut peak = PeakJointTorque {
        joint: JointId::LHipYawPitch,
        torque: 0.0,
        ratio: 0.0,
        time: 0.0,
    };
    for w in check.path.windows(3) {
        let [(_, before, _), (time, now, airborne), (_, after, _)] = w else {
            continue;
        };
        if !airborne {
            continue;
        }
        let (a, b, c) = (whole_body(before), whole_body(now), whole_body(after));
        let mut state = crate::dynamics::JointState::at_rest(b);
        for i in 0..crate::robot::joint::JOINT_COUNT {
            state.qd.0[i] = (c.0[i] - a.0[i]) / (2.0 * dt);
            state.qdd.0[i] = (c.0[i] - 2.0 * b.0[i] + a.0[i]) / (dt * dt);
        }
        crate::dynamics::joint_torques(model, &mut ws, support, &state, &mut tau)?;
        crate::dynamics::shared_hip_yaw_pitch(&mut tau);
        for (id, t) in tau.iter() {
            let ratio = t.abs() / model.joint(id).effort;
            if ratio > peak.ratio {
                peak = PeakJointTorque {
                    joint: id,
                    torque: t,
                    ratio,
                    time: *time,
                };
            }
        }
    }
    if let Some(limit) = params.max_torque_ratio
        && peak.ratio > limit
    {
        return Err(EngineError::KickTooStrong {
            time: peak.time,
            phase: phase_at(plan, peak.time).name(),
            joint: peak.joint,
            torque: peak.torque,
            ratio: peak.ratio,
            limit,
        });
    }
    Ok(peak)
}
