//! The design the user edits: a kick request, the planner parameters and the balance settings
//! (cycle time, preview controller, LQR), with the three ways it leaves the app — JSON files,
//! the URL fragment and eframe storage.
//!
//! Everything here is SI (m, s, rad); the UI converts to mm and degrees at its edge.
//!
//! - [`fields`]: the scalar parameters the panels edit (key, label, help, unit, accessors);
//! - [`fragment`]: the design as a URL fragment.

use kick_core::control::lqr::LqrParams;
use kick_core::control::preview::{PreviewGains, PreviewParams};
use kick_core::display::{Num, clip, clip_quoted, short_serde_message};
use kick_core::engine::{ControllerKind, KickParams};
use kick_core::{Foot, KickRequest, PlanError, PlannerParams};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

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

/// The balance settings a design carries: the motion cycle ΔT, the tuning of both balancers
/// (paper Section 3.2–3.3) and the torso's roll on one foot. Everything else the engine needs takes its documented defaults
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
    /// The torso's roll over the support foot while on one foot, rad
    /// ([`KickParams::torso_roll`]; 0 is the paper's upright torso).
    pub torso_roll: f64,
}

impl Default for BalanceSettings {
    fn default() -> Self {
        let k = KickParams::default();
        Self {
            cycle_time: k.cycle_time,
            preview: k.preview,
            lqr: k.lqr,
            torso_roll: k.torso_roll,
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
            torso_roll: self.torso_roll,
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
            torso_roll: self.torso_roll,
        }
    }

    /// Checks the settings with the engine's own checks: the cycle time, the torso roll and the
    /// LQR tuning as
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

/// The kick-foot start r0 for `foot` as the planner will use it (the parameters are given for
/// a right-foot kick and mirrored for the left).
#[must_use]
pub fn start_for(params: &PlannerParams, foot: Foot) -> Vector3<f64> {
    match foot {
        Foot::Right => params.start,
        Foot::Left => params.mirrored().start,
    }
}

mod fields;
mod fragment;

pub use fields::{BALANCE_FIELDS, BalanceField, BalanceUnit, PARAM_FIELDS, ParamField, Unit};

#[cfg(test)]
#[allow(clippy::float_cmp)] // round trips must be exact
mod tests {
    use super::*;
    use nalgebra::Vector2;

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
        d.balance.lqr.preview = false;
        let text = d.to_fragment();
        assert!(text.contains("b.cycle=10"), "{text}");
        assert!(text.contains("b.lqr.k=60"), "{text}");
        assert!(text.contains("b.lqr.preview=0"), "{text}");
        // A switch reads 0 or 1 and nothing else.
        let on = Design::from_fragment(&text.replace("b.lqr.preview=0", "b.lqr.preview=1"));
        assert!(on.unwrap().balance.lqr.preview);
        let e = Design::from_fragment(&text.replace("b.lqr.preview=0", "b.lqr.preview=0.5"))
            .unwrap_err();
        assert!(e.to_string().contains("0 (off) or 1 (on)"), "{e}");
        assert!(!text.contains("b.preview.n"), "{text}");
        let back = Design::from_fragment(&text).unwrap();
        assert_eq!(back.balance.lqr.horizon, 60);
        assert!(!back.balance.lqr.preview);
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
        // The torso roll travels in degrees and reaches the engine in radians; beyond the
        // engine's 0 … 0.2 rad it is refused with the engine's reason.
        let upright = Design::from_fragment(&format!("{text}&b.torso_roll=0")).unwrap();
        assert_eq!(upright.balance.torso_roll, 0.0);
        assert_eq!(
            upright
                .balance
                .kick_params(ControllerKind::Preview)
                .torso_roll,
            0.0
        );
        let five = Design::from_fragment(&format!("{text}&b.torso_roll=5")).unwrap();
        assert!((five.balance.torso_roll - 5f64.to_radians()).abs() < 1e-15);
        assert!(five.to_fragment().contains("b.torso_roll=5"));
        let e = Design::from_fragment(&format!("{text}&b.torso_roll=20")).unwrap_err();
        assert!(e.to_string().contains("torso_roll"), "{e}");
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
