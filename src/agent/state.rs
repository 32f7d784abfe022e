//! The scalar part of an agent's checkpoint state: counters and schedule positions kept
//! in the safetensors metadata (strings), floats by their bits so they come back exactly.

use super::{AgentError, AgentKind};
use crate::nn::io::{self, Tensor};
use crate::nn::{Adam, Network};
use safetensors::SafeTensors;
use std::collections::HashMap;
use std::path::Path;

/// An agent's networks by name, in one fixed order: what its weights file holds and the
/// network part of its checkpoint state. Each agent lists its names once.
pub type Named<'a, N> = Vec<(String, &'a N)>;

/// [`Named`], mutably, to load into.
pub type NamedMut<'a, N> = Vec<(String, &'a mut N)>;

/// A critic-only agent's networks (ABQ, BDQ, DecQN): the online network and its target
/// copy, under the names `online` and `target` in weights files and states.
#[derive(Debug, Clone)]
pub struct OnlineTarget<N> {
    /// The network trained.
    pub online: N,
    /// Its target copy.
    pub target: N,
}

impl<N: Network<f32>> OnlineTarget<N> {
    /// Both networks by name.
    pub fn named(&self) -> Named<'_, N> {
        vec![
            ("online".into(), &self.online),
            ("target".into(), &self.target),
        ]
    }

    /// Both networks by name, to load into.
    pub fn named_mut(&mut self) -> NamedMut<'_, N> {
        vec![
            ("online".into(), &mut self.online),
            ("target".into(), &mut self.target),
        ]
    }

    /// Writes the weights file of an agent of `kind` with `bins` bins per dimension;
    /// `layout` says how the tensors are laid out.
    pub fn save(
        &self,
        path: &Path,
        kind: AgentKind,
        bins: usize,
        layout: &str,
    ) -> Result<(), AgentError> {
        let meta = [("bins", bins.to_string()), ("layout", layout.to_string())];
        save_weights(path, kind, &self.named(), &meta)
    }

    /// Reads a weights file of [`OnlineTarget::save`] for the same kind and shapes.
    pub fn load(
        &mut self,
        path: &Path,
        kind: AgentKind,
        counters: &Counters,
    ) -> Result<(), AgentError> {
        load_weights(path, kind, self.named_mut(), counters)
    }
}

/// Appends the tensors of `nets` (each under its name) to `out`.
pub fn collect_nets<N: Network<f32>>(nets: &Named<'_, N>, out: &mut Vec<Tensor>) {
    for (name, net) in nets {
        io::collect(name, *net, out);
    }
}

/// Loads every net of `nets` from its name's tensors (same shapes, same dtype).
pub fn load_nets<N: Network<f32>>(
    path: &Path,
    st: &SafeTensors,
    nets: NamedMut<'_, N>,
) -> Result<(), AgentError> {
    for (name, net) in nets {
        io::load_into(path, st, &name, net)?;
    }
    Ok(())
}

/// Writes an agent's weights file: `nets` under their names, tagged with `kind` (so
/// another kind's file is refused on load) and `meta`.
pub fn save_weights<N: Network<f32>>(
    path: &Path,
    kind: AgentKind,
    nets: &Named<'_, N>,
    meta: &[(&str, String)],
) -> Result<(), AgentError> {
    let mut t = Vec::new();
    collect_nets(nets, &mut t);
    let mut m = HashMap::from([(KIND_KEY.to_string(), kind.name().to_string())]);
    m.extend(meta.iter().map(|(k, v)| (k.to_string(), v.clone())));
    Ok(io::write::<f32>(path, &t, m)?)
}

/// Reads a file of [`save_weights`] of the same kind into `nets`; `Err` when a loaded
/// weight is not finite (`progress` gives the update count the error names).
pub fn load_weights<N: Network<f32>>(
    path: &Path,
    kind: AgentKind,
    nets: NamedMut<'_, N>,
    progress: &Counters,
) -> Result<(), AgentError> {
    let bytes = io::read(path)?;
    check_kind(path, &bytes, kind)?;
    let st = io::parse(path, &bytes)?;
    let mut finite = true;
    for (name, net) in nets {
        io::load_into(path, &st, &name, &mut *net)?;
        finite &= net.all_finite();
    }
    progress.check_loaded(finite)
}

/// Metadata key of the agent kind, checked on load.
pub const KIND_KEY: &str = "agent";

/// Scalars being written.
#[derive(Debug, Default)]
pub struct StateMeta(pub HashMap<String, String>);

impl StateMeta {
    /// Metadata for an agent of `kind`.
    pub fn new(kind: AgentKind) -> StateMeta {
        let mut m = StateMeta::default();
        m.0.insert(KIND_KEY.into(), kind.name().into());
        m.0.insert("format".into(), "abq-bench agent state 1".into());
        m
    }

    /// An integer.
    pub fn put_u64(&mut self, key: &str, v: u64) {
        self.0.insert(key.into(), v.to_string());
    }

    /// A float, exactly (its bits in hex).
    pub fn put_f64(&mut self, key: &str, v: f64) {
        self.0.insert(key.into(), format!("{:016x}", v.to_bits()));
    }
}

/// Refuses weights or a state written by another kind of agent (the `agent` tag of the
/// file's metadata): ABQ weights fit a BDQ network shape for shape, and must not load.
/// Every load of an agent goes through here.
pub fn check_kind<'a>(
    path: &'a Path,
    bytes: &[u8],
    kind: AgentKind,
) -> Result<ReadMeta<'a>, AgentError> {
    let meta = ReadMeta {
        path,
        map: crate::nn::io::metadata(path, bytes)?,
    };
    meta.expect_kind(kind)?;
    Ok(meta)
}

/// Scalars being read back; every miss names the key and the file.
pub struct ReadMeta<'a> {
    /// The file, for messages.
    pub path: &'a Path,
    /// The metadata read.
    pub map: HashMap<String, String>,
}

impl ReadMeta<'_> {
    fn bad(&self, key: &str, what: &str) -> AgentError {
        AgentError::State(format!("{}: {key}: {what}", self.path.display()))
    }

    fn get(&self, key: &str) -> Result<&str, AgentError> {
        self.map
            .get(key)
            .map(|s| s.as_str())
            .ok_or_else(|| self.bad(key, "missing"))
    }

    /// Refuses a state written by another kind of agent.
    fn expect_kind(&self, kind: AgentKind) -> Result<(), AgentError> {
        match self.get(KIND_KEY)? {
            k if k == kind.name() => Ok(()),
            k => Err(self.bad(
                KIND_KEY,
                &format!("written by agent kind {k}, this agent is {kind}"),
            )),
        }
    }

    /// An integer written by [`StateMeta::put_u64`].
    pub fn u64(&self, key: &str) -> Result<u64, AgentError> {
        let s = self.get(key)?;
        s.parse()
            .map_err(|_| self.bad(key, &format!("expected an integer, found {s:?}")))
    }

    /// An integer that must fit a usize.
    pub fn usize(&self, key: &str) -> Result<usize, AgentError> {
        let v = self.u64(key)?;
        usize::try_from(v).map_err(|_| self.bad(key, "out of range"))
    }

    /// An optimiser step count (Adam's `t`, an i32).
    pub fn steps(&self, key: &str) -> Result<i32, AgentError> {
        i32::try_from(self.u64(key)?).map_err(|_| self.bad(key, "out of range"))
    }

    /// A float written by [`StateMeta::put_f64`].
    pub fn f64(&self, key: &str) -> Result<f64, AgentError> {
        let s = self.get(key)?;
        u64::from_str_radix(s, 16)
            .map(f64::from_bits)
            .map_err(|_| self.bad(key, &format!("expected 16 hex digits, found {s:?}")))
    }
}

/// The counters both agent types keep, saved and restored together.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counters {
    /// Env steps observed (training).
    pub env_steps: usize,
    /// Learning updates done.
    pub updates: usize,
    /// Training episodes ended.
    pub episodes: usize,
}

impl Counters {
    /// Writes the counters into `m`.
    pub fn put(&self, m: &mut StateMeta) {
        m.put_u64("env_steps", self.env_steps as u64);
        m.put_u64("updates", self.updates as u64);
        m.put_u64("episodes", self.episodes as u64);
    }

    /// Reads counters written by [`Counters::put`].
    pub fn read(meta: &ReadMeta<'_>) -> Result<Counters, AgentError> {
        Ok(Counters {
            env_steps: meta.usize("env_steps")?,
            updates: meta.usize("updates")?,
            episodes: meta.usize("episodes")?,
        })
    }

    /// Refuses loaded weights with a NaN or inf (`finite` says whether they are all finite).
    /// The guard every update goes through: `Err(NonFinite)` naming `what` at this
    /// update when `value` is NaN or infinite (the job fails alone, the sweep goes on).
    pub fn check_finite(
        &self,
        what: &'static str,
        value: impl Into<f64>,
    ) -> Result<(), AgentError> {
        if value.into().is_finite() {
            Ok(())
        } else {
            Err(self.non_finite(what))
        }
    }

    /// One Adam step of `net`; a non-finite gradient is the error `what` at this update.
    pub fn adam_step<N: Network<f32>>(
        &self,
        adam: &mut Adam<f32>,
        net: &mut N,
        what: &'static str,
    ) -> Result<(), AgentError> {
        adam.step(net).map_err(|_| self.non_finite(what))
    }

    fn non_finite(&self, what: &'static str) -> AgentError {
        AgentError::NonFinite {
            what,
            update: self.updates,
        }
    }

    pub fn check_loaded(&self, finite: bool) -> Result<(), AgentError> {
        if finite {
            Ok(())
        } else {
            Err(AgentError::NonFinite {
                what: "loaded weights",
                update: self.updates,
            })
        }
    }
}
