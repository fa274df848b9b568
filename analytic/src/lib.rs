//! # helistab-analytic
//!
//! Exact quasi-static statics of a nose-wheel tricycle helicopter standing on a moving helideck, after the
//! UK CAA research paper "Helicopter Operations to Moving Offshore Helidecks, Part A: Modelling the on-deck
//! helicopter Reserve Of Stability (ROS)" (sections 3, 4 and 6).
//!
//! This crate knows nothing of files, of rapier or of Rerun: it takes a [`Geometry`] and a [`LoadState`] and
//! returns numbers. Everything is SI.
//!
//! ## Frame (one convention for the whole crate)
//! Every vector is expressed in the **helicopter body frame** `body`: origin at the nose-wheel contact point N,
//! x aft along the centreline, y to starboard, z up, normal to the deck (right-handed). While the helicopter
//! stands on its wheels this frame is the deck frame translated to N and turned by the helicopter's heading, so
//! "deck plane" means the body x–y plane. Names carry the frame: `f_specific_body`, `p_cog_body`.
//!
//! The paper's own frame has z down; its printed factors are not transcribed here. Every factor is derived from
//! `r × F` about the axis in question (see [`tipping`]) and the property tests prove the three ways of computing
//! the tipping ROS agree.
//!
//! ## Modules
//! | module | holds |
//! |---|---|
//! | [`geometry`] | wheel contact points, CoG, FR/LY/L/CGX/CGY/CGZ, the tipping axes |
//! | [`loads`] | specific force, external point forces, pure moments |
//! | [`kinematics`] | specific force and rigid-body inertial moment from deck motion |
//! | [`reactions`] | normal reactions at N, P, S |
//! | [`motion_severity`] | MMS, a_h, a_z, θ_h (Eq. 2), orientation factor (Eq. 5) and f_grav (Eq. 8) |
//! | [`tipping`] | tipping ROS about NS, NP, PS three independent ways (Eq. 1, 9, 16) |
//! | [`sliding`] | the in-plane loads and friction capacities the sliding modes share |
//! | [`sliding_pivot`] | the paper's rotational sliding about each wheel, both senses |
//! | [`sliding_translation`] | the paper's translational sliding |
//! | [`sliding_exact`] | the exact sliding ROS (least friction utilisation), its critical centre and certificate |
//! | [`limits`] | critical MMS for tipping (closed form) and sliding (bracketed root), the tipping load scale |
//! | [`envelope`] | per mode the critical MMS over θ_h, the least over θ_h, wind limits by bracketed roots |
//! | [`tyres`] | the tyre law's parameters, the helicopter's small-oscillation modes on its tyres |
//! | [`references`] | closed-form reference solutions used by the tests of every crate |

mod error;
mod geometry;
mod kinematics;
mod loads;
mod motion_severity;
mod reactions;
mod sliding;
mod sliding_exact;
mod sliding_pivot;
mod sliding_translation;
mod tipping;
mod tyres;

/// The operating envelope over wind direction, wind speed and motion orientation (section 4).
pub mod envelope;
/// The operating envelope: critical motion severity and wind per mode (section 4).
pub mod limits;
/// Closed-form reference solutions the tests of every crate check against.
pub mod references;

pub use error::{GeometryError, StateError};
pub use geometry::{AxisGeometry, Geometry, TipAxis, Wheel};
pub use kinematics::{point_acceleration, DeckKinematics, Fidelity};
pub use loads::{LoadState, PointForce};
pub use motion_severity::{f_grav, orientation_factor, MotionSeverity};
pub use reactions::{normal_reactions, normal_reactions_unchecked, Reactions};
pub use sliding::{sliding_inputs, InPlaneLoad};
pub use sliding_exact::{
    ros_slide_exact, ros_slide_exact_from, ros_slide_exact_near, Centre, SlideExact,
};
pub use sliding_pivot::{ros_slide_pivot, ros_slide_pivot_from, PivotRos, YawSense};
pub use sliding_translation::{ros_slide_translation, ros_slide_translation_from};
pub use tipping::{
    ros_all, ros_direct, ros_from_reactions, ros_terms, TipEvaluator, TipRos, TipTerms,
};
pub use tyres::{matrices as tyre_matrices, rocking_modes, RockingMode, Strut, Tyre, TyreMount};

/// Standard gravity, m/s².
pub const STANDARD_GRAVITY: f64 = 9.80665;
