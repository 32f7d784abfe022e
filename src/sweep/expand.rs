//! An experiment file read into a [`Sweep`]: its header checked, each env entry's kwargs
//! parsed, each algorithm resolved (shared config, the env's override merged over it) and
//! validated, and every (env, algorithm, seed) expanded into a job, errors at the line of
//! their key.

use super::locate::{locate, refuse_duplicate_keys, serde_field, Source};
use super::preflight::EnvDims;
use super::schema::{
    check_episodes, check_train_steps, is_plain_name, parse_duration, ConfigError, EnvEntry,
    EnvSeeds, ExperimentFile, JobConfig, TrainBudget,
};
use super::select::matches_pattern;
use crate::agent::AgentConfig;
use crate::env;
use crate::input;
use std::path::Path;
use std::time::Duration;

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
    pub(super) source: (String, String),
    /// The dimensions of each env the preflight made, for the memory check to reuse.
    pub(super) dims: EnvDims,
}

/// The top-level fields: a usable name, seeds, episode counts, algorithms and envs.
fn check_header(exp: &ExperimentFile, src: Source) -> Result<(), ConfigError> {
    let err = |location, message| src.err(location, message);
    let at = |path: &[&str]| src.at(path);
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
    match (exp.train_episodes, exp.train_steps) {
        (Some(_), Some(_)) => {
            return Err(err(
                at(&["train_steps"]),
                "train_episodes and train_steps: give one training budget, not both".into(),
            ))
        }
        (None, None) => {
            return Err(err(
                None,
                "missing field `train_episodes` (or `train_steps`): the training budget, in episodes or env steps".into(),
            ))
        }
        (Some(n), None) => check_episodes("train_episodes", n)
            .map_err(|m| err(at(&["train_episodes"]), m.to_string()))?,
        (None, Some(n)) => check_train_steps("train_steps", n)
            .map_err(|m| err(at(&["train_steps"]), m.to_string()))?,
    }
    check_episodes("test_episodes", exp.test_episodes)
        .map_err(|m| err(at(&["test_episodes"]), m.to_string()))?;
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

/// Kwargs that JSON cannot hold.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
enum KwargsJsonError {
    /// NaN or an infinity (serde_json would write null silently).
    #[error("{path}: {value} is not a finite number")]
    NotFinite { path: String, value: String },
    /// Anything else serde_json refuses.
    #[error("{0}")]
    Json(String),
}

/// The kwargs as JSON, refusing numbers JSON has no text for.
fn yaml_to_json(v: &serde_yaml::Value) -> Result<serde_json::Value, KwargsJsonError> {
    fn finite(v: &serde_yaml::Value, path: &str) -> Result<(), KwargsJsonError> {
        match v {
            serde_yaml::Value::Number(n) if n.as_f64().is_some_and(|x| !x.is_finite()) => {
                Err(KwargsJsonError::NotFinite {
                    path: path.to_string(),
                    value: n.to_string(),
                })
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
    serde_json::to_value(v).map_err(|e| KwargsJsonError::Json(e.to_string()))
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
    src: Source<'a>,
    exp: &'a ExperimentFile,
}

impl Parser<'_> {
    fn err(&self, location: Option<(usize, usize)>, message: String) -> ConfigError {
        self.src.err(location, message)
    }

    fn at(&self, path: &[&str]) -> Option<(usize, usize)> {
        self.src.at(path)
    }

    fn env_at(&self, e: &EnvEntry) -> Option<(usize, usize)> {
        self.at(&["envs", &format!("@{}", e.id)])
    }

    /// An error of env entry `e`'s kwargs (the env's text), at the kwarg it names if it
    /// names one.
    fn kwargs_error(&self, e: &EnvEntry, msg: String) -> ConfigError {
        self.src
            .kwargs_error(&e.id, serde_field(&msg).as_deref(), msg)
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
        let key_at = |key: &str| self.at(&["envs", &format!("@{}", e.id), key]).or(env_at);
        // The env's own budget, else the file's (check_header saw that it has one).
        let budget = match (e.train_episodes, e.train_steps) {
            (Some(_), Some(_)) => {
                return Err(self.err(
                    key_at("train_steps"),
                    format!(
                    "envs[{}].train_episodes and train_steps: give one training budget, not both",
                    e.id
                ),
                ))
            }
            (Some(n), None) => TrainBudget::Episodes(n),
            (None, Some(n)) => TrainBudget::Steps(n),
            (None, None) => {
                TrainBudget::of(exp.train_episodes.unwrap_or_default(), exp.train_steps)
            }
        };
        match budget {
            TrainBudget::Episodes(n) => check_episodes("train_episodes", n)
                .map_err(|m| self.err(key_at("train_episodes"), format!("envs[{}].{m}", e.id)))?,
            TrainBudget::Steps(n) => check_train_steps("train_steps", n)
                .map_err(|m| self.err(key_at("train_steps"), format!("envs[{}].{m}", e.id)))?,
        }
        let (train_episodes, train_steps) = match budget {
            TrainBudget::Episodes(n) => (n, None),
            TrainBudget::Steps(n) => (0, Some(n)),
        };
        let test_episodes = e.test_episodes.unwrap_or(exp.test_episodes);
        check_episodes("test_episodes", test_episodes)
            .map_err(|m| self.err(key_at("test_episodes"), format!("envs[{}].{m}", e.id)))?;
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
                    train_steps,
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
            let loc = match serde_field(&msg) {
                Some(k) => locate_key(&k),
                None => self.at(&path),
            };
            self.err(loc, format!("{origin}: {msg}"))
        })?;
        // The key the error names (never read from its text): a nested key
        // (`exploration.end`) is looked for by its last part after the algorithm's line,
        // as in a flow mapping (`exploration: {kind: ..., end: 2}`) both sit on one line.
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

    /// Validates and expands experiment text; `file` names it in errors: the file's
    /// header, then each env entry (its kwargs parsed, its algorithms resolved), then the
    /// sweep-level options. Pure, as [`Sweep::load`].
    pub fn parse(text: &str, file: &str) -> Result<Sweep, ConfigError> {
        refuse_duplicate_keys(text, file)?;
        let exp: ExperimentFile = serde_yaml::from_str(text).map_err(|e| {
            let loc = e.location().map(|l| (l.line(), l.column()));
            let loc = loc.or_else(|| serde_field(&e.to_string()).and_then(|k| locate(text, &[&k])));
            ConfigError {
                file: file.to_string(),
                location: loc,
                message: e.to_string(),
            }
        })?;
        let src = Source { file, text };
        check_header(&exp, src)?;
        let p = Parser { src, exp: &exp };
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
            dims: EnvDims::default(),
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

#[cfg(test)]
pub(super) mod tests {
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

    pub(crate) const GOOD: &str = "name: t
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
        // A validation error is placed by the key it names: nested, in an override, or
        // in the shared block under an override.
        let e = bad(&GOOD.replace(
            "gamma: 0.9}",
            "gamma: 0.9,\n        exploration: {kind: epsilon_greedy, start: 1.0, end: 2.0, decay_episodes: 5}}",
        ));
        assert_eq!(
            e,
            "bad.yaml:14:57: envs[Pendulum-v1].overrides.abq over algorithms.abq: exploration.end must be in [0, 1], found 2"
        );
        let e = bad(&GOOD.replace("lr: 1.0e-3}", "lr: 1.0e-3, batch_size: 64, buffer_size: 8}"));
        assert!(
            e.starts_with("bad.yaml:6:32: ")
                && e.ends_with(
                    "batch_size 64 is larger than buffer_size 8: a batch is drawn from the buffer"
                ),
            "{e}"
        );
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
        let e = bad(&GOOD.replace("kind: td3", "kind: ppo"));
        assert!(e.contains("ppo"), "{e}");
        let e = bad(&GOOD.replace("algorithms: [td3]", "algorithms: [ppo]"));
        assert!(e.contains("unknown algorithm 'ppo'"), "{e}");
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
    fn a_step_budget_stands_for_episodes_at_either_level_and_leaves_episode_hashes_alone() {
        use crate::sweep::TrainBudget;
        let episodes = Sweep::parse(GOOD, "good.yaml").unwrap();
        let steps_text = GOOD.replace("train_episodes: 3", "train_steps: 500");
        let steps = Sweep::parse(&steps_text, "s.yaml").unwrap();
        // The file's budget for Pendulum; HalfCheetah keeps its own episode override.
        assert_eq!(steps.jobs[0].budget(), TrainBudget::Steps(500));
        assert_eq!(steps.jobs[0].train_episodes, 0);
        assert_eq!(steps.jobs[4].budget(), TrainBudget::Episodes(1));
        // A job under an episode budget has the JSON, and the hash, it always had.
        assert_eq!(steps.jobs[4].hash(), episodes.jobs[4].hash());
        assert!(!serde_json::to_string(&episodes.jobs[0])
            .unwrap()
            .contains("train_steps"));
        let json = serde_json::to_string(&steps.jobs[0]).unwrap();
        assert!(
            json.contains("\"train_steps\":500") && !json.contains("train_episodes"),
            "{json}"
        );
        assert_ne!(steps.jobs[0].hash(), episodes.jobs[0].hash());
        // config.yaml round trip.
        let back: JobConfig =
            serde_yaml::from_str(&serde_yaml::to_string(&steps.jobs[0]).unwrap()).unwrap();
        assert_eq!(back, steps.jobs[0]);
        // An env entry's step budget overrides the file's episodes.
        let per_env = GOOD.replace("    train_episodes: 1\n", "    train_steps: 1500\n");
        let s = Sweep::parse(&per_env, "s.yaml").unwrap();
        assert_eq!(s.jobs[4].budget(), TrainBudget::Steps(1500));
        assert_eq!(s.jobs[0].budget(), TrainBudget::Episodes(3));
        // One budget per level, not both, and not none; bounds at the key's line.
        let e = bad(&GOOD.replace("train_episodes: 3", "train_episodes: 3\ntrain_steps: 9"));
        assert!(
            e.starts_with("bad.yaml:4:") && e.contains("give one training budget"),
            "{e}"
        );
        let e = bad(&GOOD.replace(
            "    train_episodes: 1\n",
            "    train_episodes: 1\n    train_steps: 9\n",
        ));
        assert!(
            e.starts_with("bad.yaml:17:")
                && e.contains("envs[HalfCheetah-v4].train_episodes and train_steps"),
            "{e}"
        );
        let e = bad(&GOOD.replace("train_episodes: 3\n", ""));
        assert!(
            e.contains("missing field `train_episodes` (or `train_steps`)"),
            "{e}"
        );
        let e = bad(&steps_text.replace("train_steps: 500", "train_steps: 0"));
        assert!(
            e.starts_with("bad.yaml:3:") && e.contains("train_steps must be at least 1"),
            "{e}"
        );
        let e = bad(&steps_text.replace("train_steps: 500", "train_steps: 10000000000"));
        assert!(
            e.starts_with("bad.yaml:3:") && e.contains("more than the 1000000000 env steps"),
            "{e}"
        );
        let e = bad(&steps_text.replace("train_steps: 500", "train_steps: -5"));
        assert!(e.starts_with("bad.yaml:3:"), "{e}");
    }

    #[test]
    fn the_budget_says_when_training_is_over_and_where_it_cuts() {
        use crate::sweep::TrainBudget::*;
        assert!(!Episodes(3).reached(2, 10_000) && Episodes(3).reached(3, 0));
        assert!(!Steps(500).reached(100, 499) && Steps(500).reached(2, 500));
        assert_eq!(Episodes(3).steps_left(100), None);
        assert_eq!(Steps(500).steps_left(400), Some(100));
        assert_eq!(Steps(500).max_steps(200), 500);
        assert_eq!(Episodes(3).max_steps(200), 600);
        assert_eq!(Steps(500).min_episodes(200), 3);
        assert_eq!(Steps(500).describe(), "500 env steps");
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
}
