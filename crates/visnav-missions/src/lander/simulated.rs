//! The simulated lander: the true head, the ground, the rover's LEDs and the marker board.

use super::experiment::Placement;
use super::localizer::{FixMode, LanderLocalizer};
use anyhow::{Context, Result, anyhow};
use nalgebra::{Isometry3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use std::time::{Duration, Instant};
use visnav_control::brightness::BrightnessLaw;
use visnav_geom::StereoRig;
use visnav_image::Image;
use visnav_io::markerboard::{
    Brightness, MarkerBoard, MarkerBoardConfig, MarkerBoardEmulator, MarkerPosition, Pattern, Ring,
};
use visnav_pose::constellation::LineFix;
use visnav_sim::render::{GroundPlane, Led, RenderConfig, Renderer, Scene};
use visnav_sim::rng::SimRng;
use visnav_sim::sensor::SensorConfig;
use visnav_sim::terrain::{RegolithConfig, regolith};
use visnav_sim::vehicles::lander::{LedPlate, StereoHeadParams};
use visnav_sim::vehicles::world_from_ground_body;

/// The simulated lander: its true stereo head, the ground, the rover's LEDs and a marker board
/// on a real (pseudo-terminal) serial line whose firmware emulator drives the simulated LEDs.
pub struct SimulatedLander {
    head_params: StereoHeadParams,
    /// `world_from_left`, `world_from_right` of the true head.
    world_from_cams: [Isometry3<f64>; 2],
    true_rig: StereoRig,
    scene: Scene,
    renderers: [Renderer; 2],
    plate: LedPlate,
    world_from_rover: Isometry3<f64>,
    board: MarkerBoard,
    emulator: MarkerBoardEmulator,
    images: Vec<Image<u8>>,
}

impl std::fmt::Debug for SimulatedLander {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SimulatedLander")
            .field("head", &self.head_params)
            .finish()
    }
}
fn rows3(m: &Rotation3<f64>) -> nalgebra::Matrix3<f64> {
    *m.matrix()
}

impl SimulatedLander {
    /// The head of `StereoHeadParams::default()` over the default regolith, noise on or off.
    pub fn new(noisy: bool) -> Result<Self> {
        let head_params = StereoHeadParams::default();
        let head = head_params.build()?;
        let right_from_left = head.world_from_right.inverse() * head.world_from_left;
        let r = rows3(&right_from_left.rotation.to_rotation_matrix());
        let true_rig = StereoRig::from_r_t(
            head.left,
            head.right,
            &r,
            &right_from_left.translation.vector,
        )?;
        let ground = RegolithConfig {
            size_texels: 2048,
            metres_per_texel: 0.01,
            ..Default::default()
        };
        let (texture, _) = regolith(&ground)?;
        let scene = Scene {
            sky: 0.15,
            illumination: 1.0,
            ir_leak: 1.0,
            ground: Some(GroundPlane {
                texture,
                metres_per_texel: ground.metres_per_texel,
            }),
            ..Scene::default()
        };
        let sensor = if noisy {
            SensorConfig::noisy()
        } else {
            SensorConfig::default()
        };
        let config = RenderConfig {
            sensor,
            ..RenderConfig::default()
        };
        let renderers = [
            Renderer::new(head.left, config)?,
            Renderer::new(head.right, config)?,
        ];
        let emulator =
            MarkerBoardEmulator::spawn(true).context("starting the marker-board emulator")?;
        let board = MarkerBoard::open(
            MarkerBoardConfig::new(emulator.port_path())
                .with_acknowledge(Duration::from_millis(500)),
        )
        .context("opening the marker board")?;
        let plate = LedPlate {
            flux_at_1m: 150.0,
            ..LedPlate::default()
        };
        Ok(Self {
            head_params,
            world_from_cams: [head.world_from_left, head.world_from_right],
            true_rig,
            scene,
            renderers,
            plate,
            world_from_rover: Isometry3::identity(),
            board,
            emulator,
            images: Vec::new(),
        })
    }

    /// The lander's left camera pose in the lander (world) frame: how fixes in the left camera
    /// frame become ground positions.
    pub fn world_from_left(&self) -> Isometry3<f64> {
        self.world_from_cams[0]
    }

    /// The true stereo rig (what a perfect calibration would give).
    pub fn true_rig(&self) -> &StereoRig {
        &self.true_rig
    }

    /// The marker board driver (a real serial port).
    pub fn board(&mut self) -> &mut MarkerBoard {
        &mut self.board
    }

    /// Puts the rover at a placement.
    pub fn place(&mut self, p: &Placement) {
        // Head at the world origin looking along +x, 1.2 m up.
        let (x, y) = (p.range_m * p.bearing.cos(), p.range_m * p.bearing.sin());
        let line_of_sight = p.bearing;
        self.world_from_rover = world_from_ground_body(x, y, 0.0, line_of_sight + p.heading);
        if p.overlap {
            // Orient the body's x axis (the LED line) along the ray from the left camera
            // through the middle LED: all three LEDs then project onto one pixel.
            let middle_in_body = self.plate.leds_in_body()[1];
            let middle = self.world_from_rover * middle_in_body;
            let camera = Point3::from(self.world_from_cams[0].translation.vector);
            let dir = (middle - camera).normalize();
            let rotation = UnitQuaternion::rotation_between(&Vector3::x(), &dir)
                .unwrap_or_else(UnitQuaternion::identity);
            let t = middle.coords - rotation * middle_in_body.coords;
            self.world_from_rover = Isometry3::from_parts(Translation3::from(t), rotation);
        }
    }

    /// True back, middle and front LED positions in the left camera frame.
    pub fn truth_leds_in_left(&self) -> [Point3<f64>; 3] {
        let left_from_world = self.world_from_cams[0].inverse();
        self.plate
            .leds_in_body()
            .map(|p| left_from_world * (self.world_from_rover * p))
    }

    /// Sets the LEDs through the marker board (pattern on the outer ring and brightness), then
    /// renders both cameras with the LEDs as the board's firmware lit them. Returns
    /// `[left, right]` indices into the internal image list.
    fn capture(&mut self, pattern: Pattern, rng_seed: u64) -> Result<[usize; 2]> {
        self.board
            .set_pattern(pattern)
            .context("marker board: pattern")?;
        let state = self.emulator.reader().state();
        self.scene.leds.clear();
        for (k, p) in self.plate.leds_in_body().iter().enumerate() {
            let position = MarkerPosition::from_index(k).ok_or_else(|| anyhow!("LED index {k}"))?;
            let level = state.led_level(position, Ring::Outer);
            self.scene.leds.push(Led {
                name: format!("led{k}"),
                position_in_world: self.world_from_rover * p,
                radius_m: self.plate.radius_m,
                flux_at_1m: self.plate.flux_at_1m,
                brightness: level,
                on: level > 0.0,
            });
        }
        let mut out = [0; 2];
        for (c, renderer) in self.renderers.iter_mut().enumerate() {
            let mut rng = SimRng::fork(rng_seed, c as u64);
            let mut image = Image::default();
            renderer.render_u8(&self.scene, &self.world_from_cams[c], &mut rng, &mut image)?;
            self.images.push(image);
            out[c] = self.images.len() - 1;
        }
        Ok(out)
    }

    /// Renders an on/off set with the given LEDs lit: `[left_on, left_off, right_on, right_off]`.
    pub fn capture_set(&mut self, lit: [bool; 3], seed: u64) -> Result<[Image<u8>; 4]> {
        self.images.clear();
        let on = self.capture(Pattern::on_ring(Ring::Outer, lit), seed)?;
        let off = self.capture(Pattern::OFF, seed ^ 0x0FF)?;
        let im = &self.images;
        Ok([
            im[on[0]].clone(),
            im[off[0]].clone(),
            im[on[1]].clone(),
            im[off[1]].clone(),
        ])
    }

    /// Sets the outer LEDs' brightness from the paper's law for a range (metres).
    pub fn set_brightness_for_range(&mut self, range_m: f64) -> Result<()> {
        let level = BrightnessLaw::default().level(range_m * 1000.0)?;
        self.board
            .set_brightness(Ring::Outer, Brightness::new(level)?)
            .context("marker board: brightness")?;
        Ok(())
    }

    /// One measurement: an on/off pair, and the sequential frames if the pair fails.
    pub fn measure(
        &mut self,
        localizer: &mut LanderLocalizer,
        seed: u64,
        time: &mut Duration,
    ) -> Result<(LineFix, FixMode)> {
        self.images.clear();
        let on = self.capture(Pattern::on_ring(Ring::Outer, [true; 3]), seed)?;
        let off = self.capture(Pattern::OFF, seed ^ 0x0FF)?;
        let start = Instant::now();
        let pair = {
            let im = &self.images;
            localizer.fix_pair(
                &im[on[0]].view(),
                &im[off[0]].view(),
                &im[on[1]].view(),
                &im[off[1]].view(),
            )
        };
        *time += start.elapsed();
        if let Ok(fix) = pair {
            return Ok((fix, FixMode::Pair));
        }
        let mut singles = [[0usize; 2]; 3];
        for (k, s) in singles.iter_mut().enumerate() {
            let mut lit = [false; 3];
            lit[k] = true;
            *s = self.capture(
                Pattern::on_ring(Ring::Outer, lit),
                seed ^ (0x100 + k as u64),
            )?;
        }
        let start = Instant::now();
        let im = &self.images;
        let left = singles.map(|s| im[s[0]].view());
        let right = singles.map(|s| im[s[1]].view());
        let fix = localizer.fix_sequential(&left, &im[off[0]].view(), &right, &im[off[1]].view());
        *time += start.elapsed();
        Ok((fix?, FixMode::Sequential))
    }
}
impl SimulatedLander {
    /// Puts the rover at a ground pose (lander at the origin looking along +x).
    pub fn place_pose(&mut self, x_m: f64, y_m: f64, heading: f64) {
        self.world_from_rover = world_from_ground_body(x_m, y_m, 0.0, heading);
    }
}
