//! The airframe's collision geometry (every `<collision>` of every link that is not a wheel), body frame: what
//! lands on the deck when a helicopter rolls over. Each shape is convex; a mesh becomes its convex hull.
//!
//! The wheels' spheres are not here (they are [`crate::WheelDef`]s, read and measured on their own). A body contact
//! is an event of its own: whether a helicopter tipped over is decided by its tilt, not by what touches first.

use crate::error::ModelError;
use nalgebra::{Isometry3, Point3, Vector3};
use std::path::Path;

/// One convex shape, in its own frame.
#[derive(Debug, Clone, PartialEq)]
pub enum ShapeDef {
    /// Half extents along the shape's axes, m.
    Box {
        half_extents: Vector3<f64>,
    },
    /// Along the shape's z axis (URDF's convention), m.
    Cylinder {
        radius: f64,
        half_length: f64,
    },
    Sphere {
        radius: f64,
    },
    /// The convex hull of these points (a mesh's vertices, scaled), m.
    Hull {
        points: Vec<Point3<f64>>,
    },
}

/// A collision shape of the airframe and where it sits.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyCollider {
    /// The URDF link it came from.
    pub link: String,
    pub shape: ShapeDef,
    /// The shape's frame in the body frame.
    pub iso_body_shape: Isometry3<f64>,
}

impl BodyCollider {
    /// Points whose lowest along any direction is the shape's (its support points, a cylinder's rims sampled every
    /// 5°), body frame, m; and the radius to subtract along that direction (a sphere's).
    pub fn support_points_body(&self) -> (Vec<Vector3<f64>>, f64) {
        let local: Vec<Point3<f64>> = match &self.shape {
            ShapeDef::Box { half_extents: h } => (0..8)
                .map(|k| {
                    let s = |bit: i32| if k & bit == 0 { -1.0 } else { 1.0 };
                    Point3::new(s(1) * h.x, s(2) * h.y, s(4) * h.z)
                })
                .collect(),
            ShapeDef::Cylinder {
                radius,
                half_length,
            } => (0..72)
                .flat_map(|k| {
                    let a = (k as f64 * 5.0).to_radians();
                    [-1.0, 1.0]
                        .map(|s| Point3::new(radius * a.cos(), radius * a.sin(), s * half_length))
                })
                .collect(),
            ShapeDef::Sphere { .. } => vec![Point3::origin()],
            ShapeDef::Hull { points } => points.clone(),
        };
        let r = match self.shape {
            ShapeDef::Sphere { radius } => radius,
            _ => 0.0,
        };
        (
            local
                .iter()
                .map(|p| (self.iso_body_shape * p).coords)
                .collect(),
            r,
        )
    }
}

/// The vertices of a closed STL mesh, scaled; an error naming the file and element if it cannot be read, is not
/// closed, or has fewer than four points off one plane.
pub fn read_mesh_hull(
    urdf: &Path,
    element: &str,
    mesh_file: &Path,
    scale: [f64; 3],
) -> Result<Vec<Point3<f64>>, ModelError> {
    let bad = |message: String| ModelError::invalid(urdf, element, message);
    let ext = mesh_file
        .extension()
        .map(|e| e.to_string_lossy().to_lowercase());
    if ext.as_deref() != Some("stl") {
        return Err(bad(format!(
            "mesh \"{}\": only STL meshes are read (got {})",
            mesh_file.display(),
            ext.map_or("no extension".into(), |e| format!(".{e}"))
        )));
    }
    let mut file = std::fs::File::open(mesh_file).map_err(|e| {
        bad(format!(
            "mesh \"{}\": cannot read: {e}",
            mesh_file.display()
        ))
    })?;
    let mesh = stl_io::read_stl(&mut file).map_err(|e| {
        bad(format!(
            "mesh \"{}\": not an STL mesh: {e}",
            mesh_file.display()
        ))
    })?;
    mesh.validate().map_err(|e| {
        bad(format!(
            "mesh \"{}\" is not closed (a collision mesh must bound a solid): {e}",
            mesh_file.display()
        ))
    })?;
    let points: Vec<Point3<f64>> = mesh
        .vertices
        .iter()
        .map(|v| {
            Point3::new(
                v.0[0] as f64 * scale[0],
                v.0[1] as f64 * scale[1],
                v.0[2] as f64 * scale[2],
            )
        })
        .collect();
    if points
        .iter()
        .any(|p| !p.coords.iter().all(|x| x.is_finite()))
    {
        return Err(bad(format!(
            "mesh \"{}\" has a non-finite vertex",
            mesh_file.display()
        )));
    }
    if !spans_a_volume(&points) {
        return Err(bad(format!(
            "mesh \"{}\" is flat (its vertices span no volume)",
            mesh_file.display()
        )));
    }
    Ok(points)
}

/// Whether some four of the points are off one plane by more than 1 mm.
fn spans_a_volume(points: &[Point3<f64>]) -> bool {
    let Some(a) = points.first() else {
        return false;
    };
    let Some(b) = points
        .iter()
        .max_by(|p, q| (*p - a).norm().total_cmp(&(*q - a).norm()))
    else {
        return false;
    };
    let ab = b - a;
    let Some(c) = points.iter().max_by(|p, q| {
        ab.cross(&(*p - a))
            .norm()
            .total_cmp(&ab.cross(&(*q - a)).norm())
    }) else {
        return false;
    };
    let n = ab.cross(&(c - a));
    if n.norm() < 1e-9 {
        return false;
    }
    let n = n.normalize();
    points.iter().any(|p| (p - a).dot(&n).abs() > 1e-3)
}
