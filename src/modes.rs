//! The failure modes the harness compares, and their ROS from the analytic statics and from the simulation's
//! measured wheel forces.
//!
//! | mode | ROS | from measured loads (sim) |
//! |---|---|---|
//! | `tip_NS`, `tip_NP`, `tip_PS` | tipping, Eq. (1) | Eq. (16) and its P–S analogue on the measured normal forces |
//! | `slide_pivot` | the paper's sliding: the lowest of the six pivot modes and translation | the same definitions on the measured normal forces and friction resultant |
//! | `slide_exact` | 1 − u*, the least friction utilisation | the same, with the measured normal forces and the in-plane loads the measured friction balances |
//!
//! The per-wheel split of friction on three rigid contacts is statically indeterminate and path-dependent: the
//! simulation's split is one of many that balance the loads, so only its resultant (force and yaw moment) and the
//! normal forces enter the sim-derived sliding ROS. A mode whose ROS is undefined (sliding once a wheel has
//! unloaded; anything when a_z ≤ 0) is `None`, never NaN.

use helistab_analytic::ros_slide_pivot_from;
use helistab_analytic::ros_slide_translation_from;
use helistab_analytic::InPlaneLoad;
use helistab_analytic::{ros_all, ros_from_reactions};
use helistab_analytic::{ros_slide_exact_near, Centre};
use helistab_analytic::{Geometry, LoadState, Reactions, TipAxis, Wheel};
use nalgebra::Vector2;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Mode {
    Tip(TipAxis),
    SlidePivot,
    SlideExact,
}

impl Mode {
    pub const ALL: [Mode; 5] = [
        Mode::Tip(TipAxis::NS),
        Mode::Tip(TipAxis::NP),
        Mode::Tip(TipAxis::PS),
        Mode::SlidePivot,
        Mode::SlideExact,
    ];

    pub fn index(self) -> usize {
        match self {
            Mode::Tip(a) => a.index(),
            Mode::SlidePivot => 3,
            Mode::SlideExact => 4,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Mode::Tip(TipAxis::NS) => "tip_NS",
            Mode::Tip(TipAxis::NP) => "tip_NP",
            Mode::Tip(TipAxis::PS) => "tip_PS",
            Mode::SlidePivot => "slide_pivot",
            Mode::SlideExact => "slide_exact",
        }
    }
}

/// ROS per mode (`None`: undefined in this state), and the exact sliding analysis's critical instantaneous centre
/// (body frame x–y, m; `None` for translation or when sliding is undefined).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ModeRos {
    pub values: [Option<f64>; 5],
    pub slide_centre_body: Option<Vector2<f64>>,
}

impl ModeRos {
    pub fn get(&self, mode: Mode) -> Option<f64> {
        self.values[mode.index()]
    }
}

fn centre_point(geometry: &Geometry, centre: &Centre) -> Option<Vector2<f64>> {
    match centre {
        Centre::Wheel(w) => {
            let p = geometry.p_wheel_body(*w);
            Some(Vector2::new(p.x, p.y))
        }
        Centre::Interior(c) => Some(*c),
        Centre::Translation => None,
    }
}

/// Every mode from the analytic statics of a load state; `near_centre_body`: a guess of the sliding centre (body
/// frame x–y from N, m; the last step's), which saves the exact analysis work and does not change its answer.
pub fn analytic(
    geometry: &Geometry,
    load: &LoadState,
    mu: f64,
    near_centre_body: Option<Vector2<f64>>,
) -> ModeRos {
    let mut out = ModeRos::default();
    if let Ok(tip) = ros_all(geometry, load) {
        for axis in TipAxis::ALL {
            out.values[axis.index()] = Some(tip.get(axis));
        }
    }
    // Statics and the in-plane loads once, for the three sliding analyses.
    let Ok((in_plane, r)) = helistab_analytic::sliding_inputs(geometry, load) else {
        return out;
    };
    sliding(geometry, &in_plane, &r, mu, near_centre_body, &mut out);
    out
}

/// Every mode from measured wheel forces: normal forces and in-plane friction (body frame), with the modelled
/// a_z for the tipping normalisation (as the paper does with load cells); `near_centre_body` as in [`analytic`].
pub fn measured(
    geometry: &Geometry,
    reactions: &Reactions,
    friction_body: &[Vector2<f64>; 3],
    mass: f64,
    a_z: f64,
    mu: f64,
    near_centre_body: Option<Vector2<f64>>,
) -> ModeRos {
    let mut out = ModeRos::default();
    for axis in TipAxis::ALL {
        out.values[axis.index()] = ros_from_reactions(geometry, reactions, mass, a_z, axis).ok();
    }
    // The applied in-plane loads are what the measured friction balances.
    let mut in_plane = InPlaneLoad {
        f_h_body: Vector2::zeros(),
        m_z_n: 0.0,
    };
    for w in Wheel::ALL {
        let p = geometry.p_wheel_body(w);
        let f = friction_body[w.index()];
        in_plane.f_h_body -= f;
        in_plane.m_z_n -= p.x * f.y - p.y * f.x;
    }
    sliding(
        geometry,
        &in_plane,
        reactions,
        mu,
        near_centre_body,
        &mut out,
    );
    out
}

/// The sliding modes (the paper's pivots and translation, and the exact analysis) into `out`, from the in-plane
/// loads friction must balance and the normal reactions, analytic or measured alike.
fn sliding(
    geometry: &Geometry,
    in_plane: &InPlaneLoad,
    reactions: &Reactions,
    mu: f64,
    near_centre_body: Option<Vector2<f64>>,
    out: &mut ModeRos,
) {
    if let (Ok(p), Ok(t)) = (
        ros_slide_pivot_from(geometry, in_plane, reactions, mu),
        ros_slide_translation_from(in_plane, reactions, mu),
    ) {
        out.values[Mode::SlidePivot.index()] = Some(p.min().min(t));
    }
    if let Ok(exact) = ros_slide_exact_near(geometry, in_plane, reactions, mu, near_centre_body) {
        out.values[Mode::SlideExact.index()] = Some(exact.ros);
        out.slide_centre_body = centre_point(geometry, &exact.centre);
    }
}
