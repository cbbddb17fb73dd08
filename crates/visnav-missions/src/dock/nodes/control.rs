//! The controller node: it takes the sensor's fixes and, each control period, publishes the
//! jets' duty cycles on [`topics::JETS`](crate::dock::topics::JETS), valid for that period
//! only (a vehicle that hears nothing newer closes its valves). With no fix for the
//! controller's timeout it publishes `Stop`: all jets off.

use crate::dock::controller::{DockController, JetCommand, Mode};
use crate::dock::sensor::chaser_pose_from_message;
use crate::dock::topics;
use visnav_bus::node::{Input, Node, NodeError, NodeStatus, Output};
use visnav_bus::{Actuation, ActuatorCommand, Message, NodeId};

/// The controller node's id on the bus.
pub const CONTROL_ID: NodeId = NodeId(22);

/// The controller node.
#[derive(Debug)]
pub struct DockControlNode {
    controller: DockController,
    period_ns: u64,
    fixes: u64,
    refused: u64,
    last: Option<JetCommand>,
}

impl DockControlNode {
    /// A node running `controller` at its PWM period.
    pub fn new(controller: DockController) -> Self {
        let period_ns = (controller.period_s() * 1e9).round() as u64;
        Self {
            controller,
            period_ns,
            fixes: 0,
            refused: 0,
            last: None,
        }
    }

    /// The last command (reports, tests).
    pub fn last_command(&self) -> Option<&JetCommand> {
        self.last.as_ref()
    }
}

/// The bus message for `command` issued at `now_ns` for `period_ns`.
pub fn jets_message(command: &JetCommand, now_ns: u64, period_ns: u64) -> ActuatorCommand {
    let period_s = period_ns as f64 * 1e-9;
    let actuation = match command.mode {
        Mode::NoFix => Actuation::Stop,
        Mode::Active => Actuation::Jets {
            duty: command.on_s.map(|t| (t / period_s).clamp(0.0, 1.0)),
        },
    };
    ActuatorCommand {
        issued_ns: now_ns,
        expires_ns: now_ns + period_ns,
        actuation,
    }
}

impl Node for DockControlNode {
    fn name(&self) -> &str {
        "dock-control"
    }

    fn id(&self) -> NodeId {
        CONTROL_ID
    }

    fn subscriptions(&self) -> Vec<String> {
        vec![topics::FIX.into()]
    }

    fn tick_period_ns(&self) -> u64 {
        self.period_ns
    }

    fn health_topic(&self) -> Option<String> {
        Some(topics::CONTROL_HEALTH.into())
    }

    fn status(&self) -> NodeStatus {
        let mode = self.last.map_or(Mode::NoFix, |c| c.mode);
        NodeStatus::running(format!(
            "{mode:?}; {} fixes used, {} refused",
            self.fixes, self.refused
        ))
    }

    fn handle(
        &mut self,
        now_ns: u64,
        input: &Input,
        out: &mut Vec<Output>,
    ) -> Result<(), NodeError> {
        match input {
            Input::Message {
                message: Message::PoseFix(fix),
                ..
            } => {
                let used = chaser_pose_from_message(fix).and_then(|(pose, var)| {
                    self.controller.on_fix(fix.time_of_validity_ns, pose, var)
                });
                match used {
                    Ok(()) => {
                        self.fixes += 1;
                        Ok(())
                    }
                    Err(e) => {
                        self.refused += 1;
                        Err(NodeError::refused("dock-control", format!("fix: {e:#}")))
                    }
                }
            }
            Input::Message { topic, .. } => Err(NodeError::refused(
                "dock-control",
                format!("unexpected message on {topic}"),
            )),
            Input::Tick => {
                let cmd = self
                    .controller
                    .command(now_ns)
                    .map_err(|e| NodeError::new("dock-control", format!("{e:#}")))?;
                out.push(Output::new(
                    topics::JETS,
                    Message::ActuatorCommand(jets_message(&cmd, now_ns, self.period_ns)),
                ));
                self.last = Some(cmd);
                Ok(())
            }
        }
    }

    fn stop(&mut self, now_ns: u64, out: &mut Vec<Output>) -> Result<(), NodeError> {
        out.push(Output::new(
            topics::JETS,
            Message::ActuatorCommand(ActuatorCommand {
                issued_ns: now_ns,
                expires_ns: now_ns,
                actuation: Actuation::Stop,
            }),
        ));
        Ok(())
    }
}
