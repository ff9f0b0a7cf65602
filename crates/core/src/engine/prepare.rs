//! From a kick request to the plan the engine executes, before any cycle runs: the lean over the
//! support foot, the kick-foot plan and the checks that the kick leg can follow it (joint limits,
//! reach, clearance from the support foot, the ball clear of the soles), and the adaptations that
//! make a refused request executable (issue "Kicks a real NAO can execute", items 3, 5 and 6).

use super::adapt::{self, Adaptation};
use super::collision;
use super::feasibility::{LegCheck, PeakJointSpeed, PeakJointTorque, check_kick_leg, peak_torque};
use super::foot_path::FootRaise;
use super::{EngineError, KickParams};
use crate::Foot;
use crate::geometry::convex_margin;
use crate::robot::model::RobotModel;
use crate::robot::posture::{Stance, lean_posture, stand_posture};
use crate::trajectory::{KickPlan, KickRequest, PlanError, PlannerParams, plan};
use nalgebra::Vector2;

/// The plan and postures of a kick, before any cycle runs.
pub(super) struct Prepared {
    pub(super) stand: Stance,
    pub(super) plan: KickPlan,
    pub(super) raise: FootRaise,
    pub(super) clearance: collision::FootClearance,
    pub(super) adaptations: Vec<Adaptation>,
    pub(super) peak_speed: PeakJointSpeed,
    /// The fastest kick-leg joint outside the ball contact (what a stretch of T slows).
    pub(super) peak_speed_outside_contact: PeakJointSpeed,
    pub(super) peak_torque: PeakJointTorque,
    /// The target ZMP's distance ahead of the ankle the kick was planned in, m (the parameters'
    /// own, or further forward: [`Adaptation::LeanedForward`]).
    pub(super) zmp_target_forward: f64,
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
enum AsRequested {
    /// The request as given is executable (in the default lean or leaning forward).
    Executable(Box<Prepared>),
    /// It is not, for a reason an adaptation may cure.
    Refused(Box<Refused>),
}

/// A request refused as given, and what its adaptations are tried in.
struct Refused {
    /// The refusal of the request in the default lean.
    refusal: EngineError,
    /// The default lean.
    nominal: Lean,
    /// The forward lean, where it exists.
    forward: Option<Lean>,
    /// The adaptation that names the forward lean.
    leaned: Adaptation,
}

/// The request as given, in the default lean, and, if it is refused for a reason an adaptation
/// may cure and [`KickParams::adapt`] is set, leaning forward; an executable kick with its
/// duration stretched where its joints would be too fast, if `stretch` is set
/// ([`Lean::stretched`]).
fn as_requested(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
    stretch: bool,
) -> Result<AsRequested, EngineError> {
    let nominal = Lean::new(model, params, request)?;
    let stretched = |lean: &Lean, prepared: Prepared| {
        if stretch {
            lean.stretched(model, &lean.planner, request, prepared)
        } else {
            prepared
        }
    };
    let refusal = match nominal.attempt(model, &nominal.planner, request) {
        Ok(prepared) => {
            return Ok(AsRequested::Executable(Box::new(stretched(
                &nominal, prepared,
            ))));
        }
        Err(e) if params.adapt && adapt::adaptable(&e) => e,
        Err(e) => return Err(e),
    };
    let forward_params = KickParams {
        zmp_target_forward: params.zmp_target_forward + adapt::LEAN_FORWARD,
        ..*params
    };
    // Leaning forward only helps where the target stays on the sole (and its lean exists).
    let forward = if forward_params.validate().is_ok() {
        Lean::new(model, &forward_params, request)
            .ok()
            .map(|lean| lean.with_hip_of(model, params))
    } else {
        None
    };
    let leaned = Adaptation::LeanedForward {
        from: params.zmp_target_forward,
        to: forward_params.zmp_target_forward,
    };
    // The request as given, like the nominal attempt (an early contact is reported, not
    // refused: it is what was asked for).
    if let Some(f) = &forward
        && let Ok(prepared) = f.attempt(model, &f.planner, request)
    {
        let mut prepared = stretched(f, prepared);
        prepared.adaptations.insert(0, leaned);
        return Ok(AsRequested::Executable(Box::new(prepared)));
    }
    Ok(AsRequested::Refused(Box::new(Refused {
        refusal,
        nominal,
        forward,
        leaned,
    })))
}

/// The plan and postures of a kick, before any cycle runs: the requested kick, or, if it cannot
/// be executed and [`KickParams::adapt`] is set, the nearest one that can ([`adapt`]): the request
/// as given in the forward lean, then the candidates in the default lean, then in the forward lean.
pub(super) fn prepare(
    model: &RobotModel,
    params: &KickParams,
    request: &KickRequest,
) -> Result<Prepared, EngineError> {
    let mut progress = Search::start(model, params, request);
    loop {
        match progress {
            Progress::Done(result) => return result,
            Progress::Pending(search) => progress = search.advance(model, usize::MAX),
        }
    }
}

/// Where a [`Search`] is after a step.
// A step's answer, moved once to its caller and never stored: boxing the plan would allocate.
#[allow(clippy::large_enum_variant)]
pub(super) enum Progress {
    /// Finished: the kick, or the refusal of the request as given.
    Done(Result<Prepared, EngineError>),
    /// Candidates remain to be tried.
    Pending(Search),
}

/// [`prepare`] in steps: the request as given at once ([`Search::start`]), then the candidates of
/// the adaptations a few at a time ([`Search::advance`]) in [`prepare`]'s order, so that it ends
/// with the same result.
pub(super) struct Search {
    /// The request searched for.
    request: KickRequest,
    /// Its refusal as given, and the leans the candidates are tried in.
    refused: Box<Refused>,
    /// The lean whose candidates are tried: 0 the default lean, 1 the forward lean.
    lean: usize,
    /// That lean's candidates ([`adapt::candidates`]).
    candidates: Vec<adapt::Candidate>,
    /// The next of them to try.
    next: usize,
}

impl Search {
    /// The request as given: done when it is executable or cannot be adapted, else the search of
    /// its adaptations, not yet begun.
    pub(super) fn start(
        model: &RobotModel,
        params: &KickParams,
        request: &KickRequest,
    ) -> Progress {
        match as_requested(model, params, request, true) {
            Ok(AsRequested::Executable(prepared)) => Progress::Done(Ok(*prepared)),
            Ok(AsRequested::Refused(refused)) => Progress::Pending(Self {
                request: *request,
                candidates: adapt::candidates(&refused.nominal.planner, request),
                refused,
                lean: 0,
                next: 0,
            }),
            Err(e) => Progress::Done(Err(e)),
        }
    }

    /// Tries up to `candidates` more candidates (at least one) with `model`, the robot the search
    /// was started with.
    pub(super) fn advance(mut self, model: &RobotModel, candidates: usize) -> Progress {
        let mut budget = candidates.max(1);
        loop {
            let lean = if self.lean == 0 {
                Some(&self.refused.nominal)
            } else {
                self.refused.forward.as_ref().filter(|_| self.lean == 1)
            };
            let Some(lean) = lean else {
                return Progress::Done(Err(self.refused.refusal));
            };
            let leaned = (self.lean == 1).then_some(self.refused.leaned);
            while let Some(candidate) = self.candidates.get(self.next) {
                if budget == 0 {
                    return Progress::Pending(self);
                }
                budget -= 1;
                self.next += 1;
                if let Some(prepared) = try_candidate(model, lean, leaned, candidate, &self.request)
                {
                    return Progress::Done(Ok(prepared));
                }
            }
            // This lean's candidates are spent: the forward lean's next, if it exists.
            self.lean += 1;
            self.next = 0;
            self.candidates = match (&self.refused.forward, self.lean) {
                (Some(f), 1) => adapt::candidates(&f.planner, &self.request),
                _ => Vec::new(),
            };
        }
    }

    /// (candidates tried, candidates in all).
    pub(super) fn progress(&self) -> (usize, usize) {
        let leans = if self.refused.forward.is_some() { 2 } else { 1 };
        (
            self.lean * self.candidates.len() + self.next,
            leans * self.candidates.len(),
        )
    }

    /// The refusal of the request as given (the search's result if no candidate is executed).
    pub(super) fn refusal(&self) -> &EngineError {
        &self.refused.refusal
    }
}

/// `candidate` in `lean` (leaning forward: `leaned` names it): the prepared kick if the engine
/// executes it, with every change listed.
fn try_candidate(
    model: &RobotModel,
    lean: &Lean,
    leaned: Option<Adaptation>,
    candidate: &adapt::Candidate,
    request: &KickRequest,
) -> Option<Prepared> {
    // A kick whose foot meets the ball before its contact segment (on the way back, or from the
    // side) would not kick where it was asked to: not a nearby kick (checked first, it is the
    // cheapest). The plan is made once and then checked.
    let candidate_plan = plan(&candidate.request, &candidate.planner).ok()?;
    if candidate_plan.early_contact {
        return None;
    }
    let prepared = lean
        .attempt_planned(model, &candidate_plan, &candidate.request)
        .ok()?;
    let mut prepared = lean.stretched(model, &candidate.planner, &candidate.request, prepared);
    let held = std::mem::take(&mut prepared.adaptations);
    let mut adaptations: Vec<Adaptation> = leaned.into_iter().collect();
    adaptations.extend(candidate.changes.iter().copied());
    adaptations.extend(held);
    prepared.adaptations = adaptations;
    // The plan answers the user's request: a lowered speed shows as a reduction.
    let plan = &mut prepared.plan;
    plan.request.speed = request.speed;
    plan.requested_speed = request.speed;
    plan.speed_reduced = plan.speed < request.speed;
    Some(prepared)
}

/// The parameters with one ZMP target, and the stand, the planner geometry and the lean they
/// give ([`prepare`]).
struct Lean {
    params: KickParams,
    stand: Stance,
    planner: PlannerParams,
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
        let posture = lean_posture(model, &stand, support, &target)?;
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
    fn attempt_planned(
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

    /// `prepared`, the kick of `request` planned with `planner` in this lean, or, if its fastest
    /// kick-leg joint outside the ball contact moves faster than
    /// [`KickParams::stretch_joint_speed_ratio`] × its velocity limit, the same kick with a
    /// longer duration T ([`adapt`], "Duration stretched": Tₖ₊₁ = Tₖ · max(1.1, ρₖ/ρ_max), at
    /// most [`adapt::STRETCH_TRIES`] tries up to [`adapt::STRETCH_MAX`] × T, the speed at the
    /// ball at least [`adapt::SLOWEST`] of `prepared`'s): of those that pass every check, the one
    /// whose joint is slowest, named by [`Adaptation::DurationStretched`] at the front of its
    /// adaptations; `prepared` itself when none is slower than it.
    fn stretched(
        &self,
        model: &RobotModel,
        planner: &PlannerParams,
        request: &KickRequest,
        prepared: Prepared,
    ) -> Prepared {
        let Some(bound) = self.params.stretch_joint_speed_ratio else {
            return prepared;
        };
        let ratio_from = prepared.peak_speed_outside_contact.ratio;
        let from = request.duration;
        let longest = (from * adapt::STRETCH_MAX).min(crate::trajectory::MAX_DURATION);
        let (mut duration, mut ratio) = (from, ratio_from);
        let mut best: Option<(Prepared, f64)> = None;
        for _ in 0..adapt::STRETCH_TRIES {
            if ratio <= bound || duration >= longest {
                break;
            }
            duration = (duration * (ratio / bound).max(1.1)).min(longest);
            let longer = KickRequest {
                duration,
                ..*request
            };
            let Ok(longer_plan) = plan(&longer, planner) else {
                continue;
            };
            // A longer T changes the spline's shape around the contact: where it would take the
            // foot out of the leg's reach, eq. 7 lowers the speed at the ball. Down to the
            // lowest speed the adaptations would try (`adapt::SLOWEST`) that is the issue's
            // remedy for a too fast command, and reported; below it the kick is too weak, and a
            // longer T only bends the curve further.
            if longer_plan.speed < prepared.plan.speed * adapt::SLOWEST * (1.0 - 1e-9) {
                break;
            }
            if longer_plan.early_contact {
                continue;
            }
            let Ok(stretched) = self.attempt_planned(model, &longer_plan, &longer) else {
                continue;
            };
            ratio = stretched.peak_speed_outside_contact.ratio;
            if best
                .as_ref()
                .is_none_or(|(b, _)| ratio < b.peak_speed_outside_contact.ratio)
            {
                best = Some((stretched, duration));
            }
        }
        match best {
            Some((mut stretched, to))
                if stretched.peak_speed_outside_contact.ratio < ratio_from =>
            {
                let ratio_to = stretched.peak_speed_outside_contact.ratio;
                stretched.adaptations.insert(
                    0,
                    Adaptation::DurationStretched {
                        from,
                        to,
                        ratio_from,
                        ratio_to,
                        speed_from: prepared.plan.speed,
                        speed_to: stretched.plan.speed,
                    },
                );
                stretched
            }
            _ => prepared,
        }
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
            peak_torque: torque,
            zmp_target_forward: self.params.zmp_target_forward,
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

/// [`plan_kick`] in steps, for a caller that must not wait for the whole search of the
/// adaptations (the app, in the share of a frame it has): the request as given at once
/// ([`PlanSearch::start`]: two attempts at most, 0.1–1 ms natively), then a few candidates at a
/// time ([`PlanSearch::advance`]; the search of a refused request tries 646 of them, 18–26 ms
/// natively). The candidates are tried in [`plan_kick`]'s order, so the search ends with exactly
/// its result, however it was divided.
pub struct PlanSearch(Search);

/// Where a [`PlanSearch`] is after a step.
// A step's answer, moved once to its caller (who keeps the search, or the result): boxing the
// plan would allocate.
#[allow(clippy::large_enum_variant)]
pub enum PlanProgress {
    /// Finished: what [`plan_kick`] returns.
    Done(Result<ExecutablePlan, EngineError>),
    /// Candidates remain to be tried.
    Pending(PlanSearch),
}

impl From<Progress> for PlanProgress {
    fn from(p: Progress) -> Self {
        match p {
            Progress::Done(result) => Self::Done(result.map(ExecutablePlan::from)),
            Progress::Pending(search) => Self::Pending(PlanSearch(search)),
        }
    }
}

impl PlanSearch {
    /// The request as given ([`plan_as_requested`]): done when the engine executes it as given or
    /// no adaptation can cure its refusal (or [`KickParams::adapt`] is off), else pending with no
    /// candidate tried.
    #[must_use]
    pub fn start(model: &RobotModel, params: &KickParams, request: &KickRequest) -> PlanProgress {
        Search::start(model, params, request).into()
    }

    /// Tries up to `candidates` more candidates (at least one) with `model`, the robot the search
    /// was started with.
    #[must_use]
    pub fn advance(self, model: &RobotModel, candidates: usize) -> PlanProgress {
        self.0.advance(model, candidates).into()
    }

    /// (candidates tried, candidates in all).
    #[must_use]
    pub fn progress(&self) -> (usize, usize) {
        self.0.progress()
    }

    /// The refusal of the request as given: the search's result if no candidate is executable.
    #[must_use]
    pub fn refusal(&self) -> &EngineError {
        self.0.refusal()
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
    match as_requested(model, params, request, false)? {
        AsRequested::Executable(p) => Ok((*p).into()),
        AsRequested::Refused(refused) => Err(refused.refusal),
    }
}

/// The planner parameters the engine plans with for `params`: `params.planner`, with its start
/// pose, kick hip and strike-out circle centre derived from the stand posture (and its lean over
/// the support foot) when `derive_planner_geometry` is set.
///
/// # Errors
/// Invalid parameters or an unreachable stand posture.
pub fn planner_params(
    model: &RobotModel,
    params: &KickParams,
) -> Result<PlannerParams, EngineError> {
    Ok(stand_and_planner(model, params)?.1)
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
        let lean = lean_posture(model, &stand, Foot::Left, &target)?;
        let derived = PlannerParams::from_model(model, &stand, &lean);
        planner.start = derived.start;
        planner.hip = derived.hip;
        planner.circle_centre = derived.circle_centre;
        planner.foot_height = derived.foot_height;
    }
    Ok((stand, planner))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::model::RobotModel;

    /// The search run to its end in steps of `step` candidates.
    fn in_steps(
        model: &RobotModel,
        params: &KickParams,
        request: &KickRequest,
        step: usize,
    ) -> (Result<ExecutablePlan, EngineError>, usize) {
        let mut progress = PlanSearch::start(model, params, request);
        let mut steps = 0;
        loop {
            match progress {
                PlanProgress::Done(result) => return (result, steps),
                PlanProgress::Pending(search) => {
                    let (tried, all) = search.progress();
                    assert!(tried < all, "{tried} of {all}");
                    // The refusal of the request as given, and as planned alone.
                    assert_eq!(
                        Some(search.refusal()),
                        plan_as_requested(model, params, request).err().as_ref()
                    );
                    steps += 1;
                    progress = search.advance(model, step);
                }
            }
        }
    }

    #[test]
    fn the_search_in_steps_ends_with_plan_kicks_result() {
        let model = RobotModel::nao_v6();
        let params = KickParams::default();
        let default = KickRequest::default();
        let requests = [
            // As requested: done at the start.
            (default, 0),
            // Adapted: a ball 35 mm further ahead and 55 mm further in.
            (
                KickRequest {
                    ball: Vector2::new(0.205, -0.045),
                    ..default
                },
                1,
            ),
            // A push shortened: a ball 30 mm further ahead.
            (
                KickRequest {
                    ball: Vector2::new(0.20, -0.10),
                    ..default
                },
                1,
            ),
            // Refused after the whole search: 50° at the default ball.
            (
                KickRequest {
                    direction: 50f64.to_radians(),
                    duration: 0.9,
                    ..default
                },
                2,
            ),
        ];
        for (request, kind) in requests {
            let whole = plan_kick(&model, &params, &request);
            match kind {
                0 => assert!(
                    whole
                        .as_ref()
                        .is_ok_and(|p| !p.adaptations.iter().any(Adaptation::changes_request))
                ),
                1 => assert!(
                    whole
                        .as_ref()
                        .is_ok_and(|p| p.adaptations.iter().any(Adaptation::changes_request))
                ),
                _ => assert!(whole.is_err()),
            }
            for step in [1, 7, 100, usize::MAX] {
                let (stepped, steps) = in_steps(&model, &params, &request, step);
                assert_eq!(stepped, whole, "{request:?} in steps of {step}");
                if kind == 0 {
                    assert_eq!(steps, 0);
                } else if step == 1 {
                    // A refused request tries every candidate of both leans, one per step.
                    assert!(steps > 1, "{steps} steps");
                }
            }
        }
    }
}
