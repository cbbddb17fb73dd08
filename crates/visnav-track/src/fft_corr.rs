//! Cross-correlation through the discrete Fourier transform, for large templates.
//!
//! `corr(u, v) = sum_ij T(i, j) I(u + i, v + j)` is, for every placement at once, the inverse
//! transform of `F(I) conj(F(T))` over a grid at least as large as the window (circular
//! correlation does not wrap there, since `u + i` stays below the window's width). Both images
//! are zero-padded to sizes whose factors are 2, 3 and 5 (where the FFT is fastest), the
//! template's spectrum is kept while the template and the padded size stay the same, and only
//! the rows and columns the score map needs are transformed back: two 2-D transforms per
//! window instead of the `w h (W - w + 1)(H - h + 1)` products of the direct sum. OpenCV's
//! `matchTemplate` takes the same route (its `crossCorr`) for templates of this size. The
//! transforms are rustfft's (runtime-dispatched SIMD).

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

/// The smallest `n >= min` with no prime factor above 5.
fn smooth_size(min: usize) -> usize {
    let mut n = min.max(1);
    loop {
        let mut m = n;
        for p in [2, 3, 5] {
            while m.is_multiple_of(p) {
                m /= p;
            }
        }
        if m == 1 {
            return n;
        }
        n += 1;
    }
}

/// Reusable plans, buffers and the template's spectrum.
pub(crate) struct FftCorrelator {
    planner: FftPlanner<f32>,
    size: (usize, usize),
    row_fwd: Option<Arc<dyn Fft<f32>>>,
    row_inv: Option<Arc<dyn Fft<f32>>>,
    col_fwd: Option<Arc<dyn Fft<f32>>>,
    col_inv: Option<Arc<dyn Fft<f32>>>,
    /// The template's spectrum, transposed (columns contiguous), for `template_key`.
    template_spectrum: Vec<Complex<f32>>,
    template_key: Option<(u64, usize, usize)>,
    buf: Vec<Complex<f32>>,
    transposed: Vec<Complex<f32>>,
    scratch: Vec<Complex<f32>>,
}

impl std::fmt::Debug for FftCorrelator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FftCorrelator")
            .field("size", &self.size)
            .field("template_key", &self.template_key)
            .finish_non_exhaustive()
    }
}

impl Clone for FftCorrelator {
    /// The plans and the cached spectrum are shared or copied; the planner (a cache of plans
    /// only) starts afresh.
    fn clone(&self) -> Self {
        Self {
            planner: FftPlanner::new(),
            size: self.size,
            row_fwd: self.row_fwd.clone(),
            row_inv: self.row_inv.clone(),
            col_fwd: self.col_fwd.clone(),
            col_inv: self.col_inv.clone(),
            template_spectrum: self.template_spectrum.clone(),
            template_key: self.template_key,
            buf: Vec::new(),
            transposed: Vec::new(),
            scratch: Vec::new(),
        }
    }
}

impl Default for FftCorrelator {
    fn default() -> Self {
        Self {
            planner: FftPlanner::new(),
            size: (0, 0),
            row_fwd: None,
            row_inv: None,
            col_fwd: None,
            col_inv: None,
            template_spectrum: Vec::new(),
            template_key: None,
            buf: Vec::new(),
            transposed: Vec::new(),
            scratch: Vec::new(),
        }
    }
}

/// Estimated cost of the direct sum over the FFT route's, for choosing between them: the
/// direct kernel does about 2 products per cycle per lane group, the FFT about
/// `5 n log2 n` flops per transform; the constant was measured on the development machine
/// (`cargo bench -p visnav-track --bench ncc`), where 21x21 in 141x141 favours the FFT.
pub(crate) fn fft_is_faster(tw: usize, th: usize, ww: usize, wh: usize) -> bool {
    let (sw, sh) = (ww + 1 - tw, wh + 1 - th);
    let direct = (tw * th * sw * sh) as f64;
    let (n1, n2) = (smooth_size(ww) as f64, smooth_size(wh) as f64);
    let fft = 2.0 * n1 * n2 * (n1.log2() + n2.log2()) * FFT_WEIGHT;
    fft < direct
}

/// Weight of one FFT butterfly operation against one product of the direct kernel.
const FFT_WEIGHT: f64 = 6.0;

/// Which of the correlator's spectra a forward transform fills.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Spectrum {
    /// The template's, kept while the template does not change.
    Template,
    /// The search window's, made anew for every window.
    Window,
}

impl FftCorrelator {
    fn plan(&mut self, n1: usize, n2: usize) {
        if self.size == (n1, n2) && self.row_fwd.is_some() {
            return;
        }
        self.size = (n1, n2);
        self.row_fwd = Some(self.planner.plan_fft_forward(n1));
        self.row_inv = Some(self.planner.plan_fft_inverse(n1));
        self.col_fwd = Some(self.planner.plan_fft_forward(n2));
        self.col_inv = Some(self.planner.plan_fft_inverse(n2));
        self.template_key = None;
    }

    /// The 2-D forward transform of `rows` rows of `w` real values (zero-padded to the plan's
    /// size), left transposed in the spectrum `into` (column `c` at `[c * n2..]`).
    fn forward(&mut self, src: &[f32], w: usize, rows: usize, into: Spectrum) {
        let (n1, n2) = self.size;
        let (Some(row), Some(col)) = (self.row_fwd.clone(), self.col_fwd.clone()) else {
            return;
        };
        self.buf.clear();
        self.buf.resize(n1 * rows, Complex::default());
        for r in 0..rows {
            for (d, s) in self.buf[r * n1..r * n1 + w]
                .iter_mut()
                .zip(&src[r * w..r * w + w])
            {
                d.re = *s;
            }
        }
        let need = row
            .get_inplace_scratch_len()
            .max(col.get_inplace_scratch_len());
        self.scratch.resize(need, Complex::default());
        row.process_with_scratch(&mut self.buf, &mut self.scratch);
        let out = match into {
            Spectrum::Template => &mut self.template_spectrum,
            Spectrum::Window => &mut self.transposed,
        };
        out.clear();
        out.resize(n1 * n2, Complex::default());
        for r in 0..rows {
            for c in 0..n1 {
                out[c * n2 + r] = self.buf[r * n1 + c];
            }
        }
        col.process_with_scratch(out, &mut self.scratch);
    }

    /// `out[v * ow + u] = sum_ij tmpl[j * tw + i] win[(v + j) * ww + u + i]` for the
    /// `ow x oh` placements. `template_generation` changes whenever the template does.
    pub(crate) fn correlate(
        &mut self,
        win: &[f32],
        ww: usize,
        wh: usize,
        tmpl: &[f32],
        tw: usize,
        th: usize,
        template_generation: u64,
        out: &mut [f32],
        ow: usize,
        oh: usize,
    ) {
        let (n1, n2) = (smooth_size(ww), smooth_size(wh));
        self.plan(n1, n2);
        let key = (template_generation, n1, n2);
        if self.template_key != Some(key) {
            self.forward(tmpl, tw, th, Spectrum::Template);
            self.template_key = Some(key);
        }
        self.forward(win, ww, wh, Spectrum::Window);
        // F(I) conj(F(T)), only for the output columns' spectra after the column inverse.
        for (w, t) in self.transposed.iter_mut().zip(&self.template_spectrum) {
            *w *= t.conj();
        }
        let (Some(row_inv), Some(col_inv)) = (self.row_inv.clone(), self.col_inv.clone()) else {
            return;
        };
        // Inverse along the columns (all of them: every column mixes into the rows' inverse),
        // then back to rows, of which only the first `oh` are needed.
        col_inv.process_with_scratch(&mut self.transposed, &mut self.scratch);
        self.buf.clear();
        self.buf.resize(n1 * oh, Complex::default());
        for c in 0..n1 {
            for r in 0..oh {
                self.buf[r * n1 + c] = self.transposed[c * n2 + r];
            }
        }
        row_inv.process_with_scratch(&mut self.buf, &mut self.scratch);
        let scale = 1.0 / (n1 * n2) as f32;
        for v in 0..oh {
            for (o, b) in out[v * ow..v * ow + ow]
                .iter_mut()
                .zip(&self.buf[v * n1..v * n1 + ow])
            {
                *o = b.re * scale;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smooth_sizes() {
        assert_eq!(smooth_size(141), 144);
        assert_eq!(smooth_size(128), 128);
        assert_eq!(smooth_size(7), 8);
        assert_eq!(smooth_size(0), 1);
    }

    /// The FFT route against the plain sum on random data, odd sizes.
    #[test]
    fn matches_the_direct_sum() {
        let (ww, wh, tw, th) = (37, 29, 9, 7);
        let mut seed = 12345u64;
        let mut rnd = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed % 256) as f32
        };
        let win: Vec<f32> = (0..ww * wh).map(|_| rnd()).collect();
        let tmpl: Vec<f32> = (0..tw * th).map(|_| rnd() - 128.0).collect();
        let (ow, oh) = (ww - tw + 1, wh - th + 1);
        let mut fft = vec![0.0; ow * oh];
        let mut c = FftCorrelator::default();
        c.correlate(&win, ww, wh, &tmpl, tw, th, 1, &mut fft, ow, oh);
        // Twice, to exercise the cached template spectrum.
        c.correlate(&win, ww, wh, &tmpl, tw, th, 1, &mut fft, ow, oh);
        let mut worst: f32 = 0.0;
        for v in 0..oh {
            for u in 0..ow {
                let mut s = 0.0f64;
                for j in 0..th {
                    for i in 0..tw {
                        s += f64::from(tmpl[j * tw + i]) * f64::from(win[(v + j) * ww + u + i]);
                    }
                }
                worst = worst.max((fft[v * ow + u] - s as f32).abs());
            }
        }
        // Sums reach ~1e6; f32 transforms of 40x30 keep them to a few units in 1e7.
        assert!(worst < 0.5, "worst {worst}");
    }
}
