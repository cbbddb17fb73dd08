//! The lander mission's lander and rover over a real Zenoh transport on loopback, on the
//! simulator: the rover follows its path on the lander's fixes, stops within 1 s when the
//! lander goes down, and resumes when it comes back.
#![cfg(feature = "zenoh")]
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test helpers outside #[test] functions"
)]

use nalgebra::{Vector2, Vector3};
use std::time::Duration;
use visnav_bus::transport::{Bus, BusConfig, key};
use visnav_bus::{Actuation, Message, NodeId, PoseFix};
use visnav_control::path::GroundPath;
use visnav_missions::lander::nodes::rover::RoverNode;
use visnav_missions::lander::{
    LanderLocalizer, SensorNoise, SimulatedLander, calibration_with_error,
};
use visnav_pose::constellation::LineConstellation;
use visnav_sim::rng::SimRng;
use visnav_sim::vehicles::rover::{GroundPose, Rover, RoverParams};

#[test]
fn rover_stops_within_a_second_of_the_last_fix_and_resumes_after_the_lander_restarts() {
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let topic = key("lander", "rover1", "fix");
    let rover_bus = Bus::open(&BusConfig::loopback(port, &[]), NodeId(3)).unwrap();
    let mut inbox = rover_bus.subscriber(&topic, 16).unwrap();
    let open_lander = || {
        let bus = Bus::open(&BusConfig::loopback(0, &[port]), NodeId(2)).unwrap();
        let publisher = bus.publisher(&topic).unwrap();
        (bus, publisher)
    };
    let mut lander = Some(open_lander());

    let mut sim = SimulatedLander::new(SensorNoise::On).unwrap();
    sim.set_brightness_for_range(3.0).unwrap();
    let rig = calibration_with_error(sim.true_rig(), 5).unwrap();
    let mut localizer = LanderLocalizer::new(&rig, LineConstellation::micro_rosa_2()).unwrap();
    let start = GroundPose {
        x_m: 3.0,
        y_m: -0.3,
        heading: 0.0,
    };
    let params = RoverParams {
        slip: 0.1,
        ..Default::default()
    };
    let mut rover = Rover::new(params, start).unwrap();
    let path = GroundPath::new(
        vec![
            Vector2::new(3.0, -0.3),
            Vector2::new(4.2, -0.3),
            Vector2::new(4.2, 0.5),
        ],
        0.3,
    )
    .unwrap();
    let mut node = RoverNode::new(
        Vector3::new(start.x_m, start.y_m, start.heading),
        sim.world_from_left(),
    )
    .unwrap();
    node.set_path(0, path);

    let mut rng = SimRng::new(9);
    let dt = 0.1;
    let (kill_at, restart_at) = (8.0, 12.0);
    let (mut last_fix_before_kill, mut stopped_at, mut resumed_at) =
        (None::<f64>, None::<f64>, None::<f64>);
    let (mut last_l, mut last_r) = (0i64, 0i64);
    let mut moved_before_kill = 0.0;
    for step in 0..200 {
        let t = step as f64 * dt;
        let now_ns = (t * 1e9).round() as u64;
        if (t - kill_at).abs() < 1e-9 {
            lander = None; // the lander process dies: its session and publisher are gone
        }
        if (t - restart_at).abs() < 1e-9 {
            lander = Some(open_lander());
            std::thread::sleep(Duration::from_millis(300)); // the new session finds the rover
        }
        // The lander fixes the rover at 2 Hz and publishes (the supervisor's 0.8 s staleness
        // limit must exceed the fix period, and stays under issue 6's 1 s).
        if step % 5 == 0
            && let Some((_, publisher)) = lander.as_mut()
        {
            {
                let p = rover.pose();
                sim.place_pose(p.x_m, p.y_m, p.heading);
                if let Ok(m) = sim.measure(&mut localizer, 100 + step) {
                    let fix = m.fix;
                    // The paper's brightness law at the fixed range, for the next cycle.
                    sim.set_brightness_for_range(Vector3::from(fix.position_in_left_m).norm())
                        .unwrap();
                    let msg = PoseFix::lander_line_fix(
                        now_ns,
                        fix.position_in_left_m,
                        fix.heading_in_left,
                        fix.covariance,
                        fix.residual_m,
                    );
                    publisher.send(&Message::PoseFix(msg)).unwrap();
                    if t < kill_at {
                        last_fix_before_kill = Some(t);
                    }
                    // Deliver it within this step (the sim clock waits for the network).
                    let deadline = std::time::Instant::now() + Duration::from_secs(3);
                    while std::time::Instant::now() < deadline {
                        if let Some(e) = inbox.recv_timeout(Duration::from_millis(100)).unwrap()
                            && let Message::PoseFix(f) = e.message
                        {
                            node.on_fix(&f);
                            break;
                        }
                    }
                }
            }
        }
        let cmd = node.step(now_ns);
        let (v, w) = match cmd.actuation {
            Actuation::Drive {
                forward_m_per_s,
                yaw_rate_rad_per_s,
            } => (forward_m_per_s, yaw_rate_rad_per_s),
            _ => (0.0, 0.0),
        };
        if last_fix_before_kill.is_some_and(|l| t > l)
            && lander.is_none()
            && v == 0.0
            && stopped_at.is_none()
        {
            stopped_at = Some(t);
        }
        if t < kill_at && t > 1.0 {
            assert!(
                v > 0.0,
                "the rover stopped at {t} s while the lander was up"
            );
        }
        if t > restart_at && v > 0.0 && resumed_at.is_none() {
            resumed_at = Some(t);
        }
        let half = 0.5 * params.track_width_m * w;
        let before = rover.pose();
        let s = rover.step(v - half, v + half, dt, &mut rng);
        if t < kill_at {
            let after = rover.pose();
            moved_before_kill += (after.x_m - before.x_m).hypot(after.y_m - before.y_m);
        }
        let (dl, dr) = (
            (s.left_ticks - last_l) as f64 * params.metres_per_tick,
            (s.right_ticks - last_r) as f64 * params.metres_per_tick,
        );
        (last_l, last_r) = (s.left_ticks, s.right_ticks);
        node.on_odometry(0.5 * (dl + dr), s.gyro_rad_s * dt);
    }
    let last = last_fix_before_kill.expect("fixes before the kill");
    let stopped = stopped_at.expect("stopped after the lander died");
    assert!(
        stopped - last <= 1.0,
        "stopped {} s after the last fix",
        stopped - last
    );
    assert!(
        moved_before_kill > 0.5,
        "drove {moved_before_kill} m before the kill"
    );
    let resumed = resumed_at.expect("resumed after the lander restarted");
    assert!(
        resumed - restart_at <= 1.5,
        "resumed {} s after the restart",
        resumed - restart_at
    );
    assert_eq!(inbox.stats().rejected(), 0);
    assert!(node.fixes_used >= 24, "{} fixes used", node.fixes_used);
    let p = rover.pose();
    let err = (node.estimate().xy() - Vector2::new(p.x_m, p.y_m)).norm();
    assert!(err < 0.08, "final estimate off by {err} m");
}
