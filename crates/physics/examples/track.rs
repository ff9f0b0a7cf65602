//! Prints the tracking of the leg joints on the physics plant (a development aid).
use kick_core::engine::KickParams;
use kick_core::robot::joint::JointId;
use kick_core::robot::model::RobotModel;
use kick_core::sim::Simulator;
use kick_core::trajectory::KickRequest;
use kick_physics::PhysicsPlant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let model = RobotModel::nao_v6();
    let mut params = KickParams::default();
    if let Ok(k) = std::env::var("KP") { params.physics.servo.stiffness = k.parse()?; }
    if let Ok(k) = std::env::var("MU") { params.physics.foot.friction = k.parse()?; }
    if let Ok(k) = std::env::var("T") { params.physics.servo.torque_scale = k.parse()?; }
    if let Ok(k) = std::env::var("J") { params.physics.servo.rotor_inertia = k.parse()?; }
    if let Ok(k) = std::env::var("DUR") { params.shift_duration = k.parse()?; }
    let mut request = KickRequest::default();
    if let Ok(k) = std::env::var("KD") { request.duration = k.parse()?; }
    if let Ok(k) = std::env::var("V") { request.speed = k.parse()?; }
    let plant = PhysicsPlant::new(&model, &params, &request, 1)?;
    let sim = Simulator::with_plant(&model, &params, &request, plant)?.run_to_end()?;
    let p = sim.summary.physics.unwrap();
    println!("fell {:?} lift {:?} cop {:.4} torque {:.2} {:?} slip {:.4} yaw {:.3} tilt {:.3} ball {:?}", p.fall_time, p.lift_time, p.min_cop_margin, p.peak_torque_ratio, p.peak_torque_joint, p.max_support_sole_slip, p.max_support_sole_yaw, p.max_support_sole_tilt, p.ball.map(|b| (b.launch_speed, b.launch_direction, b.distance)));
    let joints = [JointId::RHipPitch, JointId::RKneePitch, JointId::RAnklePitch, JointId::LHipRoll, JointId::LAnkleRoll, JointId::LAnklePitch];
    for (k, s) in sim.samples.iter().enumerate() {
        if s.t < 1.0 || s.t > 1.8 || k % 2 == 1 { continue; }
        let prev = &sim.samples[k.saturating_sub(2)];
        let row: Vec<String> = joints.iter().map(|j| format!("{:6.1}/{:6.1}", prev.q_cmd[*j].to_degrees(), s.q_true[*j].to_degrees())).collect();
        let w = s.world.unwrap();
        println!("{:.3} {:12} {} cop {:?}", s.t, s.phase.name(), row.join(" "), w.cop.map(|c| (c*1000.0).map(|v| v.round())));
    }
    Ok(())
}
