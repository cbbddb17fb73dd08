//! OpenCV's `cornerSubPix`, step for step, for parity: the corner is the point that every
//! gradient in a Gaussian-weighted window is orthogonal to (Foerstner and Guelch 1987), solved by
//! `sum w g g^T (q - p) = 0` in closed form and iterated.
//!
//! What OpenCV 5.1 does and this copies: the window is `(2 win + 1)^2` pixels read by
//! `getRectSubPix` (bilinear, single-precision weights) around the current estimate, one pixel
//! wider for central-difference gradients; the weight is `exp(-(x/win)^2) exp(-(y/win)^2)` with
//! an optional zero zone; the update is the 2x2 solve in double precision, the estimate kept in
//! single precision; the loop stops after `max_iterations` (at most 100) or when a step's
//! squared length is at most `epsilon^2`, or when the estimate leaves the image; a result more
//! than `win` from the start in either coordinate reverts to the start.

use super::gray::Gray;

/// Parameters (validated in [`super::SubPixConfig::validate`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct SubPixParams {
    pub win: [usize; 2],
    pub zero_zone: Option<[usize; 2]>,
    pub max_iterations: u32,
    pub epsilon_px: f64,
}

/// The Gaussian window of `cornerSubPix` into `m`, row-major `(2 win_y + 1) x (2 win_x + 1)`.
pub(super) fn mask_into(params: &SubPixParams, m: &mut Vec<f32>) {
    let [wx, wy] = params.win;
    let (ww, wh) = (2 * wx + 1, 2 * wy + 1);
    m.clear();
    m.resize(ww * wh, 0.0);
    for i in 0..wh {
        let y = (i as f32 - wy as f32) / wy as f32;
        let vy = (-y * y).exp();
        for j in 0..ww {
            let x = (j as f32 - wx as f32) / wx as f32;
            m[i * ww + j] = vy * (-x * x).exp();
        }
    }
    if let Some([zx, zy]) = params.zero_zone
        && 2 * zx + 1 < ww
        && 2 * zy + 1 < wh
    {
        for i in wy - zy..=wy + zy {
            for j in wx - zx..=wx + zx {
                m[i * ww + j] = 0.0;
            }
        }
    }
}

/// `getRectSubPix` into `patch` (`pw x ph`) centred on `c`, replicated border. Inside the image
/// this is OpenCV's `getRectSubPix_8u32f` to the operation (single precision, the horizontal
/// weight floored at 1e-4 and the left tap carried as `t (1 - a) / a`), so that the iteration
/// stops where OpenCV's does; at the border, plain bilinear taps on clamped pixels.
fn rect_sub_pix(img: &Gray<'_>, c: [f32; 2], pw: usize, ph: usize, patch: &mut Vec<f32>) {
    // A non-finite or absurd estimate reads the replicated border, not an overflow.
    let c = c.map(|v| {
        if v.is_finite() {
            v.clamp(-1.0e6, 1.0e6)
        } else {
            0.0
        }
    });
    let ox = c[0] - (pw as f32 - 1.0) * 0.5;
    let oy = c[1] - (ph as f32 - 1.0) * 0.5;
    let (fx, fy) = (ox.floor(), oy.floor());
    let (ix, iy) = (fx as isize, fy as isize);
    patch.clear();
    let inside =
        ix >= 0 && iy >= 0 && ((ix as usize) + pw) < img.width && ((iy as usize) + ph) < img.height;
    if inside {
        let a = (ox - fx).max(1e-4);
        let b = oy - fy;
        let a12 = a * (1.0 - b);
        let a22 = a * b;
        let (b1, b2) = (1.0 - b, b);
        let s = (1.0 - f64::from(a)) / f64::from(a);
        for i in 0..ph {
            let r0 = (iy as usize + i) * img.width + ix as usize;
            let (Some(top), Some(bot)) = (
                img.data.get(r0..r0 + pw + 1),
                img.data.get(r0 + img.width..r0 + img.width + pw + 1),
            ) else {
                patch.resize(patch.len() + pw, 0.0);
                continue;
            };
            let mut prev = (1.0 - a) * (b1 * f32::from(top[0]) + b2 * f32::from(bot[0]));
            for j in 0..pw {
                let t = a12 * f32::from(top[j + 1]) + a22 * f32::from(bot[j + 1]);
                patch.push(prev + t);
                prev = (f64::from(t) * s) as f32;
            }
        }
        return;
    }
    let (a, b) = (ox - fx, oy - fy);
    let a11 = (1.0 - a) * (1.0 - b);
    let a12 = a * (1.0 - b);
    let a21 = (1.0 - a) * b;
    let a22 = a * b;
    for i in 0..ph {
        let y = iy + i as isize;
        for j in 0..pw {
            let x = ix + j as isize;
            patch.push(
                img.clamped(x, y) * a11
                    + img.clamped(x + 1, y) * a12
                    + img.clamped(x, y + 1) * a21
                    + img.clamped(x + 1, y + 1) * a22,
            );
        }
    }
}

/// One corner refined from `start`; `patch` is scratch.
pub(super) fn refine(
    img: &Gray<'_>,
    mask: &[f32],
    params: &SubPixParams,
    start: [f32; 2],
    patch: &mut Vec<f32>,
) -> [f32; 2] {
    let [wx, wy] = params.win;
    let (ww, wh) = (2 * wx + 1, 2 * wy + 1);
    let (pw, ph) = (ww + 2, wh + 2);
    let max_iters = params.max_iterations.clamp(1, 100);
    let eps2 = params.epsilon_px.max(0.0).powi(2);
    let mut ci = start;
    let mut iter = 0;
    loop {
        rect_sub_pix(img, ci, pw, ph, patch);
        if patch.len() != pw * ph || mask.len() != ww * wh {
            break;
        }
        let (mut a, mut b, mut c, mut bb1, mut bb2) = (0.0f64, 0.0, 0.0, 0.0, 0.0);
        for i in 0..wh {
            let py = i as f64 - wy as f64;
            let row = (i + 1) * pw;
            for j in 0..ww {
                let m = f64::from(mask[i * ww + j]);
                let k = row + j + 1;
                let tgx = f64::from(patch[k + 1] - patch[k - 1]);
                let tgy = f64::from(patch[k + pw] - patch[k - pw]);
                let gxx = tgx * tgx * m;
                let gxy = tgx * tgy * m;
                let gyy = tgy * tgy * m;
                let px = j as f64 - wx as f64;
                a += gxx;
                b += gxy;
                c += gyy;
                bb1 += gxx * px + gxy * py;
                bb2 += gxy * px + gyy * py;
            }
        }
        let det = a * c - b * b;
        if det.abs() <= f64::EPSILON * f64::EPSILON {
            break;
        }
        let scale = 1.0 / det;
        let next = [
            (f64::from(ci[0]) + c * scale * bb1 - b * scale * bb2) as f32,
            (f64::from(ci[1]) - b * scale * bb1 + a * scale * bb2) as f32,
        ];
        let err = f64::from(
            (next[0] - ci[0]) * (next[0] - ci[0]) + (next[1] - ci[1]) * (next[1] - ci[1]),
        );
        ci = next;
        if ci[0] < 0.0 || ci[0] >= img.width as f32 || ci[1] < 0.0 || ci[1] >= img.height as f32 {
            break;
        }
        iter += 1;
        if !(iter < max_iters && err > eps2) {
            break;
        }
    }
    if !((ci[0] - start[0]).abs() <= wx as f32 && (ci[1] - start[1]).abs() <= wy as f32) {
        ci = start;
    }
    ci
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `getRectSubPix` against plain bilinear sampling ([`Gray::bilinear`]): equal up to
    /// OpenCV's floor of 1e-4 on the horizontal weight (at most 1e-4 x 255 grey levels).
    #[test]
    fn rect_sub_pix_matches_bilinear_sampling() {
        let (w, h) = (30usize, 20usize);
        let data: Vec<u8> = (0..w * h).map(|i| ((i * 37) % 251) as u8).collect();
        let img = Gray {
            data: &data,
            width: w,
            height: h,
        };
        let mut patch = Vec::new();
        for c in [[10.3f32, 9.8], [14.0, 10.0], [2.2, 3.7], [27.9, 18.6]] {
            rect_sub_pix(&img, c, 7, 5, &mut patch);
            for i in 0..5 {
                for j in 0..7 {
                    let want = img.bilinear(c[0] - 3.0 + j as f32, c[1] - 2.0 + i as f32);
                    let got = patch[i * 7 + j];
                    assert!(
                        (got - want).abs() < 0.03,
                        "{c:?} ({j},{i}): {got} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn mask_is_gaussian_with_zero_zone() {
        let p = SubPixParams {
            win: [2, 1],
            zero_zone: Some([0, 0]),
            max_iterations: 10,
            epsilon_px: 0.01,
        };
        let mut m = Vec::new();
        mask_into(&p, &mut m);
        assert_eq!(m.len(), 15);
        assert_eq!(m[7], 0.0);
        assert!((m[0] - (-1.0f32).exp() * (-1.0f32).exp()).abs() < 1e-6);
        assert!((m[5] - (-1.0f32).exp()).abs() < 1e-6);
    }
}
