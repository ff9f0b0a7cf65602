//! The ZMP by inverse dynamics and its analytic derivatives (paper Section 3.1, eqs. 8–10).
//!
//! **Problem.** The support foot stands still on the ground, so it is the root of the kinematic
//! tree and its sole frame (origin on the ground below the ankle, x forward, y left, z up) is an
//! inertial frame. For joint angles q, velocities q̇ and accelerations q̈ find the wrench (n, f) the
//! ground exerts on the support foot, about the sole origin, and the ZMP
//!
//! p = (−n_y / f_z, n_x / f_z)                                                (eq. 8)
//!
//! (the paper writes it with the robot's torque τ = −n).
//!
//! **Method** (aggregated Newton–Euler, Fang & Pollard 2003). All spatial quantities are in one
//! inertial frame and about its origin (see [`super::spatial`]): the support frame itself, whose
//! link poses the forward pass builds edge by edge from the support ankle outwards, so no
//! whole-body forward kinematics and no change of frame of the results is needed. With the tree
//! rooted at the support foot, link k reached through joint j with signed motion axis Sⱼ (the axis reverses on the
//! support leg, whose joints are traversed from child to parent), velocities and accelerations run
//! from the root outwards,
//!
//! v_k = v_λ + Sⱼ q̇ⱼ,   a_k = a_λ + Sⱼ q̈ⱼ + v_λ × Sⱼ q̇ⱼ,   a_root = (0; 0, 0, g)
//!
//! (gravity as a base acceleration −g), and since only the root wrench is needed no joint forces
//! are propagated back: it is the sum of the body wrenches f_k = I_k a_k + v_k ×* I_k v_k.
//!
//! **Derivatives** (eq. 9), per joint j, with the subtree of j (the links beyond j from the root)
//! aggregated from the leaves: composite inertia I^C, momentum h = Σ I_k v_k, wrench F = Σ f_k and
//! B = Σ I_k crm(v_k) (6×6; only its symmetric part B + Bᵀ is needed and aggregated), and
//! ψⱼ = v_λ × Sⱼ:
//!
//! ∂W/∂q̈ⱼ = I^C Sⱼ
//! ∂W/∂q̇ⱼ = 2 I^C ψⱼ − B Sⱼ − Bᵀ Sⱼ + Sⱼ ×* h
//! ∂W/∂qⱼ  = Sⱼ ×* F + I^C (a_λ × Sⱼ) − B ψⱼ − Bᵀ ψⱼ − I^C (ψⱼ × v_λ) + ψⱼ ×* h
//!
//! (derived by perturbing the subtree's motion: a change of qⱼ moves it rigidly about Sⱼ, except
//! that its velocities also change by ψⱼ and its accelerations by a_λ × Sⱼ + ψⱼ × (v_k − v_λ)).
//! The ZMP derivatives follow by the quotient rule (eq. 10). The two HipYawPitch joints are one
//! degree of freedom: their columns are added.
//!
//! **Two implementations.** [`zmp`] alone runs the classical recursive Newton–Euler in each
//! link's own frame instead (Luh, Walker & Paul 1980; Featherstone 2008 §5.3), rooted at the
//! support ankle: ω, ω̇ and the origin's acceleration outwards, then the body forces
//! f = m a_c and moments Ī ω̇ + ω × Ī ω + c × f inwards, each step a rotation about one
//! coordinate axis, without the whole-body forward kinematics. [`zmp_with_derivatives`] needs the
//! subtree aggregates of the spatial form above. The two agree to rounding (tested) and both
//! agree with Pinocchio's RNEA (committed fixtures).
//!
//! Cost: O(n) for the ZMP, O(n) 6×6 operations for all derivatives; no allocation.

use super::spatial::{Force, Inertia, Motion, VelocityProduct};
use crate::Foot;
use crate::display::Num;
use crate::robot::joint::{DOF_COUNT, JOINT_COUNT, JointId, Joints, LINK_COUNT};
use crate::robot::model::{AxisKind, Joint, RobotModel};
use nalgebra::{Matrix3, Vector2, Vector3};
use serde::{Deserialize, Serialize};

/// Standard gravity, m/s² (the value of the paper's sources and of Kajita et al. 2003).
pub const GRAVITY: f64 = 9.81;

/// The independent degrees of freedom: every joint except RHipYawPitch, which follows
/// LHipYawPitch.
pub const DOF_JOINTS: [JointId; DOF_COUNT] = {
    let mut out = [JointId::HeadYaw; DOF_COUNT];
    let mut i = 0;
    let mut k = 0;
    while i < JOINT_COUNT {
        let j = JointId::ALL[i];
        if !matches!(j, JointId::RHipYawPitch) {
            out[k] = j;
            k += 1;
        }
        i += 1;
    }
    out
};

/// Index of `joint`'s degree of freedom in [`DOF_JOINTS`] (RHipYawPitch shares LHipYawPitch's).
#[must_use]
pub const fn dof_index(joint: JointId) -> usize {
    let i = joint.index();
    let r = JointId::RHipYawPitch.index();
    if i < r {
        i
    } else if i == r {
        JointId::LHipYawPitch.index()
    } else {
        i - 1
    }
}

/// Errors of the dynamics computations.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DynamicsError {
    /// A joint value is NaN or infinite.
    #[error("{quantity} of {joint} is {}: joint states must be finite", Num(*.value))]
    NonFinite {
        /// "angle", "velocity" or "acceleration".
        quantity: &'static str,
        /// The joint.
        joint: JointId,
        /// The value.
        value: f64,
    },
    /// RHipYawPitch differs from LHipYawPitch (they are one motor).
    #[error(
        "{quantity} of RHipYawPitch ({}) differs from LHipYawPitch ({}): the two joints share one motor, give equal values", Num(*.right), Num(*.left)
    )]
    Decoupled {
        /// "angle", "velocity" or "acceleration".
        quantity: &'static str,
        /// LHipYawPitch value.
        left: f64,
        /// RHipYawPitch value.
        right: f64,
    },
}

/// Joint angles, velocities and accelerations (rad, rad/s, rad/s²).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct JointState {
    /// Angles q.
    pub q: Joints,
    /// Velocities q̇.
    pub qd: Joints,
    /// Accelerations q̈.
    pub qdd: Joints,
}

impl JointState {
    /// A static state at angles `q`.
    #[must_use]
    pub fn at_rest(q: Joints) -> Self {
        Self {
            q,
            qd: Joints::ZERO,
            qdd: Joints::ZERO,
        }
    }

    /// Checks finiteness and the HipYawPitch coupling (within 1e-9).
    ///
    /// # Errors
    /// [`DynamicsError::NonFinite`] or [`DynamicsError::Decoupled`].
    pub fn validate(&self) -> Result<(), DynamicsError> {
        // Fast path: x·0 is 0 for every finite x and NaN otherwise, so one sum over all values
        // tells whether any is non-finite; the loop below then names it.
        let mut probe = 0.0;
        for v in [&self.q, &self.qd, &self.qdd] {
            for x in v.0 {
                probe += x * 0.0;
            }
        }
        let coupled = [&self.q, &self.qd, &self.qdd]
            .iter()
            .all(|v| (v[JointId::LHipYawPitch] - v[JointId::RHipYawPitch]).abs() <= 1e-9);
        if probe == 0.0 && coupled {
            return Ok(());
        }
        for (quantity, v) in [
            ("angle", &self.q),
            ("velocity", &self.qd),
            ("acceleration", &self.qdd),
        ] {
            for (joint, value) in v.iter() {
                if !value.is_finite() {
                    return Err(DynamicsError::NonFinite {
                        quantity,
                        joint,
                        value,
                    });
                }
            }
            let (left, right) = (v[JointId::LHipYawPitch], v[JointId::RHipYawPitch]);
            if (left - right).abs() > 1e-9 {
                return Err(DynamicsError::Decoupled {
                    quantity,
                    left,
                    right,
                });
            }
        }
        Ok(())
    }
}

/// The result of one inverse-dynamics evaluation (support-foot frame, SI units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ZmpResult {
    /// Ground reaction force on the support foot f, N.
    pub force: Vector3<f64>,
    /// Ground reaction moment about the sole origin n, N·m.
    pub moment: Vector3<f64>,
    /// Whole-body COM, m.
    pub com: Vector3<f64>,
    /// Whole-body COM acceleration c̈ = f/m + g, m/s².
    pub com_acceleration: Vector3<f64>,
    /// ZMP (−n_y/f_z, n_x/f_z), m; `None` when f_z ≤ 0 (the foot would lift: no ZMP exists).
    pub zmp: Option<Vector2<f64>>,
    /// Cart-table ZMP c_xy − (c_z/g)·c̈_xy of the same state (eq. 17), m.
    pub zmp_cart_table: Vector2<f64>,
}

/// Derivatives of the ZMP (eq. 10) and of the ground wrench (eq. 9) with respect to each
/// degree of freedom's angle, velocity and acceleration, indexed like [`DOF_JOINTS`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZmpDerivatives {
    /// ∂p/∂qⱼ, m/rad.
    pub d_q: [Vector2<f64>; DOF_COUNT],
    /// ∂p/∂q̇ⱼ, m·s/rad.
    pub d_qd: [Vector2<f64>; DOF_COUNT],
    /// ∂p/∂q̈ⱼ, m·s²/rad.
    pub d_qdd: [Vector2<f64>; DOF_COUNT],
    /// ∂(n, f)/∂qⱼ.
    pub wrench_d_q: [Force; DOF_COUNT],
    /// ∂(n, f)/∂q̇ⱼ.
    pub wrench_d_qd: [Force; DOF_COUNT],
    /// ∂(n, f)/∂q̈ⱼ.
    pub wrench_d_qdd: [Force; DOF_COUNT],
}

impl Default for ZmpDerivatives {
    fn default() -> Self {
        Self {
            d_q: [Vector2::zeros(); DOF_COUNT],
            d_qd: [Vector2::zeros(); DOF_COUNT],
            d_qdd: [Vector2::zeros(); DOF_COUNT],
            wrench_d_q: [Force::ZERO; DOF_COUNT],
            wrench_d_qd: [Force::ZERO; DOF_COUNT],
            wrench_d_qdd: [Force::ZERO; DOF_COUNT],
        }
    }
}

impl ZmpDerivatives {
    /// ∂p/∂q of `joint` (RHipYawPitch gives the shared degree of freedom's total).
    #[must_use]
    pub fn d_q_of(&self, joint: JointId) -> Vector2<f64> {
        self.d_q[dof_index(joint)]
    }

    /// ∂p/∂q̇ of `joint`.
    #[must_use]
    pub fn d_qd_of(&self, joint: JointId) -> Vector2<f64> {
        self.d_qd[dof_index(joint)]
    }

    /// ∂p/∂q̈ of `joint`.
    #[must_use]
    pub fn d_qdd_of(&self, joint: JointId) -> Vector2<f64> {
        self.d_qdd[dof_index(joint)]
    }
}

/// The kinematic tree re-rooted at one support foot.
#[derive(Clone, Copy, Debug, PartialEq)]
struct RootedTree {
    /// Links in root-to-leaf order (root first).
    order: [usize; LINK_COUNT],
    /// Rooted parent of each link (the root points to itself).
    parent: [usize; LINK_COUNT],
    /// Joint connecting each link to its rooted parent (unused for the root).
    joint: [JointId; LINK_COUNT],
    /// +1 where the joint is traversed parent → child as in the model, −1 where reversed.
    sign: [f64; LINK_COUNT],
    /// The joint's axis kind with that sign applied (cached: every NAO version has the same
    /// axes).
    axis: [EdgeAxis; LINK_COUNT],
    /// Whether the joint sits at its parent's origin (offset o = 0, as for HipRoll after
    /// HipYawPitch): the edge then moves no origin and its translation terms vanish.
    at_origin: [bool; LINK_COUNT],
}

/// The signed axis τ a of a rooted-tree edge.
#[derive(Clone, Copy, Debug, PartialEq)]
enum EdgeAxis {
    /// τ a = κ eᵢ: (i, κ).
    Coordinate(usize, f64),
    /// Any other direction: τ.
    General(f64),
}

/// Evaluates `$body` with `$e` bound to the [`EdgeFrame`] of an edge whose signed axis is
/// `$axis` (of joint `$joint`, at sin θ = `$s`, cos θ = `$c`): one copy of `$body` specialised
/// for each axis kind, chosen once per edge.
macro_rules! with_edge_frame {
    ($axis:expr, $joint:expr, $s:expr, $c:expr, |$e:ident| $body:expr) => {
        match $axis {
            EdgeAxis::Coordinate(0, kappa) => {
                let $e = &CoordinateFrame::<0>::new(kappa, $s, $c);
                $body
            }
            EdgeAxis::Coordinate(1, kappa) => {
                let $e = &CoordinateFrame::<1>::new(kappa, $s, $c);
                $body
            }
            EdgeAxis::Coordinate(_, kappa) => {
                let $e = &CoordinateFrame::<2>::new(kappa, $s, $c);
                $body
            }
            EdgeAxis::General(tau) => {
                let $e = &GeneralFrame::new($joint.axis.into_inner() * tau, $s, $c);
                $body
            }
        }
    };
}

mod edge;
mod local;

use edge::{CoordinateFrame, EdgeFrame, GeneralFrame};
use local::{LocalFrames, ground_wrench, newton_euler};

impl RootedTree {
    fn new(model: &RobotModel, support: Foot) -> Self {
        let root = RobotModel::ankle_link(support);
        let mut tree = Self {
            order: [root; LINK_COUNT],
            parent: [root; LINK_COUNT],
            joint: [JointId::HeadYaw; LINK_COUNT],
            sign: [1.0; LINK_COUNT],
            axis: [EdgeAxis::General(1.0); LINK_COUNT],
            at_origin: [false; LINK_COUNT],
        };
        let mut visited = [false; LINK_COUNT];
        visited[root] = true;
        let (mut head, mut tail) = (0, 1);
        while head < tail {
            let link = tree.order[head];
            head += 1;
            for j in &model.joints {
                let child = j.id.child_link();
                let (next, sign) = if j.parent == link {
                    (child, 1.0)
                } else if child == link {
                    (j.parent, -1.0)
                } else {
                    continue;
                };
                if !visited[next] {
                    visited[next] = true;
                    tree.order[tail] = next;
                    tree.parent[next] = link;
                    tree.joint[next] = j.id;
                    tree.sign[next] = sign;
                    tree.axis[next] = match j.axis_kind {
                        AxisKind::X(a) => EdgeAxis::Coordinate(0, f64::from(a) * sign),
                        AxisKind::Y(a) => EdgeAxis::Coordinate(1, f64::from(a) * sign),
                        AxisKind::Z(a) => EdgeAxis::Coordinate(2, f64::from(a) * sign),
                        AxisKind::General => EdgeAxis::General(sign),
                    };
                    tree.at_origin[next] = j.origin == Vector3::zeros();
                    tail += 1;
                }
            }
        }
        tree
    }
}

/// Preallocated workspace of the ZMP computation for one model (it caches that model's tree
/// structure: which joints connect which links, their axis directions and which sit at their
/// parent's origin; use it with the model it was built from).
#[derive(Clone, Debug)]
pub struct ZmpWorkspace {
    trees: [RootedTree; 2],
    /// Rotation support_from_link of each link.
    rotation: [Matrix3<f64>; LINK_COUNT],
    /// Origin of each link in the support frame, m.
    origin: [Vector3<f64>; LINK_COUNT],
    axis: [Motion; LINK_COUNT],
    velocity: [Motion; LINK_COUNT],
    acceleration: [Motion; LINK_COUNT],
    inertia: [Inertia; LINK_COUNT],
    momentum: [Force; LINK_COUNT],
    wrench: [Force; LINK_COUNT],
    cross: [VelocityProduct; LINK_COUNT],
    local: LocalFrames,
}

impl ZmpWorkspace {
    /// A workspace for `model` (both support feet).
    #[must_use]
    pub fn new(model: &RobotModel) -> Self {
        Self {
            trees: [
                RootedTree::new(model, Foot::Left),
                RootedTree::new(model, Foot::Right),
            ],
            rotation: [Matrix3::identity(); LINK_COUNT],
            origin: [Vector3::new(0.0, 0.0, 0.0); LINK_COUNT],
            axis: [Motion::ZERO; LINK_COUNT],
            velocity: [Motion::ZERO; LINK_COUNT],
            acceleration: [Motion::ZERO; LINK_COUNT],
            inertia: [Inertia::ZERO; LINK_COUNT],
            momentum: [Force::ZERO; LINK_COUNT],
            wrench: [Force::ZERO; LINK_COUNT],
            cross: [VelocityProduct::ZERO; LINK_COUNT],
            local: LocalFrames::new(),
        }
    }

    const fn tree(&self, support: Foot) -> &RootedTree {
        match support {
            Foot::Left => &self.trees[0],
            Foot::Right => &self.trees[1],
        }
    }

    /// Forward pass in the support frame, outwards along the rooted tree: each link's pose
    /// (R_C = R_P E, and o_C = o_P + R_P d with E = R(a, τθ) and d the edge offset of
    /// [`zmp`]'s pass), its COM o + R c, its joint's spatial axis S = (u; o_axis × u) with
    /// u = R_P τ a through the joint's point o_axis (o_C when τ = +1, o_P when τ = −1), and the
    /// spatial velocity and acceleration (module docs) with gravity as the root acceleration
    /// (0; 0, 0, g). The root is the support ankle, `foot_height` above the sole origin with the
    /// sole's axes.
    fn forward(&mut self, model: &RobotModel, support: Foot, state: &JointState) {
        let tree = match support {
            Foot::Left => &self.trees[0],
            Foot::Right => &self.trees[1],
        };
        let l = &mut self.local;
        crate::math::sin_cos_array(&state.q.0, &mut l.sin, &mut l.cos);
        let root = tree.order[0];
        self.rotation[root] = Matrix3::identity();
        self.origin[root] = Vector3::new(0.0, 0.0, model.foot_height);
        self.velocity[root] = Motion::ZERO;
        self.acceleration[root] = Motion {
            angular: Vector3::zeros(),
            linear: Vector3::new(0.0, 0.0, GRAVITY),
        };
        for &k in &tree.order[1..] {
            let id = tree.joint[k];
            let j = model.joint(id);
            let p = tree.parent[k];
            let (s, c) = (l.sin[id.index()], l.cos[id.index()]);
            let (r_p, o_p) = (&self.rotation[p], self.origin[p]);
            let edge = (j, tree.at_origin[k], tree.sign[k]);
            let (r_c, o_c, u, through) =
                with_edge_frame!(tree.axis[k], j, s, c, |e| edge_pose(e, r_p, o_p, edge));
            self.rotation[k] = r_c;
            self.origin[k] = o_c;
            let s = Motion {
                angular: u,
                linear: through.cross(&u),
            };
            let (vp, ap) = (self.velocity[p], self.acceleration[p]);
            let (qd, qdd) = (state.qd[id], state.qdd[id]);
            self.axis[k] = s;
            self.velocity[k] = vp.add(&s.scale(qd));
            self.acceleration[k] = ap.add(&s.scale(qdd)).add(&vp.cross(&s).scale(qd));
        }
    }
    /// Each link's spatial inertia I_k (about the support origin), momentum I_k v_k, wrench
    /// I_k a_k + v_k ×* I_k v_k and velocity product I_k crm(v_k) + (I_k crm(v_k))ᵀ.
    fn link_terms(&mut self, model: &RobotModel) {
        for (i, link) in model.links.iter().enumerate() {
            let r = &self.rotation[i];
            let i_c = rotate_symmetric(r, &link.inertia);
            let inertia = Inertia::from_com(link.mass, &(self.origin[i] + r * link.com), &i_c);
            let v = self.velocity[i];
            let h = inertia.apply(&v);
            self.inertia[i] = inertia;
            self.momentum[i] = h;
            self.wrench[i] = inertia.apply(&self.acceleration[i]).add(&v.cross_force(&h));
            self.cross[i] = inertia.velocity_product(&v);
        }
    }

    /// The subtree sums of [`ZmpWorkspace::link_terms`], leaves → root.
    fn aggregate(&mut self, tree: &RootedTree) {
        for &k in tree.order[1..].iter().rev() {
            let p = tree.parent[k];
            self.inertia[p] = self.inertia[p].add(&self.inertia[k]);
            self.momentum[p] = self.momentum[p].add(&self.momentum[k]);
            self.wrench[p] = self.wrench[p].add(&self.wrench[k]);
            self.cross[p] = self.cross[p].add(&self.cross[k]);
        }
    }

    /// The wrench columns ∂W/∂qⱼ, ∂W/∂q̇ⱼ, ∂W/∂q̈ⱼ of the degrees of freedom in `dofs` (module
    /// docs), HipYawPitch summed; the ZMP columns outside `dofs` and of HipYawPitch zeroed.
    fn derivative_columns(&self, tree: &RootedTree, dofs: DofMask, out: &mut ZmpDerivatives) {
        // Every column is written below except those outside `dofs`, which are zeroed here, and
        // the shared HipYawPitch column, which its two joints add to.
        let hip = dof_index(JointId::LHipYawPitch);
        for d in 0..DOF_COUNT {
            if d == hip || !dofs.contains(d) {
                out.wrench_d_q[d] = Force::ZERO;
                out.wrench_d_qd[d] = Force::ZERO;
                out.wrench_d_qdd[d] = Force::ZERO;
                out.d_q[d] = Vector2::zeros();
                out.d_qd[d] = Vector2::zeros();
                out.d_qdd[d] = Vector2::zeros();
            }
        }
        for &k in &tree.order[1..] {
            let joint = tree.joint[k];
            let d = dof_index(joint);
            if !dofs.contains(d) {
                continue;
            }
            let p = tree.parent[k];
            let (s, vp, ap) = (self.axis[k], self.velocity[p], self.acceleration[p]);
            let (ic, h, f, b) = (
                &self.inertia[k],
                &self.momentum[k],
                &self.wrench[k],
                &self.cross[k],
            );
            // ψ = v_λ × S is also formed in the forward pass; storing it there measured more
            // instructions than recomputing it here (callgrind).
            let psi = vp.cross(&s);
            let d_qdd = ic.apply(&s);
            let ic_psi = ic.apply(&psi);
            let momentum_terms = b.momentum_terms(h);
            let d_qd = Force {
                moment: ic_psi.moment * 2.0,
                force: ic_psi.force * 2.0,
            }
            .add(&momentum_terms.apply(&s));
            // I^C (a_λ × S) − I^C (ψ × v_λ) as one product.
            let d_q = s
                .cross_force(f)
                .add(&ic.apply(&ap.cross(&s).sub(&psi.cross(&vp))))
                .add(&momentum_terms.apply(&psi));
            if d == hip {
                out.wrench_d_q[d] = out.wrench_d_q[d].add(&d_q);
                out.wrench_d_qd[d] = out.wrench_d_qd[d].add(&d_qd);
                out.wrench_d_qdd[d] = out.wrench_d_qdd[d].add(&d_qdd);
            } else {
                out.wrench_d_q[d] = d_q;
                out.wrench_d_qd[d] = d_qd;
                out.wrench_d_qdd[d] = d_qdd;
            }
        }
    }
}

/// The ground wrench, ZMP and cart-table ZMP of `state` standing on `support` (module docs).
///
/// # Errors
/// [`DynamicsError`] for non-finite or decoupled input.
pub fn zmp(
    model: &RobotModel,
    ws: &mut ZmpWorkspace,
    support: Foot,
    state: &JointState,
) -> Result<ZmpResult, DynamicsError> {
    newton_euler(model, ws, support, state)?;
    Ok(ground_wrench(model, ws, support))
}

/// R A Rᵀ for a symmetric A, computing the six distinct entries only.
#[inline]
fn rotate_symmetric(r: &Matrix3<f64>, a: &Matrix3<f64>) -> Matrix3<f64> {
    let t = r * a;
    let e =
        |i: usize, j: usize| t[(i, 0)] * r[(j, 0)] + t[(i, 1)] * r[(j, 1)] + t[(i, 2)] * r[(j, 2)];
    let (xy, xz, yz) = (e(0, 1), e(0, 2), e(1, 2));
    Matrix3::new(e(0, 0), xy, xz, xy, e(1, 1), yz, xz, yz, e(2, 2))
}

/// The pose of the child of one edge in the support frame from its parent's (R_P, o_P):
/// (R_C = R_P E, o_C, the joint axis u = R_P τ a and a point of it), for `edge` = (joint, at its
/// parent's origin, τ); see [`ZmpWorkspace::forward`].
#[inline]
fn edge_pose<E: EdgeFrame>(
    e: &E,
    r_p: &Matrix3<f64>,
    o_p: Vector3<f64>,
    (j, at_origin, tau): (&Joint, bool, f64),
) -> (Matrix3<f64>, Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let r_c = e.right_multiply(r_p);
    let u = e.axis_in(r_p);
    let (o_c, through) = if at_origin {
        (o_p, o_p)
    } else if tau > 0.0 {
        let o_c = o_p + r_p * j.origin;
        (o_c, o_c)
    } else {
        (o_p - r_c * j.origin, o_p)
    };
    (r_c, o_c, u, through)
}

/// The result for the ground wrench (f, n) about the sole origin and the COM `com`, all in the
/// support frame.
fn zmp_result(
    model: &RobotModel,
    f: Vector3<f64>,
    n: Vector3<f64>,
    com: Vector3<f64>,
) -> ZmpResult {
    let com_acceleration = f * (1.0 / model.total_mass()) + Vector3::new(0.0, 0.0, -GRAVITY);
    let zmp = (f.z > 0.0).then(|| {
        let inv_fz = 1.0 / f.z;
        Vector2::new(-n.y * inv_fz, n.x * inv_fz)
    });
    ZmpResult {
        force: f,
        moment: n,
        com,
        com_acceleration,
        zmp,
        zmp_cart_table: com.xy() - com_acceleration.xy() * (com.z / GRAVITY),
    }
}

/// A set of degrees of freedom (bit i = `DOF_JOINTS[i]`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct DofMask(pub u32);

impl DofMask {
    /// Every degree of freedom.
    pub const ALL: Self = Self((1 << DOF_COUNT) - 1);

    /// The degrees of freedom of `joints`.
    #[must_use]
    pub fn of(joints: &[JointId]) -> Self {
        Self(joints.iter().fold(0, |m, j| m | 1 << dof_index(*j)))
    }

    /// Whether DOF `i` is in the set.
    #[must_use]
    pub const fn contains(self, i: usize) -> bool {
        self.0 & (1 << i) != 0
    }
}

/// Like [`zmp`], and also all partial derivatives (eqs. 9–10) into `out`. When f_z ≤ 0 the ZMP
/// derivatives are set to zero (there is no ZMP); the wrench derivatives are still given.
///
/// # Errors
/// [`DynamicsError`] for non-finite or decoupled input.
pub fn zmp_with_derivatives(
    model: &RobotModel,
    ws: &mut ZmpWorkspace,
    support: Foot,
    state: &JointState,
    out: &mut ZmpDerivatives,
) -> Result<ZmpResult, DynamicsError> {
    zmp_with_derivatives_of(model, ws, support, state, DofMask::ALL, out)
}

/// Like [`zmp_with_derivatives`] for the degrees of freedom in `dofs` only (the others are left
/// zero), for callers that need a few columns, e.g. the LQR's joint pairs.
///
/// # Errors
/// [`DynamicsError`] for non-finite or decoupled input.
pub fn zmp_with_derivatives_of(
    model: &RobotModel,
    ws: &mut ZmpWorkspace,
    support: Foot,
    state: &JointState,
    dofs: DofMask,
    out: &mut ZmpDerivatives,
) -> Result<ZmpResult, DynamicsError> {
    state.validate()?;
    ws.forward(model, support, state);
    let tree = *ws.tree(support);
    ws.link_terms(model);
    ws.aggregate(&tree);
    let root = tree.order[0];
    let (total, composite) = (ws.wrench[root], ws.inertia[root]);
    let result = zmp_result(
        model,
        total.force,
        total.moment,
        composite.first_moment / composite.mass,
    );

    ws.derivative_columns(&tree, dofs, out);
    // Quotient rule (eq. 10): p = (−n_y, n_x)/f_z, so ∂p = (−∂n_y − p_x ∂f_z, ∂n_x − p_y ∂f_z)/f_z.
    let fz = result.force.z;
    if let Some(p) = result.zmp {
        let inv_fz = 1.0 / fz;
        let zmp_d = |dw: &Force| {
            let (dn, dfz) = (dw.moment, dw.force.z);
            Vector2::new((-dn.y - p.x * dfz) * inv_fz, (dn.x - p.y * dfz) * inv_fz)
        };
        for d in (0..DOF_COUNT).filter(|d| dofs.contains(*d)) {
            out.d_q[d] = zmp_d(&out.wrench_d_q[d]);
            out.d_qd[d] = zmp_d(&out.wrench_d_qd[d]);
            out.d_qdd[d] = zmp_d(&out.wrench_d_qdd[d]);
        }
    } else {
        for d in 0..DOF_COUNT {
            out.d_q[d] = Vector2::zeros();
            out.d_qd[d] = Vector2::zeros();
            out.d_qdd[d] = Vector2::zeros();
        }
    }
    Ok(result)
}

mod torque;
pub use torque::{joint_torques, shared_hip_yaw_pitch};

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    clippy::needless_range_loop,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss
)]
mod tests;
