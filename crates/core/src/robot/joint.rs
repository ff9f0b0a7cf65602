//! Joint identifiers of the NAO H25 (without hands) and joint-space vectors.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::ops::{Index, IndexMut};

/// Number of joints (RHipYawPitch included, the hands excluded).
pub const JOINT_COUNT: usize = 24;
/// Number of independent degrees of freedom: RHipYawPitch is driven by the LHipYawPitch motor.
pub const DOF_COUNT: usize = 23;
/// Number of links: the torso plus one child link per joint.
pub const LINK_COUNT: usize = JOINT_COUNT + 1;

/// The joints of the NAO H25 in Aldebaran's order. Joint `j` moves link `j + 1`; link 0 is the
/// torso.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[allow(missing_docs)] // the names are Aldebaran's
pub enum JointId {
    HeadYaw,
    HeadPitch,
    LShoulderPitch,
    LShoulderRoll,
    LElbowYaw,
    LElbowRoll,
    LWristYaw,
    LHipYawPitch,
    LHipRoll,
    LHipPitch,
    LKneePitch,
    LAnklePitch,
    LAnkleRoll,
    RHipYawPitch,
    RHipRoll,
    RHipPitch,
    RKneePitch,
    RAnklePitch,
    RAnkleRoll,
    RShoulderPitch,
    RShoulderRoll,
    RElbowYaw,
    RElbowRoll,
    RWristYaw,
}

impl JointId {
    /// All joints in order.
    pub const ALL: [Self; JOINT_COUNT] = [
        Self::HeadYaw,
        Self::HeadPitch,
        Self::LShoulderPitch,
        Self::LShoulderRoll,
        Self::LElbowYaw,
        Self::LElbowRoll,
        Self::LWristYaw,
        Self::LHipYawPitch,
        Self::LHipRoll,
        Self::LHipPitch,
        Self::LKneePitch,
        Self::LAnklePitch,
        Self::LAnkleRoll,
        Self::RHipYawPitch,
        Self::RHipRoll,
        Self::RHipPitch,
        Self::RKneePitch,
        Self::RAnklePitch,
        Self::RAnkleRoll,
        Self::RShoulderPitch,
        Self::RShoulderRoll,
        Self::RElbowYaw,
        Self::RElbowRoll,
        Self::RWristYaw,
    ];

    /// The six joints of the left leg, hip to ankle.
    pub const LEFT_LEG: [Self; 6] = [
        Self::LHipYawPitch,
        Self::LHipRoll,
        Self::LHipPitch,
        Self::LKneePitch,
        Self::LAnklePitch,
        Self::LAnkleRoll,
    ];

    /// The six joints of the right leg, hip to ankle.
    pub const RIGHT_LEG: [Self; 6] = [
        Self::RHipYawPitch,
        Self::RHipRoll,
        Self::RHipPitch,
        Self::RKneePitch,
        Self::RAnklePitch,
        Self::RAnkleRoll,
    ];

    /// Index 0…23 in [`JointId::ALL`].
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The link this joint moves (1…24).
    #[must_use]
    pub const fn child_link(self) -> usize {
        self as usize + 1
    }

    /// Aldebaran's name, e.g. `"LHipYawPitch"`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::HeadYaw => "HeadYaw",
            Self::HeadPitch => "HeadPitch",
            Self::LShoulderPitch => "LShoulderPitch",
            Self::LShoulderRoll => "LShoulderRoll",
            Self::LElbowYaw => "LElbowYaw",
            Self::LElbowRoll => "LElbowRoll",
            Self::LWristYaw => "LWristYaw",
            Self::LHipYawPitch => "LHipYawPitch",
            Self::LHipRoll => "LHipRoll",
            Self::LHipPitch => "LHipPitch",
            Self::LKneePitch => "LKneePitch",
            Self::LAnklePitch => "LAnklePitch",
            Self::LAnkleRoll => "LAnkleRoll",
            Self::RHipYawPitch => "RHipYawPitch",
            Self::RHipRoll => "RHipRoll",
            Self::RHipPitch => "RHipPitch",
            Self::RKneePitch => "RKneePitch",
            Self::RAnklePitch => "RAnklePitch",
            Self::RAnkleRoll => "RAnkleRoll",
            Self::RShoulderPitch => "RShoulderPitch",
            Self::RShoulderRoll => "RShoulderRoll",
            Self::RElbowYaw => "RElbowYaw",
            Self::RElbowRoll => "RElbowRoll",
            Self::RWristYaw => "RWristYaw",
        }
    }

    /// The joint with Aldebaran's `name` (case-sensitive).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|j| j.name() == name)
    }

    /// Whether this is a leg joint (hip, knee or ankle of either leg).
    #[must_use]
    pub const fn is_leg(self) -> bool {
        let i = self as usize;
        i >= Self::LHipYawPitch as usize && i <= Self::RAnkleRoll as usize
    }

    /// The leg joints of `foot`, hip to ankle.
    #[must_use]
    pub const fn leg(foot: crate::Foot) -> [Self; 6] {
        match foot {
            crate::Foot::Left => Self::LEFT_LEG,
            crate::Foot::Right => Self::RIGHT_LEG,
        }
    }

    /// The same joint on the other side (`HeadYaw`/`HeadPitch` map to themselves).
    #[must_use]
    pub const fn mirrored(self) -> Self {
        let i = self as usize;
        let m = match i {
            0 | 1 => i,
            2..=6 => i + 17,   // L arm → R arm
            19..=23 => i - 17, // R arm → L arm
            7..=12 => i + 6,   // L leg → R leg
            _ => i - 6,        // R leg → L leg
        };
        Self::ALL[m]
    }

    /// Whether the joint's angle changes sign when the robot is mirrored left ↔ right: joints about
    /// the x or z axis (roll and yaw) do, pitch joints about y do not. The HipYawPitch axes are
    /// mirror images of each other, so their angles stay equal.
    #[must_use]
    pub const fn mirror_sign(self) -> f64 {
        match self {
            Self::HeadPitch
            | Self::LShoulderPitch
            | Self::RShoulderPitch
            | Self::LHipYawPitch
            | Self::RHipYawPitch
            | Self::LHipPitch
            | Self::RHipPitch
            | Self::LKneePitch
            | Self::RKneePitch
            | Self::LAnklePitch
            | Self::RAnklePitch => 1.0,
            _ => -1.0,
        }
    }
}

impl fmt::Display for JointId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A value per joint (angles in rad, velocities in rad/s, …), indexed by [`JointId`].
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Joints(pub [f64; JOINT_COUNT]);

impl Joints {
    /// All zeros.
    pub const ZERO: Self = Self([0.0; JOINT_COUNT]);

    /// Sets RHipYawPitch to LHipYawPitch (the single motor's angle; Aldebaran: "LHipYawPitch always
    /// takes the priority").
    pub fn couple_hip_yaw_pitch(&mut self) {
        self[JointId::RHipYawPitch] = self[JointId::LHipYawPitch];
    }

    /// Whether RHipYawPitch equals LHipYawPitch within `tol`.
    #[must_use]
    pub fn is_coupled(&self, tol: f64) -> bool {
        (self[JointId::RHipYawPitch] - self[JointId::LHipYawPitch]).abs() <= tol
    }

    /// The values mirrored left ↔ right (see [`JointId::mirror_sign`]).
    #[must_use]
    pub fn mirrored(&self) -> Self {
        let mut out = Self::ZERO;
        for j in JointId::ALL {
            out[j.mirrored()] = self[j] * j.mirror_sign();
        }
        out
    }

    /// Iterator over (joint, value).
    pub fn iter(&self) -> impl Iterator<Item = (JointId, f64)> + '_ {
        JointId::ALL.into_iter().zip(self.0.iter().copied())
    }

    /// Whether every value is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.0.iter().all(|v| v.is_finite())
    }
}

impl Index<JointId> for Joints {
    type Output = f64;

    fn index(&self, j: JointId) -> &f64 {
        &self.0[j.index()]
    }
}

impl IndexMut<JointId> for Joints {
    fn index_mut(&mut self, j: JointId) -> &mut f64 {
        &mut self.0[j.index()]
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
    fn names_round_trip() {
        for (i, j) in JointId::ALL.into_iter().enumerate() {
            assert_eq!(j.index(), i);
            assert_eq!(JointId::from_name(j.name()), Some(j));
            assert_eq!(j.mirrored().mirrored(), j);
        }
        assert_eq!(JointId::from_name("LHand"), None);
        assert_eq!(JointId::LHipRoll.mirrored(), JointId::RHipRoll);
        assert_eq!(JointId::RWristYaw.mirrored(), JointId::LWristYaw);
        assert_eq!(JointId::HeadYaw.mirrored(), JointId::HeadYaw);
    }

    #[test]
    fn mirror_and_couple() {
        let mut q = Joints::ZERO;
        q[JointId::LHipRoll] = 0.2;
        q[JointId::LHipPitch] = -0.3;
        q[JointId::LHipYawPitch] = -0.1;
        q.couple_hip_yaw_pitch();
        assert!(q.is_coupled(0.0));
        let m = q.mirrored();
        assert_eq!(m[JointId::RHipRoll], -0.2);
        assert_eq!(m[JointId::RHipPitch], -0.3);
        assert_eq!(m[JointId::RHipYawPitch], -0.1);
        assert_eq!(m.mirrored(), q);
    }
}
