//! TensorBoard event files, one per job (`<job>/tb/events.out.tfevents.abq-bench`), so
//! `tensorboard --logdir results/...` shows every run's curves while it trains.
//!
//! The format is TFRecord framing of `tensorflow.Event` protocol buffers: per record a
//! little-endian u64 length, its masked CRC-32C, the bytes, their masked CRC-32C. The
//! events written are a file-version header and scalar summaries
//! (`Event{wall_time, step, summary{value{tag, simple_value}}}`), encoded by hand (a dozen
//! bytes of protobuf each) on the `crc32c` crate; a protobuf code generator and the
//! TensorFlow .proto files would be far more than the three messages need.
//!
//! The file is a function of the job's rows: on every start or resume it is rewritten
//! from the rows the checkpoint holds (so the steps a killed run logged after its last
//! checkpoint disappear, as they do from train.csv), then appended to and flushed after
//! every episode.

use crate::agent::kind::Family;
use crate::agent::{AgentKind, Metric};
use crate::results::{TestRow, TrainRow};
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// The folder of a job's event file.
pub const DIR: &str = "tb";
/// The event file's name (TensorBoard reads files whose name contains "tfevents").
pub const FILE: &str = "events.out.tfevents.abq-bench";

fn masked_crc(bytes: &[u8]) -> u32 {
    let c = crc32c::crc32c(bytes);
    (c.rotate_right(15)).wrapping_add(0xa282_ead8)
}

fn varint(out: &mut Vec<u8>, mut v: u64) {
    while v >= 0x80 {
        out.push((v as u8) | 0x80);
        v >>= 7;
    }
    out.push(v as u8);
}

/// A length-delimited field `field` holding `bytes`.
fn bytes_field(out: &mut Vec<u8>, field: u32, bytes: &[u8]) {
    varint(out, u64::from(field << 3 | 2));
    varint(out, bytes.len() as u64);
    out.extend_from_slice(bytes);
}

/// `Event{wall_time = 1 (double), step = 2 (int64)}` followed by `rest`.
fn event(wall_time: f64, step: i64, rest: &[u8]) -> Vec<u8> {
    let mut e = Vec::with_capacity(24 + rest.len());
    e.push(1 << 3 | 1);
    e.extend_from_slice(&wall_time.to_le_bytes());
    e.push(2 << 3);
    varint(&mut e, step as u64);
    e.extend_from_slice(rest);
    e
}

/// The `Event` of one scalar: `summary = 5 { value = 1 { tag = 1, simple_value = 2 } }`.
pub fn scalar_event(wall_time: f64, step: i64, tag: &str, value: f32) -> Vec<u8> {
    let mut v = Vec::with_capacity(tag.len() + 8);
    bytes_field(&mut v, 1, tag.as_bytes());
    v.push(2 << 3 | 5);
    v.extend_from_slice(&value.to_le_bytes());
    let mut summary = Vec::with_capacity(v.len() + 2);
    bytes_field(&mut summary, 1, &v);
    let mut rest = Vec::with_capacity(summary.len() + 2);
    bytes_field(&mut rest, 5, &summary);
    event(wall_time, step, &rest)
}

/// The first event of a file: `file_version = 3 "brain.Event:2"`.
pub fn version_event(wall_time: f64) -> Vec<u8> {
    let mut rest = Vec::new();
    bytes_field(&mut rest, 3, b"brain.Event:2");
    event(wall_time, 0, &rest)
}

/// One TFRecord around `data`.
pub fn record(out: &mut Vec<u8>, data: &[u8]) {
    let len = (data.len() as u64).to_le_bytes();
    out.extend_from_slice(&len);
    out.extend_from_slice(&masked_crc(&len).to_le_bytes());
    out.extend_from_slice(data);
    out.extend_from_slice(&masked_crc(data).to_le_bytes());
}

/// The tags of a job: CleanRL's names for the training curves, SB3's for the evaluation.
#[derive(Debug, Clone, Copy)]
pub struct Tags {
    /// `charts/epsilon` (branching agents) or `charts/exploration_noise` (DDPG, TD3).
    pub exploration: &'static str,
    /// `losses/td_loss` or `losses/qf_loss` (the critics' loss).
    pub loss: &'static str,
    /// `losses/q_values` or `losses/qf1_values` (mean Q of the minibatch).
    pub q: &'static str,
}

impl Tags {
    /// The tags for an agent kind.
    pub fn of(kind: AgentKind) -> Tags {
        match kind.family() {
            Family::CriticOnly => Tags {
                exploration: "charts/epsilon",
                loss: "losses/td_loss",
                q: "losses/q_values",
            },
            Family::ActorCritic => Tags {
                exploration: "charts/exploration_noise",
                loss: "losses/qf_loss",
                q: "losses/qf1_values",
            },
        }
    }
}

/// The events of one training episode, against the env step at its end.
pub fn train_events(out: &mut Vec<u8>, tags: Tags, epoch: f64, row: &TrainRow) {
    let (wall, step) = (epoch + row.wall_seconds, row.env_steps as i64);
    let mut put = |tag: &str, v: f64| record(out, &scalar_event(wall, step, tag, v as f32));
    put("charts/episodic_return", row.ret);
    put("charts/episodic_length", row.length as f64);
    put(
        "charts/SPS",
        row.env_steps as f64 / row.wall_seconds.max(1e-9),
    );
    put(tags.exploration, row.exploration);
    if let Some(l) = row.loss {
        put(tags.loss, l);
    }
    if let Some(q) = row.mean_q {
        put(tags.q, q);
    }
    // The agent's own metrics, under tags their column names give.
    for (name, v) in &row.metrics {
        if let Some(v) = v {
            put(&Metric::tag_of(name), *v);
        }
    }
}

/// The greedy test phase's result (SB3's EvalCallback names), at the last training step.
pub fn test_events(out: &mut Vec<u8>, epoch: f64, wall: f64, env_steps: u64, tests: &[TestRow]) {
    if tests.is_empty() {
        return;
    }
    let n = tests.len() as f64;
    let mean = tests.iter().map(|t| t.ret).sum::<f64>() / n;
    let len = tests.iter().map(|t| t.length as f64).sum::<f64>() / n;
    let step = env_steps as i64;
    record(
        out,
        &scalar_event(epoch + wall, step, "eval/mean_reward", mean as f32),
    );
    record(
        out,
        &scalar_event(epoch + wall, step, "eval/mean_ep_length", len as f32),
    );
}

/// A job's event file, open for appending.
pub struct Board {
    path: PathBuf,
    file: BufWriter<File>,
    tags: Tags,
    /// Unix time at which the job's wall clock read 0 (this run's start minus the wall
    /// time of earlier runs).
    epoch: f64,
    buf: Vec<u8>,
}

fn now_unix() -> f64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
}

impl Board {
    /// (Re)writes `job_dir/tb/` from `rows` (the training rows so far) and opens it for
    /// the episodes to come. `wall_before`: the job's wall seconds before this run.
    pub fn open(
        job_dir: &Path,
        kind: AgentKind,
        rows: &[TrainRow],
        wall_before: f64,
    ) -> io::Result<Board> {
        // Errors name the folder or file they are about.
        let named = |p: &Path| {
            let p = p.display().to_string();
            move |e: io::Error| io::Error::new(e.kind(), format!("{p}: {e}"))
        };
        let dir = job_dir.join(DIR);
        crate::fsafe::ensure_dir(&dir).map_err(named(&dir))?;
        let path = dir.join(FILE);
        let tags = Tags::of(kind);
        let epoch = now_unix() - wall_before;
        let mut buf = Vec::with_capacity(64 * (rows.len() + 1));
        record(&mut buf, &version_event(epoch));
        for r in rows {
            train_events(&mut buf, tags, epoch, r);
        }
        // The committed temp file is the one appended to: the name is never opened again,
        // so nothing planted there meanwhile is written through.
        let file = crate::fsafe::AtomicFile::create(&path)
            .and_then(|mut tmp| tmp.write_all(&buf).and_then(|()| tmp.commit()))
            .map_err(named(&path))?;
        buf.clear();
        Ok(Board {
            path,
            file: BufWriter::new(file),
            tags,
            epoch,
            buf,
        })
    }

    /// Appends one training episode and flushes.
    pub fn train_episode(&mut self, row: &TrainRow) -> io::Result<()> {
        self.buf.clear();
        train_events(&mut self.buf, self.tags, self.epoch, row);
        self.file.write_all(&self.buf)?;
        self.file.flush()
    }

    /// Appends the test phase's mean and flushes.
    pub fn tests_done(&mut self, wall: f64, env_steps: u64, tests: &[TestRow]) -> io::Result<()> {
        self.buf.clear();
        test_events(&mut self.buf, self.epoch, wall, env_steps, tests);
        self.file.write_all(&self.buf)?;
        self.file.flush()
    }

    /// The event file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// Why the event files of a results folder could not all be written.
#[derive(Debug, thiserror::Error)]
pub enum BackfillError {
    /// The folder, or a job's train.csv or test.csv, cannot be read.
    #[error("{0}")]
    Results(crate::results::ResultsError),
    /// A finished job whose files name no algorithm kind of ours.
    #[error("{dir}: unknown algorithm kind")]
    UnknownKind {
        /// The job's folder.
        dir: String,
    },
    /// The event file cannot be made or written (the message names it).
    #[error("{0}")]
    Open(io::Error),
    /// Appending the test phase failed.
    #[error("{dir}/{DIR}: {error}")]
    Write {
        /// The job's folder.
        dir: String,
        /// What failed.
        error: io::Error,
    },
}

/// Writes `<job>/tb/` for every finished job under `root` from its train.csv and
/// test.csv: for results made before the event files existed, or committed without them
/// (they are not in git). Returns the event files written; a job whose files cannot be
/// read is an error naming it, and nothing of the other jobs is lost.
pub fn write_from_results(root: &Path) -> Result<Vec<PathBuf>, BackfillError> {
    use crate::results::{self, JobStatus};
    let mut written = Vec::new();
    for job in results::scan(root).map_err(BackfillError::Results)? {
        let JobStatus::Done(summary) = &job.status else {
            continue;
        };
        let where_ = || job.dir.display().to_string();
        let kind = job
            .kind
            .ok_or_else(|| BackfillError::UnknownKind { dir: where_() })?;
        let rows = job.train_rows().map_err(BackfillError::Results)?;
        let tests: Vec<TestRow> =
            results::read_csv(&job.dir.join("test.csv")).map_err(BackfillError::Results)?;
        let wall = rows.last().map_or(summary.wall_seconds, |r| r.wall_seconds);
        let mut board = Board::open(&job.dir, kind, &rows, wall).map_err(BackfillError::Open)?;
        board
            .tests_done(summary.wall_seconds, summary.env_steps, &tests)
            .map_err(|error| BackfillError::Write {
                dir: where_(),
                error,
            })?;
        written.push(board.path().to_path_buf());
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc32c_and_its_mask_match_tensorflow() {
        // CRC-32C check value of "123456789" (RFC 3720), and TensorFlow's mask of it.
        assert_eq!(crc32c::crc32c(b"123456789"), 0xe306_9283);
        let c: u32 = 0xe306_9283;
        assert_eq!(
            masked_crc(b"123456789"),
            c.rotate_right(15).wrapping_add(0xa282_ead8)
        );
    }

    #[test]
    fn a_scalar_event_is_the_protobuf_tensorflow_writes() {
        // Event{wall_time: 1.5, step: 300, summary{value{tag: "a/b", simple_value: 2.0}}},
        // bytes as `tf.compat.v1.Event(...).SerializeToString()` gives them.
        let e = scalar_event(1.5, 300, "a/b", 2.0);
        let mut want = vec![0x09];
        want.extend_from_slice(&1.5f64.to_le_bytes());
        want.extend_from_slice(&[0x10, 0xac, 0x02]);
        want.extend_from_slice(&[0x2a, 0x0c, 0x0a, 0x0a, 0x0a, 0x03, b'a', b'/', b'b', 0x15]);
        want.extend_from_slice(&2.0f32.to_le_bytes());
        assert_eq!(e, want);
        let mut r = Vec::new();
        record(&mut r, &e);
        assert_eq!(r.len(), 8 + 4 + e.len() + 4);
        assert_eq!(&r[..8], &(e.len() as u64).to_le_bytes());
    }
}
