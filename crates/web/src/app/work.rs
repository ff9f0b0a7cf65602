//! The app's background work and its share of each frame: re-planning an edited design, the
//! simulations in frame slices, the robustness study and the search for a ball position that
//! works.

use super::planning::{self, Planned};
use super::{Job, KickStudio};
use crate::run::{PlantChoice, SimulationJob};
use kick_core::engine::suggest::ball_may_help;
use kick_core::engine::{PlanProgress, SearchStage};
use web_time::{Duration, Instant};

/// The most time the engine's simulation may take per frame (building the engines of a new
/// design included): a whole kick (about 300–370 cycles per controller) then spreads over a few
/// frames.
pub const SIMULATION_BUDGET: Duration = Duration::from_millis(8);

/// The CPU time a frame should take at most, so that dragging stays at 60 frames per second
/// (16.7 ms, less what the browser or the driver needs): the simulation gets what the rest of the
/// frame (UI, designer, scene, plots; its moving average) leaves of it, between
/// [`MIN_SIMULATION_BUDGET`] and [`SIMULATION_BUDGET`].
pub const FRAME_TARGET: Duration = Duration::from_millis(13);

/// Candidates of the search for a nearby executable kick tried between two looks at the clock:
/// one, because a candidate that passes the planner costs up to about 1 ms in the browser (the
/// kick leg along the path, the feet's clearance, the torques), and a look at the clock is
/// microseconds.
pub const SEARCH_STEP: usize = 1;

/// The least time the simulation gets per frame, so that it finishes on a slow machine too.
pub const MIN_SIMULATION_BUDGET: Duration = Duration::from_millis(2);

/// The CPU time a frame may take while the app is idle ([`IDLE_AFTER_FRAMES`] frames without
/// input): two 60 Hz frames less what the browser or the driver needs. At [`FRAME_TARGET`] a
/// frame's simulation share is at most 8 ms of each 16.7 ms, so the physics plant's ~3 s of work
/// for one design takes ~6.5 s of wall time after the user lets go of it; at this target it gets
/// three quarters of the time and is done in ~4 s, while a playing animation runs at 30 frames
/// per second. The first input is answered within one such frame; from the next one the frame
/// target is [`FRAME_TARGET`] again.
pub const IDLE_FRAME_TARGET: Duration = Duration::from_millis(30);

/// The most time the simulation may take per frame while the app is idle.
pub const IDLE_SIMULATION_BUDGET: Duration = Duration::from_millis(26);

/// Frames in a row without input after which the app counts as idle (about 0.3 s at 60 Hz).
pub const IDLE_AFTER_FRAMES: u32 = 20;

/// The simulation's share of a frame whose other work takes `rest_ms` (ms):
/// [`FRAME_TARGET`] − rest, within [`MIN_SIMULATION_BUDGET`]…`most` (never above `most`).
#[must_use]
pub fn simulation_share(rest_ms: f64, most: Duration) -> Duration {
    share_of(FRAME_TARGET, rest_ms, most)
}

/// `target` − rest (rest = `rest_ms`, ms; nonsense counts as nothing), within
/// [`MIN_SIMULATION_BUDGET`]…`most`.
fn share_of(target: Duration, rest_ms: f64, most: Duration) -> Duration {
    let rest = if rest_ms.is_finite() && rest_ms > 0.0 {
        Duration::from_secs_f64(rest_ms / 1e3)
    } else {
        Duration::ZERO
    };
    target
        .saturating_sub(rest)
        .clamp(MIN_SIMULATION_BUDGET.min(most), most)
}

impl KickStudio {
    /// Advances the search for a ball position of a refused design in what the frame leaves
    /// (to the end where there is no budget: tests), not while the design is being edited (a
    /// drag's frames stay the drag's); once found, the refusal proposes the move.
    pub(super) fn run_ball_search(&mut self) {
        if self.editing() && self.simulation_budget.is_some() {
            return;
        }
        let budget = self.simulation_budget.map(|b| self.frame_share(b));
        let (Ok(setup), Some(search)) = (&self.setup, &mut self.ball_search) else {
            return;
        };
        if *search.design() != self.outcome.design {
            self.ball_search = None;
            return;
        }
        if search.advance(setup, budget)
            && let Some(ball) = search.state().ball()
        {
            self.outcome.fix = Some(crate::messages::Fix::Ball(ball));
        }
    }

    /// The search for a ball position of the refused design, if one runs or ran.
    #[must_use]
    pub const fn ball_search(&self) -> Option<&crate::ball_search::BallSearch> {
        self.ball_search.as_ref()
    }

    /// Starts a robustness study of the current design with the chosen balancer (replacing any
    /// earlier one).
    pub fn start_robustness(&mut self, kicks: usize) {
        self.robustness = Some(crate::robustness::Robustness::new(
            &self.design,
            self.ui.controller,
            kicks,
        ));
    }

    /// The robustness study, if one was started.
    #[must_use]
    pub const fn robustness(&self) -> Option<&crate::robustness::Robustness> {
        self.robustness.as_ref()
    }

    /// Advances the robustness study in what the frame leaves after the design's own simulation
    /// (which goes first); a changed design stops it (its kicks stay, marked as the earlier
    /// design's).
    pub(super) fn run_robustness(&mut self) {
        let budget = self.simulation_budget.map(|b| self.frame_share(b));
        let (Ok(setup), Some(study)) = (&self.setup, &mut self.robustness) else {
            return;
        };
        if !study.running() {
            return;
        }
        if study.design != self.design || study.controller != self.ui.controller {
            study.stop();
            return;
        }
        if self.job.is_some() && self.simulation_budget.is_some() {
            return;
        }
        study.advance(setup, budget);
    }

    /// Plans the current design: the request as given at once (0.1–1 ms natively); when the
    /// engine refuses it and an adaptation may cure that, the search for a nearby executable kick
    /// ([`PlanSearch`], up to 864 candidates, about 20 ms natively when none works), and when the
    /// kick's joints would be too fast away from the ball the search of a longer duration (up to
    /// four plans), run in this frame's share and go on in the next frames'
    /// ([`KickStudio::run_plan_search`]) — in the meantime the outcome is what the search gives
    /// if it finds nothing better ([`PlanSearch::interim`]: the refusal of the request as given,
    /// or the kick found at its requested T), and nothing is simulated.
    /// Its simulation starts when no other is running. An infeasible plan (or no robot) ends any
    /// simulation in progress: there is nothing to simulate.
    pub(super) fn replan(&mut self) {
        let t0 = Instant::now();
        self.plan_search = None;
        match planning::start(&self.setup, &self.design) {
            Ok(planned) => self.apply_planned(planned),
            Err(search) => {
                if let Ok(setup) = &self.setup {
                    let interim = planning::planned(setup, &self.design, search.interim());
                    self.plan_search = Some((self.design, search));
                    self.apply_planned(interim);
                }
                self.run_plan_search();
            }
        }
        self.stats.record_replan(t0.elapsed().as_secs_f64() * 1e3);
    }

    /// Advances the search for a nearby executable kick of the current design (started by
    /// [`KickStudio::replan`]) in this frame's share ([`KickStudio::frame_share`]; to the end
    /// where there is no budget: tests), [`SEARCH_STEP`] candidate or duration at a time; once
    /// it has finished, its result replaces the outcome (and when it has found a kick whose
    /// stretch it begins, that kick does, for the frames the stretch takes).
    pub(super) fn run_plan_search(&mut self) {
        let Some((design, mut search)) = self.plan_search.take() else {
            return;
        };
        let Ok(setup) = &self.setup else {
            return;
        };
        if design != self.design {
            return;
        }
        let budget = self.simulation_budget.map(|b| self.frame_share(b));
        let start = Instant::now();
        let step = if budget.is_some() {
            SEARCH_STEP
        } else {
            usize::MAX
        };
        let planned = loop {
            let adapting = matches!(search.stage(), SearchStage::Adapting { .. });
            match search.advance(&setup.model, step) {
                PlanProgress::Done(result) => break planning::planned(setup, &self.design, result),
                PlanProgress::Pending(pending) => {
                    // A kick was found, and its duration stretch begins: the kick is shown
                    // (at its requested T) while the longer ones are tried in the next frames.
                    if adapting && matches!(pending.stage(), SearchStage::Stretching { .. }) {
                        let found = planning::planned(setup, &self.design, pending.interim());
                        self.plan_search = Some((design, pending));
                        break found;
                    }
                    if budget.is_some_and(|b| start.elapsed() >= b) {
                        self.plan_search = Some((design, pending));
                        return;
                    }
                    search = pending;
                }
            }
        };
        self.apply_planned(planned);
    }

    /// The engine's search for the kick it executes for the current design, while it runs: the
    /// candidates of the adaptations tried, or the longer durations of a kick too fast.
    #[must_use]
    pub fn plan_search_progress(&self) -> Option<SearchStage> {
        self.plan_search.as_ref().map(|(_, s)| s.stage())
    }

    /// Makes `planned` the outcome of the current design (the refusal of the request as given
    /// while the search for a nearby kick runs).
    fn apply_planned(&mut self, planned: Planned) {
        let request = self.run_request();
        let Planned {
            plan,
            adaptations,
            refusal,
            clearance,
            effort,
        } = planned;
        let feasible = plan.is_ok();
        let searching = self.plan_search.is_some();
        self.outcome.design = self.design;
        self.outcome.request = request;
        self.outcome.fix = match (&plan, &refusal) {
            (Err(e), _) | (Ok(_), Some(e)) if !searching => {
                crate::messages::Fix::for_error(e, &self.design)
            }
            _ => None,
        };
        // A refusal of the kick's geometry with no value to propose: look for a ball position
        // nearby, a few points per frame ([`KickStudio::run_ball_search`]).
        self.ball_search = match (&plan, &refusal) {
            (Err(e), _) | (Ok(_), Some(e))
                if !searching
                    && self.outcome.fix.is_none()
                    && ball_may_help(e)
                    && self.setup.is_ok() =>
            {
                Some(crate::ball_search::BallSearch::new(&self.design))
            }
            _ => None,
        };
        self.outcome.clearance = clearance;
        self.outcome.effort = effort;
        self.outcome.plan = plan;
        self.outcome.adaptations = adaptations;
        self.outcome.refusal = refusal;
        if !feasible || self.setup.is_err() {
            self.job = None;
            self.outcome.runs = match &self.setup {
                Ok(_) => Ok(Vec::new()),
                Err(e) => Err(e.clone()),
            };
            // While the search runs, the refusal of the request as given is not yet the answer:
            // no series, and none for this design yet.
            self.outcome.runs_for = (!searching).then_some((self.design, request));
            let duration = self.duration();
            self.animation.time = self.animation.time.min(duration);
        }
    }

    /// Starts the simulation of the current design if it has none and none is running, and
    /// advances the running one within the budget. A finished simulation replaces the runs.
    ///
    /// While the design is being edited ([`KickStudio::editing`]) the servo plant's
    /// simulation of the design being left runs on in the least share of the frame
    /// ([`KickStudio::frame_share`]) and the one of the newest design starts after it, so that
    /// its runs follow the pointer a few frames behind; the physics plant's (seconds of work for
    /// one design, one cycle a good part of a frame) waits. Once the edit is over, a simulation
    /// of an earlier design is dropped and the current design's starts at once.
    pub(super) fn run_simulation(&mut self) {
        let Ok(setup) = &self.setup else {
            return;
        };
        // The outcome is the search's interim answer until the search has finished.
        if self.plan_search.is_some() {
            return;
        }
        let editing = self.editing() && self.simulation_budget.is_some();
        if editing && self.outcome.request.plant == PlantChoice::Physics {
            return;
        }
        if !editing
            && self.job.as_ref().is_some_and(|j| {
                (j.design, j.request) != (self.outcome.design, self.outcome.request)
            })
        {
            self.job = None;
        }
        let t0 = Instant::now();
        if self.job.is_none()
            && self.outcome.runs_are_stale()
            && let Ok(plan) = &self.outcome.plan
        {
            self.job = Some(Job {
                design: self.outcome.design,
                request: self.outcome.request,
                work: SimulationJob::new(setup, &self.outcome.design, plan, &self.outcome.request),
                frames: 0,
            });
        }
        let share = self.simulation_budget.map(|b| self.frame_share(b));
        let Some(job) = &mut self.job else {
            return;
        };
        job.frames += 1;
        // What building the engines took comes off the budget.
        let budget = share.map(|b| b.saturating_sub(t0.elapsed()));
        let Some(runs) = job.work.advance(setup, budget) else {
            return;
        };
        self.stats
            .record_simulation(job.work.spent_ms(), job.frames, job.work.cycles());
        self.outcome.runs = runs.map_err(|e| e.to_string());
        self.outcome.runs_for = Some((job.design, job.request));
        self.job = None;
        let duration = self.duration();
        self.animation.time = self.animation.time.min(duration);
    }

    /// Whether nobody has touched the app (pointer, keys, wheel, focus) for the last
    /// [`IDLE_AFTER_FRAMES`] frames: the simulation then gets most of each frame
    /// ([`KickStudio::frame_share`]).
    #[must_use]
    pub const fn is_idle(&self) -> bool {
        self.quiet_frames >= IDLE_AFTER_FRAMES
    }

    /// Whether the design is being edited: the last frame re-planned, or a button is held that
    /// has changed the design since it was pressed (a drag, which may pause between moves; not
    /// an orbit of the 3D view or a scrub of the time slider).
    pub(super) fn editing(&self) -> bool {
        self.stats.last_frame_replanned || self.pressed_on.is_some_and(|d| d != self.design)
    }

    /// The simulation's share of this frame, at most `most`: what the UI leaves of
    /// [`FRAME_TARGET`] ([`simulation_share`]), but only the least share
    /// ([`MIN_SIMULATION_BUDGET`]) while the design is being edited ([`KickStudio::editing`]),
    /// so that a drag stays within a 60 Hz frame. The results
    /// of a design the pointer has already left are worth little; the simulation of the design
    /// let go of then gets the whole share, and once nobody has touched the app for
    /// [`IDLE_AFTER_FRAMES`] frames what the UI leaves of [`IDLE_FRAME_TARGET`], up to
    /// [`KickStudio::idle_budget`] (at least `most`).
    #[must_use]
    pub fn frame_share(&self, most: Duration) -> Duration {
        if self.editing() {
            MIN_SIMULATION_BUDGET.min(most)
        } else if let Some(idle) = self.idle_budget
            && self.is_idle()
        {
            share_of(IDLE_FRAME_TARGET, self.stats.ui_avg_ms, idle.max(most))
        } else {
            simulation_share(self.stats.ui_avg_ms, most)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::UiSettings;
    use crate::design::Design;

    #[test]
    fn the_simulation_gets_what_the_rest_of_the_frame_leaves() {
        let ms = Duration::from_millis;
        assert_eq!(FRAME_TARGET, ms(13));
        // A light UI: the full budget.
        assert_eq!(simulation_share(2.0, SIMULATION_BUDGET), SIMULATION_BUDGET);
        // A heavier UI: the rest of the frame target.
        assert_eq!(simulation_share(7.0, SIMULATION_BUDGET), ms(13 - 7));
        // A UI that alone overruns the target: the least share, so the simulation still ends.
        assert_eq!(
            simulation_share(30.0, SIMULATION_BUDGET),
            MIN_SIMULATION_BUDGET
        );
        // Never more than asked for, and nonsense measurements count as nothing.
        assert_eq!(simulation_share(0.0, ms(1)), ms(1));
        assert_eq!(
            simulation_share(f64::NAN, SIMULATION_BUDGET),
            SIMULATION_BUDGET
        );
        assert_eq!(simulation_share(-3.0, SIMULATION_BUDGET), SIMULATION_BUDGET);
    }

    #[test]
    fn while_the_design_is_edited_the_simulation_gets_the_least_share() {
        let mut app = KickStudio::with_design(Design::default(), UiSettings::default());
        app.stats.ui_avg_ms = 3.0;
        app.stats.last_frame_replanned = false;
        assert_eq!(app.frame_share(SIMULATION_BUDGET), Duration::from_millis(8));
        // A drag re-plans in every frame.
        app.stats.last_frame_replanned = true;
        assert_eq!(app.frame_share(SIMULATION_BUDGET), MIN_SIMULATION_BUDGET);
        assert_eq!(
            app.frame_share(Duration::from_millis(1)),
            Duration::from_millis(1)
        );
        // A button held that has not changed the design (an orbit of the 3D view): the full
        // share; one that has (a drag that pauses between moves, no re-plan): the least.
        app.stats.last_frame_replanned = false;
        app.pressed_on = Some(app.design);
        assert_eq!(app.frame_share(SIMULATION_BUDGET), Duration::from_millis(8));
        let mut moved = app.design;
        moved.request.ball.x += 0.01;
        app.pressed_on = Some(moved);
        assert_eq!(app.frame_share(SIMULATION_BUDGET), MIN_SIMULATION_BUDGET);
    }

    #[test]
    fn an_idle_app_gives_the_simulation_most_of_the_frame() {
        let ms = Duration::from_millis;
        let mut app = KickStudio::with_design(Design::default(), UiSettings::default());
        app.idle_budget = Some(IDLE_SIMULATION_BUDGET);
        app.stats.ui_avg_ms = 3.0;
        app.stats.last_frame_replanned = false;
        // Just used: the 60 Hz share.
        app.quiet_frames = IDLE_AFTER_FRAMES - 1;
        assert_eq!(app.frame_share(SIMULATION_BUDGET), ms(8));
        // Idle: what the UI leaves of the idle target, within the idle budget.
        app.quiet_frames = IDLE_AFTER_FRAMES;
        assert_eq!(app.frame_share(SIMULATION_BUDGET), ms(26));
        app.stats.ui_avg_ms = 10.0;
        assert_eq!(app.frame_share(SIMULATION_BUDGET), ms(20));
        // A heavy UI: never less than the least share.
        app.stats.ui_avg_ms = 40.0;
        assert_eq!(app.frame_share(SIMULATION_BUDGET), MIN_SIMULATION_BUDGET);
        // Editing wins over idle (a drag that pauses between moves), and without an idle
        // budget (tests) the share is the one of an app in use.
        app.stats.ui_avg_ms = 3.0;
        app.stats.last_frame_replanned = true;
        assert_eq!(app.frame_share(SIMULATION_BUDGET), MIN_SIMULATION_BUDGET);
        app.stats.last_frame_replanned = false;
        app.idle_budget = None;
        assert_eq!(app.frame_share(SIMULATION_BUDGET), ms(8));
    }
}
