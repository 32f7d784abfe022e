//! Plots. Per environment, like the paper's Figs. 3-7: each algorithm's return of every
//! training episode in a light colour and its moving average in a dark one (means over
//! seeds), with a shaded 95% bootstrap interval of that mean across seeds when there
//! are several; one PNG against episodes and one against env steps. Across envs, like
//! rliable's figures: the IQM of normalised training returns against env steps, the
//! aggregate estimates with their intervals, the probabilities of improvement and the
//! performance profiles.
//!
//! Text is drawn with ab_glyph from a TTF embedded in the binary (DejaVu Sans, see
//! `assets/DejaVuSans-LICENSE.txt`), so no system font or fontconfig is needed.

use super::stats::{self, Bootstrap, Estimate, Interval};
use super::table::{linspace, Column, Table};
use super::{algo_label, ReportError};
use crate::results::{JobEntry, JobStatus, TrainRow};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";
const SIZE: (u32, u32) = (1000, 620);
/// Points at which a band is computed (a curve may have thousands of episodes; a band
/// drawn at 400 points looks the same and costs a fraction).
const BAND_POINTS: usize = 400;
/// Points of the sample-efficiency curve.
const CURVE_POINTS: usize = 100;
const GREY: RGBColor = RGBColor(90, 90, 90);
/// Pixels below a chart's x-axis title for its one-line footnote.
const FOOTNOTE_SPACE: u32 = 34;

/// Colours of columns that are not the first of their kind (each kind's own is
/// `AgentKind::colour`), in turn.
const OTHERS: [RGBColor; 4] = [
    RGBColor(188, 189, 34),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(100, 100, 100),
];

/// File names of the cross-env plots: sample-efficiency curve, aggregate estimates,
/// probabilities of improvement, performance profiles.
pub fn aggregate_plot_names() -> [&'static str; 4] {
    [
        "aggregate_iqm_steps.png",
        "aggregate_estimates.png",
        "probability_of_improvement.png",
        "performance_profile.png",
    ]
}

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

/// The dark colour of each column: the first column of each of the paper's kinds gets
/// that kind's colour, every other column the next of the rest.
fn colours(cols: &[Column]) -> Vec<RGBColor> {
    let mut used = Vec::new();
    let mut others = 0;
    cols.iter()
        .map(|c| match c.kind {
            Some(k) if !used.contains(&k) => {
                used.push(k);
                let [r, g, b] = k.colour();
                RGBColor(r, g, b)
            }
            _ => {
                let col = OTHERS[others % OTHERS.len()];
                others += 1;
                col
            }
        })
        .collect()
}

/// A shaded interval: x and its [low, high] at each x.
struct Band {
    x: Vec<f64>,
    ci: Vec<Interval>,
}

/// One algorithm's curves (x, per-episode return, moving average), means over seeds,
/// and the 95% interval of the moving average's mean across seeds.
struct Curve {
    label: String,
    colour: RGBColor,
    x: Vec<f64>,
    raw: Vec<f64>,
    smooth: Vec<f64>,
    band: Option<Band>,
}

/// Up to `n` evenly spaced indices of 0..len.
fn band_indices(len: usize, n: usize) -> Vec<usize> {
    if len <= n {
        return (0..len).collect();
    }
    (0..n).map(|i| i * (len - 1) / (n - 1)).collect()
}

/// The 95% bootstrap interval (over seeds) of the mean over seeds of `per_seed[s][i]`,
/// at each of `at`; one resample draws the seeds once for the whole curve.
fn seed_band(per_seed: &[Vec<f64>], at: &[usize], bootstrap: &Bootstrap) -> Vec<Interval> {
    let runs: Vec<&[f64]> = per_seed.iter().map(Vec::as_slice).collect();
    bootstrap.stratified(&[runs], |sample| {
        let seeds = &sample[0];
        at.iter()
            .map(|&i| seeds.iter().map(|s| s[i]).sum::<f64>() / seeds.len() as f64)
            .collect()
    })
}

fn mean_at(per_seed: &[Vec<f64>], i: usize) -> f64 {
    per_seed.iter().map(|s| s[i]).sum::<f64>() / per_seed.len() as f64
}

/// Against episodes: per episode index the mean over seeds, over the episodes every
/// seed has.
fn episode_curve(
    label: String,
    colour: RGBColor,
    runs: &[Vec<TrainRow>],
    window: usize,
    bootstrap: &Bootstrap,
) -> Curve {
    let n = runs.iter().map(Vec::len).min().unwrap_or(0);
    let raw_seeds: Vec<Vec<f64>> = runs
        .iter()
        .map(|r| r[..n].iter().map(|t| t.ret).collect())
        .collect();
    let smooth_seeds: Vec<Vec<f64>> = raw_seeds
        .iter()
        .map(|r| moving_average(r, window))
        .collect();
    let band = (runs.len() >= 2).then(|| {
        let at = band_indices(n, BAND_POINTS);
        Band {
            x: at.iter().map(|&i| i as f64).collect(),
            ci: seed_band(&smooth_seeds, &at, bootstrap),
        }
    });
    Curve {
        label,
        colour,
        x: (0..n).map(|i| i as f64).collect(),
        raw: (0..n).map(|i| mean_at(&raw_seeds, i)).collect(),
        smooth: (0..n).map(|i| mean_at(&smooth_seeds, i)).collect(),
        band,
    }
}

/// Against env steps: each seed's curves (moving average over its own episodes)
/// interpolated onto a common grid of steps (the range every seed covers), then
/// averaged; one seed is drawn as is.
fn steps_curve(
    label: String,
    colour: RGBColor,
    runs: &[Vec<TrainRow>],
    window: usize,
    bootstrap: &Bootstrap,
) -> Curve {
    let xs: Vec<Vec<f64>> = runs
        .iter()
        .map(|r| r.iter().map(|t| t.env_steps as f64).collect())
        .collect();
    let raws: Vec<Vec<f64>> = runs
        .iter()
        .map(|r| r.iter().map(|t| t.ret).collect())
        .collect();
    let smooths: Vec<Vec<f64>> = raws.iter().map(|r| moving_average(r, window)).collect();
    if runs.len() == 1 {
        return Curve {
            label,
            colour,
            x: xs[0].clone(),
            raw: raws[0].clone(),
            smooth: smooths[0].clone(),
            band: None,
        };
    }
    let n = runs.iter().map(Vec::len).min().unwrap_or(0).max(2);
    let lo = xs.iter().map(|x| x[0]).fold(f64::MIN, f64::max);
    let hi = xs.iter().map(|x| x[x.len() - 1]).fold(f64::MAX, f64::min);
    let x = linspace(lo, hi, n);
    let on_grid = |ys: &[Vec<f64>]| -> Vec<Vec<f64>> {
        xs.iter()
            .zip(ys)
            .map(|(sx, sy)| x.iter().map(|&at| interp(sx, sy, at)).collect())
            .collect()
    };
    let raw_seeds = on_grid(&raws);
    let smooth_seeds = on_grid(&smooths);
    let at = band_indices(n, BAND_POINTS);
    Curve {
        label,
        colour,
        band: Some(Band {
            x: at.iter().map(|&i| x[i]).collect(),
            ci: seed_band(&smooth_seeds, &at, bootstrap),
        }),
        raw: (0..n).map(|i| mean_at(&raw_seeds, i)).collect(),
        smooth: (0..n).map(|i| mean_at(&smooth_seeds, i)).collect(),
        x,
    }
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
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    // A value that rounds to zero from below is printed as 0, not -0.
    if s == "-0" {
        "0".to_string()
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

type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// The polygon of a band: the upper edge left to right, the lower edge back.
fn band_polygon(b: &Band) -> Vec<(f64, f64)> {
    b.x.iter()
        .zip(&b.ci)
        .map(|(x, ci)| (*x, ci[1]))
        .chain(b.x.iter().zip(&b.ci).rev().map(|(x, ci)| (*x, ci[0])))
        .collect()
}

fn footnote(root: &DrawingArea<BitMapBackend, Shift>, text: &str) -> DrawResult {
    root.draw(&Text::new(
        text.to_string(),
        (20, root.dim_in_pixel().1 as i32 - 24),
        (FAMILY, 15).into_font().color(&GREY),
    ))?;
    Ok(())
}

/// One env's curves: light per-episode returns, then the bands, then the moving averages.
fn draw_env(path: &Path, title: &str, x_desc: &str, curves: &[Curve], window: usize) -> DrawResult {
    let (x0, x1) = range(curves.iter().flat_map(|c| c.x.iter().copied()));
    let (y0, y1) = range(curves.iter().flat_map(|c| {
        c.raw.iter().chain(c.smooth.iter()).copied().chain(
            c.band
                .iter()
                .flat_map(|b| b.ci.iter().flat_map(|ci| ci.iter().copied())),
        )
    }));
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FAMILY, 30))
        .margin(20)
        .margin_bottom(FOOTNOTE_SPACE)
        .x_label_area_size(55)
        .y_label_area_size(85)
        .build_cartesian_2d(x0.max(0.0).min(x1)..x1, y0..y1)?;
    let x_fmt = |v: &f64| tick_label(*v, x1 - x0);
    let y_fmt = |v: &f64| tick_label(*v, y1 - y0);
    let several = curves.iter().any(|c| c.band.is_some());
    let y_desc = if several {
        "Training return (mean over seeds)"
    } else {
        "Training return"
    };
    mesh(&mut chart, x_desc, y_desc, &x_fmt, &y_fmt)?;
    let band_note = if several {
        "; band: 95% bootstrap interval of the mean over seeds"
    } else {
        ""
    };
    footnote(
        &root,
        &format!("light: every episode; dark: {window}-episode moving average{band_note}"),
    )?;
    // Light curves first, so no episode noise covers a band or a moving average.
    for c in curves {
        chart.draw_series(LineSeries::new(
            c.x.iter().copied().zip(c.raw.iter().copied()),
            lighten(c.colour, 0.65).stroke_width(1),
        ))?;
    }
    for c in curves {
        if let Some(b) = &c.band {
            chart.draw_series(std::iter::once(Polygon::new(
                band_polygon(b),
                c.colour.mix(0.22).filled(),
            )))?;
        }
    }
    for (i, c) in curves.iter().enumerate() {
        let dark = c.colour;
        // A curve drawn exactly over an earlier one (ABQ and BDQ on a one-dimensional
        // action space are the same agent) says so, or the earlier one seems missing.
        let label = match curves[..i]
            .iter()
            .find(|o| o.x == c.x && o.smooth == c.smooth)
        {
            Some(o) => format!("{}, hides {}", c.label, o.label),
            None => c.label.clone(),
        };
        chart
            .draw_series(LineSeries::new(
                c.x.iter().copied().zip(c.smooth.iter().copied()),
                dark.stroke_width(2),
            ))?
            .label(label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], dark.stroke_width(3))
            });
    }
    // Upper left: returns rise from the left, so that corner is the emptiest.
    legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
    root.present()?;
    Ok(())
}

/// The grid, tick labels and axis titles of every line plot.
fn mesh<'a>(
    chart: &mut ChartContext<
        'a,
        BitMapBackend<'a>,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    x_desc: &str,
    y_desc: &str,
    x_fmt: &dyn Fn(&f64) -> String,
    y_fmt: &dyn Fn(&f64) -> String,
) -> DrawResult {
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(x_fmt)
        .y_label_formatter(y_fmt)
        .label_style((FAMILY, 16))
        .axis_desc_style((FAMILY, 18))
        .bold_line_style(RGBColor(225, 225, 225))
        .light_line_style(WHITE)
        .draw()?;
    Ok(())
}

/// The legend every plot draws: a light box at `position`.
fn legend<'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, BitMapBackend<'a>, CT>,
    position: SeriesLabelPosition,
) -> DrawResult {
    chart
        .configure_series_labels()
        .position(position)
        .label_font((FAMILY, 16))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(160, 160, 160))
        .draw()?;
    Ok(())
}

/// A line with a band, for the aggregate plots.
struct Series {
    label: String,
    colour: RGBColor,
    x: Vec<f64>,
    y: Vec<f64>,
    ci: Option<Vec<Interval>>,
}

/// What a line chart of the aggregate plots shows besides its series.
struct LinesPlot<'a> {
    title: &'a str,
    x_desc: &'a str,
    y_desc: &'a str,
    /// Fixed y limits, else the data's range.
    y_range: Option<(f64, f64)>,
    /// Dashed vertical lines at these x.
    marks: &'a [f64],
    note: String,
    legend: SeriesLabelPosition,
    /// Draw as steps (each value held until the next x): a profile is a step function.
    steps: bool,
}

/// `points` as a step function: each y held until the next x.
fn step_after(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(points.len() * 2);
    for (i, &(x, y)) in points.iter().enumerate() {
        if i > 0 {
            out.push((x, points[i - 1].1));
        }
        out.push((x, y));
    }
    out
}

/// Lines with bands (the sample-efficiency curve, the profiles).
fn draw_lines(path: &Path, plot: LinesPlot, series: &[Series]) -> DrawResult {
    let first = |s: &Series| s.x.first().copied();
    let last = |s: &Series| s.x.last().copied();
    let x0 = series.iter().filter_map(first).fold(f64::MAX, f64::min);
    let x1 = series.iter().filter_map(last).fold(f64::MIN, f64::max);
    let (x0, x1) = if x1 > x0 { (x0, x1) } else { (0.0, 1.0) };
    let (y0, y1) = plot.y_range.unwrap_or_else(|| {
        range(series.iter().flat_map(|s| {
            s.y.iter().copied().chain(
                s.ci.iter()
                    .flat_map(|ci| ci.iter().flat_map(|c| c.iter().copied())),
            )
        }))
    });
    let shape = |pts: Vec<(f64, f64)>| if plot.steps { step_after(&pts) } else { pts };
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(plot.title, (FAMILY, 28))
        .margin(20)
        .margin_bottom(FOOTNOTE_SPACE)
        .x_label_area_size(55)
        .y_label_area_size(85)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let x_fmt = |v: &f64| tick_label(*v, x1 - x0);
    let y_fmt = |v: &f64| tick_label(*v, y1 - y0);
    mesh(&mut chart, plot.x_desc, plot.y_desc, &x_fmt, &y_fmt)?;
    footnote(&root, &plot.note)?;
    for &m in plot.marks.iter().filter(|m| (x0..=x1).contains(*m)) {
        chart.draw_series(DashedLineSeries::new(
            [(m, y0), (m, y1)],
            6,
            4,
            RGBColor(150, 150, 150).stroke_width(1),
        ))?;
    }
    for s in series {
        if let Some(ci) = &s.ci {
            let upper = shape(s.x.iter().zip(ci).map(|(x, c)| (*x, c[1])).collect());
            let mut lower = shape(s.x.iter().zip(ci).map(|(x, c)| (*x, c[0])).collect());
            lower.reverse();
            chart.draw_series(std::iter::once(Polygon::new(
                upper.into_iter().chain(lower).collect::<Vec<_>>(),
                s.colour.mix(0.22).filled(),
            )))?;
        }
    }
    for (i, s) in series.iter().enumerate() {
        let c = s.colour;
        let label = match series[..i].iter().find(|o| o.x == s.x && o.y == s.y) {
            Some(o) => format!("{}, hides {}", s.label, o.label),
            None => s.label.clone(),
        };
        chart
            .draw_series(LineSeries::new(
                shape(s.x.iter().copied().zip(s.y.iter().copied()).collect()),
                c.stroke_width(3),
            ))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3)));
    }
    legend(&mut chart, plot.legend)?;
    root.present()?;
    Ok(())
}

/// One row of an interval chart: a label, its colour, the estimate.
struct IntervalRow {
    label: String,
    colour: RGBColor,
    estimate: Estimate,
}

/// One panel of horizontal intervals (rliable's `plot_interval_estimates`): a bar over
/// the 95% interval, a dark tick at the point estimate, an optional dashed reference.
fn interval_panel(
    area: &DrawingArea<BitMapBackend, Shift>,
    title: &str,
    rows: &[IntervalRow],
    x_range: (f64, f64),
    reference: Option<f64>,
    label_area: u32,
    show_labels: bool,
) -> DrawResult {
    let (x0, x1) = x_range;
    let n = rows.len();
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FAMILY, 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(label_area)
        .build_cartesian_2d(x0..x1, 0.0..n as f64)?;
    let labels: Vec<String> = rows.iter().map(|r| r.label.clone()).collect();
    let y_fmt = move |v: &f64| {
        // Row i is drawn centred on n - i - 0.5: the first row on top.
        let i = (n as f64 - v - 0.5).round();
        if show_labels && (v.fract() - 0.5).abs() < 1e-6 && i >= 0.0 && (i as usize) < labels.len()
        {
            labels[i as usize].clone()
        } else {
            String::new()
        }
    };
    let x_fmt = |v: &f64| trim(*v, 2);
    chart
        .configure_mesh()
        .disable_y_mesh()
        .y_labels(2 * n + 1)
        .y_label_formatter(&y_fmt)
        .x_label_formatter(&x_fmt)
        .x_labels(6)
        .label_style((FAMILY, 16))
        .bold_line_style(RGBColor(225, 225, 225))
        .light_line_style(WHITE)
        .draw()?;
    if let Some(r) = reference.filter(|r| (x0..=x1).contains(r)) {
        chart.draw_series(DashedLineSeries::new(
            [(r, 0.0), (r, n as f64)],
            6,
            4,
            RGBColor(120, 120, 120).stroke_width(2),
        ))?;
    }
    for (i, r) in rows.iter().enumerate() {
        let yc = n as f64 - i as f64 - 0.5;
        let clamp = |v: f64| v.clamp(x0, x1);
        let [lo, hi] = r.estimate.ci95.unwrap_or([r.estimate.value; 2]);
        chart.draw_series(std::iter::once(Rectangle::new(
            [(clamp(lo), yc - 0.3), (clamp(hi), yc + 0.3)],
            lighten(r.colour, 0.45).filled(),
        )))?;
        let v = clamp(r.estimate.value);
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(v, yc - 0.38), (v, yc + 0.38)],
            BLACK.stroke_width(3),
        )))?;
    }
    Ok(())
}

fn estimates_range(rows: &[&IntervalRow], at_least: (f64, f64)) -> (f64, f64) {
    let (lo, hi) = rows
        .iter()
        .flat_map(|r| {
            let e = r.estimate;
            let ci = e.ci95.unwrap_or([e.value; 2]);
            [e.value, ci[0], ci[1]]
        })
        .filter(|v| v.is_finite())
        .fold(at_least, |(lo, hi), v| (lo.min(v), hi.max(v)));
    let pad = (hi - lo).max(1e-9) * 0.05;
    (lo - pad, hi + pad)
}

/// One aggregate statistic of a column.
type Metric = fn(&super::AlgoAggregate) -> Estimate;

fn draw_estimates(path: &Path, table: &Table, colours: &[RGBColor]) -> DrawResult {
    let agg = &table.aggregate;
    let root =
        BitMapBackend::new(path, (1300, 200 + 60 * agg.algos.len() as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(50);
    let most = agg
        .algos
        .iter()
        .flat_map(|a| a.scores.iter().map(Vec::len))
        .max()
        .unwrap_or(0);
    top.draw(&Text::new(
        format!(
            "Normalised score over {} ({most} {} per algorithm and env at most)",
            agg.envs.join(", "),
            if most == 1 { "seed" } else { "seeds" }
        ),
        (20, 14),
        (FAMILY, 22).into_font(),
    ))?;
    let (body, foot) = body.split_vertically(body.dim_in_pixel().1 - 40);
    footnote(
        &foot,
        "bar: 95% stratified bootstrap interval; black tick: the estimate; 0 = random policy, 1 = reference",
    )?;
    let panels = body.split_evenly((1, 4));
    let metrics: [(&str, Metric); 4] = [
        ("IQM", |a| a.iqm),
        ("Mean", |a| a.mean),
        ("Median", |a| a.median),
        ("Optimality gap", |a| a.optimality_gap),
    ];
    for (k, (panel, (name, get))) in panels.iter().zip(metrics).enumerate() {
        let rows: Vec<IntervalRow> = styled(agg, colours)
            .map(|(a, label, colour)| IntervalRow {
                label,
                colour,
                estimate: get(a),
            })
            .collect();
        let refs: Vec<&IntervalRow> = rows.iter().collect();
        let range = estimates_range(&refs, (0.0, if k == 3 { 1.0 } else { 0.0 }));
        interval_panel(
            panel,
            name,
            &rows,
            range,
            None,
            if k == 0 { 110 } else { 20 },
            k == 0,
        )?;
    }
    root.present()?;
    Ok(())
}

fn draw_improvement(path: &Path, table: &Table, colours: &[RGBColor]) -> DrawResult {
    let n = table.improvement.len() as u32;
    let root = BitMapBackend::new(path, (1000, 170 + 52 * n)).into_drawing_area();
    root.fill(&WHITE)?;
    let (body, foot) = root.split_vertically(root.dim_in_pixel().1 - 40);
    footnote(
        &foot,
        "bar: 95% bootstrap interval (seeds of X and Y resampled independently within each env); dashed: 1/2",
    )?;
    let colour_of = |name: &str| {
        table
            .algos
            .iter()
            .position(|c| c.name == name)
            .map_or(GREY, |i| colours[i])
    };
    let rows: Vec<IntervalRow> = table
        .improvement
        .iter()
        .map(|i| IntervalRow {
            label: format!("P({} > {})", algo_label(&i.x), algo_label(&i.y)),
            colour: colour_of(&i.x),
            estimate: i.probability,
        })
        .collect();
    let label_width = rows
        .iter()
        .map(|r| r.label.chars().count() as u32 * 9 + 20)
        .max()
        .unwrap_or(100);
    interval_panel(
        &body,
        "Probability of improvement, averaged over envs",
        &rows,
        (0.0, 1.0),
        Some(0.5),
        label_width,
        true,
    )?;
    root.present()?;
    Ok(())
}

/// One run's training curve: env steps and normalised moving-average return.
type RunCurve = (Vec<f64>, Vec<f64>);

/// The sample-efficiency curves: at each env step of the range every run of every
/// aggregated env reaches, the IQM over runs and envs of the normalised moving-average
/// training return, with its stratified-bootstrap interval (one resample keeps the same
/// runs along the whole curve).
fn sample_efficiency(
    table: &Table,
    runs: &dyn Fn(&str, &str) -> Vec<Vec<TrainRow>>,
    colours: &[RGBColor],
    window: usize,
    bootstrap: &Bootstrap,
) -> Option<(Vec<Series>, f64)> {
    let agg = &table.aggregate;
    // Per column, per env: each run's (steps, normalised moving average).
    let mut curves: Vec<Vec<Vec<RunCurve>>> = Vec::new();
    for col in &table.algos {
        let mut per_env = Vec::new();
        for env in &agg.envs {
            let norm = table.row(env)?.normalization.as_ref()?;
            let r: Vec<RunCurve> = runs(env, &col.name)
                .iter()
                .filter(|r| !r.is_empty())
                .map(|r| {
                    let raw: Vec<f64> = r.iter().map(|t| t.ret).collect();
                    let smooth = moving_average(&raw, window)
                        .into_iter()
                        .map(|v| norm.normalize(v).unwrap_or(f64::NAN))
                        .collect();
                    (r.iter().map(|t| t.env_steps as f64).collect(), smooth)
                })
                .collect();
            if r.is_empty() {
                return None;
            }
            per_env.push(r);
        }
        curves.push(per_env);
    }
    let all = curves.iter().flatten().flatten();
    let lo = all.clone().map(|(x, _)| x[0]).fold(f64::MIN, f64::max);
    let hi = all.map(|(x, _)| x[x.len() - 1]).fold(f64::MAX, f64::min);
    if hi <= lo {
        return None;
    }
    let grid = linspace(lo, hi, CURVE_POINTS);
    let series = table
        .algos
        .iter()
        .zip(&curves)
        .zip(colours)
        .map(|((col, per_env), colour)| {
            let tasks: Vec<Vec<Vec<f64>>> = per_env
                .iter()
                .map(|runs| {
                    runs.iter()
                        .map(|(x, y)| grid.iter().map(|&g| interp(x, y, g)).collect())
                        .collect()
                })
                .collect();
            let iqm_at = |tasks: &[Vec<&[f64]>]| -> Vec<f64> {
                (0..grid.len())
                    .map(|g| {
                        let v: Vec<f64> = tasks.iter().flatten().map(|r| r[g]).collect();
                        stats::iqm(&v)
                    })
                    .collect()
            };
            let refs: Vec<Vec<&[f64]>> = tasks
                .iter()
                .map(|t| t.iter().map(Vec::as_slice).collect())
                .collect();
            let varies = refs.iter().any(|t| t.len() >= 2);
            Series {
                label: algo_label(&col.name),
                colour: *colour,
                x: grid.clone(),
                y: iqm_at(&refs),
                ci: varies.then(|| bootstrap.stratified(&refs, iqm_at)),
            }
        })
        .collect();
    Some((series, hi))
}

/// Draws a PNG into a temp file this process made new beside `path`, then moves it over
/// `path` ([`crate::fsafe`]): the image encoder opens the name it is given and would
/// follow a symlink there, so it is given only that fresh name.
fn safe_png(path: &Path, draw: impl FnOnce(&Path) -> DrawResult) -> DrawResult {
    let tmp = crate::fsafe::AtomicFile::create_suffixed(path, ".png")?;
    draw(tmp.temp_path())?;
    tmp.commit()?;
    Ok(())
}

fn plot_err(path: &Path) -> impl FnOnce(Box<dyn std::error::Error>) -> ReportError + '_ {
    move |e| ReportError::Plot {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// Writes, into `out_dir`: `<env>.png` (return against episode) and `<env>_steps.png`
/// (against env steps) for every env with a finished job; with aggregates, the four
/// [`aggregate_plot_names`] (the sample-efficiency curve only where the runs' steps
/// overlap; the probabilities of improvement whenever there is a pair). Returns the
/// files written. Reads each finished job's `train.csv`; an unreadable one is an error
/// naming it. `root` names the results folder(s) in errors.
pub fn write_plots(
    root: &Path,
    jobs: &[JobEntry],
    table: &Table,
    out_dir: &Path,
    window: usize,
) -> Result<Vec<PathBuf>, ReportError> {
    let curves = super::TrainCurves::read(jobs)?;
    write_plots_from(root, jobs, &curves, table, out_dir, window)
}

/// [`write_plots`] from training curves already read (the report reads each train.csv
/// once, for the learning speed, the plots and its notes).
pub(crate) fn write_plots_from(
    root: &Path,
    jobs: &[JobEntry],
    curves: &super::TrainCurves,
    table: &Table,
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
    let colours = colours(&table.algos);
    let plots = Plots {
        table,
        train: TrainRuns::read(&done, curves),
        colours,
        out_dir,
        window,
    };
    let mut written = plots.write_env_plots()?;
    written.extend(plots.write_aggregate_plots()?);
    Ok(written)
}

/// The finished jobs' training curves, by (env, algorithm): one `Vec<TrainRow>` per seed.
struct TrainRuns<'a>(std::collections::HashMap<(&'a str, &'a str), Vec<Vec<TrainRow>>>);

impl<'a> TrainRuns<'a> {
    fn read(done: &[&'a JobEntry], curves: &super::TrainCurves) -> TrainRuns<'a> {
        let mut train = std::collections::HashMap::new();
        for j in done {
            let rows = curves.of(j).to_vec();
            if !rows.is_empty() {
                train
                    .entry((j.env.as_str(), j.algo.as_str()))
                    .or_insert_with(Vec::new)
                    .push(rows);
            }
        }
        TrainRuns(train)
    }

    fn of(&self, env: &str, algo: &str) -> Vec<Vec<TrainRow>> {
        self.0.get(&(env, algo)).cloned().unwrap_or_default()
    }
}

/// What the plots of one report are drawn from, and where they go.
struct Plots<'a> {
    table: &'a Table,
    train: TrainRuns<'a>,
    colours: Vec<RGBColor>,
    out_dir: &'a Path,
    window: usize,
}

impl Plots<'_> {
    fn parts(&self) -> (&Table, &TrainRuns<'_>, &[RGBColor], &Path, usize) {
        (
            self.table,
            &self.train,
            &self.colours,
            self.out_dir,
            self.window,
        )
    }

    /// Per env: the returns against episodes and against env steps, one curve per algorithm.
    fn write_env_plots(&self) -> Result<Vec<PathBuf>, ReportError> {
        let (table, train, colours, out_dir, window) = self.parts();
        let bootstrap = table.bootstrap;
        let mut written = Vec::new();
        for row in &table.rows {
            let mut by_episode = Vec::new();
            let mut by_steps = Vec::new();
            for (col, colour) in table.algos.iter().zip(colours) {
                let runs = train.of(&row.env, &col.name);
                if runs.is_empty() {
                    continue;
                }
                let seeds = if runs.len() == 1 { "seed" } else { "seeds" };
                let label = format!("{} ({} {seeds})", algo_label(&col.name), runs.len());
                by_episode.push(episode_curve(
                    label.clone(),
                    *colour,
                    &runs,
                    window,
                    &bootstrap,
                ));
                by_steps.push(steps_curve(label, *colour, &runs, window, &bootstrap));
            }
            if by_episode.is_empty() {
                continue;
            }
            let (ep_name, steps_name) = plot_file_names(&row.env);
            for (name, x_desc, curves) in [
                (ep_name, "Episode", &by_episode),
                (steps_name, "Environment steps", &by_steps),
            ] {
                let path = out_dir.join(name);
                safe_png(&path, |p| draw_env(p, &row.env, x_desc, curves, window))
                    .map_err(plot_err(&path))?;
                written.push(path);
            }
        }
        Ok(written)
    }

    /// Across envs: the sample-efficiency curve (where the runs' steps overlap), the
    /// aggregate estimates, the probabilities of improvement and the performance profile.
    fn write_aggregate_plots(&self) -> Result<Vec<PathBuf>, ReportError> {
        let (table, train, colours, out_dir, window) = self.parts();
        let bootstrap = table.bootstrap;
        let runs_of = |env: &str, algo: &str| train.of(env, algo);
        let [curve_name, estimates_name, improvement_name, profile_name] = aggregate_plot_names();
        let agg = &table.aggregate;
        let mut written = Vec::new();
        if !agg.algos.is_empty() {
            let envs = agg.envs.join(", ");
            if let Some((series, _)) =
                sample_efficiency(table, &runs_of, colours, window, &bootstrap)
            {
                let path = out_dir.join(curve_name);
                let plot = LinesPlot {
                title: "Sample efficiency: IQM of normalised training return",
                x_desc: "Environment steps (the range every run of every env covers)",
                y_desc: "IQM of normalised score",
                y_range: None,
                marks: &[],
                note: format!(
                    "over {envs}; {window}-episode moving average of training returns; 0 = random policy, 1 = reference; band: 95% stratified bootstrap"
                ),
                // Curves rise to the right: the lower right is the emptiest corner.
                legend: SeriesLabelPosition::LowerRight,
                steps: false,
            };
                safe_png(&path, |p| draw_lines(p, plot, &series)).map_err(plot_err(&path))?;
                written.push(path);
            }
            let path = out_dir.join(estimates_name);
            safe_png(&path, |p| draw_estimates(p, table, colours)).map_err(plot_err(&path))?;
            written.push(path);
        }
        if !table.improvement.is_empty() {
            let path = out_dir.join(improvement_name);
            safe_png(&path, |p| draw_improvement(p, table, colours)).map_err(plot_err(&path))?;
            written.push(path);
        }
        if !agg.algos.is_empty() {
            let path = out_dir.join(profile_name);
            safe_png(&path, |p| draw_profile(p, table, colours)).map_err(plot_err(&path))?;
            written.push(path);
        }
        for trend in table.dims.iter().filter(|t| t.slope.is_some()) {
            let colour = table
                .algos
                .iter()
                .position(|c| c.name == trend.pair[0])
                .map_or(GREY, |i| colours[i]);
            let path = out_dir.join(dims_plot_name(&trend.pair));
            safe_png(&path, |p| draw_dims(p, trend, colour)).map_err(plot_err(&path))?;
            written.push(path);
        }
        Ok(written)
    }
}

/// The file name of a compared pair's gap-by-action-dimensions plot.
pub fn dims_plot_name(pair: &[String; 2]) -> String {
    format!(
        "dims_{}_vs_{}.png",
        safe_name(&pair[0]),
        safe_name(&pair[1])
    )
}

/// A pair's normalised gap on each env against its action dimensions (log scale), each
/// with its 95% interval, and the least-squares line whose slope the report prints.
fn draw_dims(path: &Path, trend: &super::dims::DimsTrend, colour: RGBColor) -> DrawResult {
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let (body, foot) = root.split_vertically(SIZE.1 - FOOTNOTE_SPACE);
    let (a, b) = (algo_label(&trend.pair[0]), algo_label(&trend.pair[1]));
    let slope = trend.slope.map_or(String::new(), |s| {
        let ci = s
            .ci95
            .map_or(String::new(), |[lo, hi]| format!(" [{lo:.3}, {hi:.3}]"));
        format!(
            "; line: least squares, slope {:.3}{ci} per doubling",
            s.value
        )
    });
    footnote(
        &foot,
        &format!("0 = random policy, 1 = reference; bars: Welch 95% intervals{slope}"),
    )?;
    let x = |d: usize| (d as f64).log2();
    let xs: Vec<f64> = trend.points.iter().map(|p| x(p.action_dims)).collect();
    let (x0, x1) = range(xs.iter().copied());
    let (y0, y1) = range(trend.points.iter().flat_map(|p| {
        let [lo, hi] = p.difference.ci95.unwrap_or([p.difference.value; 2]);
        [lo, hi, 0.0]
    }));
    let pad = 0.08 * (x1 - x0).max(1.0);
    let mut chart = ChartBuilder::on(&body)
        .caption(
            format!("{a} − {b} by action dimensions (normalised test return)"),
            (FAMILY, 22),
        )
        .margin(14)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d((x0 - pad)..(x1 + pad), y0..y1)?;
    // Labels at the powers of two only (dims 1, 2, 4, 8, 16).
    let x_fmt = |v: &f64| {
        let r = v.round();
        if (v - r).abs() < 1e-6 && r >= 0.0 {
            format!("{}", r.exp2())
        } else {
            String::new()
        }
    };
    let y_fmt = |v: &f64| trim(*v, 2);
    chart
        .configure_mesh()
        .x_desc("Action dimensions (log scale)")
        .y_desc(format!("{a} − {b}"))
        .x_labels(((x1 + pad - (x0 - pad)) * 10.0).round() as usize + 1)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .disable_x_mesh()
        .label_style((FAMILY, 16))
        .axis_desc_style((FAMILY, 18))
        .bold_line_style(RGBColor(225, 225, 225))
        .light_line_style(WHITE)
        .draw()?;
    chart.draw_series(DashedLineSeries::new(
        [(x0 - pad, 0.0), (x1 + pad, 0.0)],
        6,
        4,
        RGBColor(120, 120, 120).stroke_width(2),
    ))?;
    if let Some(s) = trend.slope {
        let (mx, my) = (
            stats::mean(&xs),
            stats::mean(
                &trend
                    .points
                    .iter()
                    .map(|p| p.difference.value)
                    .collect::<Vec<_>>(),
            ),
        );
        chart.draw_series(LineSeries::new(
            [x0, x1].map(|v| (v, my + s.value * (v - mx))),
            colour.stroke_width(2),
        ))?;
    }
    for (p, xv) in trend.points.iter().zip(&xs) {
        if let Some([lo, hi]) = p.difference.ci95 {
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(*xv, lo), (*xv, hi)],
                lighten(colour, 0.35).stroke_width(3),
            )))?;
        }
        chart.draw_series(std::iter::once(Circle::new(
            (*xv, p.difference.value),
            5,
            colour.filled(),
        )))?;
        chart.draw_series(std::iter::once(Text::new(
            p.env.clone(),
            (*xv + 0.015 * (x1 - x0 + 2.0 * pad), p.difference.value),
            (FAMILY, 13).into_font().color(&GREY),
        )))?;
    }
    root.present()?;
    Ok(())
}

/// Each aggregated algorithm with its legend label and colour.
fn styled<'a>(
    agg: &'a super::Aggregate,
    colours: &'a [RGBColor],
) -> impl Iterator<Item = (&'a super::AlgoAggregate, String, RGBColor)> + 'a {
    agg.algos
        .iter()
        .zip(colours)
        .map(|(a, c)| (a, algo_label(&a.algo), *c))
}

/// The performance profile: fraction of runs above each normalised score, per algorithm.
fn draw_profile(path: &Path, table: &Table, colours: &[RGBColor]) -> DrawResult {
    let agg = &table.aggregate;
    let series: Vec<Series> = styled(agg, colours)
        .map(|(a, label, colour)| Series {
            label,
            colour,
            x: agg.profile_taus.clone(),
            y: a.profile.clone(),
            ci: a.profile_ci95.clone(),
        })
        .collect();
    let plot = LinesPlot {
        title: "Performance profile: fraction of runs above each score",
        x_desc: "Normalised score τ (0 = random policy, 1 = reference)",
        y_desc: "Fraction of runs with score > τ",
        y_range: Some((0.0, 1.03)),
        marks: &[0.0, 1.0],
        note: format!(
            "runs: each seed's normalised test mean, over {}; band: 95% stratified bootstrap",
            agg.envs.join(", ")
        ),
        // Profiles fall to the right, from 1 to 0.
        legend: SeriesLabelPosition::UpperRight,
        steps: true,
    };
    draw_lines(path, plot, &series)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::table::Kind;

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
        assert_eq!(tick_label(-1e-17, 0.7), "0");
        assert_eq!(tick_label(-0.25, 0.7), "-0.25");
        assert_eq!(tick_label(25_000.0, 20_000.0), "25k");
    }

    #[test]
    fn band_of_two_seeds_spans_them() {
        // Two seeds: the bootstrap mean is one seed, the other or their mean, so the 95%
        // interval is [lower seed, upper seed] at every point.
        let seeds = vec![vec![0.0, 10.0, 4.0], vec![2.0, 0.0, 4.0]];
        let ci = seed_band(&seeds, &[0, 1, 2], &Bootstrap::default());
        assert_eq!(ci, vec![[0.0, 2.0], [0.0, 10.0], [4.0, 4.0]]);
        assert_eq!(band_indices(5, 400), [0, 1, 2, 3, 4]);
        assert_eq!(band_indices(1001, 3), [0, 500, 1000]);
    }

    #[test]
    fn colours_go_by_kind() {
        let col = |name: &str, kind| Column {
            name: name.into(),
            kind,
        };
        let c = colours(&[
            col("abq", Some(Kind::Abq)),
            col("abq-lr3e-4", Some(Kind::Abq)),
            col("b", Some(Kind::Bdq)),
            col("sac", None),
        ]);
        let own = |k: Kind| {
            let [r, g, b] = k.colour();
            RGBColor(r, g, b)
        };
        assert_eq!(c, [own(Kind::Abq), OTHERS[0], own(Kind::Bdq), OTHERS[1]]);
    }
}
