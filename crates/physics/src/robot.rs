//! The NAO as a rapier multibody, built from the engine's [`RobotModel`].
//!
//! - **Bodies**: the torso is the free-floating root; every simulated joint `j` adds link `j + 1`
//!   as a dynamic body with the model's mass, COM and full inertia tensor (about the COM, in the
//!   link frame), joined to its parent by a reduced-coordinate revolute joint about the model's
//!   axis at the model's origin, with the model's position limits. In the zero pose every link
//!   frame is parallel to its parent (the model's convention), so the rapier joint angle is the
//!   engine's joint angle; a test checks the link poses against the engine's forward kinematics.
//! - **Welded upper body**: when the head and arms are not simulated ([`UpperBody`]) their links
//!   are merged into the torso body at their commanded angles (composite mass, COM and inertia).
//! - **HipYawPitch**: both joints are DOFs, tied by the holonomic coupling q_R = q_L (one motor,
//!   `nao-model.md` §2); only LHipYawPitch carries the motor.
//! - **Collision shapes**, collision groups in brackets:
//!   - each sole: a sphere of `foot.contact_radius` at each vertex of the support polygon (the
//!     convex hull of the sole outline), touching the sole plane [sole points ↔ ground]. Single
//!     point contacts: a convex sole shape would be reduced by rapier to at most four solver
//!     contacts per manifold (`manifold_reduction.rs`), which keeps as little as 70 % of the
//!     support polygon's area and moves its edges by up to 30 mm;
//!   - each foot: a convex solid from the sole up to `foot.solid_height`, the hull of the sole
//!     outline and of the planner's front contour [foot ↔ ball, foot ↔ other foot]. It does not
//!     touch the ground, whose contact the sole points carry.
//!   - no other link has a collision shape (other self-collisions off).

use crate::convert::{pose, quat, vec3};
use kick_core::Foot;
use kick_core::robot::joint::{JOINT_COUNT, JointId, Joints, LINK_COUNT};
use kick_core::robot::kinematics::{KinematicsData, Pose, forward_kinematics};
use kick_core::robot::model::RobotModel;
use kick_core::sim::world::PhysicsParams;
use nalgebra::{Matrix3, Vector2, Vector3};
use rapier3d_f64::glamx::{DQuat, DVec3};
use rapier3d_f64::prelude::{
    CoefficientCombineRule, ColliderBuilder, ColliderHandle, Group, InteractionGroups,
    InteractionTestMode, JointAxesMask, MassProperties, MultibodyDofCoupling, MultibodyIndex,
    PhysicsWorld, RevoluteJointBuilder, RigidBodyBuilder, RigidBodyHandle, SharedShape,
};

/// Collision group of the ground.
pub(crate) const GROUND: Group = Group::GROUP_1;
/// Collision group of the sole contact points.
pub(crate) const SOLE_POINTS: Group = Group::GROUP_2;
/// Collision group of the left foot's solid.
pub(crate) const LEFT_FOOT: Group = Group::GROUP_3;
/// Collision group of the right foot's solid.
pub(crate) const RIGHT_FOOT: Group = Group::GROUP_4;
/// Collision group of the ball.
pub(crate) const BALL: Group = Group::GROUP_5;

/// Interaction groups: membership and filter.
pub(crate) const fn groups(memberships: Group, filter: Group) -> InteractionGroups {
    InteractionGroups::new(memberships, filter, InteractionTestMode::And)
}

/// Index of a foot in per-foot arrays: left 0, right 1.
pub(crate) const fn foot_index(foot: Foot) -> usize {
    match foot {
        Foot::Left => 0,
        Foot::Right => 1,
    }
}

/// A simulated joint: its multibody link and generalized coordinate.
#[derive(Clone, Copy, Debug)]
pub(crate) struct JointDof {
    /// Index of the generalized coordinate in the multibody's velocity vector.
    pub dof: usize,
    /// The link's id inside the multibody.
    pub link: usize,
    /// The child body.
    pub body: RigidBodyHandle,
    /// The parent body.
    pub parent: RigidBodyHandle,
    /// The axis in the parent's frame.
    pub axis: DVec3,
}

/// One foot's colliders.
#[derive(Clone, Debug)]
pub(crate) struct FootColliders {
    /// The foot (ankle link) body.
    pub body: RigidBodyHandle,
    /// The contact spheres, in support-polygon order.
    pub points: Vec<ColliderHandle>,
    /// The support-polygon vertices on the sole (sole frame, counter-clockwise), m.
    pub polygon: Vec<Vector2<f64>>,
    /// The solid.
    pub solid: ColliderHandle,
    /// The solid's shape (for clearance queries).
    pub shape: SharedShape,
}

/// The robot in the world.
#[derive(Clone, Debug)]
pub(crate) struct RobotBodies {
    /// The torso body (multibody root).
    pub torso: RigidBodyHandle,
    /// The multibody.
    pub multibody: MultibodyIndex,
    /// The simulated joints (`None`: welded to the torso).
    pub joints: [Option<JointDof>; JOINT_COUNT],
    /// Left and right foot.
    pub feet: [FootColliders; 2],
    /// The angles the welded joints are held at (following their commands:
    /// [`follow_welded`]).
    pub welded: Joints,
    /// The links welded into the torso (the head and arm links when they are not simulated).
    pub upper_links: Vec<usize>,
    /// Workspace of [`keep_root_com_on_its_velocity`]: a generalized displacement, one entry per
    /// DOF of the multibody.
    pub displacement: Vec<f64>,
}

/// Moves the welded head and arms to `targets` (rad; the simulated joints' entries are ignored):
/// where a welded joint's angle changes, the torso body takes the composite mass properties of
/// the torso and its welded links at the new angles (a kinematic upper body: its links move
/// with the torso at the commanded angles, their own reaction forces left out — for the arm
/// raised 45° over 1 s about 0.3 N at the shoulder). `kin` is a workspace.
pub(crate) fn follow_welded(
    world: &mut PhysicsWorld,
    robot: &mut RobotBodies,
    model: &RobotModel,
    targets: &Joints,
    kin: &mut KinematicsData,
) {
    if robot.upper_links.is_empty() {
        return;
    }
    let mut changed = false;
    for id in JointId::ALL {
        // Any change at all (the mass properties are those of the angles exactly).
        #[allow(
            clippy::float_cmp,
            reason = "bit-exact: an unchanged angle keeps the body as is"
        )]
        if robot.joints[id.index()].is_none() && robot.welded[id] != targets[id] {
            robot.welded[id] = targets[id];
            changed = true;
        }
    }
    if changed {
        forward_kinematics(model, &robot.welded, kin);
        let mprops = welded_torso(model, kin, &robot.upper_links);
        world.bodies[robot.torso].set_additional_mass_properties(mprops, false);
    }
}

/// How near its limit (rad) a joint's limit constraint is handed to the solver: far more than a
/// joint turns in one substep (the fastest, 7.5 rad/s, turns 0.0075 rad in 1 ms).
pub(crate) const LIMIT_GUARD: f64 = 0.05;

/// Hands rapier a joint's limit constraint only while the joint is within [`LIMIT_GUARD`] of a
/// limit. A limit constraint of a joint inside its range has zero impulse bounds and changes
/// nothing, yet rapier builds and solves it every substep (a solve with the multibody's mass
/// matrix, 7 % of a kick's time for the twelve leg joints); dropping it while the joint is away
/// from its limits gives the same motion, bit for bit, in less time.
pub(crate) fn guard_joint_limits(
    world: &mut PhysicsWorld,
    robot: &RobotBodies,
    model: &RobotModel,
) {
    let Some(mb) = world.multibody_joints.get_multibody_mut(robot.multibody) else {
        return;
    };
    for id in JointId::ALL {
        let Some(j) = robot.joints[id.index()] else {
            continue;
        };
        let joint = model.joint(id);
        let Some(link) = mb.link_mut(j.link) else {
            continue;
        };
        let q = link.joint.coords()[3];
        let near = q < joint.lower + LIMIT_GUARD || q > joint.upper - LIMIT_GUARD;
        let data = &mut link.joint.data;
        if near {
            data.limit_axes.insert(JointAxesMask::ANG_X);
        } else {
            data.limit_axes.remove(JointAxesMask::ANG_X);
        }
    }
}

/// Whether `id` is a leg joint.
pub(crate) fn is_leg(id: JointId) -> bool {
    JointId::LEFT_LEG.contains(&id) || JointId::RIGHT_LEG.contains(&id)
}

/// The gear ratio of joint `id`'s motor: no-load motor speed over the joint's no-load speed.
pub(crate) fn gear_ratio(model: &RobotModel, id: JointId, params: &PhysicsParams) -> f64 {
    params.servo.motor_speed / model.joint(id).velocity_limit
}

/// The mass properties of a body: mass `mass`, COM `com` and inertia `inertia` about the COM
/// (body frame), given to rapier in principal axes computed here ([`symmetric_eigen3`]) rather than
/// by rapier, whose eigensolver calls the platform's `acos` and `cos` and so gives other bits in
/// the browser than natively.
pub(crate) fn mass_properties(
    com: &Vector3<f64>,
    mass: f64,
    inertia: &Matrix3<f64>,
) -> MassProperties {
    let (values, vectors) = symmetric_eigen3(inertia);
    let rotation = nalgebra::Rotation3::from_matrix_unchecked(vectors);
    MassProperties::with_principal_inertia_frame(
        vec3(com),
        mass,
        DVec3::new(values.x.max(0.0), values.y.max(0.0), values.z.max(0.0)),
        quat(&rotation),
    )
}

/// Eigenvalues λ and orthonormal eigenvectors V (columns, det V = +1) of a symmetric 3×3 matrix,
/// A = V diag(λ) Vᵀ, by the cyclic Jacobi method: each rotation zeroes an off-diagonal a_pq with
/// t = sgn(θ)/(|θ| + √(θ² + 1)), θ = (a_qq − a_pp)/(2 a_pq), c = 1/√(t² + 1), s = t c (Golub &
/// Van Loan §8.5), until the off-diagonal part is below 1e−30 of the diagonal. Only arithmetic and
/// square roots, which are correctly rounded everywhere: the same bits on every target.
#[must_use]
pub fn symmetric_eigen3(a: &Matrix3<f64>) -> (Vector3<f64>, Matrix3<f64>) {
    let mut m = (a + a.transpose()) * 0.5;
    let mut v = Matrix3::identity();
    for _ in 0..50 {
        let off = m[(0, 1)].powi(2) + m[(0, 2)].powi(2) + m[(1, 2)].powi(2);
        let diag = m[(0, 0)].powi(2) + m[(1, 1)].powi(2) + m[(2, 2)].powi(2);
        if !(off > 1e-30 * diag) {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            let apq = m[(p, q)];
            if apq == 0.0 {
                continue;
            }
            let theta = (m[(q, q)] - m[(p, p)]) / (2.0 * apq);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            let mut g = Matrix3::identity();
            g[(p, p)] = c;
            g[(q, q)] = c;
            g[(p, q)] = s;
            g[(q, p)] = -s;
            m = g.transpose() * m * g;
            v *= g;
        }
    }
    if v.determinant() < 0.0 {
        v.set_column(2, &(-v.column(2)));
    }
    (Vector3::new(m[(0, 0)], m[(1, 1)], m[(2, 2)]), v)
}

/// Mass properties of the torso with the head and arms welded at `q` (torso frame): total mass,
/// COM, and the inertia about that COM, Σ (Rᵢ Iᵢ Rᵢᵀ + mᵢ(‖dᵢ‖² 1 − dᵢ dᵢᵀ)) with dᵢ the offset of
/// link i's COM from the composite COM.
fn welded_torso(model: &RobotModel, kin: &KinematicsData, upper: &[usize]) -> MassProperties {
    let mut mass = model.links[0].mass;
    let mut moment = model.links[0].com * model.links[0].mass;
    for &l in upper {
        mass += model.links[l].mass;
        moment += kin.link_com[l] * model.links[l].mass;
    }
    let com = moment / mass;
    let mut inertia = Matrix3::zeros();
    for &l in std::iter::once(&0).chain(upper) {
        let link = &model.links[l];
        let r = kin.torso_from_link[l].rotation.matrix();
        let d = kin.link_com[l] - com;
        inertia += r * link.inertia * r.transpose()
            + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * link.mass;
    }
    mass_properties(&com, mass, &inertia)
}

/// The foot solid's vertices (ankle frame): the sole outline and the front contour, at the sole
/// and at `height` above it.
fn foot_solid_points(model: &RobotModel, foot: Foot, height: f64) -> Vec<DVec3> {
    let z0 = -model.foot_height;
    model
        .foot_outline(foot)
        .iter()
        .flat_map(|p| [DVec3::new(p.x, p.y, z0), DVec3::new(p.x, p.y, z0 + height)])
        .collect()
}

/// Builds the robot into `world` at posture `q`, with the sole of `support` as the world frame
/// (`world_from_torso` placing the torso). Returns the handles.
///
/// # Errors
/// A message if rapier refuses a joint or a shape (not expected for the NAO model).
pub(crate) fn build(
    world: &mut PhysicsWorld,
    model: &RobotModel,
    params: &PhysicsParams,
    q: &Joints,
    world_from_torso: &Pose,
    upper_articulated: bool,
) -> Result<RobotBodies, String> {
    let mut kin = KinematicsData::new();
    forward_kinematics(model, q, &mut kin);
    let simulated = |id: JointId| upper_articulated || is_leg(id);
    let upper_links: Vec<usize> = model
        .joints
        .iter()
        .filter(|j| !simulated(j.id))
        .map(|j| j.id.child_link())
        .collect();

    // Bodies.
    let mut bodies: [Option<RigidBodyHandle>; LINK_COUNT] = [None; LINK_COUNT];
    for (l, link) in model.links.iter().enumerate() {
        if upper_links.contains(&l) {
            continue;
        }
        let mprops = if l == 0 {
            welded_torso(model, &kin, &upper_links)
        } else {
            mass_properties(&link.com, link.mass, &link.inertia)
        };
        let body = RigidBodyBuilder::dynamic()
            .pose(pose(&(world_from_torso * kin.torso_from_link[l])))
            .additional_mass_properties(mprops)
            .can_sleep(false)
            .ccd_enabled(false);
        bodies[l] = Some(world.insert_body(body));
    }
    let torso = bodies[0].ok_or("the torso body is missing")?;

    // Joints, in tree order (each parent exists before its child).
    let mut handles = Vec::new();
    for joint in &model.joints {
        if !simulated(joint.id) {
            continue;
        }
        let (Some(parent), Some(child)) = (bodies[joint.parent], bodies[joint.id.child_link()])
        else {
            return Err(format!("{}: a body of the joint is missing", joint.id));
        };
        let revolute = RevoluteJointBuilder::new(vec3(&joint.axis.into_inner()))
            .local_anchor1(vec3(&joint.origin))
            .local_anchor2(DVec3::ZERO)
            .limits([joint.lower, joint.upper])
            .contacts_enabled(false);
        let handle = world
            .insert_multibody_joint(parent, child, revolute)
            .ok_or_else(|| format!("rapier refused the multibody joint {}", joint.id))?;
        handles.push((joint.id, handle, parent, child));
    }

    // The multibody and each joint's coordinate.
    let link_of = |world: &PhysicsWorld, body: RigidBodyHandle| {
        world.multibody_joints.rigid_body_link(body).copied()
    };
    let root = link_of(world, torso).ok_or("the torso is not in a multibody")?;
    let mut joints: [Option<JointDof>; JOINT_COUNT] = [None; JOINT_COUNT];
    let mut displacement = Vec::new();
    {
        let mb = world
            .multibody_joints
            .get_multibody(root.multibody)
            .ok_or("the multibody is missing")?;
        displacement.resize(mb.ndofs(), 0.0);
        for (id, _, parent, child) in &handles {
            let link = world
                .multibody_joints
                .rigid_body_link(*child)
                .ok_or("a link is not in the multibody")?;
            let dof = mb
                .link(link.id)
                .ok_or("a multibody link is missing")?
                .assembly_id();
            displacement[dof] = q[*id];
            joints[id.index()] = Some(JointDof {
                dof,
                link: link.id,
                body: *child,
                parent: *parent,
                axis: vec3(&model.joint(*id).axis.into_inner()),
            });
        }
    }
    let (Some(lhyp), Some(rhyp)) = (
        joints[JointId::LHipYawPitch.index()],
        joints[JointId::RHipYawPitch.index()],
    ) else {
        return Err("the HipYawPitch joints are missing".into());
    };
    {
        let mb = world
            .multibody_joints
            .get_multibody_mut(root.multibody)
            .ok_or("the multibody is missing")?;
        // q_RHipYawPitch = q_LHipYawPitch (revolute: the angle is the first angular coordinate).
        mb.add_dof_coupling(MultibodyDofCoupling {
            link1: lhyp.link,
            dof1: 0,
            axis1: 3,
            link2: rhyp.link,
            dof2: 0,
            axis2: 3,
            coeff: 1.0,
            offset: 0.0,
        });
        mb.apply_displacements(&displacement);
        mb.forward_kinematics(&world.bodies, true);
        mb.update_rigid_bodies(&mut world.bodies, true);
        // Servo damping (back-EMF) and reflected rotor inertia per simulated joint; the coupled
        // RHipYawPitch has no motor of its own.
        for (id, ..) in &handles {
            let Some(j) = joints[id.index()] else {
                continue;
            };
            if *id == JointId::RHipYawPitch {
                continue;
            }
            let joint = model.joint(*id);
            let n = gear_ratio(model, *id, params);
            mb.damping_mut()[j.dof] =
                params.servo.torque_scale * joint.stall_torque / joint.velocity_limit;
            mb.armature_mut()[j.dof] = params.servo.rotor_inertia * n * n;
        }
    }

    // Feet.
    let mut feet = Vec::with_capacity(2);
    for foot in [Foot::Left, Foot::Right] {
        let ankle = bodies[RobotModel::ankle_link(foot)].ok_or("a foot body is missing")?;
        let polygon = model.support_polygon_of(foot);
        let r = params.foot.contact_radius;
        let mut points = Vec::with_capacity(polygon.len());
        for v in &polygon {
            let sphere = ColliderBuilder::ball(r)
                .translation(DVec3::new(v.x, v.y, -model.foot_height + r))
                .density(0.0)
                .friction(params.foot.friction)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .restitution(0.0)
                .collision_groups(groups(SOLE_POINTS, GROUND));
            points.push(world.insert_collider(sphere, Some(ankle)));
        }
        let (own, other) = match foot {
            Foot::Left => (LEFT_FOOT, RIGHT_FOOT),
            Foot::Right => (RIGHT_FOOT, LEFT_FOOT),
        };
        let vertices = foot_solid_points(model, foot, params.foot.solid_height);
        let solid = ColliderBuilder::convex_hull(&vertices)
            .ok_or("the foot solid is degenerate")?
            .density(0.0)
            .friction(params.ball.friction)
            .restitution(0.0)
            .collision_groups(groups(own, other | BALL));
        let shape = solid.shape.clone();
        let solid = world.insert_collider(solid, Some(ankle));
        feet.push(FootColliders {
            body: ankle,
            points,
            polygon,
            solid,
            shape,
        });
    }
    let [left, right]: [FootColliders; 2] = feet
        .try_into()
        .map_err(|_| "two feet expected".to_string())?;
    let mut welded = Joints::ZERO;
    for j in JointId::ALL {
        if !simulated(j) {
            welded[j] = q[j];
        }
    }
    let ndofs = world
        .multibody_joints
        .get_multibody(root.multibody)
        .map_or(0, rapier3d_f64::prelude::Multibody::ndofs);
    Ok(RobotBodies {
        torso,
        multibody: root.multibody,
        joints,
        feet: [left, right],
        welded,
        upper_links,
        displacement: vec![0.0; ndofs],
    })
}

/// The torso's orientation and its centre of mass in its own frame (m) before a step, for
/// [`keep_root_com_on_its_velocity`].
pub(crate) fn root_before_step(world: &PhysicsWorld, robot: &RobotBodies) -> (DQuat, DVec3) {
    let torso = &world.bodies[robot.torso];
    (*torso.rotation(), torso.local_center_of_mass())
}

/// Puts the torso, the multibody's free root, back where its centre of mass moved with its
/// velocity in the step just taken; `before` is [`root_before_step`]'s.
///
/// rapier 0.36 treats every body's linear velocity as that of its centre of mass (the root's
/// children are moved by ω × (their COM − the root's COM)), but integrates the free root's
/// coordinates as its body origin moved with that velocity and turned about that origin
/// (`MultibodyJoint::integrate`). Where the root's COM is not at its origin — the NAO torso's is
/// 43 mm above it, 63 mm with the welded head and arms — every turn R₀ → R₁ of the torso then
/// moves the whole robot by (R₁ − R₀)·c that no force caused: the torso rolled 0.12 rad over
/// the support foot slid the robot, feet and all, 7.6 mm sideways whatever the friction, the
/// contact stiffness or the substep. Translating the root by (R₀ − R₁)·c after each step
/// leaves its COM displaced by exactly v·Δt and the velocities untouched.
pub(crate) fn keep_root_com_on_its_velocity(
    world: &mut PhysicsWorld,
    robot: &mut RobotBodies,
    (rotation_before, com_local): (DQuat, DVec3),
) {
    let rotation_after = *world.bodies[robot.torso].rotation();
    let shift = rotation_before * com_local - rotation_after * com_local;
    if shift.length_squared() == 0.0 {
        return;
    }
    let PhysicsWorld {
        bodies,
        colliders,
        multibody_joints,
        ..
    } = world;
    let Some(mb) = multibody_joints.get_multibody_mut(robot.multibody) else {
        return;
    };
    if robot.displacement.len() != mb.ndofs() || robot.displacement.len() < 3 {
        return;
    }
    robot.displacement.fill(0.0);
    // The free root's first three coordinates are its translation in the world frame.
    robot.displacement[0] = shift.x;
    robot.displacement[1] = shift.y;
    robot.displacement[2] = shift.z;
    mb.apply_displacements(&robot.displacement);
    mb.forward_kinematics(bodies, false);
    mb.update_rigid_bodies(bodies, true);
    bodies.propagate_modified_body_positions_to_colliders(colliders);
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)]
mod tests {
    use super::*;
    use kick_core::robot::posture::{StandParams, stand_posture};

    /// A robot floating in space with its knees and hip rolls driven hard against their stops:
    /// the same motion, bit for bit, with every limit constraint always in the solver and with
    /// them handed over only near a limit ([`guard_joint_limits`]).
    #[test]
    fn guarded_joint_limits_give_the_same_motion_bit_for_bit() {
        let model = RobotModel::nao_v6();
        let params = PhysicsParams::default();
        let stand = stand_posture(&model, &StandParams::default()).unwrap();
        let world_from_torso = Pose::identity();
        let run = |guard: bool| {
            let mut world = PhysicsWorld::new();
            world.integration_parameters.dt = 0.001;
            world.integration_parameters.contact_recycling = false;
            let robot = build(
                &mut world,
                &model,
                &params,
                &stand.q,
                &world_from_torso,
                false,
            )
            .unwrap();
            let mut reached = 0;
            for step in 0..1200 {
                for j in robot.joints.iter().flatten() {
                    world.bodies[j.body].reset_torques(false);
                    world.bodies[j.parent].reset_torques(false);
                }
                for (id, torque) in [
                    (JointId::LKneePitch, 8.0),
                    (JointId::RKneePitch, -8.0),
                    (JointId::LHipRoll, 10.0),
                    (JointId::RAnkleRoll, 10.0),
                ] {
                    let j = robot.joints[id.index()].unwrap();
                    let sign = if step < 600 { 1.0 } else { -1.0 };
                    let axis = *world.bodies[j.parent].rotation() * j.axis * (sign * torque);
                    world.bodies[j.body].add_torque(axis, false);
                    world.bodies[j.parent].add_torque(-axis, false);
                }
                if guard {
                    guard_joint_limits(&mut world, &robot, &model);
                }
                world.step();
                let mb = world
                    .multibody_joints
                    .get_multibody(robot.multibody)
                    .unwrap();
                for id in JointId::ALL {
                    if let Some(j) = robot.joints[id.index()] {
                        let q = mb.link(j.link).unwrap().joint().coords()[3];
                        let joint = model.joint(id);
                        if q < joint.lower + 1e-3 || q > joint.upper - 1e-3 {
                            reached += 1;
                        }
                    }
                }
            }
            let poses: Vec<_> = robot
                .joints
                .iter()
                .flatten()
                .map(|j| {
                    let b = &world.bodies[j.body];
                    (b.translation(), *b.rotation())
                })
                .collect();
            (poses, reached)
        };
        let (always, reached) = run(false);
        let (guarded, reached_guarded) = run(true);
        assert!(
            reached > 100,
            "the joints did not reach their limits ({reached} samples)"
        );
        assert_eq!(reached, reached_guarded);
        assert_eq!(always, guarded);
    }

    #[test]
    fn the_eigen_decomposition_reconstructs_every_link_inertia() {
        let model = RobotModel::nao_v6();
        for link in &model.links {
            let (values, vectors) = symmetric_eigen3(&link.inertia);
            let back = vectors * Matrix3::from_diagonal(&values) * vectors.transpose();
            assert!(
                (back - link.inertia).norm() < 1e-14 * link.inertia.norm(),
                "{}",
                link.name
            );
            assert!((vectors.transpose() * vectors - Matrix3::identity()).norm() < 1e-14);
            assert!((vectors.determinant() - 1.0).abs() < 1e-14);
            let mut sorted = values.as_slice().to_vec();
            sorted.sort_by(f64::total_cmp);
            let expected = link.inertia.symmetric_eigenvalues();
            let mut e = expected.as_slice().to_vec();
            e.sort_by(f64::total_cmp);
            for (a, b) in sorted.iter().zip(&e) {
                assert!((a - b).abs() < 1e-14 * b.abs().max(1e-12));
            }
        }
        // a diagonal matrix and a degenerate one
        let (l, v) = symmetric_eigen3(&Matrix3::from_diagonal(&Vector3::new(3.0, 1.0, 2.0)));
        assert_eq!(l, Vector3::new(3.0, 1.0, 2.0));
        assert_eq!(v, Matrix3::identity());
        let (l, _) = symmetric_eigen3(&Matrix3::identity());
        assert_eq!(l, Vector3::new(1.0, 1.0, 1.0));
    }
}
