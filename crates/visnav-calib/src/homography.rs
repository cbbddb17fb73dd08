//! Closed-form initialisation: board-to-image homographies (`visnav_geom`'s DLT), Zhang's intrinsics from them, and
//! each view's pose from its homography.
//!
//! Z. Zhang, "A flexible new technique for camera calibration", IEEE TPAMI 22(11), 2000. A
//! planar board (`Z = 0`) maps to the image by `s [u v 1]' = K [r1 r2 t] [X Y 1]' = H [X Y 1]'`.
//! Since `r1` and `r2` are orthonormal, every homography gives two linear constraints on the
//! symmetric `B = K^-T K^-1`:
//!
//! ```text
//! h1' B h2 = 0,    h1' B h1 - h2' B h2 = 0
//! ```
//!
//! Stacked over the views, `V b = 0` with `b = (B11, B12, B22, B13, B23, B33)` is solved as the
//! right singular vector of the smallest singular value; `K` follows from `B` in closed form
//! (Zhang's appendix B). Three views fix all five intrinsics; with skew held at 0 (`B12 = 0`
//! added as a constraint) two do. To keep `V` well conditioned the homographies are computed
//! in pixel coordinates scaled to about unit size and the scaling is undone on `K`.
//!
//! When the views do not determine `B` (fewer views, or views in near-parallel planes) the
//! fallback is the one OpenCV's `initIntrinsicParams2D` uses: principal point at the image
//! centre, and the two constraints solved for `1/fx^2` and `1/fy^2` alone.

use crate::CalibError;
use nalgebra::{Matrix3, Point2, Rotation3, SMatrix, Vector3, Vector6};
use visnav_geom::Intrinsics;
use visnav_geom::so3::rvec_from_matrix;

/// The homography `H` with `pixel ~ H [X Y 1]'` from four or more correspondences
/// ([`visnav_geom::homography_dlt`]). `None` when degenerate.
pub fn homography(board_xy: &[Point2<f64>], pixels: &[Point2<f64>]) -> Option<Matrix3<f64>> {
    let as_arrays = |p: &[Point2<f64>]| -> Vec<[f64; 2]> { p.iter().map(|q| [q.x, q.y]).collect() };
    visnav_geom::homography_dlt(&as_arrays(board_xy), &as_arrays(pixels))
}

/// Zhang's `v_ij` row for columns `i` and `j` of `h`.
fn v_row(h: &Matrix3<f64>, i: usize, j: usize) -> Vector6<f64> {
    let (hi, hj) = (h.column(i), h.column(j));
    Vector6::new(
        hi[0] * hj[0],
        hi[0] * hj[1] + hi[1] * hj[0],
        hi[1] * hj[1],
        hi[2] * hj[0] + hi[0] * hj[2],
        hi[2] * hj[1] + hi[1] * hj[2],
        hi[2] * hj[2],
    )
}

/// What the closed form may estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialisationOptions {
    /// Estimate the skew; otherwise it is held at 0.
    pub skew: bool,
    /// Keep the principal point at the image centre (the fallback's assumption).
    pub centred_principal_point: bool,
}

/// Intrinsics from the homographies of two or more views of a plane (see the module docs).
///
/// `image_size` is `(width, height)`; it sets the fallback's principal point and the
/// plausibility check of the full solution (a principal point inside the image, positive focal
/// lengths).
pub fn intrinsics_from_homographies(
    homographies: &[Matrix3<f64>],
    image_size: (u32, u32),
    options: InitialisationOptions,
) -> Result<Intrinsics, CalibError> {
    if homographies.is_empty() {
        return Err(CalibError::NotEnoughViews {
            found: 0,
            needed: 1,
        });
    }
    let (w, h) = (f64::from(image_size.0), f64::from(image_size.1));
    let centre = ((w - 1.0) / 2.0, (h - 1.0) / 2.0);
    let full_possible =
        !options.centred_principal_point && homographies.len() >= if options.skew { 3 } else { 2 };
    if full_possible
        && let Some(k) = zhang_full(homographies, image_size, options.skew)
        && k.cx > 0.0
        && k.cx < w
        && k.cy > 0.0
        && k.cy < h
    {
        return Ok(k);
    }
    zhang_centred(homographies, centre)
}

fn zhang_full(
    homographies: &[Matrix3<f64>],
    image_size: (u32, u32),
    skew: bool,
) -> Option<Intrinsics> {
    // Scale pixels to about unit size: N = diag(s, s, 1) with s = 1 / max(w, h).
    let s = 1.0 / f64::from(image_size.0.max(image_size.1)).max(1.0);
    let n = Matrix3::new(s, 0.0, 0.0, 0.0, s, 0.0, 0.0, 0.0, 1.0);
    let mut vtv = SMatrix::<f64, 6, 6>::zeros();
    for hm in homographies {
        let hn = n * hm;
        let hn = hn / hn.column(0).norm().max(1e-300);
        let a = v_row(&hn, 0, 1);
        let b = v_row(&hn, 0, 0) - v_row(&hn, 1, 1);
        vtv += a * a.transpose() + b * b.transpose();
    }
    if !skew {
        // B12 = 0, weighted like a full constraint.
        let w = vtv.trace() / 6.0;
        vtv[(1, 1)] += w;
    }
    let eig = vtv.symmetric_eigen();
    let (imin, _) = eig
        .eigenvalues
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))?;
    let mut b = Vector6::from_fn(|i, _| eig.eigenvectors[(i, imin)]);
    if b[0] < 0.0 {
        b = -b;
    }
    let (b11, b12, b22, b13, b23, b33) = (b[0], b[1], b[2], b[3], b[4], b[5]);
    let den = b11 * b22 - b12 * b12;
    if den <= 0.0 || b11 <= 0.0 {
        return None;
    }
    let v0 = (b12 * b13 - b11 * b23) / den;
    let lambda = b33 - (b13 * b13 + v0 * (b12 * b13 - b11 * b23)) / b11;
    if lambda / b11 <= 0.0 {
        return None;
    }
    let alpha = (lambda / b11).sqrt();
    let beta = (lambda * b11 / den).sqrt();
    let gamma = -b12 * alpha * alpha * beta / lambda;
    let u0 = gamma * v0 / beta - b13 * alpha * alpha / lambda;
    let k = Intrinsics {
        fx: alpha / s,
        fy: beta / s,
        cx: u0 / s,
        cy: v0 / s,
        skew: if skew { gamma / s } else { 0.0 },
    };
    [k.fx, k.fy, k.cx, k.cy, k.skew]
        .iter()
        .all(|v| v.is_finite())
        .then_some(k)
}

fn zhang_centred(
    homographies: &[Matrix3<f64>],
    centre: (f64, f64),
) -> Result<Intrinsics, CalibError> {
    // Move the principal point to the origin; then B = diag(a, b, 1) with a = 1/fx^2,
    // b = 1/fy^2 and the two constraints are linear in (a, b).
    let shift = Matrix3::new(1.0, 0.0, -centre.0, 0.0, 1.0, -centre.1, 0.0, 0.0, 1.0);
    let mut ata = nalgebra::Matrix2::<f64>::zeros();
    let mut atb = nalgebra::Vector2::<f64>::zeros();
    for hm in homographies {
        let h = shift * hm;
        let (h1, h2) = (h.column(0), h.column(1));
        let rows = [
            ([h1[0] * h2[0], h1[1] * h2[1]], -h1[2] * h2[2]),
            (
                [h1[0] * h1[0] - h2[0] * h2[0], h1[1] * h1[1] - h2[1] * h2[1]],
                -(h1[2] * h1[2] - h2[2] * h2[2]),
            ),
        ];
        for (a, y) in rows {
            let a = nalgebra::Vector2::new(a[0], a[1]);
            ata += a * a.transpose();
            atb += a * y;
        }
    }
    let ab = ata.lu().solve(&atb).ok_or(CalibError::Initialisation {
        why: "the views' homographies do not determine the focal lengths",
    })?;
    if !(ab[0] > 0.0 && ab[1] > 0.0) {
        // One focal length for both axes from the better-determined combination.
        let f2: Vec<f64> = [ab[0], ab[1]]
            .iter()
            .filter(|v| **v > 0.0)
            .copied()
            .collect();
        let Some(&inv) = f2.first() else {
            return Err(CalibError::Initialisation {
                why: "no positive focal length fits the views (are all boards parallel to the image?)",
            });
        };
        let f = 1.0 / inv.sqrt();
        return Ok(Intrinsics {
            fx: f,
            fy: f,
            cx: centre.0,
            cy: centre.1,
            skew: 0.0,
        });
    }
    Ok(Intrinsics {
        fx: 1.0 / ab[0].sqrt(),
        fy: 1.0 / ab[1].sqrt(),
        cx: centre.0,
        cy: centre.1,
        skew: 0.0,
    })
}

/// The pose `camera_from_board` as `(rvec, tvec)` from a homography and the intrinsics (Zhang,
/// section 3.1), its rotation made orthonormal by SVD. `None` when degenerate.
pub fn pose_from_homography(
    h: &Matrix3<f64>,
    k: &Intrinsics,
) -> Option<(Vector3<f64>, Vector3<f64>)> {
    let kinv = Matrix3::new(k.fx, k.skew, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0).try_inverse()?;
    let m = kinv * h;
    let (m1, m2, m3) = (
        m.column(0).into_owned(),
        m.column(1).into_owned(),
        m.column(2).into_owned(),
    );
    let l1 = m1.norm();
    let l2 = m2.norm();
    if l1 < 1e-300 || l2 < 1e-300 {
        return None;
    }
    let lambda = 2.0 / (l1 + l2);
    let mut r1 = m1 * lambda;
    let mut r2 = m2 * lambda;
    let mut t = m3 * lambda;
    if t.z < 0.0 {
        r1 = -r1;
        r2 = -r2;
        t = -t;
    }
    let r3 = r1.cross(&r2);
    let q = Matrix3::from_columns(&[r1, r2, r3]);
    let svd = q.svd(true, true);
    let (u, vt) = (svd.u?, svd.v_t?);
    let mut r = u * vt;
    if r.determinant() < 0.0 {
        return None;
    }
    r = Rotation3::from_matrix_unchecked(r).into_inner();
    let rvec = rvec_from_matrix(&r).ok()?;
    (rvec.iter().chain(t.iter()).all(|v| v.is_finite())).then_some((rvec, t))
}

#[cfg(test)]
mod tests {
    use super::*;
    use visnav_geom::so3::matrix_from_rvec;

    fn k() -> Intrinsics {
        Intrinsics {
            fx: 530.0,
            fy: 528.0,
            cx: 330.0,
            cy: 245.0,
            skew: 0.0,
        }
    }

    fn project(
        k: &Intrinsics,
        rvec: &Vector3<f64>,
        t: &Vector3<f64>,
        x: f64,
        y: f64,
    ) -> Point2<f64> {
        let p = matrix_from_rvec(rvec) * Vector3::new(x, y, 0.0) + t;
        Point2::new(
            k.fx * p.x / p.z + k.skew * p.y / p.z + k.cx,
            k.fy * p.y / p.z + k.cy,
        )
    }

    fn views() -> Vec<(Vector3<f64>, Vector3<f64>)> {
        vec![
            (
                Vector3::new(0.3, -0.2, 0.05),
                Vector3::new(-0.1, -0.06, 0.5),
            ),
            (
                Vector3::new(-0.25, 0.35, -0.1),
                Vector3::new(-0.08, -0.05, 0.45),
            ),
            (Vector3::new(0.1, 0.4, 1.5), Vector3::new(0.02, -0.1, 0.6)),
            (
                Vector3::new(-0.4, -0.1, 0.2),
                Vector3::new(-0.12, 0.0, 0.55),
            ),
        ]
    }

    fn grid() -> Vec<Point2<f64>> {
        (0..6)
            .flat_map(|j| (0..9).map(move |i| Point2::new(i as f64 * 0.025, j as f64 * 0.025)))
            .collect()
    }

    #[test]
    fn exact_views_give_the_camera_and_the_poses_back() {
        let k = k();
        let board = grid();
        let hs: Vec<Matrix3<f64>> = views()
            .iter()
            .map(|(r, t)| {
                let px: Vec<Point2<f64>> =
                    board.iter().map(|b| project(&k, r, t, b.x, b.y)).collect();
                homography(&board, &px).unwrap()
            })
            .collect();
        let opts = InitialisationOptions {
            skew: false,
            centred_principal_point: false,
        };
        let est = intrinsics_from_homographies(&hs, (640, 480), opts).unwrap();
        for (a, b) in [
            (est.fx, k.fx),
            (est.fy, k.fy),
            (est.cx, k.cx),
            (est.cy, k.cy),
        ] {
            assert!((a - b).abs() < 1e-6, "{est:?}");
        }
        for ((r, t), h) in views().iter().zip(&hs) {
            let (re, te) = pose_from_homography(h, &est).unwrap();
            assert!((re - r).norm() < 1e-8 && (te - t).norm() < 1e-9);
        }
        // The centred fallback lands near the truth (principal point off by 10 px here).
        let centred = intrinsics_from_homographies(
            &hs,
            (640, 480),
            InitialisationOptions {
                skew: false,
                centred_principal_point: true,
            },
        )
        .unwrap();
        assert!((centred.fx - k.fx).abs() < 0.05 * k.fx, "{centred:?}");
    }

    #[test]
    fn degenerate_input_is_refused_not_a_panic() {
        let p = vec![Point2::new(0.0, 0.0); 5];
        assert!(homography(&p, &p).is_none());
        assert!(homography(&p[..3], &p[..3]).is_none());
        let opts = InitialisationOptions {
            skew: false,
            centred_principal_point: false,
        };
        assert!(intrinsics_from_homographies(&[], (640, 480), opts).is_err());
        assert!(intrinsics_from_homographies(&[Matrix3::identity()], (640, 480), opts).is_err());
    }
}
