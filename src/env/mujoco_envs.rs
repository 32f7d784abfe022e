//! Gymnasium 0.29.1's eleven MuJoCo v4 tasks, as their `*_v4.py` compute them.
//!
//! One type, [`MujocoEnv`]; what differs between the tasks is data: a static
//! [`MujocoTask`] (model shape, frame skip, observation layout, reward rule, healthy rule,
//! reset rule, info layout) and the [`MujocoParams`] their kwargs become. The call sequence
//! matters for bit-exactness with Gymnasium (see `docs/reference/GYMNASIUM_V4_NOTES.md`): reset does
//! `mj_resetData; qpos, qvel = ...; mj_forward` once, and each step only
//! `ctrl = a; mj_step x frame_skip; mj_rnePostConstraint`, reading the derived quantities as
//! `mj_step` leaves them (lagged), never recomputing kinematics.

use super::registry::RegisteredEnv;
use super::{check_action, EnvError, EnvSpec, EnvState, Unwrapped, View};
use crate::mujoco::{Data, Model};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

// The tasks' constructor kwargs, with Gymnasium's names, order and defaults.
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

    /// Hopper-v4 kwargs (`hopper_v4.py`).
    pub struct HopperKwargs {
        forward_reward_weight: f64 = 1.0,
        ctrl_cost_weight: f64 = 1e-3,
        healthy_reward: f64 = 1.0,
        terminate_when_unhealthy: bool = true,
        healthy_state_range: (f64, f64) = (-100.0, 100.0),
        healthy_z_range: (f64, f64) = (0.7, f64::INFINITY),
        healthy_angle_range: (f64, f64) = (-0.2, 0.2),
        reset_noise_scale: f64 = 5e-3,
        exclude_current_positions_from_observation: bool = true,
    }

    /// Walker2d-v4 kwargs (`walker2d_v4.py`).
    pub struct Walker2dKwargs {
        forward_reward_weight: f64 = 1.0,
        ctrl_cost_weight: f64 = 1e-3,
        healthy_reward: f64 = 1.0,
        terminate_when_unhealthy: bool = true,
        healthy_z_range: (f64, f64) = (0.8, 2.0),
        healthy_angle_range: (f64, f64) = (-1.0, 1.0),
        reset_noise_scale: f64 = 5e-3,
        exclude_current_positions_from_observation: bool = true,
    }

    /// Swimmer-v4 kwargs (`swimmer_v4.py`).
    pub struct SwimmerKwargs {
        forward_reward_weight: f64 = 1.0,
        ctrl_cost_weight: f64 = 1e-4,
        reset_noise_scale: f64 = 0.1,
        exclude_current_positions_from_observation: bool = true,
    }

    /// Reacher-v4 takes no task kwargs (`reacher_v4.py`: only MujocoEnv's rendering ones).
    pub struct ReacherKwargs {}

    /// Pusher-v4 takes no task kwargs (`pusher_v4.py`).
    pub struct PusherKwargs {}

    /// InvertedPendulum-v4 takes no task kwargs (`inverted_pendulum_v4.py`).
    pub struct InvertedPendulumKwargs {}

    /// InvertedDoublePendulum-v4 takes no task kwargs (`inverted_double_pendulum_v4.py`).
    pub struct InvertedDoublePendulumKwargs {}

    /// HumanoidStandup-v4 takes no task kwargs (`humanoidstandup_v4.py`).
    pub struct HumanoidStandupKwargs {}
}

/// Where a locomotion task measures its forward progress (`x_position`, `y_position`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Position {
    /// `qpos[0]` (HalfCheetah's, Hopper's and Walker2d's rootx; y is 0).
    RootX,
    /// `qpos[0:2]` (Swimmer's slide joints).
    RootXY,
    /// `get_body_com("torso")[:2]`: the torso frame origin (xpos), not its COM (Ant).
    TorsoFrame,
    /// `mass_center`: `sum(mass * xipos) / sum(mass)` (Humanoid).
    MassCenter,
}

/// The end of a range of [`ObsItem`]: up to the last element.
pub const END: usize = usize::MAX;

/// One piece of an observation, in the order Gymnasium's `_get_obs` concatenates them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ObsItem {
    /// `qpos[k:]` when `exclude_current_positions_from_observation` (k leading positions
    /// dropped), else all of qpos.
    Positions(usize),
    /// `qpos[a:b]` (`b` = [`END`]: to the end).
    Qpos(usize, usize),
    /// `cos(qpos[a:b])`.
    CosQpos(usize, usize),
    /// `sin(qpos[a:b])`.
    SinQpos(usize, usize),
    /// `qvel[a:b]`.
    Qvel(usize, usize),
    /// `clip(qvel, -c, c)`.
    QvelClipped(f64),
    /// `clip(qfrc_constraint, -c, c)`.
    QfrcConstraintClipped(f64),
    /// `cinert` (10 per body).
    Cinert,
    /// `cvel` (6 per body).
    Cvel,
    /// `qfrc_actuator` (nv).
    QfrcActuator,
    /// `cfrc_ext` (6 per body).
    CfrcExt,
    /// `get_body_com(name)`: the body's frame origin `xpos` (3).
    Body(&'static str),
    /// `get_body_com(a) - get_body_com(b)` (3).
    BodyDiff(&'static str, &'static str),
}

/// Resolves `a..b` (`b` may be [`END`]) against a length.
fn span(a: usize, b: usize, len: usize) -> std::ops::Range<usize> {
    a..b.min(len)
}

impl ObsItem {
    fn len(self, model: &Model, exclude: bool) -> usize {
        let (nq, nv, nb) = (model.nq(), model.nv(), model.nbody());
        match self {
            ObsItem::Positions(k) => nq - k * usize::from(exclude),
            ObsItem::Qpos(a, b) | ObsItem::CosQpos(a, b) | ObsItem::SinQpos(a, b) => {
                span(a, b, nq).len()
            }
            ObsItem::Qvel(a, b) => span(a, b, nv).len(),
            ObsItem::QvelClipped(_) | ObsItem::QfrcConstraintClipped(_) => nv,
            ObsItem::Cinert => 10 * nb,
            ObsItem::Cvel | ObsItem::CfrcExt => 6 * nb,
            ObsItem::QfrcActuator => nv,
            ObsItem::Body(_) | ObsItem::BodyDiff(..) => 3,
        }
    }

    /// The bodies the item reads (resolved once, at construction).
    fn bodies(self) -> [Option<&'static str>; 2] {
        match self {
            ObsItem::Body(a) => [Some(a), None],
            ObsItem::BodyDiff(a, b) => [Some(a), Some(b)],
            _ => [None, None],
        }
    }
}

/// A task's `is_healthy`, as data: which qpos entries it bounds, how, and with which of
/// the kwargs' ranges (`healthy_z_range`, `healthy_angle_range`, `healthy_state_range`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HealthyRule {
    /// The qpos index of the height (`healthy_z_range`).
    pub z_index: usize,
    /// `min_z <= z <= max_z` (Ant) rather than `min_z < z < max_z` (the others).
    pub z_inclusive: bool,
    /// The state vector must be finite (Ant).
    pub finite: bool,
    /// The qpos index of the torso angle, strictly within `healthy_angle_range`
    /// (Hopper, Walker2d).
    pub angle_index: Option<usize>,
    /// `state_vector()[k:]` strictly within `healthy_state_range` (Hopper: k = 2).
    pub state_from: Option<usize>,
}

/// The distribution of the qvel reset noise.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Noise {
    /// `uniform(-scale, scale)`.
    Uniform,
    /// `scale * standard_normal()`.
    Normal,
}

/// A task's `reset_model`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ResetRule {
    /// `qpos = init_qpos + uniform(-s, s, nq)`, then `qvel = init_qvel + noise(s, nv)`
    /// (s = `reset_noise_scale`, or the task's fixed scale).
    Noise(Noise),
    /// Reacher: qpos noise `uniform(-0.1, 0.1)`, then a goal drawn `uniform(-0.2, 0.2, 2)`
    /// until `|goal| < 0.2` into `qpos[-2:]`, then qvel `uniform(-0.005, 0.005)` with
    /// `qvel[-2:] = 0`.
    Reacher,
    /// Pusher: `qpos = init_qpos`, the cylinder drawn `(uniform(-0.3, 0), uniform(-0.2, 0.2))`
    /// until `|cylinder| > 0.17` into `qpos[-4:-2]`, the goal `(0, 0)` into `qpos[-2:]`, then
    /// qvel `uniform(-0.005, 0.005)` with `qvel[-4:] = 0`.
    Pusher,
}

/// How a task's reward (and, besides the healthy rule, its termination) is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RewardRule {
    /// `forward_reward_weight * velocity + healthy_reward - ctrl_cost` (minus Ant's contact
    /// cost), the velocity of the [`Position`] over the step.
    Locomotion(Position),
    /// Reacher, before the step: `-|fingertip - target| - sum(a**2)`.
    Reach,
    /// Pusher, before the step:
    /// `-|object - goal| + 0.1 * -sum(a**2) + 0.5 * -|object - tips_arm|`.
    Push,
    /// InvertedPendulum: 1 per step; terminated when the obs is not finite or
    /// `|obs[1]| > 0.2`.
    Balance,
    /// InvertedDoublePendulum: `10 - (0.01 x**2 + (y - 2)**2) - (0.001 v1**2 + 0.005 v2**2)`
    /// with `x, _, y = site_xpos[0]`, `v1, v2 = qvel[1:3]`; terminated when `y <= 1`.
    DoubleBalance,
    /// HumanoidStandup: `qpos[2] / timestep - 0.1 sum(ctrl**2) - min(5e-7 sum(cfrc_ext**2), 10) + 1`.
    StandUp,
}

/// A value of a step's `info` dict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Term {
    /// The forward reward (`forward_reward_weight * x_velocity`).
    Forward,
    /// `-ctrl_cost` (Ant with contact forces: `-contact_cost`, as Gymnasium 0.29.1 has it).
    Ctrl,
    /// The healthy reward.
    Healthy,
    /// x of the task's position.
    X,
    /// y of the task's position.
    Y,
    /// `|(x, y)|`.
    Distance,
    /// x velocity.
    Vx,
    /// y velocity.
    Vy,
    /// Reacher's and Pusher's `reward_dist`.
    Dist,
    /// HumanoidStandup's `reward_linup`.
    Linup,
    /// HumanoidStandup's `reward_impact`.
    Impact,
}

/// HalfCheetah's info: `x_position, x_velocity, reward_run, reward_ctrl`.
const RUN_INFO: &[(&str, Term)] = &[
    ("x_position", Term::X),
    ("x_velocity", Term::Vx),
    ("reward_run", Term::Forward),
    ("reward_ctrl", Term::Ctrl),
];

/// Ant's info (Humanoid's has other names for the three rewards).
const ANT_INFO: &[(&str, Term)] = &[
    ("reward_forward", Term::Forward),
    ("reward_ctrl", Term::Ctrl),
    ("reward_survive", Term::Healthy),
    ("x_position", Term::X),
    ("y_position", Term::Y),
    ("distance_from_origin", Term::Distance),
    ("x_velocity", Term::Vx),
    ("y_velocity", Term::Vy),
    ("forward_reward", Term::Forward),
];

/// Humanoid's info.
const HUMANOID_INFO: &[(&str, Term)] = &[
    ("reward_linvel", Term::Forward),
    ("reward_quadctrl", Term::Ctrl),
    ("reward_alive", Term::Healthy),
    ("x_position", Term::X),
    ("y_position", Term::Y),
    ("distance_from_origin", Term::Distance),
    ("x_velocity", Term::Vx),
    ("y_velocity", Term::Vy),
    ("forward_reward", Term::Forward),
];

/// What one Gymnasium v4 MuJoCo task is, besides its kwargs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MujocoTask {
    /// `nq` of the Gymnasium model (`nu` is the registry's action_dim).
    pub nq: usize,
    /// `nv` of the Gymnasium model.
    pub nv: usize,
    /// `mj_step` calls per env step (`dt = timestep * frame_skip`).
    pub frame_skip: usize,
    /// The observation, in `_get_obs`'s order (Ant's optional contact forces follow).
    pub obs: &'static [ObsItem],
    /// The reward and its order of operations.
    pub reward: RewardRule,
    /// `is_healthy`, None for a task without one (it then never terminates through it).
    pub healthy: Option<HealthyRule>,
    /// `reset_model`.
    pub reset: ResetRule,
    /// The info terms, in Gymnasium's order.
    pub info: &'static [(&'static str, Term)],
}

/// HalfCheetah-v4.
pub const HALF_CHEETAH_TASK: MujocoTask = MujocoTask {
    nq: 9,
    nv: 9,
    frame_skip: 5,
    obs: &[ObsItem::Positions(1), ObsItem::Qvel(0, END)],
    reward: RewardRule::Locomotion(Position::RootX),
    healthy: None,
    reset: ResetRule::Noise(Noise::Normal),
    info: RUN_INFO,
};

/// Ant-v4 (the contact forces are a kwarg, see [`MujocoParams::contact`]).
pub const ANT_TASK: MujocoTask = MujocoTask {
    nq: 15,
    nv: 14,
    frame_skip: 5,
    obs: &[ObsItem::Positions(2), ObsItem::Qvel(0, END)],
    reward: RewardRule::Locomotion(Position::TorsoFrame),
    healthy: Some(HealthyRule {
        z_index: 2,
        z_inclusive: true,
        finite: true,
        angle_index: None,
        state_from: None,
    }),
    reset: ResetRule::Noise(Noise::Normal),
    info: ANT_INFO,
};

/// Humanoid-v4.
pub const HUMANOID_TASK: MujocoTask = MujocoTask {
    nq: 24,
    nv: 23,
    frame_skip: 5,
    obs: &[
        ObsItem::Positions(2),
        ObsItem::Qvel(0, END),
        ObsItem::Cinert,
        ObsItem::Cvel,
        ObsItem::QfrcActuator,
        ObsItem::CfrcExt,
    ],
    reward: RewardRule::Locomotion(Position::MassCenter),
    healthy: Some(HealthyRule {
        z_index: 2,
        z_inclusive: false,
        finite: false,
        angle_index: None,
        state_from: None,
    }),
    reset: ResetRule::Noise(Noise::Uniform),
    info: HUMANOID_INFO,
};

/// Hopper-v4.
pub const HOPPER_TASK: MujocoTask = MujocoTask {
    nq: 6,
    nv: 6,
    frame_skip: 4,
    obs: &[ObsItem::Positions(1), ObsItem::QvelClipped(10.0)],
    reward: RewardRule::Locomotion(Position::RootX),
    healthy: Some(HealthyRule {
        z_index: 1,
        z_inclusive: false,
        finite: false,
        angle_index: Some(2),
        state_from: Some(2),
    }),
    reset: ResetRule::Noise(Noise::Uniform),
    info: &[("x_position", Term::X), ("x_velocity", Term::Vx)],
};

/// Walker2d-v4.
pub const WALKER2D_TASK: MujocoTask = MujocoTask {
    nq: 9,
    nv: 9,
    frame_skip: 4,
    obs: &[ObsItem::Positions(1), ObsItem::QvelClipped(10.0)],
    reward: RewardRule::Locomotion(Position::RootX),
    healthy: Some(HealthyRule {
        z_index: 1,
        z_inclusive: false,
        finite: false,
        angle_index: Some(2),
        state_from: None,
    }),
    reset: ResetRule::Noise(Noise::Uniform),
    info: &[("x_position", Term::X), ("x_velocity", Term::Vx)],
};

/// Swimmer-v4.
pub const SWIMMER_TASK: MujocoTask = MujocoTask {
    nq: 5,
    nv: 5,
    frame_skip: 4,
    obs: &[ObsItem::Positions(2), ObsItem::Qvel(0, END)],
    reward: RewardRule::Locomotion(Position::RootXY),
    healthy: None,
    reset: ResetRule::Noise(Noise::Uniform),
    info: &[
        ("reward_fwd", Term::Forward),
        ("reward_ctrl", Term::Ctrl),
        ("x_position", Term::X),
        ("y_position", Term::Y),
        ("distance_from_origin", Term::Distance),
        ("x_velocity", Term::Vx),
        ("y_velocity", Term::Vy),
        ("forward_reward", Term::Forward),
    ],
};

/// Reacher-v4.
pub const REACHER_TASK: MujocoTask = MujocoTask {
    nq: 4,
    nv: 4,
    frame_skip: 2,
    obs: &[
        ObsItem::CosQpos(0, 2),
        ObsItem::SinQpos(0, 2),
        ObsItem::Qpos(2, END),
        ObsItem::Qvel(0, 2),
        ObsItem::BodyDiff("fingertip", "target"),
    ],
    reward: RewardRule::Reach,
    healthy: None,
    reset: ResetRule::Reacher,
    info: &[("reward_dist", Term::Dist), ("reward_ctrl", Term::Ctrl)],
};

/// Pusher-v4.
pub const PUSHER_TASK: MujocoTask = MujocoTask {
    nq: 11,
    nv: 11,
    frame_skip: 5,
    obs: &[
        ObsItem::Qpos(0, 7),
        ObsItem::Qvel(0, 7),
        ObsItem::Body("tips_arm"),
        ObsItem::Body("object"),
        ObsItem::Body("goal"),
    ],
    reward: RewardRule::Push,
    healthy: None,
    reset: ResetRule::Pusher,
    info: &[("reward_dist", Term::Dist), ("reward_ctrl", Term::Ctrl)],
};

/// InvertedPendulum-v4.
pub const INVERTED_PENDULUM_TASK: MujocoTask = MujocoTask {
    nq: 2,
    nv: 2,
    frame_skip: 2,
    obs: &[ObsItem::Qpos(0, END), ObsItem::Qvel(0, END)],
    reward: RewardRule::Balance,
    healthy: None,
    reset: ResetRule::Noise(Noise::Uniform),
    info: &[],
};

/// InvertedDoublePendulum-v4.
pub const INVERTED_DOUBLE_PENDULUM_TASK: MujocoTask = MujocoTask {
    nq: 3,
    nv: 3,
    frame_skip: 5,
    obs: &[
        ObsItem::Qpos(0, 1),
        ObsItem::SinQpos(1, END),
        ObsItem::CosQpos(1, END),
        ObsItem::QvelClipped(10.0),
        ObsItem::QfrcConstraintClipped(10.0),
    ],
    reward: RewardRule::DoubleBalance,
    healthy: None,
    reset: ResetRule::Noise(Noise::Normal),
    info: &[],
};

/// HumanoidStandup-v4.
pub const HUMANOID_STANDUP_TASK: MujocoTask = MujocoTask {
    nq: 24,
    nv: 23,
    frame_skip: 5,
    obs: &[
        ObsItem::Qpos(2, END),
        ObsItem::Qvel(0, END),
        ObsItem::Cinert,
        ObsItem::Cvel,
        ObsItem::QfrcActuator,
        ObsItem::CfrcExt,
    ],
    reward: RewardRule::StandUp,
    healthy: None,
    reset: ResetRule::Noise(Noise::Uniform),
    info: &[
        ("reward_linup", Term::Linup),
        ("reward_quadctrl", Term::Ctrl),
        ("reward_impact", Term::Impact),
    ],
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
    /// `healthy_angle_range` (used by a rule with an `angle_index`).
    pub healthy_angle_range: (f64, f64),
    /// `healthy_state_range` (used by a rule with a `state_from`).
    pub healthy_state_range: (f64, f64),
    /// Contact forces in the observation and the cost (Ant only).
    pub contact: Option<ContactCost>,
    /// Scale of the reset noise (the fixed scale of a task without the kwarg).
    pub reset_noise_scale: f64,
    /// Drop the leading positions from the observation.
    pub exclude_current_positions_from_observation: bool,
}

impl MujocoParams {
    /// The parameters of `task` with no kwargs of its own: no reward weights, no healthy
    /// rule, the task's fixed reset noise scale.
    fn fixed(task: &'static MujocoTask, reset_noise_scale: f64) -> MujocoParams {
        MujocoParams {
            task,
            forward_reward_weight: 1.0,
            ctrl_cost_weight: 0.0,
            healthy_reward: 0.0,
            terminate_when_unhealthy: false,
            healthy_z_range: (f64::NEG_INFINITY, f64::INFINITY),
            healthy_angle_range: (f64::NEG_INFINITY, f64::INFINITY),
            healthy_state_range: (f64::NEG_INFINITY, f64::INFINITY),
            contact: None,
            reset_noise_scale,
            exclude_current_positions_from_observation: false,
        }
    }
}

impl From<HalfCheetahKwargs> for MujocoParams {
    fn from(k: HalfCheetahKwargs) -> Self {
        MujocoParams {
            forward_reward_weight: k.forward_reward_weight,
            ctrl_cost_weight: k.ctrl_cost_weight,
            exclude_current_positions_from_observation: k
                .exclude_current_positions_from_observation,
            ..MujocoParams::fixed(&HALF_CHEETAH_TASK, k.reset_noise_scale)
        }
    }
}

impl From<AntKwargs> for MujocoParams {
    fn from(k: AntKwargs) -> Self {
        MujocoParams {
            ctrl_cost_weight: k.ctrl_cost_weight,
            healthy_reward: k.healthy_reward,
            terminate_when_unhealthy: k.terminate_when_unhealthy,
            healthy_z_range: k.healthy_z_range,
            contact: k.use_contact_forces.then_some(ContactCost {
                weight: k.contact_cost_weight,
                range: k.contact_force_range,
            }),
            exclude_current_positions_from_observation: k
                .exclude_current_positions_from_observation,
            ..MujocoParams::fixed(&ANT_TASK, k.reset_noise_scale)
        }
    }
}

impl From<HumanoidKwargs> for MujocoParams {
    fn from(k: HumanoidKwargs) -> Self {
        MujocoParams {
            forward_reward_weight: k.forward_reward_weight,
            ctrl_cost_weight: k.ctrl_cost_weight,
            healthy_reward: k.healthy_reward,
            terminate_when_unhealthy: k.terminate_when_unhealthy,
            healthy_z_range: k.healthy_z_range,
            exclude_current_positions_from_observation: k
                .exclude_current_positions_from_observation,
            ..MujocoParams::fixed(&HUMANOID_TASK, k.reset_noise_scale)
        }
    }
}

impl From<HopperKwargs> for MujocoParams {
    fn from(k: HopperKwargs) -> Self {
        MujocoParams {
            forward_reward_weight: k.forward_reward_weight,
            ctrl_cost_weight: k.ctrl_cost_weight,
            healthy_reward: k.healthy_reward,
            terminate_when_unhealthy: k.terminate_when_unhealthy,
            healthy_z_range: k.healthy_z_range,
            healthy_angle_range: k.healthy_angle_range,
            healthy_state_range: k.healthy_state_range,
            exclude_current_positions_from_observation: k
                .exclude_current_positions_from_observation,
            ..MujocoParams::fixed(&HOPPER_TASK, k.reset_noise_scale)
        }
    }
}

impl From<Walker2dKwargs> for MujocoParams {
    fn from(k: Walker2dKwargs) -> Self {
        MujocoParams {
            forward_reward_weight: k.forward_reward_weight,
            ctrl_cost_weight: k.ctrl_cost_weight,
            healthy_reward: k.healthy_reward,
            terminate_when_unhealthy: k.terminate_when_unhealthy,
            healthy_z_range: k.healthy_z_range,
            healthy_angle_range: k.healthy_angle_range,
            exclude_current_positions_from_observation: k
                .exclude_current_positions_from_observation,
            ..MujocoParams::fixed(&WALKER2D_TASK, k.reset_noise_scale)
        }
    }
}

impl From<SwimmerKwargs> for MujocoParams {
    fn from(k: SwimmerKwargs) -> Self {
        MujocoParams {
            forward_reward_weight: k.forward_reward_weight,
            ctrl_cost_weight: k.ctrl_cost_weight,
            exclude_current_positions_from_observation: k
                .exclude_current_positions_from_observation,
            ..MujocoParams::fixed(&SWIMMER_TASK, k.reset_noise_scale)
        }
    }
}

impl From<ReacherKwargs> for MujocoParams {
    fn from(_: ReacherKwargs) -> Self {
        // The noise scales are fixed inside ResetRule::Reacher.
        MujocoParams::fixed(&REACHER_TASK, 0.1)
    }
}

impl From<PusherKwargs> for MujocoParams {
    fn from(_: PusherKwargs) -> Self {
        MujocoParams::fixed(&PUSHER_TASK, 0.005)
    }
}

impl From<InvertedPendulumKwargs> for MujocoParams {
    fn from(_: InvertedPendulumKwargs) -> Self {
        MujocoParams::fixed(&INVERTED_PENDULUM_TASK, 0.01)
    }
}

impl From<InvertedDoublePendulumKwargs> for MujocoParams {
    fn from(_: InvertedDoublePendulumKwargs) -> Self {
        MujocoParams::fixed(&INVERTED_DOUBLE_PENDULUM_TASK, 0.1)
    }
}

impl From<HumanoidStandupKwargs> for MujocoParams {
    fn from(_: HumanoidStandupKwargs) -> Self {
        MujocoParams::fixed(&HUMANOID_STANDUP_TASK, 0.01)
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

/// One of the Gymnasium v4 MuJoCo tasks (the registry wraps it in its TimeLimit).
pub struct MujocoEnv {
    spec: EnvSpec,
    params: MujocoParams,
    data: Data,
    init_qpos: Vec<f64>,
    torso: usize,
    mass_total: f64,
    /// The body ids of each obs item (see [`ObsItem::bodies`]).
    obs_bodies: Vec<[usize; 2]>,
    /// Reacher's and Pusher's reward bodies: (fingertip, target) or (object, tips_arm, goal).
    reward_bodies: [usize; 3],
    obs: Vec<f64>,
    info: Vec<(&'static str, f64)>,
    started: bool,
}

/// The reward terms of one step, in the order Gymnasium computes them.
#[derive(Default)]
struct Terms {
    xy: [f64; 2],
    vx: f64,
    vy: f64,
    forward_reward: f64,
    reward_ctrl: f64,
    healthy_reward: f64,
    reward_dist: f64,
    reward_linup: f64,
    reward_impact: f64,
}

impl Terms {
    fn get(&self, t: Term) -> f64 {
        match t {
            Term::Forward => self.forward_reward,
            Term::Ctrl => self.reward_ctrl,
            Term::Healthy => self.healthy_reward,
            Term::X => self.xy[0],
            Term::Y => self.xy[1],
            Term::Distance => (self.xy[0] * self.xy[0] + self.xy[1] * self.xy[1]).sqrt(),
            Term::Vx => self.vx,
            Term::Vy => self.vy,
            Term::Dist => self.reward_dist,
            Term::Linup => self.reward_linup,
            Term::Impact => self.reward_impact,
        }
    }
}

/// `np.linalg.norm(a - b)` of two 3-vectors.
fn dist3(a: &[f64], b: &[f64]) -> f64 {
    let d = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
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
        let body = |name: &str| {
            model.body_id(name).ok_or_else(|| EnvError::BadState {
                id,
                message: format!("model has no body '{name}', not the Gymnasium {id} model"),
            })
        };
        let mut obs_bodies = Vec::with_capacity(task.obs.len());
        for item in task.obs {
            let [a, b] = item.bodies();
            obs_bodies.push([a.map_or(Ok(0), body)?, b.map_or(Ok(0), body)?]);
        }
        let reward_bodies = match task.reward {
            RewardRule::Reach => [body("fingertip")?, body("target")?, 0],
            RewardRule::Push => [body("object")?, body("tips_arm")?, body("goal")?],
            _ => [0; 3],
        };
        if task.reward == RewardRule::DoubleBalance && model.nsite() == 0 {
            return Err(EnvError::BadState {
                id,
                message: format!("model has no site, not the Gymnasium {id} model"),
            });
        }
        let exclude = params.exclude_current_positions_from_observation;
        let obs_dim = task
            .obs
            .iter()
            .map(|p| p.len(model, exclude))
            .sum::<usize>()
            + params
                .contact
                .map_or(0, |_| ObsItem::CfrcExt.len(model, exclude));
        let range = model.actuator_ctrlrange();
        // Gymnasium's Box is float32: the bounds are the float32 roundings of ctrlrange.
        let action_low = (0..nu).map(|i| range[2 * i] as f32 as f64).collect();
        let action_high = (0..nu).map(|i| range[2 * i + 1] as f32 as f64).collect();
        Ok(MujocoEnv {
            spec: EnvSpec {
                id,
                obs_dim,
                action_low,
                action_high,
                dt: model.timestep() * task.frame_skip as f64,
                time_limit: entry.time_limit,
            },
            init_qpos: model.qpos0().to_vec(),
            params,
            data,
            torso: model.body_id("torso").unwrap_or(1),
            mass_total: np_sum(model.body_mass()),
            obs_bodies,
            reward_bodies,
            obs: vec![0.0; obs_dim],
            info: Vec::with_capacity(task.info.len()),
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

    /// The frame origin (`xpos`, what `get_body_com` returns) of body `b`.
    fn xpos(&self, b: usize) -> &[f64] {
        &self.data.xpos()[3 * b..3 * b + 3]
    }

    /// The task's position (x, y) as `mj_step` left the derived quantities.
    fn position_xy(&self, position: Position) -> [f64; 2] {
        match position {
            Position::RootX => [self.data.qpos()[0], 0.0],
            Position::RootXY => [self.data.qpos()[0], self.data.qpos()[1]],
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
        let p = &self.params;
        let (z, (lo, hi)) = (qpos[rule.z_index], p.healthy_z_range);
        let z_ok = match rule.z_inclusive {
            true => lo <= z && z <= hi,
            false => lo < z && z < hi,
        };
        let finite_ok = !rule.finite || qpos.iter().chain(qvel).all(|v| v.is_finite());
        let angle_ok = rule.angle_index.is_none_or(|i| {
            let (lo, hi) = p.healthy_angle_range;
            lo < qpos[i] && qpos[i] < hi
        });
        let state_ok = rule.state_from.is_none_or(|k| {
            let (lo, hi) = p.healthy_state_range;
            qpos.iter().chain(qvel).skip(k).all(|&v| lo < v && v < hi)
        });
        finite_ok && z_ok && angle_ok && state_ok
    }

    fn write_obs(&mut self) {
        fn put(obs: &mut [f64], o: &mut usize, src: &[f64]) {
            obs[*o..*o + src.len()].copy_from_slice(src);
            *o += src.len();
        }
        fn put_map(obs: &mut [f64], o: &mut usize, src: &[f64], f: impl Fn(f64) -> f64) {
            for (d, &s) in obs[*o..*o + src.len()].iter_mut().zip(src) {
                *d = f(s);
            }
            *o += src.len();
        }
        let (p, d, obs, o) = (&self.params, &self.data, &mut self.obs[..], &mut 0usize);
        let (qpos, qvel) = (d.qpos(), d.qvel());
        for (item, bodies) in p.task.obs.iter().zip(&self.obs_bodies) {
            match *item {
                ObsItem::Positions(k) => {
                    let skip = k * usize::from(p.exclude_current_positions_from_observation);
                    put(obs, o, &qpos[skip..]);
                }
                ObsItem::Qpos(a, b) => put(obs, o, &qpos[span(a, b, qpos.len())]),
                ObsItem::CosQpos(a, b) => put_map(obs, o, &qpos[span(a, b, qpos.len())], f64::cos),
                ObsItem::SinQpos(a, b) => put_map(obs, o, &qpos[span(a, b, qpos.len())], f64::sin),
                ObsItem::Qvel(a, b) => put(obs, o, &qvel[span(a, b, qvel.len())]),
                ObsItem::QvelClipped(c) => put_map(obs, o, qvel, |v| v.clamp(-c, c)),
                ObsItem::QfrcConstraintClipped(c) => {
                    put_map(obs, o, d.qfrc_constraint(), |v| v.clamp(-c, c))
                }
                ObsItem::Cinert => put(obs, o, d.cinert()),
                ObsItem::Cvel => put(obs, o, d.cvel()),
                ObsItem::QfrcActuator => put(obs, o, d.qfrc_actuator()),
                ObsItem::CfrcExt => put(obs, o, d.cfrc_ext()),
                ObsItem::Body(_) => {
                    let b = bodies[0];
                    put(obs, o, &d.xpos()[3 * b..3 * b + 3]);
                }
                ObsItem::BodyDiff(..) => {
                    let x = d.xpos();
                    let (a, b) = (3 * bodies[0], 3 * bodies[1]);
                    for i in 0..3 {
                        obs[*o + i] = x[a + i] - x[b + i];
                    }
                    *o += 3;
                }
            }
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

    /// `ctrl = a; mj_step x frame_skip; mj_rnePostConstraint` (a failure ends the episode).
    fn simulate(&mut self, action: &[f64]) -> Result<(), EnvError> {
        // MuJoCo clamps to ctrlrange internally; data.ctrl keeps the raw action.
        self.data.ctrl_mut().copy_from_slice(action);
        let stepped = self
            .data
            .step(self.params.task.frame_skip)
            .and_then(|_| self.data.rne_post_constraint());
        stepped.map_err(|e| {
            self.started = false;
            self.phys(e)
        })
    }

    /// Reward and termination of a locomotion step from `before`, with Gymnasium's terms
    /// and operation order (`(forward + healthy) - (ctrl + contact)`).
    fn locomotion_reward(
        &self,
        position: Position,
        before: [f64; 2],
        action: &[f64],
    ) -> (f64, bool, Terms) {
        let (p, dt) = (&self.params, self.spec.dt);
        let xy = self.position_xy(position);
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
            ..Terms::default()
        };
        (rewards - costs, terminated, terms)
    }

    /// Reacher's and Pusher's reward, computed before the step from the bodies as the
    /// last step (or reset) left them.
    fn reach_reward(&self, rule: RewardRule, action: &[f64]) -> (f64, Terms) {
        let [a, b, c] = self.reward_bodies;
        let reward_ctrl = -sum_sq(action);
        match rule {
            RewardRule::Reach => {
                let reward_dist = -dist3(self.xpos(a), self.xpos(b));
                let terms = Terms {
                    reward_dist,
                    reward_ctrl,
                    ..Terms::default()
                };
                (reward_dist + reward_ctrl, terms)
            }
            _ => {
                // Pusher: a = object, b = tips_arm, c = goal.
                let reward_near = -dist3(self.xpos(a), self.xpos(b));
                let reward_dist = -dist3(self.xpos(a), self.xpos(c));
                let terms = Terms {
                    reward_dist,
                    reward_ctrl,
                    ..Terms::default()
                };
                (reward_dist + 0.1 * reward_ctrl + 0.5 * reward_near, terms)
            }
        }
    }

    /// The reward and termination of a step of the other tasks, after it.
    fn after_step_reward(&self, rule: RewardRule, action: &[f64]) -> (f64, bool, Terms) {
        let d = &self.data;
        match rule {
            RewardRule::Balance => {
                let ob = &self.obs;
                let terminated = !ob.iter().all(|v| v.is_finite()) || ob[1].abs() > 0.2;
                (1.0, terminated, Terms::default())
            }
            RewardRule::DoubleBalance => {
                let (x, y) = (d.site_xpos()[0], d.site_xpos()[2]);
                let dist_penalty = 0.01 * x.powi(2) + (y - 2.0).powi(2);
                let (v1, v2) = (d.qvel()[1], d.qvel()[2]);
                let vel_penalty = 0.001 * v1.powi(2) + 0.005 * v2.powi(2);
                let r = 10.0 - dist_penalty - vel_penalty;
                (r, y <= 1.0, Terms::default())
            }
            _ => {
                // StandUp.
                let uph_cost = (d.qpos()[2] - 0.0) / d.model().timestep();
                let quad_ctrl_cost = 0.1 * sum_sq(action);
                let impact = 5e-7 * sum_sq(d.cfrc_ext());
                // Python's min(impact, 10): impact unless 10 is smaller (NaN stays NaN).
                let impact = if 10.0 < impact { 10.0 } else { impact };
                let reward = uph_cost - quad_ctrl_cost - impact + 1.0;
                let terms = Terms {
                    reward_linup: uph_cost,
                    reward_ctrl: -quad_ctrl_cost,
                    reward_impact: -impact,
                    ..Terms::default()
                };
                (reward, false, terms)
            }
        }
    }

    fn write_info(&mut self, t: &Terms) {
        self.info.clear();
        let layout = self.params.task.info;
        self.info
            .extend(layout.iter().map(|&(name, term)| (name, t.get(term))));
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

/// `low + (high - low) * u`, numpy's `Generator.uniform`.
fn uniform(rng: &mut ChaCha8Rng, low: f64, high: f64) -> f64 {
    low + (high - low) * rng.gen::<f64>()
}

impl Unwrapped for MujocoEnv {
    fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    fn reset(&mut self, rng: &mut ChaCha8Rng) -> Result<(), EnvError> {
        let nv = self.data.model().nv();
        let mut qpos = self.init_qpos.clone();
        let mut qvel = vec![0.0; nv];
        let nq = qpos.len();
        let scale = self.params.reset_noise_scale;
        // Draw order as in Gymnasium: all of qpos, then all of qvel.
        match self.params.task.reset {
            ResetRule::Noise(noise) => {
                for q in &mut qpos {
                    *q += -scale + (2.0 * scale) * rng.gen::<f64>();
                }
                for v in &mut qvel {
                    *v += match noise {
                        Noise::Uniform => -scale + (2.0 * scale) * rng.gen::<f64>(),
                        Noise::Normal => scale * rng.sample::<f64, _>(StandardNormal),
                    };
                }
            }
            ResetRule::Reacher => {
                for q in &mut qpos {
                    *q += uniform(rng, -0.1, 0.1);
                }
                let goal = loop {
                    let g = [uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2)];
                    if (g[0] * g[0] + g[1] * g[1]).sqrt() < 0.2 {
                        break g;
                    }
                };
                qpos[nq - 2..].copy_from_slice(&goal);
                for v in &mut qvel {
                    *v += uniform(rng, -0.005, 0.005);
                }
                qvel[nv - 2..].fill(0.0);
            }
            ResetRule::Pusher => {
                let cylinder = loop {
                    let c = [uniform(rng, -0.3, 0.0), uniform(rng, -0.2, 0.2)];
                    if (c[0] * c[0] + c[1] * c[1]).sqrt() > 0.17 {
                        break c;
                    }
                };
                qpos[nq - 4..nq - 2].copy_from_slice(&cylinder);
                qpos[nq - 2..].fill(0.0);
                for v in &mut qvel {
                    *v += uniform(rng, -0.005, 0.005);
                }
                qvel[nv - 4..].fill(0.0);
            }
        }
        self.set_state(&EnvState::MujocoSetState { qpos, qvel }, ReplayMode::Noise)
    }

    fn step(&mut self, action: &[f64]) -> Result<(f64, bool), EnvError> {
        if !self.started {
            return Err(EnvError::NotReset { id: self.spec.id });
        }
        check_action(&self.spec, action)?;
        let (reward, terminated, terms) = match self.params.task.reward {
            RewardRule::Locomotion(position) => {
                let before = self.position_xy(position);
                self.simulate(action)?;
                self.write_obs();
                self.locomotion_reward(position, before, action)
            }
            rule @ (RewardRule::Reach | RewardRule::Push) => {
                let (reward, terms) = self.reach_reward(rule, action);
                self.simulate(action)?;
                self.write_obs();
                (reward, false, terms)
            }
            rule => {
                self.simulate(action)?;
                self.write_obs();
                self.after_step_reward(rule, action)
            }
        };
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
