//! The design the user edits: a kick request, the planner parameters and the balance settings
//! (cycle time, preview controller, LQR), with the three ways it leaves the app — JSON files,
//! the URL fragment and eframe storage.
//!
//! Everything here is SI (m, s, rad); the UI converts to mm and degrees at its edge.

use kick_core::control::lqr::LqrParams;
use kick_core::control::preview::{PreviewGains, PreviewParams};
use kick_core::display::{Num, clip, clip_quoted, short_serde_message};
use kick_core::engine::{ControllerKind, KickParams};
use kick_core::{Foot, KickRequest, PlanError, PlannerParams};
use nalgebra::{Vector2, Vector3};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// The `format` tag of an exported design file.
pub const DESIGN_FORMAT: &str = "kick-studio-design";
/// The version of the design file and URL fragment format.
pub const DESIGN_VERSION: u32 = 1;

/// A complete kick design: what is kicked, how the planner is tuned and how the kick is balanced.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Design {
    /// The kick request (ball, direction, duration, speed, kick foot), support-foot frame.
    pub request: KickRequest,
    /// Planner parameters (given for a right-foot kick; mirrored by the planner for the left).
    #[serde(default)]
    pub params: PlannerParams,
    /// Motion cycle and controller tuning (the engine's defaults unless edited).
    #[serde(default)]
    pub balance: BalanceSettings,
}

/// The balance settings a design carries: the motion cycle ΔT and the tuning of both balancers
/// (paper Section 3.2–3.3). Everything else the engine needs takes its documented defaults
/// ([`KickParams::default`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BalanceSettings {
    /// Motion cycle ΔT, s (12 ms, the NAO V6 cycle; 10 ms for the V5).
    pub cycle_time: f64,
    /// Cart-table preview controller: Q_e, R, preview horizon N.
    pub preview: PreviewParams,
    /// LQR balancer: β of the pitch and roll pairs, Q, R, horizon k.
    pub lqr: LqrParams,
}

impl Default for BalanceSettings {
    fn default() -> Self {
        let k = KickParams::default();
        Self {
            cycle_time: k.cycle_time,
            preview: k.preview,
            lqr: k.lqr,
        }
    }
}

impl BalanceSettings {
    /// The engine parameters for `controller`: these settings, the rest at their defaults.
    #[must_use]
    pub fn kick_params(&self, controller: ControllerKind) -> KickParams {
        // The servo delay (and the estimator's model of it) keeps its duration at this cycle
        // time ([`KickParams::with_cycle_time`]); the horizons are the ones set here.
        KickParams {
            controller,
            preview: self.preview,
            lqr: self.lqr,
            ..KickParams::default().with_cycle_time(self.cycle_time)
        }
    }

    /// A new cycle time `dt` (s) with both balancers' horizons rescaled to keep their durations
    /// (what the UI does when ΔT is edited).
    #[must_use]
    pub fn with_cycle_time(&self, dt: f64) -> Self {
        let scaled = KickParams {
            cycle_time: self.cycle_time,
            preview: self.preview,
            lqr: self.lqr,
            ..KickParams::default()
        }
        .with_cycle_time(dt);
        Self {
            cycle_time: dt,
            preview: scaled.preview,
            lqr: scaled.lqr,
        }
    }

    /// Checks the settings with the engine's own checks: the cycle time and the LQR tuning as
    /// [`KickParams::validate`] does, the preview tuning by designing its gains (DARE) at the
    /// default COM height.
    ///
    /// # Errors
    /// The engine's message naming the first bad value and the valid range.
    pub fn validate(&self) -> Result<(), DesignError> {
        let params = self.kick_params(ControllerKind::Preview);
        params
            .validate()
            .map_err(|e| DesignError::Balance(e.to_string()))?;
        PreviewGains::design(self.cycle_time, params.stand.com_height, &self.preview)
            .map_err(|e| DesignError::Balance(e.to_string()))?;
        Ok(())
    }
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
    /// A balance setting is out of range for the engine.
    #[error("the balance settings are invalid: {0}")]
    Balance(String),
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
    /// The engine parameters of this design with `controller`: its planner parameters as edited
    /// (their defaults already come from the stand, so the engine does not derive them again),
    /// its cycle time and balancer tuning, the engine's defaults for the rest.
    #[must_use]
    pub fn kick_params(&self, controller: ControllerKind) -> KickParams {
        KickParams {
            planner: self.params,
            derive_planner_geometry: false,
            ..self.balance.kick_params(controller)
        }
    }

    /// Checks the request and the parameters with the engine's own validation.
    ///
    /// # Errors
    /// The engine's [`PlanError`] naming the first bad value.
    pub fn validate(&self) -> Result<(), DesignError> {
        self.request.validate()?;
        self.params.validate()?;
        self.balance.validate()?;
        Ok(())
    }

    /// Checks an edit of `accepted` (a design already checked): the request and the planner
    /// parameters always, the balance settings only when they changed, since their check designs
    /// the preview gains (a DARE) and a designer drag proposes an edit every frame.
    ///
    /// # Errors
    /// As [`Design::validate`].
    pub fn validate_edit(&self, accepted: &Self) -> Result<(), DesignError> {
        self.request.validate()?;
        self.params.validate()?;
        if self.balance != accepted.balance {
            self.balance.validate()?;
        }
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
        Self::from_json_noted(text).map(|(design, _)| design)
    }

    /// Reads a design file as [`Design::from_json`] does, and says what was read differently
    /// from what the file says: a direction beyond ±180° is read as the direction it points in
    /// ([`normalised_angle`]).
    ///
    /// # Errors
    /// [`DesignError`] saying what is wrong.
    pub fn from_json_noted(text: &str) -> Result<(Self, Option<String>), DesignError> {
        if text.len() > MAX_DESIGN_BYTES {
            return Err(DesignError::Json(format!(
                "{} bytes, more than the {MAX_DESIGN_BYTES} a design file may have (one takes about 2 kB)",
                text.len()
            )));
        }
        let value: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| DesignError::Json(clip_quoted(&e.to_string(), 40)))?;
        if let Some(found) = value.get("format").and_then(serde_json::Value::as_str)
            && found != DESIGN_FORMAT
        {
            return Err(DesignError::Format {
                found: clip(found, 40),
            });
        }
        if let Some(found) = value.get("version").and_then(serde_json::Value::as_u64)
            && found != u64::from(DESIGN_VERSION)
        {
            return Err(DesignError::Version {
                found: u32::try_from(found).unwrap_or(u32::MAX),
            });
        }
        let file: DesignFile = serde_path_to_error::deserialize(value).map_err(|e| {
            let path = clip(&e.path().to_string(), 80);
            let why = short_serde_message(&e.into_inner().to_string(), "a file the app saved");
            DesignError::Json(format!("{path}: {why}"))
        })?;
        let mut design = file.design;
        let given = design.request.direction;
        design.request.direction = normalised_angle(given);
        let note = (design.request.direction.to_bits() != given.to_bits()).then(|| {
            format!(
                "its direction {}° was read as {}°, the direction it points in",
                Num(given.to_degrees()),
                Num(design.request.direction.to_degrees())
            )
        });
        design.validate()?;
        Ok((design, note))
    }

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

/// `angle` (rad) wrapped into (−π, π]: the direction a person reads (−180° … 180°] for any
/// finite angle, so that 15 rad reads 139.4° and 1000° reads −80°. Non-finite angles are
/// returned as they are (validation refuses them).
#[must_use]
pub fn normalised_angle(angle: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    if !angle.is_finite() || (angle > -PI && angle <= PI) {
        return angle;
    }
    let wrapped = (angle + PI).rem_euclid(TAU) - PI;
    if wrapped <= -PI {
        wrapped + TAU
    } else {
        wrapped
    }
}

/// The longest design file read, bytes.
pub const MAX_DESIGN_BYTES: usize = 1 << 20;
/// The longest URL fragment read, characters (every parameter changed takes about 700).
pub const MAX_FRAGMENT_CHARS: usize = 8192;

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

/// How a parameter is shown in the UI.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// Metres shown as millimetres.
    Millimetre,
    /// Metres per second, shown as is.
    MetrePerSecond,
    /// A share (0 … 1), shown in per cent.
    Percent,
}

impl Unit {
    /// SI → UI.
    #[must_use]
    pub fn to_ui(self, si: f64) -> f64 {
        match self {
            Self::Millimetre => si * 1e3,
            Self::MetrePerSecond => si,
            Self::Percent => si * 1e2,
        }
    }

    /// UI → SI.
    #[must_use]
    pub fn from_ui(self, ui: f64) -> f64 {
        match self {
            Self::Millimetre => ui * 1e-3,
            Self::MetrePerSecond => ui,
            Self::Percent => ui * 1e-2,
        }
    }

    /// The UI suffix.
    #[must_use]
    pub fn suffix(self) -> &'static str {
        match self {
            Self::Millimetre => " mm",
            Self::MetrePerSecond => " m/s",
            Self::Percent => " %",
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
        "retract_share_max",
        "retraction max",
        "Largest share of T the retraction r4 → r5 may take (the paper's 4‖r5 − r4‖/v is capped \
         here; the original engine used a third).",
        Percent,
        retract_share_max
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
    scalar!(
        "strike_out_dx",
        "r1 edit x",
        "Direct edit of r1 (strike-out): its offset from the constructed point (right-foot kick frame; drag r1 in the designer, 0 = as constructed).",
        Millimetre,
        strike_out_offset.x
    ),
    scalar!(
        "strike_out_dy",
        "r1 edit y",
        "Direct edit of r1 (strike-out): its offset from the constructed point (right-foot kick frame).",
        Millimetre,
        strike_out_offset.y
    ),
    scalar!(
        "swing_out_dx",
        "r4 edit x",
        "Direct edit of r4 (swing-out): its offset from the constructed point (right-foot kick frame; drag r4 in the designer).",
        Millimetre,
        swing_out_offset.x
    ),
    scalar!(
        "swing_out_dy",
        "r4 edit y",
        "Direct edit of r4 (swing-out): its offset from the constructed point (right-foot kick frame).",
        Millimetre,
        swing_out_offset.y
    ),
    scalar!(
        "end_dx",
        "r5 edit x",
        "Direct edit of r5 (the end pose, from which the foot is lowered to its start): its offset (drag r5 in the designer or the side view).",
        Millimetre,
        end_offset.x
    ),
    scalar!(
        "end_dy",
        "r5 edit y",
        "Direct edit of r5 (the end pose): its offset (right-foot kick frame).",
        Millimetre,
        end_offset.y
    ),
    scalar!(
        "end_dz",
        "r5 edit z",
        "Direct edit of r5 (the end pose): its height offset above start + end raise (drag r5 in the side view).",
        Millimetre,
        end_offset.z
    ),
];

/// How a balance setting is shown in the UI.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BalanceUnit {
    /// Seconds shown as milliseconds.
    Millisecond,
    /// A plain number.
    Number,
    /// A weight, shown in scientific notation.
    Weight,
    /// A whole number of motion cycles.
    Cycles,
}

impl BalanceUnit {
    /// SI → UI.
    #[must_use]
    pub fn to_ui(self, si: f64) -> f64 {
        match self {
            Self::Millisecond => si * 1e3,
            Self::Number | Self::Weight | Self::Cycles => si,
        }
    }

    /// UI → SI.
    #[must_use]
    pub fn from_ui(self, ui: f64) -> f64 {
        match self {
            Self::Millisecond => ui * 1e-3,
            Self::Number | Self::Weight | Self::Cycles => ui,
        }
    }
}

/// One balance setting: its key (`b.KEY` in the URL fragment), label, help, unit and accessors.
pub struct BalanceField {
    /// Key in the URL fragment.
    pub key: &'static str,
    /// Label in the parameters panel.
    pub label: &'static str,
    /// Tooltip.
    pub help: &'static str,
    /// UI unit.
    pub unit: BalanceUnit,
    /// Reads the value (SI; cycles as a whole number).
    pub get: fn(&BalanceSettings) -> f64,
    /// Writes the value (SI; cycles are rounded to a whole number ≥ 0).
    pub set: fn(&mut BalanceSettings, f64),
}

/// A horizon in cycles as f64 (exact below 2⁵³).
#[allow(clippy::cast_precision_loss)]
fn cycles_to_f64(n: usize) -> f64 {
    n as f64
}

/// A whole number of cycles from f64: rounded, at least 0, at most 10⁶ (the engine refuses
/// horizons far below that; the cap only keeps the conversion exact).
#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
fn cycles_from_f64(v: f64) -> usize {
    if v.is_finite() {
        v.round().clamp(0.0, 1e6) as usize
    } else {
        0
    }
}

macro_rules! balance {
    ($key:literal, $label:literal, $help:literal, $unit:ident, $($path:tt)+) => {
        BalanceField {
            key: $key,
            label: $label,
            help: $help,
            unit: BalanceUnit::$unit,
            get: |b| b.$($path)+,
            set: |b, v| b.$($path)+ = v,
        }
    };
}

/// Every balance setting the UI edits, in panel order.
pub const BALANCE_FIELDS: &[BalanceField] = &[
    balance!(
        "cycle",
        "cycle time ΔT",
        "Motion cycle of the engine: 12 ms on the NAO V6, 10 ms on the V5. The preview and LQR gains are designed for it; editing it rescales both horizons (and the servo delay) to keep their durations. 2–30 ms: where the default kick balances with both balancers.",
        Millisecond,
        cycle_time
    ),
    balance!(
        "preview.q",
        "preview Q",
        "Preview controller (Section 3.3, Kajita 2003): weight of the squared ZMP error, 1/m².",
        Weight,
        preview.q_error
    ),
    balance!(
        "preview.r",
        "preview R",
        "Preview controller: weight of the squared COM jerk, s⁶/m². Smaller tracks the demanded ZMP more tightly with more jerk.",
        Weight,
        preview.r_jerk
    ),
    BalanceField {
        key: "preview.n",
        label: "preview N",
        help: "Preview horizon: how many future cycles of the demanded ZMP the controller looks ahead (1 … 2000).",
        unit: BalanceUnit::Cycles,
        get: |b| cycles_to_f64(b.preview.horizon),
        set: |b, v| b.preview.horizon = cycles_from_f64(v),
    },
    balance!(
        "lqr.beta_pitch",
        "LQR β pitch",
        "LQR balancer (Section 3.2): AnklePitch change = β · HipPitch change of the support leg's pitch pair. −1 keeps the torso's orientation.",
        Number,
        lqr.beta_pitch
    ),
    balance!(
        "lqr.beta_roll",
        "LQR β roll",
        "LQR balancer: AnkleRoll change = β · HipRoll change of the roll pair.",
        Number,
        lqr.beta_roll
    ),
    balance!(
        "lqr.q",
        "LQR Q (ZMP error)",
        "LQR balancer: weight of the squared ZMP error, 1/m².",
        Weight,
        lqr.q_error
    ),
    balance!(
        "lqr.q_rate",
        "LQR Q (pair rate)",
        "LQR balancer: weight of the squared pair angular velocities, s²/rad².",
        Weight,
        lqr.q_rate
    ),
    balance!(
        "lqr.q_acc",
        "LQR Q (pair acc.)",
        "LQR balancer: weight of the squared pair angular accelerations, s⁴/rad².",
        Weight,
        lqr.q_acceleration
    ),
    balance!(
        "lqr.r",
        "LQR R (pair jerk)",
        "LQR balancer: weight of the squared pair jerks (the controls), s⁶/rad².",
        Weight,
        lqr.r_jerk
    ),
    BalanceField {
        key: "lqr.k",
        label: "LQR horizon k",
        help: "LQR balancer: horizon of the finite-horizon Riccati recursion, cycles. Below about 35 the receding-horizon gain destabilises the ZMP model.",
        unit: BalanceUnit::Cycles,
        get: |b| cycles_to_f64(b.lqr.horizon),
        set: |b, v| b.lqr.horizon = cycles_from_f64(v),
    },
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
    fn balance_settings_travel_with_the_design() {
        let mut d = Design::default();
        d.balance.cycle_time = 0.010;
        d.balance.preview.r_jerk = 3e-8;
        d.balance.lqr.horizon = 60;
        d.balance.lqr.beta_roll = -0.8;
        let text = d.to_fragment();
        assert!(text.contains("b.cycle=10"), "{text}");
        assert!(text.contains("b.lqr.k=60"), "{text}");
        assert!(!text.contains("b.preview.n"), "{text}");
        let back = Design::from_fragment(&text).unwrap();
        assert_eq!(back.balance.lqr.horizon, 60);
        assert!((back.balance.cycle_time - 0.010).abs() < 1e-15);
        assert!((back.balance.preview.r_jerk - 3e-8).abs() < 1e-20);
        assert!((back.balance.lqr.beta_roll + 0.8).abs() < 1e-15);
        assert_eq!(Design::from_json(&d.to_json()).unwrap(), d);
        // The engine parameters carry them.
        let k = d.balance.kick_params(ControllerKind::Lqr);
        assert_eq!(k.controller, ControllerKind::Lqr);
        assert_eq!(k.lqr, d.balance.lqr);
        assert_eq!(k.preview, d.balance.preview);
        assert!((k.cycle_time - 0.010).abs() < 1e-15);
        // Older files without balance settings read with the defaults.
        let old = r#"{"format":"kick-studio-design","version":1,"design":{"request":{"ball":[0.17,-0.05],"direction":0.0,"duration":1.2,"speed":1.0,"kick_foot":"right"}}}"#;
        assert_eq!(
            Design::from_json(old).unwrap().balance,
            BalanceSettings::default()
        );
    }

    #[test]
    fn bad_balance_settings_are_refused_with_the_engine_reason() {
        let mut d = Design::default();
        d.balance.cycle_time = 0.2;
        let e = d.validate().unwrap_err();
        assert!(e.to_string().contains("cycle_time"), "{e}");
        let mut d = Design::default();
        d.balance.preview.r_jerk = 0.0;
        let e = d.validate().unwrap_err();
        assert!(e.to_string().contains("r_jerk"), "{e}");
        let mut d = Design::default();
        d.balance.lqr.horizon = 0;
        assert!(d.validate().is_err());
        // An edit is checked where it changes the design.
        let accepted = Design::default();
        let mut edit = accepted;
        edit.balance.lqr.horizon = 0;
        assert!(edit.validate_edit(&accepted).is_err());
        edit = accepted;
        edit.request.duration = -1.0;
        assert!(edit.validate_edit(&accepted).is_err());
        edit = accepted;
        edit.request.ball.x += 0.01;
        assert!(edit.validate_edit(&accepted).is_ok());
        for bad in ["b.nope=1", "b.lqr.k=2.5", "b.preview.n=-3", "b.cycle=0"] {
            assert!(Design::from_fragment(bad).is_err(), "{bad}");
        }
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

    #[test]
    fn directions_are_read_as_the_angle_they_point_in() {
        use std::f64::consts::PI;
        let deg = |d: f64| normalised_angle(d.to_radians()).to_degrees();
        assert!((deg(1000.0) - (-80.0)).abs() < 1e-9);
        assert!((deg(180.0) - 180.0).abs() < 1e-9);
        assert!((deg(-180.0) - 180.0).abs() < 1e-9);
        assert!((deg(540.0) - 180.0).abs() < 1e-9);
        assert!((deg(-190.0) - 170.0).abs() < 1e-9);
        assert!((deg(25.0) - 25.0).abs() < 1e-12);
        assert!(normalised_angle(f64::NAN).is_nan());
        // 15 rad in a file is 859.4°, the direction 139.4°.
        assert!((normalised_angle(15.0).to_degrees() - 139.4).abs() < 0.05);
        let mut file = Design::default();
        file.request.direction = 15.0;
        let text = file.to_json();
        let read = Design::from_json(&text).unwrap();
        assert!((read.request.direction - normalised_angle(15.0)).abs() < 1e-12);
        assert!(read.request.direction.abs() <= PI);
        // The URL: dir=1000 is −80°.
        let link = Design::from_fragment("dir=1000").unwrap();
        assert!((link.request.direction.to_degrees() + 80.0).abs() < 1e-9);
        assert!(Design::from_fragment("dir=1e9").is_err());
    }
}
