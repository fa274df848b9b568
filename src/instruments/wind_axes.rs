//! The anemometer's wind in the ship's horizontal axes (forward, starboard): what `trial` and `hms` both turn a
//! reading into before carrying it to another height and back to the wind over the deck.

/// North/east components into the ship's horizontal axes (forward, starboard) at the bow's true heading `psi` (rad,
/// clockwise from north).
pub fn ne_to_ship(n: f64, e: f64, psi: f64) -> (f64, f64) {
    (
        n * psi.cos() + e * psi.sin(),
        -n * psi.sin() + e * psi.cos(),
    )
}

/// The air's horizontal velocity over ground in ship axes (forward, starboard), m/s, from a reading of `speed`
/// (m/s) coming from `from` (rad): from north for a true-wind sensor (turned by the heading `psi`), else from the
/// bow, > 0 from starboard, relative to the ship, whose own velocity `ship_fs` (ship axes, m/s) is added. The air
/// blows towards −(cos, sin) of where it comes from.
pub fn air_over_ground_ship(
    speed: f64,
    from: f64,
    true_wind: bool,
    psi: f64,
    ship_fs: (f64, f64),
) -> (f64, f64) {
    let (a, b) = (-speed * from.cos(), -speed * from.sin());
    if true_wind {
        ne_to_ship(a, b, psi)
    } else {
        (a + ship_fs.0, b + ship_fs.1)
    }
}
