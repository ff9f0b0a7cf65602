//! Direct edits of the kick-foot trajectory: the designer's drags of r₁ (strike-out), r₄
//! (swing-out), r₅ (the end pose) and the kick plane height, as overrides of the planner's
//! construction ([`PlannerParams::strike_out_offset`], [`PlannerParams::swing_out_offset`],
//! [`PlannerParams::end_offset`], [`PlannerParams::kick_height`]). The planner still checks
//! reach, the engine joint limits and foot clearance on the edited curve.
//!
//! The offsets are stored like every planner parameter for a right-foot kick (canonical frame);
//! here they are read and written in the frame of the kick being designed: for a left-foot kick
//! y is mirrored, so that a point follows the pointer on either side.

use crate::design::Design;
use kick_core::trajectory::MAX_POINT_OFFSET;
use kick_core::{Foot, PlannerParams};
use nalgebra::{Vector2, Vector3};

/// One directly editable quantity of the trajectory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Edit {
    /// r₁, the strike-out point (moved in the ground plane).
    StrikeOut,
    /// r₄, the swing-out point (moved in the ground plane).
    SwingOut,
    /// r₅, the end pose of the spline (moved in 3D), from which the foot is lowered to r₀.
    End,
    /// The kick plane height of r₁ … r₄.
    KickHeight,
}

impl Edit {
    /// Every edit, in the order the UI lists them.
    pub const ALL: [Self; 4] = [Self::StrikeOut, Self::SwingOut, Self::End, Self::KickHeight];

    /// The name a person reads.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::StrikeOut => "r1 (strike-out)",
            Self::SwingOut => "r4 (swing-out)",
            Self::End => "r5 (end pose)",
            Self::KickHeight => "kick height",
        }
    }

    /// A short name (the reset button's "reset r1").
    #[must_use]
    pub const fn short(self) -> &'static str {
        match self {
            Self::StrikeOut => "r1",
            Self::SwingOut => "r4",
            Self::End => "r5",
            Self::KickHeight => "height",
        }
    }

    /// The reference point the edit moves (`None`: the kick height moves r₁ … r₄ together).
    #[must_use]
    pub const fn point(self) -> Option<usize> {
        match self {
            Self::StrikeOut => Some(1),
            Self::SwingOut => Some(4),
            Self::End => Some(5),
            Self::KickHeight => None,
        }
    }

    /// The edit that moves reference point `index`, if it can be dragged.
    #[must_use]
    pub const fn of_point(index: usize) -> Option<Self> {
        match index {
            1 => Some(Self::StrikeOut),
            4 => Some(Self::SwingOut),
            5 => Some(Self::End),
            _ => None,
        }
    }

    /// Whether `design` overrides the construction here.
    #[must_use]
    pub fn is_edited(self, design: &Design) -> bool {
        let p = &design.params;
        match self {
            Self::StrikeOut => p.strike_out_offset != Vector2::zeros(),
            Self::SwingOut => p.swing_out_offset != Vector2::zeros(),
            Self::End => p.end_offset != Vector3::zeros(),
            Self::KickHeight => {
                p.kick_height.to_bits() != default_kick_height(p.ball_radius).to_bits()
            }
        }
    }

    /// The offset of the point from its construction in the kick's frame, m (z is zero for r₁
    /// and r₄; the kick height edit reports its height above the default in z).
    #[must_use]
    pub fn offset(self, design: &Design) -> Vector3<f64> {
        let p = &design.params;
        let m = mirror(design.request.kick_foot);
        match self {
            Self::StrikeOut => Vector3::new(p.strike_out_offset.x, m * p.strike_out_offset.y, 0.0),
            Self::SwingOut => Vector3::new(p.swing_out_offset.x, m * p.swing_out_offset.y, 0.0),
            Self::End => Vector3::new(p.end_offset.x, m * p.end_offset.y, p.end_offset.z),
            Self::KickHeight => {
                Vector3::new(0.0, 0.0, p.kick_height - default_kick_height(p.ball_radius))
            }
        }
    }

    /// Sets the offset (kick frame, m), rounded to 0.1 mm and kept within ±[`MAX_POINT_OFFSET`]
    /// per axis; r₅ stays on or above the ground and the kick plane at least 5 mm above it (the
    /// planner refuses what is left that it cannot build, with the reason).
    pub fn set_offset(self, design: &mut Design, offset: Vector3<f64>) {
        let round = |v: f64| ((v * 1e4).round() / 1e4).clamp(-MAX_POINT_OFFSET, MAX_POINT_OFFSET);
        let m = mirror(design.request.kick_foot);
        let p = &mut design.params;
        match self {
            Self::StrikeOut => {
                p.strike_out_offset = Vector2::new(round(offset.x), m * round(offset.y));
            }
            Self::SwingOut => {
                p.swing_out_offset = Vector2::new(round(offset.x), m * round(offset.y));
            }
            Self::End => {
                let lowest = -(p.start.z + p.end_raise);
                p.end_offset = Vector3::new(
                    round(offset.x),
                    m * round(offset.y),
                    round(offset.z).max(lowest),
                );
            }
            Self::KickHeight => {
                let h = default_kick_height(p.ball_radius) + offset.z;
                p.kick_height = ((h * 1e4).round() / 1e4).clamp(0.005, 0.5);
            }
        }
    }

    /// Takes the edit back: the planner's construction (or default kick height) again.
    pub fn reset(self, design: &mut Design) {
        let p = &mut design.params;
        match self {
            Self::StrikeOut => p.strike_out_offset = Vector2::zeros(),
            Self::SwingOut => p.swing_out_offset = Vector2::zeros(),
            Self::End => p.end_offset = Vector3::zeros(),
            Self::KickHeight => p.kick_height = default_kick_height(p.ball_radius),
        }
    }
}

/// The edits `design` makes, in [`Edit::ALL`] order.
#[must_use]
pub fn edits(design: &Design) -> Vec<Edit> {
    Edit::ALL
        .into_iter()
        .filter(|e| e.is_edited(design))
        .collect()
}

/// The default kick height for a ball of `radius` ([`PlannerParams::with_ball_radius`]), m.
#[must_use]
pub fn default_kick_height(radius: f64) -> f64 {
    PlannerParams::default()
        .with_ball_radius(radius)
        .kick_height
}

/// y of the kick's frame from y of the canonical (right-kick) frame and back.
const fn mirror(foot: Foot) -> f64 {
    match foot {
        Foot::Right => 1.0,
        Foot::Left => -1.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kick_core::plan;

    #[test]
    fn an_edit_moves_its_point_in_the_kicks_frame_on_either_foot() {
        for foot in [Foot::Right, Foot::Left] {
            let mut design = Design::default();
            design.request.kick_foot = foot;
            design.request.ball.y = if foot == Foot::Right { -0.1 } else { 0.1 };
            let before = plan(&design.request, &design.params).unwrap();
            let shift = Vector3::new(-0.012, 0.008, 0.0);
            Edit::StrikeOut.set_offset(&mut design, shift);
            assert!(Edit::StrikeOut.is_edited(&design));
            assert!((Edit::StrikeOut.offset(&design) - shift).norm() < 1e-12);
            let after = plan(&design.request, &design.params).unwrap();
            let moved = after.reference_points[1] - before.reference_points[1];
            assert!((moved - shift).norm() < 1e-12, "{foot:?}: {moved}");
            Edit::StrikeOut.reset(&mut design);
            assert!(edits(&design).is_empty());
        }
    }

    #[test]
    fn edits_are_rounded_bounded_and_reset_one_by_one() {
        let mut design = Design::default();
        Edit::End.set_offset(&mut design, Vector3::new(0.012_34, 1.0, -1.0));
        let p = design.params;
        assert!((p.end_offset.x - 0.0123).abs() < 1e-12);
        assert!((p.end_offset.y - MAX_POINT_OFFSET).abs() < 1e-12);
        // r5 on the ground at the lowest.
        assert!((p.start.z + p.end_raise + p.end_offset.z).abs() < 1e-12);
        Edit::KickHeight.set_offset(&mut design, Vector3::new(0.0, 0.0, 0.01));
        assert!((design.params.kick_height - 0.0501).abs() < 1e-12);
        assert_eq!(edits(&design), vec![Edit::End, Edit::KickHeight]);
        Edit::End.reset(&mut design);
        assert_eq!(edits(&design), vec![Edit::KickHeight]);
        Edit::KickHeight.reset(&mut design);
        assert_eq!(design, Design::default());
    }
}
