//! Runs a sweep: N jobs at a time, each on one thread and reproducible from its seed;
//! every result file written atomically, `summary.json` last; done jobs are skipped,
//! unfinished and failed ones redone; a folder made by another config is refused.
//!
//! This file holds the vocabulary the rooms share (why a run stops and the progress rule,
//! what happened to a job, the progress events); the plan is [`crate::run::plan`], the
//! worker pool [`crate::run::pool`], one job's state machine [`crate::run::job`].

use crate::results::{Failure, Summary};
use crate::sweep::config::JobConfig;
use std::sync::atomic::{AtomicU8, Ordering};
use std::time::{Duration, Instant};

pub use crate::rng::TEST_SEED_OFFSET;
pub use crate::run::job::{JobError, STALL_LIMIT};
pub use crate::run::plan::{plan, PlannedJob, RunError, RunOptions, DEFAULT_CHECKPOINT_EVERY};
pub use crate::run::pool::{run, SweepOutcome};

/// Why jobs stop before they finish.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum StopReason {
    /// `--max-episodes` reached (per job).
    EpisodeBudget,
    /// `--max-time` spent.
    TimeBudget,
    /// SIGTERM (schedulers send it before a kill).
    Terminated,
    /// Ctrl-C (SIGINT).
    Interrupted,
}

/// The stop request shared by the CLI's signal handlers and the running jobs; jobs poll
/// it at episode boundaries.
#[derive(Debug, Default)]
pub struct StopSignal {
    reason: AtomicU8,
    deadline: Option<Instant>,
}

impl StopSignal {
    /// No deadline.
    pub fn new() -> StopSignal {
        StopSignal::default()
    }

    /// Stops once `budget` from now has passed.
    pub fn with_budget(budget: Duration) -> StopSignal {
        StopSignal {
            reason: AtomicU8::new(0),
            deadline: Some(Instant::now() + budget),
        }
    }

    /// Asks every job to stop; the strongest reason asked for wins (Ctrl-C over SIGTERM
    /// over the time budget).
    pub fn request(&self, r: StopReason) {
        self.reason.fetch_max(r as u8 + 1, Ordering::SeqCst);
    }

    /// The reason to stop, if any.
    pub fn requested(&self) -> Option<StopReason> {
        let r = match self.reason.load(Ordering::SeqCst) {
            0 => None,
            1 => Some(StopReason::EpisodeBudget),
            2 => Some(StopReason::TimeBudget),
            3 => Some(StopReason::Terminated),
            _ => Some(StopReason::Interrupted),
        };
        r.or_else(|| {
            self.deadline
                .filter(|d| Instant::now() >= *d)
                .map(|_| StopReason::TimeBudget)
        })
    }
}

/// The progress rule, written once: whether a stop for `reason` is honoured by a worker
/// or a job that has finished `done` units in this run (jobs for a worker, episodes for a
/// job). A signal is honoured at once; a time budget only once one unit is done, so that
/// no budget, however short, keeps a sweep from progressing; the episode budget is per
/// job ([`stop_before_episode`]), never a reason to stop the sweep.
pub fn honoured(reason: StopReason, done: usize) -> bool {
    match reason {
        StopReason::EpisodeBudget => false,
        StopReason::TimeBudget => done > 0,
        StopReason::Terminated | StopReason::Interrupted => true,
    }
}

/// Why a job stops before its next episode, if at all: its `--max-episodes` budget
/// (`max_episodes`) spent by the `done` episodes of this run, else the sweep's request
/// (`requested`) when the progress rule ([`honoured`]) lets it.
pub fn stop_before_episode(
    max_episodes: Option<usize>,
    requested: Option<StopReason>,
    done: usize,
) -> Option<StopReason> {
    if max_episodes.is_some_and(|n| done >= n) {
        return Some(StopReason::EpisodeBudget);
    }
    requested.filter(|&r| honoured(r, done))
}

/// What happened to one job.
#[derive(Debug, Clone)]
pub enum JobOutcome {
    /// Trained and tested; summary written.
    Done(Summary),
    /// Already done with the same config.
    Skipped(Summary),
    /// Failed; failure.json written.
    Failed(Failure),
    /// Stopped at an episode boundary; resumable from its checkpoint.
    Stopped {
        /// Why.
        reason: StopReason,
        /// Training episodes done.
        episode: usize,
        /// Training episodes of the job (under a step budget, not known before it is
        /// spent: those done, plus one while training is not over).
        of: usize,
        /// Test episodes done.
        test_episode: usize,
        /// Test episodes of the job.
        tests_of: usize,
        /// A checkpoint holds the job's position (false: it could not be written, and
        /// the next run starts the job over).
        checkpoint: bool,
        /// Writing this run's checkpoint failed but an older one remains, which the next
        /// run resumes from: its position ("episode 25 of 200"); `checkpoint` is then true.
        older_checkpoint: Option<String>,
        /// Runs in a row, this one included, that stopped the job without it finishing
        /// an episode (0: this run made progress); at [`STALL_LIMIT`] re-running as is
        /// will not help.
        stalled_runs: u32,
    },
    /// Not started: the sweep was stopped first.
    NotStarted,
    /// Another run holds the job's lock.
    Busy(String),
    /// After the lock was taken the folder turned out to hold another config's job.
    Conflict(String),
}

/// Train or test phase, for progress reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Train,
    Test,
}

/// One finished episode, as progress reports see it.
#[derive(Debug, Clone, Copy)]
pub struct EpisodeEvent {
    /// Training or test.
    pub phase: Phase,
    /// Episode index within the phase.
    pub episode: usize,
    /// Its return.
    pub ret: f64,
    /// Mean return of the last 100 episodes of the phase.
    pub moving_avg: f64,
    /// Env steps per second of the job so far (in this phase).
    pub steps_per_s: f64,
}

/// Receives progress events from the running jobs (implemented by the CLI; every
/// method defaults to doing nothing).
pub trait Progress: Sync {
    /// Before the first job: the jobs to run and the episodes they will take in all.
    fn sweep_started(&self, _to_run: &[JobConfig], _skipped: usize, _total_episodes: u64) {}
    /// A job began on worker `slot`.
    fn job_started(&self, _slot: usize, _job: &JobConfig) {}
    /// An episode of a job ended.
    fn episode_done(&self, _slot: usize, _job: &JobConfig, _event: &EpisodeEvent) {}
    /// A job ended.
    fn job_finished(&self, _slot: usize, _job: &JobConfig, _outcome: &JobOutcome) {}
    /// Something the user should know about a job (resumed, checkpoint refused, lock
    /// taken over).
    fn note(&self, _job: &JobConfig, _text: &str) {}
}

/// Progress that shows nothing (tests, library use).
pub struct Silent;

impl Progress for Silent {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::ModelSource;
    use crate::results::job_dir;
    use std::path::Path;
    use StopReason::*;

    /// One tiny Pendulum job (3 training, 2 test episodes): in-process, no binary spawned.
    fn job() -> JobConfig {
        let yaml = "name: unit
seeds: [0]
train_episodes: 3
test_episodes: 2
algorithms:
  abq: {kind: abq, trunk: [8], value_hidden: 4, branch_hidden: 4, learning_starts: 50, batch_size: 4, buffer_size: 500}
envs:
  - id: Pendulum-v1
";
        let sweep = crate::sweep::config::Sweep::parse(yaml, "unit.yaml").unwrap();
        sweep.jobs.into_iter().next().unwrap()
    }

    fn options(out: &Path, max_episodes: Option<usize>) -> RunOptions {
        let mut o = RunOptions::new(out.to_path_buf(), ModelSource::Embedded);
        o.save_weights = false;
        o.tensorboard = false;
        o.checkpoint_every = None;
        o.max_episodes = max_episodes;
        o
    }

    /// Runs the job once into `out`; its outcome.
    fn once(out: &Path, max_episodes: Option<usize>, stop: &StopSignal) -> JobOutcome {
        let opts = options(out, max_episodes);
        let planned = plan(&[job()], &opts).unwrap();
        let mut o = run(&planned, &opts, &Silent, stop);
        o.jobs.pop().unwrap().1
    }

    /// train.csv without its wall-clock column, and test.csv.
    fn files(out: &Path) -> (String, String) {
        let dir = job_dir(out, "Pendulum-v1", "abq", 0);
        (
            crate::run::fakes::train_csv_without_wall(&dir),
            std::fs::read_to_string(dir.join("test.csv")).unwrap(),
        )
    }

    #[test]
    fn stopped_at_every_episode_boundary_of_both_phases_a_job_ends_in_the_uninterrupted_files() {
        let d = tempfile::tempdir().unwrap();
        let (whole, parts) = (d.path().join("whole"), d.path().join("parts"));
        assert!(matches!(
            once(&whole, None, &StopSignal::new()),
            JobOutcome::Done(_)
        ));
        let mut positions = Vec::new();
        loop {
            match once(&parts, Some(1), &StopSignal::new()) {
                JobOutcome::Stopped {
                    reason: EpisodeBudget,
                    episode,
                    test_episode,
                    checkpoint: true,
                    stalled_runs: 0,
                    ..
                } => positions.push((episode, test_episode)),
                JobOutcome::Done(_) => break,
                other => panic!("{other:?}"),
            }
            assert!(positions.len() < 10, "{positions:?}");
        }
        // One episode a run: three boundaries in training, two in the test phase (the
        // last test episode ends the job); each resume continued where the last stopped.
        assert_eq!(positions, [(1, 0), (2, 0), (3, 0), (3, 1)]);
        assert_eq!(files(&whole), files(&parts));
        let ck = job_dir(&parts, "Pendulum-v1", "abq", 0).join("checkpoint");
        assert!(!ck.exists(), "a done job keeps no checkpoint");
    }

    #[test]
    fn a_time_budget_spent_before_the_first_episode_still_finishes_one_and_checkpoints_it() {
        let d = tempfile::tempdir().unwrap();
        for n in 1..=2 {
            match once(d.path(), None, &StopSignal::with_budget(Duration::ZERO)) {
                JobOutcome::Stopped {
                    reason: TimeBudget,
                    episode,
                    checkpoint: true,
                    stalled_runs: 0,
                    ..
                } => assert_eq!(episode, n),
                other => panic!("{other:?}"),
            }
        }
    }

    #[test]
    fn a_signal_before_the_start_runs_nothing() {
        let d = tempfile::tempdir().unwrap();
        let stop = StopSignal::new();
        stop.request(Terminated);
        assert!(matches!(
            once(d.path(), None, &stop),
            JobOutcome::NotStarted
        ));
        assert!(!job_dir(d.path(), "Pendulum-v1", "abq", 0)
            .join("config.yaml")
            .exists());
    }

    #[test]
    fn a_time_budget_spent_before_the_first_episode_still_lets_one_run() {
        assert_eq!(stop_before_episode(None, Some(TimeBudget), 0), None);
        assert_eq!(
            stop_before_episode(None, Some(TimeBudget), 1),
            Some(TimeBudget)
        );
        // A worker likewise takes its first job, and no other.
        assert!(!honoured(TimeBudget, 0) && honoured(TimeBudget, 1));
    }

    #[test]
    fn signals_stop_at_once_and_the_episode_budget_is_per_job() {
        for r in [Terminated, Interrupted] {
            assert!(honoured(r, 0));
            assert_eq!(stop_before_episode(None, Some(r), 0), Some(r));
        }
        // The sweep-wide episode budget request never stops a worker or a job by itself.
        assert!(!honoured(EpisodeBudget, 5));
        assert_eq!(stop_before_episode(None, Some(EpisodeBudget), 5), None);
        // A job's own budget does, once this run has finished that many episodes.
        assert_eq!(stop_before_episode(Some(2), None, 1), None);
        assert_eq!(stop_before_episode(Some(2), None, 2), Some(EpisodeBudget));
        assert_eq!(
            stop_before_episode(Some(2), Some(Interrupted), 2),
            Some(EpisodeBudget)
        );
        assert_eq!(stop_before_episode(None, None, 1000), None);
    }

    #[test]
    fn the_strongest_reason_asked_for_wins() {
        let s = StopSignal::new();
        assert_eq!(s.requested(), None);
        s.request(TimeBudget);
        s.request(Interrupted);
        s.request(Terminated);
        assert_eq!(s.requested(), Some(Interrupted));
        let spent = StopSignal::with_budget(Duration::ZERO);
        assert_eq!(spent.requested(), Some(TimeBudget));
    }
}
