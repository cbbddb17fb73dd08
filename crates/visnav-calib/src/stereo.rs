//! Calibration of a stereo pair from simultaneous views of a board (`cv2.stereoCalibrate`).
//!
//! Each camera is first calibrated alone ([`calibrate_mono`], which also finds each view's
//! board pose and the outliers); the rig `right_from_left = (R, T)` starts from the
//! component-wise median over the views of `pose_right * pose_left^-1` (as OpenCV does). Then
//! one Levenberg-Marquardt solve refines the rig, every view's left pose and, unless they are
//! held fixed (`CALIB_FIX_INTRINSIC`), both cameras' free parameters, minimising the
//! reprojection error in both images. A corner rejected in either camera's mono solve is left
//! out of the joint one; a view rejected in either is left out whole.
//!
//! The right camera sees the board at `p_r = R (R_l X + t_l) + T`, so its residuals depend on
//! the rig (global) and the left pose (local): the same arrow structure as the mono problem,
//! solved with the same Schur complement ([`crate::solver`]).
//!
//! `E = [T]x R` and `F = K2^-T E K1^-1`, scaled to `F[2][2] = 1`, as OpenCV returns them.

use crate::CalibError;
use crate::model::NP;
use crate::model::{CameraOptions, DistortionModel, Layout, Lens};
use crate::mono::{
    MonoCalibration, MonoOptions, OutlierPolicy, calibrate_mono, join_pose, split_pose,
};
use crate::solver::{self, BlockProblem, SolverSettings, ViewLinearization};
use crate::views::{BoardView, MIN_POINTS_PER_VIEW};
use nalgebra::{DMatrix, DVector, Matrix3, Point2, Point3, Vector3, Vector6};
use visnav_geom::project::d_rotated_point_d_rvec;
use visnav_geom::so3::{matrix_from_rvec, rvec_from_matrix, skew};

/// Whether the cameras' parameters move in the joint solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StereoIntrinsics {
    /// `CALIB_FIX_INTRINSIC`: both cameras stay at their mono calibrations (or the guesses).
    Fixed,
    /// `CALIB_USE_INTRINSIC_GUESS`: the free parameters of both are refined with the rig.
    #[default]
    Refine,
}

/// Options of a stereo calibration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StereoOptions {
    /// Free parameters of the left camera (mono and joint solves).
    pub left: CameraOptions,
    /// Free parameters of the right camera.
    pub right: CameraOptions,
    /// Fixed or refined intrinsics in the joint solve.
    pub intrinsics: StereoIntrinsics,
    /// Known left camera: the guess of the left mono calibration, and with
    /// [`StereoIntrinsics::Fixed`] kept exactly.
    pub initial_left: Option<Lens>,
    /// Known right camera, as `initial_left`.
    pub initial_right: Option<Lens>,
    /// Outlier rejection, applied in the mono solves.
    pub outliers: OutlierPolicy,
    /// Most Levenberg-Marquardt iterations per solve.
    pub max_iterations: usize,
}

impl Default for StereoOptions {
    fn default() -> Self {
        Self {
            left: CameraOptions::default(),
            right: CameraOptions::default(),
            intrinsics: StereoIntrinsics::Refine,
            initial_left: None,
            initial_right: None,
            outliers: OutlierPolicy::default(),
            max_iterations: 100,
        }
    }
}

/// The result of [`calibrate_stereo`].
#[derive(Debug, Clone, PartialEq)]
pub struct StereoCalibration {
    /// The left camera.
    pub left: Lens,
    /// The right camera.
    pub right: Lens,
    /// Rotation `right_from_left` (OpenCV's `R`).
    pub r: Matrix3<f64>,
    /// Translation `right_from_left` (OpenCV's `T`), in the board's unit (metres).
    pub t: Vector3<f64>,
    /// Essential matrix `[T]x R`.
    pub e: Matrix3<f64>,
    /// Fundamental matrix, `F[2][2] = 1`.
    pub f: Matrix3<f64>,
    /// RMS reprojection error over the corners of both images (`stereoCalibrate`'s return).
    pub rms_px: f64,
    /// Per pair as given: `[left, right]` RMS error, `None` for a pair left out.
    pub per_view_rms_px: Vec<Option<[f64; 2]>>,
    /// Standard deviations of the rig: `rvec` of `R`, then `T` (metres).
    pub rig_std_dev: [f64; 6],
    /// Standard deviations of the left camera's 17 parameters (0 for fixed ones).
    pub left_std_dev: [f64; NP],
    /// Standard deviations of the right camera's 17 parameters.
    pub right_std_dev: [f64; NP],
    /// The left camera's mono calibration that started it (its outliers are the stereo's).
    pub left_mono: MonoCalibration,
    /// The right camera's mono calibration.
    pub right_mono: MonoCalibration,
    /// Indices of the pairs used.
    pub views_used: Vec<usize>,
    /// Levenberg-Marquardt iterations of the joint solve.
    pub iterations: usize,
}

struct StereoProblem<'a> {
    size: (u32, u32),
    /// Each camera's lens model.
    models: [DistortionModel; 2],
    base_left: [f64; NP],
    base_right: [f64; NP],
    /// Free parameters of each camera; `None` when held fixed.
    layouts: [Option<&'a Layout>; 2],
    left: Vec<Vec<(Point3<f64>, Point2<f64>)>>,
    right: Vec<Vec<(Point3<f64>, Point2<f64>)>>,
}

impl StereoProblem<'_> {
    fn sizes(&self) -> [usize; 2] {
        [
            self.layouts[0].map_or(0, Layout::len),
            self.layouts[1].map_or(0, Layout::len),
        ]
    }

    fn cameras(&self, global: &[f64]) -> [Lens; 2] {
        let [nl, nr] = self.sizes();
        let left = match self.layouts[0] {
            Some(l) => l.unpack(&self.base_left, &global[..nl]),
            None => self.base_left,
        };
        let right = match self.layouts[1] {
            Some(l) => l.unpack(&self.base_right, &global[nl..nl + nr]),
            None => self.base_right,
        };
        [
            Lens::from_array(self.models[0], self.size.0, self.size.1, &left),
            Lens::from_array(self.models[1], self.size.0, self.size.1, &right),
        ]
    }

    fn rig(&self, global: &[f64]) -> (Vector3<f64>, Vector3<f64>) {
        let [nl, nr] = self.sizes();
        let g = &global[nl + nr..];
        (
            Vector3::new(g[0], g[1], g[2]),
            Vector3::new(g[3], g[4], g[5]),
        )
    }

    fn eval(
        &self,
        view: usize,
        global: &[f64],
        local: &Vector6<f64>,
        jacobians: bool,
    ) -> Result<ViewLinearization, CalibError> {
        let [cl, cr] = self.cameras(global);
        let [nl, nr] = self.sizes();
        let ng = nl + nr + 6;
        let (rv_l, t_l) = split_pose(local);
        let (rv_rig, t_rig) = self.rig(global);
        let r_l = matrix_from_rvec(&rv_l);
        let r_rig = matrix_from_rvec(&rv_rig);
        let (lp, rp) = (&self.left[view], &self.right[view]);
        let rows = 2 * (lp.len() + rp.len());
        let mut residuals = DVector::zeros(rows);
        let (mut d_global, mut d_local) = if jacobians {
            (DMatrix::zeros(rows, ng), DMatrix::zeros(rows, 6))
        } else {
            (DMatrix::zeros(0, 0), DMatrix::zeros(0, 0))
        };
        for (k, (board, pixel)) in lp.iter().enumerate() {
            let p_l = Point3::from(r_l * board.coords + t_l);
            let row = 2 * k;
            if !jacobians {
                let q = cl.project(&p_l)?;
                residuals[row] = q.x - pixel.x;
                residuals[row + 1] = q.y - pixel.y;
                continue;
            }
            let pj = cl.project_with_jacobians(&p_l)?;
            residuals[row] = pj.pixel.x - pixel.x;
            residuals[row + 1] = pj.pixel.y - pixel.y;
            if let Some(l) = self.layouts[0] {
                l.scatter_jacobian(&pj.d_pixel_d_params, &mut d_global, row, 0);
            }
            let d_rv = pj.d_pixel_d_point * d_rotated_point_d_rvec(&rv_l, &board.coords);
            put(&mut d_local, row, 0, &d_rv);
            put(&mut d_local, row, 3, &pj.d_pixel_d_point);
        }
        let off = 2 * lp.len();
        for (k, (board, pixel)) in rp.iter().enumerate() {
            let p_l = r_l * board.coords + t_l;
            let p_r = Point3::from(r_rig * p_l + t_rig);
            let row = off + 2 * k;
            if !jacobians {
                let q = cr.project(&p_r)?;
                residuals[row] = q.x - pixel.x;
                residuals[row + 1] = q.y - pixel.y;
                continue;
            }
            let pj = cr.project_with_jacobians(&p_r)?;
            residuals[row] = pj.pixel.x - pixel.x;
            residuals[row + 1] = pj.pixel.y - pixel.y;
            if let Some(l) = self.layouts[1] {
                l.scatter_jacobian(&pj.d_pixel_d_params, &mut d_global, row, nl);
            }
            let d_rig_rv = pj.d_pixel_d_point * d_rotated_point_d_rvec(&rv_rig, &p_l);
            put(&mut d_global, row, nl + nr, &d_rig_rv);
            put(&mut d_global, row, nl + nr + 3, &pj.d_pixel_d_point);
            let d_pl = pj.d_pixel_d_point * r_rig;
            let d_rv = d_pl * d_rotated_point_d_rvec(&rv_l, &board.coords);
            put(&mut d_local, row, 0, &d_rv);
            put(&mut d_local, row, 3, &d_pl);
        }
        Ok(ViewLinearization {
            residuals,
            d_global,
            d_local,
        })
    }
}

fn put(dst: &mut DMatrix<f64>, row: usize, col: usize, m: &nalgebra::Matrix2x3<f64>) {
    for r in 0..2 {
        for c in 0..3 {
            dst[(row + r, col + c)] = m[(r, c)];
        }
    }
}

impl BlockProblem for StereoProblem<'_> {
    fn global_len(&self) -> usize {
        let [nl, nr] = self.sizes();
        nl + nr + 6
    }

    fn view_count(&self) -> usize {
        self.left.len()
    }

    fn linearize(
        &self,
        view: usize,
        global: &[f64],
        local: &Vector6<f64>,
    ) -> Result<ViewLinearization, CalibError> {
        self.eval(view, global, local, true)
    }

    fn residuals(
        &self,
        view: usize,
        global: &[f64],
        local: &Vector6<f64>,
    ) -> Result<DVector<f64>, CalibError> {
        Ok(self.eval(view, global, local, false)?.residuals)
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        return 0.0;
    }
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The mono calibration of one side, or none when the camera is given and held fixed.
fn mono_side(
    views: &[BoardView],
    size: (u32, u32),
    camera: &CameraOptions,
    initial: Option<Lens>,
    options: &StereoOptions,
) -> Result<MonoCalibration, CalibError> {
    let mono = MonoOptions {
        camera: *camera,
        initial,
        outliers: options.outliers,
        max_iterations: options.max_iterations,
    };
    calibrate_mono(views, size, &mono)
}

/// Calibrates a stereo pair from `left[i]` and `right[i]`, views of the same board taken at
/// the same time by both cameras of image size `image_size`.
pub fn calibrate_stereo(
    left: &[BoardView],
    right: &[BoardView],
    image_size: (u32, u32),
    options: &StereoOptions,
) -> Result<StereoCalibration, CalibError> {
    if left.len() != right.len() {
        return Err(CalibError::UnpairedViews {
            left: left.len(),
            right: right.len(),
        });
    }
    let ml = mono_side(
        left,
        image_size,
        &options.left,
        options.initial_left,
        options,
    )?;
    let mr = mono_side(
        right,
        image_size,
        &options.right,
        options.initial_right,
        options,
    )?;
    // Pairs used by both, and the corners kept by both.
    let mut used = Vec::new();
    let mut lpts = Vec::new();
    let mut rpts = Vec::new();
    let mut poses = Vec::new();
    let mut rig_samples = Vec::new();
    for i in 0..left.len() {
        let (Some(pl), Some(pr)) = (ml.poses[i], mr.poses[i]) else {
            continue;
        };
        let keep = |view: &BoardView, m: &MonoCalibration| -> Vec<(Point3<f64>, Point2<f64>)> {
            view.observations
                .iter()
                .filter(|o| {
                    !m.rejected_corners
                        .iter()
                        .any(|c| c.view == i && c.id == o.id)
                })
                .map(|o| (o.board, o.pixel))
                .collect()
        };
        let (a, b) = (keep(&left[i], &ml), keep(&right[i], &mr));
        if a.len() < MIN_POINTS_PER_VIEW || b.len() < MIN_POINTS_PER_VIEW {
            continue;
        }
        let rl = matrix_from_rvec(&pl.rvec);
        let rr = matrix_from_rvec(&pr.rvec);
        let r = rr * rl.transpose();
        let t = pr.tvec - r * pl.tvec;
        rig_samples.push((rvec_from_matrix(&r)?, t));
        used.push(i);
        lpts.push(a);
        rpts.push(b);
        poses.push(join_pose(&pl.rvec, &pl.tvec));
    }
    if used.is_empty() {
        return Err(CalibError::NotEnoughViews {
            found: 0,
            needed: 1,
        });
    }
    let rig0: [f64; 6] = std::array::from_fn(|c| {
        median(
            rig_samples
                .iter()
                .map(|(r, t)| if c < 3 { r[c] } else { t[c - 3] })
                .collect(),
        )
    });
    let refine = options.intrinsics == StereoIntrinsics::Refine;
    let start = |mono: &MonoCalibration, known: Option<Lens>| match (refine, known) {
        (false, Some(k)) => k.to_array(),
        _ => mono.camera.to_array(),
    };
    let base_left = start(&ml, options.initial_left);
    let base_right = start(&mr, options.initial_right);
    let layout_l = Layout::new(&options.left, &base_left)?;
    let layout_r = Layout::new(&options.right, &base_right)?;
    let problem = StereoProblem {
        size: image_size,
        models: [options.left.distortion, options.right.distortion],
        base_left,
        base_right,
        layouts: if refine {
            [Some(&layout_l), Some(&layout_r)]
        } else {
            [None, None]
        },
        left: lpts,
        right: rpts,
    };
    let mut global = Vec::new();
    if refine {
        global.extend(layout_l.pack(&base_left));
        global.extend(layout_r.pack(&base_right));
    }
    global.extend(rig0);
    let settings = SolverSettings {
        max_iterations: options.max_iterations,
        ..SolverSettings::default()
    };
    let sol = solver::solve(&problem, global, poses, &settings)?;
    let [cam_l, cam_r] = problem.cameras(&sol.global);
    let (rv, t) = problem.rig(&sol.global);
    let r = matrix_from_rvec(&rv);
    let e = skew(&t) * r;
    let k_of = |l: &Lens| {
        let i = l.intrinsics();
        Matrix3::new(i.fx, i.skew, i.cx, 0.0, i.fy, i.cy, 0.0, 0.0, 1.0)
    };
    let k1i = k_of(&cam_l).try_inverse().ok_or(CalibError::Solver {
        why: "singular left camera matrix",
    })?;
    let k2i = k_of(&cam_r).try_inverse().ok_or(CalibError::Solver {
        why: "singular right camera matrix",
    })?;
    let mut f = k2i.transpose() * e * k1i;
    if f[(2, 2)].abs() > 0.0 {
        f /= f[(2, 2)];
    }
    let variance = sol.residual_variance();
    let cov = &sol.global_information_inverse * variance;
    let [nl, nr] = problem.sizes();
    let rig_std_dev = std::array::from_fn(|j| cov[(nl + nr + j, nl + nr + j)].max(0.0).sqrt());
    let (left_std_dev, right_std_dev) = if refine {
        (layout_l.std_devs(&cov, 0), layout_r.std_devs(&cov, nl))
    } else {
        ([0.0; NP], [0.0; NP])
    };
    let mut per_view_rms_px = vec![None; left.len()];
    let mut corners = 0;
    for (k, &i) in used.iter().enumerate() {
        let res = problem.residuals(k, &sol.global, &sol.local[k])?;
        let nlp = problem.left[k].len();
        let nrp = problem.right[k].len();
        corners += nlp + nrp;
        let ss_l = res.rows(0, 2 * nlp).norm_squared();
        let ss_r = res.rows(2 * nlp, 2 * nrp).norm_squared();
        per_view_rms_px[i] = Some([(ss_l / nlp as f64).sqrt(), (ss_r / nrp as f64).sqrt()]);
    }
    Ok(StereoCalibration {
        left: cam_l,
        right: cam_r,
        r,
        t,
        e,
        f,
        rms_px: (sol.cost / corners.max(1) as f64).sqrt(),
        per_view_rms_px,
        rig_std_dev,
        left_std_dev,
        right_std_dev,
        left_mono: ml,
        right_mono: mr,
        views_used: used,
        iterations: sol.iterations,
    })
}
