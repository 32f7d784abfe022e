//! Which jobs of a sweep a command works on: `--only PATTERN`, `--job-index K` and the
//! lowest seed, the same for `run`, `slurm`, `check` and the benchmarks.

use super::expand::Sweep;
use super::schema::JobConfig;
use std::path::Path;

/// A selection of a sweep's jobs; the default selects every job.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Selection {
    /// Only jobs whose `env/algo/seed-k` matches (`*` wildcards, else a substring).
    pub only: Option<String>,
    /// Only job K of the file (0-based, in `validate --jobs` order; `only` does not
    /// renumber).
    pub job_index: Option<usize>,
    /// Only the jobs of the sweep's lowest seed.
    pub lowest_seed: bool,
}

/// A selection that cannot be applied, naming the option.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SelectError {
    /// `--only ''`.
    #[error("--only '': empty pattern (give a pattern such as 'Ant-v4/*', or leave --only out to select every job)")]
    EmptyPattern,
    /// `--job-index` past the last job.
    #[error("--job-index {index}: {file} has {count} jobs (0..{})", count.saturating_sub(1))]
    NoSuchIndex {
        /// The index asked for.
        index: usize,
        /// The experiment file.
        file: String,
        /// Jobs in the file.
        count: usize,
    },
    /// Nothing matches.
    #[error("no job of {file} matches --only {pattern:?}")]
    NoMatch {
        /// The experiment file.
        file: String,
        /// The pattern (empty when there was none).
        pattern: String,
    },
}

impl Selection {
    /// Every job.
    pub fn all() -> Selection {
        Selection::default()
    }

    /// The jobs matching `pattern`, or every job for `None`.
    pub fn only(pattern: Option<&str>) -> Selection {
        Selection {
            only: pattern.map(str::to_string),
            ..Selection::default()
        }
    }

    /// Refuses an empty `--only` pattern before anything is read.
    pub fn check(&self) -> Result<(), SelectError> {
        match &self.only {
            Some(p) if p.trim().is_empty() => Err(SelectError::EmptyPattern),
            _ => Ok(()),
        }
    }

    /// One flag per job of `sweep` (in file order): selected or not. `file` names the
    /// experiment file in errors; selecting nothing is an error.
    pub fn mask(&self, sweep: &Sweep, file: &Path) -> Result<Vec<bool>, SelectError> {
        self.check()?;
        let file = file.display().to_string();
        if let Some(index) = self.job_index {
            if index >= sweep.jobs.len() {
                return Err(SelectError::NoSuchIndex {
                    index,
                    file,
                    count: sweep.jobs.len(),
                });
            }
        }
        let lowest = sweep.jobs.iter().map(|j| j.seed).min();
        let mask: Vec<bool> = (sweep.jobs.iter().enumerate())
            .map(|(i, j)| self.selects(i, j, lowest))
            .collect();
        if !mask.contains(&true) {
            return Err(SelectError::NoMatch {
                file,
                pattern: self.only.clone().unwrap_or_default(),
            });
        }
        Ok(mask)
    }

    /// The selected jobs of `sweep`, in file order.
    pub fn jobs(&self, sweep: &Sweep, file: &Path) -> Result<Vec<JobConfig>, SelectError> {
        let mask = self.mask(sweep, file)?;
        Ok(sweep
            .jobs
            .iter()
            .zip(mask)
            .filter(|(_, keep)| *keep)
            .map(|(j, _)| j.clone())
            .collect())
    }

    fn selects(&self, index: usize, job: &JobConfig, lowest_seed: Option<u64>) -> bool {
        self.job_index.is_none_or(|k| k == index)
            && self
                .only
                .as_deref()
                .is_none_or(|p| matches_pattern(&job.key(), p))
            && (!self.lowest_seed || Some(job.seed) == lowest_seed)
    }
}

/// Glob-style match with `*`, or substring match when there is no `*`.
pub fn matches_pattern(text: &str, pattern: &str) -> bool {
    if !pattern.contains('*') {
        return text.contains(pattern);
    }
    let parts: Vec<&str> = pattern.split('*').collect();
    let mut rest = text;
    for (i, p) in parts.iter().enumerate() {
        if i == 0 {
            if !rest.starts_with(p) {
                return false;
            }
            rest = &rest[p.len()..];
        } else if i == parts.len() - 1 {
            return rest.ends_with(p);
        } else {
            match rest.find(p) {
                Some(k) => rest = &rest[k + p.len()..],
                None => return false,
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    const FILE: &str = "name: s\nseeds: [0, 1]\ntrain_episodes: 1\nalgorithms:\n  abq: {kind: abq}\n  td3: {kind: td3}\nenvs:\n  - id: Pendulum-v1\n";

    fn keys(s: &Selection) -> Result<Vec<String>, SelectError> {
        let sweep = Sweep::parse(FILE, "s.yaml").unwrap();
        Ok(s.jobs(&sweep, Path::new("s.yaml"))?
            .iter()
            .map(|j| j.key())
            .collect())
    }

    #[test]
    fn selections_pick_in_file_order() {
        assert_eq!(keys(&Selection::all()).unwrap().len(), 4);
        assert_eq!(
            keys(&Selection::only(Some("td3"))).unwrap(),
            ["Pendulum-v1/td3/seed-0", "Pendulum-v1/td3/seed-1"]
        );
        let index = Selection {
            job_index: Some(1),
            ..Selection::all()
        };
        assert_eq!(keys(&index).unwrap(), ["Pendulum-v1/abq/seed-1"]);
        let lowest = Selection {
            lowest_seed: true,
            ..Selection::only(Some("*/seed-*"))
        };
        assert_eq!(
            keys(&lowest).unwrap(),
            ["Pendulum-v1/abq/seed-0", "Pendulum-v1/td3/seed-0"]
        );
    }

    #[test]
    fn bad_selections_name_the_option() {
        assert_eq!(
            keys(&Selection::only(Some(" "))),
            Err(SelectError::EmptyPattern)
        );
        let past = Selection {
            job_index: Some(4),
            ..Selection::all()
        };
        let e = keys(&past).unwrap_err().to_string();
        assert_eq!(e, "--job-index 4: s.yaml has 4 jobs (0..3)");
        let e = keys(&Selection::only(Some("Ant"))).unwrap_err().to_string();
        assert_eq!(e, "no job of s.yaml matches --only \"Ant\"");
    }

    #[test]
    fn patterns() {
        assert!(matches_pattern("Ant-v4/abq/seed-0", "Ant"));
        assert!(matches_pattern("Ant-v4/abq/seed-0", "*abq*"));
        assert!(!matches_pattern("Ant-v4/abq/seed-0", "*bdq*"));
        assert!(matches_pattern("Ant-v4/abq/seed-0", "Ant-v4/*/seed-0"));
    }
}
