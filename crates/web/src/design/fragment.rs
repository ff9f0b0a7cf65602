//! The design as a URL fragment: every value the UI shows, in its units, that differs from its
//! default, so that a link reproduces the design.

use super::fields::{BALANCE_FIELDS, BalanceUnit, PARAM_FIELDS};
use super::{
    BalanceSettings, DESIGN_VERSION, Design, DesignError, MAX_FRAGMENT_CHARS, normalised_angle,
};
use kick_core::display::{Num, clip};
use kick_core::{Foot, PlannerParams};
use nalgebra::Vector2;
use std::fmt::Write as _;

impl Design {
    /// The design as a URL fragment (without `#`): `v=1&foot=right&ball=170,-50&dir=0&T=0.9&speed=1`
    /// followed by every planner parameter that differs from its default (`p.kick_height=40.1`)
    /// and every balance setting that does (`b.cycle=10`, `b.lqr.k=60`).
    /// Lengths in mm, angles in degrees, durations in s, speeds in m/s: the units of the UI.
    #[must_use]
    pub fn to_fragment(&self) -> String {
        let r = &self.request;
        let mut out = format!(
            "v={DESIGN_VERSION}&foot={}&ball={},{}&dir={}&T={}&speed={}",
            r.kick_foot.name(),
            fmt_num(r.ball.x * 1e3),
            fmt_num(r.ball.y * 1e3),
            fmt_num(r.direction.to_degrees()),
            fmt_num(r.duration),
            fmt_num(r.speed),
        );
        let defaults = PlannerParams::default();
        for field in PARAM_FIELDS {
            let value = (field.get)(&self.params);
            // Exactly the defaults are left out; any other value is written.
            if value.to_bits() != (field.get)(&defaults).to_bits() {
                let _ = write!(out, "&p.{}={}", field.key, fmt_num(field.unit.to_ui(value)));
            }
        }
        let defaults = BalanceSettings::default();
        for field in BALANCE_FIELDS {
            let value = (field.get)(&self.balance);
            if value.to_bits() != (field.get)(&defaults).to_bits() {
                let _ = write!(out, "&b.{}={}", field.key, fmt_num(field.unit.to_ui(value)));
            }
        }
        out
    }

    /// Reads a URL fragment written by [`Design::to_fragment`] (a leading `#` is ignored).
    /// Missing parameters take their defaults; unknown keys and bad numbers are refused.
    ///
    /// # Errors
    /// [`DesignError::Fragment`] naming the entry, or [`DesignError::Invalid`].
    pub fn from_fragment(fragment: &str) -> Result<Self, DesignError> {
        let fragment = fragment.trim_start_matches('#');
        if fragment.len() > MAX_FRAGMENT_CHARS {
            return Err(DesignError::Fragment {
                entry: clip(fragment, 40),
                reason: format!(
                    "the link is {} characters long, more than the {MAX_FRAGMENT_CHARS} a design link may have",
                    fragment.len()
                ),
            });
        }
        let mut design = Self::default();
        for entry in fragment.split('&').filter(|e| !e.is_empty()) {
            let bad = |reason: &str| DesignError::Fragment {
                entry: clip(entry, 60),
                reason: reason.to_owned(),
            };
            // A value in the units of the UI, within [lo, hi] (`open_lo`: lo itself excluded).
            let ranged = |v: f64, lo: f64, open_lo: bool, hi: f64, what: &str| {
                if (v > lo || (!open_lo && v >= lo)) && v <= hi {
                    Ok(v)
                } else {
                    Err(bad(&format!("{} is out of range: expected {what}", Num(v))))
                }
            };
            let (key, value) = entry
                .split_once('=')
                .ok_or_else(|| bad("expected key=value"))?;
            let number = |v: &str| {
                v.parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| bad("not a finite number"))
            };
            let r = &mut design.request;
            match key {
                "v" => {
                    if value != DESIGN_VERSION.to_string() {
                        return Err(bad("unsupported version"));
                    }
                }
                "foot" => {
                    r.kick_foot = value.parse::<Foot>().map_err(|e| bad(&e.to_string()))?;
                }
                "ball" => {
                    let (x, y) = value
                        .split_once(',')
                        .ok_or_else(|| bad("expected x,y in mm"))?;
                    let mm = "−1000 … 1000 mm from the support foot";
                    r.ball = Vector2::new(
                        ranged(number(x)?, -1000.0, false, 1000.0, mm)? * 1e-3,
                        ranged(number(y)?, -1000.0, false, 1000.0, mm)? * 1e-3,
                    );
                }
                "dir" => {
                    // Any finite angle, read as the direction it points in (−180° … 180°].
                    r.direction = normalised_angle(
                        ranged(number(value)?, -1e6, false, 1e6, "degrees, |dir| ≤ 1e6")?
                            .to_radians(),
                    );
                }
                "T" => r.duration = ranged(number(value)?, 0.0, true, 10.0, "0 < T ≤ 10 s")?,
                "speed" => {
                    r.speed = ranged(number(value)?, 0.0, true, 10.0, "0 < v ≤ 10 m/s")?;
                }
                _ if key.starts_with("b.") => {
                    let field = BALANCE_FIELDS
                        .iter()
                        .find(|f| key.strip_prefix("b.") == Some(f.key))
                        .ok_or_else(|| bad("unknown key"))?;
                    let v = field.unit.from_ui(number(value)?);
                    if field.unit == BalanceUnit::Cycles && !(v.fract() == 0.0 && v >= 0.0) {
                        return Err(bad("expected a whole number of cycles"));
                    }
                    if field.unit == BalanceUnit::Switch && !matches!(value.trim(), "0" | "1") {
                        return Err(bad("expected 0 (off) or 1 (on)"));
                    }
                    (field.set)(&mut design.balance, v);
                }
                _ => {
                    let field = key
                        .strip_prefix("p.")
                        .and_then(|k| PARAM_FIELDS.iter().find(|f| f.key == k))
                        .ok_or_else(|| bad("unknown key"))?;
                    (field.set)(&mut design.params, field.unit.from_ui(number(value)?));
                }
            }
        }
        design.validate()?;
        Ok(design)
    }
}

/// Shortest decimal text of a number that reads back to within 1e-9 relative (no `-0`).
fn fmt_num(x: f64) -> String {
    let x = if x == 0.0 { 0.0 } else { x };
    // Tiny and huge numbers in scientific notation (Rust's shortest round-trip form).
    if x != 0.0 && !(1e-4..1e15).contains(&x.abs()) {
        return format!("{x:e}");
    }
    for digits in 0..=12 {
        let s = format!("{x:.digits$}");
        if s.parse::<f64>()
            .is_ok_and(|y| (y - x).abs() <= 1e-9 * x.abs().max(1e-6))
        {
            return s;
        }
    }
    format!("{x}")
}
