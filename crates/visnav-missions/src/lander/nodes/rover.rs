//! The lander mission's rover node: follows its path by fusing the lander's fixes with wheel
//! odometry (`visnav_control::ekf`), and stops and reports (safe mode) when fixes are stale, it
//! leaves the path's off-track margin, or its hazard sensor sees an obstacle close ahead
//! (`visnav_control::supervisor`).

use crate::lander::topics;
use nalgebra::{Isometry3, Matrix2, Matrix3, Point3, Vector2, Vector3};
use visnav_bus::node::{Input, Node, NodeError, NodeStatus, Output};
use visnav_bus::{
    Actuation, ActuatorCommand, HealthReason, Message, NodeId, NodeState, Odometry, Orientation,
    Path, PoseFix, RoverStatus,
};
use visnav_control::ekf::{EkfConfig, GroundFix, RoverEkf};
use visnav_control::guidance::{PurePursuit, PurePursuitConfig};
use visnav_control::path::GroundPath;
use visnav_control::supervisor::{Mode, SafeReason, Supervisor, SupervisorConfig};

/// How long a drive command holds before the rover stops on its own, ns.
pub const COMMAND_LIFETIME_NS: u64 = 200_000_000;
/// The rover controller's period, ns (10 Hz).
pub const ROVER_PERIOD_NS: u64 = 100_000_000;
/// The rover node's id on the bus.
pub const ROVER_ID: NodeId = NodeId(3);

/// The rover node.
#[derive(Debug)]
pub struct RoverNode {
    ekf: RoverEkf,
    supervisor: Supervisor,
    pursuit: PurePursuit,
    path: Option<(u32, GroundPath)>,
    world_from_left: Isometry3<f64>,
    speed_m_s: f64,
    /// Fixes refused (outside the gate or invalid).
    pub fixes_refused: u64,
    /// Fixes used.
    pub fixes_used: u64,
    last_odometry: Option<(f64, f64)>,
}

impl RoverNode {
    /// A rover starting at `[x, y, heading]` (world frame), waiting for its path; fixes arrive
    /// in the lander's left camera frame, mounted at `world_from_left`.
    pub fn new(start: Vector3<f64>, world_from_left: Isometry3<f64>) -> anyhow::Result<Self> {
        Ok(Self {
            ekf: RoverEkf::new(
                EkfConfig::default(),
                start,
                Matrix3::from_diagonal(&Vector3::new(0.05, 0.05, 0.05)),
            )?,
            supervisor: Supervisor::new(SupervisorConfig::default()),
            pursuit: PurePursuit::new(PurePursuitConfig::default())?,
            path: None,
            world_from_left,
            speed_m_s: 0.15,
            fixes_refused: 0,
            fixes_used: 0,
            last_odometry: None,
        })
    }

    /// Follow `path` from now on (`path_id` 0 in tests; ground control numbers its paths).
    pub fn set_path(&mut self, path_id: u32, path: GroundPath) {
        self.path = Some((path_id, path));
    }

    /// A path from ground control: a new one replaces the current one; the same one again (the
    /// ground repeats its plan for nodes that restart) changes nothing.
    pub fn on_path(&mut self, path: &Path) -> anyhow::Result<()> {
        if self
            .path
            .as_ref()
            .is_some_and(|(id, _)| *id == path.path_id)
        {
            return Ok(());
        }
        let waypoints = path
            .waypoints
            .iter()
            .map(|w| Vector2::new(w.position_m[0], w.position_m[1]))
            .collect();
        let ground = GroundPath::new(waypoints, path.off_track_margin_m)?;
        tracing::info!(
            "rover: following path {} ({} waypoints)",
            path.path_id,
            path.waypoints.len()
        );
        self.set_path(path.path_id, ground);
        Ok(())
    }

    /// Wheel odometry as the vehicle reports it: the change since the last report is fed to
    /// the filter (the distance counts both ways; the speed's sign says which).
    pub fn on_odometry_message(&mut self, odometry: &Odometry) {
        let now = (odometry.distance_m, odometry.yaw_in_odometry);
        if let Some((d0, y0)) = self.last_odometry {
            let sign = if odometry.forward_speed_m_per_s < 0.0 {
                -1.0
            } else {
                1.0
            };
            self.on_odometry(sign * (now.0 - d0), now.1 - y0);
        }
        self.last_odometry = Some(now);
    }

    /// The estimate `[x, y, heading]`.
    pub fn estimate(&self) -> Vector3<f64> {
        self.ekf.state()
    }

    /// The supervisor's last mode.
    pub fn mode(&self) -> Mode {
        self.supervisor.mode()
    }

    /// A lander fix arrived.
    pub fn on_fix(&mut self, fix: &PoseFix) {
        let r = self.world_from_left.rotation.to_rotation_matrix();
        let p = self.world_from_left * Point3::from(fix.position_in_reference_m);
        let heading = match fix.orientation {
            Orientation::Heading {
                heading_in_reference,
            } => {
                let h = r * Vector3::from(heading_in_reference);
                Some(h.y.atan2(h.x))
            }
            Orientation::Rotation { .. } => None,
        };
        let cov_left = Matrix3::from_fn(|i, j| fix.covariance[i][j]);
        let cov_world = r.matrix() * cov_left * r.matrix().transpose();
        // Floors: the fix's covariance is the centroid noise alone; calibration error adds a
        // few centimetres that it does not know about.
        let position_cov =
            cov_world.fixed_view::<2, 2>(0, 0).into_owned() + Matrix2::identity() * 0.02f64.powi(2);
        let heading = heading.map(|h| (h, 0.05f64.powi(2)));
        let ground = GroundFix {
            position_m: Vector2::new(p.x, p.y),
            position_cov,
            heading,
        };
        match self.ekf.update(&ground) {
            Ok(_) => {
                self.fixes_used += 1;
                self.supervisor.fix_received(fix.time_of_validity_ns);
            }
            Err(e) => {
                tracing::warn!("rover: fix refused: {e}");
                self.fixes_refused += 1;
            }
        }
    }

    /// Wheel odometry: `ds` metres driven, `dh` radians turned since the last call.
    pub fn on_odometry(&mut self, ds: f64, dh: f64) {
        if let Err(e) = self.ekf.predict(ds, dh) {
            tracing::warn!("rover: odometry refused: {e}");
        }
    }

    /// The command for `now_ns`: drive toward the path (pure pursuit on the estimate,
    /// `visnav_control::guidance`), turn on the spot out of a hazard stop, or stop.
    pub fn step(&mut self, now_ns: u64) -> ActuatorCommand {
        let est = self.ekf.state();
        let stop = ActuatorCommand {
            issued_ns: now_ns,
            expires_ns: now_ns + COMMAND_LIFETIME_NS,
            actuation: Actuation::Stop,
        };
        let Some((_, path)) = self.path.as_ref() else {
            return stop;
        };
        let steering = self.pursuit.steer(path, &est, self.speed_m_s);
        let mode = self.supervisor.evaluate(
            now_ns,
            steering.location.cross_track_m,
            path.off_track_margin_m,
        );
        let actuation = match mode {
            Mode::Drive if !steering.arrived => Actuation::Drive {
                forward_m_per_s: steering.forward_m_per_s,
                yaw_rate_rad_per_s: steering.yaw_rate_rad_per_s,
            },
            // Stopped before an obstacle, with a path (a new plan around it) that leads out of
            // the hazard sensor's cone: turning on the spot is safe, and once the sensor looks
            // past the obstacle the rover drives on.
            Mode::Safe(SafeReason::Hazard { .. }) => self
                .pursuit
                .turn_in_place_rate(&steering)
                .map_or(Actuation::Stop, |yaw_rate_rad_per_s| Actuation::Drive {
                    forward_m_per_s: 0.0,
                    yaw_rate_rad_per_s,
                }),
            _ => Actuation::Stop,
        };
        ActuatorCommand { actuation, ..stop }
    }
}

impl RoverNode {
    /// The rover's status after sending `command`.
    fn status_message(&self, now_ns: u64, command: &ActuatorCommand) -> RoverStatus {
        let est = self.ekf.state();
        let at = self.path.as_ref().map(|(_, p)| p.locate(est.xy()));
        let (v, w) = match command.actuation {
            Actuation::Drive {
                forward_m_per_s,
                yaw_rate_rad_per_s,
            } => (forward_m_per_s, yaw_rate_rad_per_s),
            _ => (0.0, 0.0),
        };
        let finite = |x: f64| x.is_finite().then_some(x);
        RoverStatus {
            time_ns: now_ns,
            estimate_in_world: [est.x, est.y, est.z],
            safe_mode: self.mode() != Mode::Drive,
            path_id: self.path.as_ref().map(|(id, _)| *id),
            cross_track_m: at.and_then(|a| finite(a.cross_track_m)),
            remaining_m: at.and_then(|a| finite(a.remaining_m.max(0.0))),
            command_forward_m_per_s: v,
            command_yaw_rate_rad_per_s: w,
            hazard_range_m: self
                .supervisor
                .last_hazard_range()
                .and_then(|r| finite(r.max(0.0))),
            fixes_used: self.fixes_used,
            fixes_refused: self.fixes_refused,
        }
    }
}

impl Node for RoverNode {
    fn name(&self) -> &str {
        "rover"
    }

    fn id(&self) -> NodeId {
        ROVER_ID
    }

    fn subscriptions(&self) -> Vec<String> {
        vec![
            topics::FIX.into(),
            topics::PATH.into(),
            topics::ODOMETRY.into(),
            topics::HAZARD.into(),
        ]
    }

    fn tick_period_ns(&self) -> u64 {
        ROVER_PERIOD_NS
    }

    fn health_topic(&self) -> Option<String> {
        Some(topics::ROVER_HEALTH.into())
    }

    fn status(&self) -> NodeStatus {
        let (state, reason, detail) = match (&self.path, self.supervisor.mode()) {
            (None, _) => (
                NodeState::Starting,
                HealthReason::Nominal,
                "waiting for a path".into(),
            ),
            (Some(_), Mode::Drive) => (NodeState::Running, HealthReason::Nominal, String::new()),
            (Some(_), Mode::Safe(SafeReason::NoFix)) => (
                NodeState::SafeMode,
                HealthReason::StaleFix,
                "no fix yet".into(),
            ),
            (Some(_), Mode::Safe(SafeReason::StaleFix { age_ns })) => (
                NodeState::SafeMode,
                HealthReason::StaleFix,
                format!("last fix {:.2} s old", age_ns as f64 * 1e-9),
            ),
            (Some(_), Mode::Safe(SafeReason::OffTrack { cross_track_m })) => (
                NodeState::SafeMode,
                HealthReason::OffTrack,
                format!("{cross_track_m:.2} m off the path"),
            ),
            (Some(_), Mode::Safe(SafeReason::Hazard { range_m })) => (
                NodeState::SafeMode,
                HealthReason::Hazard,
                format!("obstacle {range_m:.2} m ahead"),
            ),
            (Some(_), Mode::Safe(SafeReason::ClockJump { ahead_ns })) => (
                NodeState::SafeMode,
                HealthReason::StaleFix,
                format!(
                    "the last fix is {:.2} s ahead of the clock: the clock jumped back",
                    ahead_ns as f64 * 1e-9
                ),
            ),
        };
        NodeStatus {
            state,
            reason,
            detail,
        }
    }

    fn handle(
        &mut self,
        now_ns: u64,
        input: &Input,
        out: &mut Vec<Output>,
    ) -> Result<(), NodeError> {
        match input {
            Input::Message { topic, message, .. } => {
                // Each topic carries one kind: anything else (a misbehaving or foreign node) is
                // refused, whatever it says.
                match (topic.as_str(), message) {
                    (topics::FIX, Message::PoseFix(fix)) => self.on_fix(fix),
                    (topics::ODOMETRY, Message::Odometry(o)) => self.on_odometry_message(o),
                    (topics::HAZARD, Message::RangeReading(r)) => {
                        // Nothing in reach reads as the sensor's reach, as the supervisor
                        // expects.
                        self.supervisor
                            .hazard_range(Some(r.range_m.unwrap_or(r.max_range_m)));
                    }
                    (topics::PATH, Message::Path(p)) => {
                        self.on_path(p).map_err(|e| {
                            NodeError::refused("rover", format!("path refused: {e}"))
                        })?;
                    }
                    (topic, m) => {
                        return Err(NodeError::refused(
                            "rover",
                            format!("a {} message on {topic}", m.kind().name()),
                        ));
                    }
                }
                Ok(())
            }
            Input::Tick => {
                let command = self.step(now_ns);
                let status = self.status_message(now_ns, &command);
                out.push(Output::new(
                    topics::COMMAND,
                    Message::ActuatorCommand(command),
                ));
                out.push(Output::new(topics::STATUS, Message::RoverStatus(status)));
                Ok(())
            }
        }
    }

    fn stop(&mut self, now_ns: u64, out: &mut Vec<Output>) -> Result<(), NodeError> {
        out.push(Output::new(
            topics::COMMAND,
            Message::ActuatorCommand(ActuatorCommand {
                issued_ns: now_ns,
                expires_ns: now_ns,
                actuation: Actuation::Stop,
            }),
        ));
        Ok(())
    }
}
