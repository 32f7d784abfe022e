//! Mid-job checkpoints: the whole state of a job at an episode boundary of its training or
//! of its test phase, so that a job stopped (time budget, SIGTERM, Ctrl-C, kill -9) and
//! resumed ends with exactly the files an uninterrupted run writes. [`write`] takes the
//! job's [`JobState`] and its agent, [`read`] gives them back; the manifest below is that
//! state's layout on disk (rows in data files, counters and streams in the manifest).
//!
//! A checkpoint is a folder (by default `<job>/checkpoint/`; see [`Place`]) holding
//! - `state-<ep>.safetensors`: online and target networks, optimiser moments and step
//!   counts, the agent's counters and schedule positions (metadata);
//! - `replay-<ep>.bin`: the filled part of the replay buffer and its ring position
//!   ([`ReplayBuffer::write_to`]'s layout);
//! - `train-<ep>.csv`: the train.csv rows so far;
//! - `test-<ep>-test-<k>.csv`: in the test phase, the test.csv rows of the first k test
//!   episodes (the data files of a test-phase checkpoint are all tagged `<ep>-test-<k>`);
//! - `checkpoint.json`: the manifest, written last (temp file, fsync, rename), so it is the
//!   commit point: the job's config hash, the binary's version and build id, the episode
//!   and step counters, both RNG streams (the run loop's: exploration, sampling, target
//!   noise; the env's: reset noise), in the test phase the test env's and test loop's
//!   streams, each file's size and CRC-32, and a SHA-256 digest of the manifest's own body.
//!
//! A manifest that is not a small regular file, does not parse, fails its digest, names
//! another config, job or binary, or whose files do not match their sizes and checksums is
//! refused with the file and the reason; the job then starts from scratch (one refused
//! only as another build's is first moved aside, [`move_aside`], and deleted with the job's
//! other checkpoints once the job is done). A checkpoint
//! that cannot be read at all (permission denied, an I/O error) is kept and reported:
//! [`CheckpointError::io`] tells the two apart. Only one checkpoint is kept: a new one
//! replaces the old.
//!
//! [`ReplayBuffer::write_to`]: crate::agent::replay::ReplayBuffer::write_to

use crate::agent::Agent;
use crate::results::{self, TestRow, TrainRow};
use crate::rng::RngState;
use crate::run::state::{self, JobState, Phase, Tests};
use crate::sweep::config::{JobConfig, TrainBudget};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::io::{BufReader, BufWriter, Read, Write};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::{Instant, SystemTime, UNIX_EPOCH};

/// Name of the manifest inside a checkpoint folder.
pub const MANIFEST: &str = "checkpoint.json";
const FORMAT: u32 = 2;
/// A manifest is a few kB; anything past this is not one (a symlink to /dev/zero, say).
const MANIFEST_MAX_BYTES: u64 = 1 << 20;

/// A checkpoint that cannot be written or is refused; names the file and the reason.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {message}")]
pub struct CheckpointError {
    /// The file concerned.
    pub path: String,
    /// What is wrong.
    pub message: String,
    /// The file could not be read or written at all (permission, I/O): the checkpoint may
    /// be good, so a reader keeps it rather than starting over.
    pub io: bool,
    /// Refused only because another build (or version) wrote it: the checkpoint is kept,
    /// moved aside ([`move_aside`]), for `run --resume-any-build`.
    pub other_build: bool,
}

fn err(path: &Path, message: impl Into<String>) -> CheckpointError {
    CheckpointError {
        path: path.display().to_string(),
        message: message.into(),
        io: false,
        other_build: false,
    }
}

fn io_err(path: &Path, e: std::io::Error) -> CheckpointError {
    CheckpointError {
        io: true,
        ..err(path, e.to_string())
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
    /// In the test phase (training done): how far the tests got.
    pub test: Option<TestProgress>,
    /// Runs in a row that stopped this job without finishing an episode.
    pub stalled_runs: u32,
    /// Other builds that ran earlier parts of this job (`run --resume-any-build`), oldest
    /// first; empty (and not written) when one build ran it all.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub other_builds: Vec<String>,
    /// The data files.
    pub files: Vec<FileEntry>,
    /// SHA-256 of this manifest's body (see `body_digest`): a changed digit of a counter
    /// or an RNG position is refused like a corrupt data file.
    pub digest: String,
}

/// The test phase's position in a manifest.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TestProgress {
    /// Test episodes done (the next one to run).
    pub episode: usize,
    /// The test loop's RNG.
    pub rng: RngState,
    /// The test env's reset-noise RNG.
    pub env_rng: RngState,
}

impl Manifest {
    /// SHA-256 of the compact JSON of the manifest with an empty digest, keys sorted (a
    /// `serde_json::Value` map), so any tool can recompute it.
    fn body_digest(&self) -> String {
        let body = Manifest {
            digest: String::new(),
            ..self.clone()
        };
        let canonical = serde_json::to_value(&body)
            .and_then(|v| serde_json::to_vec(&v))
            .unwrap_or_default();
        hex(&Sha256::digest(canonical))
    }

    /// Training plus test episodes done: what a run must advance to make progress.
    pub fn episodes_done(&self) -> usize {
        self.episode + self.test.as_ref().map_or(0, |t| t.episode)
    }

    /// Where the checkpoint stands, as people read it ([`JobState::position`]).
    pub fn position(&self, cfg: &JobConfig) -> String {
        state::position(cfg, self.episode, self.test.as_ref().map(|t| t.episode))
    }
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

/// Where a job's checkpoints live.
///
/// Inside the job's folder: `<job>/checkpoint` (the folder is already one config's: `run`
/// refuses a folder made by another). Under a shared `--checkpoint-dir` root two sweeps
/// may hold the same job key with different configs, so there the folder is keyed by the
/// config's identity hash too, `<root>/<env>/<algo>/seed-k/config-<hash>`, and locked per
/// job; the unkeyed `<root>/<env>/<algo>/seed-k` of earlier builds is still read when it
/// holds a checkpoint of this very config (runs in flight have them).
#[derive(Debug, Clone, PartialEq)]
pub struct Place {
    /// The folder this build writes.
    pub dir: PathBuf,
    /// Under `--checkpoint-dir`: the unkeyed folder of earlier builds.
    pub legacy: Option<PathBuf>,
}

/// The [`Place`] of the checkpoints of job (`env`, `algo`, `seed`) with config hash
/// `config_hash`, whose results folder is `job_dir`, under `root` when given.
pub fn place(
    job_dir: &Path,
    root: Option<&Path>,
    (env, algo, seed): (&str, &str, u64),
    config_hash: &str,
) -> Place {
    match root {
        Some(r) => {
            let legacy = results::job_dir(r, env, algo, seed);
            Place {
                dir: legacy.join(format!("config-{config_hash}")),
                legacy: Some(legacy),
            }
        }
        None => Place {
            dir: job_dir.join("checkpoint"),
            legacy: None,
        },
    }
}

impl Place {
    /// The folder a run resumes from and writes to: the unkeyed folder of an earlier build
    /// when it holds a checkpoint of this job and config and the keyed one holds none,
    /// else the keyed one. A checkpoint of another config there is not this job's, and is
    /// left alone.
    pub fn resolve(&self, job: &str, config_hash: &str) -> PathBuf {
        let here = |d: &Path| d.join(MANIFEST).exists();
        match &self.legacy {
            Some(old) if !here(&self.dir) => match read_manifest(old) {
                Ok(Some(m)) if m.job == job && m.config_hash == config_hash => old.clone(),
                _ => self.dir.clone(),
            },
            _ => self.dir.clone(),
        }
    }

    /// Deletes every checkpoint of a finished job: the folder it used (`used`), the keyed
    /// folder and what was moved aside beside it. The unkeyed folder of `--checkpoint-dir`
    /// loses only its own files: the keyed folders of other configs sit inside it.
    pub fn remove(&self, used: &Path) {
        for aside in asides(&self.dir) {
            let _ = std::fs::remove_dir_all(aside);
        }
        if used != self.dir {
            remove_files(used);
        }
        remove(&self.dir);
        if let Some(old) = &self.legacy {
            // Empty once no other config keeps a checkpoint there.
            let _ = std::fs::remove_dir(old);
        }
    }
}

/// Removes the regular files of `dir` (not its folders), then `dir` itself if that
/// leaves it empty.
fn remove_files(dir: &Path) {
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            if e.file_type().is_ok_and(|t| t.is_file()) {
                let _ = std::fs::remove_file(e.path());
            }
        }
    }
    let _ = std::fs::remove_dir(dir);
}

/// The name prefix of the folders that checkpoints of `dir` refused as another build's
/// were moved to: `<dir>.build-`.
fn aside_prefix(dir: &Path) -> Option<String> {
    let name = dir.file_name()?.to_string_lossy();
    Some(format!("{name}.build-"))
}

/// The folders checkpoints of `dir` were moved aside to ([`move_aside`]), sorted.
pub fn asides(dir: &Path) -> Vec<PathBuf> {
    let (Some(parent), Some(prefix)) = (dir.parent(), aside_prefix(dir)) else {
        return Vec::new();
    };
    let mut found: Vec<PathBuf> = std::fs::read_dir(parent)
        .into_iter()
        .flatten()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with(&prefix))
        // Only real folders: a symlink planted at such a name is not followed.
        .filter(|e| e.file_type().is_ok_and(|t| t.is_dir()))
        .map(|e| e.path())
        .collect();
    found.sort();
    found
}

/// Moves the checkpoint in `dir`, written by build `build` (its id), aside into a new
/// folder `<beside>.build-<first 12 digits>` (with `.1`, `.2`, ... when that name is
/// taken), where `run --resume-any-build` still finds it ([`asides`] of `beside`); returns
/// the new folder. Only the regular files of `dir` move (the unkeyed folder of
/// `--checkpoint-dir` holds other configs' folders); nothing at a taken name is replaced.
pub fn move_aside(dir: &Path, beside: &Path, build: &str) -> std::io::Result<PathBuf> {
    let prefix = aside_prefix(beside).unwrap_or_default();
    let clean: String = build
        .chars()
        .filter(char::is_ascii_alphanumeric)
        .take(12)
        .collect();
    let mut to = None;
    for n in 0..100u32 {
        let name = match n {
            0 => format!("{prefix}{clean}"),
            n => format!("{prefix}{clean}.{n}"),
        };
        let candidate = beside.with_file_name(name);
        // Made new: a name that is taken (by anything, a planted link included) is skipped.
        match std::fs::create_dir(&candidate) {
            Ok(()) => {
                to = Some(candidate);
                break;
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        }
    }
    let to = to.ok_or_else(|| std::io::Error::other("no free name to move it to"))?;
    for e in std::fs::read_dir(dir)? {
        let e = e?;
        let name = e.file_name();
        let lock = name == crate::run::lock::LOCK_FILE;
        if e.file_type()?.is_file() && !lock {
            std::fs::rename(e.path(), to.join(&name))?;
        }
    }
    if let Ok(d) = std::fs::File::open(&to) {
        let _ = d.sync_all();
    }
    Ok(to)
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

/// Writes one data file durably (temp, fsync, rename: [`crate::fsafe::AtomicFile`]) and
/// returns its entry.
fn write_file(
    dir: &Path,
    name: String,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<FileEntry, CheckpointError> {
    let path = dir.join(&name);
    let written = (|| {
        let file = crate::fsafe::AtomicFile::create(&path)?;
        let mut w = Hashing::new(BufWriter::with_capacity(1 << 20, file));
        fill(&mut w)?;
        w.flush()?;
        let Hashing { inner, hash, bytes } = w;
        // A failed write (full disk, a file in the way) leaves no temp file behind: the
        // uncommitted file removes its temp name when dropped.
        inner.into_inner().map_err(|e| e.into_error())?.commit()?;
        Ok((hash, bytes))
    })();
    match written {
        Ok((hash, bytes)) => Ok(FileEntry {
            name,
            bytes,
            crc32: crc_hex(hash),
        }),
        Err(e) => Err(io_err(&path, e)),
    }
}

/// Writes a checkpoint of `agent` and the job's `state` into `dir`, replacing the one
/// there. On an error the previous checkpoint stays as it was and no new file is left
/// behind.
pub fn write(
    dir: &Path,
    cfg: &JobConfig,
    state: &JobState,
    agent: &dyn Agent,
) -> Result<Written, CheckpointError> {
    let started = Instant::now();
    crate::fsafe::ensure_dir(dir).map_err(|e| io_err(dir, e))?;
    // Every checkpoint names its files after its own position, so a new one never
    // overwrites a file the committed manifest still lists.
    let tag = match &state.phase {
        Phase::Train => state.episode().to_string(),
        Phase::Test(t) => format!("{}-test-{}", state.episode(), t.rows.len()),
    };
    let mut files = Vec::new();
    let written = write_files(dir, &tag, state, agent, &mut files).and_then(|()| {
        let mut m = manifest_of(cfg, state);
        m.files = files.clone();
        commit(dir, m)
    });
    let json_bytes = match written {
        Ok(n) => n,
        Err(e) => {
            for f in &files {
                let _ = std::fs::remove_file(dir.join(&f.name));
            }
            return Err(e);
        }
    };
    // The previous checkpoint's files are no longer referenced.
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().to_string();
            let ours = name == MANIFEST || name == crate::run::lock::LOCK_FILE;
            if !ours && !files.iter().any(|f| f.name == name) {
                let _ = std::fs::remove_file(e.path());
            }
        }
    }
    Ok(Written {
        bytes: files.iter().map(|f| f.bytes).sum::<u64>() + json_bytes,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// The manifest of `state` (no data files listed yet, not sealed): the state's counters
/// and streams as the format has them; its rows go into data files. The one place a state
/// becomes a manifest, as [`read`] is the one place the reverse happens.
fn manifest_of(cfg: &JobConfig, state: &JobState) -> Manifest {
    Manifest {
        format: FORMAT,
        abq_bench_version: env!("CARGO_PKG_VERSION").to_string(),
        build_id: build_id().to_string(),
        job: cfg.key(),
        config_hash: cfg.hash(),
        episode: state.episode(),
        env_steps: state.env_steps,
        wall_seconds: state.wall_seconds,
        written_unix: SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map(|d| d.as_secs())
            .unwrap_or(0),
        rng: RngState::of(&state.rng),
        env_rng: RngState::of(&state.env_rng),
        test: match &state.phase {
            Phase::Train => None,
            Phase::Test(t) => Some(TestProgress {
                episode: t.rows.len(),
                rng: RngState::of(&t.rng),
                env_rng: RngState::of(&t.env_rng),
            }),
        },
        stalled_runs: state.stalled_runs,
        other_builds: state.other_builds.clone(),
        files: Vec::new(),
        digest: String::new(),
    }
}

/// The data files of a checkpoint at `tag`, pushed onto `files` as each is written.
fn write_files(
    dir: &Path,
    tag: &str,
    state: &JobState,
    agent: &dyn Agent,
    files: &mut Vec<FileEntry>,
) -> Result<(), CheckpointError> {
    let agent_state = agent
        .save_state()
        .map_err(|e| err(&dir.join(format!("state-{tag}.safetensors")), e.to_string()))?;
    files.push(write_file(dir, format!("state-{tag}.safetensors"), |w| {
        w.write_all(&agent_state)
    })?);
    files.push(write_file(dir, format!("replay-{tag}.bin"), |mut w| {
        agent.replay().write_to(&mut w)
    })?);
    files.push(write_file(dir, format!("train-{tag}.csv"), |w| {
        w.write_all(&results::train_csv(&state.rows))
    })?);
    if let Phase::Test(t) = &state.phase {
        files.push(write_file(dir, format!("test-{tag}.csv"), |w| {
            w.write_all(&results::to_csv(&t.rows))
        })?);
    }
    Ok(())
}

/// Seals `m` with its digest and writes it as the commit point; returns its size.
fn commit(dir: &Path, mut m: Manifest) -> Result<u64, CheckpointError> {
    m.digest = m.body_digest();
    let json = serde_json::to_vec_pretty(&m).unwrap_or_default();
    let mpath = dir.join(MANIFEST);
    results::write_atomic(&mpath, &json).map_err(|e| CheckpointError {
        io: true,
        ..err(&mpath, e.to_string())
    })?;
    // The renames are durable only once the folder itself is synced.
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
    Ok(json.len() as u64)
}

/// Records in the checkpoint of `dir` that one more run stopped the job without finishing
/// an episode (its data files stay as they are); returns the new count.
pub fn mark_stalled(dir: &Path) -> Result<u32, CheckpointError> {
    let Some(mut m) = read_manifest(dir)? else {
        return Err(err(&dir.join(MANIFEST), "no checkpoint to mark"));
    };
    m.stalled_runs += 1;
    let n = m.stalled_runs;
    commit(dir, m)?;
    Ok(n)
}

/// Reads the manifest of the checkpoint in `dir`; `Ok(None)` when there is none. Refuses
/// what is not a small regular file before reading it, and a body that fails its digest.
pub fn read_manifest(dir: &Path) -> Result<Option<Manifest>, CheckpointError> {
    let path = dir.join(MANIFEST);
    let meta = match std::fs::metadata(&path) {
        Ok(m) => m,
        // (A file where a folder of the path should be: no checkpoint can be there.)
        Err(e)
            if matches!(
                e.kind(),
                std::io::ErrorKind::NotFound | std::io::ErrorKind::NotADirectory
            ) =>
        {
            return Ok(None)
        }
        Err(e) => return Err(io_err(&path, e)),
    };
    if !meta.is_file() {
        return Err(err(&path, "not a regular file: not a manifest"));
    }
    if meta.len() > MANIFEST_MAX_BYTES {
        return Err(err(
            &path,
            format!(
                "{} bytes, a manifest is at most {MANIFEST_MAX_BYTES}: not a manifest",
                meta.len()
            ),
        ));
    }
    let bytes = crate::fsafe::read(&path).map_err(|e| io_err(&path, e))?;
    let corrupt = |e: serde_json::Error| err(&path, format!("torn or corrupt manifest: {e}"));
    let value: serde_json::Value = serde_json::from_slice(&bytes).map_err(corrupt)?;
    // Another layout version is named as such, not as a parse error of its fields.
    match value.get("format").and_then(|f| f.as_u64()) {
        Some(f) if f == u64::from(FORMAT) => {}
        Some(f) => {
            return Err(err(
                &path,
                format!("checkpoint format {f}, this binary reads {FORMAT}"),
            ))
        }
        None => return Err(err(&path, "torn or corrupt manifest: no format field")),
    }
    let m: Manifest = serde_json::from_value(value).map_err(corrupt)?;
    let want = m.body_digest();
    if m.digest != want {
        return Err(err(
            &path,
            format!(
                "manifest digest mismatch (sha256 of its body {}, it says {}): edited or corrupt",
                short(&want),
                short(&m.digest)
            ),
        ));
    }
    Ok(Some(m))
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
    let meta = std::fs::metadata(&path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => err(&path, "listed in the manifest but missing"),
        _ => io_err(&path, e),
    })?;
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
    let file = std::fs::File::open(path).map_err(|e| io_err(path, e))?;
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

/// Reads the checkpoint in `dir`: restores the agent's state into `agent` and returns the
/// job's state and the manifest it came from (its build and time, for what the caller
/// says about it), after checking that it belongs to this job, config and binary (with
/// `any_build`, any build of this version: the job then mixes two builds' rounding, which
/// its manifest and summary record). `Ok(None)`: no checkpoint. On `Err` the agent may be
/// partly overwritten: build a fresh one.
pub fn read(
    dir: &Path,
    cfg: &JobConfig,
    agent: &mut dyn Agent,
    any_build: bool,
) -> Result<Option<(JobState, Manifest)>, CheckpointError> {
    let Some(m) = read_manifest(dir)? else {
        return Ok(None);
    };
    let mpath = dir.join(MANIFEST);
    let refuse = |what: String| Err(err(&mpath, what));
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
    if m.abq_bench_version != version || (m.build_id != build_id() && !any_build) {
        return Err(CheckpointError {
            other_build: true,
            ..err(&mpath, format!(
                "written by abq-bench {} (build {}), this is {version} (build {}); another build may round differently",
                m.abq_bench_version,
                short(&m.build_id),
                short(build_id())
            ))
        });
    }
    let (spath, sentry) = open_checked(dir, &m, "state-")?;
    let (rpath, rentry) = open_checked(dir, &m, "replay-")?;
    let (tpath, tentry) = open_checked(dir, &m, "train-")?;
    let agent_state = read_verified(&spath, &sentry, |r| {
        let mut v = Vec::new();
        r.read_to_end(&mut v).map_err(|e| e.to_string())?;
        Ok(v)
    })?;
    agent
        .load_state(&spath, &agent_state)
        .map_err(|e| err(&spath, e.to_string()))?;
    read_verified(&rpath, &rentry, |mut r| {
        agent.replay_mut().read_from(&mut r)
    })?;
    let rows: Vec<TrainRow> = read_verified(&tpath, &tentry, |r| {
        results::train_rows_from(r).map_err(|e| format!("train rows: {e}"))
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
    // The one place a manifest becomes a state, as `manifest_of` is the reverse.
    let rng = m.rng.restore().map_err(|e| err(&mpath, e))?;
    let env_rng = m.env_rng.restore().map_err(|e| err(&mpath, e))?;
    let phase = match &m.test {
        None => Phase::Train,
        Some(t) => Phase::Test(Box::new(read_test(dir, &m, t, cfg)?)),
    };
    let state = JobState {
        rows,
        env_steps: m.env_steps,
        wall_seconds: m.wall_seconds,
        rng,
        env_rng,
        phase,
        stalled_runs: m.stalled_runs,
        other_builds: m.other_builds.clone(),
    };
    Ok(Some((state, m)))
}

/// The CSV rows of a checksummed data file (`what` names them in errors).
fn read_rows<T: serde::de::DeserializeOwned>(
    path: &Path,
    entry: &FileEntry,
    what: &str,
) -> Result<Vec<T>, CheckpointError> {
    read_verified(path, entry, |r| {
        csv::Reader::from_reader(r)
            .deserialize()
            .collect::<Result<_, _>>()
            .map_err(|e| format!("{what} rows: {e}"))
    })
}

/// The test phase of a checkpoint taken after training: its rows and both streams.
fn read_test(
    dir: &Path,
    m: &Manifest,
    t: &TestProgress,
    cfg: &JobConfig,
) -> Result<Tests, CheckpointError> {
    let mpath = dir.join(MANIFEST);
    let trained = match cfg.budget() {
        TrainBudget::Episodes(n) => m.episode == n,
        TrainBudget::Steps(n) => m.env_steps == n,
    };
    if !trained || t.episode > cfg.test_episodes {
        return Err(err(
            &mpath,
            format!(
                "test episode {} after training episode {} ({} env steps), the job has {} test episodes and trains for {}",
                t.episode,
                m.episode,
                m.env_steps,
                cfg.test_episodes,
                cfg.budget().describe()
            ),
        ));
    }
    let (path, entry) = open_checked(dir, m, "test-")?;
    let rows: Vec<TestRow> = read_rows(&path, &entry, "test")?;
    if rows.len() != t.episode {
        return Err(err(
            &mpath,
            format!(
                "{} test rows, the manifest says {} test episodes",
                rows.len(),
                t.episode
            ),
        ));
    }
    Ok(Tests {
        rows,
        rng: t.rng.restore().map_err(|e| err(&mpath, e))?,
        env_rng: t.env_rng.restore().map_err(|e| err(&mpath, e))?,
    })
}

fn short(id: &str) -> &str {
    &id[..id.len().min(12)]
}

/// Deletes the checkpoint folder of a finished job.
pub fn remove(dir: &Path) {
    let _ = std::fs::remove_dir_all(dir);
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// A sealed manifest of `job` with config `hash` (and no data files) in `dir`.
    fn manifest_in(dir: &Path, job: &str, hash: &str) {
        let rng = RngState::of(&ChaCha8Rng::seed_from_u64(0));
        let m = Manifest {
            format: FORMAT,
            abq_bench_version: env!("CARGO_PKG_VERSION").into(),
            build_id: "b".repeat(64),
            job: job.into(),
            config_hash: hash.into(),
            episode: 1,
            env_steps: 200,
            wall_seconds: 1.0,
            written_unix: 0,
            rng: rng.clone(),
            env_rng: rng,
            test: None,
            stalled_runs: 0,
            other_builds: vec![],
            files: vec![],
            digest: String::new(),
        };
        std::fs::create_dir_all(dir).unwrap();
        commit(dir, m).unwrap();
    }

    const JOB: (&str, &str, u64) = ("Pendulum-v1", "abq", 0);

    /// A fake agent four episodes into training, its buffer wrapped, and the job state
    /// that goes with it (every stream moved off its start, odd positions included).
    fn trained() -> (crate::run::fakes::FakeAgent, JobState) {
        use crate::env::Env;
        use crate::run::fakes::{FakeAgent, FakeEnv, OBS_DIM};
        use rand::Rng;
        let spec = FakeEnv::new().spec().clone();
        let mut init = ChaCha8Rng::seed_from_u64(1);
        let mut agent = FakeAgent::new(&spec, &mut init, Default::default());
        let streams = crate::rng::JobStreams::of(7, 2);
        let mut state = JobState::fresh(&streams, init);
        for ep in 0..4 {
            for i in 0..5 {
                let obs = [0.1 * i as f32; OBS_DIM];
                agent.observe(&obs, &[0.5, -0.25], f64::from(i), &obs, i == 4);
                let _ = agent.update(&mut state.rng);
            }
            agent.end_episode(ep);
            state.env_steps += 5;
            state.rows.push(TrainRow {
                episode: ep,
                env_steps: state.env_steps,
                ret: -1.25 * ep as f64,
                length: 5,
                exploration: 0.5,
                loss: (ep > 0).then_some(0.125),
                wall_seconds: 0.5 * ep as f64,
                mean_q: (ep > 1).then_some(-3.5),
                metrics: vec![("alpha".into(), (ep > 1).then_some(0.25))],
            });
        }
        let _: u32 = state.env_rng.gen();
        state.wall_seconds = 2.75;
        state.stalled_runs = 2;
        state.other_builds = vec!["b".repeat(64)];
        (agent, state)
    }

    /// `state` in its test phase, `k` test episodes done.
    fn testing(mut state: JobState, k: usize) -> JobState {
        use rand::Rng;
        state.begin_tests(&crate::rng::JobStreams::of(7, 2));
        let Phase::Test(t) = &mut state.phase else {
            unreachable!()
        };
        for ep in 0..k {
            t.rows.push(TestRow {
                episode: ep,
                ret: 0.5 + ep as f64,
                length: 3,
            });
            let _: u32 = t.rng.gen();
            let _: u64 = t.env_rng.gen();
        }
        state
    }

    fn replay_bytes(agent: &dyn Agent) -> Vec<u8> {
        let mut b = Vec::new();
        agent.replay().write_to(&mut b).unwrap();
        b
    }

    #[test]
    fn a_state_written_is_the_state_read_back_in_either_phase() {
        use crate::run::fakes::{FakeAgent, FakeEnv};
        let cfg = crate::run::fakes::job(4, 3);
        let d = tempfile::tempdir().unwrap();
        let (agent, train) = trained();
        for state in [train.clone(), testing(train.clone(), 0), testing(train, 2)] {
            write(d.path(), &cfg, &state, &agent).unwrap();
            let spec = crate::env::Env::spec(&FakeEnv::new()).clone();
            let mut init = ChaCha8Rng::seed_from_u64(99);
            let mut fresh = FakeAgent::new(&spec, &mut init, Default::default());
            let (back, m) = read(d.path(), &cfg, &mut fresh, false).unwrap().unwrap();
            assert_eq!(back, state);
            assert_eq!(m.episodes_done(), state.episodes_done());
            assert_eq!(m.position(&cfg), state.position(&cfg));
            assert_eq!(fresh.save_state().unwrap(), agent.save_state().unwrap());
            assert_eq!(replay_bytes(&fresh), replay_bytes(&agent));
        }
        // Only the last checkpoint's files remain.
        let mut names: Vec<String> = std::fs::read_dir(d.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
            .collect();
        names.sort();
        assert_eq!(
            names,
            [
                "checkpoint.json",
                "replay-4-test-2.bin",
                "state-4-test-2.safetensors",
                "test-4-test-2.csv",
                "train-4-test-2.csv"
            ]
        );
    }

    #[test]
    fn the_manifest_keeps_the_fields_and_their_order_of_format_2() {
        // What older builds read and write (deny_unknown_fields both ways): the state's
        // one shape in memory must not move a field of the file.
        let cfg = crate::run::fakes::job(4, 3);
        let d = tempfile::tempdir().unwrap();
        let (agent, train) = trained();
        let keys = |text: &str| -> Vec<String> {
            text.lines()
                .filter(|l| l.starts_with("  \"") && !l.starts_with("   "))
                .map(|l| l.trim_start().split('"').nth(1).unwrap().to_string())
                .collect()
        };
        let all = [
            "format",
            "abq_bench_version",
            "build_id",
            "job",
            "config_hash",
            "episode",
            "env_steps",
            "wall_seconds",
            "written_unix",
            "rng",
            "env_rng",
            "test",
            "stalled_runs",
            "other_builds",
            "files",
            "digest",
        ];
        write(d.path(), &cfg, &testing(train.clone(), 2), &agent).unwrap();
        let text = std::fs::read_to_string(d.path().join(MANIFEST)).unwrap();
        assert_eq!(keys(&text), all);
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let names = |v: &serde_json::Value| -> Vec<String> {
            let mut k: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
            k.sort();
            k
        };
        assert_eq!(names(&v["test"]), ["env_rng", "episode", "rng"]);
        assert_eq!(names(&v["rng"]), ["seed", "stream", "word_pos"]);
        assert_eq!(names(&v["files"][0]), ["bytes", "crc32", "name"]);
        assert_eq!(v["episode"], 4);
        assert_eq!(v["test"]["episode"], 2);
        // In training, `test` is null; one build's job writes no `other_builds`.
        let state = JobState {
            other_builds: Vec::new(),
            ..train
        };
        write(d.path(), &cfg, &state, &agent).unwrap();
        let text = std::fs::read_to_string(d.path().join(MANIFEST)).unwrap();
        let want: Vec<&str> = all.into_iter().filter(|k| *k != "other_builds").collect();
        assert_eq!(keys(&text), want);
        assert!(text.contains("\"test\": null"), "{text}");
    }

    #[test]
    fn a_shared_root_keys_the_folder_by_config_and_reads_the_unkeyed_one_of_this_config() {
        let d = tempfile::tempdir().unwrap();
        let jd = d.path().join("out/job");
        assert_eq!(place(&jd, None, JOB, "h1").dir, jd.join("checkpoint"));
        assert_eq!(
            place(&jd, None, JOB, "h1").resolve("k", "h1"),
            jd.join("checkpoint")
        );
        let root = d.path().join("ck");
        let p1 = place(&jd, Some(&root), JOB, "h1");
        let p2 = place(&jd, Some(&root), JOB, "h2");
        let old = p1.legacy.clone().unwrap();
        assert_ne!(p1.dir, p2.dir);
        assert!(p1.dir.starts_with(&old) && p2.dir.starts_with(&old));
        // Nothing anywhere: the keyed folder.
        assert_eq!(p1.resolve("k", "h1"), p1.dir);
        // An unkeyed checkpoint of h1 is h1's to resume, not h2's.
        manifest_in(&old, "k", "h1");
        assert_eq!(p1.resolve("k", "h1"), old);
        assert_eq!(p2.resolve("k", "h2"), p2.dir);
        assert_eq!(p1.resolve("other", "h1"), p1.dir, "another job's");
        // Once the keyed folder holds one, it wins.
        manifest_in(&p1.dir, "k", "h1");
        assert_eq!(p1.resolve("k", "h1"), p1.dir);
    }

    #[test]
    fn moved_aside_checkpoints_are_found_never_replaced_and_removed_with_the_job() {
        let d = tempfile::tempdir().unwrap();
        let root = d.path().join("ck");
        let p = place(&d.path().join("job"), Some(&root), JOB, "h1");
        let p2 = place(&d.path().join("job"), Some(&root), JOB, "h2");
        manifest_in(&p2.dir, "k", "h2");
        // From the unkeyed folder only its files move: h2's keyed folder stays inside it.
        let old = p.legacy.clone().unwrap();
        manifest_in(&old, "k", "h1");
        let a = move_aside(&old, &p.dir, "0123456789abcdef").unwrap();
        assert_eq!(a, old.join("config-h1.build-0123456789ab"));
        assert!(a.join(MANIFEST).is_file() && !old.join(MANIFEST).exists());
        assert!(p2.dir.join(MANIFEST).is_file());
        // A second one of the same build takes the next name; a planted link at a name is
        // skipped, not followed.
        std::os::unix::fs::symlink(d.path(), old.join("config-h1.build-0123456789ab.1")).unwrap();
        manifest_in(&p.dir, "k", "h1");
        let b = move_aside(&p.dir, &p.dir, "0123456789abcdef").unwrap();
        assert_eq!(b, old.join("config-h1.build-0123456789ab.2"));
        assert_eq!(asides(&p.dir), vec![a.clone(), b.clone()]);
        assert!(asides(&p2.dir).is_empty());
        // The job done: its checkpoints go, the other config's stays.
        p.remove(&p.dir);
        assert!(!a.exists() && !b.exists() && !p.dir.exists());
        assert!(p2.dir.join(MANIFEST).is_file());
        assert!(d.path().exists(), "the link's target is untouched");
    }
}
