//! What a machine must offer a sweep before it runs: each env made once from the models
//! (a model that does not load, or kwargs it refuses), and each job's replay buffer and
//! networks within the machine's memory, alone and `--jobs` at a time. One cache of env
//! dimensions ([`EnvDims`]) serves both checks: one env is made per distinct (id, kwargs).

use super::expand::Sweep;
use super::locate::{serde_field, Source};
use super::schema::{ConfigError, JobConfig};
use crate::agent::{memory, AgentConfig};
use crate::env::{self, EnvError, ModelSource};
use std::path::Path;

/// The observation and action dimensions of each env made so far, by (id, kwargs).
#[derive(Debug, Clone, Default)]
pub struct EnvDims {
    made: Vec<(String, serde_json::Value, Dims)>,
}

/// An env's observation and action dimensions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dims {
    /// Observation length.
    pub obs: usize,
    /// Action dimensions.
    pub action: usize,
}

impl EnvDims {
    /// The dimensions of `env` with `kwargs`, making the env only the first time.
    pub fn of(
        &mut self,
        env: &str,
        kwargs: &serde_json::Value,
        models: &ModelSource,
    ) -> Result<Dims, EnvError> {
        if let Some((_, _, d)) = self.made.iter().find(|(e, k, _)| e == env && k == kwargs) {
            return Ok(*d);
        }
        let e = env::make(env, kwargs, models)?;
        let d = Dims {
            obs: e.spec().obs_dim,
            action: e.spec().action_dim(),
        };
        self.made.push((env.to_string(), kwargs.clone(), d));
        Ok(d)
    }

    /// How many envs were made.
    pub fn made(&self) -> usize {
        self.made.len()
    }
}

/// A job larger than this machine's memory: the key that makes it big, and the message.
struct TooBig {
    key: &'static str,
    message: String,
}

/// Whether one job of `agent` fits this machine's memory.
fn fits_in_memory(agent: &AgentConfig, dims: Dims, env: &str, algo: &str) -> Result<(), TooBig> {
    let Some(have) = memory::machine_memory() else {
        return Ok(());
    };
    let m = memory::job_memory(agent, dims.obs, dims.action);
    if m.bytes() <= have {
        return Ok(());
    }
    let key = if m.buffer_bytes >= m.nets_bytes {
        "buffer_size"
    } else {
        agent.kind().width_key()
    };
    Err(TooBig {
        key,
        message: format!(
            "algorithms.{algo}.{key}: a job on {env} needs about {} (replay buffer {}, networks and batches {}), this machine has {}",
            memory::human_bytes(m.bytes()),
            memory::human_bytes(m.buffer_bytes),
            memory::human_bytes(m.nets_bytes),
            memory::human_bytes(have)
        ),
    })
}

/// Jobs that do not fit this machine `--jobs` at a time.
#[derive(Debug, thiserror::Error)]
pub enum MemoryError {
    /// An env could not be made to learn its dimensions.
    #[error(transparent)]
    Env(#[from] EnvError),
    /// The largest jobs that would run at once need more than the machine has.
    #[error("--jobs {in_flight}: the {count} largest jobs ({keys}) need about {need} together, this machine has {have}; run fewer at a time (--jobs) or with smaller buffer_size")]
    TooMany {
        /// `--jobs`.
        in_flight: usize,
        /// How many jobs were summed (`in_flight`, or fewer when the list is shorter).
        count: usize,
        /// Their keys, comma-separated.
        keys: String,
        /// Their memory together, in human units.
        need: String,
        /// This machine's, in human units.
        have: String,
    },
}

/// Refuses to run `in_flight` of `jobs` at a time when the largest of them together
/// exceed this machine's memory (each fits alone: the preflight checked that).
fn check_memory(
    dims: &mut EnvDims,
    jobs: &[JobConfig],
    in_flight: usize,
    models: &ModelSource,
) -> Result<(), MemoryError> {
    let Some(have) = memory::machine_memory() else {
        return Ok(());
    };
    let mut need: Vec<(u64, String)> = Vec::new();
    for j in jobs {
        let d = dims.of(&j.env, &j.env_kwargs, models)?;
        let m = memory::job_memory(&j.agent, d.obs, d.action);
        need.push((m.bytes(), j.key()));
    }
    need.sort_by_key(|n| std::cmp::Reverse(n.0));
    let top = &need[..in_flight.min(need.len())];
    let sum = top.iter().fold(0u64, |s, (b, _)| s.saturating_add(*b));
    if top.len() > 1 && sum > have {
        return Err(MemoryError::TooMany {
            in_flight,
            count: top.len(),
            keys: top
                .iter()
                .map(|(_, k)| k.as_str())
                .collect::<Vec<_>>()
                .join(", "),
            need: memory::human_bytes(sum),
            have: memory::human_bytes(have),
        });
    }
    Ok(())
}

impl Sweep {
    /// [`Sweep::load`], then [`Sweep::preflight`] with `models` (what `--models DIR`
    /// gives): what `run`, `validate` and the benchmarks read, on the machine that runs.
    pub fn load_with(path: &Path, models: &ModelSource) -> Result<Sweep, ConfigError> {
        let mut sweep = Sweep::load(path)?;
        sweep.dims = sweep.preflight(models)?;
        Ok(sweep)
    }

    /// [`Sweep::parse`], then [`Sweep::preflight`] with `models`.
    pub fn parse_with(text: &str, file: &str, models: &ModelSource) -> Result<Sweep, ConfigError> {
        let mut sweep = Sweep::parse(text, file)?;
        sweep.dims = sweep.preflight(models)?;
        Ok(sweep)
    }

    /// What this machine must offer the sweep, with errors at the file's lines: each env
    /// made once from `models` (a model that does not load, or kwargs it refuses), and
    /// each job's replay buffer and networks within this machine's memory (a size no job
    /// can allocate fails here, naming the key, not as an abort that takes every running
    /// job down). Returns the envs' dimensions, which [`Sweep::load_with`] keeps for
    /// [`Sweep::check_memory`]. `slurm` skips it: its tasks run on other machines.
    pub fn preflight(&self, models: &ModelSource) -> Result<EnvDims, ConfigError> {
        let src = Source {
            file: &self.source.0,
            text: &self.source.1,
        };
        let mut dims = self.dims.clone();
        for j in &self.jobs {
            let d = dims.of(&j.env, &j.env_kwargs, models).map_err(|x| {
                let msg = x.to_string();
                src.kwargs_error(&j.env, serde_field(&msg).as_deref(), msg)
            })?;
            if let Err(big) = fits_in_memory(&j.agent, d, &j.env, &j.algo) {
                let location =
                    src.first_of(&[&["algorithms", &j.algo, big.key], &["algorithms", &j.algo]]);
                return Err(src.err(location, big.message));
            }
        }
        Ok(dims)
    }

    /// Refuses to run `in_flight` of `jobs` (this sweep's, or copies of them) at a time
    /// when the largest of them together exceed this machine's memory; the envs the
    /// preflight made are not made again.
    pub fn check_memory(
        &self,
        jobs: &[JobConfig],
        in_flight: usize,
        models: &ModelSource,
    ) -> Result<(), MemoryError> {
        check_memory(&mut self.dims.clone(), jobs, in_flight, models)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::expand::tests::GOOD;

    #[test]
    fn parsing_asks_nothing_of_the_machine_the_preflight_does() {
        // A buffer no machine has, and models that are not there: both parse (a login
        // node can hand the sweep to Slurm) and both fail the preflight.
        let big = GOOD.replace("lr: 1.0e-3}", "lr: 1.0e-3, buffer_size: 900000000000}");
        let sweep = Sweep::parse(&big, "big.yaml").unwrap();
        let e = sweep.preflight(&ModelSource::Embedded).unwrap_err();
        assert_eq!(e.location.map(|l| l.0), Some(6), "{e}");
        assert!(e.message.contains("algorithms.abq.buffer_size"), "{e}");
        let sweep = Sweep::parse(GOOD, "m.yaml").unwrap();
        let nowhere = ModelSource::Dir("/nonexistent/models".into());
        let e = sweep.preflight(&nowhere).unwrap_err();
        assert!(e.to_string().contains("HalfCheetah-v4"), "{e}");
        assert!(e.to_string().contains("/nonexistent/models"), "{e}");
        assert!(Sweep::parse_with(GOOD, "t.yaml", &ModelSource::Embedded).is_ok());
    }

    #[test]
    fn one_env_is_made_per_id_and_kwargs_whatever_the_jobs() {
        let sweep = Sweep::parse_with(GOOD, "t.yaml", &ModelSource::Embedded).unwrap();
        // Six jobs on two envs.
        assert_eq!(sweep.jobs.len(), 6);
        assert_eq!(sweep.dims.made(), 2);
        let mut dims = sweep.dims.clone();
        let j = &sweep.jobs[0];
        let pendulum = dims
            .of(&j.env, &j.env_kwargs, &ModelSource::Embedded)
            .unwrap();
        assert_eq!(pendulum, Dims { obs: 3, action: 1 });
        assert_eq!(dims.made(), 2, "known (id, kwargs): not made again");
        // Other kwargs are another env; models that are not there show the cache is
        // asked first.
        let nowhere = ModelSource::Dir("/nonexistent/models".into());
        let cheetah = &sweep.jobs[5];
        assert_eq!(cheetah.env, "HalfCheetah-v4");
        let d = dims
            .of(&cheetah.env, &cheetah.env_kwargs, &nowhere)
            .unwrap();
        assert_eq!(d, Dims { obs: 17, action: 6 });
        let other = serde_json::json!({"forward_reward_weight": 2.0});
        assert!(dims.of(&cheetah.env, &other, &nowhere).is_err());
        assert!(dims
            .of(&cheetah.env, &other, &ModelSource::Embedded)
            .is_ok());
        assert_eq!(dims.made(), 3);
        // The memory check reuses the preflight's envs: copies of every job (as `bench
        // sweep` makes) with no models at all still pass.
        let copies: Vec<JobConfig> = sweep.jobs.iter().chain(&sweep.jobs).cloned().collect();
        sweep.check_memory(&copies, 2, &nowhere).unwrap();
        let bare = Sweep::parse(GOOD, "t.yaml").unwrap();
        if memory::machine_memory().is_some() {
            let e = bare.check_memory(&copies, 2, &nowhere).unwrap_err();
            assert!(matches!(e, MemoryError::Env(_)), "{e}");
        }
    }
}
