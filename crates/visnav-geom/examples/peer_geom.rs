//! Times visnav-geom on the inputs that `tools/peer/peer_geom.py` wrote, for the side-by-side
//! comparison with OpenCV.
//!
//! ```text
//! cargo run --release -p visnav-geom --example peer_geom -- DIR
//! ```
//!
//! Reads `DIR/inputs.json` and prints one JSON object per operation:
//! `{"op": NAME, "n": POINTS, "ns_per_call": BEST, "check": CHECKSUM}`.

#[path = "../../../tools/peer/peer_harness.rs"]
#[allow(dead_code, reason = "each peer driver uses part of the shared harness")]
mod peer_harness;
use nalgebra::{Matrix3, Matrix3x4, Point2, Point3, Vector3};
use peer_harness::{Res, camera, f64s, time};
use serde_json::{Value, json};
use visnav_geom::rectify::{RectifyOptions, stereo_rectify};
use visnav_geom::undistort::undistort_points_opencv;
use visnav_geom::{StereoRig, triangulate_points};

fn pts2(v: &Value) -> Res<Vec<Point2<f64>>> {
    v.as_array()
        .ok_or("expected an array")?
        .iter()
        .map(|p| {
            let p = f64s(p)?;
            Ok(Point2::new(*p.first().ok_or("x")?, *p.get(1).ok_or("y")?))
        })
        .collect()
}

fn pts3(v: &Value) -> Res<Vec<Point3<f64>>> {
    v.as_array()
        .ok_or("expected an array")?
        .iter()
        .map(|p| {
            let p = f64s(p)?;
            Ok(Point3::from_slice(p.get(..3).ok_or("xyz")?))
        })
        .collect()
}

fn main() -> Res<()> {
    let dir = std::env::args().nth(1).ok_or("usage: peer_geom DIR")?;
    let input: Value =
        serde_json::from_str(&std::fs::read_to_string(format!("{dir}/inputs.json"))?)?;
    let cam = camera(&input["camera"])?;
    let world = pts3(&input["points_world"])?;
    let rvec = Vector3::from_vec(f64s(&input["rvec"])?);
    let tvec = Vector3::from_vec(f64s(&input["tvec"])?);
    let pixels = pts2(&input["pixels"])?;
    let p1 = Matrix3x4::from_row_slice(&f64s(&input["P1"])?);
    let p2 = Matrix3x4::from_row_slice(&f64s(&input["P2"])?);
    let x1 = pts2(&input["x1"])?;
    let x2 = pts2(&input["x2"])?;
    let r = Matrix3::from_row_slice(&f64s(&input["R"])?);
    let t = Vector3::from_vec(f64s(&input["T"])?);
    let right = camera(&input["camera_right"])?;
    let rig = StereoRig::from_r_t(cam, right, &r, &t)?;
    let (reps, calls) = (7, 200);

    let out = |op: &str, n: usize, ns: f64, check: f64| {
        println!(
            "{}",
            json!({"op": op, "n": n, "ns_per_call": ns, "check": check})
        );
    };

    let ns = time(reps, calls, || cam.project_points(&world, &rvec, &tvec));
    let check: f64 = cam
        .project_points(&world, &rvec, &tvec)?
        .iter()
        .map(|p| p.x + p.y)
        .sum();
    out("projectPoints", world.len(), ns, check);

    let ns = time(reps, calls, || {
        undistort_points_opencv(&cam, &pixels, None, None, 5)
    });
    let check: f64 = undistort_points_opencv(&cam, &pixels, None, None, 5)
        .iter()
        .map(|p| p.x + p.y)
        .sum();
    out(
        "undistortPoints (default, 5 fixed-point iterations)",
        pixels.len(),
        ns,
        check,
    );

    let ns = time(reps, calls, || cam.undistort_points(&pixels, None, None));
    let und: Vec<Point2<f64>> = cam.undistort_points(&pixels, None, None)?;
    out(
        "undistortPoints (converged; VisNav Newton)",
        pixels.len(),
        ns,
        und.iter().map(|p| p.x + p.y).sum(),
    );

    let ns = time(reps, calls, || triangulate_points(&p1, &p2, &x1, &x2));
    let tri = triangulate_points(&p1, &p2, &x1, &x2)?;
    out(
        "triangulatePoints",
        x1.len(),
        ns,
        tri.iter().map(|p| p.point.z).sum(),
    );

    let opts = RectifyOptions {
        zero_disparity: true,
        alpha: Some(0.0),
        new_size: None,
    };
    let ns = time(reps, calls, || stereo_rectify(&rig, &opts));
    let rect = stereo_rectify(&rig, &opts)?;
    out("stereoRectify (alpha 0)", 1, ns, rect.p1[(0, 0)]);
    Ok(())
}
