//! The helicopter as both the analytic model and the simulation see it. Body frame throughout
//! (origin N, x aft, y starboard, z up).

use helistab_analytic::{Geometry, Wheel};
use nalgebra::{Matrix3, Vector3};
use std::path::PathBuf;

/// One wheel: a sphere whose lowest point is the contact point.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelDef {
    /// URDF link the wheel came from.
    pub link: String,
    pub wheel: Wheel,
    /// Contact point (lowest point of the sphere with the helicopter level), body frame, m.
    pub p_contact_body: Vector3<f64>,
    /// Sphere radius, m.
    pub radius: f64,
}

impl WheelDef {
    /// Sphere centre, body frame, m.
    pub fn p_centre_body(&self) -> Vector3<f64> {
        self.p_contact_body + Vector3::new(0.0, 0.0, self.radius)
    }
}

/// A box for display (from a URDF `<visual><box>` of the fuselage), body frame.
#[derive(Debug, Clone, PartialEq)]
pub struct VisualBox {
    pub p_centre_body: Vector3<f64>,
    pub half_extents: Vector3<f64>,
}

/// A helicopter type.
///
/// | field | meaning | unit |
/// |---|---|---|
/// | `mass` | total mass m | kg |
/// | `p_cog_body` | CoG, body frame (CGX, CGY, CGZ) | m |
/// | `inertia_cog_body` | inertia tensor about the CoG in body axes | kg·m² |
/// | `wheels` | N, P, S in that order | – |
#[derive(Debug, Clone)]
pub struct HelicopterModel {
    pub name: String,
    pub source: PathBuf,
    pub mass: f64,
    pub p_cog_body: Vector3<f64>,
    pub inertia_cog_body: Matrix3<f64>,
    pub wheels: [WheelDef; 3],
    pub visuals: Vec<VisualBox>,
    geometry: Geometry,
}

impl HelicopterModel {
    pub(crate) fn new(
        name: String,
        source: PathBuf,
        mass: f64,
        p_cog_body: Vector3<f64>,
        inertia_cog_body: Matrix3<f64>,
        wheels: [WheelDef; 3],
        visuals: Vec<VisualBox>,
        geometry: Geometry,
    ) -> Self {
        HelicopterModel {
            name,
            source,
            mass,
            p_cog_body,
            inertia_cog_body,
            wheels,
            visuals,
            geometry,
        }
    }

    /// The analytic geometry (wheel contact points and CoG).
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }

    pub fn wheel(&self, wheel: Wheel) -> &WheelDef {
        &self.wheels[wheel.index()]
    }
}
