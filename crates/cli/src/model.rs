//! `kick model`: the NAO model as URDF or JSON.

use anyhow::{Context, Result};
use clap::Args;
use kick_core::robot::urdf::{describe, to_urdf};
use kick_core::robot::{NaoVersion, RobotModel};
use std::path::PathBuf;

/// Arguments of `kick model`.
#[derive(Args, Debug)]
#[command(group(clap::ArgGroup::new("format").required(true).args(["urdf", "json", "mjcf"])))]
pub struct ModelArgs {
    /// Write the model as URDF (links with inertials, joint limits, <mimic> for RHipYawPitch,
    /// fixed l_sole/r_sole frames).
    #[arg(long)]
    pub urdf: bool,
    /// Write the model as JSON (joints, links, masses, COMs, inertias, limits, sole polygons).
    #[arg(long)]
    pub json: bool,
    /// Write the physics world as a MuJoCo model (MJCF): the robot with its sole contacts, foot
    /// solids and servos (position actuators with the physics plant's gains and force limits,
    /// back-EMF damping, rotor armature), the floor and the ball; keyframe "start" is the stand
    /// posture with the support sole at the origin.
    #[arg(long)]
    pub mjcf: bool,
    /// MJCF: ball position X,Y in the support-foot frame, m, each within ±1 m.
    #[arg(long, value_parser = crate::plan::parse_pair, allow_hyphen_values = true,
          default_value = "0.17,-0.1")]
    pub ball: [f64; 2],
    /// MJCF: the kicking foot (the other is the support foot at the origin).
    #[arg(long, default_value = "right")]
    pub foot: kick_core::Foot,
    /// MJCF: kick parameters as JSON (its stand posture and physics; see `kick defaults`).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Robot version: v6 (default) or v5.
    #[arg(long = "robot", default_value = "v6")]
    pub version: NaoVersion,
    /// Write to this file instead of stdout.
    #[arg(long, short)]
    pub output: Option<PathBuf>,
}

/// Runs `kick model`.
///
/// # Errors
/// A ball beyond ±1 m, a parameter file refused, or an output that cannot be written.
pub fn run(args: &ModelArgs) -> Result<()> {
    for (name, v) in [("x", args.ball[0]), ("y", args.ball[1])] {
        if !(v.is_finite() && v.abs() <= 1.0) {
            anyhow::bail!(
                "--ball {name} = {} m: expected a finite position within ±1 m of the support foot",
                kick_core::display::Num(v)
            );
        }
    }
    // The parameters are checked whatever the format, so that a bad file is never ignored.
    let params = crate::simulate::load_params(args.params.as_ref(), args.version)?;
    if let Some(path) = &args.output {
        crate::output::check_writable(path)?;
    }
    let model = RobotModel::nao(args.version);
    let text = if args.urdf {
        to_urdf(&model)
    } else if args.mjcf {
        let stand = kick_core::robot::posture::stand_posture(&model, &params.stand)?;
        kick_physics::mjcf::mjcf(&kick_physics::mjcf::MjcfScene {
            model: &model,
            physics: &params.physics,
            ball_radius: params.planner.ball_radius,
            ball: nalgebra::Vector2::new(args.ball[0], args.ball[1]),
            q0: &stand.q,
            support: args.foot.other(),
            upper_articulated: kick_physics::mjcf_upper_articulated(&params),
        })
    } else {
        let mut t = serde_json::to_string_pretty(&describe(&model))?;
        t.push('\n');
        t
    };
    match &args.output {
        Some(path) => std::fs::write(path, text)
            .with_context(|| format!("cannot write {}", path.display()))?,
        None => crate::output::stdout(&text)?,
    }
    Ok(())
}
