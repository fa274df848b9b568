//! Fixed-length arrays of an input file read with their length checked: serde's `[T; N]` takes the first N elements
//! of a longer array and drops the rest without a word (`n_deck_m = [0, 0, 7]` read as `[0, 0]`).

use serde::de::{Deserialize, Deserializer, Error};

/// `#[serde(deserialize_with = "crate::io::exact")]`: exactly N numbers.
pub(crate) fn exact<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<[f64; N], D::Error> {
    to_array(Vec::<f64>::deserialize(d)?)
}

/// As [`exact`] for an optional key.
pub(crate) fn exact_option<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Option<[f64; N]>, D::Error> {
    Option::<Vec<f64>>::deserialize(d)?
        .map(to_array)
        .transpose()
}

fn to_array<E: Error, const N: usize>(v: Vec<f64>) -> Result<[f64; N], E> {
    let len = v.len();
    v.try_into()
        .map_err(|_| E::invalid_length(len, &format!("{N} numbers").as_str()))
}
