//! The design the user edits: a kick request and the planner parameters, with the three ways it
//! leaves the app — JSON files, the URL fragment and eframe storage.
//!
//! Everything here is SI (m, s, rad); the UI converts to mm and degrees at its edge.

use kick_core::{Foot, KickRequest, PlanError, PlannerParams};
use nalgebra::{Vector2, Vector3};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// The `format` tag of an exported design file.
pub const DESIGN_FORMAT: &str = "kick-studio-design";
/// The version of the design file and URL fragment format.
pub const DESIGN_VERSION: u32 = 1;

/// A complete kick design: what is kicked and how the planner is tuned.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Design {
    /// The kick request (ball, direction, duration, speed, kick foot), support-foot frame.
    pub request: KickRequest,
    /// Planner parameters (given for a right-foot kick; mirrored by the planner for the left).
    #[serde(default)]
    pub params: PlannerParams,
}

/// Why a design file or URL fragment was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    /// The text is not JSON of the expected shape.
    #[error("not a Kick Studio design file: {0}")]
    Json(String),
    /// The file is tagged with another format.
    #[error("the file's format is {found:?}, expected {DESIGN_FORMAT:?}")]
    Format {
        /// The `format` field found.
        found: String,
    },
    /// The file comes from a newer version of the app.
    #[error("design version {found} is not supported (this app reads version {DESIGN_VERSION})")]
    Version {
        /// The `version` field found.
        found: u32,
    },
    /// A value is out of range for the engine.
    #[error("the design is invalid: {0}")]
    Invalid(#[from] PlanError),
    /// A URL fragment entry could not be read.
    #[error("URL fragment entry {entry:?}: {reason}")]
    Fragment {
        /// The `key=value` entry.
        entry: String,
        /// What is wrong with it.
        reason: String,
    },
}

/// The on-disk form of a design.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct DesignFile {
    format: String,
    version: u32,
    design: Design,
}

impl Design {
    /// Checks the request and the parameters with the engine's own validation.
    ///
    /// # Errors
    /// The engine's [`PlanError`] naming the first bad value.
    pub fn validate(&self) -> Result<(), DesignError> {
        self.request.validate()?;
        self.params.validate()?;
        Ok(())
    }

    /// The design as a pretty-printed JSON file.
    #[must_use]
    pub fn to_json(&self) -> String {
        let file = DesignFile {
            format: DESIGN_FORMAT.to_owned(),
            version: DESIGN_VERSION,
            design: *self,
        };
        // Serialising plain numbers and strings cannot fail; fall back to an empty object anyway.
        serde_json::to_string_pretty(&file).unwrap_or_else(|_| "{}".to_owned())
    }

    /// Reads a design file; refuses anything malformed, of another format, or invalid.
    ///
    /// # Errors
    /// [`DesignError`] saying what is wrong.
    pub fn from_json(text: &str) -> Result<Self, DesignError> {
        let value: serde_json::Value =
            serde_json::from_str(text).map_err(|e| DesignError::Json(e.to_string()))?;
        if let Some(found) = value.get("format").and_then(serde_json::Value::as_str)
            && found != DESIGN_FORMAT
        {
            return Err(DesignError::Format {
                found: found.to_owned(),
            });
        }
        if let Some(found) = value.get("version").and_then(serde_json::Value::as_u64)
            && found != u64::from(DESIGN_VERSION)
        {
            return Err(DesignError::Version {
                found: u32::try_from(found).unwrap_or(u32::MAX),
            });
        }
        let file: DesignFile =
            serde_json::from_value(value).map_err(|e| DesignError::Json(e.to_string()))?;
        file.design.validate()?;
        Ok(file.design)
    }

    /// The design as a URL fragment (without `#`): `v=1&foot=right&ball=170,-50&dir=0&T=0.9&speed=1`
    /// followed by every planner parameter that differs from its default (`p.kick_height=40.1`).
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
        out
    }

    /// Reads a URL fragment written by [`Design::to_fragment`] (a leading `#` is ignored).
    /// Missing parameters take their defaults; unknown keys and bad numbers are refused.
    ///
    /// # Errors
    /// [`DesignError::Fragment`] naming the entry, or [`DesignError::Invalid`].
    pub fn from_fragment(fragment: &str) -> Result<Self, DesignError> {
        let fragment = fragment.trim_start_matches('#');
        let mut design = Self::default();
        for entry in fragment.split('&').filter(|e| !e.is_empty()) {
            let bad = |reason: &str| DesignError::Fragment {
                entry: entry.to_owned(),
                reason: reason.to_owned(),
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
                    r.ball = Vector2::new(number(x)? * 1e-3, number(y)? * 1e-3);
                }
                "dir" => r.direction = number(value)?.to_radians(),
                "T" => r.duration = number(value)?,
                "speed" => r.speed = number(value)?,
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

/// How a parameter is shown in the UI.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// Metres shown as millimetres.
    Millimetre,
    /// Metres per second, shown as is.
    MetrePerSecond,
}

impl Unit {
    /// SI → UI.
    #[must_use]
    pub fn to_ui(self, si: f64) -> f64 {
        match self {
            Self::Millimetre => si * 1e3,
            Self::MetrePerSecond => si,
        }
    }

    /// UI → SI.
    #[must_use]
    pub fn from_ui(self, ui: f64) -> f64 {
        match self {
            Self::Millimetre => ui * 1e-3,
            Self::MetrePerSecond => ui,
        }
    }

    /// The UI suffix.
    #[must_use]
    pub fn suffix(self) -> &'static str {
        match self {
            Self::Millimetre => " mm",
            Self::MetrePerSecond => " m/s",
        }
    }
}

/// One scalar planner parameter: its key, label, help, unit and accessors.
pub struct ParamField {
    /// Key in the URL fragment (`p.KEY`), matching the JSON field where it is a scalar.
    pub key: &'static str,
    /// Label in the parameters panel.
    pub label: &'static str,
    /// Tooltip.
    pub help: &'static str,
    /// UI unit.
    pub unit: Unit,
    /// Reads the value (SI).
    pub get: fn(&PlannerParams) -> f64,
    /// Writes the value (SI).
    pub set: fn(&mut PlannerParams, f64),
}

macro_rules! scalar {
    ($key:literal, $label:literal, $help:literal, $unit:ident, $($path:tt)+) => {
        ParamField {
            key: $key,
            label: $label,
            help: $help,
            unit: Unit::$unit,
            get: |p| p.$($path)+,
            set: |p, v| p.$($path)+ = v,
        }
    };
}

/// Every scalar planner parameter the UI edits, in panel order (the foot contour is edited only
/// through design files).
pub const PARAM_FIELDS: &[ParamField] = &[
    scalar!(
        "ball_radius",
        "ball radius",
        "Radius of the ball.",
        Millimetre,
        ball_radius
    ),
    scalar!(
        "kick_height",
        "kick height",
        "Height of the sole above the ground at r1 … r4 (the strike-out plane).",
        Millimetre,
        kick_height
    ),
    scalar!(
        "lambda_before",
        "λ1 (before ball)",
        "The contact segment r2 → r3 starts λ1 before the ball-contact origin b along the kick direction.",
        Millimetre,
        lambda_before
    ),
    scalar!(
        "lambda_after",
        "λ2 (after ball)",
        "The contact segment ends λ2 after b along the kick direction; Δ2 = (λ1 + λ2)/v.",
        Millimetre,
        lambda_after
    ),
    scalar!(
        "start_x",
        "start x",
        "r0: kick-foot sole origin at the start (right-foot kick, support-foot frame).",
        Millimetre,
        start.x
    ),
    scalar!(
        "start_y",
        "start y",
        "r0: kick-foot sole origin at the start (right-foot kick, support-foot frame).",
        Millimetre,
        start.y
    ),
    scalar!(
        "start_z",
        "start z",
        "r0: kick-foot sole origin at the start (right-foot kick, support-foot frame).",
        Millimetre,
        start.z
    ),
    scalar!(
        "end_raise",
        "end raise",
        "r5 = r0 raised by this much; the foot is lowered the rest of the way after the spline.",
        Millimetre,
        end_raise
    ),
    scalar!(
        "hip_x",
        "kick hip x",
        "Kick-leg hip joint during the kick (centre of the reach sphere, shifted down by the foot height).",
        Millimetre,
        hip.x
    ),
    scalar!(
        "hip_y",
        "kick hip y",
        "Kick-leg hip joint during the kick.",
        Millimetre,
        hip.y
    ),
    scalar!(
        "hip_z",
        "kick hip z",
        "Kick-leg hip joint during the kick.",
        Millimetre,
        hip.z
    ),
    scalar!(
        "foot_height",
        "foot height",
        "Height of the ankle above the sole origin.",
        Millimetre,
        foot_height
    ),
    scalar!(
        "reach_radius",
        "reach d_max",
        "Largest allowed ankle–hip distance; the speed is lowered until the whole curve stays within it (eq. 7).",
        Millimetre,
        reach_radius
    ),
    scalar!(
        "circle_centre_x",
        "circle centre x",
        "Centre of the strike-out circle (Fig. 1b), ground plane.",
        Millimetre,
        circle_centre.x
    ),
    scalar!(
        "circle_centre_y",
        "circle centre y",
        "Centre of the strike-out circle (Fig. 1b), ground plane.",
        Millimetre,
        circle_centre.y
    ),
    scalar!(
        "circle_radius",
        "circle radius r",
        "Radius of the strike-out circle: s1 and s2 are where the kick line meets it.",
        Millimetre,
        circle_radius
    ),
    scalar!(
        "strike_out_min",
        "strike-out min",
        "Smallest strike-out distance ‖r2 − s1‖.",
        Millimetre,
        strike_out_min
    ),
    scalar!(
        "strike_out_max",
        "strike-out max",
        "Largest strike-out distance ‖r2 − s1‖.",
        Millimetre,
        strike_out_max
    ),
    scalar!(
        "follow_through_min",
        "follow-through min",
        "Smallest follow-through ‖s2 − r3‖.",
        Millimetre,
        follow_through_min
    ),
    scalar!(
        "follow_through_max",
        "follow-through max",
        "Largest follow-through ‖s2 − r3‖.",
        Millimetre,
        follow_through_max
    ),
    scalar!(
        "support_leg_y",
        "support leg y",
        "Lateral position of the support leg's sagittal plane.",
        Millimetre,
        support_leg_y
    ),
    scalar!(
        "support_leg_margin",
        "support leg margin",
        "s1 and s2 keep at least this lateral distance from the support leg plane.",
        Millimetre,
        support_leg_margin
    ),
    scalar!(
        "min_speed",
        "min speed",
        "Smallest kick-foot speed the speed reduction may choose.",
        MetrePerSecond,
        min_speed
    ),
];

/// The kick-foot start r0 for `foot` as the planner will use it (the parameters are given for
/// a right-foot kick and mirrored for the left).
#[must_use]
pub fn start_for(params: &PlannerParams, foot: Foot) -> Vector3<f64> {
    match foot {
        Foot::Right => params.start,
        Foot::Left => params.mirrored().start,
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // round trips must be exact
mod tests {
    use super::*;

    #[test]
    fn json_round_trip_keeps_every_field() {
        let mut d = Design::default();
        d.request.ball = Vector2::new(0.18, -0.04);
        d.request.kick_foot = Foot::Left;
        d.params.kick_height = 0.035;
        let back = Design::from_json(&d.to_json()).unwrap();
        assert_eq!(back, d);
    }

    #[test]
    fn malformed_files_are_refused_with_a_reason() {
        let e = Design::from_json("{ not json").unwrap_err();
        assert!(matches!(e, DesignError::Json(_)), "{e}");
        let e = Design::from_json(r#"{"format":"other","version":1,"design":{}}"#).unwrap_err();
        assert!(e.to_string().contains("other"), "{e}");
        let mut d = Design::default();
        d.request.duration = -1.0;
        let mut value: serde_json::Value =
            serde_json::from_str(&Design::default().to_json()).unwrap();
        value["design"]["request"]["duration"] = serde_json::json!(-1.0);
        let e = Design::from_json(&value.to_string()).unwrap_err();
        assert!(e.to_string().contains("duration"), "{e}");
        assert!(d.validate().is_err());
    }

    #[test]
    fn fragment_round_trip() {
        let mut d = Design::default();
        d.request.ball = Vector2::new(0.1734, 0.0412);
        d.request.direction = 25f64.to_radians();
        d.request.kick_foot = Foot::Left;
        d.params.circle_radius = 0.12;
        let text = d.to_fragment();
        assert!(text.contains("ball=173.4,41.2"), "{text}");
        assert!(text.contains("p.circle_radius=120"), "{text}");
        let back = Design::from_fragment(&format!("#{text}")).unwrap();
        assert!((back.request.ball - d.request.ball).norm() < 1e-12);
        assert!((back.request.direction - d.request.direction).abs() < 1e-12);
        assert_eq!(back.request.kick_foot, Foot::Left);
        assert!((back.params.circle_radius - 0.12).abs() < 1e-15);
        assert_eq!(back.params.kick_height, d.params.kick_height);
    }

    #[test]
    fn bad_fragments_are_refused() {
        for bad in [
            "ball=1",
            "dir=abc",
            "p.nope=3",
            "T=-1",
            "foot=middle",
            "v=9",
        ] {
            assert!(Design::from_fragment(bad).is_err(), "{bad}");
        }
    }
}
