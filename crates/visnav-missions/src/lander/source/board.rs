//! The lander's source on hardware: a marker board and two cameras.

use super::{LedStereoSource, StereoImages};
use anyhow::{Context, Result};
use visnav_control::brightness::BrightnessLaw;
use visnav_io::markerboard::{Brightness, MarkerBoard, Pattern, Ring};

/// Sets the outer LEDs' brightness from the paper's law for a rover at `range_m`.
pub fn set_brightness_for_range(board: &mut MarkerBoard, range_m: f64) -> Result<()> {
    let level = BrightnessLaw::default().level(range_m * 1000.0)?;
    board
        .set_brightness(Ring::Outer, Brightness::new(level)?)
        .context("marker board: brightness")?;
    Ok(())
}
use visnav_io::source::StereoSource;

/// Hardware: the marker board lights the LEDs, the cameras take the frame.
pub struct BoardAndCameras {
    board: MarkerBoard,
    cameras: Box<dyn StereoSource + Send>,
}

impl std::fmt::Debug for BoardAndCameras {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BoardAndCameras")
            .field("cameras", &self.cameras.describe())
            .finish()
    }
}

impl BoardAndCameras {
    /// A marker board (opened) and a stereo camera source.
    pub fn new(board: MarkerBoard, cameras: Box<dyn StereoSource + Send>) -> Self {
        Self { board, cameras }
    }
}

impl LedStereoSource for BoardAndCameras {
    fn describe(&self) -> String {
        format!("marker board and {}", self.cameras.describe())
    }

    fn capture(&mut self, lit: [bool; 3]) -> Result<Option<StereoImages>> {
        self.board
            .set_pattern(Pattern::on_ring(Ring::Outer, lit))
            .context("marker board: pattern")?;
        let frame = self
            .cameras
            .capture()
            .with_context(|| format!("capturing from {}", self.cameras.describe()))?;
        Ok(frame.map(|f| [f.left.image, f.right.image]))
    }

    fn lights_leds_singly(&self) -> bool {
        true
    }

    fn set_brightness_for_range(&mut self, range_m: f64) -> Result<()> {
        set_brightness_for_range(&mut self.board, range_m)
    }
}
