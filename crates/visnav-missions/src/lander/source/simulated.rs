//! The lander's source on the simulator.

use super::{LedStereoSource, StereoImages};
use crate::lander::simulated::SimulatedLander;
use crate::lander::topics;
use anyhow::Result;
use visnav_bus::{Message, Orientation};

/// The simulator: the simulated head renders what its cameras see of the rover, with the LEDs
/// the emulated marker board lit; the rover is where the simulated vehicle's truth says.
#[derive(Debug)]
pub struct SimulatedSets {
    sim: SimulatedLander,
    seed: u64,
    cycle: u64,
    cycle_seed: u64,
    seen_rover: bool,
}

impl SimulatedSets {
    /// The simulated head `sim`, its sensor noise seeded from `seed` (a new seed each
    /// measurement cycle).
    pub fn new(sim: SimulatedLander, seed: u64) -> Self {
        Self {
            sim,
            seed,
            cycle: 0,
            cycle_seed: 0,
            seen_rover: false,
        }
    }

    /// The simulated head.
    pub fn sim(&self) -> &SimulatedLander {
        &self.sim
    }
}

impl LedStereoSource for SimulatedSets {
    fn describe(&self) -> String {
        "the simulated lander head".to_owned()
    }

    fn capture(&mut self, lit: [bool; 3]) -> Result<Option<StereoImages>> {
        if !self.seen_rover {
            return Ok(None); // the simulated rover has not appeared yet
        }
        if lit == [true; 3] {
            // A lit frame starts a measurement cycle (SimulatedLander::measure's schedule).
            self.cycle_seed = self.seed.wrapping_mul(1_000_003).wrapping_add(self.cycle);
            self.cycle += 1;
        }
        Ok(Some(self.sim.capture_in_cycle(lit, self.cycle_seed)?))
    }

    fn lights_leds_singly(&self) -> bool {
        true
    }

    fn set_brightness_for_range(&mut self, range_m: f64) -> Result<()> {
        self.sim.set_brightness_for_range(range_m)
    }

    fn subscriptions(&self) -> Vec<String> {
        vec![topics::TRUTH.into()]
    }

    fn observe(&mut self, topic: &str, message: &Message) {
        if let (topics::TRUTH, Message::PoseFix(truth)) = (topic, message)
            && let Orientation::Heading {
                heading_in_reference: h,
            } = truth.orientation
        {
            let p = truth.position_in_reference_m;
            self.sim.place_pose(p[0], p[1], h[1].atan2(h[0]));
            self.seen_rover = true;
        }
    }
}
