//! The lander mission (Micro-RoSA-2): the lander's stereo head localizes the rover by its three
//! blinking LEDs, and the paper's accuracy experiment on the simulator.
//!
//! Pipeline ([`LanderLocalizer`]): the marker board lights all three LEDs for one frame and
//! none for the next; in each camera the on/off difference leaves the LEDs
//! (`visnav_detect::led`), whose centroids are undistorted, rotated into the common parallel
//! configuration, matched and triangulated, and fitted with the asymmetric line
//! (`visnav_pose::constellation`). When that pair cannot give a fix (two LEDs merged into one
//! blob in an image, one missing), the board blinks each LED with its own one-hot code over
//! three more frames (back `001`, middle `010`, front `100`), and each frame's difference with
//! the pair's dark frame shows that LED alone: merged LEDs come apart, glints cancel, and the
//! fix does not fail, it takes three more frames (2 images in the common case, 5 in the worst;
//! the Nanokhod design needed 5 for its 4 markers every time).
//!
//! Why one-hot and not the weight-2 codes of
//! `visnav_detect::led::blink::BlinkCodeSet::three_leds` (3 frames, no dark frame, each LED
//! seen twice): with differential detection, a frame pair isolating one LED
//! subtracts another LED that is lit in the second frame, and when the two LEDs overlap in the
//! image (the case this fallback exists for) they cancel. The weight-2 codes and
//! `visnav_detect::led::blink::identify` remain the right tool when the LEDs are apart and no
//! dark frame is wanted.
//!
//! Evaluation ([`evaluate`]): the paper's experiment, 8 placements of the marker plate from 3 to
//! 8 m, 10 measurement cycles each, with the head's calibration off by a realistic amount; the
//! figures of the paper's section 6 (segment-length inaccuracy, position precision, heading
//! precision) plus the true position error the simulator's ground truth allows.
//!
//! Modules: [`localizer`] (the pipeline), [`experiment`] (the paper's accuracy experiment),
//! [`track`] (continuous tracking), [`simulated`] (the simulated head and marker board),
//! [`traverse`] (the mission as nodes: ground control, lander, rover, vehicle), [`nodes`] and
//! [`topics`] (their bus keys).

pub mod experiment;
pub mod localizer;
pub mod nodes;
pub mod simulated;
pub mod source;
pub mod topics;
pub mod track;
pub mod traverse;

pub use experiment::{
    Calibration, Evaluation, ExperimentConfig, Placement, PlacementResult, calibration_with_error,
    evaluate, paper_placements,
};
pub use localizer::{FixMode, LanderLocalizer, MergedLeds, SetFix};
pub use simulated::{AimAt, SensorNoise, SimulatedLander};
pub use track::{TrackRecord, track};
