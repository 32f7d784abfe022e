//! Saving and loading weights as safetensors (the Hugging Face format: an 8-byte header
//! length, a JSON header of name -> dtype/shape/offsets, then the raw little-endian
//! data), so a trained policy can be tested again or read from Python.

use super::{Network, Scalar};
use safetensors::tensor::TensorView;
use safetensors::SafeTensors;
use std::collections::HashMap;
use std::path::Path;

/// Why weights could not be saved or loaded.
#[derive(Debug, thiserror::Error)]
pub enum WeightsError {
    /// The file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The OS error.
        source: std::io::Error,
    },
    /// The file is not valid safetensors or does not fit the network.
    #[error("{path}: {message}")]
    Format {
        /// The file.
        path: String,
        /// What does not fit.
        message: String,
    },
}

/// Tensor names: `{prefix}.{layer}.weight` (in x out) and `{prefix}.{layer}.bias`.
fn names(prefix: &str, layer: usize) -> (String, String) {
    (
        format!("{prefix}.{layer}.weight"),
        format!("{prefix}.{layer}.bias"),
    )
}

/// One tensor as [`write`] takes it: name, shape, little-endian bytes.
pub type Tensor = (String, Vec<usize>, Vec<u8>);

/// Appends `a` as the tensor `name`.
pub fn push_tensor<F: Scalar, D: ndarray::Dimension>(
    name: String,
    a: &ndarray::Array<F, D>,
    out: &mut Vec<Tensor>,
) {
    let mut bytes = Vec::with_capacity(a.len() * std::mem::size_of::<F>());
    a.iter().for_each(|&x| x.push_le(&mut bytes));
    out.push((name, a.shape().to_vec(), bytes));
}

/// Collects the tensors of `net` under `prefix` (name, shape, bytes).
pub fn collect<F: Scalar, N: Network<F>>(prefix: &str, net: &N, out: &mut Vec<Tensor>) {
    for (i, l) in net.linears().enumerate() {
        let (wn, bn) = names(prefix, i);
        push_tensor(wn, &l.w, out);
        push_tensor(bn, &l.b, out);
    }
}

/// Writes the collected tensors (atomically: temp file + rename) with `metadata`.
pub fn write<F: Scalar>(
    path: &Path,
    tensors: &[Tensor],
    metadata: HashMap<String, String>,
) -> Result<(), WeightsError> {
    let bytes = to_bytes::<F>(path, tensors, metadata)?;
    let p = path.display().to_string();
    crate::fsafe::write_atomic(path, &bytes).map_err(|source| WeightsError::Io { path: p, source })
}

/// Reads a safetensors file into memory.
pub fn read(path: &Path) -> Result<Vec<u8>, WeightsError> {
    std::fs::read(path).map_err(|e| WeightsError::Io {
        path: path.display().to_string(),
        source: e,
    })
}

/// Reads the tensor `name` into `dst`; dtype and shape must match exactly.
pub fn load_tensor<F: Scalar, D: ndarray::Dimension>(
    path: &Path,
    st: &SafeTensors,
    name: &str,
    dst: &mut ndarray::Array<F, D>,
) -> Result<(), WeightsError> {
    let err = |message: String| WeightsError::Format {
        path: path.display().to_string(),
        message,
    };
    let t = st
        .tensor(name)
        .map_err(|e| err(format!("tensor {name}: {e}")))?;
    if t.dtype() != F::DTYPE || t.shape() != dst.shape() {
        return Err(err(format!(
            "tensor {name}: expected {:?} {:?}, found {:?} {:?}",
            F::DTYPE,
            dst.shape(),
            t.dtype(),
            t.shape()
        )));
    }
    let size = std::mem::size_of::<F>();
    for (d, chunk) in dst.iter_mut().zip(t.data().chunks_exact(size)) {
        *d = F::from_le(chunk);
    }
    Ok(())
}

/// Loads the tensors of `net` under `prefix` from parsed safetensors; shapes and dtype
/// must match exactly.
pub fn load_into<F: Scalar, N: Network<F>>(
    path: &Path,
    st: &SafeTensors,
    prefix: &str,
    net: &mut N,
) -> Result<(), WeightsError> {
    for (i, l) in net.linears_mut().enumerate() {
        let (wn, bn) = names(prefix, i);
        load_tensor(path, st, &wn, &mut l.w)?;
        load_tensor(path, st, &bn, &mut l.b)?;
    }
    Ok(())
}

/// Serialises tensors and metadata to safetensors bytes in memory.
pub fn to_bytes<F: Scalar>(
    path: &Path,
    tensors: &[Tensor],
    metadata: HashMap<String, String>,
) -> Result<Vec<u8>, WeightsError> {
    let fmt = |e: safetensors::SafeTensorError| WeightsError::Format {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let views = tensors
        .iter()
        .map(|(n, shape, data)| {
            Ok((
                n.clone(),
                TensorView::new(F::DTYPE, shape.clone(), data).map_err(fmt)?,
            ))
        })
        .collect::<Result<Vec<_>, WeightsError>>()?;
    let bytes = safetensors::serialize(views, &Some(metadata)).map_err(fmt)?;
    canonical_header(path, bytes)
}

/// Rewrites the JSON header with sorted keys: safetensors serialises the metadata from a
/// `HashMap`, whose order changes from process to process, and the same weights must
/// give the same bytes. The header keeps its length (same text, reordered; the padding
/// to 8 bytes is spaces), so the data offsets stay valid.
fn canonical_header(path: &Path, mut bytes: Vec<u8>) -> Result<Vec<u8>, WeightsError> {
    use std::collections::BTreeMap;
    let bad = |message: String| WeightsError::Format {
        path: path.display().to_string(),
        message,
    };
    let n = bytes
        .get(..8)
        .map(|b| u64::from_le_bytes(b.try_into().unwrap_or_default()) as usize)
        .ok_or_else(|| bad("safetensors output too short".into()))?;
    let header = bytes
        .get(8..8 + n)
        .ok_or_else(|| bad("safetensors header length out of range".into()))?;
    let mut map: BTreeMap<String, serde_json::Value> =
        serde_json::from_slice(header).map_err(|e| bad(format!("safetensors header: {e}")))?;
    if let Some(meta) = map.remove("__metadata__") {
        let sorted: BTreeMap<String, String> =
            serde_json::from_value(meta).map_err(|e| bad(format!("safetensors metadata: {e}")))?;
        map.insert(
            "__metadata__".into(),
            serde_json::to_value(sorted).unwrap_or_default(),
        );
    }
    let mut text = serde_json::to_vec(&map).map_err(|e| bad(e.to_string()))?;
    if text.len() > n {
        return Err(bad(format!(
            "canonical header of {} bytes exceeds {n}",
            text.len()
        )));
    }
    text.resize(n, b' ');
    bytes[8..8 + n].copy_from_slice(&text);
    Ok(bytes)
}

/// The metadata of parsed safetensors bytes (empty when there is none).
pub fn metadata(path: &Path, bytes: &[u8]) -> Result<HashMap<String, String>, WeightsError> {
    let (_, meta) = SafeTensors::read_metadata(bytes).map_err(|e| WeightsError::Format {
        path: path.display().to_string(),
        message: e.to_string(),
    })?;
    Ok(meta.metadata().clone().unwrap_or_default())
}

/// Parses safetensors bytes.
pub fn parse<'a>(path: &Path, bytes: &'a [u8]) -> Result<SafeTensors<'a>, WeightsError> {
    SafeTensors::deserialize(bytes).map_err(|e| WeightsError::Format {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_tensors_and_metadata_give_the_same_bytes() {
        let t: Vec<Tensor> = vec![
            (
                "b".into(),
                vec![2],
                [1.0f32, 2.0].iter().flat_map(|x| x.to_le_bytes()).collect(),
            ),
            ("a".into(), vec![1], 3.0f32.to_le_bytes().to_vec()),
        ];
        let meta = || -> HashMap<String, String> {
            (0..20)
                .map(|i| (format!("key{i}"), format!("value {i}")))
                .collect()
        };
        let p = Path::new("x.safetensors");
        let first = to_bytes::<f32>(p, &t, meta()).unwrap();
        for _ in 0..5 {
            // A new HashMap each time: a new random iteration order.
            assert_eq!(to_bytes::<f32>(p, &t, meta()).unwrap(), first);
        }
        let st = parse(p, &first).unwrap();
        assert_eq!(st.tensor("b").unwrap().data(), &t[0].2[..]);
        assert_eq!(metadata(p, &first).unwrap(), meta());
    }
}
