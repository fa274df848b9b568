//! The helideck as a body: its shape and size (CAP 437: a deck sized by the D-value, the overall length of the
//! helicopter with its rotors turning), where its centre lies, and its perimeter safety net. Off the deck there is
//! nothing: a wheel that passes the edge (and the net, when there is one) falls.
//!
//! Frame: the deck frame (x aft, y starboard, z up, the deck surface at z = 0). The deck is centred on its
//! touchdown/positioning (TD/PM) circle; its shape contains the D-circle (diameter D): a circle of diameter D, a
//! regular octagon whose flats are D apart (two of them square to the deck's x axis), or a square of side D.

use nalgebra::Vector2;

/// Height of the lip at the safety net's outer edge, m: what stops a wheel rolling into the net.
pub const NET_LIP_HEIGHT_M: f64 = 0.3;
/// Segments of the polygon that stands for a circular deck's edge where a polygon is needed (the net, the drawing).
pub const CIRCLE_SEGMENTS: usize = 48;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HelideckShape {
    Circle,
    Octagon,
    Square,
}

impl HelideckShape {
    pub fn name(self) -> &'static str {
        match self {
            HelideckShape::Circle => "circle",
            HelideckShape::Octagon => "octagon",
            HelideckShape::Square => "square",
        }
    }

    /// Sides of its outline polygon.
    fn sides(self) -> usize {
        match self {
            HelideckShape::Circle => CIRCLE_SEGMENTS,
            HelideckShape::Octagon => 8,
            HelideckShape::Square => 4,
        }
    }
}

/// Where a point of the deck plane lies, in order from the deck outwards.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum DeckRegion {
    Deck,
    Net,
    Outside,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Helideck {
    pub shape: HelideckShape,
    /// The D-value the deck is sized for, m.
    pub d_value_m: f64,
    /// The TD/PM circle's centre (the deck's centre), deck frame, m.
    pub centre_deck: Vector2<f64>,
    /// Width of the perimeter safety net, m (None: no net).
    pub net_width_m: Option<f64>,
}

impl Helideck {
    /// A circular deck without a net.
    pub fn circle(d_value_m: f64, centre_deck: Vector2<f64>) -> Self {
        Helideck {
            shape: HelideckShape::Circle,
            d_value_m,
            centre_deck,
            net_width_m: None,
        }
    }

    /// Half the distance across the deck's flats (the D-circle's radius), m.
    pub fn apothem(&self) -> f64 {
        0.5 * self.d_value_m
    }

    /// The outline's vertices, counter-clockwise seen from above (+z), deck frame, m: the deck's edge pushed out by
    /// `offset` (m) with mitred corners, so that the outlines at two offsets bound a ring that segments tile.
    /// For a circle, the polygon circumscribes the circle.
    pub fn outline(&self, offset: f64) -> Vec<Vector2<f64>> {
        let n = self.shape.sides();
        let half = std::f64::consts::PI / n as f64;
        // Vertices between the flats whose normals are at k·2π/n (a flat square to x for every shape).
        let r = (self.apothem() + offset) / half.cos();
        (0..n)
            .map(|k| {
                let a = (2 * k + 1) as f64 * half;
                self.centre_deck + Vector2::new(a.cos(), a.sin()) * r
            })
            .collect()
    }

    /// Signed distance from the deck's edge to the point `p_deck` (deck plane, m): > 0 on the deck.
    pub fn edge_distance(&self, p_deck: &Vector2<f64>) -> f64 {
        let d = p_deck - self.centre_deck;
        match self.shape {
            HelideckShape::Circle => self.apothem() - d.norm(),
            shape => {
                let n = shape.sides();
                let worst = (0..n)
                    .map(|k| {
                        let a = k as f64 * 2.0 * std::f64::consts::PI / n as f64;
                        d.x * a.cos() + d.y * a.sin()
                    })
                    .fold(f64::NEG_INFINITY, f64::max);
                self.apothem() - worst
            }
        }
    }

    /// The region under the point `p_deck`.
    pub fn region(&self, p_deck: &Vector2<f64>) -> DeckRegion {
        let d = self.edge_distance(p_deck);
        if d >= 0.0 {
            DeckRegion::Deck
        } else if self.net_width_m.is_some_and(|w| -d <= w) {
            DeckRegion::Net
        } else {
            DeckRegion::Outside
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deck(shape: HelideckShape) -> Helideck {
        Helideck {
            shape,
            d_value_m: 20.0,
            centre_deck: Vector2::new(4.0, -1.0),
            net_width_m: Some(1.5),
        }
    }

    #[test]
    fn each_shape_contains_the_d_circle_and_its_edge_is_where_its_outline_is() {
        for shape in [
            HelideckShape::Circle,
            HelideckShape::Octagon,
            HelideckShape::Square,
        ] {
            let h = deck(shape);
            // On the flats square to x and y, the edge is D/2 from the centre.
            for dir in [Vector2::x(), -Vector2::x(), Vector2::y(), -Vector2::y()] {
                let p = h.centre_deck + dir * 10.0;
                assert!(h.edge_distance(&p).abs() < 1e-12, "{shape:?} {dir:?}");
                assert_eq!(h.region(&(h.centre_deck + dir * 11.0)), DeckRegion::Net);
                assert_eq!(h.region(&(h.centre_deck + dir * 11.6)), DeckRegion::Outside);
                assert_eq!(h.region(&(h.centre_deck + dir * 9.9)), DeckRegion::Deck);
            }
            // The outline's vertices lie on the edge (a circle's polygon just outside it).
            for v in h.outline(0.0) {
                let d = h.edge_distance(&v);
                assert!(d <= 1e-12 && d > -0.06, "{shape:?}: vertex {v:?} at {d}");
            }
        }
        // A square's corner is D/√2 out; an octagon's D/(2·cos 22.5°).
        let sq = deck(HelideckShape::Square);
        let corner = sq.centre_deck + Vector2::new(10.0, 10.0);
        assert!(sq.edge_distance(&corner).abs() < 1e-12);
        let oct = deck(HelideckShape::Octagon).outline(0.0);
        let r = (oct[0] - Vector2::new(4.0, -1.0)).norm();
        assert!((r - 10.0 / (22.5f64.to_radians()).cos()).abs() < 1e-12);
    }
}
