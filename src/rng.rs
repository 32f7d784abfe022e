//! The one RNG of the project (ChaCha8) and its exact state, so a checkpoint can put a
//! stream back where it was: seed, stream and word position determine every later draw.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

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
    pub fn restore(&self) -> Result<ChaCha8Rng, String> {
        let hex = self.seed.as_bytes();
        if hex.len() != 64 {
            return Err(format!(
                "rng seed: expected 64 hex digits, found {}",
                hex.len()
            ));
        }
        let mut seed = [0u8; 32];
        for (i, b) in seed.iter_mut().enumerate() {
            let pair = std::str::from_utf8(&hex[2 * i..2 * i + 2]).map_err(|e| e.to_string())?;
            *b = u8::from_str_radix(pair, 16).map_err(|e| format!("rng seed: {e}"))?;
        }
        let pos: u128 = self
            .word_pos
            .parse()
            .map_err(|e| format!("rng word_pos {:?}: {e}", self.word_pos))?;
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

    #[test]
    fn a_bad_state_is_an_error() {
        let mut s = RngState::of(&ChaCha8Rng::seed_from_u64(1));
        s.seed.pop();
        assert!(s.restore().is_err());
    }
}
