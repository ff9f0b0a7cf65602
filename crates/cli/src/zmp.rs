//! `kick zmp`: the inverse-dynamics ZMP and its derivatives for joint states given as JSON.

use anyhow::{Context, Result, anyhow, bail};
use clap::Args;
use kick_core::Foot;
use kick_core::display::{Num, clip, closest};
use kick_core::dynamics::{
    DOF_JOINTS, JointState, ZmpDerivatives, ZmpResult, ZmpWorkspace, zmp_with_derivatives,
};
use kick_core::robot::{JointId, Joints, RobotModel};
use serde_json::{Map, Value, json};
use std::io::Read;
use std::path::PathBuf;

/// Arguments of `kick zmp`.
#[derive(Args, Debug)]
pub struct ZmpArgs {
    /// JSON file with one state or a list of states (`-` or nothing: standard input). A state is
    /// {"support": "left"|"right", "q": {joint: rad}, "qd": {joint: rad/s}, "qdd": {joint: rad/s²}};
    /// missing joints are 0, RHipYawPitch (if given) must equal LHipYawPitch; |q| ≤ 10 rad,
    /// |qd| ≤ 1000 rad/s, |qdd| ≤ 1e5 rad/s²; at most 100 000 states and 64 MiB. Without a
    /// positive vertical ground force there is no ZMP: `zmp` and its derivatives are null and
    /// `zmp_absent` says why.
    pub file: Option<PathBuf>,
    /// Robot version: v6 (default) or v5 (masses, inertias and head differ).
    #[arg(long = "robot", default_value = "v6")]
    pub robot: kick_core::robot::NaoVersion,
}

/// The largest input read, bytes (a state takes about 1 kB).
pub const MAX_INPUT_BYTES: u64 = 64 << 20;
/// The most states in one input.
pub const MAX_STATES: usize = 100_000;
/// Largest |angle| accepted, rad.
pub const MAX_ANGLE: f64 = 10.0;
/// Largest |velocity| accepted, rad/s (the NAO's joints reach about 8 rad/s).
pub const MAX_VELOCITY: f64 = 1e3;
/// Largest |acceleration| accepted, rad/s².
pub const MAX_ACCELERATION: f64 = 1e5;

/// Parses one joint map (`field` names it in messages; `limit` bounds |value|).
fn joints(value: Option<&Value>, field: &str, limit: f64, unit: &str) -> Result<Joints> {
    let mut out = Joints::ZERO;
    let Some(value) = value else {
        return Ok(out);
    };
    let map = value.as_object().ok_or_else(|| {
        anyhow!(
            "{field} must be an object {{joint name: number}}, got {}",
            clip(&value.to_string(), 40)
        )
    })?;
    let mut has_right = None;
    for (name, v) in map {
        let joint = JointId::from_name(name).ok_or_else(|| {
            let names: Vec<&str> = JointId::ALL.iter().map(|j| j.name()).collect();
            let hint =
                closest(name, &names).map_or(String::new(), |c| format!("did you mean {c}? "));
            anyhow!(
                "{field}: unknown joint {:?}; {hint}(Aldebaran's names, e.g. LKneePitch; all 24: \
                 `kick model --json`)",
                clip(name, 40)
            )
        })?;
        let x = v.as_f64().ok_or_else(|| {
            anyhow!(
                "{field}.{name} must be a number, got {}",
                clip(&v.to_string(), 40)
            )
        })?;
        if !(x.is_finite() && x.abs() <= limit) {
            bail!(
                "{field}.{name} = {} {unit}: expected |value| ≤ {} {unit}",
                Num(x),
                Num(limit)
            );
        }
        out[joint] = x;
        if joint == JointId::RHipYawPitch {
            has_right = Some(x);
        }
    }
    match has_right {
        Some(r) if (r - out[JointId::LHipYawPitch]).abs() > 1e-9 => bail!(
            "{field}.RHipYawPitch = {r} differs from {field}.LHipYawPitch = {}: the two joints share one motor (omit RHipYawPitch or give the same value)",
            out[JointId::LHipYawPitch]
        ),
        _ => out.couple_hip_yaw_pitch(),
    }
    Ok(out)
}

/// Parses one state object (`at` locates it in messages).
fn state(value: &Value, at: &str) -> Result<(Foot, JointState)> {
    let obj = value
        .as_object()
        .ok_or_else(|| anyhow!("{at} must be an object with support, q, qd, qdd"))?;
    for key in obj.keys() {
        if !matches!(key.as_str(), "support" | "q" | "qd" | "qdd") {
            bail!(
                "{at}: unknown field {:?} (expected support, q, qd, qdd)",
                clip(key, 40)
            );
        }
    }
    let support = obj
        .get("support")
        .and_then(Value::as_str)
        .ok_or_else(|| anyhow!("{at}.support must be \"left\" or \"right\""))?
        .parse::<Foot>()
        .map_err(|e| anyhow!("{at}.support: {e}"))?;
    Ok((
        support,
        JointState {
            q: joints(obj.get("q"), &format!("{at}.q"), MAX_ANGLE, "rad")?,
            qd: joints(obj.get("qd"), &format!("{at}.qd"), MAX_VELOCITY, "rad/s")?,
            qdd: joints(
                obj.get("qdd"),
                &format!("{at}.qdd"),
                MAX_ACCELERATION,
                "rad/s²",
            )?,
        },
    ))
}

fn per_dof(d: &[nalgebra::Vector2<f64>]) -> Value {
    let mut m = Map::new();
    for (j, v) in DOF_JOINTS.iter().zip(d) {
        m.insert(j.name().to_owned(), json!([v.x, v.y]));
    }
    Value::Object(m)
}

fn output(support: Foot, r: &ZmpResult, d: &ZmpDerivatives) -> Value {
    let mut out = json!({
        "support": support,
        "zmp": r.zmp.map(|p| [p.x, p.y]),
        "force": [r.force.x, r.force.y, r.force.z],
        "moment": [r.moment.x, r.moment.y, r.moment.z],
        "com": [r.com.x, r.com.y, r.com.z],
        "zmp_cart_table": [r.zmp_cart_table.x, r.zmp_cart_table.y],
    });
    if let Value::Object(map) = &mut out {
        if r.zmp.is_some() {
            map.insert("d_zmp_d_q".to_owned(), per_dof(&d.d_q));
            map.insert("d_zmp_d_qd".to_owned(), per_dof(&d.d_qd));
            map.insert("d_zmp_d_qdd".to_owned(), per_dof(&d.d_qdd));
        } else {
            // No ZMP, hence no derivatives: say why instead of writing zeros.
            for key in ["d_zmp_d_q", "d_zmp_d_qd", "d_zmp_d_qdd"] {
                map.insert(key.to_owned(), Value::Null);
            }
            map.insert(
                "zmp_absent".to_owned(),
                json!(format!(
                    "the vertical ground force f_z = {} N is not positive: the feet would leave \
                     the ground, so no ZMP (and no derivative of it) exists",
                    Num(r.force.z)
                )),
            );
        }
    }
    out
}

/// The output of `kick zmp` for input `text` (one state or a list of states) on robot
/// `version`: what the command writes, before the numbers are cleaned.
///
/// # Errors
/// Not JSON, too many states, a state malformed, unknown or out of range (naming the field).
pub fn evaluate(text: &str, version: kick_core::robot::NaoVersion) -> Result<Value> {
    let value: Value = serde_json::from_str(text).context("input is not valid JSON")?;
    let model = RobotModel::nao(version);
    let mut ws = ZmpWorkspace::new(&model);
    let mut d = ZmpDerivatives::default();
    let mut eval = |v: &Value, at: &str| -> Result<Value> {
        let (support, s) = state(v, at)?;
        let r = zmp_with_derivatives(&model, &mut ws, support, &s, &mut d)
            .map_err(|e| anyhow!("{at}: {e}"))?;
        Ok(output(support, &r, &d))
    };
    let result = match &value {
        Value::Array(items) if items.len() > MAX_STATES => {
            bail!("{} states: at most {MAX_STATES} in one input", items.len())
        }
        Value::Array(items) => {
            let mut out = Vec::with_capacity(items.len());
            for (i, v) in items.iter().enumerate() {
                out.push(eval(v, &format!("[{i}]"))?);
            }
            Value::Array(out)
        }
        v => eval(v, "state")?,
    };
    Ok(result)
}

/// Runs `kick zmp`.
///
/// # Errors
/// Unreadable input, bad JSON, unknown joint names, non-finite values (each naming the field).
pub fn run(args: &ZmpArgs) -> Result<()> {
    let mut text = String::new();
    let limit = MAX_INPUT_BYTES + 1;
    match &args.file {
        Some(p) if p.as_os_str() != "-" => std::fs::File::open(p)
            .and_then(|f| f.take(limit).read_to_string(&mut text))
            .with_context(|| format!("cannot read {}", p.display()))?,
        _ => std::io::stdin()
            .take(limit)
            .read_to_string(&mut text)
            .context("cannot read standard input")?,
    };
    if text.len() as u64 > MAX_INPUT_BYTES {
        bail!("the input is larger than {MAX_INPUT_BYTES} bytes");
    }
    let result = evaluate(&text, args.robot)?;
    crate::output::line(&crate::output::json_line(&result)?)?;
    Ok(())
}
