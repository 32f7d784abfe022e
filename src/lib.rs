//! abq-bench: a benchmark harness for reinforcement learning in large action spaces.
//!
//! The modules and the arrows allowed between them; `tests/architecture.rs` reads this
//! list and fails on any `crate::` path outside tests that runs against it:
//! - leaves, using nothing of the crate: `rng`, `planted` (bugs planted on purpose to
//!   measure the regression gate), `space` (observation and action spaces, the
//!   discretiser), `mujoco` (the physics engine's bindings), `input` (reading a user's
//!   file within bounds of type and size), `fsafe` (writing files without following a
//!   symlink, the one way every writer writes);
//! - `nn` (layers, Adam, GEMM) uses `planted`, `fsafe`;
//! - `env` (Gymnasium's environments) uses `mujoco`, `space`, `input`;
//! - `agent` (the agents) uses `nn`, `space`, `planted`;
//! - `results` (the result files, the interface between commands) uses `agent`, `fsafe`;
//! - `sweep` (experiment files, jobs, selection) uses `agent`, `env`, `results`, `input`,
//!   `rng`;
//! - `run` (running jobs) uses `sweep`, `env`, `agent`, `nn`, `results`, `mujoco`,
//!   `rng`, `planted`, `fsafe`;
//! - `cluster` (Slurm) uses `sweep`, `run`, `agent`, `env`, `results`;
//! - `report` (tables, plots, the regression check, the seed planner) uses `results`,
//!   `agent`, `env` (the registry's action dimensions of an env id, for the gap by action
//!   dimensions; no physics), `input`, `fsafe`;
//! - `play` (watching a finished job) uses `run`, `sweep`, `env`, `agent`, `mujoco`,
//!   `results`, `input`, `rng`, `fsafe`;
//! - `bench` (benchmarks, machine facts) uses `run`, `sweep`, `env`, `agent`, `nn`,
//!   `results`, `mujoco`, `rng`.

// `unsafe` lives only where the crate meets C or the CPU: MuJoCo's bindings, the GEMM
// and denormal kernels, the benchmark's peak-FLOP kernels and clock, and the replay
// buffer's prefetch hint; each of those says `allow` and comments every block with
// `SAFETY:` (tests/architecture.rs checks both).
#![deny(unsafe_code)]

pub mod agent;
pub mod bench;
pub mod cluster;
pub mod env;
pub mod fsafe;
pub mod input;
#[allow(unsafe_code)]
pub mod mujoco;
pub mod nn;
pub mod planted;
pub mod play;
pub mod report;
pub mod results;
pub mod rng;
pub mod run;
pub mod space;
pub mod sweep;
