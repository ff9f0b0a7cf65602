//! The speed and duration stretch of a kick that passes every check but whose kick-leg joints
//! would move faster than the servos follow ([`super::adapt`], "Speed lowered for the servos",
//! "Duration stretched"), one try at a time, so that the sliced search ([`super::search`]) can
//! spread it over frames like the candidates of the adaptations.
//!
//! **In the contact** the foot runs the contact segment at the requested speed v, so only a
//! lower v slows its joints. With ρ_c the fastest kick-leg joint in the contact over its
//! velocity limit and ρ_c,max = [`super::KickParams::contact_joint_speed_ratio`], the speed is
//! lowered first: ρ_c grows about in proportion to v, so the first try is
//! v₁ = v · ρ_c,max/ρ_c (no lower than the floor); then the tries bisect between the fastest
//! speed found within the bound and the slowest found beyond it, until the two lie within
//! [`BISECTION_END`] · v, at most [`adapt::SLOW_TRIES`] tries. The fastest speed
//! within the bound is kept; where even the floor is beyond it, the slowest-moving kick tried if
//! it removes at least half of the excess ρ_c − ρ_c,max ([`Adaptation::SpeedLoweredForServos`]).
//! The floor is [`adapt::SLOWEST`] of the speed at the user's request, whatever lowered it.
//!
//! **Away from the ball** a longer T slows the wind-up and the return.
//! With ρ the fastest kick-leg joint outside the ball contact over its velocity limit and ρ_max
//! = [`super::KickParams::stretch_joint_speed_ratio`], the stretch looks for the shortest
//! duration whose kick passes every check with ρ ≤ ρ_max, at most [`adapt::STRETCH_TRIES`] tries
//! and up to [`adapt::STRETCH_MAX`] × T (and [`crate::trajectory::MAX_DURATION`]):
//!
//! 1. *Bracket*: Tₖ₊₁ = T_lo · max(1.1, ρ/ρ_max), with T_lo the longest duration tried whose kick
//!    passes every check, moves slower than every shorter one but still too fast (T at first),
//!    and ρ the latest ρ found (ρ falls roughly as 1/T in the strike-out and the retraction, more
//!    slowly where the swing-out's stop is the fastest part), until a try gives ρ ≤ ρ_max, its
//!    speed at the ball falls below the floor, or it fails a check. A longer T changes the
//!    spline's shape around the contact: where it would take the foot out of the leg's reach
//!    eq. 7 lowers the speed at the ball, and below [`adapt::SLOWEST`] of the speed of the kick at
//!    its requested T the kick is too weak.
//! 2. *Bisect*: with T_hi the shortest duration tried that is slow enough, too slow at the ball,
//!    fails a check (the kick at T passed them all: a longer curve fails them) or moves no
//!    slower than a shorter one (ρ is not monotonic in T: a long step may pass its minimum),
//!    Tₖ₊₁ = (T_lo + T_hi)/2, until the two lie within [`BISECTION_END`] × T of each other — so
//!    that a first step that overshoots finds a shorter stretch that suffices, and a step beyond
//!    the speed floor or into a failing check still finds a duration below it (the ladder alone
//!    gave up there: the fast kick, 1.33 × with the bound at 1.0, was not stretched at all).
//!
//! The shortest longer kick with ρ ≤ ρ_max is executed; where none was found, the one with the
//! smallest ρ if it is smaller than at the requested T; either named by
//! [`Adaptation::DurationStretched`] at the front of its adaptations; otherwise the kick at its
//! requested T.

use super::KickParams;
use super::PeakJointSpeed;
use super::adapt::{self, Adaptation};
use super::prepare::{Lean, Prepared};
use crate::robot::model::RobotModel;
use crate::trajectory::{KickRequest, PlannerParams, plan};

/// The bisection of the stretch ends when its bracket is this narrow, as a share of the
/// requested T (2 %: 18 ms of a T 0.9 s kick, less than two engine cycles).
pub const BISECTION_END: f64 = 0.02;

/// The speed search in the contact (module documentation): the speeds tried so far.
struct Slowing {
    /// ρ_c,max.
    bound: f64,
    /// The speed planned for the request, v, m/s.
    from: f64,
    /// The fastest joint in the contact at v.
    peak_from: PeakJointSpeed,
    /// The floor of the speeds tried, m/s ([`adapt::SLOWEST`] · v).
    floor: f64,
    /// The slowest speed tried whose contact is still too fast (v before any try), m/s, and its
    /// ρ_c.
    too_fast: (f64, f64),
    /// The fastest speed tried whose kick fails a check or is within the bound (the floor
    /// before any try), m/s.
    lower: f64,
    /// Whether the floor itself was tried.
    floor_tried: bool,
    /// The fastest kick within the bound, and its requested speed, m/s.
    found: Option<(Prepared, f64)>,
    /// The kick with the smallest ρ_c of those that passed every check, and its speed, m/s.
    best: Option<(Prepared, f64)>,
    /// Tries made.
    tries: usize,
}

impl Slowing {
    /// Whether no further speed is left to try.
    fn done(&self) -> bool {
        let bracket = self.too_fast.0 - self.lower <= BISECTION_END * self.from;
        self.tries >= adapt::SLOW_TRIES
            || (bracket && (self.found.is_some() || self.floor_tried))
            || (self.floor_tried && self.found.is_none() && self.lower >= self.floor)
    }

    /// The next speed to try, m/s.
    fn next(&self) -> f64 {
        if self.found.is_some() || self.floor_tried {
            0.5 * (self.lower + self.too_fast.0)
        } else {
            let (v, ratio) = self.too_fast;
            (v * self.bound / ratio * (1.0 - 1e-3)).max(self.floor)
        }
    }

    /// Records the try at `speed`: its kick, if it passed every check.
    fn record(&mut self, speed: f64, kick: Option<Prepared>) {
        self.tries += 1;
        if speed <= self.floor {
            self.floor_tried = true;
        }
        let Some(kick) = kick else {
            self.lower = self.lower.max(speed);
            return;
        };
        let ratio = kick.peak_speed_in_contact.ratio;
        if self
            .best
            .as_ref()
            .is_none_or(|(b, _)| ratio < b.peak_speed_in_contact.ratio)
        {
            self.best = Some((kick.clone(), speed));
        }
        if ratio <= self.bound {
            self.lower = self.lower.max(speed);
            if self.found.as_ref().is_none_or(|(_, v)| speed > *v) {
                self.found = Some((kick, speed));
            }
        } else if speed < self.too_fast.0 {
            self.too_fast = (speed, ratio);
        }
    }

    /// The slowed kick, its requested speed and the adaptation that names it: the fastest
    /// within the bound, else the slowest-moving one if it moves slower than at v.
    fn result(self) -> Option<(Prepared, f64, Adaptation)> {
        // A kick beyond the bound even at the floor is taken only where the lower speed removes
        // at least half of the excess (the fast kick: 1.77 × → 1.24 × at 0.70 of its speed),
        // not where the contact's fastest joint hardly depends on the speed (1.40 × → 1.37 ×).
        let halfway = self.peak_from.ratio - 0.5 * (self.peak_from.ratio - self.bound);
        let (kick, speed) = self.found.or(self
            .best
            .filter(|(k, _)| k.peak_speed_in_contact.ratio <= halfway))?;
        let peak = kick.peak_speed_in_contact;
        (peak.ratio < self.peak_from.ratio).then(|| {
            let adaptation = Adaptation::SpeedLoweredForServos {
                from: self.from,
                to: kick.plan.speed,
                joint: self.peak_from.joint,
                ratio_from: self.peak_from.ratio,
                joint_to: peak.joint,
                ratio_to: peak.ratio,
            };
            (kick, speed, adaptation)
        })
    }
}

/// A stretch in progress: the kick at its requested duration and the longer ones tried so far.
pub(super) struct Stretch {
    /// The speed search in the contact, while it runs.
    slowing: Option<Slowing>,
    /// The requested speed of the kick before the speed search, m/s.
    slowed_from: f64,
    /// The speeds the speed search may try (0 where it is not needed) and has tried.
    slow_tries: (usize, usize),
    /// [`Adaptation::SpeedLoweredForServos`] once the speed search lowered the speed, and the
    /// kick as requested it replaced as the base.
    slowed: Option<(Adaptation, Box<Prepared>)>,
    /// The lean the kick is planned in.
    lean: Lean,
    /// The planner parameters of the kick (a candidate's, or the lean's own).
    planner: PlannerParams,
    /// The kick's request at its requested duration T (at the lowered speed once slowed).
    request: KickRequest,
    /// The kick at T (the slowed one once slowed).
    base: Prepared,
    /// ρ_max.
    bound: f64,
    /// The speed at the ball below which a longer kick is too weak, m/s: [`adapt::SLOWEST`] of
    /// the kick's speed at the user's duration (before a raise stretch, if there was one).
    slowest: f64,
    /// The longest duration that may be tried, s.
    longest: f64,
    /// The duration of the latest try, s.
    duration: f64,
    /// T_lo: the longest duration tried whose kick passes every check but is still too fast (T
    /// before any try), s.
    too_fast: f64,
    /// T_hi: the shortest duration tried whose kick is slow enough, too slow at the ball or
    /// fails a check, s.
    upper: Option<f64>,
    /// ρ of the latest kick that passed its checks (of the base before any try).
    ratio: f64,
    /// Tries made.
    tries: usize,
    /// The shortest longer kick with ρ ≤ ρ_max, and its duration, s.
    shortest: Option<(Prepared, f64)>,
    /// The longer kick with the smallest ρ (of those that passed every check), and its
    /// duration, s.
    best: Option<(Prepared, f64)>,
}

impl Stretch {
    /// Whether `base`, a kick planned with `params`, needs a stretch: the stretch is on and its
    /// fastest kick-leg joint outside the contact exceeds the bound, or the contact's bound is on
    /// and the fastest joint in the contact exceeds it.
    pub(super) fn needed(params: &KickParams, base: &Prepared) -> bool {
        params
            .stretch_joint_speed_ratio
            .is_some_and(|bound| base.peak_speed_outside_contact.ratio > bound)
            || params
                .contact_joint_speed_ratio
                .is_some_and(|bound| base.peak_speed_in_contact.ratio > bound)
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
        // The floor of the speed search is that of every lowering of the speed: SLOWEST of the
        // speed at the user's request (a candidate may have lowered it already).
        let floor = user_speed * adapt::SLOWEST;
        let slowing = lean
            .params
            .contact_joint_speed_ratio
            .filter(|bound| base.peak_speed_in_contact.ratio > *bound && base.plan.speed > floor)
            .map(|bound| Slowing {
                bound,
                // The speed planned (eq. 7 may have lowered the requested one).
                from: base.plan.speed,
                peak_from: base.peak_speed_in_contact,
                floor,
                too_fast: (base.plan.speed, base.peak_speed_in_contact.ratio),
                lower: floor,
                floor_tried: false,
                found: None,
                best: None,
                tries: 0,
            });
        Self {
            slow_tries: (
                if slowing.is_some() {
                    adapt::SLOW_TRIES
                } else {
                    0
                },
                0,
            ),
            slowing,
            slowed_from: request.speed,
            slowed: None,
            lean,
            planner: *planner,
            request,
            slowest: user_speed * adapt::SLOWEST,
            base,
            bound,
            longest,
            duration: request.duration,
            too_fast: request.duration,
            upper: None,
            ratio,
            tries: 0,
            shortest: None,
            best: None,
        }
    }

    /// Whether no further speed or duration is left to try.
    pub(super) fn done(&self) -> bool {
        if self.slowing.is_some() {
            return false;
        }
        let settled = match self.upper {
            Some(hi) => hi - self.too_fast <= BISECTION_END * self.request.duration,
            None => self.duration >= self.longest,
        };
        settled || self.tries >= adapt::STRETCH_TRIES || self.ratio <= self.bound && self.tries == 0
    }

    /// Plans and checks the next speed or duration (nothing when [`Stretch::done`]).
    pub(super) fn step(&mut self, model: &RobotModel) {
        if let Some(slowing) = &mut self.slowing {
            let speed = slowing.next();
            let slower = KickRequest {
                speed,
                ..self.request
            };
            let kick = plan(&slower, &self.planner)
                .ok()
                .filter(|p| !p.early_contact)
                .and_then(|p| self.lean.attempt_planned(model, &p, &slower).ok());
            slowing.record(speed, kick);
            self.slow_tries.1 = slowing.tries;
            if slowing.done()
                && let Some(slowing) = self.slowing.take()
                && let Some((kick, speed, adaptation)) = slowing.result()
            {
                // The duration stretch, if it is needed, starts from the slowed kick.
                self.request.speed = speed;
                self.ratio = kick.peak_speed_outside_contact.ratio;
                let given = std::mem::replace(&mut self.base, kick);
                self.slowed = Some((adaptation, Box::new(given)));
            }
            return;
        }
        if self.done() {
            return;
        }
        self.tries += 1;
        self.duration = match self.upper {
            Some(hi) => 0.5 * (self.too_fast + hi),
            None => (self.too_fast * (self.ratio / self.bound).max(1.1)).min(self.longest),
        };
        let longer = KickRequest {
            duration: self.duration,
            ..self.request
        };
        let Ok(longer_plan) = plan(&longer, &self.planner) else {
            self.bound_above();
            return;
        };
        // Down to the lowest speed the adaptations would try (`adapt::SLOWEST`) a speed lowered
        // by eq. 7 on the longer curve is the remedy for a too fast command, and
        // reported; below it the kick is too weak, and a longer T only bends the curve further.
        if longer_plan.speed < self.slowest * (1.0 - 1e-9) {
            self.bound_above();
            return;
        }
        let checked = if longer_plan.early_contact {
            None
        } else {
            self.lean.attempt_planned(model, &longer_plan, &longer).ok()
        };
        let Some(stretched) = checked else {
            self.bound_above();
            return;
        };
        self.ratio = stretched.peak_speed_outside_contact.ratio;
        let slowest_yet = self
            .best
            .as_ref()
            .map_or(self.base.peak_speed_outside_contact.ratio, |(b, _)| {
                b.peak_speed_outside_contact.ratio
            });
        let slower = self.ratio < slowest_yet;
        if slower {
            self.best = Some((stretched.clone(), self.duration));
        }
        if self.ratio <= self.bound {
            self.bound_above();
            if self
                .shortest
                .as_ref()
                .is_none_or(|(_, t)| self.duration < *t)
            {
                self.shortest = Some((stretched, self.duration));
            }
        } else if slower {
            self.too_fast = self.too_fast.max(self.duration);
        } else {
            // Longer, and no slower than a shorter kick: ρ is not falling with T here (the step
            // went past a minimum), so the search turns back.
            self.bound_above();
        }
    }

    /// The latest duration tried bounds the search from above (its kick is slow enough, too
    /// slow at the ball, fails a check — a longer T bends the curve further, and the kick at
    /// the requested T passed every check — or is no slower than a shorter one).
    fn bound_above(&mut self) {
        self.upper = Some(self.upper.map_or(self.duration, |hi| hi.min(self.duration)));
    }

    /// (speeds and durations tried, the most that may be tried) and the latest duration tried,
    /// s.
    pub(super) const fn progress(&self) -> (usize, usize, f64) {
        let (may, made) = self.slow_tries;
        (made + self.tries, may + adapt::STRETCH_TRIES, self.duration)
    }

    /// The kick as requested, at its requested duration and speed (what the search shows while it
    /// runs).
    pub(super) fn base(&self) -> &Prepared {
        self.slowed.as_ref().map_or(&self.base, |(_, given)| given)
    }

    /// The kick to execute: the shortest longer one that is slow enough, else the slowest longer
    /// one if it is slower than the base, named; else the base — each with the speed lowering for
    /// the contact, if there was one, named first.
    pub(super) fn finish(self) -> Prepared {
        let ratio_from = self.base.peak_speed_outside_contact.ratio;
        let mut kick = match self.shortest.or(self.best) {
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
        };
        if let Some((slowed, _)) = self.slowed {
            // The plan answers the requested speed; the lower one shows as a reduction.
            let requested = self.slowed_from;
            let plan = &mut kick.plan;
            plan.request.speed = requested;
            plan.requested_speed = requested;
            plan.speed_reduced = plan.speed < requested;
            kick.adaptations.insert(0, slowed);
        }
        kick
    }
}

/// How a kick found by the search is reported: the lean it was found in, the changes of
/// the candidate it is, and the user's requested speed when the candidate lowered it.
#[derive(Clone, Debug, Default)]
pub(super) struct Found {
    /// The adaptations that name the lean it was found in where that is not the default one
    /// ([`Adaptation::SupportArmRaised`], [`Adaptation::SupportArmRaisedToReach`],
    /// [`Adaptation::LeanedForward`]).
    pub(super) leaned: Vec<Adaptation>,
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
        let mut adaptations: Vec<Adaptation> = self.leaned.clone();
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
