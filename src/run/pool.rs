//! The worker pool: N jobs at a time, each on one thread, each under its job lock (and
//! its checkpoint's, under a shared `--checkpoint-dir`); a panic becomes a failure.

use crate::run::checkpoint;
use crate::run::job::{check_job_files, fail_job, run_job, JobError};
use crate::run::lock::{JobLock, LockError};
use crate::run::plan::{plan, PlannedJob, RunOptions};
use crate::run::runner::{honoured, JobOutcome, Progress, StopReason, StopSignal};
use crate::sweep::config::JobConfig;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// The outcome of a whole sweep, in plan order.
#[derive(Debug)]
pub struct SweepOutcome {
    /// Per job: its key and outcome.
    pub jobs: Vec<(String, JobOutcome)>,
    /// Why the sweep stopped early, if it did.
    pub stopped: Option<StopReason>,
}

impl SweepOutcome {
    /// Count of jobs with the given outcome kind.
    pub fn count(&self, f: impl Fn(&JobOutcome) -> bool) -> usize {
        self.jobs.iter().filter(|(_, o)| f(o)).count()
    }
}

/// Runs the planned jobs, `opts.jobs` at a time; `stop` is polled between episodes.
pub fn run(
    planned: &[PlannedJob],
    opts: &RunOptions,
    progress: &dyn Progress,
    stop: &StopSignal,
) -> SweepOutcome {
    let to_run: Vec<&PlannedJob> = planned.iter().filter(|p| p.done.is_none()).collect();
    let configs: Vec<JobConfig> = to_run.iter().map(|p| p.config.clone()).collect();
    let total: u64 = configs
        .iter()
        .map(|c| super::progress::episodes_known(c) as u64)
        .sum();
    progress.sweep_started(&configs, planned.len() - to_run.len(), total);
    for p in &to_run {
        if let Some(why) = &p.incomplete {
            progress.note(&p.config, why);
        }
    }
    let results: Mutex<Vec<Option<JobOutcome>>> = Mutex::new(vec![None; to_run.len()]);
    let next = AtomicUsize::new(0);
    let workers = opts.jobs.max(1).min(to_run.len().max(1));
    std::thread::scope(|s| {
        for slot in 0..workers {
            let (next, results, to_run) = (&next, &results, &to_run);
            s.spawn(move || {
                let mut ran = 0usize;
                loop {
                    // A worker takes no new job once the rule says stop: a time budget after
                    // it has run one (which finished an episode), a signal at once.
                    let sweep_stopped = stop.requested().is_some_and(|r| honoured(r, ran));
                    if sweep_stopped {
                        break;
                    }
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    if i >= to_run.len() {
                        break;
                    }
                    ran += 1;
                    let job = to_run[i];
                    progress.job_started(slot, &job.config);
                    let outcome = run_locked(job, opts, slot, progress, stop);
                    progress.job_finished(slot, &job.config, &outcome);
                    if let Ok(mut r) = results.lock() {
                        r[i] = Some(outcome);
                    }
                }
            });
        }
    });
    let mut ran = results.into_inner().unwrap_or_default().into_iter();
    let jobs: Vec<(String, JobOutcome)> = planned
        .iter()
        .map(|p| {
            let o = match &p.done {
                Some(s) => JobOutcome::Skipped(s.clone()),
                None => ran.next().flatten().unwrap_or(JobOutcome::NotStarted),
            };
            (p.config.key(), o)
        })
        .collect();
    let stopped = jobs
        .iter()
        .filter_map(|(_, o)| match o {
            JobOutcome::Stopped { reason, .. } => Some(*reason),
            _ => None,
        })
        .chain(stop.requested())
        .max();
    SweepOutcome { jobs, stopped }
}

/// Takes the job's lock, checks the folder again (another run may have finished it or
/// written another config meanwhile), then runs it; a panic becomes a failure.
fn run_locked(
    job: &PlannedJob,
    opts: &RunOptions,
    slot: usize,
    progress: &dyn Progress,
    stop: &StopSignal,
) -> JobOutcome {
    let lock = match JobLock::acquire(&job.dir) {
        Ok(l) => l,
        Err(LockError::Busy(h)) => {
            return JobOutcome::Busy(h.map_or("another process".into(), |h| h.to_string()))
        }
        // Unusable input, like a folder of another config: nothing of the job is touched.
        Err(e @ LockError::NotAFile { .. }) => return JobOutcome::Conflict(e.to_string()),
        Err(e) => return fail_job(&job.config, &job.dir, None, JobError::Lock(e)),
    };
    if let Some(h) = &lock.stale {
        progress.note(
            &job.config,
            &format!("took over the lock of a run that is gone ({h})"),
        );
    }
    match plan(std::slice::from_ref(&job.config), opts) {
        Ok(p) => {
            if let Some(s) = p.into_iter().next().and_then(|p| p.done) {
                return JobOutcome::Skipped(s);
            }
        }
        Err(e) => return JobOutcome::Conflict(e.to_string()),
    }
    if let Err(e) = check_job_files(&job.dir, opts) {
        return JobOutcome::Conflict(e);
    }
    let cfg = &job.config;
    let place = checkpoint::place(
        &job.dir,
        opts.checkpoint_dir.as_deref(),
        (&cfg.env, &cfg.algo, cfg.seed),
        &cfg.hash(),
    );
    // Under a shared --checkpoint-dir another sweep (another --out) may run this very job:
    // one writer per checkpoint too.
    let ckpt_lock = match &place.legacy {
        None => None,
        Some(_) => match JobLock::acquire(&place.dir) {
            Ok(l) => Some(l),
            Err(LockError::Busy(h)) => {
                let who = h.map_or("another process".into(), |h| h.to_string());
                return JobOutcome::Busy(format!(
                    "{who} (it holds the checkpoint {})",
                    place.dir.display()
                ));
            }
            Err(e @ LockError::NotAFile { .. }) => return JobOutcome::Conflict(e.to_string()),
            // A checkpoint folder that cannot be made at all: the job runs, and its first
            // checkpoint says that none could be written.
            Err(_) => None,
        },
    };
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        run_job(&job.config, &job.dir, &place, opts, slot, progress, stop)
    }))
    .unwrap_or_else(|panic| {
        let what = panic
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default();
        fail_job(&job.config, &job.dir, None, JobError::Panic(what))
    });
    drop(ckpt_lock);
    drop(lock);
    outcome
}
