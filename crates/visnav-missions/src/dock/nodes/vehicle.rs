//! The simulated chaser as a node: it hears the controller's jet commands and, each frame
//! period, applies the one valid for the period just ended (none: all valves shut) and moves
//! the chaser, which renders the sensor's next frame.

use crate::dock::simulated::SharedDock;
use crate::dock::topics;
use visnav_bus::node::{Input, Node, NodeError, NodeStatus, Output};
use visnav_bus::{Actuation, ActuatorCommand, Message, NodeId};
use visnav_sim::vehicles::chaser::JET_COUNT;

/// The vehicle node's id on the bus.
pub const VEHICLE_ID: NodeId = NodeId(23);

/// The simulated chaser.
#[derive(Debug)]
pub struct ChaserVehicleNode {
    dock: SharedDock,
    period_ns: u64,
    pending: Option<ActuatorCommand>,
    finished: bool,
}

impl ChaserVehicleNode {
    /// The vehicle of `dock`, stepping at its frame period.
    pub fn new(dock: SharedDock) -> Self {
        let period_ns = dock.borrow().period_ns();
        Self {
            dock,
            period_ns,
            pending: None,
            finished: false,
        }
    }
}

impl Node for ChaserVehicleNode {
    fn name(&self) -> &str {
        "chaser"
    }

    fn id(&self) -> NodeId {
        VEHICLE_ID
    }

    fn subscriptions(&self) -> Vec<String> {
        vec![topics::JETS.into()]
    }

    fn tick_period_ns(&self) -> u64 {
        self.period_ns
    }

    fn status(&self) -> NodeStatus {
        NodeStatus::running(format!("{} frames", self.dock.borrow().trace().len()))
    }

    fn handle(
        &mut self,
        now_ns: u64,
        input: &Input,
        _out: &mut Vec<Output>,
    ) -> Result<(), NodeError> {
        match input {
            Input::Message {
                message: Message::ActuatorCommand(cmd),
                ..
            } => {
                self.pending = Some(*cmd);
                Ok(())
            }
            Input::Message { topic, .. } => Err(NodeError::refused(
                "chaser",
                format!("unexpected message on {topic}"),
            )),
            Input::Tick => {
                if self.finished {
                    return Ok(());
                }
                let period_s = self.period_ns as f64 * 1e-9;
                // The command for the period that ends now; an expired or missing one shuts
                // every valve.
                let valves = match self.pending.take() {
                    Some(ActuatorCommand {
                        expires_ns,
                        actuation: Actuation::Jets { duty },
                        ..
                    }) if expires_ns >= now_ns => duty.map(|d| d * period_s),
                    _ => [0.0; JET_COUNT],
                };
                let more = self
                    .dock
                    .borrow_mut()
                    .advance(now_ns, valves)
                    .map_err(|e| NodeError::new("chaser", format!("{e:#}")))?;
                self.finished = !more;
                Ok(())
            }
        }
    }
}
