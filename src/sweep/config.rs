//! Experiment files (YAML): the schema, validation with file/line/key errors, and the
//! expansion of a sweep into jobs.
//!
//! ```yaml
//! name: quick
//! seeds: [0, 1]
//! train_episodes: 30          # shared defaults ...
//! test_episodes: 5
//! algorithms:                 # named algorithm configs: kind + every hyperparameter
//!   abq: {kind: abq, lr: 1.0e-4}
//!   td3: {kind: td3}
//! envs:
//!   - id: HalfCheetah-v4
//!     kwargs: {ctrl_cost_weight: 0.1}   # Gymnasium constructor kwargs
//!     train_episodes: 50                # ... with per-env overrides
//!     algorithms: [abq, td3]            # subset (default: all)
//!     overrides:                        # per-env hyperparameter overrides
//!       abq: {lr: 5.0e-5}
//!     seeds: {abq: [0, 1, 2, 3]}        # more seeds for some (or `[..]`: all) algorithms
//! ```
//! Algorithm mappings may use YAML anchors and merge keys (`<<: *name`), with the shared
//! blocks kept under the top-level `shared:` key.

use crate::agent::{memory, AgentConfig};
use crate::env::{self, ModelSource};
use crate::input;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::Path;
use std::time::Duration;

/// An experiment file that cannot be used; the message names file, line, column and key.
#[derive(Debug, thiserror::Error)]
#[error("{file}{}: {message}", location.map(|(l, c)| format!(":{l}:{c}")).unwrap_or_default())]
pub struct ConfigError {
    /// The experiment file.
    pub file: String,
    /// 1-based line and column, when known.
    pub location: Option<(usize, usize)>,
    /// What is wrong, naming the key.
    pub message: String,
}

fn default_test_episodes() -> usize {
    100
}

/// The most training or test episodes a job may have (and `play` or `env random-score`
/// may run): 500 times the paper's 2000. A job keeps a row per episode in memory, so a
/// count far past this is a typo that would end in an aborted allocation, not a run.
pub const MAX_EPISODES: usize = 1_000_000;

/// Refuses 0 and more than [`MAX_EPISODES`] for the count `key`.
pub fn check_episodes(key: &str, n: usize) -> Result<(), String> {
    if n == 0 {
        return Err(format!("{key} must be at least 1, found 0"));
    }
    if n > MAX_EPISODES {
        return Err(format!(
            "{key}: {n} is more than the {MAX_EPISODES} episodes a job may have"
        ));
    }
    Ok(())
}

/// One environment of a sweep.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvEntry {
    /// Gymnasium id, e.g. `Ant-v4`.
    pub id: String,
    /// Gymnasium constructor kwargs.
    #[serde(default)]
    pub kwargs: Option<serde_yaml::Value>,
    /// Overrides the file's `train_episodes` for this env.
    #[serde(default)]
    pub train_episodes: Option<usize>,
    /// Overrides the file's `test_episodes` for this env.
    #[serde(default)]
    pub test_episodes: Option<usize>,
    /// Only these algorithm names (default: all of the file's).
    #[serde(default)]
    pub algorithms: Option<Vec<String>>,
    /// Per-algorithm hyperparameter overrides for this env (merged over the shared config).
    #[serde(default)]
    pub overrides: BTreeMap<String, serde_yaml::Value>,
    /// Overrides the file's `seeds` for this env: one list for all its algorithms, or a
    /// list per algorithm name (algorithms not named keep the file's seeds). More seeds
    /// where a comparison needs them (`abq-bench plan`) without rerunning the rest.
    #[serde(default)]
    pub seeds: Option<EnvSeeds>,
}

/// An env entry's `seeds`: `[0, 1, 2]`, or `{abq: [0, ..., 9], bdq: [0, ..., 9]}`.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum EnvSeeds {
    /// The same seeds for every algorithm of the env.
    All(Vec<u64>),
    /// Seeds per algorithm name; the others keep the file's.
    PerAlgorithm(BTreeMap<String, Vec<u64>>),
}

/// The top level of an experiment file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExperimentFile {
    /// Name of the sweep (used for the default output folder).
    pub name: String,
    /// Free text, e.g. where the protocol comes from.
    #[serde(default)]
    pub description: Option<String>,
    /// Seeds; one job per (env, algorithm, seed).
    pub seeds: Vec<u64>,
    /// Training episodes per job (paper: 2000).
    pub train_episodes: usize,
    /// Greedy test episodes per job after training (paper: 100).
    #[serde(default = "default_test_episodes")]
    pub test_episodes: usize,
    /// Shared hyperparameter blocks, to be pulled into algorithms with YAML anchors and
    /// merge keys (`<<: *name`); not used otherwise.
    #[serde(default)]
    pub shared: Option<serde_yaml::Value>,
    /// Named algorithm configs (`kind` + hyperparameters; defaults fill the rest).
    pub algorithms: BTreeMap<String, serde_yaml::Value>,
    /// Environments, in order.
    pub envs: Vec<EnvEntry>,
    /// Wall time between mid-job checkpoints (`10m` by default, `0` turns them off).
    #[serde(default)]
    pub checkpoint_every: Option<String>,
    /// Layout of each job's random streams (`rng::JobStreams`): 1, the default, is the
    /// layout every committed result was made with; 2 gives every consumer its own stream.
    #[serde(default = "rng_streams_v1")]
    pub rng_streams: u32,
}

/// The stream layout of every job made before the key existed.
fn rng_streams_v1() -> u32 {
    1
}

/// Left out of a job's JSON at 1, so that every hash written before the key stays valid.
fn is_rng_streams_v1(v: &u32) -> bool {
    *v == 1
}

/// One (env, algorithm, seed) job, fully resolved: everything its result depends on.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct JobConfig {
    /// The sweep's name.
    pub experiment: String,
    /// Gymnasium env id.
    pub env: String,
    /// Gymnasium constructor kwargs (JSON object, or null for the defaults).
    pub env_kwargs: serde_json::Value,
    /// The algorithm's name in the experiment file.
    pub algo: String,
    /// Every hyperparameter of the agent, defaults included.
    pub agent: AgentConfig,
    /// Seed of the agent, the env resets and the exploration.
    pub seed: u64,
    /// Training episodes.
    pub train_episodes: usize,
    /// Greedy test episodes.
    pub test_episodes: usize,
    /// Layout of the job's random streams (`rng::JobStreams`); absent means 1, the layout
    /// of every job made before the key existed.
    #[serde(default = "rng_streams_v1", skip_serializing_if = "is_rng_streams_v1")]
    pub rng_streams: u32,
}

impl JobConfig {
    /// `<env>/<algo>/seed-<k>`, the job's folder under the results root and its name.
    pub fn key(&self) -> String {
        format!("{}/{}/seed-{}", self.env, self.algo, self.seed)
    }

    /// sha256 of the canonical JSON of the config (first 16 hex digits): the job's
    /// identity, which its results folder and checkpoints carry. It survives growth by one
    /// rule: a key added later reproduces the old behaviour at its default and is left out
    /// of the JSON while at that default (`agent::config::is_default`), so every hash
    /// written before stays valid; `tests/data/config-hashes.tsv` holds the hash of every
    /// job of `experiments/*.yaml` and a test fails when one changes.
    pub fn hash(&self) -> String {
        identity_hash(self)
    }
}

/// sha256 of `value`'s JSON, first 16 hex digits. serde_json writes struct fields in
/// declaration order and map keys sorted, so the text, and the hash, depend only on the
/// values (and on which fields are written: see [`JobConfig::hash`]).
pub fn identity_hash<T: Serialize>(value: &T) -> String {
    let json = serde_json::to_string(value).expect("configs serialise");
    Sha256::digest(json.as_bytes())
        .iter()
        .take(8)
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// A validated sweep: its jobs in run order.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The file's name field.
    pub name: String,
    /// The jobs, env-major then algorithm then seed.
    pub jobs: Vec<JobConfig>,
    /// `checkpoint_every`: wall time between checkpoints of a running job; `Some(None)`
    /// turns periodic checkpoints off, `None` leaves the default. Not part of any job's
    /// config (it does not change results).
    pub checkpoint_every: Option<Option<Duration>>,
    /// The file's name and text, to point [`Sweep::preflight`]'s errors at a line.
    source: (String, String),
}

/// Parses `90s`, `45m`, `2h30m`, `1h 5m` (humantime's units); `0` alone means zero.
pub fn parse_duration(text: &str) -> Result<Duration, String> {
    let t = text.trim();
    if t == "0" {
        return Ok(Duration::ZERO);
    }
    if t.starts_with('-') {
        return Err(format!("a duration cannot be negative, found {text:?}"));
    }
    humantime::parse_duration(t)
        .map_err(|e| format!("expected a duration such as 90s, 45m or 2h30m, found {text:?} ({e})"))
}

/// Where a key is defined: searches for each path element in turn, each after the
/// previous one (block or flow style); an element `@text` matches a value such as an env
/// id. None unless the whole path is found. Good enough to point a user at the line.
fn locate(text: &str, path: &[&str]) -> Option<(usize, usize)> {
    let mut from = 0;
    let mut found = None;
    for key in path {
        let hit = text.lines().enumerate().skip(from).find_map(|(i, line)| {
            let code = line.split(" #").next().unwrap_or(line);
            if let Some(value) = key.strip_prefix('@') {
                return code.find(value).map(|pos| (i + 1, pos + 1));
            }
            code.match_indices(key).find_map(|(pos, _)| {
                let before = code[..pos].chars().last();
                let after = code[pos + key.len()..]
                    .trim_start_matches(['"', '\''])
                    .trim_start();
                let starts_ok = matches!(before, None | Some(' ' | '{' | ',' | '-' | '"' | '\''));
                (starts_ok && after.starts_with(':')).then_some((i + 1, pos + 1))
            })
        })?;
        from = hit.0 - 1;
        found = Some(hit);
    }
    found
}

/// A key given twice would otherwise be last-one-wins (serde maps); YAML's own value type
/// refuses duplicates, so the text is parsed into it first, and both lines are named.
fn refuse_duplicate_keys(text: &str, file: &str) -> Result<(), ConfigError> {
    let Err(e) = serde_yaml::from_str::<serde_yaml::Value>(text) else {
        return Ok(());
    };
    let msg = e.to_string();
    let Some(key) = msg
        .split_once("duplicate entry with key \"")
        .and_then(|(_, rest)| rest.split_once('"'))
        .map(|(k, _)| k.to_string())
    else {
        // Other YAML errors are reported by the typed parse, with its location.
        return Ok(());
    };
    let lines = duplicate_lines(text, &key);
    let where_ = match lines.as_slice() {
        [a, b, ..] if a == b => format!(" (twice on line {a})"),
        [a, b, ..] => format!(" (lines {a} and {b})"),
        _ => String::new(),
    };
    Err(ConfigError {
        file: file.to_string(),
        location: lines.first().map(|&l| (l, 1)),
        message: format!(
            "key '{key}' is given twice in one mapping{where_}; the first would be silently lost"
        ),
    })
}

/// The top-level fields: a usable name, seeds, episode counts, algorithms and envs.
fn check_header(exp: &ExperimentFile, text: &str, file: &str) -> Result<(), ConfigError> {
    let err = |location: Option<(usize, usize)>, message: String| ConfigError {
        file: file.to_string(),
        location,
        message,
    };
    let at = |path: &[&str]| locate(text, path);
    // The name is the default results folder `results/<name>`: a path would write
    // outside it.
    if !is_plain_name(&exp.name) {
        return Err(err(
            at(&["name"]),
            format!(
                "name: {:?} must be a plain folder name (letters, digits, '-', '_', '.'; not starting with '.'), since results go to results/<name>",
                exp.name
            ),
        ));
    }
    if exp.seeds.is_empty() {
        return Err(err(
            at(&["seeds"]),
            "seeds: at least one seed is needed".into(),
        ));
    }
    let mut seen = std::collections::BTreeSet::new();
    for s in &exp.seeds {
        if !seen.insert(s) {
            return Err(err(
                at(&["seeds"]),
                format!("seeds: seed {s} is listed twice"),
            ));
        }
    }
    for (key, n) in [
        ("train_episodes", exp.train_episodes),
        ("test_episodes", exp.test_episodes),
    ] {
        check_episodes(key, n).map_err(|m| err(at(&[key]), m))?;
    }
    if !crate::rng::JobStreams::LAYOUTS.contains(&exp.rng_streams) {
        return Err(err(
            at(&["rng_streams"]),
            format!(
                "rng_streams must be 1 (the layout of every result made before the key) or 2 (a stream per consumer), found {}",
                exp.rng_streams
            ),
        ));
    }
    if exp.algorithms.is_empty() {
        return Err(err(
            at(&["algorithms"]),
            "algorithms: at least one algorithm is needed".into(),
        ));
    }
    if exp.envs.is_empty() {
        return Err(err(
            at(&["envs"]),
            "envs: at least one environment is needed".into(),
        ));
    }
    // An algorithm's name is a folder of every job's key and a field of jobs.tsv, the
    // markdown tables and the Slurm script: a newline, a tab or `$(...)` in it would split
    // rows or reach a shell, so it is held to the name's plain set.
    for name in exp.algorithms.keys() {
        if !is_plain_name(name) {
            return Err(err(
                at(&["algorithms", name]).or_else(|| at(&["algorithms"])),
                format!(
                    "algorithm name {name:?} must be a plain folder name (letters, digits, '-', '_', '.'; not starting with '.'), since it names every job's folder"
                ),
            ));
        }
    }
    Ok(())
}

/// A name that is safe as a folder, a TSV field and a word of a shell script: ASCII
/// letters, digits, `-`, `_` and `.`, not empty and not starting with `.`.
pub fn is_plain_name(name: &str) -> bool {
    !name.is_empty()
        && !name.starts_with('.')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
}

/// An error of env `id`'s kwargs, at the key it names if it names one, else at the
/// kwargs or the env entry.
fn kwargs_error(text: &str, file: &str, id: &str, msg: String) -> ConfigError {
    let env_key = format!("@{id}");
    let location = field_in(&msg)
        .and_then(|k| locate(text, &["envs", &env_key, "kwargs", &k]))
        .or_else(|| locate(text, &["envs", &env_key, "kwargs"]))
        .or_else(|| locate(text, &["envs", &env_key]));
    ConfigError {
        file: file.to_string(),
        location,
        message: format!("envs[{id}]: {msg}"),
    }
}

/// Whether one job of `agent` fits this machine's memory; else the key that makes it
/// big and the message.
fn fits_in_memory(
    agent: &AgentConfig,
    obs_dim: usize,
    action_dim: usize,
    env: &str,
    algo: &str,
) -> Result<(), (&'static str, String)> {
    let Some(have) = memory::machine_memory() else {
        return Ok(());
    };
    let m = memory::job_memory(agent, obs_dim, action_dim);
    if m.bytes() <= have {
        return Ok(());
    }
    let key = if m.buffer_bytes >= m.nets_bytes {
        "buffer_size"
    } else {
        agent.kind().width_key()
    };
    Err((
        key,
        format!(
            "algorithms.{algo}.{key}: a job on {env} needs about {} (replay buffer {}, networks and batches {}), this machine has {}",
            memory::human_bytes(m.bytes()),
            memory::human_bytes(m.buffer_bytes),
            memory::human_bytes(m.nets_bytes),
            memory::human_bytes(have)
        ),
    ))
}

/// Refuses to run `in_flight` jobs at a time when the largest of them together exceed
/// this machine's memory (each fits alone: [`Sweep::parse`] checked that).
pub fn check_memory(
    jobs: &[JobConfig],
    in_flight: usize,
    models: &ModelSource,
) -> Result<(), String> {
    let Some(have) = memory::machine_memory() else {
        return Ok(());
    };
    let mut need: Vec<(u64, String)> = Vec::new();
    // Each env made once (a list may hold one job many times: `bench sweep`'s copies).
    let mut dims: Vec<(&JobConfig, (usize, usize))> = Vec::new();
    for j in jobs {
        let same = |(d, _): &&(&JobConfig, _)| d.env == j.env && d.env_kwargs == j.env_kwargs;
        let (obs, act) = match dims.iter().find(same) {
            Some(&(_, d)) => d,
            None => {
                let e = env::make(&j.env, &j.env_kwargs, models).map_err(|e| e.to_string())?;
                let d = (e.spec().obs_dim, e.spec().action_dim());
                dims.push((j, d));
                d
            }
        };
        let m = memory::job_memory(&j.agent, obs, act);
        need.push((m.bytes(), j.key()));
    }
    need.sort_by_key(|n| std::cmp::Reverse(n.0));
    let top = &need[..in_flight.min(need.len())];
    let sum = top.iter().fold(0u64, |s, (b, _)| s.saturating_add(*b));
    if top.len() > 1 && sum > have {
        return Err(format!(
            "--jobs {in_flight}: the {} largest jobs ({}) need about {} together, this machine has {}; run fewer at a time (--jobs) or with smaller buffer_size",
            top.len(),
            top.iter().map(|(_, k)| k.as_str()).collect::<Vec<_>>().join(", "),
            memory::human_bytes(sum),
            memory::human_bytes(have)
        ));
    }
    Ok(())
}

/// 1-based lines where `key` is written as a mapping key, the first two of the
/// indentation at which it occurs more than once (where a duplicate can be).
fn duplicate_lines(text: &str, key: &str) -> Vec<usize> {
    let mut by_col: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for (i, line) in text.lines().enumerate() {
        let code = line.split(" #").next().unwrap_or(line);
        let mut on_line = 0;
        for (pos, _) in code.match_indices(key) {
            let before = code[..pos].chars().last();
            let after = code[pos + key.len()..]
                .trim_start_matches(['"', '\''])
                .trim_start();
            if matches!(before, None | Some(' ' | '{' | ',' | '"' | '\'')) && after.starts_with(':')
            {
                by_col.entry(pos).or_default().push(i + 1);
                on_line += 1;
            }
        }
        // Twice in one flow mapping (`{a: 1, a: 2}`).
        if on_line > 1 {
            return vec![i + 1, i + 1];
        }
    }
    by_col
        .into_values()
        .find(|v| v.len() > 1)
        .map(|v| v[..2].to_vec())
        .unwrap_or_default()
}

/// Pulls the field name out of serde messages like "unknown field `lrr`, expected ...".
fn field_in(message: &str) -> Option<String> {
    let start = message.find('`')? + 1;
    let end = start + message[start..].find('`')?;
    Some(message[start..end].to_string())
}

fn yaml_to_json(v: &serde_yaml::Value) -> Result<serde_json::Value, String> {
    // JSON has no NaN or infinity: serde_json would turn them into null silently.
    fn finite(v: &serde_yaml::Value, path: &str) -> Result<(), String> {
        match v {
            serde_yaml::Value::Number(n) if n.as_f64().is_some_and(|x| !x.is_finite()) => {
                Err(format!("{path}: {n} is not a finite number"))
            }
            serde_yaml::Value::Sequence(s) => s
                .iter()
                .enumerate()
                .try_for_each(|(i, x)| finite(x, &format!("{path}[{i}]"))),
            serde_yaml::Value::Mapping(m) => m.iter().try_for_each(|(k, x)| {
                let k = k
                    .as_str()
                    .map(str::to_string)
                    .unwrap_or_else(|| format!("{k:?}"));
                finite(x, &format!("{path}.{k}"))
            }),
            _ => Ok(()),
        }
    }
    finite(v, "kwargs")?;
    serde_json::to_value(v).map_err(|e| e.to_string())
}

/// Merges `over` into `base` (mapping keys of `over` win; nested mappings merge).
fn merge(base: &mut serde_yaml::Value, over: &serde_yaml::Value) {
    match (base, over) {
        (serde_yaml::Value::Mapping(b), serde_yaml::Value::Mapping(o)) => {
            for (k, v) in o {
                match b.get_mut(k) {
                    Some(bv) if bv.is_mapping() && v.is_mapping() => merge(bv, v),
                    _ => {
                        b.insert(k.clone(), v.clone());
                    }
                }
            }
        }
        (b, o) => *b = o.clone(),
    }
}

/// The parse of one experiment file after its header checks: the text (to locate keys
/// for error messages) and the typed file.
struct Parser<'a> {
    text: &'a str,
    file: &'a str,
    exp: &'a ExperimentFile,
}

impl Parser<'_> {
    fn err(&self, location: Option<(usize, usize)>, message: String) -> ConfigError {
        ConfigError {
            file: self.file.to_string(),
            location,
            message,
        }
    }

    fn at(&self, path: &[&str]) -> Option<(usize, usize)> {
        locate(self.text, path)
    }

    fn env_at(&self, e: &EnvEntry) -> Option<(usize, usize)> {
        self.at(&["envs", &format!("@{}", e.id)])
    }

    /// An error of env entry `e`'s kwargs, at the key it names if it names one.
    fn kwargs_error(&self, e: &EnvEntry, msg: String) -> ConfigError {
        kwargs_error(self.text, self.file, &e.id, msg)
    }

    /// The jobs of one env entry: every algorithm it runs, for every seed.
    fn env_jobs(&self, e: &EnvEntry) -> Result<Vec<JobConfig>, ConfigError> {
        let env_at = self.env_at(e);
        if !env::ENV_IDS.contains(&e.id.as_str()) {
            return Err(self.err(
                env_at,
                format!(
                    "envs: unknown environment '{}'; known: {}",
                    e.id,
                    env::ENV_IDS.join(", ")
                ),
            ));
        }
        let kwargs = self.kwargs(e)?;
        // Parse the kwargs into the env's typed kwargs (no model is loaded here): unknown
        // or ill-typed ones fail now, not hours later.
        let registered =
            env::registry::lookup(&e.id).map_err(|x| self.err(env_at, x.to_string()))?;
        registered
            .parse_kwargs(&kwargs)
            .map_err(|x| self.kwargs_error(e, x.to_string()))?;
        let exp = self.exp;
        let train_episodes = e.train_episodes.unwrap_or(exp.train_episodes);
        let test_episodes = e.test_episodes.unwrap_or(exp.test_episodes);
        for (key, n) in [
            ("train_episodes", train_episodes),
            ("test_episodes", test_episodes),
        ] {
            check_episodes(key, n).map_err(|m| {
                let at = self.at(&["envs", &format!("@{}", e.id), key]).or(env_at);
                self.err(at, format!("envs[{}].{m}", e.id))
            })?;
        }
        let algorithms = self.algorithms_of(e)?;
        let mut jobs = Vec::new();
        for algo in &algorithms {
            let agent = self.resolve(algo, e.overrides.get(algo), &e.id)?;
            for &seed in self.seeds_of(e, algo, &algorithms)? {
                jobs.push(JobConfig {
                    experiment: exp.name.clone(),
                    env: e.id.clone(),
                    env_kwargs: kwargs.clone(),
                    algo: algo.clone(),
                    agent: agent.clone(),
                    seed,
                    train_episodes,
                    test_episodes,
                    rng_streams: exp.rng_streams,
                });
            }
        }
        Ok(jobs)
    }

    /// The seeds env entry `e` runs `algo` with: its own `seeds` (for all its algorithms
    /// or for this one), else the file's; each list non-empty and without repeats, and a
    /// per-algorithm map naming only algorithms the entry runs.
    fn seeds_of<'e>(
        &'e self,
        e: &'e EnvEntry,
        algo: &str,
        algorithms: &[String],
    ) -> Result<&'e [u64], ConfigError> {
        let at = || {
            self.at(&["envs", &format!("@{}", e.id), "seeds"])
                .or(self.env_at(e))
        };
        let seeds: &[u64] = match &e.seeds {
            None => &self.exp.seeds,
            Some(EnvSeeds::All(list)) => list,
            Some(EnvSeeds::PerAlgorithm(map)) => {
                if let Some(unknown) = map.keys().find(|a| !algorithms.contains(a)) {
                    return Err(self.err(
                        at(),
                        format!(
                            "envs[{}].seeds: '{unknown}' is not an algorithm this env runs ({})",
                            e.id,
                            algorithms.join(", ")
                        ),
                    ));
                }
                map.get(algo).map(Vec::as_slice).unwrap_or(&self.exp.seeds)
            }
        };
        if seeds.is_empty() {
            return Err(self.err(
                at(),
                format!(
                    "envs[{}].seeds: at least one seed is needed for {algo}",
                    e.id
                ),
            ));
        }
        let mut seen = std::collections::BTreeSet::new();
        if let Some(s) = seeds.iter().find(|s| !seen.insert(**s)) {
            return Err(self.err(
                at(),
                format!("envs[{}].seeds: seed {s} is listed twice for {algo}", e.id),
            ));
        }
        Ok(seeds)
    }

    /// The env's kwargs as JSON (`Null` when none or empty), refusing non-mappings and
    /// numbers JSON cannot hold.
    fn kwargs(&self, e: &EnvEntry) -> Result<serde_json::Value, ConfigError> {
        let at = || self.at(&["envs", &format!("@{}", e.id), "kwargs"]);
        let kwargs = match &e.kwargs {
            None | Some(serde_yaml::Value::Null) => serde_json::Value::Null,
            Some(v) if !v.is_mapping() => {
                return Err(self.err(
                    at(),
                    format!(
                        "envs[{}].kwargs must be a mapping of Gymnasium constructor kwargs (name: value), found {}",
                        e.id,
                        match v {
                            serde_yaml::Value::Sequence(_) => "a list",
                            serde_yaml::Value::String(_) => "a string",
                            _ => "a scalar",
                        }
                    ),
                ))
            }
            Some(v) => yaml_to_json(v)
                .map_err(|m| self.err(at(), format!("envs[{}].kwargs: {m}", e.id)))?,
        };
        Ok(if kwargs.as_object().is_some_and(|o| o.is_empty()) {
            serde_json::Value::Null
        } else {
            kwargs
        })
    }

    /// The algorithms an env entry runs (all of the file's unless it lists some), each
    /// one the file defines, overrides included.
    fn algorithms_of(&self, e: &EnvEntry) -> Result<Vec<String>, ConfigError> {
        let defined = &self.exp.algorithms;
        let algos: Vec<String> = match &e.algorithms {
            Some(list) => list.clone(),
            None => defined.keys().cloned().collect(),
        };
        for a in algos.iter().chain(e.overrides.keys()) {
            if !defined.contains_key(a) {
                return Err(self.err(
                    self.at(&["envs", &format!("@{}", e.id), &format!("@{a}")])
                        .or(self.env_at(e)),
                    format!(
                        "envs[{}]: unknown algorithm '{a}'; the file defines: {}",
                        e.id,
                        defined.keys().cloned().collect::<Vec<_>>().join(", ")
                    ),
                ));
            }
        }
        Ok(algos)
    }

    /// One algorithm's config (shared, with the env's override merged over it) as a
    /// typed, validated [`AgentConfig`]; errors point at the key in the override or in
    /// the shared config, wherever it sits.
    fn resolve(
        &self,
        algo: &str,
        over: Option<&serde_yaml::Value>,
        env_id: &str,
    ) -> Result<AgentConfig, ConfigError> {
        let env_key = format!("@{env_id}");
        let mut v = self.exp.algorithms[algo].clone();
        v.apply_merge().map_err(|e| {
            self.err(
                self.at(&["algorithms", algo]),
                format!("algorithms.{algo}: {e}"),
            )
        })?;
        let (origin, path): (String, Vec<&str>) = match over {
            Some(o) => {
                let mut o = o.clone();
                o.apply_merge().map_err(|e| {
                    self.err(
                        self.at(&["envs", &env_key, "overrides", algo]),
                        e.to_string(),
                    )
                })?;
                merge(&mut v, &o);
                (
                    format!("envs[{env_id}].overrides.{algo} over algorithms.{algo}"),
                    vec!["envs", &env_key, "overrides", algo],
                )
            }
            None => (format!("algorithms.{algo}"), vec!["algorithms", algo]),
        };
        // The key in the override path, else in the shared config, else the block.
        let locate_key = |key: &str| {
            let mut p = path.clone();
            p.push(key);
            self.at(&p)
                .or_else(|| self.at(&["algorithms", algo, key]))
                .or_else(|| self.at(&path))
        };
        let cfg: AgentConfig = serde_yaml::from_value(v).map_err(|e| {
            let msg = e.to_string();
            let loc = match field_in(&msg) {
                Some(k) => locate_key(&k),
                None => self.at(&path),
            };
            self.err(loc, format!("{origin}: {msg}"))
        })?;
        cfg.validate()
            .map_err(|e| self.err(locate_key(e.leaf()), format!("{origin}: {e}")))?;
        Ok(cfg)
    }

    /// `checkpoint_every`: `None` when the file does not set it, `Some(None)` for `0`.
    fn checkpoint_every(&self) -> Result<Option<Option<Duration>>, ConfigError> {
        let Some(t) = &self.exp.checkpoint_every else {
            return Ok(None);
        };
        let d = parse_duration(t).map_err(|m| {
            self.err(
                self.at(&["checkpoint_every"]),
                format!("checkpoint_every: {m}"),
            )
        })?;
        Ok(Some((!d.is_zero()).then_some(d)))
    }
}

impl Sweep {
    /// Reads, validates and expands the experiment file at `path`. Pure: no model is
    /// loaded and nothing of this machine is asked ([`Sweep::preflight`] does that).
    pub fn load(path: &Path) -> Result<Sweep, ConfigError> {
        let file = path.display().to_string();
        let text = input::read_text_bounded(path, input::SWEEP_MAX_BYTES, "an experiment file")
            .map_err(|e| ConfigError {
                file: file.clone(),
                location: None,
                message: format!("cannot read: {e}"),
            })?;
        Sweep::parse(&text, &file)
    }

    /// [`Sweep::load`], then [`Sweep::preflight`] with `models` (what `--models DIR`
    /// gives): what `run`, `validate` and the benchmarks read, on the machine that runs.
    pub fn load_with(path: &Path, models: &ModelSource) -> Result<Sweep, ConfigError> {
        let sweep = Sweep::load(path)?;
        sweep.preflight(models)?;
        Ok(sweep)
    }

    /// [`Sweep::parse`], then [`Sweep::preflight`] with `models`.
    pub fn parse_with(text: &str, file: &str, models: &ModelSource) -> Result<Sweep, ConfigError> {
        let sweep = Sweep::parse(text, file)?;
        sweep.preflight(models)?;
        Ok(sweep)
    }

    /// What this machine must offer the sweep, with errors at the file's lines: each env
    /// made once from `models` (a model that does not load, or kwargs it refuses), and
    /// each job's replay buffer and networks within this machine's memory (a size no job
    /// can allocate fails here, naming the key, not as an abort that takes every running
    /// job down). `slurm` skips it: its tasks run on other machines.
    pub fn preflight(&self, models: &ModelSource) -> Result<(), ConfigError> {
        let (file, text) = (&self.source.0, &self.source.1);
        let mut made: Vec<(&str, usize, usize)> = Vec::new();
        for j in &self.jobs {
            let dims = match made.iter().find(|m| m.0 == j.env) {
                Some(&(_, o, a)) => (o, a),
                None => {
                    let e = env::make(&j.env, &j.env_kwargs, models)
                        .map_err(|x| kwargs_error(text, file, &j.env, x.to_string()))?;
                    let dims = (e.spec().obs_dim, e.spec().action_dim());
                    made.push((&j.env, dims.0, dims.1));
                    dims
                }
            };
            if let Err((key, m)) = fits_in_memory(&j.agent, dims.0, dims.1, &j.env, &j.algo) {
                let location = locate(text, &["algorithms", &j.algo, key])
                    .or_else(|| locate(text, &["algorithms", &j.algo]));
                return Err(ConfigError {
                    file: file.to_string(),
                    location,
                    message: m,
                });
            }
        }
        Ok(())
    }

    /// Validates and expands experiment text; `file` names it in errors: the file's
    /// header, then each env entry (its kwargs parsed, its algorithms resolved), then the
    /// sweep-level options. Pure, as [`Sweep::load`].
    pub fn parse(text: &str, file: &str) -> Result<Sweep, ConfigError> {
        refuse_duplicate_keys(text, file)?;
        let exp: ExperimentFile = serde_yaml::from_str(text).map_err(|e| {
            let loc = e.location().map(|l| (l.line(), l.column()));
            let loc = loc.or_else(|| field_in(&e.to_string()).and_then(|k| locate(text, &[&k])));
            ConfigError {
                file: file.to_string(),
                location: loc,
                message: e.to_string(),
            }
        })?;
        check_header(&exp, text, file)?;
        let p = Parser {
            text,
            file,
            exp: &exp,
        };
        let mut jobs = Vec::new();
        let mut env_ids = std::collections::BTreeSet::new();
        for e in &exp.envs {
            if !env_ids.insert(e.id.clone()) {
                return Err(p.err(p.env_at(e), format!("envs: '{}' is listed twice", e.id)));
            }
            jobs.extend(p.env_jobs(e)?);
        }
        Ok(Sweep {
            checkpoint_every: p.checkpoint_every()?,
            name: exp.name,
            jobs,
            source: (file.to_string(), text.to_string()),
        })
    }

    /// The jobs whose key (`env/algo/seed-k`) matches `pattern` (`*` matches any run of
    /// characters; without `*` a substring match).
    pub fn filter(&self, pattern: &str) -> Vec<JobConfig> {
        self.jobs
            .iter()
            .filter(|j| matches_pattern(&j.key(), pattern))
            .cloned()
            .collect()
    }
}

/// Glob-style match with `*`, or substring match when there is no `*`.
pub fn matches_pattern(text: &str, pattern: &str) -> bool {
    if !pattern.contains('*') {
        return text.contains(pattern);
    }
    let parts: Vec<&str> = pattern.split('*').collect();
    let mut rest = text;
    for (i, p) in parts.iter().enumerate() {
        if i == 0 {
            if !rest.starts_with(p) {
                return false;
            }
            rest = &rest[p.len()..];
        } else if i == parts.len() - 1 {
            return rest.ends_with(p);
        } else {
            match rest.find(p) {
                Some(k) => rest = &rest[k + p.len()..],
                None => return false,
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_env_can_run_more_seeds_for_some_algorithms() {
        let keys = |text: &str| -> Vec<String> {
            Sweep::parse(text, "s.yaml")
                .unwrap()
                .jobs
                .iter()
                .map(JobConfig::key)
                .collect()
        };
        let per_algo = GOOD.replace(
            "    train_episodes: 1\n",
            "    train_episodes: 1\n  - id: Ant-v4\n    seeds: {abq: [0, 1, 2, 3]}\n",
        );
        let ant: Vec<String> = keys(&per_algo)
            .into_iter()
            .filter(|k| k.starts_with("Ant"))
            .collect();
        assert_eq!(
            ant,
            [
                "Ant-v4/abq/seed-0",
                "Ant-v4/abq/seed-1",
                "Ant-v4/abq/seed-2",
                "Ant-v4/abq/seed-3",
                "Ant-v4/td3/seed-0",
                "Ant-v4/td3/seed-1"
            ]
        );
        // The extra seeds leave every other job, and its hash, as it was.
        let before = Sweep::parse(GOOD, "s.yaml").unwrap();
        let after = Sweep::parse(&per_algo, "s.yaml").unwrap();
        assert_eq!(before.jobs[..], after.jobs[..before.jobs.len()]);
        let all = per_algo.replace("{abq: [0, 1, 2, 3]}", "[5]");
        assert_eq!(
            keys(&all)[keys(&all).len() - 2..],
            ["Ant-v4/abq/seed-5", "Ant-v4/td3/seed-5"]
        );
        for (bad, says, line) in [
            ("{dqn: [3]}", "'dqn' is not an algorithm this env runs", 18),
            ("{abq: [3, 3]}", "seed 3 is listed twice for abq", 18),
            ("[]", "at least one seed is needed", 18),
        ] {
            let e =
                Sweep::parse(&per_algo.replace("{abq: [0, 1, 2, 3]}", bad), "s.yaml").unwrap_err();
            assert!(e.message.contains(says), "{bad}: {e}");
            assert_eq!(e.location.map(|l| l.0), Some(line), "{bad}: {e}");
        }
    }

    #[test]
    fn parsing_asks_nothing_of_the_machine_the_preflight_does() {
        // A buffer no machine has, and models that are not there: both parse (a login
        // node can hand the sweep to Slurm) and both fail the preflight.
        let big = GOOD.replace("lr: 1.0e-3}", "lr: 1.0e-3, buffer_size: 900000000000}");
        let sweep = Sweep::parse(&big, "big.yaml").unwrap();
        let e = sweep.preflight(&ModelSource::Embedded).unwrap_err();
        assert_eq!(e.location.map(|l| l.0), Some(6), "{e}");
        assert!(e.message.contains("algorithms.abq.buffer_size"), "{e}");
        let sweep = Sweep::parse(GOOD, "m.yaml").unwrap();
        let nowhere = ModelSource::Dir("/nonexistent/models".into());
        let e = sweep.preflight(&nowhere).unwrap_err();
        assert!(e.to_string().contains("HalfCheetah-v4"), "{e}");
        assert!(e.to_string().contains("/nonexistent/models"), "{e}");
        assert!(Sweep::parse_with(GOOD, "t.yaml", &ModelSource::Embedded).is_ok());
    }

    #[test]
    fn a_key_added_at_its_old_default_leaves_the_hash_unchanged() {
        use crate::agent::config::is_default;
        #[derive(Serialize)]
        struct Before {
            lr: f64,
            bins: usize,
        }
        #[derive(Serialize)]
        struct After {
            lr: f64,
            bins: usize,
            #[serde(skip_serializing_if = "is_default")]
            n_step_extra: usize,
        }
        let before = identity_hash(&Before { lr: 1e-4, bins: 25 });
        let same = After {
            lr: 1e-4,
            bins: 25,
            n_step_extra: 0,
        };
        assert_eq!(identity_hash(&same), before);
        let used = After {
            n_step_extra: 2,
            ..same
        };
        assert_ne!(identity_hash(&used), before);
    }

    const GOOD: &str = "name: t
seeds: [0, 1]
train_episodes: 3
test_episodes: 2
algorithms:
  abq: {kind: abq, lr: 1.0e-3}
  td3:
    kind: td3
envs:
  - id: Pendulum-v1
    kwargs: {g: 9.81}
    overrides:
      abq: {gamma: 0.9}
  - id: HalfCheetah-v4
    algorithms: [td3]
    train_episodes: 1
";

    #[test]
    fn expands_into_jobs_with_overrides() {
        let s = Sweep::parse(GOOD, "good.yaml").unwrap();
        let keys: Vec<String> = s.jobs.iter().map(|j| j.key()).collect();
        assert_eq!(
            keys,
            [
                "Pendulum-v1/abq/seed-0",
                "Pendulum-v1/abq/seed-1",
                "Pendulum-v1/td3/seed-0",
                "Pendulum-v1/td3/seed-1",
                "HalfCheetah-v4/td3/seed-0",
                "HalfCheetah-v4/td3/seed-1"
            ]
        );
        match &s.jobs[0].agent {
            AgentConfig::Abq(c) => {
                assert_eq!(c.lr, 1e-3);
                assert_eq!(c.gamma, 0.9);
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(s.jobs[0].env_kwargs["g"], 9.81);
        assert_eq!(s.jobs[4].train_episodes, 1);
        assert_ne!(s.jobs[0].hash(), s.jobs[1].hash());
        assert_eq!(
            s.jobs[0].hash(),
            Sweep::parse(GOOD, "x").unwrap().jobs[0].hash()
        );
        assert_eq!(s.filter("HalfCheetah*").len(), 2);
        assert_eq!(s.filter("*/td3/seed-1").len(), 2);
    }

    fn bad(text: &str) -> String {
        Sweep::parse(text, "bad.yaml").unwrap_err().to_string()
    }

    #[test]
    fn errors_name_file_line_and_key() {
        let e = bad(&GOOD.replace("test_episodes: 2", "test_episodez: 2"));
        assert!(
            e.starts_with("bad.yaml:4:") && e.contains("test_episodez"),
            "{e}"
        );
        let e = bad(&GOOD.replace("lr: 1.0e-3", "lrr: 1.0e-3"));
        assert!(e.starts_with("bad.yaml:6:") && e.contains("lrr"), "{e}");
        let e = bad(&GOOD.replace("lr: 1.0e-3", "lr: -1.0"));
        assert!(
            e.starts_with("bad.yaml:6:") && e.contains("lr must be"),
            "{e}"
        );
        let e = bad(&GOOD.replace("gamma: 0.9", "gama: 0.9"));
        assert!(e.starts_with("bad.yaml:13:") && e.contains("gama"), "{e}");
        let e = bad(&GOOD.replace("train_episodes: 3", "train_episodes: 0"));
        assert!(
            e.starts_with("bad.yaml:3:") && e.contains("train_episodes"),
            "{e}"
        );
        let e = bad(&GOOD.replace("train_episodes: 3", "train_episodes: many"));
        assert!(
            e.starts_with("bad.yaml:3:") && e.contains("invalid type"),
            "{e}"
        );
        let e = bad(&GOOD.replace("id: HalfCheetah-v4", "id: Walker-v9"));
        assert!(
            e.starts_with("bad.yaml:14:") && e.contains("unknown environment 'Walker-v9'"),
            "{e}"
        );
        let e = bad(&GOOD.replace("kind: td3", "kind: sac"));
        assert!(e.contains("sac"), "{e}");
        let e = bad(&GOOD.replace("algorithms: [td3]", "algorithms: [sac]"));
        assert!(e.contains("unknown algorithm 'sac'"), "{e}");
        let e = bad(&GOOD.replace("{g: 9.81}", "{gravity: 9.81}"));
        assert!(
            e.starts_with("bad.yaml:11:") && e.contains("gravity"),
            "{e}"
        );
        let e = bad("name: [unclosed\n");
        assert!(e.starts_with("bad.yaml:"), "{e}");
        let e = bad(&GOOD.replace("kind: abq, lr: 1.0e-3", "kind: abq, bins: 1"));
        assert!(e.contains("bins"), "{e}");
    }

    #[test]
    fn merge_keys_share_hyperparameters() {
        let text = "name: m
seeds: [0]
train_episodes: 1
algorithms:
  shared: &shared {kind: bdq, lr: 0.002}
  abq: {<<: *shared, kind: abq}
envs: [{id: Pendulum-v1, algorithms: [abq]}]
";
        let s = Sweep::parse(text, "m.yaml").unwrap();
        assert!(matches!(&s.jobs[0].agent, AgentConfig::Abq(c) if c.lr == 0.002));
    }

    #[test]
    fn patterns() {
        assert!(matches_pattern("Ant-v4/abq/seed-0", "Ant"));
        assert!(matches_pattern("Ant-v4/abq/seed-0", "*abq*"));
        assert!(!matches_pattern("Ant-v4/abq/seed-0", "*bdq*"));
        assert!(matches_pattern("Ant-v4/abq/seed-0", "Ant-v4/*/seed-0"));
    }
}
