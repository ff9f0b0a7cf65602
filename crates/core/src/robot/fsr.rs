//! The NAO's force-sensitive resistors (FSRs): where they sit under the soles, and the centre of
//! pressure they measure.
//!
//! Each sole plate rests on four FSRs. With fᵢ ≥ 0 the readings (N) and sᵢ their positions, the
//! centre of pressure of a set of FSRs on the ground is p = Σ fᵢ sᵢ / Σ fᵢ (the moment balance
//! about the vertical through p). It always lies inside the FSRs' quadrilateral: the sensors
//! cannot see a centre of pressure closer to the sole edge than themselves.

use crate::Foot;
use nalgebra::Vector2;

/// FSR positions of the left foot in its sole frame, m: front-left, front-right, rear-left,
/// rear-right (B-Human `robotDimensions.cfg`; the NAO V5 and V6 URDFs agree; `nao-model.md` §5).
pub const FSR_LEFT: [[f64; 2]; 4] = [
    [0.07025, 0.0299],
    [0.07025, -0.0231],
    [-0.03025, 0.0299],
    [-0.02965, -0.0191],
];

/// FSR positions of the right foot in its sole frame, m: front-left, front-right, rear-left,
/// rear-right (`nao-model.md` §5).
pub const FSR_RIGHT: [[f64; 2]; 4] = [
    [0.07025, 0.0231],
    [0.07025, -0.0299],
    [-0.02965, 0.0191],
    [-0.03025, -0.0299],
];

/// The FSR positions of `foot` in its sole frame, m.
#[must_use]
pub const fn fsr_positions(foot: Foot) -> &'static [[f64; 2]; 4] {
    match foot {
        Foot::Left => &FSR_LEFT,
        Foot::Right => &FSR_RIGHT,
    }
}

/// The readings of `foot` among the eight (left foot first, as in
/// [`crate::estimation::SensorReading::fsr`]).
#[must_use]
pub fn foot_readings(readings: &[f64; 8], foot: Foot) -> &[f64] {
    match foot {
        Foot::Left => &readings[..4],
        Foot::Right => &readings[4..],
    }
}

/// The centre of pressure in the support-foot frame of all eight FSRs, the kick sole lying flat
/// at `kick_sole_xy` (its position in the support frame, m; its yaw is neglected), and the total
/// force: (p, Σ fᵢ). `None` when the FSRs carry less than `min_force` (N): then nothing is on the
/// ground that they could locate.
#[must_use]
pub fn centre_of_pressure(
    readings: &[f64; 8],
    support: Foot,
    kick_sole_xy: &Vector2<f64>,
    min_force: f64,
) -> Option<(Vector2<f64>, f64)> {
    let mut moment = Vector2::zeros();
    let mut force = 0.0;
    for (foot, offset) in [
        (support, Vector2::zeros()),
        (support.other(), *kick_sole_xy),
    ] {
        for (f, s) in foot_readings(readings, foot)
            .iter()
            .zip(fsr_positions(foot))
        {
            let f = f.max(0.0);
            moment += (Vector2::new(s[0], s[1]) + offset) * f;
            force += f;
        }
    }
    (force >= min_force && force > 0.0).then(|| (moment / force, force))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_readings_put_the_centre_of_pressure_at_the_fsr_centroid() {
        let mut r = [0.0; 8];
        r[..4].copy_from_slice(&[5.0; 4]);
        let (p, f) = centre_of_pressure(&r, Foot::Left, &Vector2::new(0.0, -0.1), 1.0)
            .expect("20 N is on the ground");
        assert!((f - 20.0).abs() < 1e-12, "force {f}");
        let cx = FSR_LEFT.iter().map(|s| s[0]).sum::<f64>() / 4.0;
        let cy = FSR_LEFT.iter().map(|s| s[1]).sum::<f64>() / 4.0;
        assert!((p - Vector2::new(cx, cy)).norm() < 1e-12, "{p}");
    }

    #[test]
    fn both_feet_carrying_equally_put_it_between_them() {
        let r = [10.0; 8];
        let kick = Vector2::new(0.0, -0.1);
        let (p, _) = centre_of_pressure(&r, Foot::Left, &kick, 1.0).expect("on the ground");
        let mean = |s: &[[f64; 2]; 4]| s.iter().map(|s| s[1]).sum::<f64>() / 4.0;
        let expected = 0.5 * (mean(&FSR_LEFT) + mean(&FSR_RIGHT) - 0.1);
        assert!((p.y - expected).abs() < 1e-12, "{p}");
        assert!(centre_of_pressure(&[0.1; 8], Foot::Left, &kick, 1.0).is_none());
    }
}
