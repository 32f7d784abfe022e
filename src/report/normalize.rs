//! Score normalisation for the cross-env aggregates: `(return - random) / (reference -
//! random)`, so 0 is the uniform random policy and 1 a named reference score.
//!
//! The numbers live in `results/normalization.yaml` (embedded in the binary as the
//! default; `abq-bench report --normalization FILE` reads another): random-policy
//! returns measured by `abq-bench env random-score --write FILE` (the command is stored
//! in the file), and per env a reference (1.0) with its source, written by hand.

use super::ReportError;
use crate::input;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The committed normalisation file, the report's default.
pub const DEFAULT_NORMALIZATION: &str = include_str!("../../results/normalization.yaml");

/// Where the default normalisation comes from (for messages).
pub const DEFAULT_NORMALIZATION_PATH: &str = "results/normalization.yaml (embedded)";

/// Random-policy (0) and reference (1) scores per env.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Normalization {
    /// How the random-policy scores were measured: the command, verbatim.
    pub random_command: String,
    /// What that command does.
    pub random_policy: String,
    /// One entry per env.
    pub envs: Vec<NormEntry>,
}

/// One env's normalisation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NormEntry {
    /// Gymnasium env id (default kwargs).
    pub env: String,
    /// Mean return of the uniform random policy (score 0).
    pub random: f64,
    /// Population standard deviation of those returns.
    pub random_std: f64,
    /// Episodes they are measured over.
    pub random_episodes: usize,
    /// Reference return (score 1), if one is named.
    #[serde(default)]
    pub reference: Option<f64>,
    /// Where the reference comes from.
    #[serde(default)]
    pub reference_source: Option<String>,
}

impl NormEntry {
    /// `(x - random) / (reference - random)`; `None` without a reference above random.
    pub fn normalize(&self, x: f64) -> Option<f64> {
        let r = self.reference?;
        (r > self.random).then(|| (x - self.random) / (r - self.random))
    }
}

impl Normalization {
    /// The embedded `results/normalization.yaml`.
    pub fn embedded() -> Result<Normalization, ReportError> {
        Normalization::parse(DEFAULT_NORMALIZATION, DEFAULT_NORMALIZATION_PATH)
    }

    /// Reads a normalisation file.
    pub fn load(path: &Path) -> Result<Normalization, ReportError> {
        let text = input::read_text_bounded(path, input::TABLE_MAX_BYTES, "a normalisation file")
            .map_err(|source| ReportError::Io {
            path: path.display().to_string(),
            source,
        })?;
        Normalization::parse(&text, &path.display().to_string())
    }

    /// Parses normalisation YAML; `origin` names the file in errors.
    pub fn parse(text: &str, origin: &str) -> Result<Normalization, ReportError> {
        let n: Normalization = serde_yaml::from_str(text).map_err(|e| {
            let location = e.location().map(|l| (l.line(), l.column()));
            let mut message = e.to_string();
            // serde_yaml ends its message with the position we print as file:line:col.
            if let Some(at) = message.rfind(" at line ") {
                message.truncate(at);
            }
            ReportError::Normalization {
                path: origin.to_string(),
                location,
                message,
            }
        })?;
        let invalid = |message: String| ReportError::Normalization {
            path: origin.to_string(),
            location: None,
            message,
        };
        let mut seen = std::collections::HashSet::new();
        for e in &n.envs {
            if !seen.insert(&e.env) {
                return Err(invalid(format!("{}: listed twice", e.env)));
            }
            if !e.random.is_finite() || e.reference.is_some_and(|r| !r.is_finite()) {
                return Err(invalid(format!("{}: scores must be finite numbers", e.env)));
            }
            // A spread is never negative; one that is cannot have been measured.
            if !(e.random_std.is_finite() && e.random_std >= 0.0) {
                return Err(invalid(format!(
                    "{}: random_std must be a finite number >= 0, found {}",
                    e.env, e.random_std
                )));
            }
            if e.reference.is_some_and(|r| r <= e.random) {
                return Err(invalid(format!(
                    "{}: reference {} must be above the random score {}",
                    e.env,
                    e.reference.unwrap_or_default(),
                    e.random
                )));
            }
            if e.reference.is_some() && e.reference_source.is_none() {
                return Err(invalid(format!(
                    "{}: a reference score needs its reference_source",
                    e.env
                )));
            }
        }
        Ok(n)
    }

    /// The entry of `env`.
    pub fn get(&self, env: &str) -> Option<&NormEntry> {
        self.envs.iter().find(|e| e.env == env)
    }

    /// Sets the random-policy score of `env`, keeping its reference (a new env gets none).
    pub fn set_random(&mut self, env: &str, random: f64, random_std: f64, episodes: usize) {
        match self.envs.iter_mut().find(|e| e.env == env) {
            Some(e) => {
                e.random = random;
                e.random_std = random_std;
                e.random_episodes = episodes;
            }
            None => self.envs.push(NormEntry {
                env: env.to_string(),
                random,
                random_std,
                random_episodes: episodes,
                reference: None,
                reference_source: None,
            }),
        }
    }

    /// The YAML text, with a header saying what the numbers are.
    pub fn to_yaml(&self) -> String {
        // Strings and numbers always serialise.
        let body = serde_yaml::to_string(self).expect("normalisation serialises to YAML");
        format!(
            "# Normalised score = (return - random) / (reference - random): 0 is the uniform\n\
             # random policy, 1 the reference. `abq-bench report` uses it for the cross-env\n\
             # aggregates (IQM, mean, median, optimality gap, performance profiles).\n\
             # `random*` is measured by `random_command` (which rewrites only those fields);\n\
             # `reference` and `reference_source` are written by hand.\n{body}"
        )
    }

    /// Writes the file atomically.
    pub fn save(&self, path: &Path) -> Result<(), ReportError> {
        Ok(crate::results::write_atomic(
            path,
            self.to_yaml().as_bytes(),
        )?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_file_parses_and_normalises() {
        let n = Normalization::embedded().unwrap();
        assert!(n.random_command.contains("abq-bench env random-score"));
        let p = n.get("Pendulum-v1").unwrap();
        // Random torques on Pendulum score about -1200.
        assert!(p.random < -1000.0 && p.random > -1400.0, "{p:?}");
        assert_eq!(p.normalize(p.random), Some(0.0));
        assert_eq!(p.normalize(p.reference.unwrap()), Some(1.0));
        for e in &n.envs {
            // Every entry says where its reference comes from; HumanoidStandup-v4 alone has
            // none to cite (no zoo benchmark row, no Gymnasium reward_threshold), and says so.
            assert!(e.reference_source.is_some(), "{e:?}");
            assert!(
                e.reference.is_some() || e.env == "HumanoidStandup-v4",
                "{e:?}"
            );
        }
    }

    #[test]
    fn bad_files_are_refused_and_set_random_keeps_references() {
        let entry = "  - {env: A-v0, random: -10.0, random_std: 1.0, random_episodes: 5, reference: 10.0, reference_source: me}\n";
        let head = "random_command: x\nrandom_policy: y\nenvs:\n";
        let mut n = Normalization::parse(&format!("{head}{entry}"), "f").unwrap();
        assert_eq!(n.get("A-v0").unwrap().normalize(5.0), Some(0.75));
        let e = Normalization::parse(&format!("{head}{entry}{entry}"), "f").unwrap_err();
        assert!(e.to_string().contains("twice"), "{e}");
        let low = entry.replace("reference: 10.0", "reference: -20.0");
        let e = Normalization::parse(&format!("{head}{low}"), "f").unwrap_err();
        assert!(e.to_string().contains("above the random"), "{e}");
        let e = Normalization::parse(&format!("{head}  - {{env: A-v0, rnd: 1}}\n"), "f.yaml")
            .unwrap_err();
        assert!(
            e.to_string().contains("f.yaml:4:") && e.to_string().contains("rnd"),
            "{e}"
        );
        n.set_random("A-v0", -12.0, 2.0, 30);
        n.set_random("B-v1", 3.0, 0.5, 30);
        let a = n.get("A-v0").unwrap();
        assert_eq!((a.random, a.reference), (-12.0, Some(10.0)));
        assert_eq!(n.get("B-v1").unwrap().normalize(4.0), None);
        let back = Normalization::parse(&n.to_yaml(), "g").unwrap();
        assert_eq!(back, n);
    }
}
