//! Standard errors that respect a record's autocorrelation: the circular block bootstrap (Politis & Romano 1992),
//! its block length chosen from the data (Politis & White 2004, with the correction of Patton, Politis & White
//! 2009). Samples at 48 Hz of a deck moving with a 10 s period are far from independent: the least-squares
//! formula's standard error, which takes them as independent, is too small by the square root of the
//! autocorrelation's reach.
//!
//! Each rotor state's samples are resampled on their own, as one circular series in time order, in blocks of that
//! state's length; every estimate is recomputed on each replicate, and its standard error is the replicates'
//! standard deviation. Seeded: the same record gives the same standard errors.

use rand::Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Replicates per bootstrap: the standard error's own relative error is about 1/√(2B), 3 % here.
pub const REPLICATES: usize = 500;
pub const SEED: u64 = 19;

/// The block length (samples) for the circular block bootstrap of the mean of `x`, by Politis & White (2004):
/// b = (2Ĝ²/D̂)^(1/3)·n^(1/3), Ĝ = Σ λ(k/M)·|k|·R̂(k), D̂ = (4/3)·(Σ λ(k/M)·R̂(k))², over |k| ≤ M, with the flat-top
/// window λ and M twice the smallest lag m̂ past which K_n autocorrelations in a row are insignificant
/// (|ρ̂| < 2·√(log₁₀n/n)). At most min(3√n, n/3), at least 1.
pub fn block_length(x: &[f64]) -> usize {
    let n = x.len();
    if n < 8 {
        return 1;
    }
    let nf = n as f64;
    let mean = x.iter().sum::<f64>() / nf;
    let d: Vec<f64> = x.iter().map(|v| v - mean).collect();
    let r = |k: usize| {
        d[..n - k]
            .iter()
            .zip(&d[k..])
            .map(|(a, b)| a * b)
            .sum::<f64>()
            / nf
    };
    let r0 = r(0);
    let b_max = (3.0 * nf.sqrt()).min(nf / 3.0).max(1.0);
    if !(r0 > 0.0) {
        return 1;
    }
    let k_n = 5usize.max(nf.log10().sqrt().ceil() as usize);
    let m_max = nf.sqrt().ceil() as usize + k_n;
    let bound = 2.0 * (nf.log10() / nf).sqrt();
    let rho: Vec<f64> = (0..=(m_max + k_n).min(n - 1)).map(|k| r(k) / r0).collect();
    let m_hat = (0..=m_max)
        .find(|&m| (1..=k_n).all(|k| rho.get(m + k).is_none_or(|p| p.abs() < bound)))
        .unwrap_or(m_max);
    let big_m = (2 * m_hat).min(n - 1);
    let lambda = |t: f64| {
        let t = t.abs();
        if t <= 0.5 {
            1.0
        } else if t <= 1.0 {
            2.0 * (1.0 - t)
        } else {
            0.0
        }
    };
    let (mut g, mut s) = (0.0, r0);
    for k in 1..=big_m {
        let w = if big_m == 0 {
            0.0
        } else {
            lambda(k as f64 / big_m as f64)
        };
        let rk = r(k);
        g += 2.0 * w * k as f64 * rk;
        s += 2.0 * w * rk;
    }
    let d_cb = 4.0 / 3.0 * s * s;
    if !(d_cb > 0.0) {
        return b_max.round() as usize;
    }
    let b = (2.0 * g * g / d_cb).cbrt() * nf.cbrt();
    b.clamp(1.0, b_max).round() as usize
}

/// One replicate of `idx` (a state's sample indices in time order): as many indices, in circular blocks of
/// `block` consecutive ones from random starts.
pub fn resample(idx: &[usize], block: usize, rng: &mut ChaCha8Rng) -> Vec<usize> {
    let n = idx.len();
    let mut out = Vec::with_capacity(n);
    if n == 0 {
        return out;
    }
    let block = block.clamp(1, n);
    while out.len() < n {
        let start = rng.random_range(0..n);
        out.extend((0..block).map(|k| idx[(start + k) % n]).take(n - out.len()));
    }
    out
}

/// `statistic` on [`REPLICATES`] replicates of the states' index sets `states` (each resampled in blocks of its
/// length in `blocks`).
pub fn replicates<T>(
    states: &[&[usize]],
    blocks: &[usize],
    statistic: impl Fn(&[Vec<usize>]) -> T,
) -> Vec<T> {
    let mut rng = ChaCha8Rng::seed_from_u64(SEED);
    (0..REPLICATES)
        .map(|_| {
            let drawn: Vec<Vec<usize>> = states
                .iter()
                .zip(blocks)
                .map(|(idx, &b)| resample(idx, b, &mut rng))
                .collect();
            statistic(&drawn)
        })
        .collect()
}

/// The standard deviation of the finite `values` (the replicates of one estimate); `None` when fewer than half of
/// them are finite (the estimate is not defined on most replicates).
pub fn standard_error(values: impl Iterator<Item = f64>) -> Option<f64> {
    let all: Vec<f64> = values.collect();
    let v: Vec<f64> = all.iter().copied().filter(|x| x.is_finite()).collect();
    if v.len() < 2 || 2 * v.len() < all.len() {
        return None;
    }
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    Some((v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use helistab_models::GaussianNoise;

    /// An AR(1) series x_k = φ·x_{k−1} + e_k, e ~ N(0, 1).
    fn ar1(n: usize, phi: f64, seed: u64) -> Vec<f64> {
        let mut noise = GaussianNoise::new(seed, 0);
        let mut x = 0.0;
        (0..n)
            .map(|_| {
                x = phi * x + noise.normal();
                x
            })
            .collect()
    }

    /// The standard error of the mean of an AR(1) series is √(1/(n(1−φ)²)) for large n (the long-run variance
    /// σ²/(1−φ)²): the bootstrap must find it within 15 % for φ = 0 and φ = 0.9, where the independent-sample
    /// formula is too small by √((1+φ)/(1−φ)) = 4.4 for φ = 0.9. Measured −2 % and −7 % (block 1 and 91): the
    /// standard error's own scatter over 500 replicates is 3 %, and a block bootstrap under-reads a strongly
    /// correlated mean by a few per cent (the blocks' joins lose correlation).
    #[test]
    fn the_block_bootstrap_finds_the_standard_error_of_a_correlated_mean() {
        let n = 8000;
        for phi in [0.0, 0.9] {
            let x = ar1(n, phi, 3);
            let idx: Vec<usize> = (0..n).collect();
            let b = block_length(&x);
            let reps = replicates(&[&idx], &[b], |d| {
                d[0].iter().map(|&i| x[i]).sum::<f64>() / n as f64
            });
            let se = standard_error(reps.into_iter()).unwrap();
            let truth = 1.0 / ((n as f64).sqrt() * (1.0 - phi));
            assert!(
                (se / truth - 1.0).abs() < 0.15,
                "φ = {phi}: block {b}, SE {se:.5} against {truth:.5}"
            );
            if phi == 0.0 {
                assert!(b <= 3, "white noise needs no blocks: {b}");
            }
        }
    }

    /// A replicate has as many indices as the state, each of them one of the state's, in runs of consecutive ones.
    #[test]
    fn a_replicate_draws_circular_blocks_of_the_states_indices() {
        let idx: Vec<usize> = (100..137).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let r = resample(&idx, 10, &mut rng);
        assert_eq!(r.len(), idx.len());
        assert!(r.iter().all(|i| idx.contains(i)));
        let steps = r
            .windows(2)
            .filter(|w| w[1] == w[0] + 1 || (w[0] == 136 && w[1] == 100));
        assert!(steps.count() >= 30);
    }
}
