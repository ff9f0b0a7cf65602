//! The central views and the timeline: the notice strip, the designer and the 3D view side by
//! side, the playback controls and the plots.

use super::{KickStudio, NOTICE_HEIGHT};
use crate::designer::SideInput;
use crate::messages::{self, Fix, Message, Severity};
use crate::plots::{PlotInput, PlotKind, plots_ui};
use crate::run::stand_sample;
use crate::view3d::SceneInput;
use egui::RichText;
use kick_core::engine::SearchStage;

impl KickStudio {
    /// Everything to say about the current design, sorted by severity ([`crate::messages`]).
    #[must_use]
    pub fn messages(&self) -> Vec<Message> {
        let mut out = Vec::new();
        if let Some(search) = &self.ball_search
            && search.state() == crate::ball_search::SearchState::NoneNearby
        {
            out.push(Message::new(
                Severity::Info,
                &format!(
                    "No ball within {:.0} mm of this one can be kicked as designed: move it by \
                     more than that, or change the direction, T or v.",
                    kick_core::engine::suggest::BALL_SEARCH_RADIUS * 1e3
                ),
            ));
        }
        // While the engine looks for a nearby kick it can execute, its refusal of the request as
        // given is not yet the answer.
        let searching = self.plan_search_progress();
        match searching {
            Some(SearchStage::Adapting { tried, all }) => {
                if let (Err(e), _) | (Ok(_), Some(e)) = (&self.outcome.plan, &self.outcome.refusal)
                {
                    out.push(Message::new(
                        Severity::Info,
                        &format!(
                            "Looking for a nearby kick the engine can execute ({tried} of {all} \
                             candidates tried); as requested: {e}"
                        ),
                    ));
                }
            }
            Some(SearchStage::Stretching {
                tried,
                all,
                duration,
            }) => out.push(Message::new(
                Severity::Info,
                &format!(
                    "Looking for a lower speed or a longer T: the kick leg would move faster \
                     than its servos follow ({tried} of at most {all} speeds and durations tried, \
                     the latest T = {duration:.2} s)"
                ),
            )),
            None => {}
        }
        match &self.outcome.plan {
            Err(_) if searching.is_some() => {}
            Err(e) => {
                out.push(
                    Message::new(Severity::Error, &format!("Infeasible request: {e}"))
                        .with_fix(self.outcome.fix),
                );
            }
            Ok(p) => {
                if let Some(e) = &self.outcome.refusal
                    && searching.is_none()
                {
                    out.push(
                        Message::new(
                            Severity::Error,
                            &format!("The engine refuses this kick (its violation is drawn in the designer): {e}"),
                        )
                        .with_fix(self.outcome.fix),
                    );
                }
                // An ankle held at its limit within the tolerance is said once, with the
                // simulation's clamps below, when there are any.
                let clamps = self
                    .outcome
                    .runs()
                    .first()
                    .is_some_and(|r| r.clamped_span().is_some());
                out.extend(
                    messages::adaptation_messages(&self.outcome.adaptations)
                        .into_iter()
                        .filter(|m| !(clamps && m.severity == Severity::Info)),
                );
                let lowered = self.outcome.adaptations.iter().any(|a| {
                    matches!(
                        a,
                        kick_core::engine::Adaptation::SpeedLowered { .. }
                            | kick_core::engine::Adaptation::SpeedLoweredForServos { .. }
                    )
                });
                // Eq. 7's speed at the requested T: a stretched kick's own reduction on its
                // longer curve is named with the stretch (the first stretch is from the
                // requested T).
                let at_requested_t = self
                    .outcome
                    .adaptations
                    .iter()
                    .find_map(|a| match *a {
                        kick_core::engine::Adaptation::DurationStretched { speed_from, .. }
                        | kick_core::engine::Adaptation::DurationStretchedForRaise {
                            speed_from,
                            ..
                        } => Some(speed_from),
                        _ => None,
                    })
                    .unwrap_or(p.speed);
                if at_requested_t < p.requested_speed - 5e-4 && !lowered {
                    out.push(
                        Message::new(
                            Severity::Warning,
                            &format!(
                                "Speed reduced from {:.3} to {:.3} m/s: at the requested speed part of the trajectory leaves the reach of the leg (eq. 7).",
                                p.requested_speed, at_requested_t
                            ),
                        )
                        .with_fix(Some(Fix::Speed((at_requested_t * 100.0).floor() / 100.0))),
                    );
                }
                if p.early_contact {
                    out.push(Message::new(
                        Severity::Warning,
                        &format!(
                            "Early contact: the foot touches the ball at t = {:.3} s, before the contact segment r2 → r3: the kick will not go where it was planned to.",
                            p.contact_time
                        ),
                    ));
                }
            }
        }
        if let Err(e) = &self.outcome.runs {
            out.push(Message::new(
                Severity::Error,
                &format!("No motion series: {e}"),
            ));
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
            // Ankle joints held at their limit tilt the kick sole: a fact when the engine's own
            // check finds the tilt within the tolerance, a warning otherwise.
            let tolerated = !run.joints_at_limit.is_empty()
                && run
                    .joints_at_limit
                    .iter()
                    .all(|a| a.joint.name().contains("Ankle"))
                && self.outcome.adaptations.iter().all(|a| match a {
                    kick_core::engine::Adaptation::AnkleHeldAtLimit { tilt, .. } => {
                        tilt.abs() <= messages::TOLERATED_SOLE_TILT
                    }
                    _ => true,
                });
            let tilt = self.outcome.adaptations.iter().find_map(|a| match a {
                kick_core::engine::Adaptation::AnkleHeldAtLimit { tilt, .. } => Some(*tilt),
                _ => None,
            });
            let text = if tolerated {
                format!(
                    "Joint limits: {} held at its limit for {} cycles between t = {first:.2} and {last:.2} s; the kick sole tilts there{}, within the 2° tolerated.",
                    run.joints_at_limit
                        .iter()
                        .map(|a| a.joint.name())
                        .collect::<Vec<_>>()
                        .join(", "),
                    run.joints_at_limit
                        .iter()
                        .map(|a| a.cycles)
                        .max()
                        .unwrap_or(0),
                    tilt.map_or(String::new(), |t| format!(
                        " (up to {:.1}° in the plan's check)",
                        t.to_degrees()
                    )),
                )
            } else {
                format!(
                    "Joint limits: the leg IK clamped {} samples between t = {first:.2} and {last:.2} s{}; there the kick foot is not flat on the planned trajectory.",
                    run.clamped_samples(),
                    if held.is_empty() {
                        String::new()
                    } else {
                        format!(", holding {}", held.join(", "))
                    },
                )
            };
            out.push(Message::new(
                if tolerated {
                    Severity::Info
                } else {
                    Severity::Warning
                },
                &text,
            ));
        }
        if let Some(run) = self.outcome.runs().first()
            && let Some(note) = &run.note
        {
            // The simulation's verdict is a fact; a preview's note says why there is no
            // simulation, which the engine's refusal above already says.
            if run.source.is_simulation() {
                out.push(Message::new(Severity::Info, note));
            } else if self.outcome.refusal.is_none() {
                out.push(Message::new(Severity::Error, note));
            }
        }
        if let Some(n) = &self.notice {
            let mut m = Message::new(
                if n.error {
                    Severity::Error
                } else {
                    Severity::Done
                },
                &n.text,
            );
            m.dismissible = true;
            out.push(m);
        }
        messages::sort(&mut out);
        out
    }

    pub(super) fn timeline(&mut self, ui: &mut egui::Ui) {
        let duration = self.duration();
        ui.horizontal(|ui| {
            let playable = duration > 0.0;
            let label = if self.animation.playing && playable {
                "Pause"
            } else {
                "Play"
            };
            if ui
                .add_enabled(playable, egui::Button::new(label))
                .on_hover_text("Space")
                .on_disabled_hover_text("Nothing to play: the design has no motion yet")
                .clicked()
            {
                self.toggle_play();
            }
            let t_label = ui.label("t").id;
            // The slider takes the row's room that the other controls leave (at least 160 points).
            ui.spacing_mut().slider_width = (ui.available_width() - 430.0).max(160.0);
            // Clamped on edits only: egui rounds a value it clamps to the decimals shown, which
            // would snap every frame's time to 10 ms.
            let slider = egui::Slider::new(&mut self.animation.time, 0.0..=duration.max(1e-3))
                .suffix(" s")
                .fixed_decimals(2)
                .clamping(egui::SliderClamping::Edits);
            if ui
                .add_enabled(playable, slider)
                .labelled_by(t_label)
                .on_hover_text("← / → one motion cycle, Home / End")
                .dragged()
            {
                self.animation.playing = false;
            }
            let playback_label = ui.label("playback").id;
            egui::ComboBox::from_id_salt("playback")
                .selected_text(format!("{}×", self.ui.playback_speed))
                .width(60.0)
                .show_ui(ui, |ui| {
                    for s in [0.1, 0.25, 0.5, 1.0, 2.0] {
                        ui.selectable_value(&mut self.ui.playback_speed, s, format!("{s}×"));
                    }
                })
                .response
                .labelled_by(playback_label);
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
                ui.checkbox(&mut self.ui.overlay, "overlay both controllers")
                    .on_hover_text("Also simulate the other balancer and draw its series (the controller is chosen in Balance, left)");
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
        let input = PlotInput {
            runs,
            speeds,
            model: self.setup.as_ref().ok().map(|s| &s.model),
        };
        // The overlay's two verdicts side by side (the message list above has the chosen
        // controller's).
        if runs.len() > 1 {
            ui.columns(runs.len(), |cols| {
                for (k, (col, run)) in cols.iter_mut().zip(runs).enumerate() {
                    let style = if k == 0 { "solid" } else { "dashed" };
                    col.label(
                        RichText::new(format!(
                            "{style} line: {}",
                            run.note.as_deref().unwrap_or("–")
                        ))
                        .small(),
                    );
                }
            });
        }
        if self.ui.plot == PlotKind::FootSpeed
            && let Some(note) = crate::plots::foot_speed_note(&input)
        {
            ui.label(RichText::new(note).small());
        }
        if let Some(t) = plots_ui(
            ui,
            self.ui.plot,
            &input,
            self.animation.time,
            &mut self.plot_hidden,
        ) {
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
        // The messages take at least three lines, so that the views below do not move when one
        // appears or disappears (for instance in the middle of a drag), and grow to show every
        // message whole up to 40 % of the height; the rest open in a window.
        // During a drag the list keeps the height it had when the button went down, so that
        // the designer does not move under the pointer; messages that no longer fit wait behind
        // the "more" button until the button is released.
        let list = self.messages();
        let pressed = ui.input(|i| i.pointer.any_down());
        let (max_height, min_height) = match (pressed, self.messages_height) {
            (true, Some(h)) => (h, h),
            _ => (
                (ui.available_height() * 0.4).max(NOTICE_HEIGHT),
                NOTICE_HEIGHT,
            ),
        };
        let top = ui.cursor().min.y;
        let response = messages::list_ui(ui, &list, max_height, &mut self.all_messages_open);
        let used = ui.cursor().min.y - top;
        if used < min_height {
            ui.add_space(min_height - used);
        }
        if !pressed {
            self.messages_height = Some(used.max(min_height));
        }
        if response.dismissed {
            self.notice = None;
        }
        if let Some(fix) = response.fix {
            let fixed = fix.apply(&self.design);
            self.propose(fixed, "proposed value");
        }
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
            ui.colored_label(
                crate::theme::Palette::for_visuals(ui.visuals()).error,
                "The robot model could not be set up.",
            );
            return;
        };
        let progress = self.progress_text();
        let mut design = self.design;
        // The top view over the side view (x–z), which gets a quarter of the height.
        let side_height = (left.height() * 0.26).clamp(90.0, 260.0);
        let (top, side) = left.split_top_bottom_at_y(left.bottom() - side_height);
        let side = side.with_min_y(side.top() + 4.0);
        ui.scope_builder(egui::UiBuilder::new().max_rect(side), |ui| {
            let clearance = self.outcome.clearance.as_ref();
            let input = SideInput {
                plan: self.outcome.plan(),
                model: &setup.model,
                solid_height: self
                    .design
                    .kick_params(kick_core::engine::ControllerKind::Preview)
                    .physics
                    .foot
                    .solid_height,
                raise: clearance.map(|c| &c.0),
                clearance: clearance.map(|c| &c.1),
                foot_now: self
                    .outcome
                    .runs()
                    .first()
                    .and_then(|r| r.sample_at(self.animation.time))
                    .map(|s| s.kick_sole),
            };
            self.side_view.ui(ui, &mut design, &input);
        });
        ui.scope_builder(egui::UiBuilder::new().max_rect(top), |ui| {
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
                    suggested_ball: self
                        .ball_search
                        .as_ref()
                        .filter(|s| *s.design() == self.design)
                        .and_then(|s| s.state().ball()),
                    slowed_for_servos: self.outcome.adaptations.iter().any(|a| {
                        matches!(
                            a,
                            kick_core::engine::Adaptation::SpeedLoweredForServos { .. }
                        )
                    }),
                },
            );
        });
        ui.scope_builder(egui::UiBuilder::new().max_rect(right), |ui| {
            ui.horizontal(|ui| {
                ui.label(RichText::new("3D").strong());
                if let Some(view) = &mut self.view3d {
                    for preset in crate::view3d::CameraPreset::ALL {
                        if ui
                            .small_button(preset.label())
                            .on_hover_text(format!("Camera: {} view", preset.label()))
                            .clicked()
                        {
                            view.camera = crate::view3d::OrbitCamera::preset(
                                preset,
                                self.design.request.kick_foot,
                            );
                        }
                    }
                }
                match self.outcome.runs() {
                    [run, other, ..] => {
                        ui.label(
                            RichText::new(format!(
                                "solid: {} · dashed: {}{}",
                                run.source.short_label(),
                                other.source.short_label(),
                                run.plant
                                    .map(|p| format!(", {} plant", p.label()))
                                    .unwrap_or_default()
                            ))
                            .italics()
                            .weak(),
                        );
                    }
                    [run] => {
                        ui.label(RichText::new(run.label()).italics().weak());
                    }
                    [] => {}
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
                        other: self
                            .outcome
                            .runs()
                            .get(1)
                            .map(|r| (r, r.sample_at(self.animation.time))),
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
                .color(crate::theme::Palette::for_visuals(ui.visuals()).progress),
        )
        .on_hover_text(
            "Until it is done, the animation and the plots show the previous design's simulation.",
        );
    }
}
