//! Typed errors: an invalid geometry is a construction error, an invalid load state is a value the caller can
//! report (never a NaN).

use thiserror::Error;

/// Why a set of wheel contact points and CoG does not describe a helicopter that can stand.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GeometryError {
    #[error("{quantity} is not finite ({value})")]
    NotFinite { quantity: &'static str, value: f64 },
    #[error("the three wheel contact points are collinear (triangle area {area_m2:.3e} m²)")]
    CollinearWheels { area_m2: f64 },
    #[error("the nose wheel is not ahead of the main axle (FR = {fr_m} m, must be > 0)")]
    NoseNotAhead { fr_m: f64 },
    #[error("the port wheel must be at y < 0 and the starboard wheel at y > 0 (P.y = {p_y_m} m, S.y = {s_y_m} m)")]
    MainWheelsSides { p_y_m: f64, s_y_m: f64 },
    #[error("CoG height CGZ must be > 0 (got {cgz_m} m)")]
    CogHeight { cgz_m: f64 },
    #[error("the CoG projection lies on or outside the wheel triangle (distance {distance_m} m inside axis {axis})")]
    CogOutsideSupport { axis: &'static str, distance_m: f64 },
}

/// Why a load state has no ROS.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StateError {
    #[error("a_z = {a_z} m/s² ≤ 0: nothing presses the helicopter onto the deck")]
    NoNormalLoad { a_z: f64 },
    #[error("mass must be > 0 and finite (got {mass} kg)")]
    Mass { mass: f64 },
    #[error("load state contains a non-finite value ({what})")]
    NotFinite { what: &'static str },
    #[error("friction coefficient μ must be > 0 and finite (got {mu})")]
    Friction { mu: f64 },
    #[error("wheel {wheel} is unloaded (F_R = {f_r} N): the helicopter has tipped, sliding is undefined")]
    WheelUnloaded { wheel: &'static str, f_r: f64 },
}
