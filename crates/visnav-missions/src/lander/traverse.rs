//! The lander mission as nodes: a traverse to a designated site.
//!
//! Ground control takes the terrain map the lander's stereo head builds of the ground it sees,
//! adds the known hazards (rocks designated on the panorama), plans waypoints from the rover to
//! the site around them ([`plan`]) and sends the path; the lander localizes the rover from its
//! LEDs at 2 Hz; the rover follows the path by fusing the fixes with wheel odometry, stopping
//! when fixes go stale or it leaves the off-track margin. The cells the head cannot see are
//! unknown and count as hazards, so the plan also keeps the rover where the lander can fix it.
//!
//! [`run_in_process`] runs the four nodes in one process in lockstep on simulated time;
//! `visnav demo --distributed` runs them as processes over Zenoh. Both hand every message to a
//! [`TraverseMonitor`], which measures the traverse against the simulator's truth.

use crate::lander::nodes::ground::{GroundNode, GroundPlan};
use crate::lander::nodes::lander::LanderNode;
use crate::lander::nodes::rover::RoverNode;
use crate::lander::nodes::vehicle::RoverVehicleNode;
use crate::lander::topics;
use anyhow::{Context, Result};
use nalgebra::{Isometry3, Point3, Vector2, Vector3};
use serde::{Deserialize, Serialize};
use visnav_bus::Message;
use visnav_bus::node::{NodeRecorder, Runtime};
use visnav_control::path::GroundPath;
use visnav_sim::vehicles::lander::StereoHeadParams;
use visnav_sim::vehicles::rover::{GroundPose, RoverParams};
use visnav_terrain::{
    ElevationMap, GridSpec, PlannerConfig, TraversabilityConfig, TraversabilityMap,
};

/// A known hazard: a rock or crater, as a disc on the ground.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Hazard {
    /// Centre, world frame, metres.
    pub centre_m: [f64; 2],
    /// Radius, metres.
    pub radius_m: f64,
}

/// The traverse scenario (lander at the origin, its head looking along +x).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TraverseScenario {
    /// The rover's start `[x, y, heading]`, metres and radians.
    pub start: [f64; 3],
    /// The designated site, metres.
    pub goal_m: [f64; 2],
    /// Known hazards: designated to ground control, which plans around them.
    pub hazards: Vec<Hazard>,
    /// Obstacles ground control does not know of: only the rover's hazard sensor sees them.
    pub unknown_hazards: Vec<Hazard>,
    /// The rover's half-width plus a safety distance: hazards are inflated by it, metres.
    pub rover_radius_m: f64,
    /// How far the rover may leave the path, metres.
    pub off_track_margin_m: f64,
    /// Wheel slip (0..1) of the simulated rover.
    pub slip: f64,
    /// Simulated seconds the traverse may take.
    pub duration_s: f64,
    /// Seed of every random number (sensor noise, calibration error, gyro).
    pub seed: u64,
}

impl Default for TraverseScenario {
    /// From 3.5 m in front of the lander to a site 7.0 m out, past two rocks that block the
    /// straight line.
    fn default() -> Self {
        Self {
            start: [3.5, -0.5, 0.0],
            goal_m: [7.0, 0.8],
            hazards: vec![
                Hazard {
                    centre_m: [5.4, 0.15],
                    radius_m: 0.35,
                },
                Hazard {
                    centre_m: [6.2, -0.4],
                    radius_m: 0.3,
                },
            ],
            unknown_hazards: Vec::new(),
            rover_radius_m: 0.25,
            off_track_margin_m: 0.3,
            slip: 0.1,
            duration_s: 45.0,
            seed: 7,
        }
    }
}

/// What ground control knew and chose.
#[derive(Debug, Clone, PartialEq)]
pub struct TerrainPlan {
    /// The plan it sends.
    pub plan: GroundPlan,
    /// Length of the planned path, metres.
    pub length_m: f64,
    /// The path's smallest clearance to a hazard or unknown cell, metres.
    pub min_clearance_m: f64,
    /// Cells of the terrain map the head saw.
    pub known_cells: usize,
    /// Cells of the map.
    pub cells: usize,
    /// The map itself (for the report).
    pub map: TraversabilityMap,
}

/// Ground points the lander's stereo head measures of the ground it sees (world frame): the
/// simulator renders the head's stereo pair of the lander scenario's regolith, which is
/// rectified (Bouguet) and matched by semi-global matching (`visnav_terrain::Sgm`, census
/// cost; its accuracy on this ground is measured in visnav-terrain's `sgm_lander` test), and
/// every valid disparity is triangulated through the rectified Q matrix.
pub fn stereo_ground_points(seed: u64) -> Result<Vec<Point3<f64>>> {
    use visnav_geom::RectifyOptions;
    use visnav_image::Image;
    use visnav_terrain::{Sgm, SgmConfig, StereoRectifier, points_from_disparity};
    let (head, raw_left, raw_right) = visnav_sim::lander::scenario_ground_pair(seed)?;
    let rectifier = StereoRectifier::new(&head.rig(), &RectifyOptions::default())?;
    let (mut left, mut right) = (Image::default(), Image::default());
    rectifier.rectify(&raw_left, &raw_right, &mut left, &mut right)?;
    let world_from_rectified_left = head.world_from_left * rectifier.left_from_rectified_left();
    // The settings the sgm_lander test measured on this ground.
    let config = SgmConfig::sparse_census(16, 208)?;
    let (w, h) = rectifier.size();
    let mut sgm = Sgm::new(config, w, h)?;
    let mut disparity = Image::default();
    sgm.compute(&left, &right, &mut disparity)?;
    // Mismatches come in small islands; the ground is one large smooth region.
    visnav_terrain::filter_speckles(&mut disparity, 1.0, 400, &mut Vec::new(), &mut Vec::new());
    let mut points = Vec::new();
    points_from_disparity(&disparity, &rectifier.rectification().q, 12.0, &mut points)?;
    Ok(points
        .iter()
        .map(|p| world_from_rectified_left * p.point_in_rectified_left)
        .collect())
}

/// Ground control's plan for `scenario`: the terrain map from the head's points, the known
/// hazards, inflation by the rover's radius, A* with a clearance cost.
pub fn plan(scenario: &TraverseScenario) -> Result<TerrainPlan> {
    let spec = GridSpec::covering(Vector2::new(0.0, -4.0), Vector2::new(10.0, 4.0), 0.1)?;
    let points = stereo_ground_points(scenario.seed)?;
    let elevation = ElevationMap::from_points(spec, &points)?;
    let mut map = TraversabilityMap::from_elevation(&elevation, &TraversabilityConfig::default())?;
    for h in &scenario.hazards {
        map.add_hazard_disc(Vector2::from(h.centre_m), h.radius_m)?;
    }
    map.inflate(scenario.rover_radius_m)?;
    let start = Vector2::new(scenario.start[0], scenario.start[1]);
    let goal = Vector2::from(scenario.goal_m);
    let path = visnav_terrain::plan(&map, start, goal, &PlannerConfig::default())
        .context("planning the path to the site")?;
    Ok(TerrainPlan {
        plan: GroundPlan {
            goal_m: goal,
            waypoints: path.waypoints.clone(),
            off_track_margin_m: scenario.off_track_margin_m,
            speed_m_per_s: 0.15,
        },
        length_m: path.length_m,
        min_clearance_m: path.min_clearance_m,
        known_cells: elevation.known_cells(),
        cells: spec.len(),
        map,
    })
}

/// Ground control for a plan: it also plans again around obstacles the rover reports.
pub fn ground(terrain: &TerrainPlan) -> GroundNode {
    GroundNode::new(terrain.plan.clone()).with_replanner(crate::lander::nodes::ground::Replanner {
        map: terrain.map.clone(),
        config: PlannerConfig::default(),
        reported_obstacle_radius_m: 0.2,
        sensor_offset_m: crate::lander::nodes::vehicle::HAZARD_SENSOR_OFFSET_M,
    })
}

/// The lander's left camera in the world (how fixes become ground positions).
pub fn world_from_left() -> Result<Isometry3<f64>> {
    Ok(StereoHeadParams::default().build()?.world_from_left)
}

/// The simulated rover of `scenario`.
pub fn vehicle(scenario: &TraverseScenario) -> Result<RoverVehicleNode> {
    let params = RoverParams {
        slip: scenario.slip,
        ..Default::default()
    };
    let start = GroundPose {
        x_m: scenario.start[0],
        y_m: scenario.start[1],
        heading: scenario.start[2],
    };
    let obstacles = scenario
        .hazards
        .iter()
        .chain(&scenario.unknown_hazards)
        .map(|h| (Vector2::from(h.centre_m), h.radius_m))
        .collect();
    Ok(RoverVehicleNode::new(params, start, scenario.seed ^ 0x0F)?.with_obstacles(obstacles))
}

/// The rover controller of `scenario`.
pub fn rover(scenario: &TraverseScenario) -> Result<RoverNode> {
    RoverNode::new(Vector3::from(scenario.start), world_from_left()?)
}

/// The lander of `scenario` (opens its marker board).
pub fn lander(scenario: &TraverseScenario) -> Result<LanderNode> {
    LanderNode::simulated(scenario.seed)
}

/// A sample of the traverse over time (world frame).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrackPoint {
    /// Seconds since the start.
    pub t_s: f64,
    /// x, metres.
    pub x_m: f64,
    /// y, metres.
    pub y_m: f64,
}

/// The traverse's figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TraverseResult {
    /// The rover ended within 0.15 m of the site.
    pub arrived: bool,
    /// Where it ended, from the site, metres (truth).
    pub final_distance_to_goal_m: f64,
    /// When it first came within 0.15 m of the site, seconds.
    pub time_to_goal_s: Option<f64>,
    /// Fixes the lander sent.
    pub fixes: usize,
    /// RMS ground distance of the fixes from the true position, mm.
    pub fix_error_rms_mm: f64,
    /// Largest such distance, mm.
    pub fix_error_max_mm: f64,
    /// Largest distance of the true rover from the planned path, metres.
    pub max_cross_track_m: f64,
    /// Smallest distance of the true rover's centre from a hazard's edge, metres.
    pub min_hazard_clearance_m: f64,
    /// Times the rover entered safe mode after it first drove.
    pub safe_mode_entries: usize,
    /// The rover reported a hazard stop (its sensor saw an obstacle close ahead).
    pub hazard_stop: bool,
    /// Length of the planned path, metres.
    pub planned_length_m: f64,
    /// Distance the rover drove, metres (truth).
    pub driven_m: f64,
    /// The true track.
    #[serde(skip)]
    pub truth: Vec<TrackPoint>,
    /// The rover's estimate.
    #[serde(skip)]
    pub estimate: Vec<TrackPoint>,
    /// The fixes in the world frame.
    #[serde(skip)]
    pub fix_track: Vec<TrackPoint>,
    /// The planned waypoints.
    #[serde(skip)]
    pub waypoints: Vec<[f64; 2]>,
    /// The known hazards.
    #[serde(skip)]
    pub hazards: Vec<Hazard>,
}

/// Measures a traverse from the messages its nodes send.
#[derive(Debug)]
pub struct TraverseMonitor {
    scenario: TraverseScenario,
    world_from_left: Isometry3<f64>,
    path: Option<GroundPath>,
    waypoints: Vec<[f64; 2]>,
    t0_ns: Option<u64>,
    truth: Vec<TrackPoint>,
    estimate: Vec<TrackPoint>,
    fixes: Vec<TrackPoint>,
    fix_errors_m: Vec<f64>,
    safe: Option<bool>,
    drove: bool,
    safe_entries: usize,
    hazard_stop: bool,
    max_cross_track_m: f64,
    planned_length_m: f64,
}

impl TraverseMonitor {
    /// A monitor for `scenario`.
    pub fn new(scenario: &TraverseScenario) -> Result<Self> {
        Ok(Self {
            scenario: scenario.clone(),
            world_from_left: world_from_left()?,
            path: None,
            waypoints: Vec::new(),
            t0_ns: None,
            truth: Vec::new(),
            estimate: Vec::new(),
            fixes: Vec::new(),
            fix_errors_m: Vec::new(),
            safe: None,
            drove: false,
            safe_entries: 0,
            hazard_stop: false,
            max_cross_track_m: 0.0,
            planned_length_m: 0.0,
        })
    }

    fn t_s(&mut self, t_ns: u64) -> f64 {
        let t0 = *self.t0_ns.get_or_insert(t_ns);
        t_ns.saturating_sub(t0) as f64 * 1e-9
    }

    /// A message seen on `topic`.
    pub fn observe(&mut self, topic: &str, message: &Message) {
        match (topic, message) {
            (topics::PATH, Message::Path(p)) if self.path.is_none() => {
                let w: Vec<Vector2<f64>> = p
                    .waypoints
                    .iter()
                    .map(|w| Vector2::new(w.position_m[0], w.position_m[1]))
                    .collect();
                self.waypoints = w.iter().map(|v| [v.x, v.y]).collect();
                self.planned_length_m = w.windows(2).map(|s| (s[1] - s[0]).norm()).sum();
                self.path = GroundPath::new(w, p.off_track_margin_m).ok();
            }
            (topics::TRUTH, Message::PoseFix(f)) => {
                let t = self.t_s(f.time_of_validity_ns);
                let p = f.position_in_reference_m;
                self.truth.push(TrackPoint {
                    t_s: t,
                    x_m: p[0],
                    y_m: p[1],
                });
                if let Some(path) = &self.path {
                    let at = path.locate(Vector2::new(p[0], p[1]));
                    self.max_cross_track_m = self.max_cross_track_m.max(at.cross_track_m);
                }
            }
            (topics::FIX, Message::PoseFix(f)) => {
                let t = self.t_s(f.time_of_validity_ns);
                let p = self.world_from_left * f.position_in_reference();
                self.fixes.push(TrackPoint {
                    t_s: t,
                    x_m: p.x,
                    y_m: p.y,
                });
                // The truth the lander's cameras saw: the newest before the fix.
                if let Some(tr) = self.truth.iter().rev().find(|tr| tr.t_s <= t + 1e-9) {
                    self.fix_errors_m.push((p.x - tr.x_m).hypot(p.y - tr.y_m));
                }
            }
            (topics::ROVER_HEALTH, Message::Health(h))
                if h.reason == visnav_bus::HealthReason::Hazard =>
            {
                self.hazard_stop = true;
            }
            (topics::STATUS, Message::RoverStatus(status)) => {
                let t = self.t_s(status.time_ns);
                let [x, y, _] = status.estimate_in_world;
                self.estimate.push(TrackPoint {
                    t_s: t,
                    x_m: x,
                    y_m: y,
                });
                let safe = status.safe_mode;
                let driving = status.command_forward_m_per_s > 0.0;
                if driving {
                    self.drove = true;
                }
                if safe && self.safe == Some(false) && self.drove {
                    self.safe_entries += 1;
                }
                self.safe = Some(safe);
            }
            _ => {}
        }
    }

    /// The figures so far.
    pub fn result(&self) -> TraverseResult {
        let goal = Vector2::from(self.scenario.goal_m);
        let dist = |p: &TrackPoint| (Vector2::new(p.x_m, p.y_m) - goal).norm();
        let final_distance = self.truth.last().map_or(f64::INFINITY, dist);
        let time_to_goal = self.truth.iter().find(|p| dist(p) < 0.15).map(|p| p.t_s);
        let min_clearance = self
            .truth
            .iter()
            .flat_map(|p| {
                let all = self
                    .scenario
                    .hazards
                    .iter()
                    .chain(&self.scenario.unknown_hazards);
                all.map(move |h| {
                    (Vector2::new(p.x_m, p.y_m) - Vector2::from(h.centre_m)).norm() - h.radius_m
                })
            })
            .fold(f64::INFINITY, f64::min);
        let driven = self
            .truth
            .windows(2)
            .map(|w| (w[1].x_m - w[0].x_m).hypot(w[1].y_m - w[0].y_m))
            .sum();
        let n = self.fix_errors_m.len().max(1) as f64;
        TraverseResult {
            arrived: final_distance < 0.15,
            final_distance_to_goal_m: final_distance,
            time_to_goal_s: time_to_goal,
            fixes: self.fixes.len(),
            fix_error_rms_mm: 1e3
                * (self.fix_errors_m.iter().map(|e| e * e).sum::<f64>() / n).sqrt(),
            fix_error_max_mm: 1e3 * self.fix_errors_m.iter().copied().fold(0.0, f64::max),
            max_cross_track_m: self.max_cross_track_m,
            min_hazard_clearance_m: min_clearance,
            safe_mode_entries: self.safe_entries,
            hazard_stop: self.hazard_stop,
            planned_length_m: self.planned_length_m,
            driven_m: driven,
            truth: self.truth.clone(),
            estimate: self.estimate.clone(),
            fix_track: self.fixes.clone(),
            waypoints: self.waypoints.clone(),
            hazards: self.scenario.hazards.clone(),
        }
    }
}

/// Where the in-process run records each node (`None`: not recorded).
#[derive(Debug, Clone, Default)]
pub struct RecordTo {
    /// The directory: each node writes `{node}.mcap` there.
    pub dir: Option<std::path::PathBuf>,
}

/// A node recorder for `name` in `dir`: one chunk per message (a node sends a few tens per
/// second; nothing is lost when the process dies).
pub fn recorder(dir: &std::path::Path, name: &str, id: visnav_bus::NodeId) -> Result<NodeRecorder> {
    let path = dir.join(format!("{name}.mcap"));
    NodeRecorder::create(
        &path,
        id,
        visnav_io::recording::RecorderOptions {
            flush_every: 1,
            ..Default::default()
        },
    )
    .with_context(|| format!("creating {}", path.display()))
}

/// Runs the traverse's four nodes in one process, in lockstep on simulated time, and measures
/// it. `progress` is called with the simulated seconds done.
pub fn run_in_process(
    scenario: &TraverseScenario,
    record: &RecordTo,
    progress: impl FnMut(f64),
) -> Result<(TraverseResult, TerrainPlan)> {
    run_with_lander(scenario, lander(scenario)?, record, |_, _, _| {}, progress)
}

/// [`run_in_process`] with a lander of one's own (its source wrapped to inject faults, say),
/// `observe` seeing every message sent, with the simulated time.
pub fn run_with_lander(
    scenario: &TraverseScenario,
    lander: LanderNode,
    record: &RecordTo,
    mut observe: impl FnMut(u64, &str, &Message),
    mut progress: impl FnMut(f64),
) -> Result<(TraverseResult, TerrainPlan)> {
    use visnav_bus::node::Node;
    let terrain = plan(scenario)?;
    let mut runtime = Runtime::new();
    let nodes: Vec<Box<dyn Node>> = vec![
        Box::new(ground(&terrain)),
        Box::new(vehicle(scenario)?),
        Box::new(lander),
        Box::new(rover(scenario)?),
    ];
    if let Some(dir) = &record.dir {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    for node in nodes {
        let rec = match &record.dir {
            Some(dir) => Some(recorder(dir, node.name(), node.id())?),
            None => None,
        };
        runtime.add(node, rec)?;
    }
    let mut monitor = TraverseMonitor::new(scenario)?;
    let end_ns = (scenario.duration_s * 1e9) as u64;
    let mut last_progress = 0.0;
    runtime.run_lockstep(0, end_ns, |now, topic, message| {
        monitor.observe(topic, message);
        observe(now, topic, message);
        let t = now as f64 * 1e-9;
        if t - last_progress >= 1.0 {
            last_progress = t;
            progress(t);
        }
    })?;
    Ok((monitor.result(), terrain))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_plan_goes_around_the_rocks_and_stays_where_the_lander_sees_the_rover() {
        let s = TraverseScenario::default();
        let p = plan(&s).unwrap();
        let start = Vector2::new(s.start[0], s.start[1]);
        let goal = Vector2::from(s.goal_m);
        // The straight line would hit the first rock: the plan must detour.
        let h = Vector2::from(s.hazards[0].centre_m);
        let d = goal - start;
        let t = ((h - start).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
        assert!((start + d * t - h).norm() < s.hazards[0].radius_m);
        assert!(p.plan.waypoints.len() >= 3, "{:?}", p.plan.waypoints);
        assert!(p.length_m > d.norm() && p.length_m < 1.3 * d.norm());
        // Every point of the path (sampled every 2 cm) clears each rock by the rover's radius
        // and lies on ground the head saw.
        let spec = *p.map.spec();
        for w in p.plan.waypoints.windows(2) {
            let n = ((w[1] - w[0]).norm() / 0.02).ceil() as usize;
            for k in 0..=n {
                let q = w[0] + (w[1] - w[0]) * (k as f64 / n as f64);
                for hz in &s.hazards {
                    let c = (q - Vector2::from(hz.centre_m)).norm() - hz.radius_m;
                    assert!(c >= s.rover_radius_m - 0.05, "{c} m from a rock at {q:?}");
                }
                let cell = spec.cell_of(q).unwrap();
                assert_eq!(p.map.class(cell), Some(visnav_terrain::CellClass::Free));
            }
        }
        assert!(p.known_cells > p.cells / 4);
    }
}
