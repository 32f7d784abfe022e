//! Video files from RGB frames: GIF through the `gif` crate (image-rs, with its NeuQuant
//! palette per frame), MP4 (H.264) through Debian's `ffmpeg` as a subprocess fed raw
//! frames on stdin. The format follows the file's extension.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};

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
    pub fn of(path: &Path) -> Result<Format, String> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase())
        {
            Some(e) if e == "gif" => Ok(Format::Gif),
            Some(e) if e == "mp4" => Ok(Format::Mp4),
            _ => Err(format!(
                "{}: the video file must end in .mp4 or .gif",
                path.display()
            )),
        }
    }
}

/// Refuses a video path that could only fail after the episodes were played: not
/// .mp4 or .gif, an existing folder (or anything but a regular file) in its place, a
/// folder that does not exist, or a leftover `.partial` that is not a file.
pub fn check_path(path: &Path) -> Result<Format, String> {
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
            return Err(format!(
                "{}: is {}; the video would replace it: give a file name",
                path.display(),
                what(&m)
            ));
        }
    }
    let tmp = partial_path(path);
    if let Ok(m) = std::fs::symlink_metadata(&tmp) {
        if !m.is_file() {
            return Err(format!(
                "{}: is {}, where the video is written before it is moved into place",
                tmp.display(),
                what(&m)
            ));
        }
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !parent.is_dir() {
        return Err(format!(
            "{}: the folder {} does not exist",
            path.display(),
            parent.display()
        ));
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
    pub fn create(path: &Path, width: usize, height: usize, fps: f64) -> Result<Video, String> {
        let format = check_path(path)?;
        if !(fps.is_finite() && fps > 0.0) {
            return Err(format!("--fps {fps}: must be a positive number"));
        }
        // Refused before any frame is rendered: a symlink, FIFO or folder at the name.
        crate::fsafe::check_target(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let tmp = partial_path(path);
        // The temp file is made new by this process (never a name planted there); ffmpeg
        // then writes the file it was given, which is that one.
        let fresh = || {
            crate::fsafe::create_fresh(&tmp)
                .map_err(|e| format!("cannot create {}: {e}", tmp.display()))
        };
        let sink = match format {
            Format::Gif => {
                let (w, h) = (u16::try_from(width), u16::try_from(height));
                let (Ok(w), Ok(h)) = (w, h) else {
                    return Err(format!("{width}x{height} is too large for a GIF"));
                };
                let mut enc = gif::Encoder::new(std::io::BufWriter::new(fresh()?), w, h, &[])
                    .map_err(|e| format!("{}: {e}", tmp.display()))?;
                enc.set_repeat(gif::Repeat::Infinite)
                    .map_err(|e| format!("{}: {e}", tmp.display()))?;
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
    pub fn push(&mut self, rgb: &[u8]) -> Result<(), String> {
        let (w, h) = self.size;
        if rgb.len() != w * h * 3 {
            return Err(format!(
                "a frame of {} bytes for a {w}x{h} video",
                rgb.len()
            ));
        }
        match &mut self.sink {
            Sink::Gif(enc, delay) => {
                let mut frame = gif::Frame::from_rgb_speed(w as u16, h as u16, rgb, 10);
                frame.delay = *delay;
                enc.write_frame(&frame)
                    .map_err(|e| format!("{}: {e}", self.tmp.display()))?;
            }
            Sink::Mp4(_, Some(stdin)) => stdin
                .write_all(rgb)
                .map_err(|e| format!("ffmpeg stopped taking frames: {e}"))?,
            Sink::Mp4(_, None) | Sink::Done => return Err("the video is closed".into()),
        }
        self.frames += 1;
        Ok(())
    }

    /// Frames written so far.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Closes the file and moves it into place; returns its path.
    pub fn finish(mut self) -> Result<PathBuf, String> {
        if self.frames == 0 {
            return Err("no frames to write".into());
        }
        match std::mem::replace(&mut self.sink, Sink::Done) {
            Sink::Gif(enc, _) => {
                let mut w = enc
                    .into_inner()
                    .map_err(|e| format!("{}: {e}", self.tmp.display()))?;
                w.flush()
                    .map_err(|e| format!("{}: {e}", self.tmp.display()))?;
            }
            Sink::Mp4(child, stdin) => {
                drop(stdin);
                let out = child
                    .wait_with_output()
                    .map_err(|e| format!("waiting for ffmpeg: {e}"))?;
                if !out.status.success() {
                    return Err(format!(
                        "ffmpeg failed ({}): {}",
                        out.status,
                        String::from_utf8_lossy(&out.stderr).trim()
                    ));
                }
            }
            Sink::Done => {}
        }
        self.rename()
    }

    fn rename(&self) -> Result<PathBuf, String> {
        crate::fsafe::check_target(&self.path)
            .and_then(|()| std::fs::rename(&self.tmp, &self.path))
            .map_err(|e| {
                // Nothing half-made is left behind (Drop keeps a finished tmp otherwise).
                let _ = std::fs::remove_file(&self.tmp);
                format!("cannot move {} into place: {e}", self.tmp.display())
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
fn spawn_ffmpeg(tmp: &Path, width: usize, height: usize, fps: f64) -> Result<Sink, String> {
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
        std::io::ErrorKind::NotFound => "ffmpeg is not installed (needed for .mp4): \
            apt-get install ffmpeg (scripts/setup.sh does), or write a .gif"
            .to_string(),
        _ => format!("cannot start ffmpeg: {e}"),
    })?;
    let stdin = child.stdin.take();
    Ok(Sink::Mp4(child, stdin))
}
