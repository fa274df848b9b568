//! Oleo struts: each wheel a separate body on a prismatic joint along the fuselage's z axis, with a linear
//! spring–damper (rapier's force-based joint motor, an implicit spring: stable at any stiffness) and the strut's
//! travel as joint limits.
//!
//! - **Unsprung mass**: each wheel body carries [`UNSPRUNG_FRACTION`] of the helicopter's mass (wheel, tyre, lower
//!   strut; illustrative). The fuselage carries the rest, with its CoG and inertia chosen so that the whole
//!   helicopter has exactly the type's mass, CoG and inertia (parallel-axis theorem).
//! - **Start in equilibrium**: each strut starts compressed by its static deflection δᵢ = (Fᵢ − m_w·g)/kᵢ, Fᵢ the
//!   static wheel load (the reactions of the level, still type; `normal_reactions`) less the wheel body's own
//!   weight, which goes straight to the deck, with the
//!   wheels at the URDF's positions. The joint coordinate x is the wheel's displacement along the fuselage z from
//!   there; the spring's target is x = −δᵢ (fully extended), so at x = 0 it pushes with Fᵢ. Limits:
//!   x ∈ [−δᵢ, travelᵢ − δᵢ] (fully extended … bottomed).

use crate::convert::vec_to_rapier;
use helistab_analytic::normal_reactions;
use helistab_analytic::LoadState;
use helistab_analytic::{Strut, TyreMount};
use helistab_models::parallel_axis;
use helistab_models::HelicopterModel;
use helistab_models::Oleo;
use nalgebra::{Matrix3, Vector3};

/// Fraction of the helicopter's mass in each wheel body (illustrative).
pub const UNSPRUNG_FRACTION: f64 = 0.01;

/// Mass properties of the sprung fuselage and the wheels, body frame, such that together they are the type's.
#[derive(Debug, Clone, PartialEq)]
pub struct SplitMass {
    pub fuselage_mass: f64,
    pub fuselage_cog_body: Vector3<f64>,
    pub fuselage_inertia_cog_body: Matrix3<f64>,
    pub wheel_mass: f64,
    /// Each wheel body's inertia about its centre (a solid sphere of the wheel's radius).
    pub wheel_inertia: [f64; 3],
}

pub fn split_mass(model: &HelicopterModel) -> SplitMass {
    let m = model.mass;
    let mw = UNSPRUNG_FRACTION * m;
    let mf = m - 3.0 * mw;
    let g = model.p_cog_body;
    let centres: Vec<Vector3<f64>> = model.wheels.iter().map(|w| w.p_centre_body()).collect();
    let pf = (g * m - centres.iter().fold(Vector3::zeros(), |a, c| a + c * mw)) / mf;
    let wheel_inertia = [0, 1, 2].map(|i| 0.4 * mw * model.wheels[i].radius.powi(2));
    // I_G = I_f@pf + mf·S(pf − G) + Σ [I_w + mw·S(c − G)]  ⇒  I_f@pf.
    let mut i_f = model.inertia_cog_body - parallel_axis(&(pf - g)) * mf;
    for (c, iw) in centres.iter().zip(wheel_inertia) {
        i_f -= Matrix3::identity() * iw + parallel_axis(&(c - g)) * mw;
    }
    SplitMass {
        fuselage_mass: mf,
        fuselage_cog_body: pf,
        fuselage_inertia_cog_body: i_f,
        wheel_mass: mw,
        wheel_inertia,
    }
}

/// The wheel loads of the level, still type, N (the tyres' and struts' static loads).
pub fn static_wheel_loads(model: &HelicopterModel, g: f64) -> [f64; 3] {
    let load = LoadState {
        mass: model.mass,
        f_specific_body: Vector3::new(0.0, 0.0, -g),
        forces: &[],
        moments_body: &[],
    };
    normal_reactions(model.geometry(), &load)
        .map(|r| r.f_r)
        .unwrap_or([0.0; 3])
}

/// The type's tyres as the modal model sees them (`helistab_analytic::rocking_modes`): centres and contact points
/// relative to the CoG, body frame, preloaded with the level, still type's wheel loads, each wheel on its oleo
/// strut when the type has them (with the scene's unsprung mass); none without tyres.
pub fn tyre_mounts(model: &HelicopterModel, g: f64) -> Option<[TyreMount; 3]> {
    let tyres = model.tyres?;
    let loads = static_wheel_loads(model, g);
    Some([0, 1, 2].map(|i| TyreMount {
        tyre: tyres[i],
        r_centre: model.wheels[i].p_centre_body() - model.p_cog_body,
        r_contact: model.wheels[i].p_contact_body - model.p_cog_body,
        preload_n: loads[i],
        strut: model.oleos.map(|o| Strut {
            stiffness: o[i].stiffness,
            damping: o[i].damping,
            wheel_mass: UNSPRUNG_FRACTION * model.mass,
        }),
    }))
}

/// Static deflection of each strut, m: the level, still type's wheel loads over the stiffnesses.
pub fn static_deflections(model: &HelicopterModel, oleos: &[Oleo; 3], g: f64) -> [f64; 3] {
    let r = static_wheel_loads(model, g);
    let wheel_weight = UNSPRUNG_FRACTION * model.mass * g;
    [0, 1, 2].map(|i| strut_deflection(&oleos[i], r[i], wheel_weight))
}

/// A strut's deflection, m, when its wheel carries `wheel_load_n` (N): the strut carries that less the wheel body's
/// own weight `wheel_weight_n` (N), within its travel.
pub fn strut_deflection(oleo: &Oleo, wheel_load_n: f64, wheel_weight_n: f64) -> f64 {
    ((wheel_load_n - wheel_weight_n) / oleo.stiffness).clamp(0.0, oleo.travel)
}

/// The prismatic joint of wheel `i` (fuselage = body 1, wheel = body 2).
pub fn strut_joint(
    p_centre_body: Vector3<f64>,
    oleo: &Oleo,
    deflection: f64,
) -> rapier3d_f64::prelude::GenericJoint {
    use rapier3d_f64::prelude::*;
    let mut joint: GenericJoint = PrismaticJointBuilder::new(Vector::Z)
        .local_anchor1(vec_to_rapier(&p_centre_body))
        .local_anchor2(Vector::ZERO)
        .motor_model(MotorModel::ForceBased)
        .contacts_enabled(false)
        .build()
        .into();
    set_strut(&mut joint, oleo, deflection);
    joint
}

/// A strut compressed by `deflection` at the joint's zero (m): the spring's target is the fully extended strut
/// at −deflection, so at zero it pushes stiffness·deflection, and the travel's limits are counted from there.
pub fn set_strut(joint: &mut rapier3d_f64::prelude::GenericJoint, oleo: &Oleo, deflection: f64) {
    use rapier3d_f64::prelude::*;
    // A prismatic joint's free axis is its local x (rapier turns the strut's z onto it).
    joint
        .set_limits(JointAxis::LinX, [-deflection, oleo.travel - deflection])
        .set_motor_position(JointAxis::LinX, -deflection, oleo.stiffness, oleo.damping);
}
