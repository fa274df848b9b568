//! The helicopter as both the analytic model and the simulation see it. Body frame throughout
//! (origin N, x aft, y starboard, z up).

use helistab_analytic::{Geometry, Wheel};
use nalgebra::{Matrix3, Vector3};
use std::path::{Path, PathBuf};

/// The parallel-axis term per unit mass, |d|²·1 − d·dᵀ: a mass m at offset d from a point adds m times this to the
/// inertia tensor about that point.
pub fn parallel_axis(d: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::identity() * d.norm_squared() - d * d.transpose()
}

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
    /// The airframe's collision shapes (not the wheels), body frame.
    pub body_colliders: Vec<crate::collision::BodyCollider>,
    /// The URDF's named massless frames (see [`RotorFrames`]), body frame.
    pub frames: RotorFrames,
    /// The aerodynamic model, when the type has a parameters file.
    pub aero: Option<crate::forces::AeroModel>,
    /// Oleo struts N, P, S, when the parameters file gives them (otherwise the wheels are rigid).
    pub oleos: Option<[crate::oleo::Oleo; 3]>,
    /// The tyres N, P, S, when the parameters file gives them (`[tyre.n|p|s]`).
    pub tyres: Option<[helistab_analytic::Tyre; 3]>,
    /// The type's D-value (overall length with the rotors turning), m, when the parameters file gives it.
    pub d_value_m: Option<f64>,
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
    /// A type from its URDF (mass properties, wheels, frames) and, when it has one, its parameters file (the force
    /// models and the oleos, attached to the URDF's frames).
    pub fn load(urdf: &Path, params: Option<&Path>) -> Result<Self, crate::ModelError> {
        let mut model = crate::urdf_loader::load_urdf(urdf)?;
        if let Some(params) = params {
            crate::params_file::attach(params, &mut model)?;
        }
        Ok(model)
    }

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
            body_colliders: Vec::new(),
            frames,
            aero: None,
            oleos: None,
            tyres: None,
            d_value_m: None,
            geometry,
        }
    }

    pub(crate) fn with_body_colliders(
        mut self,
        body_colliders: Vec<crate::collision::BodyCollider>,
    ) -> Self {
        self.body_colliders = body_colliders;
        self
    }

    /// The analytic geometry (wheel contact points and CoG).
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }

    pub fn wheel(&self, wheel: Wheel) -> &WheelDef {
        &self.wheels[wheel.index()]
    }

    /// The same type at another loading: total mass `mass` (kg) and its CoG moved by `dp_cog_body` (m, body frame)
    /// from the URDF's. The inertia about the CoG scales with the mass (the same distribution, heavier or lighter),
    /// as a trial's loading changes the type's mass properties without a URDF of its own.
    pub fn with_loading(
        &self,
        mass: f64,
        dp_cog_body: Vector3<f64>,
    ) -> Result<Self, helistab_analytic::GeometryError> {
        let mut out = self.clone();
        out.inertia_cog_body = self.inertia_cog_body * (mass / self.mass);
        out.mass = mass;
        out.p_cog_body = self.p_cog_body + dp_cog_body;
        let xy = |w: &WheelDef| nalgebra::Vector2::new(w.p_contact_body.x, w.p_contact_body.y);
        out.geometry =
            Geometry::from_points(xy(&self.wheels[1]), xy(&self.wheels[2]), out.p_cog_body)?;
        Ok(out)
    }

    /// The same type standing with its fuselage rolled by `roll` (rad, > 0 starboard side down) relative to the
    /// deck, as uneven oleo deflection leaves it (section 5.6, Fig. 6; 7.1.4; the G-BKZE accident): the CoG, the
    /// inertia and the force points turn about the body x axis through N at deck level, the contact points stay.
    /// The quasi-static model then sees the shifted CoG and the tilted mast, as the paper's Fig. 6 describes.
    pub fn with_fuselage_roll(&self, roll: f64) -> Result<Self, helistab_analytic::GeometryError> {
        if roll == 0.0 {
            return Ok(self.clone());
        }
        // Starboard down: the fuselage turns by −roll about +x (aft), so points above the deck move to starboard.
        let r = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), -roll);
        let turn = |p: Vector3<f64>| r * p;
        let mut out = self.clone();
        out.p_cog_body = turn(self.p_cog_body);
        out.inertia_cog_body = r.matrix() * self.inertia_cog_body * r.matrix().transpose();
        out.frames = RotorFrames {
            p_hub_body: self.frames.p_hub_body.map(turn),
            n_mast_body: self.frames.n_mast_body.map(turn),
            p_cop_body: self.frames.p_cop_body.map(turn),
            p_tail_rotor_body: self.frames.p_tail_rotor_body.map(turn),
        };
        let q = nalgebra::UnitQuaternion::from_rotation_matrix(&r);
        for c in &mut out.body_colliders {
            c.iso_body_shape = nalgebra::Isometry3::from_parts(
                turn(c.iso_body_shape.translation.vector).into(),
                q * c.iso_body_shape.rotation,
            );
        }
        if let Some(a) = &mut out.aero {
            a.p_cop_body = turn(a.p_cop_body);
            a.p_hub_body = turn(a.p_hub_body);
            a.n_mast_body = turn(a.n_mast_body);
            a.rotor.p_tail_rotor_body = turn(a.rotor.p_tail_rotor_body);
            a.rotor.p_mast_body = turn(a.rotor.p_mast_body);
        }
        let xy = |w: &WheelDef| nalgebra::Vector2::new(w.p_contact_body.x, w.p_contact_body.y);
        out.geometry =
            Geometry::from_points(xy(&self.wheels[1]), xy(&self.wheels[2]), out.p_cog_body)?;
        Ok(out)
    }
}
