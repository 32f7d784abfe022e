//! Conformance: replays a trace recorded from Gymnasium (JSON, optionally gzipped) as one episode and compares every
//! recorded field, step by step.
//!
//! A trace holds the state after reset (`init`), then per step the action and what
//! Gymnasium returned. Replay resets to `init` (one `mj_forward`), then only steps, so a
//! conformant env reproduces qpos, qvel and obs bit for bit.

use super::registry::{self, Family};
use super::{make, Env, EnvSpec, EnvState, ModelSource, StepOutcome};
use crate::input;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// Why a trace could not be replayed at all (exit code 2), as opposed to not conforming.
#[derive(Debug, thiserror::Error)]
#[error("{file}: {message}")]
pub struct TraceError {
    /// The trace file.
    pub file: String,
    /// What is wrong with it.
    pub message: String,
}

/// Comparison tolerances, relative to `max(1, |expected|)`.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Tolerance {
    /// For simulator state and observations (default 0: bit for bit).
    pub state: f64,
    /// For rewards and info terms (default 1e-12: float64 round-off).
    pub reward: f64,
}

impl Default for Tolerance {
    fn default() -> Self {
        Tolerance {
            state: 0.0,
            reward: 1e-12,
        }
    }
}

impl Tolerance {
    /// Loosens both tolerances to at least `t`.
    pub fn loosened(t: f64) -> Tolerance {
        let d = Tolerance::default();
        Tolerance {
            state: d.state.max(t),
            reward: d.reward.max(t),
        }
    }
}

/// Worst deviation of one field over a trace.
#[derive(Debug, Clone, Default, Serialize)]
pub struct FieldStats {
    /// Values compared.
    pub count: usize,
    /// Largest |ours - expected|.
    pub max_abs: f64,
    /// Largest |ours - expected| / max(|expected|, tiny).
    pub max_rel: f64,
    /// First step (0-based) where the field exceeds its tolerance.
    pub first_violation: Option<usize>,
}

/// The result of replaying one trace.
#[derive(Debug, Clone, Serialize)]
pub struct TraceReport {
    /// The trace file.
    pub file: String,
    /// The env id.
    pub env: String,
    /// Steps replayed.
    pub steps: usize,
    /// Per field: qpos, qvel, state, obs, reward, terminated, truncated, info.<name>, ...
    pub fields: BTreeMap<String, FieldStats>,
    /// First step where anything exceeded its tolerance.
    pub first_violation: Option<usize>,
    /// Replay stopped early because the env returned an error.
    pub error: Option<String>,
}

impl TraceReport {
    /// True when every field stayed within tolerance and the replay ran to the end.
    pub fn conforms(&self) -> bool {
        self.first_violation.is_none() && self.error.is_none()
    }
}

/// Accumulates per-field deviations (shared by the MuJoCo, Pendulum and Box2D replays).
pub struct Comparator {
    report: TraceReport,
}

impl Comparator {
    /// Starts a report for `file`, an episode of `env`.
    pub fn new(file: &str, env: &str) -> Comparator {
        Comparator {
            report: TraceReport {
                file: file.into(),
                env: env.into(),
                steps: 0,
                fields: BTreeMap::new(),
                first_violation: None,
                error: None,
            },
        }
    }

    /// Compares values of `field` at `step` with tolerance `tol` (relative to max(1, |expected|)).
    pub fn values(&mut self, field: &str, step: usize, ours: &[f64], expected: &[f64], tol: f64) {
        let stats = self.report.fields.entry(field.to_string()).or_default();
        let mut violated = ours.len() != expected.len();
        for (a, b) in ours.iter().zip(expected) {
            stats.count += 1;
            let same = a == b || (a.is_nan() && b.is_nan());
            let abs = if same { 0.0 } else { (a - b).abs() };
            let abs = if abs.is_nan() { f64::INFINITY } else { abs };
            stats.max_abs = stats.max_abs.max(abs);
            stats.max_rel = stats.max_rel.max(if abs == 0.0 {
                0.0
            } else {
                abs / b.abs().max(f64::MIN_POSITIVE)
            });
            if abs > tol * b.abs().max(1.0) {
                violated = true;
            }
        }
        if violated {
            stats.first_violation.get_or_insert(step);
            self.report.first_violation.get_or_insert(step);
        }
    }

    /// Compares a flag (exact).
    pub fn flag(&mut self, field: &str, step: usize, ours: bool, expected: bool) {
        self.values(
            field,
            step,
            &[f64::from(u8::from(ours))],
            &[f64::from(u8::from(expected))],
            0.0,
        );
    }

    /// Records that the replay stopped at `step` with an env error.
    pub fn fail(&mut self, step: usize, message: String) {
        self.report.error = Some(format!("step {step}: {message}"));
        self.report.first_violation.get_or_insert(step);
    }

    /// Sets the number of steps replayed and returns the report.
    pub fn finish(mut self, steps: usize) -> TraceReport {
        self.report.steps = steps;
        self.report
    }
}

/// What every recorded step holds, whatever the env family: the action given and what
/// Gymnasium returned.
pub(crate) trait RecordedStep {
    /// The action.
    fn action(&self) -> &[f64];
    /// The observation and outcome Gymnasium returned.
    fn returned(&self) -> (&[f64], StepOutcome);
}

/// Implements [`RecordedStep`] for a trace-step struct with Gymnasium's field names
/// (`action`, `obs`, `reward`, `terminated`, `truncated`).
macro_rules! recorded_step {
    ($step:ty) => {
        impl $crate::env::conformance::RecordedStep for $step {
            fn action(&self) -> &[f64] {
                &self.action
            }
            fn returned(&self) -> (&[f64], $crate::env::StepOutcome) {
                let (reward, terminated, truncated) =
                    (self.reward, self.terminated, self.truncated);
                let outcome = $crate::env::StepOutcome {
                    reward,
                    terminated,
                    truncated,
                };
                (&self.obs, outcome)
            }
        }
    };
}
// For the BipedalWalker trace steps (src/env/bipedal/replay.rs).
#[cfg(feature = "box2d")]
pub(crate) use recorded_step;

/// The step loop of every replay: steps `env` through `steps`, compares obs, reward and
/// the flags, and what only the family records (`more`, after each step); stops at the
/// first env error, which the report then holds.
pub(crate) fn replay_steps<E: Env + ?Sized, S: RecordedStep>(
    env: &mut E,
    steps: &[S],
    mut cmp: Comparator,
    tol: Tolerance,
    mut more: impl FnMut(&mut Comparator, usize, &S, &E),
) -> TraceReport {
    let mut done = 0;
    for (i, s) in steps.iter().enumerate() {
        let out = match env.step(s.action()) {
            Ok(o) => o,
            Err(e) => {
                cmp.fail(i, e.to_string());
                break;
            }
        };
        done = i + 1;
        let (obs, expected) = s.returned();
        cmp.values("obs", i, env.obs(), obs, tol.state);
        cmp.values("reward", i, &[out.reward], &[expected.reward], tol.reward);
        cmp.flag("terminated", i, out.terminated, expected.terminated);
        cmp.flag("truncated", i, out.truncated, expected.truncated);
        more(&mut cmp, i, s, env);
    }
    cmp.finish(done)
}

#[derive(Deserialize)]
struct SetStateArgs {
    qpos: Vec<f64>,
    qvel: Vec<f64>,
}

#[derive(Deserialize)]
struct Init {
    /// What Gymnasium passed to set_state, when the recorder captured it (exact resets).
    #[serde(default)]
    set_state: Option<SetStateArgs>,
    qpos: Option<Vec<f64>>,
    qvel: Option<Vec<f64>>,
    state: Option<Vec<f64>>,
}

#[derive(Deserialize)]
struct TraceStep {
    action: Vec<f64>,
    qpos: Option<Vec<f64>>,
    qvel: Option<Vec<f64>>,
    state: Option<Vec<f64>>,
    obs: Vec<f64>,
    reward: f64,
    terminated: bool,
    truncated: bool,
    #[serde(default)]
    info: BTreeMap<String, f64>,
}

recorded_step!(TraceStep);

#[derive(Deserialize)]
struct Trace {
    env: String,
    #[serde(default)]
    env_kwargs: Option<serde_json::Value>,
    init: Init,
    init_obs: Vec<f64>,
    steps: Vec<TraceStep>,
}

/// Reads and replays the trace at `path`.
pub fn replay_file(
    path: &Path,
    models: &ModelSource,
    tol: Tolerance,
) -> Result<TraceReport, TraceError> {
    let file = path.display().to_string();
    let err = |message: String| TraceError {
        file: file.clone(),
        message,
    };
    let max = input::TRACE_MAX_BYTES;
    let mut bytes =
        input::read_bounded(path, max, "a trace").map_err(|e| err(format!("cannot read: {e}")))?;
    // Long traces are stored gzipped (`*.json.gz`); the gzip magic decides, not the name.
    // The gunzipped size is bounded too: a small file can inflate to any size.
    if bytes.starts_with(&[0x1f, 0x8b]) {
        let mut out = Vec::new();
        let gz = flate2::read::GzDecoder::new(&bytes[..]);
        std::io::Read::read_to_end(&mut std::io::Read::take(gz, max + 1), &mut out)
            .map_err(|e| err(format!("cannot gunzip: {e}")))?;
        if out.len() as u64 > max {
            return Err(err(format!(
                "gunzips to more than the {max} bytes a trace may have"
            )));
        }
        bytes = out;
    }
    let value: serde_json::Value =
        serde_json::from_slice(&bytes).map_err(|e| err(format!("not valid JSON: {e}")))?;
    // The count the recorder wrote guards against a truncated or spliced trace.
    let steps = value
        .get("steps")
        .and_then(|v| v.as_array())
        .map(|a| a.len());
    match (value.get("n_steps").and_then(|v| v.as_u64()), steps) {
        (_, None) => return Err(err("missing array field 'steps'".into())),
        (None, _) => {
            return Err(err(
                "missing integer field 'n_steps' (the recorded step count)".into(),
            ))
        }
        // Zero steps compare nothing: "conforming" would be vacuous.
        (_, Some(0)) => {
            return Err(err(
                "'steps' is empty: a trace with no steps checks nothing".into(),
            ))
        }
        (Some(n), Some(k)) if n as usize != k => {
            return Err(err(format!(
                "n_steps is {n} but 'steps' holds {k} steps: truncated or edited trace"
            )))
        }
        _ => {}
    }
    let env_id = value
        .get("env")
        .and_then(|v| v.as_str())
        .ok_or_else(|| err("missing string field 'env'".into()))?
        .to_string();
    if registry::family_of(&env_id) == Some(Family::Box2d) {
        return replay_bipedal(&file, value, tol);
    }
    let trace: Trace =
        serde_json::from_value(value).map_err(|e| err(format!("not a {env_id} trace: {e}")))?;
    replay(&file, &trace, models, tol)
}

#[cfg(feature = "box2d")]
fn replay_bipedal(
    file: &str,
    value: serde_json::Value,
    tol: Tolerance,
) -> Result<TraceReport, TraceError> {
    super::bipedal::replay_trace(file, value, tol)
}

#[cfg(not(feature = "box2d"))]
fn replay_bipedal(
    file: &str,
    _value: serde_json::Value,
    _tol: Tolerance,
) -> Result<TraceReport, TraceError> {
    Err(TraceError {
        file: file.into(),
        message: "BipedalWalker needs abq-bench built with the 'box2d' feature".into(),
    })
}

/// `env_kwargs` as the registry takes them (absent or `{}`: the defaults).
fn trace_kwargs(trace: &Trace) -> serde_json::Value {
    match &trace.env_kwargs {
        Some(k) if !k.as_object().is_some_and(|o| o.is_empty()) => k.clone(),
        _ => serde_json::Value::Null,
    }
}

/// The state `init` records: what `set_state` was passed when the recorder captured it
/// (exact resets), else the MuJoCo or Pendulum state after reset.
fn init_state(init: &Init, err: impl Fn(String) -> TraceError) -> Result<EnvState, TraceError> {
    Ok(
        match (&init.set_state, &init.qpos, &init.qvel, &init.state) {
            (Some(a), _, _, _) => EnvState::MujocoSetState {
                qpos: a.qpos.clone(),
                qvel: a.qvel.clone(),
            },
            (None, Some(qpos), Some(qvel), _) => EnvState::Mujoco {
                qpos: qpos.clone(),
                qvel: qvel.clone(),
            },
            (None, _, _, Some(s)) if s.len() == 2 => EnvState::Pendulum {
                theta: s[0],
                theta_dot: s[1],
            },
            _ => {
                return Err(err(
                    "'init' needs {qpos, qvel} or {state: [theta, thetadot]}".into(),
                ))
            }
        },
    )
}

/// Rejects a trace whose vectors do not have the env's lengths (`nq`, `nv`: the init state's).
fn check_lengths(
    trace: &Trace,
    spec: &EnvSpec,
    (nq, nv): (usize, usize),
    err: impl Fn(String) -> TraceError,
) -> Result<(), TraceError> {
    if trace.init_obs.len() != spec.obs_dim {
        return Err(err(format!(
            "init_obs has {} values, {} has obs_dim {}",
            trace.init_obs.len(),
            spec.id,
            spec.obs_dim
        )));
    }
    for (i, s) in trace.steps.iter().enumerate() {
        let lens = [
            ("qpos", s.qpos.as_ref().map(|v| v.len()), "has", nq),
            ("qvel", s.qvel.as_ref().map(|v| v.len()), "has", nv),
            ("state", s.state.as_ref().map(|v| v.len()), "has", 2),
            ("action", Some(s.action.len()), "takes", spec.action_dim()),
            ("obs", Some(s.obs.len()), "has obs_dim", spec.obs_dim),
        ];
        for (name, found, verb, want) in lens {
            if let Some(n) = found.filter(|&n| n != want) {
                return Err(err(format!(
                    "step {i}: {name} has {n} values, {} {verb} {want}",
                    spec.id
                )));
            }
        }
    }
    Ok(())
}

/// Compares the simulator state and the info terms of step `i`.
fn compare_state_and_info(
    cmp: &mut Comparator,
    i: usize,
    s: &TraceStep,
    env: &dyn Env,
    tol: Tolerance,
) {
    fn recorded(v: &Option<Vec<f64>>) -> &[f64] {
        v.as_deref().unwrap_or(&[])
    }
    match env.state() {
        EnvState::Mujoco { qpos, qvel } | EnvState::MujocoSetState { qpos, qvel } => {
            cmp.values("qpos", i, &qpos, recorded(&s.qpos), tol.state);
            cmp.values("qvel", i, &qvel, recorded(&s.qvel), tol.state);
        }
        EnvState::Pendulum { theta, theta_dot } => {
            cmp.values(
                "state",
                i,
                &[theta, theta_dot],
                recorded(&s.state),
                tol.state,
            );
        }
        // BipedalWalker traces have their own schema and replay (bipedal::conformance).
        EnvState::Bipedal(_) => {}
    }
    let info = env.info();
    for (name, expected) in &s.info {
        // A term we do not compute compares as missing (a length mismatch).
        let ours: Vec<f64> = info
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
            .into_iter()
            .collect();
        cmp.values(&format!("info.{name}"), i, &ours, &[*expected], tol.reward);
    }
}

fn replay(
    file: &str,
    trace: &Trace,
    models: &ModelSource,
    tol: Tolerance,
) -> Result<TraceReport, TraceError> {
    let err = |message: String| TraceError {
        file: file.into(),
        message,
    };
    let mut env = make(&trace.env, &trace_kwargs(trace), models).map_err(|e| err(e.to_string()))?;
    let init = init_state(&trace.init, err)?;
    // Recorded state lengths: what the init state has (checked by reset_to below).
    let (nq, nv) = match &init {
        EnvState::Mujoco { qpos, qvel } | EnvState::MujocoSetState { qpos, qvel } => {
            (qpos.len(), qvel.len())
        }
        _ => (0, 0),
    };
    check_lengths(trace, env.spec(), (nq, nv), err)?;
    let mut cmp = Comparator::new(file, &trace.env);
    match env.reset_to(&init) {
        Ok(obs) => cmp.values("obs", 0, obs, &trace.init_obs, tol.state),
        Err(e) => return Err(err(e.to_string())),
    }
    Ok(replay_steps(
        env.as_mut(),
        &trace.steps,
        cmp,
        tol,
        |cmp, i, s, env| compare_state_and_info(cmp, i, s, env, tol),
    ))
}
