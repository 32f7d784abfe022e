//! `abq-bench bench sweep`: what a sweep will cost. For each (env, algorithm) of the file it
//! times short windows at the file's own settings (the steps before learning starts, steps
//! with updates running at the exploration of mid-training, greedy test steps), projects
//! every job's time and the sweep's core-hours and wall time at N jobs, and, given a results
//! folder, sets each finished (or running) job's measured time beside the projection for
//! the same number of steps, so that the estimate is itself checked.
//!
//! Projections assume every episode runs to its time limit unless the env never ended an
//! episode early in the window; where one did (Ant, Humanoid, BipedalWalker), the job
//! projection is an upper bound, marked as such.

use crate::agent::{make_agent_for, Agent, AgentError};
use crate::bench::agent::write_report_head;
use crate::bench::machine::{thread_cpu_ns, MachineInfo};
use crate::env::{self, Env, EnvError, ModelSource};
use crate::results::{self, JobStatus, ResultsError};
use crate::sweep::config::JobConfig;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::collections::HashSet;
use std::fmt;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Why a sweep could not be timed. Each variant says what its source says (the CLI prints
/// the message alone).
#[derive(Debug, thiserror::Error)]
pub enum SweepBenchError {
    /// An env cannot be made or stepped.
    #[error("{0}")]
    Env(EnvError),
    /// An agent cannot be made or updated.
    #[error("{0}")]
    Agent(AgentError),
    /// A timing thread panicked.
    #[error("a timing thread panicked")]
    Panicked,
    /// Timing one (env, algorithm) failed; `key` is the job it was timed on.
    #[error("{key}: {error}")]
    Pair {
        /// The job's key.
        key: String,
        /// What failed.
        error: Box<SweepBenchError>,
    },
    /// The results folder cannot be read.
    #[error("{0}")]
    Results(ResultsError),
}

impl From<EnvError> for SweepBenchError {
    fn from(e: EnvError) -> Self {
        SweepBenchError::Env(e)
    }
}

impl From<AgentError> for SweepBenchError {
    fn from(e: AgentError) -> Self {
        SweepBenchError::Agent(e)
    }
}

/// What to measure.
#[derive(Debug, Clone)]
pub struct SweepBenchOptions {
    /// Timed steps before learning starts (at most the job's own learning start).
    pub pre_steps: usize,
    /// Untimed learning steps before the timed window.
    pub warmup: usize,
    /// Timed steps with updates running (three chunks; the median chunk's rate is kept).
    pub steps: usize,
    /// Timed greedy (test) steps.
    pub test_steps: usize,
    /// Jobs run at a time: each (env, algorithm) is timed with this many copies running
    /// at once, as `run --jobs N` would run them (cores that share caches, memory
    /// bandwidth or a host's SIMD units slow each other down), and the wall time is
    /// projected on this many slots.
    pub jobs: usize,
    /// A results folder of this sweep whose jobs' measured times are compared.
    pub results: Option<PathBuf>,
}

impl Default for SweepBenchOptions {
    fn default() -> Self {
        SweepBenchOptions {
            pre_steps: 300,
            warmup: 50,
            steps: 500,
            test_steps: 300,
            jobs: std::thread::available_parallelism().map_or(1, |n| n.get()),
            results: None,
        }
    }
}

/// The measured cost of one (env, algorithm).
#[derive(Debug, Clone, Serialize)]
pub struct PairTiming {
    /// Env id.
    pub env: String,
    /// Algorithm name in the file.
    pub algo: String,
    /// Env steps before the first update (learning_starts or start_steps).
    pub learning_start: usize,
    /// The env's time limit.
    pub time_limit: usize,
    /// Milliseconds per training step before learning starts (random actions, no update).
    pub pre_ms_per_step: f64,
    /// Milliseconds per training step with updates (act, env step, store, update), the
    /// median of three chunks of the window.
    pub train_ms_per_step: f64,
    /// Milliseconds per greedy test step.
    pub test_ms_per_step: f64,
    /// Steps of the timed training window.
    pub window_steps: usize,
    /// Updates in it (over `window_steps`: the update rate).
    pub updates_in_window: usize,
    /// An episode ended before the time limit in the windows (steps per job uncertain).
    pub ends_early: bool,
}

impl PairTiming {
    /// Seconds for `train_steps` training steps and `test_steps` test steps.
    pub fn seconds(&self, train_steps: usize, test_steps: usize) -> f64 {
        let pre = train_steps.min(self.learning_start);
        1e-3 * (pre as f64 * self.pre_ms_per_step
            + (train_steps - pre) as f64 * self.train_ms_per_step
            + test_steps as f64 * self.test_ms_per_step)
    }
}

/// One job's projection.
#[derive(Debug, Clone, Serialize)]
pub struct JobProjection {
    /// `env/algo/seed-k`.
    pub job: String,
    /// Training steps assumed (episodes x time limit).
    pub train_steps: usize,
    /// Projected seconds (training and tests).
    pub seconds: f64,
    /// True when episodes may end early, so `seconds` is an upper bound.
    pub upper_bound: bool,
}

/// A job of the results folder, measured against the projection for its own step count.
#[derive(Debug, Clone, Serialize)]
pub struct MeasuredJob {
    /// `env/algo/seed-k`.
    pub job: String,
    /// `done` (summary.json: training and tests) or `running` (train.csv so far).
    pub status: String,
    /// Training env steps it took.
    pub train_steps: usize,
    /// Test steps included in the measured time (done jobs; time-limit episodes assumed).
    pub test_steps: usize,
    /// Its measured wall seconds.
    pub measured_seconds: f64,
    /// The projection for the same steps.
    pub projected_seconds: f64,
    /// projected / measured - 1.
    pub error: f64,
}

/// The report of `bench sweep`.
#[derive(Debug, Clone, Serialize)]
pub struct SweepBenchReport {
    /// The sweep's name.
    pub sweep: String,
    /// Where it was measured.
    pub machine: MachineInfo,
    /// Per (env, algorithm).
    pub pairs: Vec<PairTiming>,
    /// Per job of the file (after `--only`).
    pub jobs: Vec<JobProjection>,
    /// Sum of the job projections, hours of one core.
    pub core_hours: f64,
    /// Jobs at a time.
    pub parallel_jobs: usize,
    /// Wall hours at `parallel_jobs`, jobs started in file order as slots free up.
    pub wall_hours: f64,
    /// The same for the jobs not done in the results folder.
    pub remaining_wall_hours: Option<f64>,
    /// Jobs of the results folder with a measured time.
    pub measured: Vec<MeasuredJob>,
}

/// The run loop of [`crate::run::rollout::run_episode`] cut into windows of steps.
struct Walker {
    obs: Vec<f32>,
    next: Vec<f32>,
    action: Vec<f64>,
    ends_early: bool,
}

impl Walker {
    /// Runs `n` steps (training: explore, store, update; else greedy); returns seconds and
    /// the number of updates. The seconds are this thread's CPU time where Linux reports
    /// it (the wall clock otherwise): a window measured while other jobs share the cores,
    /// e.g. the sweep it projects, is then not stretched by waiting for a core.
    fn run(
        &mut self,
        env: &mut dyn Env,
        agent: &mut dyn Agent,
        rng: &mut ChaCha8Rng,
        n: usize,
        train: bool,
    ) -> Result<(f64, usize), SweepBenchError> {
        let time_limit = env.spec().time_limit;
        let mut updates = 0;
        let (t, cpu0) = (Instant::now(), thread_cpu_ns());
        for _ in 0..n {
            agent.act(&self.obs, train, rng, &mut self.action);
            let out = env.step(&self.action)?;
            for (d, &x) in self.next.iter_mut().zip(env.obs()) {
                *d = x as f32;
            }
            if train {
                agent.observe(
                    &self.obs,
                    &self.action,
                    out.reward,
                    &self.next,
                    out.terminated,
                );
                updates += agent.update(rng)?.is_some() as usize;
            }
            if out.terminated || out.truncated {
                self.ends_early |= env.elapsed_steps() < time_limit;
                if train {
                    agent.end_episode(agent.episodes_trained());
                }
                let o = env.reset(None)?;
                self.obs.iter_mut().zip(o).for_each(|(d, &x)| *d = x as f32);
            } else {
                std::mem::swap(&mut self.obs, &mut self.next);
            }
        }
        let secs = match (cpu0, thread_cpu_ns()) {
            (Some(a), Some(b)) => (b - a) as f64 * 1e-9,
            _ => t.elapsed().as_secs_f64(),
        };
        Ok((secs, updates))
    }
}

/// Times the windows of `job` (its env, its agent settings, its seed).
fn time_pair(
    job: &JobConfig,
    models: &ModelSource,
    opts: &SweepBenchOptions,
) -> Result<PairTiming, SweepBenchError> {
    let mut env = env::make(&job.env, &job.env_kwargs, models)?;
    let spec = env.spec().clone();
    // Learning starts after the pre-learning window instead of the job's own start: what
    // a step costs does not depend on when the updates began.
    let mut cfg = job.agent.clone();
    let keys = cfg.replay_keys_mut();
    let start = *keys.learning_start;
    let pre = opts.pre_steps.min(start).max(1);
    *keys.learning_start = pre;
    let mut rng = crate::rng::JobStreams::of(job.seed, job.rng_streams).agent_init();
    let mut agent = make_agent_for(&cfg, spec.spaces(), &mut rng)?;
    let o = env.reset(Some(job.seed))?;
    let mut w = Walker {
        obs: o.iter().map(|&x| x as f32).collect(),
        next: vec![0.0; o.len()],
        action: vec![0.0; spec.action_dim()],
        ends_early: false,
    };
    let (pre_secs, _) = w.run(env.as_mut(), agent.as_mut(), &mut rng, pre, true)?;
    // The replay buffer at mid-run size: sampled rows then come from where the job's own
    // come from (RAM rather than cache). It needs no more memory than the job's own
    // buffer at that point, so a sweep that fits at --jobs N can be timed at N.
    let mid_run = (job.budget().max_steps(spec.time_limit) / 2) as usize;
    agent.replay_mut().replicate_to(mid_run);
    // The exploration of mid-training (epsilon decayed, greedy forwards on most steps).
    agent.end_episode(job.budget().min_episodes(spec.time_limit) / 2);
    w.run(env.as_mut(), agent.as_mut(), &mut rng, opts.warmup, true)?;
    // Three equal chunks, the median kept: a burst of other work on a shared core moves
    // one chunk, not the estimate.
    let chunk = opts.steps.div_ceil(3).max(1);
    let n = 3 * chunk;
    let (mut chunks, mut updates) = (Vec::new(), 0);
    for _ in 0..3 {
        let (secs, u) = w.run(env.as_mut(), agent.as_mut(), &mut rng, chunk, true)?;
        chunks.push(secs);
        updates += u;
    }
    chunks.sort_by(f64::total_cmp);
    let train_secs = 3.0 * chunks[1];
    let nt = opts.test_steps.max(1);
    let (test_secs, _) = w.run(env.as_mut(), agent.as_mut(), &mut rng, nt, false)?;
    Ok(PairTiming {
        env: job.env.clone(),
        algo: job.algo.clone(),
        learning_start: start,
        time_limit: spec.time_limit,
        pre_ms_per_step: 1e3 * pre_secs / pre as f64,
        train_ms_per_step: 1e3 * train_secs / n as f64,
        test_ms_per_step: 1e3 * test_secs / nt as f64,
        window_steps: n,
        updates_in_window: updates,
        ends_early: w.ends_early,
    })
}

/// [`time_pair`] with `opts.jobs` copies running at once, one thread each; the per-step
/// costs are their means (what a step costs while that many jobs share the machine).
fn time_pair_at_once(
    job: &JobConfig,
    models: &ModelSource,
    opts: &SweepBenchOptions,
) -> Result<PairTiming, SweepBenchError> {
    let copies: Vec<Result<PairTiming, SweepBenchError>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..opts.jobs.max(1))
            .map(|_| s.spawn(|| time_pair(job, models, opts)))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or(Err(SweepBenchError::Panicked)))
            .collect()
    });
    let copies = copies.into_iter().collect::<Result<Vec<_>, _>>()?;
    let n = copies.len() as f64;
    let mean = |f: fn(&PairTiming) -> f64| copies.iter().map(f).sum::<f64>() / n;
    Ok(PairTiming {
        pre_ms_per_step: mean(|p| p.pre_ms_per_step),
        train_ms_per_step: mean(|p| p.train_ms_per_step),
        test_ms_per_step: mean(|p| p.test_ms_per_step),
        ends_early: copies.iter().any(|p| p.ends_early),
        ..copies[0].clone()
    })
}

/// Wall time of `secs` (in run order) on `slots` workers, each job starting on the first
/// slot to free up (what `run --jobs N` does).
pub fn wall_time(secs: &[f64], slots: usize) -> f64 {
    let mut free = vec![0.0f64; slots.max(1)];
    for &s in secs {
        let i = (0..free.len())
            .min_by(|&a, &b| free[a].total_cmp(&free[b]))
            .unwrap_or(0);
        free[i] += s;
    }
    free.into_iter().fold(0.0, f64::max)
}

/// Measures every (env, algorithm) of `jobs` and projects them.
pub fn bench_sweep(
    sweep: &str,
    jobs: &[JobConfig],
    models: &ModelSource,
    opts: &SweepBenchOptions,
) -> Result<SweepBenchReport, SweepBenchError> {
    let machine = MachineInfo::measure(1024, 5);
    let mut pairs: Vec<PairTiming> = Vec::new();
    for j in jobs {
        if !pairs.iter().any(|p| p.env == j.env && p.algo == j.algo) {
            let timed = time_pair_at_once(j, models, opts).map_err(|e| SweepBenchError::Pair {
                key: j.key().to_string(),
                error: Box::new(e),
            })?;
            pairs.push(timed);
        }
    }
    let projections: Vec<JobProjection> = jobs
        .iter()
        .map(|j| {
            let p = pair_of(&pairs, j);
            let train_steps = j.budget().max_steps(p.time_limit) as usize;
            JobProjection {
                job: j.key(),
                train_steps,
                seconds: p.seconds(train_steps, j.test_episodes * p.time_limit),
                upper_bound: p.ends_early,
            }
        })
        .collect();
    let secs: Vec<f64> = projections.iter().map(|p| p.seconds).collect();
    let (measured, remaining_wall_hours) = match &opts.results {
        Some(root) => {
            let (measured, done) = measure_jobs(root, jobs, &pairs)?;
            let left: Vec<f64> = projections
                .iter()
                .filter(|p| !done.contains(&p.job))
                .map(|p| p.seconds)
                .collect();
            (measured, Some(wall_time(&left, opts.jobs) / 3600.0))
        }
        None => (Vec::new(), None),
    };
    Ok(SweepBenchReport {
        sweep: sweep.to_string(),
        machine,
        pairs,
        core_hours: secs.iter().sum::<f64>() / 3600.0,
        parallel_jobs: opts.jobs,
        wall_hours: wall_time(&secs, opts.jobs) / 3600.0,
        remaining_wall_hours,
        jobs: projections,
        measured,
    })
}

/// The timing of `job`'s (env, algorithm).
fn pair_of<'a>(pairs: &'a [PairTiming], job: &JobConfig) -> &'a PairTiming {
    pairs
        .iter()
        .find(|p| p.env == job.env && p.algo == job.algo)
        .expect("every job's pair was timed")
}

/// The jobs of the results folder `root` with a measured time, set beside their
/// projection, and the keys of the done ones.
fn measure_jobs(
    root: &Path,
    jobs: &[JobConfig],
    pairs: &[PairTiming],
) -> Result<(Vec<MeasuredJob>, HashSet<String>), SweepBenchError> {
    let entries = results::scan(root).map_err(SweepBenchError::Results)?;
    let mut done = HashSet::new();
    let mut measured = Vec::new();
    for e in &entries {
        let key = e.key().to_string();
        let Some(job) = jobs.iter().find(|j| j.key() == key) else {
            continue;
        };
        let p = pair_of(pairs, job);
        let (status, train_steps, test_steps, seconds) = match &e.status {
            JobStatus::Done(s) => {
                done.insert(key.clone());
                let tests = job.test_episodes * p.time_limit;
                ("done", s.env_steps as usize, tests, s.wall_seconds)
            }
            JobStatus::Unfinished => match e.train_rows().ok().and_then(|r| r.last().cloned()) {
                Some(r) => ("running", r.env_steps as usize, 0, r.wall_seconds),
                None => continue,
            },
            JobStatus::Failed(_) => continue,
        };
        let projected = p.seconds(train_steps, test_steps);
        measured.push(MeasuredJob {
            job: key,
            status: status.into(),
            train_steps,
            test_steps,
            measured_seconds: seconds,
            projected_seconds: projected,
            error: projected / seconds - 1.0,
        });
    }
    Ok((measured, done))
}

/// The columns of the per-(env, algo) table.
const PAIR_COLUMNS: &str = "env | algo | learning starts | ms/step before | ms/step training | ms/step test | updates/step | job (h) | jobs";

impl fmt::Display for SweepBenchReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_report_head(f, &self.machine, PAIR_COLUMNS)?;
        for p in &self.pairs {
            let jobs: Vec<&JobProjection> = self
                .jobs
                .iter()
                .filter(|j| j.job.starts_with(&format!("{}/{}/", p.env, p.algo)))
                .collect();
            let per_job = jobs.first().map_or(0.0, |j| j.seconds / 3600.0);
            writeln!(
                f,
                "| {} | {} | {} | {:.3} | {:.3} | {:.3} | {:.2} | {}{:.2} | {} |",
                p.env,
                p.algo,
                p.learning_start,
                p.pre_ms_per_step,
                p.train_ms_per_step,
                p.test_ms_per_step,
                p.updates_in_window as f64 / p.window_steps as f64,
                if p.ends_early { "<= " } else { "" },
                per_job,
                jobs.len()
            )?;
        }
        let bound = if self.jobs.iter().any(|j| j.upper_bound) {
            " (upper bound: episodes at their time limit)"
        } else {
            ""
        };
        writeln!(
            f,
            "\n{}: {} jobs, {:.1} core-hours{bound}; {:.1} h wall at {} jobs at a time \
             (steps timed with {} copies running at once)",
            self.sweep,
            self.jobs.len(),
            self.core_hours,
            self.wall_hours,
            self.parallel_jobs,
            self.parallel_jobs
        )?;
        if let Some(r) = self.remaining_wall_hours {
            writeln!(f, "jobs not done in the results folder: {r:.1} h wall")?;
        }
        if !self.measured.is_empty() {
            writeln!(
                f,
                "\n| job | status | train steps | measured (s) | projected (s) | projection error |"
            )?;
            writeln!(f, "|---|---|---|---|---|---|")?;
            for m in &self.measured {
                writeln!(
                    f,
                    "| {} | {} | {} | {:.0} | {:.0} | {:+.0}% |",
                    m.job,
                    m.status,
                    m.train_steps,
                    m.measured_seconds,
                    m.projected_seconds,
                    100.0 * m.error
                )?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pair(ends_early: bool) -> PairTiming {
        PairTiming {
            env: "E".into(),
            algo: "a".into(),
            learning_start: 1000,
            time_limit: 200,
            pre_ms_per_step: 0.01,
            train_ms_per_step: 1.0,
            test_ms_per_step: 0.1,
            window_steps: 10,
            updates_in_window: 10,
            ends_early,
        }
    }

    #[test]
    fn job_seconds_split_before_and_after_learning_starts() {
        let p = pair(false);
        // 1000 steps before learning at 0.01 ms, 9000 at 1 ms, 2000 test steps at 0.1 ms.
        assert!((p.seconds(10_000, 2000) - (0.01 + 9.0 + 0.2)).abs() < 1e-9);
        // Fewer steps than the learning start: all cheap.
        assert!((p.seconds(500, 0) - 0.005).abs() < 1e-12);
    }

    #[test]
    fn wall_time_fills_the_first_free_slot_in_file_order() {
        assert_eq!(wall_time(&[3.0, 1.0, 1.0, 1.0], 2), 3.0);
        assert_eq!(wall_time(&[1.0, 1.0, 3.0], 2), 4.0);
        assert_eq!(wall_time(&[2.0, 2.0], 1), 4.0);
        assert_eq!(wall_time(&[], 4), 0.0);
    }
}
