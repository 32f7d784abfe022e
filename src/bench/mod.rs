//! Benchmarks (`abq-bench bench`) and the machine facts every figure carries.

pub mod agent;
#[cfg(feature = "box2d")]
pub mod bipedal;
pub mod checkpoint;
pub mod env;
#[allow(unsafe_code)]
pub mod machine;
pub mod sweep;
