//! The approach closed loop on the simulator: the rover tracks the designated rock in its
//! left navcam, ranges it by stereo, turns toward it and drives a fraction of the range,
//! re-points the mast at it, and stops at a set distance; its pose estimate (odometry) drifts
//! all the while, which is why the goal is taken from the image at every step and not from
//! the designation's position in the rover's map (MER's visual target tracking, Kim et al.
//! 2005; Nesnas et al., CLARAty).
//!
//! Per step: track the target (`visnav_track::TargetTracker`); stereo: the left template
//! matched along the same row of the right image (the navcams are parallel, so the pair is
//! rectified by construction), depth `f B / d`; the target in the rover's body frame through
//! the mast's commanded pan and tilt (the actual ones differ by the mast's pointing error);
//! turn toward it and drive `step_fraction` of the horizontal range (less on the last step);
//! point the mast where the target will be; tell the tracker the predicted range, where the
//! target should appear (the rover's own estimate of its motion and the last stereo fix,
//! drift and pointing error included) and that it is a rock.

use anyhow::{Context, Result, bail};
use nalgebra::{Point3, Vector3};
use serde::Serialize;
use visnav_image::Image;
use visnav_sim::SimRng;
use visnav_sim::approach::{ApproachRelief, ApproachSequenceConfig, ApproachWorld, Navcam};
use visnav_track::{
    NccMatcher, Surface, TargetPrediction, TargetSpec, TargetTracker, TrackStatus, TrackerConfig,
};

/// Settings of the closed loop.
#[derive(Debug, Clone, PartialEq)]
pub struct ApproachLoopConfig {
    /// The world: ground, rocks, camera, the designation `start_range_m` ahead (its motion,
    /// steps and targets are not used: the loop drives, and tracks the designation only).
    pub world: ApproachSequenceConfig,
    /// The tracker.
    pub tracker: TrackerConfig,
    /// Fraction of the remaining horizontal range driven per step.
    pub step_fraction: f64,
    /// Stop when the horizontal range from the mast head to the target is at most this,
    /// metres.
    pub stop_range_m: f64,
    /// Give up after this many steps.
    pub max_steps: u32,
    /// Relative error of the distance odometry reports per step (standard deviation).
    pub odometry_distance_sigma_rel: f64,
    /// Heading error per step, radians (standard deviation).
    pub odometry_heading_sigma_rad: f64,
    /// Mast pointing error per axis after each re-pointing, radians (standard deviation).
    pub pointing_sigma_rad: f64,
    /// Side of the stereo matching template, pixels (odd).
    pub stereo_template_px: u32,
    /// Largest disparity searched, pixels.
    pub max_disparity_px: u32,
    /// Seed of the odometry and pointing errors (the world has its own).
    pub seed: u64,
}

impl Default for ApproachLoopConfig {
    fn default() -> Self {
        Self {
            world: ApproachSequenceConfig {
                targets: 1,
                relief: Some(ApproachRelief::default()),
                ..ApproachSequenceConfig::default()
            },
            tracker: TrackerConfig::approach(),
            step_fraction: 0.05,
            stop_range_m: 2.2,
            max_steps: 60,
            odometry_distance_sigma_rel: 0.03,
            odometry_heading_sigma_rad: 0.5f64.to_radians(),
            pointing_sigma_rad: 0.3f64.to_radians(),
            stereo_template_px: 15,
            max_disparity_px: 160,
            seed: 7,
        }
    }
}

/// One step of the loop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ApproachStep {
    /// The rover's true pose `[x, y, heading]` when the frame was taken.
    pub true_pose: [f64; 3],
    /// Its odometry estimate.
    pub estimated_pose: [f64; 3],
    /// The target's tracked pixel (`None`: lost).
    pub tracked_px: Option<[f64; 2]>,
    /// Its true pixel.
    pub truth_px: Option<[f64; 2]>,
    /// Range to the target from stereo, metres (camera frame, along the ray).
    pub stereo_range_m: Option<f64>,
    /// True range from the left camera to the target, metres.
    pub true_range_m: f64,
    /// Distance between the goal the rover took from the image (in its body frame) and the
    /// target's true position in that frame, metres (horizontal).
    pub goal_error_m: Option<f64>,
}

/// The loop's outcome.
#[derive(Debug, Clone, Serialize)]
pub struct ApproachRun {
    /// Every step.
    pub steps: Vec<ApproachStep>,
    /// Stopped within the set distance of the target (by its own estimate).
    pub arrived: bool,
    /// True horizontal distance from the mast head to the target when it stopped, metres.
    pub final_distance_m: f64,
    /// Tracked minus true pixel in the last frame, pixels.
    pub final_pixel_error_px: Option<f64>,
    /// Largest tracked-minus-true pixel distance on the way, pixels.
    pub max_pixel_error_px: f64,
    /// Distance between the odometry's position and the truth at the end, metres.
    pub odometry_drift_m: f64,
    /// Largest goal error on the way, metres.
    pub max_goal_error_m: f64,
    /// Captures the rover held still for (a pair it could not use) and took again.
    pub holds: u32,
    /// The first and the last left frames (for the report).
    #[serde(skip)]
    pub first_frame: Option<Image<u8>>,
    /// See [`Self::first_frame`].
    #[serde(skip)]
    pub last_frame: Option<Image<u8>>,
}

/// The target's depth from the stereo pair: the template around `px` in the left image
/// matched along its row in the right one (a point at depth Z sits `f B / Z` pixels to the
/// left there). Returns the depth along the optical axis, metres.
fn stereo_depth(
    matcher: &mut NccMatcher,
    left: &Image<u8>,
    right: &Image<u8>,
    px: [f64; 2],
    config: &ApproachLoopConfig,
    focal_px: f64,
    baseline_m: f64,
) -> Option<f64> {
    let half = config.stereo_template_px / 2;
    let (w, h) = (left.width(), left.height());
    let (u, v) = (px[0].round(), px[1].round());
    if u < f64::from(half) || v < f64::from(half + 2) {
        return None;
    }
    let (u, v) = (u as u32, v as u32);
    if u + half >= w || v + half + 2 >= h {
        return None;
    }
    let side = 2 * half + 1;
    let template = left.view().roi(u - half, v - half, side, side).ok()?;
    matcher.set_template(&template).ok()?;
    // The window: the template's rows (2 px of slack for the calibration) and every column
    // from disparity 0 to the largest.
    let x1 = u + half;
    let x0 = (u - half).saturating_sub(config.max_disparity_px);
    let window = right
        .view()
        .roi(x0, v - half - 2, x1 - x0 + 1, side + 4)
        .ok()?;
    matcher.match_window(&window).ok()?;
    let peak = matcher.peak((half, half))?;
    if peak.score < 0.6 || peak.at_border {
        return None;
    }
    // The template's left column lands at x0 + sub_x in the right image.
    let disparity = f64::from(u - half) - (f64::from(x0) + peak.sub_x);
    (disparity > 0.5).then(|| focal_px * baseline_m / disparity)
}

/// A fault of the navcam pair, for [`run_approach_with_faults`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ApproachFault {
    /// The cameras deliver their previous pair again.
    FrozenCamera,
    /// The pair is lost (the capture fails).
    DroppedFrames,
    /// Something over the target (dust, a shadow, the arm): a grey disc of this radius,
    /// pixels, on it in both images.
    OccludedTarget(f64),
}

/// A fault on the frames `frames` (counted from 0, every capture, retakes included).
#[derive(Debug, Clone, PartialEq)]
pub struct ApproachFaultWindow {
    /// The fault.
    pub fault: ApproachFault,
    /// The captures it spoils.
    pub frames: std::ops::Range<u32>,
}

/// Captures in a row the rover holds for (a lost or frozen pair, a target it cannot see)
/// before it gives up and stops for good.
pub const MAX_HOLDS: u32 = 5;

/// Runs the approach.
pub fn run_approach(config: &ApproachLoopConfig) -> Result<ApproachRun> {
    run_approach_with_faults(config, &[])
}

/// [`run_approach`] with the navcams failing on the captures of `faults`. The rover holds
/// still (no step) on a capture it cannot use, a frozen pair (the same image as the capture
/// before), a lost pair or a target the tracker refuses, and takes the pair again; after
/// [`MAX_HOLDS`] in a row it stops.
pub fn run_approach_with_faults(
    config: &ApproachLoopConfig,
    faults: &[ApproachFaultWindow],
) -> Result<ApproachRun> {
    if !(config.step_fraction > 0.0 && config.step_fraction < 1.0) {
        bail!("step_fraction {} must be in (0, 1)", config.step_fraction);
    }
    if !(config.stop_range_m > 0.5 && config.stop_range_m < config.world.start_range_m) {
        bail!(
            "stop_range_m {} must be between 0.5 m and the start range",
            config.stop_range_m
        );
    }
    if config.stereo_template_px < 5 || config.stereo_template_px.is_multiple_of(2) {
        bail!("stereo_template_px must be odd and at least 5");
    }
    let mut world = ApproachWorld::new(&config.world).context("building the approach world")?;
    let camera = *world.camera();
    let k = camera.intrinsics;
    let mast = *world.mast();
    let head_in_body = Vector3::from(mast.head_in_body_m);
    let target = Point3::from(world.targets_m()[0]);
    let mut rng = SimRng::fork(config.seed, 0xA77A);
    let mut true_pose = [0.0f64; 3];
    let mut est_pose = [0.0f64; 3];
    // The first pointing is exact (the designation image).
    let [mut pan, mut tilt] = world.pointing_at(true_pose, &target);
    let (mut pan_actual, mut tilt_actual) = (pan, tilt);
    let mut tracker = TargetTracker::new(config.tracker).context("the tracker's settings")?;
    let mut matcher = NccMatcher::new();
    let mut steps = Vec::new();
    let mut prediction = TargetPrediction {
        range_m: None,
        warp_from_designation: None,
        motion_px: None,
        surface: Some(if config.world.relief.is_some() {
            Surface::FrontoParallel
        } else {
            Surface::Ground
        }),
    };
    let (mut first_frame, mut last_frame) = (None, None);
    let mut arrived = false;
    let (mut captures, mut holds, mut held) = (0u32, 0u32, 0u32);
    let mut previous: Option<(Image<u8>, Image<u8>)> = None;
    'steps: for n in 0..=config.max_steps {
        let wl = world.world_from_navcam(Navcam::Left, true_pose, pan_actual, tilt_actual)?;
        let wr = world.world_from_navcam(Navcam::Right, true_pose, pan_actual, tilt_actual)?;
        let true_range_m = (target - Point3::from(wl.translation.vector)).norm();
        let (left, right, truth_px, tracked_px) = loop {
            let capture = captures;
            captures += 1;
            let now: Vec<ApproachFault> = faults
                .iter()
                .filter(|w| w.frames.contains(&capture))
                .map(|w| w.fault)
                .collect();
            let taken = if now.contains(&ApproachFault::DroppedFrames) {
                None
            } else {
                let view = world.render(Navcam::Left, &wl, u64::from(capture))?;
                let right_view = world.render(Navcam::Right, &wr, u64::from(capture))?;
                let truth_px = view.targets_px.first().copied().flatten();
                let (mut left, mut right) = (view.image, right_view.image);
                if let (true, Some((l, r))) =
                    (now.contains(&ApproachFault::FrozenCamera), &previous)
                {
                    (left, right) = (l.clone(), r.clone());
                }
                for f in &now {
                    if let ApproachFault::OccludedTarget(radius) = *f {
                        let right_px = right_view.targets_px.first().copied().flatten();
                        for (image, px) in [(&mut left, truth_px), (&mut right, right_px)] {
                            if let Some(px) = px {
                                crate::common::faults::paint_disc(image, px, radius, 110);
                            }
                        }
                    }
                }
                // A real sensor never repeats a frame exactly: the cameras have stopped.
                let frozen = previous.as_ref().is_some_and(|(l, _)| *l == left);
                previous = Some((left.clone(), right.clone()));
                (!frozen).then_some((left, right, truth_px))
            };
            let tracked = match &taken {
                None => None,
                Some((left, _, truth_px)) if n == 0 => {
                    let xy = truth_px.context("the designation is not in the first image")?;
                    tracker.designate(
                        &left.view(),
                        &[TargetSpec {
                            id: 0,
                            xy: (xy[0], xy[1]),
                            bbox: None,
                        }],
                        None,
                    )?;
                    Some(xy)
                }
                Some((left, _, _)) => {
                    let states = tracker.track_predicted(&left.view(), &[prediction])?;
                    states
                        .first()
                        .filter(|s| s.status == TrackStatus::Tracking)
                        .map(|s| [s.centre.0, s.centre.1])
                }
            };
            match (taken, tracked) {
                (Some((left, right, truth_px)), Some(px)) => {
                    held = 0;
                    break (left, right, truth_px, Some(px));
                }
                (taken, _) => {
                    // Hold still and take the pair again: the rover has not moved since the
                    // step the prediction was made for, so it still holds.
                    holds += 1;
                    held += 1;
                    if held > MAX_HOLDS {
                        if let Some((left, _, truth_px)) = taken {
                            steps.push(ApproachStep {
                                true_pose,
                                estimated_pose: est_pose,
                                tracked_px: None,
                                truth_px,
                                stereo_range_m: None,
                                true_range_m,
                                goal_error_m: None,
                            });
                            last_frame = Some(left);
                        }
                        break 'steps;
                    }
                }
            }
        };
        let mut step = ApproachStep {
            true_pose,
            estimated_pose: est_pose,
            tracked_px,
            truth_px,
            stereo_range_m: None,
            true_range_m,
            goal_error_m: None,
        };
        if n == 0 {
            first_frame = Some(left.clone());
        }
        let Some(px) = tracked_px else {
            steps.push(step);
            last_frame = Some(left);
            break;
        };
        let baseline = mast.baseline_m;
        let Some(z) = stereo_depth(&mut matcher, &left, &right, px, config, k.fx, baseline) else {
            steps.push(step);
            last_frame = Some(left);
            break;
        };
        // The target in the left camera, then in the body frame through the commanded mast.
        let p_cam = Point3::new((px[0] - k.cx) / k.fx * z, (px[1] - k.cy) / k.fy * z, z);
        step.stereo_range_m = Some(p_cam.coords.norm());
        let body_from_left = mast.navcams(pan, tilt)?.body_from_left;
        let p_body = body_from_left * p_cam;
        // Its true position in the true body frame, for the goal error.
        let world_from_body = visnav_sim::vehicles::world_from_ground_body(
            true_pose[0],
            true_pose[1],
            0.0,
            true_pose[2],
        );
        let truth_body = world_from_body.inverse() * target;
        step.goal_error_m = Some((p_body.xy() - truth_body.xy()).norm());
        let to_target = p_body.coords - head_in_body;
        let range = to_target.xy().norm();
        steps.push(step);
        last_frame = Some(left);
        if range <= config.stop_range_m {
            arrived = true;
            break;
        }
        if n == config.max_steps {
            break;
        }
        // Turn toward the target and drive.
        let turn = p_body.y.atan2(p_body.x);
        let d = (config.step_fraction * range).min(range - config.stop_range_m);
        est_pose[2] += turn;
        est_pose[0] += d * est_pose[2].cos();
        est_pose[1] += d * est_pose[2].sin();
        true_pose[2] += turn + config.odometry_heading_sigma_rad * rng.normal();
        let d_true = d * (1.0 + config.odometry_distance_sigma_rel * rng.normal());
        true_pose[0] += d_true * true_pose[2].cos();
        true_pose[1] += d_true * true_pose[2].sin();
        // Where the target will be in the new body frame, by the commanded motion.
        let (c, s) = (turn.cos(), turn.sin());
        let rotated = Vector3::new(
            c * p_body.x + s * p_body.y,
            -s * p_body.x + c * p_body.y,
            p_body.z,
        );
        let ahead = rotated - Vector3::new(d, 0.0, 0.0) - head_in_body;
        pan = ahead.y.atan2(ahead.x);
        tilt = (-ahead.z).atan2(ahead.x.hypot(ahead.y));
        pan_actual = pan + config.pointing_sigma_rad * rng.normal();
        tilt_actual = tilt + config.pointing_sigma_rad * rng.normal();
        // The next frame's prediction: the range, and the target's pixel in the camera the
        // commanded mast will point (from the head, at the commanded angles) against this one.
        let next_left = mast.navcams(pan, tilt)?.body_from_left;
        let in_next = next_left.inverse() * Point3::from(ahead + head_in_body);
        prediction.range_m = Some(in_next.coords.norm());
        prediction.motion_px = (in_next.z > 0.1).then(|| {
            (
                k.fx * in_next.x / in_next.z + k.cx - px[0],
                k.fy * in_next.y / in_next.z + k.cy - px[1],
            )
        });
    }
    let last = steps.last().context("the loop took no frame")?;
    let head = visnav_sim::vehicles::world_from_ground_body(
        last.true_pose[0],
        last.true_pose[1],
        0.0,
        last.true_pose[2],
    ) * Point3::from(head_in_body);
    let pixel_error = |s: &ApproachStep| match (s.tracked_px, s.truth_px) {
        (Some(a), Some(b)) => Some((a[0] - b[0]).hypot(a[1] - b[1])),
        _ => None,
    };
    Ok(ApproachRun {
        arrived,
        holds,
        final_distance_m: (target.xy() - head.xy()).norm(),
        final_pixel_error_px: pixel_error(last),
        max_pixel_error_px: steps.iter().filter_map(pixel_error).fold(0.0, f64::max),
        odometry_drift_m: (last.true_pose[0] - last.estimated_pose[0])
            .hypot(last.true_pose[1] - last.estimated_pose[1]),
        max_goal_error_m: steps
            .iter()
            .filter_map(|s| s.goal_error_m)
            .fold(0.0, f64::max),
        steps,
        first_frame,
        last_frame,
    })
}
