//! The rover drives a path on the simulator's kinematics with slip; its EKF fuses wheel
//! odometry and gyro with lander fixes, and the supervisor stops it when the fixes stop.
#![allow(clippy::unwrap_used, reason = "test helpers outside #[test] functions")]

use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};
use visnav_control::ekf::{EkfConfig, GroundFix, RoverEkf};
use visnav_control::path::GroundPath;
use visnav_control::supervisor::{Mode, SafeReason, Supervisor, SupervisorConfig};
use visnav_sim::rng::SimRng;
use visnav_sim::vehicles::rover::{GroundPose, Rover, RoverParams};

struct Run {
    /// Final true position error of the EKF and of odometry alone, metres.
    ekf_error_m: f64,
    odometry_error_m: f64,
    /// Time the supervisor entered safe mode after fixes stopped, s (None: never).
    stop_delay_s: Option<f64>,
    resumed: bool,
    max_ekf_error_m: f64,
}

/// Drives 40 s (dt 0.1 s); lander fixes (5 mm noise) every 1 s except between 20 s and 25 s.
fn run(slip: f64, seed: u64) -> Run {
    let mut rng = SimRng::new(seed);
    let params = RoverParams {
        slip,
        ..Default::default()
    };
    let mut rover = Rover::new(params, GroundPose::default()).unwrap();
    let path = GroundPath::new(
        vec![
            Vector2::new(0.0, 0.0),
            Vector2::new(2.0, 0.0),
            Vector2::new(2.0, 2.0),
        ],
        0.3,
    )
    .unwrap();
    let mut ekf = RoverEkf::new(
        EkfConfig::default(),
        Vector3::zeros(),
        Matrix3::identity() * 1e-4,
    )
    .unwrap();
    let mut odo = Vector3::<f64>::zeros();
    let mut sup = Supervisor::new(SupervisorConfig::default());
    let (mut last_l, mut last_r) = (0i64, 0i64);
    let dt = 0.1;
    let (mut stop_delay_s, mut resumed, mut max_err) = (None, false, 0.0f64);
    let mut was_safe_in_gap = false;
    for step in 0..400 {
        let t = step as f64 * dt;
        let now_ns = (t * 1e9) as u64;
        // Fixes from the lander: 1 Hz, except a 5 s outage (the lander is down).
        let in_outage = (20.0..25.0).contains(&t);
        if step % 10 == 0 && !in_outage {
            let p = rover.pose();
            let fix = GroundFix {
                position_m: Vector2::new(
                    p.x_m + 0.005 * rng.normal(),
                    p.y_m + 0.005 * rng.normal(),
                ),
                position_cov: Matrix2::identity() * 0.005f64.powi(2),
                heading: Some((p.heading + 0.01 * rng.normal(), 0.01f64.powi(2))),
            };
            ekf.update(&fix).unwrap();
            sup.fix_received(now_ns);
        }
        let est = ekf.state();
        let at = path.locate(est.xy());
        let mode = sup.evaluate(now_ns, at.cross_track_m, path.off_track_margin_m);
        if (19.0..25.0).contains(&t)
            && matches!(mode, Mode::Safe(SafeReason::StaleFix { .. }))
            && stop_delay_s.is_none()
        {
            stop_delay_s = Some(t - 19.0); // the last fix before the outage was at 19 s
            was_safe_in_gap = true;
        }
        if was_safe_in_gap && t >= 25.0 && mode == Mode::Drive {
            resumed = true;
        }
        // Pure pursuit on the estimate, 0.15 m/s, while driving.
        let (vl, vr) = if mode == Mode::Drive && at.remaining_m > 0.05 {
            let seg = path.waypoints()[at.segment + 1] - path.waypoints()[at.segment];
            let ahead = est.xy() + seg.normalize() * 0.3;
            let nearest = {
                let q = path.locate(ahead);
                let w = path.waypoints();
                let d = w[q.segment + 1] - w[q.segment];
                let t = ((ahead - w[q.segment]).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
                w[q.segment] + d * t
            };
            let target = nearest - est.xy();
            let err = (target.y.atan2(target.x) - est.z + std::f64::consts::PI)
                .rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            let w = params.track_width_m;
            (0.15 - err * w, 0.15 + err * w)
        } else {
            (0.0, 0.0)
        };
        let s = rover.step(vl, vr, dt, &mut rng);
        // Odometry increments from the encoders (which do not see slip) and the gyro.
        let (dl, dr) = (
            (s.left_ticks - last_l) as f64 * params.metres_per_tick,
            (s.right_ticks - last_r) as f64 * params.metres_per_tick,
        );
        (last_l, last_r) = (s.left_ticks, s.right_ticks);
        let ds = 0.5 * (dl + dr);
        let dh = s.gyro_rad_s * dt;
        ekf.predict(ds, dh).unwrap();
        let h = odo.z + 0.5 * dh;
        odo += Vector3::new(ds * h.cos(), ds * h.sin(), dh);
        let p = rover.pose();
        max_err = max_err.max((ekf.state().xy() - Vector2::new(p.x_m, p.y_m)).norm());
    }
    let p = rover.pose();
    let truth = Vector2::new(p.x_m, p.y_m);
    Run {
        ekf_error_m: (ekf.state().xy() - truth).norm(),
        odometry_error_m: (odo.xy() - truth).norm(),
        stop_delay_s,
        resumed,
        max_ekf_error_m: max_err,
    }
}

#[test]
fn fixes_keep_the_estimate_where_odometry_alone_drifts() {
    let r = run(0.2, 1);
    eprintln!(
        "ekf {} (max {}), odometry {}",
        r.ekf_error_m, r.max_ekf_error_m, r.odometry_error_m
    );
    // 20 % slip: odometry alone overestimates travel by a quarter and drifts by decimetres.
    assert!(
        r.odometry_error_m > 0.15,
        "odometry error {}",
        r.odometry_error_m
    );
    // With 1 Hz fixes of 5 mm the EKF stays within a few centimetres (at most one second of
    // slip, 0.15 m/s x 20 % = 3 cm, between fixes).
    assert!(r.ekf_error_m < 0.04, "EKF error {}", r.ekf_error_m);
    assert!(
        r.max_ekf_error_m < 0.06,
        "EKF max error {}",
        r.max_ekf_error_m
    );
}

#[test]
fn stale_fixes_stop_the_rover_within_one_second_and_fresh_ones_resume_it() {
    let r = run(0.1, 2);
    eprintln!("stop delay {:?}, resumed {}", r.stop_delay_s, r.resumed);
    let delay = r.stop_delay_s.expect("entered safe mode during the outage");
    assert!(delay <= 1.0, "stopped {delay} s after the last fix");
    assert!(r.resumed, "did not resume after the fixes returned");
}

#[test]
fn leaving_the_margin_is_safe_mode_and_outliers_are_refused() {
    let path = GroundPath::new(vec![Vector2::new(0.0, 0.0), Vector2::new(5.0, 0.0)], 0.3).unwrap();
    let mut sup = Supervisor::new(SupervisorConfig::default());
    assert_eq!(sup.evaluate(0, 0.0, 0.3), Mode::Safe(SafeReason::NoFix));
    sup.fix_received(1_000);
    assert_eq!(
        sup.evaluate(
            2_000,
            path.locate(Vector2::new(2.0, 0.1)).cross_track_m,
            0.3
        ),
        Mode::Drive
    );
    let off = path.locate(Vector2::new(2.0, 0.5)).cross_track_m;
    assert!(matches!(
        sup.evaluate(3_000, off, 0.3),
        Mode::Safe(SafeReason::OffTrack { .. })
    ));
    assert_eq!(sup.safe_entries, 1);
    let mut ekf = RoverEkf::new(
        EkfConfig::default(),
        Vector3::zeros(),
        Matrix3::identity() * 1e-4,
    )
    .unwrap();
    let wild = GroundFix {
        position_m: Vector2::new(3.0, 0.0),
        position_cov: Matrix2::identity() * 1e-4,
        heading: None,
    };
    assert!(ekf.update(&wild).is_err());
    assert_eq!(ekf.state(), Vector3::zeros());
    let nan = GroundFix {
        position_m: Vector2::new(f64::NAN, 0.0),
        ..wild
    };
    assert!(ekf.update(&nan).is_err());
    assert!(ekf.predict(f64::INFINITY, 0.0).is_err());
}

#[test]
fn an_obstacle_close_ahead_is_safe_mode_until_it_clears() {
    let mut sup = Supervisor::new(SupervisorConfig::default());
    sup.fix_received(0);
    sup.hazard_range(Some(1.0));
    assert_eq!(sup.evaluate(1_000, 0.0, 0.3), Mode::Drive);
    sup.hazard_range(Some(0.2));
    assert_eq!(
        sup.evaluate(2_000, 0.0, 0.3),
        Mode::Safe(SafeReason::Hazard { range_m: 0.2 })
    );
    // A sensor that cannot tell (NaN) counts as an obstacle at zero range.
    sup.hazard_range(Some(f64::NAN));
    assert_eq!(
        sup.evaluate(3_000, 0.0, 0.3),
        Mode::Safe(SafeReason::Hazard { range_m: 0.0 })
    );
    sup.hazard_range(None);
    assert_eq!(sup.evaluate(4_000, 0.0, 0.3), Mode::Drive);
    assert_eq!(sup.safe_entries, 1);
}

/// Clock jumps (issue 16). Fixes at 2 Hz until 10 s, then the rover's clock jumps. Before this
/// test the supervisor kept the newest fix time as a maximum and read a fix from the future as
/// 0 s old: after a 5 s jump back with the fixes stopped, it drove on for 5 s.
#[test]
fn a_clock_jump_holds_the_rover_until_fixes_on_the_new_time_line() {
    let s = 1_000_000_000u64;
    let tick = s / 10;
    let fixes_until = |sup: &mut Supervisor, end: u64| {
        let mut t = s / 2;
        while t <= end {
            sup.fix_received(t);
            assert_eq!(sup.evaluate(t, 0.0, 0.3), Mode::Drive);
            t += s / 2;
        }
    };
    // Back 5 s, and no fix after: held on the first evaluation, for as long as it lasts.
    let mut sup = Supervisor::new(SupervisorConfig::default());
    fixes_until(&mut sup, 10 * s);
    for k in 1..=60 {
        let now = 5 * s + k * tick;
        assert!(
            matches!(
                sup.evaluate(now, 0.0, 0.3),
                Mode::Safe(SafeReason::ClockJump { .. })
            ),
            "drove at {now} ns, 5 s after the clock went back"
        );
    }
    // Fixes stamped on the new time line: the first one is fresh, and the rover drives.
    sup.fix_received(11 * s + tick);
    assert_eq!(sup.evaluate(11 * s + 2 * tick, 0.0, 0.3), Mode::Drive);
    // And it still stops 0.8 s after the last of them.
    assert!(matches!(
        sup.evaluate(12 * s, 0.0, 0.3),
        Mode::Safe(SafeReason::StaleFix { .. })
    ));

    // Back by less than the limit, fixes going on: a fix reordered on the way does not make
    // the newest older, and the rover keeps driving.
    let mut sup = Supervisor::new(SupervisorConfig::default());
    fixes_until(&mut sup, 10 * s);
    sup.fix_received(9 * s);
    assert_eq!(sup.evaluate(10 * s + tick, 0.0, 0.3), Mode::Drive);

    // Forward 10 s: every fix looks old, so it holds until one on the new time line arrives.
    let mut sup = Supervisor::new(SupervisorConfig::default());
    fixes_until(&mut sup, 10 * s);
    assert!(matches!(
        sup.evaluate(20 * s, 0.0, 0.3),
        Mode::Safe(SafeReason::StaleFix { .. })
    ));
    sup.fix_received(20 * s + tick);
    assert_eq!(sup.evaluate(20 * s + 2 * tick, 0.0, 0.3), Mode::Drive);
}
