//! Fault injection for the lander's images: any [`LedStereoSource`] wrapped so that, in chosen
//! windows of the node's clock, its frames fail the way real ones do.
//!
//! Each [`LanderFault`] is what a camera, the marker board or the scene does in the field; the
//! lander and the rover must notice it (no fix is better than a wrong one), degrade as the
//! README's fault table says (the rover holds when its fixes go stale) and recover when it
//! clears. `crates/visnav-missions/tests/lander_faults.rs` runs the traverse through each.

use super::{LedStereoSource, StereoImages};
pub use crate::common::faults::FaultWindow;
use crate::common::faults::paint_disc;
use anyhow::{Result, anyhow};

/// A fault of the lander's images.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LanderFault {
    /// One LED (0 back, 1 middle, 2 front) hidden from both cameras (a wheel, a rock, dust):
    /// it never lights in the images.
    OccludedLed(usize),
    /// A sun glint: a saturated disc in one camera's image that looks like an LED. `flashing`:
    /// only in the lit frames (a reflection that catches the sun as the LEDs come on, the worst
    /// case for differential images); otherwise in every frame (a static glint, which the
    /// on/off difference cancels).
    Glint {
        /// 0 left, 1 right.
        camera: usize,
        /// Its centre, pixels.
        centre_px: [f64; 2],
        /// Its radius, pixels.
        radius_px: f64,
        /// Only in the lit frames.
        flashing: bool,
    },
    /// Every frame lost (the camera link drops them): the capture fails.
    DroppedFrames,
    /// Every frame delivered twice: each capture after a fresh one repeats it.
    DuplicatedFrames,
    /// The cameras keep delivering their last frame.
    FrozenCamera,
    /// The marker board stops answering: the LEDs stay as they were when it stuck.
    StuckBoard,
}

/// A source with faults injected in windows of the node's clock ([`LedStereoSource::at`]).
pub struct FaultySource {
    inner: Box<dyn LedStereoSource>,
    windows: Vec<FaultWindow<LanderFault>>,
    now_ns: u64,
    /// The last frame delivered (frozen and duplicated frames repeat it).
    last: Option<StereoImages>,
    /// Whether the last frame delivered was a repeat.
    repeated: bool,
    /// The LEDs as the board last set them.
    board_lit: [bool; 3],
}

impl std::fmt::Debug for FaultySource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FaultySource")
            .field("inner", &self.inner.describe())
            .field("windows", &self.windows)
            .finish()
    }
}

impl FaultySource {
    /// `inner` with the faults of `windows`.
    pub fn new(inner: Box<dyn LedStereoSource>, windows: Vec<FaultWindow<LanderFault>>) -> Self {
        Self {
            inner,
            windows,
            now_ns: 0,
            last: None,
            repeated: false,
            board_lit: [false; 3],
        }
    }
}

impl LedStereoSource for FaultySource {
    fn describe(&self) -> String {
        format!("{} (faults injected)", self.inner.describe())
    }

    fn capture(&mut self, lit: [bool; 3]) -> Result<Option<StereoImages>> {
        let faults: Vec<LanderFault> = FaultWindow::active(&self.windows, self.now_ns).collect();
        let mut ask = lit;
        for f in &faults {
            match *f {
                LanderFault::DroppedFrames => {
                    return Err(anyhow!("{}: frame dropped", self.inner.describe()));
                }
                LanderFault::FrozenCamera => {
                    if let Some(last) = &self.last {
                        return Ok(Some(last.clone()));
                    }
                }
                LanderFault::DuplicatedFrames => {
                    if let (Some(last), false) = (&self.last, self.repeated) {
                        self.repeated = true;
                        return Ok(Some(last.clone()));
                    }
                }
                LanderFault::StuckBoard => ask = self.board_lit,
                LanderFault::OccludedLed(k) => {
                    if let Some(l) = ask.get_mut(k) {
                        *l = false;
                    }
                }
                LanderFault::Glint { .. } => {}
            }
        }
        if !faults.contains(&LanderFault::StuckBoard) {
            self.board_lit = lit;
        }
        let Some(mut frame) = self.inner.capture(ask)? else {
            return Ok(None);
        };
        for f in &faults {
            if let LanderFault::Glint {
                camera,
                centre_px,
                radius_px,
                flashing,
            } = *f
                && (!flashing || lit == [true; 3])
                && let Some(image) = frame.get_mut(camera)
            {
                paint_disc(image, centre_px, radius_px, 255);
            }
        }
        self.repeated = false;
        self.last = Some(frame.clone());
        Ok(Some(frame))
    }

    fn at(&mut self, now_ns: u64) {
        self.now_ns = now_ns;
        self.inner.at(now_ns);
    }

    delegate_to_inner!();
}
