//! Fisheye calibrations round-trip through OpenCV FileStorage and are never read as the
//! standard model.
#![allow(clippy::unwrap_used, reason = "test")]

use visnav_geom::{FisheyeDistortion, FisheyeModel, Intrinsics};

#[test]
fn fisheye_files_round_trip_and_are_not_misread() {
    let cam = FisheyeModel::new(
        1280,
        960,
        Intrinsics {
            fx: 380.25,
            fy: 381.5,
            cx: 641.0,
            cy: 478.125,
            skew: 0.0,
        },
        FisheyeDistortion {
            k1: -0.0213,
            k2: 0.0041,
            k3: -0.00112,
            k4: 0.00021,
        },
    )
    .unwrap();
    let dir = std::env::temp_dir().join(format!("visnav-fisheye-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in ["cam.yml", "cam.xml"] {
        let path = dir.join(name);
        visnav_io::write_fisheye_camera(&path, &cam).unwrap();
        assert_eq!(
            visnav_io::read_fisheye_camera(&path).unwrap(),
            cam,
            "{name}"
        );
        // Read as the standard model it is an error naming the model, not k1 k2 p1 p2.
        let err = visnav_io::read_camera(&path).unwrap_err().to_string();
        assert!(err.contains("fisheye"), "{err}");
    }
    // A fisheye stereo pair round-trips; read_stereo refuses it.
    let stereo = visnav_io::FisheyeStereo {
        left: cam,
        right: cam,
        r: nalgebra::Matrix3::identity(),
        t: nalgebra::Vector3::new(-0.12, 0.001, 0.0),
    };
    let sp = dir.join("stereo.yml");
    visnav_io::write_fisheye_stereo(&sp, &stereo).unwrap();
    assert_eq!(visnav_io::read_fisheye_stereo(&sp).unwrap(), stereo);
    assert!(
        visnav_io::read_stereo(&sp)
            .unwrap_err()
            .to_string()
            .contains("fisheye")
    );
    // A standard 5-coefficient file is not a fisheye one.
    let std_path = dir.join("std.yml");
    let standard = visnav_geom::CameraModel::new(
        640,
        480,
        Intrinsics {
            fx: 500.0,
            fy: 500.0,
            cx: 320.0,
            cy: 240.0,
            skew: 0.0,
        },
        visnav_geom::Distortion {
            k1: -0.1,
            ..Default::default()
        },
    )
    .unwrap();
    visnav_io::write_camera(&std_path, &standard).unwrap();
    let err = visnav_io::read_fisheye_camera(&std_path)
        .unwrap_err()
        .to_string();
    assert!(err.contains("4 coefficients"), "{err}");
}
