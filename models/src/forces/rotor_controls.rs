//! Main-rotor torque, the tail-rotor force that balances it with the controls central, and the cyclic control
//! forces (sections 5.3–5.4).
//!
//! - The main rotor's torque Q acts on the fuselage opposite to the rotor's rotation, about the mast axis.
//! - With the pedals central the tail rotor's side force cancels the torque's yaw about the body z axis (the deck
//!   normal, the axis that matters for sliding): F_TR·l_TR = −Q_z, applied at the tail-rotor hub, l_TR the
//!   longitudinal distance from the main-rotor hub. (About the tilted mast itself the balance would differ by
//!   ≈ (r_z/r_x)·tan γ, 2 % for the reference type.) The pair leaves a lateral force and a roll moment, which load
//!   the undercarriage.
//! - Cyclic: the equivalent longitudinal and lateral forces at the main-rotor hub, linear in the inputs:
//!   F_CX = k_x·c_lon, F_CY = k_y·c_lat (section 5.4), body axes (x aft, y starboard).
//! - Pedals off centre: an extra tail-rotor side force k_pedal·pedal at the tail-rotor hub (a yaw moment and a
//!   side force; section 5.4's controls "knocked" include the pedals).

use nalgebra::Vector3;

/// Sense of the main rotor's rotation seen from above.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RotorRotation {
    /// Counter-clockwise seen from above (about +z): the torque on the fuselage is about −z.
    CounterClockwise,
    /// Clockwise seen from above: the torque on the fuselage is about +z.
    Clockwise,
}

/// Rotor torque, tail-rotor and control parameters of a type.
///
/// | field | meaning | unit |
/// |---|---|---|
/// | `torque` | main-rotor torque Q at MPOG | N·m |
/// | `rotation` | rotor sense seen from above | – |
/// | `p_tail_rotor_body` | tail-rotor hub, body frame | m |
/// | `p_mast_body` | a point of the mast axis (the hub), body frame | m |
/// | `k_x`, `k_y` | control force per unit cyclic input | N |
/// | `k_pedal` | tail-rotor side force per unit pedal input off centre | N |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorControls {
    pub torque: f64,
    pub rotation: RotorRotation,
    pub p_tail_rotor_body: Vector3<f64>,
    pub p_mast_body: Vector3<f64>,
    pub k_x: f64,
    pub k_y: f64,
    pub k_pedal: f64,
}

impl RotorControls {
    /// The torque on the fuselage, about the mast axis `n_disc_body`, body frame, N·m.
    pub fn torque_body(&self, n_disc_body: &Vector3<f64>) -> Vector3<f64> {
        let sign = match self.rotation {
            RotorRotation::CounterClockwise => -1.0,
            RotorRotation::Clockwise => 1.0,
        };
        n_disc_body * (sign * self.torque)
    }

    /// The tail-rotor force (body frame, N) whose yaw moment about the body z axis cancels the torque's, pedals
    /// central.
    pub fn tail_rotor_force_body(&self, n_disc_body: &Vector3<f64>) -> Vector3<f64> {
        let q_z = self.torque_body(n_disc_body).z;
        let r = self.p_tail_rotor_body - self.p_mast_body;
        // A lateral force F_y at horizontal lever r gives the yaw moment r_x·F_y; make it −Q_z.
        Vector3::new(0.0, -q_z / r.x, 0.0)
    }

    /// The extra tail-rotor side force of a pedal input off centre (> 0 to starboard), at the tail-rotor hub, N.
    pub fn pedal_force_body(&self, pedal: f64) -> Vector3<f64> {
        Vector3::new(0.0, self.k_pedal * pedal, 0.0)
    }

    /// Cyclic control forces at the main-rotor hub for inputs (c_lon, c_lat), body frame, N.
    pub fn control_force_body(&self, c_lon: f64, c_lat: f64) -> Vector3<f64> {
        Vector3::new(self.k_x * c_lon, self.k_y * c_lat, 0.0)
    }
}
