//! A seeded, deterministic pseudo-random generator (xoshiro256**, seeded through SplitMix64)
//! with uniform and standard normal samples, whose whole state can be read and restored.

use crate::error::TrackingError;

/// Number of 64-bit words in the generator's state ([`Rng::state`]).
pub const RNG_STATE_WORDS: usize = 4;

/// The xoshiro256** generator of Blackman and Vigna (2018): 256 bits of state, period
/// 2^256 - 1. Its whole state is [`Rng::state`]; [`Rng::from_state`] resumes the stream exactly.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rng {
    s: [u64; RNG_STATE_WORDS],
}

/// One step of SplitMix64 (Steele, Lea and Flood 2014): advances `x` and returns its output.
fn splitmix64(x: &mut u64) -> u64 {
    *x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *x;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Rng {
    /// The generator whose state is four successive SplitMix64 outputs from `seed`. Any seed,
    /// zero included, gives a valid state: SplitMix64's output is a bijection of its counter,
    /// so at most one of four distinct counters maps to zero.
    pub fn seed_from_u64(seed: u64) -> Rng {
        let mut x = seed;
        let s = [
            splitmix64(&mut x),
            splitmix64(&mut x),
            splitmix64(&mut x),
            splitmix64(&mut x),
        ];
        Rng { s }
    }

    /// The generator resumed from a state read by [`Rng::state`]; the all-zero state (the one
    /// state xoshiro256** cannot leave) is refused.
    pub fn from_state(state: [u64; RNG_STATE_WORDS]) -> Result<Rng, TrackingError> {
        if state == [0; RNG_STATE_WORDS] {
            return Err(TrackingError::Invalid {
                name: "rng state",
                problem: "the all-zero state is not a state of xoshiro256**".into(),
            });
        }
        Ok(Rng { s: state })
    }

    /// The generator's whole state: restoring it with [`Rng::from_state`] continues the same
    /// stream.
    pub fn state(&self) -> [u64; RNG_STATE_WORDS] {
        self.s
    }

    /// The next 64 uniformly distributed bits.
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// A uniform sample in [0, 1): the top 53 bits of [`Rng::next_u64`] times 2^-53
    /// (dimensionless).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A standard normal sample N(0, 1) by the Box-Muller transform
    /// sqrt(-2 ln u1) cos(2 pi u2), u1 in (0, 1] and u2 in [0, 1): two uniforms per sample, the
    /// sine branch unused, so the state is the generator's alone (dimensionless).
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xoshiro_reference_output() {
        // The reference implementation (xoshiro256starstar.c) from state {1, 2, 3, 4}:
        // result = rotl(2 * 5, 7) * 9 = (10 << 7) * 9 = 1280 * 9 = 11520.
        let mut rng = Rng::from_state([1, 2, 3, 4]).unwrap();
        assert_eq!(rng.next_u64(), 11520);
        // Second output: after the first step s = [7, 0, 262146, 211106232532992]
        // (s2 = 3 ^ 1 ^ (2 << 17) = 2 ^ 262144, s3 = rotl(4 ^ 2, 45) = 6 << 45;
        // s1 = 2 ^ 2 = 0, s0 = 1 ^ 6 = 7), so the result is rotl(0 * 5, 7) * 9 = 0.
        assert_eq!(rng.state(), [7, 0, 262146, 6 << 45]);
        assert_eq!(rng.next_u64(), 0);
    }

    #[test]
    fn splitmix_reference_output() {
        // SplitMix64 from 0: the first output is 0xE220A8397B1DCDAF (Vigna's splitmix64.c).
        let mut x = 0u64;
        assert_eq!(splitmix64(&mut x), 0xE220_A839_7B1D_CDAF);
    }

    #[test]
    fn same_seed_same_stream_and_state_round_trip() {
        let mut a = Rng::seed_from_u64(42);
        let mut b = Rng::seed_from_u64(42);
        for _ in 0..10 {
            assert_eq!(a.next_u64(), b.next_u64());
        }
        let saved = a.state();
        let ahead: Vec<f64> = (0..5).map(|_| a.normal()).collect();
        let mut resumed = Rng::from_state(saved).unwrap();
        let again: Vec<f64> = (0..5).map(|_| resumed.normal()).collect();
        assert_eq!(ahead, again);
        assert_ne!(Rng::seed_from_u64(1).state(), Rng::seed_from_u64(2).state());
        assert!(Rng::from_state([0; 4]).is_err());
    }

    #[test]
    fn uniform_stays_in_the_unit_interval() {
        let mut rng = Rng::seed_from_u64(7);
        let n = 100_000;
        let mut sum = 0.0;
        for _ in 0..n {
            let u = rng.uniform();
            assert!((0.0..1.0).contains(&u));
            sum += u;
        }
        // Mean 1/2, standard deviation of the mean sqrt(1/12 / n) = 9.13e-4; 5 sigma = 4.6e-3.
        let mean = sum / n as f64;
        assert!(
            (mean - 0.5).abs() < 5.0 * (1.0 / 12.0 / n as f64).sqrt(),
            "{mean}"
        );
    }

    #[test]
    fn normal_mean_and_variance() {
        let mut rng = Rng::seed_from_u64(2024);
        let n = 100_000;
        let xs: Vec<f64> = (0..n).map(|_| rng.normal()).collect();
        let nf = n as f64;
        let mean = xs.iter().sum::<f64>() / nf;
        let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (nf - 1.0);
        // The sample mean of N(0, 1) has standard deviation 1/sqrt(n) = 3.16e-3: bound 5 sigma
        // = 1.58e-2. The sample variance has standard deviation sqrt(2 / (n - 1)) = 4.47e-3
        // (the fourth moment of N(0, 1) is 3): bound 5 sigma = 2.24e-2.
        assert!(mean.abs() < 5.0 / nf.sqrt(), "mean {mean}");
        assert!(
            (var - 1.0).abs() < 5.0 * (2.0 / (nf - 1.0)).sqrt(),
            "variance {var}"
        );
        // The fraction within one standard deviation is 0.682689; its standard deviation is
        // sqrt(0.6827 * 0.3173 / n) = 1.47e-3, bound 5 sigma = 7.4e-3.
        let inside = xs.iter().filter(|x| x.abs() < 1.0).count() as f64 / nf;
        assert!(
            (inside - 0.682_689).abs() < 7.4e-3,
            "within 1 sigma {inside}"
        );
    }
}
