//! The preview controller's side of a cycle: Kajita's multibody correction of the reference (a
//! kinematic rehearsal of the kick), and the placement of the torso so that the whole-body COM
//! follows the controller's COM plan (Newton's method on the COM).

use super::foot_path::{FootRaise, kick_sole_target, nominal_lowering};
use super::{EngineError, KickParams, Phase, PhasePlan};
use crate::Foot;
use crate::control::preview::{PreviewAxis, PreviewGains};
use crate::dynamics::{JointState, ZmpWorkspace, zmp};
use crate::robot::ik::{IkMode, stance_ik};
use crate::robot::joint::{JointId, Joints};
use crate::robot::kinematics::{Pose, UPPER_CHAINS, legs_mass_moment, upper_body_mass_moment};
use crate::robot::model::RobotModel;
use crate::robot::posture::{PostureError, Stance};
use crate::trajectory::KickPlan;
use nalgebra::{Matrix3, Rotation3, Translation3, Vector2, Vector3};

/// Kajita's multibody correction Δ(s) = p_ID − p_cart-table of the rehearsed kick, sampled every
/// cycle of the kick clock s (time since the kick foot started moving), zero outside.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MultibodyCorrection {
    /// Sample spacing, s.
    pub dt: f64,
    /// Δ at s = i·dt, m.
    pub delta: Vec<Vector2<f64>>,
}

impl MultibodyCorrection {
    /// Δ at kick clock `s` (linear interpolation; zero before the kick, after it, or for `None`).
    #[must_use]
    pub fn at(&self, s: Option<f64>) -> Vector2<f64> {
        let Some(s) = s else {
            return Vector2::zeros();
        };
        if self.delta.is_empty() || !(s >= 0.0) {
            return Vector2::zeros();
        }
        let x = s / self.dt;
        // x ≥ 0 here, so truncation is the floor (without the library call `floor` is on
        // baseline x86-64).
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let i = x as usize;
        if i + 1 >= self.delta.len() {
            return if i + 1 == self.delta.len() {
                self.delta[i]
            } else {
                Vector2::zeros()
            };
        }
        #[allow(clippy::cast_precision_loss)]
        let w = x - i as f64;
        self.delta[i] * (1.0 - w) + self.delta[i + 1] * w
    }
}

/// The preview controller's state: gains, per-axis COM plan, torso placement solver.
#[derive(Clone, Debug)]
pub(super) struct PreviewState {
    pub(super) gains: PreviewGains,
    pub(super) axes: [PreviewAxis; 2],
    pub(super) correction: MultibodyCorrection,
    pub(super) schedule: Vec<(Phase, f64)>,
    pub(super) window: Vec<Vector2<f64>>,
    pub(super) window_x: Vec<f64>,
    pub(super) window_y: Vec<f64>,
    /// Torso positions in the support frame of the last solutions, m.
    pub(super) torso: TorsoTrack,
    /// Inverse of ∂COM/∂torso at the stand posture.
    pub(super) jacobian_inv: Matrix3<f64>,
}

/// One pass of Kajita's multibody correction: the kick from N cycles before the strike-out to
/// the end of the lowering, rehearsed kinematically with the preview controller tracking the
/// reference corrected by the current `state.correction` (the controller's own model ZMP as the
/// measurement), its COM plan placed by the torso solver; then Δ = p_ID − p_cart-table of the
/// rehearsed commanded motion (velocities and accelerations by central differences).
#[expect(
    clippy::too_many_arguments,
    reason = "the rehearsal reads the whole kick: model, parameters, path, phases, stance, gains"
)]
pub(super) fn rehearse(
    model: &RobotModel,
    params: &KickParams,
    plan: &KickPlan,
    raise: &FootRaise,
    phases: &PhasePlan,
    support: Foot,
    stand: &Stance,
    state: &PreviewState,
) -> MultibodyCorrection {
    let dt = params.cycle_time;
    let gains = &state.gains;
    let n = gains.horizon();
    let target = phases.target_zmp;
    let kick_end = plan.duration() + nominal_lowering(params);
    // The reference at kick clock s, corrected.
    let reference = |s: f64| {
        if s > kick_end {
            phases.reference(Phase::ShiftBack, s - kick_end)
        } else {
            target - state.correction.at(Some(s))
        }
    };
    let foot_at = |s: f64| {
        let p = kick_sole_target(plan, params, raise, (s > 0.0).then(|| s.min(kick_end)), 0.0);
        Pose::from_parts(Translation3::from(p), Rotation3::identity())
    };
    let mut axes = [
        PreviewAxis::at_rest(target.x),
        PreviewAxis::at_rest(target.y),
    ];
    // Through the kick the torso is rolled over the support foot (its ramp, like the arm's, is
    // over by the end of the shift).
    let rotation = crate::robot::posture::rolled_towards(
        &stand.support_from_torso(support).rotation,
        support,
        params.torso_roll,
    );
    let mut torso = state.torso;
    // Through the kick the support arm is raised (its ramp is over by the end of the shift).
    let mut q = super::arms::with_support_arm_raised(&stand.q, support, &params.arms, 1.0);
    let mut window_x = vec![0.0; n];
    let mut window_y = vec![0.0; n];
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let cycles = n + (kick_end / dt).ceil() as usize + 2;
    let mut postures = Vec::with_capacity(cycles);
    #[allow(clippy::cast_precision_loss)]
    let s0 = -(n as f64) * dt;
    for k in 0..cycles {
        #[allow(clippy::cast_precision_loss)]
        let s = s0 + k as f64 * dt;
        for j in 0..n {
            #[allow(clippy::cast_precision_loss)]
            let w = reference(s + (j as f64 + 1.0) * dt);
            window_x[j] = w.x;
            window_y[j] = w.y;
        }
        let now = reference(s);
        let measured = Vector2::new(axes[0].zmp(gains), axes[1].zmp(gains));
        axes[0].step(gains, measured.x, now.x, &window_x);
        axes[1].step(gains, measured.y, now.y, &window_y);
        let c = Vector3::new(axes[0].x[0], axes[1].x[0], params.stand.com_height);
        place_torso(
            model,
            support,
            &rotation,
            &foot_at(s + dt),
            &c,
            &mut torso,
            &state.jacobian_inv,
            &mut q,
        );
        postures.push(q);
    }
    // Posture k is commanded for kick clock s0 + (k + 1)·dt.
    let mut ws = ZmpWorkspace::new(model);
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let samples = (kick_end / dt).ceil() as usize + 1;
    let mut delta = vec![Vector2::zeros(); samples];
    for (i, d) in delta.iter_mut().enumerate() {
        let k = i + n - 1; // s0 + (k + 1) dt = i·dt
        if k == 0 || k + 1 >= postures.len() {
            continue;
        }
        let mut s = JointState::at_rest(postures[k]);
        for j in JointId::ALL {
            let (a, b, c) = (postures[k - 1][j], postures[k][j], postures[k + 1][j]);
            s.qd[j] = (c - a) / (2.0 * dt);
            s.qdd[j] = (c - 2.0 * b + a) / (dt * dt);
        }
        if let Ok(r) = zmp(model, &mut ws, support, &s)
            && let Some(p) = r.zmp
        {
            *d = p - r.zmp_cart_table;
        }
    }
    MultibodyCorrection { dt, delta }
}

/// Torso pose in the support frame for position `torso` and orientation `rotation`.
pub(super) fn torso_pose(torso: &Vector3<f64>, rotation: &Rotation3<f64>) -> Pose {
    Pose::from_parts(Translation3::from(*torso), *rotation)
}

/// The whole-body COM (support frame) with the torso at `torso`, both legs from IK; writes the leg
/// angles into `q`. `upper` is Σ m c of the torso, head and arms in the torso frame
/// ([`crate::robot::kinematics::upper_body_mass_moment`]), which the legs do not change. Returns
/// whether IK clamped.
#[allow(clippy::too_many_arguments)]
pub(super) fn com_with_torso(
    model: &RobotModel,
    support: Foot,
    rotation: &Rotation3<f64>,
    kick_sole: &Pose,
    torso: &Vector3<f64>,
    upper: &Vector3<f64>,
    q: &mut Joints,
) -> (Vector3<f64>, bool) {
    let pose = torso_pose(torso, rotation);
    let clamped = match stance_ik(model, support, &pose, kick_sole, IkMode::Clamp) {
        Ok(sol) => {
            sol.write(q);
            sol.clamped()
        }
        Err(_) => true,
    };
    let moment = upper + legs_mass_moment(model, q);
    let com = moment / model.total_mass();
    ((pose * nalgebra::Point3::from(com)).coords, clamped)
}

/// The last three torso positions the solver found, newest first, for its starting guess.
#[derive(Clone, Copy, Debug)]
pub(super) struct TorsoTrack {
    pub(super) recent: [Vector3<f64>; 3],
    pub(super) len: usize,
    /// The head and arm angles of the last call and their Σ m c (torso frame), reused while
    /// they do not change (the arms hold still unless they counter-rotate).
    pub(super) upper: Option<([f64; UPPER_JOINTS], Vector3<f64>)>,
}

/// Number of head and arm joints ([`UPPER_CHAINS`]).
pub(super) const UPPER_JOINTS: usize = 12;

const _: () =
    assert!(UPPER_CHAINS[0].len() + UPPER_CHAINS[1].len() + UPPER_CHAINS[2].len() == UPPER_JOINTS);

impl TorsoTrack {
    /// A track that starts at `torso`.
    pub(super) const fn at(torso: Vector3<f64>) -> Self {
        Self {
            recent: [torso; 3],
            len: 1,
            upper: None,
        }
    }

    /// Σ m c of the torso, head and arms at `q` (torso frame), from the cache when the head and
    /// arm angles are bit-for-bit those of the last call.
    fn upper_moment(&mut self, model: &RobotModel, q: &Joints) -> Vector3<f64> {
        let mut angles = [0.0; UPPER_JOINTS];
        for (a, id) in angles
            .iter_mut()
            .zip(UPPER_CHAINS.iter().copied().flatten())
        {
            *a = q[*id];
        }
        if let Some((cached, moment)) = &self.upper
            && cached
                .iter()
                .zip(&angles)
                .all(|(a, b)| a.to_bits() == b.to_bits())
        {
            return *moment;
        }
        let moment = upper_body_mass_moment(model, q);
        self.upper = Some((angles, moment));
        moment
    }

    /// The starting guess: the quadratic through the last three solutions extrapolated one cycle,
    /// 3t₁ − 3t₂ + t₃ (exact for a torso path of constant second difference; with fewer
    /// solutions the linear 2t₁ − t₂ or the last one).
    fn guess(&self) -> Vector3<f64> {
        let [t1, t2, t3] = self.recent;
        match self.len {
            0 | 1 => t1,
            2 => 2.0 * t1 - t2,
            _ => 3.0 * (t1 - t2) + t3,
        }
    }

    /// Records a solution.
    fn push(&mut self, torso: Vector3<f64>) {
        self.recent = [torso, self.recent[0], self.recent[1]];
        self.len = (self.len + 1).min(3);
    }
}

/// Newton's method (chord variant with a fixed Jacobian) on the torso position so that the
/// whole-body COM reaches `com` (support frame) within 10 µm (far below the ZMP errors that
/// matter); started at the track's extrapolation of the previous solutions and recording the new
/// one, the legs of the final torso position in `q`. Returns whether IK had to clamp.
#[allow(clippy::too_many_arguments)]
pub(super) fn place_torso(
    model: &RobotModel,
    support: Foot,
    rotation: &Rotation3<f64>,
    kick_sole: &Pose,
    com: &Vector3<f64>,
    track: &mut TorsoTrack,
    jacobian_inv: &Matrix3<f64>,
    q: &mut Joints,
) -> bool {
    let upper = track.upper_moment(model, q);
    let mut clamped = false;
    let mut torso = track.guess();
    for _ in 0..10 {
        let (c, cl) = com_with_torso(model, support, rotation, kick_sole, &torso, &upper, q);
        clamped = cl;
        let residual = com - c;
        if residual.norm() < 1e-5 {
            break;
        }
        torso += jacobian_inv * residual;
    }
    track.push(torso);
    clamped
}

/// (∂COM/∂torso)⁻¹ at the stand posture, by central differences (h = 1 mm).
pub(super) fn com_jacobian_inverse(
    model: &RobotModel,
    stand: &Stance,
    support: Foot,
    support_from_torso: &Pose,
    kick_sole: &Vector3<f64>,
) -> Result<Matrix3<f64>, EngineError> {
    let mut q = stand.q;
    let upper = upper_body_mass_moment(model, &q);
    let kick = Pose::from_parts(Translation3::from(*kick_sole), Rotation3::identity());
    let rotation = support_from_torso.rotation;
    let base = support_from_torso.translation.vector;
    let h = 1e-3;
    let mut j = Matrix3::zeros();
    for k in 0..3 {
        let mut e = Vector3::zeros();
        e[k] = h;
        let (plus, _) = com_with_torso(
            model,
            support,
            &rotation,
            &kick,
            &(base + e),
            &upper,
            &mut q,
        );
        let (minus, _) = com_with_torso(
            model,
            support,
            &rotation,
            &kick,
            &(base - e),
            &upper,
            &mut q,
        );
        j.set_column(k, &((plus - minus) / (2.0 * h)));
    }
    j.try_inverse()
        .ok_or(EngineError::Posture(PostureError::LeanFailed {
            x: base.x,
            y: base.y,
            support,
            error: f64::INFINITY,
        }))
}
