//! Infinitesimal Plane-based Pose Estimation: T. Collins and A. Bartoli, "Infinitesimal
//! Plane-Based Pose Estimation", IJCV 109(3), 2014. Both rotations come in closed form from the
//! Jacobian of the plane-to-image homography at the plane's origin; translations follow by
//! linear least squares (as OpenCV's `solvePnP(SOLVEPNP_IPPE)`).

use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};

/// Homography (row-major, `h[2][2] = 1`) taking plane points `(x, y)` to normalised image points,
/// by `visnav_geom`'s normalised DLT (4 or more points, no three collinear).
pub(crate) fn homography(plane: &[Vector2<f64>], image: &[Vector2<f64>]) -> Option<Matrix3<f64>> {
    let as_arrays =
        |p: &[Vector2<f64>]| -> Vec<[f64; 2]> { p.iter().map(|q| [q.x, q.y]).collect() };
    visnav_geom::homography_dlt(&as_arrays(plane), &as_arrays(image))
}

/// The two rotations of IPPE from the homography `h` (plane to normalised image).
pub(crate) fn rotations(h: &Matrix3<f64>) -> Option<[Matrix3<f64>; 2]> {
    // Image of the plane's origin and the Jacobian of the homography there.
    let v = Vector2::new(h[(0, 2)], h[(1, 2)]);
    let j = Matrix2::new(
        h[(0, 0)] - h[(2, 0)] * h[(0, 2)],
        h[(0, 1)] - h[(2, 1)] * h[(0, 2)],
        h[(1, 0)] - h[(2, 0)] * h[(1, 2)],
        h[(1, 1)] - h[(2, 1)] * h[(1, 2)],
    );
    // Rv: the rotation taking the z axis onto the ray through v.
    let t = v.norm();
    let rv = if t < 1e-14 {
        Matrix3::identity()
    } else {
        let s = (v.norm_squared() + 1.0).sqrt();
        let costh = 1.0 / s;
        let sinth = (1.0 - 1.0 / (s * s)).max(0.0).sqrt();
        let k = Matrix3::new(0.0, 0.0, v.x, 0.0, 0.0, v.y, -v.x, -v.y, 0.0) / t;
        Matrix3::identity() + k * sinth + k * k * (1.0 - costh)
    };
    // B = [I2, -v] Rv[:, 0..2]
    let b = Matrix2::new(
        rv[(0, 0)] - v.x * rv[(2, 0)],
        rv[(0, 1)] - v.x * rv[(2, 1)],
        rv[(1, 0)] - v.y * rv[(2, 0)],
        rv[(1, 1)] - v.y * rv[(2, 1)],
    );
    let a = b.try_inverse()? * j;
    let ata = a.transpose() * a;
    let gamma = (0.5
        * (ata[(0, 0)]
            + ata[(1, 1)]
            + ((ata[(0, 0)] - ata[(1, 1)]).powi(2) + 4.0 * ata[(0, 1)].powi(2)).sqrt()))
    .sqrt();
    if !(gamma.is_finite() && gamma > 0.0) {
        return None;
    }
    let rt = a / gamma;
    let m = Matrix2::identity() - rt.transpose() * rt;
    let b0 = m[(0, 0)].max(0.0).sqrt();
    let b1 = if m[(0, 1)] < 0.0 { -1.0 } else { 1.0 } * m[(1, 1)].max(0.0).sqrt();
    let build = |b0: f64, b1: f64| -> Matrix3<f64> {
        let c0 = Vector3::new(rt[(0, 0)], rt[(1, 0)], b0);
        let c1 = Vector3::new(rt[(0, 1)], rt[(1, 1)], b1);
        let c2 = c0.cross(&c1);
        rv * Matrix3::from_columns(&[c0, c1, c2])
    };
    Some([build(b0, b1), build(-b0, -b1)])
}

/// Least-squares translation for rotation `r`: minimises the algebraic error of
/// `u (r3 . X + tz) = r1 . X + tx`, `v (r3 . X + tz) = r2 . X + ty`.
pub(crate) fn translation(
    r: &Matrix3<f64>,
    plane: &[Vector2<f64>],
    image: &[Vector2<f64>],
) -> Option<Vector3<f64>> {
    let mut ata = Matrix3::<f64>::zeros();
    let mut atb = Vector3::<f64>::zeros();
    for (p, q) in plane.iter().zip(image) {
        let x = r * Vector3::new(p.x, p.y, 0.0);
        let rows = [
            (Vector3::new(1.0, 0.0, -q.x), q.x * x.z - x.x),
            (Vector3::new(0.0, 1.0, -q.y), q.y * x.z - x.y),
        ];
        for (a, b) in rows {
            ata += a * a.transpose();
            atb += a * b;
        }
    }
    ata.try_inverse().map(|inv| inv * atb)
}
