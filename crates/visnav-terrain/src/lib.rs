//! Terrain for VisNav's ground control: from a stereo pair to a map to a safe path.
//!
//! - [`grid`]: [`GridSpec`], a regular grid over the ground plane, world <-> cell.
//! - [`elevation`]: [`ElevationMap`], per-cell height statistics from 3-D points.
//! - [`traversability`]: [`TraversabilityMap`], hazard cells from steps, slopes and unknown
//!   ground, known hazard discs, inflation by the rover radius, clearance from a distance
//!   transform.
//! - [`planner`]: [`plan`], A* on the 8-connected grid with a clearance cost, then
//!   line-of-sight shortcutting to a few waypoints.
//! - [`sgm`]: [`Sgm`], dense disparity by semi-global matching (Hirschmüller 2008) with a
//!   census cost, left-right and uniqueness checks; buffers allocated once.
//! - [`stereo`]: [`StereoRectifier`] (Bouguet rectification maps built once) and
//!   [`points_from_disparity`] (disparity to points in the rectified left camera through `Q`).
//!
//! The ground-control chain: rectify the head's pair, [`Sgm::compute`],
//! [`points_from_disparity`], move the points to the world (`world_from_left * R1^T`),
//! [`ElevationMap::from_points`], [`TraversabilityMap::from_elevation`], add the known hazards,
//! inflate by the rover radius, [`plan`].
//!
//! Frames: world x, y on the ground, z up (the lander frame of the lander mission).
//!
//! ```
//! use nalgebra::Vector2;
//! use visnav_terrain::{GridSpec, PlannerConfig, TraversabilityMap, plan};
//!
//! let spec = GridSpec::new(Vector2::new(0.0, -5.0), 0.05, 200, 200).unwrap();
//! let mut map = TraversabilityMap::all_free(spec).unwrap();
//! map.add_hazard_disc(Vector2::new(5.0, 0.0), 1.0).unwrap(); // a crater
//! map.inflate(0.3).unwrap(); // the rover's radius
//! let path = plan(&map, Vector2::new(1.0, 0.0), Vector2::new(9.0, 0.0), &PlannerConfig::default())
//!     .unwrap();
//! assert!(path.waypoints.len() <= 6);
//! assert!(path.min_clearance_m >= 0.3);
//! ```
#![deny(missing_docs)]

pub mod elevation;
mod error;
pub mod grid;
pub mod planner;
pub mod sgm;
pub mod speckle;
pub mod stereo;
pub mod traversability;

pub use elevation::{CellStats, ElevationMap};
pub use error::TerrainError;
pub use grid::{Cell, GridSpec};
pub use planner::{PlannedPath, PlannerConfig, plan};
pub use sgm::{Sgm, SgmConfig, SgmPaths, SgmStats};
pub use speckle::filter_speckles;
pub use stereo::{StereoPoint, StereoRectifier, points_from_disparity};
pub use traversability::{CellClass, TraversabilityConfig, TraversabilityMap};
