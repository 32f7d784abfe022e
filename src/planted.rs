//! Known regressions, planted on purpose, that the statistical regression gate must catch
//! (`tools/gate_power.sh`, docs/statistics.md), and one rounding-only change it
//! must let through.
//!
//! They exist only in a build with the `planted-bugs` feature, where the environment
//! variable `ABQ_PLANTED_BUG` names the one in force (unset or empty: none). In every other
//! build [`active`] is the constant `false` and the code paths below compile away.

/// One planted change. The names are what `ABQ_PLANTED_BUG` takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bug {
    /// ABQ's shared baseline B forced to 0 (forward and backward): Q_d = V + A_d.
    AbqBaselineZero,
    /// The branching agents' per-branch TD target takes the next branch's value
    /// (branch d learns towards branch d+1's bootstrapped Q).
    WrongBranchTarget,
    /// Every Adam step uses a tenth of its configured learning rate.
    LrTenth,
    /// TD3's target networks never move from their initial copy.
    Td3NoTargetUpdate,
    /// DDPG's actor descends Q instead of ascending it (the policy gradient's sign).
    DdpgActorSignFlipped,
    /// 30% weaker by construction: each greedy test episode is, with probability 0.3, played
    /// by the uniform random policy (the 0 of the gate's normalised score), so the expected
    /// normalised score falls by 0.3 for every agent and env.
    Weaker30,
    /// Rounding only (must pass): the sum of a branch's advantages and the bias gradients
    /// are accumulated in reverse order.
    ReorderedSum,
    /// Every transition is stored as not terminated, so every agent bootstraps through a
    /// fall (an env's `terminated`) as through a time limit. Invisible on envs that only
    /// truncate (Pendulum, HalfCheetah).
    IgnoreTerminated,
}

impl Bug {
    /// Every planted change, in the order the power script runs them.
    pub const ALL: [Bug; 8] = [
        Bug::AbqBaselineZero,
        Bug::WrongBranchTarget,
        Bug::LrTenth,
        Bug::Td3NoTargetUpdate,
        Bug::DdpgActorSignFlipped,
        Bug::Weaker30,
        Bug::ReorderedSum,
        Bug::IgnoreTerminated,
    ];

    /// The name `ABQ_PLANTED_BUG` takes.
    pub fn name(self) -> &'static str {
        match self {
            Bug::AbqBaselineZero => "abq-baseline-zero",
            Bug::WrongBranchTarget => "wrong-branch-target",
            Bug::LrTenth => "lr-tenth",
            Bug::Td3NoTargetUpdate => "td3-no-target-update",
            Bug::DdpgActorSignFlipped => "ddpg-actor-sign-flipped",
            Bug::Weaker30 => "weaker-30",
            Bug::ReorderedSum => "reordered-sum",
            Bug::IgnoreTerminated => "ignore-terminated",
        }
    }
}

/// The planted change in force, read once from `ABQ_PLANTED_BUG`.
///
/// # Panics
/// On a name that is not one of [`Bug::ALL`]'s (a typo must not run an unplanted sweep).
#[cfg(feature = "planted-bugs")]
pub fn planted() -> Option<Bug> {
    static BUG: std::sync::OnceLock<Option<Bug>> = std::sync::OnceLock::new();
    *BUG.get_or_init(|| {
        let name = std::env::var("ABQ_PLANTED_BUG").unwrap_or_default();
        if name.is_empty() {
            return None;
        }
        let bug = Bug::ALL.into_iter().find(|b| b.name() == name);
        if bug.is_none() {
            let names: Vec<&str> = Bug::ALL.iter().map(|b| b.name()).collect();
            panic!(
                "ABQ_PLANTED_BUG={name}: not a planted change; expected one of {}",
                names.join(", ")
            );
        }
        bug
    })
}

/// The planted change in force: none without the `planted-bugs` feature.
#[cfg(not(feature = "planted-bugs"))]
#[inline(always)]
pub fn planted() -> Option<Bug> {
    None
}

/// Whether `bug` is the planted change in force.
#[inline(always)]
pub fn active(bug: Bug) -> bool {
    planted() == Some(bug)
}

// The hooks. Each site of the code a planted change touches calls one of these, with the
// value the production code computes; without the feature each is the identity (or
// `false`, or nothing) and inlines away, so the change's own code lives here and the hot
// paths carry one call each, no branch of their own.

/// [`Bug::LrTenth`]: the learning rate an Adam step uses.
#[inline(always)]
pub fn learning_rate(lr: f64) -> f64 {
    if active(Bug::LrTenth) {
        lr / 10.0
    } else {
        lr
    }
}

/// [`Bug::ReorderedSum`]: sums the rows of `dy` into `gb` in reverse order and returns
/// `true`, or returns `false` (the caller sums them its own way).
#[inline(always)]
pub fn reversed_bias_sum<F>(gb: &mut [F], dy: &ndarray::ArrayView2<F>) -> bool
where
    F: Copy + std::ops::Add<Output = F>,
{
    if !active(Bug::ReorderedSum) {
        return false;
    }
    for row in dy.rows().into_iter().rev() {
        gb.iter_mut()
            .zip(row.iter())
            .for_each(|(g, &d)| *g = *g + d);
    }
    true
}

/// [`Bug::AbqBaselineZero`]: ABQ's shared baseline B as the forward pass uses it (`zero`
/// instead of `b` when planted).
#[inline(always)]
pub fn abq_baseline<F>(b: F, zero: F) -> F {
    if active(Bug::AbqBaselineZero) {
        zero
    } else {
        b
    }
}

/// [`Bug::AbqBaselineZero`]: whether the backward pass takes B's gradient (through the
/// arg-max branch's advantages); not when B is forced to 0.
#[inline(always)]
pub fn abq_baseline_has_gradient() -> bool {
    !active(Bug::AbqBaselineZero)
}

/// [`Bug::WrongBranchTarget`]: the branch whose bootstrapped value is branch `d`'s TD
/// target, of `n` branches.
#[inline(always)]
pub fn target_branch(d: usize, n: usize) -> usize {
    if active(Bug::WrongBranchTarget) {
        (d + 1) % n
    } else {
        d
    }
}

/// [`Bug::DdpgActorSignFlipped`]: applied to each of DDPG's actor gradients (weights and
/// biases) before its Adam step; flips their sign when planted.
#[inline(always)]
pub fn ddpg_actor_gradient<'a, F>(grad: impl Iterator<Item = &'a mut F>)
where
    F: Copy + std::ops::Neg<Output = F> + 'a,
{
    if active(Bug::DdpgActorSignFlipped) {
        grad.for_each(|g| *g = -*g);
    }
}

/// [`Bug::Td3NoTargetUpdate`]: the Polyak rate TD3's targets move by (0 when planted).
#[inline(always)]
pub fn td3_target_rate(tau: f32) -> f32 {
    if active(Bug::Td3NoTargetUpdate) {
        0.0
    } else {
        tau
    }
}

/// [`Bug::IgnoreTerminated`]: the `terminated` flag a training transition is stored with
/// (`false` when planted).
#[inline(always)]
pub fn stored_terminated(terminated: bool) -> bool {
    terminated && !active(Bug::IgnoreTerminated)
}

/// [`Bug::Weaker30`]: whether test episode `episode` of the job seeded `seed` is played by
/// the random policy, and the RNG of its actions (independent of every stream of the job).
pub fn weakened_test_episode(seed: u64, episode: usize) -> Option<rand_chacha::ChaCha8Rng> {
    use rand::{Rng, SeedableRng};
    if !active(Bug::Weaker30) {
        return None;
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(
        seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ (episode as u64) ^ 0x5ca1_ab1e,
    );
    (rng.gen::<f64>() < 0.3).then_some(rng)
}

#[cfg(all(test, not(feature = "planted-bugs")))]
mod tests {
    use super::*;

    #[test]
    fn nothing_is_planted_in_a_normal_build_whatever_the_environment_says() {
        std::env::set_var("ABQ_PLANTED_BUG", "lr-tenth");
        assert_eq!(planted(), None);
        assert!(Bug::ALL.iter().all(|&b| !active(b)));
        assert!(weakened_test_episode(0, 0).is_none());
        let mut names: Vec<&str> = Bug::ALL.iter().map(|b| b.name()).collect();
        names.dedup();
        assert_eq!(names.len(), Bug::ALL.len());
    }
}
