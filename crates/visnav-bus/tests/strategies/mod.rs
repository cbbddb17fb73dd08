//! proptest strategies for every message kind: arbitrary valid messages.

use proptest::prelude::*;
use visnav_bus::*;
use visnav_io::markerboard::{Brightness, Command, Pattern};

/// Any finite real, from tiny to huge, both signs, zero included.
pub fn real() -> impl Strategy<Value = f64> {
    prop_oneof![
        prop::num::f64::NORMAL,
        prop::num::f64::SUBNORMAL,
        Just(0.0),
        Just(-0.0),
        -1e3..1e3f64,
    ]
}

pub fn non_negative() -> impl Strategy<Value = f64> {
    real().prop_map(f64::abs)
}

pub fn positive() -> impl Strategy<Value = f64> {
    prop_oneof![
        1e-9..1e6f64,
        prop::num::f64::POSITIVE.prop_filter("finite", |x| x.is_finite())
    ]
}

pub fn reals<const N: usize>() -> impl Strategy<Value = [f64; N]> {
    prop::array::uniform(real())
}

/// A unit vector of N components: a random direction, normalised.
pub fn unit<const N: usize>() -> impl Strategy<Value = [f64; N]> {
    prop::array::uniform(-1.0..1.0f64)
        .prop_filter("not too short", |v: &[f64; N]| {
            v.iter().map(|x| x * x).sum::<f64>() > 1e-6
        })
        .prop_map(|mut v| {
            let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            v.iter_mut().for_each(|x| *x /= n);
            v
        })
}

pub fn covariance<const N: usize>() -> impl Strategy<Value = [[f64; N]; N]> {
    prop::array::uniform(prop::array::uniform(-1.0..1.0f64)).prop_map(|mut m: [[f64; N]; N]| {
        for (i, row) in m.iter_mut().enumerate() {
            row[i] = row[i].abs();
        }
        m
    })
}

pub fn frame() -> impl Strategy<Value = Frame> {
    prop::sample::select(Frame::ALL)
}

pub fn goal() -> impl Strategy<Value = GoalDesignation> {
    let target = prop_oneof![
        (frame(), reals::<3>())
            .prop_map(|(frame, position_m)| GoalTarget::Position { frame, position_m }),
        (any::<u8>(), any::<u64>(), reals::<2>()).prop_map(
            |(camera_index, image_time_ns, pixel_px)| GoalTarget::Pixel {
                camera_index,
                image_time_ns,
                pixel_px,
            }
        ),
    ];
    (any::<u32>(), any::<u64>(), target, positive()).prop_map(
        |(goal_id, issued_ns, target, arrival_radius_m)| GoalDesignation {
            goal_id,
            issued_ns,
            target,
            arrival_radius_m,
        },
    )
}

pub fn path_with(max_waypoints: usize) -> impl Strategy<Value = Path> {
    let waypoint =
        (reals::<3>(), non_negative()).prop_map(|(position_m, speed_m_per_s)| Waypoint {
            position_m,
            speed_m_per_s,
        });
    (
        any::<u32>(),
        any::<u32>(),
        any::<u64>(),
        frame(),
        positive(),
        prop::collection::vec(waypoint, 1..=max_waypoints),
    )
        .prop_map(
            |(path_id, goal_id, issued_ns, frame, off_track_margin_m, waypoints)| Path {
                path_id,
                goal_id,
                issued_ns,
                frame,
                off_track_margin_m,
                waypoints,
            },
        )
}

pub fn path() -> impl Strategy<Value = Path> {
    path_with(40)
}

pub fn pose_fix() -> impl Strategy<Value = PoseFix> {
    let orientation = prop_oneof![
        unit::<3>().prop_map(|heading_in_reference| Orientation::Heading {
            heading_in_reference
        }),
        unit::<4>().prop_map(|reference_from_body| Orientation::Rotation {
            reference_from_body
        }),
    ];
    (
        prop::sample::select(FixSource::ALL),
        any::<u64>(),
        frame(),
        frame(),
        reals::<3>(),
        orientation,
        covariance::<6>(),
        non_negative(),
    )
        .prop_map(
            |(source, tov, reference, body, position, orientation, covariance, residual_m)| {
                PoseFix {
                    source,
                    time_of_validity_ns: tov,
                    reference,
                    body,
                    position_in_reference_m: position,
                    orientation,
                    covariance,
                    residual_m,
                }
            },
        )
}

pub fn odometry() -> impl Strategy<Value = Odometry> {
    (
        any::<u64>(),
        frame(),
        reals::<3>(),
        reals::<3>(),
        non_negative(),
        covariance::<3>(),
    )
        .prop_map(
            |(tov, body, position, [yaw, speed, rate], distance_m, cov)| Odometry {
                time_of_validity_ns: tov,
                body,
                position_in_odometry_m: position,
                yaw_in_odometry: yaw,
                forward_speed_m_per_s: speed,
                yaw_rate_rad_per_s: rate,
                distance_m,
                covariance_xy_yaw: cov,
            },
        )
}

pub fn board_command() -> impl Strategy<Value = BoardCommand> {
    let command = prop_oneof![
        (0u8..64).prop_map(|b| Command::SetPattern(Pattern::from_bits(b).unwrap())),
        (0u8..64).prop_map(|b| Command::SetInnerBrightness(Brightness::new(b).unwrap())),
        (0u8..64).prop_map(|b| Command::SetOuterBrightness(Brightness::new(b).unwrap())),
    ];
    (
        any::<u64>(),
        prop::collection::vec(command, 1..=MAX_BOARD_COMMANDS),
    )
        .prop_map(|(issued_ns, commands)| BoardCommand {
            issued_ns,
            commands,
        })
}

pub fn tracker_state() -> impl Strategy<Value = TrackerState> {
    (
        any::<u64>(),
        any::<u32>(),
        prop::sample::select(TrackStatus::ALL),
        prop::option::of(reals::<2>()),
        prop::option::of(reals::<3>()),
        -1.0..=1.0f64,
    )
        .prop_map(
            |(tov, target_id, status, pixel_px, position_in_rover_m, score)| TrackerState {
                time_of_validity_ns: tov,
                target_id,
                status,
                pixel_px,
                position_in_rover_m,
                score,
            },
        )
}

pub fn actuator_command() -> impl Strategy<Value = ActuatorCommand> {
    use std::f64::consts::{FRAC_PI_2, PI};
    let actuation = prop_oneof![
        Just(Actuation::Stop),
        (real(), real()).prop_map(|(forward_m_per_s, yaw_rate_rad_per_s)| Actuation::Drive {
            forward_m_per_s,
            yaw_rate_rad_per_s,
        }),
        prop::array::uniform(0.0..=1.0f64).prop_map(|duty| Actuation::Jets { duty }),
        (-PI..=PI, -FRAC_PI_2..=FRAC_PI_2).prop_map(|(pan, tilt)| Actuation::Mast { pan, tilt }),
    ];
    (any::<u64>(), any::<u64>(), actuation).prop_map(|(a, b, actuation)| ActuatorCommand {
        issued_ns: a.min(b),
        expires_ns: a.max(b),
        actuation,
    })
}

/// Printable text of at most `max_bytes` bytes, non-ASCII included.
pub fn text(max_bytes: usize, min_chars: usize) -> impl Strategy<Value = String> {
    prop::string::string_regex(&format!("[a-zA-Z0-9_ .éø°µ-]{{{min_chars},{max_bytes}}}"))
        .unwrap()
        .prop_map(move |mut s| {
            while s.len() > max_bytes {
                s.pop();
            }
            s
        })
        .prop_filter("long enough", move |s| s.chars().count() >= min_chars)
}

pub fn health() -> impl Strategy<Value = Health> {
    (
        any::<u64>(),
        prop::sample::select(NodeState::ALL),
        prop::sample::select(HealthReason::ALL),
        any::<[u64; 5]>(),
        text(MAX_DETAIL_BYTES, 0),
    )
        .prop_map(|(time_ns, state, reason, [s, r, d, j, u], detail)| Health {
            time_ns,
            state,
            reason,
            packets_sent: s,
            packets_received: r,
            packets_dropped: d,
            packets_rejected: j,
            packets_unauthorized: u,
            detail,
        })
}

pub fn telemetry() -> impl Strategy<Value = Telemetry> {
    let value = (text(MAX_TELEMETRY_NAME_BYTES, 1), real())
        .prop_map(|(name, value)| TelemetryValue { name, value });
    (any::<u64>(), prop::collection::vec(value, 0..20))
        .prop_map(|(time_ns, values)| Telemetry { time_ns, values })
}

pub fn range_reading() -> impl Strategy<Value = RangeReading> {
    (
        any::<u64>(),
        frame(),
        prop::option::of(0.0..1.0f64),
        0.0..=std::f64::consts::FRAC_PI_2,
        real(),
    )
        .prop_map(|(tov, body, fraction, half_angle_rad, offset_m)| {
            let max_range_m = 1.5;
            RangeReading {
                time_of_validity_ns: tov,
                body,
                range_m: fraction.map(|f| f * max_range_m),
                max_range_m,
                half_angle_rad,
                offset_m,
            }
        })
}

pub fn rover_status() -> impl Strategy<Value = RoverStatus> {
    (
        (
            any::<u64>(),
            reals::<3>(),
            any::<bool>(),
            prop::option::of(any::<u32>()),
        ),
        (
            prop::option::of(real()),
            prop::option::of(non_negative()),
            reals::<2>(),
            prop::option::of(non_negative()),
        ),
        (any::<u64>(), any::<u64>()),
    )
        .prop_map(
            |(
                (time_ns, estimate_in_world, safe_mode, path_id),
                (cross_track_m, remaining_m, [v, w], hazard_range_m),
                (fixes_used, fixes_refused),
            )| RoverStatus {
                time_ns,
                estimate_in_world,
                safe_mode,
                path_id,
                cross_track_m,
                remaining_m,
                command_forward_m_per_s: v,
                command_yaw_rate_rad_per_s: w,
                hazard_range_m,
                fixes_used,
                fixes_refused,
            },
        )
}

/// Any valid message of any kind.
pub fn message() -> impl Strategy<Value = Message> {
    prop_oneof![
        goal().prop_map(Message::from),
        path().prop_map(Message::from),
        pose_fix().prop_map(Message::from),
        odometry().prop_map(Message::from),
        board_command().prop_map(Message::from),
        tracker_state().prop_map(Message::from),
        actuator_command().prop_map(Message::from),
        health().prop_map(Message::from),
        telemetry().prop_map(Message::from),
        range_reading().prop_map(Message::from),
        rover_status().prop_map(Message::from),
    ]
}
