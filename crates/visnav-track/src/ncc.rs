//! Zero-mean normalized cross-correlation of a template over a search window, by brute force
//! or through the DFT.
//!
//! The score is OpenCV's `TM_CCOEFF_NORMED` (Lewis, "Fast normalized cross-correlation",
//! Vision Interface 1995): for the template `T` (`n = w * h` pixels) placed with its top-left
//! corner at `(u, v)` of the window `I`,
//!
//! ```text
//! R(u, v) = sum (T - mean T) (I - mean I) / sqrt(sum (T - mean T)^2 * sum (I - mean I)^2)
//! ```
//!
//! with the sums over the template's footprint. As Lewis does, the window's sums `sum I` and
//! `sum I^2` come from integral images (exact, [`IntegralImage`]), and since the centred
//! template sums to zero the numerator is `sum I * (T - mean T)`. The template is centred once
//! on the integer nearest its mean (so its values are small integers and the products exact);
//! the fraction left over is removed with `sum I`. The correlation kernel scores 16
//! neighbouring placements of two neighbouring rows at once, walking the template with `f32`
//! accumulators in registers, so that each window row it loads serves both rows; LLVM
//! vectorises it with the baseline SSE2 instruction set (`mulps` and `addps` on unaligned
//! loads). The normalisation runs over row slices of the integral tables and vectorises too.
//!
//! Where the direct sum would cost more than two 2-D DFTs (large templates, as the tracker's
//! 21x21), the correlation goes through the DFT instead (`fft_corr`, as OpenCV's `crossCorr`);
//! the normalisation is the same. Cost (`python3 tools/peer/peer_track.py`, one core of the
//! shared 2-core development machine): a 21x21 template over a 141x141 window (121x121
//! placements) takes 0.31 ms through the DFT, 0.53x OpenCV's `matchTemplate` in the same run;
//! the direct kernel took 0.53 ms there (1.4x OpenCV's; 0.82x built with `target-cpu=native`).
//! Integer `pmaddwd` kernels were tried and lost to the direct one under SSE2: LLVM split each
//! pair product into two masked multiplies.
//!
//! Like OpenCV, a window without contrast scores 0, and a ratio that rounding pushes just past
//! +-1 is clamped. Unlike OpenCV (which returns all ones), a flat template is an error
//! ([`TrackError::FlatTemplate`]): there is nothing to track.
//!
//! The MER visual target tracker (Kim, Ansar, Steele, Steinke, "Performance analysis and
//! validation of a stereo vision system", IEEE SMC 2005; Nesnas et al., CLARAty) locates the
//! designated rock with this score; [`NccPeak`] gives the sub-pixel maximum (a quadratic fit
//! over the 3x3 scores around it) and what it takes to call a match ambiguous: the best score
//! outside an exclusion radius and the peak's curvature.

use crate::error::{Result, TrackError};
use crate::fft_corr::{FftCorrelator, fft_is_faster};
use visnav_image::{ImageView, IntegralImage};

/// Positions scored together by the correlation kernel (four SSE2 registers of accumulators).
const BLOCK: usize = 16;

/// The best match in a score map and how distinct it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NccPeak {
    /// Column of the best score in the score map (the template's left column in the window).
    pub x: u32,
    /// Row of the best score in the score map.
    pub y: u32,
    /// Sub-pixel column of the maximum (quadratic fit over the 3x3 neighbourhood).
    pub sub_x: f64,
    /// Sub-pixel row of the maximum.
    pub sub_y: f64,
    /// The best score, in `[-1, 1]`.
    pub score: f32,
    /// The best local maximum (no higher score among its 8 neighbours) outside the exclusion
    /// box around the peak (`|dx| > radius_x` or `|dy| > radius_y`, pixels); `-1` when the map
    /// has none.
    pub second_score: f32,
    /// Position `(x, y)` of the second peak in the score map (the peak's own when there is
    /// none).
    pub second_xy: (u32, u32),
    /// Smaller principal curvature of the score surface at the peak (score per pixel squared,
    /// positive for a peak; 0 where the peak lies on the map's border and no fit is made).
    pub curvature: f64,
    /// True when the peak is on the border of the score map (the true maximum may lie outside
    /// the searched window).
    pub at_border: bool,
}

/// Brute-force normalized cross-correlation; owns every buffer, so repeated matching with
/// templates and windows of the same sizes allocates nothing.
#[derive(Debug, Clone, Default)]
pub struct NccMatcher {
    tw: usize,
    th: usize,
    /// Template minus the integer nearest its mean, row-major `tw * th`.
    tmpl: Vec<f32>,
    /// `mean T - m0`: what the integer centring left over.
    tmpl_residual_mean: f64,
    /// `sqrt(sum (T - mean T)^2)`.
    tmpl_norm: f64,
    window: Vec<f32>,
    ww: usize,
    wh: usize,
    integral: IntegralImage,
    scores: Vec<f32>,
    sw: usize,
    sh: usize,
    /// Bumped by every [`NccMatcher::set_template`], so the FFT route's cached spectrum
    /// follows the template.
    generation: u64,
    fft: FftCorrelator,
}

fn gray(view: &ImageView<'_, u8>) -> Result<()> {
    if view.channels() != 1 {
        return Err(TrackError::NotGray {
            channels: view.channels(),
        });
    }
    Ok(())
}

impl NccMatcher {
    /// A matcher without a template; call [`NccMatcher::set_template`].
    pub fn new() -> Self {
        Self::default()
    }

    /// Use `template` (grey) for the following matches.
    ///
    /// # Errors
    /// [`TrackError::NotGray`], [`TrackError::TemplateTooLarge`] for an empty template,
    /// [`TrackError::FlatTemplate`] for one without contrast.
    pub fn set_template(&mut self, template: &ImageView<'_, u8>) -> Result<()> {
        gray(template)?;
        let (w, h) = template.size();
        if w == 0 || h == 0 {
            return Err(TrackError::TemplateTooLarge {
                template: (w, h),
                image: (0, 0),
            });
        }
        let n = f64::from(w) * f64::from(h);
        let (mut sum, mut sum2) = (0u64, 0u64);
        for row in template.rows() {
            for &p in row {
                sum += u64::from(p);
                sum2 += u64::from(p) * u64::from(p);
            }
        }
        let mean = sum as f64 / n;
        let variance = (sum2 as f64 / n - mean * mean).max(0.0);
        if variance * n < 0.5 {
            return Err(TrackError::FlatTemplate {
                size: (w, h),
                variance,
            });
        }
        let m0 = mean.round();
        self.tw = w as usize;
        self.th = h as usize;
        self.tmpl.clear();
        for row in template.rows() {
            self.tmpl
                .extend(row.iter().map(|&p| f32::from(p) - m0 as f32));
        }
        self.tmpl_residual_mean = mean - m0;
        self.generation += 1;
        // sum (T - mean)^2 = sum T^2 - n mean^2, exactly from the integer sums.
        self.tmpl_norm = (sum2 as f64 - sum as f64 * mean).max(0.0).sqrt();
        Ok(())
    }

    /// Template size `(width, height)`; `(0, 0)` before [`NccMatcher::set_template`].
    pub fn template_size(&self) -> (u32, u32) {
        (self.tw as u32, self.th as u32)
    }

    /// Score every placement of the template inside `window` (grey). The score map is
    /// `(W - w + 1) x (H - h + 1)`, read with [`NccMatcher::scores`]; its `(0, 0)` is the
    /// template's top-left corner on the window's.
    ///
    /// # Errors
    /// [`TrackError::NotGray`]; [`TrackError::TemplateTooLarge`] if there is no template or it
    /// does not fit in the window.
    pub fn match_window(&mut self, window: &ImageView<'_, u8>) -> Result<()> {
        gray(window)?;
        let (ww, wh) = (window.width() as usize, window.height() as usize);
        if self.tw == 0 || self.tw > ww || self.th > wh {
            return Err(TrackError::TemplateTooLarge {
                template: self.template_size(),
                image: window.size(),
            });
        }
        self.integral.compute_with_squares(window)?;
        self.ww = ww;
        self.wh = wh;
        self.window.clear();
        for row in window.rows() {
            self.window.extend(row.iter().map(|&p| f32::from(p)));
        }
        self.sw = ww - self.tw + 1;
        self.sh = wh - self.th + 1;
        self.scores.resize(self.sw * self.sh, 0.0);
        if fft_is_faster(self.tw, self.th, ww, wh) {
            self.fft.correlate(
                &self.window,
                ww,
                wh,
                &self.tmpl,
                self.tw,
                self.th,
                self.generation,
                &mut self.scores,
                self.sw,
                self.sh,
            );
        } else {
            correlate(
                &self.window,
                ww,
                &self.tmpl,
                self.tw,
                self.th,
                &mut self.scores,
                self.sw,
                self.sh,
            );
        }
        self.normalize();
        Ok(())
    }

    /// Turn the raw correlations in `scores` into normalized scores, one row of placements
    /// at a time over row slices of the integral tables (so the loop vectorises).
    fn normalize(&mut self) {
        let n = (self.tw * self.th) as f64;
        let (tw, th, sw) = (self.tw, self.th, self.sw);
        let Some(sqsum) = self.integral.sqsum() else {
            return;
        };
        let sum = self.integral.sum();
        let stride = self.integral.stride();
        let (resid, tnorm) = (self.tmpl_residual_mean, self.tmpl_norm);
        for (v, out) in self.scores.chunks_exact_mut(sw).take(self.sh).enumerate() {
            let (top, bottom) = (v * stride, (v + th) * stride);
            let (Some(si), Some(sj), Some(sk), Some(sl)) = (
                sum.get(top..top + sw),
                sum.get(top + tw..top + tw + sw),
                sum.get(bottom..bottom + sw),
                sum.get(bottom + tw..bottom + tw + sw),
            ) else {
                continue;
            };
            let (Some(qi), Some(qj), Some(qk), Some(ql)) = (
                sqsum.get(top..top + sw),
                sqsum.get(top + tw..top + tw + sw),
                sqsum.get(bottom..bottom + sw),
                sqsum.get(bottom + tw..bottom + tw + sw),
            ) else {
                continue;
            };
            for u in 0..sw {
                let win_sum = f64::from(
                    sl[u]
                        .wrapping_sub(sk[u])
                        .wrapping_sub(sj[u])
                        .wrapping_add(si[u]),
                );
                let win_sum2 = ql[u] - qk[u] - qj[u] + qi[u];
                let num = f64::from(out[u]) - win_sum * resid;
                let var = (win_sum2 - win_sum * win_sum / n).max(0.0);
                out[u] = normalized(num, var.sqrt() * tnorm);
            }
        }
    }

    /// Size `(width, height)` of the last score map.
    pub fn scores_size(&self) -> (u32, u32) {
        (self.sw as u32, self.sh as u32)
    }

    /// The last score map, row-major, [`NccMatcher::scores_size`].
    pub fn scores(&self) -> &[f32] {
        &self.scores[..self.sw * self.sh]
    }

    /// Score at `(x, y)` of the last map.
    pub fn score_at(&self, x: u32, y: u32) -> Option<f32> {
        if x as usize >= self.sw || y as usize >= self.sh {
            return None;
        }
        self.scores.get(y as usize * self.sw + x as usize).copied()
    }

    /// The best score of the last map, refined to sub-pixel, with the best score outside the
    /// `exclusion_px = (radius_x, radius_y)` box around it; `None` for an empty map.
    pub fn peak(&self, exclusion_px: (u32, u32)) -> Option<NccPeak> {
        find_peak(self.scores(), self.sw, self.sh, exclusion_px)
    }
}

/// OpenCV's guard on the ratio (`templmatch.cpp`): rounding may push `|num|` a little past the
/// denominator (clamped to +-1); much past it, or no contrast, scores 0.
#[inline]
fn normalized(num: f64, den: f64) -> f32 {
    // Written with selects rather than branches so that it vectorises.
    let a = num.abs();
    let ratio = num / den;
    let clamped = if a < den * 1.125 { num.signum() } else { 0.0 };
    (if a < den { ratio } else { clamped }) as f32
}

/// `out[v][u] = sum_{r, c} tmpl[r][c] * win[v + r][u + c]` for the `ow x oh` placements.
///
/// Blocks of [`BLOCK`] neighbouring placements accumulate in registers while the kernel walks
/// the template; each step is a broadcast multiply-add over a contiguous run of the window row.
/// A last, overlapping block covers the columns that do not fill a block.
#[allow(clippy::too_many_arguments, reason = "a flat kernel over raw slices")]
fn correlate(
    win: &[f32],
    ws: usize,
    tmpl: &[f32],
    tw: usize,
    th: usize,
    out: &mut [f32],
    ow: usize,
    oh: usize,
) {
    if ow < BLOCK {
        correlate_plain(win, ws, tmpl, tw, th, out, ow, oh);
        return;
    }
    let mut v = 0;
    while v < oh {
        // Two output rows at once where two are left: each window row loaded serves both.
        let pair = v + 1 < oh;
        let mut u = 0;
        loop {
            let start = u.min(ow - BLOCK);
            let (acc0, acc1) = if pair {
                correlate_block_pair(win, ws, tmpl, tw, th, start, v)
            } else {
                (
                    correlate_block(win, ws, tmpl, tw, th, start, v),
                    [0.0; BLOCK],
                )
            };
            if let Some(dst) = out.get_mut(v * ow + start..v * ow + start + BLOCK) {
                dst.copy_from_slice(&acc0);
            }
            let second = (v + 1) * ow + start;
            if let (true, Some(dst)) = (pair, out.get_mut(second..second + BLOCK)) {
                dst.copy_from_slice(&acc1);
            }
            if start + BLOCK >= ow {
                break;
            }
            u += BLOCK;
        }
        v += if pair { 2 } else { 1 };
    }
}

/// The correlations of [`BLOCK`] placements in rows `v` and `v + 1`: window row `v + r`
/// meets template row `r` for the first and row `r - 1` for the second.
#[inline]
fn correlate_block_pair(
    win: &[f32],
    ws: usize,
    tmpl: &[f32],
    tw: usize,
    th: usize,
    u: usize,
    v: usize,
) -> ([f32; BLOCK], [f32; BLOCK]) {
    let mut acc0 = [0f32; BLOCK];
    let mut acc1 = [0f32; BLOCK];
    let row = |y: usize| {
        let start = y * ws + u;
        win.get(start..start + tw + BLOCK - 1)
    };
    let trow = |r: usize| tmpl.get(r * tw..(r + 1) * tw);
    // Window row v: template row 0 for the first output row only.
    if let (Some(w), Some(t)) = (row(v), trow(0)) {
        correlate_block_row(w, t, &mut acc0);
    }
    for r in 1..th {
        if let (Some(w), Some(t0), Some(t1)) = (row(v + r), trow(r), trow(r - 1)) {
            correlate_block_row2(w, t0, t1, &mut acc0, &mut acc1);
        }
    }
    // Window row v + th: the last template row for the second output row only.
    if let (Some(w), Some(t)) = (row(v + th), trow(th - 1)) {
        correlate_block_row(w, t, &mut acc1);
    }
    (acc0, acc1)
}

/// [`correlate_block_row`] for two template rows against one window row.
#[inline(never)]
fn correlate_block_row2(
    wrow: &[f32],
    trow0: &[f32],
    trow1: &[f32],
    acc0: &mut [f32; BLOCK],
    acc1: &mut [f32; BLOCK],
) {
    let (mut a0, mut a1) = (*acc0, *acc1);
    for (c, (&t0, &t1)) in trow0.iter().zip(trow1).enumerate() {
        let Some(s) = wrow.get(c..c + BLOCK) else {
            break;
        };
        let Ok(s) = <&[f32; BLOCK]>::try_from(s) else {
            break;
        };
        for i in 0..BLOCK {
            a0[i] += t0 * s[i];
            a1[i] += t1 * s[i];
        }
    }
    *acc0 = a0;
    *acc1 = a1;
}

/// The correlations of [`BLOCK`] placements `(u..u + BLOCK, v)`.
#[inline]
fn correlate_block(
    win: &[f32],
    ws: usize,
    tmpl: &[f32],
    tw: usize,
    th: usize,
    u: usize,
    v: usize,
) -> [f32; BLOCK] {
    let mut acc = [0f32; BLOCK];
    for (r, trow) in tmpl.chunks_exact(tw).take(th).enumerate() {
        let start = (v + r) * ws + u;
        let Some(wrow) = win.get(start..start + tw + BLOCK - 1) else {
            return acc;
        };
        correlate_block_row(wrow, trow, &mut acc);
    }
    acc
}

/// One template row's contribution to a block: for each tap, a broadcast multiply-add over
/// [`BLOCK`] contiguous window values. Out of line and on fixed-size arrays, so that the
/// accumulators stay in registers and LLVM emits packed `mulps`/`addps` on unaligned loads.
#[inline(never)]
fn correlate_block_row(wrow: &[f32], trow: &[f32], acc: &mut [f32; BLOCK]) {
    let mut a = *acc;
    for (c, &t) in trow.iter().enumerate() {
        let Some(s) = wrow.get(c..c + BLOCK) else {
            break;
        };
        let Ok(s) = <&[f32; BLOCK]>::try_from(s) else {
            break;
        };
        for i in 0..BLOCK {
            a[i] += t * s[i];
        }
    }
    *acc = a;
}

/// The plain version of [`correlate`]: one placement at a time.
#[allow(clippy::too_many_arguments, reason = "a flat kernel over raw slices")]
fn correlate_plain(
    win: &[f32],
    ws: usize,
    tmpl: &[f32],
    tw: usize,
    th: usize,
    out: &mut [f32],
    ow: usize,
    oh: usize,
) {
    for v in 0..oh {
        for u in 0..ow {
            let mut acc = 0f32;
            for (r, trow) in tmpl.chunks_exact(tw).take(th).enumerate() {
                let start = (v + r) * ws + u;
                if let Some(wrow) = win.get(start..start + tw) {
                    acc += trow.iter().zip(wrow).map(|(&t, &x)| t * x).sum::<f32>();
                }
            }
            if let Some(o) = out.get_mut(v * ow + u) {
                *o = acc;
            }
        }
    }
}

/// The score map of [`NccMatcher::match_window`] computed the plain way: per placement, the
/// means, the centred cross product and the variances in `f64`, with nothing shared between
/// placements. A reference for tests; returns the map and its `(width, height)`.
///
/// # Errors
/// As [`NccMatcher::set_template`] and [`NccMatcher::match_window`].
pub fn match_template_plain(
    window: &ImageView<'_, u8>,
    template: &ImageView<'_, u8>,
) -> Result<(Vec<f32>, (u32, u32))> {
    gray(window)?;
    gray(template)?;
    let (ww, wh) = window.size();
    let (tw, th) = template.size();
    if tw == 0 || th == 0 || tw > ww || th > wh {
        return Err(TrackError::TemplateTooLarge {
            template: (tw, th),
            image: (ww, wh),
        });
    }
    let t: Vec<f64> = template
        .rows()
        .flat_map(|r| r.iter().map(|&p| f64::from(p)))
        .collect();
    let w: Vec<f64> = window
        .rows()
        .flat_map(|r| r.iter().map(|&p| f64::from(p)))
        .collect();
    let n = t.len() as f64;
    let tmean = t.iter().sum::<f64>() / n;
    let tvar: f64 = t.iter().map(|&x| (x - tmean) * (x - tmean)).sum();
    if tvar < 0.5 {
        return Err(TrackError::FlatTemplate {
            size: (tw, th),
            variance: tvar / n,
        });
    }
    let (sw, sh) = ((ww - tw + 1) as usize, (wh - th + 1) as usize);
    let (tw, th, ww) = (tw as usize, th as usize, ww as usize);
    let at = |x: usize, y: usize| w.get(y * ww + x).copied().unwrap_or(0.0);
    let mut out = vec![0f32; sw * sh];
    for v in 0..sh {
        for u in 0..sw {
            let mut m = 0.0;
            for r in 0..th {
                for c in 0..tw {
                    m += at(u + c, v + r);
                }
            }
            m /= n;
            let (mut num, mut var) = (0.0, 0.0);
            for r in 0..th {
                for c in 0..tw {
                    let d = at(u + c, v + r) - m;
                    num += d * (t.get(r * tw + c).copied().unwrap_or(0.0) - tmean);
                    var += d * d;
                }
            }
            if let Some(o) = out.get_mut(v * sw + u) {
                *o = normalized(num, (var * tvar).sqrt());
            }
        }
    }
    Ok((out, (sw as u32, sh as u32)))
}

/// The maximum of a `w x h` score map, refined and qualified (see [`NccPeak`]).
pub fn find_peak(scores: &[f32], w: usize, h: usize, exclusion_px: (u32, u32)) -> Option<NccPeak> {
    let scores = scores.get(..w * h)?;
    let (mut best, mut bi) = (f32::NEG_INFINITY, None);
    for (i, &s) in scores.iter().enumerate() {
        if s > best {
            best = s;
            bi = Some(i);
        }
    }
    let bi = bi?;
    let (px, py) = (bi % w, bi / w);
    let (rx, ry) = (exclusion_px.0 as usize, exclusion_px.1 as usize);
    // The second peak is the best *local maximum* outside the exclusion box: the slope of the
    // main peak running out of the box is not a second candidate.
    let at32 = |x: usize, y: usize| scores.get(y * w + x).copied().unwrap_or(f32::NEG_INFINITY);
    let mut second = -1f32;
    let mut second_xy = (px as u32, py as u32);
    for (y, row) in scores.chunks_exact(w).enumerate() {
        let near_row = y.abs_diff(py) <= ry;
        for (x, &s) in row.iter().enumerate() {
            if s <= second || (near_row && x.abs_diff(px) <= rx) {
                continue;
            }
            let local_max = (y.saturating_sub(1)..=(y + 1).min(h - 1))
                .all(|yy| (x.saturating_sub(1)..=(x + 1).min(w - 1)).all(|xx| at32(xx, yy) <= s));
            if local_max {
                second = s;
                second_xy = (x as u32, y as u32);
            }
        }
    }
    let at = |x: usize, y: usize| f64::from(scores.get(y * w + x).copied().unwrap_or(0.0));
    let at_border = px == 0 || py == 0 || px + 1 >= w || py + 1 >= h;
    let (mut dx, mut dy, mut curvature) = (0.0, 0.0, 0.0);
    if !at_border {
        let f = |i: isize, j: isize| at((px as isize + i) as usize, (py as isize + j) as usize);
        let col = |i| f(i, -1) + f(i, 0) + f(i, 1);
        let row = |j| f(-1, j) + f(0, j) + f(1, j);
        // Least-squares quadratic a + b x + c y + d x^2 + e x y + g y^2 on the 3x3 grid.
        let gx = (col(1) - col(-1)) / 6.0;
        let gy = (row(1) - row(-1)) / 6.0;
        let hxx = (col(1) + col(-1) - 2.0 * col(0)) / 3.0;
        let hyy = (row(1) + row(-1) - 2.0 * row(0)) / 3.0;
        let hxy = (f(1, 1) + f(-1, -1) - f(1, -1) - f(-1, 1)) / 4.0;
        let det = hxx * hyy - hxy * hxy;
        // Principal curvatures of -H; the smaller says how sharp the peak is.
        let (tr, disc) = (-(hxx + hyy), ((hxx - hyy).powi(2) + 4.0 * hxy * hxy).sqrt());
        curvature = 0.5 * (tr - disc);
        let (ox, oy) = if hxx < 0.0 && det > 0.0 {
            (-(hyy * gx - hxy * gy) / det, -(-hxy * gx + hxx * gy) / det)
        } else {
            (f64::NAN, f64::NAN)
        };
        if ox.abs() <= 1.0 && oy.abs() <= 1.0 {
            (dx, dy) = (ox, oy);
        } else {
            // Not a proper 2-D maximum: a parabola along each axis through the centre row/column.
            let parabola = |m: f64, c: f64, p: f64| {
                let d = m - 2.0 * c + p;
                if d < 0.0 {
                    (0.5 * (m - p) / d).clamp(-0.5, 0.5)
                } else {
                    0.0
                }
            };
            dx = parabola(f(-1, 0), f(0, 0), f(1, 0));
            dy = parabola(f(0, -1), f(0, 0), f(0, 1));
        }
    }
    Some(NccPeak {
        x: px as u32,
        y: py as u32,
        sub_x: px as f64 + dx,
        sub_y: py as f64 + dy,
        score: best,
        second_score: second,
        second_xy,
        curvature,
        at_border,
    })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use visnav_image::Image;

    /// Uniform xorshift noise, `w x h`, from `seed` (the crate's unit tests' texture).
    pub(crate) fn texture(w: u32, h: u32, seed: u32) -> Image<u8> {
        let mut s = seed.wrapping_mul(2_654_435_761) | 1;
        let data = (0..w * h)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                (s >> 24) as u8
            })
            .collect();
        Image::from_vec(w, h, 1, data).unwrap()
    }

    #[test]
    fn kernel_matches_plain_kernel() {
        for (ww, wh, tw, th) in [
            (141, 141, 21, 21),
            (40, 30, 7, 9),
            (30, 20, 20, 5),
            (16, 16, 1, 1),
        ] {
            let win = texture(ww, wh, 3);
            let w: Vec<f32> = win
                .as_slice()
                .iter()
                .map(|&p| f32::from(p) - 100.0)
                .collect();
            let t: Vec<f32> = texture(tw, th, 5)
                .as_slice()
                .iter()
                .map(|&p| f32::from(p) - 128.0)
                .collect();
            let (ow, oh) = ((ww - tw + 1) as usize, (wh - th + 1) as usize);
            let mut fast = vec![0f32; ow * oh];
            let mut plain = vec![0f32; ow * oh];
            correlate(
                &w,
                ww as usize,
                &t,
                tw as usize,
                th as usize,
                &mut fast,
                ow,
                oh,
            );
            correlate_plain(
                &w,
                ww as usize,
                &t,
                tw as usize,
                th as usize,
                &mut plain,
                ow,
                oh,
            );
            for (a, b) in fast.iter().zip(&plain) {
                assert!((a - b).abs() <= 1e-6 * b.abs().max(1e4), "{a} vs {b}");
            }
        }
    }

    #[test]
    fn scores_match_plain_definition() {
        let win = texture(141, 141, 7);
        let tmpl = win.view().roi(50, 60, 21, 21).unwrap().to_image();
        let mut m = NccMatcher::new();
        m.set_template(&tmpl.view()).unwrap();
        m.match_window(&win.view()).unwrap();
        let (plain, size) = match_template_plain(&win.view(), &tmpl.view()).unwrap();
        assert_eq!(size, m.scores_size());
        let worst = m
            .scores()
            .iter()
            .zip(&plain)
            .map(|(a, b)| (a - b).abs())
            .fold(0f32, f32::max);
        assert!(worst <= 1e-5, "worst difference {worst}");
        let p = m.peak((3, 3)).unwrap();
        assert_eq!((p.x, p.y), (50, 60));
        assert!((p.score - 1.0).abs() < 1e-6);
        assert!(p.second_score < 0.5);
        assert!(p.curvature > 0.0);
    }

    #[test]
    fn flat_template_and_bad_sizes_are_errors() {
        let flat = Image::from_vec(5, 5, 1, vec![9u8; 25]).unwrap();
        let mut m = NccMatcher::new();
        assert!(matches!(
            m.set_template(&flat.view()),
            Err(TrackError::FlatTemplate { .. })
        ));
        assert!(m.match_window(&flat.view()).is_err());
        let t = texture(9, 9, 1);
        m.set_template(&t.view()).unwrap();
        assert!(matches!(
            m.match_window(&flat.view()),
            Err(TrackError::TemplateTooLarge { .. })
        ));
        // A flat window scores 0 everywhere.
        let big = Image::from_vec(20, 20, 1, vec![3u8; 400]).unwrap();
        m.match_window(&big.view()).unwrap();
        assert!(m.scores().iter().all(|&s| s == 0.0));
    }

    #[test]
    fn subpixel_peak_of_a_quadratic() {
        let (w, h) = (9, 7);
        let (cx, cy) = (4.3, 2.8);
        let s: Vec<f32> = (0..w * h)
            .map(|i| {
                let (x, y) = ((i % w) as f64, (i / w) as f64);
                (1.0 - 0.05 * (x - cx).powi(2) - 0.02 * (y - cy).powi(2)) as f32
            })
            .collect();
        let p = find_peak(&s, w, h, (1, 1)).unwrap();
        assert!(
            (p.sub_x - cx).abs() < 1e-5 && (p.sub_y - cy).abs() < 1e-5,
            "{p:?}"
        );
        assert!((p.curvature - 0.04).abs() < 1e-5);
    }
}
