//! The lander node: each cycle it takes an on/off stereo set of the rover's LEDs from its
//! source ([`LedStereoSource`]: a marker board and two cameras, image files, or the simulator),
//! localizes the rover ([`LanderLocalizer`]) and publishes the fix; the next cycle's LED
//! brightness follows the paper's law at the fixed range.
//!
//! The node never knows which source it has. On the simulator, the source (not the node)
//! subscribes to the simulated vehicle's truth to render what the cameras would see.

use crate::lander::source::{self, LedStereoSource, SimulatedSets};
use crate::lander::topics;
use crate::lander::{LanderLocalizer, SensorNoise, SimulatedLander, calibration_with_error};
use nalgebra::Vector3;
use visnav_bus::node::{Input, Node, NodeError, NodeStatus, Output};
use visnav_bus::{HealthReason, Message, NodeId, NodeState, PoseFix};
use visnav_pose::constellation::LineConstellation;

/// The lander's fix period, ns (2 Hz: the supervisor's 0.8 s staleness limit must exceed it).
pub const LANDER_PERIOD_NS: u64 = 500_000_000;
/// The lander node's id on the bus.
pub const LANDER_ID: NodeId = NodeId(2);

/// The lander node.
pub struct LanderNode {
    source: Box<dyn LedStereoSource>,
    localizer: LanderLocalizer,
    fixes: u64,
    failures: u64,
    /// Cycles in a row with no fix.
    failing: u64,
    last_error: String,
}

/// Cycles in a row with no fix after which the lander reports its sensing lost.
pub const FAILED_CYCLES_LOST: u64 = 2;

impl std::fmt::Debug for LanderNode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LanderNode")
            .field("source", &self.source.describe())
            .field("fixes", &self.fixes)
            .field("failures", &self.failures)
            .finish()
    }
}

impl LanderNode {
    /// A lander taking its sets from `source` and localizing with `localizer` (its stereo
    /// calibration and the rover's LED line).
    pub fn new(source: Box<dyn LedStereoSource>, localizer: LanderLocalizer) -> Self {
        Self {
            source,
            localizer,
            fixes: 0,
            failures: 0,
            failing: 0,
            last_error: String::new(),
        }
    }

    /// The lander on the simulator: the default head (sensor noise on), calibrated with the
    /// error of `calibration_with_error(.., seed)`, its noise seeded with `seed`.
    pub fn simulated(seed: u64) -> anyhow::Result<Self> {
        let (source, localizer) = Self::simulated_parts(seed)?;
        Ok(Self::new(Box::new(source), localizer))
    }

    /// The source and localizer of [`Self::simulated`], to wrap the source (in a recorder,
    /// say) before making the node.
    pub fn simulated_parts(seed: u64) -> anyhow::Result<(SimulatedSets, LanderLocalizer)> {
        let mut sim = SimulatedLander::new(SensorNoise::On)?;
        sim.set_brightness_for_range(4.0)?;
        let rig = calibration_with_error(sim.true_rig(), seed)?;
        let localizer = LanderLocalizer::new(&rig, LineConstellation::micro_rosa_2())?;
        Ok((SimulatedSets::new(sim, seed), localizer))
    }

    /// Fixes published so far.
    pub fn fixes(&self) -> u64 {
        self.fixes
    }

    /// Whether its source has run out (image files).
    pub fn exhausted(&self) -> bool {
        self.source.exhausted()
    }

    fn cycle(&mut self, now_ns: u64, out: &mut Vec<Output>) -> Result<(), NodeError> {
        if self.source.exhausted() {
            return Ok(());
        }
        self.source.at(now_ns);
        match source::measure(&mut self.localizer, self.source.as_mut()) {
            Ok(Some(m)) => {
                self.fixes += 1;
                self.failing = 0;
                let fix = m.fix;
                if let Err(e) = self
                    .source
                    .set_brightness_for_range(Vector3::from(fix.position_in_left_m).norm())
                {
                    self.last_error = format!("marker board: {e:#}");
                }
                out.push(Output::new(
                    topics::FIX,
                    Message::PoseFix(PoseFix::lander_line_fix(
                        now_ns,
                        fix.position_in_left_m,
                        fix.heading_in_left,
                        fix.covariance,
                        fix.residual_m,
                    )),
                ));
                Ok(())
            }
            // Nothing to take yet (the simulated rover), or a file source ran out.
            Ok(None) => Ok(()),
            Err(e) => {
                self.failures += 1;
                self.failing += 1;
                self.last_error = format!("{e:#}");
                Err(NodeError::new("lander", format!("no fix: {e:#}")))
            }
        }
    }
}

impl Node for LanderNode {
    fn name(&self) -> &str {
        "lander"
    }

    fn id(&self) -> NodeId {
        LANDER_ID
    }

    fn subscriptions(&self) -> Vec<String> {
        self.source.subscriptions()
    }

    fn tick_period_ns(&self) -> u64 {
        LANDER_PERIOD_NS
    }

    fn health_topic(&self) -> Option<String> {
        Some(topics::LANDER_HEALTH.into())
    }

    fn status(&self) -> NodeStatus {
        let mut detail = format!("{} fixes, {} failed", self.fixes, self.failures);
        if !self.last_error.is_empty() {
            detail.push_str("; last: ");
            detail.push_str(&self.last_error);
        }
        if self.source.exhausted() {
            // Image files that ran out: nothing more will come.
            return NodeStatus {
                state: NodeState::Stopping,
                reason: HealthReason::Nominal,
                detail: format!("source exhausted: {detail}"),
            };
        }
        if self.failing >= FAILED_CYCLES_LOST {
            // No fix for a while: the rover holds on its own (its fixes go stale); this says
            // why, and clears with the next fix.
            return NodeStatus {
                state: NodeState::Running,
                reason: HealthReason::DeviceLost,
                detail: format!("no fix for {} cycles: {detail}", self.failing),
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
        match input {
            Input::Message { topic, message, .. } => {
                self.source.observe(topic, message);
                Ok(())
            }
            Input::Tick => self.cycle(now_ns, out),
        }
    }
}
