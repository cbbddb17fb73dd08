//! From a stereo rig's raw pair to 3-D points: rectification maps built once (Bouguet's
//! rectification, `cv2.stereoRectify` + `cv2.initUndistortRectifyMap`, from `visnav-geom`),
//! and the reprojection of a disparity image through `Q` (`cv2.reprojectImageTo3D`).

use crate::TerrainError;
use nalgebra::{
    Isometry3, Matrix3, Matrix4, Point2, Point3, Translation3, UnitQuaternion, Vector4,
};
use visnav_geom::{
    RectifyOptions, StereoRectification, StereoRig, init_undistort_rectify_map, stereo_rectify,
};
use visnav_image::{Image, Interpolation, remap};

/// Rectifies pairs from one rig: the rectification and both sampling maps, computed once.
#[derive(Debug, Clone, PartialEq)]
pub struct StereoRectifier {
    rectification: StereoRectification,
    left_map: visnav_geom::RectifyMap,
    right_map: visnav_geom::RectifyMap,
}

impl StereoRectifier {
    /// Bouguet rectification of the rig and its two undistort-rectify maps.
    pub fn new(rig: &StereoRig, options: &RectifyOptions) -> Result<Self, TerrainError> {
        let rectification = stereo_rectify(rig, options)?;
        let left3 = |p: &nalgebra::Matrix3x4<f64>| -> Matrix3<f64> {
            p.fixed_view::<3, 3>(0, 0).into_owned()
        };
        let left_map = init_undistort_rectify_map(
            &rig.left,
            Some(&rectification.r1),
            &left3(&rectification.p1),
            rectification.new_size,
        )?;
        let right_map = init_undistort_rectify_map(
            &rig.right,
            Some(&rectification.r2),
            &left3(&rectification.p2),
            rectification.new_size,
        )?;
        Ok(Self {
            rectification,
            left_map,
            right_map,
        })
    }

    /// The rectification (`R1`, `R2`, `P1`, `P2`, `Q`, valid rectangles).
    pub fn rectification(&self) -> &StereoRectification {
        &self.rectification
    }

    /// The left camera's frame from the rectified left camera's (the inverse of `R1`): a point
    /// of `points_from_disparity` in the left camera frame is `left_from_rectified_left * p`.
    pub fn left_from_rectified_left(&self) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::identity(),
            UnitQuaternion::from_matrix(&self.rectification.r1).inverse(),
        )
    }

    /// Rectified image size, pixels.
    pub fn size(&self) -> (u32, u32) {
        self.rectification.new_size
    }

    /// Rectifies a raw pair (bilinear, black outside the source) into `left_out` and
    /// `right_out`, which are resized to the rectified size if needed.
    pub fn rectify(
        &self,
        left: &Image<u8>,
        right: &Image<u8>,
        left_out: &mut Image<u8>,
        right_out: &mut Image<u8>,
    ) -> Result<(), TerrainError> {
        let (w, h) = self.size();
        for (src, dst, map) in [
            (left, &mut *left_out, &self.left_map),
            (right, &mut *right_out, &self.right_map),
        ] {
            if dst.size() != (w, h) || dst.channels() != src.channels() {
                dst.reshape(w, h, src.channels())
                    .map_err(|e| TerrainError::Image(e.to_string()))?;
            }
            remap(
                &src.view(),
                &mut dst.view_mut(),
                &map.map_x,
                &map.map_y,
                Interpolation::Bilinear,
                0,
            )
            .map_err(|e| TerrainError::Image(e.to_string()))?;
        }
        Ok(())
    }
}

/// A 3-D point from the disparity image.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StereoPoint {
    /// Rectified left pixel (OpenCV's convention), pixels.
    pub pixel: Point2<f64>,
    /// Its disparity, pixels.
    pub disparity_px: f32,
    /// The point in the rectified left camera frame (x right, y down, z forward), metres.
    pub point_in_rectified_left: Point3<f64>,
}

/// Reprojects every valid disparity (finite and positive) through `Q`
/// (`[X Y Z W]^T = Q [u v d 1]^T`, OpenCV's `reprojectImageTo3D`) into points in the rectified
/// left camera frame, keeping those in front of the camera and at most `max_depth_m` deep.
/// `out` is cleared first and reused (no allocation once it has grown).
pub fn points_from_disparity(
    disparity: &Image<f32>,
    q: &Matrix4<f64>,
    max_depth_m: f64,
    out: &mut Vec<StereoPoint>,
) -> Result<(), TerrainError> {
    if disparity.channels() != 1 {
        return Err(TerrainError::Invalid {
            what: "disparity image",
            why: "must have one channel",
        });
    }
    if q.iter().any(|v| !v.is_finite()) || max_depth_m.is_nan() {
        return Err(TerrainError::Invalid {
            what: "Q or max_depth_m",
            why: "must be finite (max_depth_m may be infinite)",
        });
    }
    out.clear();
    let w = disparity.width() as usize;
    if w == 0 {
        return Ok(());
    }
    for (v, row) in disparity.as_slice().chunks_exact(w).enumerate() {
        for (u, &d) in row.iter().enumerate() {
            if !(d.is_finite() && d > 0.0) {
                continue;
            }
            let h = q * Vector4::new(u as f64, v as f64, f64::from(d), 1.0);
            if h.w == 0.0 {
                continue;
            }
            let p = Point3::new(h.x / h.w, h.y / h.w, h.z / h.w);
            if p.z > 0.0 && p.z <= max_depth_m {
                out.push(StereoPoint {
                    pixel: Point2::new(u as f64, v as f64),
                    disparity_px: d,
                    point_in_rectified_left: p,
                });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reprojects_like_the_triangulation_formula() {
        // f = 500, cx = 100, cy = 50, baseline 0.2 m: Q as cv2.stereoRectify writes it.
        let (f, cx, cy, b) = (500.0, 100.0, 50.0, 0.2);
        let q = Matrix4::new(
            1.0,
            0.0,
            0.0,
            -cx,
            0.0,
            1.0,
            0.0,
            -cy,
            0.0,
            0.0,
            0.0,
            f,
            0.0,
            0.0,
            1.0 / b,
            0.0,
        );
        let mut disp = Image::<f32>::new(4, 2, 1).unwrap();
        disp.as_mut_slice()
            .copy_from_slice(&[10.0, f32::NAN, 0.0, -1.0, 20.0, 1.0, 50.0, 10.0]);
        let mut pts = Vec::new();
        points_from_disparity(&disp, &q, 20.0, &mut pts).unwrap();
        // d = 1 gives z = 100 m: beyond 20 m. NaN, 0 and negative are skipped.
        assert_eq!(pts.len(), 4);
        let p = pts[0];
        assert_eq!(p.pixel, Point2::new(0.0, 0.0));
        let z = f * b / 10.0;
        assert!(
            (p.point_in_rectified_left - Point3::new(-cx * z / f, -cy * z / f, z)).norm() < 1e-12
        );
        let p = pts[1];
        assert_eq!(p.pixel, Point2::new(0.0, 1.0));
        assert!((p.point_in_rectified_left.z - f * b / 20.0).abs() < 1e-12);
    }
}
