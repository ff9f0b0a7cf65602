//! The left panel: the kick request, the planner parameters, the balance settings and the
//! plan's figures, each field refused with the engine's reason when out of range.

use super::KickStudio;
use crate::design::{
    BALANCE_FIELDS, BalanceField, BalanceSettings, BalanceUnit, PARAM_FIELDS, Unit,
};
use crate::run::{Controller, PlantChoice};
use egui::RichText;
use kick_core::Foot;

impl KickStudio {
    pub(super) fn request_panel(&mut self, ui: &mut egui::Ui) {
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
        let refusal = self.field_refusal.clone();
        let mut changed = "";
        let grid = egui::Grid::new("request").num_columns(2).striped(true);
        grid.show(ui, |ui| {
            let mut x = d.request.ball.x * 1e3;
            let mut y = d.request.ball.y * 1e3;
            let help_x = "Ball centre, forward of the support ankle (support-foot frame).";
            let help_y = "Ball centre, left of the support ankle (support-foot frame).";
            if number_row(ui, "ball x", help_x, &mut x, " mm", 0.5) {
                d.request.ball.x = x * 1e-3;
                changed = "ball x";
            }
            refusal_row(ui, "ball x", refusal.as_ref());
            if number_row(ui, "ball y", help_y, &mut y, " mm", 0.5) {
                d.request.ball.y = y * 1e-3;
                changed = "ball y";
            }
            refusal_row(ui, "ball y", refusal.as_ref());
            let mut deg = d.request.direction.to_degrees();
            let help = "Kick direction d, from forward towards left (−180° … 180°; other angles are read as the direction they point in).";
            if number_row(ui, "direction", help, &mut deg, "°", 0.5) {
                d.request.direction = crate::design::normalised_angle(deg.to_radians());
                changed = "direction";
            }
            refusal_row(ui, "direction", refusal.as_ref());
            let help = "Duration of the kick-foot motion (Section 2).";
            if number_row(ui, "duration T", help, &mut d.request.duration, " s", 0.01) {
                changed = "duration T";
            }
            refusal_row(ui, "duration T", refusal.as_ref());
            let help = "Kick-foot speed at the ball; lowered by the planner if the foot would leave its reach (eq. 7).";
            if number_row(ui, "speed v", help, &mut d.request.speed, " m/s", 0.01) {
                changed = "speed v";
            }
            refusal_row(ui, "speed v", refusal.as_ref());
        });
        if changed.is_empty() {
            self.propose(d, "kick foot");
        } else {
            self.propose(d, changed);
        }
        ui.add_space(6.0);
        self.plan_summary(ui);

        ui.add_space(6.0);
        // Closed by default: twenty numbers a designer rarely touches, which would push the
        // balance settings below the fold.
        let mut reset = false;
        let mut d = self.design;
        let mut changed_label = "";
        let refusal = self.field_refusal.clone();
        let id = ui.make_persistent_id("planner parameters");
        egui::collapsing_header::CollapsingState::load_with_default_open(ui.ctx(), id, false)
            .show_header(ui, |ui| {
                ui.heading("Planner parameters");
                reset = ui
                    .small_button("reset")
                    .on_hover_text("Reset the planner parameters to the model-derived defaults")
                    .clicked();
            })
            .body(|ui| {
                ui.label(
                    RichText::new("for a right-foot kick; mirrored for the left")
                        .weak()
                        .small(),
                );
                egui::Grid::new("params")
                    .num_columns(2)
                    .striped(true)
                    .show(ui, |ui| {
                        for field in PARAM_FIELDS {
                            let mut v = field.unit.to_ui((field.get)(&d.params));
                            let speed = match field.unit {
                                Unit::Millimetre | Unit::Percent => 0.5,
                                Unit::MetrePerSecond => 0.01,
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
                            refusal_row(ui, field.label, refusal.as_ref());
                        }
                    });
            });
        if reset {
            let mut d = self.design;
            d.params = kick_core::PlannerParams::default();
            self.propose(d, "reset");
        }
        if !changed_label.is_empty() {
            self.propose(d, changed_label);
        }
        ui.add_space(6.0);
        self.balance_panel(ui);
        ui.add_space(6.0);
        self.robustness_panel(ui);
    }

    /// The robustness study: a small Monte Carlo of the current design on the physics plant
    /// (ball perception, servos, masses, friction, rolling varied), in frame slices.
    fn robustness_panel(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.heading("Robustness");
            let running = self
                .robustness
                .as_ref()
                .is_some_and(crate::robustness::Robustness::running);
            if running {
                if ui
                    .button("Stop")
                    .on_hover_text("Stop after the kicks done so far")
                    .clicked()
                    && let Some(r) = &mut self.robustness
                {
                    r.stop();
                }
            } else if ui
                .button(format!("Run {} kicks", crate::robustness::DEFAULT_KICKS))
                .on_hover_text(
                    "Kick this design 30 times on the physics plant with realistic variation: the \
                     ball where the robot sees it ± 5 mm, servo gain ± 10 % and delay ± 1 cycle, \
                     link masses ± 3 % and COMs ± 2 mm, friction 0.8 … 1.2, rolling 0.25 … 0.35 \
                     m/s² (`kick study` has the same draws). Runs alongside, never blocks.",
                )
                .clicked()
            {
                self.start_robustness(crate::robustness::DEFAULT_KICKS);
            }
        });
        match &self.robustness {
            None => {
                ui.label(
                    RichText::new(
                        "How reliable is this design? The balls' rest positions appear in the \
                         designer, the directions below.",
                    )
                    .weak()
                    .small(),
                );
            }
            Some(r) => {
                let stale = r.design != self.design || r.controller != self.ui.controller;
                r.ui(ui, stale);
            }
        }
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
        ui.horizontal(|ui| {
            ui.label("plant").on_hover_text(
                "The simulated robot the kick is judged on: rigid-body physics, or the servo model.",
            );
            for p in PlantChoice::ALL {
                ui.selectable_value(&mut self.ui.plant, p, p.label())
                    .on_hover_text(p.help());
            }
        });
        let mut d = self.design;
        let mut changed_label = "";
        let refusal = self.field_refusal.clone();
        egui::Grid::new("balance")
            .num_columns(2)
            .striped(true)
            .show(ui, |ui| {
                for field in BALANCE_FIELDS {
                    let mut v = field.unit.to_ui((field.get)(&d.balance));
                    if balance_row(ui, field, &mut v) {
                        if field.key == "cycle" {
                            d.balance = d.balance.with_cycle_time(field.unit.from_ui(v));
                        } else {
                            (field.set)(&mut d.balance, field.unit.from_ui(v));
                        }
                        changed_label = field.label;
                    }
                    refusal_row(ui, field.label, refusal.as_ref());
                }
            });
        if !changed_label.is_empty() {
            self.propose(d, changed_label);
        }
    }

    fn plan_summary(&mut self, ui: &mut egui::Ui) {
        ui.heading("Plan");
        self.edits_ui(ui);
        match &self.outcome.plan {
            Ok(p) => {
                egui::Grid::new("plan").num_columns(2).show(ui, |ui| {
                    let row = |ui: &mut egui::Ui, k: &str, v: String| {
                        let r = ui.label(k);
                        ui.label(v);
                        ui.end_row();
                        r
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
                    if let Some((speed, torque)) = self.outcome.effort {
                        row(
                            ui,
                            "fastest joint",
                            format!("{} {:.2}× its speed limit", speed.joint.name(), speed.ratio),
                        )
                        .on_hover_text(
                            "the kick leg's fastest joint along the planned path over its \
                             velocity limit (the torso held in the lean)",
                        );
                        row(
                            ui,
                            "hardest motor",
                            format!(
                                "{} {:.2} N·m, {:.2}× effort",
                                torque.joint.name(),
                                torque.torque.abs(),
                                torque.ratio
                            ),
                        )
                        .on_hover_text(
                            "the largest motor torque over its effort limit while the kick foot \
                             is in the air, by inverse dynamics along the planned path (the \
                             torso held in the lean)",
                        );
                    }
                });
            }
            Err(e) => {
                ui.colored_label(
                    crate::theme::Palette::for_visuals(ui.visuals()).error,
                    crate::messages::ui_units(&e.to_string()),
                );
            }
        }
    }
}

impl KickStudio {
    /// The direct edits of the trajectory (dragged in the designer), each with its offset and a
    /// button that takes it back.
    fn edits_ui(&mut self, ui: &mut egui::Ui) {
        let edits = crate::edits::edits(&self.design);
        if edits.is_empty() {
            ui.label(
                RichText::new("Drag r1, r4 or r5 in the designer, or the kick plane in the side view, to edit the curve.")
                    .small()
                    .weak(),
            );
            return;
        }
        let mut reset = None;
        egui::Grid::new("edits").num_columns(2).show(ui, |ui| {
            for edit in edits {
                let o = edit.offset(&self.design) * 1e3;
                ui.label(edit.label());
                ui.horizontal(|ui| {
                    ui.label(match edit {
                        crate::edits::Edit::KickHeight => format!(
                            "{:.1} mm ({:+.1})",
                            self.design.params.kick_height * 1e3,
                            o.z
                        ),
                        crate::edits::Edit::End => {
                            format!("{:+.1}, {:+.1}, {:+.1} mm", o.x, o.y, o.z)
                        }
                        _ => format!("{:+.1}, {:+.1} mm", o.x, o.y),
                    });
                    if ui
                        .small_button(format!("reset {}", edit.short()))
                        .on_hover_text(format!("Take back the edit of {}", edit.label()))
                        .clicked()
                    {
                        reset = Some(edit);
                    }
                });
                ui.end_row();
            }
        });
        if let Some(edit) = reset {
            let mut d = self.design;
            edit.reset(&mut d);
            self.propose(d, edit.label());
        }
    }
}

/// Under the field `label`, the reason its last edit was refused (if it was this field's).
fn refusal_row(ui: &mut egui::Ui, label: &str, refusal: Option<&(String, String)>) {
    if let Some((field, text)) = refusal
        && field == label
    {
        ui.label("");
        ui.add(
            egui::Label::new(
                RichText::new(format!("refused: {text}"))
                    .small()
                    .color(crate::theme::Palette::for_visuals(ui.visuals()).error),
            )
            .wrap(),
        );
        ui.end_row();
    }
}

/// A label and a drag value in a grid row; returns whether the value was edited.
pub(super) fn number_row(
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
pub(super) fn balance_row(ui: &mut egui::Ui, field: &BalanceField, value: &mut f64) -> bool {
    ui.label(field.label).on_hover_text(field.help);
    if field.unit == BalanceUnit::Switch {
        let mut on = *value >= 0.5;
        let changed = ui.checkbox(&mut on, "").on_hover_text(field.help).changed();
        *value = if on { 1.0 } else { 0.0 };
        ui.end_row();
        return changed;
    }
    let weight_step = value.abs().max(1e-12) * 0.02;
    let drag = egui::DragValue::new(value);
    let drag = match field.unit {
        BalanceUnit::Millisecond => drag.speed(0.1).suffix(" ms").max_decimals(2),
        BalanceUnit::Number => drag.speed(0.01).max_decimals(3),
        BalanceUnit::Degree => drag.speed(0.1).suffix("°").max_decimals(2),
        BalanceUnit::Weight => drag
            .speed(weight_step)
            .custom_formatter(|v, _| format!("{v:.2e}"))
            .custom_parser(|t| t.trim().parse::<f64>().ok()),
        BalanceUnit::Cycles | BalanceUnit::Switch => {
            drag.speed(0.2).fixed_decimals(0).suffix(" cycles")
        }
    };
    let changed = ui.add(drag).on_hover_text(field.help).changed();
    ui.end_row();
    changed
}
