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

/// A counter-clockwise convex polygon prepared for many [`convex_margin`] queries (the feet's
/// Minkowski difference at every sample of a kick-foot path): each edge's start, direction and
/// length are computed once, and the distance to the boundary outside is taken as one square
/// root of the least squared distance. [`PreparedPolygon::margin`] gives the same bits as
/// [`convex_margin`] (the same operations on the same values; √ is monotonic and correctly
/// rounded, so √(min dᵢ²) = min √dᵢ²).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PreparedPolygon {
    /// How many vertices the polygon has.
    vertices: usize,
    /// Its first vertex, m (the polygon of one vertex is that point; zero when it has none).
    first: Vector2<f64>,
    /// Per edge of non-zero length: start a, direction e = b − a, ‖e‖ and ‖e‖·‖e‖.
    edges: Vec<(Vector2<f64>, Vector2<f64>, f64, f64)>,
}

impl PreparedPolygon {
    /// Prepares `polygon` (counter-clockwise, convex).
    #[must_use]
    pub fn new(polygon: &[Vector2<f64>]) -> Self {
        let n = polygon.len();
        let edges = (0..n)
            .filter_map(|i| {
                let (a, b) = (polygon[i], polygon[(i + 1) % n]);
                let e = b - a;
                let len = e.norm();
                (len != 0.0).then_some((a, e, len, len * len))
            })
            .collect();
        Self {
            vertices: n,
            first: polygon.first().copied().unwrap_or_else(Vector2::zeros),
            edges,
        }
    }

    /// [`convex_margin`] of `p`, m: positive inside, negative outside, −∞ for no vertices.
    #[must_use]
    pub fn margin(&self, p: &Vector2<f64>) -> f64 {
        match self.vertices {
            0 => return f64::NEG_INFINITY,
            1 => return -(p - self.first).norm(),
            _ => {}
        }
        let mut inside = true;
        let mut min_edge = f64::INFINITY;
        for (a, e, len, _) in &self.edges {
            let side = e.perp(&(p - a)) / len;
            if side < 0.0 {
                // Outside: the nearest edge's distance is not needed.
                inside = false;
                break;
            }
            min_edge = min_edge.min(side);
        }
        if inside {
            return min_edge;
        }
        let mut min_dist2 = f64::INFINITY;
        for (a, e, _, len2) in &self.edges {
            let t = ((p - a).dot(e) / len2).clamp(0.0, 1.0);
            min_dist2 = min_dist2.min((p - (a + e * t)).norm_squared());
        }
        -min_dist2.sqrt()
    }
}

/// Signed distance between two counter-clockwise convex polygons `a` and `b` offset by `shift`
/// (b's points are b + shift), m: positive when they are apart (the shortest distance between
/// them), negative when they overlap (minus the penetration depth: the shortest translation that
/// separates them, by the separating-axis theorem over both polygons' edge normals). Returns +∞
/// if either polygon is empty.
#[must_use]
pub fn convex_distance(a: &[Vector2<f64>], b: &[Vector2<f64>], shift: &Vector2<f64>) -> f64 {
    if a.is_empty() || b.is_empty() {
        return f64::INFINITY;
    }
    // The largest separation along any edge normal: > 0 means apart (a lower bound on the
    // distance), ≤ 0 means overlapping along every axis (its magnitude is the penetration depth).
    let mut separation = f64::NEG_INFINITY;
    for (poly, other, sign) in [(a, b, 1.0), (b, a, -1.0)] {
        let n = poly.len();
        for i in 0..n {
            let (p, q) = (poly[i], poly[(i + 1) % n]);
            let e = q - p;
            let len = e.norm();
            if len == 0.0 {
                continue;
            }
            // Outward normal of a counter-clockwise polygon.
            let normal = Vector2::new(e.y, -e.x) / len;
            // Points of `other` relative to this polygon's frame.
            let offset = shift * sign;
            let nearest = other
                .iter()
                .map(|v| (v + offset - p).dot(&normal))
                .fold(f64::INFINITY, f64::min);
            separation = separation.max(nearest);
        }
    }
    if separation <= 0.0 {
        return separation;
    }
    // Apart: the exact distance is the smallest vertex–edge distance either way.
    let mut d = f64::INFINITY;
    for (poly, other, sign) in [(a, b, 1.0), (b, a, -1.0)] {
        let n = poly.len();
        for i in 0..n {
            let (p, q) = (poly[i], poly[(i + 1) % n]);
            let e = q - p;
            let len2 = e.norm_squared();
            for v in other {
                let w = v + shift * sign - p;
                let t = if len2 > 0.0 {
                    (w.dot(&e) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                d = d.min((w - e * t).norm());
            }
        }
    }
    d
}

/// The Minkowski difference a ⊖ b = {x − y : x ∈ a, y ∈ b} of two counter-clockwise convex
/// polygons without collinear vertices (as [`convex_hull`] gives them), as a counter-clockwise
/// convex polygon. It holds exactly the shifts s for which a and b + s overlap, so that the
/// signed distance of the two polygons is the signed distance of s to it:
/// [`convex_distance`](a, b, s) = −[`convex_margin`](a ⊖ b, s), in O(n + m) per shift instead of
/// O(n·m) (what the foot-clearance check evaluates at every millisecond of a kick).
///
/// Built in O(n + m) as the Minkowski sum a ⊕ (−b) (−b, b turned by 180°, is counter-clockwise
/// too): both start at their lowest vertex and their edges are merged by direction. Polygons of
/// fewer than three vertices take the hull of all n·m differences instead.
#[must_use]
pub fn minkowski_difference(a: &[Vector2<f64>], b: &[Vector2<f64>]) -> Vec<Vector2<f64>> {
    let negated: Vec<Vector2<f64>> = b.iter().map(|v| -v).collect();
    if a.len() < 3 || b.len() < 3 {
        let differences: Vec<Vector2<f64>> = a
            .iter()
            .flat_map(|x| negated.iter().map(move |y| x + y))
            .collect();
        return convex_hull(&differences);
    }
    // The lowest (then leftmost) vertex: where a counter-clockwise walk starts with edges
    // pointing at angles in [0, 2π).
    let lowest = |p: &[Vector2<f64>]| {
        (0..p.len())
            .min_by(|&i, &j| p[i].y.total_cmp(&p[j].y).then(p[i].x.total_cmp(&p[j].x)))
            .unwrap_or(0)
    };
    let (p, q) = (a, negated.as_slice());
    let (n, m) = (p.len(), q.len());
    let (i0, j0) = (lowest(p), lowest(q));
    let at = |poly: &[Vector2<f64>], start: usize, k: usize| poly[(start + k) % poly.len()];
    let mut out = Vec::with_capacity(n + m);
    let (mut i, mut j) = (0, 0);
    while i < n || j < m {
        out.push(at(p, i0, i) + at(q, j0, j));
        let edge_p = at(p, i0, i + 1) - at(p, i0, i);
        let edge_q = at(q, j0, j + 1) - at(q, j0, j);
        // Whichever edge turns less comes first; parallel edges together.
        let turn = if i >= n {
            -1.0
        } else if j >= m {
            1.0
        } else {
            edge_p.perp(&edge_q)
        };
        if turn >= 0.0 {
            i += 1;
        }
        if turn <= 0.0 {
            j += 1;
        }
    }
    out
}

/// Signed distance between two convex polygons a and b + `shift` from their Minkowski difference
/// `difference` = a ⊖ b ([`minkowski_difference`]), m: as [`convex_distance`] (positive apart,
/// minus the penetration depth when overlapping, +∞ for an empty polygon).
#[must_use]
pub fn convex_distance_from_difference(difference: &[Vector2<f64>], shift: &Vector2<f64>) -> f64 {
    -convex_margin(difference, shift)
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

    fn square(c: Vector2<f64>, h: f64) -> Vec<Vector2<f64>> {
        [(-h, -h), (h, -h), (h, h), (-h, h)]
            .iter()
            .map(|(x, y)| c + Vector2::new(*x, *y))
            .collect()
    }

    #[test]
    fn a_prepared_polygon_gives_the_same_bits_as_convex_margin() {
        // A regular 40-gon with a degenerate (repeated) vertex, a triangle, a point, nothing.
        let mut round: Vec<Vector2<f64>> = (0..40)
            .map(|k| {
                let a = f64::from(k) * std::f64::consts::TAU / 40.0;
                Vector2::new(0.031 + 0.07 * a.cos(), -0.012 + 0.05 * a.sin())
            })
            .collect();
        round.insert(7, round[7]);
        let triangle = vec![
            Vector2::new(0.0, 0.0),
            Vector2::new(0.1, 0.01),
            Vector2::new(0.02, 0.09),
        ];
        for polygon in [round, triangle, vec![Vector2::new(0.3, -0.2)], Vec::new()] {
            let prepared = PreparedPolygon::new(&polygon);
            for i in -30..=30 {
                for j in -30..=30 {
                    let p = Vector2::new(f64::from(i) * 0.0071, f64::from(j) * 0.0053);
                    let (a, b) = (convex_margin(&polygon, &p), prepared.margin(&p));
                    assert!(a.to_bits() == b.to_bits(), "{p:?}: {a} vs {b}");
                }
            }
        }
    }

    #[test]
    fn convex_distance_of_squares_apart_diagonal_and_overlapping() {
        let a = square(Vector2::zeros(), 1.0);
        let b = square(Vector2::zeros(), 1.0);
        // side by side, 0.5 apart
        assert!((convex_distance(&a, &b, &Vector2::new(2.5, 0.0)) - 0.5).abs() < 1e-12);
        // corner to corner: the Euclidean distance, not the axis separation
        let d = convex_distance(&a, &b, &Vector2::new(3.0, 3.0));
        assert!((d - 2f64.sqrt()).abs() < 1e-12, "{d}");
        // overlapping by 0.25 along x (less than along y)
        let d = convex_distance(&a, &b, &Vector2::new(1.75, 0.5));
        assert!((d + 0.25).abs() < 1e-12, "{d}");
        // symmetric in the order
        let s = Vector2::new(0.7, -2.9);
        let d1 = convex_distance(&a, &b, &s);
        let d2 = convex_distance(&b, &a, &(-s));
        assert!((d1 - d2).abs() < 1e-12, "{d1} {d2}");
        assert_eq!(convex_distance(&a, &[], &s), f64::INFINITY);
    }

    #[test]
    fn the_minkowski_difference_gives_the_distance_of_squares() {
        let a = square(Vector2::zeros(), 1.0);
        let b = square(Vector2::zeros(), 0.5);
        let m = minkowski_difference(&a, &b);
        // a ⊖ b of squares of half-sides 1 and 0.5: the square of half-side 1.5
        assert_eq!(m.len(), 4);
        assert!((polygon_area(&m) - 9.0).abs() < 1e-12);
        for s in [(2.0, 0.0), (1.0, 0.3), (3.0, 3.0), (0.0, 0.0), (-1.6, 0.2)] {
            let s = Vector2::new(s.0, s.1);
            let exact = convex_distance(&a, &b, &s);
            let fast = convex_distance_from_difference(&m, &s);
            assert!((exact - fast).abs() < 1e-12, "{s:?}: {exact} vs {fast}");
        }
        assert_eq!(
            convex_distance_from_difference(&minkowski_difference(&a, &[]), &Vector2::zeros()),
            f64::INFINITY
        );
    }

    proptest::proptest! {
        /// The Minkowski difference and the pairwise separating-axis computation agree on any
        /// pair of convex polygons and any shift (apart, touching, overlapping).
        #[test]
        fn the_minkowski_difference_agrees_with_the_pairwise_distance(
            pa in proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 3..12),
            pb in proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 3..12),
            sx in -3.0f64..3.0,
            sy in -3.0f64..3.0,
        ) {
            let hull = |p: &[(f64, f64)]| {
                convex_hull(&p.iter().map(|(x, y)| Vector2::new(*x, *y)).collect::<Vec<_>>())
            };
            let (a, b) = (hull(&pa), hull(&pb));
            proptest::prop_assume!(a.len() >= 3 && b.len() >= 3);
            let s = Vector2::new(sx, sy);
            let exact = convex_distance(&a, &b, &s);
            let fast = convex_distance_from_difference(&minkowski_difference(&a, &b), &s);
            proptest::prop_assert!((exact - fast).abs() < 1e-12, "{} vs {}", exact, fast);
        }
    }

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
