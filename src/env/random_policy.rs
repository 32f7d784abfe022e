//! The uniform random policy's return: the 0 of the report's normalised scores.

use super::{make, Env, EnvError, ModelSource};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

/// The uniform random policy's returns on one env.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RandomScore {
    /// Gymnasium env id.
    pub env: String,
    /// Mean return over the episodes.
    pub mean: f64,
    /// Population standard deviation of the returns.
    pub std: f64,
    /// Return of every episode.
    pub returns: Vec<f64>,
}

/// Runs `episodes` episodes of uniformly random actions (each dimension uniform in its
/// bounds) on `env_id` with Gymnasium `kwargs` (null: defaults; `max_episode_steps` is
/// `gym.make`'s). Reproducible: the env is reset with
/// `seed` once and then continues its own stream (Gymnasium's convention), and the
/// actions come from a ChaCha8 RNG seeded with `seed`.
pub fn random_score(
    env_id: &str,
    kwargs: &serde_json::Value,
    episodes: usize,
    seed: u64,
    models: &ModelSource,
) -> Result<RandomScore, EnvError> {
    let mut env = make(env_id, kwargs, models)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // Grown as episodes end: never an allocation sized by a count from the command line.
    let mut returns = Vec::new();
    for i in 0..episodes {
        let (ret, _) = random_episode(env.as_mut(), (i == 0).then_some(seed), &mut rng)?;
        returns.push(ret);
    }
    let n = returns.len() as f64;
    let mean = returns.iter().sum::<f64>() / n;
    let std = (returns.iter().map(|r| (r - mean) * (r - mean)).sum::<f64>() / n).sqrt();
    Ok(RandomScore {
        env: env_id.to_string(),
        mean,
        std,
        returns,
    })
}

/// One episode of uniformly random actions (each dimension uniform in its bounds, drawn
/// from `rng`), the env reset with `seed` (None: its own stream); its return and length.
pub fn random_episode(
    env: &mut dyn Env,
    seed: Option<u64>,
    rng: &mut ChaCha8Rng,
) -> Result<(f64, usize), EnvError> {
    let spec = env.spec().clone();
    let mut action = vec![0.0; spec.action_dim()];
    env.reset(seed)?;
    let (mut ret, mut length) = (0.0, 0);
    loop {
        for (a, (l, h)) in action
            .iter_mut()
            .zip(spec.action_low.iter().zip(&spec.action_high))
        {
            *a = rng.gen_range(*l..=*h);
        }
        let o = env.step(&action)?;
        ret += o.reward;
        length += 1;
        if o.terminated || o.truncated {
            return Ok((ret, length));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pendulum_random_policy_is_reproducible_and_near_minus_1200() {
        let a = random_score(
            "Pendulum-v1",
            &serde_json::Value::Null,
            5,
            3,
            &ModelSource::Embedded,
        )
        .unwrap();
        let b = random_score(
            "Pendulum-v1",
            &serde_json::Value::Null,
            5,
            3,
            &ModelSource::Embedded,
        )
        .unwrap();
        assert_eq!(a, b);
        assert_eq!(a.returns.len(), 5);
        // Random torques on Pendulum: well known to score about -1200 (every return is
        // in Pendulum's possible range of [-16.27 * 200, 0]).
        assert!(a.mean < -700.0 && a.mean > -1700.0, "{a:?}");
        assert!(a.returns.iter().all(|r| (-3254.0..=0.0).contains(r)));
        assert_ne!(
            a,
            random_score(
                "Pendulum-v1",
                &serde_json::Value::Null,
                5,
                4,
                &ModelSource::Embedded
            )
            .unwrap()
        );
    }
}
