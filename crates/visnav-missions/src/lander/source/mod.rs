//! Where the lander's images come from: a [`LedStereoSource`] takes one stereo frame with the
//! rover's LEDs lit as asked, and the node never knows which kind it was handed.
//!
//! - [`BoardAndCameras`]: hardware. The marker board (a real serial port) lights the LEDs, then
//!   two cameras (`visnav_io::source::StereoSource`: V4L2 devices, a recording, image files)
//!   take the frame.
//! - [`SetFiles`]: on/off sets recorded to image files (the `visnav localize stereo` manifest):
//!   the on frames of a set when all LEDs are asked for, its off frames when none are. It cannot
//!   light LEDs one at a time, so the sequential fallback is not available.
//! - [`SimulatedSets`]: the simulator. Its marker board is the firmware emulator on a
//!   pseudo-terminal, and the rover is where the simulated vehicle's truth topic says: the
//!   source subscribes to it, the node does not.
//!
//! [`measure`] is the lander's measurement on any of them: an on/off pair (with LEDs merged in
//! an image, the model fit to both images' blobs) and, only when that set cannot be solved
//! and the source can light LEDs singly, the one-hot frames against the pair's dark frame.

use super::localizer::{FixMode, LanderLocalizer, MergedLeds, SetFix};
use anyhow::{Context, Result, anyhow};
use std::time::{Duration, Instant};
use visnav_bus::Message;
use visnav_image::Image;
use visnav_pose::constellation::LineFix;

/// The [`LedStereoSource`] methods a wrapper of another source hands on to it unchanged
/// (`inner`: the field holding the wrapped `Box<dyn LedStereoSource>`).
macro_rules! delegate_to_inner {
    () => {
        fn lights_leds_singly(&self) -> bool {
            self.inner.lights_leds_singly()
        }

        fn set_brightness_for_range(&mut self, range_m: f64) -> anyhow::Result<()> {
            self.inner.set_brightness_for_range(range_m)
        }

        fn exhausted(&self) -> bool {
            self.inner.exhausted()
        }

        fn subscriptions(&self) -> Vec<String> {
            self.inner.subscriptions()
        }

        fn observe(&mut self, topic: &str, message: &visnav_bus::Message) {
            self.inner.observe(topic, message);
        }
    };
}

mod board;
mod faults;
mod files;
mod recorded;
mod simulated;

pub use board::{BoardAndCameras, set_brightness_for_range};
pub use faults::{FaultWindow, FaultySource, LanderFault};
pub use files::SetFiles;
pub use recorded::{FrameRecordingSource, LIT_TOPIC, RecordedLedFrames};
pub use simulated::SimulatedSets;

/// One stereo frame: `[left, right]` grey images.
pub type StereoImages = [Image<u8>; 2];

/// Takes stereo frames with chosen LEDs of the rover lit.
pub trait LedStereoSource {
    /// What it is, for logs (`"marker board /dev/ttyUSB0, cameras /dev/video0 /dev/video1"`).
    fn describe(&self) -> String;
    /// One stereo frame with the LEDs `lit` (back, middle, front) on and the others off.
    /// `Ok(None)`: nothing to take now (the source is exhausted, or the simulated rover has
    /// not appeared yet).
    fn capture(&mut self, lit: [bool; 3]) -> Result<Option<StereoImages>>;
    /// Whether it can light the LEDs one at a time (needed by the sequential fallback).
    fn lights_leds_singly(&self) -> bool;
    /// Sets the LEDs' brightness for a rover at `range_m` (the paper's law); a source without
    /// a board ignores it.
    fn set_brightness_for_range(&mut self, range_m: f64) -> Result<()>;
    /// The node's clock, before each measurement (for sources that schedule things, such as
    /// [`FaultySource`]).
    fn at(&mut self, now_ns: u64) {
        let _ = now_ns;
    }
    /// Whether it has run out for good (image files), as opposed to having nothing yet.
    fn exhausted(&self) -> bool {
        false
    }
    /// Bus keys the source itself needs (the simulator: the rover's truth).
    fn subscriptions(&self) -> Vec<String> {
        Vec::new()
    }
    /// A message on one of [`LedStereoSource::subscriptions`].
    fn observe(&mut self, topic: &str, message: &Message) {
        let _ = (topic, message);
    }
}

/// A measurement: the fix, how it was obtained, and the localizer's own time (detection and
/// fit, both cameras; acquisition excluded).
#[derive(Debug, Clone)]
pub struct Measurement {
    /// The LED line fix in the left camera frame.
    pub fix: LineFix,
    /// One on/off pair, or the sequential frames after it.
    pub mode: FixMode,
    /// Time spent in the localizer.
    pub localizer_time: Duration,
}

/// The lander's measurement from `source`: an on/off pair and, if it cannot be solved and the
/// source can light LEDs singly, three one-hot frames against the pair's dark frame.
/// `Ok(None)` when the source had nothing to take.
pub fn measure(
    localizer: &mut LanderLocalizer,
    source: &mut dyn LedStereoSource,
) -> Result<Option<Measurement>> {
    let Some(on) = source.capture([true; 3])? else {
        return Ok(None);
    };
    let off = source
        .capture([false; 3])?
        .ok_or_else(|| anyhow!("{}: no dark frame after the lit one", source.describe()))?;
    // Real sensors never give two identical frames: identical lit and dark frames are a camera
    // that stopped (frozen, or repeating its last frame) or a marker board that no longer
    // switches the LEDs with no light reaching the sensor from them.
    if on == off {
        return Err(anyhow!(
            "{}: the lit and dark frames are identical (a frozen camera, duplicated frames, \
             or LEDs that did not switch)",
            source.describe()
        ));
    }
    let start = Instant::now();
    let pair = localizer.fix_set(
        &on[0].view(),
        &off[0].view(),
        &on[1].view(),
        &off[1].view(),
        MergedLeds::Fit,
    );
    let mut localizer_time = start.elapsed();
    let pair_error = match pair {
        Ok(SetFix { fix, mode }) => {
            return Ok(Some(Measurement {
                fix,
                mode,
                localizer_time,
            }));
        }
        Err(e) => e,
    };
    if !source.lights_leds_singly() {
        return Err(pair_error);
    }
    let mut singles = Vec::with_capacity(3);
    for k in 0..3 {
        let mut lit = [false; 3];
        lit[k] = true;
        singles.push(
            source
                .capture(lit)?
                .ok_or_else(|| anyhow!("{}: no frame for LED {k}", source.describe()))?,
        );
    }
    let start = Instant::now();
    let left = [0, 1, 2].map(|k| singles[k][0].view());
    let right = [0, 1, 2].map(|k| singles[k][1].view());
    let fix = localizer.fix_sequential(&left, &off[0].view(), &right, &off[1].view());
    localizer_time += start.elapsed();
    Ok(Some(Measurement {
        fix: fix.context("sequential frames after the pair failed")?,
        mode: FixMode::Sequential,
        localizer_time,
    }))
}
