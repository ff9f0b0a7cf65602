//! The arms: held, or swung in opposition against the vertical moment on the support foot; the
//! support-side arm raised sideways while the robot stands on one foot.

use super::{ArmMode, ArmParams, Phase};
use crate::Foot;
use crate::dynamics::{ZmpDerivatives, dof_index};
use crate::robot::joint::{JointId, Joints};
use crate::robot::model::RobotModel;
use std::f64::consts::PI;

/// The support-side ShoulderRoll and the sign of its outward turn: LShoulderRoll + (left arm
/// away from the body), RShoulderRoll −.
#[must_use]
pub(crate) const fn support_shoulder_roll(support: Foot) -> (JointId, f64) {
    match support {
        Foot::Left => (JointId::LShoulderRoll, 1.0),
        Foot::Right => (JointId::RShoulderRoll, -1.0),
    }
}

/// `q` with the support-side arm raised sideways by `fraction` ∈ [0, 1] of
/// [`ArmParams::support_roll`] (rad) from its angle in `q`.
#[must_use]
pub(crate) fn with_support_arm_raised(
    q: &Joints,
    support: Foot,
    params: &ArmParams,
    fraction: f64,
) -> Joints {
    let (joint, sign) = support_shoulder_roll(support);
    let mut raised = *q;
    raised[joint] += sign * params.support_roll * fraction;
    raised
}

/// Whether the stand's support-side ShoulderRoll (its angle in `stand`, e.g. the stand
/// parameters' upper body) raised by [`ArmParams::support_roll`] stays within the joint's range
/// on `model` (for either support foot): the raised angle, rad, if not.
pub(crate) fn support_roll_beyond_range(
    model: &RobotModel,
    stand: &Joints,
    params: &ArmParams,
) -> Option<f64> {
    [Foot::Left, Foot::Right].into_iter().find_map(|support| {
        let (joint, _) = support_shoulder_roll(support);
        let raised = with_support_arm_raised(stand, support, params, 1.0)[joint];
        let range = model.joint(joint);
        (raised < range.lower || raised > range.upper).then_some(raised)
    })
}

/// The support arm's raise: a half-cosine ramp of the fraction f ∈ [0, 1] of
/// [`ArmParams::support_roll`] towards 1 from the start of the weight shift until the shift
/// back, then towards 0, each over D = [`super::KickParams::shift_duration`]:
/// f(t) = f₀ + (f₁ − f₀)·(1 − cos(π·min(1, (t − t₀)/D)))/2 from the fraction f₀ at the ramp's
/// start t₀ (a ramp down starting before the ramp up ended starts where it was).
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct ArmRaise {
    /// The ramp's target f₁ (0 or 1).
    to: f64,
    /// The fraction at the ramp's start, f₀.
    from: f64,
    /// The ramp's start t₀, s (engine time).
    start: f64,
    /// The fraction now.
    pub(super) fraction: f64,
}

impl ArmRaise {
    /// Advances the raise to engine time `time` (s) in `phase` with ramp duration `duration` (s).
    pub(super) fn advance(&mut self, phase: Phase, time: f64, duration: f64) {
        let to = if matches!(phase, Phase::ShiftBack | Phase::Done) {
            0.0
        } else {
            1.0
        };
        #[allow(clippy::float_cmp, reason = "the target is exactly 0 or 1")]
        if to != self.to {
            self.to = to;
            self.from = self.fraction;
            self.start = time;
        }
        let u = ((time - self.start) / duration).clamp(0.0, 1.0);
        self.fraction =
            self.from + (self.to - self.from) * (1.0 - crate::math::sin_cos(PI * u).1) / 2.0;
    }
}

/// Arm swing state (LShoulderPitch +a, RShoulderPitch −a).
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct ArmState {
    pub(super) angle: f64,
    pub(super) rate: f64,
    pub(super) acceleration: f64,
}

/// The arm swing (hold, or counter-rotation against the vertical moment during the kick):
/// ä* = −gain·n_z/(∂n_z/∂ä) during the spline phases, a critically damped return to the stand
/// posture otherwise; ä follows ä* by exponential smoothing and is integrated twice. The
/// support-side ShoulderRoll is the stand's raised by `raise` (the fraction of
/// [`ArmParams::support_roll`], [`ArmRaise`]).
#[allow(clippy::too_many_arguments)]
pub(super) fn move_arms(
    a: &mut ArmState,
    p: &ArmParams,
    dt: f64,
    stand: &Joints,
    derivatives: &ZmpDerivatives,
    q: &mut Joints,
    phase: Phase,
    vertical_moment: f64,
    support: Foot,
    raise: f64,
) {
    let (roll, sign) = support_shoulder_roll(support);
    q[roll] = stand[roll] + sign * p.support_roll * raise;
    if p.mode == ArmMode::Hold {
        for j in [JointId::LShoulderPitch, JointId::RShoulderPitch] {
            q[j] = stand[j];
        }
        return;
    }
    let target = if phase.spline_segment().is_some() {
        // ∂n_z/∂ä: LShoulderPitch +1, RShoulderPitch −1.
        let d = &derivatives.wrench_d_qdd;
        let dn = d[dof_index(JointId::LShoulderPitch)].moment.z
            - d[dof_index(JointId::RShoulderPitch)].moment.z;
        if dn.abs() > 1e-6 {
            -p.gain * vertical_moment / dn
        } else {
            0.0
        }
    } else {
        // Return to the stand posture, critically damped (ω = 8 rad/s).
        -64.0 * a.angle - 16.0 * a.rate
    };
    a.acceleration += p.smoothing * (target - a.acceleration);
    a.rate += a.acceleration * dt;
    a.angle += a.rate * dt;
    if a.angle.abs() > p.max_angle {
        a.angle = a.angle.clamp(-p.max_angle, p.max_angle);
        a.rate = 0.0;
    }
    q[JointId::LShoulderPitch] = stand[JointId::LShoulderPitch] + a.angle;
    q[JointId::RShoulderPitch] = stand[JointId::RShoulderPitch] - a.angle;
}
