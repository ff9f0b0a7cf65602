//! Time plots of a simulated kick (egui_plot): ZMP x/y against the support polygon, the COM, the
//! kick-leg joint angles and the kick-foot speed, each with a time cursor that is linked to the
//! timeline (dragging in a plot scrubs).

use crate::run::{RunSample, SimulatedKick};
use crate::view3d::palette;
use egui::Color32;
use egui_plot::{Legend, Line, LineStyle, Plot, PlotPoints, Polygon, VLine};
use kick_core::robot::JointId;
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
            Self::Com => "COM x, y, z (mm)",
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
    /// The series; the first is primary, others are overlays (dashed).
    pub runs: &'a [SimulatedKick],
    /// Requested and planned foot speed, m/s, and the contact instant (run time), s.
    pub speeds: Option<(f64, f64, f64)>,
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

/// Shows the plots of `kind`; returns the time the user scrubbed to, if any.
pub fn plots_ui(
    ui: &mut egui::Ui,
    kind: PlotKind,
    input: &PlotInput<'_>,
    time: f64,
) -> Option<f64> {
    let Some(primary) = input.runs.first() else {
        ui.label("no series: the kick request is infeasible");
        // Keep the panel's size, so that the views above do not move.
        ui.allocate_space(ui.available_size());
        return None;
    };
    let duration = primary.duration();
    let mut scrubbed = None;
    let height = ui.available_height().max(80.0);
    let plot = |id: &'static str| {
        Plot::new(id)
            .height(height)
            .legend(Legend::default())
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .include_x(0.0)
            .include_x(duration)
            .x_axis_label("t (s)")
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
    let style = |k: usize| {
        if k == 0 {
            LineStyle::Solid
        } else {
            LineStyle::dashed_dense()
        }
    };
    let name = |k: usize, base: &str| {
        if k == 0 {
            base.to_owned()
        } else {
            format!("{base} ({})", input.runs[k].label())
        }
    };
    match kind {
        PlotKind::Zmp => {
            ui.columns(2, |cols| {
                for (axis, col) in cols.iter_mut().enumerate() {
                    let id = if axis == 0 { "zmp_x" } else { "zmp_y" };
                    let response = plot(id)
                        .y_axis_label(if axis == 0 {
                            "ZMP x (mm)"
                        } else {
                            "ZMP y (mm)"
                        })
                        .show(col, |p| {
                            // The support polygon's extent along the axis, per interval of
                            // single or double support.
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
                            for (k, run) in input.runs.iter().enumerate() {
                                // Drawn bottom to top: the noisy estimate, the reference, the
                                // cart-table ZMP, the true ZMP.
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
                                    for piece in pieces(run, |s| {
                                        get(s).map_or(f64::NAN, |z| in_view(z[axis] * 1e3))
                                    }) {
                                        p.line(
                                            Line::new(name(k, label), piece)
                                                .color(colour)
                                                .width(width)
                                                .style(style(k)),
                                        );
                                    }
                                }
                                // The ZMP by inverse dynamics of the true joint motion and its
                                // cart-table model assume a support sole welded to the floor: on
                                // the physics plant, where the sole may roll, slip or lift, the
                                // measured centre of pressure takes their place.
                                if run.physics.is_none() {
                                    p.line(
                                        Line::new(
                                            name(k, "cart-table ZMP"),
                                            series(run, |s| s.zmp_cart_table[axis] * 1e3),
                                        )
                                        .color(palette::ZMP_CART_TABLE)
                                        .style(style(k)),
                                    );
                                    let zmp_name = if run.source.is_simulation() {
                                        "ZMP (inverse dynamics)"
                                    } else {
                                        "ZMP (static: COM projection)"
                                    };
                                    for piece in pieces(run, |s| s.zmp[axis] * 1e3) {
                                        p.line(
                                            Line::new(name(k, zmp_name), piece)
                                                .color(palette::ZMP)
                                                .width(2.0)
                                                .style(style(k)),
                                        );
                                    }
                                }
                                // The physics plant's measured centre of pressure.
                                let cop = |s: &RunSample| {
                                    s.world
                                        .and_then(|w| w.cop)
                                        .map_or(f64::NAN, |c| in_view(c[axis] * 1e3))
                                };
                                for piece in pieces(run, cop) {
                                    p.line(
                                        Line::new(name(k, "CoP (measured, physics)"), piece)
                                            .color(palette::COP)
                                            .width(2.0)
                                            .style(style(k)),
                                    );
                                }
                            }
                            p.vline(cursor(time));
                        });
                    scrub(&response);
                }
            });
        }
        PlotKind::Com => {
            let response = plot("com").y_axis_label("mm").show(ui, |p| {
                let colours = [palette::UNREACHABLE, palette::SUPPORT, palette::COM];
                for (k, run) in input.runs.iter().enumerate() {
                    for (axis, label) in ["COM x", "COM y", "COM z"].iter().enumerate() {
                        p.line(
                            Line::new(name(k, label), series(run, |s| s.com[axis] * 1e3))
                                .color(colours[axis])
                                .style(style(k)),
                        );
                    }
                }
                p.vline(cursor(time));
            });
            scrub(&response);
        }
        PlotKind::KickLegJoints => {
            let leg = JointId::leg(primary.support.other());
            let response = plot("joints").y_axis_label("°").show(ui, |p| {
                for (k, run) in input.runs.iter().enumerate() {
                    for (i, joint) in leg.iter().enumerate() {
                        let hue = i as f32 / 6.0;
                        p.line(
                            Line::new(
                                name(k, joint.name()),
                                series(run, |s| s.q[*joint].to_degrees()),
                            )
                            .color(egui::ecolor::Hsva::new(hue, 0.75, 0.8, 1.0))
                            .style(style(k)),
                        );
                    }
                }
                p.vline(cursor(time));
            });
            scrub(&response);
        }
        PlotKind::FootSpeed => {
            let response = plot("speed").y_axis_label("m/s").show(ui, |p| {
                for (k, run) in input.runs.iter().enumerate() {
                    p.line(
                        Line::new(name(k, "kick-foot speed"), series(run, |s| s.foot_speed))
                            .color(palette::KICK)
                            .style(style(k)),
                    );
                }
                if let Some((requested, planned, contact)) = input.speeds {
                    p.hline(
                        egui_plot::HLine::new("requested speed", requested)
                            .color(Color32::from_gray(120))
                            .style(LineStyle::dashed_loose()),
                    );
                    if (planned - requested).abs() > 1e-9 {
                        p.hline(
                            egui_plot::HLine::new("planned speed", planned)
                                .color(palette::UNREACHABLE)
                                .style(LineStyle::dashed_loose()),
                        );
                    }
                    p.vline(VLine::new("ball contact", contact).color(palette::TRAJECTORY));
                }
                p.vline(cursor(time));
            });
            scrub(&response);
        }
    }
    scrubbed
}
