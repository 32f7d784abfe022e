//! Experiments: YAML sweeps, their expansion into jobs, the run loop and the result store.

pub mod agent_bench;
pub mod checkpoint;
pub mod checkpoint_bench;
pub mod config;
pub mod lock;
pub mod machine;
pub mod progress;
pub mod rollout;
pub mod runner;
pub mod slurm;
pub mod status;
pub mod sweep_bench;
pub mod tensorboard;
