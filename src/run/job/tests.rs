//! The job state machine driven in-process with the fake env and agent
//! ([`crate::run::fakes`]): stops at every phase boundary and resumes, budgets spent before
//! the first episode, the test phase resumed, stalled runs counted.

use super::*;
use crate::env::ModelSource;
use crate::results::job_dir;
use crate::run::fakes::{Calls, Fakes};
use crate::run::runner::StopReason::*;
use std::sync::Mutex;

const TRAIN: usize = 4;
const TEST: usize = 3;

/// The job of these tests: `TRAIN` training and `TEST` test episodes.
fn job() -> JobConfig {
    crate::run::fakes::job(TRAIN, TEST)
}

/// What a run told its progress receiver.
#[derive(Default)]
struct Heard {
    notes: Mutex<Vec<String>>,
    episodes: Mutex<Vec<(runner::Phase, usize)>>,
}

impl Progress for Heard {
    fn episode_done(&self, _slot: usize, _job: &JobConfig, e: &EpisodeEvent) {
        self.episodes.lock().unwrap().push((e.phase, e.episode));
    }
    fn note(&self, _job: &JobConfig, text: &str) {
        self.notes.lock().unwrap().push(text.to_string());
    }
}

impl Heard {
    fn notes(&self) -> Vec<String> {
        self.notes.lock().unwrap().clone()
    }
    fn episodes(&self) -> Vec<(runner::Phase, usize)> {
        self.episodes.lock().unwrap().clone()
    }
}

/// One test's results root, the fakes its runs share, and the job's folder.
struct Bench {
    _tmp: tempfile::TempDir,
    out: PathBuf,
    fakes: Fakes,
    cfg: JobConfig,
}

impl Bench {
    fn new() -> Bench {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("out");
        Bench {
            _tmp: tmp,
            out,
            fakes: Fakes::default(),
            cfg: job(),
        }
    }

    fn dir(&self) -> PathBuf {
        job_dir(&self.out, &self.cfg.env, &self.cfg.algo, self.cfg.seed)
    }

    fn ckpt(&self) -> PathBuf {
        self.dir().join("checkpoint")
    }

    /// One run of the job (as the pool would start it, its lock aside), with at most
    /// `max_episodes` episodes and `stop` polled between them; its outcome, and what it
    /// said.
    fn run(&self, max_episodes: Option<usize>, stop: &StopSignal) -> (JobOutcome, Heard) {
        let mut opts = RunOptions::new(self.out.clone(), ModelSource::Embedded);
        opts.save_weights = true;
        opts.tensorboard = false;
        opts.checkpoint_every = None;
        opts.max_episodes = max_episodes;
        let (cfg, dir) = (&self.cfg, self.dir());
        std::fs::create_dir_all(&dir).unwrap();
        let place = checkpoint::place(&dir, None, (&cfg.env, &cfg.algo, cfg.seed), &cfg.hash());
        let heard = Heard::default();
        let o = run_job_with(&self.fakes, cfg, &dir, &place, &opts, 0, &heard, stop);
        let calls = self.fakes.calls();
        // The agent's contract held, whatever the run did: checkpoints only between
        // episodes, episodes ended in order.
        assert_eq!(calls.save_state_refused, 0, "{calls:?}");
        assert_eq!(calls.end_episode_out_of_order, 0, "{calls:?}");
        (o, heard)
    }

    /// A run without a stop.
    fn run_free(&self, max_episodes: Option<usize>) -> JobOutcome {
        self.run(max_episodes, &StopSignal::new()).0
    }

    /// Runs until the job is done.
    fn finish(&self) {
        let o = self.run_free(None);
        assert!(matches!(o, JobOutcome::Done(_)), "{o:?}");
        assert!(!self.ckpt().exists(), "a done job keeps no checkpoint");
    }

    /// train.csv without its wall-clock column, test.csv, and the saved agent.
    fn files(&self) -> (String, String, Vec<u8>) {
        let dir = self.dir();
        let train = crate::run::fakes::train_csv_without_wall(&dir);
        (
            train,
            std::fs::read_to_string(dir.join("test.csv")).unwrap(),
            std::fs::read(dir.join("agent.safetensors")).unwrap(),
        )
    }

    fn manifest(&self) -> checkpoint::Manifest {
        checkpoint::read_manifest(&self.ckpt()).unwrap().unwrap()
    }
}

/// The files of the job run once without a stop.
fn uninterrupted() -> (String, String, Vec<u8>) {
    let b = Bench::new();
    b.finish();
    b.files()
}

/// The (training, test) episodes a stopped outcome says are done, checking that it is a
/// stop for `reason` with a checkpoint.
fn stopped_at(o: &JobOutcome, reason: StopReason) -> (usize, usize) {
    match o {
        JobOutcome::Stopped {
            reason: r,
            episode,
            of: TRAIN,
            test_episode,
            tests_of: TEST,
            checkpoint: true,
            older_checkpoint: None,
            ..
        } if *r == reason => (*episode, *test_episode),
        other => panic!("expected a stop for {reason:?} with a checkpoint, got {other:?}"),
    }
}

fn stalled(o: &JobOutcome) -> u32 {
    match o {
        JobOutcome::Stopped { stalled_runs, .. } => *stalled_runs,
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_fakes_make_every_stream_count() {
    // Returns that differ from episode to episode and from seed to seed: the rows carry
    // the streams, so a stream put back wrong on resume would show.
    let (train, test, agent) = uninterrupted();
    assert_eq!(train.lines().count(), TRAIN + 1, "{train}");
    assert_eq!(test.lines().count(), TEST + 1, "{test}");
    let rets = |csv: &str| -> Vec<String> {
        let col = csv
            .lines()
            .next()
            .unwrap()
            .split(',')
            .position(|c| c == "return")
            .unwrap();
        csv.lines()
            .skip(1)
            .map(|l| l.split(',').nth(col).unwrap().to_string())
            .collect()
    };
    let (r, t) = (rets(&train), rets(&test));
    assert!(r.windows(2).all(|w| w[0] != w[1]), "{r:?}");
    assert!(t.windows(2).all(|w| w[0] != w[1]), "{t:?}");
    // The same job again: the same files (the fakes are deterministic).
    assert_eq!(uninterrupted(), (train, test, agent));
}

#[test]
fn a_stop_at_any_episode_boundary_then_a_resume_gives_the_uninterrupted_files() {
    let whole = uninterrupted();
    // k episodes, then a stop: after training episode k (k < TRAIN), at the boundary
    // between the phases (k = TRAIN, no test episode yet) and inside the test phase.
    for k in 1..TRAIN + TEST {
        let b = Bench::new();
        let (ep, test_ep) = stopped_at(&b.run_free(Some(k)), EpisodeBudget);
        assert_eq!(
            (ep, test_ep),
            (k.min(TRAIN), k.saturating_sub(TRAIN)),
            "k = {k}"
        );
        let m = b.manifest();
        assert_eq!(m.episode, k.min(TRAIN));
        assert_eq!(
            m.test.as_ref().map(|t| t.episode),
            (k >= TRAIN).then(|| k - TRAIN)
        );
        b.finish();
        assert_eq!(b.files(), whole, "stopped after {k} episodes");
    }
}

#[test]
fn stopped_after_every_episode_a_job_still_ends_in_the_uninterrupted_files() {
    let b = Bench::new();
    let mut positions = Vec::new();
    loop {
        match b.run_free(Some(1)) {
            JobOutcome::Done(_) => break,
            o => positions.push(stopped_at(&o, EpisodeBudget)),
        }
        assert!(positions.len() <= TRAIN + TEST, "{positions:?}");
    }
    // The last test episode ends the job, so it leaves no stop behind.
    assert_eq!(positions, [(1, 0), (2, 0), (3, 0), (4, 0), (4, 1), (4, 2)]);
    assert_eq!(b.files(), uninterrupted());
}

#[test]
fn a_time_budget_spent_before_the_first_episode_still_finishes_one_in_every_run() {
    // The progress rule: a budget, however short, lets every run finish one episode, in
    // either phase, so re-running under it always ends the job.
    let b = Bench::new();
    let mut runs = 0;
    loop {
        runs += 1;
        let (o, heard) = b.run(None, &StopSignal::with_budget(Duration::ZERO));
        assert_eq!(
            heard.episodes().len(),
            1,
            "run {runs}: {:?}",
            heard.episodes()
        );
        if matches!(o, JobOutcome::Done(_)) {
            break;
        }
        let (ep, test_ep) = stopped_at(&o, TimeBudget);
        assert_eq!(ep + test_ep, runs, "each run one episode further");
        assert_eq!(stalled(&o), 0);
    }
    assert_eq!(runs, TRAIN + TEST);
    assert_eq!(b.files(), uninterrupted());
}

#[test]
fn a_resume_in_the_test_phase_trains_no_more_and_continues_at_the_next_test_episode() {
    let b = Bench::new();
    assert_eq!(
        stopped_at(&b.run_free(Some(TRAIN + 1)), EpisodeBudget),
        (TRAIN, 1)
    );
    // The test phase's files are tagged with both positions.
    let m = b.manifest();
    let names: Vec<&str> = m.files.iter().map(|f| f.name.as_str()).collect();
    let tag = format!("{TRAIN}-test-1");
    let want = [
        format!("state-{tag}.safetensors"),
        format!("replay-{tag}.bin"),
        format!("train-{tag}.csv"),
        format!("test-{tag}.csv"),
    ];
    assert_eq!(names, want.iter().map(String::as_str).collect::<Vec<_>>());
    b.fakes.reset_calls();
    let (o, heard) = b.run(None, &StopSignal::new());
    assert!(matches!(o, JobOutcome::Done(_)), "{o:?}");
    let c = b.fakes.calls();
    // One env and agent, the agent's state read back; no training step at all, only
    // greedy actions, for the two test episodes left.
    assert_eq!((c.envs, c.agents, c.load_state), (1, 1, 1), "{c:?}");
    assert_eq!(
        (c.act_explore, c.observe, c.update, c.end_episode),
        (0, 0, 0, 0),
        "{c:?}"
    );
    assert!(c.act_greedy >= 2 * 2, "{c:?}");
    assert_eq!(
        heard.episodes(),
        [(runner::Phase::Test, 1), (runner::Phase::Test, 2)]
    );
    assert!(
        heard
            .notes()
            .iter()
            .any(|n| n.starts_with(&format!("resuming at test episode 1 of {TEST}"))),
        "{:?}",
        heard.notes()
    );
    assert_eq!(b.files(), uninterrupted());
}

#[test]
fn runs_that_finish_no_episode_count_their_stalls_and_one_that_does_clears_them() {
    let b = Bench::new();
    let signal = || {
        let s = StopSignal::new();
        s.request(Terminated);
        s
    };
    // A fresh job stopped at once: a checkpoint of the start, one stall counted.
    let (o, _) = b.run(None, &signal());
    assert_eq!((stopped_at(&o, Terminated), stalled(&o)), ((0, 0), 1));
    // Again and again: the count grows to the limit, in the manifest too.
    for n in 2..=STALL_LIMIT {
        let (o, _) = b.run(None, &signal());
        assert_eq!((stopped_at(&o, Terminated), stalled(&o)), ((0, 0), n));
    }
    assert_eq!(b.manifest().stalled_runs, STALL_LIMIT);
    // A run that finishes an episode clears it.
    let o = b.run_free(Some(1));
    assert_eq!((stopped_at(&o, EpisodeBudget), stalled(&o)), ((1, 0), 0));
    assert_eq!(b.manifest().stalled_runs, 0);
    // A stall after that leaves the checkpoint's data as they are: only its manifest
    // counts the stall.
    let before = b.manifest().files;
    let (o, _) = b.run(None, &signal());
    assert_eq!((stopped_at(&o, Terminated), stalled(&o)), ((1, 0), 1));
    assert_eq!(b.manifest().files, before);
    assert_eq!(b.manifest().stalled_runs, 1);
    // And the job still ends in the uninterrupted files.
    b.finish();
    assert_eq!(b.files(), uninterrupted());
}

#[test]
fn each_phase_runs_on_a_fresh_env_and_the_job_makes_one_agent() {
    let b = Bench::new();
    b.finish();
    let c = b.fakes.calls();
    assert_eq!(
        Calls {
            envs: 2,
            agents: 1,
            load_state: 0,
            ..c.clone()
        },
        c
    );
    // A checkpoint is taken only when stopping (checkpoint_every is off here).
    assert_eq!(c.save_state, 0, "{c:?}");
    // Every training step observed and updated once; the test phase only acts greedily.
    assert_eq!(c.observe, c.update);
    assert_eq!(c.observe, c.act_explore);
    assert_eq!(c.end_episode, TRAIN);
}

#[test]
fn terminated_steps_reach_the_agent_as_terminal_and_truncated_ones_do_not() {
    // The fake env ends each episode after 2 to 5 steps: terminated before its limit of
    // TIME_LIMIT steps, truncated at it. So the terminal transitions the agent is told of
    // are exactly the training episodes shorter than the limit (`ignore-terminated`, the
    // planted change that bootstraps through every fall, fails this).
    let b = Bench::new();
    b.finish();
    let (train, _, _) = b.files();
    let header: Vec<&str> = train.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|c| *c == "length").unwrap();
    let lengths: Vec<usize> = train
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(col).unwrap().parse().unwrap())
        .collect();
    let terminated = lengths
        .iter()
        .filter(|&&l| l < crate::run::fakes::TIME_LIMIT)
        .count();
    assert!(
        terminated > 0 && terminated < lengths.len(),
        "the fake's episodes both terminate and truncate: {lengths:?}"
    );
    assert_eq!(
        b.fakes.calls().observe_terminated,
        terminated,
        "{lengths:?}"
    );
}
