//! Recorded directions as angles: a record written in degrees wraps (at ±180° in the signed format, at 0/360° in
//! the 0–360° format most ship anemometers write), and interpolating or differencing across the wrap as plain
//! numbers turns 359° → 1° into a swing through 180°.

/// `deg` unwrapped: each value moved by whole turns to within half a turn of the one before, so that consecutive
/// values differ by the short way round (359°, 1° → 359°, 361°). The first value is kept.
pub fn unwrap_degrees(deg: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(deg.len());
    for &d in deg {
        let v = match out.last() {
            Some(&prev) => prev + (d - prev + 180.0).rem_euclid(360.0) - 180.0,
            None => d,
        };
        out.push(v);
    }
    out
}

/// How a record writes its directions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DirectionFormat {
    /// [−180°, 180°]: both ends, which name one direction, since a logger rounding 179.9996° writes 180.000 and
    /// one rounding −179.9996° writes −180.000.
    Signed,
    /// [0°, 360°], both ends for the same reason.
    ZeroTo360,
}

impl DirectionFormat {
    pub fn name(self) -> &'static str {
        match self {
            DirectionFormat::Signed => "signed",
            DirectionFormat::ZeroTo360 => "0_360",
        }
    }

    /// Whether `deg` is written in this format.
    pub fn holds(self, deg: f64) -> bool {
        match self {
            DirectionFormat::Signed => (-180.0..=180.0).contains(&deg),
            DirectionFormat::ZeroTo360 => (0.0..=360.0).contains(&deg),
        }
    }

    /// The format of a record: `declared`, every value checked against it, or told from the values
    /// ([`Self::detect`]); else the index of the first value that breaks it, and why.
    pub fn check(
        deg: &[f64],
        declared: Option<DirectionFormat>,
    ) -> Result<Option<Self>, (usize, String)> {
        match declared {
            Some(f) => match deg.iter().position(|&d| !f.holds(d)) {
                None => Ok(Some(f)),
                Some(i) => Err((i, format!("{}° is not in the declared direction_format = \"{}\"", deg[i], f.name()))),
            },
            None => Self::detect(deg).map_err(|i| {
                let why = "is in neither direction format, signed [−180, 180] nor 0_360 [0, 360], or mixes them with a value \
                           before it";
                (i, format!("{}° {why}", deg[i]))
            }),
        }
    }

    /// The format of a record, from its values: `Ok(None)` when every value is in [0°, 180°] (either format),
    /// `Err(i)` at the first value that neither format holds, or that contradicts the format of a value before it.
    pub fn detect(deg: &[f64]) -> Result<Option<DirectionFormat>, usize> {
        let mut found = None;
        for (i, &d) in deg.iter().enumerate() {
            let this = match (
                DirectionFormat::Signed.holds(d),
                DirectionFormat::ZeroTo360.holds(d),
            ) {
                (true, true) => continue,
                (true, false) => DirectionFormat::Signed,
                (false, true) => DirectionFormat::ZeroTo360,
                (false, false) => return Err(i),
            };
            match found {
                Some(f) if f != this => return Err(i),
                _ => found = Some(this),
            }
        }
        Ok(found)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unwrapping_takes_the_short_way_round_across_either_wrap() {
        assert_eq!(
            unwrap_degrees(&[358.0, 359.0, 1.0, 2.0]),
            [358.0, 359.0, 361.0, 362.0]
        );
        assert_eq!(
            unwrap_degrees(&[179.0, -179.0, -178.0]),
            [179.0, 181.0, 182.0]
        );
        assert_eq!(unwrap_degrees(&[-2.0, 3.0, -1.0]), [-2.0, 3.0, -1.0]);
        // The same wind in both formats unwraps to values a whole turn apart, sample for sample.
        let signed = [-3.0, -1.0, 2.0, 4.0, -2.0];
        let zero_360: Vec<f64> = signed.iter().map(|d: &f64| d.rem_euclid(360.0)).collect();
        for (a, b) in unwrap_degrees(&signed)
            .iter()
            .zip(unwrap_degrees(&zero_360))
        {
            assert!(((b - a) - 360.0).abs() < 1e-12, "{a} {b}");
        }
    }

    #[test]
    fn the_format_is_told_from_the_values() {
        assert_eq!(DirectionFormat::detect(&[10.0, 90.0]), Ok(None));
        assert_eq!(
            DirectionFormat::detect(&[10.0, -3.0]),
            Ok(Some(DirectionFormat::Signed))
        );
        assert_eq!(
            DirectionFormat::detect(&[10.0, 359.0]),
            Ok(Some(DirectionFormat::ZeroTo360))
        );
        assert_eq!(DirectionFormat::detect(&[-3.0, 10.0, 359.0]), Err(2));
        assert_eq!(DirectionFormat::detect(&[400.0]), Err(0));
    }

    /// What a logger writes after rounding: 360.000 in a 0–360 record, −180.000 in a signed one, each the same
    /// direction as the other end, and told as its format.
    #[test]
    fn the_closed_ends_of_either_format_are_accepted() {
        assert!(DirectionFormat::ZeroTo360.holds(360.0));
        assert!(DirectionFormat::Signed.holds(-180.0));
        assert!(!DirectionFormat::ZeroTo360.holds(-0.001));
        assert!(!DirectionFormat::Signed.holds(180.001));
        assert_eq!(
            DirectionFormat::check(&[359.0, 360.0, 0.0], Some(DirectionFormat::ZeroTo360)),
            Ok(Some(DirectionFormat::ZeroTo360))
        );
        assert_eq!(
            DirectionFormat::detect(&[10.0, 360.0]),
            Ok(Some(DirectionFormat::ZeroTo360))
        );
        assert_eq!(
            DirectionFormat::detect(&[-180.0, 170.0]),
            Ok(Some(DirectionFormat::Signed))
        );
        assert_eq!(
            unwrap_degrees(&[359.0, 360.0, 0.0, 1.0]),
            [359.0, 360.0, 360.0, 361.0]
        );
        assert_eq!(
            unwrap_degrees(&[179.0, -180.0, 180.0]),
            [179.0, 180.0, 180.0]
        );
    }
}
