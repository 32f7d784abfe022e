//! Helpers shared by the CLI tests: running the binary, reading result folders.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// The abq-bench binary under test.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_abq-bench"))
}

/// stdout then stderr, for assertion messages.
pub fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// Writes `body` to `dir/name`.
pub fn write(dir: &Path, name: &str, body: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, body).unwrap();
    p
}

/// `abq-bench ARGS...`
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

/// `abq-bench run FILE --out OUT EXTRA...`
pub fn run_into(file: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    run(&args)
}

/// Polls `pred` every 50 ms; panics after `limit`.
pub fn wait_for(pred: impl Fn() -> bool, limit: Duration) {
    let t = Instant::now();
    while !pred() {
        assert!(t.elapsed() < limit, "timed out");
        std::thread::sleep(Duration::from_millis(50)); // poll interval
    }
}

/// Every file under `p`, recursively.
pub fn walk(p: &Path) -> Vec<PathBuf> {
    let mut v = Vec::new();
    if let Ok(rd) = std::fs::read_dir(p) {
        for e in rd.flatten() {
            let q = e.path();
            if q.is_dir() {
                v.extend(walk(&q));
            } else {
                v.push(q);
            }
        }
    }
    v.sort();
    v
}

/// A result file with its wall-clock fields removed: train.csv without its last column
/// (`wall_seconds`), summary.json without `wall_seconds`; other files as they are.
pub fn comparable(path: &Path) -> Vec<u8> {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let name = path.file_name().unwrap().to_string_lossy();
    if name == "train.csv" {
        let t = String::from_utf8(bytes).unwrap();
        let lines: Vec<&str> = t.lines().map(|l| l.rsplit_once(',').unwrap().0).collect();
        return lines.join("\n").into_bytes();
    }
    if name == "summary.json" {
        let mut v: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
        v.as_object_mut().unwrap().remove("wall_seconds");
        return v.to_string().into_bytes();
    }
    if name.contains("tfevents") {
        // Events without their wall_time, and without charts/SPS (steps per wall second).
        return tb_records(&bytes)
            .into_iter()
            .filter(|e| !e.windows(10).any(|w| w == b"charts/SPS"))
            .flat_map(|e| e[9..].to_vec())
            .collect();
    }
    bytes
}

/// The records of a TensorBoard event file, each checked for its framing and masked
/// CRC-32Cs (TFRecord); panics on a bad or truncated record.
pub fn tb_records(bytes: &[u8]) -> Vec<Vec<u8>> {
    let masked = |b: &[u8]| crc32c::crc32c(b).rotate_right(15).wrapping_add(0xa282_ead8);
    let u32_at = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().unwrap());
    let (mut out, mut i) = (Vec::new(), 0);
    while i < bytes.len() {
        assert!(i + 12 <= bytes.len(), "truncated record header at byte {i}");
        let n = u64::from_le_bytes(bytes[i..i + 8].try_into().unwrap()) as usize;
        assert_eq!(
            u32_at(i + 8),
            masked(&bytes[i..i + 8]),
            "length CRC at byte {i}"
        );
        let d = i + 12;
        assert!(d + n + 4 <= bytes.len(), "truncated record at byte {i}");
        assert_eq!(
            u32_at(d + n),
            masked(&bytes[d..d + n]),
            "data CRC at byte {i}"
        );
        out.push(bytes[d..d + n].to_vec());
        i = d + n + 4;
    }
    out
}

/// The scalar events of an event file as (tag, step, value), in file order (the hand
/// encoding of the writer: wall_time, step, summary{value{tag, simple_value}}).
pub fn tb_scalars(bytes: &[u8]) -> Vec<(String, i64, f32)> {
    let mut out = Vec::new();
    for e in tb_records(bytes) {
        assert_eq!(e[0], 0x09, "an event starts with its wall_time");
        let mut i = 9;
        assert_eq!(e[i], 0x10, "then its step");
        i += 1;
        let (mut step, mut shift) = (0u64, 0);
        loop {
            let b = e[i];
            i += 1;
            step |= u64::from(b & 0x7f) << shift;
            shift += 7;
            if b < 0x80 {
                break;
            }
        }
        if e[i] != 0x2a {
            continue; // the file_version header
        }
        // summary (len), value (len), tag (len), bytes, simple_value (4 bytes)
        let tag_len = e[i + 5] as usize;
        let tag = String::from_utf8(e[i + 6..i + 6 + tag_len].to_vec()).unwrap();
        let at = i + 6 + tag_len;
        assert_eq!(e[at], 0x15, "simple_value");
        let v = f32::from_le_bytes(e[at + 1..at + 5].try_into().unwrap());
        out.push((tag, step as i64, v));
    }
    out
}

/// The result files of a finished folder, relative paths, without locks and the sweep
/// index (which say who ran what, not what came out).
pub fn result_files(root: &Path) -> Vec<PathBuf> {
    walk(root)
        .into_iter()
        .filter(|p| {
            let n = p.file_name().unwrap().to_string_lossy();
            n != ".lock" && n != "jobs.json"
        })
        .map(|p| p.strip_prefix(root).unwrap().to_path_buf())
        .collect()
}

/// Asserts that two finished results folders hold the same files with the same content
/// (wall-clock fields aside).
pub fn assert_same_results(a: &Path, b: &Path) {
    let (fa, fb) = (result_files(a), result_files(b));
    assert_eq!(
        fa,
        fb,
        "the same files in {} and {}",
        a.display(),
        b.display()
    );
    assert!(!fa.is_empty());
    for f in &fa {
        assert!(
            comparable(&a.join(f)) == comparable(&b.join(f)),
            "{} differs between {} and {}",
            f.display(),
            a.display(),
            b.display()
        );
    }
}

/// `v` with its `digest` recomputed the way abq-bench seals a manifest: SHA-256 of the
/// compact JSON (keys sorted) with an empty digest.
pub fn sealed(mut v: serde_json::Value) -> String {
    use sha2::Digest;
    v["digest"] = "".into();
    let body = serde_json::to_vec(&v).unwrap();
    let d: String = sha2::Sha256::digest(&body)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    v["digest"] = d.into();
    serde_json::to_string_pretty(&v).unwrap()
}
