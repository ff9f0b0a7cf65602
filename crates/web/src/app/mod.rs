//! The Kick Studio app: panels, the edit → re-plan → re-simulate loop, animation, persistence,
//! import and export.

use crate::design::Design;
use crate::designer::{Designer, DesignerView};
use crate::platform::{self, PendingOpen};
use crate::plots::PlotKind;
use crate::run::{Controller, PlantChoice, RobotSetup, RunRequest, SimulatedKick, SimulationJob};
use crate::stats::FrameStats;
use crate::view3d::{OrbitCamera, Overlays, View3d};
use egui::RichText;
use kick_core::KickPlan;
use kick_core::engine::collision::FootClearance;
use kick_core::engine::{Adaptation, EngineError, FootRaise, PeakJointSpeed, PeakJointTorque};
use web_time::{Duration, Instant};

mod menu;
mod planning;
mod shortcuts;
mod side_panel;
mod views;
mod work;

pub use shortcuts::SHORTCUTS;
pub use work::{
    FRAME_TARGET, IDLE_AFTER_FRAMES, IDLE_FRAME_TARGET, IDLE_SIMULATION_BUDGET,
    MIN_SIMULATION_BUDGET, SIMULATION_BUDGET, simulation_share,
};

/// Storage key of the persisted state.
pub const STORAGE_KEY: &str = "kick-studio";
/// The line logged once the app is running (the browser test waits for it).
pub const STARTED_MESSAGE: &str = "kick-studio: app started";

/// Height of the notice strip above the designer and the 3D view, points (three lines).
const NOTICE_HEIGHT: f32 = 54.0;

/// UI settings that persist with the design.
#[allow(clippy::struct_excessive_bools)] // independent toggles
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct UiSettings {
    /// The plot shown.
    pub plot: PlotKind,
    /// The controller to simulate (when the simulation exists).
    pub controller: Controller,
    /// The plant the design is simulated on.
    pub plant: PlantChoice,
    /// Overlay the other controller's run.
    pub overlay: bool,
    /// Show the frame-cost line.
    pub show_stats: bool,
    /// Designer view.
    pub designer_view: DesignerView,
    /// 3D camera.
    pub camera: OrbitCamera,
    /// 3D overlays.
    pub overlays: Overlays,
    /// Playback speed factor.
    pub playback_speed: f64,
    /// Loop the animation.
    pub looping: bool,
}

impl Default for UiSettings {
    fn default() -> Self {
        Self {
            plot: PlotKind::Zmp,
            controller: Controller::Preview,
            plant: PlantChoice::Physics,
            overlay: false,
            show_stats: false,
            designer_view: DesignerView::default(),
            camera: OrbitCamera::default(),
            overlays: Overlays::default(),
            playback_speed: 1.0,
            looping: true,
        }
    }
}

#[derive(serde::Serialize, serde::Deserialize)]
struct Persisted {
    design: Design,
    ui: UiSettings,
}

/// The plan of the current design and the latest finished series.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The design the plan was made for (the current one after [`KickStudio::refresh`]).
    pub design: Design,
    /// The controller request of the current design.
    pub request: RunRequest,
    /// The plan the engine executes for the design (checked against the kick leg's joint
    /// limits and the support foot, and adapted if the request as given cannot be executed), or
    /// why there is none.
    pub plan: Result<KickPlan, EngineError>,
    /// What the engine changed of the request to make it executable (empty: nothing).
    pub adaptations: Vec<Adaptation>,
    /// Why the engine refuses a kick the planner accepts (the plan is then the planner's, shown
    /// with the violation drawn on it).
    pub refusal: Option<EngineError>,
    /// The value the refusal (of the plan, or the engine's) proposes ([`crate::messages::Fix`]),
    /// found when the design was planned.
    pub fix: Option<crate::messages::Fix>,
    /// The series (empty when the plan failed), or why they could not be made. While a new
    /// simulation runs these are the previous design's (see [`Outcome::runs_for`]).
    pub runs: Result<Vec<SimulatedKick>, String>,
    /// The design and request [`Outcome::runs`] were simulated for (`None`: nothing yet).
    pub runs_for: Option<(Design, RunRequest)>,
    /// The engine's raise of the kick foot for foot clearance and the lowest clearance along
    /// the commanded path (the side view draws both; `None` without a plan).
    pub clearance: Option<(FootRaise, FootClearance)>,
    /// The fastest kick-leg joint and the hardest-working motor along the executed plan (`None`
    /// without one).
    pub effort: Option<(PeakJointSpeed, PeakJointTorque)>,
}

impl Outcome {
    /// The plan, if feasible.
    #[must_use]
    pub fn plan(&self) -> Option<&KickPlan> {
        self.plan.as_ref().ok()
    }

    /// The series (empty if none). While the current design is being simulated, the previous
    /// design's series, unless the support foot changed (then none: they would be mirrored).
    #[must_use]
    pub fn runs(&self) -> &[SimulatedKick] {
        match self.runs_for {
            Some((d, _)) if d.request.kick_foot == self.design.request.kick_foot => {
                self.runs.as_deref().unwrap_or(&[])
            }
            _ => &[],
        }
    }

    /// Whether [`Outcome::runs`] belong to an earlier design or request (a simulation of the
    /// current one is in progress).
    #[must_use]
    pub fn runs_are_stale(&self) -> bool {
        self.runs_for != Some((self.design, self.request))
    }
}

/// A simulation in progress and the design it is for.
struct Job {
    design: Design,
    request: RunRequest,
    work: SimulationJob,
    frames: u32,
}

/// Animation state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Animation {
    /// Current time, s.
    pub time: f64,
    /// Playing.
    pub playing: bool,
}

/// A message shown until dismissed or replaced.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    /// Text.
    pub text: String,
    /// Whether it reports an error.
    pub error: bool,
}

/// The application.
pub struct KickStudio {
    /// The design being edited.
    pub design: Design,
    /// Plan and series of [`KickStudio::design`].
    pub outcome: Outcome,
    /// Persisted UI settings.
    pub ui: UiSettings,
    /// Animation.
    pub animation: Animation,
    /// The designer.
    pub designer: Designer,
    /// The designer's side view (x–z).
    pub side_view: crate::designer::SideView,
    /// The last import/export/edit message.
    pub notice: Option<Notice>,
    /// Frame costs.
    pub stats: FrameStats,
    setup: Result<RobotSetup, String>,
    view3d: Option<View3d>,
    pending_open: PendingOpen,
    /// The design the URL fragment shows (`None` before the first write).
    fragment_design: Option<Design>,
    /// The URL fragment last written or opened (a different one was pasted into the tab).
    seen_fragment: Option<String>,
    /// The plot legend entries the user switched off (clicking an entry toggles it).
    pub plot_hidden: std::collections::BTreeSet<String>,
    /// Per-frame costs of the designer drag in progress: (re-plan, re-simulate, frame), ms.
    drag_costs: Vec<[f64; 3]>,
    /// The simulation in progress.
    job: Option<Job>,
    /// The window with all messages is open.
    all_messages_open: bool,
    /// The height of the message list when no button was held (kept during a drag).
    messages_height: Option<f32>,
    /// Undo/redo of the design.
    history: crate::history::History,
    /// The shortcut sheet is open.
    pub shortcuts_open: bool,
    /// The kick foot and feasibility the designer was last fitted for (a change fits it again).
    fitted_for: Option<(kick_core::Foot, bool)>,
    /// The theme's colours are installed ([`crate::theme::install`], on the first frame).
    themed: bool,
    /// The last refused edit: the field's label and why (shown under the field).
    pub field_refusal: Option<(String, String)>,
    /// The robustness study of a design (in progress or done).
    robustness: Option<crate::robustness::Robustness>,
    /// The most engine time per frame ([`SIMULATION_BUDGET`]; less when the rest of the frame
    /// needs it, see [`FRAME_TARGET`]); `None` simulates each design to the end in the frame
    /// that changed it (tests).
    pub simulation_budget: Option<Duration>,
    /// The most engine time per frame while the app is idle ([`IDLE_SIMULATION_BUDGET`]; less
    /// when the rest of the frame needs it, see [`IDLE_FRAME_TARGET`]); `None`: the same as
    /// while it is used.
    pub idle_budget: Option<Duration>,
    /// Frames in a row without any input (pointer, keys, wheel, focus), saturating.
    quiet_frames: u32,
    /// The design when the pointer button held now was pressed (`None`: none is held).
    pressed_on: Option<Design>,
    /// The search for a ball position from which a refused design is executed as designed.
    ball_search: Option<crate::ball_search::BallSearch>,
    /// The search for a nearby executable kick of the design (refused as given), while it runs.
    plan_search: Option<(Design, kick_core::engine::PlanSearch)>,
}

impl KickStudio {
    /// Creates the app: the design from the URL fragment, else from storage, else the default.
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        let persisted: Option<Persisted> =
            cc.storage.and_then(|s| eframe::get_value(s, STORAGE_KEY));
        let (mut design, ui) = persisted.map_or_else(
            || (Design::default(), UiSettings::default()),
            |p| (p.design, p.ui),
        );
        if design.validate().is_err() {
            design = Design::default();
        }
        install_fonts(&cc.egui_ctx);
        let mut app = Self::with_design(design, ui);
        if let Some(fragment) = platform::current_fragment() {
            app.open_link(&fragment);
        }
        if let (Some(rs), Ok(setup)) = (cc.wgpu_render_state.as_ref(), app.setup.as_ref()) {
            let mut view = View3d::new(rs, &setup.model);
            view.camera = app.ui.camera;
            view.overlays = app.ui.overlays;
            app.view3d = Some(view);
        }
        log::info!("{STARTED_MESSAGE}");
        app
    }

    /// The app without a window (no 3D view): for tools and tests.
    #[must_use]
    pub fn with_design(design: Design, ui: UiSettings) -> Self {
        let setup = RobotSetup::nao_v6().map_err(|e| e.to_string());
        let request = RunRequest {
            controller: ui.controller,
            overlay: ui.overlay,
            plant: ui.plant,
        };
        let designer = Designer {
            view: ui.designer_view,
            ..Designer::default()
        };
        let outcome = Outcome {
            design,
            request,
            plan: kick_core::plan(&design.request, &design.params).map_err(EngineError::from),
            adaptations: Vec::new(),
            refusal: None,
            fix: None,
            runs: Ok(Vec::new()),
            runs_for: None,
            clearance: None,
            effort: None,
        };
        let mut app = Self {
            design,
            outcome,
            ui,
            animation: Animation {
                time: 0.0,
                playing: true,
            },
            designer,
            side_view: crate::designer::SideView::default(),
            notice: None,
            stats: FrameStats::default(),
            setup,
            view3d: None,
            pending_open: PendingOpen::default(),
            fragment_design: None,
            seen_fragment: None,
            plot_hidden: std::collections::BTreeSet::new(),
            drag_costs: Vec::new(),
            job: None,
            all_messages_open: false,
            messages_height: None,
            themed: false,
            history: crate::history::History::new(design),
            shortcuts_open: false,
            fitted_for: None,
            field_refusal: None,
            robustness: None,
            simulation_budget: None,
            idle_budget: None,
            quiet_frames: 0,
            pressed_on: None,
            ball_search: None,
            plan_search: None,
        };
        // The first design is simulated to the end, so that the first frame shows it.
        app.replan();
        app.run_simulation();
        app.simulation_budget = Some(SIMULATION_BUDGET);
        app.idle_budget = Some(IDLE_SIMULATION_BUDGET);
        app
    }

    /// Whether the 3D view has a renderer.
    #[must_use]
    pub fn has_3d(&self) -> bool {
        self.view3d.is_some()
    }

    fn run_request(&self) -> RunRequest {
        RunRequest {
            controller: self.ui.controller,
            overlay: self.ui.overlay,
            plant: self.ui.plant,
        }
    }

    /// Re-plans if the design or the controller request changed, and advances the simulation of
    /// the current design within [`KickStudio::simulation_budget`].
    pub fn refresh(&mut self) {
        let request = self.run_request();
        if self.outcome.design != self.design || self.outcome.request != request {
            self.replan();
        } else if !self.stats.last_frame_replanned {
            // A frame after a re-plan is most likely the next of a drag, whose edit replaces the
            // design (and its search) at the end of the frame: its slice would be spent in vain.
            self.run_plan_search();
        }
        self.run_simulation();
        self.run_robustness();
        self.run_ball_search();
    }

    /// Whether a simulation is in progress, and how far (0…1).
    #[must_use]
    pub fn simulation_progress(&self) -> Option<f64> {
        self.job.as_ref().map(|j| j.work.progress())
    }

    /// Duration of the primary series, s (0 without one).
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.outcome
            .runs()
            .first()
            .map_or(0.0, SimulatedKick::duration)
    }

    /// Applies `candidate` if the engine accepts its values; otherwise keeps the design and says why.
    pub fn propose(&mut self, candidate: Design, what: &str) {
        if candidate == self.design {
            return;
        }
        match candidate.validate_edit(&self.design) {
            Ok(()) => {
                self.design = candidate;
                self.field_refusal = None;
                if self.notice.as_ref().is_some_and(|n| n.error) {
                    self.notice = None;
                }
            }
            Err(e) => {
                let text = crate::messages::ui_units(&e.to_string());
                self.notice = Some(Notice {
                    text: format!("{what}: value refused — {text}"),
                    error: true,
                });
                self.field_refusal = Some((what.to_owned(), text));
            }
        }
    }

    /// Opens the design of a link's URL fragment (at start, and whenever the fragment is changed
    /// in an open tab); a malformed or out-of-range one is refused with a notice naming the
    /// entry and its valid range, and the current design is kept.
    pub fn open_link(&mut self, fragment: &str) {
        self.seen_fragment = Some(fragment.to_owned());
        if fragment.trim_start_matches('#') == self.design.to_fragment() {
            return;
        }
        match Design::from_fragment(fragment) {
            Ok(d) => {
                self.design = d;
                self.fragment_design = Some(d);
                self.notice = Some(Notice {
                    text: "Opened the design of the link.".to_owned(),
                    error: false,
                });
            }
            Err(e) => {
                self.notice = Some(Notice {
                    text: format!("The link's design was refused, the current design is kept: {e}"),
                    error: true,
                });
            }
        }
    }

    /// Imports a design from file text; a malformed file is refused and the design kept.
    pub fn import(&mut self, name: &str, text: &str) {
        match Design::from_json_noted(text) {
            Ok((d, note)) => {
                self.design = d;
                self.notice = Some(Notice {
                    text: match note {
                        Some(note) => format!("Imported the design from {name}; {note}."),
                        None => format!("Imported the design from {name}."),
                    },
                    error: false,
                });
            }
            Err(e) => {
                self.notice = Some(Notice {
                    text: format!("{name} was refused, the current design is kept: {e}"),
                    error: true,
                });
            }
        }
    }

    fn advance(&mut self, ctx: &egui::Context) {
        let duration = self.duration();
        if self.animation.playing && duration > 0.0 {
            let dt = f64::from(ctx.input(|i| i.stable_dt).min(0.1));
            self.animation.time += dt * self.ui.playback_speed;
            if self.animation.time > duration {
                if self.ui.looping {
                    self.animation.time %= duration;
                } else {
                    self.animation.time = duration;
                    self.animation.playing = false;
                }
            }
            ctx.request_repaint();
        }
    }

    /// One frame of the whole UI (the body of [`eframe::App::ui`], usable from tests).
    pub fn frame_ui(&mut self, ui: &mut egui::Ui) {
        self.stats.begin_frame();
        let ctx = ui.ctx().clone();
        if !self.themed {
            crate::theme::install(&ctx);
            self.themed = true;
        }
        self.poll_files(&ctx);
        self.shortcuts(&ctx);
        // Counted once per frame (egui may run a frame's UI twice, for a sizing pass).
        if ctx.current_pass_index() == 0 {
            let input = ctx.input(|i| !i.events.is_empty() || i.pointer.any_down());
            self.quiet_frames = if input {
                0
            } else {
                self.quiet_frames.saturating_add(1)
            };
        }
        self.pressed_on = if ctx.input(|i| i.pointer.any_down()) {
            self.pressed_on.or(Some(self.design))
        } else {
            None
        };
        let engine_start = Instant::now();
        self.refresh();
        let mut engine_time = engine_start.elapsed();
        self.advance(&ctx);
        egui::Panel::top("menu").show(ui, |ui| self.menu(ui));
        if self.ui.show_stats {
            egui::Panel::bottom("stats").show(ui, |ui| {
                ui.label(RichText::new(self.stats.line()).monospace().small());
            });
        }
        // The plots grow with the window: 30 % of its height (230 points at 700, 320 at 1080).
        // The plots grow with the window: at least 30 % of its height (200 points at the
        // least), at most 60 %; the user can resize in between.
        let window_height = ctx.content_rect().height();
        let plots_height = (window_height * 0.3).max(200.0);
        egui::Panel::bottom("timeline")
            .resizable(true)
            .default_size(plots_height)
            .min_size(plots_height)
            .max_size((window_height * 0.6).max(plots_height))
            .show(ui, |ui| {
                self.timeline(ui);
                ui.separator();
                self.plot_panel(ui);
            });
        egui::Panel::left("parameters")
            .resizable(true)
            .default_size(300.0)
            .show(ui, |ui| {
                // Full width whatever it shows: the panel's width does not follow its content
                // (it jumped between states).
                egui::ScrollArea::vertical()
                    .auto_shrink([false, true])
                    .show(ui, |ui| self.request_panel(ui));
            });
        // The designer fits itself to a new kick foot and to a refused kick (whose curve is
        // gone), unless the user has set their own view.
        // Never in the middle of a drag: the view would move under the pointer.
        let fit_key = (self.design.request.kick_foot, self.outcome.plan.is_ok());
        if self.fitted_for != Some(fit_key) && !ctx.input(|i| i.pointer.any_down()) {
            // The first frame fits too: the view suits the window, whatever its size.
            if !self.designer.user_view {
                self.designer.fit_pending = true;
            }
            self.fitted_for = Some(fit_key);
        }
        egui::CentralPanel::default().show(ui, |ui| self.central(ui));
        self.shortcut_sheet(&ctx);
        // Edits of this frame are planned now, so the next frame draws them.
        if self.outcome.design != self.design || self.outcome.request != self.run_request() {
            let replan_start = Instant::now();
            self.replan();
            engine_time += replan_start.elapsed();
        }
        self.stats
            .record_engine_time(engine_time.as_secs_f64() * 1e3);
        if self.outcome.design != self.design
            || self.plan_search.is_some()
            || self.job.is_some()
            || self.outcome.runs_are_stale()
            || self
                .robustness
                .as_ref()
                .is_some_and(crate::robustness::Robustness::running)
            || self
                .ball_search
                .as_ref()
                .is_some_and(|b| b.state() == crate::ball_search::SearchState::Searching)
        {
            // The next frame simulates on.
            ctx.request_repaint();
        }
        // The URL follows the design once no button is held: writing the fragment costs the
        // browser several milliseconds (about 8 ms in headless Chromium, more than the rest of
        // the frame), too much for every frame of a drag.
        // A fragment pasted into the open tab (not the one written here) opens its design.
        if let Some(fragment) = platform::current_fragment()
            && self.seen_fragment.as_deref() != Some(fragment.as_str())
        {
            self.open_link(&fragment);
        }
        if self.fragment_design != Some(self.design) && !ctx.input(|i| i.pointer.any_down()) {
            let fragment = self.design.to_fragment();
            platform::set_fragment(&fragment);
            self.seen_fragment = Some(fragment);
            self.fragment_design = Some(self.design);
        }
        if let Some(view) = &self.view3d {
            self.ui.camera = view.camera;
            self.ui.overlays = view.overlays;
        }
        self.ui.designer_view = self.designer.view;
        // A change is one step of the history once no button is held (a whole drag is one).
        let editing = ctx.input(|i| i.pointer.any_down());
        self.history.observe(&self.design, editing);
        self.stats.end_frame();
        self.log_drag_costs();
        let ball = self
            .designer
            .transform()
            .to_screen(&self.design.request.ball);
        let handle = self.designer.handle_position(&self.design);
        let mut values = self.stats.fields().to_vec();
        values.extend([
            ("ballX", f64::from(ball.x)),
            ("ballY", f64::from(ball.y)),
            ("handleX", f64::from(handle.x)),
            ("handleY", f64::from(handle.y)),
            ("designerScale", f64::from(self.designer.view.scale)),
            ("kickHeight", self.design.params.kick_height),
            ("ballXmm", self.design.request.ball.x * 1e3),
            ("ballYmm", self.design.request.ball.y * 1e3),
            (
                "kickFootLeft",
                f64::from(u8::from(
                    self.design.request.kick_foot == kick_core::Foot::Left,
                )),
            ),
            // The engine executes the design (its search for a nearby kick finished).
            (
                "feasible",
                f64::from(u8::from(
                    self.outcome.plan.is_ok()
                        && self.outcome.refusal.is_none()
                        && self.plan_search.is_none(),
                )),
            ),
        ]);
        // Where the browser test grabs r1 (top view) and the kick plane (side view), and what
        // the plan made of them.
        if let Some(plan) = self.outcome.plan() {
            let r1 = plan.reference_points[1];
            let s = self.designer.transform().to_screen(&r1.xy());
            values.extend([
                ("r1X", f64::from(s.x)),
                ("r1Y", f64::from(s.y)),
                ("r1x", r1.x),
                ("r1y", r1.y),
                ("planKickHeight", plan.reference_points[2].z),
            ]);
        }
        if let Some(p) = self.side_view.plane_handle {
            values.extend([("planeX", f64::from(p.x)), ("planeY", f64::from(p.y))]);
        }
        // The primary run's digest in two exact 32-bit halves (a float holds 53 bits), for the
        // browser test to compare with the native run's.
        if let Some(digest) = self.outcome.runs().first().and_then(|r| r.digest) {
            values.extend([
                (
                    "digestHi",
                    f64::from(u32::try_from(digest >> 32).unwrap_or(0)),
                ),
                (
                    "digestLo",
                    f64::from(u32::try_from(digest & 0xffff_ffff).unwrap_or(0)),
                ),
            ]);
        }
        platform::publish(&values);
    }
}

impl KickStudio {
    /// Collects the costs of the frames of a designer drag that re-planned and logs a summary
    /// when the drag ends.
    fn log_drag_costs(&mut self) {
        let dragging = self.designer.drag != crate::designer::DragTarget::None;
        if dragging {
            if self.stats.last_frame_replanned {
                self.drag_costs.push([
                    self.stats.plan_ms,
                    self.stats.simulate_ms,
                    self.stats.edit_frame_ms,
                ]);
            }
        } else if !self.drag_costs.is_empty() {
            let summary = |k: usize| {
                let mut v: Vec<f64> = self.drag_costs.iter().map(|c| c[k]).collect();
                v.sort_by(f64::total_cmp);
                let median = v[v.len() / 2];
                let max = v[v.len() - 1];
                format!("median {median:.3} ms, max {max:.3} ms")
            };
            log::info!(
                "kick-studio: drag of {} re-planned frames: re-plan {}; re-simulate {}; whole frame {}",
                self.drag_costs.len(),
                summary(0),
                summary(1),
                summary(2)
            );
            self.drag_costs.clear();
        }
    }
}

/// egui's fonts with its monospace font (Hack) as the last fallback of the proportional family:
/// the engine's messages use arrows and norms (→, ‖) that Ubuntu-Light lacks.
fn install_fonts(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::default();
    if fonts.font_data.contains_key("Hack")
        && let Some(family) = fonts.families.get_mut(&egui::FontFamily::Proportional)
        && !family.iter().any(|f| f == "Hack")
    {
        family.push("Hack".to_owned());
    }
    ctx.set_fonts(fonts);
}

impl eframe::App for KickStudio {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.frame_ui(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(
            storage,
            STORAGE_KEY,
            &Persisted {
                design: self.design,
                ui: self.ui,
            },
        );
    }
}
