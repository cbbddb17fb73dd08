//! Calibration from simulator renders of a ChArUco board, where the camera is known exactly:
//! the recovered parameters fall within their reported 3-sigma bounds, and the board's layout
//! (OpenCV's before and after 4.6) is read from the markers, not assumed.
#![allow(clippy::unwrap_used, clippy::panic, reason = "test")]

use std::sync::Arc;
use visnav_calib::{BoardFinder, BoardSpec, CharucoLayout, MonoOptions, calibrate_mono};
use visnav_detect::fiducial::Dictionary;
use visnav_sim::calibration::render_board;
use visnav_sim::patterns::charuco_texture;

/// The board: 8 x 6 squares of 30 mm with 20 mm DICT_6X6_250 markers (an even number of rows,
/// so the two layouts differ). `legacy` renders the pre-4.6 layout.
fn board(
    legacy: bool,
) -> (
    BoardSpec,
    Arc<visnav_sim::texture::AreaTexture>,
    Vec<[f64; 2]>,
) {
    let spec = BoardSpec::parse("charuco:8x6:0.03:0.02:DICT_6X6_250").unwrap();
    let dict = Dictionary::predefined("DICT_6X6_250").unwrap();
    let bits: Vec<Vec<bool>> = (0..24).map(|id| dict.bits(id).unwrap()).collect();
    // A square of 12 texels of 2.5 mm; the marker's 8 cells (6 bits and the border) 20 mm.
    let texture = charuco_texture(8, 6, 12, 6, &bits, legacy).unwrap();
    let keypoints = (0..spec.corner_count() as u32)
        .map(|id| {
            let p = spec.corner(id).unwrap();
            [p.x, p.y]
        })
        .collect();
    (spec, Arc::new(texture), keypoints)
}

#[test]
fn charuco_renders_calibrate_within_three_sigma() {
    let camera = visnav_sim::calibration::webcam();
    let (spec, texture, keypoints) = board(false);
    let size = [8.0 * 0.03, 6.0 * 0.03];
    let mut finder = BoardFinder::new(&spec).unwrap();
    let mut views = Vec::new();
    let mut corner_err2 = 0.0;
    let mut corners = 0;
    for (i, pose) in visnav_sim::calibration::board_poses(15, 7)
        .iter()
        .enumerate()
    {
        let frame =
            render_board(&camera, &texture, size, &keypoints, pose, 100 + i as u64).unwrap();
        let (img, truth) = (frame.image, frame.keypoints_px);
        let Some(found) = finder.find(&img.view()).unwrap() else {
            continue;
        };
        assert_eq!(found.layout, Some(CharucoLayout::Current), "view {i}");
        for o in &found.view.observations {
            let t = truth[o.id as usize].unwrap();
            corner_err2 += (o.pixel.x - t[0]).powi(2) + (o.pixel.y - t[1]).powi(2);
            corners += 1;
        }
        views.push(found.view);
    }
    let corner_rms = (corner_err2 / corners as f64).sqrt();
    eprintln!(
        "{} views, {corners} corners, corner error vs truth {corner_rms:.4} px RMS",
        views.len()
    );
    assert!(
        views.len() >= 13,
        "boards found in {} of 15 renders",
        views.len()
    );
    // Measured 0.190 px (a few corners next to markers on steep views are off by 1-2 px; the
    // outlier rejection removes them).
    assert!(
        corner_rms < 0.21,
        "ChArUco corner error {corner_rms} px RMS"
    );
    let cal = calibrate_mono(&views, (640, 480), &MonoOptions::default()).unwrap();
    let truth = [
        camera.intrinsics.fx,
        camera.intrinsics.fy,
        camera.intrinsics.cx,
        camera.intrinsics.cy,
        0.0,
        camera.distortion.k1,
        camera.distortion.k2,
        camera.distortion.p1,
        camera.distortion.p2,
        camera.distortion.k3,
    ];
    let est = [
        cal.camera.intrinsics().fx,
        cal.camera.intrinsics().fy,
        cal.camera.intrinsics().cx,
        cal.camera.intrinsics().cy,
        0.0,
        cal.camera.standard().unwrap().distortion.k1,
        cal.camera.standard().unwrap().distortion.k2,
        cal.camera.standard().unwrap().distortion.p1,
        cal.camera.standard().unwrap().distortion.p2,
        cal.camera.standard().unwrap().distortion.k3,
    ];
    eprintln!(
        "rms {:.4} px, {} corners rejected, {} views rejected",
        cal.rms_px,
        cal.rejected_corners.len(),
        cal.rejected_views.len()
    );
    let mut worst: f64 = 0.0;
    for j in [0, 1, 2, 3, 5, 6, 7, 8, 9] {
        let z = (est[j] - truth[j]).abs() / cal.std_dev[j];
        eprintln!(
            "  {:>4}: {:+.6} truth {:+.6} sigma {:.6} -> {z:.2} sigma",
            visnav_calib::model::PARAMETER_NAMES[j],
            est[j],
            truth[j],
            cal.std_dev[j]
        );
        worst = worst.max(z);
        assert!(
            z < 3.0,
            "{}: {z:.2} sigma off",
            visnav_calib::model::PARAMETER_NAMES[j]
        );
    }
    eprintln!("worst {worst:.2} sigma");
    assert!(
        cal.rms_px < 1.5 * corner_rms + 0.01,
        "rms {} vs corner noise {corner_rms}",
        cal.rms_px
    );
}

#[test]
fn the_legacy_layout_is_read_from_the_markers() {
    let camera = visnav_sim::calibration::webcam();
    let (spec, texture, keypoints) = board(true);
    let size = [8.0 * 0.03, 6.0 * 0.03];
    let mut finder = BoardFinder::new(&spec).unwrap();
    for (i, pose) in visnav_sim::calibration::board_poses(3, 11)
        .iter()
        .enumerate()
    {
        let frame =
            render_board(&camera, &texture, size, &keypoints, pose, 200 + i as u64).unwrap();
        let (img, truth) = (frame.image, frame.keypoints_px);
        let found = finder.find(&img.view()).unwrap().expect("board found");
        assert_eq!(found.layout, Some(CharucoLayout::Legacy), "view {i}");
        let worst = found
            .view
            .observations
            .iter()
            .map(|o| {
                let t = truth[o.id as usize].unwrap();
                (o.pixel.x - t[0]).hypot(o.pixel.y - t[1])
            })
            .fold(0.0, f64::max);
        assert!(
            worst < 0.5,
            "view {i}: worst corner {worst} px from the truth"
        );
        assert!(
            found.view.len() >= 20,
            "view {i}: {} corners",
            found.view.len()
        );
    }
}
