//! The LQR balancer's side of a cycle (Section 3.2): its pair step, previewing the known
//! changes of its error ([`LqrParams::preview`]: the demanded ZMP's ramps from the phase plan,
//! and the shift of the ZMP the kick leg's weight makes along its planned path, rehearsed once at
//! the start with the support leg held in the lean over the support foot); then the support leg
//! from the pairs and the kick leg from inverse kinematics.
//!
//! [`LqrParams::preview`]: crate::control::lqr::LqrParams::preview

use super::foot_path::{FootRaise, kick_sole_target, nominal_lowering};
use super::prepare::with_arm_raised;
use super::{EngineError, KickParams, MultibodyCorrection, Phase, PhasePlan};
use crate::Foot;
use crate::control::lqr::LqrBalancer;
use crate::dynamics::ZmpDerivatives;
use crate::robot::ik::{IkMode, ankle_from_sole, leg_ik_with_hip_yaw_pitch, stance_ik};
use crate::robot::joint::{JointId, Joints};
use crate::robot::kinematics::{KinematicsData, Pose, forward_kinematics, leg_forward_kinematics};
use crate::robot::model::RobotModel;
use crate::robot::posture::{Stance, lean_posture};
use crate::trajectory::KickPlan;
use nalgebra::{Matrix6, Rotation3, SMatrix, Translation3, Vector2};

/// The workspace of the LQR's error preview, sized at the start for the horizon N.
#[derive(Clone, Debug)]
pub(super) struct ErrorPreview {
    /// d(s): the change of the ZMP the kick leg's weight makes at kick clock s (support
    /// frame), m.
    weight: MultibodyCorrection,
    /// (phase, time in phase) of the next N cycles.
    schedule: Vec<(Phase, f64)>,
    /// δₖ, k = 0 … N−1: the error's change from cycle k to k + 1 the pairs do not make, m.
    pub(super) increments: Vec<Vector2<f64>>,
    /// The Riccati recursion's N matrices.
    pub(super) riccati: Vec<Matrix6<f64>>,
    /// Their N − 1 gains.
    pub(super) gains: Vec<SMatrix<f64, 2, 6>>,
}

impl ErrorPreview {
    /// Rehearses the kick leg and sizes the workspace for `params.lqr.horizon` cycles.
    ///
    /// # Errors
    /// [`EngineError::Posture`] if the lean over the support foot is unreachable.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn new(
        model: &RobotModel,
        params: &KickParams,
        plan: &KickPlan,
        raise: &FootRaise,
        phases: &PhasePlan,
        support: Foot,
        stand: &Stance,
    ) -> Result<Self, EngineError> {
        let n = params.lqr.horizon;
        Ok(Self {
            weight: kick_leg_weight(model, params, plan, raise, phases, support, stand)?,
            schedule: vec![(Phase::ShiftToSupport, 0.0); n],
            increments: vec![Vector2::zeros(); n],
            riccati: vec![Matrix6::zeros(); n],
            gains: vec![SMatrix::zeros(); n.saturating_sub(1)],
        })
    }

    /// Fills [`Self::increments`] for a cycle `phase_time` into `phase` whose demanded ZMP is
    /// `p_ref`: δₖ = (d(s_{k+1}) − d(s_k)) − (p_d,k+1 − p_d,k), the future phases at their
    /// nominal durations ([`PhasePlan::schedule`]).
    pub(super) fn fill(
        &mut self,
        phases: &PhasePlan,
        phase: Phase,
        phase_time: f64,
        p_ref: &Vector2<f64>,
        dt: f64,
    ) {
        phases.schedule(phase, phase_time, dt, &mut self.schedule);
        let mut reference = *p_ref;
        let mut weight = self.weight.at(phases.kick_clock(phase, phase_time));
        for (delta, (ph, local)) in self.increments.iter_mut().zip(&self.schedule) {
            let r = phases.reference(*ph, *local);
            let d = self.weight.at(phases.kick_clock(*ph, *local));
            *delta = (d - weight) - (r - reference);
            reference = r;
            weight = d;
        }
    }
}

/// d(s) = c(s) − c(0): the ground projection of the whole-body COM (the ZMP at rest) of the
/// kick rehearsed kinematically, the torso held in the lean over the support foot at the ZMP
/// target (rolled by [`KickParams::torso_roll`], the support arm raised as through the kick), the
/// kick leg from inverse kinematics to the planned kick-sole path (the lowering at its nominal
/// length); sampled every cycle of the kick clock, zero outside the kick. Only the leg's weight:
/// the ZMP swings of its motion are fast against the pairs' non-minimum-phase response (the
/// cart-table zero), and previewing them made the LQR chase them (the fast kick's kick hip at
/// 1.4–1.6 × its effort limit on the physics plant).
fn kick_leg_weight(
    model: &RobotModel,
    params: &KickParams,
    plan: &KickPlan,
    raise: &FootRaise,
    phases: &PhasePlan,
    support: Foot,
    stand: &Stance,
) -> Result<MultibodyCorrection, EngineError> {
    let dt = params.cycle_time;
    let raised = with_arm_raised(stand, support, &params.arms);
    let lean = lean_posture(
        model,
        &raised,
        support,
        &phases.target_zmp,
        params.torso_roll,
    )?;
    let torso = lean.support_from_torso(support);
    let kick_end = plan.duration() + nominal_lowering(params);
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let samples = (kick_end / dt).ceil() as usize + 1;
    let mut kin = KinematicsData::new();
    let mut com_at = |s: f64| {
        let foot = kick_sole_target(plan, params, raise, (s > 0.0).then(|| s.min(kick_end)), 0.0);
        let sole = Pose::from_parts(Translation3::from(foot), Rotation3::identity());
        let mut q = lean.q;
        if let Ok(sol) = stance_ik(model, support, &torso, &sole, IkMode::Clamp) {
            sol.write(&mut q);
        }
        forward_kinematics(model, &q, &mut kin);
        kin.com_in_support(model, support).xy()
    };
    let rest = com_at(0.0);
    #[allow(clippy::cast_precision_loss)]
    let delta = (0..samples).map(|i| com_at(i as f64 * dt) - rest).collect();
    Ok(MultibodyCorrection { dt, delta })
}

/// The LQR balancer in the engine: its pair state, and its error preview where asked for.
#[derive(Clone, Debug)]
pub(super) struct LqrState {
    /// The pairs' angles, rates and accelerations.
    pub(super) pairs: LqrBalancer,
    /// The preview's workspace ([`LqrParams::preview`]).
    pub(super) preview: Option<ErrorPreview>,
}

impl LqrState {
    /// One pair step (eq. 15) for the error `error` = p − p_d at (phase, time in phase) `now`,
    /// whose demanded ZMP is `p_ref`, from the ZMP derivatives `d`: previewed
    /// ([`LqrBalancer::step_previewed`]) or the paper's ([`LqrBalancer::step`]).
    ///
    /// # Errors
    /// [`EngineError`] from the Riccati recursion (not for valid parameters).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn pair_step(
        &mut self,
        params: &KickParams,
        phases: &PhasePlan,
        now: (Phase, f64),
        error: &Vector2<f64>,
        p_ref: &Vector2<f64>,
        d: &ZmpDerivatives,
        support: Foot,
    ) -> Result<(), EngineError> {
        let dt = params.cycle_time;
        if let Some(preview) = &mut self.preview {
            preview.fill(phases, now.0, now.1, p_ref, dt);
            self.pairs.step_previewed(
                error,
                d,
                support,
                &params.lqr,
                dt,
                &preview.increments,
                &mut preview.riccati,
                &mut preview.gains,
            )?;
        } else {
            self.pairs.step(error, d, support, &params.lqr, dt)?;
        }
        Ok(())
    }

    /// The joint command: the stand posture's legs with the pairs added to the support leg,
    /// the support HipRoll (axis +x) turned by +s·`roll` — which leaves the leg below it where it
    /// is and turns the torso by Rₓ(−s·φ) ([`crate::robot::posture::torso_roll_towards`]) —, the
    /// head and arms as in `q`, and the kick leg by inverse kinematics to `support_from_kick_sole`
    /// from the torso that forward kinematics of the support leg gives. Writes `q`; returns
    /// whether the kick leg's IK clamped.
    ///
    /// # Errors
    /// [`EngineError`] if the kick leg's IK fails outright.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn command(
        &self,
        model: &RobotModel,
        params: &KickParams,
        stand: &Joints,
        support: Foot,
        roll: f64,
        support_from_kick_sole: &Pose,
        kin: &mut KinematicsData,
        q: &mut Joints,
    ) -> Result<bool, EngineError> {
        let mut base = *stand;
        // keep the current arms, the legs come from the pairs and IK
        for j in JointId::ALL {
            if !JointId::LEFT_LEG.contains(&j) && !JointId::RIGHT_LEG.contains(&j) {
                base[j] = q[j];
            }
        }
        *q = self.pairs.apply(&base, support, &params.lqr);
        if roll > 0.0 {
            q[JointId::leg(support)[1]] += support.lateral_sign() * roll;
        }
        // Only the support leg's chain is needed for support_from_torso.
        leg_forward_kinematics(model, q, support, kin);
        let support_from_torso = kin.support_from_torso(model, support);
        let kick = support.other();
        let target = ankle_from_sole(
            model,
            &(support_from_torso.inverse() * support_from_kick_sole),
        );
        let hyp = q[JointId::leg(support)[0]];
        let sol = leg_ik_with_hip_yaw_pitch(model, kick, &target, hyp, IkMode::Clamp)?;
        for (j, a) in JointId::leg(kick).iter().zip(sol.angles) {
            q[*j] = a;
        }
        Ok(sol.clamped)
    }
}
