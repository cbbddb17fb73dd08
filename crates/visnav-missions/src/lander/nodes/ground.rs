//! The ground-control node: designates the goal and sends the path its planner chose
//! (`crate::missions::traverse::plan`: waypoints to the site around known hazards over the terrain
//! map that the lander's stereo head builds), and watches the rover's health. It repeats the
//! plan every second, so a rover that restarts, or joins late, gets it without asking.
//!
//! With a [`Replanner`] (the terrain map and the planner), a hazard stop the rover reports is a
//! new obstacle: ground control marks it on the map where the rover's estimate and its hazard
//! sensor's range put its near edge, plans again from the rover to the site, and sends the new
//! path.

use crate::lander::topics;
use nalgebra::Vector2;
use visnav_bus::node::{HEALTH_PERIOD_NS, Input, Node, NodeError, NodeStatus, Output};
use visnav_bus::{
    Frame, GoalDesignation, GoalTarget, HealthReason, Message, NodeId, NodeState, Path, Waypoint,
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

/// What ground control needs to plan again.
#[derive(Debug, Clone)]
pub struct Replanner {
    /// The terrain map with the known hazards, inflated by the rover's radius.
    pub map: visnav_terrain::TraversabilityMap,
    /// The planner's settings.
    pub config: visnav_terrain::PlannerConfig,
    /// The radius given to an obstacle the rover reports (its size is unknown), metres.
    pub reported_obstacle_radius_m: f64,
    /// Where the rover's hazard sensor sits ahead of its centre, metres.
    pub sensor_offset_m: f64,
}

/// The ground-control node.
#[derive(Debug)]
pub struct GroundNode {
    plan: GroundPlan,
    path_id: u32,
    replanner: Option<Replanner>,
    /// The rover's newest estimate `[x, y, heading]` and hazard range, if it had one.
    rover_estimate: Option<([f64; 3], Option<f64>)>,
    reported: Vec<Vector2<f64>>,
    rover: Option<(NodeState, HealthReason, String)>,
}

impl GroundNode {
    /// Ground control with its plan made.
    pub fn new(plan: GroundPlan) -> Self {
        Self {
            plan,
            path_id: 1,
            replanner: None,
            rover_estimate: None,
            reported: Vec::new(),
            rover: None,
        }
    }

    /// Plans again around obstacles the rover reports.
    pub fn with_replanner(mut self, replanner: Replanner) -> Self {
        self.replanner = Some(replanner);
        self
    }

    /// The obstacle a hazard stop reports, marked and planned around; `Ok(true)` if a new path
    /// was made.
    fn replan(&mut self) -> Result<bool, NodeError> {
        let (Some(r), Some((est, Some(range)))) = (self.replanner.as_mut(), self.rover_estimate)
        else {
            return Ok(false);
        };
        let dir = Vector2::new(est[2].cos(), est[2].sin());
        let at = Vector2::new(est[0], est[1]);
        let centre = at + dir * (r.sensor_offset_m + range + r.reported_obstacle_radius_m);
        if self.reported.iter().any(|c| (c - centre).norm() < 0.2) {
            return Ok(false); // already planned around
        }
        self.reported.push(centre);
        r.map
            .add_hazard_disc(centre, r.reported_obstacle_radius_m)
            .map_err(|e| NodeError::new("ground", format!("marking the obstacle: {e}")))?;
        // The rover stopped close to the obstacle, maybe inside its inflated zone on the map:
        // plan from the nearest free point beside or behind it (the rover turns on the spot
        // toward it, which takes its sensor off the obstacle, and drives there first).
        let side = [90.0f64, -90.0, 120.0, -120.0, 150.0, -150.0, 180.0];
        let from = (0..=20)
            .flat_map(|k| {
                side.iter().map(move |deg| {
                    let a = est[2] + deg.to_radians();
                    at + Vector2::new(a.cos(), a.sin()) * (0.05 * f64::from(k))
                })
            })
            .find(|p| r.map.is_free(*p))
            .ok_or_else(|| NodeError::new("ground", "no free ground beside the rover"))?;
        let mut path = visnav_terrain::plan(&r.map, from, self.plan.goal_m, &r.config)
            .map_err(|e| NodeError::new("ground", format!("replanning: {e}")))?;
        if from != at {
            path.waypoints.insert(0, at);
        }
        tracing::info!(
            "ground: obstacle reported at ({:.2}, {:.2}); new path of {} waypoints",
            centre.x,
            centre.y,
            path.waypoints.len()
        );
        self.plan.waypoints = path.waypoints;
        self.path_id += 1;
        Ok(true)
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
            path_id: self.path_id,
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
        vec![topics::ROVER_HEALTH.into(), topics::STATUS.into()]
    }

    fn tick_period_ns(&self) -> u64 {
        HEALTH_PERIOD_NS
    }

    fn health_topic(&self) -> Option<String> {
        Some(topics::GROUND_HEALTH.into())
    }

    fn status(&self) -> NodeStatus {
        NodeStatus::running(match &self.rover {
            Some((s, r, _)) => format!("rover {s:?} ({r:?})"),
            None => "no word from the rover".to_owned(),
        })
    }

    fn start(&mut self, now_ns: u64, out: &mut Vec<Output>) -> Result<(), NodeError> {
        self.messages(now_ns, out);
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
                message: Message::RoverStatus(status),
                ..
            } => {
                self.rover_estimate = Some((status.estimate_in_world, status.hazard_range_m));
            }
            Input::Message {
                message: Message::Health(h),
                ..
            } => {
                let now = (h.state, h.reason, h.detail.clone());
                let changed = self
                    .rover
                    .as_ref()
                    .is_none_or(|r| (r.0, r.1) != (now.0, now.1));
                if changed {
                    tracing::info!("ground: rover {:?} ({:?}) {}", h.state, h.reason, h.detail);
                }
                self.rover = Some(now);
                if h.reason == HealthReason::Hazard && self.replan()? {
                    self.messages(now_ns, out);
                }
            }
            Input::Message { .. } => {}
            Input::Tick => self.messages(now_ns, out),
        }
        Ok(())
    }
}
