//! Fault injection for the dock's camera: any [`DockCamera`] wrapped so that, in chosen windows
//! of the node's clock, its frames fail the way real ones do. The sensor must send no wrong
//! fix, the controller must close the jets while it has none, and both must recover.
//! `crates/visnav-missions/tests/dock_faults.rs` runs the x-regulation experiment through each.

use crate::common::faults::{FaultWindow, paint_disc};
use crate::dock::nodes::sensor::DockCamera;
use crate::dock::sensor::dock_detector_config;
use crate::dock::simulated::CapturedFrame;
use anyhow::anyhow;
use visnav_detect::led::LedDetector;

/// A fault of the dock camera's frames.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DockFault {
    /// Something between the camera and the target hides the `k`-th LED from the image's
    /// left (0, 1, 2): it is found in each frame and blacked out, halo included.
    HiddenLed(usize),
    /// A reflection of the IR light: a saturated disc that looks like an LED.
    Glint {
        /// Its centre, pixels.
        centre_px: [f64; 2],
        /// Its radius, pixels.
        radius_px: f64,
    },
    /// Every frame lost: the capture fails.
    DroppedFrames,
    /// The camera keeps delivering its last image (with new time stamps).
    FrozenCamera,
}

/// A camera with faults injected in windows of the node's clock.
pub struct FaultyDockCamera {
    inner: Box<dyn DockCamera>,
    windows: Vec<FaultWindow<DockFault>>,
    last: Option<visnav_image::Image<u8>>,
    /// Finds the LED to hide (the sensor's own detector settings).
    finder: Option<LedDetector>,
}

impl std::fmt::Debug for FaultyDockCamera {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FaultyDockCamera")
            .field("inner", &self.inner.describe())
            .field("windows", &self.windows)
            .finish()
    }
}

impl FaultyDockCamera {
    /// `inner` with the faults of `windows`.
    pub fn new(inner: Box<dyn DockCamera>, windows: Vec<FaultWindow<DockFault>>) -> Self {
        Self {
            inner,
            windows,
            last: None,
            finder: LedDetector::new(dock_detector_config()).ok(),
        }
    }

    /// Blacks out the `k`-th LED from the left in `image` (nothing if there is no such LED).
    fn hide(&mut self, image: &mut visnav_image::Image<u8>, k: usize) {
        let Some(finder) = self.finder.as_mut() else {
            return;
        };
        let Ok(found) = finder.detect_ir(&image.view()) else {
            return;
        };
        let mut blobs: Vec<([f64; 2], f64)> = found
            .blobs
            .iter()
            .map(|b| {
                let side = f64::from(b.bbox.width.max(b.bbox.height));
                (b.centroid_px, side)
            })
            .collect();
        blobs.sort_by(|a, b| a.0[0].total_cmp(&b.0[0]));
        if let Some((centre, side)) = blobs.get(k) {
            paint_disc(image, *centre, side + 4.0, 0);
        }
    }
}

impl DockCamera for FaultyDockCamera {
    fn capture(&mut self, now_ns: u64) -> anyhow::Result<Option<CapturedFrame>> {
        let faults: Vec<DockFault> = FaultWindow::active(&self.windows, now_ns).collect();
        if faults.contains(&DockFault::DroppedFrames) {
            return Err(anyhow!("{}: frame dropped", self.inner.describe()));
        }
        let Some(mut frame) = self.inner.capture(now_ns)? else {
            return Ok(None);
        };
        if faults.contains(&DockFault::FrozenCamera)
            && let Some(last) = &self.last
        {
            frame.image = last.clone();
            return Ok(Some(frame));
        }
        for f in &faults {
            match *f {
                DockFault::HiddenLed(k) => self.hide(&mut frame.image, k),
                DockFault::Glint {
                    centre_px,
                    radius_px,
                } => paint_disc(&mut frame.image, centre_px, radius_px, 255),
                DockFault::DroppedFrames | DockFault::FrozenCamera => {}
            }
        }
        self.last = Some(frame.image.clone());
        Ok(Some(frame))
    }

    fn describe(&self) -> String {
        format!("{} (faults injected)", self.inner.describe())
    }
}
