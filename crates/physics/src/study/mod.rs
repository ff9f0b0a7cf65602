//! Kick studies: Monte Carlo over the physics plant (the paper's Section 4 and Fig. 5 in
//! simulation).
//!
//! A study is a list of [`Cell`]s — kick foot, demanded direction, T, v, balancer and the ball
//! where the robot believes it is — and for each cell N kicks, each with its own [`Draw`] of the
//! [`Variation`] and its own seed ([`kick_seed`]). Every kick is independent of every other given
//! its seed, so a study gives the same results whatever order or thread runs its kicks.
//!
//! The engine always plans and balances with the nominal model and parameters at the perceived
//! ball; the physics plant simulates the drawn robot, servos, carpet and the ball where it
//! really is.

pub mod variation;

pub use variation::{Draw, Source, Variation, VariationError};

use crate::PhysicsPlant;
use kick_core::Foot;
use kick_core::engine::suggest::nearest_executable_ball;
use kick_core::engine::{ControllerKind, KickParams};
use kick_core::robot::model::RobotModel;
use kick_core::sim::Simulator;
use kick_core::sim::plant::Plant as _;
use kick_core::sim::world::BallOutcome;
use kick_core::trajectory::KickRequest;
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// One cell of a study: what is demanded of every kick in it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    /// The kick foot.
    pub foot: Foot,
    /// Demanded direction, rad (support-foot frame, 0 = +x, positive toward +y).
    pub direction: f64,
    /// Kick-foot trajectory duration T, s.
    pub duration: f64,
    /// Demanded kick-foot speed v, m/s.
    pub speed: f64,
    /// The balancer.
    pub controller: ControllerKind,
    /// Where the robot believes the ball is (the planned ball), support-foot frame, m.
    pub ball: Vector2<f64>,
}

impl Cell {
    /// The request the engine plans for.
    #[must_use]
    pub fn request(&self) -> KickRequest {
        KickRequest {
            ball: self.ball,
            direction: self.direction,
            duration: self.duration,
            speed: self.speed,
            kick_foot: self.foot,
        }
    }
}

/// What one kick of a study did.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct KickOutcome {
    /// Index of its cell.
    pub cell: usize,
    /// Index of the kick in its cell.
    pub index: usize,
    /// Its draw (with its seed).
    pub draw: Draw,
    /// Why the engine refused it, if it did (then nothing below was simulated).
    pub refused: Option<String>,
    /// The robot fell.
    pub fell: bool,
    /// The simulation's balance verdict (every substep on the physics plant).
    pub balanced: bool,
    /// Smallest margin of the measured centre of pressure to the support polygon, m.
    pub min_cop_margin: f64,
    /// The ball's flight, if the foot touched it.
    pub ball: Option<BallOutcome>,
}

impl KickOutcome {
    /// The ball's flight if the kick launched it (touched, and faster than 0.05 m/s).
    #[must_use]
    pub fn launch(&self) -> Option<&BallOutcome> {
        self.ball.as_ref().filter(|b| b.launch_speed > 0.05)
    }
}

/// The seed of kick `index` of cell `cell` in a study seeded `seed` (splitmix64 of the three).
#[must_use]
pub fn kick_seed(seed: u64, cell: usize, index: usize) -> u64 {
    let mut z = seed
        .wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add((cell as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F))
        .wrapping_add((index as u64).wrapping_mul(0x1656_67B1_9E37_79F9));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Runs one kick of `cell` with `draw` on the physics plant: the engine with `model` and
/// `params` (the balancer from the cell), the plant with the draw applied to them and the ball at
/// its true position. A refusal by the engine or the plant is an outcome, not an error.
#[must_use]
pub fn run_kick(
    model: &RobotModel,
    params: &KickParams,
    cell: &Cell,
    index: (usize, usize),
    draw: Draw,
) -> KickOutcome {
    match KickRun::start(model, params, cell, index, draw) {
        Err(outcome) => *outcome,
        Ok(mut run) => {
            while !run.slice() {}
            run.outcome()
        }
    }
}

/// Substeps of the plant's settling per [`KickRun::slice`] (about 2 ms natively).
const SETTLE_SUBSTEPS_PER_SLICE: usize = 20;
/// Steps of the ball's roll to rest (the ball alone) per [`KickRun::slice`] (about 1 ms).
const ROLL_STEPS_PER_SLICE: usize = 400;

/// One kick of a study, resumable: [`KickRun::slice`] does a few milliseconds of work (settling
/// substeps, one engine cycle, or a stretch of the ball's roll), so that an app can run a study in
/// frame slices; [`run_kick`] runs it to the end. Both give the same bits.
pub struct KickRun {
    sim: Box<Simulator<PhysicsPlant>>,
    cell: usize,
    index: usize,
    draw: Draw,
    /// The engine has ended (or the robot fell): only the ball is followed.
    robot_done: bool,
    /// Why the engine stopped the kick, if it did.
    error: Option<String>,
    done: bool,
}

impl KickRun {
    /// The kick, ready to run.
    ///
    /// # Errors
    /// The refused outcome when the plant or the engine refuses the kick (a parameter out of
    /// range, a request the engine cannot execute).
    pub fn start(
        model: &RobotModel,
        params: &KickParams,
        cell: &Cell,
        index: (usize, usize),
        draw: Draw,
    ) -> Result<Self, Box<KickOutcome>> {
        let mut engine_params = *params;
        engine_params.controller = cell.controller;
        let request = cell.request();
        let (plant_model, plant_params) = draw.apply(model, &engine_params);
        let refused = |reason: String, draw: Draw| {
            Box::new(KickOutcome {
                cell: index.0,
                index: index.1,
                draw,
                refused: Some(reason),
                fell: false,
                balanced: false,
                min_cop_margin: f64::NAN,
                ball: None,
            })
        };
        let plant = PhysicsPlant::new(&plant_model, &plant_params, &request, draw.seed)
            .and_then(|mut p| p.set_ball_start(draw.true_ball(&cell.ball)).map(|()| p));
        let mut plant = match plant {
            Ok(p) => p,
            Err(e) => return Err(refused(e.to_string(), draw)),
        };
        plant.defer_settling(true);
        match Simulator::with_plant(model, &engine_params, &request, plant) {
            Err(e) => Err(refused(e.to_string(), draw)),
            Ok(sim) => Ok(Self {
                sim: Box::new(sim),
                cell: index.0,
                index: index.1,
                draw,
                robot_done: false,
                error: None,
                done: false,
            }),
        }
    }

    /// A slice of work; true once the kick and the ball's roll have ended. Once the robot has
    /// fallen nothing more is judged but the ball: it is followed alone to its rest (unless it is
    /// still on the foot), instead of simulating a robot on the ground to the end of its kick.
    pub fn slice(&mut self) -> bool {
        if self.done {
            return true;
        }
        if !self.sim.plant_mut().settle(SETTLE_SUBSTEPS_PER_SLICE) {
            return false;
        }
        if !self.robot_done {
            match self.sim.step(1) {
                Err(e) => {
                    self.error = Some(e.to_string());
                    self.done = true;
                    return true;
                }
                Ok(ended) => {
                    let plant = self.sim.plant();
                    self.robot_done = ended || (plant.fell() && !plant.ball_on_foot());
                }
            }
            return false;
        }
        self.done = self.sim.plant_mut().roll_ball(ROLL_STEPS_PER_SLICE);
        if self.done {
            self.sim.plant_mut().finish();
        }
        self.done
    }

    /// Share of the engine's kick done, 0 … 1.
    #[must_use]
    pub fn progress(&self) -> f64 {
        self.sim.progress()
    }

    /// What the kick did (as far as it ran).
    #[must_use]
    pub fn outcome(self) -> KickOutcome {
        let Self {
            sim,
            cell,
            index,
            draw,
            error,
            ..
        } = self;
        let sim = sim.into_simulation();
        let physics = sim.summary.physics;
        KickOutcome {
            cell,
            index,
            draw,
            refused: error,
            fell: physics.is_some_and(|p| p.fell),
            balanced: sim.summary.balanced,
            min_cop_margin: physics.map_or(f64::NAN, |p| p.min_cop_margin),
            ball: physics.and_then(|p| p.ball),
        }
    }
}

/// Where to put the ball for a cell: the point nearest to `preferred` on a 10 mm grid (out to
/// 80 mm from it) whose kick the engine executes as requested
/// ([`nearest_executable_ball`]: `plan_kick` succeeds without adapting the trajectory) — what a
/// robot's behaviour does when it walks up to the ball for a kick in that direction. Candidates
/// are tried in order of distance (ties: the lower x, then the lower y), so the choice is
/// deterministic.
///
/// # Errors
/// The engine's reason for the preferred point when no candidate is executable.
pub fn place_ball(
    model: &RobotModel,
    params: &KickParams,
    cell: &Cell,
    preferred: Vector2<f64>,
) -> Result<Vector2<f64>, String> {
    let request = Cell {
        ball: preferred,
        ..*cell
    }
    .request();
    nearest_executable_ball(model, params, &request).map_err(|e| {
        e.first_error.map_or_else(
            || "every ball position near the preferred one needs an adapted trajectory".to_owned(),
            |e| e.to_string(),
        )
    })
}

/// The statistics of one cell over its kicks (degrees, metres).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CellStats {
    /// Kicks that launched the ball (those the statistics of direction and distance are over).
    pub n: usize,
    /// Kicks run (refused ones included).
    pub kicks: usize,
    /// Kicks the engine or the plant refused (their reasons are in the kicks' outcomes).
    pub refused_kicks: usize,
    /// Mean launch direction, degrees (`None` when n = 0).
    pub direction_mean: Option<f64>,
    /// Its sample standard deviation, degrees (`None` when n < 2).
    pub direction_std: Option<f64>,
    /// Mean distance from the ball's start to its rest, m.
    pub distance_mean: Option<f64>,
    /// Its sample standard deviation, m.
    pub distance_std: Option<f64>,
    /// Largest distance, m.
    pub distance_max: Option<f64>,
    /// Share of the simulated kicks in which the robot fell.
    pub fall_rate: Option<f64>,
    /// Share of the simulated kicks that were balanced at every substep.
    pub balanced_share: Option<f64>,
    /// Mean of the impulse model's prediction minus the simulated launch direction, degrees.
    pub prediction_direction_error_mean: Option<f64>,
    /// Root mean square of that error, degrees.
    pub prediction_direction_error_rms: Option<f64>,
    /// Mean relative error of the predicted launch speed against the simulated one.
    pub prediction_speed_error_mean: Option<f64>,
    /// Mean number of separate touches of the ball by the kick foot, over the launched kicks.
    pub touches_mean: Option<f64>,
    /// Share of the launched kicks in which the foot touched the ball more than once (it caught
    /// up with the ball it had launched).
    pub multi_touch_share: Option<f64>,
}

/// Mean and sample standard deviation.
fn mean_std(x: &[f64]) -> (Option<f64>, Option<f64>) {
    if x.is_empty() {
        return (None, None);
    }
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    if x.len() < 2 {
        return (Some(mean), None);
    }
    let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0);
    (Some(mean), Some(var.sqrt()))
}

/// The statistics of `kicks` (one cell's).
#[must_use]
pub fn cell_stats(kicks: &[&KickOutcome]) -> CellStats {
    let simulated: Vec<_> = kicks.iter().filter(|k| k.refused.is_none()).collect();
    let launched: Vec<&BallOutcome> = simulated.iter().filter_map(|k| k.launch()).collect();
    let directions: Vec<f64> = launched.iter().map(|b| b.launch_direction).collect();
    let distances: Vec<f64> = launched.iter().map(|b| b.distance).collect();
    let (direction_mean, direction_std) = mean_std(&directions);
    let (distance_mean, distance_std) = mean_std(&distances);
    let share = |f: &dyn Fn(&KickOutcome) -> bool| {
        (!simulated.is_empty())
            .then(|| simulated.iter().filter(|k| f(k)).count() as f64 / simulated.len() as f64)
    };
    let prediction: Vec<f64> = launched
        .iter()
        .filter(|b| b.predicted_launch_speed > 0.0)
        .map(|b| crate::ball::normalise_degrees(b.predicted_launch_direction - b.launch_direction))
        .collect();
    let speed_error: Vec<f64> = launched
        .iter()
        .filter(|b| b.predicted_launch_speed > 0.0)
        .map(|b| b.predicted_launch_speed / b.launch_speed - 1.0)
        .collect();
    #[allow(clippy::cast_precision_loss)]
    let touches: Vec<f64> = launched.iter().map(|b| b.touches as f64).collect();
    let multi_touch_share = (!launched.is_empty())
        .then(|| launched.iter().filter(|b| b.touches > 1).count() as f64 / launched.len() as f64);
    let rms = (!prediction.is_empty())
        .then(|| (prediction.iter().map(|e| e * e).sum::<f64>() / prediction.len() as f64).sqrt());
    CellStats {
        n: launched.len(),
        kicks: kicks.len(),
        refused_kicks: kicks.len() - simulated.len(),
        direction_mean,
        direction_std,
        distance_mean,
        distance_std,
        distance_max: distances.iter().copied().reduce(f64::max),
        fall_rate: share(&|k| k.fell),
        balanced_share: share(&|k| k.balanced),
        prediction_direction_error_mean: mean_std(&prediction).0,
        prediction_direction_error_rms: rms,
        prediction_speed_error_mean: mean_std(&speed_error).0,
        touches_mean: mean_std(&touches).0,
        multi_touch_share,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kick_seeds_differ_by_cell_index_and_study_seed() {
        let a = kick_seed(1, 0, 0);
        assert_ne!(a, kick_seed(1, 0, 1));
        assert_ne!(a, kick_seed(1, 1, 0));
        assert_ne!(a, kick_seed(2, 0, 0));
        assert_eq!(a, kick_seed(1, 0, 0));
    }

    #[test]
    fn the_statistics_are_the_sample_mean_and_std_over_launched_kicks() {
        let (m, s) = mean_std(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(m, Some(2.5));
        assert!((s.unwrap() - (5.0_f64 / 3.0).sqrt()).abs() < 1e-15);
        assert_eq!(mean_std(&[2.0]), (Some(2.0), None));
        assert_eq!(mean_std(&[]), (None, None));
    }
}
