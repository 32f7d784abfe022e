//! Pendulum-v1, as `gymnasium/envs/classic_control/pendulum.py` (0.29.1) computes it.

use super::registry::PENDULUM;
use super::{check_action, EnvError, EnvSpec, EnvState, Unwrapped, View};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

const MAX_SPEED: f64 = 8.0;
const MAX_TORQUE: f64 = 2.0;
const DT: f64 = 0.05;
const M: f64 = 1.0;
const L: f64 = 1.0;

gym_kwargs! {
    /// Pendulum-v1 constructor kwargs.
    pub struct PendulumKwargs {
        /// Gravity (Gymnasium's `g`).
        g: f64 = 10.0,
    }
}

/// The inverted pendulum swing-up task (the registry wraps it in its 200-step TimeLimit).
pub struct Pendulum {
    spec: EnvSpec,
    g: f64,
    theta: f64,
    theta_dot: f64,
    obs: [f64; 3],
    started: bool,
}

/// numpy's float remainder: the result has the sign of the divisor.
fn py_mod(a: f64, b: f64) -> f64 {
    let r = a % b;
    if r != 0.0 && ((r < 0.0) != (b < 0.0)) {
        r + b
    } else {
        r
    }
}

fn angle_normalize(x: f64) -> f64 {
    py_mod(x + PI, 2.0 * PI) - PI
}

impl Pendulum {
    /// A new env; call `reset` before `step`.
    pub fn new(kwargs: PendulumKwargs) -> Pendulum {
        Pendulum {
            spec: EnvSpec {
                id: PENDULUM.id,
                obs_dim: PENDULUM.obs_dim,
                action_low: vec![-MAX_TORQUE],
                action_high: vec![MAX_TORQUE],
                dt: DT,
                time_limit: PENDULUM.time_limit,
            },
            g: kwargs.g,
            theta: 0.0,
            theta_dot: 0.0,
            obs: [0.0; 3],
            started: false,
        }
    }

    fn update_obs(&mut self) {
        // Gymnasium builds a float32 array from float64 values.
        self.obs = [
            self.theta.cos() as f32 as f64,
            self.theta.sin() as f32 as f64,
            self.theta_dot as f32 as f64,
        ];
    }
}

impl Unwrapped for Pendulum {
    fn spec(&self) -> &EnvSpec {
        &self.spec
    }

    fn reset(&mut self, rng: &mut ChaCha8Rng) -> Result<(), EnvError> {
        // np_random.uniform(low=[-pi, -1], high=[pi, 1]) = low + (high - low) * U[0, 1)
        let theta = -PI + (2.0 * PI) * rng.gen::<f64>();
        let theta_dot = -1.0 + 2.0 * rng.gen::<f64>();
        self.reset_to(&EnvState::Pendulum { theta, theta_dot })
    }

    fn step(&mut self, action: &[f64]) -> Result<(f64, bool), EnvError> {
        if !self.started {
            return Err(EnvError::NotReset { id: self.spec.id });
        }
        check_action(&self.spec, action)?;
        let u = action[0].clamp(-MAX_TORQUE, MAX_TORQUE);
        let (th, thdot) = (self.theta, self.theta_dot);
        // Same operation order as the Python source, so results agree to the bit.
        let costs = angle_normalize(th).powi(2) + 0.1 * thdot.powi(2) + 0.001 * (u * u);
        let mut new_thdot =
            thdot + (3.0 * self.g / (2.0 * L) * th.sin() + 3.0 / (M * (L * L)) * u) * DT;
        new_thdot = new_thdot.clamp(-MAX_SPEED, MAX_SPEED);
        let new_th = th + new_thdot * DT;
        self.theta = new_th;
        self.theta_dot = new_thdot;
        self.update_obs();
        Ok((-costs, false))
    }

    fn obs(&self) -> &[f64] {
        &self.obs
    }

    fn reset_to(&mut self, state: &EnvState) -> Result<(), EnvError> {
        match *state {
            EnvState::Pendulum { theta, theta_dot } => {
                self.theta = theta;
                self.theta_dot = theta_dot;
                self.started = true;
                self.update_obs();
                Ok(())
            }
            _ => Err(EnvError::BadState {
                id: self.spec.id,
                message: "expected a pendulum state [theta, thetadot]".into(),
            }),
        }
    }

    fn state(&self) -> EnvState {
        EnvState::Pendulum {
            theta: self.theta,
            theta_dot: self.theta_dot,
        }
    }

    fn view(&self) -> View<'_> {
        match self.started {
            true => View::Pendulum { theta: self.theta },
            false => View::Empty,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::{Env, TimeLimit};

    #[test]
    fn numpy_style_remainder() {
        assert_eq!(py_mod(-1.0, 3.0), 2.0);
        assert_eq!(py_mod(4.0, 3.0), 1.0);
        assert!((angle_normalize(3.0 * PI) + PI).abs() < 1e-12);
    }

    #[test]
    fn reset_is_seeded_and_in_range() {
        let mut a = TimeLimit::new(Pendulum::new(PendulumKwargs::default()));
        let mut b = TimeLimit::new(Pendulum::new(PendulumKwargs::default()));
        let oa = a.reset(Some(3)).unwrap().to_vec();
        let ob = b.reset(Some(3)).unwrap().to_vec();
        assert_eq!(oa, ob);
        assert!(oa[2].abs() <= 1.0);
        let mut n = 0;
        loop {
            n += 1;
            if a.step(&[0.5]).unwrap().truncated {
                break;
            }
        }
        assert_eq!(n, 200);
    }
}
