//! The central views and the timeline: the notice strip, the designer and the 3D view side by
//! side, the playback controls and the plots.

use super::{KickStudio, NOTICE_HEIGHT};
use crate::plots::{PlotInput, PlotKind, plots_ui};
use crate::run::{Controller, stand_sample};
use crate::view3d::SceneInput;
use egui::{Color32, RichText};

impl KickStudio {
    fn notices(&mut self, ui: &mut egui::Ui) {
        let red = Color32::from_rgb(210, 50, 50);
        let orange = Color32::from_rgb(220, 130, 20);
        match &self.outcome.plan {
            Err(e) => {
                ui.colored_label(red, format!("Infeasible request: {e}"));
            }
            Ok(p) => {
                let changes: Vec<String> = self
                    .outcome
                    .adaptations
                    .iter()
                    .filter(|a| a.changes_request())
                    .map(ToString::to_string)
                    .collect();
                if !changes.is_empty() {
                    ui.colored_label(
                        orange,
                        format!(
                            "Adapted: the request as given cannot be executed; the engine changed: {}.",
                            changes.join("; ")
                        ),
                    );
                }
                for a in self
                    .outcome
                    .adaptations
                    .iter()
                    .filter(|a| !a.changes_request())
                {
                    ui.colored_label(orange, format!("Kick sole: {a}."));
                }
                let lowered = self
                    .outcome
                    .adaptations
                    .iter()
                    .any(|a| matches!(a, kick_core::engine::Adaptation::SpeedLowered { .. }));
                if p.speed_reduced && !lowered {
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
            let held: Vec<String> = run
                .joints_at_limit
                .iter()
                .map(|a| {
                    format!(
                        "{} for {} cycles (t {:.2}–{:.2} s)",
                        a.joint.name(),
                        a.cycles,
                        a.first,
                        a.last
                    )
                })
                .collect();
            ui.colored_label(
                orange,
                format!(
                    "Joint limits: the leg IK clamped {} samples between t = {first:.2} and {last:.2} s{}; there the kick foot is not flat on the planned trajectory.",
                    run.clamped_samples(),
                    if held.is_empty() {
                        String::new()
                    } else {
                        format!(", holding {}", held.join(", "))
                    }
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

    pub(super) fn timeline(&mut self, ui: &mut egui::Ui) {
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

    pub(super) fn plot_panel(&mut self, ui: &mut egui::Ui) {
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
                ui.label(RichText::new(run.label()).italics().weak());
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
    pub(super) fn progress_text(&self) -> Option<String> {
        (self.outcome.runs_are_stale() && self.outcome.plan().is_some()).then(|| {
            let percent = self.simulation_progress().unwrap_or(0.0) * 100.0;
            format!("simulating the new design … {percent:.0} %")
        })
    }

    pub(super) fn central(&mut self, ui: &mut egui::Ui) {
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
            let ball = kick_core::sim::world::BallParams::default();
            let predicted_direction = self.outcome.plan().map(|p| {
                kick_core::impact::horizontal(&kick_core::impact::planned_launch(
                    p,
                    ball.restitution,
                    ball.friction,
                ))
                .0
            });
            // The study's balls, while it is the current design's.
            let study_rests = self
                .robustness
                .as_ref()
                .filter(|r| r.design == self.design)
                .map(crate::robustness::Robustness::rest_positions)
                .unwrap_or_default();
            let ball_outcome = self
                .outcome
                .runs()
                .first()
                .and_then(|r| r.physics)
                .and_then(|p| p.ball);
            self.designer.ui(
                ui,
                &mut design,
                self.outcome.plan(),
                &setup.model,
                &crate::designer::Marks {
                    foot_now,
                    ball_outcome: ball_outcome.as_ref(),
                    refusal: self.outcome.refusal.as_ref(),
                    predicted_direction,
                    study_rests: &study_rests,
                },
            );
        });
        ui.scope_builder(egui::UiBuilder::new().max_rect(right), |ui| {
            ui.horizontal(|ui| {
                ui.label(RichText::new("3D").strong());
                if let Some(run) = self.outcome.runs().first() {
                    ui.label(RichText::new(run.label()).italics().weak());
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
}

/// The simulation progress (see `KickStudio::progress_text`), if any.
pub(super) fn progress_label(ui: &mut egui::Ui, text: Option<&str>) {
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
