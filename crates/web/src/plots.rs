//! Time plots of a simulated kick (egui_plot): ZMP x/y against the support polygon, the COM, the
//! kick-leg joint angles with their limits and clamps, and the kick-foot speed with the planned
//! and the simulated ball contact, each with a time cursor that is linked to the timeline
//! (dragging in a plot scrubs) and hover readouts in the plot's units.
//!
//! The legend is a strip below the plots, outside the data: one entry per series (both
//! controllers of an overlay share it, told apart by line style: solid for the chosen
//! controller, dashed for the other), each a toggle that hides or shows its series.

use std::collections::BTreeSet;

use crate::run::{RunSample, SimulatedKick};
use crate::view3d::palette;
use egui::Color32;
use egui_plot::{HLine, HoverPosition, Line, LineStyle, Plot, PlotPoints, PlotUi, Polygon, VLine};
use kick_core::robot::{JointId, RobotModel};
use nalgebra::Vector2;

/// Which plot the bottom panel shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum PlotKind {
    /// ZMP x and y with the support polygon band.
    #[default]
    Zmp,
    /// COM x, y, z.
    Com,
    /// Kick-leg joint angles.
    KickLegJoints,
    /// Kick-foot speed.
    FootSpeed,
}

impl PlotKind {
    /// All kinds, in UI order.
    pub const ALL: [Self; 4] = [Self::Zmp, Self::Com, Self::KickLegJoints, Self::FootSpeed];

    /// Selector label.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::Zmp => "ZMP",
            Self::Com => "COM",
            Self::KickLegJoints => "kick-leg joints",
            Self::FootSpeed => "foot speed",
        }
    }

    /// The heading shown above the plot.
    #[must_use]
    pub const fn heading(self) -> &'static str {
        match self {
            Self::Zmp => "ZMP x and y (mm) with the support polygon",
            Self::Com => "COM x, y and z (mm)",
            Self::KickLegJoints => "kick-leg joint angles (°)",
            Self::FootSpeed => "kick-foot speed (m/s)",
        }
    }
}

/// An optional ZMP series: legend name, accessor, colour, line width.
type OptionalSeries = (
    &'static str,
    fn(&RunSample) -> Option<Vector2<f64>>,
    Color32,
    f32,
);

/// What the plots need besides the series.
pub struct PlotInput<'a> {
    /// The series; the first is primary (solid), others are overlays (dashed).
    pub runs: &'a [SimulatedKick],
    /// Requested and planned foot speed, m/s, and the planned contact instant (run time), s.
    pub speeds: Option<(f64, f64, f64)>,
    /// The robot (joint limits for the joint plot), if it loaded.
    pub model: Option<&'a RobotModel>,
}

/// The line style of run `k`: solid for the primary run, dashed for an overlay.
fn style(k: usize) -> LineStyle {
    if k == 0 {
        LineStyle::Solid
    } else {
        LineStyle::Dashed { length: 7.0 }
    }
}

/// How a legend entry is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Key {
    /// A line of this width.
    Line(f32),
    /// A dotted line (limits, reference speeds).
    Dotted,
    /// A filled band.
    Band,
}

/// The legend of the plots shown, collected while they are drawn.
#[derive(Default)]
struct Legend {
    entries: Vec<(String, Color32, Key)>,
}

impl Legend {
    fn add(&mut self, name: &str, colour: Color32, key: Key) {
        if !self.entries.iter().any(|(n, ..)| n == name) {
            self.entries.push((name.to_owned(), colour, key));
        }
    }
}

/// Draws series through the legend: every series is entered in it, and the hidden ones are not
/// drawn.
struct Painter<'a> {
    legend: &'a mut Legend,
    hidden: &'a BTreeSet<String>,
    runs: &'a [SimulatedKick],
}

impl Painter<'_> {
    /// Whether the series `base` is shown (it is entered in the legend either way).
    fn shown(&mut self, base: &str, colour: Color32, key: Key) -> bool {
        self.legend.add(base, colour, key);
        !self.hidden.contains(base)
    }

    /// The hover name of `base` in run `k` (overlays name their controller).
    fn name(&self, k: usize, base: &str) -> String {
        if self.runs.len() > 1 {
            format!("{base} ({})", self.runs[k].source.label())
        } else {
            base.to_owned()
        }
    }

    #[allow(
        clippy::too_many_arguments,
        reason = "a line's name, run, points and look"
    )]
    fn line(
        &mut self,
        p: &mut PlotUi<'_>,
        base: &str,
        k: usize,
        points: PlotPoints<'static>,
        colour: Color32,
        width: f32,
    ) {
        if self.shown(base, colour, Key::Line(width)) {
            p.line(
                Line::new(self.name(k, base), points)
                    .color(colour)
                    .width(width)
                    .style(style(k)),
            );
        }
    }
}

fn series(run: &SimulatedKick, f: impl Fn(&RunSample) -> f64) -> PlotPoints<'static> {
    run.samples.iter().map(|s| [s.t, f(s)]).collect()
}

/// The pieces of a series between non-finite values (gaps, e.g. where the ZMP does not exist).
fn pieces(run: &SimulatedKick, f: impl Fn(&RunSample) -> f64) -> Vec<PlotPoints<'static>> {
    let mut out = Vec::new();
    let mut current: Vec<[f64; 2]> = Vec::new();
    for s in &run.samples {
        let v = f(s);
        if v.is_finite() {
            current.push([s.t, v]);
        } else if !current.is_empty() {
            out.push(PlotPoints::new(std::mem::take(&mut current)));
        }
    }
    if !current.is_empty() {
        out.push(PlotPoints::new(current));
    }
    out
}

/// Maximal time intervals of constant single/double support: (start, end, double).
fn support_intervals(run: &SimulatedKick) -> Vec<(f64, f64, bool)> {
    let mut out: Vec<(f64, f64, bool)> = Vec::new();
    for s in &run.samples {
        match out.last_mut() {
            Some(last) if last.2 == s.double_support => last.1 = s.t,
            Some(last) => {
                last.1 = s.t;
                out.push((s.t, s.t, s.double_support));
            }
            None => out.push((s.t, s.t, s.double_support)),
        }
    }
    out
}

/// The largest |ZMP| the ZMP plots draw, mm: a robot that falls (physics plant) sends the
/// estimate and the centre of pressure metres away, which would squash the rest of the plot;
/// beyond this the curves have a gap.
const ZMP_VIEW_MM: f64 = 400.0;

/// `v` (mm) if it is within the ZMP plots' view, otherwise NaN (a gap).
fn in_view(v: f64) -> f64 {
    if v.abs() <= ZMP_VIEW_MM { v } else { f64::NAN }
}

fn extent(polygon: &[Vector2<f64>], axis: usize) -> Option<(f64, f64)> {
    let values = polygon.iter().map(|p| p[axis]);
    let lo = values.clone().fold(f64::INFINITY, f64::min);
    let hi = values.fold(f64::NEG_INFINITY, f64::max);
    (lo.is_finite() && hi.is_finite()).then_some((lo, hi))
}

/// The height of the legend strip below the plots, points: two rows; more scroll.
const LEGEND_HEIGHT: f32 = 40.0;

/// The hover readout of a plot whose values are in `unit`: the series, the time and the value.
fn readout(unit: &'static str) -> impl Fn(&HoverPosition<'_>) -> Option<String> {
    move |pos| match pos {
        HoverPosition::NearDataPoint {
            plot_name,
            position,
            ..
        } if !plot_name.is_empty() => Some(format!(
            "{plot_name}\nt = {:.3} s\n{:.1} {unit}",
            position.x, position.y
        )),
        HoverPosition::NearDataPoint { position, .. } | HoverPosition::Elsewhere { position } => {
            Some(format!("t = {:.3} s\n{:.1} {unit}", position.x, position.y))
        }
    }
}

/// The foot-speed plot's explanation of the planned against the simulated contact speed: the
/// plan's speed at contact is that of the commanded trajectory; the simulated foot follows its
/// command through the servos' delay and lag, so it meets the ball at another instant (the
/// physics plant: where the ball really was touched) and at another speed, and its speed peaks
/// after the planned contact.
#[must_use]
pub fn foot_speed_note(input: &PlotInput<'_>) -> Option<String> {
    let (_, planned, planned_contact) = input.speeds?;
    let run = input.runs.first()?;
    if !run.source.is_simulation() {
        return Some(format!(
            "Kinematic preview: the foot follows the plan exactly; {planned:.2} m/s at the planned contact (t = {planned_contact:.3} s)."
        ));
    }
    let at_plan = run.sample_at(planned_contact)?.foot_speed;
    let peak = run
        .samples
        .iter()
        .filter(|s| s.t >= planned_contact - 0.1)
        .max_by(|a, b| a.foot_speed.total_cmp(&b.foot_speed))?;
    let simulated = run.physics.and_then(|p| p.ball).and_then(|b| {
        run.sample_at(b.contact_time)
            .map(|s| (b.contact_time, s.foot_speed))
    });
    let contact = simulated.map_or_else(
        || " The servo model has no ball, so only the planned contact is marked.".to_owned(),
        |(t, v)| {
            format!(
                " The simulated foot met the ball at t = {t:.3} s ({:+.0} ms) at {v:.2} m/s.",
                (t - planned_contact) * 1e3
            )
        },
    );
    Some(format!(
        "The plan's {planned:.2} m/s at contact is the commanded trajectory's; the simulated foot follows it through the servos' delay and lag: {at_plan:.2} m/s at the planned contact (t = {planned_contact:.3} s), peak {:.2} m/s at t = {:.3} s.{contact}",
        peak.foot_speed, peak.t
    ))
}

/// Maximal intervals of `t` where `at(sample)` holds: (start, end).
fn intervals(run: &SimulatedKick, at: impl Fn(&RunSample) -> bool) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut open = false;
    for s in &run.samples {
        match (at(s), open) {
            (true, true) => {
                if let Some(last) = out.last_mut() {
                    last.1 = s.t;
                }
            }
            (true, false) => out.push((s.t, s.t)),
            _ => {}
        }
        open = at(s);
    }
    out
}

/// A vertical band over [t0, t1] × [lo, hi].
fn band(name: &str, t0: f64, t1: f64, lo: f64, hi: f64, colour: Color32) -> Polygon<'static> {
    // A band of one sample still shows, a cycle wide.
    let t1 = t1.max(t0 + 0.006);
    Polygon::new(
        name.to_owned(),
        PlotPoints::new(vec![[t0, lo], [t1, lo], [t1, hi], [t0, hi]]),
    )
    .fill_color(colour.gamma_multiply(0.18))
    .stroke(egui::Stroke::NONE)
}

/// Shows the plots of `kind` and their legend below them; `hidden` holds the legend entries
/// the user switched off (clicking an entry toggles it). Returns the time the user scrubbed
/// to, if any.
pub fn plots_ui(
    ui: &mut egui::Ui,
    kind: PlotKind,
    input: &PlotInput<'_>,
    time: f64,
    hidden: &mut BTreeSet<String>,
) -> Option<f64> {
    let Some(primary) = input.runs.first() else {
        ui.label("no series: the kick request is infeasible");
        // Keep the panel's size, so that the views above do not move.
        ui.allocate_space(ui.available_size());
        return None;
    };
    let duration = primary.duration();
    let mut scrubbed = None;
    // Room for the legend below: a fixed height, so that the panel does not change size when
    // the series (and so the legend) change, e.g. in the middle of a drag.
    let height = (ui.available_height() - LEGEND_HEIGHT - 6.0).max(80.0);
    let plot = |id: &'static str, unit: &'static str| {
        Plot::new(id)
            .height(height)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .include_x(0.0)
            .include_x(duration)
            .x_axis_label("t (s)")
            .label_formatter(readout(unit))
    };
    let cursor = |t: f64| {
        VLine::new("time", t)
            .color(Color32::from_gray(128))
            .width(1.0)
    };
    let mut scrub = |response: &egui_plot::PlotResponse<()>| {
        if (response.response.dragged() || response.response.clicked())
            && let Some(pos) = response.response.interact_pointer_pos()
        {
            scrubbed = Some(
                response
                    .transform
                    .value_from_position(pos)
                    .x
                    .clamp(0.0, duration),
            );
        }
    };
    let mut legend = Legend::default();
    let hidden_now = hidden.clone();
    let mut painter = Painter {
        legend: &mut legend,
        hidden: &hidden_now,
        runs: input.runs,
    };
    match kind {
        PlotKind::Zmp => {
            ui.columns(2, |cols| {
                for (axis, col) in cols.iter_mut().enumerate() {
                    let id = if axis == 0 { "zmp_x" } else { "zmp_y" };
                    let response = plot(id, "mm")
                        .y_axis_label(if axis == 0 {
                            "ZMP x (mm)"
                        } else {
                            "ZMP y (mm)"
                        })
                        .show(col, |p| zmp_series(p, &mut painter, primary, axis));
                    scrub(&response);
                }
            });
        }
        PlotKind::Com => {
            let colours = [palette::UNREACHABLE, palette::SUPPORT, palette::COM];
            ui.columns(2, |cols| {
                // x and y swing by tens of millimetres around the support foot, z by a few
                // around 260 mm: z has its own axis.
                for (col_index, col) in cols.iter_mut().enumerate() {
                    let (id, axes, label): (_, &[usize], _) = if col_index == 0 {
                        ("com_xy", &[0, 1], "COM x, y (mm)")
                    } else {
                        ("com_z", &[2], "COM z (mm)")
                    };
                    let response = plot(id, "mm").y_axis_label(label).show(col, |p| {
                        for (k, run) in input.runs.iter().enumerate() {
                            for &axis in axes {
                                let base = ["COM x", "COM y", "COM z"][axis];
                                painter.line(
                                    p,
                                    base,
                                    k,
                                    series(run, |s| s.com[axis] * 1e3),
                                    colours[axis],
                                    1.5,
                                );
                            }
                        }
                        p.vline(cursor(time));
                    });
                    scrub(&response);
                }
            });
        }
        PlotKind::KickLegJoints => {
            let response = plot("joints", "°").y_axis_label("°").show(ui, |p| {
                joint_series(p, &mut painter, input);
                p.vline(cursor(time));
            });
            scrub(&response);
        }
        PlotKind::FootSpeed => {
            let response = plot("speed", "m/s").y_axis_label("m/s").show(ui, |p| {
                speed_series(p, &mut painter, input);
                p.vline(cursor(time));
            });
            scrub(&response);
        }
    }
    legend_ui(ui, &legend, input.runs, hidden);
    scrubbed
}

/// The ZMP plot of `axis` (0: x, 1: y): the support polygon's extent per interval of single or
/// double support, then per run (bottom to top) the noisy estimate, the reference, the
/// cart-table ZMP and the true ZMP, or the measured centre of pressure on the physics plant.
fn zmp_series(p: &mut PlotUi<'_>, painter: &mut Painter<'_>, primary: &SimulatedKick, axis: usize) {
    if painter.shown("support polygon", palette::SUPPORT, Key::Band) {
        for (t0, t1, double) in support_intervals(primary) {
            let polygon = if double {
                &primary.double_support_polygon
            } else {
                &primary.single_support_polygon
            };
            if let Some((lo, hi)) = extent(polygon, axis) {
                let (lo, hi) = (lo * 1e3, hi * 1e3);
                let band = vec![[t0, lo], [t1, lo], [t1, hi], [t0, hi]];
                p.polygon(
                    Polygon::new("support polygon", PlotPoints::new(band))
                        .fill_color(palette::SUPPORT.gamma_multiply(0.25))
                        .stroke(egui::Stroke::new(1.0, palette::SUPPORT)),
                );
            }
        }
    }
    for (k, run) in painter.runs.iter().enumerate() {
        let optional: [OptionalSeries; 2] = [
            (
                "ZMP estimate",
                |s| s.zmp_est,
                Color32::from_rgb(150, 80, 200).gamma_multiply(0.6),
                1.0,
            ),
            ("ZMP reference", |s| s.zmp_ref, Color32::from_gray(170), 1.5),
        ];
        for (label, get, colour, width) in optional {
            for piece in pieces(run, |s| get(s).map_or(f64::NAN, |z| in_view(z[axis] * 1e3))) {
                painter.line(p, label, k, piece, colour, width);
            }
        }
        // The ZMP by inverse dynamics of the true joint motion and its cart-table model
        // assume a support sole welded to the floor: on the physics plant, where the sole
        // may roll, slip or lift, the measured centre of pressure takes their place.
        if run.physics.is_none() {
            let cart_table = series(run, |s| s.zmp_cart_table[axis] * 1e3);
            painter.line(
                p,
                "cart-table ZMP",
                k,
                cart_table,
                palette::ZMP_CART_TABLE,
                1.0,
            );
            let zmp_name = if run.source.is_simulation() {
                "ZMP (inverse dynamics)"
            } else {
                "ZMP (static: COM projection)"
            };
            for piece in pieces(run, |s| s.zmp[axis] * 1e3) {
                painter.line(p, zmp_name, k, piece, palette::ZMP, 2.0);
            }
        }
        let cop = |s: &RunSample| {
            s.world
                .and_then(|w| w.cop)
                .map_or(f64::NAN, |c| in_view(c[axis] * 1e3))
        };
        for piece in pieces(run, cop) {
            painter.line(p, "CoP (measured, physics)", k, piece, palette::COP, 2.0);
        }
    }
}

/// The colour of kick-leg joint `i` (of six).
fn joint_colour(i: usize) -> Color32 {
    #[allow(clippy::cast_precision_loss, reason = "i < 6")]
    let hue = i as f32 / 6.0;
    egui::ecolor::Hsva::new(hue, 0.75, 0.8, 1.0).into()
}

/// The kick-leg joint angles per run, each joint's limits (dotted, in its colour, where the
/// joint comes within 20° of them), the intervals where the engine held a joint at its limit
/// (a band in the joint's colour) and where the leg IK clamped the kick foot (grey band).
fn joint_series(p: &mut PlotUi<'_>, painter: &mut Painter<'_>, input: &PlotInput<'_>) {
    let Some(primary) = input.runs.first() else {
        return;
    };
    let leg = JointId::leg(primary.support.other());
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in &primary.samples {
        for j in &leg {
            let v = s.q[*j].to_degrees();
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return;
    }
    let (band_lo, band_hi) = (lo - 5.0, hi + 5.0);
    if painter.shown("IK clamped", Color32::from_gray(140), Key::Band) {
        for (t0, t1) in intervals(primary, |s| s.ik_clamped) {
            p.polygon(band(
                "IK clamped",
                t0,
                t1,
                band_lo,
                band_hi,
                Color32::from_gray(140),
            ));
        }
    }
    for (i, joint) in leg.iter().enumerate() {
        let colour = joint_colour(i);
        for (k, run) in input.runs.iter().enumerate() {
            painter.line(
                p,
                joint.name(),
                k,
                series(run, |s| s.q[*joint].to_degrees()),
                colour,
                1.5,
            );
        }
        if painter.hidden.contains(joint.name()) {
            continue;
        }
        if let Some(model) = input.model {
            let limits = model.joint(*joint);
            for limit in [limits.lower, limits.upper].map(f64::to_degrees) {
                if limit > lo - 20.0
                    && limit < hi + 20.0
                    && painter.shown("limits", Color32::from_gray(150), Key::Dotted)
                {
                    p.hline(
                        HLine::new(format!("{} limit", joint.name()), limit)
                            .color(colour)
                            .style(LineStyle::Dotted { spacing: 4.0 }),
                    );
                }
            }
        }
        for held in primary.joints_at_limit.iter().filter(|h| h.joint == *joint) {
            let name = "held at a limit";
            if painter.shown(name, palette::UNREACHABLE, Key::Band) {
                p.polygon(band(name, held.first, held.last, band_lo, band_hi, colour));
            }
        }
    }
}

/// The kick-foot speed per run, the requested and planned speed, the planned contact and (on
/// the physics plant) the simulated one.
fn speed_series(p: &mut PlotUi<'_>, painter: &mut Painter<'_>, input: &PlotInput<'_>) {
    for (k, run) in input.runs.iter().enumerate() {
        painter.line(
            p,
            "kick-foot speed",
            k,
            series(run, |s| s.foot_speed),
            palette::KICK,
            1.5,
        );
    }
    if let Some((requested, planned, contact)) = input.speeds {
        if painter.shown("requested speed", Color32::from_gray(130), Key::Dotted) {
            p.hline(
                HLine::new("requested speed", requested)
                    .color(Color32::from_gray(130))
                    .style(LineStyle::dashed_loose()),
            );
        }
        if (planned - requested).abs() > 1e-9
            && painter.shown("planned speed", palette::UNREACHABLE, Key::Dotted)
        {
            p.hline(
                HLine::new("planned speed", planned)
                    .color(palette::UNREACHABLE)
                    .style(LineStyle::dashed_loose()),
            );
        }
        if painter.shown("contact (plan)", palette::TRAJECTORY, Key::Line(1.5)) {
            p.vline(VLine::new("contact (plan)", contact).color(palette::TRAJECTORY));
        }
    }
    for (k, run) in input.runs.iter().enumerate() {
        if let Some(ball) = run.physics.and_then(|ph| ph.ball)
            && painter.shown("contact (simulated)", palette::CONTACT, Key::Line(1.5))
        {
            p.vline(
                VLine::new(painter.name(k, "contact (simulated)"), ball.contact_time)
                    .color(palette::CONTACT)
                    .style(style(k)),
            );
        }
    }
}

/// The legend strip: a key and a name per entry (a toggle: hidden entries are drawn weak), and,
/// in an overlay, which line style is which controller.
fn legend_ui(
    ui: &mut egui::Ui,
    legend: &Legend,
    runs: &[SimulatedKick],
    hidden: &mut BTreeSet<String>,
) {
    egui::ScrollArea::vertical()
        .id_salt("plot legend")
        .max_height(LEGEND_HEIGHT)
        .min_scrolled_height(LEGEND_HEIGHT)
        .show(ui, |ui| legend_entries_ui(ui, legend, runs, hidden));
}

fn legend_entries_ui(
    ui: &mut egui::Ui,
    legend: &Legend,
    runs: &[SimulatedKick],
    hidden: &mut BTreeSet<String>,
) {
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 10.0;
        if runs.len() > 1 {
            for (k, run) in runs.iter().enumerate() {
                let colour = ui.visuals().text_color();
                key_ui(ui, colour, Key::Line(1.5), k);
                ui.label(run.source.label());
            }
            ui.separator();
        }
        for (name, colour, key) in &legend.entries {
            let shown = !hidden.contains(name);
            let colour = if shown {
                *colour
            } else {
                colour.gamma_multiply(0.3)
            };
            key_ui(ui, colour, *key, 0);
            let text = if shown {
                egui::RichText::new(name.as_str())
            } else {
                egui::RichText::new(name.as_str()).weak().strikethrough()
            };
            let response = ui
                .add(egui::Label::new(text).sense(egui::Sense::click()))
                .on_hover_text(if shown {
                    "click to hide"
                } else {
                    "click to show"
                });
            if response.clicked() {
                if shown {
                    hidden.insert(name.clone());
                } else {
                    hidden.remove(name);
                }
            }
        }
    });
}

/// A legend key: a short line (dashed for an overlay run `k` > 0), a dotted line or a swatch.
fn key_ui(ui: &mut egui::Ui, colour: Color32, key: Key, k: usize) {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(22.0, 12.0), egui::Sense::hover());
    let painter = ui.painter();
    let y = rect.center().y;
    match key {
        Key::Line(width) if k == 0 => {
            painter.line_segment(
                [egui::pos2(rect.left(), y), egui::pos2(rect.right(), y)],
                egui::Stroke::new(width.max(1.5), colour),
            );
        }
        Key::Line(_) | Key::Dotted => {
            let dash = if matches!(key, Key::Dotted) { 2.0 } else { 5.0 };
            let mut x = rect.left();
            while x < rect.right() {
                let end = (x + dash).min(rect.right());
                painter.line_segment(
                    [egui::pos2(x, y), egui::pos2(end, y)],
                    egui::Stroke::new(1.5, colour),
                );
                x += 2.0 * dash;
            }
        }
        Key::Band => {
            painter.rect_filled(
                rect.shrink2(egui::vec2(2.0, 1.0)),
                2.0,
                colour.gamma_multiply(0.5),
            );
        }
    }
}
