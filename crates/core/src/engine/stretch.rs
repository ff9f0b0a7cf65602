//! The duration stretch of a kick that passes every check but whose kick-leg joints would move
//! too fast away from the ball ([`super::adapt`], "Duration stretched"), one longer duration at a
//! time, so that the sliced search ([`super::search`]) can spread it over frames like the
//! candidates of the adaptations.
//!
//! With ρ the fastest kick-leg joint outside the ball contact over its velocity limit and ρ_max
//! = [`super::KickParams::stretch_joint_speed_ratio`]: while ρₖ > ρ_max the kick is planned again
//! with Tₖ₊₁ = Tₖ · max(1.1, ρₖ/ρ_max) (ρ falls about as 1/T in the strike-out and the
//! retraction), at most [`adapt::STRETCH_TRIES`] times and up to [`adapt::STRETCH_MAX`] × T (and
//! [`crate::trajectory::MAX_DURATION`]). A longer T changes the spline's shape around the
//! contact: where it would take the foot out of the leg's reach eq. 7 lowers the speed at the
//! ball, and below [`adapt::SLOWEST`] of the speed of the kick at its requested T the stretch
//! stops. Of the longer kicks that pass every check the one with the smallest ρ is executed if
//! its ρ is smaller than at the requested T, named by [`Adaptation::DurationStretched`] at the
//! front of its adaptations; otherwise the kick at its requested T.

use super::KickParams;
use super::adapt::{self, Adaptation};
use super::prepare::{Lean, Prepared};
use crate::robot::model::RobotModel;
use crate::trajectory::{KickRequest, PlannerParams, plan};

/// A stretch in progress: the kick at its requested duration and the longer ones tried so far.
pub(super) struct Stretch {
    /// The lean the kick is planned in.
    lean: Lean,
    /// The planner parameters of the kick (a candidate's, or the lean's own).
    planner: PlannerParams,
    /// The kick's request at its requested duration T.
    request: KickRequest,
    /// The kick at T.
    base: Prepared,
    /// ρ_max.
    bound: f64,
    /// The speed at the ball below which the stretch stops, m/s: [`adapt::SLOWEST`] of the
    /// kick's speed at the user's duration (before a raise stretch, if there was one).
    slowest: f64,
    /// The longest duration tried, s.
    longest: f64,
    /// The duration of the latest try, s.
    duration: f64,
    /// ρ of the latest kick that passed its checks (of the base before any try).
    ratio: f64,
    /// Tries made.
    tries: usize,
    /// The stretch stopped before its tries were spent (the speed at the ball fell too low).
    stopped: bool,
    /// The slowest of the longer kicks that passed every check, and its duration, s.
    best: Option<(Prepared, f64)>,
}

impl Stretch {
    /// Whether `base`, a kick planned with `params`, needs a stretch: the stretch is on and its
    /// fastest kick-leg joint outside the contact exceeds the bound.
    pub(super) fn needed(params: &KickParams, base: &Prepared) -> bool {
        params
            .stretch_joint_speed_ratio
            .is_some_and(|bound| base.peak_speed_outside_contact.ratio > bound)
    }

    /// The stretch of `base`, the kick of `request` planned with `planner` in `lean` (done at
    /// once where it is not [`Stretch::needed`]). `user` is the user's duration T, s, and the
    /// kick's speed at the ball there, m/s: where `base` is already stretched for its raise
    /// ([`Adaptation::DurationStretchedForRaise`]) the two stretches together stay within
    /// [`adapt::STRETCH_MAX`] × T and above [`adapt::SLOWEST`] of that speed, as one stretch does.
    pub(super) fn new(
        lean: Lean,
        planner: &PlannerParams,
        request: KickRequest,
        base: Prepared,
        user: (f64, f64),
    ) -> Self {
        let bound = lean
            .params
            .stretch_joint_speed_ratio
            .unwrap_or(f64::INFINITY);
        let ratio = base.peak_speed_outside_contact.ratio;
        let (user_duration, user_speed) = user;
        let longest = (user_duration * adapt::STRETCH_MAX).min(crate::trajectory::MAX_DURATION);
        Self {
            lean,
            planner: *planner,
            request,
            slowest: user_speed * adapt::SLOWEST,
            base,
            bound,
            longest,
            duration: request.duration,
            ratio,
            tries: 0,
            stopped: false,
            best: None,
        }
    }

    /// Whether no longer duration is left to try.
    pub(super) fn done(&self) -> bool {
        self.stopped
            || self.tries >= adapt::STRETCH_TRIES
            || self.ratio <= self.bound
            || self.duration >= self.longest
    }

    /// Plans and checks the next longer duration (nothing when [`Stretch::done`]).
    pub(super) fn step(&mut self, model: &RobotModel) {
        if self.done() {
            return;
        }
        self.tries += 1;
        self.duration = (self.duration * (self.ratio / self.bound).max(1.1)).min(self.longest);
        let longer = KickRequest {
            duration: self.duration,
            ..self.request
        };
        let Ok(longer_plan) = plan(&longer, &self.planner) else {
            return;
        };
        // Down to the lowest speed the adaptations would try (`adapt::SLOWEST`) a speed lowered
        // by eq. 7 on the longer curve is the remedy for a too fast command, and
        // reported; below it the kick is too weak, and a longer T only bends the curve further.
        if longer_plan.speed < self.slowest * (1.0 - 1e-9) {
            self.stopped = true;
            return;
        }
        if longer_plan.early_contact {
            return;
        }
        let Ok(stretched) = self.lean.attempt_planned(model, &longer_plan, &longer) else {
            return;
        };
        self.ratio = stretched.peak_speed_outside_contact.ratio;
        if self
            .best
            .as_ref()
            .is_none_or(|(b, _)| self.ratio < b.peak_speed_outside_contact.ratio)
        {
            self.best = Some((stretched, self.duration));
        }
    }

    /// (durations tried, the most that may be tried) and the latest duration tried, s.
    pub(super) const fn progress(&self) -> (usize, usize, f64) {
        (self.tries, adapt::STRETCH_TRIES, self.duration)
    }

    /// The kick at its requested duration (what the stretch gives if no longer one is better).
    pub(super) const fn base(&self) -> &Prepared {
        &self.base
    }

    /// The kick to execute: the slowest longer one, named, if it is slower than the base, else
    /// the base.
    pub(super) fn finish(self) -> Prepared {
        let ratio_from = self.base.peak_speed_outside_contact.ratio;
        match self.best {
            Some((mut stretched, to))
                if stretched.peak_speed_outside_contact.ratio < ratio_from =>
            {
                let ratio_to = stretched.peak_speed_outside_contact.ratio;
                stretched.adaptations.insert(
                    0,
                    Adaptation::DurationStretched {
                        from: self.request.duration,
                        to,
                        ratio_from,
                        ratio_to,
                        speed_from: self.base.plan.speed,
                        speed_to: stretched.plan.speed,
                    },
                );
                stretched
            }
            _ => self.base,
        }
    }
}

/// How a kick found by the search is reported: the forward lean it was found in, the changes of
/// the candidate it is, and the user's requested speed when the candidate lowered it.
#[derive(Clone, Debug, Default)]
pub(super) struct Found {
    /// [`Adaptation::LeanedForward`] when found in the forward lean.
    pub(super) leaned: Option<Adaptation>,
    /// The candidate's changes of the request (none: the request as given).
    pub(super) changes: Vec<Adaptation>,
    /// The user's requested speed, m/s, for a candidate (the plan answers the user's request).
    pub(super) requested_speed: Option<f64>,
}

impl Found {
    /// `prepared` with its adaptations in the order they are reported — the lean, the candidate's
    /// changes, then what the kick itself holds (the stretch, an ankle held at its limit) — and
    /// its plan answering the user's requested speed (a lowered speed shows as a reduction).
    pub(super) fn report(&self, mut prepared: Prepared) -> Prepared {
        let held = std::mem::take(&mut prepared.adaptations);
        let mut adaptations: Vec<Adaptation> = self.leaned.into_iter().collect();
        adaptations.extend(self.changes.iter().copied());
        adaptations.extend(held);
        prepared.adaptations = adaptations;
        if let Some(speed) = self.requested_speed {
            let plan = &mut prepared.plan;
            plan.request.speed = speed;
            plan.requested_speed = speed;
            plan.speed_reduced = plan.speed < speed;
        }
        prepared
    }
}
