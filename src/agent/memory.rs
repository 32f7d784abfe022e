//! Memory a job needs, from its config alone: the replay buffer at capacity, the
//! networks with their copies, and batch activations. `validate`/`run` refuse a sweep that
//! cannot fit before anything starts, and `slurm` asks for this much per task.

use super::config::{ActorCriticConfig, ActorCriticKind};
use super::replay::{ActionStorage, ReplayBuffer};
use super::AgentConfig;

/// What a job needs besides its replay buffer and networks: the binary, MuJoCo, the
/// OpenBLAS buffers, allocator slack.
const BASE_BYTES: u64 = 256 << 20;

/// Head-room over the estimate, in percent (allocator fragmentation, page cache of the
/// checkpoint files charged to the job).
const MARGIN_PERCENT: u64 = 10;

/// Copies of the parameters an agent keeps: online, target, gradient, Adam's two moments.
const PARAM_COPIES: u64 = 5;

/// Memory one job needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MemoryEstimate {
    /// The replay buffer at full capacity (with what the agent keeps per slot, e.g.
    /// DecQN's priorities).
    pub buffer_bytes: u64,
    /// Networks with their targets, gradients, Adam moments and batch activations.
    pub nets_bytes: u64,
    /// What to reserve (Slurm's `--mem`): buffer + nets + base, plus the margin, in MiB (rounded up).
    pub request_mib: u64,
}

/// Parameters of a dense layer.
fn dense(inp: usize, out: usize) -> u64 {
    (inp as u64)
        .saturating_mul(out as u64)
        .saturating_add(out as u64)
}

/// Parameters of an MLP `inp -> hidden... -> out`.
fn mlp(inp: usize, hidden: &[usize], out: usize) -> u64 {
    let mut widths = vec![inp];
    widths.extend_from_slice(hidden);
    widths.push(out);
    widths.windows(2).map(|w| dense(w[0], w[1])).sum()
}

/// What sizes a job's memory: replay capacity, action storage, parameters, batch, summed
/// layer widths, and bytes the agent keeps per replay slot besides the buffer.
type Sizes = (usize, ActionStorage, u64, usize, usize, u64);

/// [`Sizes`] of DDPG (one critic) or TD3 (two).
fn actor_critic<X: ActorCriticKind>(
    obs_dim: usize,
    action_dim: usize,
    c: &ActorCriticConfig<X>,
) -> Sizes {
    let critics = if X::TWIN { 2 } else { 1 };
    let (actor, critic) = (&c.actor_hidden, &c.critic_hidden);
    let params = mlp(obs_dim, actor, action_dim) + critics * mlp(obs_dim + action_dim, critic, 1);
    let widths = actor.iter().sum::<usize>() + critics as usize * critic.iter().sum::<usize>();
    (
        c.buffer_size,
        ActionStorage::Continuous,
        params,
        c.batch_size,
        widths,
        0,
    )
}

/// Memory of one job of `cfg` on an env with `obs_dim` observations and `action_dim`
/// action dimensions.
pub fn job_memory(cfg: &AgentConfig, obs_dim: usize, action_dim: usize) -> MemoryEstimate {
    let (capacity, storage, params, batch, widths, side): Sizes = match cfg {
        AgentConfig::Abq(c) | AgentConfig::Bdq(c) => {
            let (trunk, features) = match c.trunk.split_last() {
                Some((&last, hidden)) => (mlp(obs_dim, hidden, last), last),
                None => (0, obs_dim),
            };
            let params = trunk
                + mlp(features, &[c.value_hidden], 1)
                + (action_dim as u64).saturating_mul(mlp(features, &[c.branch_hidden], c.bins));
            let widths = c.trunk.iter().sum::<usize>()
                + c.value_hidden
                + action_dim * (c.branch_hidden + c.bins);
            (
                c.buffer_size,
                ActionStorage::Bins,
                params,
                c.batch_size,
                widths,
                0,
            )
        }
        AgentConfig::Ddpg(c) => actor_critic(obs_dim, action_dim, c),
        AgentConfig::Td3(c) => actor_critic(obs_dim, action_dim, c),
        AgentConfig::Sac(c) => {
            let (params, widths) = c.sizes(obs_dim, action_dim);
            (
                c.buffer_size,
                ActionStorage::Continuous,
                params,
                c.batch_size,
                widths,
                0,
            )
        }
        AgentConfig::Decqn(c) => {
            let (params, widths) = c.sizes(obs_dim, action_dim);
            let storage = ActionStorage::Bins;
            (
                c.buffer_size,
                storage,
                params,
                c.batch_size,
                widths,
                c.side_bytes(),
            )
        }
    };
    let buffer_bytes = (capacity as u64)
        .saturating_mul(ReplayBuffer::bytes_per_transition(obs_dim, action_dim, storage) as u64)
        .saturating_add(side);
    // Activations and their gradients for a minibatch, online and target nets.
    let activations = 16u64
        .saturating_mul(batch as u64)
        .saturating_mul((obs_dim + widths) as u64);
    let nets_bytes = (PARAM_COPIES * 4)
        .saturating_mul(params)
        .saturating_add(activations);
    let total = buffer_bytes
        .saturating_add(nets_bytes)
        .saturating_add(BASE_BYTES)
        / 100
        * (100 + MARGIN_PERCENT);
    MemoryEstimate {
        buffer_bytes,
        nets_bytes,
        request_mib: total.div_ceil(1 << 20),
    }
}

impl MemoryEstimate {
    /// Buffer, networks and base, without the margin.
    pub fn bytes(&self) -> u64 {
        self.buffer_bytes
            .saturating_add(self.nets_bytes)
            .saturating_add(BASE_BYTES)
    }
}

/// This machine's memory (MemTotal of /proc/meminfo), None where it cannot be read.
pub fn machine_memory() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

/// `3.1 GB`, `820 MB`.
pub fn human_bytes(b: u64) -> String {
    match b {
        b if b >= 1 << 40 => format!("{:.1} TB", b as f64 / 1e12),
        b if b >= 1 << 30 => format!("{:.2} GB", b as f64 / 1e9),
        b => format!("{:.1} MB", b as f64 / 1e6),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::agent::AgentKind;

    #[test]
    fn humanoid_buffer_is_about_3_1_gb() {
        // Humanoid-v4: 376 observations, 17 action dimensions.
        let td3 = AgentKind::Td3.default_config();
        let m = job_memory(&td3, 376, 17);
        assert_eq!(m.buffer_bytes, 1_000_000 * 3081);
        assert!(m.nets_bytes < 50 << 20, "{m:?}");
        let gib = m.request_mib as f64 / 1024.0;
        assert!((3.0..4.0).contains(&gib), "{m:?}");
        let abq = job_memory(&AgentKind::Abq.default_config(), 376, 17);
        assert_eq!(abq.buffer_bytes, 1_000_000 * 3030);
        // Pendulum: 3 observations, 1 action: the buffer is small, the base dominates.
        let p = job_memory(&td3, 3, 1);
        assert!(p.request_mib < 400, "{p:?}");
    }

    #[test]
    fn absurd_sizes_saturate_instead_of_overflowing() {
        let mut c = AgentKind::Abq.default_config();
        if let AgentConfig::Abq(b) = &mut c {
            b.buffer_size = usize::MAX;
            b.trunk = vec![usize::MAX / 2];
        }
        let m = job_memory(&c, 376, 17);
        assert!(m.bytes() > 1 << 50, "{m:?}");
    }
}
