//! Learning curves like the paper's Figs. 3-7: per algorithm, the return of every training
//! episode in a light colour and its moving average in a dark one, mean over seeds; one PNG
//! against episodes and one against env steps per environment.
//!
//! Text is drawn with ab_glyph from a TTF embedded in the binary (DejaVu Sans, see
//! `assets/DejaVuSans-LICENSE.txt`), so no system font or fontconfig is needed.

use super::table::{sorted_names, ENV_ORDER};
use super::ReportError;
use crate::results::{JobEntry, JobStatus, TrainRow};
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";
const SIZE: (u32, u32) = (1000, 620);

/// Dark colours of the paper's algorithms; others take the rest in turn.
const KNOWN: [(&str, RGBColor); 4] = [
    ("abq", RGBColor(214, 39, 40)),
    ("bdq", RGBColor(31, 119, 180)),
    ("ddpg", RGBColor(44, 160, 44)),
    ("td3", RGBColor(255, 127, 14)),
];
const OTHERS: [RGBColor; 4] = [
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(100, 100, 100),
];

fn register_font() -> Result<(), ReportError> {
    static DONE: OnceLock<bool> = OnceLock::new();
    let ok = *DONE
        .get_or_init(|| plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        Err(ReportError::Plot {
            path: "assets/DejaVuSans.ttf".into(),
            message: "the embedded font does not parse".into(),
        })
    }
}

/// Lighter version of a colour: `amount` of the way to white.
fn lighten(c: RGBColor, amount: f64) -> RGBColor {
    let f = |v: u8| (v as f64 + (255.0 - v as f64) * amount).round() as u8;
    RGBColor(f(c.0), f(c.1), f(c.2))
}

/// A name that is safe as a file name: ASCII letters, digits, `-`, `_`, `.` (not leading).
fn safe_name(s: &str) -> String {
    let mut out: String = s
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' || c == '.' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if out.is_empty() || out.starts_with('.') {
        out.insert(0, '_');
    }
    out
}

/// The two PNG names of an env: against episodes, and against env steps.
pub fn plot_file_names(env: &str) -> (String, String) {
    let base = safe_name(env);
    (format!("{base}.png"), format!("{base}_steps.png"))
}

/// Trailing moving average; the first points average what there is so far.
pub(crate) fn moving_average(x: &[f64], window: usize) -> Vec<f64> {
    let w = window.max(1);
    let mut sum = 0.0;
    x.iter()
        .enumerate()
        .map(|(i, v)| {
            sum += v;
            if i >= w {
                sum -= x[i - w];
            }
            sum / (i + 1).min(w) as f64
        })
        .collect()
}

/// Linear interpolation of (xs, ys) at `x`; xs increasing, clamped at the ends.
fn interp(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let i = xs.partition_point(|v| *v < x);
    if i == 0 {
        return ys[0];
    }
    if i >= xs.len() {
        return ys[ys.len() - 1];
    }
    let (x0, x1) = (xs[i - 1], xs[i]);
    if x1 <= x0 {
        return ys[i];
    }
    ys[i - 1] + (ys[i] - ys[i - 1]) * (x - x0) / (x1 - x0)
}

/// One algorithm's two curves (x, per-episode return, moving average), mean over seeds.
struct Curve {
    algo: String,
    seeds: usize,
    x: Vec<f64>,
    raw: Vec<f64>,
    smooth: Vec<f64>,
}

/// Mean over seeds per episode index, over the episodes every seed has.
fn episode_curve(algo: &str, runs: &[Vec<TrainRow>], window: usize) -> Curve {
    let n = runs.iter().map(Vec::len).min().unwrap_or(0);
    let raw: Vec<f64> = (0..n)
        .map(|i| runs.iter().map(|r| r[i].ret).sum::<f64>() / runs.len() as f64)
        .collect();
    Curve {
        algo: algo.to_string(),
        seeds: runs.len(),
        x: (0..n).map(|i| i as f64).collect(),
        smooth: moving_average(&raw, window),
        raw,
    }
}

/// One seed against env steps.
struct SeedCurve {
    x: Vec<f64>,
    raw: Vec<f64>,
    smooth: Vec<f64>,
}

/// Against env steps: each seed's curves (moving average over its own episodes)
/// interpolated onto a common grid of steps, then averaged; one seed is drawn as is.
fn steps_curve(algo: &str, runs: &[Vec<TrainRow>], window: usize) -> Curve {
    let mut per_seed: Vec<SeedCurve> = runs
        .iter()
        .map(|r| {
            let raw: Vec<f64> = r.iter().map(|t| t.ret).collect();
            SeedCurve {
                x: r.iter().map(|t| t.env_steps as f64).collect(),
                smooth: moving_average(&raw, window),
                raw,
            }
        })
        .collect();
    let seeds = per_seed.len();
    if seeds == 1 {
        if let Some(s) = per_seed.pop() {
            return Curve {
                algo: algo.to_string(),
                seeds,
                x: s.x,
                raw: s.raw,
                smooth: s.smooth,
            };
        }
    }
    let n = runs.iter().map(Vec::len).min().unwrap_or(0).max(2);
    let lo = per_seed.iter().map(|s| s.x[0]).fold(f64::MIN, f64::max);
    let hi = per_seed
        .iter()
        .map(|s| s.x[s.x.len() - 1])
        .fold(f64::MAX, f64::min);
    let x: Vec<f64> = (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect();
    let mean_at = |at: f64, smooth: bool| {
        per_seed
            .iter()
            .map(|s| interp(&s.x, if smooth { &s.smooth } else { &s.raw }, at))
            .sum::<f64>()
            / seeds as f64
    };
    Curve {
        algo: algo.to_string(),
        seeds,
        raw: x.iter().map(|&at| mean_at(at, false)).collect(),
        smooth: x.iter().map(|&at| mean_at(at, true)).collect(),
        x,
    }
}

fn colour(algo: &str, others_index: &mut usize) -> RGBColor {
    KNOWN
        .iter()
        .find(|(a, _)| a.eq_ignore_ascii_case(algo))
        .map(|(_, c)| *c)
        .unwrap_or_else(|| {
            let c = OTHERS[*others_index % OTHERS.len()];
            *others_index += 1;
            c
        })
}

/// Tick label: no decimals once the axis spans more than 10 units, `k`/`M` past 10 000.
fn tick_label(v: f64, span: f64) -> String {
    let a = v.abs();
    if a >= 1e6 && span >= 1e5 {
        format!("{}M", trim(v / 1e6, 2))
    } else if a >= 1e4 && span >= 1e3 {
        format!("{}k", trim(v / 1e3, 1))
    } else if span > 10.0 {
        format!("{v:.0}")
    } else {
        trim(v, 3)
    }
}

/// `x` with at most `decimals` decimals, trailing zeros dropped.
fn trim(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::MAX, f64::MIN), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if lo > hi {
        return (0.0, 1.0);
    }
    let pad = if hi > lo { (hi - lo) * 0.05 } else { 1.0 };
    (lo - pad, hi + pad)
}

fn draw(
    path: &Path,
    title: &str,
    x_desc: &str,
    curves: &[Curve],
    window: usize,
) -> Result<(), Box<dyn std::error::Error>> {
    let (x0, x1) = range(curves.iter().flat_map(|c| c.x.iter().copied()));
    let (y0, y1) = range(
        curves
            .iter()
            .flat_map(|c| c.raw.iter().chain(c.smooth.iter()).copied()),
    );
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FAMILY, 30))
        .margin(20)
        .x_label_area_size(55)
        .y_label_area_size(85)
        .build_cartesian_2d(x0.max(0.0).min(x1)..x1, y0..y1)?;
    let x_fmt = |v: &f64| tick_label(*v, x1 - x0);
    let y_fmt = |v: &f64| tick_label(*v, y1 - y0);
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc("Return (mean over seeds)")
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .label_style((FAMILY, 16))
        .axis_desc_style((FAMILY, 18))
        .bold_line_style(RGBColor(225, 225, 225))
        .light_line_style(WHITE)
        .draw()?;
    root.draw(&Text::new(
        format!("light: every episode; dark: {window}-episode moving average"),
        (20, SIZE.1 as i32 - 24),
        (FAMILY, 15).into_font().color(&RGBColor(90, 90, 90)),
    ))?;
    let mut others = 0;
    let colours: Vec<RGBColor> = curves
        .iter()
        .map(|c| colour(&c.algo, &mut others))
        .collect();
    // All light curves first, so no episode noise covers a moving average.
    for (c, col) in curves.iter().zip(&colours) {
        let light = lighten(*col, 0.65);
        chart.draw_series(LineSeries::new(
            c.x.iter().copied().zip(c.raw.iter().copied()),
            light.stroke_width(1),
        ))?;
    }
    for (c, col) in curves.iter().zip(&colours) {
        let dark = *col;
        let seeds = if c.seeds == 1 { "seed" } else { "seeds" };
        chart
            .draw_series(LineSeries::new(
                c.x.iter().copied().zip(c.smooth.iter().copied()),
                dark.stroke_width(2),
            ))?
            .label(format!(
                "{} ({} {seeds})",
                super::algo_label(&c.algo),
                c.seeds
            ))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], dark.stroke_width(3))
            });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .label_font((FAMILY, 16))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(160, 160, 160))
        .draw()?;
    root.present()?;
    Ok(())
}

/// Writes `<env>.png` (return against episode) and `<env>_steps.png` (against env steps)
/// into `out_dir` for every env with a finished job; returns the files written.
/// Reads each finished job's `train.csv`; an unreadable one is an error naming it.
pub fn write_plots(
    root: &Path,
    jobs: &[JobEntry],
    out_dir: &Path,
    window: usize,
) -> Result<Vec<PathBuf>, ReportError> {
    register_font()?;
    let done: Vec<&JobEntry> = jobs
        .iter()
        .filter(|j| matches!(j.status, JobStatus::Done(_)))
        .collect();
    if done.is_empty() {
        return Err(ReportError::NothingToPlot {
            path: root.display().to_string(),
        });
    }
    std::fs::create_dir_all(out_dir).map_err(|source| ReportError::Io {
        path: out_dir.display().to_string(),
        source,
    })?;
    let envs = sorted_names(done.iter().map(|j| j.env.as_str()), &ENV_ORDER);
    let algos = sorted_names(
        done.iter().map(|j| j.algo.as_str()),
        &super::paper::PAPER_ALGOS,
    );
    let mut written = Vec::new();
    for env in &envs {
        let mut by_episode = Vec::new();
        let mut by_steps = Vec::new();
        for algo in &algos {
            let mut runs = Vec::new();
            for j in done.iter().filter(|j| &j.env == env && &j.algo == algo) {
                let rows = j.train_rows()?;
                if !rows.is_empty() {
                    runs.push(rows);
                }
            }
            if runs.is_empty() {
                continue;
            }
            by_episode.push(episode_curve(algo, &runs, window));
            by_steps.push(steps_curve(algo, &runs, window));
        }
        if by_episode.is_empty() {
            continue;
        }
        let (ep_name, steps_name) = plot_file_names(env);
        for (name, x_desc, curves) in [
            (ep_name, "Episode", &by_episode),
            (steps_name, "Environment steps", &by_steps),
        ] {
            let path = out_dir.join(name);
            draw(&path, env, x_desc, curves, window).map_err(|e| ReportError::Plot {
                path: path.display().to_string(),
                message: e.to_string(),
            })?;
            written.push(path);
        }
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moving_average_is_trailing() {
        assert_eq!(
            moving_average(&[1.0, 3.0, 5.0, 7.0], 2),
            vec![1.0, 2.0, 4.0, 6.0]
        );
        assert_eq!(moving_average(&[2.0, 4.0], 0), vec![2.0, 4.0]);
    }

    #[test]
    fn interpolation_and_names() {
        let xs = [0.0, 10.0, 20.0];
        let ys = [0.0, 1.0, 3.0];
        assert_eq!(interp(&xs, &ys, 5.0), 0.5);
        assert_eq!(interp(&xs, &ys, 15.0), 2.0);
        assert_eq!(interp(&xs, &ys, 30.0), 3.0);
        assert_eq!(
            plot_file_names("HalfCheetah-v4"),
            (
                "HalfCheetah-v4.png".into(),
                "HalfCheetah-v4_steps.png".into()
            )
        );
        assert_eq!(plot_file_names("../a b/c").0, "_.._a_b_c.png");
    }
}
