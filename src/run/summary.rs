//! What a run of a sweep came to: its jobs counted by outcome, the stopped ones that
//! re-running will not resume, and the episodes left.

use super::runner::{JobOutcome, SweepOutcome, STALL_LIMIT};

/// Why a stopped job will not resume by re-running the same command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stuck {
    /// Its checkpoint could not be written: it starts over next time.
    NoCheckpoint {
        /// Training episodes done.
        episode: usize,
        /// Training episodes of the job.
        of: usize,
    },
    /// It finished no episode in `runs` runs in a row ([`STALL_LIMIT`] or more).
    Stalled {
        /// Runs in a row without progress.
        runs: u32,
    },
}

impl Stuck {
    /// Whether (and why) the job of `outcome` is stuck; `None` for every other outcome.
    pub fn of(outcome: &JobOutcome) -> Option<Stuck> {
        match outcome {
            JobOutcome::Stopped {
                episode,
                of,
                checkpoint: false,
                ..
            } => Some(Stuck::NoCheckpoint {
                episode: *episode,
                of: *of,
            }),
            JobOutcome::Stopped { stalled_runs, .. } if *stalled_runs >= STALL_LIMIT => {
                Some(Stuck::Stalled {
                    runs: *stalled_runs,
                })
            }
            _ => None,
        }
    }
}

/// A sweep outcome's jobs counted by kind.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Tally {
    /// Trained and tested in this run.
    pub done: usize,
    /// Already done.
    pub skipped: usize,
    /// Failed.
    pub failed: usize,
    /// Stopped with work left (the stuck ones included).
    pub stopped: usize,
    /// Not started: the sweep was stopped first.
    pub not_started: usize,
    /// Held by another run, or another config's job in the folder.
    pub busy: usize,
    /// Jobs refused for what their folder holds (another config's job, a lock or result
    /// file that is a symlink, a FIFO or a folder): counted in `busy` too.
    pub refused: usize,
    /// Stopped jobs that re-running as is will not resume ([`Stuck`]).
    pub stuck: usize,
    /// Training episodes left in the stopped jobs.
    pub train_left: usize,
    /// Test episodes left in the stopped jobs.
    pub test_left: usize,
}

impl Tally {
    /// Counts the jobs of `outcome`.
    pub fn of(outcome: &SweepOutcome) -> Tally {
        let mut t = Tally::default();
        for (_, o) in &outcome.jobs {
            match o {
                JobOutcome::Done(_) => t.done += 1,
                JobOutcome::Skipped(_) => t.skipped += 1,
                JobOutcome::Failed(_) => t.failed += 1,
                JobOutcome::Stopped {
                    episode,
                    of,
                    test_episode,
                    tests_of,
                    ..
                } => {
                    t.stopped += 1;
                    t.train_left += of.saturating_sub(*episode);
                    t.test_left += tests_of.saturating_sub(*test_episode);
                }
                JobOutcome::NotStarted => t.not_started += 1,
                JobOutcome::Busy(_) => t.busy += 1,
                JobOutcome::Conflict(_) => {
                    t.busy += 1;
                    t.refused += 1;
                }
            }
            if Stuck::of(o).is_some() {
                t.stuck += 1;
            }
        }
        t
    }

    /// Jobs with work left: stopped or not started.
    pub fn left(&self) -> usize {
        self.stopped + self.not_started
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::runner::StopReason;

    fn stopped(episode: usize, checkpoint: bool, stalled_runs: u32) -> JobOutcome {
        JobOutcome::Stopped {
            reason: StopReason::TimeBudget,
            episode,
            of: 10,
            test_episode: 0,
            tests_of: 4,
            checkpoint,
            older_checkpoint: None,
            stalled_runs,
        }
    }

    #[test]
    fn stopped_jobs_count_their_episodes_left_and_the_stuck_ones() {
        let outcome = SweepOutcome {
            jobs: vec![
                ("a".into(), stopped(3, true, 0)),
                ("b".into(), stopped(5, false, 0)),
                ("c".into(), stopped(0, true, STALL_LIMIT)),
                ("d".into(), JobOutcome::NotStarted),
                ("e".into(), JobOutcome::Busy("pid 1".into())),
            ],
            stopped: Some(StopReason::TimeBudget),
        };
        let t = Tally::of(&outcome);
        assert_eq!((t.stopped, t.stuck, t.not_started, t.busy), (3, 2, 1, 1));
        assert_eq!((t.train_left, t.test_left, t.left()), (7 + 5 + 10, 12, 4));
        assert_eq!(
            Stuck::of(&outcome.jobs[1].1),
            Some(Stuck::NoCheckpoint { episode: 5, of: 10 })
        );
        assert_eq!(
            Stuck::of(&outcome.jobs[2].1),
            Some(Stuck::Stalled { runs: STALL_LIMIT })
        );
        assert_eq!(Stuck::of(&outcome.jobs[0].1), None);
    }
}
