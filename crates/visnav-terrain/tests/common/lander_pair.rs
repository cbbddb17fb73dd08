//! The lander scenario's rectified stereo pair of the flat regolith ground and its exact
//! disparity, shared by the `sgm_lander` test and the `peer_sgm` example.

use nalgebra::{Isometry3, Matrix3, Vector3};
use visnav_geom::RectifyOptions;
use visnav_image::Image;
use visnav_terrain::StereoRectifier;

/// A rectified pair with its truth.
pub struct Pair {
    pub left: Image<u8>,
    pub right: Image<u8>,
    pub rectifier: StereoRectifier,
    pub world_from_rectified_left: Isometry3<f64>,
    /// Ground-truth disparity of the ground plane per rectified left pixel (NaN where the ray
    /// misses the ground or the point leaves the right image).
    pub truth: Vec<f64>,
}

/// Renders frame 0 of the default lander scenario (seed 1), rectifies it and computes the
/// plane z = 0's disparity for every rectified left pixel.
#[allow(clippy::unwrap_used, reason = "test support")]
pub fn lander_pair() -> Pair {
    let seed = visnav_sim::scenario::Scenario::default_for("lander")
        .unwrap()
        .seed;
    let (head, raw_left, raw_right) = visnav_sim::lander::scenario_ground_pair(seed).unwrap();
    let rectifier = StereoRectifier::new(&head.rig(), &RectifyOptions::default()).unwrap();
    let (mut left, mut right) = (Image::default(), Image::default());
    rectifier
        .rectify(&raw_left, &raw_right, &mut left, &mut right)
        .unwrap();
    let rect = *rectifier.rectification();
    let world_from_rectified_left = head.world_from_left * rectifier.left_from_rectified_left();
    let k: Matrix3<f64> = rect.p1.fixed_view::<3, 3>(0, 0).into_owned();
    let k_inv = k.try_inverse().unwrap();
    let (w, h) = rect.new_size;
    let mut truth = vec![f64::NAN; (w * h) as usize];
    let origin = world_from_rectified_left.translation.vector;
    for v in 0..h {
        for u in 0..w {
            let ray = k_inv * Vector3::new(f64::from(u), f64::from(v), 1.0);
            let ray_world = world_from_rectified_left.rotation * ray;
            if ray_world.z >= -1e-9 {
                continue;
            }
            let t = -origin.z / ray_world.z;
            let p = ray * t; // z = t: depth in the rectified frame
            let pr = rect.p2 * p.push(1.0);
            let ur = pr.x / pr.z;
            if ur >= 0.0 && ur <= f64::from(w - 1) {
                truth[(v * w + u) as usize] = f64::from(u) - ur;
            }
        }
    }
    Pair {
        left,
        right,
        rectifier,
        world_from_rectified_left,
        truth,
    }
}
