//! Handing the weight over between the feet ([`HandoverParams`]; issue "Kicks a real NAO can
//! execute", item 2): the kick foot is unloaded while the weight shifts to the support foot and
//! lifts only when it carries almost nothing, and after the touchdown it is turned on its FSRs
//! until it stands on its whole sole, so that the weight can shift back onto it.
//!
//! All of it reads the kick foot's force-sensitive resistors; on a plant without them (the servo
//! plant) nothing here acts.

use super::HandoverParams;
use super::phase::smoothstep;
use crate::Foot;
use crate::robot::fsr::{foot_readings, fsr_positions};
use nalgebra::{Rotation3, Vector2};

/// The kick foot's handover state: its unloading lift before the strike-out and its flattening
/// tilt after the touchdown.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Handover {
    /// The unloading lift of the kick foot before the strike-out, m.
    pub(super) unload_height: f64,
    /// The kick foot's load fraction at the first cycle of the shift to the support foot.
    shift_start_load: Option<f64>,
    /// The kick sole's commanded roll (x) and pitch (y) after the touchdown, rad.
    tilt: Vector2<f64>,
    /// The kick sole's commanded height change while the weight shifts back onto it, m
    /// (negative: pressed into the ground).
    pub(super) load_height: f64,
}

impl Handover {
    /// During the shift ramp at progress `progress` ∈ [0, 1]: moves the unloading lift so that
    /// the kick foot's load (`load`, fraction of the weight) follows L₀·(1 − smoothstep(s)),
    /// h ← clamp(h + clamp(g·(L − L*)·ΔT, ±v·ΔT), 0, h_max) ([`HandoverParams::unload_gain`]);
    /// nothing without FSRs (`load` `None`) or with a zero gain.
    pub(super) fn follow_unload_schedule(
        &mut self,
        h: &HandoverParams,
        load: Option<f64>,
        progress: f64,
        dt: f64,
    ) {
        let Some(load) = load else {
            return;
        };
        if h.unload_gain <= 0.0 {
            return;
        }
        let start = *self.shift_start_load.get_or_insert(load);
        let wanted = start * (1.0 - smoothstep(progress));
        let step =
            (h.unload_gain * (load - wanted) * dt).clamp(-h.unload_speed * dt, h.unload_speed * dt);
        self.unload_height = (self.unload_height + step).clamp(0.0, h.unload_max_height);
    }

    /// After the shift ramp, while the kick foot still carries `load` > `unload_load`: raises
    /// it by g·L·ΔT clamped to [v/4, v]·ΔT (v·ΔT with a zero gain), at most to `unload_max_height`.
    pub(super) fn unload_after_ramp(&mut self, h: &HandoverParams, load: f64, dt: f64) {
        let speed = if h.unload_gain > 0.0 {
            (h.unload_gain * load).clamp(0.25 * h.unload_speed, h.unload_speed)
        } else {
            h.unload_speed
        };
        self.unload_height = (self.unload_height + speed * dt).min(h.unload_max_height);
    }

    /// During the shift back: moves the kick sole's height so that its load `load` (fraction of
    /// the weight) follows `wanted`, the share the ZMP reference gives it,
    /// d ← clamp(d − clamp(g·(L* − L)·ΔT, ±v·ΔT), −h_max, h_max) with g
    /// [`HandoverParams::load_gain`] and the unloading's speed v and height h_max: a foot that carries less than
    /// its share is pressed down, one that carries more is relieved. Without it the kick foot
    /// stays at the height where the touchdown was sensed, and the weight can only move onto it by
    /// the whole robot rolling towards it. Nothing with a zero gain.
    pub(super) fn follow_load_schedule(
        &mut self,
        h: &HandoverParams,
        load: f64,
        wanted: f64,
        dt: f64,
    ) {
        if h.load_gain <= 0.0 {
            return;
        }
        let step =
            (h.load_gain * (wanted - load) * dt).clamp(-h.unload_speed * dt, h.unload_speed * dt);
        self.load_height =
            (self.load_height - step).clamp(-h.unload_max_height, h.unload_max_height);
    }

    /// One cycle of the kick sole's levelling in the air while it is lowered
    /// ([`HandoverParams::level_gain`]): with (φₘ, θₘ) its roll and pitch in the support frame
    /// measured by the encoders (forward kinematics of the estimated joint angles, `measured`,
    /// rad), φ ← clamp(φ − k·φₘ·ΔT, ±φ_max) and alike θ, so that the foot meets the ground flat
    /// although the loaded, compliant legs hold it rolled.
    pub(super) fn level(&mut self, h: &HandoverParams, measured: &Vector2<f64>, dt: f64) {
        if h.level_gain <= 0.0 {
            return;
        }
        let max = h.flatten_max_tilt;
        self.tilt = (self.tilt - measured * (h.level_gain * dt)).map(|a| a.clamp(-max, max));
    }

    /// One cycle of the kick sole's flattening on the ground ([`HandoverParams::flatten_gain`]):
    /// with e the centre of pressure of the kick foot's four FSRs (`fsr`, N, left foot first)
    /// minus their centre, both in its sole frame, m, φ ← clamp(φ + k·e_y·ΔT, ±φ_max),
    /// θ ← clamp(θ − k·e_x·ΔT, ±θ_max): the edge it presses on is raised. Nothing while the
    /// foot carries less than `touchdown_load` of `weight` (N).
    pub(super) fn flatten(
        &mut self,
        h: &HandoverParams,
        fsr: &[f64; 8],
        kick: Foot,
        weight: f64,
        dt: f64,
    ) {
        if h.flatten_gain <= 0.0 {
            return;
        }
        let positions = fsr_positions(kick);
        let mut force = 0.0;
        let mut moment = Vector2::zeros();
        let mut centre = Vector2::zeros();
        for (f, s) in foot_readings(fsr, kick).iter().zip(positions) {
            let s = Vector2::new(s[0], s[1]);
            let f = f.max(0.0);
            force += f;
            moment += s * f;
            centre += s * 0.25;
        }
        if !(force >= h.touchdown_load * weight && force > 0.0) {
            return;
        }
        let e = moment / force - centre;
        let step = Vector2::new(e.y, -e.x) * (h.flatten_gain * dt);
        let max = h.flatten_max_tilt;
        self.tilt = (self.tilt + step).map(|a| a.clamp(-max, max));
    }

    /// The kick sole's commanded orientation in the support frame: flat, turned by the
    /// flattening's roll φ and pitch θ, R = R_y(θ)·R_x(φ) (nalgebra's `from_euler_angles` with
    /// no yaw, its matrix written out with [`crate::math::sin_cos`]: the same bits on every
    /// target).
    pub(super) fn sole_rotation(&self) -> Rotation3<f64> {
        let (sr, cr) = crate::math::sin_cos(self.tilt.x);
        let (sp, cp) = crate::math::sin_cos(self.tilt.y);
        Rotation3::from_matrix_unchecked(nalgebra::Matrix3::new(
            cp,
            sp * sr,
            sp * cr,
            0.0,
            cr,
            -sr,
            -sp,
            cp * sr,
            cp * cr,
        ))
    }

    /// The flattening's roll and pitch, rad.
    pub(super) const fn tilt(&self) -> Vector2<f64> {
        self.tilt
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // the clamps return their bounds exactly
mod tests {
    use super::*;

    fn readings(kick: Foot, per_sensor: [f64; 4]) -> [f64; 8] {
        let mut f = [0.0; 8];
        let offset = match kick {
            Foot::Left => 0,
            Foot::Right => 4,
        };
        f[offset..offset + 4].copy_from_slice(&per_sensor);
        f
    }

    #[test]
    fn a_foot_carrying_less_than_its_share_is_pressed_down_and_one_carrying_more_relieved() {
        let h = HandoverParams::default();
        let dt = 0.012;
        let mut s = Handover::default();
        // 10 % of the weight where the reference gives it 30 %: down by g·0.2·ΔT.
        s.follow_load_schedule(&h, 0.1, 0.3, dt);
        assert!(
            (s.load_height + h.load_gain * 0.2 * dt).abs() < 1e-15,
            "{}",
            s.load_height
        );
        // Far more than its share: relieved at most at the unloading speed.
        let before = s.load_height;
        s.follow_load_schedule(&h, 1.0, 0.0, dt);
        let rise = s.load_height - before;
        assert!(rise > 0.0 && rise <= h.unload_speed * dt + 1e-15, "{rise}");
        // Bounded by the unloading height either way.
        for _ in 0..10_000 {
            s.follow_load_schedule(&h, 0.0, 1.0, dt);
        }
        assert_eq!(s.load_height, -h.unload_max_height);
        let off = HandoverParams {
            load_gain: 0.0,
            ..h
        };
        let mut s = Handover::default();
        s.follow_load_schedule(&off, 0.0, 1.0, dt);
        assert_eq!(s.load_height, 0.0);
    }

    #[test]
    fn levelling_turns_the_command_against_the_measured_tilt_and_settles_where_it_cancels() {
        let h = HandoverParams::default();
        let dt = 0.012;
        let mut s = Handover::default();
        // A leg that holds the sole rolled 1° and pitched −0.5° more than commanded.
        let deflection = Vector2::new(1f64.to_radians(), -0.5f64.to_radians());
        for _ in 0..200 {
            let measured = s.tilt() + deflection;
            s.level(&h, &measured, dt);
        }
        assert!((s.tilt() + deflection).norm() < 1e-6, "{}", s.tilt());
        let off = HandoverParams {
            level_gain: 0.0,
            ..h
        };
        let mut s = Handover::default();
        s.level(&off, &deflection, dt);
        assert_eq!(s.tilt(), Vector2::zeros());
    }

    #[test]
    fn a_foot_pressed_on_its_right_edge_is_rolled_to_raise_that_edge() {
        let h = HandoverParams::default();
        let mut s = Handover::default();
        // Right foot: front-left, front-right, rear-left, rear-right; the right-hand (−y) FSRs
        // carry the load.
        s.flatten(
            &h,
            &readings(Foot::Right, [0.0, 10.0, 0.0, 10.0]),
            Foot::Right,
            50.0,
            0.012,
        );
        let tilt = s.tilt();
        assert!(tilt.x < 0.0, "{tilt}");
        // The FSRs are not quite a rectangle: a little pitch comes with it.
        assert!(tilt.y.abs() < 0.05 * tilt.x.abs(), "{tilt}");
        // The commanded sole's right-hand edge (−y) is then higher than its left-hand edge.
        let r = s.sole_rotation();
        let right_edge = r * nalgebra::Vector3::new(0.0, -0.05, 0.0);
        assert!(right_edge.z > 0.0, "{right_edge}");
    }

    #[test]
    fn a_foot_pressed_on_its_toes_is_pitched_to_raise_the_toes() {
        let h = HandoverParams::default();
        let mut s = Handover::default();
        s.flatten(
            &h,
            &readings(Foot::Left, [10.0, 10.0, 0.0, 0.0]),
            Foot::Left,
            50.0,
            0.012,
        );
        let toe = s.sole_rotation() * nalgebra::Vector3::new(0.1, 0.0, 0.0);
        assert!(toe.z > 0.0, "{toe}");
        assert!(s.tilt().x.abs() < 0.05 * s.tilt().y.abs(), "{}", s.tilt());
    }

    #[test]
    fn the_step_is_the_gain_times_the_offset_and_the_tilt_is_bounded() {
        let h = HandoverParams::default();
        let mut s = Handover::default();
        // All on the front-right FSR of the left foot: e = s_fr − centre.
        let fsr = readings(Foot::Left, [0.0, 20.0, 0.0, 0.0]);
        s.flatten(&h, &fsr, Foot::Left, 50.0, 0.01);
        let centre = crate::robot::fsr::FSR_LEFT
            .iter()
            .fold(Vector2::zeros(), |c, p| c + Vector2::new(p[0], p[1]) * 0.25);
        let e = Vector2::new(
            crate::robot::fsr::FSR_LEFT[1][0],
            crate::robot::fsr::FSR_LEFT[1][1],
        ) - centre;
        let expected = Vector2::new(e.y, -e.x) * (h.flatten_gain * 0.01);
        assert!(
            (s.tilt() - expected).norm() < 1e-15,
            "{} vs {expected}",
            s.tilt()
        );
        for _ in 0..100_000 {
            s.flatten(&h, &fsr, Foot::Left, 50.0, 0.01);
        }
        assert_eq!(s.tilt().map(f64::abs).max(), h.flatten_max_tilt);
    }

    #[test]
    fn a_centred_or_light_or_switched_off_foot_is_left_flat() {
        let h = HandoverParams::default();
        let mut s = Handover::default();
        // Equal readings: the centre of pressure is the FSRs' centre.
        s.flatten(
            &h,
            &readings(Foot::Right, [5.0; 4]),
            Foot::Right,
            50.0,
            0.012,
        );
        assert!(s.tilt().norm() < 1e-15);
        let mut s = Handover::default();
        // Below the touchdown load (10 % of 50 N): not on the ground.
        s.flatten(
            &h,
            &readings(Foot::Right, [0.0, 4.0, 0.0, 0.0]),
            Foot::Right,
            50.0,
            0.012,
        );
        assert_eq!(s.tilt(), Vector2::zeros());
        // The other foot's readings do not count.
        s.flatten(
            &h,
            &readings(Foot::Left, [0.0, 20.0, 0.0, 0.0]),
            Foot::Right,
            50.0,
            0.012,
        );
        assert_eq!(s.tilt(), Vector2::zeros());
        let off = HandoverParams {
            flatten_gain: 0.0,
            ..h
        };
        s.flatten(
            &off,
            &readings(Foot::Right, [0.0, 20.0, 0.0, 0.0]),
            Foot::Right,
            50.0,
            0.012,
        );
        assert_eq!(s.tilt(), Vector2::zeros());
    }
}
