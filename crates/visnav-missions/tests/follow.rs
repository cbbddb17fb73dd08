//! The follow mission on the simulator: the paper's tables (initial estimates at 70 and
//! 100 cm and -30..30 deg, final positions, camera against ultrasonic) and the moving-leader
//! closed loop with the paper's drive logic and with the continuous pursuit.
//!
//! The paper (APPSTACLE rover follower) measured initial-estimate errors under 3.5 cm and
//! 2.9 deg, final positions under 0.7 cm, and following errors under 4 cm and 3 deg. The
//! bounds below sit just above what this simulator measured (seeds 11 and 21), so that a
//! regression shows.
#![allow(clippy::unwrap_used, reason = "test")]

use visnav_control::follow::{DriveFeedback, StepFollowerConfig};
use visnav_missions::follow::FollowerConfig;
use visnav_missions::follow::experiment::{StaticTable, moving_leader, static_table};
use visnav_sim::scenario::FollowScenario;

fn table(feedback: DriveFeedback) -> StaticTable {
    let steps = StepFollowerConfig {
        feedback,
        ..StepFollowerConfig::default()
    };
    let t = static_table(&[0.7, 1.0], &[-30.0, -15.0, 0.0, 15.0, 30.0], steps, 11).unwrap();
    for p in &t.placements {
        eprintln!("{feedback:?} {}", serde_json::to_string(p).unwrap());
    }
    eprintln!(
        "{feedback:?} max: initial {:.4} m {:.3} deg, final {:.4} m {:.3} deg, at the stop camera {:.4} m, ultrasonic {:.4} m, completed {}/{}",
        t.max_initial_distance_error_m,
        t.max_initial_angle_error_deg,
        t.max_final_distance_error_m,
        t.max_final_heading_error_deg,
        t.max_final_camera_error_m,
        t.max_final_ultrasonic_error_m,
        t.completed,
        t.placements.len()
    );
    assert_eq!(t.completed, t.placements.len());
    t
}

#[test]
fn paper_tables_static_leader() {
    // The paper's logic: the drive is measured once and driven on the encoders, which do not
    // see the scenario's 5 % wheel slip.
    let paper = table(DriveFeedback::Odometry);
    // Measured 0.53 mm and 0.164 deg (mean of 5 frames; the median gives the same).
    assert!(paper.max_initial_distance_error_m < 0.0008);
    assert!(paper.max_initial_angle_error_deg < 0.2);
    // Measured 2.95 cm: slip shortens a drive driven blind.
    assert!(paper.max_final_distance_error_m < 0.032);
    assert!(paper.max_final_heading_error_deg < 0.6);
    // Ours: the camera and the ranger (median of 3) keep measuring during the drive.
    // Measured 0.26 cm (the paper reports under 0.7 cm).
    let ours = table(DriveFeedback::Camera);
    assert!(ours.max_final_distance_error_m < 0.003);
    assert!(ours.max_final_distance_error_m < 0.2 * paper.max_final_distance_error_m);
    // Measured 0.53 deg: gyro bias and noise over the rotation.
    assert!(ours.max_final_heading_error_deg < 0.6);
    // Camera against ultrasonic where the drive stopped: the camera's distance to the marker
    // is good to 0.4 mm; the ranger (3 mm noise) returns the nearest part of the leader's
    // back, up to 3.7 cm nearer than the marker when the leader is turned 30 deg.
    assert!(ours.max_final_camera_error_m < 0.0006);
    assert!(ours.max_final_ultrasonic_error_m < 0.042);
    assert!(ours.max_final_ultrasonic_error_m > 10.0 * ours.max_final_camera_error_m);
}

#[test]
fn moving_leader_pursuit_and_paper_steps() {
    let pursuit = moving_leader(FollowScenario::default(), FollowerConfig::default(), 21).unwrap();
    eprintln!(
        "pursuit {}",
        serde_json::to_string(&pursuit.figures).unwrap()
    );
    let steps = moving_leader(FollowScenario::default(), FollowerConfig::paper(), 21).unwrap();
    eprintln!("steps {}", serde_json::to_string(&steps.figures).unwrap());
    let p = &pursuit.figures;
    // Measured: path error 2.97 cm RMS, 4.36 cm at most; distance kept to 0.58 cm RMS
    // (0.7 m stand-off); the marker in view in every frame; the gap never under 0.69 m.
    assert!(p.path_error_rms_m < 0.033, "{p:?}");
    assert!(p.path_error_max_m < 0.048, "{p:?}");
    assert!(p.distance_error_rms_m < 0.007, "{p:?}");
    assert_eq!(p.frames_seen, p.frames);
    assert!(p.min_gap_m > 0.6, "{p:?}");
    assert!(!p.ended_lost);
    // The paper's stop-and-go steps behind the same leader: 8.9 cm RMS off its trail, the
    // distance swinging 0.44 m RMS around the 0.40 m stop, and never touching it.
    let s = &steps.figures;
    assert!(s.path_error_rms_m > 2.0 * p.path_error_rms_m, "{s:?}");
    assert!(s.min_gap_m > 0.3, "{s:?}");
}

#[test]
fn a_lost_marker_is_searched_for_toward_where_it_was_then_the_follower_stops() {
    use visnav_missions::follow::experiment::static_scenario;
    use visnav_missions::follow::{
        FollowVehicle, Follower, FollowerMode, LeaderSensor, LeaderSensorConfig, SimulatedFollow,
        Telemetry,
    };
    // The leader 0.8 m ahead, a little to the left (the marker seen at a positive bearing).
    let mut scenario = static_scenario(0.8, 0.0, 4).unwrap();
    if let visnav_sim::scenario::Mission::Follow(f) = &mut scenario.mission {
        f.leader_start.y_m = 0.1;
    }
    let mut sim = SimulatedFollow::new(&scenario).unwrap();
    let sensor = LeaderSensor::new(*sim.camera(), LeaderSensorConfig::default()).unwrap();
    let config = FollowerConfig::default();
    let mut follower = Follower::new(sensor, config).unwrap();
    let mut time_ns = 0;
    for _ in 0..10 {
        let frame = sim.next_frame().unwrap().unwrap();
        let telemetry = sim.telemetry().unwrap();
        time_ns = frame.time_ns;
        let out = follower
            .on_frame(&frame.image.view(), time_ns, &telemetry)
            .unwrap();
        assert_eq!(out.mode, FollowerMode::Following);
    }
    // The marker disappears (an empty frame); the vehicle turns as commanded.
    let blank = visnav_image::Image::from_vec(640, 480, 1, vec![90u8; 640 * 480]).unwrap();
    let mut yaw = 0.0;
    let (mut searched_s, mut lost_at_s) = (0.0, None);
    for k in 0..200 {
        time_ns += 50_000_000;
        let telemetry = Telemetry {
            time_ns,
            gyro_rad_s: Some(yaw),
            odometry_m: Some(0.0),
            ultrasonic_m: None,
            alive: true,
        };
        let out = follower
            .on_frame(&blank.view(), time_ns, &telemetry)
            .unwrap();
        match out.mode {
            FollowerMode::Searching { .. } => {
                // Toward where it was last seen: left, counter-clockwise.
                assert!(out.command.yaw_rate_rad_s > 0.0, "{out:?}");
                assert_eq!(out.command.forward_m_s, 0.0);
                searched_s += 0.05;
            }
            FollowerMode::Lost => {
                assert_eq!(out.command, visnav_control::follow::DriveCommand::STOP);
                lost_at_s.get_or_insert(f64::from(k) * 0.05);
            }
            FollowerMode::Following => assert!(lost_at_s.is_none() && searched_s == 0.0),
            other => panic!("{other:?}"),
        }
        yaw = out.command.yaw_rate_rad_s;
    }
    // Lost after 0.5 s, then 90 deg at 0.4 rad/s (3.9 s), then stopped for good.
    let lost_at = lost_at_s.expect("the follower never gave up");
    eprintln!("searched {searched_s:.2} s, stopped at {lost_at:.2} s");
    assert!((3.5..4.5).contains(&searched_s), "searched {searched_s} s");
    assert!((4.0..5.0).contains(&lost_at), "lost at {lost_at} s");
    let _ = sim.drive(visnav_control::follow::DriveCommand::STOP);
}

/// Issue 16: the frame clock jumps back 5 s and the marker is gone. Before, the track fused
/// "in the future" read as fresh for the 5 s, and the pursuit drove on toward it.
#[test]
fn a_frame_clock_that_jumps_back_does_not_keep_a_stale_track_fresh() {
    use visnav_missions::follow::experiment::static_scenario;
    use visnav_missions::follow::{
        FollowVehicle, Follower, FollowerMode, LeaderSensor, LeaderSensorConfig, SimulatedFollow,
        Telemetry,
    };
    let scenario = static_scenario(0.8, 0.0, 4).unwrap();
    let mut sim = SimulatedFollow::new(&scenario).unwrap();
    let sensor = LeaderSensor::new(*sim.camera(), LeaderSensorConfig::default()).unwrap();
    let mut follower = Follower::new(sensor, FollowerConfig::default()).unwrap();
    let offset = 10_000_000_000u64;
    let mut time_ns = 0;
    for _ in 0..10 {
        let frame = sim.next_frame().unwrap().unwrap();
        let telemetry = sim.telemetry().unwrap();
        time_ns = offset + frame.time_ns;
        let t = Telemetry {
            time_ns,
            ..telemetry
        };
        let out = follower.on_frame(&frame.image.view(), time_ns, &t).unwrap();
        assert_eq!(out.mode, FollowerMode::Following);
    }
    let blank = visnav_image::Image::from_vec(640, 480, 1, vec![90u8; 640 * 480]).unwrap();
    let mut back = time_ns - 5_000_000_000;
    for _ in 0..40 {
        back += 50_000_000;
        let telemetry = Telemetry {
            time_ns: back,
            gyro_rad_s: Some(0.0),
            odometry_m: Some(0.0),
            ultrasonic_m: None,
            alive: true,
        };
        let out = follower.on_frame(&blank.view(), back, &telemetry).unwrap();
        assert_eq!(out.command.forward_m_s, 0.0, "{out:?}");
        assert_ne!(out.mode, FollowerMode::Following, "{out:?}");
    }
    let _ = sim.drive(visnav_control::follow::DriveCommand::STOP);
}
