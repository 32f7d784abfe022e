//! Progress reporting for `abq-bench run`: indicatif bars on a terminal (one for the
//! sweep, one per running job), plain periodic log lines otherwise, or nothing.

use crate::run::runner::{EpisodeEvent, JobOutcome, Phase, Progress};
use crate::sweep::config::{JobConfig, TrainBudget};
use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::Write;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// How to show progress.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Progress bars (stderr is a terminal).
    Bars,
    /// A log line per job start/end and every `interval` per running job.
    Lines,
    /// Nothing (the CLI's final summary lists failures).
    Quiet,
}

/// The CLI's progress reporter.
pub struct CliProgress {
    mode: Mode,
    multi: MultiProgress,
    sweep: ProgressBar,
    slots: Mutex<Vec<Option<(ProgressBar, Instant)>>>,
    interval: Duration,
    started: Instant,
}

impl CliProgress {
    /// A reporter for `workers` parallel jobs; `interval` paces the plain log lines.
    pub fn new(mode: Mode, workers: usize, interval: Duration) -> CliProgress {
        let multi = MultiProgress::with_draw_target(match mode {
            Mode::Bars => ProgressDrawTarget::stderr_with_hz(5),
            _ => ProgressDrawTarget::hidden(),
        });
        let sweep = multi.add(ProgressBar::new(0));
        sweep.set_style(
            ProgressStyle::with_template("{prefix:>12} [{bar:40.cyan/blue}] {pos}/{len} episodes  {elapsed_precise} elapsed, ETA {eta_precise}")
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        sweep.set_prefix("sweep");
        CliProgress {
            mode,
            multi,
            sweep,
            slots: Mutex::new(vec![None; workers.max(1)]),
            interval,
            started: Instant::now(),
        }
    }

    fn line(&self, text: String) {
        if self.mode == Mode::Lines {
            // A log line must never end a sweep: a closed or full stderr drops it.
            let _ = writeln!(
                std::io::stderr(),
                "[{:>7.1}s] {text}",
                self.started.elapsed().as_secs_f64()
            );
        }
    }

    /// Removes the bars (call before printing the final summary).
    pub fn finish(&self) {
        self.sweep.finish_and_clear();
        let _ = self.multi.clear();
    }
}

/// The episodes of `job` known before it runs: its training and test episodes, or under a
/// step budget one training episode (more are counted as they come) and its tests.
pub(super) fn episodes_known(job: &JobConfig) -> usize {
    match job.budget() {
        TrainBudget::Episodes(n) => n + job.test_episodes,
        TrainBudget::Steps(_) => 1 + job.test_episodes,
    }
}

impl Progress for CliProgress {
    fn sweep_started(&self, to_run: &[JobConfig], skipped: usize, total_episodes: u64) {
        self.sweep.set_length(total_episodes);
        self.line(format!(
            "{} jobs to run ({} already done, skipped), {} episodes in all",
            to_run.len(),
            skipped,
            total_episodes
        ));
    }

    fn job_started(&self, slot: usize, job: &JobConfig) {
        let bar = self.multi.add(ProgressBar::new(episodes_known(job) as u64));
        bar.set_style(
            ProgressStyle::with_template("{prefix:>40} {pos:>5}/{len:<5} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar.set_prefix(job.key());
        if let Ok(mut s) = self.slots.lock() {
            if let Some(x) = s.get_mut(slot) {
                *x = Some((bar, Instant::now()));
            }
        }
        self.line(format!("start {}", job.key()));
    }

    fn episode_done(&self, slot: usize, job: &JobConfig, e: &EpisodeEvent) {
        let EpisodeEvent {
            phase,
            episode,
            ret,
            moving_avg,
            steps_per_s,
        } = *e;
        self.sweep.inc(1);
        let phase_name = match phase {
            Phase::Train => "train",
            Phase::Test => "test",
        };
        let msg = format!("{phase_name} ep {episode:>5}  return {ret:>10.1}  avg100 {moving_avg:>10.1}  {steps_per_s:>7.0} steps/s");
        if let Ok(mut s) = self.slots.lock() {
            if let Some(Some((bar, last))) = s.get_mut(slot) {
                // A step budget's episodes are counted as they come: each training
                // episode after this run's first adds one to both bars.
                if phase == Phase::Train && job.train_steps.is_some() && bar.position() > 0 {
                    bar.inc_length(1);
                    self.sweep.inc_length(1);
                }
                bar.inc(1);
                bar.set_message(msg.clone());
                if self.mode == Mode::Lines && last.elapsed() >= self.interval {
                    *last = Instant::now();
                    self.line(format!("{} {msg}", job.key()));
                }
            }
        }
    }

    fn job_finished(&self, slot: usize, job: &JobConfig, outcome: &JobOutcome) {
        if let Ok(mut s) = self.slots.lock() {
            if let Some(x) = s.get_mut(slot) {
                if let Some((bar, _)) = x.take() {
                    bar.finish_and_clear();
                    self.multi.remove(&bar);
                }
            }
        }
        let text = match outcome {
            JobOutcome::Done(s) => format!(
                "done  {}: test mean {:.1} ± {:.1} over {} episodes, {:.0} s",
                job.key(),
                s.test_mean,
                s.test_std,
                s.test_returns.len(),
                s.wall_seconds
            ),
            JobOutcome::Failed(f) => format!("FAILED {}: {}", job.key(), f.error),
            JobOutcome::Stopped {
                episode,
                of,
                test_episode,
                tests_of,
                checkpoint,
                older_checkpoint,
                ..
            } => format!(
                "stopped {} at {}{}",
                job.key(),
                if let (Some(n), true) = (job.train_steps, episode < of) {
                    format!("episode {episode} (of a {n}-env-step budget)")
                } else if episode < of {
                    format!("episode {episode} of {of}")
                } else {
                    format!("test episode {test_episode} of {tests_of}")
                },
                match (checkpoint, older_checkpoint) {
                    (_, Some(at)) => format!(
                        ", checkpoint NOT updated: the one at {at} remains (the next run resumes from it)"
                    ),
                    (true, None) => ", checkpoint written".to_string(),
                    (false, None) => ", NO checkpoint (it will start over)".to_string(),
                }
            ),
            JobOutcome::Busy(who) => format!("busy {}: being run by {who}; skipped", job.key()),
            JobOutcome::Conflict(e) => format!("skipped {}: {e}", job.key()),
            JobOutcome::Skipped(_) | JobOutcome::NotStarted => return,
        };
        match (self.mode, outcome) {
            (Mode::Bars, _) => {
                let _ = self.multi.println(text);
            }
            (Mode::Lines, _) => self.line(text),
            // Quiet: the CLI lists failures once at the end.
            (Mode::Quiet, _) => {}
        }
    }

    fn note(&self, job: &JobConfig, text: &str) {
        let text = format!("{}: {text}", job.key());
        match self.mode {
            Mode::Bars => {
                let _ = self.multi.println(text);
            }
            Mode::Lines => self.line(text),
            // Even quiet runs say when a checkpoint is refused or a lock taken over.
            Mode::Quiet => {
                let _ = writeln!(std::io::stderr(), "note: {text}");
            }
        }
    }
}
