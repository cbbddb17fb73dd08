//! Calibration of one camera from views of a planar board (`cv2.calibrateCamera`).
//!
//! Zhang's closed form ([`crate::homography`]) gives the pinhole intrinsics and each view's
//! pose; Levenberg-Marquardt ([`crate::solver`]) then refines the free camera parameters
//! ([`CameraOptions`]) and every pose together, minimising the squared reprojection error with
//! analytic Jacobians (`visnav_geom`'s `project_with_pose_jacobians`).
//!
//! Outliers are rejected as Kalibr does (J. Maye, P. Furgale, R. Siegwart, "Self-supervised
//! calibration for robotic systems", IV 2013; Kalibr's `kalibr_calibrate_cameras`): after a
//! solve, corners whose reprojection error exceeds `corner_sigmas` standard deviations of the
//! residuals (a robust, median-based deviation, so the outliers do not inflate it) are removed
//! and the problem is solved again, until none is; then views whose information about the
//! camera is negligible (the entropy of the camera parameters' covariance drops by less than
//! `min_view_information_nats` when the view is added to the others) are removed and solved
//! without. Both lists are returned.
//!
//! Standard deviations are OpenCV's (`calibrateCameraExtended`'s `stdDeviationsIntrinsics`):
//! the diagonal of `(J'J)^-1` scaled by the residual variance `|r|^2 / (2N - parameters)`.

use crate::CalibError;
use crate::homography::{
    InitialisationOptions, homography, intrinsics_from_homographies, pose_from_homography,
};
use crate::model::NP;
use crate::model::{self, CameraOptions, DistortionModel, Layout, Lens};
use crate::solver::{self, BlockProblem, Solution, SolverSettings, ViewLinearization};
use crate::uncertainty::{UncertaintyBasis, ViewBasis};
use crate::views::{BoardPose, BoardView, MIN_POINTS_PER_VIEW, check_view};
use nalgebra::{DMatrix, DVector, Point2, Point3, SMatrix, Vector3, Vector6};
use serde::{Deserialize, Serialize};
use visnav_geom::project::d_rotated_point_d_rvec;
use visnav_geom::so3::matrix_from_rvec;

/// How outliers are found (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OutlierPolicy {
    /// Reject corners beyond this many robust standard deviations; `None` keeps all.
    pub corner_sigmas: Option<f64>,
    /// Reject views that add less than this information (nats); `None` keeps all.
    pub min_view_information_nats: Option<f64>,
}

impl OutlierPolicy {
    /// Keep every corner and view (as `cv2.calibrateCamera`).
    pub const KEEP_ALL: Self = Self {
        corner_sigmas: None,
        min_view_information_nats: None,
    };
}

impl Default for OutlierPolicy {
    /// Kalibr's defaults: 4 sigma corners, views under 0.2 nats.
    fn default() -> Self {
        Self {
            corner_sigmas: Some(4.0),
            min_view_information_nats: Some(0.2),
        }
    }
}

/// Options of a mono calibration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MonoOptions {
    /// Which parameters are free.
    pub camera: CameraOptions,
    /// `CALIB_USE_INTRINSIC_GUESS`: start from this camera instead of Zhang's closed form
    /// (of the lens model `camera.distortion` names).
    pub initial: Option<Lens>,
    /// Outlier rejection.
    pub outliers: OutlierPolicy,
    /// Most Levenberg-Marquardt iterations per solve.
    pub max_iterations: usize,
}

impl Default for MonoOptions {
    fn default() -> Self {
        Self {
            camera: CameraOptions::default(),
            initial: None,
            outliers: OutlierPolicy::default(),
            max_iterations: 100,
        }
    }
}

impl MonoOptions {
    /// Checks the option ranges; names the field at fault.
    pub fn validate(&self) -> Result<(), CalibError> {
        if let Some(s) = self.outliers.corner_sigmas
            && !(s.is_finite() && s >= 2.0)
        {
            return Err(CalibError::InvalidOption {
                field: "outliers.corner_sigmas",
                why: "must be at least 2 (fewer rejects good corners)",
            });
        }
        if let Some(n) = self.outliers.min_view_information_nats
            && !(n.is_finite() && n >= 0.0)
        {
            return Err(CalibError::InvalidOption {
                field: "outliers.min_view_information_nats",
                why: "must be finite and not negative",
            });
        }
        if self.max_iterations == 0 {
            return Err(CalibError::InvalidOption {
                field: "max_iterations",
                why: "must be at least 1",
            });
        }
        match (&self.initial, self.camera.distortion) {
            (Some(Lens::Standard(c)), DistortionModel::Fisheye) => {
                c.validate()?;
                return Err(CalibError::InvalidOption {
                    field: "initial",
                    why: "a standard-model guess for a fisheye calibration",
                });
            }
            (
                Some(Lens::Fisheye(_)),
                DistortionModel::Standard | DistortionModel::Rational | DistortionModel::None,
            ) => {
                return Err(CalibError::InvalidOption {
                    field: "initial",
                    why: "a fisheye guess for a standard-model calibration",
                });
            }
            (Some(Lens::Standard(c)), _) => c.validate()?,
            (Some(Lens::Fisheye(f)), _) => f.validate()?,
            (None, _) => {}
        }
        Ok(())
    }
}

/// A corner removed as an outlier.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RejectedCorner {
    /// Index of the view as given.
    pub view: usize,
    /// The corner's id.
    pub id: u32,
    /// Its reprojection error when rejected, pixels.
    pub error_px: f64,
}

/// A view removed because it told the solver almost nothing about the camera.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RejectedView {
    /// Index of the view as given.
    pub view: usize,
    /// The information it added, nats.
    pub information_nats: f64,
}

/// The result of [`calibrate_mono`].
#[derive(Debug, Clone, PartialEq)]
pub struct MonoCalibration {
    /// The camera.
    pub camera: Lens,
    /// RMS reprojection error over every corner used, pixels (`calibrateCamera`'s return).
    pub rms_px: f64,
    /// Per view as given: its RMS error, `None` for a rejected view.
    pub per_view_rms_px: Vec<Option<f64>>,
    /// Per view as given: the camera-from-board pose, `None` for a rejected view.
    pub poses: Vec<Option<BoardPose>>,
    /// Per view as given: standard deviations of the pose (`rvec` then `tvec`), as
    /// `calibrateCameraExtended`'s `stdDeviationsExtrinsics`; `None` for a rejected view.
    pub pose_std_dev: Vec<Option<[f64; 6]>>,
    /// Standard deviations of the 17 parameters (`fx fy cx cy skew k1 k2 p1 p2 k3 k4 k5 k6`),
    /// 0 for fixed ones.
    pub std_dev: [f64; NP],
    /// Covariance of the 17 parameters (rows and columns of fixed ones are 0), from the
    /// residual variance.
    pub covariance: SMatrix<f64, NP, NP>,
    /// Residual standard deviation per coordinate, pixels (`sqrt(|r|^2 / (2N - parameters))`).
    pub residual_sigma_px: f64,
    /// Indices of the views used.
    pub views_used: Vec<usize>,
    /// Corners removed as outliers.
    pub rejected_corners: Vec<RejectedCorner>,
    /// Views removed as uninformative.
    pub rejected_views: Vec<RejectedView>,
    /// Levenberg-Marquardt iterations of the final solve.
    pub iterations: usize,
    /// Corners used.
    pub corners_used: usize,
    /// What the projection uncertainty over the image is computed from
    /// ([`UncertaintyBasis::projection_stdev_px`]).
    pub uncertainty: UncertaintyBasis,
}

/// The reprojection problem of one camera over many views.
struct MonoProblem<'a> {
    width: u32,
    height: u32,
    model: DistortionModel,
    base: [f64; NP],
    layout: &'a Layout,
    views: Vec<Vec<(Point3<f64>, Point2<f64>)>>,
}

impl MonoProblem<'_> {
    fn camera(&self, global: &[f64]) -> Lens {
        Lens::from_array(
            self.model,
            self.width,
            self.height,
            &self.layout.unpack(&self.base, global),
        )
    }
}

impl BlockProblem for MonoProblem<'_> {
    fn global_len(&self) -> usize {
        self.layout.len()
    }

    fn view_count(&self) -> usize {
        self.views.len()
    }

    fn linearize(
        &self,
        view: usize,
        global: &[f64],
        local: &Vector6<f64>,
    ) -> Result<ViewLinearization, CalibError> {
        let cam = self.camera(global);
        let (rvec, tvec) = split_pose(local);
        let pts = &self.views[view];
        let rows = 2 * pts.len();
        let mut residuals = DVector::zeros(rows);
        let mut d_global = DMatrix::zeros(rows, self.layout.len());
        let mut d_local = DMatrix::zeros(rows, 6);
        let rot = matrix_from_rvec(&rvec);
        for (k, (board, pixel)) in pts.iter().enumerate() {
            let p = cam.project_with_jacobians(&Point3::from(rot * board.coords + tvec))?;
            residuals[2 * k] = p.pixel.x - pixel.x;
            residuals[2 * k + 1] = p.pixel.y - pixel.y;
            self.layout
                .scatter_jacobian(&p.d_pixel_d_params, &mut d_global, 2 * k, 0);
            let d_rvec = p.d_pixel_d_point * d_rotated_point_d_rvec(&rvec, &board.coords);
            for r in 0..2 {
                for c in 0..3 {
                    d_local[(2 * k + r, c)] = d_rvec[(r, c)];
                    d_local[(2 * k + r, 3 + c)] = p.d_pixel_d_point[(r, c)];
                }
            }
        }
        Ok(ViewLinearization {
            residuals,
            d_global,
            d_local,
        })
    }

    fn residuals(
        &self,
        view: usize,
        global: &[f64],
        local: &Vector6<f64>,
    ) -> Result<DVector<f64>, CalibError> {
        let cam = self.camera(global);
        let (rvec, tvec) = split_pose(local);
        let pts = &self.views[view];
        let rot = matrix_from_rvec(&rvec);
        let mut r = DVector::zeros(2 * pts.len());
        for (k, (board, pixel)) in pts.iter().enumerate() {
            let q = cam.project(&Point3::from(rot * board.coords + tvec))?;
            r[2 * k] = q.x - pixel.x;
            r[2 * k + 1] = q.y - pixel.y;
        }
        Ok(r)
    }
}

pub(crate) fn split_pose(local: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
    (
        Vector3::new(local[0], local[1], local[2]),
        Vector3::new(local[3], local[4], local[5]),
    )
}

pub(crate) fn join_pose(rvec: &Vector3<f64>, tvec: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(rvec.x, rvec.y, rvec.z, tvec.x, tvec.y, tvec.z)
}

/// Initial camera (parameter vector) and poses by Zhang's closed form, or from the guess.
pub(crate) fn initialise(
    views: &[&BoardView],
    image_size: (u32, u32),
    options: &CameraOptions,
    initial: Option<&Lens>,
) -> Result<([f64; NP], Vec<Vector6<f64>>), CalibError> {
    let mut homographies = Vec::with_capacity(views.len());
    for v in views {
        let board: Vec<Point2<f64>> = v.observations.iter().map(|o| o.board.xy()).collect();
        let px: Vec<Point2<f64>> = v.observations.iter().map(|o| o.pixel).collect();
        homographies.push(homography(&board, &px).ok_or(CalibError::Initialisation {
            why: "a view's corners give no homography (collinear corners?)",
        })?);
    }
    let base = match initial {
        Some(c) => c.to_array(),
        None => {
            let k = intrinsics_from_homographies(
                &homographies,
                image_size,
                InitialisationOptions {
                    skew: options.estimate_skew,
                    centred_principal_point: options.fix_principal_point,
                },
            )?;
            let mut p = [0.0; NP];
            p[model::FX] = k.fx;
            p[model::FY] = k.fy;
            if options.fix_aspect_ratio {
                // OpenCV without a guess: aspect 1, one focal length.
                let f = 0.5 * (k.fx + k.fy);
                p[model::FX] = f;
                p[model::FY] = f;
            }
            p[model::CX] = k.cx;
            p[model::CY] = k.cy;
            p[model::SKEW] = k.skew;
            p
        }
    };
    let cam = Lens::from_array(options.distortion, image_size.0, image_size.1, &base);
    let has_distortion = base[5..].iter().any(|v| *v != 0.0);
    let mut poses = Vec::with_capacity(views.len());
    for (v, h) in views.iter().zip(&homographies) {
        // With a guess the pose comes from undistorted corners, as OpenCV's initial solvePnP.
        let pose = if initial.is_some() && has_distortion {
            let board: Vec<Point2<f64>> = v.observations.iter().map(|o| o.board.xy()).collect();
            let mut und = Vec::with_capacity(board.len());
            for o in &v.observations {
                let n = cam.undistort_pixel(&o.pixel)?;
                und.push(cam.intrinsics().pixel_from_normalized(n.x, n.y));
            }
            homography(&board, &und).and_then(|hu| pose_from_homography(&hu, cam.intrinsics()))
        } else {
            pose_from_homography(h, cam.intrinsics())
        };
        let (rvec, tvec) = pose.ok_or(CalibError::Initialisation {
            why: "a view's pose does not follow from its homography",
        })?;
        poses.push(join_pose(&rvec, &tvec));
    }
    Ok((base, poses))
}

/// Calibrates one camera of `image_size = (width, height)` from views of a planar board.
///
/// Views with fewer than [`MIN_POINTS_PER_VIEW`] points are an error (leave them out); at
/// least 2 views are needed (3 when the principal point is free and the skew estimated).
pub fn calibrate_mono(
    views: &[BoardView],
    image_size: (u32, u32),
    options: &MonoOptions,
) -> Result<MonoCalibration, CalibError> {
    options.validate()?;
    if image_size.0 == 0 || image_size.1 == 0 {
        return Err(CalibError::InvalidOption {
            field: "image_size",
            why: "width and height must be positive",
        });
    }
    for (i, v) in views.iter().enumerate() {
        check_view(v, i)?;
    }
    let needed = if options.camera.estimate_skew { 3 } else { 2 };
    if views.len() < needed {
        return Err(CalibError::NotEnoughViews {
            found: views.len(),
            needed,
        });
    }
    // Which observations of which views are in play.
    let mut active: Vec<Vec<bool>> = views.iter().map(|v| vec![true; v.len()]).collect();
    let mut view_on = vec![true; views.len()];
    let mut rejected_corners = Vec::new();
    let mut rejected_views = Vec::new();

    let refs: Vec<&BoardView> = views.iter().collect();
    let (base, poses) = if matches!(
        options.camera.distortion,
        DistortionModel::Rational | DistortionModel::ThinPrism | DistortionModel::Tilted
    ) && options.initial.is_none()
    {
        // Continuation: the 8- and 12-coefficient models have long, curved valleys (numerator
        // and denominator terms cancelling); started from the next simpler model's solution
        // (5 -> 8 -> 12 coefficients) the solver reaches a lower minimum than from zero.
        let simpler = MonoOptions {
            camera: CameraOptions {
                distortion: match options.camera.distortion {
                    DistortionModel::Tilted => DistortionModel::ThinPrism,
                    DistortionModel::ThinPrism => DistortionModel::Rational,
                    _ => DistortionModel::Standard,
                },
                ..options.camera
            },
            outliers: OutlierPolicy::KEEP_ALL,
            ..*options
        };
        let first = calibrate_mono(views, image_size, &simpler)?;
        let poses: Option<Vec<Vector6<f64>>> = first
            .poses
            .iter()
            .map(|p| p.map(|p| join_pose(&p.rvec, &p.tvec)))
            .collect();
        let poses = poses.ok_or(CalibError::Solver {
            why: "the 5-coefficient start lost a view",
        })?;
        (first.camera.to_array(), poses)
    } else {
        initialise(&refs, image_size, &options.camera, options.initial.as_ref())?
    };
    let layout = Layout::new(&options.camera, &base)?;
    let settings = SolverSettings {
        max_iterations: options.max_iterations,
        ..SolverSettings::default()
    };
    let mut global = layout.pack(&base);
    let mut local_all = poses;

    loop {
        let (problem, index) = build_problem(
            views,
            &active,
            &view_on,
            image_size,
            options.camera.distortion,
            base,
            &layout,
        );
        if index.len() < needed {
            return Err(CalibError::NotEnoughViews {
                found: index.len(),
                needed,
            });
        }
        let local: Vec<Vector6<f64>> = index.iter().map(|&i| local_all[i]).collect();
        let solution = solver::solve(&problem, global.clone(), local, &settings)?;
        global.clone_from(&solution.global);
        for (k, &i) in index.iter().enumerate() {
            local_all[i] = solution.local[k];
        }
        // Corners beyond the robust bound.
        if let Some(sigmas) = options.outliers.corner_sigmas {
            let removed = reject_corners(&problem, &solution, &index, views, &mut active, sigmas)?;
            if !removed.is_empty() {
                rejected_corners.extend(removed);
                // A view left with too few corners goes too.
                for (i, a) in active.iter().enumerate() {
                    if view_on[i] && a.iter().filter(|x| **x).count() < MIN_POINTS_PER_VIEW {
                        view_on[i] = false;
                        rejected_views.push(RejectedView {
                            view: i,
                            information_nats: 0.0,
                        });
                    }
                }
                continue;
            }
        }
        if let Some(tol) = options.outliers.min_view_information_nats
            && index.len() > needed
        {
            let gains = solver::view_information_gains(&problem, &solution)?;
            if let Some((k, &g)) = gains.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1))
                && g < tol
            {
                view_on[index[k]] = false;
                rejected_views.push(RejectedView {
                    view: index[k],
                    information_nats: g,
                });
                continue;
            }
        }
        return Ok(finish(
            &problem,
            &solution,
            &index,
            views.len(),
            rejected_corners,
            rejected_views,
        ));
    }
}

fn build_problem<'a>(
    views: &[BoardView],
    active: &[Vec<bool>],
    view_on: &[bool],
    image_size: (u32, u32),
    model: DistortionModel,
    base: [f64; NP],
    layout: &'a Layout,
) -> (MonoProblem<'a>, Vec<usize>) {
    let mut pts = Vec::new();
    let mut index = Vec::new();
    for (i, v) in views.iter().enumerate() {
        if !view_on[i] {
            continue;
        }
        let p: Vec<(Point3<f64>, Point2<f64>)> = v
            .observations
            .iter()
            .zip(&active[i])
            .filter(|(_, a)| **a)
            .map(|(o, _)| (o.board, o.pixel))
            .collect();
        pts.push(p);
        index.push(i);
    }
    (
        MonoProblem {
            width: image_size.0,
            height: image_size.1,
            model,
            base,
            layout,
            views: pts,
        },
        index,
    )
}

/// Robust standard deviation of residual coordinates: 1.4826 x their median absolute value.
pub(crate) fn robust_sigma(residuals: &[f64]) -> f64 {
    let mut abs: Vec<f64> = residuals.iter().map(|r| r.abs()).collect();
    if abs.is_empty() {
        return 0.0;
    }
    let mid = abs.len() / 2;
    let (_, m, _) = abs.select_nth_unstable_by(mid, f64::total_cmp);
    1.4826 * *m
}

fn reject_corners(
    problem: &MonoProblem<'_>,
    solution: &Solution,
    index: &[usize],
    views: &[BoardView],
    active: &mut [Vec<bool>],
    sigmas: f64,
) -> Result<Vec<RejectedCorner>, CalibError> {
    let mut per_view = Vec::with_capacity(index.len());
    let mut all = Vec::new();
    for k in 0..index.len() {
        let r = problem.residuals(k, &solution.global, &solution.local[k])?;
        all.extend(r.iter().copied());
        per_view.push(r);
    }
    let sigma = robust_sigma(&all);
    let bound = sigmas * sigma;
    let mut out = Vec::new();
    if bound.is_nan() || bound <= 0.0 {
        return Ok(out);
    }
    for (k, &vi) in index.iter().enumerate() {
        let r = &per_view[k];
        let ids: Vec<usize> = active[vi]
            .iter()
            .enumerate()
            .filter(|(_, a)| **a)
            .map(|(j, _)| j)
            .collect();
        for (n, &j) in ids.iter().enumerate() {
            let e = r[2 * n].hypot(r[2 * n + 1]);
            if e > bound {
                active[vi][j] = false;
                out.push(RejectedCorner {
                    view: vi,
                    id: views[vi].observations[j].id,
                    error_px: e,
                });
            }
        }
    }
    Ok(out)
}

fn finish(
    problem: &MonoProblem<'_>,
    solution: &Solution,
    index: &[usize],
    view_count: usize,
    rejected_corners: Vec<RejectedCorner>,
    rejected_views: Vec<RejectedView>,
) -> MonoCalibration {
    let camera = problem.camera(&solution.global);
    let mut per_view_rms_px = vec![None; view_count];
    let mut poses = vec![None; view_count];
    let mut pose_std_dev = vec![None; view_count];
    let variance = solution.residual_variance();
    let mut corners = 0;
    for (k, &i) in index.iter().enumerate() {
        let n = problem.views[k].len();
        corners += n;
        let ss = problem
            .residuals(k, &solution.global, &solution.local[k])
            .map(|r| r.norm_squared())
            .unwrap_or(f64::NAN);
        per_view_rms_px[i] = Some((ss / n.max(1) as f64).sqrt());
        let (rvec, tvec) = split_pose(&solution.local[k]);
        poses[i] = Some(BoardPose { rvec, tvec });
        let c = &solution.local_information_inverse[k];
        pose_std_dev[i] = Some(std::array::from_fn(|j| {
            (c[(j, j)] * variance).max(0.0).sqrt()
        }));
    }
    let cov_free = &solution.global_information_inverse * variance;
    let std_dev = problem.layout.std_devs(&cov_free, 0);
    let covariance = full_covariance(problem.layout, &cov_free, 0);
    let uncertainty = UncertaintyBasis {
        model: problem.model,
        width: problem.width,
        height: problem.height,
        base: problem.base,
        layout: problem.layout.clone(),
        global: solution.global.clone(),
        variance,
        s_inv: solution.global_information_inverse.clone(),
        views: solution
            .local
            .iter()
            .zip(&solution.view_blocks)
            .map(|(l, (e, d_inv))| {
                let (rvec, tvec) = split_pose(l);
                ViewBasis {
                    rvec,
                    tvec,
                    e: e.clone(),
                    d_inv: *d_inv,
                }
            })
            .collect(),
    };
    MonoCalibration {
        camera,
        rms_px: (solution.cost / corners.max(1) as f64).sqrt(),
        per_view_rms_px,
        poses,
        pose_std_dev,
        std_dev,
        covariance,
        residual_sigma_px: variance.sqrt(),
        views_used: index.to_vec(),
        rejected_corners,
        rejected_views,
        iterations: solution.iterations,
        corners_used: corners,
        uncertainty,
    }
}

/// The 17x17 covariance of one camera from the free parameters' block at `offset`.
pub(crate) fn full_covariance(
    layout: &Layout,
    cov_free: &DMatrix<f64>,
    offset: usize,
) -> SMatrix<f64, NP, NP> {
    // Each of the 17 parameters as a linear function of the free ones.
    let mut map = SMatrix::<f64, NP, 40>::zeros();
    let n = layout.len().min(40);
    for (c, &i) in layout.free().iter().enumerate().take(n) {
        map[(i, c)] = 1.0;
        if i == model::FX {
            let mut unit = [0.0; NP];
            unit[model::FX] = 1.0;
            let follow = layout.unpack(&[0.0; NP], &layout.pack(&unit));
            map[(model::FY, c)] = follow[model::FY];
        }
    }
    let block = cov_free.view((offset, offset), (n, n));
    let m = map.columns(0, n);
    m * block * m.transpose()
}
