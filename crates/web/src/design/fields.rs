//! The scalar parameters the panels edit: for each its key (in the URL fragment), label, help,
//! unit and accessors, in panel order.

use super::BalanceSettings;
use kick_core::PlannerParams;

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
    /// On (1) or off (0), shown as a checkbox.
    Switch,
    /// Radians shown as degrees.
    Degree,
}

impl BalanceUnit {
    /// SI → UI.
    #[must_use]
    pub fn to_ui(self, si: f64) -> f64 {
        match self {
            Self::Millisecond => si * 1e3,
            Self::Degree => si.to_degrees(),
            Self::Number | Self::Weight | Self::Cycles | Self::Switch => si,
        }
    }

    /// UI → SI.
    #[must_use]
    pub fn from_ui(self, ui: f64) -> f64 {
        match self {
            Self::Millisecond => ui * 1e-3,
            Self::Degree => ui.to_radians(),
            Self::Number | Self::Weight | Self::Cycles | Self::Switch => ui,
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
    balance!(
        "torso_roll",
        "torso roll on one foot",
        "While on one foot the torso rolls its top towards the support foot by this angle where the support hip would otherwise work near its effort limit (planned above 0.95 ×) or the kick leg could not follow upright; the notice line says when. 0° is the paper's upright torso. 0–11.5°.",
        Degree,
        torso_roll
    ),
    BalanceField {
        key: "lqr.preview",
        label: "LQR preview",
        help: "LQR balancer: preview the known changes of the ZMP error over the horizon — the demanded ZMP's ramps and the shift the kick leg's weight makes along its planned path. Off is the paper's LQR, which meets the leg's weight only once it has moved the ZMP and lags the sideways kicks' strike-out.",
        unit: BalanceUnit::Switch,
        get: |b| if b.lqr.preview { 1.0 } else { 0.0 },
        set: |b, v| b.lqr.preview = v >= 0.5,
    },
];
