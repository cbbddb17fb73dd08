//! Calibration boards: their specification on the command line, their points, and finding
//! them in an image.
//!
//! The specification names the board's size in metres explicitly, because a calibration with
//! the wrong square size is silently wrong in every translation (the Micro-RoSA-2 paper's
//! calibration failed that way); reports echo it back.
//!
//! * `chessboard:COLSxROWS:SQUARE_M`: a chessboard of `COLS x ROWS` *inner* corners (OpenCV's
//!   `patternSize`), squares of `SQUARE_M` metres. Corner `i + COLS j` is at
//!   `(i SQUARE_M, j SQUARE_M, 0)`, as OpenCV's sample code builds `objectPoints`.
//! * `charuco:SXxSY:SQUARE_M:MARKER_M:DICTIONARY`: a ChArUco board of `SX x SY` *squares*
//!   (`cv2.aruco.CharucoBoard((SX, SY), SQUARE_M, MARKER_M, dictionary)`); corner `id` at
//!   OpenCV's position. OpenCV 4.6 changed the layout of boards with an even number of rows
//!   (the top-left square became black); which one a board has is decided from the markers
//!   seen in each image (the layout whose marker positions a homography explains best), not
//!   assumed.

use crate::CalibError;
use crate::views::{BoardView, Observation};
use nalgebra::{Point2, Point3};
use visnav_detect::chessboard::{ChessboardConfig, ChessboardDetector, PatternSize};
use visnav_detect::fiducial::{CharucoBoard, Detection, Detector, DetectorConfig, Dictionary};
use visnav_image::ImageView;

/// A calibration board.
#[derive(Debug, Clone, PartialEq)]
pub enum BoardSpec {
    /// A chessboard of `cols x rows` inner corners.
    Chessboard {
        /// Inner corners per row.
        cols: usize,
        /// Inner corners per column.
        rows: usize,
        /// Square side, metres.
        square_m: f64,
    },
    /// A ChArUco board of `squares_x x squares_y` squares.
    Charuco {
        /// Squares per row.
        squares_x: usize,
        /// Squares per column.
        squares_y: usize,
        /// Square side, metres.
        square_m: f64,
        /// Marker side, metres.
        marker_m: f64,
        /// OpenCV's dictionary name (`DICT_6X6_250`, ...).
        dictionary: String,
    },
}

fn parse_size(s: &str, spec: &str) -> Result<(usize, usize), CalibError> {
    let bad = |why| CalibError::InvalidBoard {
        spec: spec.to_owned(),
        why,
    };
    let (a, b) = s
        .split_once(['x', 'X'])
        .ok_or(bad("the size must read COLSxROWS, such as 9x6"))?;
    let a: usize = a
        .parse()
        .map_err(|_| bad("the size must be two whole numbers"))?;
    let b: usize = b
        .parse()
        .map_err(|_| bad("the size must be two whole numbers"))?;
    Ok((a, b))
}

fn parse_metres(s: &str, spec: &str, why: &'static str) -> Result<f64, CalibError> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 && v < 10.0 => Ok(v),
        _ => Err(CalibError::InvalidBoard {
            spec: spec.to_owned(),
            why,
        }),
    }
}

impl BoardSpec {
    /// Parses a specification (see the module docs).
    pub fn parse(spec: &str) -> Result<Self, CalibError> {
        let bad = |why| CalibError::InvalidBoard {
            spec: spec.to_owned(),
            why,
        };
        let parts: Vec<&str> = spec.split(':').collect();
        match parts.as_slice() {
            ["chessboard", size, square] => {
                let (cols, rows) = parse_size(size, spec)?;
                if cols < 3 || rows < 3 {
                    return Err(bad(
                        "a chessboard needs at least 3x3 inner corners (OpenCV's rule)",
                    ));
                }
                if cols == rows {
                    // OpenCV's corner order is ambiguous on a square grid under rotation.
                    return Err(bad(
                        "a chessboard with as many inner corners per row as per column has no unique corner order; use a board of, for example, 9x6",
                    ));
                }
                let square_m = parse_metres(
                    square,
                    spec,
                    "the square size must be a length in metres, such as 0.025",
                )?;
                Ok(Self::Chessboard {
                    cols,
                    rows,
                    square_m,
                })
            }
            ["charuco", size, square, marker, dictionary] => {
                let (squares_x, squares_y) = parse_size(size, spec)?;
                let square_m = parse_metres(
                    square,
                    spec,
                    "the square size must be in metres, such as 0.04",
                )?;
                let marker_m = parse_metres(
                    marker,
                    spec,
                    "the marker size must be in metres, such as 0.02",
                )?;
                Dictionary::predefined(dictionary).map_err(|_| {
                    bad("unknown dictionary (OpenCV's names, such as DICT_6X6_250)")
                })?;
                CharucoBoard::new(squares_x, squares_y, square_m, marker_m, false).map_err(
                    |_| bad("needs at least 2x2 squares and a marker smaller than a square"),
                )?;
                Ok(Self::Charuco {
                    squares_x,
                    squares_y,
                    square_m,
                    marker_m,
                    dictionary: (*dictionary).to_owned(),
                })
            }
            _ => Err(bad(
                "expected chessboard:COLSxROWS:SQUARE_M or charuco:SXxSY:SQUARE_M:MARKER_M:DICTIONARY",
            )),
        }
    }

    /// Square side, metres.
    pub fn square_m(&self) -> f64 {
        match self {
            Self::Chessboard { square_m, .. } | Self::Charuco { square_m, .. } => *square_m,
        }
    }

    /// Number of corners on the board.
    pub fn corner_count(&self) -> usize {
        match self {
            Self::Chessboard { cols, rows, .. } => cols * rows,
            Self::Charuco {
                squares_x,
                squares_y,
                ..
            } => (squares_x - 1) * (squares_y - 1),
        }
    }

    /// Board-frame position of corner `id` (metres, `z = 0`).
    pub fn corner(&self, id: u32) -> Option<Point3<f64>> {
        let id = id as usize;
        if id >= self.corner_count() {
            return None;
        }
        match self {
            Self::Chessboard { cols, square_m, .. } => Some(Point3::new(
                (id % cols) as f64 * square_m,
                (id / cols) as f64 * square_m,
                0.0,
            )),
            Self::Charuco {
                squares_x,
                square_m,
                ..
            } => Some(Point3::new(
                (id % (squares_x - 1) + 1) as f64 * square_m,
                (id / (squares_x - 1) + 1) as f64 * square_m,
                0.0,
            )),
        }
    }

    /// The specification as [`Self::parse`] reads it.
    pub fn to_spec(&self) -> String {
        match self {
            Self::Chessboard {
                cols,
                rows,
                square_m,
            } => format!("chessboard:{cols}x{rows}:{square_m}"),
            Self::Charuco {
                squares_x,
                squares_y,
                square_m,
                marker_m,
                dictionary,
            } => format!("charuco:{squares_x}x{squares_y}:{square_m}:{marker_m}:{dictionary}"),
        }
    }
}

/// Which ChArUco layout a view showed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CharucoLayout {
    /// OpenCV 4.6 and later.
    Current,
    /// Before OpenCV 4.6 (`setLegacyPattern(true)`), different only for an even number of rows.
    Legacy,
}

/// A board found in one image.
#[derive(Debug, Clone, PartialEq)]
pub struct FoundBoard {
    /// The corners found, with their board positions.
    pub view: BoardView,
    /// For a ChArUco board: the layout its markers showed.
    pub layout: Option<CharucoLayout>,
}

/// Finds a board in grey images; keeps the detector's buffers between images.
#[derive(Debug)]
pub struct BoardFinder {
    spec: BoardSpec,
    charuco: Option<CharucoFinder>,
    chessboard: Option<ChessboardDetector>,
    corners: Vec<Point2<f64>>,
}

#[derive(Debug)]
struct CharucoFinder {
    detector: Detector,
    current: CharucoBoard,
    legacy: Option<CharucoBoard>,
}

impl BoardFinder {
    /// A finder for `spec`; chessboard corners refined by the detector's default (the
    /// saddle-point refiner).
    pub fn new(spec: &BoardSpec) -> Result<Self, CalibError> {
        Self::with_chessboard_config(spec, ChessboardConfig::default())
    }

    /// A finder for `spec` whose chessboard corners are found with `config` (for example
    /// `Refiner::CornerSubPix` for OpenCV's refinement).
    pub fn with_chessboard_config(
        spec: &BoardSpec,
        config: ChessboardConfig,
    ) -> Result<Self, CalibError> {
        let chessboard = match spec {
            BoardSpec::Chessboard { .. } => Some(ChessboardDetector::new(config).map_err(
                |_| CalibError::InvalidOption {
                    field: "chessboard config",
                    why: "rejected by the chessboard detector",
                },
            )?),
            BoardSpec::Charuco { .. } => None,
        };
        let charuco = match spec {
            BoardSpec::Chessboard { .. } => None,
            BoardSpec::Charuco {
                squares_x,
                squares_y,
                square_m,
                marker_m,
                dictionary,
            } => {
                let bad = |why| CalibError::InvalidBoard {
                    spec: spec.to_spec(),
                    why,
                };
                let dict =
                    Dictionary::predefined(dictionary).map_err(|_| bad("unknown dictionary"))?;
                let detector = Detector::new(dict.clone(), DetectorConfig::default())
                    .map_err(|_| bad("no detector for this dictionary"))?;
                let current =
                    CharucoBoard::new(*squares_x, *squares_y, *square_m, *marker_m, false)
                        .map_err(|_| bad("invalid ChArUco geometry"))?;
                if current.marker_count() > dict.len() {
                    return Err(bad(
                        "the board has more markers than the dictionary has ids",
                    ));
                }
                let legacy = if squares_y % 2 == 0 {
                    Some(
                        CharucoBoard::new(*squares_x, *squares_y, *square_m, *marker_m, true)
                            .map_err(|_| bad("invalid ChArUco geometry"))?,
                    )
                } else {
                    None
                };
                Some(CharucoFinder {
                    detector,
                    current,
                    legacy,
                })
            }
        };
        Ok(Self {
            spec: spec.clone(),
            charuco,
            chessboard,
            corners: Vec::new(),
        })
    }

    /// The board looked for.
    pub fn spec(&self) -> &BoardSpec {
        &self.spec
    }

    /// Finds the board in a grey image. `Ok(None)` when it is not there (or fewer than 4 of
    /// its corners are).
    pub fn find(&mut self, image: &ImageView<'_, u8>) -> Result<Option<FoundBoard>, CalibError> {
        if image.channels() != 1 {
            return Err(CalibError::InvalidOption {
                field: "image",
                why: "board finding takes a grey (one-channel) image",
            });
        }
        match (&self.spec, &mut self.charuco) {
            (BoardSpec::Charuco { .. }, Some(finder)) => finder.find(image, &self.spec),
            (BoardSpec::Chessboard { cols, rows, .. }, _) => {
                let Some(detector) = &mut self.chessboard else {
                    return Err(CalibError::InvalidOption {
                        field: "board",
                        why: "chessboard detector missing",
                    });
                };
                let pattern = PatternSize {
                    cols: *cols as u32,
                    rows: *rows as u32,
                };
                let found = detector
                    .find_into(image, pattern, &mut self.corners)
                    .map_err(|_| CalibError::InvalidOption {
                        field: "image",
                        why: "the chessboard detector refused the image",
                    })?;
                if !found {
                    return Ok(None);
                }
                let observations = self
                    .corners
                    .iter()
                    .enumerate()
                    .filter_map(|(i, p)| {
                        Some(Observation {
                            id: i as u32,
                            board: self.spec.corner(i as u32)?,
                            pixel: *p,
                        })
                    })
                    .collect();
                Ok(Some(FoundBoard {
                    view: BoardView { observations },
                    layout: None,
                }))
            }
            (BoardSpec::Charuco { .. }, None) => Err(CalibError::InvalidOption {
                field: "board",
                why: "ChArUco finder missing",
            }),
        }
    }
}

/// RMS residual (board metres to pixels) of a homography fitted to the markers' corners under
/// `board`'s layout; `None` with fewer than two markers of the board.
fn layout_residual(board: &CharucoBoard, found: &[Detection]) -> Option<f64> {
    let mut plane = Vec::new();
    let mut image = Vec::new();
    for d in found {
        if let Some(c) = board.marker_corners(d.id) {
            plane.extend_from_slice(&c);
            image.extend_from_slice(&d.corners);
        }
    }
    if plane.len() < 8 {
        return None;
    }
    let h = visnav_geom::homography_dlt(&plane, &image)?;
    let ss: f64 = plane
        .iter()
        .zip(&image)
        .map(|(p, q)| {
            let v = h * nalgebra::Vector3::new(p[0], p[1], 1.0);
            (v.x / v.z - q[0]).powi(2) + (v.y / v.z - q[1]).powi(2)
        })
        .sum();
    Some((ss / plane.len() as f64).sqrt())
}

impl CharucoFinder {
    fn find(
        &mut self,
        image: &ImageView<'_, u8>,
        spec: &BoardSpec,
    ) -> Result<Option<FoundBoard>, CalibError> {
        let found = self
            .detector
            .detect(image)
            .map_err(|_| CalibError::InvalidOption {
                field: "image",
                why: "the marker detector refused the image",
            })?;
        let found: Vec<Detection> = found
            .into_iter()
            .filter(|d| (d.id as usize) < self.current.marker_count())
            .collect();
        // The layout whose marker positions one homography explains (a perspective view of a
        // plane); lens distortion leaves a small residual for the right one and the wrong one
        // misplaces whole squares.
        let (board, layout) = match &self.legacy {
            Some(legacy) => {
                let rc = layout_residual(&self.current, &found);
                let rl = layout_residual(legacy, &found);
                match (rc, rl) {
                    (Some(c), Some(l)) if l < c => (legacy, CharucoLayout::Legacy),
                    (None, Some(_)) => (legacy, CharucoLayout::Legacy),
                    _ => (&self.current, CharucoLayout::Current),
                }
            }
            None => (&self.current, CharucoLayout::Current),
        };
        let (w, h) = (image.width() as usize, image.height() as usize);
        // interpolate_corners reads a tightly packed buffer.
        let pixels: Vec<u8> = (0..image.height())
            .filter_map(|y| image.row(y))
            .flatten()
            .copied()
            .collect();
        let corners = board.interpolate_corners(&pixels, w, h, &found);
        let observations: Vec<Observation> = corners
            .iter()
            .filter_map(|c| {
                Some(Observation {
                    id: c.id,
                    board: spec.corner(c.id)?,
                    pixel: Point2::new(c.px[0], c.px[1]),
                })
            })
            .collect();
        if observations.len() < crate::views::MIN_POINTS_PER_VIEW {
            return Ok(None);
        }
        Ok(Some(FoundBoard {
            view: BoardView { observations },
            layout: Some(layout),
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specs_parse_and_print_back() {
        let c = BoardSpec::parse("chessboard:9x6:0.025").unwrap();
        assert_eq!(c.corner_count(), 54);
        assert_eq!(c.corner(10), Some(Point3::new(0.025, 0.025, 0.0)));
        assert_eq!(BoardSpec::parse(&c.to_spec()).unwrap(), c);
        let ch = BoardSpec::parse("charuco:5x7:0.04:0.02:DICT_6X6_250").unwrap();
        assert_eq!(ch.corner_count(), 24);
        assert_eq!(ch.corner(0), Some(Point3::new(0.04, 0.04, 0.0)));
        assert_eq!(BoardSpec::parse(&ch.to_spec()).unwrap(), ch);
        for bad in [
            "chessboard:9x6",
            "chessboard:9x9:0.025",
            "chessboard:2x5:0.025",
            "chessboard:9x6:25",
            "chessboard:nine:0.025",
            "charuco:5x7:0.04:0.05:DICT_6X6_250",
            "charuco:5x7:0.04:0.02:DICT_NOPE",
            "circles:4x11:0.02",
            "",
        ] {
            let e = BoardSpec::parse(bad).unwrap_err();
            assert!(matches!(e, CalibError::InvalidBoard { .. }), "{bad}: {e}");
        }
    }
}
