//! Keyboard shortcuts, undo/redo and the shortcut sheet.

use super::{KickStudio, Notice};
use egui::{Key, KeyboardShortcut, Modifiers};

/// Every shortcut, as the sheet lists it: (keys, what they do).
pub const SHORTCUTS: &[(&str, &str)] = &[
    ("Ctrl+Z", "undo the last design change"),
    ("Ctrl+Shift+Z, Ctrl+Y", "redo"),
    ("Space", "play / pause the kick"),
    ("← / →", "one sample of the series back / forward (pauses)"),
    ("Home / End", "start / end of the kick"),
    ("F", "fit the designer to the feet, ball and curve"),
    ("?", "this sheet"),
    ("Esc", "close this sheet"),
];

const UNDO: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Z);
const REDO: KeyboardShortcut =
    KeyboardShortcut::new(Modifiers::COMMAND.plus(Modifiers::SHIFT), Key::Z);
const REDO_Y: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Y);

impl KickStudio {
    /// Undoes the last design change (a whole drag, a typed value, a reset, an import), if any.
    pub fn undo(&mut self) {
        if let Some(d) = self.history.undo(&self.design) {
            self.design = d;
            self.field_refusal = None;
            self.notice = Some(Notice {
                text: "Undone (Ctrl+Shift+Z redoes it).".to_owned(),
                error: false,
            });
        }
    }

    /// Redoes the change undone last, if no edit came after it.
    pub fn redo(&mut self) {
        if let Some(d) = self.history.redo(&self.design) {
            self.design = d;
            self.field_refusal = None;
            self.notice = Some(Notice {
                text: "Redone.".to_owned(),
                error: false,
            });
        }
    }

    /// Whether there is a change to undo.
    #[must_use]
    pub fn can_undo(&self) -> bool {
        self.history.can_undo(&self.design)
    }

    /// Whether there is a change to redo.
    #[must_use]
    pub fn can_redo(&self) -> bool {
        self.history.can_redo(&self.design)
    }

    /// Handles this frame's shortcuts. Undo and redo work everywhere (a text field being edited
    /// keeps its own Ctrl+Z); the single keys only when no text field has the keyboard.
    pub(super) fn shortcuts(&mut self, ctx: &egui::Context) {
        let typing = ctx.egui_wants_keyboard_input();
        if !typing {
            // The longer shortcut first: Ctrl+Shift+Z also matches Ctrl+Z.
            let (redo, undo) = ctx.input_mut(|i| {
                let redo = i.consume_shortcut(&REDO) || i.consume_shortcut(&REDO_Y);
                (redo, i.consume_shortcut(&UNDO))
            });
            if redo {
                self.redo();
            } else if undo {
                self.undo();
            }
        }
        if typing {
            return;
        }
        let (space, left, right, home, end, fit, help, escape) = ctx.input_mut(|i| {
            let none = Modifiers::NONE;
            let question = i
                .events
                .iter()
                .any(|e| matches!(e, egui::Event::Text(t) if t == "?"))
                || i.key_pressed(Key::Questionmark);
            (
                i.consume_key(none, Key::Space),
                i.consume_key(none, Key::ArrowLeft),
                i.consume_key(none, Key::ArrowRight),
                i.consume_key(none, Key::Home),
                i.consume_key(none, Key::End),
                i.consume_key(none, Key::F),
                question,
                i.consume_key(none, Key::Escape),
            )
        });
        let duration = self.duration();
        if space && duration > 0.0 {
            self.toggle_play();
        }
        if left {
            self.step_samples(-1);
        }
        if right {
            self.step_samples(1);
        }
        if home {
            self.animation.time = 0.0;
            self.animation.playing = false;
        }
        if end {
            self.animation.time = duration;
            self.animation.playing = false;
        }
        if fit {
            self.designer.request_fit();
        }
        if help {
            self.shortcuts_open = !self.shortcuts_open;
        }
        if escape {
            self.shortcuts_open = false;
        }
    }

    /// Plays, or pauses; playing from the end starts again.
    pub fn toggle_play(&mut self) {
        self.animation.playing = !self.animation.playing;
        if self.animation.playing && self.animation.time >= self.duration() {
            self.animation.time = 0.0;
        }
    }

    /// Moves the animation `steps` samples of the primary series and pauses.
    pub fn step_samples(&mut self, steps: i32) {
        let Some(run) = self.outcome.runs().first() else {
            return;
        };
        if run.samples.is_empty() {
            return;
        }
        let now = run
            .samples
            .partition_point(|s| s.t <= self.animation.time + 1e-9)
            .saturating_sub(1);
        let last = run.samples.len() - 1;
        let target = if steps < 0 {
            now.saturating_sub(steps.unsigned_abs() as usize)
        } else {
            (now + steps.unsigned_abs() as usize).min(last)
        };
        self.animation.time = run.samples[target].t;
        self.animation.playing = false;
    }

    /// The shortcut sheet (opened with ? or from the menu).
    pub(super) fn shortcut_sheet(&mut self, ctx: &egui::Context) {
        let mut open = self.shortcuts_open;
        egui::Window::new("Keyboard shortcuts")
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
            .show(ctx, |ui| {
                egui::Grid::new("shortcuts")
                    .num_columns(2)
                    .striped(true)
                    .show(ui, |ui| {
                        for (keys, what) in SHORTCUTS {
                            ui.label(egui::RichText::new(*keys).monospace().strong());
                            ui.label(*what);
                            ui.end_row();
                        }
                    });
                ui.separator();
                ui.label(
                    "In the designer: drag the ball or the yellow direction handle; drag \
                     elsewhere to pan, scroll to zoom, double-click to fit.",
                );
            });
        self.shortcuts_open = open;
    }
}
