//! Which foot: the kick foot and the support foot, and the left/right mirror of the support frame.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// One of the two feet of the robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Foot {
    /// The left foot (+y side of the robot).
    Left,
    /// The right foot (−y side of the robot).
    #[default]
    Right,
}

impl Foot {
    /// The other foot: the support foot of a kick with `self`, and vice versa.
    #[must_use]
    pub const fn other(self) -> Self {
        match self {
            Self::Left => Self::Right,
            Self::Right => Self::Left,
        }
    }

    /// +1 for the left foot, −1 for the right foot: the sign of the lateral (y) direction that
    /// points from the body's mid-plane towards this foot.
    #[must_use]
    pub const fn lateral_sign(self) -> f64 {
        match self {
            Self::Left => 1.0,
            Self::Right => -1.0,
        }
    }

    /// Lower-case name, `"left"` or `"right"`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Left => "left",
            Self::Right => "right",
        }
    }
}

impl fmt::Display for Foot {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The error of parsing a [`Foot`] from text.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown foot {0:?}: expected \"left\" or \"right\"")]
pub struct ParseFootError(pub String);

impl FromStr for Foot {
    type Err = ParseFootError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "left" | "l" => Ok(Self::Left),
            "right" | "r" => Ok(Self::Right),
            _ => Err(ParseFootError(crate::display::clip(s, 40))),
        }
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
    fn parse_and_other() {
        assert_eq!("Left".parse::<Foot>(), Ok(Foot::Left));
        assert_eq!("r".parse::<Foot>(), Ok(Foot::Right));
        assert!("middle".parse::<Foot>().is_err());
        assert_eq!(Foot::Left.other(), Foot::Right);
        assert!((Foot::Left.lateral_sign() + Foot::Right.lateral_sign()).abs() < 1e-15);
    }
}
