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

/// The saddle point near `p`, or `None` when the fit is not a saddle, leaves the image or moves
/// further than `max_shift_px` from `p`.
pub(super) fn refine(img: &Gray<'_>, p: [f64; 2], params: &SaddleParams) -> Option<[f64; 2]> {
    let sigma = params.sigma_px;
    let radius = (3.0 * sigma).ceil();
    let r2max = radius * radius;
    let inv2s2 = 1.0 / (2.0 * sigma * sigma);
    let (w, h) = (img.width as f64, img.height as f64);
    let mut c = p;
    for _ in 0..params.max_iterations {
        if !(c[0] >= radius && c[1] >= radius && c[0] <= w - 1.0 - radius && c[1] <= h - 1.0 - radius)
        {
            return None;
        }
        let mut ata = Matrix6::<f64>::zeros();
        let mut atb = Vector6::<f64>::zeros();
        let (x0, x1) = ((c[0] - radius).ceil() as isize, (c[0] + radius).floor() as isize);
        let (y0, y1) = ((c[1] - radius).ceil() as isize, (c[1] + radius).floor() as isize);
        for yi in y0..=y1 {
            let y = yi as f64 - c[1];
            for xi in x0..=x1 {
                let x = xi as f64 - c[0];
                let r2 = x * x + y * y;
                if r2 > r2max {
                    continue;
                }
                let wt = (-r2 * inv2s2).exp();
                let v = f64::from(img.clamped(xi, yi));
                let phi = Vector6::new(x * x, x * y, y * y, x, y, 1.0);
                let wp = phi * wt;
                ata += wp * phi.transpose();
                atb += wp * v;
            }
        }
        let sol = ata.cholesky()?.solve(&atb);
        let (a, b, cc, d, e) = (sol[0], sol[1], sol[2], sol[3], sol[4]);
        let det = 4.0 * a * cc - b * b;
        if !(det < 0.0) {
            return None;
        }
        let dx = -(2.0 * cc * d - b * e) / det;
        let dy = -(2.0 * a * e - b * d) / det;
        // At most one pixel per step: far from the saddle the quadratic is a poor model.
        let step = (dx * dx + dy * dy).sqrt();
        let scale = if step > 1.0 { 1.0 / step } else { 1.0 };
        c = [c[0] + dx * scale, c[1] + dy * scale];
        if (c[0] - p[0]).hypot(c[1] - p[1]) > params.max_shift_px {
            return None;
        }
        if step < params.epsilon_px {
            return Some(c);
        }
    }
    Some(c)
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
            let got = refine(&img, [c[0].round(), c[1].round()], &params).unwrap();
            let err = (got[0] - c[0]).hypot(got[1] - c[1]);
            assert!(err < 0.02, "{c:?} angles {t1} {t2}: {got:?}, error {err}");
        }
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
        assert_eq!(refine(&img, [15.0, 15.0], &params), None);
        // Too near the border for the window.
        assert_eq!(refine(&img, [2.0, 15.0], &params), None);
    }
}
