//! Makes an environment from its Gymnasium id and constructor kwargs.

use super::mujoco_envs::{AntKwargs, HalfCheetahKwargs, HumanoidKwargs, MujocoEnv, Task};
use super::pendulum::{Pendulum, PendulumKwargs};
use super::{Env, EnvError, EnvSpec};
use crate::mujoco::Model;
use serde::de::DeserializeOwned;
use std::path::PathBuf;

/// Every env id the registry knows, in the order of the paper's Table 1.
#[cfg(feature = "box2d")]
pub const ENV_IDS: &[&str] = &[
    "Pendulum-v1",
    "HalfCheetah-v4",
    "Ant-v4",
    "Humanoid-v4",
    "BipedalWalker-v3",
];
/// Every env id the registry knows, in the order of the paper's Table 1.
#[cfg(not(feature = "box2d"))]
pub const ENV_IDS: &[&str] = &["Pendulum-v1", "HalfCheetah-v4", "Ant-v4", "Humanoid-v4"];

/// The Gymnasium v4 model files, embedded so the binary runs from any directory.
pub const EMBEDDED_MODELS: &[(&str, &[u8])] = &[
    (
        "half_cheetah.xml",
        include_bytes!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/models/half_cheetah.xml"
        )),
    ),
    (
        "ant.xml",
        include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/models/ant.xml")),
    ),
    (
        "humanoid.xml",
        include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/models/humanoid.xml")),
    ),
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

fn kwargs<T: DeserializeOwned + Default>(
    id: &str,
    value: &serde_json::Value,
) -> Result<T, EnvError> {
    if value.is_null() {
        return Ok(T::default());
    }
    serde_json::from_value(value.clone()).map_err(|e| EnvError::BadKwargs {
        id: id.into(),
        message: e.to_string(),
    })
}

/// Makes the env `id` with Gymnasium constructor `kwargs` (a JSON object; null = defaults).
pub fn make(
    id: &str,
    kwargs_value: &serde_json::Value,
    models: &ModelSource,
) -> Result<Box<dyn Env>, EnvError> {
    let mujoco = |file: &str, task: Task| -> Result<Box<dyn Env>, EnvError> {
        Ok(Box::new(MujocoEnv::new(&models.load(file)?, task)?))
    };
    match id {
        "Pendulum-v1" => Ok(Box::new(Pendulum::new(kwargs::<PendulumKwargs>(
            id,
            kwargs_value,
        )?))),
        "HalfCheetah-v4" => mujoco(
            "half_cheetah.xml",
            Task::HalfCheetah(kwargs::<HalfCheetahKwargs>(id, kwargs_value)?),
        ),
        "Ant-v4" => mujoco("ant.xml", Task::Ant(kwargs::<AntKwargs>(id, kwargs_value)?)),
        "Humanoid-v4" => mujoco(
            "humanoid.xml",
            Task::Humanoid(kwargs::<HumanoidKwargs>(id, kwargs_value)?),
        ),
        #[cfg(feature = "box2d")]
        super::bipedal::ID => Ok(Box::new(super::bipedal::BipedalWalker::new(kwargs::<
            super::bipedal::BipedalKwargs,
        >(
            id,
            kwargs_value,
        )?))),
        _ => Err(EnvError::UnknownEnv { id: id.into() }),
    }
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
        ];
        for (id, obs, act, size) in expect {
            let env = make(id, &serde_json::Value::Null, &ModelSource::Embedded).unwrap();
            let info = EnvInfo::of(env.spec(), 25);
            assert_eq!((info.obs_dim, info.action_dim), (obs, act), "{id}");
            assert_eq!(format!("{:.1e}", info.joint_actions), size, "{id}");
        }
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
}
