//! The text table and the CSV rows of `kick study`.

use crate::output;
use crate::study::StudyReport;
use kick_core::engine::ControllerKind;
use kick_core::robot::RobotModel;
use kick_physics::study::{Cell, KickOutcome};
use std::fmt::Write as _;

/// A number with `digits` decimals, or "–".
fn opt(x: Option<f64>, digits: usize) -> String {
    x.map_or_else(|| "–".to_owned(), |v| format!("{v:.digits$}"))
}

/// The text table.
pub(crate) fn text(report: &StudyReport) -> String {
    let mut s = String::new();
    let names: Vec<&str> = report.sources.iter().map(|s| s.name()).collect();
    let _ = writeln!(
        s,
        "kick study: {} kicks per cell, seed {}, varying: {}",
        report.kicks_per_cell,
        report.seed,
        if names.is_empty() {
            "nothing (sensor noise only)".to_owned()
        } else {
            names.join(", ")
        }
    );
    let _ = writeln!(
        s,
        "{:<6} {:>5} {:>5} {:>4} {:>15} {:>4} {:>16} {:>16} {:>6} {:>6} {:>8} {:>7}   paper: direction, distance",
        "foot",
        "dir°",
        "T s",
        "v",
        "ball (m)",
        "n",
        "direction ° (σ)",
        "distance m (σ)",
        "fell",
        "bal.",
        "pred. Δ°",
        "2+ hits"
    );
    for c in &report.cells {
        let ball = c.ball.map_or_else(
            || "refused".to_owned(),
            |[x, y]| format!("({x:.2}, {y:+.2})"),
        );
        let paper = c.paper.map_or_else(String::new, |p| {
            let dir = match (p.direction_mean, p.direction_std) {
                (Some(m), Some(sd)) => format!("{m:.1}° (σ {sd:.1})"),
                (Some(m), None) => format!("≈ {m:.1}°"),
                _ => "–".to_owned(),
            };
            let dist = match (p.distance_mean, p.distance_std) {
                (Some(m), Some(sd)) => format!("{m:.2} m (σ {sd:.2})"),
                _ => "–".to_owned(),
            };
            format!("{dir}, {dist}")
        });
        let _ = writeln!(
            s,
            "{:<6} {:>5.0} {:>5.2} {:>4.1} {:>15} {:>4} {:>16} {:>16} {:>6} {:>6} {:>8} {:>7}   {}",
            c.foot.name(),
            c.direction,
            c.duration,
            c.speed,
            ball,
            c.stats.n,
            format!(
                "{} ({})",
                opt(c.stats.direction_mean, 1),
                opt(c.stats.direction_std, 1)
            ),
            format!(
                "{} ({})",
                opt(c.stats.distance_mean, 2),
                opt(c.stats.distance_std, 2)
            ),
            c.stats
                .fall_rate
                .map_or_else(|| "–".to_owned(), |f| format!("{:.0}%", f * 100.0)),
            c.stats
                .balanced_share
                .map_or_else(|| "–".to_owned(), |f| format!("{:.0}%", f * 100.0)),
            opt(c.stats.prediction_direction_error_mean, 1),
            c.stats
                .multi_touch_share
                .map_or_else(|| "–".to_owned(), |f| format!("{:.0}%", f * 100.0)),
            paper
        );
        for a in &c.adapted {
            let _ = writeln!(s, "       adapted: {a}");
        }
        if let Some(reason) = &c.placement_refused {
            let _ = writeln!(
                s,
                "       refused: {}",
                kick_core::display::clip(reason, 200)
            );
        }
    }
    if let Some(rows) = &report.sensitivity {
        let _ = writeln!(
            s,
            "\nsensitivity (each source alone): direction σ °, per cell in the order above"
        );
        for r in rows {
            let cells: Vec<String> = r.direction_std.iter().map(|x| opt(*x, 1)).collect();
            let _ = writeln!(s, "  {:<9} {}", r.source, cells.join("  "));
        }
    }
    if let Some(rows) = &report.curvature {
        let _ = writeln!(
            s,
            "\ncurvature hypothesis (ball offset alone): launch direction per mm of sideways ball offset, measured vs. a contour circle at the contact"
        );
        for (c, r) in report.cells.iter().zip(rows) {
            let _ = writeln!(
                s,
                "  {:<6} {:>4.0}°  {:>6} °/mm measured, {:>6} °/mm from the contour (radius {} mm)",
                c.foot.name(),
                c.direction,
                opt(r.slope, 2),
                opt(r.contour_slope, 2),
                opt(r.contour_radius.map(|x| x * 1e3), 1)
            );
        }
    }
    s
}

/// One CSV row per kick: the cell, the draw and the outcome.
pub(crate) fn csv(
    placed: &[(Cell, Option<String>)],
    outcomes: &[KickOutcome],
    model: &RobotModel,
) -> String {
    use output::csv_number as f;
    let mut s = String::from(
        "cell,foot,direction_deg,duration_s,speed_m_s,controller,kick,seed,ball_x_m,ball_y_m,ball_dx_m,ball_dy_m,stiffness_scale,delay_cycles,mass_change_kg,friction,rolling_deceleration_m_s2,refused,fell,balanced,min_cop_margin_m,contact_time_s,launch_direction_deg,launch_speed_m_s,distance_m,rest_x_m,rest_y_m,predicted_direction_deg,predicted_speed_m_s,touches,last_launch_speed_m_s\n",
    );
    for k in outcomes {
        let (cell, _) = &placed[k.cell];
        let d = &k.draw;
        let b = k.ball.as_ref();
        let o = |x: Option<f64>| x.map_or_else(String::new, f);
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            k.cell,
            cell.foot.name(),
            f(cell.direction.to_degrees()),
            f(cell.duration),
            f(cell.speed),
            match cell.controller {
                ControllerKind::Preview => "preview",
                ControllerKind::Lqr => "lqr",
            },
            k.index,
            d.seed,
            f(cell.ball.x),
            f(cell.ball.y),
            f(d.ball_offset[0]),
            f(d.ball_offset[1]),
            f(d.stiffness_scale),
            d.delay_cycles,
            f(d.mass_change(model)),
            f(d.friction),
            f(d.rolling_deceleration),
            k.refused
                .as_deref()
                .map_or_else(String::new, |r| format!("\"{}\"", r.replace('"', "'"))),
            k.fell,
            k.balanced,
            f(k.min_cop_margin),
            o(b.map(|b| b.contact_time)),
            o(b.map(|b| b.launch_direction)),
            o(b.map(|b| b.launch_speed)),
            o(b.map(|b| b.distance)),
            o(b.map(|b| b.rest_position[0])),
            o(b.map(|b| b.rest_position[1])),
            o(b.map(|b| b.predicted_launch_direction)),
            o(b.map(|b| b.predicted_launch_speed)),
            b.map_or_else(String::new, |b| b.touches.to_string()),
            o(b.map(|b| b.last_launch_speed)),
        );
    }
    s
}
