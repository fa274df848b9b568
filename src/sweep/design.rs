//! The points of a design: each point's parameter values, from the sweep file and the point's index alone, so a
//! point is the same whichever shard, thread or resumed run computes it.
//!
//! A grid enumerates every combination, the first parameter slowest. A sampled design draws u ∈ (0, 1) per
//! parameter from the point's own random stream and maps it through the parameter's inverse CDF (or picks among its
//! listed values); a Latin hypercube takes u inside the point's stratum of that parameter, the strata assigned by
//! one shuffled permutation per parameter (McKay, Beckman & Conover 1979).

use super::file::{DesignKind, Distribution, Sweep, Values};
use rand::distr::{Distribution as _, Open01};
use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use statrs::distribution::{ContinuousCDF, Normal};

/// The random streams a point draws from, each seeded by (sweep seed, point index, stream).
#[derive(Debug, Clone, Copy)]
pub enum Stream {
    /// The sampled parameters' values.
    Parameters = 0,
    /// The scenario's own random processes (turbulence, sea-state phases, lift fluctuation): one per seed key.
    ScenarioSeed = 1,
}

/// SplitMix64's finaliser: a well-mixed 64-bit value from any input (Steele, Lea & Flood 2014).
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The seed of stream `stream` (its `k`-th member) of point `index` in a sweep seeded `seed`.
pub fn seed_of(seed: u64, index: usize, stream: Stream, k: usize) -> u64 {
    mix(mix(mix(seed) ^ index as u64) ^ ((stream as u64) << 32 | k as u64))
}

/// The design's shared state: the Latin hypercube's strata permutations (empty for the other designs).
pub struct Design {
    strata: Vec<Vec<u32>>,
}

impl Design {
    pub fn new(sweep: &Sweep) -> Design {
        let strata = if sweep.design == DesignKind::LatinHypercube {
            (0..sweep.parameters.len())
                .map(|j| {
                    let mut perm: Vec<u32> = (0..sweep.n as u32).collect();
                    let mut rng = ChaCha8Rng::seed_from_u64(mix(sweep.seed ^ mix(j as u64 + 1)));
                    perm.shuffle(&mut rng);
                    perm
                })
                .collect()
        } else {
            Vec::new()
        };
        Design { strata }
    }

    /// The values of point `index`: every swept key (a parameter's, then those varied with it) and its value, in
    /// the file's order.
    pub fn values(&self, sweep: &Sweep, index: usize) -> Vec<(String, toml::Value)> {
        self.choices(sweep, index)
            .into_iter()
            .zip(&sweep.parameters)
            .flat_map(|(choice, p)| {
                let main = match (&p.values, choice) {
                    (Values::List(v), Choice::Listed(k)) => v[k].clone(),
                    (_, Choice::Drawn(x)) => toml::Value::Float(x),
                    (Values::Distribution(_), Choice::Listed(_)) => {
                        unreachable!("a distribution is drawn")
                    }
                };
                let with = p.with.iter().map(move |(key, v)| match choice {
                    Choice::Listed(k) => (key.clone(), v[k].clone()),
                    Choice::Drawn(_) => {
                        unreachable!("values varied with a parameter go with a list")
                    }
                });
                std::iter::once((p.key.clone(), main)).chain(with)
            })
            .collect()
    }

    /// Each parameter's choice at point `index`.
    fn choices(&self, sweep: &Sweep, index: usize) -> Vec<Choice> {
        match sweep.design {
            DesignKind::Grid => {
                let mut rest = index;
                let mut out: Vec<Choice> = sweep
                    .parameters
                    .iter()
                    .rev()
                    .map(|p| match &p.values {
                        Values::List(v) => {
                            let k = rest % v.len();
                            rest /= v.len();
                            Choice::Listed(k)
                        }
                        Values::Distribution(_) => unreachable!("a grid lists its values"),
                    })
                    .collect();
                out.reverse();
                out
            }
            DesignKind::LatinHypercube | DesignKind::MonteCarlo => {
                let mut rng =
                    ChaCha8Rng::seed_from_u64(seed_of(sweep.seed, index, Stream::Parameters, 0));
                sweep
                    .parameters
                    .iter()
                    .enumerate()
                    .map(|(j, p)| {
                        let jitter: f64 = Open01.sample(&mut rng);
                        let u = match self.strata.get(j) {
                            Some(perm) => (perm[index] as f64 + jitter) / sweep.n as f64,
                            None => jitter,
                        };
                        value_at(&p.values, u)
                    })
                    .collect()
            }
        }
    }
}

/// A parameter's value at a point: the k-th of its list, or drawn from its distribution.
#[derive(Debug, Clone, Copy)]
enum Choice {
    Listed(usize),
    Drawn(f64),
}

/// The choice at probability `u` ∈ (0, 1): the inverse CDF of a distribution, or one of n listed values with
/// probability 1/n each.
fn value_at(values: &Values, u: f64) -> Choice {
    match values {
        Values::List(v) => Choice::Listed(((u * v.len() as f64) as usize).min(v.len() - 1)),
        Values::Distribution(d) => Choice::Drawn(quantile(d, u)),
    }
}

fn quantile(d: &Distribution, u: f64) -> f64 {
    let z = || Normal::standard().inverse_cdf(u);
    match *d {
        Distribution::Uniform { low, high } => low + u * (high - low),
        Distribution::Normal { mean, std } => mean + std * z(),
        Distribution::Lognormal { median, sigma } => median * (sigma * z()).exp(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_match_the_distributions_definitions() {
        let n = Distribution::Normal {
            mean: 2.0,
            std: 0.5,
        };
        // Φ(1.959964) = 0.975 and the median is the mean.
        assert!((quantile(&n, 0.975) - (2.0 + 0.5 * 1.959_964)).abs() < 1e-5);
        assert!((quantile(&n, 0.5) - 2.0).abs() < 1e-12);
        let l = Distribution::Lognormal {
            median: 3.0,
            sigma: 0.2,
        };
        assert!((quantile(&l, 0.5) - 3.0).abs() < 1e-12);
        assert!((quantile(&l, 0.975) - 3.0 * (0.2f64 * 1.959_964).exp()).abs() < 1e-5);
        let u = Distribution::Uniform {
            low: -1.0,
            high: 3.0,
        };
        assert_eq!(quantile(&u, 0.25), 0.0);
    }

    #[test]
    fn seeds_differ_by_point_and_stream() {
        let a = seed_of(1, 0, Stream::Parameters, 0);
        assert_ne!(a, seed_of(1, 1, Stream::Parameters, 0));
        assert_ne!(a, seed_of(2, 0, Stream::Parameters, 0));
        assert_ne!(a, seed_of(1, 0, Stream::ScenarioSeed, 0));
        assert_ne!(
            seed_of(1, 0, Stream::ScenarioSeed, 0),
            seed_of(1, 0, Stream::ScenarioSeed, 1)
        );
    }
}
