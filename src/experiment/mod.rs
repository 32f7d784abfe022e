//! Experiments: the episode loop (and, later, the sweep schema, runner and result store).

pub mod rollout;
