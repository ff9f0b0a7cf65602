//! Triangle meshes of simple solids (CPU side, glam): boxes, capsules, spheres, prisms.
//!
//! Every mesh has per-vertex normals and counter-clockwise front faces seen from outside.

use bytemuck::{Pod, Zeroable};
use glam::{Vec2, Vec3};
use std::f32::consts::{PI, TAU};

/// A vertex of a lit mesh.
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
#[repr(C)]
pub struct MeshVertex {
    /// Position in the mesh frame.
    pub position: [f32; 3],
    /// Unit normal in the mesh frame.
    pub normal: [f32; 3],
}

/// An indexed triangle mesh.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshData {
    /// Vertices.
    pub vertices: Vec<MeshVertex>,
    /// Triangle indices into `vertices`.
    pub indices: Vec<u32>,
}

impl MeshData {
    fn push(&mut self, position: Vec3, normal: Vec3) -> u32 {
        // Meshes stay far below 2³² vertices.
        #[allow(clippy::cast_possible_truncation)]
        let index = self.vertices.len() as u32;
        self.vertices.push(MeshVertex {
            position: position.to_array(),
            normal: normal.normalize_or_zero().to_array(),
        });
        index
    }

    /// Appends `other` (for meshes made of several solids).
    pub fn append(&mut self, other: &Self) {
        #[allow(clippy::cast_possible_truncation)]
        let base = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.indices.extend(other.indices.iter().map(|i| i + base));
    }

    /// The mesh moved by `offset` (positions only).
    #[must_use]
    pub fn translated(mut self, offset: Vec3) -> Self {
        for v in &mut self.vertices {
            v.position = (Vec3::from_array(v.position) + offset).to_array();
        }
        self
    }

    /// Axis-aligned box with the given centre and half extents (flat-shaded faces).
    #[must_use]
    pub fn cuboid(centre: Vec3, half: Vec3) -> Self {
        let mut m = Self::default();
        for axis in 0..3 {
            for sign in [-1.0f32, 1.0] {
                let mut n = Vec3::ZERO;
                n[axis] = sign;
                // Two tangents such that u × v = n.
                let u = match axis {
                    0 => Vec3::Y,
                    1 => Vec3::Z,
                    _ => Vec3::X,
                };
                let v = n.cross(u);
                let corner = |a: f32, b: f32| centre + (n + u * a + v * b) * half;
                let i0 = m.push(corner(-1.0, -1.0), n);
                let i1 = m.push(corner(1.0, -1.0), n);
                let i2 = m.push(corner(1.0, 1.0), n);
                let i3 = m.push(corner(-1.0, 1.0), n);
                // Winding fixed up by `fix_winding` below.
                m.indices.extend_from_slice(&[i0, i2, i1, i0, i3, i2]);
            }
        }
        m.fix_winding();
        m
    }

    /// Capsule of `radius` around the segment from `a` to `b`.
    #[must_use]
    pub fn capsule(a: Vec3, b: Vec3, radius: f32, segments: u32) -> Self {
        let axis = b - a;
        let length = axis.length();
        let w = if length > 1e-6 {
            axis / length
        } else {
            Vec3::Z
        };
        let (u, v) = w.any_orthonormal_pair();
        let rings = segments / 2;
        let mut m = Self::default();
        // Rows from the bottom pole (at a) to the top pole (at b): a hemisphere around each end,
        // each row a centre and the elevation φ of its normals.
        let mut rows: Vec<(Vec3, f32)> = Vec::new();
        for i in 0..=rings {
            rows.push((a, -PI / 2.0 + (PI / 2.0) * i as f32 / rings as f32));
        }
        for i in 0..=rings {
            rows.push((b, (PI / 2.0) * i as f32 / rings as f32));
        }
        let ring = segments + 1;
        for (centre, phi) in &rows {
            for j in 0..=segments {
                let theta = TAU * j as f32 / segments as f32;
                let radial = u * theta.cos() + v * theta.sin();
                let n = radial * phi.cos() + w * phi.sin();
                m.push(*centre + n * radius, n);
            }
        }
        #[allow(clippy::cast_possible_truncation)]
        let row_count = rows.len() as u32;
        for r in 0..row_count - 1 {
            for j in 0..segments {
                let i0 = r * ring + j;
                let i1 = i0 + 1;
                let i2 = i0 + ring;
                let i3 = i2 + 1;
                m.indices.extend_from_slice(&[i0, i1, i3, i0, i3, i2]);
            }
        }
        m.fix_winding();
        m
    }

    /// Sphere of `radius` around `centre`.
    #[must_use]
    pub fn sphere(centre: Vec3, radius: f32, segments: u32) -> Self {
        Self::capsule(centre, centre, radius, segments)
    }

    /// Prism: the counter-clockwise polygon `outline` (xy) extruded from z = `z0` to `z1`.
    #[must_use]
    pub fn prism(outline: &[Vec2], z0: f32, z1: f32) -> Self {
        let mut m = Self::default();
        let n = outline.len();
        if n < 3 {
            return m;
        }
        // Caps: triangle fans (the outlines used are star-shaped around their centroid).
        let centroid = outline.iter().copied().sum::<Vec2>() / n as f32;
        for (z, normal) in [(z1, Vec3::Z), (z0, -Vec3::Z)] {
            let c = m.push(centroid.extend(z), normal);
            let first = m.vertices.len();
            for p in outline {
                m.push(p.extend(z), normal);
            }
            #[allow(clippy::cast_possible_truncation)]
            for k in 0..n {
                let a = (first + k) as u32;
                let b = (first + (k + 1) % n) as u32;
                m.indices.extend_from_slice(&[c, a, b]);
            }
        }
        // Walls: one quad per edge, flat-shaded.
        for k in 0..n {
            let p = outline[k];
            let q = outline[(k + 1) % n];
            let edge = q - p;
            let normal = Vec3::new(edge.y, -edge.x, 0.0);
            let i0 = m.push(p.extend(z0), normal);
            let i1 = m.push(q.extend(z0), normal);
            let i2 = m.push(q.extend(z1), normal);
            let i3 = m.push(p.extend(z1), normal);
            m.indices.extend_from_slice(&[i0, i1, i2, i0, i2, i3]);
        }
        m.fix_winding();
        m
    }

    /// Flips every triangle whose geometric normal points against its vertex normals, so that
    /// all faces wind counter-clockwise seen from outside (whatever the construction above did).
    fn fix_winding(&mut self) {
        for tri in self.indices.chunks_exact_mut(3) {
            let p = |i: u32| Vec3::from_array(self.vertices[i as usize].position);
            let n = |i: u32| Vec3::from_array(self.vertices[i as usize].normal);
            let face = (p(tri[1]) - p(tri[0])).cross(p(tri[2]) - p(tri[0]));
            if face.dot(n(tri[0]) + n(tri[1]) + n(tri[2])) < 0.0 {
                tri.swap(1, 2);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_outward(m: &MeshData, inside: Vec3) {
        assert!(!m.indices.is_empty());
        for tri in m.indices.chunks_exact(3) {
            let p = |i: u32| Vec3::from_array(m.vertices[i as usize].position);
            let face = (p(tri[1]) - p(tri[0])).cross(p(tri[2]) - p(tri[0]));
            if face.length() < 1e-12 {
                continue; // degenerate triangles at the poles
            }
            let centre = (p(tri[0]) + p(tri[1]) + p(tri[2])) / 3.0;
            assert!(face.dot(centre - inside) > 0.0, "inward face at {centre}");
        }
    }

    #[test]
    fn solids_face_outwards() {
        check_outward(
            &MeshData::cuboid(Vec3::ONE, Vec3::new(1.0, 2.0, 3.0)),
            Vec3::ONE,
        );
        check_outward(&MeshData::sphere(Vec3::ZERO, 1.0, 16), Vec3::ZERO);
        check_outward(
            &MeshData::capsule(Vec3::ZERO, Vec3::new(0.0, 0.0, 2.0), 0.5, 12),
            Vec3::new(0.0, 0.0, 1.0),
        );
        let square = [
            Vec2::new(-1.0, -1.0),
            Vec2::new(1.0, -1.0),
            Vec2::new(1.0, 1.0),
            Vec2::new(-1.0, 1.0),
        ];
        check_outward(
            &MeshData::prism(&square, 0.0, 1.0),
            Vec3::new(0.0, 0.0, 0.5),
        );
    }

    #[test]
    fn cuboid_has_the_given_extent() {
        let m = MeshData::cuboid(Vec3::ZERO, Vec3::new(1.0, 2.0, 3.0));
        let max = m
            .vertices
            .iter()
            .fold(Vec3::ZERO, |a, v| a.max(Vec3::from_array(v.position)));
        assert_eq!(max, Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(m.vertices.len(), 24);
    }
}
