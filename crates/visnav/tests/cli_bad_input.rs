//! Every bad input a user can give the CLI: a missing file, an image of another size than the
//! calibration, an empty dictionary, a corrupt JPEG, a serial device that is not there. Each
//! gives one clear line on stderr (`error: ...`, each cause said once), exit status 1
//! (`cmd::EXIT_FAILURE`; clap's usage errors are 2), and no panic. A batch (`visnav detect`
//! over several images) reports a bad image in its own `{"file", "error"}` line, goes on with
//! the rest, and exits 1 at the end.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test helpers outside #[test] functions"
)]

mod support;
use std::path::PathBuf;
use std::process::Output;
use support::{realdata, tmp, visnav};

/// The tutorial image with six DICT_6X6_250 markers (as in cli.rs).
fn good_image() -> PathBuf {
    realdata().join("opencv_contrib_aruco_tutorial/images/singlemarkersoriginal.jpg")
}

/// The run failed as the contract says: status 1, one `error:` line on stderr that holds
/// every `expected` fragment, no panic, and no cause said twice. Returns that line.
fn one_error_line(out: &Output, expected: &[&str]) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(1),
        "status {:?}: {stderr}",
        out.status
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "not one line on stderr: {stderr}");
    let line = lines[0];
    assert!(line.starts_with("error: "), "{line}");
    for e in expected {
        assert!(line.contains(e), "{line:?} lacks {e:?}");
    }
    said_once(line);
    line.to_owned()
}

/// No cause in `text` is repeated: the OS's reason, in particular, appears at most once.
fn said_once(text: &str) {
    for cause in [
        "No such file or directory (os error 2)",
        "os error",
        "Permission denied",
    ] {
        assert!(
            text.matches(cause).count() <= 1,
            "{cause:?} twice in {text:?}"
        );
    }
    // More generally: no ": "-separated part of the chain appears twice.
    let parts: Vec<&str> = text.split(": ").filter(|p| p.len() > 8).collect();
    for (i, p) in parts.iter().enumerate() {
        assert!(!parts[i + 1..].contains(p), "{p:?} twice in {text:?}");
    }
}

fn stdout_lines(out: &Output) -> Vec<serde_json::Value> {
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn a_missing_calibration_file_is_one_line_with_the_os_reason_once() {
    let out = visnav(&["camera", "show", "/nonexistent/cam.yml"]);
    let line = one_error_line(&out, &["/nonexistent/cam.yml", "No such file or directory"]);
    assert!(out.stdout.is_empty(), "{line}");
}

#[test]
fn a_missing_image_is_its_own_error_line_and_the_run_fails() {
    let out = visnav(&[
        "detect",
        "--dict",
        "DICT_6X6_250",
        "--jsonl",
        "/nonexistent/a.jpg",
    ]);
    one_error_line(
        &out,
        &[
            "1 of 1 images failed",
            "/nonexistent/a.jpg",
            "No such file or directory",
        ],
    );
    let lines = stdout_lines(&out);
    assert_eq!(lines.len(), 1);
    assert_eq!(lines[0]["file"], "/nonexistent/a.jpg");
    let error = lines[0]["error"].as_str().unwrap();
    assert!(error.contains("No such file or directory"), "{error}");
    said_once(error);
}

#[test]
fn detect_jsonl_keeps_going_past_a_corrupt_jpeg_and_fails_at_the_end() {
    let dir = tmp("corrupt");
    // A JPEG that starts right (SOI, APP0) and then is noise.
    let mut bytes = vec![
        0xff, 0xd8, 0xff, 0xe0, 0x00, 0x10, b'J', b'F', b'I', b'F', 0,
    ];
    bytes.extend((0..2000u32).map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8));
    let bad = dir.join("bad.jpg");
    std::fs::write(&bad, &bytes).unwrap();
    let good = good_image();
    let out = visnav(&[
        "detect",
        "--dict",
        "DICT_6X6_250",
        "--jsonl",
        bad.to_str().unwrap(),
        good.to_str().unwrap(),
        bad.to_str().unwrap(),
    ]);
    one_error_line(&out, &["2 of 3 images failed", "bad.jpg"]);
    let lines = stdout_lines(&out);
    assert_eq!(lines.len(), 3, "{lines:?}");
    for k in [0, 2] {
        assert_eq!(lines[k]["file"], bad.to_str().unwrap());
        assert!(lines[k]["error"].as_str().unwrap().contains("bad.jpg"));
        assert!(lines[k].get("markers").is_none());
    }
    assert_eq!(lines[1]["file"], good.to_str().unwrap());
    assert!(lines[1].get("error").is_none());
    assert_eq!(
        lines[1]["markers"].as_array().unwrap().len(),
        6,
        "{}",
        lines[1]
    );
}

#[test]
fn an_image_of_another_size_than_the_calibration_is_refused_not_posed() {
    let dir = tmp("size");
    // A 320x240 calibration; the tutorial image is 640x480.
    let cam = dir.join("cam.yml");
    std::fs::write(
        &cam,
        "%YAML:1.0\n---\nimage_width: 320\nimage_height: 240\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 300., 0., 159.5, 0., 300., 119.5, 0., 0., 1. ]\ndistortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n   data: [ 0., 0., 0., 0., 0. ]\n",
    )
    .unwrap();
    let good = good_image();
    let out = visnav(&[
        "detect",
        "--dict",
        "DICT_6X6_250",
        "--camera",
        cam.to_str().unwrap(),
        "--marker-length",
        "0.05",
        "--jsonl",
        good.to_str().unwrap(),
    ]);
    one_error_line(
        &out,
        &["1 of 1 images failed", "the camera calibration 320x240"],
    );
    let lines = stdout_lines(&out);
    assert_eq!(lines.len(), 1);
    assert!(
        lines[0]["error"]
            .as_str()
            .unwrap()
            .contains("the camera calibration 320x240"),
        "{}",
        lines[0]
    );
}

#[test]
fn an_empty_dictionary_is_one_line_before_any_image() {
    let dir = tmp("dict");
    let cases = [
        ("empty.yml", ""),
        (
            "no-markers.yml",
            "%YAML:1.0\n---\nnmarkers: 0\nmarkersize: 6\n",
        ),
    ];
    for (name, text) in cases {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let good = good_image();
        let out = visnav(&[
            "detect",
            "--dict",
            path.to_str().unwrap(),
            "--jsonl",
            good.to_str().unwrap(),
        ]);
        one_error_line(&out, &[name]);
        assert!(
            out.stdout.is_empty(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stdout)
        );
    }
    // An unknown predefined name, not a file either.
    let out = visnav(&["detect", "--dict", "DICT_NOPE", "--jsonl", "x.jpg"]);
    one_error_line(&out, &["DICT_NOPE"]);
}

#[test]
fn a_usage_error_exits_2() {
    let out = visnav(&["detect", "--dict"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(!String::from_utf8_lossy(&out.stderr).contains("panicked"));
}

/// The lander on hardware: the marker board is opened first, so a serial device that is not
/// there is what the user is told, once, before the cameras are tried.
#[cfg(all(feature = "v4l", feature = "zenoh"))]
#[test]
fn a_serial_device_that_is_not_there_is_one_line() {
    let out = visnav(&[
        "node",
        "lander",
        "--left",
        "/nonexistent/video0",
        "--right",
        "/nonexistent/video1",
        "--board",
        "/nonexistent/ttyUSB9",
        "--duration",
        "5",
    ]);
    one_error_line(&out, &["opening the marker board /nonexistent/ttyUSB9"]);
}
