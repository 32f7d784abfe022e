//! The 2D envs drawn as Gymnasium's pygame `render` draws them (same window, colours and
//! draw order), through plotters' bitmap backend (already the plots' renderer).
//!
//! BipedalWalker: sky, terrain, hull, legs and flag; Gymnasium's clouds (drawn from the
//! env RNG but never stored) and its one rotating lidar ray are left out. Pendulum: the
//! rod and its two end discs; the torque arrow image is left out.

use crate::env::View;
use plotters::prelude::*;

/// Why a frame could not be drawn.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DrawError {
    /// A MuJoCo view, which MuJoCo's renderer draws.
    #[error("a MuJoCo env is drawn by MuJoCo")]
    Mujoco,
    /// The drawing backend failed (its message).
    #[error("drawing failed: {0}")]
    Failed(String),
}

/// A canvas of `width` x `height` RGB pixels, top row first.
pub struct Canvas {
    width: u32,
    height: u32,
    rgb: Vec<u8>,
}

type Px = (i32, i32);

impl Canvas {
    /// A black canvas.
    pub fn new(width: usize, height: usize) -> Canvas {
        Canvas {
            width: width as u32,
            height: height as u32,
            rgb: vec![0; width * height * 3],
        }
    }

    /// Draws `view` and returns the frame; Err for a view this canvas cannot draw.
    pub fn draw(&mut self, view: &View<'_>) -> Result<&[u8], DrawError> {
        let size = (self.width, self.height);
        {
            let area = BitMapBackend::with_buffer(&mut self.rgb, size).into_drawing_area();
            match view {
                View::Pendulum { theta } => pendulum(&area, size, *theta),
                #[cfg(feature = "box2d")]
                View::Bipedal(p) => bipedal(&area, size, p),
                View::Empty => area.fill(&BLACK),
                View::Mujoco { .. } => return Err(DrawError::Mujoco),
            }
            .map_err(|e| DrawError::Failed(e.to_string()))?;
            area.present()
                .map_err(|e| DrawError::Failed(e.to_string()))?;
        }
        Ok(&self.rgb)
    }
}

type Area<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;
type DrawResult =
    Result<(), DrawingAreaErrorKind<<BitMapBackend<'static> as DrawingBackend>::ErrorType>>;

fn poly(area: &Area<'_>, pts: Vec<Px>, color: RGBColor) -> DrawResult {
    area.draw(&Polygon::new(pts, color.filled()))
}

fn outline(area: &Area<'_>, mut pts: Vec<Px>, color: RGBColor) -> DrawResult {
    if let Some(&first) = pts.first() {
        pts.push(first);
    }
    area.draw(&PathElement::new(pts, color))
}

/// Gymnasium's Pendulum window is 500 x 500 pixels for a [-2.2, 2.2] square.
fn pendulum(area: &Area<'_>, (w, h): (u32, u32), theta: f64) -> DrawResult {
    area.fill(&WHITE)?;
    let dim = w.min(h) as f64;
    let scale = dim / (2.2 * 2.0);
    let (cx, cy) = (w as f64 / 2.0, h as f64 / 2.0);
    let (rod_len, rod_w) = (scale, 0.2 * scale);
    // pygame rotates by theta + pi/2 in screen coordinates (y down), then the surface is
    // flipped vertically: upright (theta = 0) points up.
    let a = theta + std::f64::consts::FRAC_PI_2;
    let (s, c) = a.sin_cos();
    let to_px = |x: f64, y: f64| -> Px {
        let (rx, ry) = (x * c - y * s, x * s + y * c);
        ((cx + rx) as i32, (cy - ry) as i32)
    };
    let (t, b) = (rod_w / 2.0, -rod_w / 2.0);
    let red = RGBColor(204, 77, 77);
    poly(
        area,
        vec![
            to_px(0.0, b),
            to_px(0.0, t),
            to_px(rod_len, t),
            to_px(rod_len, b),
        ],
        red,
    )?;
    let r = (rod_w / 2.0) as i32;
    area.draw(&Circle::new(to_px(0.0, 0.0), r, red.filled()))?;
    area.draw(&Circle::new(to_px(rod_len, 0.0), r, red.filled()))?;
    area.draw(&Circle::new(
        to_px(0.0, 0.0),
        (0.05 * scale) as i32,
        BLACK.filled(),
    ))
}

#[cfg(feature = "box2d")]
fn bipedal(
    area: &Area<'_>,
    (w, h): (u32, u32),
    p: &crate::env::bipedal::Picture<'_>,
) -> DrawResult {
    use crate::env::bipedal::terrain::{SCALE, TERRAIN_HEIGHT, TERRAIN_STEP};
    use crate::env::bipedal::TerrainBody;
    let [vw, vh] = p.viewport;
    // Gymnasium's rgb_array is the last 600 columns of a surface scrolled by max(0, scroll).
    let x0 = p.scroll.max(0.0);
    let (sx, sy) = (w as f64 / vw, h as f64 / vh);
    let px = |x: f64, y: f64| -> Px {
        (
            ((x - x0) * SCALE * sx) as i32,
            ((vh - y * SCALE) * sy) as i32,
        )
    };
    let visible = |a: f64, b: f64| b >= p.scroll && a <= p.scroll + vw / SCALE;
    area.fill(&RGBColor(215, 215, 255))?;
    let s = p.scenario;
    for i in 0..s.terrain_x.len().saturating_sub(1) {
        let (xa, xb) = (s.terrain_x[i], s.terrain_x[i + 1]);
        if !visible(xa, xb) {
            continue;
        }
        let q = vec![
            px(xa, s.terrain_y[i]),
            px(xb, s.terrain_y[i + 1]),
            px(xb, 0.0),
            px(xa, 0.0),
        ];
        poly(area, q, RGBColor(102, 153, 76))?;
    }
    // The drawlist: terrain bodies (obstacles, then the edges), the legs, the hull.
    let mut edge = 0usize;
    for body in &s.terrain {
        match body {
            TerrainBody::Polygon(v) => {
                let pts: Vec<Px> = v.iter().map(|q| px(q[0], q[1])).collect();
                poly(area, pts.clone(), RGBColor(255, 255, 255))?;
                outline(area, pts, RGBColor(153, 153, 153))?;
            }
            TerrainBody::Edge([a, b]) => {
                let g = if edge.is_multiple_of(2) { 255 } else { 204 };
                edge += 1;
                if visible(a[0], b[0]) {
                    let c = RGBColor(76, g, 76);
                    area.draw(&PathElement::new(vec![px(a[0], a[1]), px(b[0], b[1])], c))?;
                }
            }
        }
    }
    for (k, leg) in p.legs.iter().enumerate() {
        // env.legs is [upper(-1), lower(-1), upper(+1), lower(+1)]; i = -1 or +1.
        let i: i32 = if k < 2 { -1 } else { 1 };
        let c1 = RGBColor(
            (153 - i * 25) as u8,
            (76 - i * 25) as u8,
            (127 - i * 25) as u8,
        );
        let c2 = RGBColor(
            (102 - i * 25) as u8,
            (51 - i * 25) as u8,
            (76 - i * 25) as u8,
        );
        let pts: Vec<Px> = leg.iter().map(|q| px(q[0], q[1])).collect();
        poly(area, pts.clone(), c1)?;
        outline(area, pts, c2)?;
    }
    let hull: Vec<Px> = p.hull.iter().map(|q| px(q[0], q[1])).collect();
    poly(area, hull.clone(), RGBColor(127, 51, 229))?;
    outline(area, hull, RGBColor(76, 76, 127))?;
    // The flag at the start: a pole and a pennant (pixel offsets as Gymnasium's).
    let flag_x = TERRAIN_STEP * 3.0;
    let y1 = TERRAIN_HEIGHT;
    let y2 = y1 + 50.0 / SCALE;
    area.draw(&PathElement::new(
        vec![px(flag_x, y1), px(flag_x, y2)],
        BLACK,
    ))?;
    let pennant = vec![
        px(flag_x, y2),
        px(flag_x, y2 - 10.0 / SCALE),
        px(flag_x + 25.0 / SCALE, y2 - 5.0 / SCALE),
    ];
    poly(area, pennant.clone(), RGBColor(230, 51, 0))?;
    outline(area, pennant, BLACK)
}
