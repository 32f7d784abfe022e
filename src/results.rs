//! The result files of a sweep, the one schema the runner writes and `report`/`check` read.
//!
//! Layout: `DIR/<env>/<algo>/seed-<k>/` holding `config.yaml` (the resolved job config),
//! `train.csv`, `test.csv`, and `summary.json` (written last: a job is done exactly when
//! its summary exists) or `failure.json` (the job failed; a re-run retries it).
//! Every file is written atomically (temp file in the same folder, then rename).

use crate::agent::AgentKind;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Errors reading or writing result files; each names the file.
#[derive(Debug, thiserror::Error)]
pub enum ResultsError {
    /// An I/O error on a file.
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    /// A file exists but does not parse.
    #[error("{path}: corrupt result file: {message}")]
    Corrupt { path: String, message: String },
    /// A results folder has no jobs at all.
    #[error("{path}: no job folders (<env>/<algo>/seed-<k>) found; is this a results folder?")]
    Empty { path: String },
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> ResultsError + '_ {
    move |source| ResultsError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// One training episode (a row of `train.csv`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainRow {
    /// Episode index, from 0.
    pub episode: usize,
    /// Env steps taken so far, this episode included.
    pub env_steps: u64,
    /// Undiscounted return of the episode.
    #[serde(rename = "return")]
    pub ret: f64,
    /// Steps in the episode.
    pub length: usize,
    /// Exploration value at the end of the episode (epsilon or noise sigma).
    pub exploration: f64,
    /// Mean training loss over the episode's updates (empty before learning starts).
    pub loss: Option<f64>,
    /// Mean over the episode's updates of the minibatch's mean Q (empty before learning
    /// starts, and in files written before this column existed).
    #[serde(default)]
    pub mean_q: Option<f64>,
    /// Wall-clock seconds since the job started (the last column: everything before it
    /// is reproducible bit for bit).
    pub wall_seconds: f64,
    /// The agent's own metrics (`crate::agent::Agent::metric_names`: SAC's temperature,
    /// entropy, ...), each the mean over the episode's updates; one column each, named
    /// by the metric, between `mean_q` and `wall_seconds` (see [`train_csv`]). Empty for
    /// the agents without any, whose files are as they always were.
    #[serde(skip)]
    pub metrics: Vec<(String, Option<f64>)>,
}

/// The columns of train.csv every agent has, in order (`wall_seconds` last, after the
/// agent's own metrics).
pub const TRAIN_COLUMNS: [&str; 8] = [
    "episode",
    "env_steps",
    "return",
    "length",
    "exploration",
    "loss",
    "mean_q",
    "wall_seconds",
];

/// One field of a train.csv row, serialised as serde serialises the row's own field (so
/// the bytes are those of [`to_csv`] for the same values).
enum Cell {
    Int(u64),
    Float(f64),
    Maybe(Option<f64>),
}

impl Serialize for Cell {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Cell::Int(v) => s.serialize_u64(*v),
            Cell::Float(v) => s.serialize_f64(*v),
            Cell::Maybe(v) => v.serialize(s),
        }
    }
}

/// train.csv's bytes: [`TRAIN_COLUMNS`] with the agent's metric columns (in the order
/// they first appear in the rows) before `wall_seconds`; a row without a metric leaves
/// its cell empty. Rows without metrics give exactly [`to_csv`]'s bytes.
pub fn train_csv(rows: &[TrainRow]) -> Vec<u8> {
    let mut names: Vec<&str> = Vec::new();
    for (n, _) in rows.iter().flat_map(|r| &r.metrics) {
        if !names.contains(&n.as_str()) {
            names.push(n);
        }
    }
    let mut w = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(Vec::new());
    let (fixed, wall) = TRAIN_COLUMNS.split_at(TRAIN_COLUMNS.len() - 1);
    let header = fixed.iter().chain(&names).chain(wall);
    // Writing into memory cannot fail.
    w.write_record(header).expect("CSV header into memory");
    let mut cells = Vec::with_capacity(TRAIN_COLUMNS.len() + names.len());
    for r in rows {
        cells.clear();
        cells.extend([
            Cell::Int(r.episode as u64),
            Cell::Int(r.env_steps),
            Cell::Float(r.ret),
            Cell::Int(r.length as u64),
            Cell::Float(r.exploration),
            Cell::Maybe(r.loss),
            Cell::Maybe(r.mean_q),
        ]);
        for n in &names {
            let v = r.metrics.iter().find(|(m, _)| m == n).and_then(|(_, v)| *v);
            cells.push(Cell::Maybe(v));
        }
        cells.push(Cell::Float(r.wall_seconds));
        w.serialize(&cells)
            .expect("CSV serialisation of a train row");
    }
    w.into_inner().expect("CSV writer into memory")
}

/// Rows of train.csv text from `r`: the columns of [`TRAIN_COLUMNS`] by name (files
/// written before `mean_q` existed read it as empty), every other column an agent
/// metric (an empty cell: None).
pub fn train_rows_from(r: impl std::io::Read) -> Result<Vec<TrainRow>, String> {
    let mut rd = csv::Reader::from_reader(r);
    let headers = rd.headers().map_err(|e| e.to_string())?.clone();
    let extra: Vec<(usize, String)> = headers
        .iter()
        .enumerate()
        .filter(|(_, h)| !TRAIN_COLUMNS.contains(h))
        .map(|(i, h)| (i, h.to_string()))
        .collect();
    let mut rows = Vec::new();
    for (i, rec) in rd.records().enumerate() {
        let rec = rec.map_err(|e| format!("row {}: {e}", i + 1))?;
        let mut row: TrainRow = rec
            .deserialize(Some(&headers))
            .map_err(|e| format!("row {}: {e}", i + 1))?;
        for (c, name) in &extra {
            let cell = rec.get(*c).unwrap_or("");
            let v = match cell {
                "" => None,
                t => Some(t.parse::<f64>().map_err(|_| {
                    format!(
                        "row {}: column {name}: expected a number, found {t:?}",
                        i + 1
                    )
                })?),
            };
            row.metrics.push((name.clone(), v));
        }
        rows.push(row);
    }
    Ok(rows)
}

/// Reads a train.csv file ([`train_rows_from`]).
pub fn read_train_csv(path: &Path) -> Result<Vec<TrainRow>, ResultsError> {
    let file = crate::fsafe::open_to_read(path).map_err(io_err(path))?;
    train_rows_from(std::io::BufReader::new(file)).map_err(|message| ResultsError::Corrupt {
        path: path.display().to_string(),
        message,
    })
}

/// One greedy test episode (a row of `test.csv`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TestRow {
    /// Test episode index, from 0.
    pub episode: usize,
    /// Undiscounted return.
    #[serde(rename = "return")]
    pub ret: f64,
    /// Steps in the episode.
    pub length: usize,
}

/// A finished job (`summary.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Summary {
    /// Gymnasium env id.
    pub env: String,
    /// Algorithm name as the experiment file names it (e.g. `abq`, `abq-lr3e-4`).
    pub algo: String,
    /// The algorithm's kind (written as its name: `abq`, `bdq`, ...); absent in summaries
    /// written before it was recorded, whose kind comes from `config.yaml` (see [`scan`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<AgentKind>,
    /// The job's seed.
    pub seed: u64,
    /// Training episodes run.
    pub train_episodes: usize,
    /// Training env steps.
    pub env_steps: u64,
    /// Return of every greedy test episode.
    pub test_returns: Vec<f64>,
    /// Mean of `test_returns`.
    pub test_mean: f64,
    /// Population standard deviation of `test_returns`.
    pub test_std: f64,
    /// Wall-clock seconds of the whole job.
    pub wall_seconds: f64,
    /// abq-bench version that made it.
    pub abq_bench_version: String,
    /// MuJoCo library version used ("2.2.2").
    pub mujoco_version: String,
    /// The matrix-product backend and its kernel (`openblas SkylakeX`, `mkl ...`): results
    /// of different backends differ in the last bits. Absent in summaries written before
    /// it was recorded (all of them OpenBLAS).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub blas: Option<String>,
    /// Hash of the resolved job config (hex); a re-run with another config is refused.
    pub config_hash: String,
    /// Other builds that ran earlier parts of this job (`run --resume-any-build`); empty,
    /// and not written, when one build ran it all.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub other_builds: Vec<String>,
}

/// A failed job (`failure.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Failure {
    /// Gymnasium env id.
    pub env: String,
    /// Algorithm name.
    pub algo: String,
    /// The job's seed.
    pub seed: u64,
    /// Why it failed (MuJoCo error, NaN in the network, ...).
    pub error: String,
    /// Training episode during which it failed, if it got that far.
    pub episode: Option<usize>,
    /// Hash of the resolved job config.
    pub config_hash: String,
}

/// Mean and population standard deviation.
pub fn mean_std(x: &[f64]) -> (f64, f64) {
    if x.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n;
    (mean, var.sqrt())
}

/// Writes `bytes` to `path` atomically: a temp file in the same folder, fsync, rename;
/// a symlink, FIFO or folder at `path` is refused by name ([`crate::fsafe`]).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), ResultsError> {
    crate::fsafe::write_atomic(path, bytes).map_err(io_err(path))
}

/// Serialises rows as CSV with a header.
pub fn to_csv<T: Serialize>(rows: &[T]) -> Vec<u8> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        // Serialising plain structs of numbers into memory cannot fail.
        w.serialize(r).expect("CSV serialisation of a result row");
    }
    w.into_inner().expect("CSV writer into memory")
}

/// Reads a CSV file of rows.
pub fn read_csv<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<Vec<T>, ResultsError> {
    let file = crate::fsafe::open_to_read(path).map_err(io_err(path))?;
    let mut r = csv::Reader::from_reader(std::io::BufReader::new(file));
    r.deserialize()
        .enumerate()
        .map(|(i, row)| {
            row.map_err(|e| ResultsError::Corrupt {
                path: path.display().to_string(),
                message: format!("row {}: {e}", i + 1),
            })
        })
        .collect()
}

/// Reads a JSON file into `T`.
pub fn read_json<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T, ResultsError> {
    let bytes = crate::fsafe::read(path).map_err(io_err(path))?;
    serde_json::from_slice(&bytes).map_err(|e| ResultsError::Corrupt {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}

/// A job's identity under a results root: (env id, algorithm name as the experiment
/// file names it, seed). Its text `<env>/<algo>/seed-<k>` is the job's folder, its name in
/// messages, indexes and `--only` patterns; this type is the one place that writes or
/// reads the `seed-<k>` folder name.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct JobKey {
    /// Gymnasium env id (the first folder level).
    pub env: String,
    /// Algorithm name (the second level), e.g. `abq` or `decqn-25`, not only a kind.
    pub algo: String,
    /// The seed (the third level, `seed-<k>`).
    pub seed: u64,
}

impl JobKey {
    /// The key of (env, algo, seed).
    pub fn new(env: &str, algo: &str, seed: u64) -> JobKey {
        JobKey {
            env: env.to_string(),
            algo: algo.to_string(),
            seed,
        }
    }

    /// `seed-<k>`: the last folder level of a job.
    pub fn seed_folder(seed: u64) -> String {
        format!("seed-{seed}")
    }

    /// The seed of a folder named `seed-<k>`, else `None` (what [`scan`] takes for a job).
    pub fn parse_seed_folder(name: &str) -> Option<u64> {
        name.strip_prefix("seed-")?.parse().ok()
    }

    /// This job's folder under the results root `root`.
    pub fn dir(&self, root: &Path) -> PathBuf {
        root.join(&self.env)
            .join(&self.algo)
            .join(JobKey::seed_folder(self.seed))
    }
}

impl std::fmt::Display for JobKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}/{}/{}",
            self.env,
            self.algo,
            JobKey::seed_folder(self.seed)
        )
    }
}

/// The folder of one job ([`JobKey::dir`]).
pub fn job_dir(root: &Path, env: &str, algo: &str, seed: u64) -> PathBuf {
    JobKey::new(env, algo, seed).dir(root)
}

/// What a job folder holds.
#[derive(Debug, Clone)]
pub enum JobStatus {
    /// `summary.json` exists.
    Done(Summary),
    /// `failure.json` exists and no summary.
    Failed(Failure),
    /// Neither: interrupted or never started.
    Unfinished,
}

/// A job folder found under a results root.
#[derive(Debug, Clone)]
pub struct JobEntry {
    /// Env id (first path level).
    pub env: String,
    /// Algorithm name (second level).
    pub algo: String,
    /// Seed (from `seed-<k>`).
    pub seed: u64,
    /// The algorithm's kind, when known; see [`scan`].
    pub kind: Option<AgentKind>,
    /// The job's env kwargs from `config.yaml` (null: the env's defaults, or no config).
    pub env_kwargs: serde_json::Value,
    /// The folder.
    pub dir: PathBuf,
    /// Its state.
    pub status: JobStatus,
}

impl JobEntry {
    /// Its key, `<env>/<algo>/seed-<k>`.
    pub fn key(&self) -> JobKey {
        JobKey::new(&self.env, &self.algo, self.seed)
    }

    /// The training curve of this job.
    pub fn train_rows(&self) -> Result<Vec<TrainRow>, ResultsError> {
        read_train_csv(&self.dir.join("train.csv"))
    }
}

/// What a job's `config.yaml` says about its algorithm kind and env kwargs; read as
/// plain YAML so that `report` need not know the experiment schema. A missing or
/// unreadable config gives nothing (the summary, if any, is what the report relies on).
fn config_meta(dir: &Path) -> (Option<AgentKind>, serde_json::Value) {
    let Ok(text) = crate::fsafe::read_to_string(&dir.join("config.yaml")) else {
        return (None, serde_json::Value::Null);
    };
    let Ok(v) = serde_yaml::from_str::<serde_yaml::Value>(&text) else {
        return (None, serde_json::Value::Null);
    };
    let kind = v
        .get("agent")
        .and_then(|a| a.get("kind"))
        .and_then(|k| k.as_str())
        .and_then(AgentKind::parse);
    let kwargs = v
        .get("env_kwargs")
        .and_then(|k| serde_json::to_value(k).ok())
        .unwrap_or(serde_json::Value::Null);
    (kind, kwargs)
}

/// Reads the state of one job folder.
pub fn job_status(dir: &Path) -> Result<JobStatus, ResultsError> {
    let summary = dir.join("summary.json");
    if summary.exists() {
        let s: Summary = read_json(&summary)?;
        // summary.json is written last: without the files before it the folder was
        // damaged after the job finished, and its numbers cannot be trusted alone.
        for name in ["train.csv", "test.csv"] {
            if !dir.join(name).is_file() {
                return Err(ResultsError::Corrupt {
                    path: dir.join(name).display().to_string(),
                    message: "missing, though summary.json says the job is done: the folder is incomplete (restore the file, or delete the job folder to run it again)".into(),
                });
            }
        }
        return Ok(JobStatus::Done(s));
    }
    let failure = dir.join("failure.json");
    if failure.exists() {
        return Ok(JobStatus::Failed(read_json(&failure)?));
    }
    Ok(JobStatus::Unfinished)
}

/// The files every `run` writes into a job's folder that the folder of a job with a
/// summary.json lacks (`config.yaml`: `status` and `play` read it). `report` and `check`
/// need only summary.json, train.csv and test.csv ([`job_status`]), which hand-made and
/// old folders hold too; `run` reruns, and `status` names, a job folder this finds
/// incomplete.
pub fn missing_run_files(dir: &Path) -> Vec<&'static str> {
    ["config.yaml"]
        .into_iter()
        .filter(|f| !dir.join(f).is_file())
        .collect()
}

fn subdirs(dir: &Path) -> Result<Vec<PathBuf>, ResultsError> {
    let mut v = Vec::new();
    for e in std::fs::read_dir(dir).map_err(io_err(dir))? {
        let p = e.map_err(io_err(dir))?.path();
        if p.is_dir()
            && !p
                .file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with('.'))
        {
            v.push(p);
        }
    }
    v.sort();
    Ok(v)
}

/// Every job folder under `root`, sorted by env, algo, seed.
///
/// A job's kind is the summary's `kind`, else `config.yaml`'s `agent.kind` (results
/// written before summaries recorded it), else the algorithm name when it is one of
/// `abq`, `bdq`, `ddpg`, `td3`, else unknown.
pub fn scan(root: &Path) -> Result<Vec<JobEntry>, ResultsError> {
    if !root.is_dir() {
        return Err(ResultsError::Io {
            path: root.display().to_string(),
            source: std::io::Error::new(std::io::ErrorKind::NotFound, "no such results folder"),
        });
    }
    let mut jobs = Vec::new();
    for env_dir in subdirs(root)? {
        for algo_dir in subdirs(&env_dir)? {
            for seed_dir in subdirs(&algo_dir)? {
                let name = seed_dir
                    .file_name()
                    .map(|n| n.to_string_lossy().to_string())
                    .unwrap_or_default();
                let Some(seed) = JobKey::parse_seed_folder(&name) else {
                    continue;
                };
                // An empty folder (made by hand, or by a tool gone wrong) is not a job.
                let is_job = ["config.yaml", "summary.json", "failure.json", "train.csv"]
                    .iter()
                    .any(|f| seed_dir.join(f).exists());
                if !is_job {
                    continue;
                }
                let status = job_status(&seed_dir)?;
                let name_of = |p: &Path| {
                    p.file_name()
                        .map(|n| n.to_string_lossy().to_string())
                        .unwrap_or_default()
                };
                let algo = name_of(&algo_dir);
                let (config_kind, env_kwargs) = config_meta(&seed_dir);
                let summary_kind = match &status {
                    JobStatus::Done(s) => s.kind,
                    _ => None,
                };
                // A job named like a kind with no recorded kind (a hand-made or very old
                // folder) is taken to be of that kind.
                let kind = summary_kind
                    .or(config_kind)
                    .or_else(|| AgentKind::parse(&algo));
                jobs.push(JobEntry {
                    env: name_of(&env_dir),
                    algo,
                    seed,
                    kind,
                    env_kwargs,
                    dir: seed_dir,
                    status,
                });
            }
        }
    }
    if jobs.is_empty() {
        return Err(ResultsError::Empty {
            path: root.display().to_string(),
        });
    }
    jobs.sort_by(|a, b| (&a.env, &a.algo, a.seed).cmp(&(&b.env, &b.algo, b.seed)));
    Ok(jobs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_round_trip_and_atomic_write() {
        let dir = tempfile::tempdir().unwrap();
        let rows = vec![
            TrainRow {
                episode: 0,
                env_steps: 10,
                ret: -1.5,
                length: 10,
                exploration: 1.0,
                loss: None,
                wall_seconds: 0.1,
                mean_q: None,
                metrics: Vec::new(),
            },
            TrainRow {
                episode: 1,
                env_steps: 20,
                ret: 2.25,
                length: 10,
                exploration: 0.9,
                loss: Some(0.5),
                wall_seconds: 0.2,
                mean_q: Some(-3.75),
                metrics: Vec::new(),
            },
        ];
        let p = dir.path().join("a/b/train.csv");
        write_atomic(&p, &to_csv(&rows)).unwrap();
        assert_eq!(read_csv::<TrainRow>(&p).unwrap(), rows);
        let text = std::fs::read_to_string(&p).unwrap();
        assert!(
            text.starts_with(
                "episode,env_steps,return,length,exploration,loss,mean_q,wall_seconds\n"
            ),
            "{text}"
        );
        // Files written before the mean_q column read with it empty.
        let old = dir.path().join("old.csv");
        std::fs::write(&old, "episode,env_steps,return,length,exploration,loss,wall_seconds\n0,10,-1.5,10,1.0,,0.1\n1,20,2.25,10,0.9,0.5,0.2\n").unwrap();
        let mut want = rows.clone();
        want[1].mean_q = None;
        assert_eq!(read_csv::<TrainRow>(&old).unwrap(), want);
        std::fs::remove_file(&old).unwrap();
        // No temp files are left behind.
        assert_eq!(std::fs::read_dir(p.parent().unwrap()).unwrap().count(), 1);
        // train.csv without agent metrics is byte for byte the rows' plain serde CSV
        // (what every file before the metrics holds), and reads back.
        assert_eq!(train_csv(&rows), to_csv(&rows));
        assert_eq!(read_train_csv(&p).unwrap(), rows);
        assert_eq!(train_rows_from(&to_csv(&rows)[..]).unwrap(), rows);
        // Old files read by the train.csv reader too.
        std::fs::write(&old, "episode,env_steps,return,length,exploration,loss,wall_seconds\n0,10,-1.5,10,1.0,,0.1\n1,20,2.25,10,0.9,0.5,0.2\n").unwrap();
        assert_eq!(read_train_csv(&old).unwrap(), want);
    }

    #[test]
    fn agent_metrics_are_columns_before_wall_seconds_and_read_back() {
        let row = |ep: usize, alpha: Option<f64>, h: Option<f64>| TrainRow {
            episode: ep,
            env_steps: 200 * (ep as u64 + 1),
            ret: -1000.5 + ep as f64,
            length: 200,
            exploration: 1.0,
            loss: alpha.map(|_| 0.5),
            mean_q: alpha.map(|_| -7.25),
            wall_seconds: 0.1 * ep as f64,
            metrics: vec![("alpha".into(), alpha), ("entropy".into(), h)],
        };
        let rows = vec![row(0, None, None), row(1, Some(0.9), Some(-0.123456789))];
        let bytes = train_csv(&rows);
        let text = String::from_utf8(bytes.clone()).unwrap();
        assert_eq!(
            text,
            "episode,env_steps,return,length,exploration,loss,mean_q,alpha,entropy,wall_seconds\n\
             0,200,-1000.5,200,1.0,,,,,0.0\n\
             1,400,-999.5,200,1.0,0.5,-7.25,0.9,-0.123456789,0.1\n"
        );
        assert_eq!(train_rows_from(&bytes[..]).unwrap(), rows);
        // The serde reader of the fixed columns ignores the metric columns.
        let plain: Vec<TrainRow> = csv::Reader::from_reader(&bytes[..])
            .deserialize()
            .collect::<Result<_, _>>()
            .unwrap();
        assert!(plain.iter().all(|r| r.metrics.is_empty()));
        assert_eq!(plain[1].mean_q, Some(-7.25));
        assert_eq!(plain[1].wall_seconds, 0.1);
        let bad = "episode,env_steps,return,length,exploration,loss,mean_q,alpha,wall_seconds\n0,1,0.0,1,1.0,,,x,0.0\n";
        let e = train_rows_from(bad.as_bytes()).unwrap_err();
        assert!(e.contains("alpha") && e.contains("row 1"), "{e}");
    }

    #[test]
    fn corrupt_summary_names_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let job = job_dir(dir.path(), "Pendulum-v1", "abq", 0);
        std::fs::create_dir_all(&job).unwrap();
        std::fs::write(job.join("summary.json"), b"{\"env\": ").unwrap();
        let e = scan(dir.path()).unwrap_err().to_string();
        assert!(e.contains("summary.json") && e.contains("corrupt"), "{e}");
    }

    fn summary_json(algo: &str, kind: Option<&str>) -> String {
        let kind = kind
            .map(|k| format!("\"kind\": \"{k}\", "))
            .unwrap_or_default();
        format!(
            "{{\"env\": \"Pendulum-v1\", \"algo\": \"{algo}\", {kind}\"seed\": 0, \
             \"train_episodes\": 1, \"env_steps\": 200, \"test_returns\": [-1.0], \
             \"test_mean\": -1.0, \"test_std\": 0.0, \"wall_seconds\": 1.0, \
             \"abq_bench_version\": \"0.1.0\", \"mujoco_version\": \"2.2.2\", \
             \"config_hash\": \"abc\"}}"
        )
    }

    #[test]
    fn kind_from_summary_then_config_then_name() {
        let dir = tempfile::tempdir().unwrap();
        let write = |algo: &str, kind: Option<&str>, config_kind: Option<&str>| {
            let job = job_dir(dir.path(), "Pendulum-v1", algo, 0);
            std::fs::create_dir_all(&job).unwrap();
            std::fs::write(job.join("summary.json"), summary_json(algo, kind)).unwrap();
            for f in ["train.csv", "test.csv"] {
                std::fs::write(job.join(f), "episode\n").unwrap();
            }
            if let Some(k) = config_kind {
                let yaml = format!(
                    "experiment: x\nenv: Pendulum-v1\nenv_kwargs: {{g: 9.0}}\nalgo: {algo}\nagent:\n  kind: {k}\n  lr: 0.001\nseed: 0\n"
                );
                std::fs::write(job.join("config.yaml"), yaml).unwrap();
            }
        };
        // New summaries carry the kind (it wins over a disagreeing config).
        write("abq-lr3e-4", Some("abq"), Some("bdq"));
        // Old summaries (no `kind` key) still load; the kind comes from config.yaml.
        write("variant", None, Some("bdq"));
        // No record at all: a kind name is its own kind, anything else is unknown.
        write("td3", None, None);
        write("mystery", None, None);
        let jobs = scan(dir.path()).unwrap();
        let kinds: Vec<(&str, Option<&str>)> = jobs
            .iter()
            .map(|j| (j.algo.as_str(), j.kind.map(AgentKind::name)))
            .collect();
        assert_eq!(
            kinds,
            [
                ("abq-lr3e-4", Some("abq")),
                ("mystery", None),
                ("td3", Some("td3")),
                ("variant", Some("bdq")),
            ]
        );
        assert_eq!(jobs[0].env_kwargs, serde_json::json!({"g": 9.0}));
        assert_eq!(jobs[1].env_kwargs, serde_json::Value::Null);
        let JobStatus::Done(s) = &jobs[3].status else {
            panic!("{:?}", jobs[3].status)
        };
        assert_eq!(s.kind, None);
        // A summary without a kind is written without the key (old readers keep working).
        let text = serde_json::to_string(s).unwrap();
        assert!(!text.contains("kind"), "{text}");
    }

    #[test]
    fn a_job_key_names_its_folder_and_reads_it_back() {
        let key = JobKey::new("Ant-v4", "decqn-25", 7);
        assert_eq!(key.to_string(), "Ant-v4/decqn-25/seed-7");
        let root = Path::new("results/x");
        assert_eq!(key.dir(root), root.join("Ant-v4/decqn-25/seed-7"));
        assert_eq!(job_dir(root, "Ant-v4", "decqn-25", 7), key.dir(root));
        let folder = key.dir(root);
        let last = folder.file_name().unwrap().to_str().unwrap();
        assert_eq!(JobKey::parse_seed_folder(last), Some(7));
        assert_eq!(
            JobKey::parse_seed_folder(&JobKey::seed_folder(u64::MAX)),
            Some(u64::MAX)
        );
        for not_a_job in [
            "seed-",
            "seed-x",
            "seed--1",
            "7",
            "Seed-7",
            "seed-18446744073709551616",
        ] {
            assert_eq!(JobKey::parse_seed_folder(not_a_job), None, "{not_a_job}");
        }
        // The scan finds a job where the key puts it, under the key's names.
        let dir = tempfile::tempdir().unwrap();
        let job = key.dir(dir.path());
        std::fs::create_dir_all(&job).unwrap();
        std::fs::write(job.join("train.csv"), "episode\n").unwrap();
        let found = scan(dir.path()).unwrap();
        assert_eq!(found.len(), 1);
        assert_eq!(found[0].key(), key);
        assert_eq!(found[0].dir, job);
    }

    #[test]
    fn a_summary_writes_its_kind_as_the_name() {
        let mut s: Summary =
            serde_json::from_str(&summary_json("decqn-25", Some("decqn"))).unwrap();
        assert_eq!(s.kind, Some(AgentKind::Decqn));
        assert!(serde_json::to_string(&s)
            .unwrap()
            .contains("\"kind\":\"decqn\""));
        for k in AgentKind::ALL {
            s.kind = Some(k);
            let text = serde_json::to_string(&s).unwrap();
            assert!(
                text.contains(&format!("\"kind\":\"{}\"", k.name())),
                "{text}"
            );
            assert_eq!(serde_json::from_str::<Summary>(&text).unwrap(), s);
        }
    }

    #[test]
    fn mean_and_std() {
        assert_eq!(mean_std(&[1.0, 3.0]), (2.0, 1.0));
    }
}
