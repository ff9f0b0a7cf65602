//! SVG plots of a kick study: the paper's Fig. 5 (the launch angle of every kick, left-foot kicks
//! as crosses on the left of each panel, right-foot kicks as circles on the right, the means as
//! solid lines and one standard deviation as dashed lines, the paper's numbers beside in orange),
//! the distance histogram, and the sensitivity bars.

use crate::study::{CellReport, StudyReport, mirror};
use kick_core::Foot;
use kick_physics::study::KickOutcome;
use std::fmt::Write as _;

/// Blue for the simulation, orange for the paper (colour-blind safe pair), grey for guides.
const SIM: &str = "#1f5fa8";
const PAPER: &str = "#d95f02";
const GUIDE: &str = "#888888";

/// A panel: pixel box and data range of its y axis.
struct Panel {
    x0: f64,
    y0: f64,
    w: f64,
    h: f64,
    lo: f64,
    hi: f64,
}

impl Panel {
    fn py(&self, v: f64) -> f64 {
        self.y0 + self.h * (self.hi - v) / (self.hi - self.lo)
    }
}

/// "Nice" tick spacing for about five ticks over `range`.
fn tick_step(range: f64) -> f64 {
    crate::plot::tick_step(range, 5.0)
}

/// The y axis with ticks and grid lines.
fn y_axis(s: &mut String, p: &Panel, unit: &str) {
    let step = tick_step(p.hi - p.lo);
    let mut v = (p.lo / step).ceil() * step;
    while v <= p.hi + 1e-9 {
        let y = p.py(v);
        let _ = writeln!(
            s,
            r##"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#e4e4e4"/><text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">{}{unit}</text>"##,
            p.x0,
            p.x0 + p.w,
            p.x0 - 4.0,
            y + 4.0,
            fmt_tick(v)
        );
        v += step;
    }
    let _ = writeln!(
        s,
        r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#444"/>"##,
        p.x0, p.y0, p.w, p.h
    );
}

/// A tick label: an integer where the value is one, else one decimal; never "-0".
fn fmt_tick(v: f64) -> String {
    // −0.0 (from the ceiling of a small negative axis start) and rounding noise print as 0.
    let v = if v.abs() < 1e-9 { 0.0 } else { v };
    if (v - v.round()).abs() < 1e-9 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    }
}

/// A horizontal line over [x1, x2] at value `v`, dashed or not.
fn hline(s: &mut String, p: &Panel, x1: f64, x2: f64, v: f64, colour: &str, dashed: bool) {
    let y = p.py(v);
    let dash = if dashed {
        r#" stroke-dasharray="5,4""#
    } else {
        ""
    };
    let _ = writeln!(
        s,
        r#"<line x1="{x1:.1}" y1="{y:.1}" x2="{x2:.1}" y2="{y:.1}" stroke="{colour}" stroke-width="1.5"{dash}/>"#
    );
}

/// The launch directions of the kicks in cells `cells` (indices into the report), left-foot
/// angles mirrored.
fn directions(report: &StudyReport, outcomes: &[KickOutcome], cells: &[usize]) -> Vec<f64> {
    outcomes
        .iter()
        .filter(|k| cells.contains(&k.cell))
        .filter_map(|k| {
            let m = mirror(report.cells[k.cell].foot);
            k.launch().map(|b| b.launch_direction * m)
        })
        .collect()
}

/// The paper's Fig. 5 for every demanded direction of the study (one panel per direction, T and
/// v), with the paper's mean and standard deviation beside each foot's kicks.
#[must_use]
pub fn fig5(report: &StudyReport, outcomes: &[KickOutcome]) -> String {
    // Panels: the distinct (direction, T, v) of the cells, in order.
    let mut groups: Vec<((f64, f64, f64), Vec<usize>)> = Vec::new();
    for (i, c) in report.cells.iter().enumerate() {
        let key = (c.direction * mirror(c.foot) + 0.0, c.duration, c.speed);
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, v)) => v.push(i),
            None => groups.push((key, vec![i])),
        }
    }
    let (pw, ph, gap, left, top) = (230.0, 300.0, 60.0, 60.0, 50.0);
    let n = groups.len().max(1) as f64;
    let width = left + n * pw + (n - 1.0) * gap + 30.0;
    let height = top + ph + 95.0;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" font-family="sans-serif" viewBox="0 0 {width:.0} {height:.0}"><rect width="100%" height="100%" fill="white"/>"#
    );
    let _ = writeln!(
        s,
        r#"<text x="{left}" y="22" font-size="15">Launch angle of every kick (physics plant, {} kicks per cell, seed {}): the paper's Fig. 5 in simulation</text>"#,
        report.kicks_per_cell, report.seed
    );
    for (g, ((direction, duration, speed), cells)) in groups.iter().enumerate() {
        let x0 = left + g as f64 * (pw + gap);
        let all = directions(report, outcomes, cells);
        let mut lo = direction - 20.0;
        let mut hi = direction + 20.0;
        for v in &all {
            lo = lo.min(*v - 3.0);
            hi = hi.max(*v + 3.0);
        }
        for &c in cells {
            if let Some(p) = report.cells[c].paper
                && let Some(mean) = p.direction_mean
            {
                let mean = mean * mirror(report.cells[c].foot);
                let sd = p.direction_std.unwrap_or(0.0);
                lo = lo.min(mean - sd - 3.0);
                hi = hi.max(mean + sd + 3.0);
            }
        }
        let step = tick_step(hi - lo);
        let panel = Panel {
            x0,
            y0: top,
            w: pw,
            h: ph,
            lo: (lo / step).floor() * step,
            hi: (hi / step).ceil() * step,
        };
        y_axis(&mut s, &panel, "°");
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" font-size="13" text-anchor="middle">demanded {direction:.0}°, T {duration} s, v {speed} m/s</text>"#,
            x0 + pw / 2.0,
            top - 8.0
        );
        hline(&mut s, &panel, x0, x0 + pw, *direction, GUIDE, true);
        for &c in cells {
            let cell: &CellReport = &report.cells[c];
            let left_half = cell.foot == Foot::Left;
            let (hx0, hx1) = if left_half {
                (x0 + 6.0, x0 + pw / 2.0 - 6.0)
            } else {
                (x0 + pw / 2.0 + 6.0, x0 + pw - 6.0)
            };
            let points = directions(report, outcomes, &[c]);
            let m = mirror(cell.foot);
            let span = hx1 - hx0 - 24.0;
            for (k, v) in points.iter().enumerate() {
                let x = hx0 + span * (k as f64 + 0.5) / points.len().max(1) as f64;
                let y = panel.py(*v);
                if left_half {
                    let _ = writeln!(
                        s,
                        r#"<path d="M{:.1},{:.1}L{:.1},{:.1}M{:.1},{:.1}L{:.1},{:.1}" stroke="{SIM}" stroke-width="1.2"/>"#,
                        x - 3.0,
                        y - 3.0,
                        x + 3.0,
                        y + 3.0,
                        x - 3.0,
                        y + 3.0,
                        x + 3.0,
                        y - 3.0
                    );
                } else {
                    let _ = writeln!(
                        s,
                        r#"<circle cx="{x:.1}" cy="{y:.1}" r="3" fill="none" stroke="{SIM}" stroke-width="1.2"/>"#
                    );
                }
            }
            if let Some(mean) = cell.stats.direction_mean {
                let mean = mean * m;
                hline(&mut s, &panel, hx0, hx0 + span, mean, SIM, false);
                if let Some(sd) = cell.stats.direction_std {
                    hline(&mut s, &panel, hx0, hx0 + span, mean + sd, SIM, true);
                    hline(&mut s, &panel, hx0, hx0 + span, mean - sd, SIM, true);
                }
            }
            // The paper's mean and σ beside, in the last 24 px of the half.
            if let Some(p) = cell.paper
                && let Some(mean) = p.direction_mean
            {
                let (px0, mean) = (hx1 - 20.0, mean * m);
                hline(&mut s, &panel, px0, hx1, mean, PAPER, false);
                if let Some(sd) = p.direction_std {
                    hline(&mut s, &panel, px0, hx1, mean + sd, PAPER, true);
                    hline(&mut s, &panel, px0, hx1, mean - sd, PAPER, true);
                }
            }
            if let Some(reason) = &cell.placement_refused {
                let _ = writeln!(
                    s,
                    r#"<text x="{:.1}" y="{:.1}" font-size="10" fill="{PAPER}" text-anchor="middle">{} refused</text><title>{}</title>"#,
                    f64::midpoint(hx0, hx1),
                    top + ph / 2.0,
                    cell.foot.name(),
                    xml(reason)
                );
            }
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="middle">{} ({})</text>"#,
                f64::midpoint(hx0, hx1),
                top + ph + 16.0,
                cell.foot.name(),
                cell.stats.n
            );
        }
    }
    let ly = top + ph + 42.0;
    let _ = writeln!(
        s,
        r#"<g font-size="12"><path d="M{l0:.1},{a:.1}L{l1:.1},{b:.1}M{l0:.1},{b:.1}L{l1:.1},{a:.1}" stroke="{SIM}"/><text x="{:.1}" y="{:.1}">left-foot kick</text><circle cx="{:.1}" cy="{ly:.1}" r="3" fill="none" stroke="{SIM}"/><text x="{:.1}" y="{:.1}">right-foot kick</text><line x1="{:.1}" y1="{ly:.1}" x2="{:.1}" y2="{ly:.1}" stroke="{SIM}" stroke-width="1.5"/><text x="{:.1}" y="{:.1}">simulated mean, dashed ± 1 σ</text><line x1="{:.1}" y1="{ly:.1}" x2="{:.1}" y2="{ly:.1}" stroke="{PAPER}" stroke-width="1.5"/><text x="{:.1}" y="{:.1}">paper (real NAO): mean, dashed ± 1 σ</text><line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{GUIDE}" stroke-dasharray="5,4"/><text x="{:.1}" y="{:.1}">demanded direction</text></g>"#,
        left + 10.0,
        ly + 4.0,
        left + 120.0,
        left + 128.0,
        ly + 4.0,
        left + 250.0,
        left + 270.0,
        left + 276.0,
        ly + 4.0,
        left + 490.0,
        left + 510.0,
        left + 516.0,
        ly + 4.0,
        left,
        ly + 22.0,
        left + 20.0,
        ly + 22.0,
        left + 26.0,
        ly + 26.0,
        l0 = left,
        l1 = left + 6.0,
        a = ly - 3.0,
        b = ly + 3.0,
    );
    let _ = writeln!(
        s,
        r#"<text x="{left}" y="{:.1}" font-size="11" fill="{GUIDE}">In brackets: kicks that launched the ball. Angles in the support-foot frame (0° straight ahead, positive to the left); left-foot kicks are the mirror image of the right foot's, their angles mirrored here (positive = inwards), as in the paper.</text>"#,
        ly + 48.0
    );
    s.push_str("</svg>\n");
    s
}

/// Escapes text for XML.
fn xml(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The distance histogram: one row of bars per straight-kick group (T, v), both feet stacked,
/// with the simulated and the paper's mean ± σ marked.
#[must_use]
pub fn distance_histogram(report: &StudyReport, outcomes: &[KickOutcome]) -> String {
    let mut groups: Vec<((f64, f64), Vec<usize>)> = Vec::new();
    for (i, c) in report.cells.iter().enumerate() {
        if c.direction.abs() > 1e-9 && report.cells.iter().any(|o| o.direction.abs() <= 1e-9) {
            continue;
        }
        let key = (c.duration, c.speed);
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, v)) => v.push(i),
            None => groups.push((key, vec![i])),
        }
    }
    let (pw, ph, left, top, gap) = (640.0, 170.0, 60.0, 50.0, 70.0);
    let height = top + groups.len() as f64 * (ph + gap) + 20.0;
    let width = left + pw + 40.0;
    let bin = 0.25;
    let max_d = outcomes
        .iter()
        .filter_map(|k| k.launch().map(|b| b.distance))
        .chain(std::iter::once(6.0))
        .fold(0.0_f64, f64::max);
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let bins = ((max_d / bin).ceil() as usize).max(1);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" font-family="sans-serif" viewBox="0 0 {width:.0} {height:.0}"><rect width="100%" height="100%" fill="white"/><text x="{left}" y="22" font-size="15">Distance from the ball's start to its rest (physics plant, {} kicks per cell, seed {})</text>"#,
        report.kicks_per_cell, report.seed
    );
    for (g, ((duration, speed), cells)) in groups.iter().enumerate() {
        let y0 = top + g as f64 * (ph + gap);
        let mut counts = vec![[0usize; 2]; bins];
        for k in outcomes.iter().filter(|k| cells.contains(&k.cell)) {
            if let Some(b) = k.launch() {
                #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
                let i = ((b.distance / bin) as usize).min(bins - 1);
                let foot = usize::from(report.cells[k.cell].foot == Foot::Right);
                counts[i][foot] += 1;
            }
        }
        let top_count = counts.iter().map(|c| c[0] + c[1]).max().unwrap_or(1).max(1) as f64;
        let panel = Panel {
            x0: left,
            y0,
            w: pw,
            h: ph,
            lo: 0.0,
            hi: (top_count * 1.35 / tick_step(top_count).max(1.0)).ceil()
                * tick_step(top_count).max(1.0),
        };
        y_axis(&mut s, &panel, "");
        let px = |d: f64| left + pw * d / (bins as f64 * bin);
        for (i, c) in counts.iter().enumerate() {
            let x = px(i as f64 * bin);
            let w = px(bin) - left - 1.0;
            let (l, r) = (c[0] as f64, c[1] as f64);
            let _ = writeln!(
                s,
                r##"<rect x="{x:.1}" y="{:.1}" width="{w:.1}" height="{:.1}" fill="{SIM}"/><rect x="{x:.1}" y="{:.1}" width="{w:.1}" height="{:.1}" fill="#8fb3dd"/>"##,
                panel.py(l),
                panel.py(0.0) - panel.py(l),
                panel.py(l + r),
                panel.py(l) - panel.py(l + r),
            );
        }
        let mut d = 0.0;
        while d <= bins as f64 * bin + 1e-9 {
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="middle">{d:.0} m</text>"#,
                px(d),
                y0 + ph + 14.0
            );
            d += 1.0;
        }
        let _ = writeln!(
            s,
            r#"<text x="{left}" y="{:.1}" font-size="13">{} T {duration} s, v {speed} m/s: kicks per {:.0} cm (dark: left foot, light: right foot)</text>"#,
            y0 - 8.0,
            if cells
                .iter()
                .all(|c| report.cells[*c].direction.abs() <= 1e-9)
            {
                "straight,"
            } else {
                ""
            },
            bin * 100.0
        );
        let marks = |s: &mut String,
                     m: f64,
                     sd: Option<f64>,
                     colour: &str,
                     label: &str,
                     row: f64| {
            let y = y0 + 12.0 + row * 14.0;
            let _ = writeln!(
                s,
                r#"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="{colour}" stroke-width="2"/><circle cx="{:.1}" cy="{y:.1}" r="3.5" fill="{colour}"/><text x="{:.1}" y="{:.1}" font-size="11" fill="{colour}">{label}</text>"#,
                px(m - sd.unwrap_or(0.0)),
                px(m + sd.unwrap_or(0.0)),
                px(m),
                px(m + sd.unwrap_or(0.0)) + 6.0,
                y + 4.0
            );
        };
        let sim: Vec<f64> = outcomes
            .iter()
            .filter(|k| cells.contains(&k.cell))
            .filter_map(|k| k.launch().map(|b| b.distance))
            .collect();
        if !sim.is_empty() {
            let n = sim.len() as f64;
            let m = sim.iter().sum::<f64>() / n;
            let sd = (n > 1.0)
                .then(|| (sim.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (n - 1.0)).sqrt());
            marks(
                &mut s,
                m,
                sd,
                SIM,
                &format!("simulated {m:.2} m ± {:.2}", sd.unwrap_or(0.0)),
                0.0,
            );
        }
        if let Some(p) = cells.iter().find_map(|c| report.cells[*c].paper)
            && let Some(m) = p.distance_mean
        {
            marks(
                &mut s,
                m,
                p.distance_std,
                PAPER,
                &format!("paper {m:.2} m ± {:.2}", p.distance_std.unwrap_or(0.0)),
                1.0,
            );
        }
    }
    s.push_str("</svg>\n");
    s
}

/// The sensitivity study as bars: per cell, the launch direction's σ with each source alone.
#[must_use]
pub fn sensitivity(report: &StudyReport) -> String {
    let Some(rows) = &report.sensitivity else {
        return String::new();
    };
    let colours = [
        "#999999", "#1f5fa8", "#d95f02", "#1b9e77", "#7570b3", "#e7298a", "#222222",
    ];
    let n_cells = report.cells.len().max(1);
    let (left, top, ph) = (60.0, 50.0, 260.0);
    let group = (rows.len() as f64 + 1.0) * 9.0;
    let width = left + n_cells as f64 * group + 40.0;
    let hi = rows
        .iter()
        .flat_map(|r| r.direction_std.iter().flatten())
        .fold(1.0_f64, |a, b| a.max(*b));
    let step = tick_step(hi);
    let panel = Panel {
        x0: left,
        y0: top,
        w: n_cells as f64 * group,
        h: ph,
        lo: 0.0,
        hi: (hi / step).ceil() * step,
    };
    let height = top + ph + 90.0;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" font-family="sans-serif" viewBox="0 0 {width:.0} {height:.0}"><rect width="100%" height="100%" fill="white"/><text x="{left}" y="22" font-size="15">Which variation explains the scatter: launch-direction σ with each source alone ({} kicks per cell)</text>"#,
        report.kicks_per_cell
    );
    y_axis(&mut s, &panel, "°");
    for (c, cell) in report.cells.iter().enumerate() {
        let gx = left + c as f64 * group;
        for (r, row) in rows.iter().enumerate() {
            if let Some(Some(v)) = row.direction_std.get(c) {
                let y = panel.py(*v);
                let _ = writeln!(
                    s,
                    r#"<rect x="{:.1}" y="{y:.1}" width="8" height="{:.1}" fill="{}"><title>{}: {v:.2}°</title></rect>"#,
                    gx + 4.0 + r as f64 * 9.0,
                    panel.py(0.0) - y,
                    colours[r % colours.len()],
                    row.source
                );
            }
        }
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" font-size="10" text-anchor="middle">{} {:.0}° {}</text>"#,
            gx + group / 2.0,
            top + ph + 14.0,
            if cell.foot == Foot::Left { "L" } else { "R" },
            cell.direction,
            if (cell.duration - 0.75).abs() < 1e-9 {
                "fast"
            } else {
                ""
            }
        );
    }
    for (r, row) in rows.iter().enumerate() {
        let x = left + r as f64 * 90.0;
        let y = top + ph + 40.0;
        let _ = writeln!(
            s,
            r#"<rect x="{x:.1}" y="{:.1}" width="10" height="10" fill="{}"/><text x="{:.1}" y="{y:.1}" font-size="12">{}</text>"#,
            y - 9.0,
            colours[r % colours.len()],
            x + 14.0,
            row.source
        );
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::fmt_tick;

    #[test]
    fn tick_labels_never_read_minus_zero() {
        assert_eq!(fmt_tick(-0.0), "0");
        assert_eq!(fmt_tick((-4.3_f64 / 20.0).ceil() * 20.0), "0");
        assert_eq!(fmt_tick(-1e-12), "0");
        assert_eq!(fmt_tick(-20.0), "-20");
        assert_eq!(fmt_tick(2.5), "2.5");
    }
}
