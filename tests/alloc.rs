//! No heap allocation per step after warm-up: every agent on every env family runs a few
//! hundred training steps (act, env step, observe, update, with greedy acts in between)
//! under a counting global allocator, which must see zero allocations. Resets and the
//! end-of-episode call are outside the counted region (once per episode, not per step).
//!
//! One test function, so the harness runs nothing else while the counter is on; the
//! counter only counts on the thread that turned it on.

use abq_bench::agent::{make_agent, Agent, AgentConfig, AgentKind};
use abq_bench::env::{self, Env, ModelSource};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

fn note() {
    // try_with: the allocator may run while thread-locals are being torn down.
    if COUNTING.try_with(|c| c.get()).unwrap_or(false) {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    }
}

// SAFETY: forwards every call to the system allocator unchanged; counting touches only an
// atomic and a const-initialised thread-local, neither of which allocates.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        System.alloc(layout)
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        System.alloc_zeroed(layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        System.realloc(ptr, layout, new_size)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `f` on this thread.
fn count<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    COUNTING.with(|c| c.set(true));
    let out = f();
    COUNTING.with(|c| c.set(false));
    (out, ALLOCATIONS.load(Ordering::Relaxed) - before)
}

/// The default config of `kind` with learning starting after `start` steps and a small
/// buffer (capacity does not change what a step does once it is allocated).
fn config(kind: AgentKind, start: usize) -> AgentConfig {
    let mut c = kind.default_config();
    let keys = c.replay_keys_mut();
    *keys.learning_start = start;
    *keys.buffer_size = 5000;
    c
}

/// The run loop's vectors, allocated before counting starts.
struct Buffers {
    obs: Vec<f32>,
    next: Vec<f32>,
    action: Vec<f64>,
    greedy: Vec<f64>,
}

/// Runs `steps` training steps (plus a greedy act every 10th step), resetting at episode
/// ends; returns the allocations inside act/step/observe/update and how many updates ran.
fn run_steps(
    env: &mut dyn Env,
    agent: &mut dyn Agent,
    rng: &mut ChaCha8Rng,
    steps: usize,
    b: &mut Buffers,
) -> (usize, usize) {
    let Buffers {
        obs,
        next,
        action,
        greedy,
    } = b;
    let (mut allocs, mut updates) = (0, 0);
    for t in 0..steps {
        let (out, n) = count(|| {
            if t % 10 == 0 {
                agent.act(obs, false, rng, greedy);
            }
            agent.act(obs, true, rng, action);
            let out = env.step(action).expect("env steps");
            for (d, &x) in next.iter_mut().zip(env.obs()) {
                *d = x as f32;
            }
            agent.observe(obs, action, out.reward, next, out.terminated);
            let loss = agent.update(rng).expect("update is finite");
            (out, loss)
        });
        allocs += n;
        updates += out.1.is_some() as usize;
        if out.0.terminated || out.0.truncated {
            agent.end_episode(agent.episodes_trained());
            let o = env.reset(None).expect("env resets");
            obs.iter_mut().zip(o).for_each(|(d, &x)| *d = x as f32);
        } else {
            std::mem::swap(obs, next);
        }
    }
    (allocs, updates)
}

#[test]
fn no_allocation_per_step_after_warm_up() {
    let mut envs = vec!["Pendulum-v1", "HalfCheetah-v4"];
    if cfg!(feature = "box2d") {
        envs.push("BipedalWalker-v3");
    }
    let mut failures = Vec::new();
    for id in envs {
        for kind in AgentKind::ALL {
            let mut env = env::make(id, &serde_json::Value::Null, &ModelSource::Embedded)
                .expect("env builds");
            let spec = env.spec().clone();
            let mut rng = ChaCha8Rng::seed_from_u64(5);
            let start = 100;
            let mut agent = make_agent(
                &config(kind, start),
                spec.obs_dim,
                &spec.action_low,
                &spec.action_high,
                &mut rng,
            )
            .expect("agent builds");
            let o = env.reset(Some(0)).expect("env resets");
            let mut b = Buffers {
                obs: o.iter().map(|&x| x as f32).collect(),
                next: vec![0.0f32; o.len()],
                action: vec![0.0; spec.action_dim()],
                greedy: vec![0.0; spec.action_dim()],
            };
            // Warm-up: past the start of learning and a few updates (lazy buffers, the
            // BLAS's own first-call set-up).
            let (_, warm_updates) =
                run_steps(env.as_mut(), agent.as_mut(), &mut rng, start + 50, &mut b);
            let (allocs, updates) = run_steps(env.as_mut(), agent.as_mut(), &mut rng, 300, &mut b);
            // One update per step (DecQN's default: one per 8 steps).
            assert!(
                warm_updates > 0 && updates >= 300 / 8,
                "{id} {kind}: {updates} updates"
            );
            if allocs > 0 {
                failures.push(format!("{id} {kind}: {allocs} allocations in 300 steps"));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
