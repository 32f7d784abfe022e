//! Benchmarks (`abq-bench bench`) and the machine facts every figure carries.

pub mod agent;
#[cfg(feature = "box2d")]
pub mod bipedal;
pub mod checkpoint;
pub mod env;
pub mod machine;
pub mod sweep;
