//! abq-bench: a benchmark harness for reinforcement learning in large action spaces.
//!
//! Data flows one way: `experiment` drives `env` and `agent`; `agent` uses `nn`;
//! `env` uses `mujoco`; `report` reads only the result files; `play` loads a finished
//! job's agent and drives it like `experiment`'s test phase, drawing with `mujoco`'s
//! renderer or a 2D canvas.

pub mod agent;
pub mod env;
pub mod experiment;
pub mod mujoco;
pub mod nn;
pub mod planted;
pub mod play;
pub mod report;
pub mod results;
pub mod rng;
