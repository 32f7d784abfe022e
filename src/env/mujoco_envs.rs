//! HalfCheetah-v4, Ant-v4 and Humanoid-v4, as Gymnasium 0.29.1's `*_v4.py` compute them.
//!
//! One type, [`MujocoEnv`]; what differs between the three tasks is data: a static
//! [`MujocoTask`] (model shape, observation parts, what moves forward, the healthy rule,
//! reset noise, info names) and the [`MujocoParams`] their kwargs become. The call sequence
//! matters for bit-exactness with Gymnasium (see `docs/reference/GYMNASIUM_V4_NOTES.md`): reset does
//! `mj_resetData; qpos, qvel = ...; mj_forward` once, and each step only
//! `ctrl = a; mj_step x5; mj_rnePostConstraint`, reading the derived quantities as
//! `mj_step` leaves them (lagged), never recomputing kinematics.

use super::registry::RegisteredEnv;
use super::{check_action, EnvError, EnvSpec, EnvState, Unwrapped, View};
use crate::mujoco::{Data, Model};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

const FRAME_SKIP: usize = 5;

// The three tasks' constructor kwargs, with Gymnasium's names, order and defaults.
gym_kwargs! {
    /// HalfCheetah-v4 kwargs (`half_cheetah_v4.py`).
    pub struct HalfCheetahKwargs {
        forward_reward_weight: f64 = 1.0,
        ctrl_cost_weight: f64 = 0.1,
        reset_noise_scale: f64 = 0.1,
        exclude_current_positions_from_observation: bool = true,
    }

    /// Ant-v4 kwargs (`ant_v4.py`).
    pub struct AntKwargs {
        ctrl_cost_weight: f64 = 0.5,
        use_contact_forces: bool = false,
        contact_cost_weight: f64 = 5e-4,
        healthy_reward: f64 = 1.0,
        terminate_when_unhealthy: bool = true,
        healthy_z_range: (f64, f64) = (0.2, 1.0),
        contact_force_range: (f64, f64) = (-1.0, 1.0),
        reset_noise_scale: f64 = 0.1,
        exclude_current_positions_from_observation: bool = true,
    }

    /// Humanoid-v4 kwargs (`humanoid_v4.py`).
    pub struct HumanoidKwargs {
        forward_reward_weight: f64 = 1.25,
        ctrl_cost_weight: f64 = 0.1,
        healthy_reward: f64 = 5.0,
        terminate_when_unhealthy: bool = true,
        healthy_z_range: (f64, f64) = (1.0, 2.0),
        reset_noise_scale: f64 = 1e-2,
        exclude_current_positions_from_observation: bool = true,
    }
}

/// Where a task measures its forward progress (`x_position`, `y_position`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Position {
    /// `qpos[0]` (HalfCheetah's rootx; y is 0).
    RootX,
    /// `get_body_com("torso")[:2]`: the torso frame origin (xpos), not its COM (Ant).
    TorsoFrame,
    /// `mass_center`: `sum(mass * xipos) / sum(mass)` (Humanoid).
    MassCenter,
}

/// An `mjData` array appended to the observation after qpos and qvel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObsPart {
    /// `cinert` (10 per body).
    Cinert,
    /// `cvel` (6 per body).
    Cvel,
    /// `qfrc_actuator` (nv).
    QfrcActuator,
    /// `cfrc_ext` (6 per body).
    CfrcExt,
}

impl ObsPart {
    fn len(self, model: &Model) -> usize {
        match self {
            ObsPart::Cinert => 10 * model.nbody(),
            ObsPart::Cvel | ObsPart::CfrcExt => 6 * model.nbody(),
            ObsPart::QfrcActuator => model.nv(),
        }
    }

    fn read(self, d: &Data) -> &[f64] {
        match self {
            ObsPart::Cinert => d.cinert(),
            ObsPart::Cvel => d.cvel(),
            ObsPart::QfrcActuator => d.qfrc_actuator(),
            ObsPart::CfrcExt => d.cfrc_ext(),
        }
    }
}

/// A task's `is_healthy`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HealthyRule {
    /// Ant: the state vector is finite and `min_z <= z <= max_z`.
    FiniteAndZWithin,
    /// Humanoid: `min_z < z < max_z`.
    ZStrictlyWithin,
}

/// The distribution of the qvel reset noise (qpos noise is always uniform).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Noise {
    /// `uniform(-scale, scale)`.
    Uniform,
    /// `scale * standard_normal()`.
    Normal,
}

/// The `info` terms of a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InfoLayout {
    /// HalfCheetah's: `x_position, x_velocity, reward_run, reward_ctrl`.
    Run,
    /// Ant's and Humanoid's nine terms: the forward, ctrl and healthy rewards under these
    /// names, then [`WALK_INFO`].
    Walk([&'static str; 3]),
}

/// The info terms after the three rewards, named alike by Ant and Humanoid.
const WALK_INFO: [&str; 6] = [
    "x_position",
    "y_position",
    "distance_from_origin",
    "x_velocity",
    "y_velocity",
    "forward_reward",
];

/// What one Gymnasium v4 MuJoCo task is, besides its kwargs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MujocoTask {
    /// `nq` of the Gymnasium model (`nu` is the registry's action_dim).
    pub nq: usize,
    /// `nv` of the Gymnasium model.
    pub nv: usize,
    /// Leading qpos entries `exclude_current_positions_from_observation` drops.
    pub position_dims: usize,
    /// Observation parts after qpos and qvel.
    pub obs_parts: &'static [ObsPart],
    /// Where forward progress is measured.
    pub position: Position,
    /// `is_healthy`, None for a task that is always healthy and never terminates.
    pub healthy: Option<HealthyRule>,
    /// The qvel reset noise.
    pub qvel_noise: Noise,
    /// The info terms.
    pub info: InfoLayout,
}

/// HalfCheetah-v4.
pub const HALF_CHEETAH_TASK: MujocoTask = MujocoTask {
    nq: 9,
    nv: 9,
    position_dims: 1,
    obs_parts: &[],
    position: Position::RootX,
    healthy: None,
    qvel_noise: Noise::Normal,
    info: InfoLayout::Run,
};

/// Ant-v4 (the contact forces are a kwarg, see [`MujocoParams::contact`]).
pub const ANT_TASK: MujocoTask = MujocoTask {
    nq: 15,
    nv: 14,
    position_dims: 2,
    obs_parts: &[],
    position: Position::TorsoFrame,
    healthy: Some(HealthyRule::FiniteAndZWithin),
    qvel_noise: Noise::Normal,
    info: InfoLayout::Walk(["reward_forward", "reward_ctrl", "reward_survive"]),
};

/// Humanoid-v4.
pub const HUMANOID_TASK: MujocoTask = MujocoTask {
    nq: 24,
    nv: 23,
    position_dims: 2,
    obs_parts: &[
        ObsPart::Cinert,
        ObsPart::Cvel,
        ObsPart::QfrcActuator,
        ObsPart::CfrcExt,
    ],
    position: Position::MassCenter,
    healthy: Some(HealthyRule::ZStrictlyWithin),
    qvel_noise: Noise::Uniform,
    info: InfoLayout::Walk(["reward_linvel", "reward_quadctrl", "reward_alive"]),
};

/// Ant's optional contact-force observation and cost (`use_contact_forces=True`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactCost {
    /// `contact_cost_weight`.
    pub weight: f64,
    /// `contact_force_range`: the forces are clipped to it.
    pub range: (f64, f64),
}

/// A task with its kwargs: everything a [`MujocoEnv`] computes with.
#[derive(Debug, Clone)]
pub struct MujocoParams {
    /// The task.
    pub task: &'static MujocoTask,
    /// Weight of the forward velocity (1 for Ant, which has no such kwarg: `1.0 * v == v`).
    pub forward_reward_weight: f64,
    /// Weight of `sum(action**2)`.
    pub ctrl_cost_weight: f64,
    /// Reward per healthy step (unused without a healthy rule).
    pub healthy_reward: f64,
    /// Whether an unhealthy state terminates (unused without a healthy rule).
    pub terminate_when_unhealthy: bool,
    /// `healthy_z_range` (unused without a healthy rule).
    pub healthy_z_range: (f64, f64),
    /// Contact forces in the observation and the cost (Ant only).
    pub contact: Option<ContactCost>,
    /// Scale of the reset noise.
    pub reset_noise_scale: f64,
    /// Drop the leading positions from the observation.
    pub exclude_current_positions_from_observation: bool,
}

impl From<HalfCheetahKwargs> for MujocoParams {
    fn from(k: HalfCheetahKwargs) -> Self {
        MujocoParams {
            task: &HALF_CHEETAH_TASK,
            forward_reward_weight: k.forward_reward_weight,
            ctrl_cost_weight: k.ctrl_cost_weight,
            healthy_reward: 0.0,
            terminate_when_unhealthy: false,
            healthy_z_range: (f64::NEG_INFINITY, f64::INFINITY),
            contact: None,
            reset_noise_scale: k.reset_noise_scale,
            exclude_current_positions_from_observation: k
                .exclude_current_positions_from_observation,
        }
    }
}

impl From<AntKwargs> for MujocoParams {
    fn from(k: AntKwargs) -> Self {
        MujocoParams {
            task: &ANT_TASK,
            forward_reward_weight: 1.0,
            ctrl_cost_weight: k.ctrl_cost_weight,
            healthy_reward: k.healthy_reward,
            terminate_when_unhealthy: k.terminate_when_unhealthy,
            healthy_z_range: k.healthy_z_range,
            contact: k.use_contact_forces.then_some(ContactCost {
                weight: k.contact_cost_weight,
                range: k.contact_force_range,
            }),
            reset_noise_scale: k.reset_noise_scale,
            exclude_current_positions_from_observation: k
                .exclude_current_positions_from_observation,
        }
    }
}

impl From<HumanoidKwargs> for MujocoParams {
    fn from(k: HumanoidKwargs) -> Self {
        MujocoParams {
            task: &HUMANOID_TASK,
            forward_reward_weight: k.forward_reward_weight,
            ctrl_cost_weight: k.ctrl_cost_weight,
            healthy_reward: k.healthy_reward,
            terminate_when_unhealthy: k.terminate_when_unhealthy,
            healthy_z_range: k.healthy_z_range,
            contact: None,
            reset_noise_scale: k.reset_noise_scale,
            exclude_current_positions_from_observation: k
                .exclude_current_positions_from_observation,
        }
    }
}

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

/// One of the Gymnasium v4 MuJoCo tasks (the registry wraps it in its 1000-step TimeLimit).
pub struct MujocoEnv {
    spec: EnvSpec,
    params: MujocoParams,
    data: Data,
    init_qpos: Vec<f64>,
    torso: usize,
    mass_total: f64,
    obs: Vec<f64>,
    info: Vec<(&'static str, f64)>,
    started: bool,
}

/// The reward terms of one step, in the order Gymnasium computes them.
struct Terms {
    xy: [f64; 2],
    vx: f64,
    vy: f64,
    forward_reward: f64,
    reward_ctrl: f64,
    healthy_reward: f64,
}

impl MujocoEnv {
    /// Builds the registered env `entry` around its compiled Gymnasium model.
    pub fn new(
        model: &Model,
        entry: &'static RegisteredEnv,
        params: MujocoParams,
    ) -> Result<MujocoEnv, EnvError> {
        let id = entry.id;
        let task = params.task;
        let data = Data::new(model).map_err(|source| EnvError::Physics { id, source })?;
        let (nq, nv, nu) = (model.nq(), model.nv(), model.nu());
        if (nq, nv, nu) != (task.nq, task.nv, entry.action_dim) {
            return Err(EnvError::BadState {
                id,
                message: format!(
                    "model has nq={nq}, nv={nv}, nu={nu}, not the Gymnasium {id} model"
                ),
            });
        }
        let obs_dim = nq + nv
            - task.position_dims * usize::from(params.exclude_current_positions_from_observation)
            + task.obs_parts.iter().map(|p| p.len(model)).sum::<usize>()
            + params.contact.map_or(0, |_| ObsPart::CfrcExt.len(model));
        let range = model.actuator_ctrlrange();
        // Gymnasium's Box is float32: the bounds are the float32 roundings of ctrlrange.
        let action_low = (0..nu).map(|i| range[2 * i] as f32 as f64).collect();
        let action_high = (0..nu).map(|i| range[2 * i + 1] as f32 as f64).collect();
        let info_len = match task.info {
            InfoLayout::Run => 4,
            InfoLayout::Walk(rewards) => rewards.len() + WALK_INFO.len(),
        };
        Ok(MujocoEnv {
            spec: EnvSpec {
                id,
                obs_dim,
                action_low,
                action_high,
                dt: model.timestep() * FRAME_SKIP as f64,
                time_limit: entry.time_limit,
            },
            init_qpos: model.qpos0().to_vec(),
            params,
            data,
            torso: model.body_id("torso").unwrap_or(1),
            mass_total: np_sum(model.body_mass()),
            obs: vec![0.0; obs_dim],
            info: Vec::with_capacity(info_len),
            started: false,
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

    /// The task's position (x, y) as `mj_step` left the derived quantities.
    fn position_xy(&self) -> [f64; 2] {
        match self.params.task.position {
            Position::RootX => [self.data.qpos()[0], 0.0],
            Position::TorsoFrame => {
                let x = self.data.xpos();
                [x[3 * self.torso], x[3 * self.torso + 1]]
            }
            // Summed row by row, as numpy sums `mass * xipos` along axis 0.
            Position::MassCenter => {
                let (m, x) = (self.data.model().body_mass(), self.data.xipos());
                let mut s = [m[0] * x[0], m[0] * x[1]];
                for b in 1..m.len() {
                    s[0] += m[b] * x[3 * b];
                    s[1] += m[b] * x[3 * b + 1];
                }
                [s[0] / self.mass_total, s[1] / self.mass_total]
            }
        }
    }

    fn is_healthy(&self, rule: HealthyRule) -> bool {
        let (qpos, qvel) = (self.data.qpos(), self.data.qvel());
        let (z, (lo, hi)) = (qpos[2], self.params.healthy_z_range);
        match rule {
            HealthyRule::FiniteAndZWithin => {
                qpos.iter().chain(qvel).all(|v| v.is_finite()) && lo <= z && z <= hi
            }
            HealthyRule::ZStrictlyWithin => lo < z && z < hi,
        }
    }

    fn write_obs(&mut self) {
        fn put(obs: &mut [f64], o: &mut usize, src: &[f64]) {
            obs[*o..*o + src.len()].copy_from_slice(src);
            *o += src.len();
        }
        let (p, d, obs, o) = (&self.params, &self.data, &mut self.obs[..], &mut 0usize);
        let skip = p.task.position_dims * usize::from(p.exclude_current_positions_from_observation);
        put(obs, o, &d.qpos()[skip..]);
        put(obs, o, d.qvel());
        for part in p.task.obs_parts {
            put(obs, o, part.read(d));
        }
        if let Some(c) = &p.contact {
            let start = *o;
            put(obs, o, d.cfrc_ext());
            for v in &mut obs[start..] {
                *v = v.clamp(c.range.0, c.range.1);
            }
        }
        debug_assert_eq!(*o, obs.len());
    }

    /// `ctrl = a; mj_step x5; mj_rnePostConstraint` (a failure ends the episode).
    fn simulate(&mut self, action: &[f64]) -> Result<(), EnvError> {
        // MuJoCo clamps to ctrlrange internally; data.ctrl keeps the raw action.
        self.data.ctrl_mut().copy_from_slice(action);
        let stepped = self
            .data
            .step(FRAME_SKIP)
            .and_then(|_| self.data.rne_post_constraint());
        stepped.map_err(|e| {
            self.started = false;
            self.phys(e)
        })
    }

    /// Reward and termination of the step from `before`, with Gymnasium's terms and
    /// operation order (`(forward + healthy) - (ctrl + contact)`).
    fn reward(&self, before: [f64; 2], action: &[f64]) -> (f64, bool, Terms) {
        let (p, dt) = (&self.params, self.spec.dt);
        let xy = self.position_xy();
        let (vx, vy) = ((xy[0] - before[0]) / dt, (xy[1] - before[1]) / dt);
        // Humanoid sums data.ctrl, the others the action: the same values (ctrl is raw).
        let ctrl_cost = p.ctrl_cost_weight * sum_sq(action);
        let forward_reward = p.forward_reward_weight * vx;
        let (mut rewards, mut terminated, mut healthy_reward) = (forward_reward, false, 0.0);
        if let Some(rule) = p.task.healthy {
            let healthy = self.is_healthy(rule);
            healthy_reward =
                f64::from(u8::from(healthy || p.terminate_when_unhealthy)) * p.healthy_reward;
            rewards = forward_reward + healthy_reward;
            terminated = p.terminate_when_unhealthy && !healthy;
        }
        let (mut costs, mut reward_ctrl) = (ctrl_cost, -ctrl_cost);
        if let Some(c) = &p.contact {
            // The obs ends with the clipped contact forces (written before this).
            let clipped = &self.obs[self.obs.len() - self.data.cfrc_ext().len()..];
            let contact_cost = c.weight * sum_sq(clipped);
            costs += contact_cost;
            // Gymnasium 0.29.1 overwrites reward_ctrl with the contact cost here.
            reward_ctrl = -contact_cost;
        }
        let terms = Terms {
            xy,
            vx,
            vy,
            forward_reward,
            reward_ctrl,
            healthy_reward,
        };
        (rewards - costs, terminated, terms)
    }

    fn write_info(&mut self, t: &Terms) {
        self.info.clear();
        match self.params.task.info {
            InfoLayout::Run => {
                let names = ["x_position", "x_velocity", "reward_run", "reward_ctrl"];
                let vals = [t.xy[0], t.vx, t.forward_reward, t.reward_ctrl];
                self.info.extend(names.into_iter().zip(vals));
            }
            InfoLayout::Walk(rewards) => {
                let names = rewards.into_iter().chain(WALK_INFO);
                let dist = (t.xy[0] * t.xy[0] + t.xy[1] * t.xy[1]).sqrt();
                let vals = [
                    t.forward_reward,
                    t.reward_ctrl,
                    t.healthy_reward,
                    t.xy[0],
                    t.xy[1],
                    dist,
                    t.vx,
                    t.vy,
                    t.forward_reward,
                ];
                self.info.extend(names.zip(vals));
            }
        }
    }

    /// Gymnasium's `mj_resetData` + `set_state(qpos, qvel)` (which ends with `mj_forward`).
    fn set_state(&mut self, state: &EnvState, mode: ReplayMode) -> Result<(), EnvError> {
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
        self.started = true;
        self.info.clear();
        self.write_obs();
        Ok(())
    }
}

impl Unwrapped for MujocoEnv {
    fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    fn reset(&mut self, rng: &mut ChaCha8Rng) -> Result<(), EnvError> {
        let nv = self.data.model().nv();
        let mut qpos = self.init_qpos.clone();
        let mut qvel = vec![0.0; nv];
        let scale = self.params.reset_noise_scale;
        // Draw order as in Gymnasium: all of qpos, then all of qvel.
        for q in &mut qpos {
            *q += -scale + (2.0 * scale) * rng.gen::<f64>();
        }
        for v in &mut qvel {
            *v += match self.params.task.qvel_noise {
                Noise::Uniform => -scale + (2.0 * scale) * rng.gen::<f64>(),
                Noise::Normal => scale * rng.sample::<f64, _>(StandardNormal),
            };
        }
        self.set_state(&EnvState::MujocoSetState { qpos, qvel }, ReplayMode::Noise)
    }

    fn step(&mut self, action: &[f64]) -> Result<(f64, bool), EnvError> {
        if !self.started {
            return Err(EnvError::NotReset { id: self.spec.id });
        }
        check_action(&self.spec, action)?;
        let before = self.position_xy();
        self.simulate(action)?;
        self.write_obs();
        let (reward, terminated, terms) = self.reward(before, action);
        self.write_info(&terms);
        Ok((reward, terminated))
    }

    fn obs(&self) -> &[f64] {
        &self.obs
    }

    fn info(&self) -> &[(&'static str, f64)] {
        &self.info
    }

    fn reset_to(&mut self, state: &EnvState) -> Result<(), EnvError> {
        self.set_state(state, ReplayMode::Replay)
    }

    fn state(&self) -> EnvState {
        EnvState::Mujoco {
            qpos: self.data.qpos().to_vec(),
            qvel: self.data.qvel().to_vec(),
        }
    }

    fn view(&self) -> View<'_> {
        match self.started {
            true => View::Mujoco {
                qpos: self.data.qpos(),
                qvel: self.data.qvel(),
            },
            false => View::Empty,
        }
    }
}

/// Whether a state comes from our own reset noise or from a recording.
#[derive(Clone, Copy)]
enum ReplayMode {
    Noise,
    Replay,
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
