//! Running jobs: the plan, the job state machine (train, test, stop), rollouts,
//! checkpoints, locks, progress, status and the TensorBoard writer.

pub mod checkpoint;
#[cfg(test)]
pub(crate) mod fakes;
pub mod job;
pub mod lock;
pub mod options;
pub mod plan;
pub mod pool;
pub mod progress;
pub mod rollout;
pub mod runner;
pub mod state;
pub mod status;
pub mod summary;
pub mod tensorboard;
