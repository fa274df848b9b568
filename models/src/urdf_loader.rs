//! Loading a helicopter type from a standard URDF.
//!
//! ## The rules (documented in `docs/scenario-format.md`; no custom tags)
//! 1. Frames: the URDF follows REP-103 (x forward, y left, z up) with the helicopter standing level. The loader
//!    turns it into the body frame: `body = Rz(π)·(urdf − N_urdf)`.
//! 2. The root link (the one link that is no joint's child) is the fuselage. Every joint must be `fixed`; joints are
//!    evaluated at their `<origin>`.
//! 3. Mass properties are those of all links together (each `<inertial>` moved to the CoG by the parallel-axis
//!    theorem). The fuselage must have a positive mass (urdf-rs reads a missing `<inertial>` as mass 0, which is
//!    rejected); no link may have a negative mass or one below a gram; every link with mass needs a
//!    positive-definite inertia whose principal moments a body can have (the two smaller summing to the largest),
//!    and the total inertia about the CoG must be positive definite.
//! 4. **Wheels** are the links whose collision geometry is made only of spheres (one or more `<collision>`, all
//!    `<sphere>`). There must be exactly three. Each contact point is the lowest point of its spheres; the three must
//!    lie in one horizontal plane (within 1 mm), the deck. The nose wheel N is the one farthest forward; of the
//!    other two, the port wheel P is the one on the left (+y_urdf), the starboard wheel S the other.
//!
//! 5. **The airframe's collision geometry** is every other `<collision>` (box, cylinder, sphere, or a closed STL
//!    mesh taken as its convex hull): what meets the deck when the helicopter rolls over. Force-model frames have
//!    none (rule of [`crate::RotorFrames`]).
//!
//! urdf-rs 0.10 silently accepts joints to missing links and drops unknown elements, so the structure is checked
//! here: every error names the file, the element and the value.

use crate::collision::{BodyCollider, ShapeDef};
use crate::error::ModelError;
use crate::helicopter::{HelicopterModel, VisualBox, WheelDef};
use helistab_analytic::{Geometry, Wheel};
use nalgebra::{
    Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector2, Vector3,
};
use std::collections::HashMap;
use std::path::Path;

/// Contact points closer than this to a common plane count as coplanar, m.
const COPLANAR_TOLERANCE_M: f64 = 1e-3;

/// Loads and validates a helicopter type from a URDF file.
pub fn load_urdf(path: &Path) -> Result<HelicopterModel, ModelError> {
    let text = std::fs::read_to_string(path).map_err(|source| ModelError::Io {
        file: path.to_path_buf(),
        source,
    })?;
    let robot = urdf_rs::read_from_string(&text).map_err(|e| ModelError::Parse {
        file: path.to_path_buf(),
        message: e.to_string(),
    })?;
    from_robot(path, &robot)
}

fn pose_to_iso(pose: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = pose.xyz.0;
    let [r, p, yaw] = pose.rpy.0;
    // URDF rpy: fixed-axis roll about x, then pitch about y, then yaw about z: R = Rz(yaw)·Ry(p)·Rx(r).
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, p, yaw),
    )
}

fn from_robot(path: &Path, robot: &urdf_rs::Robot) -> Result<HelicopterModel, ModelError> {
    let err = |element: String, message: String| ModelError::invalid(path, element, message);
    if robot.links.is_empty() {
        return Err(err("<robot>".into(), "no <link> elements".into()));
    }
    // Every pose in the file finite, named at its element (a NaN would otherwise surface far away, as a non-finite
    // wheel position or an inertia that is not positive definite).
    let pose_ok = |element: String, pose: &urdf_rs::Pose| {
        for (what, v) in [("xyz", pose.xyz.0), ("rpy", pose.rpy.0)] {
            if v.iter().any(|x| !x.is_finite()) {
                return Err(err(
                    element,
                    format!("<origin {what}> must be finite (got {v:?})"),
                ));
            }
        }
        Ok(())
    };
    for joint in &robot.joints {
        pose_ok(format!("joint \"{}\"", joint.name), &joint.origin)?;
    }
    for link in &robot.links {
        pose_ok(
            format!("link \"{}\" <inertial>", link.name),
            &link.inertial.origin,
        )?;
        for v in &link.visual {
            pose_ok(format!("link \"{}\" <visual>", link.name), &v.origin)?;
        }
        for c in &link.collision {
            pose_ok(format!("link \"{}\" <collision>", link.name), &c.origin)?;
        }
    }
    let mut index: HashMap<&str, usize> = HashMap::new();
    for (i, link) in robot.links.iter().enumerate() {
        if index.insert(link.name.as_str(), i).is_some() {
            return Err(err(
                format!("link \"{}\"", link.name),
                "duplicate link name".into(),
            ));
        }
    }
    // Structure: joints to existing links, fixed only, a single root.
    let mut parent_of: HashMap<&str, &urdf_rs::Joint> = HashMap::new();
    for joint in &robot.joints {
        for (role, link) in [("parent", &joint.parent.link), ("child", &joint.child.link)] {
            if !index.contains_key(link.as_str()) {
                return Err(err(
                    format!("joint \"{}\" <{role} link>", joint.name),
                    format!("link \"{link}\" does not exist"),
                ));
            }
        }
        if joint.joint_type != urdf_rs::JointType::Fixed {
            return Err(err(
                format!("joint \"{}\" type", joint.name),
                format!(
                    "\"{:?}\" is not supported (only fixed joints)",
                    joint.joint_type
                )
                .to_lowercase(),
            ));
        }
        if parent_of.insert(joint.child.link.as_str(), joint).is_some() {
            return Err(err(
                format!("link \"{}\"", joint.child.link),
                "is the child of two joints".into(),
            ));
        }
    }
    let roots: Vec<&str> = robot
        .links
        .iter()
        .map(|l| l.name.as_str())
        .filter(|n| !parent_of.contains_key(n))
        .collect();
    if roots.len() != 1 {
        return Err(err(
            "<robot>".into(),
            format!("expected one root link, found {}: {:?}", roots.len(), roots),
        ));
    }
    let root = roots[0];

    // Pose of every link in the root (urdf) frame.
    let mut iso_root_link: HashMap<&str, Isometry3<f64>> = HashMap::new();
    for link in &robot.links {
        let mut chain = Isometry3::identity();
        let mut name = link.name.as_str();
        let mut depth = 0;
        while let Some(joint) = parent_of.get(name) {
            chain = pose_to_iso(&joint.origin) * chain;
            name = joint.parent.link.as_str();
            depth += 1;
            if depth > robot.links.len() {
                return Err(err(
                    format!("link \"{}\"", link.name),
                    "is part of a joint cycle".into(),
                ));
            }
        }
        iso_root_link.insert(link.name.as_str(), chain);
    }

    // Mass properties in the urdf root frame.
    let fuselage = &robot.links[index[root]];
    if !(fuselage.inertial.mass.value > 0.0) {
        return Err(err(
            format!("link \"{root}\" <inertial><mass value>"),
            format!(
                "fuselage mass must be > 0 (got {}; a missing <inertial> reads as 0)",
                fuselage.inertial.mass.value
            ),
        ));
    }
    let mut total_mass = 0.0;
    let mut first_moment = Vector3::zeros();
    let mut parts: Vec<(f64, Vector3<f64>, Matrix3<f64>)> = Vec::new();
    for link in &robot.links {
        let m = link.inertial.mass.value;
        let element = format!("link \"{}\" <inertial>", link.name);
        // 1e6 kg: a hundred times the heaviest helicopter; beyond it the scene's impulses overflow.
        if !m.is_finite() || !(0.0..=1e6).contains(&m) {
            return Err(err(
                format!("{element}<mass value>"),
                format!("mass must be in [0, 1e6] kg (got {m})"),
            ));
        }
        let i = &link.inertial.inertia;
        #[rustfmt::skip]
        let inertia_local = Matrix3::new(
            i.ixx, i.ixy, i.ixz,
            i.ixy, i.iyy, i.iyz,
            i.ixz, i.iyz, i.izz,
        );
        if inertia_local.iter().any(|v| !v.is_finite()) {
            return Err(err(
                format!("{element}<inertia>"),
                "non-finite entry".into(),
            ));
        }
        if m == 0.0 {
            continue;
        }
        // A gram: below it a link's mass is a typing error, and the contact solver divides by it.
        if m < 1e-3 {
            return Err(err(
                format!("{element}<mass value>"),
                format!("mass must be 0 (a frame) or at least 1e-3 kg (got {m})"),
            ));
        }
        if !is_positive_definite(&inertia_local) {
            return Err(err(
                format!("{element}<inertia>"),
                format!(
                    "inertia must be positive definite (ixx={} iyy={} izz={} ixy={} ixz={} iyz={})",
                    i.ixx, i.iyy, i.izz, i.ixy, i.ixz, i.iyz
                ),
            ));
        }
        if let Some([a, b, c]) = violated_triangle(&inertia_local) {
            return Err(err(
                format!("{element}<inertia>"),
                format!(
                    "no mass distribution has these principal moments ({a:.6e}, {b:.6e}, {c:.6e} kg·m²): the two \
                     smaller must sum to at least the largest (ixx={} iyy={} izz={})",
                    i.ixx, i.iyy, i.izz
                ),
            ));
        }
        let iso = iso_root_link[link.name.as_str()] * pose_to_iso(&link.inertial.origin);
        let rot = iso.rotation.to_rotation_matrix();
        let inertia_root_axes = rot.matrix() * inertia_local * rot.matrix().transpose();
        let c = iso.translation.vector;
        total_mass += m;
        first_moment += m * c;
        parts.push((m, c, inertia_root_axes));
    }
    let cog_urdf = first_moment / total_mass;
    let mut inertia_cog_urdf = Matrix3::zeros();
    for (m, c, i) in &parts {
        let d = c - cog_urdf;
        inertia_cog_urdf += i + crate::helicopter::parallel_axis(&d) * *m;
    }

    // Wheels: links whose collisions are all spheres.
    struct Candidate<'a> {
        link: &'a str,
        p_contact_urdf: Vector3<f64>,
        radius: f64,
    }
    let mut candidates: Vec<Candidate> = Vec::new();
    for link in &robot.links {
        if link.collision.is_empty()
            || !link
                .collision
                .iter()
                .all(|c| matches!(c.geometry, urdf_rs::Geometry::Sphere { .. }))
        {
            continue;
        }
        // The contact point is the lowest point of the link's spheres.
        let mut lowest: Option<(Vector3<f64>, f64)> = None;
        for c in &link.collision {
            let urdf_rs::Geometry::Sphere { radius } = c.geometry else {
                unreachable!()
            };
            if !(radius > 0.0 && radius.is_finite()) {
                return Err(err(
                    format!("link \"{}\" <collision><sphere radius>", link.name),
                    format!("radius must be > 0 (got {radius})"),
                ));
            }
            let centre =
                iso_root_link[link.name.as_str()] * pose_to_iso(&c.origin) * Point3::origin();
            let bottom = centre.coords - Vector3::new(0.0, 0.0, radius);
            if lowest.is_none_or(|(b, _)| bottom.z < b.z) {
                lowest = Some((bottom, radius));
            }
        }
        let (p_contact_urdf, radius) = lowest.expect("at least one sphere");
        candidates.push(Candidate {
            link: link.name.as_str(),
            p_contact_urdf,
            radius,
        });
    }
    if candidates.len() != 3 {
        let names: Vec<&str> = candidates.iter().map(|c| c.link).collect();
        return Err(err(
            "<link> with sphere-only <collision>".into(),
            format!(
                "expected exactly 3 wheels, found {}: {:?}",
                candidates.len(),
                names
            ),
        ));
    }
    // The wheel blamed is the one farthest from the median height: the odd one out, whichever link comes first.
    let mut zs: Vec<f64> = candidates.iter().map(|c| c.p_contact_urdf.z).collect();
    zs.sort_by(f64::total_cmp);
    let median = zs[1];
    let odd = candidates
        .iter()
        .max_by(|a, b| {
            (a.p_contact_urdf.z - median)
                .abs()
                .total_cmp(&(b.p_contact_urdf.z - median).abs())
        })
        .expect("three wheels");
    if (odd.p_contact_urdf.z - median).abs() > COPLANAR_TOLERANCE_M {
        return Err(err(
            format!("link \"{}\" <collision>", odd.link),
            format!(
                "wheel contact points must lie in one horizontal plane (z = {} m, the other wheels' {median} m)",
                odd.p_contact_urdf.z
            ),
        ));
    }
    candidates.sort_by(|a, b| b.p_contact_urdf.x.total_cmp(&a.p_contact_urdf.x));
    let nose = candidates.remove(0);
    candidates.sort_by(|a, b| b.p_contact_urdf.y.total_cmp(&a.p_contact_urdf.y));
    let (port, starboard) = (candidates.remove(0), candidates.remove(0));

    // urdf → body: origin at N, Rz(π).
    let n_urdf = nose.p_contact_urdf;
    let rz_pi = Rotation3::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI);
    let to_body = |p: Vector3<f64>| {
        let v = rz_pi * (p - n_urdf);
        Vector3::new(v.x, v.y, v.z)
    };
    let p_cog_body = to_body(cog_urdf);
    let inertia_cog_body = rz_pi.matrix() * inertia_cog_urdf * rz_pi.matrix().transpose();
    if !is_positive_definite(&inertia_cog_body) {
        return Err(err(
            "<inertial> (all links)".into(),
            "total inertia is not positive definite".into(),
        ));
    }
    let make = |c: &Candidate, wheel| WheelDef {
        link: c.link.to_string(),
        wheel,
        p_contact_body: to_body(c.p_contact_urdf),
        radius: c.radius,
    };
    let wheels = [
        make(&nose, Wheel::N),
        make(&port, Wheel::P),
        make(&starboard, Wheel::S),
    ];
    let xy = |w: &WheelDef| Vector2::new(w.p_contact_body.x, w.p_contact_body.y);
    let geometry = Geometry::from_points(xy(&wheels[1]), xy(&wheels[2]), p_cog_body)
        .map_err(|e| err("wheels and <inertial> (geometry)".into(), e.to_string()))?;

    // Named massless frames for the force models.
    let mut frames = crate::helicopter::RotorFrames::default();
    for link in &robot.links {
        let named = ["main_rotor_hub", "centre_of_pressure", "tail_rotor_hub"];
        if !named.contains(&link.name.as_str()) {
            continue;
        }
        if link.inertial.mass.value != 0.0 || !link.collision.is_empty() {
            return Err(err(
                format!("link \"{}\"", link.name),
                "a force-model frame must have no mass and no collision geometry".into(),
            ));
        }
        let iso = iso_root_link[link.name.as_str()];
        let p = to_body(iso.translation.vector);
        match link.name.as_str() {
            "main_rotor_hub" => {
                frames.p_hub_body = Some(p);
                frames.n_mast_body = Some(rz_pi * (iso.rotation * Vector3::z()));
            }
            "centre_of_pressure" => frames.p_cop_body = Some(p),
            _ => frames.p_tail_rotor_body = Some(p),
        }
    }

    let wheel_links = [nose.link, port.link, starboard.link];
    let body_colliders = body_colliders(path, robot, &wheel_links, &iso_root_link, &to_body)?;

    let mut visuals = Vec::new();
    for v in &fuselage.visual {
        if let urdf_rs::Geometry::Box { size } = &v.geometry {
            let centre = pose_to_iso(&v.origin) * Point3::origin();
            visuals.push(VisualBox {
                p_centre_body: to_body(centre.coords),
                half_extents: Vector3::new(size.0[0], size.0[1], size.0[2]) / 2.0,
            });
        }
    }

    Ok(HelicopterModel::new(
        robot.name.clone(),
        path.to_path_buf(),
        total_mass,
        p_cog_body,
        inertia_cog_body,
        wheels,
        visuals,
        frames,
        geometry,
    )
    .with_body_colliders(body_colliders))
}

/// Every `<collision>` of every link but the wheels, in the body frame (rule 5 of the module's header).
fn body_colliders(
    path: &Path,
    robot: &urdf_rs::Robot,
    wheel_links: &[&str; 3],
    iso_root_link: &HashMap<&str, Isometry3<f64>>,
    to_body: &dyn Fn(Vector3<f64>) -> Vector3<f64>,
) -> Result<Vec<BodyCollider>, ModelError> {
    let q_body_urdf = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI);
    let mut out = Vec::new();
    for link in robot
        .links
        .iter()
        .filter(|l| !wheel_links.contains(&l.name.as_str()))
    {
        for (k, c) in link.collision.iter().enumerate() {
            let element = format!("link \"{}\" <collision> {}", link.name, k + 1);
            let dimension = |what: &str, v: f64| {
                // 1 mm to 100 m: a part of a helicopter.
                if v.is_finite() && (1e-3..=100.0).contains(&v) {
                    Ok(v)
                } else {
                    Err(ModelError::invalid(
                        path,
                        format!("{element} <{what}>"),
                        format!("must be in [0.001, 100] m (got {v})"),
                    ))
                }
            };
            let shape = match &c.geometry {
                urdf_rs::Geometry::Box { size } => {
                    let [x, y, z] = size.0;
                    ShapeDef::Box {
                        half_extents: Vector3::new(
                            dimension("box size", x)?,
                            dimension("box size", y)?,
                            dimension("box size", z)?,
                        ) / 2.0,
                    }
                }
                urdf_rs::Geometry::Cylinder { radius, length } => ShapeDef::Cylinder {
                    radius: dimension("cylinder radius", *radius)?,
                    half_length: dimension("cylinder length", *length)? / 2.0,
                },
                urdf_rs::Geometry::Sphere { radius } => ShapeDef::Sphere {
                    radius: dimension("sphere radius", *radius)?,
                },
                urdf_rs::Geometry::Mesh { filename, scale } => {
                    let file = mesh_path(path, &element, filename)?;
                    let scale = scale.as_ref().map_or([1.0; 3], |s| s.0);
                    if scale.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
                        return Err(ModelError::invalid(
                            path,
                            format!("{element} <mesh scale>"),
                            format!("must be finite and > 0 (got {scale:?})"),
                        ));
                    }
                    ShapeDef::Hull {
                        points: crate::collision::read_mesh_hull(path, &element, &file, scale)?,
                    }
                }
                urdf_rs::Geometry::Capsule { .. } => {
                    return Err(ModelError::invalid(
                        path,
                        element,
                        "<capsule> is not part of the URDF standard (use a cylinder or a mesh)",
                    ))
                }
            };
            let iso_root = iso_root_link[link.name.as_str()] * pose_to_iso(&c.origin);
            out.push(BodyCollider {
                link: link.name.clone(),
                shape,
                iso_body_shape: Isometry3::from_parts(
                    Translation3::from(to_body(iso_root.translation.vector)),
                    q_body_urdf * iso_root.rotation,
                ),
            });
        }
    }
    Ok(out)
}

/// A mesh's file: relative to the URDF's folder, or absolute (`file://` accepted); `package://` needs a ROS
/// package path that helistab does not have.
fn mesh_path(urdf: &Path, element: &str, filename: &str) -> Result<std::path::PathBuf, ModelError> {
    if filename.starts_with("package://") {
        return Err(ModelError::invalid(
            urdf,
            format!("{element} <mesh filename>"),
            format!("\"{filename}\": package:// paths are not resolved; give the mesh relative to the URDF"),
        ));
    }
    let file = Path::new(filename.strip_prefix("file://").unwrap_or(filename));
    Ok(if file.is_absolute() {
        file.to_path_buf()
    } else {
        urdf.parent().unwrap_or(Path::new(".")).join(file)
    })
}

/// The principal moments, ascending, when the two smaller sum to less than the largest by more than 1 % of it:
/// I_a + I_b − I_c = 2∫ρ·c² dV ≥ 0 for any body, so such an inertia is a typing error (1 % leaves a flat plate's
/// equality room for rounded inputs). A near-singular moment beside two large ones fails here.
fn violated_triangle(m: &Matrix3<f64>) -> Option<[f64; 3]> {
    let sym = (m + m.transpose()) * 0.5;
    let mut e: Vec<f64> = sym.symmetric_eigenvalues().iter().copied().collect();
    e.sort_by(f64::total_cmp);
    (e[0] + e[1] < 0.99 * e[2]).then(|| [e[0], e[1], e[2]])
}

fn is_positive_definite(m: &Matrix3<f64>) -> bool {
    let sym = (m + m.transpose()) * 0.5;
    sym.cholesky().is_some()
}
