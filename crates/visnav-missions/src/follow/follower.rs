//! The follower: per frame, the leader's marker ([`super::sensor`]), the tracker that vets
//! each fix (IPPE's flips, the gate), dead reckoning from the gyro and the encoders, and the
//! drive command of the chosen controller: the paper's drive-then-rotate steps or the
//! continuous pursuit of the leader's trail. A lost marker is searched for toward where it was
//! last seen, then the follower stops.

use super::sensor::{LeaderFix, LeaderSensor};
use super::vehicle::Telemetry;
use crate::common::RepeatedFrames;
use anyhow::Result;
use nalgebra::Vector2;
use serde::Serialize;
use visnav_control::ControlError;
use visnav_control::follow::{
    DriveCommand, LeaderObservation, LeaderState, LeaderTracker, MotionSensors, OdometryPose,
    StepFollower, StepFollowerConfig, TrackUpdate, TrackerConfig,
};
use visnav_control::guidance::{LeaderPursuit, LeaderPursuitConfig};
use visnav_image::ImageView;

/// Which drive logic the follower uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ControllerChoice {
    /// The paper's: observe, drive forward, rotate by the gyro, observe again.
    Steps(StepFollowerConfig),
    /// Continuous pursuit of the leader's trail.
    Pursuit(LeaderPursuitConfig),
}

/// The follower's settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FollowerConfig {
    /// The drive logic.
    pub controller: ControllerChoice,
    /// The leader tracker.
    pub tracker: TrackerConfig,
    /// The camera's position ahead of the follower's reference point, metres.
    pub camera_ahead_m: f64,
    /// The marker counts as lost after this long without a fused fix, seconds.
    pub lost_after_s: f64,
    /// Yaw rate of the search, rad/s.
    pub search_rate_rad_s: f64,
    /// The search turns at most this far before stopping, radians.
    pub search_max_rad: f64,
}

impl Default for FollowerConfig {
    /// Pursuit; the default tracker; the follow scenario's camera 5 cm ahead; lost after
    /// 0.5 s; a search of up to 90 deg at 0.4 rad/s.
    fn default() -> Self {
        Self {
            controller: ControllerChoice::Pursuit(LeaderPursuitConfig::default()),
            tracker: TrackerConfig::default(),
            camera_ahead_m: 0.05,
            lost_after_s: 0.5,
            search_rate_rad_s: 0.4,
            search_max_rad: std::f64::consts::FRAC_PI_2,
        }
    }
}

impl FollowerConfig {
    /// The paper's drive logic with the default settings.
    pub fn paper() -> Self {
        Self {
            controller: ControllerChoice::Steps(StepFollowerConfig::default()),
            ..Self::default()
        }
    }

    fn validate(&self) -> Result<(), ControlError> {
        let check = |field: &'static str, value: f64, ok: bool| {
            if ok && value.is_finite() {
                Ok(())
            } else {
                Err(ControlError::InvalidConfig {
                    field,
                    value,
                    why: "must be finite and in range (camera_ahead_m >= 0, others > 0)",
                })
            }
        };
        check(
            "camera_ahead_m",
            self.camera_ahead_m,
            self.camera_ahead_m >= 0.0,
        )?;
        check("lost_after_s", self.lost_after_s, self.lost_after_s > 0.0)?;
        check(
            "search_rate_rad_s",
            self.search_rate_rad_s,
            self.search_rate_rad_s > 0.0,
        )?;
        check(
            "search_max_rad",
            self.search_max_rad,
            self.search_max_rad > 0.0,
        )?;
        self.tracker.validate()
    }
}

/// What the follower is doing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "mode")]
pub enum FollowerMode {
    /// No leader seen yet.
    Acquiring,
    /// Following the leader.
    Following,
    /// The marker is lost: turning toward where it was last seen.
    Searching {
        /// Turned so far, radians.
        turned_rad: f64,
    },
    /// The search found nothing: stopped.
    Lost,
    /// The vehicle went silent: stopped.
    VehicleSilent,
}

enum Drive {
    Steps(StepFollower),
    Pursuit(LeaderPursuit),
}

/// The outcome of one frame.
#[derive(Debug, Clone)]
pub struct FollowerStep {
    /// The command for the next period.
    pub command: DriveCommand,
    /// The marker's fix in this frame, if it was seen.
    pub fix: Option<LeaderFix>,
    /// What the tracker made of it.
    pub update: Option<TrackUpdate>,
    /// The follower's mode after this frame.
    pub mode: FollowerMode,
    /// The follower's dead-reckoned pose.
    pub odometry: OdometryPose,
    /// The tracked leader (odometry frame), once there is a track.
    pub leader: Option<LeaderState>,
}

/// The follower application; see the module docs.
pub struct Follower {
    config: FollowerConfig,
    sensor: LeaderSensor,
    tracker: LeaderTracker,
    drive: Drive,
    odometry: OdometryPose,
    last_time_ns: Option<u64>,
    mode: FollowerMode,
    last_bearing_rad: f64,
    /// Frames that repeat the one before (a frozen camera).
    repeated: RepeatedFrames,
}

impl std::fmt::Debug for Follower {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Follower")
            .field("mode", &self.mode)
            .field("odometry", &self.odometry)
            .finish()
    }
}

impl Follower {
    /// A follower seeing through `sensor`.
    pub fn new(sensor: LeaderSensor, config: FollowerConfig) -> Result<Self> {
        config.validate()?;
        let drive = match config.controller {
            ControllerChoice::Steps(c) => Drive::Steps(StepFollower::new(c)?),
            ControllerChoice::Pursuit(c) => Drive::Pursuit(LeaderPursuit::new(c)?),
        };
        Ok(Self {
            tracker: LeaderTracker::new(config.tracker)?,
            config,
            sensor,
            drive,
            odometry: OdometryPose::default(),
            last_time_ns: None,
            mode: FollowerMode::Acquiring,
            last_bearing_rad: 0.0,
            repeated: RepeatedFrames::default(),
        })
    }

    /// The sensor.
    pub fn sensor(&self) -> &LeaderSensor {
        &self.sensor
    }

    /// The paper's drive logic's phase; `None` with the pursuit controller.
    pub fn step_phase(&self) -> Option<visnav_control::follow::StepPhase> {
        match &self.drive {
            Drive::Steps(s) => Some(s.phase()),
            Drive::Pursuit(_) => None,
        }
    }

    /// Completed moves of the paper's drive logic; 0 with the pursuit controller.
    pub fn moves(&self) -> u32 {
        match &self.drive {
            Drive::Steps(s) => s.moves(),
            Drive::Pursuit(_) => 0,
        }
    }

    /// The paper's drive logic has nothing left to do (see `StepFollower::settled`); false
    /// with the pursuit controller.
    pub fn settled(&self) -> bool {
        match &self.drive {
            Drive::Steps(s) => s.settled(),
            Drive::Pursuit(_) => false,
        }
    }

    /// One frame: `telemetry` covers the period since the previous frame.
    pub fn on_frame(
        &mut self,
        image: &ImageView<'_, u8>,
        time_ns: u64,
        telemetry: &Telemetry,
    ) -> Result<FollowerStep> {
        let dt = self
            .last_time_ns
            .map_or(0.0, |t| time_ns.saturating_sub(t) as f64 * 1e-9);
        self.last_time_ns = Some(time_ns);
        let gyro = telemetry.gyro_rad_s.unwrap_or(0.0);
        let travelled = telemetry.odometry_m.unwrap_or(0.0);
        if dt > 0.0 {
            self.odometry.integrate(travelled / dt, gyro, dt);
        }
        // A real sensor never repeats a frame exactly: a frozen camera's marker is not a
        // sighting (the follower coasts on its track, then searches and stops as for a lost
        // marker, instead of chasing where the leader was).
        let fix = if self.repeated.repeats(image) {
            None
        } else {
            self.sensor.observe(image, time_ns)?
        };
        let mut update = None;
        let mut vetted: Option<LeaderObservation> = None;
        if let Some(f) = &fix {
            let mut obs = f.observation;
            obs.position_m += Vector2::new(self.config.camera_ahead_m, 0.0);
            let u = self.tracker.update(&obs, &self.odometry);
            update = Some(u);
            vetted = match u {
                TrackUpdate::Started | TrackUpdate::Fused => Some(f.observation),
                TrackUpdate::FusedAlternative => Some(LeaderObservation {
                    heading_rad: f.observation.alternative_heading_rad,
                    alternative_heading_rad: f.observation.heading_rad,
                    ..f.observation
                }),
                TrackUpdate::Rejected => None,
            };
        }
        let leader = self.tracker.state_at(time_ns);
        let command = if !telemetry.alive {
            self.mode = FollowerMode::VehicleSilent;
            DriveCommand::STOP
        } else {
            self.command(time_ns, dt, telemetry, vetted.as_ref(), leader.as_ref())
        };
        Ok(FollowerStep {
            command,
            fix,
            update,
            mode: self.mode,
            odometry: self.odometry,
            leader,
        })
    }

    fn command(
        &mut self,
        time_ns: u64,
        dt: f64,
        telemetry: &Telemetry,
        vetted: Option<&LeaderObservation>,
        leader: Option<&LeaderState>,
    ) -> DriveCommand {
        let c = self.config;
        // A track fused further ahead of this frame's time than the limit: the clock jumped
        // back, and the track's age cannot be told; it is not fresh.
        let fresh = leader.filter(|l| {
            time_ns.saturating_sub(l.last_fused_ns) as f64 * 1e-9 <= c.lost_after_s
                && l.last_fused_ns.saturating_sub(time_ns) as f64 * 1e-9 <= c.lost_after_s
        });
        if let Some(obs) = vetted {
            self.last_bearing_rad = obs.bearing_rad();
        }
        // The paper's steps need the marker only while observing: a leader out of view
        // during a drive or a rotation is not lost.
        let needs_view = match &self.drive {
            Drive::Steps(s) => s.phase() == visnav_control::follow::StepPhase::Observe,
            Drive::Pursuit(_) => true,
        };
        match (fresh, self.mode) {
            (Some(_), _) => self.mode = FollowerMode::Following,
            (None, FollowerMode::Following) if needs_view => {
                self.mode = FollowerMode::Searching { turned_rad: 0.0 };
            }
            _ => {}
        }
        match self.mode {
            FollowerMode::Acquiring | FollowerMode::Lost | FollowerMode::VehicleSilent => {
                DriveCommand::STOP
            }
            FollowerMode::Searching { turned_rad } => {
                let turned = turned_rad + telemetry.gyro_rad_s.unwrap_or(0.0).abs() * dt;
                if turned >= c.search_max_rad {
                    self.mode = FollowerMode::Lost;
                    DriveCommand::STOP
                } else {
                    self.mode = FollowerMode::Searching { turned_rad: turned };
                    DriveCommand {
                        forward_m_s: 0.0,
                        yaw_rate_rad_s: c.search_rate_rad_s * self.last_bearing_rad.signum(),
                    }
                }
            }
            FollowerMode::Following => match &mut self.drive {
                Drive::Steps(s) => s.step(
                    &MotionSensors {
                        dt_s: dt,
                        gyro_rad_s: telemetry.gyro_rad_s.unwrap_or(0.0),
                        odometry_m: telemetry.odometry_m.unwrap_or(0.0),
                        ultrasonic_m: telemetry.ultrasonic_m,
                    },
                    vetted,
                ),
                Drive::Pursuit(p) => match fresh {
                    Some(l) => {
                        let camera = self
                            .odometry
                            .to_odometry(&Vector2::new(c.camera_ahead_m, 0.0));
                        p.steer(camera, self.odometry.heading_rad, l, telemetry.ultrasonic_m)
                    }
                    None => DriveCommand::STOP,
                },
            },
        }
    }
}
