//! Video files from RGB frames: GIF through the `gif` crate (image-rs, with its NeuQuant
//! palette per frame), MP4 (H.264) through Debian's `ffmpeg` as a subprocess fed raw
//! frames on stdin. The format follows the file's extension.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};

/// Why a video cannot be written; each message names the file or the tool.
#[derive(Debug, thiserror::Error)]
pub enum VideoError {
    /// The name ends in neither `.mp4` nor `.gif`.
    #[error("{0}: the video file must end in .mp4 or .gif")]
    Extension(String),
    /// Something other than a regular file is at the video's name.
    #[error("{path}: is {what}; the video would replace it: give a file name")]
    NotAFile { path: String, what: &'static str },
    /// Something other than a regular file is at the `.partial` name.
    #[error("{path}: is {what}, where the video is written before it is moved into place")]
    PartialNotAFile { path: String, what: &'static str },
    /// The folder the video goes into does not exist.
    #[error("{path}: the folder {folder} does not exist")]
    NoFolder { path: String, folder: String },
    /// A frame rate that is not a positive number.
    #[error("--fps {0}: must be a positive number")]
    Fps(f64),
    /// The name cannot be written safely (a symlink, FIFO or folder is there).
    #[error("{path}: {error}")]
    Target { path: String, error: std::io::Error },
    /// The `.partial` file cannot be created.
    #[error("cannot create {path}: {error}")]
    Create { path: String, error: std::io::Error },
    /// A frame size GIF cannot store (16 bits a side).
    #[error("{width}x{height} is too large for a GIF")]
    TooLargeForGif { width: usize, height: usize },
    /// The GIF encoder failed on the `.partial` file.
    #[error("{path}: {message}")]
    Gif { path: String, message: String },
    /// A frame of the wrong size.
    #[error("a frame of {bytes} bytes for a {width}x{height} video")]
    FrameSize {
        bytes: usize,
        width: usize,
        height: usize,
    },
    /// ffmpeg closed its input.
    #[error("ffmpeg stopped taking frames: {0}")]
    FfmpegStopped(std::io::Error),
    /// A frame after the video was closed.
    #[error("the video is closed")]
    Closed,
    /// `finish` on a video without frames.
    #[error("no frames to write")]
    NoFrames,
    /// ffmpeg could not be waited for.
    #[error("waiting for ffmpeg: {0}")]
    FfmpegWait(std::io::Error),
    /// ffmpeg exited with an error.
    #[error("ffmpeg failed ({status}): {stderr}")]
    FfmpegFailed { status: String, stderr: String },
    /// The finished `.partial` file cannot be renamed to the video's name.
    #[error("cannot move {path} into place: {error}")]
    Move { path: String, error: std::io::Error },
    /// No ffmpeg on PATH.
    #[error("ffmpeg is not installed (needed for .mp4): apt-get install ffmpeg (scripts/setup.sh does), or write a .gif")]
    FfmpegMissing,
    /// ffmpeg could not be started.
    #[error("cannot start ffmpeg: {0}")]
    FfmpegStart(std::io::Error),
}

/// An error of the GIF encoder (or its file) on `path`.
fn gif_err<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> VideoError + '_ {
    move |e| VideoError::Gif {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// A video being written. Frames go in with [`Video::push`]; [`Video::finish`] closes the
/// file (a video dropped without `finish` is removed, never left half-written).
pub struct Video {
    path: PathBuf,
    tmp: PathBuf,
    size: (usize, usize),
    frames: usize,
    sink: Sink,
}

enum Sink {
    Gif(Box<gif::Encoder<std::io::BufWriter<std::fs::File>>>, u16),
    Mp4(Child, Option<ChildStdin>),
    Done,
}

/// The container, from the file name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// `.gif`
    Gif,
    /// `.mp4`
    Mp4,
}

impl Format {
    /// The format of `path` from its extension.
    pub fn of(path: &Path) -> Result<Format, VideoError> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase())
        {
            Some(e) if e == "gif" => Ok(Format::Gif),
            Some(e) if e == "mp4" => Ok(Format::Mp4),
            _ => Err(VideoError::Extension(path.display().to_string())),
        }
    }
}

/// Refuses a video path that could only fail after the episodes were played: not
/// .mp4 or .gif, an existing folder (or anything but a regular file) in its place, a
/// folder that does not exist, or a leftover `.partial` that is not a file.
pub fn check_path(path: &Path) -> Result<Format, VideoError> {
    let format = Format::of(path)?;
    let what = |m: &std::fs::Metadata| {
        if m.is_dir() {
            "a directory"
        } else {
            "not a regular file"
        }
    };
    if let Ok(m) = std::fs::metadata(path) {
        if !m.is_file() {
            return Err(VideoError::NotAFile {
                path: path.display().to_string(),
                what: what(&m),
            });
        }
    }
    let tmp = partial_path(path);
    if let Ok(m) = std::fs::symlink_metadata(&tmp) {
        if !m.is_file() {
            return Err(VideoError::PartialNotAFile {
                path: tmp.display().to_string(),
                what: what(&m),
            });
        }
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !parent.is_dir() {
        return Err(VideoError::NoFolder {
            path: path.display().to_string(),
            folder: parent.display().to_string(),
        });
    }
    Ok(format)
}

/// `path.partial`, where a video is written until it is complete.
fn partial_path(path: &Path) -> PathBuf {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".partial");
    PathBuf::from(tmp)
}

impl Video {
    /// Starts `path` (written as `path.partial`, renamed by `finish`) for `width` x
    /// `height` frames at `fps` frames per second.
    pub fn create(path: &Path, width: usize, height: usize, fps: f64) -> Result<Video, VideoError> {
        let format = check_path(path)?;
        if !(fps.is_finite() && fps > 0.0) {
            return Err(VideoError::Fps(fps));
        }
        // Refused before any frame is rendered: a symlink, FIFO or folder at the name.
        crate::fsafe::check_target(path).map_err(|error| VideoError::Target {
            path: path.display().to_string(),
            error,
        })?;
        let tmp = partial_path(path);
        // The temp file is made new by this process (never a name planted there); ffmpeg
        // then writes the file it was given, which is that one.
        let fresh = || {
            crate::fsafe::create_fresh(&tmp).map_err(|error| VideoError::Create {
                path: tmp.display().to_string(),
                error,
            })
        };
        let sink = match format {
            Format::Gif => {
                let (w, h) = (u16::try_from(width), u16::try_from(height));
                let (Ok(w), Ok(h)) = (w, h) else {
                    return Err(VideoError::TooLargeForGif { width, height });
                };
                let mut enc = gif::Encoder::new(std::io::BufWriter::new(fresh()?), w, h, &[])
                    .map_err(gif_err(&tmp))?;
                enc.set_repeat(gif::Repeat::Infinite)
                    .map_err(gif_err(&tmp))?;
                // GIF delays are in 1/100 s; viewers slow delays under 2 down to 10, so
                // faster videos play at 50 fps.
                let delay = (100.0 / fps).round().max(2.0) as u16;
                Sink::Gif(Box::new(enc), delay)
            }
            Format::Mp4 => {
                drop(fresh()?);
                spawn_ffmpeg(&tmp, width, height, fps).inspect_err(|_| {
                    let _ = std::fs::remove_file(&tmp);
                })?
            }
        };
        Ok(Video {
            path: path.to_path_buf(),
            tmp,
            size: (width, height),
            frames: 0,
            sink,
        })
    }

    /// Appends one frame (`width * height * 3` RGB bytes, top row first).
    pub fn push(&mut self, rgb: &[u8]) -> Result<(), VideoError> {
        let (w, h) = self.size;
        if rgb.len() != w * h * 3 {
            return Err(VideoError::FrameSize {
                bytes: rgb.len(),
                width: w,
                height: h,
            });
        }
        match &mut self.sink {
            Sink::Gif(enc, delay) => {
                let mut frame = gif::Frame::from_rgb_speed(w as u16, h as u16, rgb, 10);
                frame.delay = *delay;
                enc.write_frame(&frame).map_err(gif_err(&self.tmp))?;
            }
            Sink::Mp4(_, Some(stdin)) => stdin.write_all(rgb).map_err(VideoError::FfmpegStopped)?,
            Sink::Mp4(_, None) | Sink::Done => return Err(VideoError::Closed),
        }
        self.frames += 1;
        Ok(())
    }

    /// Frames written so far.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Closes the file and moves it into place; returns its path.
    pub fn finish(mut self) -> Result<PathBuf, VideoError> {
        if self.frames == 0 {
            return Err(VideoError::NoFrames);
        }
        match std::mem::replace(&mut self.sink, Sink::Done) {
            Sink::Gif(enc, _) => {
                let mut w = enc.into_inner().map_err(gif_err(&self.tmp))?;
                w.flush().map_err(gif_err(&self.tmp))?;
            }
            Sink::Mp4(child, stdin) => {
                drop(stdin);
                let out = child.wait_with_output().map_err(VideoError::FfmpegWait)?;
                if !out.status.success() {
                    return Err(VideoError::FfmpegFailed {
                        status: out.status.to_string(),
                        stderr: String::from_utf8_lossy(&out.stderr).trim().to_string(),
                    });
                }
            }
            Sink::Done => {}
        }
        self.rename()
    }

    fn rename(&self) -> Result<PathBuf, VideoError> {
        crate::fsafe::check_target(&self.path)
            .and_then(|()| std::fs::rename(&self.tmp, &self.path))
            .map_err(|e| {
                // Nothing half-made is left behind (Drop keeps a finished tmp otherwise).
                let _ = std::fs::remove_file(&self.tmp);
                VideoError::Move {
                    path: self.tmp.display().to_string(),
                    error: e,
                }
            })?;
        Ok(self.path.clone())
    }
}

impl Drop for Video {
    fn drop(&mut self) {
        if let Sink::Mp4(child, stdin) = &mut self.sink {
            drop(stdin.take());
            let _ = child.kill();
            let _ = child.wait();
        }
        if !matches!(self.sink, Sink::Done) || !self.path.exists() {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// `path` as ffmpeg's `file:` URL.
fn file_url(path: &Path) -> std::ffi::OsString {
    let mut url = std::ffi::OsString::from("file:");
    url.push(path);
    url
}

/// `ffmpeg` reading raw RGB frames on stdin and writing H.264 in yuv420p (what browsers
/// and players expect; odd sizes are padded to even).
fn spawn_ffmpeg(tmp: &Path, width: usize, height: usize, fps: f64) -> Result<Sink, VideoError> {
    let mut cmd = Command::new("ffmpeg");
    cmd.args(["-hide_banner", "-loglevel", "error", "-y"])
        .args(["-f", "rawvideo", "-pix_fmt", "rgb24"])
        .args(["-s", &format!("{width}x{height}"), "-r", &format!("{fps}")])
        .args(["-i", "-", "-an"])
        .args(["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"])
        .args(["-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "23"])
        .args(["-f", "mp4"])
        // `file:` makes ffmpeg read the rest as a file name: `-x.mp4` is not an option
        // and `pipe:1.mp4` not its stdout.
        .arg(file_url(tmp))
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    let mut child = cmd.spawn().map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => VideoError::FfmpegMissing,
        _ => VideoError::FfmpegStart(e),
    })?;
    let stdin = child.stdin.take();
    Ok(Sink::Mp4(child, stdin))
}
