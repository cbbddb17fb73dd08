//! The follow mission's experiments on the simulator.
//!
//! - [`static_table`]: the paper's tables. The leader stands still 70 or 100 cm ahead, turned
//!   -30 to 30 deg; the follower estimates distance and angle from the first frames (the
//!   paper's "initial estimates", errors under 3.5 cm and 2.9 deg), then runs the paper's
//!   drive-then-rotate logic and stops 40 cm from the marker (its "final positions", under
//!   0.7 cm); at the end the camera's distance is compared with the ultrasonic ranger's.
//! - [`moving_leader`]: the leader drives the scenario's path (straight, arcs, stops) and the
//!   follower keeps behind it, with either controller; the figures are the following error
//!   (the follower's camera from the leader's trail), the distance kept, and the smallest gap.

use super::follower::{ControllerChoice, Follower, FollowerConfig, FollowerMode};
use super::sensor::{LeaderSensor, LeaderSensorConfig};
use super::simulated::{SimulatedFollow, TraceSample};
use super::vehicle::FollowVehicle;
use crate::common::faults::{FaultWindow, paint_disc};
use anyhow::{Result, ensure};
use serde::Serialize;
use visnav_control::follow::{DriveCommand, StepFollowerConfig, StepPhase, WindowKind, wrap_angle};
use visnav_sim::scenario::{FollowScenario, FollowState, Mission, Scenario};
use visnav_sim::vehicles::rover::GroundPose;

/// The follow mission's control rate, Hz (the simulator renders a frame per period).
pub const FRAME_RATE_HZ: f64 = 20.0;

/// The true camera-to-marker distance and the leader's heading relative to the follower.
pub fn true_relative(state: &FollowState, scenario: &FollowScenario) -> (f64, f64) {
    let (f, l) = (state.follower, state.leader);
    let (cam, marker) = (scenario.nose(&f), scenario.rear(&l));
    let dz = scenario.marker_height_m - scenario.camera_height_m;
    let d = (marker[0] - cam[0]).hypot(marker[1] - cam[1]).hypot(dz);
    (d, wrap_angle(l.heading - f.heading))
}

/// A follow scenario at the mission's rate with `seed`, `seconds` long.
pub fn scenario_with(follow: FollowScenario, seed: u64, seconds: f64) -> Result<Scenario> {
    let mut s = Scenario::default_for("follow")?;
    s.mission = Mission::Follow(follow);
    s.seed = seed;
    s.frame_rate_hz = FRAME_RATE_HZ;
    s.frames = (seconds * FRAME_RATE_HZ).ceil() as u32;
    s.name = "follow experiment".into();
    s.validate()?;
    Ok(s)
}

/// One static placement of the paper's tables.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Placement {
    /// True camera-to-marker distance at the start, metres.
    pub distance_m: f64,
    /// The leader's heading relative to the follower, degrees.
    pub angle_deg: f64,
    /// Initial estimate (mean of the paper's N frames): distance error, metres.
    pub initial_distance_error_m: f64,
    /// Initial estimate: angle error, degrees.
    pub initial_angle_error_deg: f64,
    /// The same frames through the median instead of the mean: distance error, metres.
    pub median_distance_error_m: f64,
    /// Median: angle error, degrees.
    pub median_angle_error_deg: f64,
    /// Where the drive stopped: the true distance to the leader's back (the nearer of its
    /// marker and its nearest part) minus the 0.40 m stop, metres.
    pub final_distance_error_m: f64,
    /// After the rotation: the follower's heading minus the leader's, degrees.
    pub final_heading_error_deg: f64,
    /// Where the drive stopped: the camera's last distance minus the truth, metres.
    pub final_camera_error_m: f64,
    /// Where the drive stopped: the ultrasonic range minus the true camera-to-marker
    /// distance, metres (`None` when the ranger saw nothing). The ranger returns the nearest
    /// part of the leader's back, which is closer than the marker when the leader is turned.
    pub final_ultrasonic_error_m: Option<f64>,
    /// After the rotation, the camera-to-marker distance, metres.
    pub final_distance_m: f64,
    /// Whether the drive-then-rotate finished within the time allowed.
    pub completed: bool,
}

/// The leader placed `distance_m` from the follower's camera, straight ahead, turned by
/// `angle_deg`, standing still.
pub fn static_scenario(distance_m: f64, angle_deg: f64, seed: u64) -> Result<Scenario> {
    let mut f = FollowScenario::default();
    let off = f.nose_offset_m;
    let a = angle_deg.to_radians();
    // The marker sits `off` behind the leader's reference point along its heading.
    f.leader_start = GroundPose {
        x_m: off + distance_m + off * a.cos(),
        y_m: off * a.sin(),
        heading: a,
    };
    f.leader_path = vec![];
    f.follower_start = GroundPose::default();
    scenario_with(f, seed, 25.0)
}

/// Runs one static placement: the paper's `samples` frames averaged, then one drive and
/// rotation of its logic (with `steps`' feedback), then the figures.
pub fn run_placement(
    distance_m: f64,
    angle_deg: f64,
    steps: StepFollowerConfig,
    seed: u64,
) -> Result<Placement> {
    let scenario = static_scenario(distance_m, angle_deg, seed)?;
    let mut sim = SimulatedFollow::new(&scenario)?;
    let follow = sim.scenario().clone();
    let config = FollowerConfig {
        controller: ControllerChoice::Steps(steps),
        ..FollowerConfig::default()
    };
    let sensor = LeaderSensor::new(*sim.camera(), LeaderSensorConfig::default())?;
    let mut follower = Follower::new(sensor, config)?;
    let mut mean = visnav_control::follow::WindowFilter::new(WindowKind::Mean, steps.samples)?;
    let mut median = visnav_control::follow::WindowFilter::new(WindowKind::Median, steps.samples)?;
    let (d0, a0) = true_relative(&sim.truth()?, &follow);
    let mut initial = None;
    // At the end of the drive: the camera's last distance, the ultrasonic range, the truth.
    let mut at_stop: Option<(Option<f64>, Option<f64>, FollowState)> = None;
    let mut last_distance = None;
    let mut completed = false;
    while let Some(frame) = sim.next_frame()? {
        let telemetry = sim.telemetry()?;
        let was_driving = matches!(follower.step_phase(), Some(StepPhase::Drive { .. }));
        let out = follower.on_frame(&frame.image.view(), frame.time_ns, &telemetry)?;
        sim.drive(out.command)?;
        if let Some(fix) = &out.fix {
            last_distance = Some(fix.distance_m);
            if initial.is_none() {
                let m = mean.push(&fix.observation);
                let md = median.push(&fix.observation);
                if mean.full() {
                    initial = Some((m, md));
                }
            }
        }
        let driving = matches!(follower.step_phase(), Some(StepPhase::Drive { .. }));
        if was_driving && !driving && at_stop.is_none() {
            at_stop = Some((last_distance, telemetry.ultrasonic_m, sim.truth()?));
        }
        if follower.moves() >= 1 {
            completed = true;
            break;
        }
    }
    let (m, md) = initial.ok_or_else(|| anyhow::anyhow!("the marker was never seen"))?;
    let end = sim.truth()?;
    let (d1, a1) = true_relative(&end, &follow);
    let (camera, ultrasonic, stop) = at_stop.unwrap_or((last_distance, None, end));
    let (d_stop, _) = true_relative(&stop, &follow);
    Ok(Placement {
        distance_m: d0,
        angle_deg: a0.to_degrees(),
        initial_distance_error_m: m.distance_m - d0,
        initial_angle_error_deg: wrap_angle(m.heading_rad - a0).to_degrees(),
        median_distance_error_m: md.distance_m - d0,
        median_angle_error_deg: wrap_angle(md.heading_rad - a0).to_degrees(),
        final_distance_error_m: stop.ultrasonic_true_m.map_or(d_stop, |u| u.min(d_stop))
            - steps.standoff_m,
        final_heading_error_deg: -a1.to_degrees(),
        final_camera_error_m: camera.map_or(f64::NAN, |d| d - d_stop),
        final_ultrasonic_error_m: ultrasonic.map(|u| u - d_stop),
        final_distance_m: d1,
        completed,
    })
}

/// The paper's tables over distances and angles.
#[derive(Debug, Clone, Serialize)]
pub struct StaticTable {
    /// Every placement.
    pub placements: Vec<Placement>,
    /// Largest |initial distance error| (mean of N), metres.
    pub max_initial_distance_error_m: f64,
    /// Largest |initial angle error|, degrees.
    pub max_initial_angle_error_deg: f64,
    /// Largest |final distance error|, metres.
    pub max_final_distance_error_m: f64,
    /// Largest |final heading error|, degrees.
    pub max_final_heading_error_deg: f64,
    /// Largest |camera - truth| at the end, metres.
    pub max_final_camera_error_m: f64,
    /// Largest |ultrasonic - truth| at the end, metres.
    pub max_final_ultrasonic_error_m: f64,
    /// Placements whose moves completed.
    pub completed: usize,
}

/// Runs [`run_placement`] over `distances_m` x `angles_deg`.
pub fn static_table(
    distances_m: &[f64],
    angles_deg: &[f64],
    steps: StepFollowerConfig,
    seed: u64,
) -> Result<StaticTable> {
    let mut placements = Vec::new();
    for (i, &d) in distances_m.iter().enumerate() {
        for (j, &a) in angles_deg.iter().enumerate() {
            placements.push(run_placement(d, a, steps, seed + (i * 100 + j) as u64)?);
        }
    }
    let max =
        |f: &dyn Fn(&Placement) -> f64| placements.iter().map(|p| f(p).abs()).fold(0.0, f64::max);
    Ok(StaticTable {
        max_initial_distance_error_m: max(&|p| p.initial_distance_error_m),
        max_initial_angle_error_deg: max(&|p| p.initial_angle_error_deg),
        max_final_distance_error_m: max(&|p| p.final_distance_error_m),
        max_final_heading_error_deg: max(&|p| p.final_heading_error_deg),
        max_final_camera_error_m: max(&|p| p.final_camera_error_m),
        max_final_ultrasonic_error_m: max(&|p| p.final_ultrasonic_error_m.unwrap_or(f64::NAN)),
        completed: placements.iter().filter(|p| p.completed).count(),
        placements,
    })
}

/// The figures of a moving-leader run.
#[derive(Debug, Clone, Serialize)]
pub struct MovingFigures {
    /// RMS distance from the follower's camera to the leader's trail, metres (after the
    /// first 5 s).
    pub path_error_rms_m: f64,
    /// Largest such distance, metres.
    pub path_error_max_m: f64,
    /// RMS of the camera-to-marker distance minus the stand-off, metres (after 5 s).
    pub distance_error_rms_m: f64,
    /// Smallest nose-to-rear gap over the run, metres (negative: a collision).
    pub min_gap_m: f64,
    /// Largest camera-to-marker distance, metres.
    pub max_distance_m: f64,
    /// Frames in which the marker was seen, of all.
    pub frames_seen: usize,
    /// Frames run.
    pub frames: usize,
    /// Frames spent searching for a lost marker.
    pub frames_searching: usize,
    /// Frames stopped after a search that found nothing (the command was to stand still).
    pub frames_lost_stopped: usize,
    /// Whether the follower ended stopped as lost.
    pub ended_lost: bool,
}

/// A moving-leader run: figures and the trace.
#[derive(Debug, Clone)]
pub struct MovingRun {
    /// The figures.
    pub figures: MovingFigures,
    /// Every frame's truth and command.
    pub trace: Vec<TraceSample>,
}

/// A fault of the follower's camera, for [`moving_leader_with_faults`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FollowFault {
    /// The camera keeps delivering its last image.
    FrozenCamera,
    /// Frames lost: the follower gets none, and the application commands a stop for that
    /// period (no frame, no new decision).
    DroppedFrames,
    /// The marker hidden (something fills the view: a uniform grey frame).
    HiddenMarker,
    /// A saturated sun glint in the image.
    Glint {
        /// Its centre, pixels.
        centre_px: [f64; 2],
        /// Its radius, pixels.
        radius_px: f64,
    },
}

/// The follower behind a leader driving `follow`'s path, with `config`.
pub fn moving_leader(
    follow: FollowScenario,
    config: FollowerConfig,
    seed: u64,
) -> Result<MovingRun> {
    moving_leader_with_faults(follow, config, seed, &[])
}

/// [`moving_leader`] with the camera failing in the windows of `faults` (simulated time).
pub fn moving_leader_with_faults(
    follow: FollowScenario,
    config: FollowerConfig,
    seed: u64,
    faults: &[FaultWindow<FollowFault>],
) -> Result<MovingRun> {
    let seconds = visnav_sim::scenario::LeaderSegment::total_s(&follow.leader_path) + 5.0;
    let standoff = match config.controller {
        ControllerChoice::Pursuit(p) => p.standoff_m,
        ControllerChoice::Steps(s) => s.standoff_m,
    };
    let scenario = scenario_with(follow, seed, seconds)?;
    let mut sim = SimulatedFollow::new(&scenario)?;
    let follow = sim.scenario().clone();
    let sensor = LeaderSensor::new(*sim.camera(), LeaderSensorConfig::default())?;
    let mut follower = Follower::new(sensor, config)?;
    let (mut seen, mut searching, mut frames, mut lost) = (0, 0, 0, 0);
    let mut ended_lost = false;
    let mut last_image: Option<visnav_image::Image<u8>> = None;
    while let Some(frame) = sim.next_frame()? {
        let telemetry = sim.telemetry()?;
        let now: Vec<FollowFault> = FaultWindow::active(faults, frame.time_ns).collect();
        if now.contains(&FollowFault::DroppedFrames) {
            sim.drive(DriveCommand::STOP)?;
            frames += 1;
            continue;
        }
        let mut image = frame.image;
        match (&last_image, now.contains(&FollowFault::FrozenCamera)) {
            (Some(last), true) => image = last.clone(),
            _ => last_image = Some(image.clone()),
        }
        for f in &now {
            match *f {
                FollowFault::HiddenMarker => image.fill(90),
                FollowFault::Glint {
                    centre_px,
                    radius_px,
                } => paint_disc(&mut image, centre_px, radius_px, 255),
                FollowFault::FrozenCamera | FollowFault::DroppedFrames => {}
            }
        }
        let out = follower.on_frame(&image.view(), frame.time_ns, &telemetry)?;
        sim.drive(out.command)?;
        frames += 1;
        seen += usize::from(out.fix.is_some());
        searching += usize::from(matches!(out.mode, FollowerMode::Searching { .. }));
        ended_lost = out.mode == FollowerMode::Lost;
        lost += usize::from(ended_lost && out.command == DriveCommand::STOP);
    }
    let trace = sim.trace().to_vec();
    ensure!(!trace.is_empty(), "the follow run produced no frames");
    let mut figures = moving_figures(
        &trace, &follow, standoff, seen, frames, searching, ended_lost,
    );
    figures.frames_lost_stopped = lost;
    Ok(MovingRun { figures, trace })
}

fn moving_figures(
    trace: &[TraceSample],
    follow: &FollowScenario,
    standoff: f64,
    frames_seen: usize,
    frames: usize,
    frames_searching: usize,
    ended_lost: bool,
) -> MovingFigures {
    let trail = trail_error(
        follow,
        trace
            .iter()
            .map(|s| (s.time_s, s.state.follower, s.state.leader)),
        SETTLE_S,
    );
    let (mut dist_sq, mut n) = (0.0, 0usize);
    let (mut min_gap, mut max_distance) = (f64::INFINITY, 0.0f64);
    for s in trace {
        min_gap = min_gap.min(s.state.gap_m);
        let (d, _) = true_relative(&s.state, follow);
        max_distance = max_distance.max(d);
        if s.time_s >= SETTLE_S {
            dist_sq += (d - standoff).powi(2);
            n += 1;
        }
    }
    MovingFigures {
        path_error_rms_m: trail.rms_m,
        path_error_max_m: trail.max_m,
        distance_error_rms_m: (dist_sq / n.max(1) as f64).sqrt(),
        min_gap_m: min_gap,
        max_distance_m: max_distance,
        frames_seen,
        frames,
        frames_searching,
        frames_lost_stopped: 0,
        ended_lost,
    }
}

/// The figures count from this long after the start, seconds (the follower closing in).
pub const SETTLE_S: f64 = 5.0;

/// How far the follower's nose strays from the leader's trail.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrailError {
    /// RMS distance, metres.
    pub rms_m: f64,
    /// Largest distance, metres.
    pub max_m: f64,
}

/// The follower's nose against the leader's trail over `samples` (time, follower pose,
/// leader pose), counted from `settle_s`: the trail runs from where the follower's nose
/// started to the leader's rear, then along the leader's rear up to each sample.
pub fn trail_error(
    follow: &FollowScenario,
    samples: impl IntoIterator<Item = (f64, GroundPose, GroundPose)>,
    settle_s: f64,
) -> TrailError {
    let mut trail: Vec<[f64; 2]> = Vec::new();
    let (mut sq, mut max_m, mut n) = (0.0, 0.0f64, 0usize);
    for (t, follower, leader) in samples {
        if trail.is_empty() {
            trail.push(follow.nose(&follower));
        }
        trail.push(follow.rear(&leader));
        if t >= settle_s {
            let e = distance_to_polyline(follow.nose(&follower), &trail);
            sq += e * e;
            max_m = max_m.max(e);
            n += 1;
        }
    }
    TrailError {
        rms_m: (sq / n.max(1) as f64).sqrt(),
        max_m,
    }
}

/// Distance from `p` to the polyline through `points` (to the point itself for one point).
pub fn distance_to_polyline(p: [f64; 2], points: &[[f64; 2]]) -> f64 {
    let mut best = f64::INFINITY;
    if let Some(first) = points.first() {
        best = (p[0] - first[0]).hypot(p[1] - first[1]);
    }
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len2 = dx * dx + dy * dy;
        let t = if len2 > 0.0 {
            (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (qx, qy) = (a[0] + t * dx, a[1] + t * dy);
        best = best.min((p[0] - qx).hypot(p[1] - qy));
    }
    best
}
