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

/// Collects the tensors of `net` under `prefix` (name, shape, bytes).
pub fn collect<F: Scalar, N: Network<F>>(
    prefix: &str,
    net: &N,
    out: &mut Vec<(String, Vec<usize>, Vec<u8>)>,
) {
    for (i, l) in net.linears().enumerate() {
        let (wn, bn) = names(prefix, i);
        let mut w = Vec::with_capacity(l.w.len() * 8);
        l.w.iter().for_each(|&x| x.push_le(&mut w));
        let mut b = Vec::with_capacity(l.b.len() * 8);
        l.b.iter().for_each(|&x| x.push_le(&mut b));
        out.push((wn, l.w.shape().to_vec(), w));
        out.push((bn, l.b.shape().to_vec(), b));
    }
}

/// Writes the collected tensors (atomically: temp file + rename) with `metadata`.
pub fn write<F: Scalar>(
    path: &Path,
    tensors: &[(String, Vec<usize>, Vec<u8>)],
    metadata: HashMap<String, String>,
) -> Result<(), WeightsError> {
    let p = path.display().to_string();
    let fmt = |e: safetensors::SafeTensorError| WeightsError::Format {
        path: p.clone(),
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
    let tmp = path.with_extension("safetensors.tmp");
    let io = |e| WeightsError::Io {
        path: p.clone(),
        source: e,
    };
    std::fs::write(&tmp, bytes).map_err(io)?;
    std::fs::rename(&tmp, path).map_err(io)
}

/// Reads a safetensors file into memory.
pub fn read(path: &Path) -> Result<Vec<u8>, WeightsError> {
    std::fs::read(path).map_err(|e| WeightsError::Io {
        path: path.display().to_string(),
        source: e,
    })
}

/// Loads the tensors of `net` under `prefix` from parsed safetensors; shapes and dtype
/// must match exactly.
pub fn load_into<F: Scalar, N: Network<F>>(
    path: &Path,
    st: &SafeTensors,
    prefix: &str,
    net: &mut N,
) -> Result<(), WeightsError> {
    let err = |message: String| WeightsError::Format {
        path: path.display().to_string(),
        message,
    };
    for (i, l) in net.linears_mut().enumerate() {
        let (wn, bn) = names(prefix, i);
        for (name, shape, dst) in [
            (&wn, l.w.shape().to_vec(), l.w.as_slice_mut()),
            (&bn, l.b.shape().to_vec(), l.b.as_slice_mut()),
        ] {
            let t = st
                .tensor(name)
                .map_err(|e| err(format!("tensor {name}: {e}")))?;
            if t.dtype() != F::DTYPE || t.shape() != shape.as_slice() {
                return Err(err(format!(
                    "tensor {name}: expected {:?} {:?}, found {:?} {:?}",
                    F::DTYPE,
                    shape,
                    t.dtype(),
                    t.shape()
                )));
            }
            let dst = dst.ok_or_else(|| err(format!("tensor {name}: non-contiguous layer")))?;
            let size = std::mem::size_of::<F>();
            for (d, chunk) in dst.iter_mut().zip(t.data().chunks_exact(size)) {
                *d = F::from_le(chunk);
            }
        }
    }
    Ok(())
}

/// Parses safetensors bytes.
pub fn parse<'a>(path: &Path, bytes: &'a [u8]) -> Result<SafeTensors<'a>, WeightsError> {
    SafeTensors::deserialize(bytes).map_err(|e| WeightsError::Format {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}
