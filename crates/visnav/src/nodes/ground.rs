//! The ground-control node: designates the goal and sends the path its planner chose
//! (`crate::missions::traverse::plan`: waypoints to the site around known hazards over the terrain
//! map that the lander's stereo head builds), and watches the rover's health. It repeats the
//! plan every second, so a rover that restarts, or joins late, gets it without asking.

use super::rover::HEALTH_PERIOD_NS;
use super::topics;
use nalgebra::Vector2;
use visnav_bus::node::{Input, Node, NodeError, Output};
use visnav_bus::{
    Frame, GoalDesignation, GoalTarget, Health, HealthReason, Message, NodeId, NodeState, Path,
    Waypoint,
};

/// The ground node's id on the bus.
pub const GROUND_ID: NodeId = NodeId(1);

/// What ground control sends.
#[derive(Debug, Clone, PartialEq)]
pub struct GroundPlan {
    /// The designated site, world frame, metres.
    pub goal_m: Vector2<f64>,
    /// The path's waypoints from the rover's start to the site, world frame, metres.
    pub waypoints: Vec<Vector2<f64>>,
    /// How far the rover may leave the path, metres.
    pub off_track_margin_m: f64,
    /// The rover's speed, m/s.
    pub speed_m_per_s: f64,
}

/// The ground-control node.
#[derive(Debug)]
pub struct GroundNode {
    plan: GroundPlan,
    rover: Option<(NodeState, HealthReason, String)>,
    sent: u64,
    received: u64,
}

impl GroundNode {
    /// Ground control with its plan made.
    pub fn new(plan: GroundPlan) -> Self {
        Self {
            plan,
            rover: None,
            sent: 0,
            received: 0,
        }
    }

    fn messages(&self, now_ns: u64, out: &mut Vec<Output>) {
        let goal = GoalDesignation {
            goal_id: 1,
            issued_ns: now_ns,
            target: GoalTarget::Position {
                frame: Frame::World,
                position_m: [self.plan.goal_m.x, self.plan.goal_m.y, 0.0],
            },
            arrival_radius_m: 0.1,
        };
        let path = Path {
            path_id: 1,
            goal_id: 1,
            issued_ns: now_ns,
            frame: Frame::World,
            off_track_margin_m: self.plan.off_track_margin_m,
            waypoints: self
                .plan
                .waypoints
                .iter()
                .map(|w| Waypoint {
                    position_m: [w.x, w.y, 0.0],
                    speed_m_per_s: self.plan.speed_m_per_s,
                })
                .collect(),
        };
        out.push(Output::new(topics::GOAL, Message::Goal(goal)));
        out.push(Output::new(topics::PATH, Message::Path(path)));
    }
}

impl Node for GroundNode {
    fn name(&self) -> &str {
        "ground"
    }

    fn id(&self) -> NodeId {
        GROUND_ID
    }

    fn subscriptions(&self) -> Vec<String> {
        vec![topics::ROVER_HEALTH.into()]
    }

    fn tick_period_ns(&self) -> u64 {
        HEALTH_PERIOD_NS
    }

    fn start(&mut self, now_ns: u64, out: &mut Vec<Output>) -> Result<(), NodeError> {
        self.messages(now_ns, out);
        self.sent += out.len() as u64;
        Ok(())
    }

    fn handle(
        &mut self,
        now_ns: u64,
        input: &Input,
        out: &mut Vec<Output>,
    ) -> Result<(), NodeError> {
        match input {
            Input::Message {
                message: Message::Health(h),
                ..
            } => {
                self.received += 1;
                let now = (h.state, h.reason, h.detail.clone());
                if self
                    .rover
                    .as_ref()
                    .is_none_or(|r| (r.0, r.1) != (now.0, now.1))
                {
                    tracing::info!("ground: rover {:?} ({:?}) {}", h.state, h.reason, h.detail);
                }
                self.rover = Some(now);
            }
            Input::Message { .. } => {}
            Input::Tick => {
                self.messages(now_ns, out);
                let detail = match &self.rover {
                    Some((s, r, _)) => format!("rover {s:?} ({r:?})"),
                    None => "no word from the rover".to_owned(),
                };
                out.push(Output::new(
                    topics::GROUND_HEALTH,
                    Message::Health(Health {
                        time_ns: now_ns,
                        state: NodeState::Running,
                        reason: HealthReason::Nominal,
                        packets_sent: self.sent,
                        packets_received: self.received,
                        packets_dropped: 0,
                        packets_rejected: 0,
                        detail,
                    }),
                ));
                self.sent += out.len() as u64;
            }
        }
        Ok(())
    }
}
