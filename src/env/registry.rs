//! The registered envs, each one typed [`RegisteredEnv`] (id, family, dimensions, model
//! file, time limit, kwargs type): the one place that knows env ids. Everything else asks
//! it, and [`make`] builds an env from its Gymnasium id and constructor kwargs.

use super::bipedal::BipedalKwargs;
use super::mujoco_envs::{
    AntKwargs, HalfCheetahKwargs, HopperKwargs, HumanoidKwargs, HumanoidStandupKwargs,
    InvertedDoublePendulumKwargs, InvertedPendulumKwargs, MujocoEnv, MujocoParams, PusherKwargs,
    ReacherKwargs, SwimmerKwargs, Walker2dKwargs,
};
use super::pendulum::{Pendulum, PendulumKwargs};
use super::time_limit::{TimeLimit, Unwrapped};
use super::{Env, EnvError, EnvSpec};
use crate::mujoco::Model;
use serde::de::DeserializeOwned;
use std::path::PathBuf;

/// Which simulator an env runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// Closed-form dynamics in Rust (Pendulum).
    ClassicControl,
    /// MuJoCo with a Gymnasium v4 model file.
    Mujoco {
        /// The model file, e.g. `ant.xml` (embedded, or in `--models DIR`).
        model_file: &'static str,
    },
    /// Box2D (needs the `box2d` feature).
    Box2d,
}

/// An env's constructor kwargs, parsed into its own kwargs type.
#[derive(Debug, Clone)]
pub enum EnvKwargs {
    /// [`PendulumKwargs`].
    Pendulum(PendulumKwargs),
    /// A MuJoCo task's kwargs, as the shared MuJoCo task parameters.
    Mujoco(MujocoParams),
    /// [`BipedalKwargs`].
    BipedalWalker(BipedalKwargs),
}

/// One registered env: its identity and static facts (dimensions at default kwargs).
#[derive(Debug, Clone, Copy)]
pub struct RegisteredEnv {
    /// Gymnasium id, e.g. `HalfCheetah-v4`.
    pub id: &'static str,
    /// The simulator (and, for MuJoCo, the model file).
    pub family: Family,
    /// Observation length with default kwargs.
    pub obs_dim: usize,
    /// Number of action dimensions.
    pub action_dim: usize,
    /// TimeLimit's `max_episode_steps`.
    pub time_limit: usize,
    /// Parses kwargs (a JSON object) into this env's kwargs type.
    pub kwargs: fn(&serde_json::Value) -> Result<EnvKwargs, serde_json::Error>,
}

fn parse<T: DeserializeOwned>(value: &serde_json::Value) -> Result<T, serde_json::Error> {
    serde_json::from_value(value.clone())
}

/// Pendulum-v1 (`classic_control/pendulum.py`).
pub const PENDULUM: RegisteredEnv = RegisteredEnv {
    id: "Pendulum-v1",
    family: Family::ClassicControl,
    obs_dim: 3,
    action_dim: 1,
    time_limit: 200,
    kwargs: |v| parse::<PendulumKwargs>(v).map(EnvKwargs::Pendulum),
};
/// A Gymnasium v4 MuJoCo env with its TimeLimit (`max_episode_steps` of its registration).
const fn mujoco_v4(
    id: &'static str,
    model_file: &'static str,
    (obs_dim, action_dim, time_limit): (usize, usize, usize),
    kwargs: fn(&serde_json::Value) -> Result<EnvKwargs, serde_json::Error>,
) -> RegisteredEnv {
    RegisteredEnv {
        id,
        family: Family::Mujoco { model_file },
        obs_dim,
        action_dim,
        time_limit,
        kwargs,
    }
}

/// Parses kwargs of type `K` into the shared MuJoCo parameters.
fn mujoco_kwargs<K: DeserializeOwned + Into<MujocoParams>>(
    v: &serde_json::Value,
) -> Result<EnvKwargs, serde_json::Error> {
    parse::<K>(v).map(|k| EnvKwargs::Mujoco(k.into()))
}

/// HalfCheetah-v4 (`mujoco/half_cheetah_v4.py`).
pub const HALF_CHEETAH: RegisteredEnv = mujoco_v4(
    "HalfCheetah-v4",
    "half_cheetah.xml",
    (17, 6, 1000),
    mujoco_kwargs::<HalfCheetahKwargs>,
);
/// Ant-v4 (`mujoco/ant_v4.py`).
pub const ANT: RegisteredEnv = mujoco_v4(
    "Ant-v4",
    "ant.xml",
    (27, 8, 1000),
    mujoco_kwargs::<AntKwargs>,
);
/// Humanoid-v4 (`mujoco/humanoid_v4.py`).
pub const HUMANOID: RegisteredEnv = mujoco_v4(
    "Humanoid-v4",
    "humanoid.xml",
    (376, 17, 1000),
    mujoco_kwargs::<HumanoidKwargs>,
);
/// BipedalWalker-v3 (`box2d/bipedal_walker.py`; the same 1600-step limit with
/// `hardcore=True`).
pub const BIPEDAL_WALKER: RegisteredEnv = RegisteredEnv {
    id: "BipedalWalker-v3",
    family: Family::Box2d,
    obs_dim: 24,
    action_dim: 4,
    time_limit: 1600,
    kwargs: |v| parse::<BipedalKwargs>(v).map(EnvKwargs::BipedalWalker),
};
/// InvertedPendulum-v4 (`mujoco/inverted_pendulum_v4.py`).
pub const INVERTED_PENDULUM: RegisteredEnv = mujoco_v4(
    "InvertedPendulum-v4",
    "inverted_pendulum.xml",
    (4, 1, 1000),
    mujoco_kwargs::<InvertedPendulumKwargs>,
);
/// InvertedDoublePendulum-v4 (`mujoco/inverted_double_pendulum_v4.py`).
pub const INVERTED_DOUBLE_PENDULUM: RegisteredEnv = mujoco_v4(
    "InvertedDoublePendulum-v4",
    "inverted_double_pendulum.xml",
    (11, 1, 1000),
    mujoco_kwargs::<InvertedDoublePendulumKwargs>,
);
/// Reacher-v4 (`mujoco/reacher_v4.py`; 50 steps).
pub const REACHER: RegisteredEnv = mujoco_v4(
    "Reacher-v4",
    "reacher.xml",
    (11, 2, 50),
    mujoco_kwargs::<ReacherKwargs>,
);
/// Swimmer-v4 (`mujoco/swimmer_v4.py`).
pub const SWIMMER: RegisteredEnv = mujoco_v4(
    "Swimmer-v4",
    "swimmer.xml",
    (8, 2, 1000),
    mujoco_kwargs::<SwimmerKwargs>,
);
/// Hopper-v4 (`mujoco/hopper_v4.py`).
pub const HOPPER: RegisteredEnv = mujoco_v4(
    "Hopper-v4",
    "hopper.xml",
    (11, 3, 1000),
    mujoco_kwargs::<HopperKwargs>,
);
/// Walker2d-v4 (`mujoco/walker2d_v4.py`).
pub const WALKER2D: RegisteredEnv = mujoco_v4(
    "Walker2d-v4",
    "walker2d.xml",
    (17, 6, 1000),
    mujoco_kwargs::<Walker2dKwargs>,
);
/// Pusher-v4 (`mujoco/pusher_v4.py`; 100 steps).
pub const PUSHER: RegisteredEnv = mujoco_v4(
    "Pusher-v4",
    "pusher.xml",
    (23, 7, 100),
    mujoco_kwargs::<PusherKwargs>,
);
/// HumanoidStandup-v4 (`mujoco/humanoidstandup_v4.py`).
pub const HUMANOID_STANDUP: RegisteredEnv = mujoco_v4(
    "HumanoidStandup-v4",
    "humanoidstandup.xml",
    (376, 17, 1000),
    mujoco_kwargs::<HumanoidStandupKwargs>,
);

/// Every registered env: the paper's Table 1 in its order, then the rest of Gymnasium's
/// MuJoCo v4 suite by action dimensions. Adding an env is one line here; nothing else
/// counts them.
pub const REGISTRY: &[&RegisteredEnv] = &[
    &PENDULUM,
    &HALF_CHEETAH,
    &ANT,
    &HUMANOID,
    &BIPEDAL_WALKER,
    &INVERTED_PENDULUM,
    &INVERTED_DOUBLE_PENDULUM,
    &REACHER,
    &SWIMMER,
    &HOPPER,
    &WALKER2D,
    &PUSHER,
    &HUMANOID_STANDUP,
];

/// Whether this build can make `env` (Box2D needs the `box2d` feature).
const fn buildable(env: &RegisteredEnv) -> bool {
    !matches!(env.family, Family::Box2d) || cfg!(feature = "box2d")
}

/// How many of [`REGISTRY`] this build can make (computed, never written by hand).
const AVAILABLE: usize = {
    let (mut n, mut i) = (0, 0);
    while i < REGISTRY.len() {
        n += buildable(REGISTRY[i]) as usize;
        i += 1;
    }
    n
};

/// The envs of [`REGISTRY`] this build can make, in its order.
const AVAILABLE_ENVS: [&RegisteredEnv; AVAILABLE] = {
    let mut out = [REGISTRY[0]; AVAILABLE];
    let (mut n, mut i) = (0, 0);
    while i < REGISTRY.len() {
        if buildable(REGISTRY[i]) {
            out[n] = REGISTRY[i];
            n += 1;
        }
        i += 1;
    }
    out
};

const AVAILABLE_IDS: [&str; AVAILABLE] = {
    let mut out = [""; AVAILABLE];
    let mut i = 0;
    while i < AVAILABLE {
        out[i] = AVAILABLE_ENVS[i].id;
        i += 1;
    }
    out
};

/// Every env id this build can make, in the order of [`REGISTRY`].
pub const ENV_IDS: &[&str] = &AVAILABLE_IDS;

/// The envs this build can make.
pub fn available() -> &'static [&'static RegisteredEnv] {
    &AVAILABLE_ENVS
}

/// The registered env `id`, whether or not this build can make it.
pub fn find(id: &str) -> Option<&'static RegisteredEnv> {
    REGISTRY.iter().copied().find(|e| e.id == id)
}

/// The family of `id` when it is a registered env or a variant of one (an id that starts
/// with a registered env's name, e.g. Gymnasium's `BipedalWalkerHardcore-v3`), so that a
/// trace of a variant is read with its family's schema and rejected with a precise error.
pub fn family_of(id: &str) -> Option<Family> {
    // The longest matching name wins: `HumanoidStandup-v4` is not a Humanoid variant.
    REGISTRY
        .iter()
        .filter(|e| id.starts_with(e.name()))
        .max_by_key(|e| e.name().len())
        .map(|e| e.family)
}

/// The env `id` if this build can make it.
pub fn lookup(id: &str) -> Result<&'static RegisteredEnv, EnvError> {
    available()
        .iter()
        .copied()
        .find(|e| e.id == id)
        .ok_or_else(|| EnvError::UnknownEnv { id: id.into() })
}

/// `(name, bytes)` of `models/<name>`, embedded at build time.
macro_rules! embedded {
    ($file:literal) => {
        (
            $file,
            include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/models/", $file)),
        )
    };
}

/// The Gymnasium v4 model files, embedded so the binary runs from any directory.
pub const EMBEDDED_MODELS: &[(&str, &[u8])] = &[
    embedded!("half_cheetah.xml"),
    embedded!("ant.xml"),
    embedded!("humanoid.xml"),
    embedded!("inverted_pendulum.xml"),
    embedded!("inverted_double_pendulum.xml"),
    embedded!("reacher.xml"),
    embedded!("swimmer.xml"),
    embedded!("hopper.xml"),
    embedded!("walker2d.xml"),
    embedded!("pusher.xml"),
    embedded!("humanoidstandup.xml"),
];

/// Where the MuJoCo model files come from.
#[derive(Debug, Clone, Default, PartialEq)]
pub enum ModelSource {
    /// The copies embedded in the binary (the default).
    #[default]
    Embedded,
    /// `<dir>/half_cheetah.xml` etc. (the `--models DIR` override).
    Dir(PathBuf),
}

impl ModelSource {
    /// Compiles the model file `file` (e.g. `ant.xml`).
    pub fn load(&self, file: &str) -> Result<Model, EnvError> {
        let loaded = match self {
            ModelSource::Embedded => {
                let (_, xml) = EMBEDDED_MODELS
                    .iter()
                    .find(|(n, _)| *n == file)
                    .ok_or_else(|| EnvError::ModelFile {
                        path: file.into(),
                        message: "no such embedded model".into(),
                    })?;
                Model::from_xml_bytes(file, xml)
            }
            ModelSource::Dir(dir) => {
                let path = dir.join(file);
                if !path.is_file() {
                    return Err(EnvError::ModelFile {
                        path: path.display().to_string(),
                        message: "file not found".into(),
                    });
                }
                Model::from_xml_path(&path)
            }
        };
        loaded.map_err(|e| EnvError::ModelFile {
            path: file.into(),
            message: e.to_string(),
        })
    }
}

impl RegisteredEnv {
    /// The id without its version, e.g. `Ant` for `Ant-v4`.
    pub fn name(&self) -> &'static str {
        self.id.split("-v").next().unwrap_or(self.id)
    }

    /// The MuJoCo model file, for the MuJoCo family.
    pub fn model_file(&self) -> Option<&'static str> {
        match self.family {
            Family::Mujoco { model_file } => Some(model_file),
            _ => None,
        }
    }

    /// Parses Gymnasium constructor `kwargs` (a JSON object; null = defaults). The key
    /// `max_episode_steps` is `gym.make`'s own argument, not the env's: it is taken out
    /// and returned beside the kwargs (none: the registry's time limit).
    pub fn parse_kwargs(
        &self,
        value: &serde_json::Value,
    ) -> Result<(EnvKwargs, Option<usize>), EnvError> {
        let bad = |message: String| EnvError::BadKwargs {
            id: self.id.into(),
            message,
        };
        let mut object = match value {
            serde_json::Value::Null => serde_json::Map::new(),
            serde_json::Value::Object(m) => m.clone(),
            other => return Err(bad(format!("expected a mapping of kwargs, found {other}"))),
        };
        let limit = match object.remove("max_episode_steps") {
            None => None,
            Some(v) => match v.as_u64() {
                Some(n) if n >= 1 => Some(n as usize),
                _ => {
                    return Err(bad(format!(
                        "max_episode_steps: expected an integer >= 1, found {v}"
                    )))
                }
            },
        };
        let kwargs =
            (self.kwargs)(&serde_json::Value::Object(object)).map_err(|e| bad(e.to_string()))?;
        Ok((kwargs, limit))
    }

    /// Makes this env, inside its TimeLimit, with `kwargs` (a JSON object; null = defaults).
    pub fn make(
        &'static self,
        kwargs: &serde_json::Value,
        models: &ModelSource,
    ) -> Result<Box<dyn Env>, EnvError> {
        let (kwargs, limit) = self.parse_kwargs(kwargs)?;
        Ok(match kwargs {
            EnvKwargs::Pendulum(k) => Box::new(time_limit(Pendulum::new(k), limit)),
            EnvKwargs::Mujoco(params) => {
                let file = self.model_file().ok_or_else(|| EnvError::Other {
                    id: self.id,
                    message: "MuJoCo kwargs for an env without a model file".into(),
                })?;
                let env = MujocoEnv::new(&models.load(file)?, self, params)?;
                Box::new(time_limit(env, limit))
            }
            #[cfg(feature = "box2d")]
            EnvKwargs::BipedalWalker(k) => {
                Box::new(time_limit(super::bipedal::BipedalWalker::new(k), limit))
            }
            #[cfg(not(feature = "box2d"))]
            EnvKwargs::BipedalWalker(_) => return Err(EnvError::UnknownEnv { id: self.id.into() }),
        })
    }
}

/// `env` in its TimeLimit: the registry's limit, or `max_episode_steps` when given.
fn time_limit<E: Unwrapped>(env: E, max_episode_steps: Option<usize>) -> TimeLimit<E> {
    match max_episode_steps {
        Some(n) => TimeLimit::with_max_episode_steps(env, n),
        None => TimeLimit::new(env),
    }
}

/// Makes the env `id` with Gymnasium constructor `kwargs` (a JSON object; null = defaults).
pub fn make(
    id: &str,
    kwargs: &serde_json::Value,
    models: &ModelSource,
) -> Result<Box<dyn Env>, EnvError> {
    lookup(id)?.make(kwargs, models)
}

/// One row of `abq-bench env list` (the paper's Table 1 plus bounds, dt and time limit).
#[derive(Debug, Clone, serde::Serialize)]
pub struct EnvInfo {
    pub id: String,
    pub obs_dim: usize,
    pub action_dim: usize,
    pub action_low: Vec<f64>,
    pub action_high: Vec<f64>,
    pub dt: f64,
    pub time_limit: usize,
    /// `bins^action_dim`, the size of the discretised joint action space.
    pub joint_actions: f64,
}

impl EnvInfo {
    /// The facts of a made env at `bins` bins per dimension.
    pub fn of(spec: &EnvSpec, bins: usize) -> EnvInfo {
        EnvInfo {
            id: spec.id.to_string(),
            obs_dim: spec.obs_dim,
            action_dim: spec.action_dim(),
            action_low: spec.action_low.clone(),
            action_high: spec.action_high.clone(),
            dt: spec.dt,
            time_limit: spec.time_limit,
            joint_actions: (bins as f64).powi(spec.action_dim() as i32),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_1_of_the_paper() {
        let expect = [
            ("Pendulum-v1", 3, 1, "2.5e1"),
            ("HalfCheetah-v4", 17, 6, "2.4e8"),
            ("Ant-v4", 27, 8, "1.5e11"),
            ("Humanoid-v4", 376, 17, "5.8e23"),
            #[cfg(feature = "box2d")]
            ("BipedalWalker-v3", 24, 4, "3.9e5"),
            ("InvertedPendulum-v4", 4, 1, "2.5e1"),
            ("InvertedDoublePendulum-v4", 11, 1, "2.5e1"),
            ("Reacher-v4", 11, 2, "6.2e2"),
            ("Swimmer-v4", 8, 2, "6.2e2"),
            ("Hopper-v4", 11, 3, "1.6e4"),
            ("Walker2d-v4", 17, 6, "2.4e8"),
            ("Pusher-v4", 23, 7, "6.1e9"),
            ("HumanoidStandup-v4", 376, 17, "5.8e23"),
        ];
        assert_eq!(expect.len(), available().len());
        for (id, obs, act, size) in expect {
            let env = make(id, &serde_json::Value::Null, &ModelSource::Embedded).unwrap();
            let info = EnvInfo::of(env.spec(), 25);
            assert_eq!((info.obs_dim, info.action_dim), (obs, act), "{id}");
            assert_eq!(format!("{:.1e}", info.joint_actions), size, "{id}");
            // The registry's static facts agree with the made env.
            let entry = lookup(id).unwrap();
            assert_eq!((entry.obs_dim, entry.action_dim), (obs, act), "{id}");
            assert_eq!(entry.time_limit, env.spec().time_limit, "{id}");
        }
        assert_eq!(ENV_IDS.len(), available().len());
        assert_eq!(family_of("BipedalWalkerHardcore-v3"), Some(Family::Box2d));
        assert_eq!(family_of("Ant-v4"), ANT.family.into());
        assert_eq!(family_of("Walker-v9"), None);
        assert_eq!(
            family_of("HumanoidStandup-v4"),
            HUMANOID_STANDUP.family.into()
        );
        // No hand-kept count: the ids are the registry's, the Box2D one only with box2d.
        let buildable = REGISTRY
            .iter()
            .filter(|e| cfg!(feature = "box2d") || e.family != Family::Box2d);
        assert!(buildable.map(|e| e.id).eq(ENV_IDS.iter().copied()));
        // Every MuJoCo env's model is embedded.
        for e in REGISTRY {
            if let Some(f) = e.model_file() {
                assert!(EMBEDDED_MODELS.iter().any(|(n, _)| *n == f), "{f}");
            }
        }
    }

    #[test]
    fn the_new_envs_kwargs_are_gymnasiums() {
        // Kwargs that change the observation length.
        for (id, kwargs, obs) in [
            (
                "Hopper-v4",
                serde_json::json!({"exclude_current_positions_from_observation": false}),
                12,
            ),
            (
                "Walker2d-v4",
                serde_json::json!({"exclude_current_positions_from_observation": false}),
                18,
            ),
            (
                "Swimmer-v4",
                serde_json::json!({"exclude_current_positions_from_observation": false}),
                10,
            ),
        ] {
            let env = make(id, &kwargs, &ModelSource::Embedded).unwrap();
            assert_eq!(env.spec().obs_dim, obs, "{id}");
        }
        // The five without task kwargs refuse any, as Gymnasium's MujocoEnv would (typed).
        for id in [
            "Reacher-v4",
            "Pusher-v4",
            "InvertedPendulum-v4",
            "InvertedDoublePendulum-v4",
            "HumanoidStandup-v4",
        ] {
            let e = make(
                id,
                &serde_json::json!({"reset_noise_scale": 0.1}),
                &ModelSource::Embedded,
            )
            .err()
            .unwrap();
            assert!(matches!(e, EnvError::BadKwargs { .. }), "{id}: {e}");
            assert!(e.to_string().contains("reset_noise_scale"), "{e}");
        }
        let e = make(
            "Hopper-v4",
            &serde_json::json!({"healthy_z_range": 0.7}),
            &ModelSource::Embedded,
        )
        .err()
        .unwrap();
        assert!(matches!(e, EnvError::BadKwargs { .. }), "{e}");
    }

    #[test]
    fn reacher_and_pusher_resets_follow_gymnasiums_rules() {
        for seed in 0..20 {
            let mut env = make(
                "Reacher-v4",
                &serde_json::Value::Null,
                &ModelSource::Embedded,
            )
            .unwrap();
            env.reset(Some(seed)).unwrap();
            let crate::env::EnvState::Mujoco { qpos, qvel } = env.state() else {
                panic!()
            };
            assert!((qpos[2] * qpos[2] + qpos[3] * qpos[3]).sqrt() < 0.2);
            assert_eq!(&qvel[2..], &[0.0, 0.0]);
            assert!(qpos[..2].iter().all(|q| q.abs() <= 0.1));
            assert!(qvel[..2].iter().all(|v| v.abs() <= 0.005));
            let mut env = make(
                "Pusher-v4",
                &serde_json::Value::Null,
                &ModelSource::Embedded,
            )
            .unwrap();
            env.reset(Some(seed)).unwrap();
            let crate::env::EnvState::Mujoco { qpos, qvel } = env.state() else {
                panic!()
            };
            let (x, y) = (qpos[7], qpos[8]);
            assert!((x * x + y * y).sqrt() > 0.17 && (-0.3..=0.0).contains(&x) && y.abs() <= 0.2);
            assert_eq!(&qpos[9..], &[0.0, 0.0]);
            assert_eq!(&qvel[7..], &[0.0; 4]);
            assert!(qvel[..7].iter().all(|v| v.abs() <= 0.005));
        }
    }

    #[test]
    fn hoppers_health_rule_reads_the_state_range() {
        // A state range that the first step's velocities leave at once terminates it.
        let tight = serde_json::json!({"healthy_state_range": [-1e-9, 1e-9]});
        let mut env = make("Hopper-v4", &tight, &ModelSource::Embedded).unwrap();
        env.reset(Some(0)).unwrap();
        let out = env.step(&[1.0, -1.0, 1.0]).unwrap();
        assert!(out.terminated);
        // Without termination the healthy reward is withheld instead.
        let alive = serde_json::json!({"healthy_state_range": [-1e-9, 1e-9], "terminate_when_unhealthy": false});
        let mut env = make("Hopper-v4", &alive, &ModelSource::Embedded).unwrap();
        env.reset(Some(0)).unwrap();
        let out = env.step(&[1.0, -1.0, 1.0]).unwrap();
        assert!(!out.terminated);
        let x_velocity = env
            .info()
            .iter()
            .find(|(n, _)| *n == "x_velocity")
            .unwrap()
            .1;
        let expect = x_velocity - 1e-3 * 3.0;
        assert!(
            (out.reward - expect).abs() < 1e-12,
            "{} vs {expect}",
            out.reward
        );
    }

    #[test]
    fn unknown_env_and_bad_kwargs_are_errors() {
        let e = make(
            "Walker-v9",
            &serde_json::Value::Null,
            &ModelSource::Embedded,
        )
        .err()
        .unwrap();
        assert!(e.to_string().contains("unknown environment 'Walker-v9'"));
        let e = make(
            "Ant-v4",
            &serde_json::json!({"ctrl_cost": 1.0}),
            &ModelSource::Embedded,
        )
        .err()
        .unwrap();
        assert!(e.to_string().contains("ctrl_cost"), "{e}");
        let e = make(
            "Ant-v4",
            &serde_json::Value::Null,
            &ModelSource::Dir("/nonexistent".into()),
        )
        .err()
        .unwrap();
        assert!(e.to_string().contains("/nonexistent/ant.xml"), "{e}");
    }

    #[test]
    fn humanoid_bounds_are_float32() {
        let env = make(
            "Humanoid-v4",
            &serde_json::Value::Null,
            &ModelSource::Embedded,
        )
        .unwrap();
        assert_eq!(env.spec().action_high[0], 0.4000000059604645);
        assert_eq!(env.spec().dt, 0.015);
    }

    #[test]
    fn max_episode_steps_is_gym_makes_time_limit() {
        let kwargs = serde_json::json!({"max_episode_steps": 7, "ctrl_cost_weight": 0.1});
        let mut env = make("HalfCheetah-v4", &kwargs, &ModelSource::Embedded).unwrap();
        assert_eq!(env.spec().time_limit, 7);
        let zero = vec![0.0; env.spec().action_dim()];
        env.reset(Some(0)).unwrap();
        let truncated: Vec<bool> = (0..7).map(|_| env.step(&zero).unwrap().truncated).collect();
        assert_eq!(truncated, [false, false, false, false, false, false, true]);
        // The other kwargs still reach the env; without the key the registry's limit holds.
        let default = make(
            "Pendulum-v1",
            &serde_json::Value::Null,
            &ModelSource::Embedded,
        );
        assert_eq!(default.unwrap().spec().time_limit, 200);
        for bad in [
            serde_json::json!(0),
            serde_json::json!(2.5),
            serde_json::json!("9"),
        ] {
            let kwargs = serde_json::json!({ "max_episode_steps": bad });
            let e = make("Pendulum-v1", &kwargs, &ModelSource::Embedded)
                .err()
                .unwrap()
                .to_string();
            assert!(
                e.contains("max_episode_steps") && e.contains("Pendulum-v1"),
                "{e}"
            );
        }
    }
}
