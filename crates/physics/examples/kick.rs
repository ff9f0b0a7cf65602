//! Runs one kick on the physics plant and prints its summary (a development aid).
use kick_core::engine::KickParams;
use kick_core::robot::model::RobotModel;
use kick_core::sim::Simulator;
use kick_core::trajectory::KickRequest;
use kick_physics::PhysicsPlant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    let request = KickRequest::default();
    let t0 = std::time::Instant::now();
    let plant = PhysicsPlant::new(&model, &params, &request, 1)?;
    let sim = Simulator::with_plant(&model, &params, &request, plant)?.run_to_end()?;
    println!("{:?}", t0.elapsed());
    println!("{:#?}", sim.summary);
    for s in sim.samples.iter().step_by(5) {
        if let Some(w) = s.world {
            println!(
                "t {:.3} {:12} cop {:?} ref {:?} F {:.1} torso {:.3?} rot {:.3?} sole {:.4?} {:.3?}",
                s.t, s.phase.name(), w.cop.map(|c| (c * 1000.0).map(|v| v.round())), (s.zmp_ref * 1000.0).map(|v| v.round()), w.ground_force, w.torso_position, w.torso_rotation, w.support_sole_position, w.support_sole_rotation
            );
        }
    }
    Ok(())
}
