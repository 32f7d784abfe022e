//! The one RNG of the project (ChaCha8), a job's streams derived from its seed
//! ([`JobStreams`]), and a stream's exact state, so a checkpoint can put a stream back
//! where it was: seed, stream and word position determine every later draw.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Every random stream of a job, derived from its seed in one place (the runner and
/// `play` both ask here).
///
/// Layout 1, that of every result made before layouts existed, shares words between
/// consumers: the agent's initialisation and the run loop are one stream (seed, stream 0),
/// and the training env's first reset reseeds it with the same seed and stream, so its
/// reset noise repeats the first words the initialisation drew. It stays as it is, since
/// results made with it must replay bit for bit. Layout 2 gives each consumer a stream of
/// its own under the job's seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct JobStreams {
    seed: u64,
    layout: u32,
}

/// The stream number of each consumer under layout 2 (stream 1, the test loop's, is the
/// same in both layouts).
mod v2 {
    pub const AGENT_INIT: u64 = 0;
    pub const TEST_LOOP: u64 = 1;
    pub const TRAIN_LOOP: u64 = 2;
    pub const TRAIN_ENV: u64 = 3;
    pub const TEST_ENV: u64 = 4;
}

/// Offset between a job's seed and the seed of its test env under layout 1, so that test
/// episodes start from states the training never saw.
pub const TEST_SEED_OFFSET: u64 = 1_000_000;

impl JobStreams {
    /// The layouts this binary knows.
    pub const LAYOUTS: [u32; 2] = [1, 2];

    /// The streams of the job with `seed`, in stream layout `layout` (1 or 2; anything
    /// else is refused when the sweep is read, and treated as 2 here).
    pub fn of(seed: u64, layout: u32) -> JobStreams {
        JobStreams { seed, layout }
    }

    fn stream(&self, n: u64) -> ChaCha8Rng {
        let mut r = ChaCha8Rng::seed_from_u64(self.seed);
        r.set_stream(n);
        r
    }

    /// What the agent's constructor draws its initial weights from.
    pub fn agent_init(&self) -> ChaCha8Rng {
        self.stream(v2::AGENT_INIT)
    }

    /// The training loop's stream (exploration, minibatches, target noise), given the
    /// initialisation's stream once the agent is built: layout 1 continues that stream.
    pub fn train_loop(&self, after_init: ChaCha8Rng) -> ChaCha8Rng {
        match self.layout {
            1 => after_init,
            _ => self.stream(v2::TRAIN_LOOP),
        }
    }

    /// The training env's reset noise from its first reset on (layout 1: what a reset
    /// with the job's seed makes, Gymnasium's `reset(seed=seed)`).
    pub fn train_env(&self) -> ChaCha8Rng {
        match self.layout {
            1 => ChaCha8Rng::seed_from_u64(self.seed),
            _ => self.stream(v2::TRAIN_ENV),
        }
    }

    /// The greedy test loop's stream.
    pub fn test_loop(&self) -> ChaCha8Rng {
        self.stream(v2::TEST_LOOP)
    }

    /// The test env's reset noise from its first reset on (layout 1: a reset with the
    /// job's seed plus [`TEST_SEED_OFFSET`]).
    pub fn test_env(&self) -> ChaCha8Rng {
        match self.layout {
            1 => ChaCha8Rng::seed_from_u64(self.seed.wrapping_add(TEST_SEED_OFFSET)),
            _ => self.stream(v2::TEST_ENV),
        }
    }
}

/// A ChaCha8 stream's position, as text (u128 does not fit JSON numbers).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RngState {
    /// The 32-byte key, hex.
    pub seed: String,
    /// The stream number.
    pub stream: u64,
    /// The next 32-bit word's index in the stream, decimal.
    pub word_pos: String,
}

/// A recorded RNG state that cannot be restored.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RngStateError {
    /// The seed is not 64 characters long.
    #[error("rng seed: expected 64 hex digits, found {0}")]
    SeedLength(usize),
    /// A multi-byte character splits a hex pair.
    #[error("{0}")]
    SeedText(std::str::Utf8Error),
    /// A pair of the seed is not hex.
    #[error("rng seed: {0}")]
    SeedHex(std::num::ParseIntError),
    /// The word position is not a decimal number.
    #[error("rng word_pos {text:?}: {error}")]
    WordPos {
        /// The recorded text.
        text: String,
        /// Why it does not parse.
        error: std::num::ParseIntError,
    },
}

/// Its message: what the checkpoint reader, which words its errors as text, takes.
impl From<RngStateError> for String {
    fn from(e: RngStateError) -> String {
        e.to_string()
    }
}

impl RngState {
    /// The state of `rng` now.
    pub fn of(rng: &ChaCha8Rng) -> RngState {
        RngState {
            seed: rng.get_seed().iter().map(|b| format!("{b:02x}")).collect(),
            stream: rng.get_stream(),
            word_pos: rng.get_word_pos().to_string(),
        }
    }

    /// An RNG that continues exactly where the recorded one was.
    pub fn restore(&self) -> Result<ChaCha8Rng, RngStateError> {
        let hex = self.seed.as_bytes();
        if hex.len() != 64 {
            return Err(RngStateError::SeedLength(hex.len()));
        }
        let mut seed = [0u8; 32];
        for (i, b) in seed.iter_mut().enumerate() {
            let pair =
                std::str::from_utf8(&hex[2 * i..2 * i + 2]).map_err(RngStateError::SeedText)?;
            *b = u8::from_str_radix(pair, 16).map_err(RngStateError::SeedHex)?;
        }
        let pos: u128 = self
            .word_pos
            .parse()
            .map_err(|error| RngStateError::WordPos {
                text: self.word_pos.clone(),
                error,
            })?;
        let mut rng = ChaCha8Rng::from_seed(seed);
        rng.set_stream(self.stream);
        rng.set_word_pos(pos);
        Ok(rng)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn a_restored_stream_continues_bit_for_bit() {
        let mut a = ChaCha8Rng::seed_from_u64(42);
        a.set_stream(3);
        // An odd number of u32 draws leaves the position inside a 64-bit word.
        for _ in 0..1001 {
            let _: u32 = a.gen();
        }
        let mut b = RngState::of(&a).restore().unwrap();
        let x: Vec<u64> = (0..100).map(|_| a.gen()).collect();
        let y: Vec<u64> = (0..100).map(|_| b.gen()).collect();
        assert_eq!(x, y);
        assert_eq!(RngState::of(&a), RngState::of(&b));
    }

    fn words(mut r: ChaCha8Rng) -> Vec<u32> {
        (0..64).map(|_| r.gen()).collect()
    }

    #[test]
    fn layout_1_is_the_derivation_every_committed_result_was_made_with() {
        let s = JobStreams::of(7, 1);
        let mut init = ChaCha8Rng::seed_from_u64(7);
        let _: u64 = init.gen();
        let mut after = s.agent_init();
        let _: u64 = after.gen();
        assert_eq!(words(s.train_loop(after)), words(init));
        assert_eq!(words(s.train_env()), words(ChaCha8Rng::seed_from_u64(7)));
        let mut test = ChaCha8Rng::seed_from_u64(7);
        test.set_stream(1);
        assert_eq!(words(s.test_loop()), words(test));
        assert_eq!(
            words(s.test_env()),
            words(ChaCha8Rng::seed_from_u64(7 + TEST_SEED_OFFSET))
        );
        // The overlap layout 2 removes: the env's reset noise repeats the init's words.
        assert_eq!(words(s.train_env()), words(s.agent_init()));
    }

    #[test]
    fn layout_2_gives_every_consumer_its_own_words() {
        let s = JobStreams::of(7, 2);
        let all = [
            words(s.agent_init()),
            words(s.train_loop(s.agent_init())),
            words(s.train_env()),
            words(s.test_loop()),
            words(s.test_env()),
        ];
        for i in 0..all.len() {
            for j in 0..i {
                assert_ne!(all[i], all[j], "streams {i} and {j} share words");
            }
        }
        assert_eq!(
            words(JobStreams::of(7, 2).train_env()),
            all[2],
            "derived, not drawn"
        );
        assert_ne!(words(JobStreams::of(8, 2).train_env()), all[2]);
    }

    #[test]
    fn a_bad_state_is_an_error() {
        let mut s = RngState::of(&ChaCha8Rng::seed_from_u64(1));
        s.seed.pop();
        assert_eq!(s.restore().unwrap_err(), RngStateError::SeedLength(63));
        let e = String::from(s.restore().unwrap_err());
        assert_eq!(e, "rng seed: expected 64 hex digits, found 63");
        let good = RngState::of(&ChaCha8Rng::seed_from_u64(1));
        let hex = RngState {
            seed: format!("zz{}", &good.seed[2..]),
            ..good.clone()
        };
        assert!(matches!(hex.restore(), Err(RngStateError::SeedHex(_))));
        let pos = RngState {
            word_pos: "x".into(),
            ..good
        };
        let e = pos.restore().unwrap_err().to_string();
        assert!(e.starts_with("rng word_pos \"x\": "), "{e}");
    }
}
