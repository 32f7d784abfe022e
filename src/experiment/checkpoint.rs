//! Mid-job checkpoints: the whole state of a training job at an episode boundary, so that
//! a job stopped (time budget, SIGTERM, Ctrl-C, kill -9) and resumed ends with exactly the
//! files an uninterrupted run writes.
//!
//! A checkpoint is a folder (by default `<job>/checkpoint/`) holding
//! - `state-<ep>.safetensors`: online and target networks, optimiser moments and step
//!   counts, the agent's counters and schedule positions (metadata);
//! - `replay-<ep>.bin`: the filled part of the replay buffer and its ring position
//!   ([`ReplayBuffer::write_to`]'s layout);
//! - `train-<ep>.csv`: the train.csv rows so far;
//! - `checkpoint.json`: the manifest, written last (temp file, fsync, rename), so it is the
//!   commit point: the job's config hash, the binary's version and build id, the episode
//!   and step counters, both RNG streams (the run loop's: exploration, sampling, target
//!   noise; the env's: reset noise), and each file's size and CRC-32.
//!
//! A manifest that does not parse, names another config, job or binary, or whose files do
//! not match their sizes and checksums is refused with the file and the reason; the job
//! then starts from scratch. Only one checkpoint is kept: a new one replaces the old.
//!
//! [`ReplayBuffer::write_to`]: crate::agent::replay::ReplayBuffer::write_to

use super::config::JobConfig;
use crate::agent::Agent;
use crate::results::{self, TrainRow};
use crate::rng::RngState;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::io::{BufReader, BufWriter, Read, Write};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::{Instant, SystemTime, UNIX_EPOCH};

/// Name of the manifest inside a checkpoint folder.
pub const MANIFEST: &str = "checkpoint.json";
const FORMAT: u32 = 1;

/// A checkpoint that cannot be written or is refused; names the file and the reason.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {message}")]
pub struct CheckpointError {
    /// The file concerned.
    pub path: String,
    /// What is wrong.
    pub message: String,
}

fn err(path: &Path, message: impl Into<String>) -> CheckpointError {
    CheckpointError {
        path: path.display().to_string(),
        message: message.into(),
    }
}

/// One data file of a checkpoint.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FileEntry {
    /// File name inside the checkpoint folder.
    pub name: String,
    /// Its size in bytes.
    pub bytes: u64,
    /// CRC-32 of its content, hex (a checksum against torn or corrupted files; SHA-256
    /// at this machine's ~300 MB/s would add 10 s to a 3 GB Humanoid buffer).
    pub crc32: String,
}

/// The manifest (`checkpoint.json`).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// Layout version of the checkpoint.
    pub format: u32,
    /// abq-bench version that wrote it.
    pub abq_bench_version: String,
    /// sha256 of the executable that wrote it (another build may round differently).
    pub build_id: String,
    /// `env/algo/seed-k`.
    pub job: String,
    /// Hash of the job's resolved config.
    pub config_hash: String,
    /// Training episodes done (the next one to run).
    pub episode: usize,
    /// Training env steps done.
    pub env_steps: u64,
    /// Wall-clock seconds the job had run when the checkpoint was taken.
    pub wall_seconds: f64,
    /// When it was written (seconds since the Unix epoch).
    pub written_unix: u64,
    /// The run loop's RNG (exploration, minibatch sampling, target-policy noise).
    pub rng: RngState,
    /// The training env's reset-noise RNG.
    pub env_rng: RngState,
    /// The data files.
    pub files: Vec<FileEntry>,
}

/// What a resumed job continues from (the agent itself is restored in place).
pub struct Resumed {
    /// The manifest.
    pub manifest: Manifest,
    /// The train.csv rows so far.
    pub rows: Vec<TrainRow>,
    /// The run loop's RNG.
    pub rng: ChaCha8Rng,
    /// The training env's reset-noise RNG.
    pub env_rng: ChaCha8Rng,
}

/// The state of a job to checkpoint, besides the agent.
pub struct JobState<'a> {
    /// Training episodes done.
    pub episode: usize,
    /// Training env steps done.
    pub env_steps: u64,
    /// Wall seconds of the job so far.
    pub wall_seconds: f64,
    /// train.csv rows so far.
    pub rows: &'a [TrainRow],
    /// The run loop's RNG.
    pub rng: &'a ChaCha8Rng,
    /// The training env's reset-noise RNG.
    pub env_rng: &'a ChaCha8Rng,
}

/// Size and time of one checkpoint write.
#[derive(Debug, Clone, Copy)]
pub struct Written {
    /// Bytes of all files.
    pub bytes: u64,
    /// Seconds the write took (fsyncs included).
    pub seconds: f64,
}

/// sha256 of the running executable, computed once: the build id of checkpoints.
pub fn build_id() -> &'static str {
    static ID: OnceLock<String> = OnceLock::new();
    ID.get_or_init(|| {
        std::env::current_exe()
            .ok()
            .and_then(|p| std::fs::File::open(p).ok())
            .and_then(|f| {
                let mut h = Sha256::new();
                std::io::copy(&mut BufReader::new(f), &mut h).ok()?;
                Some(hex(&h.finalize()))
            })
            .unwrap_or_else(|| "unknown".into())
    })
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// The checkpoint folder of a job: `<job dir>/checkpoint`, or `<root>/<env>/<algo>/seed-k`
/// under `--checkpoint-dir`.
pub fn dir_for(job_dir: &Path, root: Option<&Path>, cfg: &JobConfig) -> PathBuf {
    match root {
        Some(r) => results::job_dir(r, &cfg.env, &cfg.algo, cfg.seed),
        None => job_dir.join("checkpoint"),
    }
}

/// Counts and hashes what passes through.
struct Hashing<T> {
    inner: T,
    hash: crc32fast::Hasher,
    bytes: u64,
}

impl<T> Hashing<T> {
    fn new(inner: T) -> Self {
        Hashing {
            inner,
            hash: crc32fast::Hasher::new(),
            bytes: 0,
        }
    }
}

fn crc_hex(h: crc32fast::Hasher) -> String {
    format!("{:08x}", h.finalize())
}

impl<W: Write> Write for Hashing<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let n = self.inner.write(buf)?;
        self.hash.update(&buf[..n]);
        self.bytes += n as u64;
        Ok(n)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

impl<R: Read> Read for Hashing<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.hash.update(&buf[..n]);
        self.bytes += n as u64;
        Ok(n)
    }
}

/// Writes one data file durably (temp, fsync, rename) and returns its entry.
fn write_file(
    dir: &Path,
    name: String,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<FileEntry, CheckpointError> {
    let path = dir.join(&name);
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let io = |e: std::io::Error| err(&path, e.to_string());
    let file = std::fs::File::create(&tmp).map_err(io)?;
    let mut w = Hashing::new(BufWriter::with_capacity(1 << 20, file));
    fill(&mut w).map_err(io)?;
    w.flush().map_err(io)?;
    let Hashing { inner, hash, bytes } = w;
    let file = inner.into_inner().map_err(|e| io(e.into_error()))?;
    file.sync_all().map_err(io)?;
    drop(file);
    std::fs::rename(&tmp, &path).map_err(io)?;
    Ok(FileEntry {
        name,
        bytes,
        crc32: crc_hex(hash),
    })
}

/// Writes a checkpoint of `agent` and `job` into `dir`, replacing the one there.
pub fn write(
    dir: &Path,
    cfg: &JobConfig,
    job: &JobState,
    agent: &dyn Agent,
) -> Result<Written, CheckpointError> {
    let started = Instant::now();
    std::fs::create_dir_all(dir).map_err(|e| err(dir, e.to_string()))?;
    let ep = job.episode;
    let state = agent
        .save_state()
        .map_err(|e| err(&dir.join(format!("state-{ep}.safetensors")), e.to_string()))?;
    let files = vec![
        write_file(dir, format!("state-{ep}.safetensors"), |w| {
            w.write_all(&state)
        })?,
        write_file(dir, format!("replay-{ep}.bin"), |mut w| {
            agent.replay().write_to(&mut w)
        })?,
        write_file(dir, format!("train-{ep}.csv"), |w| {
            w.write_all(&results::to_csv(job.rows))
        })?,
    ];
    let manifest = Manifest {
        format: FORMAT,
        abq_bench_version: env!("CARGO_PKG_VERSION").to_string(),
        build_id: build_id().to_string(),
        job: cfg.key(),
        config_hash: cfg.hash(),
        episode: ep,
        env_steps: job.env_steps,
        wall_seconds: job.wall_seconds,
        written_unix: SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map(|d| d.as_secs())
            .unwrap_or(0),
        rng: RngState::of(job.rng),
        env_rng: RngState::of(job.env_rng),
        files: files.clone(),
    };
    let json = serde_json::to_vec_pretty(&manifest).unwrap_or_default();
    let mpath = dir.join(MANIFEST);
    results::write_atomic(&mpath, &json).map_err(|e| err(&mpath, e.to_string()))?;
    // The renames are durable only once the folder itself is synced.
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
    // The previous checkpoint's files are no longer referenced.
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().to_string();
            if name != MANIFEST && !files.iter().any(|f| f.name == name) {
                let _ = std::fs::remove_file(e.path());
            }
        }
    }
    Ok(Written {
        bytes: files.iter().map(|f| f.bytes).sum::<u64>() + json.len() as u64,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// Reads the manifest of the checkpoint in `dir`; `Ok(None)` when there is none.
pub fn read_manifest(dir: &Path) -> Result<Option<Manifest>, CheckpointError> {
    let path = dir.join(MANIFEST);
    match std::fs::read(&path) {
        Ok(bytes) => serde_json::from_slice(&bytes)
            .map(Some)
            .map_err(|e| err(&path, format!("torn or corrupt manifest: {e}"))),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(err(&path, e.to_string())),
    }
}

/// Opens a data file of `m` for reading through a checksum.
fn open_checked(
    dir: &Path,
    m: &Manifest,
    prefix: &str,
) -> Result<(PathBuf, FileEntry), CheckpointError> {
    let entry = m
        .files
        .iter()
        .find(|f| f.name.starts_with(prefix))
        .cloned()
        .ok_or_else(|| err(&dir.join(MANIFEST), format!("no {prefix}* file listed")))?;
    let path = dir.join(&entry.name);
    let meta = std::fs::metadata(&path).map_err(|e| err(&path, e.to_string()))?;
    if meta.len() != entry.bytes {
        return Err(err(
            &path,
            format!(
                "{} bytes, the manifest says {} (torn write?)",
                meta.len(),
                entry.bytes
            ),
        ));
    }
    Ok((path, entry))
}

/// Reads `path` through `f`, then checks the bytes read against the entry's checksum.
fn read_verified<T>(
    path: &Path,
    entry: &FileEntry,
    f: impl FnOnce(&mut dyn Read) -> Result<T, String>,
) -> Result<T, CheckpointError> {
    let file = std::fs::File::open(path).map_err(|e| err(path, e.to_string()))?;
    let mut r = Hashing::new(BufReader::with_capacity(1 << 20, file));
    let value = f(&mut r).map_err(|m| err(path, m))?;
    // Whatever `f` left unread still counts.
    std::io::copy(&mut r, &mut std::io::sink()).map_err(|e| err(path, e.to_string()))?;
    let bytes = r.bytes;
    let sum = crc_hex(r.hash);
    if bytes != entry.bytes || sum != entry.crc32 {
        return Err(err(
            path,
            format!(
                "checksum mismatch (crc32 {sum}, the manifest says {}): corrupt",
                entry.crc32
            ),
        ));
    }
    Ok(value)
}

/// Restores the checkpoint in `dir` into `agent`, after checking that it belongs to this
/// job, config and binary. `Ok(None)`: no checkpoint. On `Err` the agent may be partly
/// overwritten: build a fresh one.
pub fn read(
    dir: &Path,
    cfg: &JobConfig,
    agent: &mut dyn Agent,
) -> Result<Option<Resumed>, CheckpointError> {
    let Some(m) = read_manifest(dir)? else {
        return Ok(None);
    };
    let mpath = dir.join(MANIFEST);
    let refuse = |what: String| Err(err(&mpath, what));
    if m.format != FORMAT {
        return refuse(format!(
            "checkpoint format {}, this binary reads {FORMAT}",
            m.format
        ));
    }
    if m.job != cfg.key() || m.config_hash != cfg.hash() {
        return refuse(format!(
            "written for job {} with config {}, this is job {} with config {}",
            m.job,
            m.config_hash,
            cfg.key(),
            cfg.hash()
        ));
    }
    let version = env!("CARGO_PKG_VERSION");
    if m.abq_bench_version != version || m.build_id != build_id() {
        return refuse(format!(
            "written by abq-bench {} (build {}), this is {version} (build {}); another build may round differently",
            m.abq_bench_version,
            short(&m.build_id),
            short(build_id())
        ));
    }
    let (spath, sentry) = open_checked(dir, &m, "state-")?;
    let (rpath, rentry) = open_checked(dir, &m, "replay-")?;
    let (tpath, tentry) = open_checked(dir, &m, "train-")?;
    let state = read_verified(&spath, &sentry, |r| {
        let mut v = Vec::new();
        r.read_to_end(&mut v).map_err(|e| e.to_string())?;
        Ok(v)
    })?;
    agent
        .load_state(&spath, &state)
        .map_err(|e| err(&spath, e.to_string()))?;
    read_verified(&rpath, &rentry, |mut r| {
        agent.replay_mut().read_from(&mut r)
    })?;
    let rows: Vec<TrainRow> = read_verified(&tpath, &tentry, |r| {
        csv::Reader::from_reader(r)
            .deserialize()
            .collect::<Result<_, _>>()
            .map_err(|e| format!("train rows: {e}"))
    })?;
    if rows.len() != m.episode || rows.last().map_or(0, |r| r.env_steps) != m.env_steps {
        return refuse(format!(
            "{} rows ending at env step {}, the manifest says episode {} at step {}",
            rows.len(),
            rows.last().map_or(0, |r| r.env_steps),
            m.episode,
            m.env_steps
        ));
    }
    if agent.episodes_trained() != m.episode {
        return refuse(format!(
            "the agent state has {} episodes, the manifest {}",
            agent.episodes_trained(),
            m.episode
        ));
    }
    let rng = m.rng.restore().map_err(|e| err(&mpath, e))?;
    let env_rng = m.env_rng.restore().map_err(|e| err(&mpath, e))?;
    Ok(Some(Resumed {
        manifest: m,
        rows,
        rng,
        env_rng,
    }))
}

fn short(id: &str) -> &str {
    &id[..id.len().min(12)]
}

/// Deletes the checkpoint folder of a finished job.
pub fn remove(dir: &Path) {
    let _ = std::fs::remove_dir_all(dir);
}
