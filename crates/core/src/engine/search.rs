//! The search for the kick the engine executes, in steps: the request as given at once, then the
//! candidates of the adaptations ([`adapt`]) a few at a time, then — for the kick found, when its
//! kick-leg joints would move too fast away from the ball — its duration stretch one longer
//! duration at a time ([`super::stretch`]). [`prepare`] runs it to its end; [`PlanSearch`] lets
//! the app spread it over the share of each frame it has, with exactly the same result.

use super::adapt::{self, Adaptation};
use super::prepare::{
    AsRequested, Executable, ExecutablePlan, Lean, Prepared, Refused, as_requested,
};
use super::stretch::{Found, Stretch};
use super::{EngineError, KickParams};
use crate::robot::model::RobotModel;
use crate::trajectory::{KickRequest, PlannerParams, plan};

/// The plan and postures of a kick, before any cycle runs: the requested kick, or, if it cannot
/// be executed and [`KickParams::adapt`] is set, the nearest one that can ([`adapt`]): the request
/// as given with the support arm raised (where [`super::ArmParams::support_roll`] allows it),
/// leaning forward, and both, then the candidates in the default lean (arms down) and in each of
/// those; its duration stretched where its joints would be too fast ([`super::stretch`]).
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
    /// Candidates or longer durations remain to be tried.
    Pending(Search),
}

/// [`prepare`] in steps.
pub(super) struct Search {
    /// The request searched for.
    request: KickRequest,
    /// What is being searched.
    stage: Stage,
}

/// The stage a [`Search`] is in.
enum Stage {
    /// The candidates of the adaptations of a request refused as given.
    Candidates(Candidates),
    /// The duration stretch of the kick found, and how that kick is reported.
    Stretching(Box<(Stretch, Found)>),
}

/// The candidates' stage of a [`Search`]: where it is among the candidates of each lean.
struct Candidates {
    /// The refusal of the request as given, and the leans the candidates are tried in.
    refused: Box<Refused>,
    /// The lean whose candidates are tried: 0 the default lean, then [`Refused::others`].
    lean: usize,
    /// Whether this is the second pass over the leans: the candidates with the strike-out
    /// pulled into reach, tried once every lean's others have failed.
    pull: bool,
    /// That lean's candidates ([`adapt::candidates`]).
    list: Vec<adapt::Candidate>,
    /// The next of them to try.
    next: usize,
}

/// Where a search is, for a progress display ([`PlanSearch::stage`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SearchStage {
    /// Trying the candidates of the adaptations of a request the engine refuses as given.
    Adapting {
        /// Candidates tried.
        tried: usize,
        /// Candidates in all.
        all: usize,
    },
    /// Trying lower speeds, then longer durations T, of an executable kick whose kick-leg joints
    /// would move faster than [`KickParams::contact_joint_speed_ratio`] × their velocity limits
    /// in the ball contact or [`KickParams::stretch_joint_speed_ratio`] × away from it.
    Stretching {
        /// Speeds and durations tried.
        tried: usize,
        /// The most that may be tried ([`adapt::SLOW_TRIES`] where the speed is searched, +
        /// [`adapt::STRETCH_TRIES`]).
        all: usize,
        /// The latest duration tried (the requested one before the first), s.
        duration: f64,
    },
}

impl Search {
    /// The request as given: done when it is executable and needs no stretch, or cannot be
    /// adapted; else the search of its adaptations or of its stretch, not yet begun.
    pub(super) fn start(
        model: &RobotModel,
        params: &KickParams,
        request: &KickRequest,
    ) -> Progress {
        match as_requested(model, params, request) {
            Ok(AsRequested::Executable(x)) => {
                let Executable {
                    prepared,
                    lean,
                    leaned,
                } = *x;
                let found = Found {
                    leaned,
                    ..Found::default()
                };
                let planner = lean.planner;
                Self::stretching(*request, lean, &planner, *request, prepared, found)
            }
            Ok(AsRequested::Refused(refused)) => Progress::Pending(Self {
                request: *request,
                stage: Stage::Candidates(Candidates {
                    list: adapt::candidates(&refused.nominal.planner, request, false),
                    refused,
                    pull: false,
                    lean: 0,
                    next: 0,
                }),
            }),
            Err(e) => Progress::Done(Err(e)),
        }
    }

    /// The kick `prepared` found for the user's `request` — planned in `lean` with `planner`
    /// for `kick_request` (the request, or a candidate's) and reported as `found` says — done,
    /// or its stretch to be searched.
    fn stretching(
        request: KickRequest,
        lean: Lean,
        planner: &PlannerParams,
        kick_request: KickRequest,
        prepared: Prepared,
        found: Found,
    ) -> Progress {
        if Stretch::needed(&lean.params, &prepared) {
            // The user's duration and the kick's speed there: the raise stretch's start, if the
            // kick was found at a longer duration for its raise. Where the candidate lowered the
            // speed itself, the speed at the user's request is the user's requested speed: every
            // lowering together stays above SLOWEST of it (the candidate's 0.7 v is not slowed
            // to 0.7 · 0.7 v).
            let (user_duration, kick_speed) = found
                .changes
                .iter()
                .find_map(|a| match *a {
                    Adaptation::DurationStretchedForRaise {
                        from, speed_from, ..
                    } => Some((from, speed_from)),
                    _ => None,
                })
                .unwrap_or((kick_request.duration, prepared.plan.speed));
            let user_speed = found.requested_speed.map_or(kick_speed, |requested| {
                adapt::floor_base(kick_request.speed, requested, kick_speed)
            });
            let user = (user_duration, user_speed);
            let stretch = Stretch::new(lean, planner, kick_request, prepared, user);
            Progress::Pending(Self {
                request,
                stage: Stage::Stretching(Box::new((stretch, found))),
            })
        } else {
            Progress::Done(Ok(found.report(prepared)))
        }
    }

    /// Tries up to `steps` more candidates or longer durations (at least one) with `model`, the
    /// robot the search was started with.
    pub(super) fn advance(self, model: &RobotModel, steps: usize) -> Progress {
        let mut budget = steps.max(1);
        let mut progress = Progress::Pending(self);
        while budget > 0 {
            let Progress::Pending(search) = progress else {
                break;
            };
            progress = search.advance_stage(model, &mut budget);
        }
        progress
    }

    /// [`Search::advance`] in the current stage: until the budget is spent or the stage ends.
    fn advance_stage(self, model: &RobotModel, budget: &mut usize) -> Progress {
        let Self { request, stage } = self;
        match stage {
            Stage::Candidates(c) => c.advance(request, model, budget),
            Stage::Stretching(boxed) => {
                let (mut stretch, found) = *boxed;
                while *budget > 0 && !stretch.done() {
                    *budget -= 1;
                    stretch.step(model);
                }
                if stretch.done() {
                    Progress::Done(Ok(found.report(stretch.finish())))
                } else {
                    Progress::Pending(Self {
                        request,
                        stage: Stage::Stretching(Box::new((stretch, found))),
                    })
                }
            }
        }
    }

    /// Where the search is.
    pub(super) fn stage(&self) -> SearchStage {
        match &self.stage {
            Stage::Candidates(Candidates {
                refused,
                lean,
                pull,
                list: _,
                next,
            }) => {
                // Every lean's list has the same length in each pass.
                let leans = refused.leans();
                let (first, second) = (adapt::candidate_count(false), adapt::candidate_count(true));
                let before = if *pull {
                    leans * first + lean * second
                } else {
                    lean * first
                };
                SearchStage::Adapting {
                    tried: before + next,
                    all: leans * (first + second),
                }
            }
            Stage::Stretching(boxed) => {
                let (tried, all, duration) = boxed.0.progress();
                SearchStage::Stretching {
                    tried,
                    all,
                    duration,
                }
            }
        }
    }

    /// What the search gives if it finds nothing better: the refusal of the request as given
    /// while the candidates are tried; the kick found, at its requested duration, while its
    /// stretch is.
    pub(super) fn interim(&self) -> Result<Prepared, EngineError> {
        match &self.stage {
            Stage::Candidates(c) => Err(c.refused.refusal.clone()),
            Stage::Stretching(boxed) => Ok(boxed.1.report(boxed.0.base().clone())),
        }
    }
}

impl Candidates {
    /// The candidates' part of [`Search::advance`] for the user's `request`.
    fn advance(self, request: KickRequest, model: &RobotModel, budget: &mut usize) -> Progress {
        let Self {
            refused,
            mut lean,
            mut pull,
            list: mut candidates,
            mut next,
        } = self;
        loop {
            let Some((here, leaned)) = refused.lean(lean) else {
                if pull {
                    return Progress::Done(Err(refused.refusal));
                }
                // Every lean's candidates are spent: the second pass, with the strike-out
                // pulled into reach, from the default lean.
                pull = true;
                lean = 0;
                next = 0;
                candidates = adapt::candidates(&refused.nominal.planner, &request, true);
                continue;
            };
            while let Some(candidate) = candidates.get(next) {
                if *budget == 0 {
                    return Progress::Pending(Search {
                        request,
                        stage: Stage::Candidates(Self {
                            refused,
                            lean,
                            pull,
                            list: candidates,
                            next,
                        }),
                    });
                }
                *budget -= 1;
                next += 1;
                if let Some(tried) = try_candidate(model, here, candidate, request.speed) {
                    let mut changes = candidate.changes.clone();
                    adapt::fill_pull(&mut changes, tried.prepared.plan.strike_out_pull);
                    changes.extend(tried.stretched);
                    let found = Found {
                        leaned,
                        changes,
                        requested_speed: Some(request.speed),
                    };
                    let planner = candidate.planner;
                    let here = refused.into_lean(lean);
                    return Search::stretching(
                        request,
                        here,
                        &planner,
                        tried.request,
                        tried.prepared,
                        found,
                    );
                }
            }
            // This lean's candidates are spent: the next lean's, if there is one.
            lean += 1;
            next = 0;
            candidates = refused.lean(lean).map_or_else(Vec::new, |(l, _)| {
                adapt::candidates(&l.planner, &request, pull)
            });
        }
    }
}

/// A candidate the engine executes: the kick, the request it was planned for (the candidate's,
/// or the same at a longer duration) and the adaptation that names that longer duration.
struct Tried {
    prepared: Prepared,
    request: KickRequest,
    stretched: Option<Adaptation>,
}

/// `candidate` in `lean`: the kick if the engine executes it — at its requested duration T, or,
/// where the feet come too close there, at the first of [`adapt::RAISE_STRETCH`] × T that passes
/// ([`Adaptation::DurationStretchedForRaise`]) with its speed at the ball no lower than
/// [`adapt::SLOWEST`] of the speed at the user's request (`user_speed`, m/s, where the
/// candidate lowered the speed).
fn try_candidate(
    model: &RobotModel,
    lean: &Lean,
    candidate: &adapt::Candidate,
    user_speed: f64,
) -> Option<Tried> {
    // A kick whose foot meets the ball before its contact segment (on the way back, or from the
    // side) would not kick where it was asked to: not a nearby kick (checked first, it is the
    // cheapest). The plan is made once and then checked.
    let candidate_plan = plan(&candidate.request, &candidate.planner).ok()?;
    if candidate_plan.early_contact {
        return None;
    }
    // A pull candidate whose strike-out was within reach is a candidate tried before.
    if candidate.planner.strike_out_into_reach && candidate_plan.strike_out_pull == 0.0 {
        return None;
    }
    match lean.attempt_planned(model, &candidate_plan, &candidate.request) {
        Ok(prepared) => Some(Tried {
            prepared,
            request: candidate.request,
            stretched: None,
        }),
        Err(EngineError::FeetCollide { .. }) => {
            let from = candidate.request.duration;
            let floor_base =
                adapt::floor_base(candidate.request.speed, user_speed, candidate_plan.speed);
            adapt::RAISE_STRETCH.iter().find_map(|&factor| {
                let longer = KickRequest {
                    duration: from * factor,
                    ..candidate.request
                };
                if longer.duration > crate::trajectory::MAX_DURATION {
                    return None;
                }
                let longer_plan = plan(&longer, &candidate.planner).ok()?;
                if longer_plan.early_contact
                    || longer_plan.speed < floor_base * adapt::SLOWEST * (1.0 - 1e-9)
                {
                    return None;
                }
                let prepared = lean.attempt_planned(model, &longer_plan, &longer).ok()?;
                Some(Tried {
                    stretched: Some(Adaptation::DurationStretchedForRaise {
                        from,
                        to: longer.duration,
                        speed_from: candidate_plan.speed,
                        speed_to: prepared.plan.speed,
                    }),
                    prepared,
                    request: longer,
                })
            })
        }
        Err(_) => None,
    }
}

/// [`super::plan_kick`] in steps, for a caller that must not wait for the whole search (the app,
/// in the share of a frame it has): the request as given at once ([`PlanSearch::start`]: two
/// attempts at most, 0.1–1 ms natively), then a few candidates of the adaptations at a time
/// ([`PlanSearch::advance`]; the search of a refused request with the arms down tries 864
/// of them, 21.5 ms natively in `plan_kick/refused_after_search`), then the longer durations of the kick found if its joints would be too fast (up to
/// [`adapt::STRETCH_TRIES`] plans with their checks, 0.5–1 ms each natively). Candidates and
/// durations are tried in [`super::plan_kick`]'s order, so the search ends with exactly its
/// result, however it was divided.
pub struct PlanSearch(Search);

/// Where a [`PlanSearch`] is after a step.
// A step's answer, moved once to its caller (who keeps the search, or the result): boxing the
// plan would allocate.
#[allow(clippy::large_enum_variant)]
pub enum PlanProgress {
    /// Finished: what [`super::plan_kick`] returns.
    Done(Result<ExecutablePlan, EngineError>),
    /// Candidates or longer durations remain to be tried.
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
    /// The request as given ([`super::plan_as_requested`]): done when the engine executes it as
    /// given and its joints are not too fast, or no adaptation can cure its refusal (or
    /// [`KickParams::adapt`] is off); else pending with nothing tried yet.
    #[must_use]
    pub fn start(model: &RobotModel, params: &KickParams, request: &KickRequest) -> PlanProgress {
        Search::start(model, params, request).into()
    }

    /// Tries up to `steps` more candidates or longer durations (at least one) with `model`, the
    /// robot the search was started with.
    #[must_use]
    pub fn advance(self, model: &RobotModel, steps: usize) -> PlanProgress {
        self.0.advance(model, steps).into()
    }

    /// Where the search is: the candidates of the adaptations, or the stretch of the kick found.
    #[must_use]
    pub fn stage(&self) -> SearchStage {
        self.0.stage()
    }

    /// What the search gives if it finds nothing better: the refusal of the request as given
    /// while it tries the adaptations, the kick found at its requested duration while it tries
    /// longer ones.
    ///
    /// # Errors
    /// The refusal of the request as given, while the adaptations are tried.
    pub fn interim(&self) -> Result<ExecutablePlan, EngineError> {
        self.0.interim().map(ExecutablePlan::from)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::{Adaptation, plan_as_requested, plan_kick};
    use nalgebra::Vector2;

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
                    let as_requested = plan_as_requested(model, params, request);
                    match search.stage() {
                        SearchStage::Adapting { tried, all } => {
                            assert!(tried < all, "{tried} of {all}");
                            // The refusal of the request as given, and as planned alone.
                            assert_eq!(search.interim().err(), as_requested.err());
                        }
                        SearchStage::Stretching {
                            tried,
                            all,
                            duration,
                        } => {
                            assert!(tried < all, "{tried} of {all}");
                            assert!(duration >= request.duration, "{duration} s");
                            // The kick found, at its requested duration (or the longer one it
                            // was found at for its raise): the request as given where the
                            // engine executes it.
                            let interim = search.interim();
                            assert!(interim.as_ref().is_ok_and(|p| {
                                let found_at = p
                                    .adaptations
                                    .iter()
                                    .find_map(|a| match *a {
                                        Adaptation::DurationStretchedForRaise { to, .. } => {
                                            Some(to)
                                        }
                                        _ => None,
                                    })
                                    .unwrap_or(request.duration);
                                (p.plan.duration() - found_at).abs() < 1e-12
                            }));
                            if as_requested.is_ok() {
                                assert_eq!(interim, as_requested);
                            }
                        }
                    }
                    steps += 1;
                    progress = search.advance(model, step);
                }
            }
        }
    }

    #[test]
    fn the_search_in_steps_ends_with_plan_kicks_result() {
        let model = RobotModel::nao_v6();
        // (Arms down: the requests below were chosen for that lean.)
        let mut default_params = KickParams::default();
        default_params.arms.support_roll = 0.0;
        // The former raise over the support foot (v_r = 2 m/s: a 60 ms fade-in) made the
        // strike-outs of outward kicks too fast: with it, they are stretched for speed.
        let former = KickParams {
            foot_raise_speed: 2.0,
            ..default_params
        };
        let upright = KickParams {
            torso_roll: 0.0,
            ..default_params
        };
        let default = KickRequest::default();
        let requests = [
            // As requested: done at the start (the paper's 25° kick).
            (
                KickRequest {
                    direction: 25f64.to_radians(),
                    duration: 0.9,
                    ..default
                },
                0,
            ),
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
            // Refused after the whole search, with the torso upright: 50° at the default ball.
            (
                KickRequest {
                    direction: 50f64.to_radians(),
                    duration: 0.9,
                    ..default
                },
                2,
            ),
            // Executable as requested, its strike-out too fast: stretched.
            (
                KickRequest {
                    direction: (-45f64).to_radians(),
                    duration: 0.9,
                    ..default
                },
                3,
            ),
            // Adapted (the push shortened), then stretched.
            (
                KickRequest {
                    ball: Vector2::new(0.14, -0.16),
                    direction: (-45f64).to_radians(),
                    duration: 0.9,
                    ..default
                },
                4,
            ),
            // With the default raise: the feet too close at T 0.9 s, a candidate found at a
            // longer T.
            (
                KickRequest {
                    direction: (-45f64).to_radians(),
                    duration: 0.9,
                    ..default
                },
                5,
            ),
            // The default kick: its support hip near the effort limit upright, the torso rolled.
            (default, 6),
        ];
        let stretched = |p: &ExecutablePlan| {
            p.adaptations
                .iter()
                .any(|a| matches!(a, Adaptation::DurationStretched { .. }))
        };
        let candidate_changes = |p: &ExecutablePlan| {
            p.adaptations
                .iter()
                .filter(|a| {
                    a.changes_request() && !matches!(a, Adaptation::SpeedLoweredForServos { .. })
                })
                .count()
        };
        for (request, kind) in requests {
            let params = match kind {
                2 => upright,
                3 | 4 => former,
                _ => default_params,
            };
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
                2 => assert!(whole.is_err()),
                // (The speed lowered for the contact may come with the stretch: it is part of
                // the same search.)
                3 => assert!(
                    whole
                        .as_ref()
                        .is_ok_and(|p| { stretched(p) && candidate_changes(p) == 1 })
                ),
                4 => assert!(
                    whole
                        .as_ref()
                        .is_ok_and(|p| { stretched(p) && candidate_changes(p) > 1 })
                ),
                5 => assert!(whole.as_ref().is_ok_and(|p| {
                    p.adaptations
                        .iter()
                        .any(|a| matches!(a, Adaptation::DurationStretchedForRaise { .. }))
                })),
                _ => assert!(whole.as_ref().is_ok_and(|p| {
                    matches!(p.adaptations.first(), Some(Adaptation::TorsoRolled { .. }))
                })),
            }
            for step in [1, 7, 100, usize::MAX] {
                let (stepped, steps) = in_steps(&model, &params, &request, step);
                assert_eq!(stepped, whole, "{request:?} in steps of {step}");
                if kind == 0 || kind == 6 {
                    // (the roll is chosen with the request as given, before any search)
                    assert_eq!(steps, 0);
                } else if step == 1 {
                    // A refused request tries every candidate of both leans, one per step; a
                    // stretch one longer duration per step.
                    assert!(steps > 1, "{steps} steps");
                } else if kind == 3 && step == usize::MAX {
                    // Everything in one step after the start.
                    assert_eq!(steps, 1);
                }
            }
        }
    }
}
