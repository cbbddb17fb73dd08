//! The Micro-RoSA-2 asymmetric line of three LEDs: labelling and the least-squares fix.
//!
//! **Labels.** The three LEDs are back (B), middle (M) and front (F) with `|BM| = lbm`,
//! `|MF| = lmf` and `lbm != lmf`. Of the triangle the three measured points span, the longest
//! side is `BF` and the shortest is the shorter segment; the vertex on both is the end of the
//! shorter segment (the back when `lbm < lmf`, as on the rover: 0.10 m and 0.30 m).
//!
//! **Fit.** With `P` the middle LED and `O` the unit heading (back to front), the model is
//! `B = P - lbm O`, `M = P`, `F = P + lmf O`. Dropping `|O| = 1` makes it linear: nine
//! equations (three LEDs times three coordinates) in six unknowns `(P, O)`,
//!
//! ```text
//! [ I  -lbm I ]  [ P ]   [ B ]
//! [ I    0    ]  [ O ] = [ M ]
//! [ I   lmf I ]          [ F ]
//! ```
//!
//! solved in the least-squares sense (the normal equations separate per coordinate into one
//! 2x2 system), after which `O` is normalized. This is the least-squares fix of the paper;
//! `residual_m` is the RMS distance of the three LEDs from `P + s_i O` with the normalized `O`.
//!
//! **Covariance.** The solution is linear in the LEDs, `P = sum a_i L_i`, `O = sum b_i L_i`, so
//! with the per-LED covariances `S_i` from triangulation,
//! `cov(P) = sum a_i^2 S_i`, `cov(P, O) = sum a_i b_i S_i`, `cov(O) = sum b_i^2 S_i`; the
//! normalization adds the Jacobian `(I - h h^T) / |O|`.
//!
//! **Extra detections.** With more candidates than LEDs, every triple of candidates that uses
//! each left and each right centroid at most once and whose sides pass the distance gates is
//! fitted, and the one with the smallest residual is kept.

use super::ConstellationError;
use super::stereo::StereoPoint;
use nalgebra::{Matrix3, Matrix6, Point3, Vector3};
use serde::{Deserialize, Serialize};

/// The asymmetric line constellation: three LEDs on a line, back-middle and middle-front
/// distances different.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LineConstellation {
    /// Back to middle LED, metres.
    lbm_m: f64,
    /// Middle to front LED, metres.
    lmf_m: f64,
}

impl LineConstellation {
    /// A line with back-middle `lbm_m` and middle-front `lmf_m` (metres, finite, positive,
    /// differing by at least 1 mm so that the labels are defined).
    pub fn new(lbm_m: f64, lmf_m: f64) -> Result<Self, ConstellationError> {
        if !(lbm_m.is_finite() && lbm_m > 0.0) {
            return Err(ConstellationError::InvalidConfig {
                what: "lbm_m",
                why: "must be finite and positive",
            });
        }
        if !(lmf_m.is_finite() && lmf_m > 0.0) {
            return Err(ConstellationError::InvalidConfig {
                what: "lmf_m",
                why: "must be finite and positive",
            });
        }
        if (lbm_m - lmf_m).abs() < 1e-3 {
            return Err(ConstellationError::InvalidConfig {
                what: "lmf_m",
                why: "must differ from lbm_m by 1 mm or more (a symmetric line has no back)",
            });
        }
        Ok(Self { lbm_m, lmf_m })
    }

    /// The Micro-RoSA-2 rover: 0.10 m back-middle, 0.30 m middle-front.
    pub fn micro_rosa_2() -> Self {
        Self {
            lbm_m: 0.10,
            lmf_m: 0.30,
        }
    }

    /// Back to middle, metres.
    pub fn lbm_m(&self) -> f64 {
        self.lbm_m
    }

    /// Middle to front, metres.
    pub fn lmf_m(&self) -> f64 {
        self.lmf_m
    }

    /// Signed positions of back, middle and front along the heading from the middle, metres.
    pub fn offsets_m(&self) -> [f64; 3] {
        [-self.lbm_m, 0.0, self.lmf_m]
    }

    /// Back, middle and front LED positions in a body frame with the middle at the origin and
    /// the heading along +x (for [`super::RigidConstellation`]).
    pub fn leds_in_body(&self) -> [Point3<f64>; 3] {
        [
            Point3::new(-self.lbm_m, 0.0, 0.0),
            Point3::origin(),
            Point3::new(self.lmf_m, 0.0, 0.0),
        ]
    }
}

impl Default for LineConstellation {
    fn default() -> Self {
        Self::micro_rosa_2()
    }
}

/// Gates of the line fit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LineFitConfig {
    /// Fixed part of the tolerance on each side of a candidate triangle, metres.
    pub side_tolerance_m: f64,
    /// Noise part of that tolerance: this many standard deviations of the side length
    /// (from the two points' covariances, `sqrt(tr S_a + tr S_b)`).
    pub gate_sigma: f64,
    /// Largest accepted RMS residual of the fit, metres.
    pub max_residual_m: f64,
}

impl Default for LineFitConfig {
    fn default() -> Self {
        Self {
            side_tolerance_m: 0.02,
            gate_sigma: 5.0,
            max_residual_m: 0.10,
        }
    }
}

impl LineFitConfig {
    /// A validated config: every field finite and non-negative, `max_residual_m` positive.
    pub fn new(
        side_tolerance_m: f64,
        gate_sigma: f64,
        max_residual_m: f64,
    ) -> Result<Self, ConstellationError> {
        let c = Self {
            side_tolerance_m,
            gate_sigma,
            max_residual_m,
        };
        c.validate()?;
        Ok(c)
    }

    /// Checks a config built by hand (see [`Self::new`]).
    pub fn validate(&self) -> Result<(), ConstellationError> {
        let nonneg = |v: f64| v.is_finite() && v >= 0.0;
        if !nonneg(self.side_tolerance_m) {
            return Err(ConstellationError::InvalidConfig {
                what: "side_tolerance_m",
                why: "must be finite and non-negative",
            });
        }
        if !nonneg(self.gate_sigma) {
            return Err(ConstellationError::InvalidConfig {
                what: "gate_sigma",
                why: "must be finite and non-negative",
            });
        }
        if !(self.max_residual_m.is_finite() && self.max_residual_m > 0.0) {
            return Err(ConstellationError::InvalidConfig {
                what: "max_residual_m",
                why: "must be finite and positive",
            });
        }
        Ok(())
    }
}

/// A fix of the line constellation, in the left camera frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LineFix {
    /// `P`, the middle LED's fitted position in the left camera frame, metres (JSON key
    /// `position_m`, DESIGN.md's contract).
    #[serde(rename = "position_m")]
    pub position_in_left_m: [f64; 3],
    /// `O`, the unit heading from back to front in the left camera frame (JSON `heading`).
    #[serde(rename = "heading")]
    pub heading_in_left: [f64; 3],
    /// The triangulated back, middle and front LEDs in the left camera frame, metres (JSON
    /// `leds_m`).
    #[serde(rename = "leds_m")]
    pub leds_in_left_m: [[f64; 3]; 3],
    /// RMS distance of the LEDs from the fitted line model, metres.
    pub residual_m: f64,
    /// Measured back-middle and middle-front distances, metres.
    pub segment_lengths_m: [f64; 2],
    /// First-order covariance of `(position_m, heading)` (6x6, row-major; m^2, m, 1).
    pub covariance: [[f64; 6]; 6],
    /// Index into the candidate list of the back, middle and front LED.
    pub candidates: [usize; 3],
    /// `[left_index, right_index]` of the centroids of back, middle and front.
    pub centroids: [[usize; 2]; 3],
    /// Triples that passed the distance gates and were fitted.
    pub triples_fitted: usize,
    /// The second-smallest residual among them, metres (`None` with a single triple): a value
    /// close to `residual_m` means the choice between two triples was narrow.
    pub runner_up_residual_m: Option<f64>,
}

impl LineFix {
    /// [`Self::position_in_left_m`] as an nalgebra point.
    pub fn position(&self) -> Point3<f64> {
        Point3::from(self.position_in_left_m)
    }

    /// [`Self::heading_in_left`] as an nalgebra vector.
    pub fn heading_vector(&self) -> Vector3<f64> {
        Vector3::from(self.heading_in_left)
    }

    /// The 3x3 covariance of `position_m`, m^2.
    pub fn position_covariance(&self) -> Matrix3<f64> {
        Matrix3::from_fn(|i, j| self.covariance[i][j])
    }

    /// The 3x3 covariance of `heading`.
    pub fn heading_covariance(&self) -> Matrix3<f64> {
        Matrix3::from_fn(|i, j| self.covariance[i + 3][j + 3])
    }
}

/// The least-squares line fit of three labelled LEDs (back, middle, front) with covariances.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineSolution {
    /// The middle LED's fitted position.
    pub position: Point3<f64>,
    /// Unit heading, back to front.
    pub heading: Vector3<f64>,
    /// RMS residual, metres.
    pub residual_m: f64,
    /// Covariance of `(position, heading)`.
    pub covariance: Matrix6<f64>,
}

/// Solves the 9x6 linear system of the [module docs](self) for labelled LEDs `leds`
/// (back, middle, front) with covariances `covs`.
pub fn solve_line(
    constellation: &LineConstellation,
    leds: &[Point3<f64>; 3],
    covs: &[Matrix3<f64>; 3],
) -> Result<LineSolution, ConstellationError> {
    let s = constellation.offsets_m();
    let s1: f64 = s.iter().sum();
    let s2: f64 = s.iter().map(|v| v * v).sum();
    let det = 3.0 * s2 - s1 * s1;
    if det.is_nan() || det <= 0.0 {
        return Err(ConstellationError::Degenerate {
            why: "line offsets give a singular system",
        });
    }
    // Row i of the pseudo-inverse: P = sum a_i L_i, O = sum b_i L_i.
    let a: [f64; 3] = std::array::from_fn(|i| (s2 - s1 * s[i]) / det);
    let b: [f64; 3] = std::array::from_fn(|i| (3.0 * s[i] - s1) / det);
    let mut p = Vector3::zeros();
    let mut o = Vector3::zeros();
    let mut cpp = Matrix3::zeros();
    let mut cpo = Matrix3::zeros();
    let mut coo = Matrix3::zeros();
    for i in 0..3 {
        p += leds[i].coords * a[i];
        o += leds[i].coords * b[i];
        cpp += covs[i] * (a[i] * a[i]);
        cpo += covs[i] * (a[i] * b[i]);
        coo += covs[i] * (b[i] * b[i]);
    }
    let on = o.norm();
    if !(on > 1e-9 && on.is_finite()) {
        return Err(ConstellationError::Degenerate {
            why: "LEDs coincide: no heading",
        });
    }
    let h = o / on;
    let jh = (Matrix3::identity() - h * h.transpose()) / on;
    let mut cov = Matrix6::zeros();
    cov.fixed_view_mut::<3, 3>(0, 0).copy_from(&cpp);
    let cph = cpo * jh.transpose();
    cov.fixed_view_mut::<3, 3>(0, 3).copy_from(&cph);
    cov.fixed_view_mut::<3, 3>(3, 0).copy_from(&cph.transpose());
    cov.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(jh * coo * jh.transpose()));
    let sq: f64 = (0..3)
        .map(|i| (leds[i].coords - (p + h * s[i])).norm_squared())
        .sum();
    Ok(LineSolution {
        position: Point3::from(p),
        heading: h,
        residual_m: (sq / 3.0).sqrt(),
        covariance: cov,
    })
}

/// Labels three points as (back, middle, front) from the triangle's sides; returns indices into
/// `points`.
pub fn label_line(constellation: &LineConstellation, points: &[Point3<f64>; 3]) -> [usize; 3] {
    // Side k is opposite vertex k.
    let side = |i: usize, j: usize| (points[i] - points[j]).norm();
    let sides = [side(1, 2), side(0, 2), side(0, 1)];
    let longest = argmax(&sides);
    let shortest = argmin(&sides);
    // The vertex on both the longest and the shortest side is the one opposite neither.
    let shared = 3 - longest - shortest;
    let (shared, longest, shortest) = if longest == shortest {
        (0, 1, 2) // all sides equal (three coincident points): any labels; the fit fails later
    } else {
        (shared, longest, shortest)
    };
    // Side `shortest` joins every vertex but `shortest`, so its end other than `shared` is
    // vertex `longest`; likewise the longest side's other end is vertex `shortest`.
    let other_of_shortest = longest;
    let other_of_longest = shortest;
    if constellation.lbm_m < constellation.lmf_m {
        // shared = back, other end of the short side = middle, far end = front.
        [shared, other_of_shortest, other_of_longest]
    } else {
        // shared = front, other end of the short side = middle, far end = back.
        [other_of_longest, other_of_shortest, shared]
    }
}

fn argmax(v: &[f64; 3]) -> usize {
    let mut k = 0;
    for i in 1..3 {
        if v[i] > v[k] {
            k = i;
        }
    }
    k
}

fn argmin(v: &[f64; 3]) -> usize {
    let mut k = 0;
    for i in 1..3 {
        if v[i] < v[k] {
            k = i;
        }
    }
    k
}

/// Fits the line constellation to stereo candidates; see the [module docs](self).
pub fn fit_line(
    constellation: &LineConstellation,
    candidates: &[StereoPoint],
    config: &LineFitConfig,
) -> Result<LineFix, ConstellationError> {
    config.validate()?;
    let n = candidates.len();
    if n < 3 {
        return Err(ConstellationError::TooFewPoints {
            found: n,
            needed: 3,
        });
    }
    let lbm = constellation.lbm_m;
    let lmf = constellation.lmf_m;
    let mut expected = [lbm.min(lmf), lbm.max(lmf), lbm + lmf];
    expected.sort_by(f64::total_cmp);
    // No per-frame allocation: positions and covariance traces are read from the candidates.
    let trace = |i: usize| {
        candidates
            .get(i)
            .map_or(0.0, |c| {
                (0..3).map(|k| c.covariance_in_left_m2[k][k]).sum::<f64>()
            })
            .max(0.0)
    };
    let point = |i: usize| candidates.get(i).map(StereoPoint::point);
    let tol = |i: usize, j: usize| {
        config.side_tolerance_m + config.gate_sigma * (trace(i) + trace(j)).sqrt()
    };
    let distinct = |i: usize, j: usize| match (candidates.get(i), candidates.get(j)) {
        (Some(a), Some(b)) => a.left_index != b.left_index && a.right_index != b.right_index,
        _ => false,
    };
    let mut best: Option<(f64, LineSolution, [usize; 3])> = None;
    let mut runner_up: Option<f64> = None;
    let mut fitted = 0usize;
    for i in 0..n {
        for j in (i + 1)..n {
            if !distinct(i, j) {
                continue;
            }
            for k in (j + 1)..n {
                if !(distinct(i, k) && distinct(j, k)) {
                    continue;
                }
                let (Some(pi), Some(pj), Some(pk)) = (point(i), point(j), point(k)) else {
                    continue;
                };
                let tri = [pi, pj, pk];
                let idx = [i, j, k];
                // Distance gate: sorted sides against sorted expected sides, with the loosest
                // of the three pairs' tolerances (a conservative gate).
                let mut sides = [
                    ((pj - pk).norm(), tol(j, k)),
                    ((pi - pk).norm(), tol(i, k)),
                    ((pi - pj).norm(), tol(i, j)),
                ];
                sides.sort_by(|a, b| a.0.total_cmp(&b.0));
                let max_tol = sides.iter().map(|s| s.1).fold(0.0, f64::max);
                if sides
                    .iter()
                    .zip(&expected)
                    .any(|(s, e)| (s.0 - e).abs() > max_tol)
                {
                    continue;
                }
                let labels = label_line(constellation, &tri);
                let leds = labels.map(|l| tri[l]);
                let cand = labels.map(|l| idx[l]);
                let covs = cand.map(|c| {
                    candidates
                        .get(c)
                        .map_or_else(Matrix3::zeros, StereoPoint::covariance)
                });
                let Ok(sol) = solve_line(constellation, &leds, &covs) else {
                    continue;
                };
                fitted += 1;
                match &best {
                    Some((r, _, _)) if sol.residual_m >= *r => {
                        if runner_up.is_none_or(|u| sol.residual_m < u) {
                            runner_up = Some(sol.residual_m);
                        }
                    }
                    _ => {
                        if let Some((r, _, _)) = &best {
                            runner_up = Some(*r);
                        }
                        best = Some((sol.residual_m, sol, cand));
                    }
                }
            }
        }
    }
    let Some((residual_m, sol, cand)) = best else {
        return Err(ConstellationError::NoConsistentAssignment {
            candidates: n,
            tried: 0,
            best_residual_m: None,
            max_residual_m: config.max_residual_m,
        });
    };
    if residual_m > config.max_residual_m {
        return Err(ConstellationError::NoConsistentAssignment {
            candidates: n,
            tried: fitted,
            best_residual_m: Some(residual_m),
            max_residual_m: config.max_residual_m,
        });
    }
    let get = |c: usize| candidates.get(c).copied();
    let (Some(b), Some(m), Some(f)) = (get(cand[0]), get(cand[1]), get(cand[2])) else {
        return Err(ConstellationError::Degenerate {
            why: "candidate index out of range",
        });
    };
    let leds = [b, m, f].map(|c| c.point());
    Ok(LineFix {
        position_in_left_m: sol.position.into(),
        heading_in_left: sol.heading.into(),
        leds_in_left_m: leds.map(|p| p.into()),
        residual_m,
        segment_lengths_m: [(leds[1] - leds[0]).norm(), (leds[2] - leds[1]).norm()],
        covariance: std::array::from_fn(|i| std::array::from_fn(|j| sol.covariance[(i, j)])),
        candidates: cand,
        centroids: [b, m, f].map(|c| [c.left_index, c.right_index]),
        triples_fitted: fitted,
        runner_up_residual_m: runner_up,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_follow_the_short_and_long_sides() {
        let c = LineConstellation::micro_rosa_2();
        let b = Point3::new(-0.1, 0.0, 5.0);
        let m = Point3::new(0.0, 0.0, 5.0);
        let f = Point3::new(0.3, 0.0, 5.0);
        for perm in [
            [0, 1, 2],
            [0, 2, 1],
            [1, 0, 2],
            [1, 2, 0],
            [2, 0, 1],
            [2, 1, 0],
        ] {
            let pts = [b, m, f];
            let tri = perm.map(|k| pts[k]);
            let labels = label_line(&c, &tri);
            assert_eq!(labels.map(|l| perm[l]), [0, 1, 2], "perm {perm:?}");
        }
        let reversed = LineConstellation::new(0.3, 0.1).unwrap();
        let tri = [f, m, b];
        // With lbm = 0.3 and lmf = 0.1 the LED at x = 0.3 (index 0) is the back, x = -0.1
        // (index 2, on the shortest and the longest side) the front.
        assert_eq!(label_line(&reversed, &tri), [0, 1, 2]);
    }

    #[test]
    fn exact_leds_give_the_exact_line() {
        let c = LineConstellation::micro_rosa_2();
        let h = Vector3::new(0.6, 0.0, 0.8);
        let p = Point3::new(0.2, 0.5, 6.0);
        let leds = c.offsets_m().map(|s| p + h * s);
        let sol = solve_line(&c, &leds, &[Matrix3::identity() * 1e-6; 3]).unwrap();
        assert!((sol.position - p).norm() < 1e-12);
        assert!((sol.heading - h).norm() < 1e-12);
        assert!(sol.residual_m < 1e-12);
    }

    #[test]
    fn rejects_symmetric_lines() {
        assert!(LineConstellation::new(0.2, 0.2).is_err());
        assert!(LineConstellation::new(f64::NAN, 0.2).is_err());
        assert!(LineFitConfig::new(0.01, 3.0, 0.0).is_err());
    }
}
