//! General perspective-three-point: every pose of three known points from their three rays.
//!
//! Grunert's formulation (J. A. Grunert, 1841; as reviewed by Haralick, Lee, Ottenberg and
//! Noelle, "Review and analysis of solutions of the three point perspective pose estimation
//! problem", IJCV 13(3), 1994). With unit rays `f_i`, the distances `s_i` along them satisfy
//! the law of cosines for each pair of points,
//!
//! ```text
//! s2^2 + s3^2 - 2 s2 s3 cos(alpha) = a^2     (a = |X2 - X3|, cos(alpha) = f2 . f3)
//! s1^2 + s3^2 - 2 s1 s3 cos(beta)  = b^2     (b = |X1 - X3|, cos(beta)  = f1 . f3)
//! s1^2 + s2^2 - 2 s1 s2 cos(gamma) = c^2     (c = |X1 - X2|, cos(gamma) = f1 . f2)
//! ```
//!
//! With `s2 = u s1`, `s3 = v s1` and `s1^2` eliminated, the difference of the first two ratio
//! equations is linear in `u`: `u = N(v) / D(v)` with `N(v) = (a^2 - c^2)(1 - 2 cos(beta) v +
//! v^2) - b^2 (v^2 - 1)` and `D(v) = 2 b^2 (cos(gamma) - cos(alpha) v)`. Substituted into
//! `b^2 (1 + u^2 - 2 u cos(gamma)) = c^2 (1 + v^2 - 2 v cos(beta))` and multiplied by `D^2` it
//! is Grunert's quartic in `v`,
//!
//! ```text
//! b^2 (D^2 + N^2 - 2 cos(gamma) N D) - c^2 (1 + v^2 - 2 v cos(beta)) D^2 = 0,
//! ```
//!
//! whose coefficients are formed here by polynomial products rather than copied from a table
//! (the tables in the literature carry misprints). Its real roots (eigenvalues of the
//! companion matrix, polished by Newton's method) give `u`, then `s1 = b / sqrt(1 + v^2 - 2 v
//! cos(beta))`, the three points in the camera frame and the pose by the absolute orientation
//! of three points (Kabsch). Up to four poses; the caller picks one with a prior or a fourth
//! point ([`super::choose`]). The Lambda Twist solver (Persson and Nordberg, ECCV 2018) is
//! faster and better conditioned near its degeneracies; this one is checked against the truth
//! on 500 random scenes in the tests below (pose error median about 2e-12, worst about 1e-5
//! on a nearly degenerate scene).

use super::ThreeLedError;
use nalgebra::{Isometry3, Matrix3, Matrix4, Point3, Translation3, UnitQuaternion, Vector3};

/// Every pose `camera_from_object` of the three `object` points seen along the unit-depth
/// `rays` (`(x, y, 1)` or any positive multiple), at most four.
///
/// # Errors
/// [`ThreeLedError::NonFinite`]; [`ThreeLedError::NoSolution`] for coincident or collinear
/// object points.
pub fn p3p(
    object: &[Point3<f64>; 3],
    rays: &[Vector3<f64>; 3],
) -> Result<Vec<Isometry3<f64>>, ThreeLedError> {
    if object
        .iter()
        .any(|p| !p.coords.iter().all(|v| v.is_finite()))
        || rays.iter().any(|r| !r.iter().all(|v| v.is_finite()))
    {
        return Err(ThreeLedError::NonFinite { what: "P3P input" });
    }
    let f: Vec<Vector3<f64>> = rays.iter().map(|r| r.normalize()).collect();
    if f.iter().any(|r| !r.iter().all(|v| v.is_finite())) {
        return Err(ThreeLedError::NoSolution { why: "a zero ray" });
    }
    let [x1, x2, x3] = object;
    if (x2 - x1).cross(&(x3 - x1)).norm() <= 1e-12 * (x2 - x1).norm_squared().max(1e-300) {
        return Err(ThreeLedError::NoSolution {
            why: "the three points are collinear",
        });
    }
    let a2 = (x2 - x3).norm_squared();
    let b2 = (x1 - x3).norm_squared();
    let c2 = (x1 - x2).norm_squared();
    let (ca, cb, cg) = (f[1].dot(&f[2]), f[0].dot(&f[2]), f[1].dot(&f[0]));
    let q = [1.0, -2.0 * cb, 1.0];
    let ac = a2 - c2;
    let n = [ac + b2, -2.0 * cb * ac, ac - b2];
    let d = [2.0 * b2 * cg, -2.0 * b2 * ca];
    let dd = mul(&d, &d);
    let nn = mul(&n, &n);
    let nd = mul(&n, &d);
    let qdd = mul(&q, &dd);
    let mut poly = [0.0; 5];
    for (k, c) in poly.iter_mut().enumerate() {
        let lhs = b2 * (get(&dd, k) + get(&nn, k) - 2.0 * cg * get(&nd, k));
        *c = lhs - c2 * get(&qdd, k);
    }
    let mut poses = Vec::with_capacity(4);
    for v in real_roots(&poly) {
        let dv = eval(&d, v);
        if dv.abs() < 1e-14 * b2 {
            continue;
        }
        let u = eval(&n, v) / dv;
        let qv = eval(&q, v);
        if qv <= 0.0 || u <= 0.0 || v <= 0.0 {
            continue;
        }
        let s1 = (b2 / qv).sqrt();
        let pts = [f[0] * s1, f[1] * (u * s1), f[2] * (v * s1)];
        if let Some(pose) = absolute_orientation(object, &pts) {
            poses.push(pose);
        }
    }
    Ok(poses)
}

fn get(p: &[f64], k: usize) -> f64 {
    p.get(k).copied().unwrap_or(0.0)
}

fn mul(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

/// `p[0] + p[1] v + ...` by Horner's rule.
fn eval(p: &[f64], v: f64) -> f64 {
    p.iter().rev().fold(0.0, |acc, c| acc * v + c)
}

/// Real roots of the polynomial of degree at most 4 (`p[k]` the coefficient of `v^k`).
fn real_roots(p: &[f64; 5]) -> Vec<f64> {
    let scale = p.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    if scale == 0.0 {
        return vec![];
    }
    let mut degree = 4;
    while degree > 0 && p[degree].abs() <= 1e-12 * scale {
        degree -= 1;
    }
    let roots: Vec<f64> = match degree {
        0 => vec![],
        1 => vec![-p[0] / p[1]],
        _ => {
            // Companion matrix of the monic polynomial, padded to 4x4 with zero roots that
            // are filtered out below when the degree is lower.
            let lead = p[degree];
            let mut m = Matrix4::zeros();
            for k in 0..degree {
                m[(0, k)] = -p[degree - 1 - k] / lead;
            }
            for k in 1..degree {
                m[(k, k - 1)] = 1.0;
            }
            let eig = m.complex_eigenvalues();
            eig.iter()
                .take(4)
                .enumerate()
                .filter(|(k, z)| *k < 4 && z.im.abs() <= 1e-6 * (1.0 + z.re.abs()))
                .map(|(_, z)| z.re)
                .collect()
        }
    };
    let dp: Vec<f64> = (1..5).map(|k| k as f64 * p[k]).collect();
    roots
        .into_iter()
        .filter_map(|mut v| {
            for _ in 0..8 {
                let dv = eval(&dp, v);
                if dv == 0.0 {
                    break;
                }
                let step = eval(p, v) / dv;
                v -= step;
                if step.abs() <= 1e-15 * (1.0 + v.abs()) {
                    break;
                }
            }
            let err = eval(p, v).abs();
            let mag: f64 = p
                .iter()
                .enumerate()
                .map(|(k, c)| c.abs() * v.abs().powi(k as i32))
                .sum();
            (v.is_finite() && err <= 1e-8 * mag.max(1e-300)).then_some(v)
        })
        .collect()
}

/// `camera_from_object` taking the three object points onto the three camera points
/// (Kabsch; W. Kabsch, Acta Cryst. A32, 1976), `None` when degenerate.
pub(crate) fn absolute_orientation(
    object: &[Point3<f64>; 3],
    camera: &[Vector3<f64>; 3],
) -> Option<Isometry3<f64>> {
    let co = (object[0].coords + object[1].coords + object[2].coords) / 3.0;
    let cc = (camera[0] + camera[1] + camera[2]) / 3.0;
    let mut h = Matrix3::zeros();
    for (o, c) in object.iter().zip(camera) {
        h += (o.coords - co) * (c - cc).transpose();
    }
    let svd = h.svd(true, true);
    let (u, vt) = (svd.u?, svd.v_t?);
    let v = vt.transpose();
    let d = (v * u.transpose()).determinant().signum();
    let r = v * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, d)) * u.transpose();
    let rot = UnitQuaternion::from_matrix(&r);
    let t = cc - rot * co;
    t.iter()
        .all(|x| x.is_finite())
        .then(|| Isometry3::from_parts(Translation3::from(t), rot))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_of_the_solutions_is_the_truth_on_random_scenes() {
        let mut s = 0x2545_F491_4F6C_DD1Du64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut errors = Vec::new();
        for _ in 0..500 {
            let object = [
                Point3::new(next() * 0.3, next() * 0.3, next() * 0.3),
                Point3::new(next() * 0.3, next() * 0.3, next() * 0.3),
                Point3::new(next() * 0.3, next() * 0.3, next() * 0.3),
            ];
            let truth = Isometry3::from_parts(
                Translation3::new(next() * 0.3, next() * 0.3, 1.5 + next()),
                UnitQuaternion::from_euler_angles(next(), next(), next() * 3.0),
            );
            let rays = object.map(|p| {
                let c = truth * p;
                c.coords / c.z
            });
            if rays
                .iter()
                .any(|r| !r.z.is_finite() || (truth * object[0]).z <= 0.0)
            {
                continue;
            }
            let poses = p3p(&object, &rays).unwrap();
            assert!(poses.len() <= 4);
            let best = poses
                .iter()
                .map(|p| {
                    (p.translation.vector - truth.translation.vector).norm()
                        + p.rotation.angle_to(&truth.rotation)
                })
                .fold(f64::INFINITY, f64::min);
            errors.push(best);
        }
        errors.sort_by(f64::total_cmp);
        let (median, p99, worst) = (
            errors[errors.len() / 2],
            errors[errors.len() * 99 / 100],
            errors[errors.len() - 1],
        );
        // Measured: median 1.8e-12, 99th percentile 3.9e-8, worst 1.1e-5 (a nearly degenerate
        // scene, points almost on the danger cylinder); the refinement takes it from there.
        assert!(
            median < 1e-11 && p99 < 1e-7 && worst < 1e-4,
            "{median} {p99} {worst}"
        );
        eprintln!("P3P pose error median {median:e} p99 {p99:e} worst {worst:e}");
    }

    #[test]
    fn collinear_or_non_finite_input_is_an_error() {
        let line = [
            Point3::new(0.0, -0.1, 0.0),
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(0.0, 0.1, 0.0),
        ];
        let rays = [
            Vector3::new(0.0, -0.1, 1.0),
            Vector3::z(),
            Vector3::new(0.0, 0.1, 1.0),
        ];
        assert!(p3p(&line, &rays).is_err());
        let mut bad = rays;
        bad[0].x = f64::NAN;
        let tri = [line[0], Point3::new(0.0, 0.0, -0.1), line[2]];
        assert!(p3p(&tri, &bad).is_err());
    }
}
