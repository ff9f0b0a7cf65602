//! From a kick request to the plan the engine executes, before any cycle runs: the lean over the
//! support foot, the kick-foot plan and the checks that the kick leg can follow it (joint limits,
//! reach, clearance from the support foot, the ball clear of the soles), and the adaptations that
//! make a refused request executable (issue "Kicks a real NAO can execute", items 3, 5 and 6).

use super::adapt::{self, Adaptation};
use super::arms::{support_roll_beyond_range, with_support_arm_raised};
use super::collision;
use super::feasibility::{LegCheck, PeakJointSpeed, PeakJointTorque, check_kick_leg, peak_torque};
use super::foot_path::FootRaise;
use super::search::prepare;
use super::{ArmParams, EngineError, InvalidParameter, KickParams};
use crate::Foot;
use crate::geometry::convex_margin;
use crate::robot::model::RobotModel;
use crate::robot::posture::{Stance, lean_posture, stand_posture};
use crate::trajectory::{KickPlan, KickRequest, PlanError, PlannerParams, plan};
use nalgebra::Vector2;

/// The plan and postures of a kick, before any cycle runs.
#[derive(Clone)]
pub(super) struct Prepared {
    pub(super) stand: Stance,
    pub(super) plan: KickPlan,
    pub(super) raise: FootRaise,
    pub(super) clearance: collision::FootClearance,
    pub(super) adaptations: Vec<Adaptation>,
    pub(super) peak_speed: PeakJointSpeed,
    /// The fastest kick-leg joint outside the ball contact (what a stretch of T slows).
    pub(super) peak_speed_outside_contact: PeakJointSpeed,
    /// The fastest kick-leg joint in the ball contact (what a lower speed at the ball slows).
    pub(super) peak_speed_in_contact: PeakJointSpeed,
    pub(super) peak_torque: PeakJointTorque,
    /// The target ZMP's distance ahead of the ankle the kick was planned in, m (the parameters'
    /// own, or further forward: [`Adaptation::LeanedForward`]).
    pub(super) zmp_target_forward: f64,
    /// The support arm's raise the kick was planned with, rad (0, or the parameters' where it
    /// helps: [`Adaptation::SupportArmRaised`], [`Adaptation::SupportArmRaisedToReach`]).
    pub(super) support_roll: f64,
    /// The torso's roll over the support foot the kick was planned with, rad (0, or the
    /// parameters' where it helps: [`Adaptation::TorsoRolled`],
    /// [`Adaptation::TorsoRolledToReach`]).
    pub(super) torso_roll: f64,
}

/// A plan that passed the checks: the plan, the raise of its kick-foot path, the kick leg along
/// it, the hardest-working motor and the smallest clearance of the feet.
type Checked = (
    KickPlan,
    FootRaise,
    LegCheck,
    PeakJointTorque,
    collision::FootClearance,
);

/// The checks that the kick leg can follow `kick_plan`, the plan of `request` (joint limits,
/// reach, clearance from the support foot, then — the dearest, on a kick that passed the others —
/// the motor torques).
fn check_plan(
    model: &RobotModel,
    params: &KickParams,
    lean: &Stance,
    solids: &collision::Feet,
    kick_plan: &KickPlan,
    request: &KickRequest,
) -> Result<Checked, EngineError> {
    let support = request.kick_foot.other();
    let raise = collision::raise_with(solids, params, kick_plan);
    let check = check_kick_leg(model, lean, support, kick_plan, &raise, params)?;
    let feet = collision::clearance_with(solids, params, kick_plan, &raise);
    if feet.clearance < params.foot_clearance {
        return Err(EngineError::FeetCollide {
            time: feet.time,
            phase: feet.phase.name(),
            clearance_mm: feet.clearance * 1e3,
            required_mm: params.foot_clearance * 1e3,
            x_mm: feet.kick_sole.x * 1e3,
            y_mm: feet.kick_sole.y * 1e3,
            z_mm: feet.kick_sole.z * 1e3,
        });
    }
    let torque = peak_torque(model, lean, support, kick_plan, &check, params)?;
    Ok((*kick_plan, raise, check, torque, feet))
}

/// The adaptation that names an airborne ankle held at its limit, if the check found one.
fn held_ankle(check: &LegCheck) -> Option<Adaptation> {
    check.held.map(|h| Adaptation::AnkleHeldAtLimit {
        joint: h.joint,
        tilt: h.excess,
        time: h.time,
    })
}

/// Refuses a ball lying on either foot's sole in the start pose, judged with the whole foot
/// outline seen from above ([`RobotModel::foot_outline`]: the support polygon and the front
/// contour), not only the front contour the planner knows: the ball circle (centre p_ball,
/// radius r) overlaps a foot when the signed distance of p_ball to its outline (positive inside,
/// [`convex_margin`]) exceeds −r. The kick foot stands at the planner's start r₀ (mirrored for a
/// left kick), the support foot at the origin. Checked before any planning, so that a ball
/// dropped on a foot is told so, not that it is out of reach.
///
/// # Errors
/// [`PlanError::BallOverlapsFoot`] with the clearance −margin − r (m, negative).
fn check_ball_on_soles(
    model: &RobotModel,
    planner: &PlannerParams,
    request: &KickRequest,
) -> Result<(), EngineError> {
    // The planner's start is given for a right kick (canonical frame): mirrored for the left.
    let kick_origin = match request.kick_foot {
        Foot::Right => planner.start.xy(),
        Foot::Left => Vector2::new(planner.start.x, -planner.start.y),
    };
    let r = planner.ball_radius;
    for (foot, which, origin) in [
        (request.kick_foot, "kick", kick_origin),
        (request.kick_foot.other(), "support", Vector2::zeros()),
    ] {
        let margin = convex_margin(&model.foot_outline(foot), &(request.ball - origin));
        if margin > -r {
            return Err(EngineError::Plan(PlanError::BallOverlapsFoot {
                x: request.ball.x,
                y: request.ball.y,
                foot: which,
                clearance: -margin - r,
                radius: r,
            }));
        }
    }
    Ok(())
}

/// What [`as_requested`] found: the kick as requested, or why not and the two leans the
/// adaptations are tried in.
pub(super) enum AsRequested {
    /// The request as given is executable (in the default lean or leaning forward).
    Executable(Box<Executable>),
    /// It is not, for a reason an adaptation may cure.
    Refused(Box<Refused>),
}

/// A request executable as given: the kick (its duration as requested), the lean it is planned
/// in, and the adaptation that names that lean when it is the forward one.
pub(super) struct Executable {
    /// The kick.
    pub(super) prepared: Prepared,
    /// Its lean.
    pub(super) lean: Lean,
    /// The adaptations that name the lean where it is not the default one
    /// ([`Adaptation::SupportArmRaised`], [`Adaptation::SupportArmRaisedToReach`],
    /// [`Adaptation::LeanedForward`]); not yet among the kick's adaptations.
    pub(super) leaned: Vec<Adaptation>,
}

/// A request refused as given, and what its adaptations are tried in.
pub(super) struct Refused {
    /// The refusal of the request in the default lean.
    pub(super) refusal: EngineError,
    /// The default lean.
    pub(super) nominal: Lean,
    /// The other leans, in the order they are tried, each with the adaptations that name it:
    /// the support arm raised ([`Adaptation::SupportArmRaisedToReach`], where the parameters
    /// allow it), leaning forward ([`Adaptation::LeanedForward`], where that lean exists), and
    /// both.
    pub(super) others: Vec<(Lean, Vec<Adaptation>)>,
}

impl Refused {
    /// Lean `i` of the search: 0 the default lean, then [`Refused::others`], with the
    /// adaptation that names it.
    pub(super) fn lean(&self, i: usize) -> Option<(&Lean, Vec<Adaptation>)> {
        if i == 0 {
            Some((&self.nominal, Vec::new()))
        } else {
            self.others.get(i - 1).map(|(l, a)| (l, a.clone()))
        }
    }

    /// The number of leans (the default and the others).
    pub(super) fn leans(&self) -> usize {
        1 + self.others.len()
    }

    /// Lean `i`, taken out of the search (the default lean where `i` is out of range).
    pub(super) fn into_lean(self, i: usize) -> Lean {
        let Self {
            nominal, others, ..
        } = self;
        if i == 0 {
            return nominal;
        }
        others
            .into_iter()
            .nth(i - 1)
            .map_or(nominal, |(lean, _)| lean)
    }
}

/// The planned peak motor torque over its effort limit (inverse dynamics in the air, the torso
/// held in the lean) above which the support arm is raised and the torso rolled as the
/// parameters say, if that lowers it. Below 1: the balancer's motion adds to the plan — on the
/// physics plant the paper's straight kicks, planned at 0.96–0.97 ×, needed 1.00–1.01 × upright
/// (measured 2026-12-25). Holding the lean alone plans at about 0.93 × (the slow kicks stay
/// upright).
pub(super) const ROLL_ABOVE_TORQUE_RATIO: f64 = 0.95;

/// The request as given, in the default lean (arms down; where the support hip would work
/// beyond its effort limit, with the support arm raised if that lowers the peak), and, if it is
/// refused for a reason an adaptation may cure and [`KickParams::adapt`] is set, with the
/// support arm raised, leaning forward, and both. The duration is the requested one (a stretch
/// follows in the search, [`super::stretch`]).
pub(super) fn as_requested(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
) -> Result<AsRequested, EngineError> {
    // The default lean keeps the arms down; the support arm is raised where that helps.
    params.validate()?;
    if support_roll_beyond_range(model, &params.stand.upper_body, &params.arms).is_some() {
        return Err(InvalidParameter {
            name: "arms.support_roll",
            value: params.arms.support_roll,
            expected: "a roll that keeps the stand's support ShoulderRoll within its range (NAO: \
                       ≤ 68° = 1.19 rad from the default stand's 8°)",
        }
        .into());
    }
    let down = arms_down(params);
    let nominal = Lean::new(model, &down, request)?;
    let raise = params.arms.support_roll;
    let roll = params.torso_roll;
    let over_support = raise > 0.0 || roll > 0.0;
    let refusal = match nominal.attempt(model, &nominal.planner, request) {
        Ok(prepared) => {
            // Where the support hip would work beyond its limit, the lean with the arm raised
            // and the torso rolled (as the parameters say), if it works less.
            if over_support && prepared.peak_torque.ratio > ROLL_ABOVE_TORQUE_RATIO {
                let raised = Lean::new(model, params, request)
                    .ok()
                    .map(|lean| lean.with_hip_of(model, &down));
                if let Some(lean) = raised
                    && let Ok(better) = lean.attempt(model, &lean.planner, request)
                    && better.peak_torque.ratio < prepared.peak_torque.ratio
                {
                    let (joint_from, ratio_from) =
                        (prepared.peak_torque.joint, prepared.peak_torque.ratio);
                    let (joint_to, ratio_to) = (better.peak_torque.joint, better.peak_torque.ratio);
                    let mut leaned = Vec::with_capacity(2);
                    if raise > 0.0 {
                        leaned.push(Adaptation::SupportArmRaised {
                            to: raise,
                            joint_from,
                            ratio_from,
                            joint_to,
                            ratio_to,
                        });
                    }
                    if roll > 0.0 {
                        leaned.push(Adaptation::TorsoRolled {
                            to: roll,
                            joint_from,
                            ratio_from,
                            joint_to,
                            ratio_to,
                        });
                    }
                    return Ok(AsRequested::Executable(Box::new(Executable {
                        prepared: better,
                        lean,
                        leaned,
                    })));
                }
            }
            return Ok(AsRequested::Executable(Box::new(Executable {
                prepared,
                lean: nominal,
                leaned: Vec::new(),
            })));
        }
        Err(e) if params.adapt && adapt::adaptable(&e) => e,
        Err(e) => return Err(e),
    };
    // The support arm raised (the torso leans less far over the support foot, the kick hip
    // further out), leaning forward, and both.
    let raised = over_support.then(|| {
        let mut named = Vec::with_capacity(2);
        if raise > 0.0 {
            named.push(Adaptation::SupportArmRaisedToReach { to: raise });
        }
        if roll > 0.0 {
            named.push(Adaptation::TorsoRolledToReach { to: roll });
        }
        (*params, named)
    });
    let forward = |p: &KickParams| {
        let leaned = KickParams {
            zmp_target_forward: p.zmp_target_forward + adapt::LEAN_FORWARD,
            ..*p
        };
        let named = Adaptation::LeanedForward {
            from: p.zmp_target_forward,
            to: leaned.zmp_target_forward,
        };
        (leaned, named)
    };
    let mut leans: Vec<(KickParams, Vec<Adaptation>)> = Vec::with_capacity(3);
    if let Some((p, a)) = &raised {
        leans.push((*p, a.clone()));
    }
    let (p, a) = forward(&down);
    leans.push((p, vec![a]));
    if let Some((p, mut a)) = raised {
        let (q, b) = forward(&p);
        a.push(b);
        leans.push((q, a));
    }
    // Leaning forward only helps where the target stays on the sole (and its lean exists).
    let mut others: Vec<(Lean, Vec<Adaptation>)> = leans
        .into_iter()
        .filter(|(p, _)| p.validate().is_ok())
        .filter_map(|(p, named)| {
            Lean::new(model, &p, request)
                .ok()
                .map(|lean| (lean.with_hip_of(model, &down), named))
        })
        .collect();
    // The request as given in each, like the nominal attempt (an early contact is reported,
    // not refused: it is what was asked for).
    let executable = others.iter().enumerate().find_map(|(i, (lean, _))| {
        lean.attempt(model, &lean.planner, request)
            .ok()
            .map(|prepared| (i, prepared))
    });
    if let Some((i, prepared)) = executable {
        let (lean, leaned) = others.swap_remove(i);
        return Ok(AsRequested::Executable(Box::new(Executable {
            prepared,
            lean,
            leaned,
        })));
    }
    Ok(AsRequested::Refused(Box::new(Refused {
        refusal,
        nominal,
        others,
    })))
}

/// The parameters with one ZMP target, and the stand, the planner geometry and the lean they
/// give ([`super::search::prepare`]).
pub(super) struct Lean {
    /// The kick parameters with this lean's ZMP target.
    pub(super) params: KickParams,
    stand: Stance,
    /// The planner parameters in this lean.
    pub(super) planner: PlannerParams,
    posture: Stance,
    solids: collision::Feet,
}

impl Lean {
    fn new(
        model: &RobotModel,
        params: &KickParams,
        request: &KickRequest,
    ) -> Result<Self, EngineError> {
        let (stand, planner) = stand_and_planner(model, params)?;
        check_ball_on_soles(model, &planner, request)?;
        let support = request.kick_foot.other();
        let side = support.lateral_sign();
        let target = Vector2::new(params.zmp_target_forward, -side * params.zmp_target_inward);
        let posture = lean_posture(
            model,
            &with_arm_raised(&stand, support, &params.arms),
            support,
            &target,
            params.torso_roll,
        )?;
        let solids = collision::Feet::new(model, params, support);
        Ok(Self {
            params: *params,
            stand,
            planner,
            posture,
            solids,
        })
    }

    /// This lean with the kick hip of its own posture where the planner geometry was given
    /// rather than derived (`derive_planner_geometry` false, as in the app, whose design holds
    /// the geometry derived once for `nominal`'s target): the kick hip and the strike-out
    /// circle's centre move by as much as the lean moves them; the user's other planner values
    /// are kept.
    fn with_hip_of(mut self, model: &RobotModel, nominal: &KickParams) -> Self {
        if self.params.derive_planner_geometry {
            return self;
        }
        let derived = |p: &KickParams| {
            stand_and_planner(
                model,
                &KickParams {
                    derive_planner_geometry: true,
                    ..*p
                },
            )
            .map(|(_, planner)| planner)
        };
        if let (Ok(here), Ok(there)) = (derived(&self.params), derived(nominal)) {
            self.planner.hip += here.hip - there.hip;
            self.planner.circle_centre += here.circle_centre - there.circle_centre;
        }
        self
    }

    /// The plan of `request` with `planner` in this lean and its checks ([`check_plan`]); the
    /// adaptations hold only the ankle held at its limit.
    fn attempt(
        &self,
        model: &RobotModel,
        planner: &PlannerParams,
        request: &KickRequest,
    ) -> Result<Prepared, EngineError> {
        self.attempt_planned(model, &plan(request, planner)?, request)
    }

    /// [`Lean::attempt`] with the plan of `request` made already.
    pub(super) fn attempt_planned(
        &self,
        model: &RobotModel,
        kick_plan: &KickPlan,
        request: &KickRequest,
    ) -> Result<Prepared, EngineError> {
        check_plan(
            model,
            &self.params,
            &self.posture,
            &self.solids,
            kick_plan,
            request,
        )
        .map(|checked| self.prepared(checked))
    }

    /// The prepared kick from what the checks gave.
    fn prepared(&self, (plan, raise, check, torque, clearance): Checked) -> Prepared {
        Prepared {
            stand: self.stand,
            plan,
            raise,
            clearance,
            adaptations: held_ankle(&check).into_iter().collect(),
            peak_speed: check.peak_speed,
            peak_speed_outside_contact: check.peak_speed_outside_contact,
            peak_speed_in_contact: check.peak_speed_in_contact,
            peak_torque: torque,
            zmp_target_forward: self.params.zmp_target_forward,
            support_roll: self.params.arms.support_roll,
            torso_roll: self.params.torso_roll,
        }
    }
}

/// The kick the engine executes for a request, before any cycle runs ([`plan_kick`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ExecutablePlan {
    /// The kick-foot plan.
    pub plan: KickPlan,
    /// What the engine changed of the request to make it executable, and how it executes it
    /// (empty: the request as given, the sole flat).
    pub adaptations: Vec<Adaptation>,
    /// The fastest kick-leg joint along the planned path relative to its velocity limit (with
    /// the torso held in the lean over the support foot; the balancer's torso motion adds to it).
    pub peak_joint_speed: PeakJointSpeed,
    /// The hardest-working motor while the kick foot is in the air, by inverse dynamics along
    /// the planned path relative to its effort limit (the torso held in the lean; the
    /// balancer's torso motion adds to it).
    pub peak_joint_torque: PeakJointTorque,
    /// The raise of the kick-foot path that keeps it clear of the support foot
    /// ([`collision::raise_for_clearance`]; none when the spline clears it as planned).
    pub raise: FootRaise,
    /// The smallest clearance between the foot solids along the commanded path, raised
    /// ([`collision::path_clearance`]; at least [`KickParams::foot_clearance`]).
    pub clearance: collision::FootClearance,
}

/// The kick-foot plan the engine executes for `request`, its adaptations and its fastest
/// kick-leg joint: what [`KickEngine::new`] plans and checks, without designing the balancer.
///
/// # Errors
/// Invalid parameters, an unreachable stand posture, or a request that cannot be executed even
/// adapted (the refusal of the requested kick).
pub fn plan_kick(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
) -> Result<ExecutablePlan, EngineError> {
    prepare(model, params, request).map(ExecutablePlan::from)
}

impl From<Prepared> for ExecutablePlan {
    fn from(p: Prepared) -> Self {
        Self {
            plan: p.plan,
            adaptations: p.adaptations,
            peak_joint_speed: p.peak_speed,
            peak_joint_torque: p.peak_torque,
            raise: p.raise,
            clearance: p.clearance,
        }
    }
}

/// The kick-foot plan of `request` as requested: what [`plan_kick`] gives when it needs no change
/// of the request — in the default lean or leaning forward, with an airborne ankle perhaps held
/// at its limit — without searching the adaptations when it does (two attempts at most, where
/// [`plan_kick`] may try a few hundred).
///
/// # Errors
/// Invalid parameters, an unreachable stand posture, or the refusal of the request as given
/// (the same as [`plan_kick`]'s when no adaptation helps).
pub fn plan_as_requested(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
) -> Result<ExecutablePlan, EngineError> {
    match as_requested(model, params, request)? {
        AsRequested::Executable(x) => {
            let Executable {
                mut prepared,
                leaned,
                ..
            } = *x;
            prepared.adaptations.splice(0..0, leaned);
            Ok(prepared.into())
        }
        AsRequested::Refused(refused) => Err(refused.refusal),
    }
}

/// The planner parameters the engine plans with for `params`: `params.planner`, with its start
/// pose, kick hip and strike-out circle centre derived from the stand posture (and its lean over
/// the support foot, arms down: the default lean) when `derive_planner_geometry` is set.
///
/// # Errors
/// Invalid parameters or an unreachable stand posture.
pub fn planner_params(
    model: &RobotModel,
    params: &KickParams,
) -> Result<PlannerParams, EngineError> {
    Ok(stand_and_planner(model, &arms_down(params))?.1)
}

/// `params` with the support arm down and the torso upright: the default lean
/// ([`ArmParams::support_roll`] and [`KickParams::torso_roll`] are the raise and the roll used
/// where they help).
fn arms_down(params: &KickParams) -> KickParams {
    KickParams {
        arms: ArmParams {
            support_roll: 0.0,
            ..params.arms
        },
        torso_roll: 0.0,
        ..*params
    }
}

pub(super) fn stand_and_planner(
    model: &RobotModel,
    params: &KickParams,
) -> Result<(Stance, PlannerParams), EngineError> {
    params.validate()?;
    let stand = stand_posture(model, &params.stand)?;
    let mut planner = params.planner;
    if params.derive_planner_geometry {
        // The planner works for a right kick over the left foot; the plan is mirrored for left kicks.
        let target = Vector2::new(params.zmp_target_forward, -params.zmp_target_inward);
        let lean = lean_posture(
            model,
            &with_arm_raised(&stand, Foot::Left, &params.arms),
            Foot::Left,
            &target,
            params.torso_roll,
        )?;
        let derived = PlannerParams::from_model(model, &stand, &lean);
        planner.start = derived.start;
        planner.hip = derived.hip;
        planner.circle_centre = derived.circle_centre;
        planner.foot_height = derived.foot_height;
    }
    Ok((stand, planner))
}

/// `stand` with the support-side arm raised as through the kick ([`ArmParams::support_roll`]):
/// the posture the lean over the support foot is computed from ([`lean_posture`] computes the
/// COM of its own postures; `stand`'s only starts its Newton steps).
pub(super) fn with_arm_raised(stand: &Stance, support: Foot, arms: &ArmParams) -> Stance {
    let mut raised = *stand;
    raised.q = with_support_arm_raised(&stand.q, support, arms, 1.0);
    raised
}
