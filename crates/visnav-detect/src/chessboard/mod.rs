//! Chessboard inner corners (issue 15): found in any orientation, at low contrast, with the
//! outer border occluded or missing, ordered as OpenCV's `findChessboardCorners` orders them,
//! refined to sub-pixel by an unbiased saddle-point fit.
//!
//! # Principal items
//! - [`find_corners`] and [`ChessboardDetector`] (which keeps its buffers between frames):
//!   `cols x rows` inner corners of a [`PatternSize`], or `None` when the board is not seen.
//! - [`ChessboardConfig`] with [`Refiner`]: detection gates and the sub-pixel method,
//!   [`SaddleConfig`] (the default) or [`SubPixConfig`] (OpenCV's `cornerSubPix`).
//! - [`refine_saddle`] and [`corner_sub_pix`]: both refiners on given corners, so that OpenCV's
//!   corners and ours can be compared from the same start.
//! - [`ChessboardError`]: invalid arguments only; a missing board is `Ok(None)`.
//!
//! # Why corners, not quads
//! OpenCV's classic detector binarises the image, finds the black squares as quads and links
//! quads that touch at their corners. That needs every square's outline closed in the
//! threshold: low contrast, blur, a shadow or an object over the border breaks quads, and a
//! board printed without a white margin merges its outer squares with a dark background. An
//! inner corner, where two dark and two light squares meet, is a local pattern (an x-junction)
//! that none of these destroys: it is visible wherever its four squares are, whatever the board
//! around it. So this detector works on x-corners, as libcbdetect (Geiger, Moosmann, Car and
//! Schuster, "Automatic camera and range sensor calibration using a single shot", ICRA 2012)
//! and OpenCV's own `findChessboardCornersSB` (Duda and Frese, BMVC 2018) do:
//!
//! 1. **Response** ([`response`](self) module): the ChESS detector (Bennett and Lasenby,
//!    "ChESS -- Quick and robust detection of chess-board features", CVIU 118, 2014) on the
//!    image smoothed by a 5x5 binomial ([`Prefilter`]; without it pixel noise fills the squares
//!    with candidates), on a ring of 16 samples, `R = SR - DR - 16 MR` (sum, difference and mean responses, derived there). It is
//!    near zero on edges, blobs and flat ground and about `8 x contrast` on an x-corner at any
//!    rotation, in one pass of integer arithmetic; Geiger's correlation with oriented
//!    prototypes at several scales costs many filters for the same decision.
//! 2. **Candidates**: local maxima of `R` above [`ChessboardConfig::min_response`], at most
//!    [`ChessboardConfig::max_candidates`], strongest first, kept where the saddle refiner's
//!    quadratic fit around them is a saddle (one fit: a noise peak on an edge is not).
//! 3. **Neighbours** ([`grid`](self) module): two candidates are grid neighbours when the
//!    segment between them runs along one chessboard edge, tested directly: at 1/4, 1/2 and
//!    3/4 of the segment, the points a fifth of its length to either side differ by at least
//!    [`ChessboardConfig::min_edge_contrast`] with one sign. A diagonal pair reads one square on
//!    both sides, a pair two steps apart flips the sign at the corner between, and clutter
//!    rarely has edges at all. One link per direction: the nearest that passes, unless a
//!    farther one in the same 25 deg cone responds more than twice as strongly (on noisy
//!    images a noise saddle near the edge line can be nearer than the true neighbour). Only
//!    mutual links (each among the other's four) are kept.
//! 4. **Growing** (Geiger's growing by consistent grid vectors, without his energy): from the
//!    strongest candidate with three or more links, each link is classified by the step vectors
//!    carried from the corner it leaves (the closest of `+-u, +-v` within
//!    [`ChessboardConfig::max_step_angle`] and [`ChessboardConfig::max_step_ratio`] in length),
//!    which gives the new corner its integer label and its own step vectors, so perspective
//!    may bend the grid steadily. A label is never given twice.
//! 5. **Window**: the complete `cols x rows` (or transposed) windows of labels, strongest
//!    summed response first (the grown grid often has extra T-junctions where the squares meet
//!    the margin); the first whose cells alternate dark and light, each by at least
//!    `min_edge_contrast` from its four neighbours, which rejects a grid grown on anything but a
//!    chessboard.
//! 6. **Order** (OpenCV's rule, checked against its corners on all 28 real photos of
//!    `tests/chessboard_realdata.rs` and on synthetic 8x6, 7x5, 8x5, 6x6 and 9x6 boards turned
//!    three ways): of the row-major orders with `cols` corners per row, those with
//!    `(p[cols-1] - p[0]) x (p[cols] - p[cols-1]) > 0` (image coordinates, y down), then the
//!    one whose first corner touches a dark cell (OpenCV starts from a black corner square; for
//!    9x6 and 8x5 this decides), then the one whose first row is above its last (OpenCV's rule
//!    for even x even patterns, whose four corner squares are all black; it also decides odd x
//!    odd ones), then, for a square pattern (which may also be transposed), the one whose first
//!    corner is topmost (what OpenCV 5.1 gives on the 6x6 boards, not a rule it states).
//! 7. **Refinement** ([`Refiner`]): [`Refiner::Saddle`] by default, whose fixed point is the
//!    corner's centre of symmetry and so has no bias under tilt (derived in the
//!    [`saddle`](self) module), and which rejects the board where a corner's fit is not a
//!    saddle; [`Refiner::CornerSubPix`] is OpenCV's, for parity.
//!
//! # Measured
//! - **OpenCV's 28 stereo photos** (`tests/chessboard_realdata.rs`, 9x6, against OpenCV 5.1):
//!   all 28 boards found, in OpenCV's order; every corner within 0.79 px of one of OpenCV's
//!   estimates of it. Calibrating the 13 canonical views of each camera with
//!   `cv2.calibrateCamera` from each detector's corners (`tools/golden/gen_chessboard.py
//!   --peers`) gives an RMS reprojection error of 0.166 / 0.164 px (left / right) from ours,
//!   0.408 / 0.458 px from `findChessboardCorners` + `cornerSubPix` (the 11 px half-window
//!   drifts up to 6 px on the outer corners of the smaller boards), 0.249 / 0.249 px from
//!   `findChessboardCornersSB` (which finds 24 of 28) and, on the 10 views every detector
//!   finds, 0.213 / 0.222 px from `calib-targets` (the ChESS-based Rust crate, through its
//!   PyPI bindings 0.15.5; it returns 55 corners on two photos) against our 0.164 / 0.165, so
//!   this detector is kept rather than that crate (issue 15 asks for the more accurate). At half size (320x240, squares of 12 to 18 px)
//!   all 28 are found, and the corners scaled back lie 0.072 px RMS from the full-size ones.
//!   Turned by 90, 180 and 270 deg, eight photos keep OpenCV's order.
//! - **Simulator renders with exact truth** (`tests/chessboard_sim.rs`, noisy sensor, 13
//!   cases: roll 90 and 180 deg, tilt 60 and 70 deg, yaw 60 deg, contrast 0.3 to 0.6, no border
//!   on a dark ground, the border covered, 8 to 60 px squares, 2 px defocus): 0.012 px RMS,
//!   0.043 px at worst; noise-free (the refiner's bias) 0.008 px RMS against cornerSubPix's
//!   0.026 px with a 5 px half-window and 1.7 px with 11 px, which reaches other corners on small
//!   or steep boards. A contrast of 0.4 to 0.5 is still found (0.066 px RMS); a 75 deg tilt is
//!   not.
//! - **Degraded photos**: darkened to 0.15 (a contrast of about 30 grey levels), with
//!   Gaussian noise of 12 or 20 grey levels, darkened to 0.3 with noise of 4, or lit from 0.25
//!   to 1 across: 28 of 28 found in each case (as OpenCV), every corner within 0.46 px of the
//!   clean photo's. Without the [`Prefilter`], noise of 12 leaves 1 of 28.
//! - **Speed** (one core, release, the 28 photos): 54 to 59 ms of CPU time with the saddle
//!   refiner (45 ms unrefined, 68 to 75 ms with `CornerSubPix`), against 166 to 187 ms for
//!   OpenCV 5.1's `findChessboardCorners` + `cornerSubPix` on one thread, both timed by
//!   process CPU time in the same sessions (wall times on the loaded two-core machine: 50 to
//!   80 ms against 136 to 280 ms; `benches/chessboard.rs`, `gen_chessboard.py --time`). An
//!   image with no board (the simulator's terrain) takes about 1.2 ms.
//!
//! # Limits
//! - The whole `cols x rows` grid must be seen: a board cut by the image edge, or one whose
//!   inner corner is covered, is `None` (as for OpenCV); corners within
//!   [`ChessboardConfig::ring_radius_px`] of the image border are not detected.
//! - A board with more inner corners than `pattern` gives the window of the strongest summed
//!   response, which need not be the one meant; give the board's full size.
//! - Squares of 8 px are found at the default ring radius of 5 px (tested); for smaller ones the
//!   ring reaches the next corners, and a smaller [`ChessboardConfig::ring_radius_px`] is needed.
//!
//! # Example
//! ```
//! use visnav_detect::chessboard::{ChessboardConfig, PatternSize, find_corners};
//! use visnav_image::Image;
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! // A 7 x 5 squares board of 20 px squares on a white page (6 x 4 inner corners), slightly
//! // blurred by a 3-tap box.
//! let (w, h) = (200usize, 160usize);
//! let mut page = vec![230u8; w * h];
//! for y in 30..130 {
//!     for x in 30..170 {
//!         if ((x - 30) / 20 + (y - 30) / 20) % 2 == 0 {
//!             page[y * w + x] = 25;
//!         }
//!     }
//! }
//! let blurred: Vec<u8> = (0..w * h)
//!     .map(|i| {
//!         let (x, y) = (i % w, i / w);
//!         let (x0, x1, y0, y1) = (x.max(1) - 1, (x + 1).min(w - 1), y.max(1) - 1, (y + 1).min(h - 1));
//!         let mut s = 0u32;
//!         for yy in y0..=y1 { for xx in x0..=x1 { s += u32::from(page[yy * w + xx]); } }
//!         (s / ((x1 - x0 + 1) * (y1 - y0 + 1)) as u32) as u8
//!     })
//!     .collect();
//! let image = Image::from_vec(w as u32, h as u32, 1, blurred)?;
//! let pattern = PatternSize { cols: 6, rows: 4 };
//! let corners = find_corners(&image, pattern, &ChessboardConfig::default())?.expect("board");
//! assert_eq!(corners.len(), 24);
//! // Inner corners lie on pixel edges: the first at (49.5, 49.5) (its dark cell is the
//! // top-left black square), the last at (149.5, 109.5).
//! assert!((corners[0].x - 49.5).abs() < 0.05 && (corners[0].y - 49.5).abs() < 0.05);
//! assert!((corners[23].x - 149.5).abs() < 0.05 && (corners[23].y - 109.5).abs() < 0.05);
//! # Ok(())
//! # }
//! ```

mod gray;
mod grid;
mod order;
mod response;
mod saddle;
mod smooth;
mod subpix;

use gray::Gray;
use grid::{Candidate, GridParams, GridScratch};
use nalgebra::Point2;
use response::{Peak, RING};
use visnav_image::{Image, ImageView};

/// Everything that can go wrong in chessboard detection: invalid arguments only (a board that
/// is not seen is `Ok(None)`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ChessboardError {
    /// A configuration field is out of range.
    #[error("invalid chessboard config: {field} = {value}: {why}")]
    InvalidConfig {
        /// The field's name.
        field: &'static str,
        /// Its value (as a float for reporting).
        value: f64,
        /// What it must be.
        why: &'static str,
    },
    /// The pattern has fewer than 3 inner corners along a side or more than 10 000 in all.
    #[error("pattern {cols}x{rows} inner corners: each side needs 3 or more, at most 10000 in all")]
    InvalidPattern {
        /// Inner corners per row.
        cols: u32,
        /// Rows of inner corners.
        rows: u32,
    },
    /// The detector works on grey (single-channel) images only.
    #[error("expected a grey image (1 channel), got {channels} channels")]
    NotGrey {
        /// The image's channel count.
        channels: u32,
    },
    /// The image is smaller than the refiner's window needs.
    #[error("image {width}x{height} is smaller than the {min_width}x{min_height} the window needs")]
    ImageTooSmall {
        /// Width, pixels.
        width: u32,
        /// Height, pixels.
        height: u32,
        /// Smallest width, pixels.
        min_width: u32,
        /// Smallest height, pixels.
        min_height: u32,
    },
}

/// Inner corners of a chessboard: `cols` per row, `rows` rows (OpenCV's `patternSize`; a board
/// of 10 x 7 squares has 9 x 6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct PatternSize {
    /// Inner corners per row (OpenCV's `width`).
    pub cols: u32,
    /// Rows of inner corners (OpenCV's `height`).
    pub rows: u32,
}

impl PatternSize {
    /// Checks both sides are at least 3 (as OpenCV requires) and the total at most 10 000.
    pub fn validate(&self) -> Result<(), ChessboardError> {
        if self.cols < 3 || self.rows < 3 || u64::from(self.cols) * u64::from(self.rows) > 10_000 {
            return Err(ChessboardError::InvalidPattern {
                cols: self.cols,
                rows: self.rows,
            });
        }
        Ok(())
    }

    /// Inner corners in all.
    pub fn count(&self) -> usize {
        self.cols as usize * self.rows as usize
    }
}

/// The saddle-point refiner ([`refine_saddle`], the default [`Refiner`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SaddleConfig {
    /// Standard deviation of the Gaussian weights of the fit, pixels (0.5..=10); the window's
    /// radius is three times it. Default 2.0: a 13-pixel window, inside the squares of boards
    /// from about 10 px a square, with about 130 pixels averaging the noise.
    pub sigma_px: f64,
    /// Fit-and-move steps at most (1..=100). Default 20 (it converges in 3 to 5).
    pub max_iterations: u32,
    /// Stop when a step is shorter than this, pixels (> 0). Default 0.001.
    pub epsilon_px: f64,
    /// A corner that moves further than this from its start is left where it was, pixels
    /// (> 0). Default 3.0: a detected corner is within about a pixel of its saddle.
    pub max_shift_px: f64,
}

impl Default for SaddleConfig {
    fn default() -> Self {
        Self {
            sigma_px: 2.0,
            max_iterations: 20,
            epsilon_px: 1e-3,
            max_shift_px: 3.0,
        }
    }
}

impl SaddleConfig {
    /// Checks every field's range.
    pub fn validate(&self) -> Result<(), ChessboardError> {
        check(
            "saddle.sigma_px",
            self.sigma_px,
            (0.5..=10.0).contains(&self.sigma_px),
            "must be in [0.5, 10]",
        )?;
        check(
            "saddle.max_iterations",
            f64::from(self.max_iterations),
            (1..=100).contains(&self.max_iterations),
            "must be 1..=100",
        )?;
        check(
            "saddle.epsilon_px",
            self.epsilon_px,
            self.epsilon_px.is_finite() && self.epsilon_px > 0.0,
            "must be finite and positive",
        )?;
        check(
            "saddle.max_shift_px",
            self.max_shift_px,
            self.max_shift_px.is_finite() && self.max_shift_px > 0.0,
            "must be finite and positive",
        )
    }

    fn params(&self) -> saddle::SaddleParams {
        saddle::SaddleParams {
            sigma_px: self.sigma_px,
            max_iterations: self.max_iterations,
            epsilon_px: self.epsilon_px,
            max_shift_px: self.max_shift_px,
        }
    }
}

/// OpenCV's `cornerSubPix` ([`corner_sub_pix`]), with its parameters' meaning.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubPixConfig {
    /// Half the window's side, pixels, `[x, y]` (OpenCV's `winSize`, 1..=100 each): the window
    /// is `(2 win + 1)^2`. Default `[11, 11]`, the calibration tutorial's.
    pub win: [u32; 2],
    /// Half the side of the dead zone in the middle of the window (OpenCV's `zeroZone`), or
    /// `None` for OpenCV's `(-1, -1)`. Default `None`.
    pub zero_zone: Option<[u32; 2]>,
    /// Iterations at most (OpenCV's `maxCount` with `TERM_CRITERIA_MAX_ITER`, 1..=100).
    /// Default 30.
    pub max_iterations: u32,
    /// Stop when a step is at most this long, pixels (OpenCV's `epsilon` with
    /// `TERM_CRITERIA_EPS`, >= 0). Default 0.01.
    pub epsilon_px: f64,
}

impl Default for SubPixConfig {
    fn default() -> Self {
        Self {
            win: [11, 11],
            zero_zone: None,
            max_iterations: 30,
            epsilon_px: 0.01,
        }
    }
}

impl SubPixConfig {
    /// Checks every field's range.
    pub fn validate(&self) -> Result<(), ChessboardError> {
        for (field, v) in [
            ("subpix.win[0]", self.win[0]),
            ("subpix.win[1]", self.win[1]),
        ] {
            check(
                field,
                f64::from(v),
                (1..=100).contains(&v),
                "must be 1..=100",
            )?;
        }
        check(
            "subpix.max_iterations",
            f64::from(self.max_iterations),
            (1..=100).contains(&self.max_iterations),
            "must be 1..=100",
        )?;
        check(
            "subpix.epsilon_px",
            self.epsilon_px,
            self.epsilon_px.is_finite() && self.epsilon_px >= 0.0,
            "must be finite and non-negative",
        )
    }

    fn params(&self) -> subpix::SubPixParams {
        subpix::SubPixParams {
            win: [self.win[0] as usize, self.win[1] as usize],
            zero_zone: self.zero_zone.map(|z| [z[0] as usize, z[1] as usize]),
            max_iterations: self.max_iterations,
            epsilon_px: self.epsilon_px,
        }
    }
}

/// How found corners are refined to sub-pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Refiner {
    /// The saddle point of a Gaussian-weighted quadratic fit (the default; unbiased, see the
    /// module docs). It also checks the board: where a corner's fit is not a saddle, the board
    /// is rejected (`None`) rather than returned with a point that is not a corner.
    Saddle(SaddleConfig),
    /// OpenCV's `cornerSubPix`, for parity with OpenCV pipelines.
    CornerSubPix(SubPixConfig),
    /// The detector's whole-pixel corners (the response's local maxima), unrefined.
    None,
}

impl Default for Refiner {
    fn default() -> Self {
        Self::Saddle(SaddleConfig::default())
    }
}

/// What the ChESS response reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Prefilter {
    /// The image as given: the fastest, for clean images.
    None,
    /// The image smoothed by a 5x5 binomial (`[1 4 6 4 1] / 16` per axis, sigma 1 px; the
    /// default): pixel noise otherwise fills the squares with candidates (see the `smooth`
    /// module); it costs about 4 % of the detection's time.
    Binomial5,
}

/// Detector settings. [`Default`] suits boards of 8 px squares and more in 320x240 to
/// 1920x1080 frames.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChessboardConfig {
    /// What the response reads. Default [`Prefilter::Binomial5`].
    pub prefilter: Prefilter,
    /// Radius of the ChESS ring, pixels (3..=10). Default 5 (the paper's): squares from 8 px on
    /// a side (tested) to the whole image.
    pub ring_radius_px: u32,
    /// A candidate is the largest response in the `(2 r + 1)^2` window around it, pixels
    /// (1..=10). Default 3.
    pub nms_radius_px: u32,
    /// A candidate's ChESS response must exceed this, grey levels (finite, >= 0). Default 40:
    /// an x-corner of contrast c scores up to 8 c, so corners of 10 grey levels' contrast and
    /// more pass, while JPEG noise on flat ground stays below.
    pub min_response: f32,
    /// Candidates kept, strongest first (at least the pattern's count, at most 100 000).
    /// Default 800.
    pub max_candidates: usize,
    /// Smallest grey-level step across a shared edge and between adjacent cells (finite,
    /// > 0). Default 8.
    pub min_edge_contrast: f32,
    /// Nearest candidates examined as each candidate's neighbours (4..=64). Default 10: under
    /// a 2:1 foreshortening the four neighbours are among the nearest six.
    pub neighbours_examined: usize,
    /// Largest angle between a step and the grid direction carried from the previous corner,
    /// radians (0.1..=0.8). Default 0.6 (34 deg).
    pub max_step_angle: f64,
    /// Largest ratio of a step's length to the carried step's, and of its inverse (1.1..=4).
    /// Default 1.8: the carried step comes from whole-pixel candidates, so on 8 px squares a
    /// true step reads up to 10 / 6 of the previous one; a point far off the grid is caught by
    /// the edge test and the saddle checks instead.
    pub max_step_ratio: f64,
    /// Seeds grown before giving up (1..=1000). Default 30.
    pub max_seeds: usize,
    /// The sub-pixel refiner.
    pub refiner: Refiner,
}

impl Default for ChessboardConfig {
    fn default() -> Self {
        Self {
            prefilter: Prefilter::Binomial5,
            ring_radius_px: 5,
            nms_radius_px: 3,
            min_response: 40.0,
            max_candidates: 800,
            min_edge_contrast: 8.0,
            neighbours_examined: 10,
            max_step_angle: 0.6,
            max_step_ratio: 1.8,
            max_seeds: 30,
            refiner: Refiner::default(),
        }
    }
}

fn check(
    field: &'static str,
    value: f64,
    ok: bool,
    why: &'static str,
) -> Result<(), ChessboardError> {
    if ok {
        Ok(())
    } else {
        Err(ChessboardError::InvalidConfig { field, value, why })
    }
}

impl ChessboardConfig {
    /// Checks every field's range (and the refiner's).
    pub fn validate(&self) -> Result<(), ChessboardError> {
        check(
            "ring_radius_px",
            f64::from(self.ring_radius_px),
            (3..=10).contains(&self.ring_radius_px),
            "must be 3..=10",
        )?;
        check(
            "nms_radius_px",
            f64::from(self.nms_radius_px),
            (1..=10).contains(&self.nms_radius_px),
            "must be 1..=10",
        )?;
        check(
            "min_response",
            f64::from(self.min_response),
            self.min_response.is_finite() && self.min_response >= 0.0,
            "must be finite and non-negative",
        )?;
        check(
            "max_candidates",
            self.max_candidates as f64,
            (9..=100_000).contains(&self.max_candidates),
            "must be 9..=100000",
        )?;
        check(
            "min_edge_contrast",
            f64::from(self.min_edge_contrast),
            self.min_edge_contrast.is_finite() && self.min_edge_contrast > 0.0,
            "must be finite and positive",
        )?;
        check(
            "neighbours_examined",
            self.neighbours_examined as f64,
            (4..=64).contains(&self.neighbours_examined),
            "must be 4..=64",
        )?;
        check(
            "max_step_angle",
            self.max_step_angle,
            (0.1..=0.8).contains(&self.max_step_angle),
            "must be in [0.1, 0.8] radians",
        )?;
        check(
            "max_step_ratio",
            self.max_step_ratio,
            (1.1..=4.0).contains(&self.max_step_ratio),
            "must be in [1.1, 4]",
        )?;
        check(
            "max_seeds",
            self.max_seeds as f64,
            (1..=1000).contains(&self.max_seeds),
            "must be 1..=1000",
        )?;
        match &self.refiner {
            Refiner::Saddle(s) => s.validate(),
            Refiner::CornerSubPix(s) => s.validate(),
            Refiner::None => Ok(()),
        }
    }

    fn grid_params(&self) -> GridParams {
        GridParams {
            nearest: self.neighbours_examined,
            min_edge_contrast: self.min_edge_contrast,
            min_spacing_px: (2 * self.nms_radius_px) as f32,
            min_step_cos: self.max_step_angle.cos() as f32,
            max_step_ratio: self.max_step_ratio as f32,
            max_seeds: self.max_seeds,
        }
    }
}

/// A chessboard detector that keeps its buffers between frames.
#[derive(Debug)]
pub struct ChessboardDetector {
    config: ChessboardConfig,
    ring: [(isize, isize); RING],
    gray: Vec<u8>,
    smoothed: Vec<u8>,
    smooth_rows: Vec<u16>,
    rows: Vec<i16>,
    response: Vec<i16>,
    peaks: Vec<Peak>,
    candidates: Vec<Candidate>,
    grid: GridScratch,
    board: Vec<[f32; 2]>,
    weights: Vec<f64>,
    mask: Vec<f32>,
    patch: Vec<f32>,
}

impl ChessboardDetector {
    /// A detector with a validated `config`.
    pub fn new(config: ChessboardConfig) -> Result<Self, ChessboardError> {
        config.validate()?;
        Ok(Self {
            config,
            ring: response::ring_offsets(config.ring_radius_px),
            gray: Vec::new(),
            smoothed: Vec::new(),
            smooth_rows: Vec::new(),
            rows: Vec::new(),
            response: Vec::new(),
            peaks: Vec::new(),
            candidates: Vec::new(),
            grid: GridScratch::default(),
            board: Vec::new(),
            weights: Vec::new(),
            mask: Vec::new(),
            patch: Vec::new(),
        })
    }

    /// The detector's settings.
    pub fn config(&self) -> &ChessboardConfig {
        &self.config
    }

    /// The `pattern`'s inner corners in `image` in OpenCV's order (row-major, `cols` per row;
    /// see the module docs), refined by the config's [`Refiner`]; `None` when no complete
    /// board is found.
    ///
    /// # Errors
    /// [`ChessboardError::InvalidPattern`], [`ChessboardError::NotGrey`], and
    /// [`ChessboardError::ImageTooSmall`] for [`Refiner::CornerSubPix`] on an image smaller than
    /// its window (`2 win + 5`, OpenCV's assertion).
    pub fn find(
        &mut self,
        image: &ImageView<'_, u8>,
        pattern: PatternSize,
    ) -> Result<Option<Vec<Point2<f64>>>, ChessboardError> {
        let mut corners = Vec::with_capacity(pattern.count());
        Ok(self
            .find_into(image, pattern, &mut corners)?
            .then_some(corners))
    }

    /// [`Self::find`] into `corners` (cleared first, left empty when no board is found), so that
    /// a stream of frames allocates nothing; returns whether the board was found.
    ///
    /// # Errors
    /// As [`Self::find`].
    pub fn find_into(
        &mut self,
        image: &ImageView<'_, u8>,
        pattern: PatternSize,
        corners: &mut Vec<Point2<f64>>,
    ) -> Result<bool, ChessboardError> {
        corners.clear();
        pattern.validate()?;
        if image.channels() != 1 {
            return Err(ChessboardError::NotGrey {
                channels: image.channels(),
            });
        }
        let (w, h) = (image.width() as usize, image.height() as usize);
        if let Refiner::CornerSubPix(s) = &self.config.refiner {
            check_subpix_size(w, h, s)?;
        }
        self.gray.clear();
        for row in image.rows() {
            self.gray.extend_from_slice(row);
        }
        if self.gray.len() != w * h {
            return Ok(false);
        }
        let gray = Gray {
            data: &self.gray,
            width: w,
            height: h,
        };
        let c = &self.config;
        let smoothed = match c.prefilter {
            Prefilter::Binomial5 => {
                smooth::binomial5(&gray, &mut self.smooth_rows, &mut self.smoothed);
                Gray {
                    data: &self.smoothed,
                    width: w,
                    height: h,
                }
            }
            Prefilter::None => gray,
        };
        response::chess_response(
            &smoothed,
            &self.ring,
            c.ring_radius_px as usize,
            &mut self.rows,
            &mut self.response,
        );
        response::local_maxima(
            &self.response,
            w,
            h,
            c.nms_radius_px as usize,
            c.min_response,
            c.max_candidates.max(pattern.count()),
            &mut self.peaks,
        );
        // Only saddles: a maximum of the response where the fit around it is not a saddle is
        // a noise peak on an edge or in a square, which could otherwise take a corner's place
        // in the grid.
        let sigma = match &c.refiner {
            Refiner::Saddle(s) => s.sigma_px,
            _ => SaddleConfig::default().sigma_px,
        };
        self.candidates.clear();
        for p in &self.peaks {
            let q = [f64::from(p.x), f64::from(p.y)];
            if saddle::is_saddle(&gray, q, sigma, &mut self.weights) {
                self.candidates.push(Candidate {
                    p: [p.x as f32, p.y as f32],
                    response: p.response,
                });
            }
        }
        if !grid::find_board(
            &gray,
            &self.candidates,
            pattern.cols as usize,
            pattern.rows as usize,
            &c.grid_params(),
            &mut self.grid,
            &mut self.board,
        ) {
            return Ok(false);
        }
        corners.extend(
            self.board
                .iter()
                .map(|p| Point2::new(f64::from(p[0]), f64::from(p[1]))),
        );
        let ok = refine_all(
            &c.refiner,
            &gray,
            corners,
            &mut self.weights,
            &mut self.mask,
            &mut self.patch,
        );
        if !ok {
            corners.clear();
        }
        Ok(ok)
    }
}

/// `corners` refined in place by `refiner` (the scratch buffers are the detector's); false
/// when the saddle refiner finds no saddle at a corner (the grid took a point on an edge or in
/// a square: the board is rejected rather than returned with it). A corner whose window leaves
/// the image keeps its whole-pixel position.
fn refine_all(
    refiner: &Refiner,
    gray: &Gray<'_>,
    corners: &mut [Point2<f64>],
    weights: &mut Vec<f64>,
    mask: &mut Vec<f32>,
    patch: &mut Vec<f32>,
) -> bool {
    match refiner {
        Refiner::Saddle(s) => {
            let params = s.params();
            for p in corners.iter_mut() {
                match saddle::refine(gray, [p.x, p.y], &params, weights) {
                    saddle::Outcome::Saddle(q) => *p = Point2::new(q[0], q[1]),
                    saddle::Outcome::NotSaddle => return false,
                    saddle::Outcome::OutOfImage => {}
                }
            }
        }
        Refiner::CornerSubPix(s) => {
            let params = s.params();
            subpix::mask_into(&params, mask);
            for p in corners.iter_mut() {
                let q = subpix::refine(gray, mask, &params, [p.x as f32, p.y as f32], patch);
                *p = Point2::new(f64::from(q[0]), f64::from(q[1]));
            }
        }
        Refiner::None => {}
    }
    true
}

/// The `pattern`'s inner corners in `image` (see [`ChessboardDetector::find`]); allocates a
/// detector per call, so keep a [`ChessboardDetector`] for a stream of frames.
///
/// # Errors
/// [`ChessboardError`] for an invalid `config` or `pattern`, or an image that is not grey.
pub fn find_corners(
    image: &Image<u8>,
    pattern: PatternSize,
    config: &ChessboardConfig,
) -> Result<Option<Vec<Point2<f64>>>, ChessboardError> {
    ChessboardDetector::new(*config)?.find(&image.view(), pattern)
}

fn gray_of(image: &Image<u8>) -> Result<Gray<'_>, ChessboardError> {
    if image.channels() != 1 {
        return Err(ChessboardError::NotGrey {
            channels: image.channels(),
        });
    }
    Ok(Gray {
        data: image.as_slice(),
        width: image.width() as usize,
        height: image.height() as usize,
    })
}

fn check_subpix_size(w: usize, h: usize, config: &SubPixConfig) -> Result<(), ChessboardError> {
    let (mw, mh) = (2 * config.win[0] + 5, 2 * config.win[1] + 5);
    if (w as u64) < u64::from(mw) || (h as u64) < u64::from(mh) {
        return Err(ChessboardError::ImageTooSmall {
            width: w as u32,
            height: h as u32,
            min_width: mw,
            min_height: mh,
        });
    }
    Ok(())
}

/// OpenCV's `cornerSubPix(image, corners, win, zeroZone, criteria)` on `corners` in place (see
/// the `subpix` module for what is reproduced). Positions pass through single precision, as
/// OpenCV's `Point2f`.
///
/// # Errors
/// An invalid `config`, an image that is not grey, or one smaller than `2 win + 5` (OpenCV's
/// assertion).
pub fn corner_sub_pix(
    image: &Image<u8>,
    corners: &mut [Point2<f64>],
    config: &SubPixConfig,
) -> Result<(), ChessboardError> {
    config.validate()?;
    let gray = gray_of(image)?;
    check_subpix_size(gray.width, gray.height, config)?;
    let params = config.params();
    let mut mask = Vec::new();
    subpix::mask_into(&params, &mut mask);
    let mut patch = Vec::new();
    for p in corners.iter_mut() {
        let q = subpix::refine(&gray, &mask, &params, [p.x as f32, p.y as f32], &mut patch);
        *p = Point2::new(f64::from(q[0]), f64::from(q[1]));
    }
    Ok(())
}

/// The saddle-point refiner on `corners` in place; a corner whose fit is not a saddle, whose
/// window leaves the image or that would move more than `max_shift_px` stays where it was.
/// Returns how many corners were refined.
///
/// # Errors
/// An invalid `config` or an image that is not grey.
pub fn refine_saddle(
    image: &Image<u8>,
    corners: &mut [Point2<f64>],
    config: &SaddleConfig,
) -> Result<usize, ChessboardError> {
    config.validate()?;
    let gray = gray_of(image)?;
    let params = config.params();
    let mut weights = Vec::new();
    let mut refined = 0;
    for p in corners.iter_mut() {
        if let saddle::Outcome::Saddle(q) = saddle::refine(&gray, [p.x, p.y], &params, &mut weights)
        {
            *p = Point2::new(q[0], q[1]);
            refined += 1;
        }
    }
    Ok(refined)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn configs_reject_out_of_range_fields() {
        assert!(ChessboardConfig::default().validate().is_ok());
        let bad = ChessboardConfig {
            ring_radius_px: 2,
            ..Default::default()
        };
        assert!(matches!(
            bad.validate(),
            Err(ChessboardError::InvalidConfig {
                field: "ring_radius_px",
                ..
            })
        ));
        let bad = ChessboardConfig {
            refiner: Refiner::Saddle(SaddleConfig {
                sigma_px: f64::NAN,
                ..Default::default()
            }),
            ..Default::default()
        };
        assert!(matches!(
            bad.validate(),
            Err(ChessboardError::InvalidConfig {
                field: "saddle.sigma_px",
                ..
            })
        ));
        let bad = SubPixConfig {
            win: [0, 11],
            ..Default::default()
        };
        assert!(bad.validate().is_err());
        assert!(PatternSize { cols: 2, rows: 6 }.validate().is_err());
        assert!(PatternSize { cols: 9, rows: 6 }.validate().is_ok());
    }

    /// Random images (noise, stripes, scaled-up checkers of random size and phase), random
    /// patterns and random corner positions: every call answers.
    #[test]
    fn random_inputs_never_panic() {
        let mut s = 0x9e37_79b9u32;
        let mut rnd = move || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s
        };
        let configs = [
            ChessboardConfig::default(),
            ChessboardConfig {
                ring_radius_px: 3,
                nms_radius_px: 1,
                min_response: 0.0,
                refiner: Refiner::CornerSubPix(SubPixConfig {
                    win: [2, 2],
                    ..Default::default()
                }),
                ..Default::default()
            },
        ];
        for round in 0..400 {
            let (w, h) = (1 + rnd() % 90, 1 + rnd() % 70);
            let kind = rnd() % 3;
            let cell = 2 + rnd() % 9;
            let (ox, oy) = (rnd() % cell, rnd() % cell);
            let data: Vec<u8> = (0..w * h)
                .map(|i| {
                    let (x, y) = (i % w + ox, i / w + oy);
                    match kind {
                        0 => (rnd() >> 24) as u8,
                        1 => {
                            if x % cell < cell / 2 {
                                20
                            } else {
                                230
                            }
                        }
                        _ => {
                            if (x / cell + y / cell) % 2 == 0 {
                                15
                            } else {
                                240
                            }
                        }
                    }
                })
                .collect();
            let img = Image::from_vec(w, h, 1, data).unwrap();
            let pattern = PatternSize {
                cols: 3 + rnd() % 6,
                rows: 3 + rnd() % 6,
            };
            let cfg = &configs[round % 2];
            match find_corners(&img, pattern, cfg) {
                Ok(Some(c)) => assert_eq!(c.len(), pattern.count()),
                Ok(None) | Err(ChessboardError::ImageTooSmall { .. }) => {}
                Err(e) => panic!("{e}"),
            }
            let mut pts: Vec<Point2<f64>> = (0..8)
                .map(|_| {
                    let f = |v: u32| match v % 5 {
                        0 => f64::NAN,
                        1 => -1e9,
                        2 => 1e300,
                        _ => f64::from(v % 100) - 5.0,
                    };
                    Point2::new(f(rnd()), f(rnd()))
                })
                .collect();
            let _ = refine_saddle(&img, &mut pts, &SaddleConfig::default()).unwrap();
            let _ = corner_sub_pix(
                &img,
                &mut pts,
                &SubPixConfig {
                    win: [1, 1],
                    ..Default::default()
                },
            );
        }
    }

    #[test]
    fn any_input_is_an_answer_not_a_panic() {
        let cfg = ChessboardConfig::default();
        let p = PatternSize { cols: 3, rows: 3 };
        for (w, h) in [(0u32, 0u32), (1, 1), (5, 3), (11, 11), (40, 2)] {
            let img = Image::from_vec(w, h, 1, vec![128u8; (w * h) as usize]).unwrap();
            assert_eq!(find_corners(&img, p, &cfg).unwrap(), None);
        }
        let rgb = Image::from_vec(4, 4, 3, vec![0u8; 48]).unwrap();
        assert!(matches!(
            find_corners(&rgb, p, &cfg),
            Err(ChessboardError::NotGrey { channels: 3 })
        ));
        let tiny = Image::from_vec(10, 10, 1, vec![0u8; 100]).unwrap();
        let mut c = [Point2::new(5.0, 5.0)];
        assert!(corner_sub_pix(&tiny, &mut c, &SubPixConfig::default()).is_err());
        let mut far = [Point2::new(f64::NAN, 1e300)];
        assert_eq!(
            refine_saddle(&tiny, &mut far, &SaddleConfig::default()).unwrap(),
            0
        );
    }
}
