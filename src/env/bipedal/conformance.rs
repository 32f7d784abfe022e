//! Replays a BipedalWalker trace recorded from Gymnasium (schema in
//! `tests/data/conformance/box2d/README.md`).
//!
//! The trace's `scenario` holds everything reset() drew. Replay first re-runs our terrain
//! generator on the recorded draws and checks it reproduces that scenario (fields
//! `scenario.*`), then builds the world from the recorded terrain bodies and hull force,
//! and compares the state after reset and after every step.

use super::physics::BodyState;
use super::terrain::{self, BadState, BipedalScenario, Draws, TerrainBody, FRICTION};
use super::{BipedalKwargs, BipedalWalker, WalkerState, ID};
use crate::env::conformance::{
    recorded_step, replay_steps, Comparator, Tolerance, TraceError, TraceReport,
};
use crate::env::{Env, EnvState, TimeLimit};
use serde::Deserialize;

#[derive(Deserialize)]
struct Hull {
    position: [f64; 2],
    angle: f64,
    #[serde(rename = "linearVelocity")]
    linear_velocity: [f64; 2],
    #[serde(rename = "angularVelocity")]
    angular_velocity: f64,
}

#[derive(Deserialize)]
struct Body {
    kind: String,
    vertices_in: Vec<[f64; 2]>,
    vertices: Vec<[f64; 2]>,
    friction: f64,
    density: f64,
    restitution: f64,
    #[serde(rename = "categoryBits")]
    category_bits: u16,
    #[serde(rename = "maskBits")]
    mask_bits: u16,
}

#[derive(Deserialize)]
struct DynamicBody {
    mass: f64,
    inertia: f64,
    #[serde(rename = "localCenter")]
    local_center: [f64; 2],
}

#[derive(Deserialize)]
struct DynamicBodies {
    hull: DynamicBody,
    legs: Vec<DynamicBody>,
}

#[derive(Deserialize)]
struct Scenario {
    hardcore: bool,
    terrain_x: Vec<f64>,
    terrain_y: Vec<f64>,
    terrain_bodies: Vec<Body>,
    hull_force: [f64; 2],
    #[serde(default)]
    np_random_draws: Option<Vec<(String, Vec<f64>, f64)>>,
    #[serde(default)]
    dynamic_bodies_after_reset: Option<DynamicBodies>,
}

#[derive(Deserialize)]
struct Step {
    action: Vec<f64>,
    obs: Vec<f64>,
    reward: f64,
    terminated: bool,
    truncated: bool,
    hull: Hull,
    legs: Vec<[f64; 6]>,
    joints: Vec<[f64; 2]>,
    game_over: bool,
}

recorded_step!(Step);

#[derive(Deserialize)]
struct Trace {
    env: String,
    #[serde(default)]
    env_kwargs: Option<serde_json::Value>,
    scenario: Scenario,
    init_obs: Vec<f64>,
    init_hull: Hull,
    init_legs: Vec<[f64; 6]>,
    init_joints: Vec<[f64; 2]>,
    #[serde(default)]
    init_game_over: Option<bool>,
    steps: Vec<Step>,
}

/// Feeds recorded numpy draws to the generator, checking each call's kind and arguments.
struct Recorded<'a> {
    draws: &'a [(String, Vec<f64>, f64)],
    next: usize,
}

/// A recorded draw that is not the one generation asks for.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
enum DrawError {
    /// Generation wants more draws than the trace recorded.
    #[error("draw {index}: generation wants {wanted}, trace has no more draws")]
    Exhausted { index: usize, wanted: String },
    /// The trace recorded another call (or other arguments) at this point.
    #[error("draw {index}: generation wants {wanted}, trace recorded {recorded}")]
    Mismatch {
        index: usize,
        wanted: String,
        recorded: String,
    },
    /// An `integers` draw whose recorded value has a fraction.
    #[error("integers draw {index} is not an integer: {value}")]
    NotInteger { index: usize, value: f64 },
    /// A recorded value generation cannot take.
    #[error(transparent)]
    State(#[from] BadState),
}

impl Recorded<'_> {
    fn take(&mut self, kind: &str, args: &[f64]) -> Result<f64, DrawError> {
        let index = self.next;
        let wanted = || format!("{kind}{args:?}");
        let (rk, ra, v) = self.draws.get(index).ok_or_else(|| DrawError::Exhausted {
            index,
            wanted: wanted(),
        })?;
        if rk != kind || ra.as_slice() != args {
            return Err(DrawError::Mismatch {
                index,
                wanted: wanted(),
                recorded: format!("{rk}{ra:?}"),
            });
        }
        self.next += 1;
        Ok(*v)
    }
}

impl Draws for Recorded<'_> {
    type Error = DrawError;
    fn uniform(&mut self, low: f64, high: f64) -> Result<f64, DrawError> {
        self.take("uniform", &[low, high])
    }
    fn integers(&mut self, low: f64, high: f64) -> Result<i64, DrawError> {
        let v = self.take("integers", &[low, high])?;
        if v.fract() != 0.0 {
            return Err(DrawError::NotInteger {
                index: self.next - 1,
                value: v,
            });
        }
        Ok(v as i64)
    }
    fn random(&mut self) -> Result<f64, DrawError> {
        self.take("random", &[])
    }
}

fn body_row(b: &BodyState) -> [f64; 6] {
    [
        b.position[0],
        b.position[1],
        b.angle,
        b.linear_velocity[0],
        b.linear_velocity[1],
        b.angular_velocity,
    ]
}

/// The recorded bodies of one step (or of the state after reset).
struct Expected<'a> {
    hull: &'a Hull,
    legs: &'a [[f64; 6]],
    joints: &'a [[f64; 2]],
    game_over: Option<bool>,
}

/// Compares hull, legs, joints and game_over at `step`; field names start with `prefix`.
fn compare_bodies(
    cmp: &mut Comparator,
    prefix: &str,
    step: usize,
    ours: &WalkerState,
    exp: Expected,
    tol: f64,
) {
    let Expected {
        hull,
        legs,
        joints,
        game_over,
    } = exp;
    let h = &ours.hull;
    cmp.values(
        &format!("{prefix}hull.position"),
        step,
        &h.position,
        &hull.position,
        tol,
    );
    cmp.values(
        &format!("{prefix}hull.angle"),
        step,
        &[h.angle],
        &[hull.angle],
        tol,
    );
    cmp.values(
        &format!("{prefix}hull.linearVelocity"),
        step,
        &h.linear_velocity,
        &hull.linear_velocity,
        tol,
    );
    cmp.values(
        &format!("{prefix}hull.angularVelocity"),
        step,
        &[h.angular_velocity],
        &[hull.angular_velocity],
        tol,
    );
    let our_legs: Vec<f64> = ours.legs.iter().flat_map(body_row).collect();
    let exp_legs: Vec<f64> = legs.iter().flatten().copied().collect();
    cmp.values(&format!("{prefix}legs"), step, &our_legs, &exp_legs, tol);
    let our_joints: Vec<f64> = ours.joints.iter().flatten().copied().collect();
    let exp_joints: Vec<f64> = joints.iter().flatten().copied().collect();
    cmp.values(
        &format!("{prefix}joints"),
        step,
        &our_joints,
        &exp_joints,
        tol,
    );
    if let Some(g) = game_over {
        cmp.flag(&format!("{prefix}game_over"), step, ours.game_over, g);
    }
}

/// The scenario as our types, after checking the fixture constants are Gymnasium's.
fn to_scenario(
    s: &Scenario,
    hardcore: bool,
    err: impl Fn(String) -> TraceError,
) -> Result<BipedalScenario, TraceError> {
    if s.hardcore != hardcore {
        return Err(err(format!(
            "scenario.hardcore = {} but env_kwargs say hardcore = {hardcore}",
            s.hardcore
        )));
    }
    let mut bodies = Vec::with_capacity(s.terrain_bodies.len());
    for (k, b) in s.terrain_bodies.iter().enumerate() {
        // The physics builds terrain fixtures with Gymnasium's constants; a trace with
        // other values is a different env, not a conformance failure.
        if b.friction != FRICTION
            || b.density != 0.0
            || b.restitution != 0.0
            || b.category_bits != 1
            || b.mask_bits != 0xFFFF
        {
            return Err(err(format!(
                "terrain body {k}: friction {} density {} restitution {} category {:#x} \
                 mask {:#x} are not BipedalWalker's (2.5, 0, 0, 0x1, 0xffff)",
                b.friction, b.density, b.restitution, b.category_bits, b.mask_bits
            )));
        }
        let v = &b.vertices_in;
        bodies.push(match (b.kind.as_str(), v.len()) {
            ("polygon", 4) => TerrainBody::Polygon([v[0], v[1], v[2], v[3]]),
            ("edge", 2) => TerrainBody::Edge([v[0], v[1]]),
            (kind, n) => {
                return Err(err(format!(
                    "terrain body {k}: a {kind} with {n} vertices is not a BipedalWalker body"
                )))
            }
        });
    }
    Ok(BipedalScenario {
        hardcore,
        terrain_x: s.terrain_x.clone(),
        terrain_y: s.terrain_y.clone(),
        terrain: bodies,
        hull_force: s.hull_force,
    })
}

fn flat(vs: &[[f64; 2]]) -> Vec<f64> {
    vs.iter().flatten().copied().collect()
}

fn terrain_values(s: &BipedalScenario) -> Vec<f64> {
    s.terrain
        .iter()
        .flat_map(|b| match b {
            TerrainBody::Polygon(p) => flat(p),
            TerrainBody::Edge(e) => flat(e),
        })
        .collect()
}

/// Parses `value` as a BipedalWalker trace and checks its env, kwargs and shapes.
fn parse(
    value: serde_json::Value,
    err: impl Fn(String) -> TraceError,
) -> Result<(Trace, BipedalKwargs), TraceError> {
    let trace: Trace =
        serde_json::from_value(value).map_err(|e| err(format!("not a {ID} trace: {e}")))?;
    if trace.env != ID {
        return Err(err(format!("env is '{}', expected '{ID}'", trace.env)));
    }
    let kwargs: BipedalKwargs = match &trace.env_kwargs {
        None | Some(serde_json::Value::Null) => BipedalKwargs::default(),
        Some(v) => serde_json::from_value(v.clone())
            .map_err(|e| err(format!("bad env_kwargs for {ID}: {e}")))?,
    };
    let obs_dim = super::walker::OBS_DIM;
    let shapes_ok = trace.init_legs.len() == 4
        && trace.init_joints.len() == 4
        && trace.init_obs.len() == obs_dim
        && trace.steps.iter().all(|s| {
            s.action.len() == 4
                && s.obs.len() == obs_dim
                && s.legs.len() == 4
                && s.joints.len() == 4
        });
    if !shapes_ok {
        return Err(err(
            "every obs needs 24 values, every action 4, legs 4 rows of 6, joints 4 rows of 2"
                .into(),
        ));
    }
    Ok((trace, kwargs))
}

/// Our generator, fed numpy's recorded draws, must rebuild the recorded scenario.
fn compare_generation(
    cmp: &mut Comparator,
    draws: &[(String, Vec<f64>, f64)],
    recorded: &BipedalScenario,
) {
    let mut rec = Recorded { draws, next: 0 };
    let g = match terrain::generate(&mut rec, recorded.hardcore) {
        Ok(g) => g,
        Err(e) => return cmp.fail(0, format!("terrain generation on the recorded draws: {e}")),
    };
    let pairs = [
        (
            "scenario.terrain_x",
            g.terrain_x.clone(),
            recorded.terrain_x.clone(),
        ),
        (
            "scenario.terrain_y",
            g.terrain_y.clone(),
            recorded.terrain_y.clone(),
        ),
        (
            "scenario.terrain_bodies",
            terrain_values(&g),
            terrain_values(recorded),
        ),
        (
            "scenario.hull_force",
            g.hull_force.to_vec(),
            recorded.hull_force.to_vec(),
        ),
        (
            "scenario.draws_used",
            vec![rec.next as f64],
            vec![draws.len() as f64],
        ),
    ];
    for (field, ours, expected) in pairs {
        cmp.values(field, 0, &ours, &expected, 0.0);
    }
}

/// Compares what reset built: Box2D's own view of the shapes it was given (polygon vertex
/// order after Set, the mass properties it derived), and the bodies after reset's step.
fn compare_reset(cmp: &mut Comparator, env: &BipedalWalker, trace: &Trace, tol: Tolerance) {
    for (k, b) in trace.scenario.terrain_bodies.iter().enumerate() {
        let ours = env.terrain_vertices(k).unwrap_or_default();
        cmp.values(
            "scenario.stored_vertices",
            0,
            &flat(&ours),
            &flat(&b.vertices),
            0.0,
        );
    }
    let mass_row = |m: [f64; 2], mass: f64, inertia: f64| [mass, inertia, m[0], m[1]];
    if let (Some(d), Some(m)) = (&trace.scenario.dynamic_bodies_after_reset, env.mass_props()) {
        let expected: Vec<f64> = std::iter::once(&d.hull)
            .chain(&d.legs)
            .flat_map(|b| mass_row(b.local_center, b.mass, b.inertia))
            .collect();
        let ours: Vec<f64> = m
            .iter()
            .flat_map(|b| mass_row(b.local_center, b.mass, b.inertia))
            .collect();
        cmp.values("mass_props", 0, &ours, &expected, tol.state);
    }
    if let Some(st) = env.walker_state() {
        let init = Expected {
            hull: &trace.init_hull,
            legs: &trace.init_legs,
            joints: &trace.init_joints,
            game_over: trace.init_game_over,
        };
        compare_bodies(cmp, "init.", 0, &st, init, tol.state);
    }
}

/// Replays a parsed BipedalWalker trace (`value`) read from `file`.
pub fn replay_trace(
    file: &str,
    value: serde_json::Value,
    tol: Tolerance,
) -> Result<TraceReport, TraceError> {
    let err = |message: String| TraceError {
        file: file.into(),
        message,
    };
    let (trace, kwargs) = parse(value, err)?;
    let scenario = to_scenario(&trace.scenario, kwargs.hardcore, err)?;
    let mut cmp = Comparator::new(file, &trace.env);
    if let Some(draws) = &trace.scenario.np_random_draws {
        compare_generation(&mut cmp, draws, &scenario);
    }
    let mut env = TimeLimit::new(BipedalWalker::new(kwargs));
    let obs = env
        .reset_to(&EnvState::Bipedal(Box::new(scenario)))
        .map_err(|e| err(e.to_string()))?
        .to_vec();
    cmp.values("init.obs", 0, &obs, &trace.init_obs, tol.state);
    compare_reset(&mut cmp, env.unwrapped(), &trace, tol);
    Ok(replay_steps(
        &mut env,
        &trace.steps,
        cmp,
        tol,
        |cmp, i, s, env| {
            if let Some(st) = env.unwrapped().walker_state() {
                let recorded = Expected {
                    hull: &s.hull,
                    legs: &s.legs,
                    joints: &s.joints,
                    game_over: Some(s.game_over),
                };
                compare_bodies(cmp, "", i, &st, recorded, tol.state);
            }
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shipped(name: &str) -> serde_json::Value {
        let path = format!(
            "{}/tests/data/conformance/box2d/{name}",
            env!("CARGO_MANIFEST_DIR")
        );
        serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap()
    }

    const SHORT: &str = "BipedalWalker-v3_seed0_uniform.json";

    #[test]
    fn the_unchanged_trace_conforms() {
        let r = replay_trace(SHORT, shipped(SHORT), Tolerance::default()).unwrap();
        assert!(r.conforms(), "{:?}", r.first_violation);
        assert_eq!(r.steps, 59);
    }

    #[test]
    fn a_one_ulp_hull_force_change_is_caught() {
        let mut v = shipped(SHORT);
        let f = v["scenario"]["hull_force"][0].as_f64().unwrap();
        // The next f32 up: Box2D sees a different force, so the episode must diverge.
        let bumped = f64::from(f32::from_bits((f as f32).to_bits() + 1));
        v["scenario"]["hull_force"][0] = serde_json::json!(bumped);
        let r = replay_trace(SHORT, v, Tolerance::default()).unwrap();
        assert!(!r.conforms());
        assert!(r.fields["scenario.hull_force"].first_violation.is_some());
        assert!(r.fields["init.hull.linearVelocity"]
            .first_violation
            .is_some());
    }

    #[test]
    fn recorded_draws_that_do_not_fit_the_generator_are_reported() {
        let mut v = shipped(SHORT);
        // The first draw is integers(5, 10) for the start pad's end; make it a uniform.
        v["scenario"]["np_random_draws"][0][0] = serde_json::json!("uniform");
        let r = replay_trace(SHORT, v, Tolerance::default()).unwrap();
        assert!(
            r.error.as_deref().unwrap_or("").contains("draw 0"),
            "{:?}",
            r.error
        );
    }

    #[test]
    fn malformed_traces_are_trace_errors() {
        let mut v = shipped(SHORT);
        v["steps"][3]["obs"] = serde_json::json!([0.0, 1.0]);
        let e = replay_trace(SHORT, v, Tolerance::default()).unwrap_err();
        assert!(e.message.contains("24 values"), "{e}");
        let mut v = shipped(SHORT);
        v["scenario"]["terrain_bodies"][0]["friction"] = serde_json::json!(1.0);
        let e = replay_trace(SHORT, v, Tolerance::default()).unwrap_err();
        assert!(e.message.contains("terrain body 0"), "{e}");
        let e =
            replay_trace(SHORT, serde_json::json!({"env": ID}), Tolerance::default()).unwrap_err();
        assert!(e.message.contains("not a BipedalWalker-v3 trace"), "{e}");
    }
}
