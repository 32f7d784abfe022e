//! abq-bench: a benchmark harness for reinforcement learning in large action spaces.
//!
//! Data flows one way: `experiment` drives `env` and `agent`; `agent` uses `nn`;
//! `env` uses `mujoco`; `report` reads only the result files.

pub mod env;
pub mod mujoco;
pub mod report;
pub mod results;
