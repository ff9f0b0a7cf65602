//! Kick phases and the demanded ZMP ("bathtub", paper Fig. 4).
//!
//! The kick runs through nine phases: the ZMP moves onto the support foot (both feet down), the
//! kick foot follows the five spline segments (strike-out r₀→r₁, approach r₁→r₂, ball contact
//! r₂→r₃, swing-out r₃→r₄, retraction r₄→r₅), is lowered the last `end_raise` to just above the ground and set
//! down slowly until touchdown is sensed, and the ZMP moves back between the feet.
//!
//! The demanded ZMP moves from the stand ZMP p_s (the COM's ground projection at the start) to the
//! target p_t on the support sole along a cubic Bézier with flat ends (control points p_s, p_s, p_t,
//! p_t, i.e. the smoothstep s(u) = 3u² − 2u³) during `shift_duration`, is held while the foot moves
//! and is lowered, and moves back the same way. The two shift phases end when their balance
//! condition holds after the ramp (ZMP within `settle_tolerance` of the end value — onto the
//! support foot with the previewing LQR: no more than that towards the kick foot, [`at_goal`] —
//! and moving slower than `settle_speed`) or when `settle_timeout` has passed after the ramp; the spline phases end
//! after their durations, the lowering at the sensed touchdown (or its nominal duration on a plant
//! without foot sensors).
//!
//! The preview controller needs the demanded ZMP N cycles ahead. It is computed from this phase
//! plan at every cycle (never appended cycle by cycle), assuming that the current phase ends at its
//! nominal time (a shift phase past its ramp: now) and the later phases last their nominal
//! durations, so the preview stays in step when a phase ends early.

use crate::Foot;
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// The position half of a shift phase's balance condition: `error` = p − p_goal (support frame,
/// m) within `tolerance` (m) of the ramp's end value, ‖e‖ < tol. Onto the support foot
/// ([`Phase::ShiftToSupport`]) with the LQR previewing the kick leg's weight (`leaning`,
/// [`crate::control::lqr::LqrParams::preview`]) only the side towards the kick foot is bounded:
/// |eₓ| < tol and e_y·σ < tol, σ = ±1 the kick foot's side. That LQR leans against the
/// strike-out before it comes and holds the ZMP up to 8 mm further onto the support foot (the
/// paper's ±25° kicks with the torso rolled, [`super::KickParams::torso_roll`]); the kick foot
/// then carries less, which is what the shift is for, and a two-sided condition waited for a
/// ZMP that leaning keeps away, until the timeout. The other controllers track the demanded ZMP
/// itself and keep the two-sided condition.
#[must_use]
pub(super) fn at_goal(
    phase: Phase,
    leaning: bool,
    support: Foot,
    error: &Vector2<f64>,
    tolerance: f64,
) -> bool {
    if leaning && phase == Phase::ShiftToSupport {
        let towards_kick_foot = error.y * support.other().lateral_sign();
        error.x.abs() < tolerance && towards_kick_foot < tolerance
    } else {
        error.norm() < tolerance
    }
}

/// A phase of the kick.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// The ZMP moves from between the feet onto the support foot.
    ShiftToSupport,
    /// Spline segment 0: r₀ → r₁ (strike-out).
    StrikeOut,
    /// Spline segment 1: r₁ → r₂ (approach to the ball).
    Approach,
    /// Spline segment 2: r₂ → r₃ (ball contact).
    BallContact,
    /// Spline segment 3: r₃ → r₄ (swing-out).
    SwingOut,
    /// Spline segment 4: r₄ → r₅ (back above the start).
    Retract,
    /// The foot is lowered from r₅ to the ground.
    LowerFoot,
    /// The ZMP moves back between the feet.
    ShiftBack,
    /// The kick is over.
    Done,
}

impl Phase {
    /// All phases in order.
    pub const ALL: [Self; 9] = [
        Self::ShiftToSupport,
        Self::StrikeOut,
        Self::Approach,
        Self::BallContact,
        Self::SwingOut,
        Self::Retract,
        Self::LowerFoot,
        Self::ShiftBack,
        Self::Done,
    ];

    /// Position in [`Phase::ALL`].
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The next phase (`Done` stays).
    #[must_use]
    pub const fn next(self) -> Self {
        let i = self as usize;
        if i + 1 < Self::ALL.len() {
            Self::ALL[i + 1]
        } else {
            Self::Done
        }
    }

    /// The spline segment of a spline phase.
    #[must_use]
    pub const fn spline_segment(self) -> Option<usize> {
        match self {
            Self::StrikeOut => Some(0),
            Self::Approach => Some(1),
            Self::BallContact => Some(2),
            Self::SwingOut => Some(3),
            Self::Retract => Some(4),
            _ => None,
        }
    }

    /// Whether both feet are on the ground (the support polygon is the hull of both soles).
    #[must_use]
    pub const fn double_support(self) -> bool {
        matches!(self, Self::ShiftToSupport | Self::ShiftBack | Self::Done)
    }

    /// Whether the phase ends on a balance condition (rather than after a fixed duration).
    #[must_use]
    pub const fn ends_on_balance(self) -> bool {
        matches!(self, Self::ShiftToSupport | Self::ShiftBack)
    }

    /// Snake-case name.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::ShiftToSupport => "shift_to_support",
            Self::StrikeOut => "strike_out",
            Self::Approach => "approach",
            Self::BallContact => "ball_contact",
            Self::SwingOut => "swing_out",
            Self::Retract => "retract",
            Self::LowerFoot => "lower_foot",
            Self::ShiftBack => "shift_back",
            Self::Done => "done",
        }
    }

    /// Human-readable name for a user interface ("shift to support", …).
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::ShiftToSupport => "shift to support",
            Self::StrikeOut => "strike-out",
            Self::Approach => "approach",
            Self::BallContact => "ball contact",
            Self::SwingOut => "swing-out",
            Self::Retract => "retract",
            Self::LowerFoot => "lower foot",
            Self::ShiftBack => "shift back",
            Self::Done => "done",
        }
    }
}

/// Why a phase ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PhaseEnd {
    /// After its fixed duration (spline phases, lowering).
    Duration,
    /// The balance condition held (ZMP near its target and slow).
    Balanced,
    /// The balance condition (a shift phase) or the touchdown (the lowering) did not come in time.
    Timeout,
    /// The lowering: the kick foot's sensors felt the ground.
    Touchdown,
}

/// The nominal phase plan of one kick.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PhasePlan {
    /// Nominal duration of each phase (shift phases: the ramp; `Done`: 0), s.
    pub durations: [f64; 9],
    /// Stand ZMP p_s (support frame), m.
    pub stand_zmp: Vector2<f64>,
    /// Target ZMP p_t on the support sole (support frame), m.
    pub target_zmp: Vector2<f64>,
}

/// s(u) = 3u² − 2u³ on [0, 1] (clamped): the cubic Bézier with control values 0, 0, 1, 1.
#[must_use]
pub fn smoothstep(u: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    u * u * (3.0 - 2.0 * u)
}

impl PhasePlan {
    /// How far through its nominal duration `phase` is at time `t` after it began, t / Δ (a shift
    /// phase: its ramp; past its end > 1, unclamped). The ZMP reference of a shift phase is
    /// smoothstep of it, and the kick foot's unloading follows the same progress.
    #[must_use]
    pub fn ramp_progress(&self, phase: Phase, t: f64) -> f64 {
        t / self.durations[phase.index()]
    }

    /// The demanded ZMP in `phase` at time `t` after the phase began.
    #[must_use]
    pub fn reference(&self, phase: Phase, t: f64) -> Vector2<f64> {
        let (s, g) = (self.stand_zmp, self.target_zmp);
        match phase {
            Phase::ShiftToSupport => s + (g - s) * smoothstep(self.ramp_progress(phase, t)),
            Phase::ShiftBack => g + (s - g) * smoothstep(self.ramp_progress(phase, t)),
            Phase::Done => s,
            _ => g,
        }
    }

    /// The (phase, time in phase) at `t + dt·(i + 1)` for i = 0, 1, …, where the current `phase`
    /// began `t` ago: future phases are assumed to take their nominal durations, the current one to
    /// end at its nominal end (a shift phase past its ramp: now).
    fn walk(&self, phase: Phase, t: f64, dt: f64) -> impl Iterator<Item = (Phase, f64)> + '_ {
        let mut ph = phase;
        // When the current phase is assumed to end, relative to now, and its local time now.
        let mut end = (self.durations[ph.index()] - t).max(0.0);
        let mut local_offset = t;
        (1u32..).map(move |i| {
            let tau = dt * f64::from(i);
            while tau > end && ph != Phase::Done {
                let start = end;
                ph = ph.next();
                end = start + self.durations[ph.index()];
                local_offset = -start;
            }
            (ph, local_offset + tau)
        })
    }

    /// Fills `out` with the (phase, time in phase) at `t + dt·(i + 1)` for i = 0 … len − 1 (see
    /// the module documentation for how the future phases are timed).
    pub fn schedule(&self, phase: Phase, t: f64, dt: f64, out: &mut [(Phase, f64)]) {
        for (slot, step) in out.iter_mut().zip(self.walk(phase, t, dt)) {
            *slot = step;
        }
    }

    /// The kick clock (time since the kick foot started moving) of a moment in `phase`, `t` after
    /// it began; `None` before the strike-out and after the lowering.
    #[must_use]
    pub fn kick_clock(&self, phase: Phase, t: f64) -> Option<f64> {
        let start: f64 = match phase {
            Phase::StrikeOut
            | Phase::Approach
            | Phase::BallContact
            | Phase::SwingOut
            | Phase::Retract
            | Phase::LowerFoot => self.durations[1..phase.index()].iter().sum(),
            _ => return None,
        };
        Some(start + t)
    }

    /// Fills `out` with the demanded ZMP at `t + dt·(i + 1)` (see [`PhasePlan::schedule`]).
    pub fn preview(&self, phase: Phase, t: f64, dt: f64, out: &mut [Vector2<f64>]) {
        for (slot, (ph, local)) in out.iter_mut().zip(self.walk(phase, t, dt)) {
            *slot = self.reference(ph, local);
        }
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    clippy::needless_range_loop,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss
)]
mod tests {
    use super::*;

    fn plan() -> PhasePlan {
        PhasePlan {
            durations: [1.0, 0.1, 0.1, 0.1, 0.05, 0.5, 0.2, 1.0, 0.0],
            stand_zmp: Vector2::new(0.01, -0.05),
            target_zmp: Vector2::new(0.025, -0.008),
        }
    }

    #[test]
    fn bathtub_is_smooth_and_reaches_its_ends() {
        let p = plan();
        assert_eq!(p.reference(Phase::ShiftToSupport, 0.0), p.stand_zmp);
        assert_eq!(p.reference(Phase::ShiftToSupport, 1.0), p.target_zmp);
        assert_eq!(p.reference(Phase::BallContact, 0.05), p.target_zmp);
        assert_eq!(p.reference(Phase::ShiftBack, 2.0), p.stand_zmp);
        // flat ends: zero slope at both ends of the ramp
        let h = 1e-6;
        let slope0 = (p.reference(Phase::ShiftToSupport, h) - p.stand_zmp).norm() / h;
        let slope1 = (p.target_zmp - p.reference(Phase::ShiftToSupport, 1.0 - h)).norm() / h;
        assert!(slope0 < 1e-4 && slope1 < 1e-4);
    }

    #[test]
    fn schedule_and_kick_clock_agree_with_the_preview() {
        let p = plan();
        let dt = 0.01;
        let mut sched = vec![(Phase::Done, 0.0); 300];
        let mut refs = vec![Vector2::zeros(); 300];
        p.schedule(Phase::Approach, 0.02, dt, &mut sched);
        p.preview(Phase::Approach, 0.02, dt, &mut refs);
        for (s, r) in sched.iter().zip(&refs) {
            assert_eq!(p.reference(s.0, s.1), *r);
        }
        // kick clock: Approach starts after StrikeOut (0.1 s)
        assert!((p.kick_clock(Phase::Approach, 0.02).unwrap() - 0.12).abs() < 1e-15);
        assert!((p.kick_clock(Phase::LowerFoot, 0.0).unwrap() - 0.85).abs() < 1e-15);
        assert!(p.kick_clock(Phase::ShiftBack, 0.0).is_none());
        assert!((p.kick_clock(sched[0].0, sched[0].1).unwrap() - 0.13).abs() < 1e-12);
    }

    #[test]
    fn preview_follows_the_phase_plan() {
        let p = plan();
        let dt = 0.01;
        let mut w = vec![Vector2::zeros(); 300];
        // at the start: the ramp of the first phase, then the hold, then the way back
        p.preview(Phase::ShiftToSupport, 0.0, dt, &mut w);
        assert!((w[49] - p.reference(Phase::ShiftToSupport, 0.5)).norm() < 1e-15);
        assert_eq!(w[149], p.target_zmp);
        // the kick phases sum to 1.05 s; ShiftBack starts at 2.05 s and is halfway at 2.55 s
        assert!((w[254] - p.reference(Phase::ShiftBack, 0.5)).norm() < 1e-12);
        // a shift phase that waits past its ramp assumes it ends now
        p.preview(Phase::ShiftToSupport, 1.3, dt, &mut w);
        let after_kick = 1.05 / dt; // ShiftBack starts 1.05 s from now
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let k = (after_kick + 50.0).round() as usize - 1;
        assert!(
            (w[k] - p.reference(Phase::ShiftBack, 0.5)).norm() < 1e-12,
            "{}",
            w[k]
        );
        // from within a spline phase
        p.preview(Phase::Retract, 0.3, dt, &mut w);
        assert_eq!(w[0], p.target_zmp);
        let k = ((0.2 + 0.2 + 1.0) / dt).round() as usize - 1;
        assert_eq!(w[k], p.stand_zmp);
    }
}
