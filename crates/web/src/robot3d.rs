//! The NAO as renderable primitives, generated from the engine's robot model (no vendor meshes:
//! their licence forbids redistribution): a torso shell with a chest plate, a head with its face
//! (two eyes and a visor towards +x, ears at the sides) so that front and back read at a glance,
//! a capsule along every link towards its child joints (or its centre of mass for leaves), its
//! radius from the link's mass, and the soles extruded from the model's outline. Shell parts are
//! white, joints and accents grey, as on the real robot. This is the boundary between the
//! engine's nalgebra and the renderer's glam.

use crate::render3d::mesh::MeshData;
use glam::{Mat4, Vec2, Vec3};
use kick_core::Foot;
use kick_core::robot::{JointId, LINK_COUNT, Pose, RobotModel};
use nalgebra::Vector3;

/// Density used to turn a link's mass into a capsule radius, kg/m³ (about that of water; the
/// NAO's links are plastic shells around motors).
const DENSITY: f64 = 1000.0;
/// Capsule radii are kept within these bounds, m.
const RADIUS_RANGE: (f64, f64) = (0.012, 0.03);
/// Thickness of the extruded sole, m.
pub const SOLE_THICKNESS: f32 = 0.016;
/// Tessellation of round solids.
const SEGMENTS: u32 = 24;
/// The head's radius, m (NAO head about 104 mm wide).
const HEAD_RADIUS: f32 = 0.052;

/// A nalgebra vector as glam.
#[must_use]
pub fn vec3(v: &Vector3<f64>) -> Vec3 {
    // Narrowing to f32 is what the GPU needs.
    #[allow(clippy::cast_possible_truncation)]
    Vec3::new(v.x as f32, v.y as f32, v.z as f32)
}

/// A rigid pose as a glam matrix.
#[must_use]
pub fn mat4(pose: &Pose) -> Mat4 {
    let r = pose.rotation.matrix();
    let t = pose.translation.vector;
    #[allow(clippy::cast_possible_truncation)]
    let col = |c: usize| glam::Vec4::new(r[(0, c)] as f32, r[(1, c)] as f32, r[(2, c)] as f32, 0.0);
    Mat4::from_cols(col(0), col(1), col(2), vec3(&t).extend(1.0))
}

/// What a link mesh depicts, for colouring.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkKind {
    /// The torso.
    Torso,
    /// The head.
    Head,
    /// A link of the left leg (including the foot).
    LeftLeg,
    /// A link of the right leg.
    RightLeg,
    /// An arm link or the neck.
    Other,
    /// The left foot.
    LeftFoot,
    /// The right foot.
    RightFoot,
    /// The eyes (the robot's front).
    Eyes,
    /// Grey accents: the face visor, ears, chest plate.
    Accent,
}

/// One link's mesh in the link frame.
pub struct LinkMesh {
    /// The link index (0 = torso).
    pub link: usize,
    /// What it is.
    pub kind: LinkKind,
    /// Geometry in the link frame.
    pub mesh: MeshData,
}

fn capsule_radius(mass: f64, length: f64) -> f32 {
    let r = (mass / (DENSITY * std::f64::consts::PI * length.max(1e-3))).sqrt();
    #[allow(clippy::cast_possible_truncation)]
    let r = r.clamp(RADIUS_RANGE.0, RADIUS_RANGE.1) as f32;
    r
}

/// The sole outline of `foot` in its sole frame, counter-clockwise.
#[must_use]
pub fn sole_outline(model: &RobotModel, foot: Foot) -> Vec<Vec2> {
    #[allow(clippy::cast_possible_truncation)]
    let mut outline: Vec<Vec2> = model
        .sole_outline
        .iter()
        .map(|p| Vec2::new(p.x as f32, (p.y * foot.lateral_sign()) as f32))
        .collect();
    if foot == Foot::Right {
        // Mirroring reverses the orientation.
        outline.reverse();
    }
    outline
}

/// Meshes for every link of `model`.
#[must_use]
pub fn link_meshes(model: &RobotModel) -> Vec<LinkMesh> {
    let head = JointId::HeadPitch.child_link();
    let left_foot = RobotModel::ankle_link(Foot::Left);
    let right_foot = RobotModel::ankle_link(Foot::Right);
    let left_leg: Vec<usize> = JointId::LEFT_LEG.iter().map(|j| j.child_link()).collect();
    let right_leg: Vec<usize> = JointId::RIGHT_LEG.iter().map(|j| j.child_link()).collect();
    let mut out = Vec::with_capacity(LINK_COUNT);
    for link in 0..LINK_COUNT {
        let data = &model.links[link];
        let kind = if link == 0 {
            LinkKind::Torso
        } else if link == head {
            LinkKind::Head
        } else if link == left_foot {
            LinkKind::LeftFoot
        } else if link == right_foot {
            LinkKind::RightFoot
        } else if left_leg.contains(&link) {
            LinkKind::LeftLeg
        } else if right_leg.contains(&link) {
            LinkKind::RightLeg
        } else {
            LinkKind::Other
        };
        let mesh = match kind {
            LinkKind::Torso => torso_mesh(model),
            LinkKind::Head => MeshData::sphere(vec3(&data.com), HEAD_RADIUS, SEGMENTS),
            LinkKind::LeftFoot | LinkKind::RightFoot => {
                let foot = if kind == LinkKind::LeftFoot {
                    Foot::Left
                } else {
                    Foot::Right
                };
                foot_mesh(model, foot)
            }
            _ => limb_mesh(model, link),
        };
        out.push(LinkMesh { link, kind, mesh });
    }
    out.extend(face_meshes(model));
    out
}

/// The face and chest details: eyes and visor on the head's front (+x), ears at its sides, the
/// chest plate on the torso's front. Sizes from NAO proportions (head ≈ 104 mm wide).
fn face_meshes(model: &RobotModel) -> Vec<LinkMesh> {
    let head = JointId::HeadPitch.child_link();
    let c = vec3(&model.links[head].com);
    let r = HEAD_RADIUS;
    let mut eyes = MeshData::default();
    for side in [-1.0f32, 1.0] {
        // On the sphere at 24° to the side and 8° up.
        let (yaw, pitch) = (0.42f32 * side, 0.14f32);
        let dir = Vec3::new(
            yaw.cos() * pitch.cos(),
            yaw.sin() * pitch.cos(),
            pitch.sin(),
        );
        eyes.append(&MeshData::sphere(c + dir * (r * 0.93), 0.011, SEGMENTS));
    }
    let mut accents = MeshData::default();
    // The visor: a flat band across the face, below the eyes' centre line.
    accents.append(&MeshData::cuboid(
        c + Vec3::new(r * 0.82, 0.0, -0.006),
        Vec3::new(0.012, 0.028, 0.007),
    ));
    for side in [-1.0f32, 1.0] {
        accents.append(&MeshData::capsule(
            c + Vec3::new(0.0, side * r * 0.9, 0.0),
            c + Vec3::new(0.0, side * (r + 0.006), 0.0),
            0.018,
            SEGMENTS,
        ));
    }
    // The chest plate on the torso's front.
    let shoulder = model.joint(JointId::LShoulderPitch).origin;
    #[allow(clippy::cast_possible_truncation)]
    let chest = Vec3::new(
        (model.links[0].com.x + 0.045) as f32,
        0.0,
        (shoulder.z - 0.045) as f32,
    );
    vec![
        LinkMesh {
            link: head,
            kind: LinkKind::Eyes,
            mesh: eyes,
        },
        LinkMesh {
            link: head,
            kind: LinkKind::Accent,
            mesh: accents,
        },
        LinkMesh {
            link: 0,
            kind: LinkKind::Accent,
            mesh: MeshData::cuboid(chest, Vec3::new(0.006, 0.03, 0.022)),
        },
    ]
}

/// The torso box: from just above the hips to the shoulders, as wide as the shoulder joints
/// allow, around the torso's COM in x.
fn torso_mesh(model: &RobotModel) -> MeshData {
    let shoulder = model.joint(JointId::LShoulderPitch).origin;
    let bottom = -model.hip_offset_z + 0.02;
    let top = shoulder.z + 0.015;
    let half_width = shoulder.y - 0.03;
    let com_x = model.links[0].com.x;
    #[allow(clippy::cast_possible_truncation)]
    MeshData::cuboid(
        Vec3::new(com_x as f32, 0.0, (0.5 * (top + bottom)) as f32),
        Vec3::new(0.045, half_width as f32, (0.5 * (top - bottom)) as f32),
    )
}

/// A limb link: a capsule towards each child joint, or towards twice the COM for a leaf (the
/// hands) and for links whose child sits at their own origin; a sphere if the COM is there too.
fn limb_mesh(model: &RobotModel, link: usize) -> MeshData {
    let data = &model.links[link];
    let mut mesh = MeshData::default();
    let mut any = false;
    for joint in model.joints.iter().filter(|j| j.parent == link) {
        let length = joint.origin.norm();
        if length > 0.005 {
            mesh.append(&MeshData::capsule(
                Vec3::ZERO,
                vec3(&joint.origin),
                capsule_radius(data.mass, length),
                SEGMENTS,
            ));
            any = true;
        }
    }
    if !any {
        let length = 2.0 * data.com.norm();
        if length > 0.01 {
            mesh.append(&MeshData::capsule(
                Vec3::ZERO,
                vec3(&(data.com * 2.0)),
                capsule_radius(data.mass, length),
                SEGMENTS,
            ));
        } else {
            let r = (3.0 * data.mass / (4.0 * std::f64::consts::PI * DENSITY)).cbrt();
            #[allow(clippy::cast_possible_truncation)]
            let r = r.clamp(RADIUS_RANGE.0, RADIUS_RANGE.1) as f32;
            mesh.append(&MeshData::sphere(Vec3::ZERO, r, SEGMENTS));
        }
    }
    mesh
}

/// A foot: the sole outline extruded upwards from the sole, and the ankle block above it.
fn foot_mesh(model: &RobotModel, foot: Foot) -> MeshData {
    #[allow(clippy::cast_possible_truncation)]
    let h = model.foot_height as f32;
    let outline = sole_outline(model, foot);
    let mut mesh = MeshData::prism(&outline, -h, -h + SOLE_THICKNESS);
    // The ankle block: a capsule from the ankle down to the sole's top surface.
    let radius = 0.02;
    mesh.append(&MeshData::capsule(
        Vec3::ZERO,
        Vec3::new(0.0, 0.0, -h + SOLE_THICKNESS + radius),
        radius,
        SEGMENTS,
    ));
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;
    use kick_core::robot::{Joints, KinematicsData, forward_kinematics};

    #[test]
    fn every_link_has_a_mesh_and_the_soles_touch_the_sole_plane() {
        let model = RobotModel::nao_v6();
        let meshes = link_meshes(&model);
        for link in 0..LINK_COUNT {
            assert!(
                meshes.iter().any(|m| m.link == link),
                "link {link} has no mesh"
            );
        }
        assert!(meshes.iter().all(|m| !m.mesh.indices.is_empty()));
        // The face looks forward: the eyes are in front of the head's centre.
        let head = JointId::HeadPitch.child_link();
        let centre = model.links[head].com.x;
        let eyes = meshes.iter().find(|m| m.kind == LinkKind::Eyes).unwrap();
        #[allow(clippy::cast_possible_truncation)]
        let front = eyes
            .mesh
            .vertices
            .iter()
            .all(|v| v.position[0] > centre as f32 + 0.03);
        assert!(front, "the eyes are on the front (+x) of the head");
        let foot = meshes
            .iter()
            .find(|m| m.link == RobotModel::ankle_link(Foot::Left))
            .unwrap();
        let lowest = foot
            .mesh
            .vertices
            .iter()
            .map(|v| v.position[2])
            .fold(f32::INFINITY, f32::min);
        #[allow(clippy::cast_possible_truncation)]
        let expected = -model.foot_height as f32;
        assert!((lowest - expected).abs() < 1e-6);
    }

    #[test]
    fn pose_conversion_matches_nalgebra() {
        let model = RobotModel::nao_v6();
        let mut data = KinematicsData::new();
        let mut q = Joints::ZERO;
        q[JointId::LHipPitch] = -0.4;
        q[JointId::LKneePitch] = 0.8;
        forward_kinematics(&model, &q, &mut data);
        let pose = data.torso_from_link[JointId::LAnkleRoll.child_link()];
        let p = nalgebra::Point3::new(0.01, -0.02, 0.03);
        let expected = pose * p;
        let got = mat4(&pose).transform_point3(Vec3::new(0.01, -0.02, 0.03));
        assert!((got - vec3(&expected.coords)).length() < 1e-6);
    }
}
