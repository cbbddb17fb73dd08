//! The simulated rover vehicle as a node: it applies the controller's drive commands to the
//! simulator's differential-drive rover (`visnav_sim::vehicles::rover`, with slip, encoder
//! quantisation and a biased, noisy gyro) and reports wheel odometry, as the rover's motor board
//! would, its local hazard sensor's range to the nearest obstacle ahead, and its true pose for
//! the simulated lander camera and the evaluation.

use crate::lander::topics;
use nalgebra::Vector2;
use visnav_bus::node::{Input, Node, NodeError, Output};
use visnav_bus::{
    Actuation, ActuatorCommand, FixSource, Frame, Message, NodeId, Odometry, Orientation, PoseFix,
    RangeReading,
};
use visnav_sim::rng::SimRng;
use visnav_sim::vehicles::rover::{GroundPose, Rover, RoverParams};

/// The vehicle's period, ns (10 Hz, the rover controller's).
pub const VEHICLE_PERIOD_NS: u64 = 100_000_000;
/// The vehicle's id on the bus (it runs in the rover's process, which sends as the rover).
pub const VEHICLE_ID: NodeId = NodeId(3);
/// The hazard sensor's reach, metres: it reports this when nothing is nearer.
pub const HAZARD_SENSOR_RANGE_M: f64 = 1.0;
/// The hazard sensor's half-angle, radians (a forward-looking rangefinder's cone).
pub const HAZARD_SENSOR_HALF_ANGLE: f64 = 0.26;
/// Where the hazard sensor sits ahead of the rover's centre, metres.
pub const HAZARD_SENSOR_OFFSET_M: f64 = 0.1;

/// The simulated rover.
#[derive(Debug)]
pub struct RoverVehicleNode {
    rover: Rover,
    rng: SimRng,
    command: Option<ActuatorCommand>,
    last_tick_ns: Option<u64>,
    last_ticks: (i64, i64),
    distance_m: f64,
    yaw_m: f64,
    odometry_xy_m: [f64; 2],
    obstacles: Vec<(Vector2<f64>, f64)>,
}

impl RoverVehicleNode {
    /// A rover with `params` at `start`, its noise seeded with `seed`.
    pub fn new(params: RoverParams, start: GroundPose, seed: u64) -> anyhow::Result<Self> {
        Ok(Self {
            rover: Rover::new(params, start)?,
            rng: SimRng::new(seed),
            command: None,
            last_tick_ns: None,
            last_ticks: (0, 0),
            distance_m: 0.0,
            yaw_m: 0.0,
            odometry_xy_m: [0.0; 2],
            obstacles: Vec::new(),
        })
    }

    /// The obstacles its hazard sensor can see: discs `(centre, radius)` on the ground.
    pub fn with_obstacles(mut self, obstacles: Vec<(Vector2<f64>, f64)>) -> Self {
        self.obstacles = obstacles;
        self
    }

    /// The hazard sensor's range to the nearest obstacle edge in its cone (rays every degree),
    /// or [`HAZARD_SENSOR_RANGE_M`].
    pub fn hazard_range_m(&self) -> f64 {
        let p = self.rover.pose();
        let nose = Vector2::new(
            p.x_m + HAZARD_SENSOR_OFFSET_M * p.heading.cos(),
            p.y_m + HAZARD_SENSOR_OFFSET_M * p.heading.sin(),
        );
        let mut best = HAZARD_SENSOR_RANGE_M;
        let steps = (HAZARD_SENSOR_HALF_ANGLE.to_degrees().ceil()) as i32;
        for k in -steps..=steps {
            let a = p.heading + HAZARD_SENSOR_HALF_ANGLE * f64::from(k) / f64::from(steps.max(1));
            let d = Vector2::new(a.cos(), a.sin());
            for (c, r) in &self.obstacles {
                // Ray nose + t d against the circle |x - c| = r: the nearest t >= 0.
                let m = nose - c;
                let b = m.dot(&d);
                let disc = b * b - (m.norm_squared() - r * r);
                if disc < 0.0 {
                    continue;
                }
                let (near, far) = (-b - disc.sqrt(), -b + disc.sqrt());
                let t = if near >= 0.0 {
                    near
                } else if far >= 0.0 {
                    0.0 // the sensor is inside the obstacle
                } else {
                    continue; // behind
                };
                if t < best {
                    best = t;
                }
            }
        }
        best
    }

    /// The true pose.
    pub fn pose(&self) -> GroundPose {
        self.rover.pose()
    }

    fn truth(&self, now_ns: u64) -> PoseFix {
        let p = self.rover.pose();
        let mut covariance = [[0.0; 6]; 6];
        for (i, row) in covariance.iter_mut().enumerate() {
            row[i] = 1e-12;
        }
        PoseFix {
            source: FixSource::GroundTruth,
            time_of_validity_ns: now_ns,
            reference: Frame::World,
            body: Frame::Rover,
            position_in_reference_m: [p.x_m, p.y_m, 0.0],
            orientation: Orientation::Heading {
                heading_in_reference: [p.heading.cos(), p.heading.sin(), 0.0],
            },
            covariance,
            residual_m: 0.0,
        }
    }
}

impl Node for RoverVehicleNode {
    fn name(&self) -> &str {
        "vehicle"
    }

    fn id(&self) -> NodeId {
        VEHICLE_ID
    }

    fn subscriptions(&self) -> Vec<String> {
        vec![topics::COMMAND.into()]
    }

    fn tick_period_ns(&self) -> u64 {
        VEHICLE_PERIOD_NS
    }

    fn handle(
        &mut self,
        now_ns: u64,
        input: &Input,
        out: &mut Vec<Output>,
    ) -> Result<(), NodeError> {
        match input {
            Input::Message {
                message: Message::ActuatorCommand(c),
                ..
            } => {
                self.command = Some(*c);
                Ok(())
            }
            Input::Message { .. } => Ok(()),
            Input::Tick => {
                let dt = self
                    .last_tick_ns
                    .map_or(0.0, |t| now_ns.saturating_sub(t) as f64 * 1e-9);
                self.last_tick_ns = Some(now_ns);
                // A command applies until it expires: a dead controller stops the wheels.
                let (v, w) = match self.command {
                    Some(ActuatorCommand {
                        expires_ns,
                        actuation:
                            Actuation::Drive {
                                forward_m_per_s,
                                yaw_rate_rad_per_s,
                            },
                        ..
                    }) if expires_ns >= now_ns => (forward_m_per_s, yaw_rate_rad_per_s),
                    _ => (0.0, 0.0),
                };
                let params = *self.rover.params();
                let half = 0.5 * params.track_width_m * w;
                let s = self.rover.step(v - half, v + half, dt, &mut self.rng);
                let (dl, dr) = (
                    (s.left_ticks - self.last_ticks.0) as f64 * params.metres_per_tick,
                    (s.right_ticks - self.last_ticks.1) as f64 * params.metres_per_tick,
                );
                self.last_ticks = (s.left_ticks, s.right_ticks);
                let ds = 0.5 * (dl + dr);
                self.distance_m += ds.abs();
                let mid_yaw = self.yaw_m + 0.5 * s.gyro_rad_s * dt;
                self.yaw_m += s.gyro_rad_s * dt;
                self.odometry_xy_m[0] += ds * mid_yaw.cos();
                self.odometry_xy_m[1] += ds * mid_yaw.sin();
                let odometry = Odometry {
                    time_of_validity_ns: now_ns,
                    body: Frame::Rover,
                    position_in_odometry_m: [self.odometry_xy_m[0], self.odometry_xy_m[1], 0.0],
                    yaw_in_odometry: self.yaw_m,
                    forward_speed_m_per_s: if dt > 0.0 { ds / dt } else { 0.0 },
                    yaw_rate_rad_per_s: s.gyro_rad_s,
                    distance_m: self.distance_m,
                    covariance_xy_yaw: [[1e-4, 0.0, 0.0], [0.0, 1e-4, 0.0], [0.0, 0.0, 1e-4]],
                };
                out.push(Output::new(
                    topics::TRUTH,
                    Message::PoseFix(self.truth(now_ns)),
                ));
                out.push(Output::new(topics::ODOMETRY, Message::Odometry(odometry)));
                let range_m = self.hazard_range_m();
                out.push(Output::new(
                    topics::HAZARD,
                    Message::RangeReading(RangeReading {
                        time_of_validity_ns: now_ns,
                        body: Frame::Rover,
                        range_m: (range_m < HAZARD_SENSOR_RANGE_M).then_some(range_m),
                        max_range_m: HAZARD_SENSOR_RANGE_M,
                        half_angle_rad: HAZARD_SENSOR_HALF_ANGLE,
                        offset_m: HAZARD_SENSOR_OFFSET_M,
                    }),
                ));
                Ok(())
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hazard_sensor_sees_the_nearest_edge_in_its_cone() {
        let start = GroundPose {
            x_m: 0.0,
            y_m: 0.0,
            heading: 0.0,
        };
        let v = RoverVehicleNode::new(RoverParams::default(), start, 1)
            .unwrap()
            .with_obstacles(vec![
                (Vector2::new(0.8, 0.0), 0.15), // ahead: 0.8 - 0.1 - 0.15
                (Vector2::new(0.3, 0.6), 0.1),  // off to the side, outside the cone
                (Vector2::new(-0.5, 0.0), 0.2), // behind
            ]);
        assert!(
            (v.hazard_range_m() - 0.55).abs() < 1e-9,
            "{}",
            v.hazard_range_m()
        );
        let clear = RoverVehicleNode::new(RoverParams::default(), start, 1).unwrap();
        assert_eq!(clear.hazard_range_m(), HAZARD_SENSOR_RANGE_M);
    }
}
