//! The lander node: each cycle it commands the marker board (a real serial port; on the
//! simulator, a pseudo-terminal with the board's firmware emulator on the other end), acquires
//! the on/off stereo set, localizes the rover from its LEDs ([`LanderLocalizer`]) and publishes
//! the fix; the next cycle's LED brightness follows the paper's law at the fixed range.
//!
//! On the simulator its cameras need to know where the rover truly is: it takes that from the
//! simulated vehicle's truth topic (`topics::TRUTH`) and renders what its cameras would see.

use crate::lander::nodes::rover::HEALTH_PERIOD_NS;
use crate::lander::topics;
use crate::lander::{LanderLocalizer, SimulatedLander, calibration_with_error};
use nalgebra::Vector3;
use std::time::Duration;
use visnav_bus::node::{Input, Node, NodeError, Output};
use visnav_bus::{HealthReason, Message, NodeId, NodeState, Orientation, PoseFix};
use visnav_pose::constellation::LineConstellation;

/// The lander's fix period, ns (2 Hz: the supervisor's 0.8 s staleness limit must exceed it).
pub const LANDER_PERIOD_NS: u64 = 500_000_000;
/// The lander node's id on the bus.
pub const LANDER_ID: NodeId = NodeId(2);

/// The lander node on the simulator.
#[derive(Debug)]
pub struct LanderNode {
    sim: SimulatedLander,
    localizer: LanderLocalizer,
    truth: Option<(f64, f64, f64)>,
    seed: u64,
    cycle: u64,
    fixes: u64,
    failures: u64,
    received: u64,
    sent: u64,
    last_health_ns: Option<u64>,
    last_error: String,
}

impl LanderNode {
    /// The default lander head (sensor noise on), calibrated with the error of
    /// `calibration_with_error(.., seed)`, its noise seeded with `seed`.
    pub fn new(seed: u64) -> anyhow::Result<Self> {
        let mut sim = SimulatedLander::new(true)?;
        sim.set_brightness_for_range(4.0)?;
        let rig = calibration_with_error(sim.true_rig(), seed)?;
        let localizer = LanderLocalizer::new(&rig, LineConstellation::micro_rosa_2())?;
        Ok(Self {
            sim,
            localizer,
            truth: None,
            seed,
            cycle: 0,
            fixes: 0,
            failures: 0,
            received: 0,
            sent: 0,
            last_health_ns: None,
            last_error: String::new(),
        })
    }

    /// The simulated head (its camera mounting: `world_from_left`).
    pub fn sim(&self) -> &SimulatedLander {
        &self.sim
    }

    fn cycle(&mut self, now_ns: u64, out: &mut Vec<Output>) -> Result<(), NodeError> {
        let Some((x, y, heading)) = self.truth else {
            return Ok(()); // the simulated rover has not appeared yet
        };
        self.sim.place_pose(x, y, heading);
        let mut time = Duration::ZERO;
        let seed = self.seed.wrapping_mul(1_000_003).wrapping_add(self.cycle);
        self.cycle += 1;
        match self.sim.measure(&mut self.localizer, seed, &mut time) {
            Ok((fix, _)) => {
                self.fixes += 1;
                if let Err(e) = self
                    .sim
                    .set_brightness_for_range(Vector3::from(fix.position_m).norm())
                {
                    self.last_error = format!("marker board: {e:#}");
                }
                out.push(Output::new(
                    topics::FIX,
                    Message::PoseFix(PoseFix::lander_line_fix(
                        now_ns,
                        fix.position_m,
                        fix.heading,
                        fix.covariance,
                        fix.residual_m,
                    )),
                ));
                Ok(())
            }
            Err(e) => {
                self.failures += 1;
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
        vec![topics::TRUTH.into()]
    }

    fn tick_period_ns(&self) -> u64 {
        LANDER_PERIOD_NS
    }

    fn handle(
        &mut self,
        now_ns: u64,
        input: &Input,
        out: &mut Vec<Output>,
    ) -> Result<(), NodeError> {
        match input {
            Input::Message {
                message: Message::PoseFix(truth),
                ..
            } => {
                self.received += 1;
                if let Orientation::Heading {
                    heading_in_reference: h,
                } = truth.orientation
                {
                    let p = truth.position_in_reference_m;
                    self.truth = Some((p[0], p[1], h[1].atan2(h[0])));
                }
                Ok(())
            }
            Input::Message { .. } => Ok(()),
            Input::Tick => {
                let r = self.cycle(now_ns, out);
                if self
                    .last_health_ns
                    .is_none_or(|t| now_ns.saturating_sub(t) >= HEALTH_PERIOD_NS)
                {
                    self.last_health_ns = Some(now_ns);
                    let mut detail = format!("{} fixes, {} failed", self.fixes, self.failures);
                    if !self.last_error.is_empty() {
                        detail.push_str("; last: ");
                        detail.push_str(&self.last_error);
                    }
                    out.push(crate::common::health(
                        topics::LANDER_HEALTH,
                        now_ns,
                        NodeState::Running,
                        HealthReason::Nominal,
                        crate::common::Counts {
                            sent: self.sent,
                            received: self.received,
                            rejected: 0,
                        },
                        &detail,
                    ));
                }
                self.sent += out.len() as u64;
                r
            }
        }
    }
}
