//! HalfCheetah-v4, Ant-v4 and Humanoid-v4, as Gymnasium 0.29.1's `*_v4.py` compute them.
//!
//! One type, [`MujocoEnv`], with a small [`Task`] enum for what differs. The call sequence
//! matters for bit-exactness with Gymnasium (see `GYMNASIUM_V4_NOTES.md`): reset does
//! `mj_resetData; qpos, qvel = ...; mj_forward` once, and each step only
//! `ctrl = a; mj_step x5; mj_rnePostConstraint`, reading the derived quantities as
//! `mj_step` leaves them (lagged), never recomputing kinematics.

use super::{check_action, Env, EnvError, EnvSpec, EnvState, StepOutcome};
use crate::mujoco::{Data, Model};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::Deserialize;

const FRAME_SKIP: usize = 5;
const TIME_LIMIT: usize = 1000;

/// HalfCheetah-v4 kwargs (Gymnasium names and defaults).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HalfCheetahKwargs {
    pub forward_reward_weight: f64,
    pub ctrl_cost_weight: f64,
    pub reset_noise_scale: f64,
    pub exclude_current_positions_from_observation: bool,
}

impl Default for HalfCheetahKwargs {
    fn default() -> Self {
        HalfCheetahKwargs {
            forward_reward_weight: 1.0,
            ctrl_cost_weight: 0.1,
            reset_noise_scale: 0.1,
            exclude_current_positions_from_observation: true,
        }
    }
}

/// Ant-v4 kwargs (Gymnasium names and defaults).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AntKwargs {
    pub ctrl_cost_weight: f64,
    pub use_contact_forces: bool,
    pub contact_cost_weight: f64,
    pub healthy_reward: f64,
    pub terminate_when_unhealthy: bool,
    pub healthy_z_range: (f64, f64),
    pub contact_force_range: (f64, f64),
    pub reset_noise_scale: f64,
    pub exclude_current_positions_from_observation: bool,
}

impl Default for AntKwargs {
    fn default() -> Self {
        AntKwargs {
            ctrl_cost_weight: 0.5,
            use_contact_forces: false,
            contact_cost_weight: 5e-4,
            healthy_reward: 1.0,
            terminate_when_unhealthy: true,
            healthy_z_range: (0.2, 1.0),
            contact_force_range: (-1.0, 1.0),
            reset_noise_scale: 0.1,
            exclude_current_positions_from_observation: true,
        }
    }
}

/// Humanoid-v4 kwargs (Gymnasium names and defaults).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HumanoidKwargs {
    pub forward_reward_weight: f64,
    pub ctrl_cost_weight: f64,
    pub healthy_reward: f64,
    pub terminate_when_unhealthy: bool,
    pub healthy_z_range: (f64, f64),
    pub reset_noise_scale: f64,
    pub exclude_current_positions_from_observation: bool,
}

impl Default for HumanoidKwargs {
    fn default() -> Self {
        HumanoidKwargs {
            forward_reward_weight: 1.25,
            ctrl_cost_weight: 0.1,
            healthy_reward: 5.0,
            terminate_when_unhealthy: true,
            healthy_z_range: (1.0, 2.0),
            reset_noise_scale: 1e-2,
            exclude_current_positions_from_observation: true,
        }
    }
}

/// What differs between the three MuJoCo tasks.
#[derive(Debug, Clone)]
pub enum Task {
    HalfCheetah(HalfCheetahKwargs),
    Ant(AntKwargs),
    Humanoid(HumanoidKwargs),
}

const HALF_CHEETAH_INFO: [&str; 4] = ["x_position", "x_velocity", "reward_run", "reward_ctrl"];
const ANT_INFO: [&str; 9] = [
    "reward_forward",
    "reward_ctrl",
    "reward_survive",
    "x_position",
    "y_position",
    "distance_from_origin",
    "x_velocity",
    "y_velocity",
    "forward_reward",
];
const HUMANOID_INFO: [&str; 9] = [
    "reward_linvel",
    "reward_quadctrl",
    "reward_alive",
    "x_position",
    "y_position",
    "distance_from_origin",
    "x_velocity",
    "y_velocity",
    "forward_reward",
];

/// numpy's `np.sum` of a contiguous f64 vector (pairwise summation, 8 accumulators),
/// so reward terms agree with Gymnasium to the bit, not only to round-off.
pub(crate) fn np_sum(a: &[f64]) -> f64 {
    np_sum_of(a, |x| x)
}

/// `np.sum(np.square(a))`: numpy's summation order over the squares, without a buffer.
fn sum_sq(a: &[f64]) -> f64 {
    np_sum_of(a, |x| x * x)
}

/// numpy's pairwise sum of `f(a[i])`.
fn np_sum_of(a: &[f64], f: impl Fn(f64) -> f64 + Copy) -> f64 {
    let n = a.len();
    if n < 8 {
        return a.iter().fold(0.0, |s, &x| s + f(x));
    }
    if n <= 128 {
        let mut r = [0.0f64; 8];
        for (r, &x) in r.iter_mut().zip(&a[..8]) {
            *r = f(x);
        }
        let mut i = 8;
        while i < n - (n % 8) {
            for j in 0..8 {
                r[j] += f(a[i + j]);
            }
            i += 8;
        }
        let mut res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        while i < n {
            res += f(a[i]);
            i += 1;
        }
        return res;
    }
    let half = (n / 2) - (n / 2) % 8;
    np_sum_of(&a[..half], f) + np_sum_of(&a[half..], f)
}

/// One of the Gymnasium v4 MuJoCo tasks, with its TimeLimit (1000 steps).
pub struct MujocoEnv {
    spec: EnvSpec,
    task: Task,
    data: Data,
    init_qpos: Vec<f64>,
    torso: usize,
    mass_total: f64,
    obs: Vec<f64>,
    info: Vec<(&'static str, f64)>,
    steps: usize,
    started: bool,
    rng: ChaCha8Rng,
}

impl MujocoEnv {
    /// Builds the env around a compiled Gymnasium model.
    pub fn new(model: &Model, task: Task) -> Result<MujocoEnv, EnvError> {
        let id = match task {
            Task::HalfCheetah(_) => "HalfCheetah-v4",
            Task::Ant(_) => "Ant-v4",
            Task::Humanoid(_) => "Humanoid-v4",
        };
        let data = Data::new(model).map_err(|source| EnvError::Physics { id, source })?;
        let (nq, nv, nbody) = (model.nq(), model.nv(), model.nbody());
        let obs_dim = match &task {
            Task::HalfCheetah(k) => {
                nq + nv - usize::from(k.exclude_current_positions_from_observation)
            }
            Task::Ant(k) => {
                nq + nv - 2 * usize::from(k.exclude_current_positions_from_observation)
                    + if k.use_contact_forces { 6 * nbody } else { 0 }
            }
            Task::Humanoid(k) => {
                nq + nv - 2 * usize::from(k.exclude_current_positions_from_observation)
                    + 10 * nbody
                    + 6 * nbody
                    + nv
                    + 6 * nbody
            }
        };
        let range = model.actuator_ctrlrange();
        // Gymnasium's Box is float32: the bounds are the float32 roundings of ctrlrange.
        let action_low = (0..model.nu())
            .map(|i| range[2 * i] as f32 as f64)
            .collect();
        let action_high = (0..model.nu())
            .map(|i| range[2 * i + 1] as f32 as f64)
            .collect();
        let torso = model.body_id("torso").unwrap_or(1);
        let mass_total = np_sum(model.body_mass());
        let info_len = match task {
            Task::HalfCheetah(_) => HALF_CHEETAH_INFO.len(),
            _ => ANT_INFO.len(),
        };
        let check = match &task {
            Task::HalfCheetah(_) => nq == 9 && nv == 9 && model.nu() == 6,
            Task::Ant(_) => nq == 15 && nv == 14 && model.nu() == 8,
            Task::Humanoid(_) => nq == 24 && nv == 23 && model.nu() == 17,
        };
        if !check {
            return Err(EnvError::BadState {
                id,
                message: format!(
                    "model has nq={nq}, nv={nv}, nu={}, not the Gymnasium {id} model",
                    model.nu()
                ),
            });
        }
        Ok(MujocoEnv {
            spec: EnvSpec {
                id,
                obs_dim,
                action_low,
                action_high,
                dt: model.timestep() * FRAME_SKIP as f64,
                time_limit: TIME_LIMIT,
            },
            init_qpos: model.qpos0().to_vec(),
            task,
            data,
            torso,
            mass_total,
            obs: vec![0.0; obs_dim],
            info: Vec::with_capacity(info_len),
            steps: 0,
            started: false,
            rng: ChaCha8Rng::seed_from_u64(0),
        })
    }

    /// The underlying simulation (read-only), e.g. for benchmarks against raw physics.
    pub fn data(&self) -> &Data {
        &self.data
    }

    fn phys(&self, source: crate::mujoco::MjError) -> EnvError {
        EnvError::Physics {
            id: self.spec.id,
            source,
        }
    }

    /// `get_body_com("torso")[:2]`: the torso frame origin (xpos), not its COM.
    fn torso_xy(&self) -> [f64; 2] {
        let x = self.data.xpos();
        [x[3 * self.torso], x[3 * self.torso + 1]]
    }

    /// Humanoid's `mass_center`: `sum(mass * xipos, axis=0) / sum(mass)`, summed row by row.
    fn mass_center_xy(&self) -> [f64; 2] {
        let (m, x) = (self.data.model().body_mass(), self.data.xipos());
        let mut s = [m[0] * x[0], m[0] * x[1]];
        for b in 1..m.len() {
            s[0] += m[b] * x[3 * b];
            s[1] += m[b] * x[3 * b + 1];
        }
        [s[0] / self.mass_total, s[1] / self.mass_total]
    }

    fn write_obs(&mut self) {
        fn put(obs: &mut [f64], o: &mut usize, src: &[f64]) {
            obs[*o..*o + src.len()].copy_from_slice(src);
            *o += src.len();
        }
        let (d, obs, o) = (&self.data, &mut self.obs[..], &mut 0usize);
        match &self.task {
            Task::HalfCheetah(k) => {
                let skip = usize::from(k.exclude_current_positions_from_observation);
                put(obs, o, &d.qpos()[skip..]);
                put(obs, o, d.qvel());
            }
            Task::Ant(k) => {
                let skip = 2 * usize::from(k.exclude_current_positions_from_observation);
                put(obs, o, &d.qpos()[skip..]);
                put(obs, o, d.qvel());
                if k.use_contact_forces {
                    let (lo, hi) = k.contact_force_range;
                    let start = *o;
                    put(obs, o, d.cfrc_ext());
                    for v in &mut obs[start..] {
                        *v = v.clamp(lo, hi);
                    }
                }
            }
            Task::Humanoid(k) => {
                let skip = 2 * usize::from(k.exclude_current_positions_from_observation);
                for src in [
                    &d.qpos()[skip..],
                    d.qvel(),
                    d.cinert(),
                    d.cvel(),
                    d.qfrc_actuator(),
                    d.cfrc_ext(),
                ] {
                    put(obs, o, src);
                }
            }
        }
        debug_assert_eq!(*o, obs.len());
    }
}

impl Env for MujocoEnv {
    fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<&[f64], EnvError> {
        if let Some(s) = seed {
            self.rng = ChaCha8Rng::seed_from_u64(s);
        }
        let nv = self.data.model().nv();
        let mut qpos = self.init_qpos.clone();
        let mut qvel = vec![0.0; nv];
        let scale = match &self.task {
            Task::HalfCheetah(k) => k.reset_noise_scale,
            Task::Ant(k) => k.reset_noise_scale,
            Task::Humanoid(k) => k.reset_noise_scale,
        };
        // Draw order as in Gymnasium: all of qpos, then all of qvel.
        for q in &mut qpos {
            *q += -scale + (2.0 * scale) * self.rng.gen::<f64>();
        }
        match self.task {
            Task::Humanoid(_) => {
                for v in &mut qvel {
                    *v += -scale + (2.0 * scale) * self.rng.gen::<f64>();
                }
            }
            _ => {
                for v in &mut qvel {
                    *v += scale * self.rng.sample::<f64, _>(StandardNormal);
                }
            }
        }
        self.set_state(&EnvState::MujocoSetState { qpos, qvel }, ReplayMode::Noise)
    }

    fn step(&mut self, action: &[f64]) -> Result<StepOutcome, EnvError> {
        if !self.started {
            return Err(EnvError::NotReset { id: self.spec.id });
        }
        check_action(&self.spec, action)?;
        let dt = self.spec.dt;
        let before = match self.task {
            Task::HalfCheetah(_) => [self.data.qpos()[0], 0.0],
            Task::Ant(_) => self.torso_xy(),
            Task::Humanoid(_) => self.mass_center_xy(),
        };
        // MuJoCo clamps to ctrlrange internally; data.ctrl keeps the raw action.
        self.data.ctrl_mut().copy_from_slice(action);
        let stepped = self
            .data
            .step(FRAME_SKIP)
            .and_then(|_| self.data.rne_post_constraint());
        if let Err(e) = stepped {
            self.started = false;
            return Err(self.phys(e));
        }
        self.steps += 1;
        self.write_obs();
        self.info.clear();
        let (reward, terminated) = match &self.task {
            Task::HalfCheetah(k) => {
                let x1 = self.data.qpos()[0];
                let x_velocity = (x1 - before[0]) / dt;
                let ctrl_cost = k.ctrl_cost_weight * sum_sq(action);
                let forward_reward = k.forward_reward_weight * x_velocity;
                let vals = [x1, x_velocity, forward_reward, -ctrl_cost];
                self.info
                    .extend(HALF_CHEETAH_INFO.iter().copied().zip(vals));
                (forward_reward - ctrl_cost, false)
            }
            Task::Ant(k) => {
                let xy = self.torso_xy();
                let (vx, vy) = ((xy[0] - before[0]) / dt, (xy[1] - before[1]) / dt);
                let (qpos, qvel) = (self.data.qpos(), self.data.qvel());
                let z = qpos[2];
                let healthy = qpos.iter().chain(qvel).all(|v| v.is_finite())
                    && k.healthy_z_range.0 <= z
                    && z <= k.healthy_z_range.1;
                let healthy_reward =
                    f64::from(u8::from(healthy || k.terminate_when_unhealthy)) * k.healthy_reward;
                let rewards = vx + healthy_reward;
                let ctrl_cost = k.ctrl_cost_weight * sum_sq(action);
                let mut costs = ctrl_cost;
                let mut reward_ctrl = -ctrl_cost;
                if k.use_contact_forces {
                    // The obs ends with the clipped contact forces (written above).
                    let clipped = &self.obs[self.obs.len() - self.data.cfrc_ext().len()..];
                    let contact_cost = k.contact_cost_weight * sum_sq(clipped);
                    costs += contact_cost;
                    // Gymnasium 0.29.1 overwrites reward_ctrl with the contact cost here.
                    reward_ctrl = -contact_cost;
                }
                let dist = (xy[0] * xy[0] + xy[1] * xy[1]).sqrt();
                let vals = [
                    vx,
                    reward_ctrl,
                    healthy_reward,
                    xy[0],
                    xy[1],
                    dist,
                    vx,
                    vy,
                    vx,
                ];
                self.info.extend(ANT_INFO.iter().copied().zip(vals));
                (rewards - costs, k.terminate_when_unhealthy && !healthy)
            }
            Task::Humanoid(k) => {
                let xy = self.mass_center_xy();
                let (vx, vy) = ((xy[0] - before[0]) / dt, (xy[1] - before[1]) / dt);
                let ctrl_cost = k.ctrl_cost_weight * sum_sq(self.data.ctrl());
                let forward_reward = k.forward_reward_weight * vx;
                let z = self.data.qpos()[2];
                let healthy = k.healthy_z_range.0 < z && z < k.healthy_z_range.1;
                let healthy_reward =
                    f64::from(u8::from(healthy || k.terminate_when_unhealthy)) * k.healthy_reward;
                let dist = (xy[0] * xy[0] + xy[1] * xy[1]).sqrt();
                let vals = [
                    forward_reward,
                    -ctrl_cost,
                    healthy_reward,
                    xy[0],
                    xy[1],
                    dist,
                    vx,
                    vy,
                    forward_reward,
                ];
                self.info.extend(HUMANOID_INFO.iter().copied().zip(vals));
                (
                    (forward_reward + healthy_reward) - ctrl_cost,
                    k.terminate_when_unhealthy && !healthy,
                )
            }
        };
        Ok(StepOutcome {
            reward,
            terminated,
            truncated: self.steps >= self.spec.time_limit,
        })
    }

    fn obs(&self) -> &[f64] {
        &self.obs
    }

    fn info(&self) -> &[(&'static str, f64)] {
        &self.info
    }

    fn elapsed_steps(&self) -> usize {
        self.steps
    }

    fn reset_to(&mut self, state: &EnvState) -> Result<&[f64], EnvError> {
        self.set_state(state, ReplayMode::Replay)
    }

    fn state(&self) -> EnvState {
        EnvState::Mujoco {
            qpos: self.data.qpos().to_vec(),
            qvel: self.data.qvel().to_vec(),
        }
    }

    fn reset_rng(&self) -> &ChaCha8Rng {
        &self.rng
    }

    fn set_reset_rng(&mut self, rng: ChaCha8Rng) {
        self.rng = rng;
    }
}

/// Whether a state comes from our own reset noise or from a recording.
#[derive(Clone, Copy)]
enum ReplayMode {
    Noise,
    Replay,
}

impl MujocoEnv {
    /// Gymnasium's `mj_resetData` + `set_state(qpos, qvel)` (which ends with `mj_forward`).
    fn set_state(&mut self, state: &EnvState, mode: ReplayMode) -> Result<&[f64], EnvError> {
        let id = self.spec.id;
        let (qpos, qvel, mode) = match state {
            EnvState::Mujoco { qpos, qvel } => (qpos, qvel, mode),
            EnvState::MujocoSetState { qpos, qvel } => (qpos, qvel, ReplayMode::Noise),
            _ => {
                return Err(EnvError::BadState {
                    id,
                    message: "expected a MuJoCo state {qpos, qvel}".into(),
                })
            }
        };
        let (nq, nv) = (self.data.model().nq(), self.data.model().nv());
        if qpos.len() != nq || qvel.len() != nv {
            return Err(EnvError::BadState {
                id,
                message: format!(
                    "expected qpos of {nq} and qvel of {nv} values, got {} and {}",
                    qpos.len(),
                    qvel.len()
                ),
            });
        }
        self.data.reset().map_err(|e| self.phys(e))?;
        self.data.qpos_mut().copy_from_slice(qpos);
        self.data.qvel_mut().copy_from_slice(qvel);
        self.data.forward().map_err(|e| self.phys(e))?;
        if let ReplayMode::Replay = mode {
            // A replayed state was recorded after Gymnasium's mj_forward had normalised the
            // quaternion; normalising it again can move the last bit. Keep it as recorded.
            self.data.qpos_mut().copy_from_slice(qpos);
        }
        self.steps = 0;
        self.started = true;
        self.info.clear();
        self.write_obs();
        Ok(&self.obs)
    }
}

#[cfg(test)]
mod tests {
    use super::np_sum;

    #[test]
    fn pairwise_sum_matches_numpys_order() {
        // With 8 accumulators the order differs from a left fold; check the exact order.
        let a: Vec<f64> = (0..17).map(|i| 1.0 / (i as f64 + 1.0)).collect();
        let r: Vec<f64> = (0..8).map(|j| a[j] + a[j + 8]).collect();
        let expect = (((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]))) + a[16];
        assert_eq!(np_sum(&a), expect);
        assert_eq!(np_sum(&[1.0, 2.0, 3.0]), 6.0);
    }
}
