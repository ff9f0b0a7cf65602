//! What varies from one kick of a study to the next, and one kick's draw of it.
//!
//! A real NAO kicking a real ball differs from the engine's picture in five ways; each is a
//! [`Source`] with a default spread and the reason for it:
//!
//! - **ball** — where the robot believes the ball is: σ = 5 mm per axis (ground plane). Reason: a
//!   ball 0.17 m ahead is seen by the lower camera from about 0.47 m up; a ground point at distance
//!   d from a camera at height h moves by (h² + d²)/h per radian of camera pitch, 0.53 m/rad here,
//!   so 0.5° of pitch error (six joint encoders, the torso IMU and the camera mount in series)
//!   moves it 4.6 mm, and 0.5° of yaw 4.4 mm sideways; the detector's centre error (±2 px of
//!   0.095°/px) adds about 2 mm.
//! - **servo** — the position gain K, σ = 10 % (motor constants, gear friction and battery voltage
//!   differ from joint to joint and robot to robot), and the command delay, uniform within ± 1
//!   cycle of the nominal (the DCM's cycle and the servo boards' update are not synchronised).
//! - **model** — every link's mass, σ = 3 % (the NAO6 datasheet's 5.48 kg against the model's
//!   5.36 kg leaves 2.2 % unmodelled; `nao-model.md` §3), with its inertia scaled alike, and its
//!   centre of mass, σ = 2 mm per axis (V4 and V5 links of one design differ by 10–18 g, shells and
//!   cables are not in the CAD data).
//! - **friction** — the sole–carpet friction coefficient, uniform in 0.8 … 1.2 (the range commonly
//!   taken for rubber soles on SPL carpet).
//! - **rolling** — the ball's rolling deceleration, uniform in 0.25 … 0.35 m/s² (B-Human's own
//!   value went from 0.35 to 0.30 m/s² in 2022; carpets and balls differ).
//!
//! Normal draws are cut at ± 3 σ so that no draw leaves the physical range.

use kick_core::engine::KickParams;
use kick_core::robot::joint::LINK_COUNT;
use kick_core::robot::model::RobotModel;
use kick_core::sim::noise::Noise;
use nalgebra::{Vector2, Vector3};
use serde::{Deserialize, Serialize};

/// One source of variation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Source {
    /// Where the robot believes the ball is.
    Ball,
    /// Servo gain and command delay.
    Servo,
    /// Link masses and centres of mass.
    Model,
    /// Sole–carpet friction.
    Friction,
    /// The ball's rolling deceleration.
    Rolling,
}

impl Source {
    /// Every source, in the order of the module documentation.
    pub const ALL: [Self; 5] = [
        Self::Ball,
        Self::Servo,
        Self::Model,
        Self::Friction,
        Self::Rolling,
    ];

    /// Its name, as in the CLI and JSON.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Ball => "ball",
            Self::Servo => "servo",
            Self::Model => "model",
            Self::Friction => "friction",
            Self::Rolling => "rolling",
        }
    }
}

/// The spreads of a study's variation (module documentation for the defaults and their reasons).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Variation {
    /// Standard deviation of the ball's true position about the perceived one, per axis, m.
    /// Default 0.005.
    pub ball_position_std: f64,
    /// Relative standard deviation of the servo position gain K. Default 0.10.
    pub stiffness_rel_std: f64,
    /// The command delay is uniform within ± this many cycles of the nominal (never below 0).
    /// Default 1.
    pub delay_spread: usize,
    /// Relative standard deviation of each link's mass (its inertia scales alike). Default 0.03.
    pub mass_rel_std: f64,
    /// Standard deviation of each link's centre of mass, per axis, m. Default 0.002.
    pub com_std: f64,
    /// Sole–carpet friction coefficient, uniform in [lo, hi]. Default [0.8, 1.2].
    pub friction: [f64; 2],
    /// The ball's rolling deceleration, uniform in [lo, hi], m/s². Default [0.25, 0.35].
    pub rolling_deceleration: [f64; 2],
}

impl Default for Variation {
    fn default() -> Self {
        Self {
            ball_position_std: 0.005,
            stiffness_rel_std: 0.10,
            delay_spread: 1,
            mass_rel_std: 0.03,
            com_std: 0.002,
            friction: [0.8, 1.2],
            rolling_deceleration: [0.25, 0.35],
        }
    }
}

/// A variation spread that is out of range.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("invalid variation {name} = {}: expected {expected}", kick_core::display::Num(*.value))]
pub struct VariationError {
    /// The spread's name, e.g. `ball_position_std`.
    pub name: &'static str,
    /// Its value (the first offending one of a range).
    pub value: f64,
    /// What would be valid.
    pub expected: &'static str,
}

impl Variation {
    /// No variation at all: every kick of a cell is the nominal one (but for the sensor noise,
    /// which is seeded per kick).
    #[must_use]
    pub fn none(nominal: &KickParams) -> Self {
        let mu = nominal.physics.foot.friction;
        let a = nominal.physics.ball.rolling_deceleration;
        Self {
            ball_position_std: 0.0,
            stiffness_rel_std: 0.0,
            delay_spread: 0,
            mass_rel_std: 0.0,
            com_std: 0.0,
            friction: [mu, mu],
            rolling_deceleration: [a, a],
        }
    }

    /// Only the sources in `sources` vary (with this variation's spreads); the others stay at
    /// `nominal`.
    #[must_use]
    pub fn only(&self, sources: &[Source], nominal: &KickParams) -> Self {
        let mut v = Self::none(nominal);
        for s in sources {
            match s {
                Source::Ball => v.ball_position_std = self.ball_position_std,
                Source::Servo => {
                    v.stiffness_rel_std = self.stiffness_rel_std;
                    v.delay_spread = self.delay_spread;
                }
                Source::Model => {
                    v.mass_rel_std = self.mass_rel_std;
                    v.com_std = self.com_std;
                }
                Source::Friction => v.friction = self.friction,
                Source::Rolling => v.rolling_deceleration = self.rolling_deceleration,
            }
        }
        v
    }

    /// Checks every spread.
    ///
    /// # Errors
    /// The first spread out of range, with its value and what would be valid.
    pub fn validate(&self) -> Result<(), VariationError> {
        let check = |name, value: f64, ok: bool, expected| {
            if value.is_finite() && ok {
                Ok(())
            } else {
                Err(VariationError {
                    name,
                    value,
                    expected,
                })
            }
        };
        check(
            "ball_position_std",
            self.ball_position_std,
            (0.0..=0.05).contains(&self.ball_position_std),
            "0 … 0.05 m",
        )?;
        check(
            "stiffness_rel_std",
            self.stiffness_rel_std,
            (0.0..=0.3).contains(&self.stiffness_rel_std),
            "0 … 0.3 (a gain cut at ± 3 σ stays positive)",
        )?;
        #[allow(clippy::cast_precision_loss)]
        check(
            "delay_spread",
            self.delay_spread as f64,
            self.delay_spread <= 5,
            "0 … 5 cycles",
        )?;
        check(
            "mass_rel_std",
            self.mass_rel_std,
            (0.0..=0.3).contains(&self.mass_rel_std),
            "0 … 0.3 (a mass cut at ± 3 σ stays positive)",
        )?;
        check(
            "com_std",
            self.com_std,
            (0.0..=0.02).contains(&self.com_std),
            "0 … 0.02 m",
        )?;
        for (name, [lo, hi], range, expected) in [
            (
                "friction",
                self.friction,
                0.05..=5.0,
                "lo ≤ hi within 0.05 … 5",
            ),
            (
                "rolling_deceleration",
                self.rolling_deceleration,
                0.0..=5.0,
                "lo ≤ hi within 0 … 5 m/s²",
            ),
        ] {
            check(name, lo, range.contains(&lo) && lo <= hi, expected)?;
            check(name, hi, range.contains(&hi), expected)?;
        }
        Ok(())
    }
}

/// One kick's draw of the variation: what was different about this kick. Every value is recorded,
/// so that a kick can be rerun from its draw alone.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Draw {
    /// The kick's seed: it made this draw and seeds the plant's sensor noise.
    pub seed: u64,
    /// True ball position minus the perceived (planned) one, [x, y] m.
    pub ball_offset: [f64; 2],
    /// Servo position gain relative to the nominal.
    pub stiffness_scale: f64,
    /// Command delay, cycles.
    pub delay_cycles: usize,
    /// Each link's mass relative to the model's (the model's link order).
    pub mass_scale: [f64; LINK_COUNT],
    /// Each link's centre-of-mass offset from the model's, [x, y, z] m in the link frame.
    pub com_offset: [[f64; 3]; LINK_COUNT],
    /// Sole–carpet friction coefficient.
    pub friction: f64,
    /// The ball's rolling deceleration, m/s².
    pub rolling_deceleration: f64,
}

/// A normal draw of mean 0 and standard deviation `std`, cut at ± 3 σ.
fn normal(noise: &mut Noise, std: f64) -> f64 {
    if std == 0.0 {
        return 0.0;
    }
    noise.normal().clamp(-3.0, 3.0) * std
}

/// A uniform draw in [lo, hi] (a range with lo = hi exactly is no variation: no draw is taken).
#[allow(clippy::float_cmp)]
fn uniform(noise: &mut Noise, [lo, hi]: [f64; 2]) -> f64 {
    if lo == hi {
        return lo;
    }
    lo + (hi - lo) * noise.uniform()
}

impl Draw {
    /// The draw of `variation` for the kick with `seed`, about `nominal` (whose command delay,
    /// friction and rolling deceleration are the centres). The draws are taken in a fixed
    /// order from one generator, so a seed always gives the same draw.
    #[must_use]
    pub fn sample(variation: &Variation, nominal: &KickParams, seed: u64) -> Self {
        let mut noise = Noise::new(seed ^ 0x5EED_0F57_0D1E_5000);
        let ball_offset = [
            normal(&mut noise, variation.ball_position_std),
            normal(&mut noise, variation.ball_position_std),
        ];
        let stiffness_scale = 1.0 + normal(&mut noise, variation.stiffness_rel_std);
        let d = nominal.plant.delay_cycles;
        let spread = variation.delay_spread;
        let delay_cycles = if spread == 0 {
            d
        } else {
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let k = ((noise.uniform() * (2 * spread + 1) as f64) as usize).min(2 * spread);
            (d + k).saturating_sub(spread)
        };
        let mut mass_scale = [1.0; LINK_COUNT];
        let mut com_offset = [[0.0; 3]; LINK_COUNT];
        for i in 0..LINK_COUNT {
            mass_scale[i] = 1.0 + normal(&mut noise, variation.mass_rel_std);
            for c in &mut com_offset[i] {
                *c = normal(&mut noise, variation.com_std);
            }
        }
        let friction = uniform(&mut noise, variation.friction);
        let rolling_deceleration = uniform(&mut noise, variation.rolling_deceleration);
        Self {
            seed,
            ball_offset,
            stiffness_scale,
            delay_cycles,
            mass_scale,
            com_offset,
            friction,
            rolling_deceleration,
        }
    }

    /// The true ball position for a perceived `ball`, m.
    #[must_use]
    pub fn true_ball(&self, ball: &Vector2<f64>) -> Vector2<f64> {
        ball + Vector2::new(self.ball_offset[0], self.ball_offset[1])
    }

    /// The robot and world the physics plant simulates for this draw: `model` with the drawn
    /// masses (inertias scaled alike) and centres of mass, `params` with the drawn gain, delay,
    /// friction and rolling deceleration. The engine keeps the nominal ones: it does not know.
    #[must_use]
    pub fn apply(&self, model: &RobotModel, params: &KickParams) -> (RobotModel, KickParams) {
        let mut m = model.clone();
        for (i, link) in m.links.iter_mut().enumerate() {
            let s = self.mass_scale[i];
            link.mass *= s;
            link.inertia *= s;
            link.com += Vector3::from(self.com_offset[i]);
        }
        let mut p = *params;
        p.physics.servo.stiffness *= self.stiffness_scale;
        p.plant.delay_cycles = self.delay_cycles;
        p.physics.foot.friction = self.friction;
        p.physics.ball.rolling_deceleration = self.rolling_deceleration;
        (m, p)
    }

    /// The model's total mass change for this draw, kg (for tables).
    #[must_use]
    pub fn mass_change(&self, model: &RobotModel) -> f64 {
        model
            .links
            .iter()
            .zip(self.mass_scale)
            .map(|(l, s)| l.mass * (s - 1.0))
            .sum()
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, clippy::cast_precision_loss)] // values without variation are exact
mod tests {
    use super::*;

    fn stats(x: &[f64]) -> (f64, f64) {
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
        (mean, var.sqrt())
    }

    #[test]
    fn the_draws_have_the_stated_means_and_spreads() {
        let params = KickParams::default();
        let v = Variation::default();
        let draws: Vec<Draw> = (0..4000).map(|k| Draw::sample(&v, &params, k)).collect();
        let (m, s) = stats(&draws.iter().map(|d| d.ball_offset[0]).collect::<Vec<_>>());
        // Standard error of the mean 5 mm/√4000 = 0.08 mm; of the std about 0.06 mm (the ±3σ
        // cut lowers the std by 1.4 %).
        assert!(m.abs() < 0.0004, "ball x mean {m}");
        assert!((s - 0.005 * 0.986).abs() < 0.0003, "ball x std {s}");
        let (m, s) = stats(&draws.iter().map(|d| d.ball_offset[1]).collect::<Vec<_>>());
        assert!(
            m.abs() < 0.0004 && (s - 0.005 * 0.986).abs() < 0.0003,
            "{m} {s}"
        );
        let (m, s) = stats(&draws.iter().map(|d| d.stiffness_scale).collect::<Vec<_>>());
        assert!(
            (m - 1.0).abs() < 0.008 && (s - 0.0986).abs() < 0.006,
            "{m} {s}"
        );
        let (m, s) = stats(&draws.iter().map(|d| d.mass_scale[3]).collect::<Vec<_>>());
        assert!(
            (m - 1.0).abs() < 0.003 && (s - 0.03 * 0.986).abs() < 0.002,
            "{m} {s}"
        );
        let (m, s) = stats(&draws.iter().map(|d| d.com_offset[5][2]).collect::<Vec<_>>());
        assert!(
            m.abs() < 0.0002 && (s - 0.002 * 0.986).abs() < 0.00015,
            "{m} {s}"
        );
        // Uniform in [0.8, 1.2]: mean 1, std 0.4/√12 = 0.1155.
        let (m, s) = stats(&draws.iter().map(|d| d.friction).collect::<Vec<_>>());
        assert!(
            (m - 1.0).abs() < 0.006 && (s - 0.1155).abs() < 0.004,
            "{m} {s}"
        );
        assert!(draws.iter().all(|d| (0.8..=1.2).contains(&d.friction)));
        let (m, _) = stats(
            &draws
                .iter()
                .map(|d| d.rolling_deceleration)
                .collect::<Vec<_>>(),
        );
        assert!((m - 0.30).abs() < 0.002, "{m}");
        // The delay: nominal ± 1, each about a third of the draws.
        let d = params.plant.delay_cycles;
        for k in [d - 1, d, d + 1] {
            let share = draws.iter().filter(|x| x.delay_cycles == k).count() as f64 / 4000.0;
            assert!((share - 1.0 / 3.0).abs() < 0.03, "delay {k}: {share}");
        }
        // Cut at ± 3 σ.
        assert!(
            draws
                .iter()
                .all(|d| d.ball_offset[0].abs() <= 0.015 + 1e-15)
        );
    }

    #[test]
    fn a_seed_gives_one_draw_and_another_seed_another() {
        let params = KickParams::default();
        let v = Variation::default();
        assert_eq!(Draw::sample(&v, &params, 7), Draw::sample(&v, &params, 7));
        assert_ne!(Draw::sample(&v, &params, 7), Draw::sample(&v, &params, 8));
    }

    #[test]
    fn without_variation_the_draw_is_the_nominal_kick() {
        let params = KickParams::default();
        let model = RobotModel::nao_v6();
        let d = Draw::sample(&Variation::none(&params), &params, 3);
        let (m, p) = d.apply(&model, &params);
        assert_eq!(p, params);
        assert_eq!(m.links, model.links);
        assert_eq!(
            d.true_ball(&Vector2::new(0.17, -0.1)),
            Vector2::new(0.17, -0.1)
        );
    }

    #[test]
    fn only_one_source_varies_that_source() {
        let params = KickParams::default();
        let v = Variation::default().only(&[Source::Friction], &params);
        let d = Draw::sample(&v, &params, 11);
        assert_eq!(d.ball_offset, [0.0, 0.0]);
        assert_eq!(d.stiffness_scale, 1.0);
        assert!(d.mass_scale.iter().all(|s| *s == 1.0));
        assert!((0.8..=1.2).contains(&d.friction) && d.friction != 1.0);
    }

    #[test]
    fn spreads_out_of_range_are_refused_with_their_name() {
        let v = Variation {
            friction: [1.2, 0.8],
            ..Variation::default()
        };
        let e = v.validate().unwrap_err();
        assert_eq!(e.name, "friction");
        let v = Variation {
            ball_position_std: f64::NAN,
            ..Variation::default()
        };
        assert!(
            v.validate()
                .unwrap_err()
                .to_string()
                .contains("ball_position_std")
        );
        assert!(Variation::default().validate().is_ok());
    }
}
