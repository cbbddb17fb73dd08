//! The input of a calibration: for each image, the board points found in it.

use crate::CalibError;
use nalgebra::{Point2, Point3, Vector3};

/// One board point seen in one image.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// The board point's id (a chessboard corner's row-major index, a ChArUco corner id).
    pub id: u32,
    /// Its position on the board, metres, board frame (`z = 0` on a planar board).
    pub board: Point3<f64>,
    /// Where it was found in the image, pixels (OpenCV's convention).
    pub pixel: Point2<f64>,
}

/// The board points found in one image.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BoardView {
    /// The points, any order.
    pub observations: Vec<Observation>,
}

impl BoardView {
    /// A view from parallel lists of board points and pixels (as `cv2.calibrateCamera`'s
    /// `objectPoints` and `imagePoints` per view), ids counting from 0.
    pub fn from_points(board: &[Point3<f64>], pixels: &[Point2<f64>]) -> Result<Self, CalibError> {
        if board.len() != pixels.len() {
            return Err(CalibError::NotEnoughCorners {
                view: 0,
                found: pixels.len(),
                needed: board.len(),
            });
        }
        Ok(Self {
            observations: board
                .iter()
                .zip(pixels)
                .enumerate()
                .map(|(i, (b, p))| Observation {
                    id: i as u32,
                    board: *b,
                    pixel: *p,
                })
                .collect(),
        })
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.observations.len()
    }

    /// True when the view holds no point.
    pub fn is_empty(&self) -> bool {
        self.observations.is_empty()
    }
}

/// The camera-from-board pose of one view, as OpenCV's `rvecs[i]`, `tvecs[i]` (metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoardPose {
    /// Rotation vector (Rodrigues).
    pub rvec: Vector3<f64>,
    /// Translation, metres.
    pub tvec: Vector3<f64>,
}

/// Fewest points per view the solver accepts: a homography needs 4, and a view of 4 points
/// adds 8 residuals for 6 pose parameters.
pub const MIN_POINTS_PER_VIEW: usize = 4;

/// Checks the points of `view` (index `index` for messages): enough of them, finite, and on
/// the board plane `z = 0` (planar boards only: Zhang's initialisation needs a plane).
pub(crate) fn check_view(view: &BoardView, index: usize) -> Result<(), CalibError> {
    if view.len() < MIN_POINTS_PER_VIEW {
        return Err(CalibError::NotEnoughCorners {
            view: index,
            found: view.len(),
            needed: MIN_POINTS_PER_VIEW,
        });
    }
    for o in &view.observations {
        let finite = o.board.iter().chain(o.pixel.iter()).all(|v| v.is_finite());
        if !finite {
            return Err(CalibError::InvalidOption {
                field: "views",
                why: "a board point or pixel is not finite",
            });
        }
        if o.board.z.abs() > 1e-9 {
            return Err(CalibError::InvalidOption {
                field: "views",
                why: "board points must lie on the plane z = 0",
            });
        }
    }
    Ok(())
}
