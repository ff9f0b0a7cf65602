//! Planar geometry: convex hulls and convex-polygon distances (support polygons, ZMP margins).

use nalgebra::Vector2;

/// z component of (b − a) × (c − a): positive when a → b → c turns counter-clockwise.
#[must_use]
pub fn cross(a: &Vector2<f64>, b: &Vector2<f64>, c: &Vector2<f64>) -> f64 {
    (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)
}

/// The convex hull of `points`, counter-clockwise, starting at the lowest-x (then lowest-y) point,
/// without collinear points (Andrew's monotone chain, O(n log n)). Non-finite points are ignored.
#[must_use]
pub fn convex_hull(points: &[Vector2<f64>]) -> Vec<Vector2<f64>> {
    let mut p: Vec<Vector2<f64>> = points.to_vec();
    let mut hull = Vec::with_capacity(2 * p.len());
    convex_hull_into(&mut p, &mut hull);
    hull
}

/// [`convex_hull`] without allocating (when `hull` has room for 2·`points.len()` points): sorts
/// `points` in place (non-finite points are dropped from its order) and writes the hull into
/// `hull`.
pub fn convex_hull_into(points: &mut [Vector2<f64>], hull: &mut Vec<Vector2<f64>>) {
    hull.clear();
    // Non-finite points sort last and are cut off.
    points.sort_by(|a, b| {
        let fa = a.x.is_finite() && a.y.is_finite();
        let fb = b.x.is_finite() && b.y.is_finite();
        fb.cmp(&fa)
            .then(a.x.total_cmp(&b.x))
            .then(a.y.total_cmp(&b.y))
    });
    let finite = points
        .iter()
        .take_while(|v| v.x.is_finite() && v.y.is_finite())
        .count();
    let p = &points[..finite];
    // Distinct points only (p is sorted, so duplicates are adjacent).
    let distinct = |i: usize| i == 0 || p[i] != p[i - 1];
    let count = (0..p.len()).filter(|i| distinct(*i)).count();
    if count < 3 {
        hull.extend((0..p.len()).filter(|i| distinct(*i)).map(|i| p[i]));
        return;
    }
    for pass in 0..2 {
        let start = hull.len();
        for k in 0..p.len() {
            let i = if pass == 0 { k } else { p.len() - 1 - k };
            if !distinct(i) {
                continue;
            }
            let q = &p[i];
            while hull.len() >= start + 2
                && cross(&hull[hull.len() - 2], &hull[hull.len() - 1], q) <= 0.0
            {
                hull.pop();
            }
            hull.push(*q);
        }
        hull.pop();
    }
}

/// Signed area of a polygon (shoelace formula), positive when counter-clockwise.
#[must_use]
pub fn polygon_area(polygon: &[Vector2<f64>]) -> f64 {
    let n = polygon.len();
    let mut a = 0.0;
    for i in 0..n {
        let (p, q) = (polygon[i], polygon[(i + 1) % n]);
        a += p.x * q.y - q.x * p.y;
    }
    0.5 * a
}

/// Signed distance from `p` to the boundary of the counter-clockwise convex polygon `polygon`:
/// positive inside (distance to the nearest edge), negative outside (minus the distance to the
/// polygon). Returns −∞ for an empty polygon.
#[must_use]
pub fn convex_margin(polygon: &[Vector2<f64>], p: &Vector2<f64>) -> f64 {
    let n = polygon.len();
    if n == 0 {
        return f64::NEG_INFINITY;
    }
    if n == 1 {
        return -(p - polygon[0]).norm();
    }
    let mut inside = true;
    let mut min_edge = f64::INFINITY;
    let mut min_dist = f64::INFINITY;
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        let e = b - a;
        let len = e.norm();
        if len == 0.0 {
            continue;
        }
        // Distance to the edge's line, positive on the inner (left) side.
        let side = e.perp(&(p - a)) / len;
        if side < 0.0 {
            inside = false;
        }
        min_edge = min_edge.min(side);
        let t = ((p - a).dot(&e) / (len * len)).clamp(0.0, 1.0);
        min_dist = min_dist.min((p - (a + e * t)).norm());
    }
    if inside { min_edge } else { -min_dist }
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

    #[test]
    fn hull_of_square_with_interior_points() {
        let pts = [
            Vector2::new(0.0, 0.0),
            Vector2::new(1.0, 0.0),
            Vector2::new(1.0, 1.0),
            Vector2::new(0.0, 1.0),
            Vector2::new(0.5, 0.5),
            Vector2::new(0.5, 0.0),
        ];
        let h = convex_hull(&pts);
        assert_eq!(h.len(), 4);
        assert!((polygon_area(&h) - 1.0).abs() < 1e-15);
        assert!((convex_margin(&h, &Vector2::new(0.5, 0.5)) - 0.5).abs() < 1e-15);
        assert!((convex_margin(&h, &Vector2::new(0.5, 0.1)) - 0.1).abs() < 1e-15);
        assert!((convex_margin(&h, &Vector2::new(2.0, 0.5)) + 1.0).abs() < 1e-15);
        assert!((convex_margin(&h, &Vector2::new(2.0, 2.0)) + 2f64.sqrt()).abs() < 1e-15);
    }
}
