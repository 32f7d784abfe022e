//! abq-bench: a benchmark harness for reinforcement learning in large action spaces.
//!
//! Data flows one way: `experiment` drives `env` and `agent`; `agent` uses `nn`;
//! `env` uses `mujoco`; `report` reads only the result files.

pub mod agent;
pub mod env;
pub mod experiment;
pub mod mujoco;
pub mod nn;
pub mod planted;
pub mod report;
pub mod results;
pub mod rng;
