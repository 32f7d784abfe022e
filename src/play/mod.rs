//! `abq-bench play`: a finished job's trained agent back from its folder (config.yaml and
//! agent.safetensors), greedy episodes, and optionally a video of them.
//!
//! With the job's own test seed, the episodes are the job's test phase again: the same
//! env seed on the first reset, the same RNG stream, the agent's weights as saved. So
//! they reproduce test.csv bit for bit on the machine kind that ran the job, which also
//! proves that the weights were saved and loaded whole.

pub mod draw;
pub mod video;

use crate::agent::{make_agent, Agent};
use crate::env::{self, Env, ModelSource, View};
use crate::input;
use crate::mujoco::render::{Camera, Renderer};
use crate::results::{self, TestRow};
use crate::rng::JobStreams;
use crate::run::rollout::{run_episode_watched, RolloutError};
use crate::sweep::config::JobConfig;
use std::path::{Path, PathBuf};

/// Why a job cannot be played.
#[derive(Debug, thiserror::Error)]
pub enum PlayError {
    /// The folder is not a job folder of `abq-bench run`, or its files do not fit.
    #[error("{path}: {message}")]
    Job { path: String, message: String },
    /// The env or the agent failed during an episode.
    #[error("episode {episode}: {message}")]
    Episode { episode: usize, message: String },
    /// Rendering or writing the video failed.
    #[error("video: {0}")]
    Video(String),
}

/// Why a frame could not be recorded.
#[derive(Debug, thiserror::Error)]
pub enum FrameError {
    /// MuJoCo's renderer failed.
    #[error("{0}")]
    Render(crate::mujoco::MjError),
    /// The 2D canvas failed.
    #[error("{0}")]
    Draw(draw::DrawError),
    /// A non-MuJoCo view reached the MuJoCo renderer.
    #[error("a MuJoCo renderer got another env's view")]
    NotMujoco,
    /// The video did not take the frame.
    #[error("{0}")]
    Video(video::VideoError),
}

fn job_err(path: &Path, message: impl Into<String>) -> PlayError {
    PlayError::Job {
        path: path.display().to_string(),
        message: message.into(),
    }
}

/// A finished job: its config and its trained agent.
pub struct Job {
    /// The job's folder.
    pub dir: PathBuf,
    /// Its resolved config (config.yaml).
    pub cfg: JobConfig,
    agent: Box<dyn Agent>,
}

impl Job {
    /// Reads `dir/config.yaml` and loads `dir/agent.safetensors` into a fresh agent of
    /// the job's kind and shape.
    pub fn open(dir: &Path, models: &ModelSource) -> Result<Job, PlayError> {
        let cfg_path = dir.join("config.yaml");
        match std::fs::metadata(dir) {
            Ok(m) if m.is_dir() => {}
            Ok(_) => {
                return Err(job_err(
                    dir,
                    "is a file, not a folder: play takes a job folder (RESULTS/<env>/<algo>/seed-<k>, as `abq-bench run` writes it), not an experiment file",
                ))
            }
            Err(_) => {
                return Err(job_err(
                    dir,
                    "no such folder: play takes a job folder (RESULTS/<env>/<algo>/seed-<k>)",
                ))
            }
        }
        let text = input::read_text_bounded(&cfg_path, input::SWEEP_MAX_BYTES, "a job config")
            .map_err(|e| {
            job_err(&cfg_path, format!("cannot read it ({e}): is this a job folder (DIR/<env>/<algo>/seed-<k>) of `abq-bench run`?"))
        })?;
        let cfg: JobConfig = serde_yaml::from_str(&text)
            .map_err(|e| job_err(&cfg_path, format!("not a job config: {e}")))?;
        let weights = dir.join("agent.safetensors");
        match std::fs::metadata(&weights) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(job_err(
                    &weights,
                    "not found: the job has not finished, or ran with --no-weights",
                ))
            }
            Err(e) => return Err(job_err(&weights, format!("cannot read it: {e}"))),
            // A folder, a device (a symlink to /dev/zero) or a FIFO is named as what it
            // is, before anything reads it.
            Ok(m) => input::check_regular(&m, u64::MAX, "a weights file")
                .map_err(|e| job_err(&weights, e.to_string()))?,
        }
        let env = env::make(&cfg.env, &cfg.env_kwargs, models)
            .map_err(|e| job_err(&cfg_path, e.to_string()))?;
        let spec = env.spec();
        // The initial weights are overwritten by the load; the RNG only shapes them.
        let mut rng = JobStreams::of(cfg.seed, cfg.rng_streams).agent_init();
        let mut agent = make_agent(
            &cfg.agent,
            spec.obs_dim,
            &spec.action_low,
            &spec.action_high,
            &mut rng,
        )
        .map_err(|e| job_err(&cfg_path, e.to_string()))?;
        agent
            .load(&weights)
            .map_err(|e| job_err(&weights, e.to_string()))?;
        Ok(Job {
            dir: dir.to_path_buf(),
            cfg,
            agent,
        })
    }

    /// The seed of the job's own test phase (its first test reset).
    pub fn test_seed(&self) -> u64 {
        JobStreams::of(self.cfg.seed, self.cfg.rng_streams).test_seed()
    }
}

/// What to play.
#[derive(Debug, Clone)]
pub struct PlayOptions {
    /// Greedy episodes.
    pub episodes: usize,
    /// Seed of the first reset (the job's test seed reproduces test.csv).
    pub seed: u64,
}

/// Greedy episodes of `job`'s agent, each reported to `on_episode` as it ends, and every
/// frame to `recorder` when there is one.
pub fn play(
    job: &mut Job,
    opts: &PlayOptions,
    models: &ModelSource,
    mut recorder: Option<&mut Recorder>,
    mut on_episode: impl FnMut(&TestRow),
) -> Result<Vec<TestRow>, PlayError> {
    let mut env = env::make(&job.cfg.env, &job.cfg.env_kwargs, models)
        .map_err(|e| job_err(&job.dir, e.to_string()))?;
    // The job's own test phase: its test streams, as the run's test phase begins them
    // (run::state::JobState::begin_tests) on a fresh env. Another env seed resets with
    // that seed and gets the test loop stream of a layout-1 job of that seed.
    let own = opts.seed == job.test_seed();
    let mut rng = if own {
        let streams = JobStreams::of(job.cfg.seed, job.cfg.rng_streams);
        env.set_reset_rng(streams.test_env());
        streams.test_loop()
    } else {
        JobStreams::of(opts.seed, 1).test_loop()
    };
    // Grown as episodes end: never an allocation sized by a count from the command line.
    let mut rows = Vec::new();
    for ep in 0..opts.episodes {
        let seed = (ep == 0 && !own).then_some(opts.seed);
        let stats = run_episode_watched(
            env.as_mut(),
            job.agent.as_mut(),
            false,
            seed,
            &mut rng,
            |e: &dyn Env| match recorder.as_deref_mut() {
                Some(r) => r.record(e.view()).map_err(|e| e.to_string()),
                None => Ok(()),
            },
        )
        .map_err(|e| match e {
            RolloutError::Watcher(m) => PlayError::Video(m),
            e => PlayError::Episode {
                episode: ep,
                message: e.to_string(),
            },
        })?;
        let row = TestRow {
            episode: ep,
            ret: stats.ret,
            length: stats.length,
        };
        on_episode(&row);
        rows.push(row);
    }
    Ok(rows)
}

/// How played episodes compare with the job's test.csv.
#[derive(Debug, Clone, PartialEq)]
pub enum Reproduction {
    /// Every episode's return and length equal the file's, bit for bit.
    Same { episodes: usize },
    /// The first episode that differs.
    Differs {
        episode: usize,
        played: (f64, usize),
        recorded: (f64, usize),
    },
    /// Nothing to compare with (another seed, or no test.csv), and why.
    NotCompared(String),
}

/// Compares `rows` (played from the job's test seed) with `dir/test.csv`.
pub fn compare(job: &Job, opts: &PlayOptions, rows: &[TestRow]) -> Reproduction {
    if opts.seed != job.test_seed() {
        return Reproduction::NotCompared(format!(
            "seed {} is not the job's test seed {}",
            opts.seed,
            job.test_seed()
        ));
    }
    let path = job.dir.join("test.csv");
    let recorded: Vec<TestRow> = match results::read_csv(&path) {
        Ok(r) => r,
        Err(e) => return Reproduction::NotCompared(e.to_string()),
    };
    for (p, r) in rows.iter().zip(&recorded) {
        if p.ret.to_bits() != r.ret.to_bits() || p.length != r.length {
            return Reproduction::Differs {
                episode: p.episode,
                played: (p.ret, p.length),
                recorded: (r.ret, r.length),
            };
        }
    }
    Reproduction::Same {
        episodes: rows.len().min(recorded.len()),
    }
}

/// How frames are made: MuJoCo's renderer for MuJoCo envs, a 2D canvas for the others.
enum Painter {
    Mujoco(Box<Renderer>),
    Flat(draw::Canvas),
}

/// Draws every step of the played episodes into a video.
pub struct Recorder {
    painter: Painter,
    video: Option<video::Video>,
    /// Record every k-th frame.
    every: usize,
    /// Stop recording after this many frames (the episodes go on).
    max_frames: Option<usize>,
    seen: usize,
}

/// Video settings.
#[derive(Debug, Clone)]
pub struct VideoOptions {
    /// The .mp4 or .gif to write.
    pub path: PathBuf,
    /// Frame size (default: Gymnasium's render size of the env).
    pub size: Option<(usize, usize)>,
    /// Frames per second (default: the env's `render_fps`, over `every`).
    pub fps: Option<f64>,
    /// Keep every k-th frame.
    pub every: usize,
    /// At most this many frames.
    pub max_frames: Option<usize>,
}

/// Gymnasium's default render size and `metadata["render_fps"]` of an env.
pub fn render_defaults(env_id: &str, dt: f64) -> ((usize, usize), f64) {
    match env::registry::lookup(env_id)
        .ok()
        .and_then(|e| e.model_file())
    {
        // MujocoEnv: DEFAULT_SIZE 480 and render_fps = round(1 / dt).
        Some(_) => ((480, 480), (1.0 / dt).round()),
        None if env_id.starts_with("Pendulum") => ((500, 500), 30.0),
        // BipedalWalker: VIEWPORT_W x VIEWPORT_H, FPS.
        None => ((600, 400), (1.0 / dt).round()),
    }
}

impl Recorder {
    /// A recorder for `job`'s env: MuJoCo's offscreen renderer from the model's `track`
    /// camera (what Gymnasium's v4 `rgb_array` uses), or the 2D canvas.
    pub fn new(
        job: &Job,
        opts: &VideoOptions,
        models: &ModelSource,
    ) -> Result<Recorder, PlayError> {
        let every = opts.every.max(1);
        let env = env::make(&job.cfg.env, &job.cfg.env_kwargs, models)
            .map_err(|e| job_err(&job.dir, e.to_string()))?;
        let (size, fps) = render_defaults(&job.cfg.env, env.spec().dt);
        let (w, h) = opts.size.unwrap_or(size);
        let fps = opts.fps.unwrap_or(fps / every as f64);
        let model_file = env::registry::lookup(&job.cfg.env)
            .ok()
            .and_then(|e| e.model_file());
        let painter = match model_file {
            Some(file) => {
                let model = models
                    .load(file)
                    .map_err(|e| PlayError::Video(e.to_string()))?;
                let r = Renderer::new(model, w, h, &Camera::Named("track".into()))
                    .map_err(|e| PlayError::Video(e.to_string()))?;
                Painter::Mujoco(Box::new(r))
            }
            None => Painter::Flat(draw::Canvas::new(w, h)),
        };
        let video = video::Video::create(&opts.path, w, h, fps)
            .map_err(|e| PlayError::Video(e.to_string()))?;
        Ok(Recorder {
            painter,
            video: Some(video),
            every,
            max_frames: opts.max_frames,
            seen: 0,
        })
    }

    /// One frame of `view`, if it is one to keep.
    pub fn record(&mut self, view: View<'_>) -> Result<(), FrameError> {
        let k = self.seen;
        self.seen += 1;
        let Some(video) = self.video.as_mut() else {
            return Ok(());
        };
        if !k.is_multiple_of(self.every) || self.max_frames.is_some_and(|m| video.frames() >= m) {
            return Ok(());
        }
        let rgb = match (&mut self.painter, &view) {
            (Painter::Mujoco(r), View::Mujoco { qpos, qvel }) => {
                r.frame(qpos, qvel).map_err(FrameError::Render)?
            }
            (Painter::Flat(c), v) => c.draw(v).map_err(FrameError::Draw)?,
            (Painter::Mujoco(_), _) => return Err(FrameError::NotMujoco),
        };
        video.push(rgb).map_err(FrameError::Video)
    }

    /// Closes the video; returns its path and frame count.
    pub fn finish(&mut self) -> Result<(PathBuf, usize), PlayError> {
        let video = self
            .video
            .take()
            .ok_or_else(|| PlayError::Video("already finished".into()))?;
        let n = video.frames();
        let path = video
            .finish()
            .map_err(|e| PlayError::Video(e.to_string()))?;
        Ok((path, n))
    }

    /// What draws the frames, for the record ("MuJoCo 2.2.2 on EGL (Mesa Project)").
    pub fn renderer_name(&self) -> String {
        match &self.painter {
            Painter::Mujoco(r) => format!(
                "MuJoCo {} offscreen on EGL ({})",
                crate::mujoco::version_string(),
                r.vendor()
            ),
            Painter::Flat(_) => "2D canvas (Gymnasium's pygame drawing)".into(),
        }
    }
}
