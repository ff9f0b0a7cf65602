//! SVG plots: the paper's Fig. 4 (ZMP-y tracking of both controllers on the same kick).

use kick_core::sim::Simulation;
use std::fmt::Write as _;

/// One panel's data range and placement.
struct Panel {
    x0: f64,
    y0: f64,
    w: f64,
    h: f64,
    t_max: f64,
    lo: f64,
    hi: f64,
}

impl Panel {
    fn px(&self, t: f64) -> f64 {
        self.x0 + self.w * t / self.t_max
    }
    fn py(&self, v: f64) -> f64 {
        self.y0 + self.h * (self.hi - v) / (self.hi - self.lo)
    }
    fn path(&self, points: impl Iterator<Item = (f64, f64)>) -> String {
        let mut d = String::new();
        let mut pen_up = true;
        for (t, v) in points {
            if !v.is_finite() {
                pen_up = true;
                continue;
            }
            let _ = write!(
                d,
                "{}{:.2},{:.2} ",
                if pen_up { "M" } else { "L" },
                self.px(t),
                self.py(v)
            );
            pen_up = false;
        }
        d
    }
}

/// "Nice" tick spacing (1, 2 or 5 × 10ⁿ) for about `ticks` ticks over `range`.
pub(crate) fn tick_step(range: f64, ticks: f64) -> f64 {
    let raw = range / ticks;
    let mag = 10f64.powf(raw.log10().floor());
    let n = raw / mag;
    mag * if n < 1.5 {
        1.0
    } else if n < 3.5 {
        2.0
    } else if n < 7.5 {
        5.0
    } else {
        10.0
    }
}

fn panel_svg(out: &mut String, p: &Panel, sim: &Simulation, title: &str, cart_table: bool) {
    let mm = |v: f64| v * 1e3;
    let _ = writeln!(
        out,
        r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="white" stroke="#444"/>"##,
        p.x0, p.y0, p.w, p.h
    );
    // the support sole's y extent as a band (single support) — where the ZMP must stay
    let (ymin, ymax) = sim
        .single_support_polygon
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), q| {
            (a.min(q.y), b.max(q.y))
        });
    let (b0, b1) = (p.py(mm(ymax).min(p.hi)), p.py(mm(ymin).max(p.lo)));
    let _ = writeln!(
        out,
        r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#e8f4e8"/>"##,
        p.x0,
        b0,
        p.w,
        (b1 - b0).max(0.0)
    );
    // grid and ticks
    let step = tick_step(p.hi - p.lo, 6.0);
    let mut v = (p.lo / step).ceil() * step;
    while v <= p.hi + 1e-9 {
        let y = p.py(v);
        let _ = writeln!(
            out,
            r##"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#ddd"/><text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">{v:.0}</text>"##,
            p.x0,
            p.x0 + p.w,
            p.x0 - 4.0,
            y + 4.0
        );
        v += step;
    }
    let tstep = tick_step(p.t_max, 6.0);
    let mut t = 0.0;
    while t <= p.t_max + 1e-9 {
        let x = p.px(t);
        let _ = writeln!(
            out,
            r##"<line x1="{x:.1}" y1="{:.1}" x2="{x:.1}" y2="{:.1}" stroke="#ddd"/><text x="{x:.1}" y="{:.1}" font-size="11" text-anchor="middle">{t:.1}</text>"##,
            p.y0,
            p.y0 + p.h,
            p.y0 + p.h + 14.0
        );
        t += tstep;
    }
    // phase boundaries
    for ph in &sim.summary.phases {
        let x = p.px(ph.start);
        let _ = writeln!(
            out,
            r##"<line x1="{x:.1}" y1="{:.1}" x2="{x:.1}" y2="{:.1}" stroke="#bbb" stroke-dasharray="2,3"/>"##,
            p.y0,
            p.y0 + p.h
        );
    }
    let s = &sim.samples;
    let series = [
        (
            p.path(s.iter().map(|m| (m.t, mm(m.zmp_ref.y)))),
            "#000",
            "2",
            "",
        ),
        (
            p.path(
                s.iter()
                    .map(|m| (m.t, m.zmp_est.map_or(f64::NAN, |z| mm(z.y)))),
            ),
            "#8fb8e8",
            "1",
            "",
        ),
        (
            p.path(
                s.iter()
                    .map(|m| (m.t, m.zmp_true.map_or(f64::NAN, |z| mm(z.y)))),
            ),
            "#1f5fbf",
            "1.5",
            "",
        ),
    ];
    // The curves are clipped to the plot area (the estimate spikes at the first cycles).
    let clip = format!("plot-area-{:.0}", p.x0);
    let _ = writeln!(
        out,
        r#"<clipPath id="{clip}"><rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}"/></clipPath><g clip-path="url(#{clip})">"#,
        p.x0, p.y0, p.w, p.h
    );
    for (d, colour, width, dash) in &series {
        let _ = writeln!(
            out,
            r#"<path d="{d}" fill="none" stroke="{colour}" stroke-width="{width}" {dash}/>"#
        );
    }
    if cart_table {
        let d = p.path(s.iter().map(|m| (m.t, mm(m.zmp_cart_table.y))));
        let _ = writeln!(
            out,
            r##"<path d="{d}" fill="none" stroke="#d03030" stroke-width="1.2" stroke-dasharray="5,3"/>"##
        );
    }
    let _ = writeln!(out, "</g>");
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="{:.1}" font-size="14" text-anchor="middle" font-weight="bold">{title}</text>"#,
        p.x0 + p.w / 2.0,
        p.y0 - 8.0
    );
    let sum = &sim.summary;
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="{:.1}" font-size="11">kick {:.2} s · shift {:.2} s · RMS error {:.1} mm · min margin {:.1} mm</text>"#,
        p.x0 + 6.0,
        p.y0 + 14.0,
        sum.total_time,
        sum.phases.first().map_or(0.0, |ph| ph.duration),
        sum.rms_tracking_error * 1e3,
        sum.min_margin * 1e3
    );
}

/// The paper's Fig. 4 for two runs of the same kick: ZMP y over time for the LQR (left) and the
/// cart-table preview controller (right): demanded ZMP (the "bathtub"), true ZMP, estimated ZMP,
/// and for the preview controller the cart-table model's ZMP (dashed). The green band is the
/// support sole's lateral extent.
#[must_use]
pub fn fig4_svg(lqr: &Simulation, preview: &Simulation) -> String {
    let t_max = lqr
        .summary
        .total_time
        .max(preview.summary.total_time)
        .max(1e-3);
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for sim in [lqr, preview] {
        for m in &sim.samples {
            for v in [
                Some(m.zmp_ref.y),
                m.zmp_true.map(|z| z.y),
                Some(m.zmp_cart_table.y),
            ]
            .into_iter()
            .flatten()
            {
                lo = lo.min(v * 1e3);
                hi = hi.max(v * 1e3);
            }
        }
    }
    let pad = 0.08 * (hi - lo).max(1.0);
    let (lo, hi) = (lo - pad, hi + pad);
    let (w, h) = (460.0, 300.0);
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="1080" height="420" viewBox="0 0 1080 420" font-family="sans-serif">"#
    );
    let _ = writeln!(out, r#"<rect width="1080" height="420" fill="white"/>"#);
    let left = Panel {
        x0: 70.0,
        y0: 50.0,
        w,
        h,
        t_max,
        lo,
        hi,
    };
    let right = Panel { x0: 600.0, ..left };
    panel_svg(&mut out, &left, lqr, "LQR", true);
    panel_svg(
        &mut out,
        &right,
        preview,
        "Cart-table preview controller",
        true,
    );
    for p in [&left, &right] {
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle">t (s)</text>"#,
            p.x0 + p.w / 2.0,
            p.y0 + p.h + 32.0
        );
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle" transform="rotate(-90 {:.1} {:.1})">ZMP y (mm)</text>"#,
            p.x0 - 45.0,
            p.y0 + p.h / 2.0,
            p.x0 - 45.0,
            p.y0 + p.h / 2.0
        );
    }
    // legend
    let items = [
        ("#000", "demanded ZMP", ""),
        ("#1f5fbf", "true ZMP (inverse dynamics)", ""),
        ("#8fb8e8", "estimated ZMP", ""),
        ("#d03030", "cart-table ZMP", r#"stroke-dasharray="5,3""#),
    ];
    for (i, (colour, label, dash)) in items.iter().enumerate() {
        #[allow(clippy::cast_precision_loss)]
        let x = 120.0 + 230.0 * i as f64;
        let _ = writeln!(
            out,
            r#"<line x1="{x}" y1="400" x2="{}" y2="400" stroke="{colour}" stroke-width="2" {dash}/><text x="{}" y="404" font-size="12">{label}</text>"#,
            x + 24.0,
            x + 30.0
        );
    }
    let _ = writeln!(
        out,
        r#"<text x="540" y="22" font-size="15" text-anchor="middle">ZMP tracking in y (support-foot frame), {} kick, ball ({:.2}, {:.2}) m, {:.0}°, T = {:.2} s, v = {:.2} m/s</text>"#,
        preview.plan.request.kick_foot,
        preview.plan.request.ball.x,
        preview.plan.request.ball.y,
        preview.plan.request.direction.to_degrees(),
        preview.plan.request.duration,
        preview.plan.requested_speed
    );
    let _ = writeln!(out, "</svg>");
    out
}
