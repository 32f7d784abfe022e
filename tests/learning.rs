//! Learning checks (slow, `#[ignore]`d). Run them one at a time with
//! `cargo test --release --test learning -- --ignored --test-threads 1 --nocapture`.
//! Hyperparameters come from `experiments/learning-*.yaml`.

use abq_bench::agent::{run_agent_bench, AgentBenchOptions};

#[test]
#[ignore]
fn agent_bench_report() {
    let r = run_agent_bench(&AgentBenchOptions::default()).expect("bench runs");
    println!("{r}");
    println!("{}", serde_json::to_string_pretty(&r).expect("serialises"));
    assert!(r
        .entries
        .iter()
        .all(|e| e.updates_per_s > 0.0 && e.flops_per_update > 0.0));
}
