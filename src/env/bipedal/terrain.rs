//! BipedalWalker's random episode setup (`_generate_terrain`, `_generate_clouds` and the
//! hull force of Gymnasium 0.29.1), as plain data that needs no Box2D.
//!
//! Every value is computed in f64 in the same operation order as the Python source; it
//! becomes f32 only when the Box2D shapes are made (see `physics.rs`).

use serde::{Deserialize, Serialize};

/// Box2D units per pixel.
pub const SCALE: f64 = 30.0;
/// Horizontal distance between terrain sample points.
pub const TERRAIN_STEP: f64 = 14.0 / SCALE;
/// Number of terrain sample points.
pub const TERRAIN_LENGTH: usize = 200;
/// Height of the flat start pad (VIEWPORT_H / SCALE / 4).
pub const TERRAIN_HEIGHT: f64 = 400.0 / SCALE / 4.0;
/// Longest grass run between obstacles, in steps.
pub const TERRAIN_GRASS: usize = 10;
/// Length of the flat start pad, in steps.
pub const TERRAIN_STARTPAD: usize = 20;
/// Friction of every terrain fixture.
pub const FRICTION: f64 = 2.5;
/// Bound of the hull's random initial push, |F_x| < INITIAL_RANDOM.
pub const INITIAL_RANDOM: f64 = 5.0;
/// Render-only cloud draws that still advance the env RNG: 10 clouds x (1 + 5 x 2).
const CLOUDS: usize = TERRAIN_LENGTH / 20;

/// One static terrain body (one fixture), with its vertices as Python passes them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum TerrainBody {
    /// A hardcore obstacle quad (pit wall, stump or stair); Box2D reorders it in `Set`.
    Polygon([[f64; 2]; 4]),
    /// A plain ground edge (no ghost vertices, not a chain).
    Edge([[f64; 2]; 2]),
}

/// Everything random that `reset()` draws: it fixes an episode's physics completely.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BipedalScenario {
    /// Whether the hardcore obstacles were generated.
    pub hardcore: bool,
    /// The 200 terrain sample x values.
    pub terrain_x: Vec<f64>,
    /// The 200 terrain sample heights.
    pub terrain_y: Vec<f64>,
    /// Every static terrain body in creation order (obstacles, then the 199 edges).
    pub terrain: Vec<TerrainBody>,
    /// The force applied once to the hull's centre in reset.
    pub hull_force: [f64; 2],
}

/// The env RNG calls of `_generate_terrain` and friends, named as numpy's `Generator`.
///
/// A live RNG implements it for `reset(seed)`; a recorded draw list implements it for
/// replay, which checks that generation asks for the same draws in the same order.
pub trait Draws {
    /// Why a draw cannot be used: a recorded list's mismatch, or a value generation
    /// cannot take (which a live RNG never draws).
    type Error: From<BadState>;
    /// `uniform(low, high)`.
    fn uniform(&mut self, low: f64, high: f64) -> Result<f64, Self::Error>;
    /// `integers(low, high)`: low <= v < high.
    fn integers(&mut self, low: f64, high: f64) -> Result<i64, Self::Error>;
    /// `random()`: U[0, 1).
    fn random(&mut self) -> Result<f64, Self::Error>;
}

/// A terrain-state draw outside 1..4 (numpy's `integers(1, 4)` never gives one).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("terrain state draw {0} is not in 1..4")]
pub struct BadState(pub i64);

/// Draws from any `rand` RNG, with numpy's definitions of the three calls.
pub struct RngDraws<'a, R: rand::Rng>(pub &'a mut R);

impl<R: rand::Rng> Draws for RngDraws<'_, R> {
    type Error = BadState;
    fn uniform(&mut self, low: f64, high: f64) -> Result<f64, BadState> {
        Ok(low + (high - low) * self.0.gen::<f64>())
    }
    fn integers(&mut self, low: f64, high: f64) -> Result<i64, BadState> {
        Ok(self.0.gen_range(low as i64..high as i64))
    }
    fn random(&mut self) -> Result<f64, BadState> {
        Ok(self.0.gen::<f64>())
    }
}

/// numpy's `sign` for a finite float (0 and -0 stay as they are).
pub(crate) fn np_sign(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        v
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum State {
    Grass,
    Stump,
    Stairs,
    Pit,
}

fn quad(p: [(f64, f64); 4]) -> TerrainBody {
    TerrainBody::Polygon(p.map(|(x, y)| [x, y]))
}

/// Runs reset's draws: terrain, the render-only clouds, then the hull force.
pub fn generate<D: Draws + ?Sized>(
    draws: &mut D,
    hardcore: bool,
) -> Result<BipedalScenario, D::Error> {
    let (terrain_x, terrain_y, terrain) = generate_terrain(draws, hardcore)?;
    // Clouds only render, but their draws sit between the terrain and the hull force.
    for _ in 0..CLOUDS {
        draws.uniform(0.0, TERRAIN_LENGTH as f64)?;
        for _ in 0..5 {
            draws.uniform(0.0, 5.0 * TERRAIN_STEP)?;
            draws.uniform(0.0, 5.0 * TERRAIN_STEP)?;
        }
    }
    let fx = draws.uniform(-INITIAL_RANDOM, INITIAL_RANDOM)?;
    Ok(BipedalScenario {
        hardcore,
        terrain_x,
        terrain_y,
        terrain,
        hull_force: [fx, 0.0],
    })
}

/// The terrain points and bodies (obstacles in creation order, then the edges).
type Terrain = (Vec<f64>, Vec<f64>, Vec<TerrainBody>);

/// `_generate_terrain`, ported line by line (state machine, draws and operation order
/// as in the Python), which is why it stays one function longer than 80 lines.
fn generate_terrain<D: Draws + ?Sized>(draws: &mut D, hardcore: bool) -> Result<Terrain, D::Error> {
    const TS: f64 = TERRAIN_STEP;
    let mut state = State::Grass;
    let mut velocity = 0.0_f64;
    let mut y = TERRAIN_HEIGHT;
    let mut counter: i64 = TERRAIN_STARTPAD as i64;
    let mut oneshot = false;
    let mut terrain = Vec::new();
    let mut terrain_x = Vec::with_capacity(TERRAIN_LENGTH);
    let mut terrain_y = Vec::with_capacity(TERRAIN_LENGTH);
    let (mut stair_steps, mut stair_width, mut stair_height) = (0_i64, 0_i64, 0_i64);
    let mut original_y = 0.0_f64;

    for i in 0..TERRAIN_LENGTH {
        let x = i as f64 * TS;
        terrain_x.push(x);
        match (state, oneshot) {
            (State::Grass, false) => {
                velocity = 0.8 * velocity + 0.01 * np_sign(TERRAIN_HEIGHT - y);
                if i > TERRAIN_STARTPAD {
                    velocity += draws.uniform(-1.0, 1.0)? / SCALE;
                }
                y += velocity;
            }
            (State::Pit, true) => {
                counter = draws.integers(3.0, 5.0)?;
                let poly = [
                    (x, y),
                    (x + TS, y),
                    (x + TS, y - 4.0 * TS),
                    (x, y - 4.0 * TS),
                ];
                terrain.push(quad(poly));
                let shift = TS * counter as f64;
                terrain.push(quad(poly.map(|(px, py)| (px + shift, py))));
                counter += 2;
                original_y = y;
            }
            (State::Pit, false) => {
                y = original_y;
                if counter > 1 {
                    y -= 4.0 * TS;
                }
            }
            (State::Stump, true) => {
                counter = draws.integers(1.0, 3.0)?;
                let c = counter as f64;
                terrain.push(quad([
                    (x, y),
                    (x + c * TS, y),
                    (x + c * TS, y + c * TS),
                    (x, y + c * TS),
                ]));
            }
            (State::Stairs, true) => {
                stair_height = if draws.random()? > 0.5 { 1 } else { -1 };
                stair_width = draws.integers(4.0, 5.0)?;
                stair_steps = draws.integers(3.0, 5.0)?;
                original_y = y;
                for s in 0..stair_steps {
                    // Integer products first, then times TS, as the Python does.
                    let x0 = x + (s * stair_width) as f64 * TS;
                    let x1 = x + ((1 + s) * stair_width) as f64 * TS;
                    let y0 = y + (s * stair_height) as f64 * TS;
                    let y1 = y + (-1 + s * stair_height) as f64 * TS;
                    terrain.push(quad([(x0, y0), (x1, y0), (x1, y1), (x0, y1)]));
                }
                counter = stair_steps * stair_width;
            }
            (State::Stairs, false) => {
                let s = stair_steps * stair_width - counter - stair_height;
                let n = s as f64 / stair_width as f64;
                y = original_y + (n * stair_height as f64) * TS;
            }
            // GRASS right after a counter expiry (and STUMP between its draws) stays flat.
            _ => {}
        }
        oneshot = false;
        terrain_y.push(y);
        counter -= 1;
        if counter == 0 {
            counter = draws.integers(TERRAIN_GRASS as f64 / 2.0, TERRAIN_GRASS as f64)?;
            state = if state == State::Grass && hardcore {
                match draws.integers(1.0, 4.0)? {
                    1 => State::Stump,
                    2 => State::Stairs,
                    3 => State::Pit,
                    v => return Err(BadState(v).into()),
                }
            } else {
                State::Grass
            };
            oneshot = true;
        }
    }
    for i in 0..TERRAIN_LENGTH - 1 {
        terrain.push(TerrainBody::Edge([
            [terrain_x[i], terrain_y[i]],
            [terrain_x[i + 1], terrain_y[i + 1]],
        ]));
    }
    Ok((terrain_x, terrain_y, terrain))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn normal_terrain_is_edges_only_with_a_flat_start_pad() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let s = generate(&mut RngDraws(&mut rng), false).unwrap();
        assert_eq!(s.terrain.len(), TERRAIN_LENGTH - 1);
        assert!(s.terrain.iter().all(|b| matches!(b, TerrainBody::Edge(_))));
        assert!(s.terrain_y[..=TERRAIN_STARTPAD]
            .iter()
            .all(|&y| y == TERRAIN_HEIGHT));
        assert!(s.hull_force[0].abs() < INITIAL_RANDOM && s.hull_force[1] == 0.0);
    }

    #[test]
    fn hardcore_terrain_puts_its_first_obstacle_after_the_start_pad() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let s = generate(&mut RngDraws(&mut rng), true).unwrap();
        let polys: Vec<_> = s
            .terrain
            .iter()
            .filter_map(|b| match b {
                TerrainBody::Polygon(p) => Some(p),
                _ => None,
            })
            .collect();
        assert!(!polys.is_empty());
        assert_eq!(polys[0][0][0], TERRAIN_STARTPAD as f64 * TERRAIN_STEP);
        // Obstacles come first in creation order, edges last.
        let first_edge = s
            .terrain
            .iter()
            .position(|b| matches!(b, TerrainBody::Edge(_)))
            .unwrap();
        assert_eq!(first_edge, polys.len());
    }
}
