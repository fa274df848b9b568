//! The tyre law: a braked tyre on the deck as explicit forces on the wheel's body, in place of rapier's contact.
//!
//! - **Normal**: F_n = k_v·(δ + δ₀) + c_v·δ̇, never pulling, δ the sphere's depth below the deck surface and δ₀ the
//!   tyre's static deflection under the level, still type's wheel load, so that the helicopter stands at the
//!   URDF's geometry, as the rigid model does, and the free tyre is δ₀ larger than the sphere.
//! - **In the deck plane**: the tyre's footprint holds its place on the deck (a braked tyre does not roll), and the
//!   hub's displacement from it, z, strains the tyre: F = −k_l·z − c_l·ż. While |F| ≤ μ·F_n the footprint stays
//!   exactly where it is — position-level, so nothing creeps however long the record. Past μ·F_n the force is
//!   μ·F_n along F and the footprint is dragged so that the spring alone gives it: the slip is the footprint's
//!   travel. The tyres' lateral stiffnesses share the friction among the three wheels, which the rigid model
//!   leaves statically indeterminate.
//! - Off the deck (past its edge and its net) or lifted, the tyre pushes nothing and has no footprint; touching
//!   down again sets one where it lands.
//!
//! The forces are evaluated from the state at the start of a step and held over it (explicit). The step must be
//! short against the tyres' periods: `ω·dt` ≈ 0.1 for the shipped types' rocking at 240 Hz.

use helistab_analytic::Tyre;
use nalgebra::{Vector2, Vector3};

/// One wheel's tyre on the deck, with its footprint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TyreContact {
    pub tyre: Tyre,
    /// Static deflection δ₀, m.
    pub static_deflection: f64,
    /// The footprint, deck frame (x, y), while the tyre is on the deck.
    footprint: Option<Vector2<f64>>,
    /// The first footprint, deck frame: slip is measured from it.
    footprint0: Vector2<f64>,
}

/// What the tyre does over one step, deck frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TyreForce {
    /// Normal force, N (≥ 0).
    pub normal: f64,
    /// In-plane force on the wheel (x, y, 0), N.
    pub friction_deck: Vector3<f64>,
    /// Where it acts: below the centre, on the deck surface.
    pub p_contact_deck: Vector3<f64>,
}

impl TyreContact {
    /// A tyre at rest under the static load `static_load_n` with its footprint under `centre_deck`.
    pub fn new(tyre: Tyre, static_load_n: f64, centre_deck: &Vector3<f64>) -> TyreContact {
        let p = centre_deck.xy();
        TyreContact {
            tyre,
            static_deflection: static_load_n.max(0.0) / tyre.vertical_stiffness,
            footprint: Some(p),
            footprint0: p,
        }
    }

    /// Starts the tyre carrying `normal_n` with its hub displaced `d_deck` (x, y) from its footprint, so that
    /// it pushes −k_l·d in the plane: the helicopter starts in equilibrium under the loads at the start.
    pub fn preload(&mut self, normal_n: f64, d_deck: Vector2<f64>, centre_deck: &Vector3<f64>) {
        self.static_deflection = normal_n.max(0.0) / self.tyre.vertical_stiffness;
        let footprint = centre_deck.xy() - d_deck;
        self.footprint = Some(footprint);
        self.footprint0 = footprint;
    }

    /// The force over the next step, for the wheel centre at `centre_deck` moving at `v_centre_deck` (both
    /// relative to the deck, deck frame), a sphere of `radius`, friction coefficient `mu`; `supported`: the
    /// point under the centre is on the deck or its net. Moves the footprint when the tyre slides.
    pub fn step(
        &mut self,
        centre_deck: &Vector3<f64>,
        v_centre_deck: &Vector3<f64>,
        radius: f64,
        mu: f64,
        supported: bool,
    ) -> TyreForce {
        let t = &self.tyre;
        let p = centre_deck.xy();
        let p_contact_deck = Vector3::new(p.x, p.y, 0.0);
        let compression = radius - centre_deck.z + self.static_deflection;
        let normal = if supported && compression > 0.0 {
            (t.vertical_stiffness * compression - t.vertical_damping * v_centre_deck.z).max(0.0)
        } else {
            0.0
        };
        if normal == 0.0 {
            self.footprint = None;
            return TyreForce {
                p_contact_deck,
                ..TyreForce::default()
            };
        }
        let footprint = *self.footprint.get_or_insert(p);
        let trial = -(p - footprint) * t.lateral_stiffness - v_centre_deck.xy() * t.lateral_damping;
        let cap = mu * normal;
        let f = if trial.norm() > cap {
            let f = trial * (cap / trial.norm());
            // The spring alone at the dragged footprint gives the limit force.
            self.footprint = Some(p + f / t.lateral_stiffness);
            f
        } else {
            trial
        };
        TyreForce {
            normal,
            friction_deck: Vector3::new(f.x, f.y, 0.0),
            p_contact_deck,
        }
    }

    /// The footprint's travel since the start (or, off the deck, the contact point's from there), deck frame.
    pub fn slip_deck(&self, centre_deck: &Vector3<f64>) -> Vector3<f64> {
        let now = self.footprint.unwrap_or(centre_deck.xy());
        let d = now - self.footprint0;
        Vector3::new(d.x, d.y, 0.0)
    }

    /// Height of the free tyre's lowest point above the deck, m (−δ: the tyre's deflection while on it).
    pub fn gap(&self, centre_deck: &Vector3<f64>, radius: f64) -> f64 {
        centre_deck.z - radius - self.static_deflection
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tyre() -> Tyre {
        Tyre {
            vertical_stiffness: 1.0e6,
            vertical_damping: 0.0,
            lateral_stiffness: 5.0e5,
            lateral_damping: 0.0,
        }
    }

    #[test]
    fn at_rest_it_carries_its_static_load_and_nothing_sideways() {
        let c = Vector3::new(1.0, 2.0, 0.3);
        let mut t = TyreContact::new(tyre(), 2.0e4, &c);
        let f = t.step(&c, &Vector3::zeros(), 0.3, 0.5, true);
        assert!((f.normal - 2.0e4).abs() < 1e-9);
        assert_eq!(f.friction_deck, Vector3::zeros());
        assert!((t.gap(&c, 0.3) + 0.02).abs() < 1e-12);
    }

    #[test]
    fn below_the_limit_the_footprint_holds_and_the_spring_restores() {
        let c0 = Vector3::new(0.0, 0.0, 0.3);
        let mut t = TyreContact::new(tyre(), 2.0e4, &c0);
        // Hub pushed 4 mm to starboard: 2 kN back, well under μ·N = 10 kN.
        let c = c0 + Vector3::new(0.0, 0.004, 0.0);
        let f = t.step(&c, &Vector3::zeros(), 0.3, 0.5, true);
        assert!((f.friction_deck.y + 2000.0).abs() < 1e-9);
        assert_eq!(t.slip_deck(&c), Vector3::zeros());
    }

    #[test]
    fn past_the_limit_the_footprint_is_dragged_to_the_limit_force() {
        let c0 = Vector3::new(0.0, 0.0, 0.3);
        let mut t = TyreContact::new(tyre(), 2.0e4, &c0);
        // 30 mm: 15 kN demanded, 10 kN available: the footprint follows to 20 mm behind the hub.
        let c = c0 + Vector3::new(0.03, 0.0, 0.0);
        let f = t.step(&c, &Vector3::zeros(), 0.3, 0.5, true);
        assert!((f.friction_deck.x + 1.0e4).abs() < 1e-9);
        assert!((t.slip_deck(&c).x - 0.01).abs() < 1e-12);
        // The same hub position again: the spring alone now gives exactly the limit, and nothing moves.
        let f = t.step(&c, &Vector3::zeros(), 0.3, 0.5, true);
        assert!((f.friction_deck.x + 1.0e4).abs() < 1e-6);
        assert!((t.slip_deck(&c).x - 0.01).abs() < 1e-12);
    }

    #[test]
    fn lifted_or_off_the_deck_it_pushes_nothing() {
        let c0 = Vector3::new(0.0, 0.0, 0.3);
        let mut t = TyreContact::new(tyre(), 2.0e4, &c0);
        let up = c0 + Vector3::new(0.0, 0.0, 0.021);
        assert_eq!(t.step(&up, &Vector3::zeros(), 0.3, 0.5, true).normal, 0.0);
        assert_eq!(t.step(&c0, &Vector3::zeros(), 0.3, 0.5, false).normal, 0.0);
        // It lands 5 cm further on: a new footprint there, 5 cm of slip, no strain.
        let there = c0 + Vector3::new(0.05, 0.0, 0.0);
        let f = t.step(&there, &Vector3::zeros(), 0.3, 0.5, true);
        assert_eq!(f.friction_deck, Vector3::zeros());
        assert!((t.slip_deck(&there).x - 0.05).abs() < 1e-12);
    }
}
