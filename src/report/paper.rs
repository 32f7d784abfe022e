//! The paper's published Table 2, printed beside ours with `--paper`. These are the
//! numbers as published (mean return of 100 greedy test episodes), not results of ours.

use crate::agent::AgentKind;
use serde::{Deserialize, Serialize};

/// Where the numbers come from.
pub const PAPER_CITATION: &str =
    "Lin, Huang, Chen, \"An Advantage-based Optimization Method for Reinforcement Learning \
     in Large Action Space\", Table 2 (published numbers)";

/// (env base name, ABQ, BDQ, DDPG, TD3), from the paper's Table 2.
const TABLE2: [(&str, [f64; 4]); 3] = [
    ("HalfCheetah", [7476.495, 7225.685, 5479.486, 2327.695]),
    ("Ant", [2616.607, 964.881, 169.724, 4702.530]),
    ("Humanoid", [415.080, 225.523, 66.003, 61.178]),
];

/// One pair of an order: (ahead, behind).
pub type Ordered = (AgentKind, AgentKind);

/// Orders the paper states in words, on envs its Table 2 leaves out: (env base name, the
/// words, pairs (ahead, behind)). Its Sec. 4 on Fig. 4: "DDPG performs the worst, but TD3
/// performs the best" on BipedalWalker (its ABQ-over-BDQ words there are about speed:
/// the learning-speed tables read them).
const STATED_ORDERS: [(&str, &str, &[Ordered]); 1] = [(
    "BipedalWalker",
    "Sec. 4 on Fig. 4: \"DDPG performs the worst, but TD3 performs the best\"",
    &[
        (AgentKind::Td3, AgentKind::Abq),
        (AgentKind::Td3, AgentKind::Bdq),
        (AgentKind::Td3, AgentKind::Ddpg),
        (AgentKind::Abq, AgentKind::Ddpg),
        (AgentKind::Bdq, AgentKind::Ddpg),
    ],
)];

/// The order the paper states in words for a Gymnasium env id (matched as
/// [`paper_row`]), with the words: pairs (ahead, behind).
pub fn stated_order(env_id: &str) -> Option<(&'static str, &'static [Ordered])> {
    let base = paper_name(env_id);
    STATED_ORDERS
        .iter()
        .find(|(name, _, _)| *name == base)
        .map(|(_, words, pairs)| (*words, *pairs))
}

/// The algorithms of the paper's Table 2, in its column order.
pub const PAPER_KINDS: [AgentKind; 4] = [
    AgentKind::Abq,
    AgentKind::Bdq,
    AgentKind::Ddpg,
    AgentKind::Td3,
];

/// Env ids in the order of the paper's Figs. 3-7 (the rows of its tables); the env
/// registry's test checks that each is an env it can make.
pub const FIGURE_ORDER: [&str; 5] = [
    "Pendulum-v1",
    "BipedalWalker-v3",
    "HalfCheetah-v4",
    "Ant-v4",
    "Humanoid-v4",
];

/// The paper's published test returns for one environment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperRow {
    /// The paper's environment name (no version: the paper gives none).
    pub env: String,
    /// (algorithm, published mean test return), in the paper's column order.
    pub values: Vec<(String, f64)>,
}

impl PaperRow {
    /// The published value of `algo`, if the paper has one.
    pub fn value(&self, algo: &str) -> Option<f64> {
        self.values
            .iter()
            .find(|(a, _)| a.eq_ignore_ascii_case(algo))
            .map(|(_, v)| *v)
    }
}

/// The paper's name of a Gymnasium env id: the name before `-v<version>`.
fn paper_name(env_id: &str) -> &str {
    env_id.split("-v").next().unwrap_or(env_id)
}

/// The paper's row for a Gymnasium env id, matched on the name before `-v<version>`.
pub fn paper_row(env_id: &str) -> Option<PaperRow> {
    let base = paper_name(env_id);
    TABLE2
        .iter()
        .find(|(name, _)| *name == base)
        .map(|(name, v)| PaperRow {
            env: name.to_string(),
            values: PAPER_KINDS
                .iter()
                .zip(v)
                .map(|(k, x)| (k.name().to_string(), *x))
                .collect(),
        })
}
