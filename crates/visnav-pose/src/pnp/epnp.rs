//! EPnP: V. Lepetit, F. Moreno-Noguer and P. Fua, "EPnP: An Accurate O(n) Solution to the PnP
//! Problem", IJCV 81(2), 2009.
//!
//! Each object point is written as a barycentric combination `p_i = sum_j alpha_ij c_j` of
//! four control points (three for a planar target, section 3.4 of the paper). The control
//! points are the centroid and the centroid plus one standard deviation along each principal
//! axis of the points, so the barycentric coordinates follow from dot products. The projection
//! equations are linear in the camera coordinates of the control points, `M x = 0` with `M`
//! `2n x 12` (`2n x 9` planar); `x` lies in the span of the `N` eigenvectors of `M^T M` with
//! the smallest eigenvalues, `x = sum_a beta_a v_a`, and the `betas` follow from the distances
//! between control points, which the rigid motion preserves (section 3.3):
//!
//! - `N = 1`, `N = 2` and (general case) `N = 3`: linearisation, solving for the products
//!   `beta_a beta_b` by least squares over the 6 (planar: 3) distance constraints;
//! - `N = 4` (general) and `N = 3` (planar) have more products than constraints; as in the
//!   paper's reference implementation, only the products `beta_1 beta_a` are kept to start;
//!
//! and every start is polished by Gauss-Newton on the distance constraints over all four
//! (planar: three) betas (section 3.5; a start for `N` has its other betas at zero). The
//! camera frame follows from the camera coordinates of the points by absolute orientation
//! (Kabsch/Umeyama without scale); the solution with the lowest reprojection error in
//! normalised coordinates wins.
//!
//! Input image points are undistorted normalised coordinates `(X/Z, Y/Z)`.

use super::frame::PrincipalFrame;
use nalgebra::{
    DMatrix, DVector, Matrix3, Matrix4, Point3, SymmetricEigen, Vector2, Vector3, Vector4,
};

/// An EPnP pose.
#[derive(Debug, Clone, Copy)]
pub(crate) struct EpnpPose {
    /// `camera_from_object` rotation.
    pub rotation: Matrix3<f64>,
    /// `camera_from_object` translation, metres.
    pub translation: Vector3<f64>,
    /// The number `N` of null-space vectors of the winning solution.
    pub null_space_dim: usize,
}

/// Gauss-Newton iterations on the betas (the reference implementation uses 5).
const GAUSS_NEWTON_ITERATIONS: usize = 10;

/// Pairs of control points for 4 (general) and 3 (planar) control points.
const PAIRS4: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
const PAIRS3: [(usize, usize); 3] = [(0, 1), (0, 2), (1, 2)];

/// EPnP on `object` points and their undistorted normalised image points; `planar` uses three
/// control points in the plane of the two leading principal axes (points off that plane are
/// projected onto it). `None` when no start gives a finite pose.
pub(crate) fn solve(
    frame: &PrincipalFrame,
    object: &[Point3<f64>],
    image: &[Vector2<f64>],
    planar: bool,
) -> Option<EpnpPose> {
    let k = if planar { 3 } else { 4 };
    let dims = k - 1;
    // Control points in the object frame and the per-axis scale (one standard deviation).
    let mut sd = [0.0; 3];
    let mut cw = [frame.centroid; 4];
    for a in 0..dims {
        sd[a] = frame.variances[a].sqrt();
        if !(sd[a] > 0.0 && sd[a].is_finite()) {
            return None;
        }
        cw[a + 1] = frame.centroid + frame.axes.column(a) * sd[a];
    }
    // Barycentric coordinates, and the points they represent (the object points themselves,
    // or their projections onto the plane in the planar case).
    let mut alphas = Vec::with_capacity(object.len());
    let mut model = Vec::with_capacity(object.len());
    for p in object {
        let d = p.coords - frame.centroid;
        let mut al = [0.0; 4];
        let mut m = frame.centroid;
        let mut sum = 0.0;
        for a in 0..dims {
            let axis = frame.axes.column(a);
            let q = d.dot(&axis);
            al[a + 1] = q / sd[a];
            sum += al[a + 1];
            m += axis * q;
        }
        al[0] = 1.0 - sum;
        alphas.push(al);
        model.push(m);
    }
    // M^T M accumulated from the two rows of each point:
    // sum_j alpha_j (c_j.x - u c_j.z) = 0 and sum_j alpha_j (c_j.y - v c_j.z) = 0.
    let m3 = 3 * k;
    let mut mtm = DMatrix::<f64>::zeros(m3, m3);
    let mut r1 = [0.0; 12];
    let mut r2 = [0.0; 12];
    for (al, u) in alphas.iter().zip(image) {
        for j in 0..k {
            r1[3 * j] = al[j];
            r1[3 * j + 1] = 0.0;
            r1[3 * j + 2] = -al[j] * u.x;
            r2[3 * j] = 0.0;
            r2[3 * j + 1] = al[j];
            r2[3 * j + 2] = -al[j] * u.y;
        }
        for r in 0..m3 {
            for c in r..m3 {
                mtm[(r, c)] += r1[r] * r1[c] + r2[r] * r2[c];
            }
        }
    }
    for r in 0..m3 {
        for c in 0..r {
            mtm[(r, c)] = mtm[(c, r)];
        }
    }
    if mtm.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let eig = SymmetricEigen::new(mtm);
    let mut order: Vec<usize> = (0..m3).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let max_n = if planar { 3 } else { 4 };
    let v: Vec<DVector<f64>> = order
        .iter()
        .take(max_n)
        .map(|&i| eig.eigenvectors.column(i).into_owned())
        .collect();
    let pairs: &[(usize, usize)] = if planar { &PAIRS3 } else { &PAIRS4 };
    let rho: Vec<f64> = pairs
        .iter()
        .map(|&(i, j)| (cw[i] - cw[j]).norm_squared())
        .collect();
    // d[p][a]: the difference between control points i and j of pair p in eigenvector a.
    let d: Vec<[Vector3<f64>; 4]> = pairs
        .iter()
        .map(|&(i, j)| {
            let mut out = [Vector3::zeros(); 4];
            for (o, va) in out.iter_mut().zip(&v) {
                *o = Vector3::new(
                    va[3 * i] - va[3 * j],
                    va[3 * i + 1] - va[3 * j + 1],
                    va[3 * i + 2] - va[3 * j + 2],
                );
            }
            out
        })
        .collect();

    let mut best: Option<(f64, EpnpPose)> = None;
    for nb in 1..=max_n {
        let Some(mut betas) = linearised(&d, &rho, nb, planar) else {
            continue;
        };
        // Gauss-Newton over all the betas the control points allow, from each start.
        gauss_newton(&d, &rho, &mut betas, max_n);
        let Some((pose, sse)) =
            pose_from_betas(&v, &betas, max_n, k, &alphas, &model, object, image)
        else {
            continue;
        };
        if best.as_ref().is_none_or(|(s, _)| sse < *s) {
            best = Some((
                sse,
                EpnpPose {
                    null_space_dim: nb,
                    ..pose
                },
            ));
        }
    }
    best.map(|(_, p)| p)
}

/// Initial betas by linearisation: least squares for the products `beta_a beta_b` listed for
/// this `N`, then `beta_1 = sqrt|beta_11|` and `beta_a = sqrt|beta_aa| sign(beta_1a)` where the
/// square is among the unknowns, `beta_1a / beta_1` where it is not.
fn linearised(
    d: &[[Vector3<f64>; 4]],
    rho: &[f64],
    nb: usize,
    planar: bool,
) -> Option<Vector4<f64>> {
    const N1: &[(usize, usize)] = &[(0, 0)];
    const N2: &[(usize, usize)] = &[(0, 0), (0, 1), (1, 1)];
    const N3: &[(usize, usize)] = &[(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];
    const N3_PLANAR: &[(usize, usize)] = &[(0, 0), (0, 1), (0, 2)];
    const N4: &[(usize, usize)] = &[(0, 0), (0, 1), (0, 2), (0, 3)];
    let products = match (nb, planar) {
        (1, _) => N1,
        (2, _) => N2,
        (3, false) => N3,
        (3, true) => N3_PLANAR,
        (4, false) => N4,
        _ => return None,
    };
    let mut l = DMatrix::<f64>::zeros(d.len(), products.len());
    for (p, dp) in d.iter().enumerate() {
        for (c, &(a, b)) in products.iter().enumerate() {
            let w = if a == b { 1.0 } else { 2.0 };
            l[(p, c)] = w * dp[a].dot(&dp[b]);
        }
    }
    let rhs = DVector::from_column_slice(rho);
    // Normal equations by Cholesky (a few times cheaper than the SVD at these sizes); the SVD's
    // minimum-norm solution where they are singular.
    let lt = l.transpose();
    let x = match (&lt * &l).cholesky() {
        Some(c) => c.solve(&(&lt * &rhs)),
        None => l.svd(true, true).solve(&rhs, 1e-14).ok()?,
    };
    let b11 = x[0];
    let beta1 = b11.abs().sqrt();
    if !(beta1.is_finite() && beta1 > 0.0) {
        return None;
    }
    let mut betas = Vector4::zeros();
    betas[0] = beta1;
    for a in 1..nb {
        let b1a = products
            .iter()
            .position(|&pr| pr == (0, a))
            .map(|c| x[c])
            .unwrap_or(0.0);
        betas[a] = match products.iter().position(|&pr| pr == (a, a)) {
            Some(c) => x[c].abs().sqrt() * if b1a < 0.0 { -1.0 } else { 1.0 },
            None => b1a / beta1,
        };
    }
    if betas.iter().all(|b| b.is_finite()) {
        Some(betas)
    } else {
        None
    }
}

/// Gauss-Newton on `sum_p (|sum_a beta_a d_pa|^2 - rho_p)^2` over the first `nb` betas.
fn gauss_newton(d: &[[Vector3<f64>; 4]], rho: &[f64], betas: &mut Vector4<f64>, nb: usize) {
    let cost_and_normal = |b: &Vector4<f64>| -> (f64, Matrix4<f64>, Vector4<f64>) {
        let mut jtj = Matrix4::zeros();
        let mut jtf = Vector4::zeros();
        let mut cost = 0.0;
        for (dp, &r) in d.iter().zip(rho) {
            let mut w = Vector3::zeros();
            for a in 0..nb {
                w += dp[a] * b[a];
            }
            let f = w.norm_squared() - r;
            let mut j = Vector4::zeros();
            for a in 0..nb {
                j[a] = 2.0 * w.dot(&dp[a]);
            }
            jtj += j * j.transpose();
            jtf += j * f;
            cost += f * f;
        }
        // Unused betas stay where they are.
        for a in nb..4 {
            jtj[(a, a)] = 1.0;
        }
        (cost, jtj, jtf)
    };
    let (mut cost, mut jtj, mut jtf) = cost_and_normal(betas);
    for _ in 0..GAUSS_NEWTON_ITERATIONS {
        let Some(step) = jtj.cholesky().map(|c| c.solve(&(-jtf))) else {
            return;
        };
        let nb_new = *betas + step;
        let (c2, j2, f2) = cost_and_normal(&nb_new);
        // Stop unless the cost falls (a NaN cost stops too).
        if c2.partial_cmp(&cost) != Some(std::cmp::Ordering::Less) {
            return;
        }
        let small = step.norm() <= 1e-15 * betas.norm();
        (*betas, cost, jtj, jtf) = (nb_new, c2, j2, f2);
        if small {
            return;
        }
    }
}

/// The pose for a set of betas and its sum of squared normalised reprojection errors.
#[allow(
    clippy::too_many_arguments,
    reason = "internal helper over the solver's state"
)]
fn pose_from_betas(
    v: &[DVector<f64>],
    betas: &Vector4<f64>,
    nb: usize,
    k: usize,
    alphas: &[[f64; 4]],
    model: &[Vector3<f64>],
    object: &[Point3<f64>],
    image: &[Vector2<f64>],
) -> Option<(EpnpPose, f64)> {
    let mut cc = [Vector3::zeros(); 4];
    for (a, va) in v.iter().enumerate().take(nb) {
        for (j, c) in cc.iter_mut().enumerate().take(k) {
            *c += Vector3::new(va[3 * j], va[3 * j + 1], va[3 * j + 2]) * betas[a];
        }
    }
    let mut pc: Vec<Vector3<f64>> = alphas
        .iter()
        .map(|al| (0..k).fold(Vector3::zeros(), |s, j| s + cc[j] * al[j]))
        .collect();
    // The null space fixes x only up to sign: put the points in front of the camera.
    let mean_z = pc.iter().map(|p| p.z).sum::<f64>();
    if mean_z < 0.0 {
        pc.iter_mut().for_each(|p| *p = -*p);
    }
    let (rotation, translation) = absolute_orientation(model, &pc)?;
    let mut sse = 0.0;
    for (p, u) in object.iter().zip(image) {
        let q = rotation * p.coords + translation;
        sse += if q.z > 0.0 {
            (q.x / q.z - u.x).powi(2) + (q.y / q.z - u.y).powi(2)
        } else {
            1e6
        };
    }
    if !sse.is_finite() {
        return None;
    }
    Some((
        EpnpPose {
            rotation,
            translation,
            null_space_dim: nb,
        },
        sse,
    ))
}

/// `(R, t)` minimising `sum |R a_i + t - b_i|^2` (Kabsch, with the reflection removed;
/// S. Umeyama, "Least-squares estimation of transformation parameters between two point
/// patterns", IEEE TPAMI 13(4), 1991, without the scale).
pub(crate) fn absolute_orientation(
    a: &[Vector3<f64>],
    b: &[Vector3<f64>],
) -> Option<(Matrix3<f64>, Vector3<f64>)> {
    let n = a.len() as f64;
    if a.is_empty() || a.len() != b.len() {
        return None;
    }
    let ca = a.iter().sum::<Vector3<f64>>() / n;
    let cb = b.iter().sum::<Vector3<f64>>() / n;
    let mut h = Matrix3::zeros();
    for (p, q) in a.iter().zip(b) {
        h += (q - cb) * (p - ca).transpose();
    }
    if h.iter().any(|x| !x.is_finite()) {
        return None;
    }
    let svd = h.svd(true, true);
    let (u, vt) = (svd.u?, svd.v_t?);
    // Flip the axis of the smallest singular value where `U V^T` is a reflection (the SVD's
    // order is not relied on).
    let mut s = Matrix3::identity();
    if (u * vt).determinant() < 0.0 {
        let imin = svd.singular_values.imin();
        s[(imin, imin)] = -1.0;
    }
    let r = u * s * vt;
    let t = cb - r * ca;
    Some((r, t))
}
