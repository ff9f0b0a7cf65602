//! Writes the MJCF and servo targets of the default kick (a development aid).
use kick_core::engine::KickParams;
use kick_core::robot::model::RobotModel;
use kick_core::sim::Simulator;
use kick_core::trajectory::KickRequest;
use kick_physics::PhysicsPlant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    let request = KickRequest::default();
    let mut plant = PhysicsPlant::new(&model, &params, &request, 1)?;
    plant.record_controls(true);
    let mut simulator = Simulator::with_plant(&model, &params, &request, plant)?;
    while !simulator.step(usize::MAX)? {}
    let (sim, plant) = simulator.into_parts();
    std::fs::write("/tmp/kick.xml", plant.mjcf())?;
    std::fs::write("/tmp/kick_ctrl.csv", plant.controls_csv())?;
    let p = sim.summary.physics.unwrap();
    println!("fell {:?} lift {:?} cop {:.4}", p.fall_time, p.lift_time, p.min_cop_margin);
    let mut cop = String::new();
    for s in &sim.samples { if let Some(w) = s.world { if let Some(c) = w.cop { cop.push_str(&format!("{},{},{},{:?}\n", s.t, c.x, c.y, s.phase.name())); } } }
    std::fs::write("/tmp/kick_cop.csv", cop)?;
    Ok(())
}
