//! The one place where nalgebra (helistab) meets glam (rapier 0.36). nalgebra 0.35 implements the conversions
//! (its `convert-glam033` feature, enabled by rapier's glamx); these wrappers name them.

use nalgebra::{Isometry3, UnitQuaternion, Vector3};
use rapier3d_f64::math::{Pose, Rotation, Vector};

pub fn vec_to_rapier(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

pub fn vec_from_rapier(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

pub fn rot_to_rapier(q: &UnitQuaternion<f64>) -> Rotation {
    let c = q.coords; // (i, j, k, w)
    Rotation::from_xyzw(c.x, c.y, c.z, c.w)
}

pub fn rot_from_rapier(q: Rotation) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q.w, q.x, q.y, q.z))
}

pub fn iso_to_rapier(iso: &Isometry3<f64>) -> Pose {
    Pose::from_parts(
        vec_to_rapier(&iso.translation.vector),
        rot_to_rapier(&iso.rotation),
    )
}

pub fn iso_from_rapier(pose: &Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        vec_from_rapier(pose.translation).into(),
        rot_from_rapier(pose.rotation),
    )
}
