//! The simulated lander of the mission: `visnav_sim::lander::LanderSim` (the true head over
//! the regolith and the rover's LED plate) with the rover's marker board on a real serial line,
//! a pseudo-terminal whose far end is the board's firmware emulator: the LEDs the simulator
//! renders are the ones the emulated firmware lit.

use super::experiment::Placement;
use super::localizer::LanderLocalizer;
use super::source::{self, LedStereoSource, Measurement, StereoImages};
use anyhow::{Context, Result, anyhow};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use std::time::Duration;
use visnav_geom::StereoRig;
use visnav_image::Image;
use visnav_io::markerboard::{
    MarkerBoard, MarkerBoardConfig, MarkerBoardEmulator, MarkerPosition, Pattern, Ring,
};
use visnav_sim::lander::{LanderSim, LanderSimConfig};

/// Whether the simulated cameras add sensor noise.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SensorNoise {
    /// Shot and read noise, as `visnav_sim::sensor::SensorConfig::noisy`.
    On,
    /// Noise-free images.
    Off,
}

/// The camera [`SimulatedLander::place_aimed`] points the LED line at.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AimAt {
    /// The left camera's centre.
    LeftCamera,
    /// The right camera's centre.
    RightCamera,
}

/// The simulated lander: its true stereo head, the ground, the rover's LEDs and a marker board
/// on a real (pseudo-terminal) serial line whose firmware emulator drives the simulated LEDs.
pub struct SimulatedLander {
    sim: LanderSim,
    board: MarkerBoard,
    emulator: MarkerBoardEmulator,
}

impl std::fmt::Debug for SimulatedLander {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SimulatedLander")
            .field("sim", &self.sim)
            .finish()
    }
}

impl SimulatedLander {
    /// The mission's head over the default regolith (`LanderSimConfig::default`), with or
    /// without sensor noise.
    pub fn new(noise: SensorNoise) -> Result<Self> {
        let config = match noise {
            SensorNoise::On => LanderSimConfig::default(),
            SensorNoise::Off => LanderSimConfig::noise_free(),
        };
        Self::with_config(&config)
    }

    /// A simulated lander built from `config`, its marker board's emulator started.
    pub fn with_config(config: &LanderSimConfig) -> Result<Self> {
        let sim = LanderSim::new(config).context("building the simulated lander")?;
        let emulator =
            MarkerBoardEmulator::spawn(true).context("starting the marker-board emulator")?;
        let board = MarkerBoard::open(
            MarkerBoardConfig::new(emulator.port_path())
                .with_acknowledge(Duration::from_millis(500)),
        )
        .context("opening the marker board")?;
        Ok(Self {
            sim,
            board,
            emulator,
        })
    }

    /// The simulated head and plate.
    pub fn sim(&self) -> &LanderSim {
        &self.sim
    }

    /// The lander's left camera pose in the lander (world) frame: how fixes in the left camera
    /// frame become ground positions.
    pub fn world_from_left(&self) -> Isometry3<f64> {
        self.sim.world_from_left()
    }

    /// The true stereo rig (what a perfect calibration would give).
    pub fn true_rig(&self) -> &StereoRig {
        self.sim.true_rig()
    }

    /// The marker board driver (a real serial port).
    pub fn board(&mut self) -> &mut MarkerBoard {
        &mut self.board
    }

    /// Puts the rover at a placement.
    pub fn place(&mut self, p: &Placement) {
        if p.overlap {
            // The LED line along the ray from the left camera through the middle LED: all
            // three LEDs then project onto one pixel.
            self.place_aimed(p, AimAt::LeftCamera, 0.0);
        } else {
            self.place_on_ground(p);
        }
    }

    /// The rover on the ground at `p`'s range, bearing and heading (head at the world origin
    /// looking along +x, 1.2 m up).
    fn place_on_ground(&mut self, p: &Placement) {
        let (x, y) = (p.range_m * p.bearing.cos(), p.range_m * p.bearing.sin());
        self.sim.place_ground_pose(x, y, p.bearing + p.heading);
    }

    /// Puts the rover at `p`'s range and bearing with its LED line aimed along the ray from
    /// `camera` through the middle LED, then turned by `turn_rad` about the vertical: with no
    /// turn the three LEDs overlap exactly in that camera's image, a small turn spreads them
    /// by a few pixels (partly merged spots).
    pub fn place_aimed(&mut self, p: &Placement, camera: AimAt, turn_rad: f64) {
        self.place_on_ground(p);
        let middle_in_body = self.sim.plate().leds_in_body()[1];
        let middle = self.sim.world_from_rover() * middle_in_body;
        let world_from_left = self.sim.world_from_left();
        let left_from_camera = match camera {
            AimAt::LeftCamera => Vector3::zeros(),
            AimAt::RightCamera => self.sim.true_rig().right_centre_in_left(),
        };
        let centre = world_from_left * Point3::from(left_from_camera);
        let dir = (middle - centre).normalize();
        let turn = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), turn_rad);
        let rotation = turn
            * UnitQuaternion::rotation_between(&Vector3::x(), &dir)
                .unwrap_or_else(UnitQuaternion::identity);
        let t = middle.coords - rotation * middle_in_body.coords;
        self.sim
            .place_rover(Isometry3::from_parts(Translation3::from(t), rotation));
    }

    /// True back, middle and front LED positions in the left camera frame.
    pub fn truth_leds_in_left(&self) -> [Point3<f64>; 3] {
        self.sim.truth_leds_in_left()
    }

    /// Lights the LEDs `lit` through the marker board (on the outer ring), then renders both
    /// cameras with the LEDs as the board's firmware lit them: `[left, right]`, the sensor
    /// noise of camera `c` seeded with `SimRng::fork(seed, c)`.
    pub fn capture_pair(&mut self, lit: [bool; 3], seed: u64) -> Result<[Image<u8>; 2]> {
        self.board
            .set_pattern(Pattern::on_ring(Ring::Outer, lit))
            .context("marker board: pattern")?;
        let state = self.emulator.reader().state();
        let mut levels = [0.0; 3];
        for (k, level) in levels.iter_mut().enumerate() {
            let position = MarkerPosition::from_index(k).ok_or_else(|| anyhow!("LED index {k}"))?;
            *level = state.led_level(position, Ring::Outer);
        }
        Ok(self.sim.render(levels, seed)?)
    }

    /// [`Self::capture_pair`] with the noise seed of the frame with LEDs `lit` in the
    /// measurement cycle seeded `cycle_seed` ([`frame_seed`]).
    pub fn capture_in_cycle(&mut self, lit: [bool; 3], cycle_seed: u64) -> Result<StereoImages> {
        self.capture_pair(lit, frame_seed(cycle_seed, lit))
    }

    /// Renders an on/off set with the given LEDs lit: `[left_on, left_off, right_on, right_off]`
    /// (the dark frame's noise seeded with `seed ^ 0x0FF`, as in [`Self::measure`]).
    pub fn capture_set(&mut self, lit: [bool; 3], seed: u64) -> Result<[Image<u8>; 4]> {
        let [left_on, right_on] = self.capture_pair(lit, seed)?;
        let [left_off, right_off] = self.capture_pair([false; 3], frame_seed(seed, [false; 3]))?;
        Ok([left_on, left_off, right_on, right_off])
    }

    /// Sets the outer LEDs' brightness from the paper's law for a range (metres).
    pub fn set_brightness_for_range(&mut self, range_m: f64) -> Result<()> {
        source::set_brightness_for_range(&mut self.board, range_m)
    }

    /// One measurement cycle, its noise seeded from `cycle_seed` ([`frame_seed`]): an on/off
    /// pair, and the sequential frames if the pair fails ([`source::measure`]).
    pub fn measure(
        &mut self,
        localizer: &mut LanderLocalizer,
        cycle_seed: u64,
    ) -> Result<Measurement> {
        let mut cycle = OneCycle {
            sim: self,
            cycle_seed,
        };
        source::measure(localizer, &mut cycle)?
            .ok_or_else(|| anyhow!("the simulated head took no frame"))
    }
}

/// The noise seed of the frame with LEDs `lit` in the measurement cycle seeded `cycle_seed`:
/// the lit frame's is the cycle's, the dark frame's `^ 0x0FF`, LED k's one-hot frame's
/// `^ (0x100 + k)`.
pub fn frame_seed(cycle_seed: u64, lit: [bool; 3]) -> u64 {
    match lit {
        [true, true, true] => cycle_seed,
        [false, false, false] => cycle_seed ^ 0x0FF,
        [true, false, false] => cycle_seed ^ 0x100,
        [false, true, false] => cycle_seed ^ 0x101,
        [false, false, true] => cycle_seed ^ 0x102,
        _ => cycle_seed ^ 0x1FF,
    }
}

/// The simulated head as a source for one measurement cycle.
struct OneCycle<'a> {
    sim: &'a mut SimulatedLander,
    cycle_seed: u64,
}

impl LedStereoSource for OneCycle<'_> {
    fn describe(&self) -> String {
        "the simulated lander head".to_owned()
    }

    fn capture(&mut self, lit: [bool; 3]) -> Result<Option<StereoImages>> {
        Ok(Some(self.sim.capture_in_cycle(lit, self.cycle_seed)?))
    }

    fn lights_leds_singly(&self) -> bool {
        true
    }

    fn set_brightness_for_range(&mut self, range_m: f64) -> Result<()> {
        self.sim.set_brightness_for_range(range_m)
    }
}

impl SimulatedLander {
    /// Puts the rover at a ground pose (lander at the origin looking along +x).
    pub fn place_pose(&mut self, x_m: f64, y_m: f64, heading: f64) {
        self.sim.place_ground_pose(x_m, y_m, heading);
    }
}
