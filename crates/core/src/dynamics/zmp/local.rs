//! The classical recursive Newton–Euler of [`super::zmp`] in each link's own frame (Luh,
//! Walker & Paul 1980; Featherstone 2008 §5.3), rooted at the support ankle: ω, ω̇ and the
//! origin's acceleration outwards, the body forces and moments, then the subtree sums inwards,
//! each step a rotation about one coordinate axis ([`super::edge`]).

use super::edge::{CoordinateFrame, EdgeFrame, GeneralFrame};
use super::{
    DynamicsError, EdgeAxis, GRAVITY, JointState, RootedTree, ZmpResult, ZmpWorkspace, zmp_result,
};
use crate::Foot;
use crate::robot::joint::{JOINT_COUNT, LINK_COUNT};
use crate::robot::model::{Joint, RobotModel};
use nalgebra::Vector3;

/// Per-link quantities of the body-frame Newton–Euler pass of [`super::zmp`], each in its own link's
/// frame.
#[derive(Clone, Debug)]
pub(super) struct LocalFrames {
    pub(super) sin: [f64; JOINT_COUNT],
    pub(super) cos: [f64; JOINT_COUNT],
    /// Angular velocity ω, rad/s.
    pub(super) omega: [Vector3<f64>; LINK_COUNT],
    /// Angular acceleration ω̇, rad/s².
    pub(super) omega_dot: [Vector3<f64>; LINK_COUNT],
    /// Linear acceleration of the link origin (gravity included as a base acceleration), m/s².
    pub(super) accel: [Vector3<f64>; LINK_COUNT],
    /// Origin of the link in its rooted parent's frame, m.
    pub(super) offset: [Vector3<f64>; LINK_COUNT],
    /// Force on the link's subtree (its rate of change of momentum), N.
    pub(super) force: [Vector3<f64>; LINK_COUNT],
    /// Moment about the link origin of the same, N·m.
    pub(super) moment: [Vector3<f64>; LINK_COUNT],
    /// Σ m c of the subtree about the link origin, kg·m.
    pub(super) mass_moment: [Vector3<f64>; LINK_COUNT],
    /// Mass of the subtree, kg.
    pub(super) mass: [f64; LINK_COUNT],
}

impl LocalFrames {
    pub(super) const fn new() -> Self {
        let z = Vector3::new(0.0, 0.0, 0.0);
        Self {
            sin: [0.0; JOINT_COUNT],
            cos: [0.0; JOINT_COUNT],
            omega: [z; LINK_COUNT],
            omega_dot: [z; LINK_COUNT],
            accel: [z; LINK_COUNT],
            offset: [z; LINK_COUNT],
            force: [z; LINK_COUNT],
            moment: [z; LINK_COUNT],
            mass_moment: [z; LINK_COUNT],
            mass: [0.0; LINK_COUNT],
        }
    }
}

/// The three passes of [`super::zmp`] for `state` on `support`: afterwards `ws.local` holds every
/// link's motion and its subtree's force and moment (each in the link's axes).
pub(super) fn newton_euler(
    model: &RobotModel,
    ws: &mut ZmpWorkspace,
    support: Foot,
    state: &JointState,
) -> Result<(), DynamicsError> {
    state.validate()?;
    let tree = match support {
        Foot::Left => &ws.trees[0],
        Foot::Right => &ws.trees[1],
    };
    let l = &mut ws.local;
    crate::math::sin_cos_array(&state.q.0, &mut l.sin, &mut l.cos);
    // Root: the support ankle link, at rest, its axes those of the sole frame; gravity as the
    // base acceleration (0, 0, g).
    let root = tree.order[0];
    l.omega[root] = Vector3::zeros();
    l.omega_dot[root] = Vector3::zeros();
    l.accel[root] = Vector3::new(0.0, 0.0, GRAVITY);
    outward_pass(model, tree, l, state);
    body_terms(model, l);
    inward_pass(model, tree, l);
    Ok(())
}

/// The ground wrench about the sole origin, the ZMP and the COM after [`newton_euler`].
pub(super) fn ground_wrench(model: &RobotModel, ws: &ZmpWorkspace, support: Foot) -> ZmpResult {
    let l = &ws.local;
    let root = ws.tree(support).order[0];
    // From the ankle origin to the sole origin, `foot_height` below it on the ankle's z axis.
    let up = Vector3::new(0.0, 0.0, model.foot_height);
    let f = l.force[root];
    let n = l.moment[root] + up.cross(&f);
    let com = l.mass_moment[root] * (1.0 / l.mass[root]) + up;
    zmp_result(model, f, n, com)
}

// The three passes of [`super::zmp`] are separate functions: inlined into one body they compile to
// about 3 % more instructions (register pressure), as measured with callgrind.

/// [`super::zmp`]'s outward pass: ω, ω̇ and the origin acceleration of every link in its own axes.
#[inline(never)]
fn outward_pass(model: &RobotModel, tree: &RootedTree, l: &mut LocalFrames, state: &JointState) {
    // Outwards, for the edge P → C with x_P = d + E x_C, E = R(a, τθ) and τ = ±1 (reversed on
    // the support leg), in P's axes: ω_C = ω_P + τ a θ̇, ω̇_C = ω̇_P + τ a θ̈ + ω_P × τ a θ̇. The
    // joint axis passes through C's origin (d = o) when τ = +1, so that point moves with P:
    // a_C = a_P + ω̇_P × d + ω_P × (ω_P × d); when τ = −1 it passes through P's origin
    // (d = −E o), which then moves with C: a_C = a_P + ω̇_C × d + ω_C × (ω_C × d). Then into C's
    // axes by Eᵀ. Each edge runs code specialised for its axis ([`EdgeFrame`]).
    for &k in &tree.order[1..] {
        let id = tree.joint[k];
        let j = model.joint(id);
        let (s, c) = (l.sin[id.index()], l.cos[id.index()]);
        let (qd, qdd) = (state.qd[id], state.qdd[id]);
        with_edge_frame!(tree.axis[k], j, s, c, |e| outward_edge(
            e, tree, l, k, j, qd, qdd
        ));
    }
}

/// One edge of [`outward_pass`] into link `k`.
#[inline]
fn outward_edge<E: EdgeFrame>(
    e: &E,
    tree: &RootedTree,
    l: &mut LocalFrames,
    k: usize,
    j: &Joint,
    qd: f64,
    qdd: f64,
) {
    let p = tree.parent[k];
    let (wp, wdp, ap) = (l.omega[p], l.omega_dot[p], l.accel[p]);
    let (w, wd) = e.add_joint_motion(&wp, &wdp, qd, qdd);
    let (d, a) = if tree.at_origin[k] {
        (Vector3::zeros(), ap)
    } else if tree.sign[k] > 0.0 {
        let d = j.origin;
        (d, ap + wdp.cross(&d) + wp.cross(&wp.cross(&d)))
    } else {
        let d = -e.apply(&j.origin);
        (d, ap + wd.cross(&d) + w.cross(&w.cross(&d)))
    };
    l.omega[k] = e.apply_transpose(&w);
    l.omega_dot[k] = e.apply_transpose(&wd);
    l.accel[k] = e.apply_transpose(&a);
    l.offset[k] = d;
}

/// [`super::zmp`]'s body terms: each link's force and moment about its origin, in its own axes.
#[inline(never)]
fn body_terms(model: &RobotModel, l: &mut LocalFrames) {
    // Body terms in each link's axes, about its origin: a_c = a + ω̇ × c + ω × (ω × c),
    // f = m a_c, n = Ī ω̇ + ω × Ī ω + c × f.
    for (i, link) in model.links.iter().enumerate() {
        let (w, wd) = (&l.omega[i], &l.omega_dot[i]);
        let c = &link.com;
        let a_c = l.accel[i] + wd.cross(c) + w.cross(&w.cross(c));
        let f = a_c * link.mass;
        l.force[i] = f;
        l.moment[i] = link.inertia * wd + w.cross(&(link.inertia * w)) + c.cross(&f);
        l.mass_moment[i] = c * link.mass;
        l.mass[i] = link.mass;
    }
}

/// [`super::zmp`]'s inward pass: the subtree forces, moments and mass moments summed into the root.
#[inline(never)]
fn inward_pass(model: &RobotModel, tree: &RootedTree, l: &mut LocalFrames) {
    // Inwards: f_P += E f_C, n_P += E n_C + d × E f_C, (Σmc)_P += E (Σmc)_C + d m_C,
    // m_P += m_C.
    for &k in tree.order[1..].iter().rev() {
        let id = tree.joint[k];
        let (s, c) = (l.sin[id.index()], l.cos[id.index()]);
        let j = model.joint(id);
        with_edge_frame!(tree.axis[k], j, s, c, |e| inward_edge(e, tree, l, k));
    }
}

/// One edge of [`inward_pass`] from link `k` into its parent.
#[inline]
fn inward_edge<E: EdgeFrame>(e: &E, tree: &RootedTree, l: &mut LocalFrames, k: usize) {
    let p = tree.parent[k];
    let d = l.offset[k];
    let f = e.apply(&l.force[k]);
    let n = e.apply(&l.moment[k]);
    let mc = e.apply(&l.mass_moment[k]);
    l.force[p] += f;
    l.mass[p] += l.mass[k];
    if tree.at_origin[k] {
        l.moment[p] += n;
        l.mass_moment[p] += mc;
    } else {
        l.moment[p] += n + d.cross(&f);
        l.mass_moment[p] += mc + d * l.mass[k];
    }
}
