//! The BipedalWalker-v3 env: motors, lidar, observation, reward and termination.

use super::physics::{BodyState, Walker, FPS};
use super::terrain::{
    self, np_sign, BipedalScenario, RngDraws, SCALE, TERRAIN_GRASS, TERRAIN_LENGTH,
};
use super::{BipedalKwargs, ID};
use crate::env::registry::BIPEDAL_WALKER;
use crate::env::{check_action, EnvError, EnvSpec, EnvState, Unwrapped, View};
use rand_chacha::ChaCha8Rng;

const MOTORS_TORQUE: f64 = 80.0;
const SPEED_HIP: f64 = 4.0;
const SPEED_KNEE: f64 = 6.0;
const VIEWPORT_W: f64 = 600.0;
const VIEWPORT_H: f64 = 400.0;
/// Speed scale of joints 0..3 (hip, knee, hip, knee).
const SPEED: [f64; 4] = [SPEED_HIP, SPEED_KNEE, SPEED_HIP, SPEED_KNEE];
/// Observation length: 14 body values and 10 lidar fractions.
pub const OBS_DIM: usize = BIPEDAL_WALKER.obs_dim;

/// Hull, legs and joints after the last step, as Gymnasium's bodies report them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WalkerState {
    /// The hull.
    pub hull: BodyState,
    /// `env.legs`: upper(-1), lower(-1), upper(+1), lower(+1).
    pub legs: [BodyState; 4],
    /// `[angle, speed]` of hip(-1), knee(-1), hip(+1), knee(+1).
    pub joints: [[f64; 2]; 4],
    /// The hull touched the ground.
    pub game_over: bool,
}

/// A picture of the walker in world coordinates (metres), for a renderer that draws as
/// Gymnasium's `render` does: pixels are metres times [`SCALE`], y up, and the window
/// (`viewport` pixels) starts `scroll` metres from the left.
#[derive(Debug, Clone, Copy)]
pub struct Picture<'a> {
    /// The episode's terrain (samples and static bodies).
    pub scenario: &'a BipedalScenario,
    /// The hull's outline.
    pub hull: [[f64; 2]; 5],
    /// The legs' outlines: upper(-1), lower(-1), upper(+1), lower(+1).
    pub legs: [[[f64; 2]; 4]; 4],
    /// `env.scroll`: the hull's x minus a fifth of the window.
    pub scroll: f64,
    /// Gymnasium's window size in pixels (600 x 400).
    pub viewport: [f64; 2],
}

/// BipedalWalker-v3 (the registry wraps it in its 1600-step TimeLimit).
pub struct BipedalWalker {
    spec: EnvSpec,
    hardcore: bool,
    scenario: Option<Box<BipedalScenario>>,
    sim: Option<Walker>,
    obs: [f64; OBS_DIM],
    lidar: [f64; 10],
    prev_shaping: Option<f64>,
}

impl BipedalWalker {
    /// A new env; call `reset` before `step`.
    pub fn new(kwargs: BipedalKwargs) -> BipedalWalker {
        // The action Box is float32 [-1, 1]: exactly representable, so no widening error.
        BipedalWalker {
            spec: EnvSpec {
                id: ID,
                obs_dim: OBS_DIM,
                action_low: vec![-1.0; BIPEDAL_WALKER.action_dim],
                action_high: vec![1.0; BIPEDAL_WALKER.action_dim],
                dt: 1.0 / FPS,
                time_limit: BIPEDAL_WALKER.time_limit,
            },
            hardcore: kwargs.hardcore,
            scenario: None,
            sim: None,
            obs: [0.0; OBS_DIM],
            lidar: [1.0; 10],
            prev_shaping: None,
        }
    }

    /// The scenario of the current episode (None before the first reset).
    pub fn scenario(&self) -> Option<&BipedalScenario> {
        self.scenario.as_deref()
    }

    /// Hull, legs and joints now (None before the first reset).
    pub fn walker_state(&self) -> Option<WalkerState> {
        self.sim.as_ref().map(|w| WalkerState {
            hull: w.hull(),
            legs: w.legs(),
            joints: w.joints(),
            game_over: w.game_over(),
        })
    }

    /// What `play` draws of the current state (None before the first reset).
    pub fn picture(&self) -> Option<Picture<'_>> {
        let (sim, scenario) = (self.sim.as_ref()?, self.scenario.as_deref()?);
        let (hull, legs) = sim.outlines();
        Some(Picture {
            scenario,
            hull,
            legs,
            scroll: sim.hull().position[0] - VIEWPORT_W / SCALE / 5.0,
            viewport: [VIEWPORT_W, VIEWPORT_H],
        })
    }

    /// Mass properties Box2D computed (hull, then legs), None before the first reset.
    pub fn mass_props(&self) -> Option<[super::MassProps; 5]> {
        self.sim.as_ref().map(|w| w.mass_props())
    }

    /// Stored vertices of terrain body `k` (creation order), after `b2PolygonShape::Set`.
    pub fn terrain_vertices(&self, k: usize) -> Option<Vec<[f64; 2]>> {
        let n = self.scenario.as_ref()?.terrain.len();
        self.sim
            .as_ref()
            .filter(|_| k < n)
            .map(|w| w.terrain_vertices(k))
    }

    /// Starts the episode of `scenario`: a fresh world, then reset's one physics step.
    pub fn reset_to_scenario(&mut self, scenario: BipedalScenario) -> Result<(), EnvError> {
        check_scenario(&scenario)?;
        // A fresh world per episode: Gymnasium reuses its world across resets, which makes
        // a 2nd+ episode depend on the history of proxy ids; a new world makes every
        // episode match Gymnasium's first one after `gym.make`.
        self.sim = Some(Walker::new(&scenario));
        self.scenario = Some(Box::new(scenario));
        self.prev_shaping = None;
        // reset() returns step([0, 0, 0, 0])[0]; TimeLimit does not count that step.
        self.advance(&[0.0; 4])?;
        Ok(())
    }

    /// The body of `step`: motors, Box2D step, lidar, observation, reward, termination.
    fn advance(&mut self, action: &[f64]) -> Result<(f64, bool), EnvError> {
        let sim = self.sim.as_mut().ok_or(EnvError::NotReset { id: ID })?;
        for (k, (&a, &speed)) in action.iter().zip(&SPEED).enumerate() {
            sim.set_motor(
                k,
                speed * np_sign(a),
                MOTORS_TORQUE * a.abs().clamp(0.0, 1.0),
            );
        }
        sim.step();
        sim.lidar(&mut self.lidar);
        let hull = sim.hull();
        let j = sim.joints();
        let contact = |k| if sim.ground_contact(k) { 1.0 } else { 0.0 };
        let [vx, vy] = hull.linear_velocity;
        // f64 arithmetic in the Python's evaluation order, then float32 (np.array(...)).
        let state: [f64; 14] = [
            hull.angle,
            2.0 * hull.angular_velocity / FPS,
            0.3 * vx * (VIEWPORT_W / SCALE) / FPS,
            0.3 * vy * (VIEWPORT_H / SCALE) / FPS,
            j[0][0],
            j[0][1] / SPEED_HIP,
            j[1][0] + 1.0,
            j[1][1] / SPEED_KNEE,
            contact(0),
            j[2][0],
            j[2][1] / SPEED_HIP,
            j[3][0] + 1.0,
            j[3][1] / SPEED_KNEE,
            contact(1),
        ];
        for (o, v) in self.obs.iter_mut().zip(state.iter().chain(&self.lidar)) {
            *o = *v as f32 as f64;
        }
        let x = hull.position[0];
        let shaping = 130.0 * x / SCALE - 5.0 * state[0].abs();
        let mut reward = match self.prev_shaping {
            Some(prev) => shaping - prev,
            None => 0.0,
        };
        self.prev_shaping = Some(shaping);
        for a in action {
            reward -= 0.00035 * MOTORS_TORQUE * a.abs().clamp(0.0, 1.0);
        }
        let mut terminated = false;
        if sim.game_over() || x < 0.0 {
            reward = -100.0;
            terminated = true;
        }
        if x > (TERRAIN_LENGTH - TERRAIN_GRASS) as f64 * terrain::TERRAIN_STEP {
            terminated = true;
        }
        if !reward.is_finite() || self.obs.iter().any(|v| !v.is_finite()) {
            return Err(EnvError::NonFinite {
                id: ID,
                what: if reward.is_finite() {
                    "observation"
                } else {
                    "reward"
                },
                step: 0, // TimeLimit, which counts the steps, fills it in
            });
        }
        Ok((reward, terminated))
    }
}

/// Rejects scenarios that `Walker::new` cannot build as Gymnasium would (Box2D asserts on
/// them, or the polygon would not be the one Gymnasium made).
fn check_scenario(s: &BipedalScenario) -> Result<(), EnvError> {
    let bad = |message: String| EnvError::BadState { id: ID, message };
    if s.terrain.is_empty() {
        return Err(bad(
            "the scenario has no terrain bodies (state() before reset?)".into(),
        ));
    }
    let finite = |p: &[f64; 2]| p.iter().all(|v| v.is_finite());
    // In f32, as Box2D will see them.
    let f32v = |p: &[f64; 2]| [f64::from(p[0] as f32), f64::from(p[1] as f32)];
    let dist2 = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2);
    for (k, body) in s.terrain.iter().enumerate() {
        let problem = match body {
            terrain::TerrainBody::Polygon(p) if !p.iter().all(finite) => {
                Some("a non-finite vertex")
            }
            terrain::TerrainBody::Edge(e) if !e.iter().all(finite) => Some("a non-finite vertex"),
            terrain::TerrainBody::Polygon(p) => {
                let v = p.map(|q| f32v(&q));
                // b2PolygonShape::Set welds vertices closer than sqrt(0.5 * linearSlop)
                // and asserts on a hull without area: such a quad is not Gymnasium's.
                let close = (0..4).any(|i| (i + 1..4).any(|j| dist2(v[i], v[j]) < 0.0025));
                let area = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
                    ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])).abs() / 2.0
                };
                let flat = [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]
                    .iter()
                    .all(|&(a, b, c)| area(v[a], v[b], v[c]) < 1e-6);
                (close || flat).then_some("vertices that Box2D would weld or a zero area")
            }
            terrain::TerrainBody::Edge(e) => (f32v(&e[0]) == f32v(&e[1])).then_some("zero length"),
        };
        if let Some(problem) = problem {
            return Err(bad(format!("terrain body {k} has {problem}")));
        }
    }
    if !s.hull_force.iter().all(|v| v.is_finite()) {
        return Err(bad(format!("hull force {:?} is not finite", s.hull_force)));
    }
    Ok(())
}

impl Unwrapped for BipedalWalker {
    fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    fn reset(&mut self, rng: &mut ChaCha8Rng) -> Result<(), EnvError> {
        let scenario =
            terrain::generate(&mut RngDraws(rng), self.hardcore).map_err(|e| EnvError::Other {
                id: ID,
                message: e.to_string(),
            })?;
        self.reset_to_scenario(scenario)
    }

    fn step(&mut self, action: &[f64]) -> Result<(f64, bool), EnvError> {
        check_action(&self.spec, action)?;
        self.advance(action)
    }

    fn obs(&self) -> &[f64] {
        &self.obs
    }

    fn reset_to(&mut self, state: &EnvState) -> Result<(), EnvError> {
        match state {
            EnvState::Bipedal(s) => self.reset_to_scenario((**s).clone()),
            _ => Err(EnvError::BadState {
                id: ID,
                message: "expected a BipedalWalker scenario".into(),
            }),
        }
    }

    fn view(&self) -> View<'_> {
        self.picture().map_or(View::Empty, View::Bipedal)
    }

    fn state(&self) -> EnvState {
        // Box2D's contact caches and warm-start impulses cannot be captured, so the state
        // that can be reset to exactly is the episode's start. Before any reset there is
        // none: an empty scenario, which reset_to rejects.
        match &self.scenario {
            Some(s) => EnvState::Bipedal(s.clone()),
            None => EnvState::Bipedal(Box::new(BipedalScenario {
                hardcore: self.hardcore,
                terrain_x: Vec::new(),
                terrain_y: Vec::new(),
                terrain: Vec::new(),
                hull_force: [0.0; 2],
            })),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::bipedal::TerrainBody;
    use crate::env::{Env, TimeLimit};

    fn walker(kwargs: BipedalKwargs) -> TimeLimit<BipedalWalker> {
        TimeLimit::new(BipedalWalker::new(kwargs))
    }

    fn to(scenario: BipedalScenario) -> EnvState {
        EnvState::Bipedal(Box::new(scenario))
    }

    fn run(env: &mut TimeLimit<BipedalWalker>, action: [f64; 4], n: usize) -> (f64, bool, usize) {
        let mut ret = 0.0;
        for i in 0..n {
            let out = env.step(&action).unwrap();
            ret += out.reward;
            if out.terminated || out.truncated {
                return (ret, out.terminated, i + 1);
            }
        }
        (ret, false, n)
    }

    #[test]
    fn reset_is_deterministic_per_seed_and_differs_across_seeds() {
        let mut a = walker(BipedalKwargs::default());
        let mut b = walker(BipedalKwargs::default());
        let oa = a.reset(Some(7)).unwrap().to_vec();
        let ob = b.reset(Some(7)).unwrap().to_vec();
        assert_eq!(oa, ob);
        assert_eq!(a.elapsed_steps(), 0);
        let oc = b.reset(Some(8)).unwrap().to_vec();
        assert_ne!(oa, oc);
        let act = [0.3, -0.7, 1.0, -0.2];
        assert_eq!(run(&mut a, act, 50), {
            b.reset(Some(7)).unwrap();
            run(&mut b, act, 50)
        });
    }

    #[test]
    fn observation_is_float32_and_lidar_sees_flat_ground() {
        let mut env = walker(BipedalKwargs::default());
        let obs = env.reset(Some(0)).unwrap().to_vec();
        assert_eq!(obs.len(), OBS_DIM);
        assert!(obs.iter().all(|&v| v == v as f32 as f64));
        // The start pad is flat: the straight-down ray hits well inside its range.
        assert!(obs[14] > 0.0 && obs[14] < 1.0, "{obs:?}");
        assert!(obs[14..].windows(2).all(|w| w[0] <= w[1]), "{obs:?}");
    }

    #[test]
    fn a_limp_walker_falls_on_its_hull_and_gets_minus_100() {
        for hardcore in [false, true] {
            let mut env = walker(BipedalKwargs { hardcore });
            env.reset(Some(1)).unwrap();
            // Zero torque everywhere: the free joints fold and the hull hits the ground
            // long before the obstacles or the time limit.
            let mut last = None;
            for _ in 0..400 {
                let out = env.step(&[0.0; 4]).unwrap();
                if out.terminated || out.truncated {
                    last = Some(out);
                    break;
                }
            }
            let out = last.expect("a limp walker must fall within 400 steps");
            assert_eq!(
                (out.reward, out.terminated, out.truncated),
                (-100.0, true, false)
            );
            assert!(env.unwrapped().walker_state().unwrap().game_over);
            assert!(env.elapsed_steps() < 400);
        }
    }

    #[test]
    fn registry_makes_it_with_gymnasiums_kwargs_only() {
        use crate::env::{make, ModelSource};
        let env = make(
            ID,
            &serde_json::json!({"hardcore": true}),
            &ModelSource::Embedded,
        )
        .unwrap();
        assert_eq!((env.spec().obs_dim, env.spec().action_dim()), (24, 4));
        assert_eq!(env.spec().time_limit, 1600);
        let e = make(
            ID,
            &serde_json::json!({"hardcor": true}),
            &ModelSource::Embedded,
        )
        .err()
        .unwrap();
        assert!(e.to_string().contains("hardcor"), "{e}");
        assert!(make(
            ID,
            &serde_json::json!({"hardcore": 1}),
            &ModelSource::Embedded
        )
        .is_err());
    }

    #[test]
    fn degenerate_scenarios_are_rejected_before_box2d_sees_them() {
        let mut env = walker(BipedalKwargs::default());
        env.reset(Some(0)).unwrap();
        let good = env.unwrapped().scenario().unwrap().clone();
        let mut flat = good.clone();
        flat.terrain.insert(
            0,
            TerrainBody::Polygon([[1.0, 1.0], [2.0, 1.0], [3.0, 1.0], [4.0, 1.0]]),
        );
        let e = env.reset_to(&to(flat)).unwrap_err();
        assert!(e.to_string().contains("terrain body 0"), "{e}");
        let mut nan = good.clone();
        nan.hull_force[0] = f64::NAN;
        assert!(env.reset_to(&to(nan)).is_err());
        let start = env.state();
        let mut fresh = walker(BipedalKwargs::default());
        assert!(fresh.reset_to(&fresh.state()).is_err());
        // A state taken after reset restarts the same episode.
        let o1 = env.reset_to(&start).unwrap().to_vec();
        let o2 = env.reset_to(&to(good)).unwrap().to_vec();
        assert_eq!(o1, o2);
    }

    #[test]
    fn step_before_reset_and_bad_actions_are_errors() {
        let mut env = walker(BipedalKwargs::default());
        assert!(matches!(
            env.step(&[0.0; 4]),
            Err(EnvError::NotReset { .. })
        ));
        env.reset(Some(0)).unwrap();
        assert!(env.step(&[0.0; 3]).is_err());
        assert!(env.step(&[0.0, f64::NAN, 0.0, 0.0]).is_err());
    }

    #[test]
    fn motor_speed_follows_the_sign_and_torque_the_magnitude() {
        // Full torque forward on both hips swings them the same way from the same start.
        let mut env = walker(BipedalKwargs::default());
        env.reset(Some(2)).unwrap();
        for _ in 0..5 {
            env.step(&[1.0, 0.0, 1.0, 0.0]).unwrap();
        }
        let j = env.unwrapped().walker_state().unwrap().joints;
        assert!(j[0][1] > 0.0 && j[2][1] > 0.0, "{j:?}");
        // The torque cost is charged on |a| even when the motor speed is 0.
        let mut env2 = walker(BipedalKwargs::default());
        env2.reset(Some(2)).unwrap();
        let r_zero = env2.step(&[0.0; 4]).unwrap().reward;
        let mut env3 = walker(BipedalKwargs::default());
        env3.reset(Some(2)).unwrap();
        let r_full = env3.step(&[1.0, 1.0, 1.0, 1.0]).unwrap().reward;
        assert!(r_full < r_zero);
    }
}
