//! The arms: held, or swung in opposition against the vertical moment on the support foot.

use super::{ArmMode, ArmParams, Phase};
use crate::dynamics::{ZmpDerivatives, dof_index};
use crate::robot::joint::{JointId, Joints};

/// Arm swing state (LShoulderPitch +a, RShoulderPitch −a).
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct ArmState {
    pub(super) angle: f64,
    pub(super) rate: f64,
    pub(super) acceleration: f64,
}

/// The arm swing (hold, or counter-rotation against the vertical moment during the kick):
/// ä* = −gain·n_z/(∂n_z/∂ä) during the spline phases, a critically damped return to the stand
/// posture otherwise; ä follows ä* by exponential smoothing and is integrated twice.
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
) {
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
