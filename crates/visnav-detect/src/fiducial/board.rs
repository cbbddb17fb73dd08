//! Boards: OpenCV's ArUco grid boards and ChArUco boards (current and legacy layouts), the
//! matching of detections to board points, and ChArUco chessboard-corner interpolation.
//!
//! Board frame (OpenCV 4.6 and later): origin at the board's top-left corner, x right, y down
//! the printed board, z into it; metres.

use nalgebra::Vector3;

use super::refine::bilinear;
use super::{Detection, FiducialError};

/// Object and image points of the detected markers of a board, for a planar pose solver
/// (`visnav_pose::marker::solve_planar`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BoardPoints {
    /// Board-plane points (x, y), metres (z = 0).
    pub object_xy: Vec<[f64; 2]>,
    /// Their pixels.
    pub image_px: Vec<[f64; 2]>,
    /// Ids of the markers (or ChArUco corners) used, one per point.
    pub ids: Vec<u32>,
}

/// An ArUco grid board as `cv2.aruco.GridBoard(size, markerLength, markerSeparation, dict,
/// ids)`: markers row-major from the top-left, ids `first_id..` unless given.
#[derive(Debug, Clone, PartialEq)]
pub struct GridBoard {
    cols: usize,
    rows: usize,
    marker_length_m: f64,
    separation_m: f64,
    ids: Vec<u32>,
}

impl GridBoard {
    /// A `cols x rows` grid board with ids `first_id, first_id + 1, ..` row-major.
    ///
    /// # Errors
    /// [`FiducialError::InvalidParameter`] for an empty grid or non-positive lengths.
    pub fn new(
        cols: usize,
        rows: usize,
        marker_length_m: f64,
        separation_m: f64,
        first_id: u32,
    ) -> Result<Self, FiducialError> {
        if cols == 0 || rows == 0 || cols * rows > 1 << 16 {
            return Err(FiducialError::InvalidParameter {
                name: "cols/rows",
                why: "must be positive (and at most 65536 markers)",
            });
        }
        if !(marker_length_m > 0.0 && separation_m >= 0.0 && marker_length_m.is_finite()) {
            return Err(FiducialError::InvalidParameter {
                name: "marker_length_m/separation_m",
                why: "marker length must be positive, separation non-negative",
            });
        }
        Ok(Self {
            cols,
            rows,
            marker_length_m,
            separation_m,
            ids: (0..(cols * rows) as u32).map(|i| first_id + i).collect(),
        })
    }

    /// The marker ids, row-major.
    pub fn ids(&self) -> &[u32] {
        &self.ids
    }

    /// The four corners (OpenCV's order) of the marker at `index` (row-major), board frame.
    pub fn marker_corners(&self, index: usize) -> Option<[[f64; 2]; 4]> {
        if index >= self.ids.len() {
            return None;
        }
        let (x, y) = ((index % self.cols) as f64, (index / self.cols) as f64);
        let step = self.marker_length_m + self.separation_m;
        let (x0, y0, l) = (x * step, y * step, self.marker_length_m);
        Some([[x0, y0], [x0 + l, y0], [x0 + l, y0 + l], [x0, y0 + l]])
    }

    /// Object and image points of the detections that belong to the board.
    pub fn match_points(&self, detections: &[Detection]) -> BoardPoints {
        let mut out = BoardPoints::default();
        for d in detections {
            if let Some(i) = self.ids.iter().position(|&id| id == d.id)
                && let Some(obj) = self.marker_corners(i)
            {
                for (o, c) in obj.iter().zip(&d.corners) {
                    out.object_xy.push(*o);
                    out.image_px.push(*c);
                    out.ids.push(d.id);
                }
            }
        }
        out
    }
}

/// A ChArUco board as `cv2.aruco.CharucoBoard((squares_x, squares_y), squareLength,
/// markerLength, dict)`: markers in the white squares, ids row-major from 0; chessboard corner
/// `id = y (squares_x - 1) + x` at `((x + 1) square, (y + 1) square)`.
#[derive(Debug, Clone, PartialEq)]
pub struct CharucoBoard {
    squares_x: usize,
    squares_y: usize,
    square_m: f64,
    marker_m: f64,
    legacy: bool,
    /// Square (x, y) of each marker id.
    marker_squares: Vec<(usize, usize)>,
}

/// An interpolated ChArUco chessboard corner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CharucoCorner {
    /// Corner id.
    pub id: u32,
    /// Pixel, OpenCV's convention.
    pub px: [f64; 2],
}

impl CharucoBoard {
    /// A board of `squares_x x squares_y` squares. `legacy` selects OpenCV's layout before 4.6
    /// (`setLegacyPattern(true)`): for an even number of rows the top-left square is white
    /// there and black in the current layout; for odd rows both agree.
    ///
    /// # Errors
    /// [`FiducialError::InvalidParameter`] for fewer than 2 squares a side or a marker not
    /// smaller than the square.
    pub fn new(
        squares_x: usize,
        squares_y: usize,
        square_m: f64,
        marker_m: f64,
        legacy: bool,
    ) -> Result<Self, FiducialError> {
        if squares_x < 2 || squares_y < 2 || squares_x * squares_y > 1 << 16 {
            return Err(FiducialError::InvalidParameter {
                name: "squares_x/squares_y",
                why: "must be at least 2 (and at most 65536 squares)",
            });
        }
        if !(square_m.is_finite() && marker_m > 0.0 && marker_m < square_m) {
            return Err(FiducialError::InvalidParameter {
                name: "square_m/marker_m",
                why: "0 < marker < square",
            });
        }
        let white_parity = if legacy && squares_y.is_multiple_of(2) {
            0
        } else {
            1
        };
        let mut marker_squares = Vec::new();
        for y in 0..squares_y {
            for x in 0..squares_x {
                if (x + y) % 2 == white_parity {
                    marker_squares.push((x, y));
                }
            }
        }
        Ok(Self {
            squares_x,
            squares_y,
            square_m,
            marker_m,
            legacy,
            marker_squares,
        })
    }

    /// Number of markers.
    pub fn marker_count(&self) -> usize {
        self.marker_squares.len()
    }

    /// Number of chessboard corners, `(squares_x - 1)(squares_y - 1)`.
    pub fn corner_count(&self) -> usize {
        (self.squares_x - 1) * (self.squares_y - 1)
    }

    /// Board-frame position of chessboard corner `id`.
    pub fn corner_position(&self, id: u32) -> Option<[f64; 2]> {
        let id = id as usize;
        if id >= self.corner_count() {
            return None;
        }
        let (x, y) = (id % (self.squares_x - 1), id / (self.squares_x - 1));
        Some([
            (x + 1) as f64 * self.square_m,
            (y + 1) as f64 * self.square_m,
        ])
    }

    /// The four corners (OpenCV's order) of marker `id`, board frame.
    pub fn marker_corners(&self, id: u32) -> Option<[[f64; 2]; 4]> {
        let &(x, y) = self.marker_squares.get(id as usize)?;
        let off = (self.square_m - self.marker_m) / 2.0;
        let (x0, y0) = (
            x as f64 * self.square_m + off,
            y as f64 * self.square_m + off,
        );
        let l = self.marker_m;
        Some([[x0, y0], [x0 + l, y0], [x0 + l, y0 + l], [x0, y0 + l]])
    }

    /// Interpolates the chessboard corners next to at least two detected markers: a
    /// homography from the markers around each corner predicts it, and a saddle-point
    /// refinement on the grey image (`src`, `w x h`, row-major) finds it to sub-pixel
    /// precision. The X-shaped chessboard corner is point-symmetric, so the saddle point is
    /// unbiased there (unlike on a marker's L-shaped corner).
    pub fn interpolate_corners(
        &self,
        src: &[u8],
        w: usize,
        h: usize,
        detections: &[Detection],
    ) -> Vec<CharucoCorner> {
        let mut by_id: Vec<Option<&Detection>> = vec![None; self.marker_count()];
        for d in detections {
            if let Some(slot) = by_id.get_mut(d.id as usize) {
                *slot = Some(d);
            }
        }
        let mut out = Vec::new();
        for cid in 0..self.corner_count() as u32 {
            let Some(pos) = self.corner_position(cid) else {
                continue;
            };
            let (cx, cy) = (
                (cid as usize % (self.squares_x - 1)) + 1,
                (cid as usize / (self.squares_x - 1)) + 1,
            );
            // Markers in the squares touching the corner, then the ring around them.
            let mut adjacent = 0;
            let mut touching_corners: Vec<[f64; 2]> = Vec::new();
            let mut plane = Vec::new();
            let mut image = Vec::new();
            for (mid, &(sx, sy)) in self.marker_squares.iter().enumerate() {
                let Some(d) = by_id[mid] else { continue };
                let dx = sx as isize - cx as isize;
                let dy = sy as isize - cy as isize;
                let touching = (-1..=0).contains(&dx) && (-1..=0).contains(&dy);
                let near = (-2..=1).contains(&dx) && (-2..=1).contains(&dy);
                if touching {
                    adjacent += 1;
                    touching_corners.extend_from_slice(&d.corners);
                }
                if near && let Some(obj) = self.marker_corners(mid as u32) {
                    plane.extend_from_slice(&obj);
                    image.extend_from_slice(&d.corners);
                }
            }
            if adjacent < 2 {
                continue;
            }
            let Some(hm) = visnav_geom::homography_dlt(&plane, &image) else {
                continue;
            };
            let p = hm * Vector3::new(pos[0], pos[1], 1.0);
            if p.z.abs() < 1e-12 {
                continue;
            }
            let guess = [p.x / p.z, p.y / p.z];
            // Window: a third of the projected square, 2 to 8 px, and inside the white margin
            // around the markers: a marker's edge in the window pulls the saddle point off
            // (OpenCV likewise sizes each corner's window by its nearest marker corner).
            let q = hm * Vector3::new(pos[0] + self.square_m, pos[1], 1.0);
            let sq_px = ((q.x / q.z - guess[0]).powi(2) + (q.y / q.z - guess[1]).powi(2)).sqrt();
            let nearest_marker = touching_corners
                .iter()
                .map(|c| (c[0] - guess[0]).hypot(c[1] - guess[1]))
                .fold(f64::INFINITY, f64::min);
            let half = (sq_px / 3.0).min(0.7 * nearest_marker).clamp(2.0, 8.0);
            if let Some(px) = saddle_refine(src, w, h, guess, half) {
                out.push(CharucoCorner { id: cid, px });
            }
        }
        out
    }

    /// Object and image points of interpolated corners, for a planar pose solver.
    pub fn match_corners(&self, corners: &[CharucoCorner]) -> BoardPoints {
        let mut out = BoardPoints::default();
        for c in corners {
            if let Some(p) = self.corner_position(c.id) {
                out.object_xy.push(p);
                out.image_px.push(c.px);
                out.ids.push(c.id);
            }
        }
        out
    }

    /// Whether the legacy (pre-4.6) layout is used.
    pub fn is_legacy(&self) -> bool {
        self.legacy
    }
}

/// Saddle-point (X-corner) refinement as `cv2.cornerSubPix`: the point `q` where every
/// gradient in the window is orthogonal to `p - q`, weighted by a Gaussian; iterated.
fn saddle_refine(src: &[u8], w: usize, h: usize, guess: [f64; 2], half: f64) -> Option<[f64; 2]> {
    let mut q = guess;
    let r = half.ceil() as i32;
    let sigma2 = (half * half).max(1.0);
    for _ in 0..20 {
        let (mut a00, mut a01, mut a11, mut b0, mut b1) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for j in -r..=r {
            for i in -r..=r {
                let (px, py) = (q[0] + f64::from(i), q[1] + f64::from(j));
                let gx = bilinear(src, w, h, px + 1.0, py)? - bilinear(src, w, h, px - 1.0, py)?;
                let gy = bilinear(src, w, h, px, py + 1.0)? - bilinear(src, w, h, px, py - 1.0)?;
                let wt = (-(f64::from(i * i + j * j)) / (2.0 * sigma2)).exp();
                let (gxx, gxy, gyy) = (gx * gx * wt, gx * gy * wt, gy * gy * wt);
                a00 += gxx;
                a01 += gxy;
                a11 += gyy;
                b0 += gxx * px + gxy * py;
                b1 += gxy * px + gyy * py;
            }
        }
        let det = a00 * a11 - a01 * a01;
        if det.abs() < 1e-9 {
            return None;
        }
        let nx = (a11 * b0 - a01 * b1) / det;
        let ny = (a00 * b1 - a01 * b0) / det;
        let shift = (nx - q[0]).hypot(ny - q[1]);
        q = [nx, ny];
        if (q[0] - guess[0]).hypot(q[1] - guess[1]) > half {
            return None;
        }
        if shift < 1e-3 {
            break;
        }
    }
    Some(q)
}
