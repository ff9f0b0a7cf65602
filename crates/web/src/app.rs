//! The Kick Studio app: panels, the edit → re-plan → re-simulate loop, animation, persistence,
//! import and export.

use crate::design::{
    BALANCE_FIELDS, BalanceField, BalanceSettings, BalanceUnit, Design, PARAM_FIELDS, Unit,
};
use crate::designer::{Designer, DesignerView};
use crate::platform::{self, PendingOpen};
use crate::plots::{PlotInput, PlotKind, plots_ui};
use crate::run::{Controller, RobotSetup, RunRequest, SimulatedKick, SimulationJob, stand_sample};
use crate::stats::FrameStats;
use crate::view3d::{OrbitCamera, Overlays, SceneInput, View3d};
use egui::{Color32, RichText};
use kick_core::{Foot, KickPlan, PlanError, plan};
use web_time::{Duration, Instant};

/// Storage key of the persisted state.
pub const STORAGE_KEY: &str = "kick-studio";
/// The line logged once the app is running (the browser test waits for it).
pub const STARTED_MESSAGE: &str = "kick-studio: app started";

/// The most time the engine's simulation may take per frame (building the engines of a new
/// design included): a whole kick (about 300–370 cycles per controller) then spreads over a few
/// frames.
pub const SIMULATION_BUDGET: Duration = Duration::from_millis(8);

/// The CPU time a frame should take at most, so that dragging stays at 60 frames per second
/// (16.7 ms, less what the browser or the driver needs): the simulation gets what the rest of the
/// frame (UI, designer, scene, plots; its moving average) leaves of it, between
/// [`MIN_SIMULATION_BUDGET`] and [`SIMULATION_BUDGET`].
pub const FRAME_TARGET: Duration = Duration::from_millis(13);

/// The least time the simulation gets per frame, so that it finishes on a slow machine too.
pub const MIN_SIMULATION_BUDGET: Duration = Duration::from_millis(2);

/// The simulation's share of a frame whose other work takes `rest_ms` (ms):
/// [`FRAME_TARGET`] − rest, within [`MIN_SIMULATION_BUDGET`]…`most` (never above `most`).
#[must_use]
pub fn simulation_share(rest_ms: f64, most: Duration) -> Duration {
    let rest = if rest_ms.is_finite() && rest_ms > 0.0 {
        Duration::from_secs_f64(rest_ms / 1e3)
    } else {
        Duration::ZERO
    };
    FRAME_TARGET
        .saturating_sub(rest)
        .clamp(MIN_SIMULATION_BUDGET.min(most), most)
}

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
            overlay: false,
            show_stats: true,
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
    /// The planner's result.
    pub plan: Result<KickPlan, PlanError>,
    /// The series (empty when the plan failed), or why they could not be made. While a new
    /// simulation runs these are the previous design's (see [`Outcome::runs_for`]).
    pub runs: Result<Vec<SimulatedKick>, String>,
    /// The design and request [`Outcome::runs`] were simulated for (`None`: nothing yet).
    pub runs_for: Option<(Design, RunRequest)>,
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
    /// The last import/export/edit message.
    pub notice: Option<Notice>,
    /// Frame costs.
    pub stats: FrameStats,
    setup: Result<RobotSetup, String>,
    view3d: Option<View3d>,
    pending_open: PendingOpen,
    /// The design the URL fragment shows (`None` before the first write).
    fragment_design: Option<Design>,
    /// Per-frame costs of the designer drag in progress: (re-plan, re-simulate, frame), ms.
    drag_costs: Vec<[f64; 3]>,
    /// The simulation in progress.
    job: Option<Job>,
    /// The most engine time per frame ([`SIMULATION_BUDGET`]; less when the rest of the frame
    /// needs it, see [`FRAME_TARGET`]); `None` simulates each design to the end in the frame
    /// that changed it (tests).
    pub simulation_budget: Option<Duration>,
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
        let mut notice = None;
        if let Some(fragment) = platform::initial_fragment() {
            match Design::from_fragment(&fragment) {
                Ok(d) => design = d,
                Err(e) => {
                    notice = Some(Notice {
                        text: format!(
                            "The link's design was refused ({e}); showing the saved design."
                        ),
                        error: true,
                    });
                }
            }
        }
        install_fonts(&cc.egui_ctx);
        let mut app = Self::with_design(design, ui);
        app.notice = notice;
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
        };
        let designer = Designer {
            view: ui.designer_view,
            ..Designer::default()
        };
        let outcome = Outcome {
            design,
            request,
            plan: plan(&design.request, &design.params),
            runs: Ok(Vec::new()),
            runs_for: None,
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
            notice: None,
            stats: FrameStats::default(),
            setup,
            view3d: None,
            pending_open: PendingOpen::default(),
            fragment_design: None,
            drag_costs: Vec::new(),
            job: None,
            simulation_budget: None,
        };
        // The first design is simulated to the end, so that the first frame shows it.
        app.replan();
        app.run_simulation();
        app.simulation_budget = Some(SIMULATION_BUDGET);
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
        }
    }

    /// Re-plans if the design or the controller request changed, and advances the simulation of
    /// the current design within [`KickStudio::simulation_budget`].
    pub fn refresh(&mut self) {
        let request = self.run_request();
        if self.outcome.design != self.design || self.outcome.request != request {
            self.replan();
        }
        self.run_simulation();
    }

    /// Plans the current design at once (microseconds); its simulation starts when no other is
    /// running. An infeasible plan (or no robot) ends any simulation in progress: there is
    /// nothing to simulate.
    fn replan(&mut self) {
        let request = self.run_request();
        let t0 = Instant::now();
        let plan = plan(&self.design.request, &self.design.params);
        self.stats.record_replan(t0.elapsed().as_secs_f64() * 1e3);
        let feasible = plan.is_ok();
        self.outcome.design = self.design;
        self.outcome.request = request;
        self.outcome.plan = plan;
        if !feasible || self.setup.is_err() {
            self.job = None;
            self.outcome.runs = match &self.setup {
                Ok(_) => Ok(Vec::new()),
                Err(e) => Err(e.clone()),
            };
            self.outcome.runs_for = Some((self.design, request));
            let duration = self.duration();
            self.animation.time = self.animation.time.min(duration);
        }
    }

    /// Starts the simulation of the current design if it has none and none is running, and
    /// advances the running one within the budget. A finished simulation replaces the runs;
    /// the one of the newest design starts next (so that while dragging, the runs follow the
    /// pointer a few frames behind).
    fn run_simulation(&mut self) {
        let Ok(setup) = &self.setup else {
            return;
        };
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
        let ui_avg_ms = self.stats.ui_avg_ms;
        let Some(job) = &mut self.job else {
            return;
        };
        job.frames += 1;
        // What the rest of the frame needs and what building the engines took come off the
        // budget.
        let budget = self
            .simulation_budget
            .map(|b| simulation_share(ui_avg_ms, b).saturating_sub(t0.elapsed()));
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
                if self.notice.as_ref().is_some_and(|n| n.error) {
                    self.notice = None;
                }
            }
            Err(e) => {
                self.notice = Some(Notice {
                    text: format!("{what}: value refused — {e}"),
                    error: true,
                });
            }
        }
    }

    /// Imports a design from file text; a malformed file is refused and the design kept.
    pub fn import(&mut self, name: &str, text: &str) {
        match Design::from_json(text) {
            Ok(d) => {
                self.design = d;
                self.notice = Some(Notice {
                    text: format!("Imported the design from {name}."),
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

    fn export(&mut self, name: &str, mime: &str, text: &str) {
        self.notice = match platform::save_text(name, mime, text) {
            Ok(Some(path)) => Some(Notice {
                text: format!("Saved {path}."),
                error: false,
            }),
            Ok(None) => None,
            Err(e) => Some(Notice {
                text: format!("Export failed: {e}"),
                error: true,
            }),
        };
    }

    fn menu(&mut self, ui: &mut egui::Ui) {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| {
                if ui.button("Export design (JSON)…").clicked() {
                    let text = self.design.to_json();
                    self.export("kick-design.json", "application/json", &text);
                    ui.close();
                }
                if ui.button("Import design (JSON)…").clicked() {
                    platform::open_text(&self.pending_open);
                    ui.close();
                }
                ui.separator();
                let run = self.outcome.runs().first().cloned();
                ui.add_enabled_ui(run.is_some(), |ui| {
                    if let Some(run) = run {
                        let suffix = if run.source.is_simulation() {
                            "simulated"
                        } else {
                            "preview"
                        };
                        if ui
                            .button(format!("Export joint trajectory (CSV, {suffix})…"))
                            .clicked()
                        {
                            self.export(
                                &format!("kick-joints-{suffix}.csv"),
                                "text/csv",
                                &run.to_csv(),
                            );
                            ui.close();
                        }
                        if ui
                            .button(format!("Export joint trajectory (JSON, {suffix})…"))
                            .clicked()
                        {
                            self.export(
                                &format!("kick-joints-{suffix}.json"),
                                "application/json",
                                &run.to_json(),
                            );
                            ui.close();
                        }
                    } else {
                        let _ = ui.button("Export joint trajectory (no plan)");
                    }
                });
            });
            ui.menu_button("View", |ui| {
                ui.checkbox(&mut self.ui.show_stats, "Frame-cost line");
                ui.separator();
                if let Some(view) = &mut self.view3d {
                    ui.checkbox(&mut view.overlays.trajectory, "3D: kick-foot trajectory");
                    ui.checkbox(&mut view.overlays.zmp_com, "3D: ZMP and COM");
                    ui.checkbox(&mut view.overlays.support_polygon, "3D: support polygon");
                    ui.checkbox(&mut view.overlays.grid, "3D: ground grid");
                    if ui.button("Reset 3D camera").clicked() {
                        view.camera = OrbitCamera::default();
                    }
                }
                if ui.button("Reset designer view").clicked() {
                    self.designer.view = DesignerView::default();
                }
            });
            if ui
                .button("Reset design")
                .on_hover_text("Back to the default kick and planner parameters")
                .clicked()
            {
                self.design = Design::default();
                self.notice = None;
            }
            ui.separator();
            ui.label(RichText::new("Kick Studio").strong());
            ui.label(RichText::new("NAO kick design after Wenk & Röfer, RoboCup 2013").weak());
        });
    }

    fn request_panel(&mut self, ui: &mut egui::Ui) {
        ui.heading("Kick request");
        let mut d = self.design;
        ui.horizontal(|ui| {
            ui.label("kick foot");
            ui.selectable_value(&mut d.request.kick_foot, Foot::Right, "right");
            ui.selectable_value(&mut d.request.kick_foot, Foot::Left, "left");
        });
        if d.request.kick_foot != self.design.request.kick_foot {
            // Keep the ball on the kick side: mirror it with the foot.
            d.request.ball.y = -d.request.ball.y;
            d.request.direction = -d.request.direction;
        }
        let grid = egui::Grid::new("request").num_columns(2).striped(true);
        grid.show(ui, |ui| {
            let mut x = d.request.ball.x * 1e3;
            let mut y = d.request.ball.y * 1e3;
            let help_x = "Ball centre, forward of the support ankle (support-foot frame).";
            let help_y = "Ball centre, left of the support ankle (support-foot frame).";
            if number_row(ui, "ball x", help_x, &mut x, " mm", 0.5) {
                d.request.ball.x = x * 1e-3;
            }
            if number_row(ui, "ball y", help_y, &mut y, " mm", 0.5) {
                d.request.ball.y = y * 1e-3;
            }
            let mut deg = d.request.direction.to_degrees();
            let help = "Kick direction d, from forward towards left.";
            if number_row(ui, "direction", help, &mut deg, "°", 0.5) {
                d.request.direction = deg.to_radians();
            }
            let help = "Duration of the kick-foot motion (Section 2).";
            number_row(ui, "duration T", help, &mut d.request.duration, " s", 0.01);
            let help = "Kick-foot speed at the ball; lowered by the planner if the foot would leave its reach (eq. 7).";
            number_row(ui, "speed v", help, &mut d.request.speed, " m/s", 0.01);
        });
        self.propose(d, "kick request");

        ui.add_space(6.0);
        ui.horizontal(|ui| {
            ui.heading("Planner parameters");
            if ui
                .small_button("reset")
                .on_hover_text("Reset the planner parameters to the model-derived defaults")
                .clicked()
            {
                let mut d = self.design;
                d.params = kick_core::PlannerParams::default();
                self.propose(d, "reset");
            }
        });
        ui.label(
            RichText::new("for a right-foot kick; mirrored for the left")
                .weak()
                .small(),
        );
        let mut d = self.design;
        let mut changed_label = "";
        egui::Grid::new("params")
            .num_columns(2)
            .striped(true)
            .show(ui, |ui| {
                for field in PARAM_FIELDS {
                    let mut v = field.unit.to_ui((field.get)(&d.params));
                    let speed = if field.unit == Unit::Millimetre {
                        0.5
                    } else {
                        0.01
                    };
                    if number_row(
                        ui,
                        field.label,
                        field.help,
                        &mut v,
                        field.unit.suffix(),
                        speed,
                    ) {
                        (field.set)(&mut d.params, field.unit.from_ui(v));
                        changed_label = field.label;
                    }
                }
            });
        if !changed_label.is_empty() {
            self.propose(d, changed_label);
        }
        ui.add_space(6.0);
        self.balance_panel(ui);
        ui.add_space(6.0);
        self.plan_summary(ui);
    }

    /// The balance settings: the controller to simulate, the motion cycle and both balancers'
    /// tuning (refused with the engine's reason when out of range).
    fn balance_panel(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.heading("Balance");
            if ui
                .small_button("reset")
                .on_hover_text(
                    "Reset the cycle time and the controller tuning to the engine's defaults",
                )
                .clicked()
            {
                let mut d = self.design;
                d.balance = BalanceSettings::default();
                self.propose(d, "reset");
            }
        });
        ui.horizontal(|ui| {
            ui.label("controller")
                .on_hover_text("The balancer simulated (the plots can overlay the other).");
            for c in Controller::ALL {
                ui.selectable_value(&mut self.ui.controller, c, c.label());
            }
        });
        let mut d = self.design;
        let mut changed_label = "";
        egui::Grid::new("balance")
            .num_columns(2)
            .striped(true)
            .show(ui, |ui| {
                for field in BALANCE_FIELDS {
                    let mut v = field.unit.to_ui((field.get)(&d.balance));
                    if balance_row(ui, field, &mut v) {
                        (field.set)(&mut d.balance, field.unit.from_ui(v));
                        changed_label = field.label;
                    }
                }
            });
        if !changed_label.is_empty() {
            self.propose(d, changed_label);
        }
    }

    fn plan_summary(&self, ui: &mut egui::Ui) {
        ui.heading("Plan");
        match &self.outcome.plan {
            Ok(p) => {
                egui::Grid::new("plan").num_columns(2).show(ui, |ui| {
                    let row = |ui: &mut egui::Ui, k: &str, v: String| {
                        ui.label(k);
                        ui.label(v);
                        ui.end_row();
                    };
                    row(
                        ui,
                        "speed used",
                        format!("{:.3} m/s (requested {:.3})", p.speed, p.requested_speed),
                    );
                    row(
                        ui,
                        "speed at contact",
                        format!("{:.3} m/s", p.contact_speed),
                    );
                    row(ui, "contact at", format!("{:.3} s", p.contact_time));
                    row(
                        ui,
                        "max ankle–hip",
                        format!(
                            "{:.1} mm (d_max {:.1})",
                            p.max_distance * 1e3,
                            p.reach_radius * 1e3
                        ),
                    );
                    row(ui, "lowest sole", format!("{:.1} mm", p.min_height * 1e3));
                    let d = p.durations.map(|x| format!("{x:.3}")).join(", ");
                    row(ui, "Δ0 … Δ4", format!("{d} s"));
                });
            }
            Err(e) => {
                ui.colored_label(Color32::from_rgb(210, 50, 50), e.to_string());
            }
        }
    }

    fn notices(&mut self, ui: &mut egui::Ui) {
        let red = Color32::from_rgb(210, 50, 50);
        let orange = Color32::from_rgb(220, 130, 20);
        match &self.outcome.plan {
            Err(e) => {
                ui.colored_label(red, format!("Infeasible request: {e}"));
            }
            Ok(p) => {
                if p.speed_reduced {
                    ui.colored_label(
                        orange,
                        format!(
                            "Speed reduced from {:.3} to {:.3} m/s: at the requested speed part of the trajectory leaves the reach of the leg (eq. 7).",
                            p.requested_speed, p.speed
                        ),
                    );
                }
                if p.early_contact {
                    ui.colored_label(
                        orange,
                        format!(
                            "Early contact: the foot touches the ball at t = {:.3} s, before the contact segment r2 → r3: the kick will not go where it was planned to.",
                            p.contact_time
                        ),
                    );
                }
            }
        }
        if let Err(e) = &self.outcome.runs {
            ui.colored_label(red, format!("No motion series: {e}"));
        }
        if let Some(run) = self.outcome.runs().first()
            && let Some((first, last)) = run.clamped_span()
        {
            ui.colored_label(
                orange,
                format!(
                    "Joint limits: the leg IK clamped {} samples between t = {first:.2} and {last:.2} s; there the kick foot is not flat on the planned trajectory.",
                    run.clamped_samples()
                ),
            );
        }
        if let Some(run) = self.outcome.runs().first()
            && let Some(note) = &run.note
        {
            let colour = if run.source.is_simulation() {
                ui.visuals().text_color()
            } else {
                orange
            };
            ui.colored_label(colour, note);
        }
        let mut dismiss = false;
        if let Some(n) = &self.notice {
            ui.horizontal(|ui| {
                ui.colored_label(
                    if n.error {
                        red
                    } else {
                        Color32::from_rgb(40, 140, 80)
                    },
                    &n.text,
                );
                dismiss = ui.small_button("dismiss").clicked();
            });
        }
        if dismiss {
            self.notice = None;
        }
    }

    fn timeline(&mut self, ui: &mut egui::Ui) {
        let duration = self.duration();
        ui.horizontal(|ui| {
            let label = if self.animation.playing {
                "Pause"
            } else {
                "Play"
            };
            if ui.button(label).clicked() {
                self.animation.playing = !self.animation.playing;
                if self.animation.playing && self.animation.time >= duration {
                    self.animation.time = 0.0;
                }
            }
            let slider = egui::Slider::new(&mut self.animation.time, 0.0..=duration.max(1e-3))
                .text("t")
                .suffix(" s")
                .fixed_decimals(2);
            if ui.add(slider).dragged() {
                self.animation.playing = false;
            }
            egui::ComboBox::from_label("playback")
                .selected_text(format!("{}×", self.ui.playback_speed))
                .width(60.0)
                .show_ui(ui, |ui| {
                    for s in [0.1, 0.25, 0.5, 1.0, 2.0] {
                        ui.selectable_value(&mut self.ui.playback_speed, s, format!("{s}×"));
                    }
                });
            ui.checkbox(&mut self.ui.looping, "loop");
            if let Some(run) = self.outcome.runs().first() {
                let phase = run.phase_at(self.animation.time).map_or("–", |p| p.name);
                ui.label(RichText::new(format!("phase: {phase}")).strong());
            }
        });
    }

    fn plot_panel(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.label("plot");
            for kind in PlotKind::ALL {
                ui.selectable_value(&mut self.ui.plot, kind, kind.label());
            }
            ui.separator();
            let simulated = self
                .outcome
                .runs()
                .first()
                .is_some_and(|r| r.source.is_simulation());
            ui.add_enabled_ui(simulated, |ui| {
                ui.label("controller");
                for c in Controller::ALL {
                    ui.selectable_value(&mut self.ui.controller, c, c.label());
                }
                ui.checkbox(&mut self.ui.overlay, "overlay both");
            })
            .response
            .on_disabled_hover_text(
                "The balance simulation refused this kick (see the note above the views); the controllers apply to simulations only.",
            );
            if let Some(run) = self.outcome.runs().first() {
                ui.label(RichText::new(run.source.label()).italics().weak());
            }
            progress_label(ui, self.progress_text().as_deref());
        });
        ui.label(RichText::new(self.ui.plot.heading()).strong());
        let runs = self.outcome.runs();
        let speeds = match (self.outcome.plan(), runs.first()) {
            (Some(p), Some(r)) => Some((p.requested_speed, p.speed, r.kick_start + p.contact_time)),
            _ => None,
        };
        let input = PlotInput { runs, speeds };
        if let Some(t) = plots_ui(ui, self.ui.plot, &input, self.animation.time) {
            self.animation.time = t;
            self.animation.playing = false;
        }
    }

    /// "simulating … %" while the views show the previous design's runs.
    fn progress_text(&self) -> Option<String> {
        (self.outcome.runs_are_stale() && self.outcome.plan().is_some()).then(|| {
            let percent = self.simulation_progress().unwrap_or(0.0) * 100.0;
            format!("simulating the new design … {percent:.0} %")
        })
    }

    fn central(&mut self, ui: &mut egui::Ui) {
        // Notices live in a strip of fixed height, so that the views below do not move when one
        // appears or disappears (for instance in the middle of a drag).
        let strip = egui::vec2(ui.available_width(), NOTICE_HEIGHT);
        let (strip, _) = ui.allocate_exact_size(strip, egui::Sense::hover());
        ui.scope_builder(egui::UiBuilder::new().max_rect(strip), |ui| {
            egui::ScrollArea::vertical()
                .id_salt("notices")
                .max_height(NOTICE_HEIGHT)
                .auto_shrink([false, false])
                .show(ui, |ui| self.notices(ui));
        });
        let support = self.design.request.kick_foot.other();
        let sample = self
            .outcome
            .runs()
            .first()
            .and_then(|r| r.sample_at(self.animation.time))
            .copied()
            .or_else(|| self.setup.as_ref().ok().map(|s| stand_sample(s, support)));
        let foot_now = self
            .outcome
            .runs()
            .first()
            .and_then(|r| r.sample_at(self.animation.time))
            .map(|s| s.kick_sole.xy());
        let rect = ui.available_rect_before_wrap();
        let gap = 6.0;
        let half = (rect.width() - gap) / 2.0;
        let left = egui::Rect::from_min_size(rect.min, egui::vec2(half, rect.height()));
        let right = egui::Rect::from_min_size(
            rect.min + egui::vec2(half + gap, 0.0),
            egui::vec2(half, rect.height()),
        );
        let Ok(setup) = &self.setup else {
            ui.colored_label(Color32::RED, "The robot model could not be set up.");
            return;
        };
        let progress = self.progress_text();
        let mut design = self.design;
        ui.scope_builder(egui::UiBuilder::new().max_rect(left), |ui| {
            ui.label(RichText::new("Designer").strong());
            self.designer
                .ui(ui, &mut design, self.outcome.plan(), &setup.model, foot_now);
        });
        ui.scope_builder(egui::UiBuilder::new().max_rect(right), |ui| {
            ui.horizontal(|ui| {
                ui.label(RichText::new("3D").strong());
                if let Some(run) = self.outcome.runs().first() {
                    ui.label(RichText::new(run.source.label()).italics().weak());
                }
                progress_label(ui, progress.as_deref());
            });
            match &mut self.view3d {
                Some(view) => {
                    let support = self.design.request.kick_foot.other();
                    let polygon = setup.model.support_polygon_of(support);
                    let input = SceneInput {
                        model: &setup.model,
                        plan: self.outcome.plan(),
                        ball: (self.design.request.ball, self.design.params.ball_radius),
                        run: self.outcome.runs().first(),
                        sample: sample.as_ref(),
                        support,
                        support_polygon: &polygon,
                    };
                    view.ui(ui, &input);
                }
                None => {
                    ui.label("3D view unavailable: no wgpu renderer.");
                }
            }
        });
        ui.allocate_rect(rect, egui::Sense::hover());
        if design != self.design {
            self.propose(design, "designer");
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

    fn poll_files(&mut self, ctx: &egui::Context) {
        if let Some(result) = self.pending_open.take() {
            match result {
                Ok((name, text)) => self.import(&name, &text),
                Err(e) => {
                    self.notice = Some(Notice {
                        text: format!("Import failed, the current design is kept: {e}"),
                        error: true,
                    });
                }
            }
        }
        let dropped = ctx.input(|i| i.raw.dropped_files.first().cloned());
        if let Some(file) = dropped {
            platform::read_dropped(&file, &self.pending_open);
        }
    }

    /// One frame of the whole UI (the body of [`eframe::App::ui`], usable from tests).
    pub fn frame_ui(&mut self, ui: &mut egui::Ui) {
        self.stats.begin_frame();
        let ctx = ui.ctx().clone();
        self.poll_files(&ctx);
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
        egui::Panel::bottom("timeline")
            .resizable(true)
            .default_size(270.0)
            .show(ui, |ui| {
                self.timeline(ui);
                ui.separator();
                self.plot_panel(ui);
            });
        egui::Panel::left("parameters")
            .resizable(true)
            .default_size(300.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.request_panel(ui));
            });
        egui::CentralPanel::default().show(ui, |ui| self.central(ui));
        // Edits of this frame are planned now, so the next frame draws them.
        if self.outcome.design != self.design || self.outcome.request != self.run_request() {
            let replan_start = Instant::now();
            self.replan();
            engine_time += replan_start.elapsed();
        }
        self.stats
            .record_engine_time(engine_time.as_secs_f64() * 1e3);
        if self.outcome.design != self.design || self.job.is_some() || self.outcome.runs_are_stale()
        {
            // The next frame simulates on.
            ctx.request_repaint();
        }
        // The URL follows the design once no button is held: writing the fragment costs the
        // browser several milliseconds (about 8 ms in headless Chromium, more than the rest of
        // the frame), too much for every frame of a drag.
        if self.fragment_design != Some(self.design) && !ctx.input(|i| i.pointer.any_down()) {
            platform::set_fragment(&self.design.to_fragment());
            self.fragment_design = Some(self.design);
        }
        if let Some(view) = &self.view3d {
            self.ui.camera = view.camera;
            self.ui.overlays = view.overlays;
        }
        self.ui.designer_view = self.designer.view;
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
        ]);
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

/// The simulation progress (see `KickStudio::progress_text`), if any.
fn progress_label(ui: &mut egui::Ui, text: Option<&str>) {
    if let Some(text) = text {
        ui.label(
            RichText::new(text)
                .italics()
                .color(Color32::from_rgb(220, 130, 20)),
        )
        .on_hover_text(
            "Until it is done, the animation and the plots show the previous design's simulation.",
        );
    }
}

/// A label and a drag value in a grid row; returns whether the value was edited.
fn number_row(
    ui: &mut egui::Ui,
    label: &str,
    help: &str,
    value: &mut f64,
    suffix: &str,
    speed: f64,
) -> bool {
    ui.label(label).on_hover_text(help);
    let decimals = if speed < 0.1 { 3 } else { 1 };
    let changed = ui
        .add(
            egui::DragValue::new(value)
                .speed(speed)
                .suffix(suffix)
                .max_decimals(decimals),
        )
        .on_hover_text(help)
        .changed();
    ui.end_row();
    changed
}

/// One balance-setting row: milliseconds and plain numbers drag linearly, weights in steps of
/// their own size (shown as 1.0e-8), horizons in whole cycles. Returns whether it changed.
fn balance_row(ui: &mut egui::Ui, field: &BalanceField, value: &mut f64) -> bool {
    ui.label(field.label).on_hover_text(field.help);
    let weight_step = value.abs().max(1e-12) * 0.02;
    let drag = egui::DragValue::new(value);
    let drag = match field.unit {
        BalanceUnit::Millisecond => drag.speed(0.1).suffix(" ms").max_decimals(2),
        BalanceUnit::Number => drag.speed(0.01).max_decimals(3),
        BalanceUnit::Weight => drag
            .speed(weight_step)
            .custom_formatter(|v, _| format!("{v:.2e}"))
            .custom_parser(|t| t.trim().parse::<f64>().ok()),
        BalanceUnit::Cycles => drag.speed(0.2).fixed_decimals(0).suffix(" cycles"),
    };
    let changed = ui.add(drag).on_hover_text(field.help).changed();
    ui.end_row();
    changed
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

#[cfg(test)]
mod tests {
    use super::*;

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
}
