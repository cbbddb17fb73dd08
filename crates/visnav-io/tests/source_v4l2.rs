//! V4L2 cameras without a camera: opening a missing device is a clear error naming it. (The
//! conversion of every buffer layout is tested on real files in `source_pixel_format.rs`.)
#![cfg(feature = "v4l")]

use std::path::Path;

use visnav_io::source::{
    CameraConfig, PixelFormat, SourceError, StereoPairConfig, StereoSource, V4l2Camera,
    V4l2StereoPair,
};

const MISSING: &str = "/dev/video-does-not-exist";

#[test]
fn opening_a_missing_device_names_it() {
    let err = V4l2Camera::open(MISSING, CameraConfig::default()).unwrap_err();
    match &err {
        SourceError::Device {
            device,
            action,
            source,
        } => {
            assert_eq!(device, Path::new(MISSING));
            assert_eq!(*action, "opening");
            assert_eq!(source.kind(), std::io::ErrorKind::NotFound);
        }
        other => panic!("{other}"),
    }
    let text = err.to_string();
    assert!(
        text.starts_with("/dev/video-does-not-exist: opening: "),
        "{text}"
    );
    println!("{text}");

    let err = V4l2StereoPair::open(
        MISSING,
        "/dev/video-also-missing",
        CameraConfig::default(),
        StereoPairConfig::default(),
    )
    .unwrap_err();
    assert!(err.to_string().contains(MISSING), "{err}");
}

#[test]
fn invalid_settings_are_refused_before_the_device_is_touched() {
    for (config, field) in [
        (
            CameraConfig {
                width: 0,
                ..CameraConfig::default()
            },
            "width",
        ),
        (
            CameraConfig {
                fps: 0,
                ..CameraConfig::default()
            },
            "fps",
        ),
        (
            CameraConfig {
                buffers: 1,
                ..CameraConfig::default()
            },
            "buffers",
        ),
        (
            CameraConfig {
                timeout_ms: 0,
                ..CameraConfig::default()
            },
            "timeout_ms",
        ),
    ] {
        let err = V4l2Camera::open(MISSING, config).unwrap_err();
        assert!(
            matches!(err, SourceError::InvalidConfig { field: f, .. } if f == field),
            "{err}"
        );
    }
    let mjpeg = CameraConfig {
        format: PixelFormat::Mjpeg,
        ..CameraConfig::default()
    };
    assert!(matches!(
        V4l2Camera::open(MISSING, mjpeg).unwrap_err(),
        SourceError::Device {
            action: "opening",
            ..
        }
    ));
}

#[test]
fn the_pair_is_a_sendable_stereo_source() {
    fn boxed(pair: V4l2StereoPair) -> Box<dyn StereoSource + Send> {
        Box::new(pair)
    }
    let _ = boxed;
}
