//! Plane-to-image homographies by the normalised direct linear transform.
//!
//! R. Hartley and A. Zisserman, "Multiple View Geometry in Computer Vision" (2nd ed.),
//! algorithm 4.2: both point sets are moved to zero mean and a mean distance of `sqrt(2)`,
//! the 2n x 9 system `A h = 0` is solved for the null vector of `A` (here the eigenvector of
//! the 9x9 `A'A` with the smallest eigenvalue, accumulated without forming `A`), and the
//! normalisations are undone. Used by the marker pose (IPPE), ChArUco corner interpolation and
//! Zhang's calibration.

use nalgebra::{Matrix3, SMatrix, Vector3};

/// Similarity taking `points` to zero mean and `sqrt(2)` mean distance from the origin.
fn normalisation(points: &[[f64; 2]]) -> Matrix3<f64> {
    let n = points.len().max(1) as f64;
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |(x, y), p| (x + p[0] / n, y + p[1] / n));
    let mean_dist = points
        .iter()
        .map(|p| (p[0] - mx).hypot(p[1] - my))
        .sum::<f64>()
        / n;
    let s = if mean_dist > 0.0 {
        std::f64::consts::SQRT_2 / mean_dist
    } else {
        1.0
    };
    Matrix3::new(s, 0.0, -s * mx, 0.0, s, -s * my, 0.0, 0.0, 1.0)
}

/// The homography `H` (`H[2][2] = 1`) with `image ~ H [x y 1]'` for plane points `(x, y)`,
/// from four or more correspondences, no three collinear.
///
/// `None` when the sets differ in length, hold fewer than four points, or are degenerate (the
/// null space of the DLT system is not one-dimensional, as for coincident or collinear points).
pub fn homography_dlt(plane: &[[f64; 2]], image: &[[f64; 2]]) -> Option<Matrix3<f64>> {
    if plane.len() != image.len() || plane.len() < 4 {
        return None;
    }
    let tp = normalisation(plane);
    let ti = normalisation(image);
    let mut ata = SMatrix::<f64, 9, 9>::zeros();
    for (p, q) in plane.iter().zip(image) {
        let pn = tp * Vector3::new(p[0], p[1], 1.0);
        let qn = ti * Vector3::new(q[0], q[1], 1.0);
        let (x, y, u, v) = (pn.x, pn.y, qn.x, qn.y);
        let r0 = SMatrix::<f64, 9, 1>::from_column_slice(&[
            x,
            y,
            1.0,
            0.0,
            0.0,
            0.0,
            -u * x,
            -u * y,
            -u,
        ]);
        let r1 = SMatrix::<f64, 9, 1>::from_column_slice(&[
            0.0,
            0.0,
            0.0,
            x,
            y,
            1.0,
            -v * x,
            -v * y,
            -v,
        ]);
        ata += r0 * r0.transpose() + r1 * r1.transpose();
    }
    if ata.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let eig = ata.symmetric_eigen();
    let mut order: Vec<usize> = (0..9).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let (smallest, second, largest) = (
        eig.eigenvalues[order[0]],
        eig.eigenvalues[order[1]],
        eig.eigenvalues[order[8]],
    );
    // A second (near-)zero eigenvalue: the points do not determine H.
    if second.is_nan() || second <= 1e-12 * largest || !smallest.is_finite() {
        return None;
    }
    let h = eig.eigenvectors.column(order[0]);
    let hn = Matrix3::new(h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7], h[8]);
    let hm = ti.try_inverse()? * hn * tp;
    let s = hm[(2, 2)];
    if !s.is_finite() || s.abs() < 1e-15 {
        return None;
    }
    let hm = hm / s;
    hm.iter().all(|v| v.is_finite()).then_some(hm)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn apply(h: &Matrix3<f64>, p: [f64; 2]) -> [f64; 2] {
        let q = h * Vector3::new(p[0], p[1], 1.0);
        [q.x / q.z, q.y / q.z]
    }

    #[test]
    fn recovers_an_exact_homography() {
        let truth = Matrix3::new(410.0, 25.0, 320.0, -12.0, 395.0, 240.0, 0.08, -0.05, 1.0);
        let plane: Vec<[f64; 2]> = (0..5)
            .flat_map(|j| (0..4).map(move |i| [i as f64 * 0.1 - 0.15, j as f64 * 0.1 - 0.2]))
            .collect();
        let image: Vec<[f64; 2]> = plane.iter().map(|p| apply(&truth, *p)).collect();
        let h = homography_dlt(&plane, &image).unwrap();
        for (a, b) in h.iter().zip(truth.iter()) {
            assert!((a - b).abs() < 1e-8 * b.abs().max(1.0), "{h} vs {truth}");
        }
    }

    #[test]
    fn degenerate_sets_give_none() {
        let same = vec![[1.0, 2.0]; 6];
        assert!(homography_dlt(&same, &same).is_none());
        let line: Vec<[f64; 2]> = (0..6).map(|i| [i as f64, 2.0 * i as f64]).collect();
        assert!(homography_dlt(&line, &line).is_none());
        assert!(homography_dlt(&line[..3], &line[..3]).is_none());
        assert!(homography_dlt(&line, &line[..5]).is_none());
        let nan = vec![[f64::NAN, 0.0]; 4];
        assert!(homography_dlt(&nan, &nan).is_none());
    }
}
