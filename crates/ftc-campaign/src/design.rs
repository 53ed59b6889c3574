//! Where each run id lies in the factor space.
//!
//! Factors with a `values` list are always crossed as a full grid (the outer index); factors
//! with a `range` are placed by the design (the inner index). Run id = outer · inner_count +
//! inner, the last listed factor varying fastest. Every point is a pure function of (spec,
//! id): the same id gives the same values for any thread count or shard split, and all
//! outer levels see the same inner points (common random numbers, so controllers compare on
//! the same faults).

use crate::spec::{DesignSpec, SpecError};
use rand_chacha::ChaCha8Rng;
use rand_core::{Rng, SeedableRng};

/// Largest Sobol index the sequence supports (`sobol_burley`: 2¹⁶ points).
pub const SOBOL_MAX_RUNS: u64 = 1 << 16;
/// Dimensions the Sobol sequence supports.
pub const SOBOL_MAX_DIMS: usize = sobol_burley::NUM_DIMENSIONS as usize;

/// A uniform f64 in [0, 1) from 53 random bits.
fn unit(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// SplitMix64's finaliser: decorrelates nearby (seed, index) pairs.
pub fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of inner point `inner` of a campaign seeded with `seed`.
pub fn run_seed(seed: u64, inner: u64) -> u64 {
    mix(seed ^ mix(inner))
}

/// Placement of the inner (range) factors.
#[derive(Debug, Clone)]
pub enum Inner {
    /// Grid design: every factor is an outer grid axis; one inner point.
    None,
    MonteCarlo {
        runs: u64,
    },
    /// One permutation of the strata per dimension, fixed by the campaign seed.
    LatinHypercube {
        runs: u64,
        strata: Vec<Vec<u32>>,
    },
    Sobol {
        runs: u64,
    },
}

impl Inner {
    pub fn new(design: &DesignSpec, dims: usize, seed: u64) -> Result<Inner, SpecError> {
        let runs_ok = |runs: u64, max: u64| {
            if runs == 0 || runs > max {
                Err(SpecError::new(
                    "design.runs",
                    format!("{runs} runs for {}: allowed 1..={max}", design.name()),
                ))
            } else {
                Ok(runs)
            }
        };
        if !matches!(design, DesignSpec::Grid) && dims == 0 {
            return Err(SpecError::new(
                "factors",
                format!("design {} needs at least one factor with a `range`", design.name()),
            ));
        }
        Ok(match *design {
            DesignSpec::Grid => Inner::None,
            DesignSpec::MonteCarlo { runs } => Inner::MonteCarlo { runs: runs_ok(runs, 1 << 40)? },
            DesignSpec::LatinHypercube { runs } => {
                let runs = runs_ok(runs, u32::MAX as u64)?;
                let strata = (0..dims)
                    .map(|d| {
                        let mut rng = ChaCha8Rng::seed_from_u64(mix(seed ^ mix(d as u64 + 1)));
                        let mut p: Vec<u32> = (0..runs as u32).collect();
                        // Fisher–Yates with an unbiased bounded draw (rejection).
                        for i in (1..p.len()).rev() {
                            let bound = i as u64 + 1;
                            let zone = u64::MAX - u64::MAX % bound;
                            let j = loop {
                                let r = rng.next_u64();
                                if r < zone {
                                    break (r % bound) as usize;
                                }
                            };
                            p.swap(i, j);
                        }
                        p
                    })
                    .collect();
                Inner::LatinHypercube { runs, strata }
            }
            DesignSpec::Sobol { runs } => {
                if dims > SOBOL_MAX_DIMS {
                    return Err(SpecError::new(
                        "factors",
                        format!("{dims} range factors: Sobol allows at most {SOBOL_MAX_DIMS}"),
                    ));
                }
                Inner::Sobol { runs: runs_ok(runs, SOBOL_MAX_RUNS)? }
            }
        })
    }

    pub fn count(&self) -> u64 {
        match self {
            Inner::None => 1,
            Inner::MonteCarlo { runs }
            | Inner::LatinHypercube { runs, .. }
            | Inner::Sobol { runs } => *runs,
        }
    }

    /// The unit-cube point of inner index `i` (one coordinate per range factor).
    pub fn point(&self, i: u64, dims: usize, seed: u64) -> Vec<f64> {
        match self {
            Inner::None => Vec::new(),
            Inner::MonteCarlo { .. } => {
                let mut rng = ChaCha8Rng::seed_from_u64(run_seed(seed, i));
                (0..dims).map(|_| unit(&mut rng)).collect()
            }
            Inner::LatinHypercube { runs, strata } => {
                let mut rng = ChaCha8Rng::seed_from_u64(run_seed(seed, i));
                (0..dims)
                    .map(|d| (strata[d][i as usize] as f64 + unit(&mut rng)) / *runs as f64)
                    .collect()
            }
            Inner::Sobol { .. } => (0..dims)
                .map(|d| sobol_burley::sample(i as u32, d as u32, seed as u32) as f64)
                .collect(),
        }
    }
}

/// `levels` evenly spaced points over [lo, hi], both ends exact.
pub fn linspace(lo: f64, hi: f64, levels: u64, j: u64) -> f64 {
    if j + 1 >= levels {
        hi
    } else {
        lo + (hi - lo) * j as f64 / (levels - 1) as f64
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn latin_hypercube_puts_one_point_in_each_stratum() {
        let runs = 50;
        let d = Inner::new(&DesignSpec::LatinHypercube { runs }, 3, 7).unwrap();
        for dim in 0..3 {
            let mut hit = vec![0; runs as usize];
            for i in 0..runs {
                let x = d.point(i, 3, 7)[dim];
                assert!((0.0..1.0).contains(&x));
                hit[(x * runs as f64) as usize] += 1;
            }
            assert!(hit.iter().all(|h| *h == 1), "dim {dim}: {hit:?}");
        }
    }

    #[test]
    fn sobol_first_points_stratify_the_unit_square() {
        // A (0, 2)-sequence in base 2: any 4 consecutive aligned points hit each quarter of
        // the square's 2x2 grid once.
        let d = Inner::new(&DesignSpec::Sobol { runs: 16 }, 2, 3).unwrap();
        let mut hit = [0; 4];
        for i in 0..4 {
            let p = d.point(i, 2, 3);
            hit[(p[0] * 2.0) as usize * 2 + (p[1] * 2.0) as usize] += 1;
        }
        assert_eq!(hit, [1, 1, 1, 1]);
    }

    #[test]
    fn monte_carlo_points_depend_only_on_index_and_seed() {
        let d = Inner::new(&DesignSpec::MonteCarlo { runs: 10 }, 2, 1).unwrap();
        assert_eq!(d.point(5, 2, 1), d.point(5, 2, 1));
        assert_ne!(d.point(5, 2, 1), d.point(6, 2, 1));
        assert_ne!(d.point(5, 2, 1), d.point(5, 2, 2));
    }

    #[test]
    fn linspace_hits_both_ends() {
        assert_eq!(linspace(0.1, 0.7, 4, 0), 0.1);
        assert_eq!(linspace(0.1, 0.7, 4, 3), 0.7);
        assert!((linspace(0.0, 0.6, 4, 1) - 0.2).abs() < 1e-15);
    }

    #[test]
    fn refuses_zero_runs_and_sobol_overflow() {
        assert!(Inner::new(&DesignSpec::MonteCarlo { runs: 0 }, 1, 0).is_err());
        let e = Inner::new(&DesignSpec::Sobol { runs: SOBOL_MAX_RUNS + 1 }, 1, 0).unwrap_err();
        assert!(e.to_string().contains("65536"), "{e}");
    }
}
