//! The NAO robot: model data, forward and inverse kinematics, stand postures, URDF export.

pub mod fsr;
pub mod ik;
pub mod joint;
pub mod kinematics;
pub mod model;
pub mod posture;
pub mod urdf;

pub use ik::{IkError, IkMode, LegSolution, LegsSolution, leg_ik, legs_ik, stance_ik};
pub use joint::{DOF_COUNT, JOINT_COUNT, JointId, Joints, LINK_COUNT};
pub use kinematics::{KinematicsData, Pose, forward_kinematics};
pub use model::{Joint, Link, NaoVersion, RobotModel};
pub use posture::{PostureError, Stance, StandParams, lean_posture, stand_posture};
