//! The simulated lander: its stereo head over the regolith, watching the rover's LED line.
//!
//! One simulated lander for every user: the lander mission's experiment, its continuous
//! tracking, its traverse nodes and their tests (through `visnav_missions::lander`, which adds
//! the marker board on a pseudo-terminal), and the scenario's frames ([`crate::scenario`]).
//! [`LanderSim`] holds the true head, the ground, the LED plate and a renderer per camera;
//! it is told where the rover is and how bright each LED is, and renders both cameras.
//!
//! ```
//! use visnav_sim::lander::{LanderSim, LanderSimConfig};
//! let mut sim = LanderSim::new(&LanderSimConfig::noise_free())?;
//! sim.place_ground_pose(4.0, 0.2, 1.0);
//! let [left, right] = sim.render([1.0; 3], 7)?;
//! assert_eq!((left.width(), left.height()), (480, 640));
//! assert!(sim.truth_leds_in_left()[1].coords.norm() > 3.5);
//! # let _ = right;
//! # Ok::<(), visnav_sim::SimError>(())
//! ```

use crate::SimError;
use crate::render::{GroundPlane, Led, RenderConfig, Renderer, Scene};
use crate::rng::SimRng;
use crate::sensor::SensorConfig;
use crate::terrain::{RegolithConfig, regolith};
use crate::vehicles::lander::{LedPlate, StereoHead, StereoHeadParams};
use crate::vehicles::world_from_ground_body;
use nalgebra::{Isometry3, Point3};
use visnav_geom::StereoRig;
use visnav_image::Image;

/// What the simulated lander is made of.
#[derive(Debug, Clone, PartialEq)]
pub struct LanderSimConfig {
    /// The stereo head.
    pub head: StereoHeadParams,
    /// The rover's LEDs.
    pub plate: LedPlate,
    /// The ground's texture.
    pub ground: RegolithConfig,
    /// The cameras' sensor (noise, bits).
    pub sensor: SensorConfig,
}

impl Default for LanderSimConfig {
    /// The mission's head, 2048 x 2048 texels of regolith at 1 cm, LEDs of flux 150 at 1 m, and
    /// the noisy sensor ([`SensorConfig::noisy`]).
    fn default() -> Self {
        Self {
            head: StereoHeadParams::default(),
            plate: LedPlate {
                flux_at_1m: 150.0,
                ..LedPlate::default()
            },
            ground: RegolithConfig {
                size_texels: 2048,
                metres_per_texel: 0.01,
                ..Default::default()
            },
            sensor: SensorConfig::noisy(),
        }
    }
}

impl LanderSimConfig {
    /// The lander of a scenario file's `lander` mission, with its sensor.
    pub fn from_scenario(lander: &crate::scenario::LanderScenario, sensor: SensorConfig) -> Self {
        Self {
            head: lander.head,
            plate: lander.plate,
            ground: lander.ground,
            sensor,
        }
    }

    /// The default lander with a noise-free sensor.
    pub fn noise_free() -> Self {
        Self {
            sensor: SensorConfig::default(),
            ..Self::default()
        }
    }
}

/// The simulated lander head and the rover's LED plate.
pub struct LanderSim {
    config: LanderSimConfig,
    head: StereoHead,
    true_rig: StereoRig,
    scene: Scene,
    renderers: [Renderer; 2],
    world_from_rover: Isometry3<f64>,
}

impl std::fmt::Debug for LanderSim {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LanderSim")
            .field("head", &self.config.head)
            .field("world_from_rover", &self.world_from_rover)
            .finish()
    }
}

/// The scene's ground plane of a regolith texture.
pub(crate) fn ground_plane(config: &RegolithConfig) -> Result<GroundPlane, SimError> {
    let (texture, _) = regolith(config)?;
    Ok(GroundPlane {
        texture,
        metres_per_texel: config.metres_per_texel,
    })
}

impl LanderSim {
    /// Builds the head, the ground and the renderers; the rover starts at the world origin.
    pub fn new(config: &LanderSimConfig) -> Result<Self, SimError> {
        let head = config.head.build()?;
        let right_from_left = head.world_from_right.inverse() * head.world_from_left;
        let true_rig = StereoRig::from_r_t(
            head.left,
            head.right,
            right_from_left.rotation.to_rotation_matrix().matrix(),
            &right_from_left.translation.vector,
        )?;
        let scene = Scene {
            sky: 0.15,
            illumination: 1.0,
            ir_leak: 1.0,
            ground: Some(ground_plane(&config.ground)?),
            ..Scene::default()
        };
        let render = RenderConfig {
            sensor: config.sensor,
            ..RenderConfig::default()
        };
        let renderers = [
            Renderer::new(head.left, render)?,
            Renderer::new(head.right, render)?,
        ];
        Ok(Self {
            config: config.clone(),
            head,
            true_rig,
            scene,
            renderers,
            world_from_rover: Isometry3::identity(),
        })
    }

    /// What it was built from.
    pub fn config(&self) -> &LanderSimConfig {
        &self.config
    }

    /// The true head: cameras and their poses in the lander (world) frame.
    pub fn head(&self) -> &StereoHead {
        &self.head
    }

    /// The left camera's pose in the lander (world) frame: how fixes in the left camera frame
    /// become ground positions.
    pub fn world_from_left(&self) -> Isometry3<f64> {
        self.head.world_from_left
    }

    /// The true stereo rig (what a perfect calibration would give).
    pub fn true_rig(&self) -> &StereoRig {
        &self.true_rig
    }

    /// The rover's LED plate.
    pub fn plate(&self) -> &LedPlate {
        &self.config.plate
    }

    /// The rover's pose in the world.
    pub fn world_from_rover(&self) -> Isometry3<f64> {
        self.world_from_rover
    }

    /// Puts the rover at a pose in the world.
    pub fn place_rover(&mut self, world_from_rover: Isometry3<f64>) {
        self.world_from_rover = world_from_rover;
    }

    /// Puts the rover on the ground at `(x_m, y_m)` facing `heading` (lander at the origin
    /// looking along +x).
    pub fn place_ground_pose(&mut self, x_m: f64, y_m: f64, heading: f64) {
        self.world_from_rover = world_from_ground_body(x_m, y_m, 0.0, heading);
    }

    /// True back, middle and front LED positions in the left camera frame.
    pub fn truth_leds_in_left(&self) -> [Point3<f64>; 3] {
        let left_from_world = self.head.world_from_left.inverse();
        self.config
            .plate
            .leds_in_body()
            .map(|p| left_from_world * (self.world_from_rover * p))
    }

    /// Renders both cameras, `[left, right]`, with the back, middle and front LEDs at
    /// `levels` (0 off .. 1 full); camera `c`'s sensor noise is seeded with
    /// `SimRng::fork(seed, c)`.
    pub fn render(&mut self, levels: [f64; 3], seed: u64) -> Result<[Image<u8>; 2], SimError> {
        let plate = self.config.plate;
        self.scene.leds.clear();
        for (k, (p, level)) in plate.leds_in_body().iter().zip(levels).enumerate() {
            self.scene.leds.push(Led {
                name: format!("led{k}"),
                position_in_world: self.world_from_rover * p,
                radius_m: plate.radius_m,
                flux_at_1m: plate.flux_at_1m,
                brightness: level,
                on: level > 0.0,
            });
        }
        let world_from_cams = [self.head.world_from_left, self.head.world_from_right];
        let mut out: [Image<u8>; 2] = Default::default();
        for (c, (renderer, image)) in self.renderers.iter_mut().zip(&mut out).enumerate() {
            let mut rng = SimRng::fork(seed, c as u64);
            renderer.render_u8(&self.scene, &world_from_cams[c], &mut rng, image)?;
        }
        Ok(out)
    }
}

/// Frame 0 of the default `lander` scenario (seed `seed`): the head's raw stereo pair of the
/// ground, with the head that took it. Ground control's terrain map, the SGM accuracy test and
/// its peer benchmark all start from this pair.
pub fn scenario_ground_pair(seed: u64) -> Result<(StereoHead, Image<u8>, Image<u8>), SimError> {
    use crate::scenario::{Mission, Scenario, Simulation};
    let mut scenario = Scenario::default_for("lander")?;
    scenario.seed = seed;
    let Mission::Lander(lander) = &scenario.mission else {
        return Err(SimError::MissingView {
            mission: "lander",
            missing: "another mission",
        });
    };
    let head = lander.head.build()?;
    let frame = Simulation::new(&scenario)?
        .step()?
        .ok_or(SimError::MissingView {
            mission: "lander",
            missing: "no frame",
        })?;
    let mut views = frame.views.into_iter();
    let mut take = |name: &'static str, missing: &'static str| {
        views
            .by_ref()
            .find(|v| v.camera_name == name)
            .map(|v| v.image)
            .ok_or(SimError::MissingView {
                mission: "lander",
                missing,
            })
    };
    let left = take("left", "no left camera")?;
    let right = take("right", "no right camera")?;
    Ok((head, left, right))
}
