//! Joint torques by inverse dynamics, from the same recursive Newton–Euler passes as [`zmp`].
//!
//! **Problem.** The support foot stands still on the ground (the root of the tree, as in [`zmp`]).
//! For joint angles q, velocities q̇ and accelerations q̈, find the torque τⱼ each joint's motor
//! must give, the support leg's included: the ground's reaction is what holds the root, so every
//! joint carries what it physically does (unlike a free-floating formulation rooted at the torso,
//! where the support leg would carry a fictitious base wrench).
//!
//! **Method.** After the inward pass of [`zmp`], link k holds the wrench (f_k, n_k) that its
//! subtree (everything beyond k seen from the support foot) needs, in k's axes, its moment about
//! k's origin; the joint j of the edge P → k transmits exactly that wrench. Its component about
//! the joint axis is the motor's:
//!
//! τⱼ = (τ a)·(n_k − p × f_k),
//!
//! with a the joint axis, τ = +1 when the edge runs from the joint's parent link to its child
//! (then the axis passes through k's origin, p = 0) and τ = −1 on the support leg, whose joints
//! are traversed from child to parent (then the axis passes through P's origin, at p = the
//! joint origin in k's axes, and the motor, acting on its child, pushes the subtree with −τⱼ).
//!
//! **HipYawPitch.** The two HipYawPitch joints are one motor with q_R = q_L ([`JointState`]);
//! [`joint_torques`] gives the moment about each axis, [`shared_hip_yaw_pitch`] turns them into
//! the motor's torque τ_L + τ_R (by virtual work, δW = τ_L δq_L + τ_R δq_R = (τ_L + τ_R) δq) at LHipYawPitch and 0
//! at RHipYawPitch.
//!
//! Tested against pinocchio's RNEA with the ground wrench as an external force
//! (`scripts/fixtures/zmp_pinocchio.py`). Cost: O(n), no allocation.

use super::{
    DynamicsError, EdgeAxis, JointState, ZmpResult, ZmpWorkspace, ground_wrench, newton_euler,
};
use crate::Foot;
use crate::robot::joint::{JointId, Joints};
use crate::robot::model::RobotModel;

/// The torque about each joint's axis (module documentation), N·m, written into `torques`, and
/// the ground wrench and ZMP of the same state (as [`super::zmp`] returns them).
///
/// # Errors
/// [`DynamicsError`] for non-finite or decoupled input (`torques` is then left unchanged).
pub fn joint_torques(
    model: &RobotModel,
    ws: &mut ZmpWorkspace,
    support: Foot,
    state: &JointState,
    torques: &mut Joints,
) -> Result<ZmpResult, DynamicsError> {
    newton_euler(model, ws, support, state)?;
    let tree = ws.tree(support);
    let l = &ws.local;
    for &k in &tree.order[1..] {
        let id = tree.joint[k];
        let j = model.joint(id);
        let (f, n) = (l.force[k], l.moment[k]);
        let n_axis = if tree.sign[k] > 0.0 || tree.at_origin[k] {
            n
        } else {
            n - j.origin.cross(&f)
        };
        torques[id] = match tree.axis[k] {
            EdgeAxis::Coordinate(i, kappa) => kappa * n_axis[i],
            EdgeAxis::General(tau) => tau * j.axis.dot(&n_axis),
        };
    }
    Ok(ground_wrench(model, ws, support))
}

/// The motors' torques from [`joint_torques`]' (module documentation): the HipYawPitch motor's
/// τ_L + τ_R at LHipYawPitch and 0 at RHipYawPitch; every other joint has its own motor.
pub fn shared_hip_yaw_pitch(torques: &mut Joints) {
    torques[JointId::LHipYawPitch] += torques[JointId::RHipYawPitch];
    torques[JointId::RHipYawPitch] = 0.0;
}

#[cfg(test)]
#[allow(clippy::float_cmp, clippy::unwrap_used)]
mod tests {
    use super::super::{GRAVITY, zmp};
    use super::*;
    use crate::robot::posture::{StandParams, stand_posture};

    /// Virtual work: a joint's static torque is the change of the potential energy U = m g c_z
    /// with its angle, τⱼ = ∂U/∂qⱼ (M q̈ + C q̇ + ∂U/∂q = τ at rest), the support foot held still
    /// (a support-leg joint moves the rest of the robot).
    #[test]
    fn static_torques_are_the_gradient_of_the_potential_energy() {
        let model = RobotModel::nao_v6();
        let mut ws = ZmpWorkspace::new(&model);
        let stand = stand_posture(&model, &StandParams::default()).unwrap();
        let mut q = stand.q;
        q[JointId::LShoulderPitch] = 0.4;
        q[JointId::RElbowYaw] = -0.3;
        q[JointId::RHipRoll] -= 0.1;
        q[JointId::LHipYawPitch] = -0.2;
        q[JointId::RHipYawPitch] = -0.2;
        let energy = |q: &Joints, ws: &mut ZmpWorkspace, support: Foot| {
            let r = zmp(&model, ws, support, &JointState::at_rest(*q)).unwrap();
            model.total_mass() * GRAVITY * r.com.z
        };
        let h = 1e-6;
        for support in [Foot::Left, Foot::Right] {
            let mut tau = Joints::ZERO;
            joint_torques(&model, &mut ws, support, &JointState::at_rest(q), &mut tau).unwrap();
            for id in JointId::ALL {
                if matches!(id, JointId::LHipYawPitch | JointId::RHipYawPitch) {
                    continue; // coupled: checked through the motor below
                }
                let (mut plus, mut minus) = (q, q);
                plus[id] += h;
                minus[id] -= h;
                let du = (energy(&plus, &mut ws, support) - energy(&minus, &mut ws, support))
                    / (2.0 * h);
                assert!(
                    (tau[id] - du).abs() < 1e-6,
                    "{support:?} {id}: τ {} vs ∂U/∂q {du}",
                    tau[id]
                );
            }
            // The HipYawPitch motor turns both joints: its torque is ∂U along q_L = q_R.
            let mut motor = tau;
            shared_hip_yaw_pitch(&mut motor);
            let (mut plus, mut minus) = (q, q);
            for id in [JointId::LHipYawPitch, JointId::RHipYawPitch] {
                plus[id] += h;
                minus[id] -= h;
            }
            let du =
                (energy(&plus, &mut ws, support) - energy(&minus, &mut ws, support)) / (2.0 * h);
            assert!((motor[JointId::LHipYawPitch] - du).abs() < 1e-6);
            assert_eq!(motor[JointId::RHipYawPitch], 0.0);
        }
    }
}
