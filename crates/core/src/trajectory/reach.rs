//! Step 4: the largest ankle–hip distance over the curve (reachability, eq. 7) and the lowest
//! sole height.

use crate::bspline::{KickSpline, PolySegment};
use nalgebra::Vector3;

/// Step 4: the largest distance of the curve from `centre` over [0, T] and when it occurs.
///
/// Per segment: if all four Bézier control points lie within the best distance so far, the
/// segment cannot exceed it (‖x − c‖ is convex, so its maximum over the convex hull is at a
/// vertex) and is skipped. Otherwise g(t) = ‖B(t) − c‖² is sampled at 9 points and every local
/// maximum bracketed by a sign change of g′(t)/2 = (B − c)·Ḃ is refined by safeguarded Newton
/// iteration to 1e-13 s.
#[must_use]
pub fn max_reach_distance(spline: &KickSpline, centre: &Vector3<f64>) -> (f64, f64) {
    let mut best_d2 = (spline.evaluate_fast(0.0).position - centre).norm_squared();
    let mut best_t = 0.0;
    for seg in spline.segments() {
        let bez = crate::bspline::segment_bezier(seg);
        if bez
            .points
            .iter()
            .all(|p| (p - centre).norm_squared() <= best_d2)
        {
            continue;
        }
        let (d2, t) = segment_max_distance(seg, centre);
        if d2 > best_d2 {
            best_d2 = d2;
            best_t = t;
        }
    }
    (best_d2.sqrt(), best_t)
}

/// The largest squared distance of one segment from `centre` (see [`max_reach_distance`]).
///
/// With the segment in power form around its start, B(τ) − c = a₀ + a₁τ + a₂τ² + a₃τ³, the
/// half-derivative of the squared distance is the quintic
/// h(τ) = (B − c)·Ḃ = Σₖ (k/2) gₖ τ^{k−1}, gₖ = Σ_{i+j=k} aᵢ·aⱼ,
/// so sampling and Newton's method work on scalar polynomials (coefficients from ten dot
/// products) instead of vector ones; the distance at a maximum found is evaluated directly.
/// (g₀ = ‖a₀‖² does not enter h.)
pub(super) fn segment_max_distance(seg: &PolySegment, centre: &Vector3<f64>) -> (f64, f64) {
    const N: u32 = 8;
    let c = &seg.coefficients;
    let a0 = c[0] - centre;
    let (d01, d02, d03) = (a0.dot(&c[1]), a0.dot(&c[2]), a0.dot(&c[3]));
    let (d11, d12, d13) = (c[1].dot(&c[1]), c[1].dot(&c[2]), c[1].dot(&c[3]));
    let (d22, d23, d33) = (c[2].dot(&c[2]), c[2].dot(&c[3]), c[3].dot(&c[3]));
    // h(τ) = Σ hₖ τᵏ, h′(τ) = Σ (k + 1) hₖ₊₁ τᵏ.
    let h = [
        d01,
        2.0 * d02 + d11,
        3.0 * (d03 + d12),
        2.0 * (2.0 * d13 + d22),
        5.0 * d23,
        3.0 * d33,
    ];
    let dh = [h[1], 2.0 * h[2], 3.0 * h[3], 4.0 * h[4], 5.0 * h[5]];
    let horner = |p: &[f64], x: f64| p.iter().rev().fold(0.0, |acc, k| acc * x + k);
    let g = |t: f64| (seg.position(t) - centre).norm_squared();
    let duration = seg.duration();
    let step = duration / f64::from(N);
    let mut best = (g(seg.start), seg.start);
    let end = (g(seg.end), seg.end);
    if end.0 > best.0 {
        best = end;
    }
    let mut prev_tau = 0.0;
    let mut prev_h = horner(&h, 0.0);
    for k in 1..=N {
        let tau = if k == N {
            duration
        } else {
            step * f64::from(k)
        };
        let cur = horner(&h, tau);
        if prev_h > 0.0 && cur <= 0.0 {
            let tm = seg.start + refine_max(&h, &dh, prev_tau, tau);
            let val = g(tm);
            if val > best.0 {
                best = (val, tm);
            }
        }
        prev_tau = tau;
        prev_h = cur;
    }
    best
}

/// Safeguarded Newton iteration for the root of the polynomial h (coefficients from τ⁰ up,
/// derivative `dh`) on [a, b] where it falls from + to −, to 1e-13 s.
pub(super) fn refine_max(h: &[f64; 6], dh: &[f64; 5], mut a: f64, mut b: f64) -> f64 {
    let horner = |p: &[f64], x: f64| p.iter().rev().fold(0.0, |acc, k| acc * x + k);
    let mut t = 0.5 * (a + b);
    for _ in 0..50 {
        let f = horner(h, t);
        let df = horner(dh, t);
        if f > 0.0 {
            a = t;
        } else {
            b = t;
        }
        let newton = t - f / df;
        let next = if df < 0.0 && newton > a && newton < b {
            newton
        } else {
            0.5 * (a + b)
        };
        if (next - t).abs() < 1e-13 {
            return next;
        }
        t = next;
    }
    t
}

/// Lowest z of the curve: per segment the minimum of the cubic z(t) over the segment (end points
/// and the real roots of ż(t) inside).
pub(super) fn min_height(spline: &KickSpline) -> f64 {
    let mut lowest = f64::INFINITY;
    for seg in spline.segments() {
        let c = &seg.coefficients;
        lowest = lowest
            .min(seg.position(seg.start).z)
            .min(seg.position(seg.end).z);
        // ż(τ) = c1 + 2 c2 τ + 3 c3 τ²
        let (qa, qb, qc) = (3.0 * c[3].z, 2.0 * c[2].z, c[1].z);
        let mut roots = [f64::NAN; 2];
        if qa.abs() > 1e-300 {
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                let q = -0.5 * (qb + qb.signum() * disc.sqrt());
                roots = [q / qa, if q == 0.0 { f64::NAN } else { qc / q }];
            }
        } else if qb.abs() > 1e-300 {
            roots[0] = -qc / qb;
        }
        for tau in roots {
            if tau.is_finite() && tau > 0.0 && tau < seg.duration() {
                lowest = lowest.min(seg.position(seg.start + tau).z);
            }
        }
    }
    lowest
}
