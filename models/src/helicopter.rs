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
    /// The URDF's named massless frames (see [`RotorFrames`]), body frame.
    pub frames: RotorFrames,
    /// The aerodynamic model, when the type has a parameters file.
    pub aero: Option<crate::aero::AeroModel>,
    geometry: Geometry,
}

/// The massless frames of a type's URDF that the force models use, body frame. Each is a link of that exact name
/// with no inertia and no collision geometry.
///
/// | link | holds |
/// |---|---|
/// | `main_rotor_hub` | the hub (lift and control forces act there); its z axis is the mast, tilted forward by γ |
/// | `centre_of_pressure` | the fuselage centre of pressure (drag acts there) |
/// | `tail_rotor_hub` | the tail-rotor hub (the tail-rotor force acts there) |
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RotorFrames {
    pub p_hub_body: Option<Vector3<f64>>,
    /// Unit mast axis, body frame.
    pub n_mast_body: Option<Vector3<f64>>,
    pub p_cop_body: Option<Vector3<f64>>,
    pub p_tail_rotor_body: Option<Vector3<f64>>,
}

impl HelicopterModel {
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        name: String,
        source: PathBuf,
        mass: f64,
        p_cog_body: Vector3<f64>,
        inertia_cog_body: Matrix3<f64>,
        wheels: [WheelDef; 3],
        visuals: Vec<VisualBox>,
        frames: RotorFrames,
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
            frames,
            aero: None,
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
