//! "A simulated kick": the time series that the 3D animation, the timeline and the plots consume.
//!
//! This module is the seam between the app and the engine's balanced-kick simulation.
//! [`simulate`] runs the engine against the chosen plant ([`PlantChoice`]: the physics world of
//! `kick-physics`, or the servo model) for the chosen [`Controller`] (and the other one for an
//! overlay) and converts each result to a [`SimulatedKick`] ([`from_simulation`]); on the physics
//! plant every sample also carries the world ([`WorldView`]: ball, measured centre of pressure,
//! the torso where the physics has it) and the run the physics verdicts. If the
//! engine refuses a kick, the series fall back to a **kinematic preview** of the plan
//! ([`kinematic_preview`]), labelled as such: the torso moved by interpolation from the stand
//! posture to the engine's lean posture and held there, the kick foot on the planned spline, the
//! legs from `stance_ik`, and as ZMPs the static COM projection and the cart-table ZMP
//! p = c − (c_z/g)·c̈ (paper eq. 17) by finite differences. Nothing balances in the preview.
//!
//! Frames: everything is in the support-foot frame of the support foot (origin on the ground
//! below the support ankle, x forward, y left, z up), SI units.

use kick_core::Foot;
use kick_core::robot::posture::lean_target;
use kick_core::robot::{
    JointId, Joints, Pose, PostureError, RobotModel, Stance, StandParams, lean_posture,
    stand_posture,
};
use kick_core::sim::world::PhysicsSummary;
use nalgebra::{Vector2, Vector3};
use serde::Serialize;
use std::fmt::Write as _;

mod job;
mod preview;

pub use job::{SimulationJob, from_simulation, simulate};
pub use preview::kinematic_preview;

/// Gravity, m/s².
pub const GRAVITY: f64 = 9.81;
/// Sample period of the kinematic preview, s.
pub const PREVIEW_DT: f64 = 0.01;
/// Time the preview takes to shift the torso from the stand to the lean posture (and back), s.
/// A choice of the preview, not of the engine.
pub const PREVIEW_SHIFT: f64 = 0.8;
/// Time the preview takes to lower the kick foot from r5 back to r0 after the spline, s.
pub const PREVIEW_LOWER: f64 = 0.25;
/// Rest before and after the motion, so that the plots show the steady states, s.
pub const PREVIEW_REST: f64 = 0.2;

/// The balance controller of a simulation (paper Sections 3.2 and 3.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, serde::Deserialize, Default)]
pub enum Controller {
    /// Cart-table preview controller (Section 3.3).
    #[default]
    Preview,
    /// LQR on the coupled hip/ankle joint pairs (Section 3.2).
    Lqr,
}

impl Controller {
    /// Both controllers, in UI order.
    pub const ALL: [Self; 2] = [Self::Preview, Self::Lqr];

    /// Name for the UI.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::Preview => "cart-table preview",
            Self::Lqr => "LQR",
        }
    }
}

/// Where a [`SimulatedKick`] comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunSource {
    /// Kinematic replay of the plan; no balance simulation.
    KinematicPreview,
    /// The engine's balanced-kick simulation with this controller.
    Simulation(Controller),
}

impl RunSource {
    /// The label the UI shows next to every view of the series.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::KinematicPreview => {
                "kinematic preview (the balance simulation refused this kick)"
            }
            Self::Simulation(Controller::Preview) => "simulation: cart-table preview controller",
            Self::Simulation(Controller::Lqr) => "simulation: LQR controller",
        }
    }

    /// The short name of the source (the controller's name; "kinematic preview").
    #[must_use]
    pub const fn short_label(self) -> &'static str {
        match self {
            Self::KinematicPreview => "kinematic preview",
            Self::Simulation(c) => c.label(),
        }
    }

    /// Whether the series come from a balance simulation.
    #[must_use]
    pub const fn is_simulation(self) -> bool {
        matches!(self, Self::Simulation(_))
    }
}

/// A named phase of the kick motion.
#[derive(Clone, Debug, PartialEq)]
pub struct Phase {
    /// Name for the UI.
    pub name: &'static str,
    /// Start time, s.
    pub start: f64,
    /// End time, s.
    pub end: f64,
}

/// One instant of a simulated kick (support-foot frame, SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSample {
    /// Time, s.
    pub t: f64,
    /// Joint angles of the robot (q_true in a simulation), rad.
    pub q: Joints,
    /// Whole-body COM, m.
    pub com: Vector3<f64>,
    /// The ZMP on the ground (zmp_true in a simulation; the static COM projection in the preview), m.
    pub zmp: Vector2<f64>,
    /// The ZMP of the cart-table model, c − (c_z/g)·c̈, m.
    pub zmp_cart_table: Vector2<f64>,
    /// The estimated ZMP (simulation only), m.
    pub zmp_est: Option<Vector2<f64>>,
    /// The ZMP reference (simulation only), m.
    pub zmp_ref: Option<Vector2<f64>>,
    /// Commanded kick-foot sole origin, m.
    pub kick_sole: Vector3<f64>,
    /// Commanded kick-foot speed, m/s.
    pub foot_speed: f64,
    /// The leg IK had to clamp a joint to its limit: the kick foot is not exactly at
    /// `kick_sole` (or not flat).
    pub ik_clamped: bool,
    /// Both feet are on the ground (the support polygon is then
    /// [`SimulatedKick::double_support_polygon`]).
    pub double_support: bool,
    /// The physics world (physics plant only).
    pub world: Option<WorldView>,
}

/// The physics world at one sample (support-foot frame at the start = the world frame, SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldView {
    /// The measured centre of pressure (`None` while the ground carries almost nothing), m.
    pub cop: Option<Vector2<f64>>,
    /// The ball centre, m.
    pub ball: Vector3<f64>,
    /// The torso's pose in the world: where the physics has the robot (its support foot may have
    /// slipped, tilted or fallen).
    pub torso: Pose,
    /// Vertical ground force, N.
    pub ground_force: f64,
}

/// The simulated robot a design runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, serde::Deserialize, Default)]
pub enum PlantChoice {
    /// Rigid-body physics (rapier): contacts, torque-limited servos, the ball; every verdict at
    /// every 1 ms substep.
    #[default]
    Physics,
    /// The servo model: the support sole welded to the floor, the ZMP judged at the cycles.
    Servo,
}

impl PlantChoice {
    /// Both plants, in UI order.
    pub const ALL: [Self; 2] = [Self::Physics, Self::Servo];

    /// Name for the UI.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::Physics => "physics",
            Self::Servo => "servo model",
        }
    }

    /// What the plant is, for a tooltip.
    #[must_use]
    pub const fn help(self) -> &'static str {
        match self {
            Self::Physics => {
                "Rigid-body physics (rapier): a free robot on its sole contacts, servos with the \
                 NAO's torque and speed limits, foot collisions and a ball that flies. Every \
                 verdict is taken at every 1 ms substep. About 100× the servo model's cost: the \
                 result follows an edit after a second or two."
            }
            Self::Servo => {
                "The servo model: the support sole welded to the floor, joints following their \
                 commands through delay, lag and velocity limit, the ZMP judged at the 12 ms \
                 cycles. Fast, but it cannot tip, slip, collide or exceed a torque, and the ball \
                 does not move."
            }
        }
    }
}

/// A simulated kick: everything the animation, timeline and plots show.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulatedKick {
    /// Preview or simulation.
    pub source: RunSource,
    /// The plant simulated (`None`: the kinematic preview).
    pub plant: Option<PlantChoice>,
    /// The simulation's digest ([`kick_core::sim::Simulation::digest`]; `None`: the preview).
    pub digest: Option<u64>,
    /// The physics verdicts (physics plant only).
    pub physics: Option<PhysicsSummary>,
    /// The ball's path until it rests (physics plant only; beyond the last sample while it still
    /// rolls), m.
    pub ball_path: Vec<Vector3<f64>>,
    /// A one-line summary (simulation: balanced, margins, tracking) or why the simulation was
    /// not available.
    pub note: Option<String>,
    /// The support foot (the frame of every position).
    pub support: Foot,
    /// Samples at increasing times, the first at t = 0.
    pub samples: Vec<RunSample>,
    /// Phases, in order, covering [0, duration].
    pub phases: Vec<Phase>,
    /// When the kick-foot trajectory (plan time 0) starts, s.
    pub kick_start: f64,
    /// The support polygon of the support foot alone (support-foot frame).
    pub single_support_polygon: Vec<Vector2<f64>>,
    /// The support polygon while both feet are down: the convex hull of both soles.
    pub double_support_polygon: Vec<Vector2<f64>>,
    /// The joints the engine held at a limit (simulation only; empty for the preview).
    pub joints_at_limit: Vec<kick_core::sim::JointAtLimit>,
}

impl SimulatedKick {
    /// What the series are, for the label next to every view: the source, and the plant of a
    /// simulation.
    #[must_use]
    pub fn label(&self) -> String {
        match self.plant {
            Some(plant) => format!("{}, {} plant", self.source.label(), plant.label()),
            None => self.source.label().to_owned(),
        }
    }

    /// Total duration, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.samples.last().map_or(0.0, |s| s.t)
    }

    /// Number of samples where the leg IK had to clamp a joint.
    #[must_use]
    pub fn clamped_samples(&self) -> usize {
        self.samples.iter().filter(|s| s.ik_clamped).count()
    }

    /// The first and last time at which the IK clamped, if it did.
    #[must_use]
    pub fn clamped_span(&self) -> Option<(f64, f64)> {
        let mut clamped = self.samples.iter().filter(|s| s.ik_clamped);
        let first = clamped.next()?.t;
        Some((first, clamped.next_back().map_or(first, |s| s.t)))
    }

    /// The sample at or before `t` (clamped to the series).
    #[must_use]
    pub fn sample_at(&self, t: f64) -> Option<&RunSample> {
        let i = self.samples.partition_point(|s| s.t <= t);
        self.samples.get(i.saturating_sub(1))
    }

    /// The phase containing `t`.
    #[must_use]
    pub fn phase_at(&self, t: f64) -> Option<&Phase> {
        self.phases
            .iter()
            .find(|p| t >= p.start && t < p.end)
            .or_else(|| self.phases.last().filter(|p| t >= p.end))
    }

    /// The joint trajectory as CSV: `t` then every joint angle (rad), the COM and both ZMPs (m).
    #[must_use]
    pub fn to_csv(&self) -> String {
        let mut out = format!(
            "# {}\n# support foot: {}\n# units: SI (s, rad, m in the support-foot frame), named in each column\nt_s",
            self.source.label(),
            self.support
        );
        for j in JointId::ALL {
            out.push(',');
            out.push_str(j.name());
            out.push_str("_rad");
        }
        out.push_str(
            ",com_x_m,com_y_m,com_z_m,zmp_x_m,zmp_y_m,zmp_cart_table_x_m,zmp_cart_table_y_m\n",
        );
        for s in &self.samples {
            let _ = write!(out, "{:.4}", s.t);
            for v in s.q.0 {
                let _ = write!(out, ",{v:.6}");
            }
            for v in [
                s.com.x,
                s.com.y,
                s.com.z,
                s.zmp.x,
                s.zmp.y,
                s.zmp_cart_table.x,
                s.zmp_cart_table.y,
            ] {
                let _ = write!(out, ",{v:.6}");
            }
            out.push('\n');
        }
        out
    }

    /// The joint trajectory as JSON: source, support foot, joint names, and per sample `t`, `q`
    /// (rad, joint order), `com`, `zmp`, `zmp_cart_table` (m).
    #[must_use]
    pub fn to_json(&self) -> String {
        #[derive(Serialize)]
        struct Row {
            t: f64,
            q: [f64; kick_core::robot::JOINT_COUNT],
            com: [f64; 3],
            zmp: [f64; 2],
            zmp_cart_table: [f64; 2],
        }
        #[derive(Serialize)]
        struct File<'a> {
            source: &'a str,
            support_foot: Foot,
            /// The unit of every sample field (SI; positions in the support-foot frame).
            units: std::collections::BTreeMap<&'static str, &'static str>,
            joints: Vec<&'static str>,
            samples: Vec<Row>,
        }
        let file = File {
            source: self.source.label(),
            units: [
                ("t", "s"),
                ("q", "rad"),
                ("com", "m"),
                ("zmp", "m"),
                ("zmp_cart_table", "m"),
            ]
            .into_iter()
            .collect(),
            support_foot: self.support,
            joints: JointId::ALL.iter().map(|j| j.name()).collect(),
            samples: self
                .samples
                .iter()
                .map(|s| Row {
                    t: s.t,
                    q: s.q.0,
                    com: [s.com.x, s.com.y, s.com.z],
                    zmp: [s.zmp.x, s.zmp.y],
                    zmp_cart_table: [s.zmp_cart_table.x, s.zmp_cart_table.y],
                })
                .collect(),
        };
        serde_json::to_string_pretty(&file).unwrap_or_else(|_| "{}".to_owned())
    }
}

/// Errors of making the time series.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    /// The robot cannot take the stand or lean posture.
    #[error("robot posture: {0}")]
    Posture(#[from] PostureError),
}

/// The robot and the postures every run starts from, computed once.
#[derive(Clone, Debug)]
pub struct RobotSetup {
    /// The robot model.
    pub model: RobotModel,
    /// The stand posture (default [`StandParams`]).
    pub stand: Stance,
    /// The lean over the left foot (index 0) and over the right foot (index 1).
    pub lean: [Stance; 2],
}

/// The stand posture as a sample in the sole frame of `support` (shown when there is no plan).
#[must_use]
pub fn stand_sample(setup: &RobotSetup, support: Foot) -> RunSample {
    let com = setup.stand.com_in(support);
    RunSample {
        t: 0.0,
        q: setup.stand.q,
        com,
        zmp: com.xy(),
        zmp_cart_table: com.xy(),
        zmp_est: None,
        zmp_ref: None,
        kick_sole: setup.stand.sole_in(support, support.other()),
        foot_speed: 0.0,
        ik_clamped: false,
        double_support: true,
        world: None,
    }
}

impl RobotSetup {
    /// The NAO V6 with the engine's default stand and leans.
    ///
    /// # Errors
    /// [`RunError::Posture`] if a posture cannot be taken.
    pub fn nao_v6() -> Result<Self, RunError> {
        let model = RobotModel::nao_v6();
        let stand = stand_posture(&model, &StandParams::default())?;
        let lean = [
            lean_posture(&model, &stand, Foot::Left, &lean_target(Foot::Left), 0.0)?,
            lean_posture(&model, &stand, Foot::Right, &lean_target(Foot::Right), 0.0)?,
        ];
        Ok(Self { model, stand, lean })
    }

    /// The lean over `support`.
    #[must_use]
    pub fn lean_over(&self, support: Foot) -> &Stance {
        match support {
            Foot::Left => &self.lean[0],
            Foot::Right => &self.lean[1],
        }
    }
}

/// What [`simulate`] should produce.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct RunRequest {
    /// The controller to simulate.
    pub controller: Controller,
    /// Also simulate the other controller, for an overlay.
    pub overlay: bool,
    /// The plant.
    pub plant: PlantChoice,
}

/// The seed of the simulated sensor noise: fixed, so that a design always gives the same run.
pub const NOISE_SEED: u64 = 1;
