//! The vision sensor node: each period it takes the latest frame from its camera, fixes the
//! target's pose and publishes it on [`topics::FIX`](crate::dock::topics::FIX).

use crate::dock::sensor::{DockSensor, pose_fix_message};
use crate::dock::simulated::{CapturedFrame, SharedDock};
use crate::dock::topics;
use visnav_bus::node::{Input, Node, NodeError, NodeStatus, Output};
use visnav_bus::{Message, NodeId};

/// The sensor node's id on the bus.
pub const SENSOR_ID: NodeId = NodeId(21);

/// Where the sensor's images come from.
pub trait DockCamera {
    /// The newest frame at `now_ns` not handed out before, if any.
    fn capture(&mut self, now_ns: u64) -> anyhow::Result<Option<CapturedFrame>>;
    /// What it is, for logs.
    fn describe(&self) -> String;
}

/// The simulator's camera: the frame the shared simulation rendered last.
#[derive(Debug)]
pub struct SimulatedCamera {
    dock: SharedDock,
    last_ns: Option<u64>,
}

impl SimulatedCamera {
    /// The camera of `dock`.
    pub fn new(dock: SharedDock) -> Self {
        Self {
            dock,
            last_ns: None,
        }
    }
}

impl DockCamera for SimulatedCamera {
    fn capture(&mut self, _now_ns: u64) -> anyhow::Result<Option<CapturedFrame>> {
        let dock = self.dock.borrow();
        let Some(frame) = dock.latest() else {
            return Ok(None);
        };
        if self.last_ns == Some(frame.time_ns) {
            return Ok(None);
        }
        self.last_ns = Some(frame.time_ns);
        Ok(Some(frame.clone()))
    }

    fn describe(&self) -> String {
        "simulated dock camera".into()
    }
}

/// The vision sensor node.
pub struct DockSensorNode {
    camera: Box<dyn DockCamera>,
    sensor: DockSensor,
    period_ns: u64,
    fixes: u64,
    failures: u64,
    /// Frames in a row with no fix.
    failing: u64,
    repeated: crate::common::RepeatedFrames,
}

/// Frames in a row with no fix after which the sensor reports its camera lost.
pub const FAILED_FRAMES_LOST: u64 = 2;

impl std::fmt::Debug for DockSensorNode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DockSensorNode")
            .field("camera", &self.camera.describe())
            .field("fixes", &self.fixes)
            .field("failures", &self.failures)
            .finish()
    }
}

impl DockSensorNode {
    /// A sensor fixing the frames of `camera` every `period_ns`.
    pub fn new(camera: Box<dyn DockCamera>, sensor: DockSensor, period_ns: u64) -> Self {
        Self {
            camera,
            sensor,
            period_ns,
            fixes: 0,
            failures: 0,
            failing: 0,
            repeated: crate::common::RepeatedFrames::default(),
        }
    }

    /// The same node with its camera wrapped by `wrap` (fault injection, recording).
    pub fn with_camera(
        self,
        wrap: impl FnOnce(Box<dyn DockCamera>) -> Box<dyn DockCamera>,
    ) -> Self {
        Self {
            camera: wrap(self.camera),
            ..self
        }
    }

    fn failed(&mut self, why: String) -> Result<(), NodeError> {
        self.failures += 1;
        self.failing += 1;
        Err(NodeError::new("dock-sensor", why))
    }
}

impl Node for DockSensorNode {
    fn name(&self) -> &str {
        "dock-sensor"
    }

    fn id(&self) -> NodeId {
        SENSOR_ID
    }

    fn subscriptions(&self) -> Vec<String> {
        vec![]
    }

    fn tick_period_ns(&self) -> u64 {
        self.period_ns
    }

    fn health_topic(&self) -> Option<String> {
        Some(topics::SENSOR_HEALTH.into())
    }

    fn status(&self) -> NodeStatus {
        let detail = format!("{} fixes, {} failed", self.fixes, self.failures);
        if self.failing >= FAILED_FRAMES_LOST {
            // The controller closes the jets on its own (its fixes time out); this says why.
            return NodeStatus {
                state: visnav_bus::NodeState::Running,
                reason: visnav_bus::HealthReason::DeviceLost,
                detail: format!("no fix for {} frames: {detail}", self.failing),
            };
        }
        NodeStatus::running(detail)
    }

    fn handle(
        &mut self,
        now_ns: u64,
        input: &Input,
        out: &mut Vec<Output>,
    ) -> Result<(), NodeError> {
        if !matches!(input, Input::Tick) {
            return Ok(());
        }
        let frame = match self.camera.capture(now_ns) {
            Ok(Some(frame)) => frame,
            Ok(None) => return Ok(()),
            Err(e) => return self.failed(format!("camera: {e:#}")),
        };
        // A real sensor never gives the same image twice: the camera has stopped.
        if self.repeated.repeats(&frame.image.view()) {
            return self.failed(format!(
                "{}: the frame is identical to the previous one (a frozen camera)",
                self.camera.describe()
            ));
        }
        match self.sensor.fix(&frame.image.view()) {
            Ok(fix) => {
                self.fixes += 1;
                self.failing = 0;
                out.push(Output::new(
                    topics::FIX,
                    Message::PoseFix(pose_fix_message(frame.time_ns, &fix)),
                ));
                Ok(())
            }
            Err(e) => self.failed(format!("no fix: {e:#}")),
        }
    }
}
