//! One canonical instance of every message kind.
//!
//! These are the messages whose packets are committed as golden byte vectors
//! (`tests/golden/messages.txt`); tests, benchmarks and examples of other crates may use them as
//! realistic samples. Changing one changes the golden file.

use visnav_io::markerboard::{Brightness, Pattern, Ring};

use crate::messages::{
    Actuation, ActuatorCommand, BoardCommand, Frame, GoalDesignation, GoalTarget, Health,
    HealthReason, Message, NodeState, Odometry, Path, PoseFix, RangeReading, RoverStatus,
    Telemetry, TelemetryValue, TrackStatus, TrackerState, Waypoint,
};

/// A goal 7.5 m in front of the lander, reached within 0.25 m.
pub fn goal() -> GoalDesignation {
    GoalDesignation {
        goal_id: 7,
        issued_ns: 1_000_000_000,
        target: GoalTarget::Position {
            frame: Frame::Lander,
            position_m: [7.5, -1.25, 0.0],
        },
        arrival_radius_m: 0.25,
    }
}

/// A path of `n` waypoints on a gentle arc, 0.5 m apart, with a 0.4 m off-track margin.
pub fn path_with(n: usize) -> Path {
    let waypoints = (0..n)
        .map(|i| {
            let s = i as f64 * 0.5;
            Waypoint {
                position_m: [1.0 + s, 0.02 * s * s, 0.0],
                speed_m_per_s: 0.05,
            }
        })
        .collect();
    Path {
        path_id: 3,
        goal_id: 7,
        issued_ns: 1_500_000_000,
        frame: Frame::Lander,
        off_track_margin_m: 0.4,
        waypoints,
    }
}

/// The canonical path: four waypoints.
pub fn path() -> Path {
    path_with(4)
}

/// A lander stereo fix of the rover, 5 m away, with the heading along the camera's x axis.
pub fn pose_fix() -> PoseFix {
    let mut covariance = [[0.0; 6]; 6];
    let diagonal = [4e-6, 1e-6, 2.5e-5, 1e-4, 1e-4, 4e-4];
    for (i, row) in covariance.iter_mut().enumerate() {
        for (j, c) in row.iter_mut().enumerate() {
            if i == j {
                *c = diagonal.get(i).copied().unwrap_or(0.0);
            }
        }
    }
    if let Some(c) = covariance.get_mut(0).and_then(|r| r.get_mut(2)) {
        *c = 1.5e-6;
    }
    if let Some(c) = covariance.get_mut(2).and_then(|r| r.get_mut(0)) {
        *c = 1.5e-6;
    }
    PoseFix::lander_line_fix(
        2_000_000_000,
        [0.125, 0.75, 5.0],
        [0.6, 0.0, 0.8],
        covariance,
        0.001,
    )
}

/// Wheel odometry after 2 m of driving.
pub fn odometry() -> Odometry {
    Odometry {
        time_of_validity_ns: 2_100_000_000,
        body: Frame::Rover,
        position_in_odometry_m: [2.0, 0.125, 0.0],
        yaw_in_odometry: 0.0625,
        forward_speed_m_per_s: 0.05,
        yaw_rate_rad_per_s: -0.01,
        distance_m: 2.0,
        covariance_xy_yaw: [[1e-4, 0.0, 0.0], [0.0, 1e-4, 0.0], [0.0, 0.0, 1e-3]],
    }
}

/// Light the three outer LEDs at brightness 40, inner dark.
pub fn board_command() -> BoardCommand {
    BoardCommand::pattern_with_brightness(
        2_200_000_000,
        Pattern::on_ring(Ring::Outer, [true, true, true]),
        Brightness::saturating(40),
        Brightness::ZERO,
    )
}

/// A target tracked at pixel (320.5, 240.25), 9.5 m ahead of the rover.
pub fn tracker_state() -> TrackerState {
    TrackerState {
        time_of_validity_ns: 2_300_000_000,
        target_id: 11,
        status: TrackStatus::Tracking,
        pixel_px: Some([320.5, 240.25]),
        position_in_rover_m: Some([9.5, 0.5, -1.0]),
        score: 0.875,
    }
}

/// Drive at 5 cm/s with a slight left turn, for 0.2 s.
pub fn actuator_command() -> ActuatorCommand {
    ActuatorCommand {
        issued_ns: 2_400_000_000,
        expires_ns: 2_600_000_000,
        actuation: Actuation::Drive {
            forward_m_per_s: 0.05,
            yaw_rate_rad_per_s: 0.02,
        },
    }
}

/// A rover in safe mode because the fixes went stale.
pub fn health() -> Health {
    Health {
        time_ns: 2_500_000_000,
        state: NodeState::SafeMode,
        reason: HealthReason::StaleFix,
        packets_sent: 120,
        packets_received: 118,
        packets_dropped: 1,
        packets_rejected: 2,
        packets_unauthorized: 3,
        detail: "last fix 1.2 s old".to_owned(),
    }
}

/// Two telemetry values.
pub fn telemetry() -> Telemetry {
    Telemetry {
        time_ns: 2_600_000_000,
        values: vec![
            TelemetryValue {
                name: "battery_v".to_owned(),
                value: 28.5,
            },
            TelemetryValue {
                name: "fix_rate_hz".to_owned(),
                value: 2.0,
            },
        ],
    }
}

/// The rover's hazard sensor sees a rock 0.55 m ahead.
pub fn range_reading() -> RangeReading {
    RangeReading {
        time_of_validity_ns: 3_100_000_000,
        body: Frame::Rover,
        range_m: Some(0.55),
        max_range_m: 1.0,
        half_angle_rad: 0.25,
        offset_m: 0.125,
    }
}

/// The rover driving along path 3, 0.0625 m left of it.
pub fn rover_status() -> RoverStatus {
    RoverStatus {
        time_ns: 3_200_000_000,
        estimate_in_world: [4.5, -0.25, 0.125],
        safe_mode: false,
        path_id: Some(3),
        cross_track_m: Some(0.0625),
        remaining_m: Some(2.75),
        command_forward_m_per_s: 0.15,
        command_yaw_rate_rad_per_s: -0.046875,
        hazard_range_m: None,
        fixes_used: 17,
        fixes_refused: 1,
    }
}

/// One canonical message of every kind, in [`crate::MessageKind::ALL`] order.
pub fn all() -> Vec<Message> {
    vec![
        goal().into(),
        path().into(),
        pose_fix().into(),
        odometry().into(),
        board_command().into(),
        tracker_state().into(),
        actuator_command().into(),
        health().into(),
        telemetry().into(),
        range_reading().into(),
        rover_status().into(),
    ]
}
