//! Thruster mapping: the levels of a set of on/off jets that give a desired wrench.
//!
//! The AUDASS paper's mapping (the dock mission), for any jet geometry:
//! 1. bound the desired wrench (for the chaser `[Fx, Fz, Ty]`) to what the jets can give on
//!    each axis ([`MappingConfig::max_wrench`]);
//! 2. normalise it to numbers of thrusters, `eta_i = w_i / s_i`, with `s_i` the largest
//!    wrench one thruster gives on axis `i`; the columns of the wrench matrix are normalised
//!    alike, `G = diag(1/s) W`;
//! 3. the minimum-norm solution `j = G^+ eta` (the pseudo-inverse, `G^T (G G^T)^-1`);
//! 4. weight it so that at most [`MappingConfig::max_active`] thrusters' worth fire at once:
//!    if `sum |j_k|` exceeds it, `eta` is scaled down by the ratio (the wrench keeps its
//!    direction);
//! 5. when `j` leaves its box (pair levels in `[-1, 1]`, single jets in `[0, 1]`), the
//!    box-constrained solution `min |G j - eta|^2 + eps |j|^2` over the box, by the primal
//!    active-set method of [`bounded_least_squares`] (Lawson and Hanson, "Solving Least
//!    Squares Problems", 1974, ch. 23; Stark and Parker, "Bounded-variable least-squares",
//!    Computational Statistics 10, 1995). The small `eps` makes it the minimum-norm solution
//!    among those that reach the same wrench error, as the pseudo-inverse is without bounds.
//!
//! A column is anything with a wrench and a level box: a jet (level in `[0, 1]`, see
//! [`Jet::wrench`] for the general 3-D case) or an opposed pair of jets commanded by a signed
//! level in `[-1, 1]` ([`Column::pair`]). The rows are the axes to command: three for the
//! planar chaser, six for a free-flyer in 3-D.
//!
//! A wrench matrix whose rank is below its number of axes cannot command them independently;
//! [`ThrusterMapping::new`] refuses it with [`ControlError::RankDeficient`] instead of
//! silently mis-commanding. The paper's printed
//! `G = [[0,1,0,1],[1,0,1,0],[-1,1,-1,1]]` is such a matrix (rank 2: its third row is the
//! second minus the first), and is kept as a test case below.

use crate::ControlError;
use nalgebra::{DMatrix, DVector, Vector3};

/// One jet in 3-D: where it sits and the force it puts on the body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jet {
    /// Position in the body frame, metres.
    pub position_m: Vector3<f64>,
    /// Unit direction of the force on the body (opposite to the exhaust), body frame.
    pub force_direction: Vector3<f64>,
    /// Thrust, newtons.
    pub thrust_n: f64,
}

impl Jet {
    /// The body wrench `[F; r x F]` of the jet at full thrust (newtons, newton-metres).
    pub fn wrench(&self) -> [f64; 6] {
        let f = self.force_direction * self.thrust_n;
        let t = self.position_m.cross(&f);
        [f.x, f.y, f.z, t.x, t.y, t.z]
    }
}

/// One column of the mapping: the wrench at level 1 and the level's box.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// The wrench on the mapped axes at level 1.
    pub wrench: Vec<f64>,
    /// Lowest level (0 for a jet, -1 for an opposed pair).
    pub lower: f64,
    /// Highest level (1).
    pub upper: f64,
}

impl Column {
    /// A single jet, level in `[0, 1]`: its wrench on the axes `axes` (indices into
    /// [`Jet::wrench`]: 0..3 force, 3..6 torque).
    pub fn jet(jet: &Jet, axes: &[usize]) -> Result<Self, ControlError> {
        let w = jet.wrench();
        let wrench = axes
            .iter()
            .map(|&a| {
                w.get(a).copied().ok_or(ControlError::InvalidConfig {
                    field: "axes",
                    value: a as f64,
                    why: "an axis index is 0..6 (Fx Fy Fz Tx Ty Tz)",
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            wrench,
            lower: 0.0,
            upper: 1.0,
        })
    }

    /// An opposed pair commanded by one signed level in `[-1, 1]`: `wrench` is the wrench of
    /// its positive jet (the negative one gives its opposite).
    pub fn pair(wrench: Vec<f64>) -> Self {
        Self {
            wrench,
            lower: -1.0,
            upper: 1.0,
        }
    }
}

/// Settings of the mapping.
#[derive(Debug, Clone, PartialEq)]
pub struct MappingConfig {
    /// Largest magnitude of the desired wrench per axis (same units as the columns); the
    /// desired wrench is clamped to it first.
    pub max_wrench: Vec<f64>,
    /// At most this many thrusters' worth of levels at once (`sum |j|`). The paper: 4.
    pub max_active: f64,
    /// Weight of `|j|^2` in the box-constrained problem, relative to the normalised wrench
    /// error. Default `1e-9`: the solution's wrench error grows by at most about that.
    pub regularisation: f64,
}

/// Which solution the mapping returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AllocationMethod {
    /// The minimum-norm (pseudo-inverse) solution was inside the box.
    Unconstrained,
    /// The box-constrained minimum-norm solution of the bounded least squares.
    BoxConstrained,
}

/// The mapping's answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Allocation {
    /// Each column's level, inside its box.
    pub levels: Vec<f64>,
    /// The wrench the levels give (physical units).
    pub achieved: Vec<f64>,
    /// The factor `eta` was scaled by to respect [`MappingConfig::max_active`] (1 when not).
    pub weight: f64,
    /// Which solution.
    pub method: AllocationMethod,
}

/// The thruster mapping of a fixed geometry (pseudo-inverse formed once).
#[derive(Debug, Clone)]
pub struct ThrusterMapping {
    /// Normalised wrench matrix `G = diag(1/s) W`.
    g: DMatrix<f64>,
    pinv: DMatrix<f64>,
    /// Per-axis normalisation `s_i`.
    scale: DVector<f64>,
    lower: DVector<f64>,
    upper: DVector<f64>,
    config: MappingConfig,
}

impl ThrusterMapping {
    /// The mapping of `columns` (at least one; all with the same number of axes).
    ///
    /// Errors: mismatched sizes, non-finite entries, an empty box, an axis no column acts on,
    /// and [`ControlError::RankDeficient`] when the normalised matrix has rank below its
    /// number of axes (relative singular value tolerance `1e-9`).
    pub fn new(columns: &[Column], config: MappingConfig) -> Result<Self, ControlError> {
        let axes = config.max_wrench.len();
        let n = columns.len();
        if axes == 0 || n == 0 {
            return Err(ControlError::InvalidConfig {
                field: "columns",
                value: n as f64,
                why: "a mapping needs at least one axis and one column",
            });
        }
        let mut w = DMatrix::zeros(axes, n);
        let mut lower = DVector::zeros(n);
        let mut upper = DVector::zeros(n);
        for (k, c) in columns.iter().enumerate() {
            if c.wrench.len() != axes {
                return Err(ControlError::SizeMismatch {
                    what: "column wrench",
                    expected: axes,
                    got: c.wrench.len(),
                });
            }
            if !(c.lower.is_finite() && c.upper.is_finite() && c.lower <= 0.0 && c.upper >= 0.0)
                || c.lower == c.upper
            {
                return Err(ControlError::InvalidConfig {
                    field: "column bounds",
                    value: c.lower,
                    why: "a column's box must be finite, non-empty and contain 0",
                });
            }
            for (i, &v) in c.wrench.iter().enumerate() {
                if !v.is_finite() {
                    return Err(ControlError::Invalid {
                        what: "column wrench",
                        why: "not finite",
                    });
                }
                w[(i, k)] = v;
            }
            lower[k] = c.lower;
            upper[k] = c.upper;
        }
        validate_config(&config)?;
        let mut scale = DVector::zeros(axes);
        for i in 0..axes {
            let s = w.row(i).amax();
            if s <= 0.0 {
                // An axis no column acts on.
                let rank = numerical_rank(&w);
                return Err(ControlError::RankDeficient { rank, axes });
            }
            scale[i] = s;
        }
        let mut g = w;
        for i in 0..axes {
            let s = scale[i];
            g.row_mut(i).iter_mut().for_each(|v| *v /= s);
        }
        let rank = numerical_rank(&g);
        if rank < axes {
            return Err(ControlError::RankDeficient { rank, axes });
        }
        let ggt = &g * g.transpose();
        let inv = ggt
            .try_inverse()
            .ok_or(ControlError::RankDeficient { rank, axes })?;
        let pinv = g.transpose() * inv;
        Ok(Self {
            g,
            pinv,
            scale,
            lower,
            upper,
            config,
        })
    }

    /// The normalised wrench matrix `G` (rows: axes in numbers of thrusters; columns).
    pub fn normalised_matrix(&self) -> &DMatrix<f64> {
        &self.g
    }

    /// Number of columns.
    pub fn columns(&self) -> usize {
        self.g.ncols()
    }

    /// The levels for the desired wrench `desired` (physical units, one value per axis).
    pub fn allocate(&self, desired: &[f64]) -> Result<Allocation, ControlError> {
        let axes = self.g.nrows();
        if desired.len() != axes {
            return Err(ControlError::SizeMismatch {
                what: "desired wrench",
                expected: axes,
                got: desired.len(),
            });
        }
        if desired.iter().any(|v| !v.is_finite()) {
            return Err(ControlError::Invalid {
                what: "desired wrench",
                why: "not finite",
            });
        }
        // 1-2: bound, then normalise to numbers of thrusters.
        let mut eta = DVector::from_fn(axes, |i, _| {
            let m = self.config.max_wrench[i];
            desired[i].clamp(-m, m) / self.scale[i]
        });
        // 3: minimum norm.
        let mut j = &self.pinv * &eta;
        // 4: at most `max_active` thrusters' worth.
        let total: f64 = j.iter().map(|v| v.abs()).sum();
        let mut weight = 1.0;
        if total > self.config.max_active {
            weight = self.config.max_active / total;
            eta *= weight;
            j *= weight;
        }
        // 5: the box.
        let inside = j
            .iter()
            .zip(self.lower.iter().zip(self.upper.iter()))
            .all(|(v, (lo, hi))| *v >= *lo && *v <= *hi);
        let method = if inside {
            AllocationMethod::Unconstrained
        } else {
            j = bounded_least_squares(
                &self.g,
                &eta,
                &self.lower,
                &self.upper,
                self.config.regularisation,
            )?;
            AllocationMethod::BoxConstrained
        };
        let achieved = (&self.g * &j).component_mul(&self.scale);
        Ok(Allocation {
            levels: j.iter().copied().collect(),
            achieved: achieved.iter().copied().collect(),
            weight,
            method,
        })
    }
}

fn validate_config(config: &MappingConfig) -> Result<(), ControlError> {
    if let Some(&m) = config
        .max_wrench
        .iter()
        .find(|m| !(m.is_finite() && **m > 0.0))
    {
        return Err(ControlError::InvalidConfig {
            field: "max_wrench",
            value: m,
            why: "every axis' bound must be finite and > 0",
        });
    }
    if !(config.max_active.is_finite() && config.max_active > 0.0) {
        return Err(ControlError::InvalidConfig {
            field: "max_active",
            value: config.max_active,
            why: "must be finite and > 0",
        });
    }
    if !(config.regularisation.is_finite() && config.regularisation > 0.0) {
        return Err(ControlError::InvalidConfig {
            field: "regularisation",
            value: config.regularisation,
            why: "must be finite and > 0 (it makes the bounded problem strictly convex)",
        });
    }
    Ok(())
}

/// Numerical rank: singular values above `1e-9` of the largest.
pub fn numerical_rank(g: &DMatrix<f64>) -> usize {
    let sv = g.clone().svd(false, false).singular_values;
    let max = sv.amax();
    if max <= 0.0 {
        return 0;
    }
    sv.iter().filter(|s| **s > 1e-9 * max).count()
}

/// `min |A x - b|^2 + eps |x|^2` subject to `lower <= x <= upper`, by the primal active-set
/// method (see the module docs). The problem is strictly convex for `eps > 0`, so the
/// minimiser is unique and found in finitely many steps; the iteration count is bounded by
/// `10 (n + 1)^2` all the same.
///
/// Each step solves the free variables' normal equations with the bound ones fixed; if that
/// point leaves the box, it moves toward it as far as the box allows and fixes the blocking
/// variable at its bound; otherwise it frees the bound variable whose multiplier has the
/// wrong sign (the gradient pointing into the box), or stops when none has.
pub fn bounded_least_squares(
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    lower: &DVector<f64>,
    upper: &DVector<f64>,
    eps: f64,
) -> Result<DVector<f64>, ControlError> {
    let n = a.ncols();
    if b.len() != a.nrows() || lower.len() != n || upper.len() != n {
        return Err(ControlError::SizeMismatch {
            what: "bounded least squares",
            expected: n,
            got: lower.len().min(upper.len()),
        });
    }
    let h = a.transpose() * a + DMatrix::identity(n, n) * eps;
    let c = a.transpose() * b;
    // Start at the box's point nearest 0, every variable free.
    let mut x = DVector::from_fn(n, |k, _| 0.0_f64.clamp(lower[k], upper[k]));
    let mut free = vec![true; n];
    let tol = 1e-12 * (1.0 + h.amax());
    for _ in 0..10 * (n + 1) * (n + 1) {
        let target = solve_free(&h, &c, &x, &free)?;
        let mut alpha = 1.0;
        let mut blocking = None;
        for k in (0..n).filter(|&k| free[k]) {
            let d = target[k] - x[k];
            let room = if d > 0.0 {
                upper[k] - x[k]
            } else {
                lower[k] - x[k]
            };
            if d != 0.0 && (target[k] > upper[k] || target[k] < lower[k]) {
                let a_k = (room / d).clamp(0.0, 1.0);
                if a_k < alpha {
                    alpha = a_k;
                    blocking = Some(k);
                }
            }
        }
        x += (target - &x) * alpha;
        if let Some(k) = blocking {
            x[k] = if x[k] - lower[k] < upper[k] - x[k] {
                lower[k]
            } else {
                upper[k]
            };
            free[k] = false;
            continue;
        }
        // Multipliers of the bound variables: the gradient must point out of the box.
        let grad = &h * &x - &c;
        let mut worst = None;
        let mut worst_value = tol;
        for k in (0..n).filter(|&k| !free[k]) {
            let wrong = if x[k] <= lower[k] { -grad[k] } else { grad[k] };
            if wrong > worst_value {
                worst_value = wrong;
                worst = Some(k);
            }
        }
        match worst {
            Some(k) => free[k] = true,
            None => return Ok(x),
        }
    }
    Err(ControlError::Invalid {
        what: "bounded least squares",
        why: "did not converge",
    })
}

/// The minimiser over the free variables with the others held at `x`.
fn solve_free(
    h: &DMatrix<f64>,
    c: &DVector<f64>,
    x: &DVector<f64>,
    free: &[bool],
) -> Result<DVector<f64>, ControlError> {
    let idx: Vec<usize> = (0..free.len()).filter(|&k| free[k]).collect();
    let mut out = x.clone();
    if idx.is_empty() {
        return Ok(out);
    }
    let m = idx.len();
    let hff = DMatrix::from_fn(m, m, |i, j| h[(idx[i], idx[j])]);
    let rhs = DVector::from_fn(m, |i, _| {
        let k = idx[i];
        c[k] - (0..free.len())
            .filter(|&j| !free[j])
            .map(|j| h[(k, j)] * x[j])
            .sum::<f64>()
    });
    let sol = hff
        .cholesky()
        .ok_or(ControlError::Invalid {
            what: "bounded least squares",
            why: "normal equations not positive definite",
        })?
        .solve(&rhs);
    for (i, &k) in idx.iter().enumerate() {
        out[k] = sol[i];
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The chaser's pairs (visnav-sim's jet table): wrench of each pair's positive jet.
    fn chaser_columns() -> Vec<Column> {
        let (f, h) = (0.45, 0.2);
        [[1.0, 0.0, h], [1.0, 0.0, -h], [0.0, 1.0, -h], [0.0, 1.0, h]]
            .iter()
            .map(|w| Column::pair(w.iter().map(|v| v * f).collect()))
            .collect()
    }

    fn config(max: [f64; 3]) -> MappingConfig {
        MappingConfig {
            max_wrench: max.to_vec(),
            max_active: 4.0,
            regularisation: 1e-9,
        }
    }

    fn objective(a: &DMatrix<f64>, b: &DVector<f64>, x: &DVector<f64>, eps: f64) -> f64 {
        (a * x - b).norm_squared() + eps * x.norm_squared()
    }

    /// Every assignment of each variable to free / lower / upper, the free ones solved
    /// exactly: the strictly convex problem's minimiser is among the feasible ones.
    fn brute_force(
        a: &DMatrix<f64>,
        b: &DVector<f64>,
        lo: &DVector<f64>,
        hi: &DVector<f64>,
        eps: f64,
    ) -> DVector<f64> {
        let n = a.ncols();
        let h = a.transpose() * a + DMatrix::identity(n, n) * eps;
        let c = a.transpose() * b;
        let mut best: Option<(f64, DVector<f64>)> = None;
        for code in 0..3usize.pow(n as u32) {
            let mut x = DVector::zeros(n);
            let mut free = vec![false; n];
            let mut rest = code;
            for k in 0..n {
                match rest % 3 {
                    0 => free[k] = true,
                    1 => x[k] = lo[k],
                    _ => x[k] = hi[k],
                }
                rest /= 3;
            }
            let x = solve_free(&h, &c, &x, &free).unwrap();
            if (0..n).all(|k| x[k] >= lo[k] - 1e-12 && x[k] <= hi[k] + 1e-12) {
                let o = objective(a, b, &x, eps);
                if best.as_ref().is_none_or(|(bo, _)| o < *bo) {
                    best = Some((o, x));
                }
            }
        }
        best.unwrap().1
    }

    #[test]
    fn unconstrained_case_is_the_minimum_norm_solution() {
        let m = ThrusterMapping::new(&chaser_columns(), config([0.9, 0.9, 0.18])).unwrap();
        let a = m.allocate(&[0.3, -0.2, 0.02]).unwrap();
        assert_eq!(a.method, AllocationMethod::Unconstrained);
        assert_eq!(a.weight, 1.0);
        for (got, want) in a.achieved.iter().zip([0.3, -0.2, 0.02]) {
            assert!((got - want).abs() < 1e-12, "{got} vs {want}");
        }
        // Pure Fx: pairs 0 and 1 share it equally (the minimum norm), pairs 2, 3 idle.
        let a = m.allocate(&[0.45, 0.0, 0.0]).unwrap();
        assert!((a.levels[0] - 0.5).abs() < 1e-12 && (a.levels[1] - 0.5).abs() < 1e-12);
        assert!(a.levels[2].abs() < 1e-12 && a.levels[3].abs() < 1e-12);
    }

    #[test]
    fn constrained_case_stays_in_the_box_and_matches_brute_force() {
        let cols = chaser_columns();
        let m = ThrusterMapping::new(&cols, config([0.9, 0.9, 0.18])).unwrap();
        // Full Fx and some torque: pair 0 would need more than 1.
        let a = m.allocate(&[0.9, 0.0, 0.09]).unwrap();
        assert_eq!(a.method, AllocationMethod::BoxConstrained);
        assert!(a.levels.iter().all(|l| l.abs() <= 1.0 + 1e-12));
        let g = m.normalised_matrix().clone();
        let eta = DVector::from_vec(vec![2.0, 0.0, 1.0]);
        let ones = DVector::from_element(4, 1.0);
        let bf = brute_force(&g, &eta, &(-&ones), &ones, 1e-9);
        for (l, b) in a.levels.iter().zip(bf.iter()) {
            assert!((l - b).abs() < 1e-9, "{l} vs {b}");
        }
        // Pairs 0 and 1 saturate at 1 for Fx; pairs 2 and 3 make the torque against each
        // other: the wrench is still reached exactly.
        assert!(
            (a.levels[0] - 1.0).abs() < 1e-6 && (a.levels[1] - 1.0).abs() < 1e-6,
            "{a:?}"
        );
        for (got, want) in a.achieved.iter().zip([0.9, 0.0, 0.09]) {
            assert!((got - want).abs() < 1e-8, "{got} vs {want}");
        }
    }

    #[test]
    fn active_set_agrees_with_brute_force_on_random_small_problems() {
        // A small deterministic generator (no rand dependency): xorshift.
        let mut s = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for trial in 0..300 {
            let rows = 2 + trial % 3;
            let n = 2 + trial % 5;
            let a = DMatrix::from_fn(rows, n, |_, _| next());
            let b = DVector::from_fn(rows, |_, _| 3.0 * next());
            let lo = DVector::from_fn(n, |k, _| if k % 2 == 0 { -1.0 } else { 0.0 });
            let hi = DVector::from_element(n, 1.0);
            let eps = 1e-6;
            let x = bounded_least_squares(&a, &b, &lo, &hi, eps).unwrap();
            let bf = brute_force(&a, &b, &lo, &hi, eps);
            let (ox, ob) = (objective(&a, &b, &x, eps), objective(&a, &b, &bf, eps));
            assert!(ox <= ob + 1e-10 * (1.0 + ob), "trial {trial}: {ox} vs {ob}");
            assert!((&x - &bf).norm() < 1e-6, "trial {trial}: {x} vs {bf}");
        }
    }

    #[test]
    fn the_papers_printed_mapping_is_reported_rank_deficient() {
        let g = [
            [0.0, 1.0, 0.0, 1.0],
            [1.0, 0.0, 1.0, 0.0],
            [-1.0, 1.0, -1.0, 1.0],
        ];
        let cols: Vec<Column> = (0..4)
            .map(|k| Column::pair(g.iter().map(|row| row[k]).collect()))
            .collect();
        let err = ThrusterMapping::new(&cols, config([2.0, 2.0, 2.0])).unwrap_err();
        assert_eq!(err, ControlError::RankDeficient { rank: 2, axes: 3 });
    }

    #[test]
    fn at_most_four_thrusters_worth_fire() {
        let m = ThrusterMapping::new(&chaser_columns(), config([10.0, 10.0, 10.0])).unwrap();
        let a = m.allocate(&[0.9, 0.9, 0.0]).unwrap();
        let total: f64 = a.levels.iter().map(|l| l.abs()).sum();
        assert!((total - 4.0).abs() < 1e-12 && a.weight == 1.0);
        // Twice what the jets can give on every axis: eta = (4, 4, 8), the minimum-norm
        // levels (4, 0, 0, 4) sum to 8, so eta is weighted by 1/2.
        let a = m.allocate(&[1.8, 1.8, 0.72]).unwrap();
        assert!((a.weight - 0.5).abs() < 1e-12, "{}", a.weight);
        let total: f64 = a.levels.iter().map(|l| l.abs()).sum();
        assert!(total <= 4.0 + 1e-9, "{total}");
    }

    #[test]
    fn general_3d_jets_map_a_full_wrench() {
        // Twelve jets on a cube's faces, two per face, offset to give torques.
        let mut jets = Vec::new();
        for axis in 0..3 {
            for sign in [-1.0, 1.0] {
                for off in [-1.0, 1.0] {
                    let mut d = Vector3::zeros();
                    d[axis] = sign;
                    let mut r = Vector3::zeros();
                    r[axis] = -0.3 * sign;
                    r[(axis + 1) % 3] = 0.2 * off;
                    jets.push(Jet {
                        position_m: r,
                        force_direction: d,
                        thrust_n: 1.0,
                    });
                }
            }
        }
        let axes = [0, 1, 2, 3, 4, 5];
        let cols: Vec<Column> = jets
            .iter()
            .map(|j| Column::jet(j, &axes).unwrap())
            .collect();
        let cfg = MappingConfig {
            max_wrench: vec![2.0, 2.0, 2.0, 0.4, 0.4, 0.4],
            max_active: 6.0,
            regularisation: 1e-9,
        };
        let m = ThrusterMapping::new(&cols, cfg).unwrap();
        let want = [0.5, -0.3, 0.2, 0.05, -0.04, 0.03];
        let a = m.allocate(&want).unwrap();
        // Single jets cannot push backwards: the box [0, 1] is active.
        assert_eq!(a.method, AllocationMethod::BoxConstrained);
        assert!(a.levels.iter().all(|l| (-1e-12..=1.0 + 1e-12).contains(l)));
        for (got, w) in a.achieved.iter().zip(want) {
            assert!((got - w).abs() < 1e-6, "{got} vs {w}");
        }
        // Only three axes of a jet set that acts on one: rank deficient.
        let flat: Vec<Column> = jets
            .iter()
            .filter(|j| j.force_direction.x != 0.0)
            .map(|j| Column::jet(j, &[0, 1, 2]).unwrap())
            .collect();
        let cfg = MappingConfig {
            max_wrench: vec![1.0; 3],
            max_active: 4.0,
            regularisation: 1e-9,
        };
        assert!(matches!(
            ThrusterMapping::new(&flat, cfg),
            Err(ControlError::RankDeficient { .. })
        ));
    }

    #[test]
    fn bad_inputs_are_errors() {
        let m = ThrusterMapping::new(&chaser_columns(), config([0.9, 0.9, 0.18])).unwrap();
        assert!(m.allocate(&[0.1, 0.2]).is_err());
        assert!(m.allocate(&[f64::NAN, 0.0, 0.0]).is_err());
        assert!(ThrusterMapping::new(&chaser_columns(), config([0.9, -1.0, 0.1])).is_err());
        assert!(ThrusterMapping::new(&[], config([0.9, 0.9, 0.1])).is_err());
    }
}
