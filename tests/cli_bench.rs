//! `abq-bench bench agent` end to end: a tiny run whose JSON must say where an update's time
//! goes and what bounds it.

mod common;

#[test]
fn bench_agent_json_says_where_an_update_goes_and_its_ceiling() {
    let o = common::run(&[
        "bench",
        "agent",
        "--agent",
        "abq",
        "--agent",
        "td3",
        "--shape",
        "halfcheetah",
        "--updates",
        "6",
        "--reps",
        "1",
        "--warmup",
        "2",
        "--acts",
        "5",
        "--gemm-size",
        "128",
        "--td3-train-steps",
        "0",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", common::text(&o));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let entries = r["entries"].as_array().unwrap();
    assert_eq!(entries.len(), 2);
    for e in entries {
        let p = &e["phases"];
        let f = |k: &str| p[k].as_f64().unwrap_or_else(|| panic!("{k} in {p}"));
        let shares = ["gemm", "adam", "gather", "target", "other"].map(f);
        assert!((shares.iter().sum::<f64>() - 1.0).abs() < 1e-9, "{p}");
        // The products, Adam and the gather all take time; "other" is what is left.
        assert!(shares[..3].iter().all(|&s| s > 0.0 && s < 1.0), "{p}");
        assert!(shares[4] >= 0.0, "{p}");
        for k in [
            "gemm_gflops",
            "products_alone_gflops",
            "adam_ms",
            "adam_floor_ms",
            "ceiling_gflops",
        ] {
            assert!(f(k) > 0.0 && f(k).is_finite(), "{k}: {p}");
        }
        // The ceiling adds Adam's floor to the products alone, so it is below their rate.
        assert!(f("ceiling_gflops") < f("products_alone_gflops"), "{p}");
        let large = e["large_gemm_gflops_here"].as_f64().unwrap();
        assert!((f("ceiling_fraction_of_large_gemm") - f("ceiling_gflops") / large).abs() < 1e-9);
        // The entry's rate against its ceiling, and both against the CPU's own peak.
        let gflops = e["gflops"].as_f64().unwrap();
        let of_ceiling = e["fraction_of_ceiling"].as_f64().unwrap();
        assert!(
            (of_ceiling - gflops / f("ceiling_gflops")).abs() < 1e-9,
            "{e}"
        );
        if cfg!(target_arch = "x86_64") {
            let peak = r["machine"]["fma_peak"]["gflops"].as_f64().unwrap();
            let of_peak = e["fraction_of_cpu_peak"].as_f64().unwrap();
            assert!((of_peak - gflops / peak).abs() < 1e-9, "{e}");
            let c = f("ceiling_fraction_of_cpu_peak");
            assert!((c - f("ceiling_gflops") / peak).abs() < 1e-9, "{p}");
        }
    }
    let text = common::run(&[
        "bench",
        "agent",
        "--agent",
        "ddpg",
        "--shape",
        "halfcheetah",
        "--updates",
        "3",
        "--reps",
        "1",
        "--warmup",
        "1",
        "--acts",
        "2",
        "--gemm-size",
        "64",
        "--td3-train-steps",
        "0",
    ]);
    assert_eq!(text.status.code(), Some(0), "{}", common::text(&text));
    let out = String::from_utf8_lossy(&text.stdout);
    assert!(out.contains("| of CPU peak | of ceiling |"), "{out}");
    if cfg!(target_arch = "x86_64") {
        assert!(out.contains("CPU f32 multiply-add peak: "), "{out}");
    }
    // TD3 steps its target nets by Polyak every other update: that time is charged too.
    assert!(entries[1]["phases"]["target"].as_f64().unwrap() > 0.0);
}
