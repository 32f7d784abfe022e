//! Fixed-capacity ring replay buffer with uniform sampling.
//!
//! Per transition it stores obs and next obs as f32, the action as u8 bin indices
//! (branching agents) or f32 values (DDPG/TD3), the reward as f32 and the termination
//! flag as one byte: `(2 obs_dim) 4 + action_dim (1 or 4) + 4 + 1` bytes, within the
//! `(2 obs_dim + action_dim + 2) 4` bound. Storage is allocated zeroed at construction
//! (the OS maps pages lazily, so an unfilled 1e6 buffer costs only what is written).

use crate::nn::Scalar;
use ndarray::{Array1, Array2, ArrayViewMut1, ArrayViewMut2};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::io::{Read, Write};

/// First bytes of a saved buffer (checkpoint layout, version 1).
const MAGIC: &[u8; 8] = b"ABQRPL01";

/// How actions are stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ActionStorage {
    /// One u8 bin index per dimension.
    Bins,
    /// One f32 per dimension.
    Continuous,
}

/// The ring buffer.
#[derive(Debug, Clone)]
pub struct ReplayBuffer {
    capacity: usize,
    obs_dim: usize,
    action_dim: usize,
    storage: ActionStorage,
    len: usize,
    pos: usize,
    obs: Vec<f32>,
    next_obs: Vec<f32>,
    bins: Vec<u8>,
    actions: Vec<f32>,
    rewards: Vec<f32>,
    terminated: Vec<u8>,
}

impl ReplayBuffer {
    /// A buffer of `capacity >= 1` transitions.
    pub fn new(
        capacity: usize,
        obs_dim: usize,
        action_dim: usize,
        storage: ActionStorage,
    ) -> ReplayBuffer {
        assert!(capacity >= 1, "replay capacity must be at least 1");
        let (nb, na) = match storage {
            ActionStorage::Bins => (capacity * action_dim, 0),
            ActionStorage::Continuous => (0, capacity * action_dim),
        };
        ReplayBuffer {
            capacity,
            obs_dim,
            action_dim,
            storage,
            len: 0,
            pos: 0,
            obs: vec![0.0; capacity * obs_dim],
            next_obs: vec![0.0; capacity * obs_dim],
            bins: vec![0; nb],
            actions: vec![0.0; na],
            rewards: vec![0.0; capacity],
            terminated: vec![0; capacity],
        }
    }

    /// Bytes one stored transition takes.
    pub fn bytes_per_transition(
        obs_dim: usize,
        action_dim: usize,
        storage: ActionStorage,
    ) -> usize {
        let a = match storage {
            ActionStorage::Bins => 1,
            ActionStorage::Continuous => 4,
        };
        2 * obs_dim * 4 + action_dim * a + 4 + 1
    }

    /// Transitions stored (at most the capacity).
    pub fn len(&self) -> usize {
        self.len
    }

    /// True before the first push.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Capacity in transitions.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    fn push_common(
        &mut self,
        obs: &[f32],
        reward: f64,
        next_obs: &[f32],
        terminated: bool,
    ) -> usize {
        assert_eq!(obs.len(), self.obs_dim);
        assert_eq!(next_obs.len(), self.obs_dim);
        let i = self.pos;
        let o = i * self.obs_dim..(i + 1) * self.obs_dim;
        self.obs[o.clone()].copy_from_slice(obs);
        self.next_obs[o].copy_from_slice(next_obs);
        self.rewards[i] = reward as f32;
        self.terminated[i] = terminated as u8;
        self.pos = (self.pos + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
        i
    }

    /// Stores a transition whose action is bin indices (overwrites the oldest when full).
    pub fn push_bins(
        &mut self,
        obs: &[f32],
        bins: &[u8],
        reward: f64,
        next_obs: &[f32],
        terminated: bool,
    ) {
        assert_eq!(self.storage, ActionStorage::Bins);
        assert_eq!(bins.len(), self.action_dim);
        let i = self.push_common(obs, reward, next_obs, terminated);
        self.bins[i * self.action_dim..(i + 1) * self.action_dim].copy_from_slice(bins);
    }

    /// Stores a transition with a continuous action.
    pub fn push_continuous(
        &mut self,
        obs: &[f32],
        action: &[f32],
        reward: f64,
        next_obs: &[f32],
        terminated: bool,
    ) {
        assert_eq!(self.storage, ActionStorage::Continuous);
        assert_eq!(action.len(), self.action_dim);
        let i = self.push_common(obs, reward, next_obs, terminated);
        self.actions[i * self.action_dim..(i + 1) * self.action_dim].copy_from_slice(action);
    }

    /// Grows the buffer to `n` transitions (at most the capacity) with copies of the ones
    /// stored, in order: `bench sweep` times a job's updates at its mid-run memory
    /// footprint this way (what a sampled row costs depends on where it sits in the
    /// memory hierarchy, not on its values). Does nothing before the first push or once
    /// the ring has wrapped.
    pub fn replicate_to(&mut self, n: usize) {
        let (od, ad, n0) = (self.obs_dim, self.action_dim, self.len);
        if n0 == 0 || self.pos != n0 {
            return;
        }
        let n = n.min(self.capacity);
        for j in n0..n {
            let i = j % n0;
            self.obs.copy_within(i * od..(i + 1) * od, j * od);
            self.next_obs.copy_within(i * od..(i + 1) * od, j * od);
            match self.storage {
                ActionStorage::Bins => self.bins.copy_within(i * ad..(i + 1) * ad, j * ad),
                ActionStorage::Continuous => self.actions.copy_within(i * ad..(i + 1) * ad, j * ad),
            }
            self.rewards[j] = self.rewards[i];
            self.terminated[j] = self.terminated[i];
        }
        if n > n0 {
            self.len = n;
            self.pos = n % self.capacity;
        }
    }

    /// Draws `idx.len()` indices uniformly (with replacement) from the stored transitions.
    pub fn sample_indices(&self, rng: &mut ChaCha8Rng, idx: &mut [usize]) {
        assert!(self.len > 0, "sampling from an empty replay buffer");
        for i in idx.iter_mut() {
            *i = rng.gen_range(0..self.len);
        }
    }

    /// Algorithm 1 line 22: a uniform minibatch (with replacement) of `idx.len()` rows into
    /// `tr` and the actions into `bins` or `actions` (see [`ReplayBuffer::gather`]); `idx`
    /// receives the indices.
    pub fn sample(
        &self,
        rng: &mut ChaCha8Rng,
        idx: &mut [usize],
        tr: &mut Transitions<f32>,
        bins: Option<&mut [u8]>,
        actions: Option<ArrayViewMut2<f32>>,
    ) {
        crate::nn::profile::timed(crate::nn::profile::Section::Gather, || {
            self.sample_indices(rng, idx);
            self.gather(
                idx,
                tr.obs.view_mut(),
                tr.next_obs.view_mut(),
                tr.reward.view_mut(),
                tr.terminated.view_mut(),
                bins,
                actions,
            );
        })
    }

    /// Copies the transitions `idx` into batch rows (obs, next obs, reward, termination
    /// as 0/1) and the actions into `bins` (row-major, `idx.len() x action_dim`) or
    /// `actions`, whichever this buffer stores.
    #[allow(clippy::too_many_arguments)]
    pub fn gather(
        &self,
        idx: &[usize],
        mut obs: ArrayViewMut2<f32>,
        mut next_obs: ArrayViewMut2<f32>,
        mut reward: ArrayViewMut1<f32>,
        mut terminated: ArrayViewMut1<f32>,
        bins: Option<&mut [u8]>,
        actions: Option<ArrayViewMut2<f32>>,
    ) {
        let (od, ad) = (self.obs_dim, self.action_dim);
        for (r, &i) in idx.iter().enumerate() {
            // The rows are random, so each one is a run of cache misses the hardware
            // prefetcher only catches up with halfway; asking for a few rows ahead keeps
            // several rows in flight (Humanoid: 2 x 1.5 KB a row; 7% of an ABQ update).
            if let Some(&ahead) = idx.get(r + PREFETCH_ROWS) {
                prefetch(&self.obs[ahead * od..(ahead + 1) * od]);
                prefetch(&self.next_obs[ahead * od..(ahead + 1) * od]);
            }
            for (dst, src) in obs
                .row_mut(r)
                .iter_mut()
                .zip(&self.obs[i * od..(i + 1) * od])
            {
                *dst = *src;
            }
            for (dst, src) in next_obs
                .row_mut(r)
                .iter_mut()
                .zip(&self.next_obs[i * od..(i + 1) * od])
            {
                *dst = *src;
            }
            reward[r] = self.rewards[i];
            terminated[r] = self.terminated[i] as f32;
        }
        if let Some(bins) = bins {
            for (r, &i) in idx.iter().enumerate() {
                bins[r * ad..(r + 1) * ad].copy_from_slice(&self.bins[i * ad..(i + 1) * ad]);
            }
        }
        if let Some(mut actions) = actions {
            for (r, &i) in idx.iter().enumerate() {
                for (dst, src) in actions
                    .row_mut(r)
                    .iter_mut()
                    .zip(&self.actions[i * ad..(i + 1) * ad])
                {
                    *dst = *src;
                }
            }
        }
    }
}

/// How many rows ahead [`ReplayBuffer::gather`] prefetches.
const PREFETCH_ROWS: usize = 4;

/// Asks the CPU to bring `xs` into cache (a hint: no effect on results).
#[inline]
#[allow(unsafe_code)]
fn prefetch(xs: &[f32]) {
    #[cfg(target_arch = "x86_64")]
    for line in xs.chunks(16) {
        // SAFETY: a prefetch only hints the cache; it never faults or changes memory, and
        // the address is inside `xs` anyway.
        unsafe {
            use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
            _mm_prefetch::<_MM_HINT_T0>(line.as_ptr().cast());
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = xs;
}

/// Values staged per write or read call when (de)serialising.
const CHUNK: usize = 16 * 1024;

fn write_f32s(w: &mut impl Write, xs: &[f32]) -> std::io::Result<()> {
    let mut buf = Vec::with_capacity(CHUNK * 4);
    for c in xs.chunks(CHUNK) {
        buf.clear();
        c.iter()
            .for_each(|x| buf.extend_from_slice(&x.to_le_bytes()));
        w.write_all(&buf)?;
    }
    Ok(())
}

fn read_f32s(r: &mut impl Read, xs: &mut [f32]) -> std::io::Result<()> {
    let mut buf = vec![0u8; CHUNK * 4];
    for c in xs.chunks_mut(CHUNK) {
        let b = &mut buf[..c.len() * 4];
        r.read_exact(b)?;
        for (x, q) in c.iter_mut().zip(b.chunks_exact(4)) {
            *x = f32::from_le_bytes([q[0], q[1], q[2], q[3]]);
        }
    }
    Ok(())
}

impl ReplayBuffer {
    /// Ring position: the slot the next push writes.
    pub fn position(&self) -> usize {
        self.pos
    }

    /// Writes the filled part (slots `0..len`) and the ring position in a compact binary
    /// layout: magic, six little-endian u64 (capacity, obs_dim, action_dim, storage,
    /// len, pos), then obs, next obs, actions (u8 bins or f32), rewards (f32) and
    /// termination flags (u8), each `len` rows, little-endian.
    pub fn write_to(&self, w: &mut impl Write) -> std::io::Result<()> {
        w.write_all(MAGIC)?;
        let storage = match self.storage {
            ActionStorage::Bins => 0u64,
            ActionStorage::Continuous => 1,
        };
        for v in [
            self.capacity as u64,
            self.obs_dim as u64,
            self.action_dim as u64,
            storage,
            self.len as u64,
            self.pos as u64,
        ] {
            w.write_all(&v.to_le_bytes())?;
        }
        let (n, od, ad) = (self.len, self.obs_dim, self.action_dim);
        write_f32s(w, &self.obs[..n * od])?;
        write_f32s(w, &self.next_obs[..n * od])?;
        match self.storage {
            ActionStorage::Bins => w.write_all(&self.bins[..n * ad])?,
            ActionStorage::Continuous => write_f32s(w, &self.actions[..n * ad])?,
        }
        write_f32s(w, &self.rewards[..n])?;
        w.write_all(&self.terminated[..n])
    }

    /// Reads a buffer written by [`ReplayBuffer::write_to`] into this one, which must
    /// have the same capacity, dimensions and action storage (the job's config).
    pub fn read_from(&mut self, r: &mut impl Read) -> Result<(), String> {
        let io = |e: std::io::Error| format!("replay buffer: {e}");
        let mut magic = [0u8; 8];
        r.read_exact(&mut magic).map_err(io)?;
        if &magic != MAGIC {
            return Err("replay buffer: not an abq-bench replay file (bad magic)".into());
        }
        let mut head = [0u64; 6];
        for h in head.iter_mut() {
            let mut b = [0u8; 8];
            r.read_exact(&mut b).map_err(io)?;
            *h = u64::from_le_bytes(b);
        }
        let storage = match self.storage {
            ActionStorage::Bins => 0u64,
            ActionStorage::Continuous => 1,
        };
        let expect = [
            self.capacity as u64,
            self.obs_dim as u64,
            self.action_dim as u64,
            storage,
        ];
        if head[..4] != expect {
            return Err(format!(
                "replay buffer: shape (capacity, obs, action, storage) {:?} does not fit the job's {:?}",
                &head[..4],
                expect
            ));
        }
        let (len, pos) = (head[4] as usize, head[5] as usize);
        let ring_ok = if len < self.capacity {
            pos == len
        } else {
            pos < self.capacity
        };
        if len > self.capacity || !ring_ok {
            return Err(format!(
                "replay buffer: len {len} and position {pos} impossible for capacity {}",
                self.capacity
            ));
        }
        let (od, ad) = (self.obs_dim, self.action_dim);
        read_f32s(r, &mut self.obs[..len * od]).map_err(io)?;
        read_f32s(r, &mut self.next_obs[..len * od]).map_err(io)?;
        match self.storage {
            ActionStorage::Bins => r.read_exact(&mut self.bins[..len * ad]).map_err(io)?,
            ActionStorage::Continuous => read_f32s(r, &mut self.actions[..len * ad]).map_err(io)?,
        }
        read_f32s(r, &mut self.rewards[..len]).map_err(io)?;
        r.read_exact(&mut self.terminated[..len]).map_err(io)?;
        let mut extra = [0u8; 1];
        if r.read(&mut extra).map_err(io)? != 0 {
            return Err("replay buffer: trailing bytes after the last row".into());
        }
        self.len = len;
        self.pos = pos;
        Ok(())
    }
}

/// The part of a minibatch that every agent's batch has, whatever its actions are:
/// (s, r, terminated, s') by rows.
#[derive(Debug, Clone)]
pub struct Transitions<F> {
    /// Observations.
    pub obs: Array2<F>,
    /// Next observations.
    pub next_obs: Array2<F>,
    /// Rewards.
    pub reward: Array1<F>,
    /// 1 where the episode terminated (truncation is stored as 0 and bootstraps).
    pub terminated: Array1<F>,
}

impl<F: Scalar> Transitions<F> {
    /// Zeroed rows.
    pub fn zeros(batch: usize, obs_dim: usize) -> Transitions<F> {
        Transitions {
            obs: Array2::zeros((batch, obs_dim)),
            next_obs: Array2::zeros((batch, obs_dim)),
            reward: Array1::zeros(batch),
            terminated: Array1::zeros(batch),
        }
    }
}

/// A gathered minibatch of a bins buffer: obs, next obs, rewards, terminated flags, bins.
pub type GatheredBins = (
    ndarray::Array2<f32>,
    ndarray::Array2<f32>,
    ndarray::Array1<f32>,
    ndarray::Array1<f32>,
    Vec<u8>,
);

impl ReplayBuffer {
    /// The transitions at `idx` of a bins buffer, in fresh arrays (tests, inspection; the
    /// agents gather into their own batches with [`ReplayBuffer::gather`]).
    pub fn gather_bins(&self, idx: &[usize]) -> GatheredBins {
        let n = idx.len();
        let (mut o, mut next) = (
            ndarray::Array2::zeros((n, self.obs_dim)),
            ndarray::Array2::zeros((n, self.obs_dim)),
        );
        let (mut r, mut d) = (ndarray::Array1::zeros(n), ndarray::Array1::zeros(n));
        let mut bins = vec![0u8; n * self.action_dim];
        self.gather(
            idx,
            o.view_mut(),
            next.view_mut(),
            r.view_mut(),
            d.view_mut(),
            Some(&mut bins),
            None,
        );
        (o, next, r, d, bins)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn ring_overwrites_the_oldest_and_gathers_what_was_stored() {
        let mut b = ReplayBuffer::new(3, 2, 2, ActionStorage::Bins);
        for t in 0..5u8 {
            let o = [t as f32, 0.5];
            let n = [t as f32 + 1.0, 0.5];
            b.push_bins(&o, &[t, 24 - t], t as f64 * 0.5, &n, t == 4);
        }
        assert_eq!(b.len(), 3);
        // Slot 0 holds t=3, slot 1 t=4, slot 2 t=2.
        let idx = [1usize, 2, 0];
        let (o, n, r, d, bins) = b.gather_bins(&idx);
        assert_eq!(o.column(0).to_vec(), vec![4.0, 2.0, 3.0]);
        assert_eq!(n.column(0).to_vec(), vec![5.0, 3.0, 4.0]);
        assert_eq!(r.to_vec(), vec![2.0, 1.0, 1.5]);
        assert_eq!(d.to_vec(), vec![1.0, 0.0, 0.0]);
        assert_eq!(bins, [4, 20, 2, 22, 3, 21]);
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut ix = [0usize; 100];
        b.sample_indices(&mut rng, &mut ix);
        assert!(ix.iter().all(|&i| i < 3));
        assert!((0..3).all(|k| ix.contains(&k)));
    }

    #[test]
    fn replicate_to_repeats_the_stored_rows_up_to_the_capacity() {
        let mut b = ReplayBuffer::new(7, 1, 1, ActionStorage::Bins);
        for t in 0..3u8 {
            b.push_bins(&[t as f32], &[t], t as f64, &[t as f32 + 0.5], t == 2);
        }
        b.replicate_to(100);
        assert_eq!((b.len(), b.pos), (7, 0));
        let (o, n, r, d, bins) = b.gather_bins(&[0, 1, 2, 3, 4, 5, 6]);
        assert_eq!(o.column(0).to_vec(), [0.0, 1.0, 2.0, 0.0, 1.0, 2.0, 0.0]);
        assert_eq!(n.column(0).to_vec(), [0.5, 1.5, 2.5, 0.5, 1.5, 2.5, 0.5]);
        assert_eq!(r.to_vec(), [0.0, 1.0, 2.0, 0.0, 1.0, 2.0, 0.0]);
        assert_eq!(d.to_vec(), [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0]);
        assert_eq!(bins, [0, 1, 2, 0, 1, 2, 0]);
        // A wrapped ring is left alone.
        b.push_bins(&[9.0], &[9], 9.0, &[9.5], false);
        b.replicate_to(7);
        assert_eq!((b.len(), b.pos), (7, 1));
    }

    #[test]
    fn a_saved_buffer_reads_back_identically_and_refuses_other_shapes() {
        for storage in [ActionStorage::Bins, ActionStorage::Continuous] {
            let mut b = ReplayBuffer::new(4, 3, 2, storage);
            for t in 0..6u8 {
                let (o, n) = ([t as f32, 0.25, -1.0], [t as f32 + 0.5, 1.0, 2.0]);
                match storage {
                    ActionStorage::Bins => b.push_bins(&o, &[t, 2 * t], t as f64, &n, t % 2 == 0),
                    ActionStorage::Continuous => {
                        b.push_continuous(&o, &[0.5, -0.5], t as f64, &n, t % 2 == 0)
                    }
                }
            }
            let mut bytes = Vec::new();
            b.write_to(&mut bytes).unwrap();
            let mut c = ReplayBuffer::new(4, 3, 2, storage);
            c.read_from(&mut bytes.as_slice()).unwrap();
            assert_eq!((c.len(), c.position()), (4, 2));
            assert_eq!(format!("{b:?}"), format!("{c:?}"));
            let mut other = ReplayBuffer::new(5, 3, 2, storage);
            let e = other.read_from(&mut bytes.as_slice()).unwrap_err();
            assert!(e.contains("does not fit"), "{e}");
            let e = c.read_from(&mut &bytes[..bytes.len() - 1]).unwrap_err();
            assert!(e.contains("replay buffer"), "{e}");
        }
    }

    #[test]
    fn memory_per_transition_is_within_the_bound() {
        for (od, ad) in [(17, 6), (376, 17), (3, 1)] {
            let bound = (2 * od + ad + 2) * 4;
            assert!(ReplayBuffer::bytes_per_transition(od, ad, ActionStorage::Bins) <= bound);
            assert!(ReplayBuffer::bytes_per_transition(od, ad, ActionStorage::Continuous) <= bound);
        }
        assert_eq!(
            ReplayBuffer::bytes_per_transition(376, 17, ActionStorage::Bins),
            3030
        );
    }
}
