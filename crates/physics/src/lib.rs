//! # kick-physics
//!
//! The rigid-body physics plant of Kick Studio: a free-floating NAO with sole contacts,
//! torque-limited servos, FSR and IMU sensing, and a ball that flies — in rapier (`rapier3d-f64`,
//! enhanced determinism), behind the engine's [`kick_core::sim::plant::Plant`] trait so that the
//! unchanged kick engine runs against it closed loop, natively and in wasm32.
//!
//! - [`robot`]: the NAO as a reduced-coordinate multibody built from the engine's `RobotModel`;
//! - [`servo`]: command delay and interpolation, the servo torque law;
//! - [`ground`]: contact forces, centres of pressure, FSR readings;
//! - [`ball`]: rolling resistance, launch, roll to rest;
//! - [`plant`]: [`PhysicsPlant`], substeps and verdicts;
//! - [`mjcf`]: the same world as a MuJoCo model.
//!
//! The parameters and results are plain data in `kick_core::sim::world`, so the engine crate
//! stays free of the physics engine.

pub mod ball;
mod convert;
pub mod ground;
pub mod mjcf;
pub mod plant;
pub mod robot;
pub mod servo;
pub mod study;
mod verdict;

pub use plant::{
    ControlRow, PhysicsError, PhysicsPlant, mjcf_upper_articulated, upper_body_articulated,
    upper_body_moves,
};
