//! The study's kick runner on fixed kicks: the impulse model's launch prediction from the first
//! touch against the physics plant's launch, a draw that reproduces its kick, and the perceived
//! ball against the true one.
#![allow(clippy::unwrap_used)]

use kick_core::Foot;
use kick_core::engine::{ControllerKind, KickParams};
use kick_core::robot::model::RobotModel;
use kick_physics::study::{Cell, Draw, Variation, run_kick};
use nalgebra::Vector2;

fn cell(foot: Foot, direction_deg: f64, ball: (f64, f64)) -> Cell {
    Cell {
        foot,
        direction: direction_deg.to_radians(),
        duration: 0.9,
        speed: 1.0,
        controller: ControllerKind::Preview,
        ball: Vector2::new(ball.0, ball.1),
    }
}

#[test]
fn the_impulse_model_predicts_the_physics_launch_of_fixed_kicks() {
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    let none = Variation::none(&params);
    for (c, max_direction_error) in [
        (cell(Foot::Right, 0.0, (0.17, -0.10)), 1.5),
        (cell(Foot::Right, 25.0, (0.17, -0.10)), 2.5),
        (cell(Foot::Left, -25.0, (0.17, 0.10)), 2.5),
    ] {
        let draw = Draw::sample(&none, &params, 1);
        let k = run_kick(&model, &params, &c, (0, 0), draw);
        assert!(k.refused.is_none(), "{:?}", k.refused);
        let b = k.launch().unwrap();
        let error = b.predicted_launch_direction - b.launch_direction;
        assert!(
            error.abs() <= max_direction_error,
            "{c:?}: predicted {:.2}°, simulated {:.2}°",
            b.predicted_launch_direction,
            b.launch_direction
        );
        // The model takes the foot as infinitely heavy and the ball as free of the ground: it
        // overestimates the speed by about 10–14 % over the fig5 study; here within 5 … 25 %.
        let ratio = b.predicted_launch_speed / b.launch_speed;
        eprintln!(
            "{:?} {:.0}°: predicted {:.2}° {:.3} m/s, simulated {:.2}° {:.3} m/s",
            c.foot,
            c.direction.to_degrees(),
            b.predicted_launch_direction,
            b.predicted_launch_speed,
            b.launch_direction,
            b.launch_speed
        );
        assert!(
            (1.05..=1.25).contains(&ratio),
            "{c:?}: speed ratio {ratio:.3}"
        );
        // The normal points from the foot into the ball, roughly along the demanded direction.
        let n = b.contact_normal;
        let along = n[0] * c.direction.cos() + n[1] * c.direction.sin();
        assert!(along > 0.8, "{c:?}: normal {n:?}");
        // The kick goes roughly where it was demanded.
        assert!(
            (b.launch_direction - c.direction.to_degrees()).abs() < 6.0,
            "{c:?}: launched toward {:.2}°",
            b.launch_direction
        );
    }
}

#[test]
fn a_draw_reproduces_its_kick_and_moves_the_true_ball() {
    let model = RobotModel::nao_v6();
    let params = KickParams::default();
    let c = cell(Foot::Right, 0.0, (0.17, -0.10));
    let draw = Draw::sample(&Variation::default(), &params, 42);
    let a = run_kick(&model, &params, &c, (0, 3), draw.clone());
    let b = run_kick(&model, &params, &c, (0, 3), draw.clone());
    assert_eq!(a, b);
    assert_eq!((a.cell, a.index), (0, 3));
    // The ball started where the draw put it, not where the robot believed it was: its rest
    // position minus its path equals the true start.
    let start = draw.true_ball(&c.ball);
    assert!((start - c.ball).norm() > 0.0);
    let ball = a.ball.unwrap();
    let rest = Vector2::new(ball.rest_position[0], ball.rest_position[1]);
    assert!(((rest - start).norm() - ball.distance).abs() < 1e-9);
}
