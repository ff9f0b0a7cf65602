//! Export of the model as URDF (for ROS tools, pinocchio, …) and as a plain data description.

use super::joint::{DOF_COUNT, JOINT_COUNT, JointId};
use super::model::{NaoVersion, RobotModel};
use crate::Foot;
use crate::contour::FootContour;
use serde::Serialize;
use std::fmt::Write;

/// Name of the fixed sole frame of `foot` in the URDF.
#[must_use]
pub const fn sole_frame_name(foot: Foot) -> &'static str {
    match foot {
        Foot::Left => "l_sole",
        Foot::Right => "r_sole",
    }
}

/// The model as a URDF document: 25 links with inertials (COM origin, mass, inertia about the COM
/// in link axes), 24 revolute joints with limits (RHipYawPitch mimics LHipYawPitch), and fixed
/// `l_sole`/`r_sole` frames `foot_height` below the ankles. Numbers are written with Rust's
/// shortest round-trip formatting, so parsing them back gives the model's values exactly.
#[must_use]
pub fn to_urdf(model: &RobotModel) -> String {
    let name = match model.version {
        NaoVersion::V5 => "nao_v5",
        NaoVersion::V6 => "nao_v6",
    };
    let mut s = String::with_capacity(16 * 1024);
    let _ = writeln!(s, r#"<?xml version="1.0"?>"#);
    let _ = writeln!(
        s,
        "<!-- NAO H25 {:?} exported by Kick Studio (kick-core). SI units. {JOINT_COUNT} joints, \
         {DOF_COUNT} independent DOF: RHipYawPitch mimics LHipYawPitch (one motor). -->",
        model.version
    );
    let _ = writeln!(s, r#"<robot name="{name}">"#);
    for link in &model.links {
        let (c, i) = (link.com, link.inertia);
        let _ = writeln!(s, r#"  <link name="{}">"#, link.name);
        let _ = writeln!(s, "    <inertial>");
        let _ = writeln!(
            s,
            r#"      <origin xyz="{} {} {}" rpy="0 0 0"/>"#,
            c.x, c.y, c.z
        );
        let _ = writeln!(s, r#"      <mass value="{}"/>"#, link.mass);
        let _ = writeln!(
            s,
            r#"      <inertia ixx="{}" ixy="{}" ixz="{}" iyy="{}" iyz="{}" izz="{}"/>"#,
            i[(0, 0)],
            i[(0, 1)],
            i[(0, 2)],
            i[(1, 1)],
            i[(1, 2)],
            i[(2, 2)]
        );
        let _ = writeln!(s, "    </inertial>");
        let _ = writeln!(s, "  </link>");
    }
    for joint in &model.joints {
        let (o, a) = (joint.origin, joint.axis);
        let _ = writeln!(s, r#"  <joint name="{}" type="revolute">"#, joint.id.name());
        let _ = writeln!(
            s,
            r#"    <parent link="{}"/>"#,
            model.links[joint.parent].name
        );
        let _ = writeln!(
            s,
            r#"    <child link="{}"/>"#,
            model.links[joint.id.child_link()].name
        );
        let _ = writeln!(
            s,
            r#"    <origin xyz="{} {} {}" rpy="0 0 0"/>"#,
            o.x, o.y, o.z
        );
        let _ = writeln!(s, r#"    <axis xyz="{} {} {}"/>"#, a.x, a.y, a.z);
        let _ = writeln!(
            s,
            r#"    <limit lower="{}" upper="{}" effort="{}" velocity="{}"/>"#,
            joint.lower, joint.upper, joint.effort, joint.velocity_limit
        );
        if joint.id == JointId::RHipYawPitch {
            let _ = writeln!(
                s,
                r#"    <mimic joint="LHipYawPitch" multiplier="1" offset="0"/>"#
            );
        }
        let _ = writeln!(s, "  </joint>");
    }
    for foot in [Foot::Left, Foot::Right] {
        let frame = sole_frame_name(foot);
        let ankle = model.links[RobotModel::ankle_link(foot)].name;
        let _ = writeln!(s, r#"  <link name="{frame}"/>"#);
        let _ = writeln!(s, r#"  <joint name="{frame}_fixed" type="fixed">"#);
        let _ = writeln!(s, r#"    <parent link="{ankle}"/>"#);
        let _ = writeln!(s, r#"    <child link="{frame}"/>"#);
        let _ = writeln!(
            s,
            r#"    <origin xyz="0 0 {}" rpy="0 0 0"/>"#,
            -model.foot_height
        );
        let _ = writeln!(s, "  </joint>");
    }
    let _ = writeln!(s, "</robot>");
    s
}

/// One joint in the data description.
#[derive(Clone, Debug, Serialize)]
pub struct JointDescription {
    /// Aldebaran name.
    pub name: &'static str,
    /// Parent link name.
    pub parent: &'static str,
    /// Child link name.
    pub child: &'static str,
    /// Unit axis in the parent frame.
    pub axis: [f64; 3],
    /// Origin in the parent frame, m.
    pub origin: [f64; 3],
    /// Lower limit, rad.
    pub lower: f64,
    /// Upper limit, rad.
    pub upper: f64,
    /// Velocity limit, rad/s.
    pub velocity: f64,
    /// Effort limit, N·m.
    pub effort: f64,
    /// The joint whose angle this one copies (RHipYawPitch → LHipYawPitch).
    pub mimic: Option<&'static str>,
}

/// One link in the data description.
#[derive(Clone, Debug, Serialize)]
pub struct LinkDescription {
    /// Name.
    pub name: &'static str,
    /// Mass, kg.
    pub mass: f64,
    /// COM in the link frame, m.
    pub com: [f64; 3],
    /// Inertia about the COM in link axes, kg·m² (row-major 3×3).
    pub inertia: [[f64; 3]; 3],
}

/// The model as plain data (what `kick model --json` prints).
#[derive(Clone, Debug, Serialize)]
pub struct ModelDescription {
    /// Hardware version.
    pub version: NaoVersion,
    /// Number of independent degrees of freedom.
    pub dof: usize,
    /// Total mass, kg.
    pub total_mass: f64,
    /// Joints, Aldebaran order.
    pub joints: Vec<JointDescription>,
    /// Links, torso first.
    pub links: Vec<LinkDescription>,
    /// Ankle height above the sole, m.
    pub foot_height: f64,
    /// Thigh length, m.
    pub thigh_length: f64,
    /// Tibia length, m.
    pub tibia_length: f64,
    /// Sole outline of the left foot (sole frame, m, counter-clockwise).
    pub sole_outline_left: Vec<[f64; 2]>,
    /// Support polygon (convex hull) of the left foot.
    pub support_polygon_left: Vec<[f64; 2]>,
    /// Support polygon of the right foot.
    pub support_polygon_right: Vec<[f64; 2]>,
    /// Foot-front contour (right foot) used by the planner.
    pub foot_contour: FootContour,
}

/// The data description of `model`.
#[must_use]
pub fn describe(model: &RobotModel) -> ModelDescription {
    let v3 = |v: nalgebra::Vector3<f64>| [v.x, v.y, v.z];
    let v2 = |v: &nalgebra::Vector2<f64>| [v.x, v.y];
    ModelDescription {
        version: model.version,
        dof: DOF_COUNT,
        total_mass: model.total_mass(),
        joints: model
            .joints
            .iter()
            .map(|j| JointDescription {
                name: j.id.name(),
                parent: model.links[j.parent].name,
                child: model.links[j.id.child_link()].name,
                axis: v3(j.axis.into_inner()),
                origin: v3(j.origin),
                lower: j.lower,
                upper: j.upper,
                velocity: j.velocity_limit,
                effort: j.effort,
                mimic: (j.id == JointId::RHipYawPitch).then_some("LHipYawPitch"),
            })
            .collect(),
        links: model
            .links
            .iter()
            .map(|l| LinkDescription {
                name: l.name,
                mass: l.mass,
                com: v3(l.com),
                inertia: [0, 1, 2].map(|r| [0, 1, 2].map(|c| l.inertia[(r, c)])),
            })
            .collect(),
        foot_height: model.foot_height,
        thigh_length: model.thigh_length,
        tibia_length: model.tibia_length,
        sole_outline_left: model.sole_outline.iter().map(v2).collect(),
        support_polygon_left: model.support_polygon.iter().map(v2).collect(),
        support_polygon_right: model
            .support_polygon_of(Foot::Right)
            .iter()
            .map(v2)
            .collect(),
        foot_contour: model.foot_contour,
    }
}
