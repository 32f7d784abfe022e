//! An agent's identity, typed: [`AgentKind`] is the one place where a kind's name (YAML
//! `kind:`, CLI `--agent`, the tag of saved weights and states) and its default config
//! are tied to it. [`super::make_agent`] builds the agent of each kind.

use super::branching::net::Aggregation;
use super::config::{
    AgentConfig, BranchingConfig, DdpgConfig, DecqnConfig, Td3Config, ABQ_TARGET_MODE,
};
use super::sac::SacConfig;
use std::fmt;

/// Which algorithm an agent runs.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum AgentKind {
    /// Advantage Branching Dueling Q-network (the paper).
    Abq,
    /// Branching Dueling Q-network (Tavakoli et al. 2018).
    Bdq,
    /// DDPG as in the TD3 authors' "OurDDPG".
    Ddpg,
    /// TD3 (Fujimoto et al. 2018).
    Td3,
    /// DecQN (Seyde et al. 2023), decoupled Q-learning.
    Decqn,
    /// Soft Actor-Critic (Haarnoja et al. 2018) with the learned temperature.
    Sac,
}

impl AgentKind {
    /// Every kind, in the order benchmarks and tables list them (the paper's four first,
    /// in its column order).
    pub const ALL: [AgentKind; 6] = [
        AgentKind::Abq,
        AgentKind::Bdq,
        AgentKind::Ddpg,
        AgentKind::Td3,
        AgentKind::Decqn,
        AgentKind::Sac,
    ];

    /// `abq`, `bdq`, `ddpg` or `td3`: the YAML `kind`, the CLI value and the file tag.
    pub fn name(self) -> &'static str {
        match self {
            AgentKind::Abq => "abq",
            AgentKind::Bdq => "bdq",
            AgentKind::Ddpg => "ddpg",
            AgentKind::Td3 => "td3",
            AgentKind::Decqn => "decqn",
            AgentKind::Sac => "sac",
        }
    }

    /// `ABQ`, `BDQ`, `DDPG`, `TD3`, `DecQN`: as papers print it (report columns).
    pub fn label(self) -> &'static str {
        match self {
            AgentKind::Abq => "ABQ",
            AgentKind::Bdq => "BDQ",
            AgentKind::Ddpg => "DDPG",
            AgentKind::Td3 => "TD3",
            AgentKind::Decqn => "DecQN",
            AgentKind::Sac => "SAC",
        }
    }

    /// What the algorithm is, in a line (the CLI lists it beside the name).
    pub fn description(self) -> &'static str {
        match self {
            AgentKind::Abq => "Advantage Branching Dueling Q-network (the paper)",
            AgentKind::Bdq => "Branching Dueling Q-network (Tavakoli et al. 2018)",
            AgentKind::Ddpg => "DDPG as in the TD3 authors' \"OurDDPG\"",
            AgentKind::Td3 => "TD3 (Fujimoto et al. 2018)",
            AgentKind::Decqn => "DecQN (Seyde et al. 2023), decoupled Q-learning",
            AgentKind::Sac => "Soft Actor-Critic (Haarnoja et al. 2018), learned temperature",
        }
    }

    /// The kind named exactly `s` (as files and the CLI spell it).
    pub fn named(s: &str) -> Option<AgentKind> {
        AgentKind::ALL.into_iter().find(|k| k.name() == s)
    }

    /// The kind named `s` (`abq`, ..., any case).
    pub fn parse(s: &str) -> Option<AgentKind> {
        AgentKind::ALL
            .into_iter()
            .find(|k| k.name().eq_ignore_ascii_case(s))
    }

    /// The documented defaults of this kind (what a YAML entry with only `kind:` gives).
    pub fn default_config(self) -> AgentConfig {
        match self {
            AgentKind::Abq => AgentConfig::Abq(BranchingConfig {
                target_mode: ABQ_TARGET_MODE,
                ..BranchingConfig::default()
            }),
            AgentKind::Bdq => AgentConfig::Bdq(BranchingConfig::default()),
            AgentKind::Ddpg => AgentConfig::Ddpg(DdpgConfig::default()),
            AgentKind::Td3 => AgentConfig::Td3(Td3Config::default()),
            AgentKind::Decqn => AgentConfig::Decqn(DecqnConfig::default()),
            AgentKind::Sac => AgentConfig::Sac(SacConfig::default()),
        }
    }

    /// Critic-only (one Q-network and its target) or actor-critic: what TensorBoard's tag
    /// names follow.
    pub fn family(self) -> Family {
        match self {
            AgentKind::Abq | AgentKind::Bdq | AgentKind::Decqn => Family::CriticOnly,
            AgentKind::Ddpg | AgentKind::Td3 | AgentKind::Sac => Family::ActorCritic,
        }
    }

    /// The config key of the largest network's widths: what a job too big for the
    /// machine's memory is told to shrink when the networks, not the buffer, dominate.
    pub fn width_key(self) -> &'static str {
        match self {
            AgentKind::Abq | AgentKind::Bdq => "trunk",
            AgentKind::Ddpg | AgentKind::Td3 | AgentKind::Sac => "critic_hidden",
            AgentKind::Decqn => "hidden",
        }
    }

    /// The kind's colour in plots (RGB; matplotlib's tab10, in the paper's column order).
    pub fn colour(self) -> [u8; 3] {
        match self {
            AgentKind::Abq => [214, 39, 40],
            AgentKind::Bdq => [31, 119, 180],
            AgentKind::Ddpg => [44, 160, 44],
            AgentKind::Td3 => [255, 127, 14],
            AgentKind::Decqn => [148, 103, 189],
            AgentKind::Sac => [140, 86, 75],
        }
    }
}

/// The two families of agents.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// ABQ, BDQ, DecQN: one Q-network and its target.
    CriticOnly,
    /// DDPG, TD3, SAC: an actor and its critics.
    ActorCritic,
}

impl fmt::Display for AgentKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl Aggregation {
    /// The kind whose network aggregates this way (ABQ and BDQ differ only here).
    pub fn kind(self) -> AgentKind {
        match self {
            Aggregation::Abq => AgentKind::Abq,
            Aggregation::Bdq => AgentKind::Bdq,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_lists_every_kind_in_declaration_order() {
        // ALL is written by hand: a new variant missing from it fails here. serde's
        // derive knows every variant, in declaration order, and names them all when it
        // refuses an unknown one.
        let refused = serde_json::from_str::<AgentKind>("\"none\"")
            .expect_err("not a kind")
            .to_string();
        let names: Vec<String> = AgentKind::ALL
            .iter()
            .map(|k| format!("`{}`", k.name()))
            .collect();
        assert!(
            refused.contains(&format!("expected one of {}", names.join(", "))),
            "{refused}"
        );
        for (i, k) in AgentKind::ALL.into_iter().enumerate() {
            assert_eq!(k as usize, i, "{k}: ALL is in declaration order");
        }
    }

    #[test]
    fn a_kind_has_one_name_in_yaml_on_the_command_line_and_in_files() {
        for kind in AgentKind::ALL {
            let cfg = kind.default_config();
            assert_eq!(cfg.kind(), kind);
            let yaml = serde_yaml::to_value(&cfg).expect("serialises");
            assert_eq!(yaml["kind"].as_str(), Some(kind.name()), "{kind:?}");
            assert_eq!(AgentKind::parse(kind.name()), Some(kind));
            assert_eq!(AgentKind::named(kind.name()), Some(kind));
            assert_eq!(AgentKind::named(kind.label()), None, "named is exact");
            let json = serde_json::to_string(&kind).expect("serialises");
            assert_eq!(json, format!("\"{}\"", kind.name()));
            let only_kind: AgentConfig =
                serde_yaml::from_str(&format!("kind: {kind}\n")).expect("parses");
            assert_eq!(
                only_kind, cfg,
                "{kind}: YAML defaults differ from default_config"
            );
        }
        assert_eq!(Aggregation::Abq.kind(), AgentKind::Abq);
        assert_eq!(Aggregation::Bdq.kind(), AgentKind::Bdq);
    }
}
