//! The menu bar: export and import of designs and joint trajectories, view toggles, reset.

use super::{KickStudio, Notice};
use crate::design::Design;
use crate::designer::DesignerView;
use crate::platform;
use crate::view3d::OrbitCamera;
use egui::RichText;

impl KickStudio {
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

    /// Replaces the design by `design` (a reset of `what`), saying how to get it back.
    fn reset_to(&mut self, design: &Design, what: &str) {
        if *design == self.design {
            return;
        }
        self.design = *design;
        self.field_refusal = None;
        self.notice = Some(Notice {
            text: format!("Reset {what}; Ctrl+Z (or Undo) brings your design back."),
            error: false,
        });
    }

    pub(super) fn menu(&mut self, ui: &mut egui::Ui) {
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
                if ui.button("Fit the designer view (F)").clicked() {
                    self.designer.request_fit();
                }
                if ui.button("Reset designer view").clicked() {
                    self.designer.view = DesignerView::default();
                    self.designer.user_view = false;
                }
            });
            ui.menu_button("Reset", |ui| {
                if ui
                    .button("Reset the kick request")
                    .on_hover_text("Ball, direction, T, v and foot back to the default kick; the planner and balance settings stay")
                    .clicked()
                {
                    let mut d = self.design;
                    d.request = Design::default().request;
                    self.reset_to(&d, "the kick request");
                    ui.close();
                }
                if ui
                    .button("Reset the whole design")
                    .on_hover_text("The kick request, the planner parameters and the balance settings back to their defaults")
                    .clicked()
                {
                    self.reset_to(&Design::default(), "the whole design");
                    ui.close();
                }
            });
            ui.separator();
            if ui
                .add_enabled(self.can_undo(), egui::Button::new("Undo"))
                .on_hover_text("Undo the last design change (Ctrl+Z)")
                .clicked()
            {
                self.undo();
            }
            if ui
                .add_enabled(self.can_redo(), egui::Button::new("Redo"))
                .on_hover_text("Redo (Ctrl+Shift+Z)")
                .clicked()
            {
                self.redo();
            }
            if ui
                .button("?")
                .on_hover_text("Keyboard shortcuts (?)")
                .clicked()
            {
                self.shortcuts_open = !self.shortcuts_open;
            }
            ui.separator();
            ui.label(RichText::new("Kick Studio").strong());
            ui.label(RichText::new("NAO kick design after Wenk & Röfer, RoboCup 2013").weak());
        });
    }

    pub(super) fn poll_files(&mut self, ctx: &egui::Context) {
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
}
