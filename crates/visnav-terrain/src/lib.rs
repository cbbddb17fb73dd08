//! Terrain for VisNav's ground control: from a stereo pair to a map to a safe path.
//!
//! - [`grid`]: [`GridSpec`], a regular grid over the ground plane, world <-> cell.
//! - [`elevation`]: [`ElevationMap`], per-cell height statistics from 3-D points.
//! - [`traversability`]: [`TraversabilityMap`], hazard cells from steps, slopes and unknown
//!   ground, known hazard discs, inflation by the rover radius, clearance from a distance
//!   transform.
//! - [`planner`]: [`plan`], A* on the 8-connected grid with a clearance cost, then
//!   line-of-sight shortcutting to a few waypoints.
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
pub mod traversability;

pub use elevation::{CellStats, ElevationMap};
pub use error::TerrainError;
pub use grid::{Cell, GridSpec};
pub use planner::{PlannedPath, PlannerConfig, plan};
pub use traversability::{CellClass, TraversabilityConfig, TraversabilityMap};
