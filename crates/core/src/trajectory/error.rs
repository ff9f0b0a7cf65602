//! Errors of kick planning.

use crate::bspline::SplineError;
use crate::contour::ContourError;
use crate::display::Num;

/// Errors of kick planning. Every variant names the offending value and what would be valid.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlanError {
    /// A request field is NaN, infinite or outside its valid range.
    #[error("invalid kick request: {field} = {} {}: expected {expected}", Num(*.value), request_unit(field))]
    InvalidRequest {
        /// Field name.
        field: &'static str,
        /// Offending value (SI units).
        value: f64,
        /// What would be valid.
        expected: &'static str,
    },
    /// A planner parameter is NaN, infinite or outside its valid range.
    #[error("invalid planner parameter: {name} = {} ({expected})", Num(*.value))]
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
        "the kick direction vector ({}, {}) is zero: give a non-zero vector in the ground plane", Num(*.x), Num(*.y)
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
        "duration T = {} s is too short: at {} m/s the ball contact ({} s) and \
         the lowering ({} s) leave no time for the rest; use T > {} s or a higher speed",
        Num(*.duration), Num(*.speed), Num(*.contact), Num(*.lowering), Num(*.needed)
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
        /// The shortest duration that leaves the other segments time, s (Δ₂ + Δ₄ unless Δ₄ is
        /// capped at its share of T).
        needed: f64,
    },
    /// The ball-contact segment cannot be reached by the kick foot.
    #[error(
        "ball at ({}, {}) m is out of reach: at {which} the foot would be {} m from the kick hip, \
         beyond the reach radius {} m; move the ball towards the kick hip or change the direction", Num(*.x), Num(*.y), Num(*.distance), Num(*.reach)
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
        "reference point r{index} ({name}) is {} m from the kick hip, beyond the reach radius \
         {} m; reduce the strike-out circle radius or move the ball", Num(*.distance), Num(*.reach)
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
        "ball at ({}, {}) m overlaps the {foot} foot in the start pose (clearance {} m): \
         place it at least {} m (one ball radius) in front of the foot contour", Num(*.x), Num(*.y), Num(*.clearance), Num(*.radius)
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
        "reference points r{index} and r{next} are only {} m apart (need ≥ 1e-4 m); \
         change the kick height, start pose or ball position", Num(*.distance)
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
        "no feasible kick-foot speed between the minimum {} m/s and the requested {} m/s: \
         the trajectory leaves the reach sphere (radius {} m) at every speed (at {} m/s it \
         reaches {} m); lengthen T or move the ball closer", Num(*.minimum), Num(*.requested), Num(*.reach), Num(*.minimum), Num(*.distance)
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

/// The SI unit of a request field, for messages.
fn request_unit(field: &str) -> &'static str {
    match field {
        "direction" => "rad",
        "duration" => "s",
        "speed" => "m/s",
        _ => "m",
    }
}

impl PlanError {
    /// A short name of the kind of refusal, without the numbers: for tallying refusals over many
    /// requests (`kick coverage`), e.g. "reference point r1 (strike-out) out of reach".
    #[must_use]
    pub fn reason(&self) -> String {
        match self {
            Self::InvalidRequest { field, .. } => format!("invalid request ({field})"),
            Self::InvalidParameter { name, .. } => format!("invalid planner parameter ({name})"),
            Self::ZeroDirection { .. } => "zero kick direction".to_owned(),
            Self::Contour(ContourError::DirectionOutsideContour { .. }) => {
                "direction outside the foot contour".to_owned()
            }
            Self::Contour(_) => "invalid foot contour".to_owned(),
            Self::DurationTooShort { .. } => "duration too short".to_owned(),
            Self::BallOutOfReach { .. } => "ball out of reach".to_owned(),
            Self::ReferencePointOutOfReach { index, name, .. } => {
                format!("reference point r{index} ({name}) out of reach")
            }
            Self::BallOverlapsFoot { foot, .. } => format!("ball overlaps the {foot} foot"),
            Self::DegenerateGeometry { .. } => "degenerate geometry".to_owned(),
            Self::NoFeasibleSpeed { .. } => "no feasible speed".to_owned(),
            Self::Spline(_) => "spline construction".to_owned(),
        }
    }

    /// The error of a mirrored request (y → −y, directions negated), so that a left-foot kick,
    /// planned as the mirror image of a right-foot one, names its own ball position and
    /// directions.
    #[must_use]
    pub fn mirrored(self) -> Self {
        match self {
            Self::BallOutOfReach {
                x,
                y,
                which,
                distance,
                reach,
            } => Self::BallOutOfReach {
                x,
                y: -y,
                which,
                distance,
                reach,
            },
            Self::BallOverlapsFoot {
                x,
                y,
                foot,
                clearance,
                radius,
            } => Self::BallOverlapsFoot {
                x,
                y: -y,
                foot,
                clearance,
                radius,
            },
            Self::ZeroDirection { x, y } => Self::ZeroDirection { x, y: -y },
            Self::Contour(ContourError::DirectionOutsideContour {
                direction_deg,
                min_deg,
                max_deg,
            }) => Self::Contour(ContourError::DirectionOutsideContour {
                direction_deg: -direction_deg,
                min_deg: -max_deg,
                max_deg: -min_deg,
            }),
            other => other,
        }
    }
}
