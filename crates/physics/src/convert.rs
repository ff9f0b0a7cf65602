//! nalgebra (the engine's maths) ↔ glam (rapier's API) at the crate boundary.

use kick_core::robot::kinematics::Pose;
use nalgebra::{Rotation3, Translation3, UnitQuaternion, Vector3};
use rapier3d_f64::glamx::{DPose3, DQuat, DVec3};

/// A nalgebra vector as a glam vector.
pub(crate) fn vec3(v: &Vector3<f64>) -> DVec3 {
    DVec3::new(v.x, v.y, v.z)
}

/// A glam vector as a nalgebra vector.
pub(crate) fn na_vec3(v: DVec3) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

/// A rotation matrix as a glam quaternion.
pub(crate) fn quat(r: &Rotation3<f64>) -> DQuat {
    let q = UnitQuaternion::from_rotation_matrix(r);
    DQuat::from_xyzw(q.i, q.j, q.k, q.w).normalize()
}

/// A glam quaternion as a nalgebra rotation matrix.
pub(crate) fn na_rotation(q: DQuat) -> Rotation3<f64> {
    UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q.w, q.x, q.y, q.z))
        .to_rotation_matrix()
}

/// An engine pose as a rapier pose.
pub(crate) fn pose(p: &Pose) -> DPose3 {
    DPose3::from_parts(vec3(&p.translation.vector), quat(&p.rotation))
}

/// A rapier pose as an engine pose.
pub(crate) fn na_pose(p: &DPose3) -> Pose {
    Pose::from_parts(
        Translation3::from(na_vec3(p.translation)),
        na_rotation(p.rotation),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Unit;

    #[test]
    fn round_trips() {
        let r = Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::new(0.3, -1.0, 0.5)), 1.1);
        let p = Pose::from_parts(Translation3::new(0.1, -0.2, 0.3), r);
        let back = na_pose(&pose(&p));
        assert!((back.translation.vector - p.translation.vector).norm() < 1e-15);
        assert!((back.rotation.matrix() - p.rotation.matrix()).norm() < 1e-14);
        let v = Vector3::new(1.0, 2.0, 3.0);
        let rotated = pose(&p) * vec3(&v);
        assert!((na_vec3(rotated) - (p * nalgebra::Point3::from(v)).coords).norm() < 1e-14);
    }
}
