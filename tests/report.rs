//! Report, plots and check over synthetic result folders written with `results`' writers.

use abq_bench::report::{
    self, aggregate_plot_names, baseline_from, build_table, check, render, write_plots, Baseline,
    BaselineEntry, CellState, CheckOptions, Format, Kind, NormEntry, Normalization, OrderVerdict,
    PaperOrder, ReportError, ReportOptions, Table, Verdict,
};
use abq_bench::results::{
    job_dir, scan, to_csv, write_atomic, Failure, JobEntry, JobStatus, Summary, TestRow, TrainRow,
};
use std::path::Path;

fn summary(env: &str, algo: &str, seed: u64, test_mean: f64) -> Summary {
    Summary {
        env: env.into(),
        algo: algo.into(),
        kind: None,
        seed,
        train_episodes: 3,
        env_steps: 30,
        test_returns: vec![test_mean - 1.0, test_mean + 1.0],
        test_mean,
        test_std: 1.0,
        wall_seconds: 1.0,
        abq_bench_version: "0.1.0".into(),
        mujoco_version: "2.2.2".into(),
        blas: None,
        config_hash: "abc".into(),
        other_builds: vec![],
    }
}

/// A training curve rising from `start` by `slope` per episode, with a deterministic wiggle.
fn curve(episodes: usize, start: f64, slope: f64, seed: u64) -> Vec<TrainRow> {
    let mut steps = 0;
    (0..episodes)
        .map(|i| {
            let length = 50 + ((i as u64 * 7 + seed * 13) % 50) as usize;
            steps += length as u64;
            let wiggle =
                (((i as u64 * 2654435761 + seed * 97) % 1000) as f64 / 1000.0 - 0.5) * 40.0;
            TrainRow {
                episode: i,
                env_steps: steps,
                ret: start + slope * i as f64 + wiggle,
                length,
                exploration: 1.0 / (1.0 + i as f64),
                loss: (i > 0).then_some(0.5),
                wall_seconds: i as f64 * 0.01,
                mean_q: None,
                metrics: Vec::new(),
            }
        })
        .collect()
}

fn write_done(root: &Path, env: &str, algo: &str, seed: u64, test_mean: f64, train: &[TrainRow]) {
    write_done_kind(root, env, algo, seed, test_mean, train, None);
}

fn write_done_kind(
    root: &Path,
    env: &str,
    algo: &str,
    seed: u64,
    test_mean: f64,
    train: &[TrainRow],
    kind: Option<&str>,
) {
    let dir = job_dir(root, env, algo, seed);
    write_atomic(&dir.join("train.csv"), &to_csv(train)).unwrap();
    let mut s = summary(env, algo, seed, test_mean);
    s.kind = kind.map(|k| abq_bench::agent::AgentKind::parse(k).expect("a kind name"));
    let tests: Vec<TestRow> = s
        .test_returns
        .iter()
        .enumerate()
        .map(|(episode, &ret)| TestRow {
            episode,
            ret,
            length: 10,
        })
        .collect();
    write_atomic(&dir.join("test.csv"), &to_csv(&tests)).unwrap();
    write_atomic(
        &dir.join("summary.json"),
        &serde_json::to_vec_pretty(&s).unwrap(),
    )
    .unwrap();
}

fn write_failed(root: &Path, env: &str, algo: &str, seed: u64, error: &str) {
    let dir = job_dir(root, env, algo, seed);
    let f = Failure {
        env: env.into(),
        algo: algo.into(),
        seed,
        error: error.into(),
        episode: Some(12),
        config_hash: "abc".into(),
    };
    write_atomic(
        &dir.join("failure.json"),
        &serde_json::to_vec_pretty(&f).unwrap(),
    )
    .unwrap();
}

fn write_unfinished(root: &Path, env: &str, algo: &str, seed: u64) {
    let dir = job_dir(root, env, algo, seed);
    write_atomic(&dir.join("train.csv"), &to_csv(&curve(2, 0.0, 1.0, seed))).unwrap();
}

/// HalfCheetah: abq 100/110/120, bdq 90/100, ddpg 50, td3 failed, ppo 60.
/// Ant: abq 10, bdq unfinished, td3 200. Pendulum: abq -150, bdq -160.
fn sample_results(root: &Path) {
    let c = curve(5, 0.0, 1.0, 0);
    for (seed, m) in [(0, 100.0), (1, 110.0), (2, 120.0)] {
        write_done(root, "HalfCheetah-v4", "abq", seed, m, &c);
    }
    for (seed, m) in [(0, 90.0), (1, 100.0)] {
        write_done(root, "HalfCheetah-v4", "bdq", seed, m, &c);
    }
    write_done(root, "HalfCheetah-v4", "ddpg", 0, 50.0, &c);
    write_failed(root, "HalfCheetah-v4", "td3", 0, "NaN in the critic");
    write_done(root, "HalfCheetah-v4", "ppo", 0, 60.0, &c);
    write_done(root, "Ant-v4", "abq", 0, 10.0, &c);
    write_unfinished(root, "Ant-v4", "bdq", 0);
    write_done(root, "Ant-v4", "td3", 0, 200.0, &c);
    write_done(root, "Pendulum-v1", "abq", 0, -150.0, &c);
    write_done(root, "Pendulum-v1", "bdq", 0, -160.0, &c);
}

fn opts(format: Format, paper: bool) -> ReportOptions {
    ReportOptions {
        format,
        paper,
        ..ReportOptions::default()
    }
}

fn norm_entry(env: &str, random: f64, reference: f64) -> NormEntry {
    NormEntry {
        env: env.into(),
        random,
        random_std: 1.0,
        random_episodes: 10,
        reference: Some(reference),
        reference_source: Some("test".into()),
    }
}

/// Round numbers: Pendulum 0 = -1000, 1 = 0; HalfCheetah 0 = 0, 1 = 1000; nothing for Ant.
fn test_norm() -> Normalization {
    Normalization {
        random_command: "test".into(),
        random_policy: "test".into(),
        envs: vec![
            norm_entry("Pendulum-v1", -1000.0, 0.0),
            norm_entry("HalfCheetah-v4", 0.0, 1000.0),
        ],
    }
}

/// The table with rliable's percentile bootstrap (`report --intervals rliable`): the
/// tests written against the bootstrap's behaviour read it by name.
fn rliable_table(jobs: &[JobEntry], norm: &Normalization) -> Table {
    report::build_table_with(
        jobs,
        norm,
        &report::Intervals {
            method: report::IntervalMethod::Rliable,
            bootstrap: report::Bootstrap::default(),
        },
    )
}

fn sample_table() -> (tempfile::TempDir, Vec<JobEntry>, Table) {
    let dir = tempfile::tempdir().unwrap();
    sample_results(dir.path());
    let jobs = scan(dir.path()).unwrap();
    let table = rliable_table(&jobs, &test_norm());
    (dir, jobs, table)
}

#[test]
fn table_layout_statistics_and_ranks() {
    let (_dir, _jobs, t) = sample_table();
    assert_eq!(t.algo_names(), ["abq", "bdq", "ddpg", "td3", "ppo"]);
    // No kind recorded in these summaries: the four kind names are their own kind.
    let kinds: Vec<Option<Kind>> = t.algos.iter().map(|c| c.kind).collect();
    assert_eq!(
        kinds,
        [
            Some(Kind::Abq),
            Some(Kind::Bdq),
            Some(Kind::Ddpg),
            Some(Kind::Td3),
            None
        ]
    );
    let envs: Vec<&str> = t.rows.iter().map(|r| r.env.as_str()).collect();
    assert_eq!(envs, ["Pendulum-v1", "HalfCheetah-v4", "Ant-v4"]);

    let abq = t.cell("HalfCheetah-v4", "abq").unwrap();
    assert_eq!(abq.seeds, [0, 1, 2]);
    assert_eq!(abq.mean, Some(110.0));
    assert!((abq.std.unwrap() - 10.0).abs() < 1e-12);
    // Seeds 100/110/120, episodes at ±1: all three draws of seed 0 have probability
    // 1/27 > 2.5%, so the lower end is a resample of seed 0's episodes alone (99..101).
    let [lo, hi] = abq.ci95.unwrap();
    assert!(
        (99.0..=101.0).contains(&lo) && (119.0..=121.0).contains(&hi),
        "{lo} {hi}"
    );
    // IQM of the six episodes 99, 101, 109, 111, 119, 121: one cut each end.
    assert_eq!(abq.iqm, Some(110.0));
    assert_eq!(abq.test_episodes, 6);
    assert_eq!(abq.rank, Some(1));
    let bdq = t.cell("HalfCheetah-v4", "bdq").unwrap();
    assert_eq!((bdq.mean, bdq.rank), (Some(95.0), Some(2)));
    // One seed: no spread, no interval.
    let ddpg = t.cell("HalfCheetah-v4", "ddpg").unwrap();
    assert_eq!((ddpg.std, ddpg.ci95, ddpg.rank), (None, None, None));
    assert_eq!((ddpg.iqm, ddpg.iqm_ci95), (Some(50.0), None));
    assert_eq!(
        t.cell("HalfCheetah-v4", "td3").unwrap().state(),
        CellState::Failed
    );
    assert_eq!(t.cell("Ant-v4", "bdq").unwrap().state(), CellState::Missing);
    assert_eq!(t.cell("Ant-v4", "bdq").unwrap().unfinished, 1);
    assert_eq!(t.cell("Ant-v4", "td3").unwrap().rank, Some(1));
    assert_eq!(t.cell("Ant-v4", "abq").unwrap().rank, Some(2));

    assert_eq!(t.abq_vs_bdq, [["abq".to_string(), "bdq".to_string()]]);
    let hc = t.row("HalfCheetah-v4").unwrap();
    let p = hc.abq_vs_bdq_percent[0].unwrap();
    assert!((p - 15.0 / 95.0 * 100.0).abs() < 1e-9, "{p}");
    assert_eq!(t.row("Ant-v4").unwrap().abq_vs_bdq_percent, [None]);
    // Negative returns: -150 vs -160 is ABQ better by 6.25%.
    assert_eq!(
        t.row("Pendulum-v1").unwrap().abq_vs_bdq_percent,
        [Some(6.25)]
    );
    assert_eq!(t.failed.len(), 1);
    assert_eq!(t.unfinished.len(), 1);

    // No env has a finished run of all five columns: no aggregate, and each env says why.
    assert!(t.aggregate.envs.is_empty() && t.aggregate.algos.is_empty());
    let why: Vec<(&str, &str)> = t
        .aggregate
        .excluded
        .iter()
        .map(|e| (e.env.as_str(), e.reason.as_str()))
        .collect();
    assert_eq!(
        why,
        [
            ("Pendulum-v1", "no finished run of ddpg, td3, ppo"),
            ("HalfCheetah-v4", "no finished run of td3"),
            ("Ant-v4", "no random-policy score in the normalisation file"),
        ]
    );
    // P(X > Y) still compares every pair on the envs both ran: ABQ above BDQ on
    // HalfCheetah in 5 of 6 seed pairs (100 = 100 counts 1/2: 2 + 1.5 + 2 = 5.5 of 6)
    // and on Pendulum (-150 > -160), so (5.5/6 + 1) / 2.
    let abq_bdq = &t.improvement[0];
    assert_eq!((abq_bdq.x.as_str(), abq_bdq.y.as_str()), ("abq", "bdq"));
    assert_eq!(abq_bdq.envs, ["Pendulum-v1", "HalfCheetah-v4"]);
    assert!((abq_bdq.probability.value - (5.5 / 6.0 + 1.0) / 2.0).abs() < 1e-12);
    let abq_td3 = t.improvement_of("td3", "abq").unwrap();
    assert_eq!(
        abq_td3.value, 1.0,
        "Ant: td3 200 > abq 10, the only shared env"
    );
    // td3 finished only on Ant, where only abq also finished: no bdq/td3, ddpg/td3,
    // td3/ppo pair; the other 7 of the 10 pairs.
    assert_eq!(t.improvement.len(), 7);
    assert!(t.improvement_of("bdq", "td3").is_none());
}

#[test]
fn abq_vs_bdq_per_env_difference_and_probability_with_intervals() {
    let (_dir, _jobs, t) = sample_table();
    let hc = t.row("HalfCheetah-v4").unwrap().abq_vs_bdq_estimates[0]
        .clone()
        .unwrap();
    // ABQ 110 over seeds 100/110/120, BDQ 95 over 90/100 (episodes at ±1 each).
    assert!((hc.difference.value - 15.0).abs() < 1e-12);
    let [lo, hi] = hc.difference.ci95.unwrap();
    // Resampled ABQ means lie in [99, 121], BDQ's in [89, 101]; a 95% interval is inside
    // and, with ABQ ahead on most draws, not centred on 0.
    assert!(
        (-2.0..15.0).contains(&lo) && (15.0..=32.0).contains(&hi) && hi > 15.0,
        "{lo} {hi}"
    );
    // 100 > 90, 100 = 100 (1/2), 110 and 120 above both: 5.5 of 6 seed pairs.
    assert!((hc.probability.value - 5.5 / 6.0).abs() < 1e-12);
    let [plo, phi] = hc.probability.ci95.unwrap();
    assert!(
        (0.0..=1.0).contains(&plo) && plo <= 5.5 / 6.0 && phi == 1.0,
        "{plo} {phi}"
    );
    // One seed a side: a point, no interval.
    let pen = t.row("Pendulum-v1").unwrap().abq_vs_bdq_estimates[0]
        .clone()
        .unwrap();
    assert_eq!((pen.difference.value, pen.difference.ci95), (10.0, None));
    assert_eq!((pen.probability.value, pen.probability.ci95), (1.0, None));
    // BDQ unfinished on Ant: nothing to compare.
    assert_eq!(t.row("Ant-v4").unwrap().abq_vs_bdq_estimates, [None]);

    let md = render(&t, &opts(Format::Md, false));
    assert!(
        md.contains(
            "| ABQ vs BDQ | ABQ − BDQ | ABQ ahead by at most | Relative | P(ABQ > BDQ) | Seeds |\n"
        ),
        "{md}"
    );
    let row = md
        .lines()
        .find(|l| l.starts_with("| HalfCheetah-v4 | 15.0 ["))
        .unwrap_or_else(|| panic!("{md}"));
    assert!(row.contains("| +15.8% | 0.92 ["), "{row}");
    assert!(
        md.contains("| Pendulum-v1 | 10.0 | — | +6.2% | 1.00 | 1 v 1 (2 splits) |"),
        "{md}"
    );
    assert!(!md.contains("| Ant-v4 | -"), "{md}");
    assert!(md.contains("| over 2 envs | — | — | — | 0.96 ["), "{md}");
}

#[test]
fn markdown_marks_best_and_second_and_shows_failed_and_missing() {
    let (_dir, _jobs, t) = sample_table();
    let md = render(&t, &opts(Format::Md, false));
    let line = |env: &str| {
        md.lines()
            .find(|l| l.starts_with(&format!("| {env} |")))
            .unwrap_or_else(|| panic!("no row {env} in\n{md}"))
            .to_string()
    };
    assert!(md.starts_with("| Environment | ABQ | BDQ | DDPG | TD3 | ppo | ABQ vs BDQ |\n"));
    let hc: Vec<String> = line("HalfCheetah-v4")
        .split(" | ")
        .map(str::to_string)
        .collect();
    assert!(hc[1].starts_with("**110.0** ± 10.0 ["), "{}", hc[1]);
    assert!(hc[2].starts_with("<u>95.0</u> ± 7.1 ["), "{}", hc[2]);
    assert_eq!(hc[3], "50.0");
    assert_eq!(hc[4], "failed");
    assert_eq!(hc[5], "60.0");
    assert_eq!(hc[6], "+15.8% |");
    let ant: Vec<String> = line("Ant-v4").split(" | ").map(str::to_string).collect();
    assert_eq!(ant[1], "<u>10.0</u>");
    assert_eq!(ant[2], "— (1 unfinished)");
    assert_eq!(ant[3], "—");
    assert_eq!(ant[4], "**200.0**");
    assert!(line("Pendulum-v1").contains("**-150.0**"));
    assert!(line("Pendulum-v1").contains("<u>-160.0</u>"));
    assert!(md.contains("Failed jobs (1):\n- HalfCheetah-v4/td3/seed-0 (training episode 12): NaN in the critic"), "{md}");
    assert!(
        md.contains("Unfinished jobs (1):\n- Ant-v4/bdq/seed-0"),
        "{md}"
    );
    assert!(!md.contains("7476.495"), "paper numbers only with --paper");
    // Deterministic, bootstrap included.
    assert_eq!(
        md,
        render(
            &rliable_table(&scan(_dir.path()).unwrap(), &test_norm()),
            &opts(Format::Md, false)
        )
    );
}

#[test]
fn latex_csv_and_json() {
    let (_dir, _jobs, t) = sample_table();
    let tex = render(&t, &opts(Format::Latex, false));
    assert!(tex.contains("\\begin{tabular}{lrrrrrr}"), "{tex}");
    assert!(tex.contains("\\toprule\nEnvironment & ABQ & BDQ & DDPG & TD3 & ppo & ABQ vs BDQ \\\\"));
    let hc = tex
        .lines()
        .find(|l| l.starts_with("HalfCheetah-v4 &"))
        .unwrap();
    assert!(
        hc.contains("\\textbf{110.0} {\\scriptsize $\\pm$ 10.0 ["),
        "{hc}"
    );
    assert!(hc.contains("\\underline{95.0}"), "{hc}");
    assert!(hc.contains(" & failed & "), "{hc}");
    assert!(hc.ends_with("+15.8\\% \\\\"), "{hc}");
    assert!(tex.contains("\\bottomrule\n\\end{tabular}\n"));

    let csv_text = render(&t, &opts(Format::Csv, false));
    let mut r = csv::Reader::from_reader(csv_text.as_bytes());
    let header = r.headers().unwrap().clone();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let rows: Vec<csv::StringRecord> = r.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 3);
    let hc = rows.iter().find(|r| &r[0] == "HalfCheetah-v4").unwrap();
    assert_eq!(&hc[col("abq_mean")], "110");
    assert_eq!(&hc[col("abq_rank")], "1");
    assert_eq!(&hc[col("abq_seeds")], "3");
    assert_eq!(&hc[col("td3_mean")], "");
    assert_eq!(&hc[col("td3_failed")], "1");
    assert!(hc[col("abq_vs_bdq_percent")].starts_with("15.78"));

    let json = render(&t, &opts(Format::Json, false));
    let back: Table = serde_json::from_str(&json).unwrap();
    assert_eq!(back, t.clone().without_paper());
    let with_paper: Table = serde_json::from_str(&render(&t, &opts(Format::Json, true))).unwrap();
    assert_eq!(with_paper, t);
}

#[test]
fn paper_numbers_beside_ours() {
    let dir = tempfile::tempdir().unwrap();
    let c = curve(3, 0.0, 1.0, 0);
    for env in ["HalfCheetah-v4", "Ant-v4", "Humanoid-v4"] {
        for (algo, m) in [("abq", 1.0), ("bdq", 2.0), ("ddpg", 3.0), ("td3", 4.0)] {
            write_done(dir.path(), env, algo, 0, m, &c);
        }
    }
    let t = rliable_table(&scan(dir.path()).unwrap(), &test_norm());
    let md = render(&t, &opts(Format::Md, true));
    assert!(md.starts_with(
        "| Environment | ABQ | ABQ (paper) | BDQ | BDQ (paper) | DDPG | DDPG (paper) | TD3 | \
         TD3 (paper) | ABQ vs BDQ | ABQ vs BDQ (paper) |\n"
    ));
    let row = |env: &str| {
        md.lines()
            .find(|l| l.starts_with(&format!("| {env} |")))
            .unwrap()
    };
    // Ours ranked among ours (TD3 best, DDPG second); the paper's numbers plain, so no
    // row has two bold values.
    assert_eq!(
        row("HalfCheetah-v4"),
        "| HalfCheetah-v4 | 1.0 | 7476.495 | 2.0 | 7225.685 | <u>3.0</u> | 5479.486 | \
         **4.0** | 2327.695 | -50.0% | +3.5% |"
    );
    assert!(row("Ant-v4").contains("| 2616.607 |"));
    assert!(row("Ant-v4").contains("| 4702.530 |"));
    assert!(row("Ant-v4").ends_with("| +171.2% |"));
    assert!(row("Humanoid-v4").contains("| 415.080 |"));
    assert!(row("Humanoid-v4").ends_with("| +84.1% |"));
    for env in ["HalfCheetah-v4", "Ant-v4", "Humanoid-v4"] {
        assert_eq!(row(env).matches("**").count(), 2, "{}", row(env));
    }
    assert!(md.contains("Table 2 (published numbers)"));
    let tex = render(&t, &opts(Format::Latex, true));
    assert!(
        tex.contains("& 7476.495 &") && tex.contains("& 7225.685 &"),
        "{tex}"
    );
    assert!(!tex.contains("\\textbf{7476.495}"), "{tex}");
    assert!(tex.contains("\\textbf{4.0}") && tex.contains("\\underline{3.0}"));
    assert!(tex.contains("+171.2\\%"), "{tex}");
    let csv_text = render(&t, &opts(Format::Csv, true));
    assert!(
        csv_text.lines().next().unwrap().contains(",abq_paper,"),
        "{csv_text}"
    );
}

/// Two ABQ variants (one named like its kind, one not), a BDQ from an old results folder
/// (summary without `kind`, kind in config.yaml), on two envs with round normalisation.
/// Seed means, normalised: abq and abq-lr3e-4 Pendulum 0.5 0.6 0.7 0.8, HalfCheetah
/// 0.9 1.0 1.1 1.2; bdq-old 0.1 0.2 0.3 0.4 on both.
fn variants_results(root: &Path) {
    let c = curve(5, 0.0, 1.0, 0);
    for seed in 0..4u64 {
        let k = seed as f64;
        for algo in ["abq", "abq-lr3e-4"] {
            write_done_kind(
                root,
                "Pendulum-v1",
                algo,
                seed,
                -500.0 + 100.0 * k,
                &c,
                Some("abq"),
            );
            write_done_kind(
                root,
                "HalfCheetah-v4",
                algo,
                seed,
                900.0 + 100.0 * k,
                &c,
                Some("abq"),
            );
        }
        write_done_kind(
            root,
            "Pendulum-v1",
            "bdq-old",
            seed,
            -900.0 + 100.0 * k,
            &c,
            None,
        );
        write_done_kind(
            root,
            "HalfCheetah-v4",
            "bdq-old",
            seed,
            100.0 + 100.0 * k,
            &c,
            None,
        );
        for env in ["Pendulum-v1", "HalfCheetah-v4"] {
            let dir = job_dir(root, env, "bdq-old", seed);
            std::fs::write(
                dir.join("config.yaml"),
                format!("experiment: old\nenv: {env}\nenv_kwargs: null\nalgo: bdq-old\nagent:\n  kind: bdq\n  bins: 25\nseed: {seed}\n"),
            )
            .unwrap();
        }
    }
}

#[test]
fn kinds_not_names_decide_the_comparisons() {
    let dir = tempfile::tempdir().unwrap();
    variants_results(dir.path());
    let t = rliable_table(&scan(dir.path()).unwrap(), &test_norm());
    assert_eq!(t.algo_names(), ["abq", "abq-lr3e-4", "bdq-old"]);
    assert_eq!(t.algos[2].kind, Some(Kind::Bdq), "from config.yaml");
    assert_eq!(
        t.abq_vs_bdq,
        [
            ["abq".to_string(), "bdq-old".to_string()],
            ["abq-lr3e-4".to_string(), "bdq-old".to_string()]
        ]
    );
    // HalfCheetah: 1050 vs 250 -> +320%; Pendulum: -350 vs -750 -> +53.3%.
    let hc = t.row("HalfCheetah-v4").unwrap();
    assert_eq!(hc.abq_vs_bdq_percent, [Some(320.0), Some(320.0)]);
    let md = render(&t, &opts(Format::Md, true));
    assert!(
        md.starts_with(
            "| Environment | ABQ | abq-lr3e-4 | ABQ (paper) | bdq-old | BDQ (paper) | \
             ABQ vs bdq-old | abq-lr3e-4 vs bdq-old | ABQ vs BDQ (paper) |\n"
        ),
        "{md}"
    );
    assert!(md.contains("| +53.3% | +53.3% |"), "{md}");
    // P(X > Y): the ABQ-kind vs BDQ-kind pairs first; dominated 1, identical 1/2.
    let pairs: Vec<(&str, &str)> = t
        .improvement
        .iter()
        .map(|i| (i.x.as_str(), i.y.as_str()))
        .collect();
    assert_eq!(
        pairs,
        [
            ("abq", "bdq-old"),
            ("abq-lr3e-4", "bdq-old"),
            ("abq", "abq-lr3e-4")
        ]
    );
    let p = |i: usize| t.improvement[i].probability;
    assert_eq!((p(0).value, p(0).ci95), (1.0, Some([1.0, 1.0])));
    assert_eq!(p(2).value, 0.5);
    let [lo, hi] = p(2).ci95.unwrap();
    assert!(lo < 0.5 && hi > 0.5, "{lo} {hi}");
    assert!(
        md.contains("| ABQ > bdq-old | 1.00 [1.00, 1.00] | Pendulum-v1, HalfCheetah-v4 |"),
        "{md}"
    );
    assert!(md.contains("Reading: beat the random policy"), "{md}");
    assert!(
        md.contains("P(ABQ > bdq-old) = 1.00 [1.00, 1.00] over 2 envs."),
        "{md}"
    );
}

#[test]
fn aggregates_of_normalised_scores_by_hand() {
    let dir = tempfile::tempdir().unwrap();
    variants_results(dir.path());
    let t = rliable_table(&scan(dir.path()).unwrap(), &test_norm());
    let agg = &t.aggregate;
    assert_eq!(agg.envs, ["Pendulum-v1", "HalfCheetah-v4"]);
    assert!(agg.excluded.is_empty());
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    let abq = t.aggregate_of("abq").unwrap();
    assert!(close(abq.scores[0][0], 0.5) && close(abq.scores[1][3], 1.2));
    // Pooled 0.5 .. 1.2 (8 runs): IQM = mean(0.7, 0.8, 0.9, 1.0) = 0.85; env means 0.65
    // and 1.05: mean 0.85, median 0.85; gaps 0.5 0.4 0.3 0.2 0.1 0 0 0: 0.1875.
    assert!(close(abq.iqm.value, 0.85), "{:?}", abq.iqm);
    assert!(close(abq.mean.value, 0.85) && close(abq.median.value, 0.85));
    assert!(close(abq.optimality_gap.value, 0.1875));
    let bdq = t.aggregate_of("bdq-old").unwrap();
    // 0.1 0.1 0.2 0.2 0.3 0.3 0.4 0.4: IQM 0.25, mean 0.25, gap 0.75.
    assert!(close(bdq.iqm.value, 0.25) && close(bdq.mean.value, 0.25));
    assert!(close(bdq.optimality_gap.value, 0.75));
    for e in [abq.iqm, abq.mean, abq.median, abq.optimality_gap] {
        let [lo, hi] = e.ci95.unwrap();
        assert!(lo < e.value && e.value < hi, "{e:?}");
    }
    // Stratified: each env keeps its four runs, so the IQM's interval stays inside the
    // range of what a resample can give (at least two 0.5..0.8 and two 0.9..1.2 runs kept).
    let [lo, hi] = abq.iqm.ci95.unwrap();
    assert!(lo >= 0.6 && hi <= 1.1, "{lo} {hi}");
    // Profiles: fraction of the 8 runs strictly above tau.
    let at = |a: &abq_bench::report::AlgoAggregate, tau: f64| {
        let i = agg
            .profile_taus
            .iter()
            .position(|t| close(*t, tau))
            .unwrap();
        a.profile[i]
    };
    assert_eq!(agg.profile_taus.len(), 101);
    assert!(close(agg.profile_taus[0], 0.0) && close(agg.profile_taus[100], 1.2));
    assert_eq!(at(abq, 0.0), 1.0);
    assert_eq!(at(bdq, 0.0), 1.0);
    assert_eq!(at(bdq, 0.396), 2.0 / 8.0);
    assert_eq!(at(abq, 1.2), 0.0);
    assert!(abq.profile_ci95.is_some());
    // Every statistic is in the JSON.
    let json: serde_json::Value =
        serde_json::from_str(&render(&t, &opts(Format::Json, false))).unwrap();
    let a = &json["aggregate"]["algos"][0];
    assert_eq!(a["algo"], "abq");
    for key in ["iqm", "mean", "median", "optimality_gap"] {
        assert!(
            a[key]["value"].is_number() && a[key]["ci95"][1].is_number(),
            "{key}: {a}"
        );
    }
    assert_eq!(a["profile"].as_array().unwrap().len(), 101);
    assert_eq!(json["improvement"][0]["probability"]["value"], 1.0);
    assert_eq!(json["bootstrap"]["resamples"], 2000);
    assert!(json["rows"][0]["cells"][0]["iqm_ci95"][0].is_number());
    assert_eq!(json["rows"][0]["normalization"]["random"], -1000.0);
    assert_eq!(json["algos"][2]["kind"], "bdq");
    let md = render(&t, &opts(Format::Md, false));
    assert!(md.contains("| ABQ | 0.850 ["), "{md}");
    assert!(md.contains("2000 resamples"), "{md}");
    let tex = render(&t, &opts(Format::Latex, false));
    assert!(
        tex.contains("Algorithm & IQM & Mean & Median & Optimality gap"),
        "{tex}"
    );
}

#[test]
fn non_default_kwargs_and_missing_references_leave_envs_out() {
    let dir = tempfile::tempdir().unwrap();
    variants_results(dir.path());
    // One HalfCheetah job made with other kwargs: the env's scores are not comparable
    // with the default-kwargs random and reference scores.
    let cfg = job_dir(dir.path(), "HalfCheetah-v4", "bdq-old", 0).join("config.yaml");
    let text = std::fs::read_to_string(&cfg).unwrap();
    std::fs::write(
        &cfg,
        text.replace("env_kwargs: null", "env_kwargs: {ctrl_cost_weight: 0.5}"),
    )
    .unwrap();
    let mut norm = test_norm();
    norm.envs[0].reference = None;
    let t = rliable_table(&scan(dir.path()).unwrap(), &norm);
    assert!(t.aggregate.envs.is_empty());
    let reasons: Vec<&str> = t
        .aggregate
        .excluded
        .iter()
        .map(|e| e.reason.as_str())
        .collect();
    assert_eq!(
        reasons,
        [
            "no reference score in the normalisation file",
            "non-default env kwargs (the normalisation is for the defaults)"
        ]
    );
    let md = render(&t, &opts(Format::Md, false));
    assert!(md.contains("No aggregate over environments"), "{md}");
    assert!(
        md.contains("Not aggregated: HalfCheetah-v4: non-default env kwargs"),
        "{md}"
    );
}

fn png_pixels(path: &Path) -> image::RgbImage {
    let img = image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8();
    assert_eq!(img.dimensions(), (1000, 620));
    img
}

#[test]
fn plots_are_written_decode_and_have_text_and_curves() {
    let dir = tempfile::tempdir().unwrap();
    for seed in 0..2 {
        write_done(
            dir.path(),
            "Ant-v4",
            "abq",
            seed,
            1.0,
            &curve(400, 0.0, 2.0 + seed as f64, seed),
        );
        write_done(
            dir.path(),
            "Ant-v4",
            "bdq",
            seed,
            1.0,
            &curve(400, 100.0, 1.0 + 0.5 * seed as f64, seed),
        );
    }
    write_failed(dir.path(), "Ant-v4", "td3", 0, "boom");
    write_done(
        dir.path(),
        "Pendulum-v1",
        "ddpg",
        0,
        1.0,
        &curve(50, -1500.0, 20.0, 0),
    );
    let jobs = scan(dir.path()).unwrap();
    let table = rliable_table(&jobs, &test_norm());
    let out = dir.path().join("plots");
    let files = write_plots(dir.path(), &jobs, &table, &out, 100).unwrap();
    let names: Vec<String> = files
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    // No env has every column finished: no aggregate plots, but ABQ vs BDQ on Ant.
    assert_eq!(
        names,
        [
            "Pendulum-v1.png",
            "Pendulum-v1_steps.png",
            "Ant-v4.png",
            "Ant-v4_steps.png",
            "probability_of_improvement.png"
        ]
    );
    for f in &files[..4] {
        assert!(
            std::fs::metadata(f).unwrap().len() > 10_000,
            "{}",
            f.display()
        );
        let img = png_pixels(f);
        // The title (text) is drawn: dark pixels in the top band.
        let title_ink = (300..700)
            .flat_map(|x| (0..45).map(move |y| (x, y)))
            .filter(|&(x, y)| img.get_pixel(x, y).0.iter().all(|&c| c < 100))
            .count();
        assert!(
            title_ink > 100,
            "{}: no title text ({title_ink} px)",
            f.display()
        );
    }
    // Ant has ABQ's dark red and BDQ's dark blue moving averages, and their light colours.
    let ant = png_pixels(&out.join("Ant-v4.png"));
    let count = |rgb: [u8; 3]| ant.pixels().filter(|p| p.0 == rgb).count();
    assert!(count([214, 39, 40]) > 200, "dark ABQ");
    assert!(count([31, 119, 180]) > 200, "dark BDQ");
    assert!(count([241, 179, 180]) > 200, "light ABQ");
    assert_eq!(count([255, 127, 14]), 0, "failed TD3 is not drawn");
    // Two seeds: ABQ's interval is shaded (its colour at 22% over white), and so is
    // BDQ's; Pendulum's single DDPG seed has no band.
    let near = |img: &image::RgbImage, rgb: [i32; 3]| {
        img.pixels()
            .filter(|p| (0..3).all(|i| (p.0[i] as i32 - rgb[i]).abs() <= 2))
            .count()
    };
    let band = |c: [i32; 3]| c.map(|v| 255 + ((v - 255) as f64 * 0.22).round() as i32);
    let (abq_band, bdq_band) = (
        near(&ant, band([214, 39, 40])),
        near(&ant, band([31, 119, 180])),
    );
    let pendulum = png_pixels(&out.join("Pendulum-v1.png"));
    let ddpg_band = near(&pendulum, band([44, 160, 44]));
    // Measured: 44680 and 19950 pixels of band; 115 of the one-seed curve's antialiased
    // edges happen to have the band's colour.
    assert!(
        abq_band > 10_000 && bdq_band > 10_000,
        "{abq_band} {bdq_band}"
    );
    assert!(ddpg_band < 1000, "one seed, no band: {ddpg_band}");
    assert!(count([44, 160, 44]) == 0 && near(&pendulum, [44, 160, 44]) > 100);
}

#[test]
fn aggregate_plots_are_written() {
    let dir = tempfile::tempdir().unwrap();
    variants_results(dir.path());
    // Longer curves, so that the moving averages rise over the shared range of steps.
    for seed in 0..4u64 {
        for (env, algo, start, slope) in [
            ("Pendulum-v1", "abq", -1000.0, 3.0),
            ("Pendulum-v1", "abq-lr3e-4", -1000.0, 2.0),
            ("Pendulum-v1", "bdq-old", -1000.0, 1.0),
            ("HalfCheetah-v4", "abq", 0.0, 3.0),
            ("HalfCheetah-v4", "abq-lr3e-4", 0.0, 2.0),
            ("HalfCheetah-v4", "bdq-old", 0.0, 1.0),
        ] {
            let rows = curve(300, start, slope + 0.5 * seed as f64, seed);
            let p = job_dir(dir.path(), env, algo, seed).join("train.csv");
            write_atomic(&p, &to_csv(&rows)).unwrap();
        }
    }
    let jobs = scan(dir.path()).unwrap();
    let table = rliable_table(&jobs, &test_norm());
    let out = dir.path().join("plots");
    let files = write_plots(dir.path(), &jobs, &table, &out, 50).unwrap();
    assert_eq!(
        files.len(),
        4 + 4,
        "two envs x two plots, four aggregate plots"
    );
    for name in aggregate_plot_names() {
        let img = image::open(out.join(name)).unwrap().to_rgb8();
        // Coloured ink of ABQ's red, for every plot: lines, bars or bands.
        // Saturated ink (lines, bars, bands), not only the grey axes and text.
        let coloured = img
            .pixels()
            .filter(|p| p.0.iter().max().unwrap() - p.0.iter().min().unwrap() > 60)
            .count();
        assert!(coloured > 2000, "{name}: {coloured} coloured pixels");
    }
}

#[test]
fn plot_errors_name_the_file() {
    let dir = tempfile::tempdir().unwrap();
    write_done(dir.path(), "Ant-v4", "abq", 0, 1.0, &curve(3, 0.0, 1.0, 0));
    let train = job_dir(dir.path(), "Ant-v4", "abq", 0).join("train.csv");
    std::fs::write(&train, "episode,env_steps,return\n0,x,1\n").unwrap();
    let jobs = scan(dir.path()).unwrap();
    let table = rliable_table(&jobs, &test_norm());
    let e = write_plots(dir.path(), &jobs, &table, &dir.path().join("p"), 10)
        .unwrap_err()
        .to_string();
    assert!(e.contains("train.csv") && e.contains("corrupt"), "{e}");

    let dir = tempfile::tempdir().unwrap();
    write_failed(dir.path(), "Ant-v4", "abq", 0, "boom");
    let jobs = scan(dir.path()).unwrap();
    let table = rliable_table(&jobs, &test_norm());
    let e = write_plots(dir.path(), &jobs, &table, &dir.path().join("p"), 10).unwrap_err();
    assert!(matches!(e, ReportError::NothingToPlot { .. }), "{e}");
    // The report still has its table.
    let out = report::report(
        dir.path(),
        &ReportOptions {
            plots: Some(dir.path().join("p")),
            ..opts(Format::Md, false)
        },
    )
    .unwrap();
    assert!(out.plots.is_empty());
    assert!(out.text.contains("| Ant-v4 | failed |\n"), "{}", out.text);
    // Nor is an empty baseline written.
    let e = baseline_from(&jobs)
        .save(&dir.path().join("b.yaml"))
        .unwrap_err();
    assert!(e.to_string().contains("empty baseline"), "{e}");
    assert!(!dir.path().join("b.yaml").exists());
}

#[test]
fn report_runs_end_to_end() {
    let dir = tempfile::tempdir().unwrap();
    sample_results(dir.path());
    let plots = dir.path().join("plots");
    let out = report::report(
        dir.path(),
        &ReportOptions {
            plots: Some(plots.clone()),
            ..opts(Format::Md, false)
        },
    )
    .unwrap();
    assert!(out.text.contains("**110.0**"));
    // Three envs x two plots, and P(X > Y) (no env has every column for aggregates).
    assert_eq!(out.plots.len(), 7);
    assert!(plots.join("HalfCheetah-v4_steps.png").is_file());
    let e = report::report(&dir.path().join("nope"), &opts(Format::Md, false)).unwrap_err();
    assert!(e.to_string().contains("nope"), "{e}");
}

#[test]
fn check_passes_on_its_own_baseline_and_fails_on_a_higher_one() {
    let (dir, jobs, _t) = sample_table();
    let base = baseline_from(&jobs);
    // Failed and unfinished jobs have no test mean.
    assert_eq!(base.entries.len(), 11);
    let path = dir.path().join("baseline.yaml");
    base.save(&path).unwrap();
    let loaded = Baseline::load(&path).unwrap();
    assert_eq!(loaded, base);
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(
        text.contains("- env: Ant-v4\n  algo: abq\n  seed: 0\n  test_mean: 10.0\n"),
        "{text}"
    );

    // Own baseline: the failed td3 job still fails the gate (it is not in the baseline).
    let o = CheckOptions {
        rel_tol: 0.05,
        abs_tol: 1.0,
    };
    let r = check(&jobs, &base, &o);
    assert_eq!(r.count(Verdict::Ok), 11);
    assert_eq!(r.count(Verdict::Failed), 1);
    assert_eq!(r.count(Verdict::New), 1); // the unfinished Ant/bdq
    assert!(r.regressed());
    let done_only: Vec<JobEntry> = jobs
        .iter()
        .filter(|j| !matches!(j.status, JobStatus::Failed(_)))
        .cloned()
        .collect();
    let r = check(&done_only, &base, &o);
    assert!(!r.regressed(), "{}", r.render_table());

    // A baseline above ours by more than the tolerance regresses; within it, it does not.
    let mut higher = base.clone();
    for e in &mut higher.entries {
        if e.env == "HalfCheetah-v4" && e.algo == "abq" && e.seed == 0 {
            e.test_mean = 106.0; // ours 100, lowest ok 100.7
        }
        if e.env == "HalfCheetah-v4" && e.algo == "abq" && e.seed == 1 {
            e.test_mean = 115.0; // ours 110, lowest ok 109.25
        }
    }
    higher.entries.push(BaselineEntry {
        env: "Humanoid-v4".into(),
        algo: "abq".into(),
        seed: 0,
        test_mean: 5.0,
    });
    let r = check(&done_only, &higher, &o);
    let verdict = |env: &str, algo: &str, seed: u64| {
        r.rows
            .iter()
            .find(|row| row.env == env && row.algo == algo && row.seed == seed)
            .unwrap()
            .clone()
    };
    let row = verdict("HalfCheetah-v4", "abq", 0);
    assert_eq!(row.verdict, Verdict::Regressed);
    assert_eq!((row.ours, row.diff), (Some(100.0), Some(-6.0)));
    assert_eq!(verdict("HalfCheetah-v4", "abq", 1).verdict, Verdict::Ok);
    assert_eq!(verdict("Humanoid-v4", "abq", 0).verdict, Verdict::Missing);
    assert!(r.regressed());
    let table = r.render_table();
    assert!(table.lines().next().unwrap().starts_with("env "), "{table}");
    assert!(
        table.contains("REGRESSED") && table.contains("missing"),
        "{table}"
    );
    assert!(table.contains("-6.000"), "{table}");
    assert!(table.contains("FAIL"), "{table}");
    let json: serde_json::Value = serde_json::from_str(&r.to_json()).unwrap();
    assert_eq!(json["regressed"], true);
    assert_eq!(json["rows"][0]["verdict"], "ok");
    assert!(json["rows"]
        .as_array()
        .unwrap()
        .iter()
        .any(|row| row["verdict"] == "REGRESSED" && row["diff"] == -6.0));
}

#[test]
fn tolerance_edges_and_non_finite_results() {
    let o = CheckOptions {
        rel_tol: 0.05,
        abs_tol: 1.0,
    };
    assert_eq!(o.lowest_ok(100.0), 95.0);
    assert_eq!(o.lowest_ok(-200.0), -210.0);
    assert_eq!(o.lowest_ok(10.0), 9.0); // abs_tol wins
    let job = |mean: f64| JobEntry {
        env: "Ant-v4".into(),
        algo: "abq".into(),
        seed: 0,
        kind: Some(abq_bench::agent::AgentKind::Abq),
        env_kwargs: serde_json::Value::Null,
        dir: "unused".into(),
        status: JobStatus::Done(summary("Ant-v4", "abq", 0, mean)),
    };
    let base = Baseline {
        entries: vec![BaselineEntry {
            env: "Ant-v4".into(),
            algo: "abq".into(),
            seed: 0,
            test_mean: 100.0,
        }],
        min_effect: None,
        random: Default::default(),
    };
    let v = |mean: f64| check(&[job(mean)], &base, &o).rows[0].verdict;
    assert_eq!(v(95.0), Verdict::Ok);
    assert_eq!(v(94.999), Verdict::Regressed);
    assert_eq!(v(500.0), Verdict::Ok);
    assert_eq!(v(f64::NAN), Verdict::Regressed);
    assert_eq!(
        CheckOptions::new(-0.1, 0.0).unwrap_err().to_string(),
        "--rel-tol: expected a finite number >= 0, found -0.1"
    );
    assert!(CheckOptions::new(0.1, f64::NAN).is_err());
    assert_eq!(
        abq_bench::report::check_min_effect("--min-effect", 1e300)
            .unwrap_err()
            .to_string(),
        "--min-effect: expected a number from 0 to 100 (a normalised score: 0 the random policy, 1 the baseline's mean), found 1e300"
    );
}

#[test]
fn malformed_baselines_name_file_line_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let err = |p: &Path| Baseline::load(p).unwrap_err().to_string();

    let p = write(
        "typo.yaml",
        "- env: Ant-v4\n  algo: abq\n  seed: 0\n  test_mean: 1.5\n- env: Ant-v4\n  algo: bdq\n  seed: 0\n  tset_mean: 2\n",
    );
    let e = err(&p);
    assert!(e.contains("typo.yaml:8:") && e.contains("tset_mean"), "{e}");

    let p = write(
        "type.yaml",
        "- env: Ant-v4\n  algo: abq\n  seed: zero\n  test_mean: 1\n",
    );
    let e = err(&p);
    assert!(e.contains("type.yaml:3:") && e.contains("seed"), "{e}");

    let p = write("missing.yaml", "- env: Ant-v4\n  algo: abq\n  seed: 0\n");
    let e = err(&p);
    assert!(
        e.contains("missing.yaml:1:") && e.contains("test_mean"),
        "{e}"
    );

    let p = write("empty.yaml", "[]\n");
    assert!(err(&p).contains("no entries"), "{}", err(&p));

    let dup = "- {env: Ant-v4, algo: abq, seed: 0, test_mean: 1}\n";
    let p = write("dup.yaml", &format!("{dup}{dup}"));
    let e = err(&p);
    assert!(
        e.contains("dup.yaml") && e.contains("entry 2") && e.contains("duplicate"),
        "{e}"
    );

    let p = write(
        "nan.yaml",
        "- {env: Ant-v4, algo: abq, seed: 0, test_mean: .nan}\n",
    );
    assert!(err(&p).contains("finite"), "{}", err(&p));

    let e = err(&dir.path().join("absent.yaml"));
    assert!(e.contains("absent.yaml"), "{e}");

    // Integers are accepted as test means.
    let p = write(
        "int.yaml",
        "- {env: Ant-v4, algo: abq, seed: 0, test_mean: 100}\n",
    );
    assert_eq!(Baseline::load(&p).unwrap().entries[0].test_mean, 100.0);
}

#[test]
fn corrupt_result_folders_name_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let job = job_dir(dir.path(), "Ant-v4", "abq", 0);
    std::fs::create_dir_all(&job).unwrap();
    std::fs::write(job.join("failure.json"), b"{not json").unwrap();
    let e = report::report(dir.path(), &opts(Format::Md, false))
        .unwrap_err()
        .to_string();
    assert!(e.contains("failure.json") && e.contains("corrupt"), "{e}");
}

#[test]
fn the_figure_order_names_envs_the_registry_makes() {
    for id in abq_bench::report::FIGURE_ORDER {
        assert!(abq_bench::env::registry::family_of(id).is_some(), "{id}");
    }
}

/// Training rows with the given returns, one per episode.
fn rows_of(returns: &[f64]) -> Vec<TrainRow> {
    let mut c = curve(returns.len(), 0.0, 0.0, 0);
    for (r, v) in c.iter_mut().zip(returns) {
        r.ret = *v;
    }
    c
}

#[test]
fn learning_speed_is_the_area_under_each_seeds_training_curve() {
    let dir = tempfile::tempdir().unwrap();
    // Eight episodes: the first quarter is episodes 1-2. ABQ's seeds rise early (10 then
    // flat), BDQ's late (0 then 6); over the whole run ABQ is 1 ahead.
    let abq = [10.0, 10.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0];
    let bdq = [0.0, 0.0, 6.0, 6.0, 6.0, 6.0, 6.0, 6.0];
    for seed in 0..3u64 {
        let up = seed as f64;
        let shift = |c: &[f64]| c.iter().map(|v| v + up).collect::<Vec<f64>>();
        write_done(
            dir.path(),
            "Ant-v4",
            "abq",
            seed,
            1.0,
            &rows_of(&shift(&abq)),
        );
        write_done(
            dir.path(),
            "Ant-v4",
            "bdq",
            seed,
            1.0,
            &rows_of(&shift(&bdq)),
        );
    }
    // A run with no rows is left out; a longer run counts only its first episodes.
    write_done(dir.path(), "Ant-v4", "td3", 0, 1.0, &[]);
    write_done(dir.path(), "Ant-v4", "td3", 1, 1.0, &rows_of(&[2.0; 12]));
    // rliable's bootstrap, whose behaviour the intervals below are written against.
    let rliable = ReportOptions {
        intervals: report::IntervalMethod::Rliable,
        ..ReportOptions::default()
    };
    let out = report::report(dir.path(), &rliable).unwrap();
    let l = &out.table.learning;
    assert_eq!(l.rows.len(), 1);
    let [early, whole] = &l.rows[0].windows[..] else {
        panic!("{l:?}")
    };
    assert_eq!((early.episodes, whole.episodes), (2, 8));
    // Seeds 0, 1, 2 add 0, 1, 2: ABQ 10, 11, 12 early (mean 11), 5.5, 6.5, 7.5 overall.
    assert_eq!(early.seed_values[0], [10.0, 11.0, 12.0]);
    assert_eq!(early.seed_values[1], [0.0, 1.0, 2.0]);
    assert_eq!(early.seed_values[2], [2.0]);
    assert_eq!(whole.seed_values[0], [5.5, 6.5, 7.5]);
    assert_eq!(whole.seed_values[1], [4.5, 5.5, 6.5]);
    let abq_early = early.cells[0].unwrap();
    assert_eq!(abq_early.value, 11.0);
    let [lo, hi] = abq_early.ci95.unwrap();
    assert!(
        (10.0..11.0).contains(&lo) && hi > 11.0 && hi <= 12.0,
        "{lo} {hi}"
    );
    // One seed: a point.
    assert_eq!(early.cells[2].unwrap().ci95, None);
    // Early, every ABQ seed is above every BDQ seed: P = 1 in every resample.
    let p = early.abq_vs_bdq[0].as_ref().unwrap();
    assert_eq!(p.difference.value, 10.0);
    assert_eq!(p.probability.value, 1.0);
    assert_eq!(p.probability.ci95, Some([1.0, 1.0]));
    let [dlo, dhi] = p.difference.ci95.unwrap();
    assert!(
        dlo > 0.0 && dlo <= 10.0 && (10.0..=12.0).contains(&dhi),
        "{dlo} {dhi}"
    );
    // Over the whole run ABQ is 1 ahead; of the 9 seed pairs 6 favour ABQ, 2 tie (1/2
    // each), 1 favours BDQ: P = 7/9.
    let q = whole.abq_vs_bdq[0].as_ref().unwrap();
    assert!((q.difference.value - 1.0).abs() < 1e-12);
    assert!((q.probability.value - 7.0 / 9.0).abs() < 1e-12, "{q:?}");
    let over = l.over_envs[0][0].as_ref().unwrap();
    assert_eq!((over.envs.len(), over.probability.value), (1, 1.0));

    let md = &out.text;
    assert!(
        md.contains(
            "| Training return, first 25% | Episodes | ABQ | BDQ | TD3 | ABQ − BDQ | P(ABQ > BDQ) |\n"
        ),
        "{md}"
    );
    assert!(md.contains("| Ant-v4 | 1-2 | 11.0 ["), "{md}");
    assert!(md.contains("| 2.0 | 10.0 ["), "{md}");
    assert!(md.contains("| Ant-v4 | 1-8 | 6.5 ["), "{md}");
    assert!(
        md.contains("| over 1 envs | — | — | — | — | — | 1.00 [1.00, 1.00] |"),
        "{md}"
    );
    // The JSON carries it; a table built from test returns alone has none.
    assert!(render(&out.table, &opts(Format::Json, false)).contains("\"seed_values\""));
    let jobs = scan(dir.path()).unwrap();
    assert!(rliable_table(&jobs, &test_norm()).learning.rows.is_empty());
}

#[test]
fn the_order_the_papers_text_states_where_table_2_has_no_row() {
    // BipedalWalker is not in Table 2; its text says "DDPG performs the worst, but TD3
    // performs the best": five pairs, TD3 first, DDPG last, no ABQ-BDQ pair.
    let dir = tempfile::tempdir().unwrap();
    let c = curve(5, 0.0, 1.0, 0);
    let env = "BipedalWalker-v3";
    for (algo, means) in [
        ("abq", [100.0, 120.0]),
        ("bdq", [90.0, 110.0]),
        ("ddpg", [200.0, 220.0]),
        ("td3", [300.0, 320.0]),
    ] {
        for (seed, m) in means.into_iter().enumerate() {
            write_done(dir.path(), env, algo, seed as u64, m, &c);
        }
    }
    let t = rliable_table(&scan(dir.path()).unwrap(), &test_norm());
    let bw = &t.row(env).unwrap().paper_order;
    let pairs: Vec<(&str, &str, Option<f64>)> = bw
        .iter()
        .map(|o| (o.ahead.as_str(), o.behind.as_str(), o.paper_difference))
        .collect();
    assert_eq!(
        pairs,
        [
            ("abq", "ddpg", None),
            ("td3", "abq", None),
            ("bdq", "ddpg", None),
            ("td3", "bdq", None),
            ("td3", "ddpg", None)
        ]
    );
    // TD3 ahead of all: supported; the branching agents ahead of DDPG: reversed (DDPG
    // leads them by about 100 on both seeds).
    let verdicts: Vec<_> = bw.iter().map(|o| o.verdict().unwrap()).collect();
    use OrderVerdict::*;
    assert_eq!(
        verdicts,
        [Reversed, Supported, Reversed, Supported, Supported]
    );
    assert!(bw.iter().all(|o| o.paper_gap_inside().is_none()));
    let md = render(&t, &opts(Format::Md, true));
    assert!(
        md.contains("| BipedalWalker-v3 | ABQ > DDPG | in words | -100.0 ["),
        "{md}"
    );
    assert!(md.contains("BipedalWalker-v3: not in Table 2;"), "{md}");
    assert!(
        md.contains("\"DDPG performs the worst, but TD3 performs the best\""),
        "{md}"
    );
    assert!(t.without_paper().rows[0].paper_order.is_empty());
}

#[test]
fn the_papers_ordering_pair_by_pair() {
    let (_dir, _jobs, t) = sample_table();
    let hc = &t.row("HalfCheetah-v4").unwrap().paper_order;
    // The paper's HalfCheetah row: ABQ > BDQ > DDPG > TD3; ppo has no kind, so no pair.
    let pairs: Vec<(&str, &str)> = hc
        .iter()
        .map(|o| (o.ahead.as_str(), o.behind.as_str()))
        .collect();
    assert_eq!(
        pairs,
        [
            ("abq", "bdq"),
            ("abq", "ddpg"),
            ("abq", "td3"),
            ("bdq", "ddpg"),
            ("bdq", "td3"),
            ("ddpg", "td3")
        ]
    );
    assert!((hc[0].paper_difference.unwrap() - (7476.495 - 7225.685)).abs() < 1e-9);
    // ABQ 110 over three seeds, BDQ 95 over two: an interval, and the verdict follows it.
    let ours = hc[0].ours.unwrap();
    assert!((ours.value - 15.0).abs() < 1e-12);
    let [lo, _] = ours.ci95.unwrap();
    let expected = if lo > 0.0 {
        OrderVerdict::Supported
    } else {
        OrderVerdict::Undecided
    };
    assert_eq!(hc[0].verdict(), Some(expected));
    // The paper's gap (250.8) is far outside an interval around 15.
    assert_eq!(hc[0].paper_gap_inside(), Some(false));
    // DDPG has one seed (50): a point, in the paper's order; TD3 failed: nothing.
    assert_eq!(hc[1].ours.unwrap().value, 60.0);
    assert_eq!(hc[1].verdict(), Some(OrderVerdict::OneSeedSameOrder));
    assert_eq!(hc[1].paper_gap_inside(), None);
    assert_eq!((hc[2].ours, hc[2].verdict()), (None, None));
    // Ant: the paper has TD3 ahead of ABQ; ours (200 against 10) agrees.
    let ant = &t.row("Ant-v4").unwrap().paper_order;
    let td3_abq = ant.iter().find(|o| o.ahead == "td3" && o.behind == "abq");
    assert_eq!(
        td3_abq.unwrap().verdict(),
        Some(OrderVerdict::OneSeedSameOrder)
    );
    // Not in the paper's Table 2: no pairs.
    assert!(t.row("Pendulum-v1").unwrap().paper_order.is_empty());
    // Verdicts from the interval alone.
    let order = |value: f64, ci95: Option<[f64; 2]>| PaperOrder {
        ahead: "abq".into(),
        behind: "bdq".into(),
        paper_difference: Some(3.0),
        ours: Some(report::Estimate { value, ci95 }),
        upper95: ci95.map(|c| c[1]),
    };
    assert_eq!(
        order(-5.0, Some([-8.0, -2.0])).verdict(),
        Some(OrderVerdict::Reversed)
    );
    assert_eq!(
        order(5.0, Some([2.0, 8.0])).verdict(),
        Some(OrderVerdict::Supported)
    );
    assert_eq!(order(5.0, Some([2.0, 8.0])).paper_gap_inside(), Some(true));
    assert_eq!(
        order(-1.0, None).verdict(),
        Some(OrderVerdict::OneSeedReversed)
    );

    let md = render(&t, &opts(Format::Md, true));
    assert!(
        md.contains("| HalfCheetah-v4 | ABQ > DDPG | +1997.0 | 60.0 | one seed: same order | — |"),
        "{md}"
    );
    assert!(
        md.contains("| HalfCheetah-v4 | ABQ > TD3 | +5148.8 | — | — | — |"),
        "{md}"
    );
    assert!(!render(&t, &opts(Format::Md, false)).contains("The paper's order"));
    // A gap stated in words: the order's verdict, but nothing to hold against our interval.
    let words = PaperOrder {
        paper_difference: None,
        ..order(5.0, Some([2.0, 8.0]))
    };
    assert_eq!(words.verdict(), Some(OrderVerdict::Supported));
    assert_eq!(words.paper_gap_inside(), None);
    assert!(t
        .without_paper()
        .rows
        .iter()
        .all(|r| r.paper_order.is_empty()));
}

#[test]
fn four_formats_carry_the_same_abq_minus_bdq_numbers() {
    // HalfCheetah has three ABQ and two BDQ seeds: a difference with an interval, an
    // upper bound and P; Pendulum one seed a side: the difference and P alone.
    let dir = tempfile::tempdir().unwrap();
    sample_results(dir.path());
    let t = build_table(&scan(dir.path()).unwrap(), &test_norm());
    let json: Table = serde_json::from_str(&render(&t, &opts(Format::Json, false))).unwrap();
    let md = render(&t, &opts(Format::Md, false));
    let tex = render(&t, &opts(Format::Latex, false));
    let csv_text = render(&t, &opts(Format::Csv, false));
    let mut r = csv::Reader::from_reader(csv_text.as_bytes());
    let header = r.headers().unwrap().clone();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let rows: Vec<csv::StringRecord> = r.records().map(Result::unwrap).collect();
    let mut checked = 0;
    for row in &json.rows {
        let Some(e) = row.abq_vs_bdq_estimates[0].as_ref() else {
            continue;
        };
        let d = &e.difference;
        let mut text = format!("{:.1}", d.value);
        if let Some([lo, hi]) = d.ci95 {
            text.push_str(&format!(" [{lo:.1}, {hi:.1}]"));
        }
        // Markdown's pair table.
        let line = format!("| {} | {text} |", row.env);
        assert!(md.contains(&line), "{line}\n{md}");
        // LaTeX's pair tabular.
        let tex_line = tex
            .lines()
            .find(|l| l.starts_with(&format!("{} & {:.1}", row.env, d.value)))
            .unwrap_or_else(|| panic!("{}\n{tex}", row.env));
        if let Some([lo, hi]) = d.ci95 {
            assert!(
                tex_line.contains(&format!("[{lo:.1}, {hi:.1}]")),
                "{tex_line}"
            );
        }
        if let Some(u) = e.upper95 {
            assert!(tex_line.contains(&format!(" & {u:.1} & ")), "{tex_line}");
            assert!(md.contains(&format!("| {text} | {u:.1} |")), "{md}");
        }
        // CSV: the numbers at full precision.
        let rec = rows.iter().find(|r| r[0] == *row.env).unwrap();
        let f = |name: &str| rec[col(name)].parse::<f64>().ok();
        assert_eq!(f("abq_vs_bdq_diff"), Some(d.value));
        assert_eq!(f("abq_vs_bdq_diff_ci95_low"), d.ci95.map(|c| c[0]));
        assert_eq!(f("abq_vs_bdq_diff_ci95_high"), d.ci95.map(|c| c[1]));
        assert_eq!(f("abq_vs_bdq_diff_upper95"), e.upper95);
        assert_eq!(f("abq_vs_bdq_p"), Some(e.probability.value));
        checked += 1;
    }
    assert_eq!(checked, 2, "HalfCheetah and Pendulum");
    // The footnote names the calibrated methods in markdown and in LaTeX's comments.
    for text in [&md, &tex] {
        assert!(
            text.contains("Welch t over per-seed means, measured coverage"),
            "{text}"
        );
    }
}

#[test]
fn calibrated_intervals_are_t_intervals_and_no_point_at_separation() {
    let dir = tempfile::tempdir().unwrap();
    sample_results(dir.path());
    let t = build_table(&scan(dir.path()).unwrap(), &test_norm());
    assert_eq!(t.intervals, report::IntervalMethod::Calibrated);
    // ABQ's seed means 100, 110, 120: 110 ± t(0.975, 2) · 10 / √3 = 110 ± 24.84.
    let [lo, hi] = t.cell("HalfCheetah-v4", "abq").unwrap().ci95.unwrap();
    assert!(
        (lo - 85.16).abs() < 0.01 && (hi - 134.84).abs() < 0.01,
        "{lo} {hi}"
    );
    // The rliable table's interval is about the seeds' range: narrower.
    let r = rliable_table(&scan(dir.path()).unwrap(), &test_norm());
    let [rlo, rhi] = r.cell("HalfCheetah-v4", "abq").unwrap().ci95.unwrap();
    assert!(rhi - rlo < hi - lo, "{rlo} {rhi} vs {lo} {hi}");
    // ABQ − BDQ by Welch, its one-sided bound inside the two-sided interval.
    let e = t.row("HalfCheetah-v4").unwrap().abq_vs_bdq_estimates[0]
        .clone()
        .unwrap();
    let [dlo, dhi] = e.difference.ci95.unwrap();
    let up = e.upper95.unwrap();
    assert!(dlo < 15.0 && 15.0 < up && up < dhi, "{dlo} {up} {dhi}");
    assert_eq!(e.seeds, [3, 2]);
    // P(ABQ > BDQ) = 5.5/6 from 3 v 2 seeds: the score interval reaches far below it.
    let [plo, phi] = e.probability.ci95.unwrap();
    assert!(plo < 0.6 && phi <= 1.0 && phi > 5.5 / 6.0, "{plo} {phi}");
    let md = render(&t, &opts(Format::Md, false));
    assert!(md.contains("3 v 2 (10 splits)"), "{md}");
    assert!(
        md.contains("Newcombe score interval, measured coverage"),
        "{md}"
    );
}

/// "v [lo, hi]" at `d` decimals, as markdown prints an estimate.
fn md_estimate(value: f64, ci: Option<[f64; 2]>, d: usize) -> String {
    let mut s = format!("{value:.d$}");
    if let Some([lo, hi]) = ci {
        s.push_str(&format!(" [{lo:.d$}, {hi:.d$}]"));
    }
    s
}

/// "v {\scriptsize [lo, hi]}" at `d` decimals, as LaTeX prints an estimate.
fn tex_estimate(value: f64, ci: Option<[f64; 2]>, d: usize) -> String {
    let mut s = format!("{value:.d$}");
    if let Some([lo, hi]) = ci {
        s.push_str(&format!(" {{\\scriptsize [{lo:.d$}, {hi:.d$}]}}"));
    }
    s
}

#[test]
fn four_formats_carry_the_same_learning_speed_and_paper_order() {
    let dir = tempfile::tempdir().unwrap();
    sample_results(dir.path());
    // The whole pipeline (the learning speed is read from the train.csv files).
    let text = |f: Format| report::report(dir.path(), &opts(f, true)).unwrap().text;
    let json: Table = serde_json::from_str(&text(Format::Json)).unwrap();
    let (md, tex, csv_text) = (text(Format::Md), text(Format::Latex), text(Format::Csv));
    let mut r = csv::Reader::from_reader(csv_text.as_bytes());
    let header = r.headers().unwrap().clone();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no CSV column {name}"))
    };
    let rows: Vec<csv::StringRecord> = r.records().map(Result::unwrap).collect();
    let rec = |env: &str| rows.iter().find(|r| &r[0] == env).unwrap();
    // Learning speed: every window of every env, every algorithm's cell.
    let mut cells = 0;
    for lrow in &json.learning.rows {
        for (w, win) in lrow.windows.iter().enumerate() {
            let stem = format!("train{:.0}", report::LEARNING_WINDOWS[w] * 100.0);
            let texts: Vec<String> = win
                .cells
                .iter()
                .map(|c| c.map_or("—".into(), |e| md_estimate(e.value, e.ci95, 1)))
                .collect();
            let md_line = format!(
                "| {} | 1-{} | {} |",
                lrow.env,
                win.episodes,
                texts.join(" | ")
            );
            assert!(md.contains(&md_line), "{md_line}\n{md}");
            let texs: Vec<String> = win
                .cells
                .iter()
                .map(|c| c.map_or("--".into(), |e| tex_estimate(e.value, e.ci95, 1)))
                .collect();
            let tex_line = format!("{} & 1--{} & {}", lrow.env, win.episodes, texs.join(" & "));
            assert!(tex.contains(&tex_line), "{tex_line}\n{tex}");
            let rec = rec(&lrow.env);
            assert_eq!(
                rec[col(&format!("{stem}_episodes"))],
                win.episodes.to_string()
            );
            for (i, c) in win.cells.iter().enumerate() {
                let name = &json.algos[i].name;
                let got = rec[col(&format!("{name}_{stem}_mean"))].parse::<f64>().ok();
                assert_eq!(got, c.map(|e| e.value), "{} {name} {stem}", lrow.env);
                let lo = rec[col(&format!("{name}_{stem}_ci95_low"))]
                    .parse::<f64>()
                    .ok();
                assert_eq!(lo, c.and_then(|e| e.ci95).map(|x| x[0]));
                cells += c.is_some() as usize;
            }
        }
    }
    assert!(cells >= 4, "the fixture has learning curves: {cells}");
    // The paper's order: every pair of every env with a Table 2 row.
    let mut pairs = 0;
    for row in &json.rows {
        for o in &row.paper_order {
            let Some(ours) = o.ours else { continue };
            let label = |n: &str| Kind::parse(n).map_or(n.to_string(), |k| k.label().to_string());
            let (ahead, behind) = (label(&o.ahead), label(&o.behind));
            let verdict = o.verdict().map_or("—", |v| v.label());
            let md_part = format!(
                "| {} | {ahead} > {behind} | {} | {} | {verdict} |",
                row.env,
                o.paper_difference
                    .map_or("in words".into(), |d| format!("{d:+.1}")),
                md_estimate(ours.value, ours.ci95, 1)
            );
            assert!(md.contains(&md_part), "{md_part}\n{md}");
            let tex_part = format!(
                "{} & {ahead} $>$ {behind} & {} & {} & {}",
                row.env,
                o.paper_difference
                    .map_or("in words".into(), |d| format!("{d:+.1}")),
                tex_estimate(ours.value, ours.ci95, 1),
                o.verdict().map_or("--", |v| v.label())
            );
            assert!(tex.contains(&tex_part), "{tex_part}\n{tex}");
            let (x, y) = {
                let pos = |n: &str| json.algos.iter().position(|a| a.name == n).unwrap();
                if pos(&o.ahead) <= pos(&o.behind) {
                    (&o.ahead, &o.behind)
                } else {
                    (&o.behind, &o.ahead)
                }
            };
            let rec = rec(&row.env);
            let f = |field: &str| rec[col(&format!("order_{x}_{y}_{field}"))].to_string();
            assert_eq!(f("ahead"), o.ahead);
            assert_eq!(f("ours").parse::<f64>().ok(), Some(ours.value));
            assert_eq!(
                f("ours_ci95_low").parse::<f64>().ok(),
                ours.ci95.map(|c| c[0])
            );
            assert_eq!(f("verdict"), verdict.replace('—', ""));
            assert_eq!(f("upper95").parse::<f64>().ok(), o.upper95);
            pairs += 1;
        }
    }
    assert!(pairs >= 1, "the fixture has a pair of the paper's order");
}

#[test]
fn a_named_pair_is_compared_env_by_env_and_read_out_from_the_same_numbers() {
    let dir = tempfile::tempdir().unwrap();
    let c = curve(8, 0.0, 1.0, 0);
    for (seed, (a, d)) in [(100.0, 50.0), (110.0, 55.0), (120.0, 60.0)]
        .into_iter()
        .enumerate()
    {
        write_done(dir.path(), "HalfCheetah-v4", "abq", seed as u64, a, &c);
        write_done(dir.path(), "HalfCheetah-v4", "ddpg", seed as u64, d, &c);
    }
    write_done(dir.path(), "Pendulum-v1", "abq", 0, -150.0, &c);
    write_done(dir.path(), "Pendulum-v1", "ddpg", 0, -140.0, &c);
    let pair = vec![["abq".to_string(), "ddpg".to_string()]];
    let readings = ReportOptions {
        pairs: Some(pair.clone()),
        readings: true,
        ..ReportOptions::default()
    };
    let out = report::report(dir.path(), &readings).unwrap();
    assert_eq!(out.table.abq_vs_bdq, pair);
    let text = &out.text;
    assert!(text.starts_with("**ABQ against DDPG**"), "{text}");
    // The reading quotes the table's own estimate, with its verdict word.
    let row = out.table.row("HalfCheetah-v4").unwrap();
    let e = row.abq_vs_bdq_estimates[0].as_ref().unwrap();
    let [lo, hi] = e.difference.ci95.expect("3 v 3 seeds have an interval");
    assert!(lo > 0.0, "{lo}");
    let quoted = format!("{:.1} [{lo:.1}, {hi:.1}] (*ABQ ahead*)", e.difference.value);
    assert!(text.contains(&quoted), "{quoted} not in {text}");
    assert!(
        text.contains("- **HalfCheetah-v4** (3 v 3 seeds)"),
        "{text}"
    );
    // One seed a side: no interval, no verdict.
    assert!(
        text.contains("- **Pendulum-v1** (1 v 1 seeds): -10.0 (one seed on a side, no interval: DDPG's mean above)"),
        "{text}"
    );
    assert!(text.contains("- **Over envs**: ABQ ahead on HalfCheetah-v4; one seed on a side (no verdict) on Pendulum-v1; P(ABQ > DDPG) over the 2 envs both ran:"), "{text}");
    // The learning-speed windows of the same pair.
    assert!(
        text.contains("mean training return, ABQ − DDPG, episodes 1-2: "),
        "{text}"
    );
    // The markdown table compares the named pair, not ABQ against BDQ.
    let md = report::report(
        dir.path(),
        &ReportOptions {
            pairs: Some(pair),
            ..ReportOptions::default()
        },
    )
    .unwrap();
    assert!(
        md.text.contains("| ABQ vs DDPG | ABQ − DDPG |"),
        "{}",
        md.text
    );

    // Names that are not columns, and a column against itself, are refused by name.
    let bad = |x: &str, y: &str| {
        report::report(
            dir.path(),
            &ReportOptions {
                pairs: Some(vec![[x.to_string(), y.to_string()]]),
                ..ReportOptions::default()
            },
        )
        .unwrap_err()
        .to_string()
    };
    let e = bad("abq", "decqn-25");
    assert!(
        e.contains("--pair abq:decqn-25: no algorithm decqn-25") && e.contains("found abq, ddpg"),
        "{e}"
    );
    assert!(bad("abq", "abq").contains("a column against itself"));
}

/// The gap by action dimensions (the paper's thesis): each env's normalised ABQ − BDQ, the
/// least-squares slope against log2(dims) by hand, the same numbers in every format, and
/// its plot; an env with no BDQ seed and one without a normalisation are not points.
#[test]
fn gap_by_action_dims_is_computed_once_and_rendered_in_every_format() {
    let dir = tempfile::tempdir().unwrap();
    let c = curve(5, 0.0, 1.0, 0);
    // (env, dims, ABQ seeds, BDQ seeds); every env: 0 = 0, 1 = 1000.
    let cells: [(&str, f64, [f64; 3], [f64; 3]); 3] = [
        (
            "Pendulum-v1",
            1.0,
            [100.0, 140.0, 120.0],
            [110.0, 130.0, 150.0],
        ),
        (
            "HalfCheetah-v4",
            6.0,
            [300.0, 320.0, 340.0],
            [200.0, 220.0, 260.0],
        ),
        (
            "Humanoid-v4",
            17.0,
            [500.0, 520.0, 560.0],
            [300.0, 310.0, 350.0],
        ),
    ];
    for (env, _, abq, bdq) in &cells {
        for (seed, (a, b)) in abq.iter().zip(bdq).enumerate() {
            write_done(dir.path(), env, "abq", seed as u64, *a, &c);
            write_done(dir.path(), env, "bdq", seed as u64, *b, &c);
        }
    }
    write_done(dir.path(), "Ant-v4", "abq", 0, 700.0, &c);
    write_done(dir.path(), "Hopper-v4", "abq", 0, 900.0, &c);
    write_done(dir.path(), "Hopper-v4", "bdq", 0, 800.0, &c);
    let norm = Normalization {
        random_command: "test".into(),
        random_policy: "test".into(),
        envs: ["Pendulum-v1", "HalfCheetah-v4", "Humanoid-v4", "Ant-v4"]
            .iter()
            .map(|e| norm_entry(e, 0.0, 1000.0))
            .collect(),
    };
    let jobs = scan(dir.path()).unwrap();
    let t = build_table(&jobs, &norm);
    assert_eq!(t.dims.len(), 1);
    let trend = &t.dims[0];
    let envs: Vec<&str> = trend.points.iter().map(|p| p.env.as_str()).collect();
    assert_eq!(envs, ["Pendulum-v1", "HalfCheetah-v4", "Humanoid-v4"]);
    assert_eq!(
        trend.left_out,
        [(
            "Hopper-v4".to_string(),
            "no random-policy score in the normalisation file".to_string()
        )]
    );
    // By hand: d = mean(ABQ − BDQ) / 1000 per env; slope = Σ (x − x̄) d / Σ (x − x̄)².
    let mean = |v: &[f64; 3]| v.iter().sum::<f64>() / 3.0;
    let d: Vec<f64> = cells
        .iter()
        .map(|(_, _, a, b)| (mean(a) - mean(b)) / 1000.0)
        .collect();
    let x: Vec<f64> = cells.iter().map(|c| c.1.log2()).collect();
    let mx = x.iter().sum::<f64>() / 3.0;
    let sxx: f64 = x.iter().map(|v| (v - mx) * (v - mx)).sum();
    let slope: f64 = x.iter().zip(&d).map(|(x, d)| (x - mx) * d).sum::<f64>() / sxx;
    let got = trend.slope.unwrap();
    assert!(
        (got.value - slope).abs() < 1e-12,
        "{} vs {slope}",
        got.value
    );
    let [lo, hi] = got.ci95.unwrap();
    assert!(lo < slope && slope < hi, "{lo} {hi}");
    assert_eq!(
        trend.trend.unwrap() == report::dims::Trend::Undecided,
        lo <= 0.0 && 0.0 <= hi
    );
    for (p, want) in trend.points.iter().zip(&d) {
        assert!((p.difference.value - want).abs() < 1e-12);
        assert_eq!(p.seeds, [3, 3]);
    }
    // Every format carries the same numbers.
    let json: Table = serde_json::from_str(&render(&t, &opts(Format::Json, false))).unwrap();
    assert_eq!(json.dims, t.dims);
    let md = render(&t, &opts(Format::Md, false));
    let tex = render(&t, &opts(Format::Latex, false));
    let csv_text = render(&t, &opts(Format::Csv, false));
    let mut r = csv::Reader::from_reader(csv_text.as_bytes());
    let header = r.headers().unwrap().clone();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let rows: Vec<csv::StringRecord> = r.records().map(Result::unwrap).collect();
    for p in &trend.points {
        let [plo, phi] = p.difference.ci95.unwrap();
        let md_line = format!(
            "| {} | {} | {:.3} [{plo:.3}, {phi:.3}] | 3 v 3 |",
            p.env, p.action_dims, p.difference.value
        );
        assert!(md.contains(&md_line), "{md_line}\n{md}");
        let tex_line = format!(
            "{} & {} & {:.3} {{\\scriptsize [{plo:.3}, {phi:.3}]}} & 3 v 3 \\\\",
            p.env, p.action_dims, p.difference.value
        );
        assert!(tex.contains(&tex_line), "{tex_line}\n{tex}");
        let rec = rows.iter().find(|r| &r[0] == p.env.as_str()).unwrap();
        let num = |name: &str| rec[col(name)].parse::<f64>().unwrap();
        assert_eq!(num("abq_vs_bdq_action_dims"), p.action_dims as f64);
        assert_eq!(num("abq_vs_bdq_norm_diff"), p.difference.value);
        assert_eq!(num("abq_vs_bdq_norm_diff_ci95_low"), plo);
        assert_eq!(num("abq_vs_bdq_dims_slope"), got.value);
        assert_eq!(num("abq_vs_bdq_dims_slope_ci95_high"), hi);
    }
    let sentence = format!(
        "over 3 envs of 1-17 dims: {:.3} [{lo:.3}, {hi:.3}]",
        got.value
    );
    assert!(md.contains(&sentence), "{sentence}\n{md}");
    assert!(tex.contains(&format!("slope per doubling & -- & {:.3}", got.value)));
    // The plot: written, with ABQ's colour on it.
    let out = dir.path().join("plots");
    let files = write_plots(dir.path(), &jobs, &t, &out, 2).unwrap();
    let name = report::dims_plot_name(&["abq".into(), "bdq".into()]);
    assert!(files.contains(&out.join(&name)), "{files:?}");
    let img = image::open(out.join(&name)).unwrap().to_rgb8();
    let coloured = img
        .pixels()
        .filter(|p| p.0.iter().max().unwrap() - p.0.iter().min().unwrap() > 60)
        .count();
    assert!(coloured > 500, "{coloured}");
    // With two envs there is no slope, and no plot.
    let two: Vec<JobEntry> = jobs
        .iter()
        .filter(|j| j.env != "Humanoid-v4")
        .cloned()
        .collect();
    let t2 = build_table(&two, &norm);
    assert!(t2.dims[0].slope.is_none());
    assert!(!render(&t2, &opts(Format::Md, false)).contains("by action dimensions"));
}
