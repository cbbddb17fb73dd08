//! The principal frame of a point set: centroid, principal axes and variances.

use nalgebra::{Matrix3, Point3, SymmetricEigen, Vector3};

/// Centroid and principal axes of the object points.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PrincipalFrame {
    /// Centroid of the points, object frame, metres.
    pub centroid: Vector3<f64>,
    /// Principal axes as columns, by decreasing variance, right-handed (`e3 = e1 x e2`).
    pub axes: Matrix3<f64>,
    /// Variances along the axes (square metres), decreasing.
    pub variances: Vector3<f64>,
}

impl PrincipalFrame {
    /// The frame of `points` (not empty, finite); `None` when the eigen-decomposition fails.
    pub(crate) fn new(points: &[Point3<f64>]) -> Option<Self> {
        if points.is_empty() {
            return None;
        }
        let n = points.len() as f64;
        let centroid = points.iter().map(|p| p.coords).sum::<Vector3<f64>>() / n;
        let mut cov = Matrix3::zeros();
        for p in points {
            let d = p.coords - centroid;
            cov += d * d.transpose();
        }
        cov /= n;
        if cov.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let eig = SymmetricEigen::new(cov);
        let mut order = [0usize, 1, 2];
        order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
        let [i0, i1, i2] = order;
        let e1 = eig.eigenvectors.column(i0).into_owned();
        let e2 = eig.eigenvectors.column(i1).into_owned();
        let e3 = e1.cross(&e2);
        let variances = Vector3::new(
            eig.eigenvalues[i0].max(0.0),
            eig.eigenvalues[i1].max(0.0),
            eig.eigenvalues[i2].max(0.0),
        );
        Some(Self {
            centroid,
            axes: Matrix3::from_columns(&[e1, e2, e3]),
            variances,
        })
    }
}
