//! The kick foot against the support foot: the clearance between the two foot solids along the
//! whole commanded kick-foot path (issue "Kicks a real NAO can execute", item 3).
//!
//! Each foot solid is a vertical prism: its outline seen from above
//! ([`RobotModel::foot_outline`]) from the sole up to the solid height h
//! ([`crate::sim::world::FootParams::solid_height`], 30 mm). The support foot stands at the origin;
//! the kick foot is flat at the commanded sole position r = (x, y, z) (the engine keeps it level).
//! With d_xy the signed distance of the two outlines seen from above
//! ([`crate::geometry::convex_distance`], negative when they overlap) and d_z = z − h the gap
//! between the support foot's top and the kick sole, the clearance is
//! - d_xy where the prisms overlap in height (d_z ≤ 0),
//! - d_z where they overlap seen from above (d_xy ≤ 0, the kick foot passes over the support foot),
//! - √(d_xy² + d_z²) otherwise (edge over edge).
//!
//! The path is sampled every millisecond from the strike-out to the end of the touchdown.
//!
//! **Routing: raise.** Where the spline passes within the clearance c of the support foot seen
//! from above (d_xy < c + 2 mm) lower than h + c + 2 mm, it must go higher: the needed raise is
//! n(s) = h + c + 2 mm − z(s) there (0 elsewhere), and the raise applied is its smooth envelope
//! L(s) = min(E(s), N·σ(s/F)·σ((T − s)/F)), E(s) = max_σ n(σ)·w((s − σ)/W(n(σ))),
//! w(u) = 1 − σ(|u|) for |u| ≤ 1 (σ the smoothstep, whose steepest slope is 1.5), with the
//! flank's half-width W(n) = max(120 ms, 1.5·n/v_r): no flank rises faster than
//! v_r = [`KickParams::foot_raise_speed`] (default 0.3 m/s), nor their maximum E. The cap, the
//! highest need N = max n faded in at the strike-out (the foot leaves the ground at rest) and
//! out at the end of the spline over F = max(60 ms, 1.5·N/v_r), rises no faster either, and
//! neither does the smaller of the two (where T > 2F, the fades do not overlap). A raise that
//! rises at once (formerly a fixed 60 ms fade-in: 42 mm at ~1 m/s) asks the knee for more than
//! twice its velocity limit; the servos lag, the foot swings forward and down, and an outward kick met the
//! ball in its wind-up (the −45° kick at (0.17, −0.10) m launched at −0.4°). The top view, the
//! contact segment (at the kick height, above h + c for the default 40 mm) and the timing are
//! unchanged; the foot rises earlier and lands later. The clearance of the raised path is then
//! checked; where it fails, the search tries the kick at a longer duration T
//! ([`super::Adaptation::DurationStretchedForRaise`]), whose slower wind-up leaves the slower
//! raise the time it needs.

use super::KickParams;
use super::foot_path::{FootRaise, kick_sole_target, nominal_lowering};
use super::phase::Phase;
use super::phase::smoothstep;
use crate::Foot;
use crate::geometry::{PreparedPolygon, convex_distance, minkowski_difference};
use crate::robot::model::RobotModel;
use crate::trajectory::KickPlan;
use nalgebra::{Vector2, Vector3};

/// The smallest clearance between the feet along a kick-foot path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootClearance {
    /// The clearance, m (negative: the solids overlap).
    pub clearance: f64,
    /// Kick clock (time since the strike-out began) where it occurs, s.
    pub time: f64,
    /// The phase there.
    pub phase: Phase,
    /// The kick sole's position there (support frame), m.
    pub kick_sole: Vector3<f64>,
}

/// The clearance of the two foot solids with the kick sole at `kick_sole` (module
/// documentation), m.
#[must_use]
pub fn feet_clearance(
    support_outline: &[Vector2<f64>],
    kick_outline: &[Vector2<f64>],
    height: f64,
    kick_sole: &Vector3<f64>,
) -> f64 {
    combine(
        convex_distance(support_outline, kick_outline, &kick_sole.xy()),
        kick_sole.z - height,
    )
}

/// The clearance from the distance seen from above d_xy and the height gap d_z (module
/// documentation), m.
fn combine(d_xy: f64, d_z: f64) -> f64 {
    if d_z <= 0.0 {
        d_xy
    } else if d_xy <= 0.0 {
        d_z
    } else {
        d_xy.hypot(d_z)
    }
}

/// The two foot solids of a kick, prepared for many clearance queries along its path: their
/// Minkowski difference seen from above (support ⊖ kick, [`minkowski_difference`]: O(n + m) per
/// query instead of the O(n·m) of [`convex_distance`]), their bounding boxes and height.
pub(super) struct Feet {
    /// Support outline ⊖ kick outline (support-foot frame), counter-clockwise, m, prepared for
    /// its distance queries.
    difference: PreparedPolygon,
    /// Bounding boxes of the support and the kick outline.
    support_box: (Vector2<f64>, Vector2<f64>),
    kick_box: (Vector2<f64>, Vector2<f64>),
    /// Height of the solids, m.
    height: f64,
}

impl Feet {
    /// The feet of a kick over `support`.
    pub(super) fn new(model: &RobotModel, params: &KickParams, support: Foot) -> Self {
        let support_outline = model.foot_outline(support);
        let kick_outline = model.foot_outline(support.other());
        Self {
            difference: PreparedPolygon::new(&minkowski_difference(
                &support_outline,
                &kick_outline,
            )),
            support_box: bounding_box(&support_outline),
            kick_box: bounding_box(&kick_outline),
            height: params.physics.foot.solid_height,
        }
    }

    /// The signed distance seen from above with the kick sole at `kick_xy`, m.
    fn distance_xy(&self, kick_xy: &Vector2<f64>) -> f64 {
        // [`crate::geometry::convex_distance_from_difference`], bit for bit.
        -self.difference.margin(kick_xy)
    }

    /// [`feet_clearance`] with the kick sole at `kick_sole`, m.
    fn clearance(&self, kick_sole: &Vector3<f64>) -> f64 {
        combine(self.distance_xy(&kick_sole.xy()), kick_sole.z - self.height)
    }

    /// A lower bound on the distance seen from above ([`box_gap`]), m.
    fn gap(&self, kick_xy: &Vector2<f64>) -> f64 {
        box_gap(&self.support_box, &self.kick_box, kick_xy)
    }
}

/// The axis-aligned bounding box of an outline: (min, max) corners, m.
fn bounding_box(outline: &[Vector2<f64>]) -> (Vector2<f64>, Vector2<f64>) {
    outline.iter().fold(
        (
            Vector2::repeat(f64::INFINITY),
            Vector2::repeat(f64::NEG_INFINITY),
        ),
        |(lo, hi), p| (lo.inf(p), hi.sup(p)),
    )
}

/// A lower bound on the distance seen from above between an outline with bounding box `a` and
/// one with bounding box `b` shifted by `shift`: the gap between the boxes, m (0 where they
/// overlap). Where it is at least the clearance that matters, the exact distance
/// ([`Feet::distance_xy`], O(n + m) in the outlines' vertices) need not be computed.
fn box_gap(
    a: &(Vector2<f64>, Vector2<f64>),
    b: &(Vector2<f64>, Vector2<f64>),
    shift: &Vector2<f64>,
) -> f64 {
    let gx = (b.0.x + shift.x - a.1.x)
        .max(a.0.x - (b.1.x + shift.x))
        .max(0.0);
    let gy = (b.0.y + shift.y - a.1.y)
        .max(a.0.y - (b.1.y + shift.y))
        .max(0.0);
    gx.hypot(gy)
}

/// The raise that keeps the kick foot clear of the support foot (module documentation).
#[must_use]
pub fn raise_for_clearance(
    model: &RobotModel,
    params: &KickParams,
    plan: &KickPlan,
    support: Foot,
) -> FootRaise {
    raise_with(&Feet::new(model, params, support), params, plan)
}

/// [`raise_for_clearance`] with the feet prepared.
pub(super) fn raise_with(feet: &Feet, params: &KickParams, plan: &KickPlan) -> FootRaise {
    let total = plan.duration();
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let n = (total / RAISE_STEP).ceil() as usize;
    #[allow(clippy::cast_precision_loss)]
    let at = |k: usize| (k as f64 * RAISE_STEP).min(total);
    let needed = needed_raise(feet, params, plan, n, &at);
    // The samples that need a raise (usually a few dozen of the path's hundreds): only they
    // contribute to the envelope (the others give 0, its floor). Each with its need n, its
    // flank's half-width W(n) and how many samples that spans.
    let speed = params.foot_raise_speed;
    let mut raised: Vec<Raised> = (0..=n)
        .filter(|&j| needed[j] > 0.0)
        .map(|j| {
            let width = raise_width(needed[j], speed);
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let reach = (width / RAISE_STEP).ceil() as usize;
            Raised {
                at: j,
                need: needed[j],
                width,
                reach,
            }
        })
        .collect();
    let (Some(first), Some(last)) = (raised.first().map(|r| r.at), raised.last().map(|r| r.at))
    else {
        return FootRaise::none();
    };
    // Highest need first: a term is n times a factor in [0, 1], so once the envelope is at
    // least the next need no later term can raise it (the maximum is exact in any order).
    raised.sort_by(|a, b| b.need.total_cmp(&a.need));
    let highest = raised[0].need;
    let fade = raise_fade(highest, speed);
    let widest = raised.iter().map(|r| r.reach).max().unwrap_or(0);
    let lift = (0..=n)
        .map(|k| {
            if k + widest < first || k > last + widest {
                return 0.0;
            }
            let mut envelope: f64 = 0.0;
            for r in &raised {
                if r.need <= envelope {
                    break;
                }
                let gap = k.abs_diff(r.at);
                if gap > r.reach {
                    continue;
                }
                #[allow(clippy::cast_precision_loss)]
                let u = gap as f64 * RAISE_STEP / r.width;
                envelope = envelope.max(r.need * (1.0 - smoothstep(u)));
            }
            let s = at(k);
            envelope.min(highest * smoothstep(s / fade) * smoothstep((total - s) / fade))
        })
        .collect();
    FootRaise {
        step: RAISE_STEP,
        lift,
    }
}

/// A sample of the path that needs a raise ([`raise_with`]).
struct Raised {
    /// Its index k (s = k·[`RAISE_STEP`]).
    at: usize,
    /// The raise it needs n, m.
    need: f64,
    /// Its flank's half-width W(n), s ([`raise_width`]).
    width: f64,
    /// ⌈W/[`RAISE_STEP`]⌉: beyond that many samples its term is 0.
    reach: usize,
}

/// The raise's sample interval, s.
const RAISE_STEP: f64 = 0.002;
/// The narrowest half-width W of a needed raise's flank, s.
const RAISE_WIDTH: f64 = 0.12;
/// The shortest fade-in and fade-out F of the raise, s.
const RAISE_FADE: f64 = 0.06;

/// The half-width of the flank of a needed raise of n m (module documentation): at least
/// [`RAISE_WIDTH`], and wide enough that the flank n·(1 − σ(|u|)), whose steepest slope is
/// 1.5·n/W (the smoothstep's 1.5 at u = ½), rises no faster than `speed` m/s: W = max(W₀,
/// 1.5·n/v_r), s.
fn raise_width(n: f64, speed: f64) -> f64 {
    RAISE_WIDTH.max(1.5 * n / speed)
}

/// The fade-in and fade-out of a raise whose highest need is n m: F = max(F₀, 1.5·n/v_r), s
/// (as [`raise_width`]: the ramp n·σ(s/F) that caps the raise rises from the ground no faster
/// than v_r).
fn raise_fade(n: f64, speed: f64) -> f64 {
    RAISE_FADE.max(1.5 * n / speed)
}

/// The needed raise n(s) at the raise's samples s = k·[`RAISE_STEP`], k = 0 … `n` (`at` gives s),
/// m: h + c + 2 mm − z(s) where the spline passes within c + 2 mm of the support foot seen from
/// above, 0 elsewhere (module documentation).
fn needed_raise(
    feet: &Feet,
    params: &KickParams,
    plan: &KickPlan,
    n: usize,
    at: &impl Fn(usize) -> f64,
) -> Vec<f64> {
    let target = feet.height + params.foot_clearance + 0.002;
    let near = params.foot_clearance + 0.002;
    // The distance seen from above is 1-Lipschitz in the kick sole's position (a signed
    // distance to a convex set), so the last one computed, less how far the sole has moved
    // since, bounds it from below; where that bound clears `near` by far more than rounding
    // (1 nm) the sample needs no raise, as the exact distance would say.
    let mut last: Option<(Vector2<f64>, f64)> = None;
    (0..=n)
        .map(|k| {
            let p = plan.evaluate(at(k)).position;
            let xy = p.xy();
            if feet.gap(&xy) >= near {
                return 0.0;
            }
            if let Some((q, d)) = last
                && d - (xy - q).norm() >= near + 1e-9
            {
                return 0.0;
            }
            let d_xy = feet.distance_xy(&xy);
            last = Some((xy, d_xy));
            if d_xy < near {
                (target - p.z).max(0.0)
            } else {
                0.0
            }
        })
        .collect()
}

/// The smallest foot clearance along the commanded path of `plan` raised by `raise` (the
/// spline, the lowering and the touchdown; no unloading lift, which only adds clearance) with
/// `support` the support foot.
#[must_use]
pub fn path_clearance(
    model: &RobotModel,
    params: &KickParams,
    plan: &KickPlan,
    raise: &FootRaise,
    support: Foot,
) -> FootClearance {
    clearance_with(&Feet::new(model, params, support), params, plan, raise)
}

/// [`path_clearance`] with the feet prepared.
pub(super) fn clearance_with(
    feet: &Feet,
    params: &KickParams,
    plan: &KickPlan,
    raise: &FootRaise,
) -> FootClearance {
    let total = plan.duration() + nominal_lowering(params);
    let step = 0.001;
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let n = (total / step).ceil() as usize;
    let mut worst = FootClearance {
        clearance: f64::INFINITY,
        time: 0.0,
        phase: Phase::StrikeOut,
        kick_sole: plan.reference_points[0],
    };
    for k in 0..=n {
        #[allow(clippy::cast_precision_loss)]
        let s = (k as f64 * step).min(total);
        let r = kick_sole_target(plan, params, raise, Some(s), 0.0);
        // The boxes' gap (with the height gap) bounds the clearance from below: a sample that
        // cannot be the new smallest is skipped.
        // (Where the bound is 0 — the boxes overlap, the sole below the support foot's top — the
        // clearance may be negative, below a negative smallest one: never skipped.)
        let bound = feet.gap(&r.xy()).hypot((r.z - feet.height).max(0.0));
        if bound > 0.0 && bound >= worst.clearance {
            continue;
        }
        let c = feet.clearance(&r);
        if c < worst.clearance {
            worst = FootClearance {
                clearance: c,
                time: s,
                phase: super::feasibility::phase_at(plan, s),
                kick_sole: r,
            };
        }
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trajectory::{KickRequest, plan};

    /// The default parameters with the paper's retraction time Δ₄ = 4‖r₅ − r₄‖/v uncapped: its
    /// shorter strike-out dips the kick foot beside the support foot, the geometry these tests
    /// need (with the default third of T the same kicks clear it).
    fn paper_timing() -> KickParams {
        let mut params = KickParams::default();
        params.planner.retract_share_max = 1.0;
        params
    }

    #[test]
    fn the_feet_at_the_stand_are_22_mm_apart_and_a_foot_above_clears_by_its_height() {
        let model = RobotModel::nao_v6();
        let left = model.foot_outline(Foot::Left);
        let right = model.foot_outline(Foot::Right);
        // 100 mm apart, inner sole edges at ±38.77 mm
        let c = feet_clearance(&left, &right, 0.03, &Vector3::new(0.0, -0.1, 0.0));
        assert!((c - 0.02246).abs() < 2e-4, "{c}");
        // right above the support foot, 5 mm above its top
        let c = feet_clearance(&left, &right, 0.03, &Vector3::new(0.0, 0.0, 0.035));
        assert!((c - 0.005).abs() < 1e-12, "{c}");
        // overlapping on the ground
        assert!(feet_clearance(&left, &right, 0.03, &Vector3::new(0.0, -0.05, 0.0)) < -0.02);
    }

    #[test]
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    fn the_bounding_box_shortcut_finds_the_same_smallest_clearance_as_every_sample() {
        let model = RobotModel::nao_v6();
        let params = paper_timing();
        let planner = crate::engine::planner_params(&model, &params).unwrap();
        let (support, kick) = (
            model.foot_outline(Foot::Left),
            model.foot_outline(Foot::Right),
        );
        let height = params.physics.foot.solid_height;
        let mut overlapped = false;
        for (y, deg) in [(-0.10, 0.0), (-0.05, 0.0), (-0.08, -30.0), (-0.12, 30.0)] {
            let request = KickRequest {
                ball: Vector2::new(0.17, y),
                direction: f64::to_radians(deg),
                duration: 0.9,
                ..KickRequest::default()
            };
            let p = plan(&request, &planner).unwrap();
            // Raised, and not raised (where the feet overlap: negative clearances).
            for raise in [
                raise_for_clearance(&model, &params, &p, Foot::Left),
                FootRaise::none(),
            ] {
                let fast = path_clearance(&model, &params, &p, &raise, Foot::Left);
                let total = p.duration() + nominal_lowering(&params);
                let brute = (0..=(total / 0.001).ceil() as usize)
                    .map(|k| {
                        let s = (k as f64 * 0.001).min(total);
                        let r = kick_sole_target(&p, &params, &raise, Some(s), 0.0);
                        feet_clearance(&support, &kick, height, &r)
                    })
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    (fast.clearance - brute).abs() < 1e-12,
                    "{y} {deg}: {fast:?} vs {brute}"
                );
                overlapped |= brute < -0.005;
            }
            // The box gap never exceeds the exact distance.
            for k in 0..200 {
                let r = p.evaluate(p.duration() * f64::from(k) / 200.0).position;
                let exact = convex_distance(&support, &kick, &r.xy());
                let gap = box_gap(&bounding_box(&support), &bounding_box(&kick), &r.xy());
                assert!(gap <= exact.max(0.0) + 1e-12, "{gap} > {exact}");
            }
        }
        // The unraised kick before the gap overlaps the support foot: the shortcut must not skip
        // samples below a negative smallest clearance (it did until 2026-12-24).
        assert!(overlapped);
    }

    /// The raise as the module documentation states it, every sample's exact distance and
    /// every term of the envelope evaluated: [`raise_with`]'s shortcuts must give its bits.
    #[allow(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        clippy::cast_precision_loss
    )]
    fn raise_evaluated_everywhere(feet: &Feet, params: &KickParams, plan: &KickPlan) -> Vec<f64> {
        const STEP: f64 = 0.002;
        let v = params.foot_raise_speed;
        let width = |n: f64| f64::max(0.12, 1.5 * n / v);
        let target = feet.height + params.foot_clearance + 0.002;
        let near = params.foot_clearance + 0.002;
        let total = plan.duration();
        let n = (total / STEP).ceil() as usize;
        let at = |k: usize| (k as f64 * STEP).min(total);
        let needed: Vec<f64> = (0..=n)
            .map(|k| {
                let p = plan.evaluate(at(k)).position;
                if feet.distance_xy(&p.xy()) < near {
                    (target - p.z).max(0.0)
                } else {
                    0.0
                }
            })
            .collect();
        if needed.iter().all(|&v| v == 0.0) {
            return FootRaise::none().lift;
        }
        let highest = needed.iter().copied().fold(0.0, f64::max);
        let fade = f64::max(0.06, 1.5 * highest / v);
        let reach = (width(highest) / STEP).ceil() as usize;
        (0..=n)
            .map(|k| {
                let envelope = (k.saturating_sub(reach)..=(k + reach).min(n))
                    .map(|j| {
                        let u = (k as f64 - j as f64).abs() * STEP / width(needed[j]);
                        needed[j] * (1.0 - smoothstep(u))
                    })
                    .fold(0.0, f64::max);
                let s = at(k);
                envelope.min(highest * smoothstep(s / fade) * smoothstep((total - s) / fade))
            })
            .collect()
    }

    #[test]
    fn the_raise_skips_only_what_cannot_change_it() {
        let model = RobotModel::nao_v6();
        let params = paper_timing();
        let planner = crate::engine::planner_params(&model, &params).unwrap();
        let feet = Feet::new(&model, &params, Foot::Left);
        let mut raised = 0;
        for (x, y, deg) in [
            (0.17, -0.05, 0.0),
            (0.17, -0.02, 30.0),
            (0.19, -0.04, -30.0),
            (0.16, -0.03, 60.0),
            (0.17, -0.10, 0.0),
        ] {
            let request = KickRequest {
                ball: Vector2::new(x, y),
                direction: f64::to_radians(deg),
                duration: 0.9,
                ..KickRequest::default()
            };
            let Ok(p) = plan(&request, &planner) else {
                continue;
            };
            let fast = raise_with(&feet, &params, &p).lift;
            let every = raise_evaluated_everywhere(&feet, &params, &p);
            assert_eq!(fast.len(), every.len(), "{x} {y} {deg}");
            for (a, b) in fast.iter().zip(&every) {
                assert!(a.to_bits() == b.to_bits(), "{x} {y} {deg}: {a} vs {b}");
            }
            raised += usize::from(fast.iter().any(|&v| v > 0.0));
        }
        assert!(raised >= 3, "{raised} of the kicks need a raise");
    }

    #[test]
    fn a_ball_in_front_of_the_kick_foot_keeps_the_feet_apart_and_one_before_the_gap_does_not() {
        let model = RobotModel::nao_v6();
        let params = paper_timing();
        let planner = crate::engine::planner_params(&model, &params).unwrap();
        let at = |y: f64, duration: f64| {
            let request = KickRequest {
                ball: Vector2::new(0.17, y),
                duration,
                ..KickRequest::default()
            };
            let p = plan(&request, &planner).unwrap();
            let none = path_clearance(&model, &params, &p, &FootRaise::none(), Foot::Left);
            let raise = raise_for_clearance(&model, &params, &p, Foot::Left);
            let raised = path_clearance(&model, &params, &p, &raise, Foot::Left);
            (none, raise, raised)
        };
        // in front of the kick foot: nothing to route around
        let (front, raise, _) = at(-0.10, 0.9);
        assert!(front.clearance > 0.015, "{front:?}");
        assert_eq!(raise, FootRaise::none());
        // in front of the gap between the feet: the spline's strike-out rises beside the
        // support foot at once. At T 0.9 s a raise that rises no faster than v_r cannot lift the
        // foot clear before it gets there (the search then tries a longer T); at one of the
        // longer durations the search tries it can.
        let (gap, _, raised) = at(-0.05, 0.9);
        assert!(gap.clearance < 0.0, "{gap:?}");
        assert!(raised.clearance < params.foot_clearance, "{raised:?}");
        let Some((gap, raise, raised)) = crate::engine::adapt::RAISE_STRETCH
            .iter()
            .map(|f| at(-0.05, 0.9 * f))
            .find(|(_, _, raised)| raised.clearance >= params.foot_clearance)
        else {
            panic!("no longer duration clears");
        };
        assert!(gap.clearance < 0.0, "{gap:?}");
        assert!(raise.max() > 0.005 && raise.max() < 0.05, "{}", raise.max());
        assert!(raised.clearance >= params.foot_clearance, "{raised:?}");
        // the raise starts and ends at zero, is continuous and rises and falls no faster than
        // v_r (the smoothstep's slope between samples: at most 1.5·n/W ≤ v_r, and the fade's
        // product adds at most as much again where both change)
        assert!(
            raise.at(0.0).abs() < 1e-12 && raise.lift.last().copied().unwrap_or(1.0).abs() < 1e-12
        );
        let steepest = raise
            .lift
            .windows(2)
            .map(|w| (w[1] - w[0]).abs() / raise.step)
            .fold(0.0, f64::max);
        assert!(
            steepest <= params.foot_raise_speed * 1.01,
            "{steepest} m/s against {} m/s",
            params.foot_raise_speed
        );
        // A faster raise speed gives the former fixed fade-in of 60 ms and clears at T 0.9 s.
        let fast = KickParams {
            foot_raise_speed: 2.0,
            ..params
        };
        let request = KickRequest {
            ball: Vector2::new(0.17, -0.05),
            duration: 0.9,
            ..KickRequest::default()
        };
        let p = plan(&request, &planner).unwrap();
        let raise = raise_for_clearance(&model, &fast, &p, Foot::Left);
        let raised = path_clearance(&model, &fast, &p, &raise, Foot::Left);
        assert!(raised.clearance >= fast.foot_clearance, "{raised:?}");
        let steepest = raise
            .lift
            .windows(2)
            .map(|w| (w[1] - w[0]).abs() / raise.step)
            .fold(0.0, f64::max);
        assert!(steepest > 0.6, "{steepest} m/s");
    }
}
