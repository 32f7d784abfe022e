//! BipedalWalker-v3 (Gymnasium 0.29.1 `gymnasium/envs/box2d/bipedal_walker.py`) on Box2D.
//!
//! `terrain` (the random episode setup as plain data) always builds; the env itself, its
//! Box2D world and the trace replay need the `box2d` feature.

pub mod terrain;

#[cfg(feature = "box2d")]
mod conformance;
#[cfg(feature = "box2d")]
pub(crate) mod physics;
#[cfg(feature = "box2d")]
mod walker;

#[cfg(feature = "box2d")]
pub use conformance::replay_trace;
#[cfg(feature = "box2d")]
pub use physics::{BodyState, MassProps};
pub use terrain::{BipedalScenario, TerrainBody};
#[cfg(feature = "box2d")]
pub use walker::{BipedalWalker, Picture, WalkerState};

/// The Gymnasium id.
pub const ID: &str = crate::env::registry::BIPEDAL_WALKER.id;

gym_kwargs! {
    /// BipedalWalker-v3 constructor kwargs.
    pub struct BipedalKwargs {
        /// Stumps, stairs and pits in the terrain (Gymnasium's `hardcore`).
        hardcore: bool = false,
    }
}
