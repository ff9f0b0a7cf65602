//! The refusals and failures of the kick engine, each with the offending value.

use super::InvalidParameter;
use crate::control::preview::PreviewError;
use crate::control::riccati::RiccatiError;
use crate::dynamics::DynamicsError;
use crate::robot::ik::IkError;
use crate::robot::joint::JointId;
use crate::robot::posture::PostureError;
use crate::trajectory::PlanError;

/// Errors of the kick engine.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum EngineError {
    /// A parameter is out of range.
    #[error(transparent)]
    Parameter(#[from] InvalidParameter),
    /// The kick-foot trajectory cannot be planned.
    #[error(transparent)]
    Plan(#[from] PlanError),
    /// The stand posture cannot be taken.
    #[error(transparent)]
    Posture(#[from] PostureError),
    /// The preview controller cannot be designed.
    #[error(transparent)]
    Preview(#[from] PreviewError),
    /// The LQR cannot be computed.
    #[error("LQR balancer: {0}")]
    Riccati(#[from] RiccatiError),
    /// A sensor reading or estimate is not usable.
    #[error("sensor reading: {0}")]
    Dynamics(#[from] DynamicsError),
    /// The legs cannot reach (only at construction; during the kick IK clamps and counts).
    #[error(transparent)]
    Ik(#[from] IkError),
    /// The kick leg cannot follow the planned foot path within its joint limits.
    #[error(
        "the kick leg cannot follow the foot path: at t = {time:.3} s ({phase}) {joint} would \
         need {angle_deg:.1}°, beyond its {lower_deg:.1}° … {upper_deg:.1}°; move the ball, \
         change the direction, or shorten the strike-out/follow-through"
    )]
    KickLegLimit {
        /// Time since the kick foot started moving, s.
        time: f64,
        /// Phase name.
        phase: &'static str,
        /// The joint.
        joint: JointId,
        /// Angle it would need, degrees.
        angle_deg: f64,
        /// Lower limit, degrees.
        lower_deg: f64,
        /// Upper limit, degrees.
        upper_deg: f64,
    },
    /// The kick foot would come too close to the support foot.
    #[error(
        "the feet would come {clearance_mm:.1} mm close (negative: overlap; {required_mm:.1} mm \
         needed) at t = {time:.3} s ({phase}, kick sole at ({x_mm:.0}, {y_mm:.0}, {z_mm:.0}) mm): \
         move the ball towards the kick foot, or kick towards its side"
    )]
    FeetCollide {
        /// Time since the kick foot started moving, s.
        time: f64,
        /// Phase name.
        phase: &'static str,
        /// The clearance there, mm (negative: the foot solids overlap).
        clearance_mm: f64,
        /// The clearance required ([`KickParams::foot_clearance`]), mm.
        required_mm: f64,
        /// The kick sole there (support frame), mm.
        x_mm: f64,
        /// y, mm.
        y_mm: f64,
        /// Height, mm.
        z_mm: f64,
    },
    /// A foot sensor reading is not finite.
    #[error("sensor reading: {sensor} reads {}; sensor values must be finite", crate::display::Num(*.value))]
    NonFiniteSensor {
        /// The sensor, e.g. "fsr".
        sensor: &'static str,
        /// Its value.
        value: f64,
    },
    /// The kick leg would have to move faster than [`KickParams::max_joint_speed_ratio`] allows.
    #[error(
        "the kick leg would be too fast: at t = {time:.3} s ({phase}) {joint} would need {ratio:.2} × \
         its velocity limit, more than the {limit:.2} × allowed; lower the speed or lengthen T"
    )]
    KickLegTooFast {
        /// Time since the kick foot started moving, s.
        time: f64,
        /// Phase name.
        phase: &'static str,
        /// The joint.
        joint: JointId,
        /// Its speed over its velocity limit.
        ratio: f64,
        /// The largest ratio allowed.
        limit: f64,
    },
    /// A motor would need more torque along the planned path than
    /// [`KickParams::max_torque_ratio`] allows.
    #[error(
        "the kick would need too much torque: at t = {time:.3} s ({phase}) {joint} would need \
         {torque:.2} N·m, {ratio:.2} × its effort limit, more than the {limit:.2} × allowed; lower \
         the speed or lengthen T"
    )]
    KickTooStrong {
        /// Time since the kick foot started moving, s.
        time: f64,
        /// Phase name.
        phase: &'static str,
        /// The joint.
        joint: JointId,
        /// Its motor torque, N·m.
        torque: f64,
        /// |τ| over its effort limit.
        ratio: f64,
        /// The largest ratio allowed.
        limit: f64,
    },
    /// The kick foot path is out of the leg's reach from the leaning torso.
    #[error(
        "the kick leg cannot reach the planned foot position at t = {time:.3} s ({phase}): {reason}"
    )]
    KickLegReach {
        /// Time since the kick foot started moving, s.
        time: f64,
        /// Phase name.
        phase: &'static str,
        /// The inverse-kinematics error.
        reason: IkError,
    },
}

impl EngineError {
    /// A short name of the kind of refusal, without the numbers: for tallying refusals over many
    /// requests (`kick coverage`), e.g. "kick-leg joint limit (RAnklePitch)".
    #[must_use]
    pub fn reason(&self) -> String {
        match self {
            Self::Parameter(p) => format!("invalid parameter ({})", p.name),
            Self::Plan(e) => e.reason(),
            Self::Posture(_) => "stand posture unreachable".to_owned(),
            Self::Preview(_) => "preview controller design".to_owned(),
            Self::Riccati(_) => "LQR design".to_owned(),
            Self::Dynamics(_) => "sensor reading".to_owned(),
            Self::Ik(_) => "leg inverse kinematics".to_owned(),
            Self::KickLegLimit { joint, .. } => format!("kick-leg joint limit ({})", joint.name()),
            Self::FeetCollide { .. } => "feet collide".to_owned(),
            Self::NonFiniteSensor { sensor, .. } => format!("non-finite sensor ({sensor})"),
            Self::KickLegReach { .. } => "kick leg cannot reach its path".to_owned(),
            Self::KickLegTooFast { joint, .. } => {
                format!("kick-leg joint too fast ({})", joint.name())
            }
            Self::KickTooStrong { joint, .. } => {
                format!("joint torque beyond its effort limit ({})", joint.name())
            }
        }
    }
}
