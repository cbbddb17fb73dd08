//! The saddle-point refiner: a Gaussian-weighted quadratic fitted to the image around the
//! corner, moved to the fit's saddle point until it stops moving.
//!
//! **Why it is unbiased.** Seen through a homography, the four squares at an inner corner are
//! bounded by two straight lines through it, so (up to lens curvature and varying blur) the
//! image is point-symmetric about the corner: `I(c + d) = I(c - d)`. Fit
//! `f(x, y) = a x^2 + b xy + c y^2 + d x + e y + g` in coordinates centred on the current
//! estimate `p`, with weights `w(|x|)` symmetric about `p`. The normal equations split into the
//! even basis `{x^2, xy, y^2, 1}` and the odd basis `{x, y}` (their weighted cross moments
//! vanish), and the odd part reads `[d e] ~ sum w (x, y) I`: zero exactly when `p` is the centre
//! of symmetry. So `p = c` is a fixed point of "move to the saddle of the fit", whatever the
//! board's tilt, the squares' size or the contrast, which the gradient-orthogonality refiner
//! of `cornerSubPix` does not have: its fixed point is where the window's edge pixels balance,
//! which shifts with the window and with perspective (the bias measured in
//! `tests/chessboard_sim.rs`). The fit uses whole pixels, so the symmetry holds to the extent
//! the image is smooth at the pixel scale; a blur of about 1 px (any lens gives it) is enough.
//!
//! The saddle is `p - H^-1 (d, e)` with `H = [[2a, b], [b, 2c]]`; a fit whose `H` is not
//! indefinite (`det H >= 0`: a blob or an edge, not a saddle) stops the iteration.

use super::gray::Gray;
use nalgebra::{Matrix6, Vector6};

/// Refiner settings (validated in [`super::SaddleConfig::validate`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct SaddleParams {
    pub sigma_px: f64,
    pub max_iterations: u32,
    pub epsilon_px: f64,
    pub max_shift_px: f64,
}

/// Exponents `(of x, of y)` of the fit's basis `x^2, xy, y^2, x, y, 1`.
const BASIS: [(usize, usize); 6] = [(2, 0), (1, 1), (0, 2), (1, 0), (0, 1), (0, 0)];

/// Coefficients `(a, b, c, d, e, g)` of the weighted least-squares quadratic
/// `a x^2 + b xy + c y^2 + d x + e y + g` in coordinates centred on `c`, over the whole pixels
/// within `radius` of `c` (a disc: a square window would reach further along its diagonals,
/// where perspective makes the board least symmetric; measured on the renders, it doubles the
/// bias at 60 deg of yaw); `None` if the window leaves the image.
///
/// The Gaussian weight is separable, `w(x) w(y)`: along each row of the disc the sums
/// `sum w(x) x^a` (a <= 4) and `sum w(x) I x^a` (a <= 2) are taken once, then weighted by
/// `w(y) y^b` into the normal equations' moments; `wx` holds `w(x)` for the window's columns.
fn fit(
    img: &Gray<'_>,
    c: [f64; 2],
    radius: f64,
    inv2s2: f64,
    wx: &mut [f64],
) -> Option<Vector6<f64>> {
    let (x0, x1) = (
        (c[0] - radius).ceil() as isize,
        (c[0] + radius).floor() as isize,
    );
    let (y0, y1) = (
        (c[1] - radius).ceil() as isize,
        (c[1] + radius).floor() as isize,
    );
    if x0 < 0 || y0 < 0 || x1 < x0 || y1 < y0 {
        return None;
    }
    let nx = (x1 - x0 + 1) as usize;
    if nx > wx.len() || x1 as usize >= img.width || y1 as usize >= img.height {
        return None;
    }
    for (k, wk) in wx.iter_mut().take(nx).enumerate() {
        let x = (x0 + k as isize) as f64 - c[0];
        *wk = (-x * x * inv2s2).exp();
    }
    // m[a][b] = sum w x^a y^b (a + b <= 4), q[a][b] = sum w I x^a y^b (a + b <= 2).
    let mut m = [[0.0f64; 5]; 5];
    let mut q = [[0.0f64; 3]; 3];
    for yi in y0..=y1 {
        let y = yi as f64 - c[1];
        let half = (radius * radius - y * y).max(0.0).sqrt();
        let (xa, xb) = (
            (c[0] - half).ceil() as isize,
            (c[0] + half).floor() as isize,
        );
        if xb < xa {
            continue;
        }
        let (ka, kb) = ((xa - x0) as usize, (xb - x0) as usize);
        let start = yi as usize * img.width + xa as usize;
        let row = img.data.get(start..start + (kb - ka + 1))?;
        let weights = wx.get(ka..=kb)?;
        let mut mr = [0.0f64; 5];
        let mut qr = [0.0f64; 3];
        for (k, (&v, &w)) in row.iter().zip(weights).enumerate() {
            let x = (xa + k as isize) as f64 - c[0];
            let (x2, v) = (x * x, f64::from(v));
            mr[0] += w;
            mr[1] += w * x;
            mr[2] += w * x2;
            mr[3] += w * x2 * x;
            mr[4] += w * x2 * x2;
            qr[0] += w * v;
            qr[1] += w * v * x;
            qr[2] += w * v * x2;
        }
        let mut yb = (-y * y * inv2s2).exp();
        for b in 0..5 {
            for (a, mra) in mr.iter().enumerate().take(5 - b) {
                m[a][b] += mra * yb;
            }
            if b < 3 {
                for (a, qra) in qr.iter().enumerate().take(3 - b) {
                    q[a][b] += qra * yb;
                }
            }
            yb *= y;
        }
    }
    let mut ata = Matrix6::<f64>::zeros();
    let mut atb = Vector6::<f64>::zeros();
    for (i, &(ai, bi)) in BASIS.iter().enumerate() {
        atb[i] = q[ai][bi];
        for (j, &(aj, bj)) in BASIS.iter().enumerate() {
            ata[(i, j)] = m[ai + aj][bi + bj];
        }
    }
    Some(ata.cholesky()?.solve(&atb))
}

/// What [`refine`] found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Outcome {
    /// The saddle point.
    Saddle([f64; 2]),
    /// The fit is not a saddle (`det H >= 0`: a blob or an edge), or its saddle lies further
    /// than `max_shift_px` from the start: there is no x-corner here.
    NotSaddle,
    /// The window left the image before the iteration settled: undecided.
    OutOfImage,
}

/// Whether the fit centred on `p` itself is a saddle (`det H < 0`); true where the window
/// leaves the image (undecided). One fit, no iteration: the cheap test that a candidate is an
/// x-corner and not a noise peak on an edge or in a square.
pub(super) fn is_saddle(
    img: &Gray<'_>,
    p: [f64; 2],
    sigma_px: f64,
    weights: &mut Vec<f64>,
) -> bool {
    let radius = (3.0 * sigma_px).ceil();
    weights.clear();
    weights.resize(2 * radius as usize + 2, 0.0);
    match fit(img, p, radius, 1.0 / (2.0 * sigma_px * sigma_px), weights) {
        Some(sol) => 4.0 * sol[0] * sol[2] - sol[1] * sol[1] < 0.0,
        None => true,
    }
}

/// The saddle point near `p` (see [`Outcome`]). The window is the disc of whole pixels within
/// `3 sigma` of the estimate.
pub(super) fn refine(
    img: &Gray<'_>,
    p: [f64; 2],
    params: &SaddleParams,
    weights: &mut Vec<f64>,
) -> Outcome {
    let sigma = params.sigma_px;
    let radius = (3.0 * sigma).ceil();
    let inv2s2 = 1.0 / (2.0 * sigma * sigma);
    weights.clear();
    weights.resize(2 * radius as usize + 2, 0.0);
    let (w, h) = (img.width as f64, img.height as f64);
    let mut c = p;
    for _ in 0..params.max_iterations {
        if !(c[0].is_finite() && c[1].is_finite()) {
            return Outcome::OutOfImage;
        }
        if c[0] - radius < 0.0
            || c[1] - radius < 0.0
            || c[0] + radius > w - 1.0
            || c[1] + radius > h - 1.0
        {
            return Outcome::OutOfImage;
        }
        let Some(sol) = fit(img, c, radius, inv2s2, weights) else {
            return Outcome::NotSaddle;
        };
        let (a, b, cc, d, e) = (sol[0], sol[1], sol[2], sol[3], sol[4]);
        let det = 4.0 * a * cc - b * b;
        if det.is_nan() || det >= 0.0 {
            return Outcome::NotSaddle;
        }
        let dx = -(2.0 * cc * d - b * e) / det;
        let dy = -(2.0 * a * e - b * d) / det;
        // At most one pixel per step: far from the saddle the quadratic is a poor model.
        let step = (dx * dx + dy * dy).sqrt();
        let scale = if step > 1.0 { 1.0 / step } else { 1.0 };
        c = [c[0] + dx * scale, c[1] + dy * scale];
        let shift = (c[0] - p[0]).hypot(c[1] - p[1]);
        if shift.is_nan() || shift > params.max_shift_px {
            return Outcome::NotSaddle;
        }
        if step < params.epsilon_px {
            return Outcome::Saddle(c);
        }
    }
    Outcome::Saddle(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A blurred x-corner whose edges pass through `c` at angles `t1` and `t2`: the product of
    /// two smoothed step functions, grey levels 40 to 200.
    fn x_corner(w: usize, h: usize, c: [f64; 2], t1: f64, t2: f64, blur: f64) -> Vec<u8> {
        let step = |s: f64| 0.5 * (1.0 + (s / blur).tanh());
        let mut out = vec![0u8; w * h];
        for y in 0..h {
            for x in 0..w {
                let (dx, dy) = (x as f64 - c[0], y as f64 - c[1]);
                let s1 = 2.0 * step(dx * t1.sin() - dy * t1.cos()) - 1.0;
                let s2 = 2.0 * step(dx * t2.sin() - dy * t2.cos()) - 1.0;
                out[y * w + x] = (120.0 + 80.0 * s1 * s2).round() as u8;
            }
        }
        out
    }

    #[test]
    fn saddle_of_skewed_corners_is_found_within_a_hundredth() {
        let params = SaddleParams {
            sigma_px: 2.0,
            max_iterations: 30,
            epsilon_px: 1e-4,
            max_shift_px: 4.0,
        };
        for (c, t1, t2) in [
            ([20.3, 19.7], 0.3, 1.9),
            ([21.77, 20.12], 0.1, 1.0),
            ([19.5, 20.5], 1.2, 2.9),
        ] {
            let data = x_corner(41, 41, c, t1, t2, 0.8);
            let img = Gray {
                data: &data,
                width: 41,
                height: 41,
            };
            let Outcome::Saddle(got) =
                refine(&img, [c[0].round(), c[1].round()], &params, &mut Vec::new())
            else {
                panic!("{c:?}: no saddle");
            };
            let err = (got[0] - c[0]).hypot(got[1] - c[1]);
            assert!(err < 0.02, "{c:?} angles {t1} {t2}: {got:?}, error {err}");
        }
    }

    /// The fit by accumulating `w phi phi^T` pixel by pixel, the plain version of [`fit`].
    fn fit_plain(img: &Gray<'_>, c: [f64; 2], radius: f64, sigma: f64) -> Vector6<f64> {
        let mut ata = Matrix6::<f64>::zeros();
        let mut atb = Vector6::<f64>::zeros();
        for yi in (c[1] - radius).ceil() as isize..=(c[1] + radius).floor() as isize {
            for xi in (c[0] - radius).ceil() as isize..=(c[0] + radius).floor() as isize {
                let (x, y) = (xi as f64 - c[0], yi as f64 - c[1]);
                if x * x + y * y > radius * radius {
                    continue;
                }
                let w = (-(x * x + y * y) / (2.0 * sigma * sigma)).exp();
                let phi = Vector6::new(x * x, x * y, y * y, x, y, 1.0);
                let v = f64::from(img.data[yi as usize * img.width + xi as usize]);
                ata += phi * phi.transpose() * w;
                atb += phi * (w * v);
            }
        }
        ata.cholesky().unwrap().solve(&atb)
    }

    #[test]
    fn fit_matches_plain_version() {
        let data = x_corner(41, 41, [20.3, 19.6], 0.4, 2.1, 1.0);
        let img = Gray {
            data: &data,
            width: 41,
            height: 41,
        };
        let mut wx = vec![0.0; 20];
        for (c, sigma) in [
            ([20.0, 20.0], 2.0),
            ([19.37, 21.81], 1.5),
            ([22.5, 18.25], 3.0),
        ] {
            let radius = (3.0f64 * sigma).ceil();
            let inv2s2 = 1.0 / (2.0 * sigma * sigma);
            let fast = fit(&img, c, radius, inv2s2, &mut wx).unwrap();
            let plain = fit_plain(&img, c, radius, sigma);
            for k in 0..6 {
                assert!(
                    (fast[k] - plain[k]).abs() < 1e-9 * (1.0 + plain[k].abs()),
                    "{c:?} sigma {sigma} coefficient {k}: {} vs {}",
                    fast[k],
                    plain[k]
                );
            }
        }
        // A window that leaves the image.
        assert!(fit(&img, [2.0, 20.0], 6.0, 0.1, &mut wx).is_none());
    }

    #[test]
    fn flat_image_is_not_a_saddle() {
        let data = vec![90u8; 31 * 31];
        let img = Gray {
            data: &data,
            width: 31,
            height: 31,
        };
        let params = SaddleParams {
            sigma_px: 2.0,
            max_iterations: 10,
            epsilon_px: 1e-3,
            max_shift_px: 3.0,
        };
        assert_eq!(
            refine(&img, [15.0, 15.0], &params, &mut Vec::new()),
            Outcome::NotSaddle
        );
        // Too near the border for the window.
        assert_eq!(
            refine(&img, [2.0, 15.0], &params, &mut Vec::new()),
            Outcome::OutOfImage
        );
    }
}
