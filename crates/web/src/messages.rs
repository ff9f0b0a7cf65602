//! The message list above the views: everything the app has to say about the current design —
//! refusals, adaptations, clamps, the simulation's verdict, the result of the last action — in
//! one list ordered by severity, in the units of the UI (mm and degrees; the engine speaks SI),
//! never clipped: what does not fit above the views opens in a window. A message that proposes
//! a value ("use T > 0.6674 s") carries a [`Fix`] that applies it.

use crate::design::Design;
use crate::theme::Palette;
use kick_core::display::Num;
use kick_core::engine::{Adaptation, EngineError};
use kick_core::trajectory::PlanError;
use std::fmt::Write as _;

/// How much a message matters; the list is ordered by it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// A refusal or failure: the design cannot be kicked as it stands, or an action failed.
    Error,
    /// The kick runs, but not as designed (adapted, clamped, early contact, preview only).
    Warning,
    /// An action succeeded (imported, saved, undone).
    Done,
    /// Facts about the kick (the simulation's verdict, small tolerated deviations).
    Info,
}

/// A value a message proposes, applied to the design by a button.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Fix {
    /// Set the duration T, s.
    Duration(f64),
    /// Set the requested kick-foot speed v, m/s.
    Speed(f64),
    /// Move the ball here (support-foot frame, m): the nearest position from which the engine
    /// executes the kick as designed ([`crate::ball_search`]).
    Ball(nalgebra::Vector2<f64>),
}

impl Fix {
    /// The button's text.
    #[must_use]
    pub fn label(self) -> String {
        match self {
            Self::Duration(t) => format!("use T = {t:.2} s"),
            Self::Speed(v) => format!("use v = {v:.2} m/s"),
            Self::Ball(b) => format!("move the ball to ({:.0}, {:.0}) mm", b.x * 1e3, b.y * 1e3),
        }
    }

    /// `design` with the value applied.
    #[must_use]
    pub fn apply(self, design: &Design) -> Design {
        let mut d = *design;
        match self {
            Self::Duration(t) => d.request.duration = t,
            Self::Speed(v) => d.request.speed = v,
            Self::Ball(b) => d.request.ball = b,
        }
        d
    }

    /// The value a refusal of `design` proposes, if it proposes one: for T too short, the
    /// shortest T on a 10 ms grid above the engine's bound Δ₂ + Δ₄ that the planner accepts
    /// (searched in 50 ms steps up to 3 s beyond the bound, then refined to 10 ms: at most about
    /// 65 plans of 0.2 ms; the bound itself leaves no time for the other segments).
    #[must_use]
    pub fn for_error(error: &EngineError, design: &Design) -> Option<Self> {
        let EngineError::Plan(PlanError::DurationTooShort { needed, .. }) = error else {
            return None;
        };
        if !needed.is_finite() {
            return None;
        }
        let accepts = |t: f64| {
            let mut request = design.request;
            request.duration = t;
            kick_core::plan(&request, &design.params).is_ok()
        };
        let first = ((needed * 100.0).floor() + 1.0) / 100.0;
        let mut coarse = None;
        for k in 0..=60 {
            let t = f64::from(k).mul_add(0.05, first);
            if t > 10.0 {
                break;
            }
            if accepts(t) {
                coarse = Some(t);
                break;
            }
        }
        let coarse = coarse?;
        let mut best = coarse;
        for k in 1..5 {
            let t = f64::from(k).mul_add(-0.01, coarse);
            if t >= first && accepts(t) {
                best = t;
            } else {
                break;
            }
        }
        Some(Self::Duration((best * 100.0).round() / 100.0))
    }
}

/// One message.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    /// How much it matters.
    pub severity: Severity,
    /// Its text, in the units of the UI.
    pub text: String,
    /// A value it proposes.
    pub fix: Option<Fix>,
    /// Whether it reports the result of an action (it can be dismissed).
    pub dismissible: bool,
}

impl Message {
    /// A message whose text is converted to the units of the UI ([`ui_units`]).
    #[must_use]
    pub fn new(severity: Severity, text: &str) -> Self {
        Self {
            severity,
            text: ui_units(text),
            fix: None,
            dismissible: false,
        }
    }

    /// The same message with a proposed value.
    #[must_use]
    pub const fn with_fix(mut self, fix: Option<Fix>) -> Self {
        self.fix = fix;
        self
    }
}

/// The largest sole tilt (rad) a kick foot may have in the air for its clamped ankle to be a
/// fact rather than a warning: 2°, the physics verdict's own threshold for a tilted sole.
pub const TOLERATED_SOLE_TILT: f64 = 2.0 * std::f64::consts::PI / 180.0;

/// Messages about an adaptation of the engine (ordered as the engine reports them).
#[must_use]
pub fn adaptation_messages(adaptations: &[Adaptation]) -> Vec<Message> {
    let mut out = Vec::new();
    let changes: Vec<String> = adaptations
        .iter()
        .filter(|a| a.changes_request())
        .map(ToString::to_string)
        .collect();
    if !changes.is_empty() {
        // Where the only change is the speed lowered for the servos, the button asks for that
        // speed (rounded down to the cm/s), which the engine then kicks as requested.
        let mut request_changes = adaptations.iter().filter(|a| a.changes_request());
        let fix = match (request_changes.next(), request_changes.next()) {
            (Some(Adaptation::SpeedLoweredForServos { to, .. }), None) => {
                Some(Fix::Speed((to * 100.0).floor() / 100.0))
            }
            _ => None,
        };
        out.push(
            Message::new(
                Severity::Warning,
                &format!(
                    "Adapted: {}; the engine changed: {}.",
                    kick_core::engine::adapt::why_changed(adaptations),
                    changes.join("; ")
                ),
            )
            .with_fix(fix),
        );
    }
    for a in adaptations.iter().filter(|a| !a.changes_request()) {
        let (severity, what) = match a {
            Adaptation::AnkleHeldAtLimit { tilt, .. } if tilt.abs() <= TOLERATED_SOLE_TILT => {
                (Severity::Info, "Kick sole")
            }
            Adaptation::LeanedForward { .. }
            | Adaptation::SupportArmRaised { .. }
            | Adaptation::SupportArmRaisedToReach { .. }
            | Adaptation::TorsoRolled { .. }
            | Adaptation::TorsoRolledToReach { .. } => (Severity::Info, "Balance"),
            _ => (Severity::Warning, "Kick sole"),
        };
        out.push(Message::new(severity, &format!("{what}: {a}.")));
    }
    out
}

/// The list in display order: by severity, keeping the order of equal ones.
pub fn sort(messages: &mut [Message]) {
    messages.sort_by_key(|m| m.severity);
}

/// The colour of a message of `severity` in the theme of `visuals`.
#[must_use]
pub fn colour(severity: Severity, visuals: &egui::Visuals) -> egui::Color32 {
    let p = Palette::for_visuals(visuals);
    match severity {
        Severity::Error => p.error,
        Severity::Warning => p.warning,
        Severity::Done => p.ok,
        Severity::Info => visuals.text_color(),
    }
}

/// What the user did with the list this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Response {
    /// A proposed value to apply.
    pub fix: Option<Fix>,
    /// The action's message was dismissed.
    pub dismissed: bool,
}

/// Draws `messages` (already sorted) in `ui`, at most `max_height` points tall: the messages
/// that fit are shown whole, the rest behind a button that opens all of them in a window (no
/// message is ever cut).
pub fn list_ui(
    ui: &mut egui::Ui,
    messages: &[Message],
    max_height: f32,
    open_all: &mut bool,
) -> Response {
    let mut response = Response::default();
    let width = ui.available_width();
    let font = egui::TextStyle::Body.resolve(ui.style());
    let row = ui.spacing().interact_size.y;
    // Heights of the messages as wrapped at this width (a fix button or "dismiss" takes a row's
    // width at the end; budget one row for it).
    let heights: Vec<f32> = messages
        .iter()
        .map(|m| {
            let galley =
                ui.painter()
                    .layout(m.text.clone(), font.clone(), egui::Color32::WHITE, width);
            galley.size().y.max(row) + ui.spacing().item_spacing.y
        })
        .collect();
    let total: f32 = heights.iter().sum();
    let shown = if total <= max_height {
        messages.len()
    } else {
        // Keep a row for the "all messages" button.
        let mut used = row;
        heights
            .iter()
            .take_while(|h| {
                used += **h;
                used <= max_height
            })
            .count()
    };
    for m in &messages[..shown] {
        message_ui(ui, m, &mut response);
    }
    if shown < messages.len() {
        let more = messages.len() - shown;
        if ui
            .button(format!(
                "{more} more message{} … (all {})",
                if more == 1 { "" } else { "s" },
                messages.len()
            ))
            .clicked()
        {
            *open_all = true;
        }
    }
    if *open_all {
        let mut open = true;
        egui::Window::new("Messages")
            .open(&mut open)
            .default_width(560.0)
            .vscroll(true)
            .show(ui.ctx(), |ui| {
                for m in messages {
                    message_ui(ui, m, &mut response);
                }
            });
        *open_all = open;
    }
    response
}

fn message_ui(ui: &mut egui::Ui, m: &Message, response: &mut Response) {
    let colour = colour(m.severity, ui.visuals());
    ui.horizontal_wrapped(|ui| {
        ui.add(egui::Label::new(egui::RichText::new(&m.text).color(colour)).wrap());
        if let Some(fix) = m.fix
            && ui
                .small_button(fix.label())
                .on_hover_text("Apply the proposed value (undo with Ctrl+Z)")
                .clicked()
        {
            response.fix = Some(fix);
        }
        if m.dismissible && ui.small_button("dismiss").clicked() {
            response.dismissed = true;
        }
    });
}

/// `text` with the engine's SI lengths and angles in the units of the UI: a number followed by
/// the unit " m" (not m/s, m/s², mm) becomes millimetres, also for a pair "(x, y) m"; one followed
/// by " rad" (not rad/s) becomes degrees. Numbers take four significant digits ([`Num`]), minus
/// signs are typeset as "−". Everything else is kept as it is.
#[must_use]
pub fn ui_units(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len() + 8);
    let mut i = 0;
    while i < chars.len() {
        if chars[i] == '('
            && let Some((a, b, close)) = pair(&chars, i + 1)
            && let Some(after) = unit(&chars, close, "m")
        {
            let _ = write!(out, "({}, {}) mm", show(a * 1e3), show(b * 1e3));
            i = after;
            continue;
        }
        let boundary = i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '.');
        if boundary && let Some((value, end)) = number(&chars, i) {
            if let Some(after) = unit(&chars, end, "m") {
                let _ = write!(out, "{} mm", show(value * 1e3));
                i = after;
            } else if let Some(after) = unit(&chars, end, "rad") {
                let _ = write!(out, "{}°", show(value.to_degrees()));
                i = after;
            } else {
                out.extend(&chars[i..end]);
                i = end;
            }
            continue;
        }
        out.push(chars[i]);
        i += 1;
    }
    out
}

/// A number as messages show it: four significant digits, a typographic minus.
fn show(x: f64) -> String {
    let text = Num(x).to_string();
    text.strip_prefix('-')
        .map_or(text.clone(), |rest| format!("−{rest}"))
}

/// A number at `i` (`-`/`−`, digits, a fraction, an exponent): its value and the index after it.
fn number(chars: &[char], i: usize) -> Option<(f64, usize)> {
    let mut j = i;
    let mut text = String::new();
    if matches!(chars.get(j), Some('-' | '−')) {
        text.push('-');
        j += 1;
    }
    let digits_start = j;
    while chars
        .get(j)
        .is_some_and(|c| c.is_ascii_digit() || *c == '.')
    {
        text.push(chars[j]);
        j += 1;
    }
    if !chars[digits_start..j].iter().any(char::is_ascii_digit) {
        return None;
    }
    if matches!(chars.get(j), Some('e' | 'E')) {
        let mut k = j + 1;
        let mut exponent = String::from("e");
        if matches!(chars.get(k), Some('-' | '+')) {
            exponent.push(chars[k]);
            k += 1;
        }
        let start = k;
        while chars.get(k).is_some_and(char::is_ascii_digit) {
            exponent.push(chars[k]);
            k += 1;
        }
        if k > start {
            text.push_str(&exponent);
            j = k;
        }
    }
    text.parse::<f64>().ok().map(|v| (v, j))
}

/// "a, b)" at `i`: both numbers and the index after the parenthesis.
fn pair(chars: &[char], i: usize) -> Option<(f64, f64, usize)> {
    let (a, j) = number(chars, i)?;
    if chars.get(j) != Some(&',') {
        return None;
    }
    let mut j = j + 1;
    while chars.get(j) == Some(&' ') {
        j += 1;
    }
    let (b, k) = number(chars, j)?;
    (chars.get(k) == Some(&')')).then_some((a, b, k + 1))
}

/// " UNIT" at `i`, ended by anything but a letter, digit, "/", "·" or "²": the index after it.
fn unit(chars: &[char], i: usize, name: &str) -> Option<usize> {
    if chars.get(i) != Some(&' ') {
        return None;
    }
    let mut j = i + 1;
    for c in name.chars() {
        if chars.get(j) != Some(&c) {
            return None;
        }
        j += 1;
    }
    match chars.get(j) {
        Some(c) if c.is_alphanumeric() || matches!(c, '/' | '·' | '²' | '³') => None,
        _ => Some(j),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kick_core::{KickRequest, PlannerParams, plan};
    use nalgebra::Vector2;

    #[test]
    fn lengths_become_millimetres_and_angles_degrees() {
        let cases = [
            (
                "ball at (0.0257, -0.105) m overlaps the kick foot (clearance -0.09109 m): place it at least 0.05 m (one ball radius) in front",
                "ball at (25.7, −105) mm overlaps the kick foot (clearance −91.09 mm): place it at least 50 mm (one ball radius) in front",
            ),
            (
                "r1 is 0.1935 m from the kick hip, beyond the reach radius 0.1928 m; move",
                "r1 is 193.5 mm from the kick hip, beyond the reach radius 192.8 mm; move",
            ),
            (
                "invalid kick request: ball.x = 1e6 m: expected within ±1 m of the support foot",
                "invalid kick request: ball.x = 1e9 mm: expected within ±1000 mm of the support foot",
            ),
            (
                "direction = 15 rad: expected −π … π rad (−180° … 180°)",
                "direction = 859.4°: expected −π … π rad (−180° … 180°)",
            ),
            ("need ≥ 1e-4 m; change", "need ≥ 0.1 mm; change"),
        ];
        for (si, ui) in cases {
            assert_eq!(ui_units(si), ui);
        }
        // Speeds, accelerations, millimetres, names with digits and times stay as they are.
        for kept in [
            "at 0.8 m/s the ball contact (0.1 s)",
            "rolling 0.25 … 0.35 m/s²",
            "feet 18.4 mm apart",
            "r2 (before the ball) and RAnkleRoll at t = 2.20 s",
            "gyro 0.5 rad/s",
            "a 2 min run",
        ] {
            assert_eq!(ui_units(kept), kept);
        }
    }

    #[test]
    fn the_engines_refusals_read_in_millimetres() {
        let request = KickRequest {
            ball: Vector2::new(0.5, -0.1),
            ..KickRequest::default()
        };
        let e = plan(&request, &PlannerParams::default()).unwrap_err();
        let text = ui_units(&e.to_string());
        assert!(text.contains("(500, −100) mm"), "{text}");
        assert!(!text.contains(" m ") && !text.contains(" m;"), "{text}");
    }

    #[test]
    fn a_too_short_duration_proposes_the_shortest_accepted_t_on_a_10_ms_grid() {
        let request = KickRequest {
            duration: 0.15,
            ..KickRequest::default()
        };
        let design = Design {
            request,
            ..Design::default()
        };
        let e = EngineError::from(plan(&request, &PlannerParams::default()).unwrap_err());
        let Some(Fix::Duration(t)) = Fix::for_error(&e, &design) else {
            panic!("{e}");
        };
        let EngineError::Plan(PlanError::DurationTooShort { needed, .. }) = e else {
            panic!("{e}");
        };
        assert!(t > needed, "{t} {needed}");
        // The proposed T is accepted, 10 ms less is not.
        let fixed = Fix::Duration(t).apply(&design);
        assert!(plan(&fixed.request, &fixed.params).is_ok(), "{t}");
        let shorter = Fix::Duration(t - 0.01).apply(&design);
        assert!(plan(&shorter.request, &shorter.params).is_err(), "{t}");
    }

    #[test]
    fn leaning_forward_is_told_as_how_the_kick_is_balanced_not_as_a_change() {
        let m = adaptation_messages(&[Adaptation::LeanedForward {
            from: 0.0175,
            to: 0.025,
        }]);
        assert_eq!(m.len(), 1);
        assert_eq!(m[0].severity, Severity::Info);
        assert!(
            m[0].text.starts_with("Balance: leaned forward"),
            "{}",
            m[0].text
        );
        assert!(!m[0].text.contains("Adapted"), "{}", m[0].text);
    }

    #[test]
    fn messages_are_ordered_by_severity_keeping_their_order() {
        let mut list = vec![
            Message::new(Severity::Info, "a"),
            Message::new(Severity::Error, "b"),
            Message::new(Severity::Warning, "c"),
            Message::new(Severity::Error, "d"),
        ];
        sort(&mut list);
        let texts: Vec<&str> = list.iter().map(|m| m.text.as_str()).collect();
        assert_eq!(texts, ["b", "d", "c", "a"]);
    }
}
