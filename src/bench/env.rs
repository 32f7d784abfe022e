//! `abq-bench bench env`: env steps per second next to raw physics in the same process.
//!
//! Both loops replay the same pre-drawn random actions and the same episode boundaries,
//! so the ratio isolates what the env wrapper adds (obs, reward, info, checks, and
//! Gymnasium's `mj_rnePostConstraint`) over `mj_step` x frame_skip. Repetitions alternate
//! env and raw runs and keep the fastest of each, which is robust on a noisy machine.

use crate::env::registry::{self, Family};
use crate::env::{Env, EnvError, EnvSpec, EnvState, ModelSource};
use crate::mujoco::Data;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::fmt;
use std::time::Instant;

/// Throughput of one env.
#[derive(Debug, Clone, Serialize)]
pub struct EnvBench {
    /// Env id.
    pub env: String,
    /// Env steps per repetition.
    pub steps: usize,
    /// Episodes (resets) per repetition.
    pub episodes: usize,
    /// Env steps per second through the `Env` trait (resets included), best repetition.
    pub env_steps_per_s: f64,
    /// The same transitions as raw physics only (`mj_step` x frame_skip), best repetition.
    pub raw_steps_per_s: Option<f64>,
    /// Raw physics plus Gymnasium's `mj_rnePostConstraint` per step.
    pub raw_rne_steps_per_s: Option<f64>,
    /// env time / raw time - 1 (the wrapper's cost over `mj_step`, or over Box2D's step).
    pub overhead_vs_mj_step: Option<f64>,
    /// env time / (raw + rnePostConstraint) time - 1.
    pub overhead_vs_mj_step_rne: Option<f64>,
    /// What "raw" means for this env.
    pub raw_kind: String,
}

fn env_run(
    env: &mut dyn Env,
    actions: &[f64],
    steps: usize,
    seed: u64,
) -> Result<(f64, Vec<usize>), EnvError> {
    let dim = env.spec().action_dim();
    let mut ends = Vec::new();
    let t = Instant::now();
    env.reset(Some(seed))?;
    for i in 0..steps {
        let a = &actions[(i % 4096) * dim..(i % 4096 + 1) * dim];
        let out = env.step(a)?;
        if out.terminated || out.truncated {
            ends.push(i + 1);
            env.reset(None)?;
        }
    }
    Ok((t.elapsed().as_secs_f64(), ends))
}

fn raw_run(
    data: &mut Data,
    init: &[(Vec<f64>, Vec<f64>)],
    actions: &[f64],
    steps: usize,
    ends: &[usize],
    frame_skip: usize,
    rne: bool,
) -> Result<f64, EnvError> {
    let phys = |source| EnvError::Physics { id: "raw", source };
    let dim = data.model().nu();
    let mut episode = 0;
    let mut next_end = ends.first().copied().unwrap_or(usize::MAX);
    let t = Instant::now();
    let reset = |data: &mut Data, k: usize| -> Result<(), EnvError> {
        data.reset().map_err(phys)?;
        let (qpos, qvel) = &init[k % init.len()];
        data.qpos_mut().copy_from_slice(qpos);
        data.qvel_mut().copy_from_slice(qvel);
        data.forward().map_err(phys)
    };
    reset(data, 0)?;
    for i in 0..steps {
        data.ctrl_mut()
            .copy_from_slice(&actions[(i % 4096) * dim..(i % 4096 + 1) * dim]);
        data.step(frame_skip).map_err(phys)?;
        if rne {
            data.rne_post_constraint().map_err(phys)?;
        }
        if i + 1 == next_end {
            episode += 1;
            next_end = ends.get(episode).copied().unwrap_or(usize::MAX);
            reset(data, episode)?;
        }
    }
    Ok(t.elapsed().as_secs_f64())
}

/// 4096 uniform random actions in the bounds of `spec`, flattened, the same every run.
fn random_actions(spec: &EnvSpec) -> Vec<f64> {
    let dim = spec.action_dim();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    (0..4096 * dim)
        .map(|i| {
            let d = i % dim;
            rng.gen_range(spec.action_low[d]..=spec.action_high[d])
        })
        .collect()
}

/// The fastest repetition of each loop, in seconds.
struct Best {
    env: f64,
    raw: f64,
    rne: f64,
    episodes: usize,
}

/// The MuJoCo raw loops of one repetition (without and with `mj_rnePostConstraint`),
/// started from the env's own reset states so both simulate the same trajectories.
fn time_raw_mujoco(
    env: &mut dyn Env,
    data: &mut Data,
    actions: &[f64],
    (steps, rep): (usize, u64),
    ends: &[usize],
    frame_skip: usize,
) -> Result<(f64, f64), EnvError> {
    let mut init = Vec::new();
    env.reset(Some(rep))?;
    for _ in 0..=ends.len() {
        if let EnvState::Mujoco { qpos, qvel } = env.state() {
            init.push((qpos, qvel));
        }
        env.reset(None)?;
    }
    let raw = raw_run(data, &init, actions, steps, ends, frame_skip, false)?;
    let rne = raw_run(data, &init, actions, steps, ends, frame_skip, true)?;
    Ok((raw, rne))
}

/// Measures `id` over `steps` env steps, `reps` alternating repetitions.
pub fn bench_env(
    id: &str,
    models: &ModelSource,
    steps: usize,
    reps: usize,
) -> Result<EnvBench, EnvError> {
    let entry = registry::lookup(id)?;
    let mut env = entry.make(&serde_json::Value::Null, models)?;
    let spec = env.spec().clone();
    let actions = random_actions(&spec);
    let mut raw = match entry.model_file() {
        Some(f) => Some(
            Data::new(&models.load(f)?).map_err(|source| EnvError::Physics {
                id: spec.id,
                source,
            })?,
        ),
        None => None,
    };
    let frame_skip =
        (spec.dt / raw.as_ref().map_or(spec.dt, |d| d.model().timestep())).round() as usize;
    let mut best = Best {
        env: f64::INFINITY,
        raw: f64::INFINITY,
        rne: f64::INFINITY,
        episodes: 0,
    };
    for rep in 0..reps.max(1) {
        let (t, ends) = env_run(env.as_mut(), &actions, steps, rep as u64)?;
        best.env = best.env.min(t);
        best.episodes = ends.len() + 1;
        if let Some(data) = raw.as_mut() {
            let run = (steps, rep as u64);
            let (t_raw, t_rne) =
                time_raw_mujoco(env.as_mut(), data, &actions, run, &ends, frame_skip)?;
            best.raw = best.raw.min(t_raw);
            best.rne = best.rne.min(t_rne);
        }
        #[cfg(feature = "box2d")]
        if entry.family == Family::Box2d {
            // Raw world.Step on random-motor walkers; the timed part excludes world building.
            let t = crate::bench::bipedal::raw_step_throughput(steps, rep as u64);
            best.raw = best.raw.min(t.as_secs_f64());
        }
    }
    Ok(summary(
        id,
        entry.family,
        steps,
        &best,
        raw.is_some(),
        frame_skip,
    ))
}

/// The rates and overheads of the best repetitions.
fn summary(
    id: &str,
    family: Family,
    steps: usize,
    best: &Best,
    has_raw: bool,
    frame_skip: usize,
) -> EnvBench {
    let rate = |t: f64| steps as f64 / t;
    let mut out = EnvBench {
        env: id.to_string(),
        steps,
        episodes: best.episodes,
        env_steps_per_s: rate(best.env),
        raw_steps_per_s: has_raw.then(|| rate(best.raw)),
        raw_rne_steps_per_s: has_raw.then(|| rate(best.rne)),
        overhead_vs_mj_step: has_raw.then(|| best.env / best.raw - 1.0),
        overhead_vs_mj_step_rne: has_raw.then(|| best.env / best.rne - 1.0),
        raw_kind: if has_raw {
            format!("mj_step x {frame_skip}")
        } else {
            "none (closed-form dynamics)".into()
        },
    };
    if family == Family::Box2d {
        out.raw_steps_per_s = Some(rate(best.raw));
        out.overhead_vs_mj_step = Some(best.env / best.raw - 1.0);
        out.raw_kind = "Box2D world.Step(0.02, 180, 60)".into();
    }
    out
}

/// `bench env`: env and raw-physics rates and the wrapper's overhead per env.
pub struct EnvBenches<'a>(pub &'a [EnvBench]);

impl fmt::Display for EnvBenches<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{:<18} {:>12} {:>14} {:>12} {:>16}",
            "env", "env steps/s", "raw steps/s", "overhead", "overhead(+rne)"
        )?;
        let pct = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{:+.1}%", 100.0 * v));
        for b in self.0 {
            writeln!(
                f,
                "{:<18} {:>12.0} {:>14} {:>12} {:>16}   raw = {}",
                b.env,
                b.env_steps_per_s,
                b.raw_steps_per_s.map_or("-".into(), |v| format!("{v:.0}")),
                pct(b.overhead_vs_mj_step),
                pct(b.overhead_vs_mj_step_rne),
                b.raw_kind
            )?;
        }
        Ok(())
    }
}
