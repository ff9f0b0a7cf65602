//! The kick engine: one motion cycle at a time from a kick request to joint commands for all
//! joints, balanced by either of the paper's controllers (Section 3).
//!
//! Each cycle ([`KickEngine::step`]) takes a sensor reading and
//! 1. estimates the joint motion ([`crate::estimation`]) and from it the ZMP by inverse dynamics
//!    ([`crate::dynamics`]);
//! 2. advances the phase when the current one has ended ([`phase`]): the weight shift ends when the
//!    estimated ZMP has settled *and* the kick foot's FSRs (if the plant has them) carry at most
//!    [`HandoverParams::unload_load`] of the weight — during the shift the kick foot's height is
//!    servoed on its load so that the load falls with the ZMP ramp
//!    ([`HandoverParams::unload_gain`]), after it the foot is raised a fraction of a millimetre per
//!    cycle until they do; the lowering ends when the kick foot's FSRs feel the ground
//!    ([`HandoverParams::touchdown_load`]), or after its nominal duration without FSRs (all of
//!    the FSR side in `handover`);
//! 3. evaluates the kick-foot pose for the next cycle (`foot_path`: the unloading lift, the
//!    spline, the lowering to just above the ground, the slow touchdown; after the touchdown the
//!    foot stays where it touched down — on a plant with FSRs levelled by its encoders while it is
//!    lowered, [`HandoverParams::level_gain`], and after the touchdown pressed down until it carries the
//!    share of the weight the ZMP reference gives it, [`HandoverParams::load_gain`], and turned
//!    flat on its sole, [`HandoverParams::flatten_gain`]);
//! 4. moves the arms (hold, or counter-rotate against the vertical moment; the support-side arm
//!    raised sideways while on one foot, [`ArmParams::support_roll`]), before the balancer
//!    places the body for the whole-body COM with them;
//! 5. runs the balancer:
//!    - **preview** (Section 3.3): the measured ZMP error enters the integral of the cart-table
//!      preview controller, whose COM plan for the next cycle is turned into a torso position by
//!      Newton's method on the whole-body COM, both legs following from inverse kinematics with the
//!      kick-foot pose (the torso at the stand's orientation, rolled over the support foot where
//!      the plan asks for it, [`KickParams::torso_roll`]);
//!    - **LQR** (Section 3.2): the linear model of the ZMP error in the support leg's hip/ankle
//!      pitch and roll pairs is rebuilt from the ZMP derivatives, its finite-horizon Riccati gain
//!      sets the pair jerks — by default with the error's known changes over the horizon
//!      previewed (the demanded ZMP's ramps and the kick leg's weight along its planned path,
//!      `lqr`; the paper's LQR without) — (the support HipRoll turned by the torso's
//!      roll where the plan asks for it), and the kick leg follows from forward kinematics of
//!      the support leg and inverse kinematics of the kick foot;
//! 6. returns the joint command.
//!
//! Frames: everything is in the support-foot frame (sole of the support foot), SI units.

pub mod adapt;
mod arms;
pub mod collision;
mod error;
mod feasibility;
mod foot_path;
mod handover;
mod lqr;
pub mod params;
pub mod phase;
mod prepare;
mod search;
mod stretch;
pub mod suggest;
mod torso;

pub use params::{
    ArmMode, ArmParams, ControllerKind, HandoverParams, InvalidParameter, KickParams, PlantParams,
    ZmpFeedback,
};
use phase::at_goal;
pub use phase::{Phase, PhaseEnd, PhasePlan, smoothstep};

use crate::Foot;
use crate::control::lqr::LqrBalancer;
use crate::control::preview::{PreviewAxis, PreviewGains};
use crate::dynamics::{
    DofMask, JointState, ZmpDerivatives, ZmpResult, ZmpWorkspace, zmp, zmp_with_derivatives_of,
};
use crate::estimation::{JointEstimator, SensorReading};
use crate::robot::joint::{JointId, Joints};
use crate::robot::kinematics::{KinematicsData, Pose, leg_forward_kinematics};
use crate::robot::model::RobotModel;
use crate::robot::posture::{Stance, rolled_towards};
use crate::trajectory::{KickPlan, KickRequest};
use nalgebra::{Matrix3, Translation3, Vector2, Vector3};
use serde::{Deserialize, Serialize};

pub use adapt::Adaptation;
use arms::{ArmRaise, ArmState, move_arms};
pub use error::EngineError;
pub use feasibility::{PeakJointSpeed, PeakJointTorque};
pub use foot_path::FootRaise;
use foot_path::{kick_sole_target, lowering_times, nominal_lowering};
use handover::Handover;
use lqr::{ErrorPreview, LqrState};
use prepare::Prepared;
pub use prepare::{ExecutablePlan, plan_as_requested, plan_kick, planner_params};
use search::prepare;
pub use search::{PlanProgress, PlanSearch, SearchStage};
pub use torso::MultibodyCorrection;
use torso::{PreviewState, TorsoTrack, com_jacobian_inverse, place_torso, rehearse};

/// One finished phase.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PhaseRecord {
    /// The phase.
    pub phase: Phase,
    /// When it began, s.
    pub start: f64,
    /// How long it lasted, s.
    pub duration: f64,
    /// Why it ended.
    pub end: PhaseEnd,
}

/// What one cycle produced.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CycleOutput {
    /// Time of this cycle since the start, s.
    pub time: f64,
    /// Phase during this cycle.
    pub phase: Phase,
    /// Time since the phase began, s.
    pub phase_time: f64,
    /// The joint command for the next cycle.
    pub q_cmd: Joints,
    /// The estimated joint motion.
    pub estimate: JointState,
    /// ZMP of the estimated motion (support frame), m; `None` if the foot would lift.
    pub zmp_estimated: Option<Vector2<f64>>,
    /// The measured ZMP the balancer was given ([`KickParams::zmp_feedback`]), m; `None` if there
    /// was none (the balancer then ran on its own model).
    pub zmp_measured: Option<Vector2<f64>>,
    /// Cart-table ZMP of the estimated motion, m.
    pub zmp_cart_table_estimated: Vector2<f64>,
    /// Demanded ZMP, m.
    pub zmp_reference: Vector2<f64>,
    /// The preview controller's COM plan (position), m.
    pub com_plan: Option<Vector2<f64>>,
    /// Kick-sole position commanded for the next cycle, m.
    pub kick_foot_target: Vector3<f64>,
    /// Estimated vertical moment on the support foot, N·m.
    pub vertical_moment: f64,
    /// Inverse kinematics had to clamp this cycle.
    pub ik_clamped: bool,
    /// The kick is over (the phase is `Done`).
    pub finished: bool,
}

/// The balancer in use.
#[derive(Clone, Debug)]
enum Balancer {
    Preview(Box<PreviewState>),
    Lqr(Box<LqrState>),
}

/// The kick engine (module documentation).
#[derive(Clone, Debug)]
pub struct KickEngine {
    model: RobotModel,
    params: KickParams,
    support: Foot,
    plan: KickPlan,
    phases: PhasePlan,
    stand: Stance,
    support_from_torso_stand: Pose,
    phase: Phase,
    phase_time: f64,
    time: f64,
    /// Time since the kick foot started moving (spline + lowering clock), once it has.
    kick_clock: Option<f64>,
    log: Vec<PhaseRecord>,
    estimator: JointEstimator,
    zmp_ws: ZmpWorkspace,
    derivatives: ZmpDerivatives,
    kin: KinematicsData,
    /// Forward kinematics of the estimate for the kick sole's levelling.
    kin_level: KinematicsData,
    /// Joint angles of the previous cycle's estimate (where the gyro Jacobian is taken).
    last_estimate_q: Joints,
    balancer: Balancer,
    q_cmd: Joints,
    last_zmp: Option<Vector2<f64>>,
    /// Low-pass filtered estimated ZMP for the balance condition.
    smoothed_zmp: Option<Vector2<f64>>,
    arms: ArmState,
    arm_raise: ArmRaise,
    ik_clamped_cycles: usize,
    /// The kick foot's unloading lift and flattening tilt.
    handover: Handover,
    /// The kick foot's load of this cycle as a fraction of the weight, if the plant has FSRs.
    kick_load: Option<f64>,
    /// Kick-foot load when it lifted (the strike-out began), fraction of the weight.
    lift_load: Option<f64>,
    /// The kick sole's commanded position of the last cycle, support frame, m.
    kick_sole: Vector3<f64>,
    /// The raise of the kick-foot path that keeps it clear of the support foot.
    raise: FootRaise,
    /// What was changed of the request to make it executable.
    adaptations: Vec<Adaptation>,
}

impl KickEngine {
    /// A kick of `request` with `params` on `model`, starting in the stand posture.
    ///
    /// # Errors
    /// Any [`EngineError`]: invalid parameters, an infeasible request, an unreachable stand posture
    /// or a controller that cannot be designed.
    pub fn new(
        model: &RobotModel,
        params: &KickParams,
        request: &KickRequest,
    ) -> Result<Self, EngineError> {
        let Prepared {
            stand,
            plan: kick_plan,
            raise,
            adaptations,
            zmp_target_forward,
            support_roll,
            torso_roll,
            ..
        } = prepare(model, params, request)?;
        // The engine balances over the target, with the arm posture and the torso roll, the kick
        // was planned in.
        let params = &KickParams {
            zmp_target_forward,
            torso_roll,
            arms: ArmParams {
                support_roll,
                ..params.arms
            },
            ..*params
        };
        let support = request.kick_foot.other();
        let dt = params.cycle_time;
        let side = support.lateral_sign();
        let target = Vector2::new(params.zmp_target_forward, -side * params.zmp_target_inward);
        let mut durations = [0.0; 9];
        durations[Phase::ShiftToSupport.index()] = params.shift_duration;
        durations[1..6].copy_from_slice(&kick_plan.durations);
        durations[Phase::LowerFoot.index()] = nominal_lowering(params);
        durations[Phase::ShiftBack.index()] = params.shift_duration;
        let phases = PhasePlan {
            durations,
            stand_zmp: stand.com_in(support).xy(),
            target_zmp: target,
        };
        let support_from_torso_stand = stand.support_from_torso(support);
        let start_sole = kick_plan.reference_points[0];
        let balancer = match params.controller {
            ControllerKind::Preview => {
                let gains = PreviewGains::design(dt, params.stand.com_height, &params.preview)?;
                let n = gains.horizon();
                let c = stand.com_in(support);
                let mut state = PreviewState {
                    gains,
                    axes: [PreviewAxis::at_rest(c.x), PreviewAxis::at_rest(c.y)],
                    correction: MultibodyCorrection::default(),
                    schedule: vec![(Phase::ShiftToSupport, 0.0); n],
                    window: vec![Vector2::zeros(); n],
                    window_x: vec![0.0; n],
                    window_y: vec![0.0; n],
                    torso: TorsoTrack::at(support_from_torso_stand.translation.vector),
                    jacobian_inv: Matrix3::identity(),
                };
                state.jacobian_inv = com_jacobian_inverse(
                    model,
                    &stand,
                    support,
                    &support_from_torso_stand,
                    &kick_plan.reference_points[0],
                )?;
                for _ in 0..params.multibody_passes {
                    state.correction = rehearse(
                        model, params, &kick_plan, &raise, &phases, support, &stand, &state,
                    );
                }
                Balancer::Preview(Box::new(state))
            }
            ControllerKind::Lqr => {
                params
                    .lqr
                    .validate()
                    .map_err(|(name, value, expected)| InvalidParameter {
                        name,
                        value,
                        expected,
                    })?;
                let preview = if params.lqr.preview {
                    Some(ErrorPreview::new(
                        model, params, &kick_plan, &raise, &phases, support, &stand,
                    )?)
                } else {
                    None
                };
                Balancer::Lqr(Box::new(LqrState {
                    pairs: LqrBalancer::default(),
                    preview,
                }))
            }
        };
        Ok(Self {
            model: model.clone(),
            params: *params,
            support,
            plan: kick_plan,
            phases,
            stand,
            support_from_torso_stand,
            phase: Phase::ShiftToSupport,
            phase_time: 0.0,
            time: 0.0,
            kick_clock: None,
            log: Vec::with_capacity(Phase::ALL.len()),
            estimator: JointEstimator::new(&params.estimator, support, dt, &stand.q),
            zmp_ws: ZmpWorkspace::new(model),
            derivatives: ZmpDerivatives::default(),
            kin: KinematicsData::new(),
            kin_level: KinematicsData::new(),
            last_estimate_q: stand.q,
            balancer,
            q_cmd: stand.q,
            last_zmp: None,
            smoothed_zmp: None,
            arms: ArmState::default(),
            arm_raise: ArmRaise::default(),
            ik_clamped_cycles: 0,
            handover: Handover::default(),
            kick_load: None,
            lift_load: None,
            kick_sole: start_sole,
            raise,
            adaptations,
        })
    }

    /// The robot model the engine was built for.
    #[must_use]
    pub const fn model(&self) -> &RobotModel {
        &self.model
    }

    /// The kick-foot plan the engine executes.
    #[must_use]
    pub const fn plan(&self) -> &KickPlan {
        &self.plan
    }

    /// What the engine changed of the request to make the kick executable ([`adapt`]); empty
    /// if it executes the request as it is.
    #[must_use]
    pub fn adaptations(&self) -> &[Adaptation] {
        &self.adaptations
    }

    /// The phase plan (nominal durations, stand and target ZMP).
    #[must_use]
    pub const fn phase_plan(&self) -> &PhasePlan {
        &self.phases
    }

    /// The stand posture the kick starts (and ends) in.
    #[must_use]
    pub const fn stand(&self) -> &Stance {
        &self.stand
    }

    /// The support foot.
    #[must_use]
    pub const fn support(&self) -> Foot {
        self.support
    }

    /// The parameters.
    #[must_use]
    pub const fn params(&self) -> &KickParams {
        &self.params
    }

    /// The phases finished so far.
    #[must_use]
    pub fn phase_log(&self) -> &[PhaseRecord] {
        &self.log
    }

    /// The current phase.
    #[must_use]
    pub const fn phase(&self) -> Phase {
        self.phase
    }

    /// Whether the kick is over.
    #[must_use]
    pub fn finished(&self) -> bool {
        self.phase == Phase::Done
    }

    /// Cycles in which inverse kinematics had to clamp.
    #[must_use]
    pub const fn ik_clamped_cycles(&self) -> usize {
        self.ik_clamped_cycles
    }

    /// The raise of the kick-foot path over the spline that keeps it clear of the support foot
    /// ([`collision::raise_for_clearance`]).
    #[must_use]
    pub const fn foot_raise(&self) -> &FootRaise {
        &self.raise
    }

    /// How far the kick foot was raised to unload it before the strike-out, m.
    #[must_use]
    pub const fn unload_height(&self) -> f64 {
        self.handover.unload_height
    }

    /// The kick sole's commanded roll and pitch from its flattening on the ground after the
    /// touchdown ([`HandoverParams::flatten_gain`]), rad; zero before it or without FSRs.
    #[must_use]
    pub const fn kick_sole_tilt(&self) -> Vector2<f64> {
        self.handover.tilt()
    }

    /// The kick foot's FSR load when the strike-out began, as a fraction of the weight (`None`
    /// on a plant without FSRs, or before the lift).
    #[must_use]
    pub const fn lift_load(&self) -> Option<f64> {
        self.lift_load
    }

    /// The share of the weight the kick foot carries when the ZMP is at `p_ref` (support frame,
    /// m) and both feet are on the ground: the position of `p_ref` along the line from the centre
    /// of the support foot's four FSRs to that of the kick foot's, clamped to [0, 1] (the static
    /// split of the weight between two supports).
    fn reference_load_share(&self, p_ref: &Vector2<f64>) -> f64 {
        let centre = |foot: Foot| {
            crate::robot::fsr::fsr_positions(foot)
                .iter()
                .fold(Vector2::zeros(), |c, p| c + Vector2::new(p[0], p[1]) * 0.25)
        };
        let support = centre(self.support);
        let kick = self.kick_sole.xy() + centre(self.support.other());
        let span = kick - support;
        let length2 = span.norm_squared();
        if !(length2 > 1e-6) {
            return 0.0;
        }
        ((p_ref - support).dot(&span) / length2).clamp(0.0, 1.0)
    }

    fn end_phase(&mut self, end: PhaseEnd, carry: f64) {
        self.log.push(PhaseRecord {
            phase: self.phase,
            start: self.time - self.phase_time,
            duration: self.phase_time - carry,
            end,
        });
        self.phase = self.phase.next();
        self.phase_time = carry;
    }

    /// Ends the current phase if its end condition holds (module [`phase`] documentation); `zmp` is
    /// the filtered estimate of this cycle, `self.last_zmp` that of the previous one.
    fn advance_phase(&mut self, zmp: Option<Vector2<f64>>) {
        let dt = self.params.cycle_time;
        loop {
            let before = self.phase;
            match self.phase {
                Phase::ShiftToSupport | Phase::ShiftBack => {
                    let ramp = self.phases.durations[self.phase.index()];
                    if self.phase_time + 1e-9 < ramp {
                        if self.phase == Phase::ShiftToSupport {
                            self.handover.follow_unload_schedule(
                                &self.params.handover,
                                self.kick_load,
                                self.phases.ramp_progress(self.phase, self.phase_time),
                                dt,
                            );
                        }
                        break;
                    }
                    let goal = self.phases.reference(self.phase, ramp);
                    let leaning = matches!(&self.balancer, Balancer::Lqr(l) if l.preview.is_some());
                    let (tolerance, speed) =
                        (self.params.settle_tolerance, self.params.settle_speed);
                    let mut settled = zmp.zip(self.last_zmp).is_some_and(|(p, q)| {
                        at_goal(self.phase, leaning, self.support, &(p - goal), tolerance)
                            && (p - q).norm() / dt < speed
                    });
                    if self.phase == Phase::ShiftToSupport
                        && let Some(load) = self.kick_load
                        && load > self.params.handover.unload_load
                    {
                        // Unload, then lift: raise the kick foot a little more each cycle until the
                        // support leg carries the robot.
                        settled = false;
                        self.handover
                            .unload_after_ramp(&self.params.handover, load, dt);
                    }
                    if settled {
                        self.end_phase(PhaseEnd::Balanced, 0.0);
                    } else if self.phase_time + 1e-9 >= ramp + self.params.settle_timeout {
                        self.end_phase(PhaseEnd::Timeout, 0.0);
                    } else {
                        break;
                    }
                    if self.phase == Phase::StrikeOut {
                        self.kick_clock = Some(0.0);
                        self.lift_load = self.kick_load;
                    }
                }
                Phase::Done => break,
                Phase::LowerFoot => {
                    let (lower, approach, press) = lowering_times(&self.params);
                    let h = &self.params.handover;
                    match self.kick_load {
                        Some(load) if load >= h.touchdown_load => {
                            self.end_phase(PhaseEnd::Touchdown, 0.0);
                        }
                        Some(_) if self.phase_time + 1e-12 >= lower + approach + press => {
                            self.end_phase(PhaseEnd::Timeout, 0.0);
                        }
                        None if self.phase_time + 1e-12 >= lower + approach => {
                            self.end_phase(PhaseEnd::Duration, 0.0);
                        }
                        _ => break,
                    }
                }
                phase => {
                    let duration = self.phases.durations[phase.index()];
                    if self.phase_time + 1e-12 >= duration {
                        let carry = self.phase_time - duration;
                        self.end_phase(PhaseEnd::Duration, carry);
                    } else {
                        break;
                    }
                }
            }
            if self.phase == before {
                break;
            }
        }
    }

    /// One motion cycle (module documentation).
    ///
    /// # Errors
    /// [`EngineError::Dynamics`] for a non-finite sensor reading, [`EngineError::Riccati`] if the
    /// LQR's R + BᵀPB is singular.
    pub fn step(&mut self, reading: &SensorReading) -> Result<CycleOutput, EngineError> {
        let dt = self.params.cycle_time;
        let weight = self.model.total_mass() * crate::dynamics::GRAVITY;
        self.kick_load = match &reading.fsr {
            Some(f) => {
                if let Some(bad) = f.iter().find(|v| !v.is_finite()) {
                    return Err(EngineError::NonFiniteSensor {
                        sensor: "fsr",
                        value: *bad,
                    });
                }
                let feet = match self.support.other() {
                    Foot::Left => &f[..4],
                    Foot::Right => &f[4..],
                };
                Some(feet.iter().sum::<f64>() / weight)
            }
            None => None,
        };
        // 1. Estimation and the estimated ZMP. The gyro Jacobian is taken at the posture of the
        //    previous estimate (the legs move little in one cycle), or at the first cycle at the
        //    commanded posture; only the support leg's link rotations enter it.
        let q_jacobian = if self.time == 0.0 {
            self.estimator.commanded_now()
        } else {
            self.last_estimate_q
        };
        leg_forward_kinematics(&self.model, &q_jacobian, self.support, &mut self.kin);
        let estimate = *self.estimator.update(reading, Some(&self.kin), &self.model);
        self.last_estimate_q = estimate.q;
        // Only the derivatives the balancer and the arms use: the LQR's hip/ankle pairs of the
        // support leg, the arms' shoulder pitches.
        let leg = JointId::leg(self.support);
        let mut dofs = DofMask(0);
        if matches!(self.balancer, Balancer::Lqr(_)) {
            dofs.0 |= DofMask::of(&[leg[1], leg[2], leg[4], leg[5]]).0;
        }
        if self.params.arms.mode == ArmMode::CounterRotate {
            dofs.0 |= DofMask::of(&[JointId::LShoulderPitch, JointId::RShoulderPitch]).0;
        }
        let zmp_est: ZmpResult = if dofs.0 != 0 {
            zmp_with_derivatives_of(
                &self.model,
                &mut self.zmp_ws,
                self.support,
                &estimate,
                dofs,
                &mut self.derivatives,
            )?
        } else {
            zmp(&self.model, &mut self.zmp_ws, self.support, &estimate)?
        };
        let p_est = zmp_est.zmp;
        let p_fsr = reading.fsr.as_ref().and_then(|f| {
            crate::robot::fsr::centre_of_pressure(
                f,
                self.support,
                &self.kick_sole.xy(),
                0.2 * weight,
            )
            .map(|(p, _)| p)
        });
        let p_measured = match self.params.zmp_feedback {
            ZmpFeedback::Fsr => p_fsr.or(p_est),
            ZmpFeedback::Estimate => p_est,
        };
        // 2. Phase, judged on the measured ZMP (the FSRs' centre of pressure where they are fed
        //    back, else the estimate) low-pass filtered with time constant `settle_filter` (the
        //    raw estimate carries the encoder noise twice differentiated).
        let alpha = 1.0 - crate::math::exp(-dt / self.params.settle_filter);
        let smoothed = match (self.smoothed_zmp, p_measured) {
            (Some(s), Some(p)) => Some(s + (p - s) * alpha),
            (None, p) => p,
            (s, None) => s,
        };
        self.advance_phase(smoothed);
        self.last_zmp = self.smoothed_zmp;
        self.smoothed_zmp = smoothed;
        let phase = self.phase;
        let p_ref = self.phases.reference(phase, self.phase_time);
        // 3. The kick foot for the next cycle: it moves along its path from the strike-out to the
        //    touchdown and stays where it touched down.
        let next_clock = if matches!(phase, Phase::ShiftBack | Phase::Done) {
            self.kick_clock
        } else {
            self.kick_clock.map(|s| s + dt)
        };
        let foot = kick_sole_target(
            &self.plan,
            &self.params,
            &self.raise,
            next_clock,
            self.handover.unload_height,
        );
        let mut foot = foot;
        if phase == Phase::LowerFoot && reading.fsr.is_some() {
            // The kick sole's roll and pitch as the encoders see it.
            leg_forward_kinematics(&self.model, &estimate.q, self.support, &mut self.kin_level);
            leg_forward_kinematics(
                &self.model,
                &estimate.q,
                self.support.other(),
                &mut self.kin_level,
            );
            let sole = self.kin_level.support_from_torso(&self.model, self.support)
                * self
                    .kin_level
                    .torso_from_sole(&self.model, self.support.other());
            let rpy = crate::math::rpy(&sole.rotation);
            self.handover
                .level(&self.params.handover, &Vector2::new(rpy.x, rpy.y), dt);
        }
        if matches!(phase, Phase::ShiftBack | Phase::Done)
            && let Some(fsr) = &reading.fsr
        {
            if phase == Phase::ShiftBack
                && let Some(load) = self.kick_load
            {
                let wanted = self.reference_load_share(&p_ref);
                self.handover
                    .follow_load_schedule(&self.params.handover, load, wanted, dt);
            }
            foot.z += self.handover.load_height;
            self.handover
                .flatten(&self.params.handover, fsr, self.support.other(), weight, dt);
        }
        let support_from_kick_sole =
            Pose::from_parts(Translation3::from(foot), self.handover.sole_rotation());
        // 4. Arms (before the balancer, which places the torso for the whole body's COM with
        // them).
        let mut q = self.q_cmd;
        let vertical_moment = zmp_est.moment.z;
        self.arm_raise
            .advance(phase, self.time, self.params.shift_duration);
        move_arms(
            &mut self.arms,
            &self.params.arms,
            dt,
            &self.stand.q,
            &self.derivatives,
            &mut q,
            phase,
            vertical_moment,
            self.support,
            self.arm_raise.fraction,
        );
        // 5. Balancer.
        let mut com_plan = None;
        let mut clamped = match &mut self.balancer {
            Balancer::Preview(state) => {
                self.phases
                    .schedule(phase, self.phase_time, dt, &mut state.schedule);
                for (i, (ph, local)) in state.schedule.iter().enumerate() {
                    let w = self.phases.reference(*ph, *local)
                        - state.correction.at(self.phases.kick_clock(*ph, *local));
                    state.window[i] = w;
                    state.window_x[i] = w.x;
                    state.window_y[i] = w.y;
                }
                let measured = p_measured.unwrap_or_else(|| {
                    Vector2::new(
                        state.axes[0].zmp(&state.gains),
                        state.axes[1].zmp(&state.gains),
                    )
                });
                state.axes[0].step(&state.gains, measured.x, p_ref.x, &state.window_x);
                state.axes[1].step(&state.gains, measured.y, p_ref.y, &state.window_y);
                let c = Vector3::new(
                    state.axes[0].x[0],
                    state.axes[1].x[0],
                    self.params.stand.com_height,
                );
                com_plan = Some(c.xy());
                // The torso's roll over the support foot ramps with the arm raise.
                let rotation = rolled_towards(
                    &self.support_from_torso_stand.rotation,
                    self.support,
                    self.params.torso_roll * self.arm_raise.fraction,
                );
                place_torso(
                    &self.model,
                    self.support,
                    &rotation,
                    &support_from_kick_sole,
                    &c,
                    &mut state.torso,
                    &state.jacobian_inv,
                    &mut q,
                )
            }
            Balancer::Lqr(state) => {
                let error = p_measured.map_or(Vector2::zeros(), |p| p - p_ref);
                state.pair_step(
                    &self.params,
                    &self.phases,
                    (phase, self.phase_time),
                    &error,
                    &p_ref,
                    &self.derivatives,
                    self.support,
                )?;
                // The torso's roll over the support foot ramps with the arm raise.
                let roll = self.params.torso_roll * self.arm_raise.fraction;
                state.command(
                    &self.model,
                    &self.params,
                    &self.stand.q,
                    self.support,
                    roll,
                    &support_from_kick_sole,
                    &mut self.kin,
                    &mut q,
                )?
            }
        };
        // 6. Limits, coupling, bookkeeping.
        q.couple_hip_yaw_pitch();
        for j in &self.model.joints {
            let v = q[j.id];
            q[j.id] = v.clamp(j.lower, j.upper);
            clamped |= (q[j.id] - v).abs() > 1e-12;
        }
        if clamped {
            self.ik_clamped_cycles += 1;
        }
        self.estimator.push_command(&q);
        self.q_cmd = q;
        self.kick_sole = foot;
        let out = CycleOutput {
            time: self.time,
            phase,
            phase_time: self.phase_time,
            q_cmd: q,
            estimate,
            zmp_estimated: p_est,
            zmp_measured: p_measured,
            zmp_cart_table_estimated: zmp_est.zmp_cart_table,
            zmp_reference: p_ref,
            com_plan,
            kick_foot_target: foot,
            vertical_moment,
            ik_clamped: clamped,
            finished: phase == Phase::Done,
        };
        self.time += dt;
        self.phase_time += dt;
        self.kick_clock = next_clock;
        Ok(out)
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    clippy::needless_range_loop,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss
)]
mod tests;
