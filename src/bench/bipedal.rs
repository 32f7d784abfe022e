//! Throughput of the bare Box2D step, so `bench env` can show what the env adds on top
//! (lidar, observation, reward) in the same process.

use crate::env::bipedal::physics::Walker;
use crate::env::bipedal::terrain::{self, RngDraws};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::time::{Duration, Instant};

/// Episodes restart after this many steps, as the env's TimeLimit does.
const EPISODE: usize = crate::env::registry::BIPEDAL_WALKER.time_limit;

/// Runs `steps` raw `world.Step(0.02, 180, 60)` calls on normal BipedalWalker worlds with
/// uniform random motor commands, and returns the time spent in them.
///
/// Worlds are rebuilt (outside the timed part) at game over or every 1600 steps, so the
/// mix of walking and lying bodies resembles random-policy env steps.
pub fn raw_step_throughput(steps: usize, seed: u64) -> Duration {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut spent = Duration::ZERO;
    let mut done = 0;
    while done < steps {
        let scenario = match terrain::generate(&mut RngDraws(&mut rng), false) {
            Ok(s) => s,
            // The live RNG never fails a draw; this arm only satisfies the signature.
            Err(_) => break,
        };
        let mut w = Walker::new(&scenario);
        for _ in 0..EPISODE.min(steps - done) {
            for k in 0..4 {
                let a: f64 = rng.gen_range(-1.0..1.0);
                let speed = if k % 2 == 0 { 4.0 } else { 6.0 };
                w.set_motor(k, speed * a.signum(), 80.0 * a.abs());
            }
            let t = Instant::now();
            w.step();
            spent += t.elapsed();
            done += 1;
            if w.game_over() {
                break;
            }
        }
    }
    spent
}

/// Raw Box2D BipedalWalker steps per second over `steps` steps (see
/// [`raw_step_throughput`]).
pub fn bench_raw_box2d(steps: usize) -> f64 {
    let t = raw_step_throughput(steps, 0).as_secs_f64();
    if t > 0.0 {
        steps as f64 / t
    } else {
        f64::INFINITY
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn raw_box2d_bench_reports_a_rate() {
        let rate = super::bench_raw_box2d(200);
        assert!(rate.is_finite() && rate > 0.0, "{rate}");
    }
}
