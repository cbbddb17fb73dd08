//! Levenberg-Marquardt over "global" parameters shared by every view (intrinsics, a stereo
//! rig's `right_from_left`) and six "local" parameters per view (the board's pose), solved with
//! the Schur complement of the block-diagonal pose part.
//!
//! The normal equations of a calibration have an arrow structure:
//!
//! ```text
//! [ A    B_1  ...  B_n ] [dg ]   [-g_g ]
//! [ B_1' D_1           ] [dl1] = [-g_l1]
//! [  ...      ...      ] [...]   [ ... ]
//! [ B_n'           D_n ] [dln]   [-g_ln]
//! ```
//!
//! with `A = sum J_g' J_g` (global x global), `B_i = J_g,i' J_l,i`, `D_i = J_l,i' J_l,i` (6x6).
//! Eliminating the poses leaves the reduced system `S dg = -g_g + sum B_i D_i^-1 g_li`,
//! `S = A - sum B_i D_i^-1 B_i'`, of the size of the global block (at most 32 here), so one
//! iteration costs O(views) instead of the O(views^3) of a dense solve. The poses follow from
//! `dl_i = -D_i^-1 (g_li + B_i' dg)`. This is the reduction bundle adjusters use (Triggs et al.,
//! "Bundle adjustment: a modern synthesis", 2000, section 6.1).
//!
//! Damping is Marquardt's (`lambda` times each block's diagonal), so parameters of very
//! different scales (a focal length of 500 px and k3 of 0.2) are damped alike. No crate on the
//! workspace's nalgebra exploits this structure (levenberg-marquardt 0.15 factors the dense
//! Jacobian by QR: at 50 views that is a 10800 x 309 factorisation per step), hence this one.
//!
//! At the solution, `S^-1` is the covariance of the global parameters up to the residual
//! variance, and `D_i^-1 + D_i^-1 B_i' S^-1 B_i D_i^-1` that of view `i`'s pose.

use crate::CalibError;
use nalgebra::{DMatrix, DVector, Matrix6, Vector6};

/// One view's residuals and Jacobians at the current parameters.
#[derive(Debug, Clone)]
pub(crate) struct ViewLinearization {
    /// Residuals (predicted minus observed), 2 per corner.
    pub residuals: DVector<f64>,
    /// `d residuals / d global`, `residuals.len() x global_len`.
    pub d_global: DMatrix<f64>,
    /// `d residuals / d local` (the view's pose), `residuals.len() x 6`.
    pub d_local: DMatrix<f64>,
}

/// A least-squares problem with the arrow structure above.
pub(crate) trait BlockProblem {
    /// Number of global parameters.
    fn global_len(&self) -> usize;
    /// Number of views (local blocks of 6).
    fn view_count(&self) -> usize;
    /// Linearizes view `view` at `global` and the view's pose `local`.
    fn linearize(
        &self,
        view: usize,
        global: &[f64],
        local: &Vector6<f64>,
    ) -> Result<ViewLinearization, CalibError>;
    /// Residuals only (for trial steps).
    fn residuals(
        &self,
        view: usize,
        global: &[f64],
        local: &Vector6<f64>,
    ) -> Result<DVector<f64>, CalibError>;
}

/// When the iteration stops.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SolverSettings {
    /// Most iterations (accepted or rejected steps).
    pub max_iterations: usize,
    /// Stop when a step lowers the cost by less than this fraction.
    pub relative_cost_tolerance: f64,
    /// Stop when every parameter moves by less than this fraction of its value (plus 1e-12).
    pub relative_step_tolerance: f64,
}

impl Default for SolverSettings {
    fn default() -> Self {
        Self {
            max_iterations: 100,
            relative_cost_tolerance: 1e-12,
            relative_step_tolerance: 1e-12,
        }
    }
}

/// The solution and what the solver learnt about it.
#[derive(Debug, Clone)]
pub(crate) struct Solution {
    /// Global parameters.
    pub global: Vec<f64>,
    /// Each view's pose.
    pub local: Vec<Vector6<f64>>,
    /// Sum of squared residuals.
    pub cost: f64,
    /// Number of residuals.
    pub residual_count: usize,
    /// Iterations taken.
    pub iterations: usize,
    /// `S^-1` at the solution (undamped): the global covariance over the residual variance.
    pub global_information_inverse: DMatrix<f64>,
    /// Each view's pose covariance over the residual variance.
    pub local_information_inverse: Vec<Matrix6<f64>>,
    /// Per view, `(E_i = B_i D_i^-1, D_i^-1)` at the solution: with `S^-1` they give every
    /// cross-covariance (`cov(g, l_i) = -S^-1 E_i`, `cov(l_i, l_j) = d_ij D_i^-1 + E_i' S^-1
    /// E_j`, over the residual variance).
    pub view_blocks: Vec<(DMatrix<f64>, Matrix6<f64>)>,
}

impl Solution {
    /// The residual variance estimate, `cost / (residuals - parameters)`.
    pub fn residual_variance(&self) -> f64 {
        let params = self.global.len() + 6 * self.local.len();
        let dof = self.residual_count.saturating_sub(params).max(1);
        self.cost / dof as f64
    }
}

/// The normal equations at one linearization point.
struct Assembled {
    /// `A`, global x global.
    a: DMatrix<f64>,
    /// `g_g`.
    g_g: DVector<f64>,
    /// Each view's blocks.
    blocks: Vec<ViewBlocks>,
    /// Sum of squared residuals.
    cost: f64,
    /// Number of residuals.
    count: usize,
}

/// Per-view blocks of the normal equations.
struct ViewBlocks {
    /// `B_i`, global x 6.
    b: DMatrix<f64>,
    /// `D_i`.
    d: Matrix6<f64>,
    /// `g_li`.
    g: Vector6<f64>,
}

fn cost_of<P: BlockProblem>(
    problem: &P,
    global: &[f64],
    local: &[Vector6<f64>],
) -> Result<f64, CalibError> {
    let mut cost = 0.0;
    for (v, pose) in local.iter().enumerate() {
        cost += problem.residuals(v, global, pose)?.norm_squared();
    }
    if cost.is_finite() {
        Ok(cost)
    } else {
        Err(CalibError::Solver {
            why: "non-finite residuals",
        })
    }
}

fn assemble<P: BlockProblem>(
    problem: &P,
    global: &[f64],
    local: &[Vector6<f64>],
) -> Result<Assembled, CalibError> {
    let ng = problem.global_len();
    let mut a = DMatrix::zeros(ng, ng);
    let mut g_g = DVector::zeros(ng);
    let mut blocks = Vec::with_capacity(local.len());
    let mut cost = 0.0;
    let mut count = 0;
    for (v, pose) in local.iter().enumerate() {
        let lin = problem.linearize(v, global, pose)?;
        let jg = &lin.d_global;
        let jl = &lin.d_local;
        let r = &lin.residuals;
        a += jg.tr_mul(jg);
        g_g += jg.tr_mul(r);
        let b = jg.tr_mul(jl);
        let d_dyn = jl.tr_mul(jl);
        let g_dyn = jl.tr_mul(r);
        let d = Matrix6::from_fn(|i, j| d_dyn[(i, j)]);
        let g = Vector6::from_fn(|i, _| g_dyn[i]);
        cost += r.norm_squared();
        count += r.len();
        blocks.push(ViewBlocks { b, d, g });
    }
    if !cost.is_finite() || a.iter().any(|x| !x.is_finite()) {
        return Err(CalibError::Solver {
            why: "non-finite Jacobian or residuals",
        });
    }
    Ok(Assembled {
        a,
        g_g,
        blocks,
        cost,
        count,
    })
}

/// Damped Schur step: returns `(dg, dl)` or None when the damped system is singular.
fn schur_step(
    a: &DMatrix<f64>,
    g_g: &DVector<f64>,
    blocks: &[ViewBlocks],
    lambda: f64,
) -> Option<(DVector<f64>, Vec<Vector6<f64>>)> {
    let ng = a.nrows();
    let mut s = a.clone();
    for i in 0..ng {
        s[(i, i)] += lambda * a[(i, i)].max(1e-12);
    }
    let mut rhs = -g_g.clone();
    let mut d_inv = Vec::with_capacity(blocks.len());
    for blk in blocks {
        let mut d = blk.d;
        for i in 0..6 {
            d[(i, i)] += lambda * blk.d[(i, i)].max(1e-12);
        }
        let di = d.cholesky()?.inverse();
        // S -= B D^-1 B',  rhs += B D^-1 g_l
        let bdi = &blk.b * DMatrix::from_fn(6, 6, |i, j| di[(i, j)]);
        s -= &bdi * blk.b.transpose();
        rhs += &bdi * DVector::from_fn(6, |i, _| blk.g[i]);
        d_inv.push(di);
    }
    let dg = if ng == 0 {
        DVector::zeros(0)
    } else {
        solve_scaled(&s, &rhs)?
    };
    let dl = blocks
        .iter()
        .zip(&d_inv)
        .map(|(blk, di)| {
            let bt_dg = blk.b.tr_mul(&dg);
            let v = Vector6::from_fn(|i, _| blk.g[i] + bt_dg[i]);
            -(di * v)
        })
        .collect();
    Some((dg, dl))
}

/// Solves the symmetric positive (semi-)definite `s x = rhs` after scaling `s` to a unit
/// diagonal (Jacobi): a focal length of 500 px and a rational term of 1e-3 differ by ten orders
/// of magnitude in `s`, which Cholesky alone resolves poorly. LU where Cholesky fails.
fn solve_scaled(s: &DMatrix<f64>, rhs: &DVector<f64>) -> Option<DVector<f64>> {
    let (d, scaled) = jacobi_scaled(s);
    let b = rhs.component_mul(&d);
    let x = match scaled.clone().cholesky() {
        Some(c) => c.solve(&b),
        None => scaled.lu().solve(&b)?,
    };
    let out = x.component_mul(&d);
    out.iter().all(|v| v.is_finite()).then_some(out)
}

/// `D` with `D_ii = 1 / sqrt(S_ii)` (1 where that is not positive) and `D S D`, the matrix
/// scaled to a unit diagonal.
fn jacobi_scaled(s: &DMatrix<f64>) -> (DVector<f64>, DMatrix<f64>) {
    let d: DVector<f64> = s
        .diagonal()
        .map(|v| if v > 0.0 { 1.0 / v.sqrt() } else { 1.0 });
    let scaled = DMatrix::from_fn(s.nrows(), s.ncols(), |i, j| s[(i, j)] * d[i] * d[j]);
    (d, scaled)
}

/// Covariance (over the residual variance) of the globals and each pose, undamped.
/// `S^-1`, each pose's covariance and each view's `(E_i, D_i^-1)` (over the residual variance).
struct Covariances {
    global: DMatrix<f64>,
    local: Vec<Matrix6<f64>>,
    view_blocks: Vec<(DMatrix<f64>, Matrix6<f64>)>,
}

fn covariances(a: &DMatrix<f64>, blocks: &[ViewBlocks]) -> Result<Covariances, CalibError> {
    let singular = CalibError::Solver {
        why: "singular information matrix at the solution (a parameter the views do not fix)",
    };
    let mut s = a.clone();
    let mut d_inv = Vec::with_capacity(blocks.len());
    for blk in blocks {
        let di = blk.d.cholesky().ok_or(singular.clone())?.inverse();
        let bdi = &blk.b * DMatrix::from_fn(6, 6, |i, j| di[(i, j)]);
        s -= &bdi * blk.b.transpose();
        d_inv.push(di);
    }
    let s_inv = if s.nrows() == 0 {
        s.clone()
    } else {
        // Inverted with the Jacobi scaling of `solve_scaled`: S^-1 = D (D S D)^-1 D.
        let (d, scaled) = jacobi_scaled(&s);
        let inv = scaled.cholesky().ok_or(singular)?.inverse();
        DMatrix::from_fn(s.nrows(), s.ncols(), |i, j| inv[(i, j)] * d[i] * d[j])
    };
    let mut local = Vec::with_capacity(blocks.len());
    let mut view_blocks = Vec::with_capacity(blocks.len());
    for (blk, di) in blocks.iter().zip(&d_inv) {
        // D^-1 + D^-1 B' S^-1 B D^-1
        let e = &blk.b * DMatrix::from_fn(6, 6, |i, j| di[(i, j)]);
        let extra = e.transpose() * &s_inv * &e;
        local.push(di + Matrix6::from_fn(|i, j| extra[(i, j)]));
        view_blocks.push((e, *di));
    }
    Ok(Covariances {
        global: s_inv,
        local,
        view_blocks,
    })
}

/// Minimises the problem's squared residuals from `global` and `local`.
pub(crate) fn solve<P: BlockProblem>(
    problem: &P,
    mut global: Vec<f64>,
    mut local: Vec<Vector6<f64>>,
    settings: &SolverSettings,
) -> Result<Solution, CalibError> {
    let ng = problem.global_len();
    if global.len() != ng || local.len() != problem.view_count() {
        return Err(CalibError::Solver {
            why: "parameter vector sizes do not match the problem",
        });
    }
    // Marquardt's schedule: lambda / 10 after an accepted step, x 10 after a rejected one
    // (Nielsen's smoother update was tried and took about twice the iterations here).
    let mut lambda = 1e-3;
    let mut iterations = 0;
    let mut small_gains = 0;
    let mut at = assemble(problem, &global, &local)?;
    while iterations < settings.max_iterations {
        iterations += 1;
        let Some((dg, dl)) = schur_step(&at.a, &at.g_g, &at.blocks, lambda) else {
            lambda *= 10.0;
            if lambda > 1e16 {
                break;
            }
            continue;
        };
        let trial_g: Vec<f64> = global.iter().zip(dg.iter()).map(|(x, d)| x + d).collect();
        let trial_l: Vec<Vector6<f64>> = local.iter().zip(&dl).map(|(x, d)| x + d).collect();
        let trial_cost = cost_of(problem, &trial_g, &trial_l).unwrap_or(f64::INFINITY);
        if trial_cost < at.cost {
            let small_step = global
                .iter()
                .zip(dg.iter())
                .all(|(x, d)| d.abs() <= settings.relative_step_tolerance * (x.abs() + 1e-12))
                && local.iter().zip(&dl).all(|(x, d)| {
                    x.iter().zip(d.iter()).all(|(x, d)| {
                        d.abs() <= settings.relative_step_tolerance * (x.abs() + 1e-12)
                    })
                });
            let small_gain = at.cost - trial_cost <= settings.relative_cost_tolerance * at.cost;
            global = trial_g;
            local = trial_l;
            at = assemble(problem, &global, &local)?;
            lambda = (lambda / 10.0).max(1e-12);
            small_gains = if small_gain { small_gains + 1 } else { 0 };
            // Two tiny gains in a row, or no parameter moving: converged.
            if small_gains >= 2 || small_step {
                break;
            }
        } else {
            lambda *= 10.0;
            if lambda > 1e16 {
                break;
            }
        }
    }
    let cov = covariances(&at.a, &at.blocks)?;
    Ok(Solution {
        global,
        local,
        cost: at.cost,
        residual_count: at.count,
        iterations,
        global_information_inverse: cov.global,
        local_information_inverse: cov.local,
        view_blocks: cov.view_blocks,
    })
}

/// For each view, the information it adds about the global parameters given all the others,
/// in nats: `0.5 (ln det S - ln det (S - M_i))`, with `M_i = A_i - B_i D_i^-1 B_i'` the view's
/// share of the reduced information matrix `S` (its poses eliminated). Infinite for a view
/// without which the globals are not determined.
pub(crate) fn view_information_gains<P: BlockProblem>(
    problem: &P,
    solution: &Solution,
) -> Result<Vec<f64>, CalibError> {
    let ng = problem.global_len();
    let mut shares = Vec::with_capacity(solution.local.len());
    let mut s = DMatrix::zeros(ng, ng);
    for (v, pose) in solution.local.iter().enumerate() {
        let lin = problem.linearize(v, &solution.global, pose)?;
        let a = lin.d_global.tr_mul(&lin.d_global);
        let b = lin.d_global.tr_mul(&lin.d_local);
        let d = lin.d_local.tr_mul(&lin.d_local);
        let m = match d.cholesky() {
            Some(c) => &a - &b * c.solve(&b.transpose()),
            None => a,
        };
        s += &m;
        shares.push(m);
    }
    let log_det = |m: &DMatrix<f64>| -> Option<f64> {
        let c = m.clone().cholesky()?;
        Some(2.0 * c.l().diagonal().iter().map(|x| x.ln()).sum::<f64>())
    };
    let full = log_det(&s).ok_or(CalibError::Solver {
        why: "the views together do not determine the camera",
    })?;
    Ok(shares
        .iter()
        .map(|m| match log_det(&(&s - m)) {
            Some(without) => 0.5 * (full - without),
            None => f64::INFINITY,
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fits `y = a * exp(b * x) + c_v` per "view": a, b global, c_v (first of six locals,
    /// the other five pinned by unit residuals) local. Checks the Schur solution against
    /// the known generator and the covariance against a dense inverse.
    struct Curves {
        xs: Vec<f64>,
        ys: Vec<Vec<f64>>,
    }

    impl Curves {
        fn eval(
            &self,
            view: usize,
            g: &[f64],
            l: &Vector6<f64>,
        ) -> (DVector<f64>, DMatrix<f64>, DMatrix<f64>) {
            let n = self.xs.len();
            let mut r = DVector::zeros(n + 5);
            let mut jg = DMatrix::zeros(n + 5, 2);
            let mut jl = DMatrix::zeros(n + 5, 6);
            for (i, &x) in self.xs.iter().enumerate() {
                let e = (g[1] * x).exp();
                r[i] = g[0] * e + l[0] - self.ys[view][i];
                jg[(i, 0)] = e;
                jg[(i, 1)] = g[0] * x * e;
                jl[(i, 0)] = 1.0;
            }
            for k in 1..6 {
                r[n + k - 1] = l[k];
                jl[(n + k - 1, k)] = 1.0;
            }
            (r, jg, jl)
        }
    }

    impl BlockProblem for Curves {
        fn global_len(&self) -> usize {
            2
        }
        fn view_count(&self) -> usize {
            self.ys.len()
        }
        fn linearize(
            &self,
            v: usize,
            g: &[f64],
            l: &Vector6<f64>,
        ) -> Result<ViewLinearization, CalibError> {
            let (residuals, d_global, d_local) = self.eval(v, g, l);
            Ok(ViewLinearization {
                residuals,
                d_global,
                d_local,
            })
        }
        fn residuals(
            &self,
            v: usize,
            g: &[f64],
            l: &Vector6<f64>,
        ) -> Result<DVector<f64>, CalibError> {
            Ok(self.eval(v, g, l).0)
        }
    }

    #[test]
    fn schur_lm_recovers_the_generator_and_the_dense_covariance() {
        let xs: Vec<f64> = (0..20).map(|i| i as f64 * 0.1).collect();
        let offsets = [0.5, -1.0, 2.0];
        // A deterministic wiggle as "noise" so the covariance is not degenerate.
        let ys: Vec<Vec<f64>> = offsets
            .iter()
            .enumerate()
            .map(|(v, c)| {
                xs.iter()
                    .enumerate()
                    .map(|(i, x)| 1.5 * (0.7 * x).exp() + c + 1e-3 * ((i * 7 + v * 3) as f64).sin())
                    .collect()
            })
            .collect();
        let p = Curves { xs, ys };
        let sol = solve(
            &p,
            vec![1.0, 0.1],
            vec![Vector6::zeros(); 3],
            &SolverSettings::default(),
        )
        .unwrap();
        assert!((sol.global[0] - 1.5).abs() < 2e-3, "{:?}", sol.global);
        assert!((sol.global[1] - 0.7).abs() < 2e-3, "{:?}", sol.global);
        for (l, c) in sol.local.iter().zip(offsets) {
            assert!((l[0] - c).abs() < 3e-3);
        }
        // Dense information matrix at the solution.
        let nv = 3;
        let n = 2 + 6 * nv;
        let mut h = DMatrix::zeros(n, n);
        for v in 0..nv {
            let lin = p.linearize(v, &sol.global, &sol.local[v]).unwrap();
            let rows = lin.residuals.len();
            let mut j = DMatrix::zeros(rows, n);
            j.view_mut((0, 0), (rows, 2)).copy_from(&lin.d_global);
            j.view_mut((0, 2 + 6 * v), (rows, 6))
                .copy_from(&lin.d_local);
            h += j.tr_mul(&j);
        }
        let cov = h.try_inverse().unwrap();
        for i in 0..2 {
            for k in 0..2 {
                let rel = (cov[(i, k)] - sol.global_information_inverse[(i, k)]).abs()
                    / cov[(i, i)].abs().max(1e-30);
                assert!(rel < 1e-8, "global covariance ({i},{k})");
            }
        }
        for v in 0..nv {
            for i in 0..6 {
                let dense = cov[(2 + 6 * v + i, 2 + 6 * v + i)];
                let schur = sol.local_information_inverse[v][(i, i)];
                assert!(
                    (dense - schur).abs() < 1e-8 * dense.abs().max(1e-12),
                    "pose {v} {i}"
                );
            }
        }
    }
}
