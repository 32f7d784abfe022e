//! The vendored Gymnasium models must stay byte-identical to the published ones.

use sha2::{Digest, Sha256};
use std::path::PathBuf;

#[test]
fn model_files_match_their_sha256() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("models");
    let assets: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("assets.json")).unwrap()).unwrap();
    let files = assets["files"].as_object().unwrap();
    // Every MuJoCo env of the registry has its model listed, and nothing else is.
    let mut wanted: Vec<&str> = abq_bench::env::registry::REGISTRY
        .iter()
        .filter_map(|e| e.model_file())
        .collect();
    let mut listed: Vec<&str> = files.keys().map(String::as_str).collect();
    wanted.sort();
    listed.sort();
    assert_eq!(listed, wanted);
    for (name, meta) in files {
        let bytes = std::fs::read(dir.join(name)).unwrap();
        let hex: String = Sha256::digest(&bytes)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect();
        assert_eq!(
            hex,
            meta["sha256"].as_str().unwrap(),
            "{name} differs from the Gymnasium 0.29.1 file"
        );
        assert_eq!(
            bytes.len() as u64,
            meta["bytes"].as_u64().unwrap(),
            "{name}"
        );
    }
    // The embedded copies are the same bytes, one for every listed file.
    let embedded = abq_bench::env::registry::EMBEDDED_MODELS;
    assert_eq!(embedded.len(), files.len());
    for (name, bytes) in embedded {
        assert_eq!(
            *bytes,
            std::fs::read(dir.join(name)).unwrap().as_slice(),
            "{name}"
        );
    }
}
