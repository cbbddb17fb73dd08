//! Fuzz bodies: one plain function per reader of outside input, each taking arbitrary bytes.
//!
//! A body returns normally for every input, whatever it is; a panic is a bug (DESIGN.md: "No
//! panics on any input a user or a peer can send"). Where a cheap invariant exists the body
//! checks it too, with `assert!`: a codec decodes what it encoded, a detector gives the same
//! answer twice on the same frame (it resets its own state, STYLE.md).
//!
//! The same bodies run in two places:
//! - `cargo test -p visnav-fuzz` runs each over its committed corpus (`corpus/<target>/`) and
//!   over the inputs of every crash found so far (`regressions/<target>/`), so every machine
//!   checks them;
//! - the AFL++ harness in `../../fuzz` (outside the workspace: it links AFL's runtime, which
//!   only `cargo afl` provides) calls them under coverage-guided mutation; `.ci/run` runs each
//!   target for a bounded time.
//!
//! ```
//! for target in visnav_fuzz::TARGETS {
//!     (target.body)(b"any bytes at all");
//! }
//! ```

mod detectors;
mod readers;

pub use detectors::{chessboard, fiducial, led};
pub use readers::{bus_packet, calibration, image, manifests, markerboard, mavlink, recording};

/// A fuzz target: its name (the corpus folder and the harness's argument) and its body.
#[derive(Debug, Clone, Copy)]
pub struct Target {
    /// The name, `corpus/<name>/` and `regressions/<name>/`.
    pub name: &'static str,
    /// What the input is.
    pub what: &'static str,
    /// The body: returns for every input, panics on a bug.
    pub body: fn(&[u8]),
}

/// Every target.
pub const TARGETS: &[Target] = &[
    Target {
        name: "image",
        what: "image files (PNG, JPEG, PNM) and camera buffers (grey, YUYV, RGB, BGR, MJPEG)",
        body: image,
    },
    Target {
        name: "calibration",
        what: "OpenCV FileStorage YAML/XML calibrations and ROS camera_info",
        body: calibration,
    },
    Target {
        name: "manifests",
        what: "the sets, sequence and scenario JSON files",
        body: manifests,
    },
    Target {
        name: "markerboard",
        what: "the marker-board serial protocol, byte by byte",
        body: markerboard,
    },
    Target {
        name: "bus_packet",
        what: "bus packets (raw, and with a valid header and CRC around fuzzed payloads)",
        body: bus_packet,
    },
    Target {
        name: "recording",
        what: "MCAP recordings",
        body: recording,
    },
    Target {
        name: "mavlink",
        what: "the MAVLink byte stream a vehicle sends",
        body: mavlink,
    },
    Target {
        name: "fiducial",
        what: "the ArUco/AprilTag detector on arbitrary pixels and sizes",
        body: fiducial,
    },
    Target {
        name: "led",
        what: "the LED detector (differential and IR) on arbitrary pixels and sizes",
        body: led,
    },
    Target {
        name: "chessboard",
        what: "the chessboard detector (public API) on arbitrary pixels, sizes and patterns",
        body: chessboard,
    },
];

/// The target called `name`.
pub fn target(name: &str) -> Option<&'static Target> {
    TARGETS.iter().find(|t| t.name == name)
}

/// The input read as a few parameter bytes and the rest, never failing: missing bytes read 0.
#[derive(Debug)]
pub(crate) struct Input<'a> {
    bytes: &'a [u8],
}

impl<'a> Input<'a> {
    pub(crate) fn new(bytes: &'a [u8]) -> Self {
        Self { bytes }
    }

    pub(crate) fn u8(&mut self) -> u8 {
        match self.bytes.split_first() {
            Some((&b, rest)) => {
                self.bytes = rest;
                b
            }
            None => 0,
        }
    }

    pub(crate) fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.u8(), self.u8()])
    }

    pub(crate) fn rest(self) -> &'a [u8] {
        self.bytes
    }
}
