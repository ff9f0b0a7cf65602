//! Inverse dynamics of the NAO standing on one foot: ground wrench, ZMP and their derivatives
//! (paper Section 3.1), and the joint torques.

pub mod spatial;
pub mod zmp;

pub use zmp::{
    DOF_JOINTS, DofMask, DynamicsError, GRAVITY, JointState, ZmpDerivatives, ZmpResult,
    ZmpWorkspace, dof_index, joint_torques, shared_hip_yaw_pitch, zmp, zmp_with_derivatives,
    zmp_with_derivatives_of,
};
