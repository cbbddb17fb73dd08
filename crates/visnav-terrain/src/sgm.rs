//! Dense stereo by semi-global matching (Hirschmüller, "Stereo processing by semiglobal
//! matching and mutual information", IEEE TPAMI 30(2), 2008) on a rectified 8-bit pair.
//!
//! - Matching cost: the Hamming distance between census transforms (Zabih and Woodfill,
//!   "Non-parametric local transforms for computing visual correspondence", ECCV 1994) of a
//!   5x5 or 7x7 window, which Hirschmüller and Scharstein found the most robust cost under
//!   radiometric differences ("Evaluation of stereo matching costs on images with radiometric
//!   differences", TPAMI 31(9), 2009). Windows are clamped at the image border.
//! - Aggregation along 8 (or 4) straight paths, Hirschmüller's eq. (13):
//!   `L_r(p, d) = C(p, d) + min(L_r(p - r, d), L_r(p - r, d +- 1) + P1,
//!   min_i L_r(p - r, i) + P2) - min_k L_r(p - r, k)`, summed over the paths. `P2` may be
//!   adapted to the intensity step along the path (Hirschmüller's `P2 = P2' / |I_p - I_{p-r}|`,
//!   here `P2' / (1 + |dI| / gamma)` so it stays finite, and never below `P1 + 1`).
//! - Winner-take-all with a parabola through the three sums around the minimum for the
//!   sub-pixel disparity, a uniqueness ratio (as OpenCV's `StereoSGBM`), and a left-right
//!   consistency check against the right image's disparities taken from the same sums
//!   (Hirschmüller's section 3.4).
//!
//! Disparity is `u_left - u_right` in pixels (OpenCV's convention); invalid pixels are NaN.
//! [`Sgm`] holds every buffer (the cost volume and the path sums, `width * height *
//! num_disparities` bytes and twice that) and reuses them for each frame.
//!
//! Cost: one thread, no SIMD intrinsics; `cargo bench -p visnav-terrain --bench sgm` measured
//! 0.48-0.51 s for a 480 x 640 pair over 208 disparities with 8 paths (a shared 2-core
//! development machine), with about 192 MB of buffers.

use crate::TerrainError;
use serde::{Deserialize, Serialize};
use visnav_image::Image;

/// Which aggregation paths.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SgmPaths {
    /// Horizontal and vertical (4 paths): half the work, more streaking.
    Four,
    /// Horizontal, vertical and diagonal (8 paths), as Hirschmüller recommends.
    Eight,
}

/// Semi-global matching settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SgmConfig {
    /// Smallest disparity searched, pixels.
    pub min_disparity: u32,
    /// Number of disparities searched (`min_disparity .. min_disparity + num_disparities`).
    pub num_disparities: u32,
    /// Census window half-size in samples: 2 (5x5, 24 bits) or 3 (7x7, 48 bits).
    pub census_radius: u32,
    /// Spacing of the census samples, pixels (1: dense; 2: a sparse window twice as wide for
    /// the same bits, for weakly textured, magnified surfaces).
    pub census_stride: u32,
    /// Half-size of a box filter applied to both images before the census (0: none); it
    /// averages sensor noise away where the texture is smoother than the pixel grid.
    pub smooth_radius: u32,
    /// Penalty for a disparity change of one pixel between neighbours, in census bits.
    pub p1: u16,
    /// Penalty for a larger disparity change, in census bits (`> p1`).
    pub p2: u16,
    /// Intensity step (grey levels) that halves `p2` along a path; 0 keeps `p2` constant.
    pub p2_gamma: f32,
    /// Aggregation paths.
    pub paths: SgmPaths,
    /// The best sum must be below `1 - uniqueness_ratio` times every sum more than one
    /// disparity away (OpenCV's `uniquenessRatio / 100`); 0 disables the test.
    pub uniqueness_ratio: f32,
    /// Largest left-right disagreement kept, pixels; negative disables the check.
    pub lr_max_diff_px: f32,
}

impl Default for SgmConfig {
    /// 128 disparities from 0, 7x7 census, 8 paths, `P1 = 7`, `P2 = 86` adapted with
    /// `gamma = 16`, 5 % uniqueness, 1 px left-right agreement.
    fn default() -> Self {
        Self {
            min_disparity: 0,
            num_disparities: 128,
            census_radius: 3,
            census_stride: 1,
            smooth_radius: 0,
            p1: 7,
            p2: 86,
            p2_gamma: 16.0,
            paths: SgmPaths::Eight,
            uniqueness_ratio: 0.05,
            lr_max_diff_px: 1.0,
        }
    }
}

/// The most disparities searched.
pub const MAX_DISPARITIES: u32 = 1024;

impl SgmConfig {
    /// Checks the invariants: 2 to [`MAX_DISPARITIES`] disparities, census radius 2 or 3,
    /// `0 < p1 < p2 <= 1000`, finite non-negative `p2_gamma`, uniqueness in `[0, 1)`, finite
    /// left-right tolerance.
    pub fn validate(&self) -> Result<(), TerrainError> {
        let bad = |what, why| Err(TerrainError::Invalid { what, why });
        if !(2..=MAX_DISPARITIES).contains(&self.num_disparities) {
            return bad("num_disparities", "must be in 2..=1024");
        }
        if self.min_disparity > 1 << 16 {
            return bad("min_disparity", "must be at most 65536");
        }
        if !(2..=3).contains(&self.census_radius) {
            return bad("census_radius", "must be 2 (5x5) or 3 (7x7)");
        }
        if !(1..=4).contains(&self.census_stride) {
            return bad("census_stride", "must be in 1..=4");
        }
        if self.smooth_radius > 8 {
            return bad("smooth_radius", "must be at most 8");
        }
        if !(self.p1 > 0 && self.p1 < self.p2 && self.p2 <= 1000) {
            return bad("p1/p2", "need 0 < p1 < p2 <= 1000");
        }
        if !(self.p2_gamma.is_finite() && self.p2_gamma >= 0.0) {
            return bad("p2_gamma", "must be finite and non-negative");
        }
        if !(self.uniqueness_ratio >= 0.0 && self.uniqueness_ratio < 1.0) {
            return bad("uniqueness_ratio", "must be in [0, 1)");
        }
        if !self.lr_max_diff_px.is_finite() {
            return bad("lr_max_diff_px", "must be finite");
        }
        Ok(())
    }

    /// A validated configuration: the defaults with this disparity range.
    pub fn with_range(min_disparity: u32, num_disparities: u32) -> Result<Self, TerrainError> {
        let c = Self {
            min_disparity,
            num_disparities,
            ..Self::default()
        };
        c.validate()?;
        Ok(c)
    }

    /// For weakly textured ground seen close up (the simulated regolith of the lander scenario,
    /// where 1 cm texels span several pixels): a 3-pixel box prefilter and a sparse 7x7 census
    /// over 19x19 pixels (stride 3), `P1 = 10`, `P2 = 120`, with this disparity range. Measured
    /// on that ground (`tests/sgm_lander.rs`): median error 0.57 px where the dense census has
    /// 1.2 px.
    pub fn sparse_census(min_disparity: u32, num_disparities: u32) -> Result<Self, TerrainError> {
        let c = Self {
            census_stride: 3,
            smooth_radius: 3,
            p1: 10,
            p2: 120,
            ..Self::with_range(min_disparity, num_disparities)?
        };
        c.validate()?;
        Ok(c)
    }
}

/// What one frame's matching found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct SgmStats {
    /// Pixels with a disparity.
    pub valid_px: usize,
    /// Pixels whose search range lies off the right image (left border).
    pub out_of_range_px: usize,
    /// Pixels rejected by the uniqueness test.
    pub ambiguous_px: usize,
    /// Pixels rejected by the left-right check (occlusions, mismatches).
    pub inconsistent_px: usize,
}

/// Semi-global matcher for one image size and configuration; buffers are allocated once.
#[derive(Debug, Clone)]
pub struct Sgm {
    config: SgmConfig,
    width: usize,
    height: usize,
    smoothed: Vec<u8>,
    box_rows: Vec<u32>,
    census_left: Vec<u64>,
    census_right: Vec<u64>,
    /// `C(x, y, d)`, index `(y * width + x) * D + k` with `d = min_disparity + k`.
    cost: Vec<u8>,
    /// Sum over the paths of `L_r(x, y, d)`, same layout.
    sum: Vec<u16>,
    /// Per path (prev-in-row, prev-row at x-1, x, x+1 in scan order): previous and current
    /// row of `L_r`, `width * D` each, and their per-pixel minima.
    rows_prev: [Vec<u16>; 3],
    rows_cur: [Vec<u16>; 3],
    mins_prev: [Vec<u16>; 3],
    mins_cur: [Vec<u16>; 3],
    along_row: Vec<u16>,
    scratch: Vec<u16>,
    right_disparity: Vec<u16>,
}

/// Saturating cap of `L_r`: each is at most `C_max + P2 <= 48 + 1000`, and 8 of them sum below
/// `u16::MAX`.
const INVALID_COST: u8 = 64;

impl Sgm {
    /// A matcher for `width x height` pairs.
    pub fn new(config: SgmConfig, width: u32, height: u32) -> Result<Self, TerrainError> {
        config.validate()?;
        if width < 2 || height < 2 {
            return Err(TerrainError::Invalid {
                what: "image size",
                why: "must be at least 2x2",
            });
        }
        let (w, h) = (width as usize, height as usize);
        let d = config.num_disparities as usize;
        let volume = w
            .checked_mul(h)
            .and_then(|n| n.checked_mul(d))
            .filter(|&n| n <= 1 << 31)
            .ok_or(TerrainError::Invalid {
                what: "image size",
                why: "cost volume over 2^31 entries",
            })?;
        let row = w * d;
        Ok(Self {
            config,
            width: w,
            height: h,
            smoothed: vec![0; w * h],
            box_rows: vec![0; w * h],
            census_left: vec![0; w * h],
            census_right: vec![0; w * h],
            cost: vec![0; volume],
            sum: vec![0; volume],
            rows_prev: std::array::from_fn(|_| vec![0; row]),
            rows_cur: std::array::from_fn(|_| vec![0; row]),
            mins_prev: std::array::from_fn(|_| vec![0; w]),
            mins_cur: std::array::from_fn(|_| vec![0; w]),
            along_row: vec![0; d],
            scratch: vec![0; d],
            right_disparity: vec![0; w],
        })
    }

    /// The configuration.
    pub fn config(&self) -> &SgmConfig {
        &self.config
    }

    /// Image size the matcher was built for, pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.width as u32, self.height as u32)
    }

    /// Matches a rectified pair and writes the left image's disparity (pixels, NaN where
    /// invalid) into `disparity`, which is resized to the pair's size if needed.
    ///
    /// # Errors
    /// [`TerrainError::SizeMismatch`] if an image is not the matcher's size or not one channel.
    pub fn compute(
        &mut self,
        left: &Image<u8>,
        right: &Image<u8>,
        disparity: &mut Image<f32>,
    ) -> Result<SgmStats, TerrainError> {
        for (what, img) in [("left image", left), ("right image", right)] {
            if img.width() as usize != self.width
                || img.height() as usize != self.height
                || img.channels() != 1
            {
                return Err(TerrainError::SizeMismatch {
                    what,
                    expected_w: self.width,
                    expected_h: self.height,
                    got_w: img.width() as usize,
                    got_h: img.height() as usize,
                });
            }
        }
        if disparity.size() != (self.width as u32, self.height as u32) || disparity.channels() != 1
        {
            disparity
                .reshape(self.width as u32, self.height as u32, 1)
                .map_err(|_| TerrainError::Invalid {
                    what: "disparity image",
                    why: "cannot be resized",
                })?;
        }
        let (r, stride) = (
            self.config.census_radius as usize,
            self.config.census_stride as usize,
        );
        let sr = self.config.smooth_radius as usize;
        let (w, h) = (self.width, self.height);
        for (src, dst) in [
            (left.as_slice(), &mut self.census_left),
            (right.as_slice(), &mut self.census_right),
        ] {
            if sr > 0 {
                box_filter(src, w, h, sr, &mut self.box_rows, &mut self.smoothed);
                census(&self.smoothed, w, h, r, stride, dst);
            } else {
                census(src, w, h, r, stride, dst);
            }
        }
        self.matching_cost();
        self.sum.fill(0);
        let paths = self.config.paths;
        self.aggregate(left.as_slice(), false, paths);
        self.aggregate(left.as_slice(), true, paths);
        Ok(self.select(disparity.as_mut_slice()))
    }

    fn matching_cost(&mut self) {
        let (w, d) = (self.width, self.config.num_disparities as usize);
        let dmin = self.config.min_disparity as usize;
        for ((cost_row, cl_row), cr_row) in self
            .cost
            .chunks_exact_mut(w * d)
            .zip(self.census_left.chunks_exact(w))
            .zip(self.census_right.chunks_exact(w))
        {
            for (x, (costs, &cl)) in cost_row.chunks_exact_mut(d).zip(cl_row).enumerate() {
                for (k, c) in costs.iter_mut().enumerate() {
                    *c = match x.checked_sub(dmin + k).and_then(|xr| cr_row.get(xr)) {
                        Some(&cr) => (cl ^ cr).count_ones() as u8,
                        None => INVALID_COST,
                    };
                }
            }
        }
    }

    /// One sweep over the image: forward (top to bottom, left to right) or backward, with the
    /// paths whose predecessor has already been visited: along the row, and from the previous
    /// row at x - 1, x and x + 1 (8 paths), or only along the row and from x (4 paths).
    fn aggregate(&mut self, image: &[u8], backward: bool, paths: SgmPaths) {
        let (w, h) = (self.width, self.height);
        let d = self.config.num_disparities as usize;
        let (p1, p2) = (self.config.p1, self.config.p2);
        let gamma = self.config.p2_gamma;
        let p2_for = |a: u8, b: u8| -> u16 {
            if gamma > 0.0 {
                let step = f32::from(a.abs_diff(b));
                ((f32::from(p2) / (1.0 + step / gamma)) as u16).max(p1 + 1)
            } else {
                p2
            }
        };
        // Which previous-row offsets (in image x) the sweep uses: path slot s takes x + dx[s].
        let offsets: &[(usize, isize)] = match paths {
            SgmPaths::Eight => &[(0, -1), (1, 0), (2, 1)],
            SgmPaths::Four => &[(1, 0)],
        };
        for step in 0..h {
            let y = if backward { h - 1 - step } else { step };
            let prev_y = if backward { y + 1 } else { y.wrapping_sub(1) };
            let has_prev_row = step > 0;
            for xs in 0..w {
                let x = if backward { w - 1 - xs } else { xs };
                let pix = y * w + x;
                let cost = &self.cost[pix * d..(pix + 1) * d];
                let sum = &mut self.sum[pix * d..(pix + 1) * d];
                let intensity = image[pix];
                // Along the row.
                if xs == 0 {
                    for ((l, s), &c) in self.along_row.iter_mut().zip(sum.iter_mut()).zip(cost) {
                        *l = u16::from(c);
                        *s += u16::from(c);
                    }
                } else {
                    let prev_x = if backward { x + 1 } else { x - 1 };
                    let p2e = p2_for(intensity, image[y * w + prev_x]);
                    self.scratch.copy_from_slice(&self.along_row);
                    path_step(cost, &self.scratch, p1, p2e, &mut self.along_row);
                    for (s, &l) in sum.iter_mut().zip(&self.along_row) {
                        *s += l;
                    }
                }
                // From the previous row.
                for &(slot, dx) in offsets {
                    // In scan order, "x - 1" of a backward sweep is image x + 1.
                    let sx = if backward { -dx } else { dx };
                    let src_x = x.checked_add_signed(sx).filter(|&v| v < w);
                    let out = &mut self.rows_cur[slot][x * d..(x + 1) * d];
                    let min = match (has_prev_row, src_x) {
                        (true, Some(px)) => {
                            let prev = &self.rows_prev[slot][px * d..(px + 1) * d];
                            let p2e = p2_for(intensity, image[prev_y * w + px]);
                            path_step_min(cost, prev, self.mins_prev[slot][px], p1, p2e, out)
                        }
                        _ => {
                            for (o, &c) in out.iter_mut().zip(cost) {
                                *o = u16::from(c);
                            }
                            cost.iter().copied().min().map_or(0, u16::from)
                        }
                    };
                    self.mins_cur[slot][x] = min;
                    for (s, &l) in sum.iter_mut().zip(out.iter()) {
                        *s += l;
                    }
                }
            }
            for &(slot, _) in offsets {
                std::mem::swap(&mut self.rows_prev[slot], &mut self.rows_cur[slot]);
                std::mem::swap(&mut self.mins_prev[slot], &mut self.mins_cur[slot]);
            }
        }
    }

    /// Winner-take-all, sub-pixel, uniqueness and left-right check.
    fn select(&mut self, out: &mut [f32]) -> SgmStats {
        let (w, d) = (self.width, self.config.num_disparities as usize);
        let dmin = self.config.min_disparity as usize;
        let uniq = 1.0 - self.config.uniqueness_ratio;
        let lr = self.config.lr_max_diff_px;
        let mut stats = SgmStats::default();
        for (y, out_row) in out.chunks_exact_mut(w).enumerate() {
            let sum_row = &self.sum[y * w * d..(y + 1) * w * d];
            // Right disparities from the same sums: for right pixel xr, the best k over the
            // left pixels xr + dmin + k.
            for (xr, rd) in self.right_disparity.iter_mut().enumerate() {
                let mut best = (u16::MAX, 0usize);
                for k in 0..d {
                    let xl = xr + dmin + k;
                    if xl >= w {
                        break;
                    }
                    let s = sum_row[xl * d + k];
                    if s < best.0 {
                        best = (s, k);
                    }
                }
                *rd = if best.0 == u16::MAX {
                    u16::MAX
                } else {
                    best.1 as u16
                };
            }
            for (x, o) in out_row.iter_mut().enumerate() {
                *o = f32::NAN;
                if x < dmin {
                    stats.out_of_range_px += 1;
                    continue;
                }
                let kmax = (x - dmin + 1).min(d);
                let sums = &sum_row[x * d..x * d + kmax];
                let Some((kbest, &sbest)) = sums.iter().enumerate().min_by_key(|&(_, s)| *s) else {
                    stats.out_of_range_px += 1;
                    continue;
                };
                if uniq < 1.0 {
                    let threshold = f32::from(sbest);
                    let ambiguous = sums
                        .iter()
                        .enumerate()
                        .any(|(k, &s)| k.abs_diff(kbest) > 1 && f32::from(s) * uniq < threshold);
                    if ambiguous {
                        stats.ambiguous_px += 1;
                        continue;
                    }
                }
                let mut sub = kbest as f32;
                if kbest > 0 && kbest + 1 < kmax {
                    let (a, b, c) = (
                        f32::from(sums[kbest - 1]),
                        f32::from(sbest),
                        f32::from(sums[kbest + 1]),
                    );
                    let denom = a - 2.0 * b + c;
                    if denom > 0.0 {
                        sub += (a - c) / (2.0 * denom);
                    }
                }
                let disparity = dmin as f32 + sub;
                if lr >= 0.0 {
                    let xr = (x as f32 - disparity).round();
                    let consistent = xr >= 0.0
                        && self
                            .right_disparity
                            .get(xr as usize)
                            .is_some_and(|&k| k != u16::MAX && (f32::from(k) - sub).abs() <= lr);
                    if !consistent {
                        stats.inconsistent_px += 1;
                        continue;
                    }
                }
                *o = disparity;
                stats.valid_px += 1;
            }
        }
        stats
    }
}

/// Census transform: bit `i` of a pixel's code is set where the `i`-th window pixel (row-major,
/// centre skipped) is darker than the centre. Windows are clamped at the border.
fn census(image: &[u8], w: usize, h: usize, r: usize, stride: usize, out: &mut [u64]) {
    let clamp = |v: usize, dv: isize, n: usize| v.saturating_add_signed(dv).min(n - 1);
    let ri = r as isize;
    let st = stride as isize;
    for y in 0..h {
        for x in 0..w {
            let centre = image[y * w + x];
            let mut code = 0u64;
            for dy in -ri..=ri {
                let row = clamp(y, dy * st, h) * w;
                for dx in -ri..=ri {
                    if dx == 0 && dy == 0 {
                        continue;
                    }
                    code = (code << 1) | u64::from(image[row + clamp(x, dx * st, w)] < centre);
                }
            }
            out[y * w + x] = code;
        }
    }
}

/// Box mean of half-size `r` with the window clamped at the border (rounded to nearest).
fn box_filter(src: &[u8], w: usize, h: usize, r: usize, rows: &mut [u32], out: &mut [u8]) {
    // Horizontal sums, then vertical.
    for (src_row, sum_row) in src.chunks_exact(w).zip(rows.chunks_exact_mut(w)) {
        for (x, s) in sum_row.iter_mut().enumerate() {
            let (lo, hi) = (x.saturating_sub(r), (x + r).min(w - 1));
            *s = src_row[lo..=hi].iter().map(|&v| u32::from(v)).sum::<u32>() * (2 * r as u32 + 1)
                / (hi - lo + 1) as u32;
        }
    }
    let side = 2 * r as u32 + 1;
    for y in 0..h {
        let (lo, hi) = (y.saturating_sub(r), (y + r).min(h - 1));
        let n = (hi - lo + 1) as u32;
        for x in 0..w {
            let total: u32 = (lo..=hi).map(|yy| rows[yy * w + x]).sum();
            out[y * w + x] = ((total * side / n + side * side / 2) / (side * side)).min(255) as u8;
        }
    }
}

/// One step of eq. (13) from the previous pixel's `L_r` (`prev`), computing its minimum.
fn path_step(cost: &[u8], prev: &[u16], p1: u16, p2: u16, out: &mut [u16]) {
    let min = prev.iter().copied().min().unwrap_or(0);
    path_step_min(cost, prev, min, p1, p2, out);
}

/// One step of eq. (13) given `min_k prev[k]`; returns `min_k out[k]`.
fn path_step_min(
    cost: &[u8],
    prev: &[u16],
    prev_min: u16,
    p1: u16,
    p2: u16,
    out: &mut [u16],
) -> u16 {
    let n = out.len().min(prev.len()).min(cost.len());
    let jump = prev_min.saturating_add(p2);
    let mut out_min = u16::MAX;
    let f = |c: u8, m: u16| u16::from(c) + m.min(jump) - prev_min;
    if n == 0 {
        return 0;
    }
    if n == 1 {
        out[0] = f(cost[0], prev[0]);
        return out[0];
    }
    out[0] = f(cost[0], prev[0].min(prev[1] + p1));
    out_min = out_min.min(out[0]);
    // The interior, written over equal-length slices so that it vectorises.
    for (((o, &c), (&lo, &mid)), &hi) in out[1..n - 1]
        .iter_mut()
        .zip(&cost[1..n - 1])
        .zip(prev[..n - 2].iter().zip(&prev[1..n - 1]))
        .zip(&prev[2..n])
    {
        let m = mid.min(lo.min(hi) + p1);
        *o = f(c, m);
        out_min = out_min.min(*o);
    }
    out[n - 1] = f(cost[n - 1], prev[n - 1].min(prev[n - 2] + p1));
    out_min.min(out[n - 1])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic random texture.
    fn texture(w: usize, h: usize, seed: u64) -> Vec<u8> {
        let mut s = seed;
        let mut v = vec![0u8; w * h];
        for p in &mut v {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            *p = (s >> 56) as u8;
        }
        // Smooth a little so sub-pixel shifts are meaningful.
        let mut out = v.clone();
        for y in 1..h - 1 {
            for x in 1..w - 1 {
                let mut acc = 0u32;
                for dy in 0..3 {
                    for dx in 0..3 {
                        acc += u32::from(v[(y + dy - 1) * w + x + dx - 1]);
                    }
                }
                out[y * w + x] = (acc / 9) as u8;
            }
        }
        out
    }

    #[test]
    fn recovers_a_constant_shift() {
        let (w, h, shift) = (96usize, 48usize, 7usize);
        let base = texture(w + shift, h, 3);
        // left(x) = base(x), right(x) = base(x + shift): disparity = shift.
        let left: Vec<u8> = (0..h)
            .flat_map(|y| (0..w).map(move |x| (y, x)))
            .map(|(y, x)| base[y * (w + shift) + x])
            .collect();
        let right: Vec<u8> = (0..h)
            .flat_map(|y| (0..w).map(move |x| (y, x)))
            .map(|(y, x)| base[y * (w + shift) + x + shift])
            .collect();
        let left = Image::from_vec(w as u32, h as u32, 1, left).unwrap();
        let right = Image::from_vec(w as u32, h as u32, 1, right).unwrap();
        let config = SgmConfig::with_range(0, 16).unwrap();
        let mut sgm = Sgm::new(config, w as u32, h as u32).unwrap();
        let mut disp = Image::default();
        let stats = sgm.compute(&left, &right, &mut disp).unwrap();
        let vals: Vec<f32> = disp
            .as_slice()
            .iter()
            .copied()
            .filter(|d| d.is_finite())
            .collect();
        assert_eq!(vals.len(), stats.valid_px);
        assert!(stats.valid_px > (w - 16) * h * 9 / 10, "{stats:?}");
        let bad = vals
            .iter()
            .filter(|d| (**d - shift as f32).abs() > 0.5)
            .count();
        assert!(bad * 100 < vals.len(), "{bad} of {}", vals.len());
        // The leftmost `shift` columns have no match: invalid.
        for y in 0..h {
            for x in 0..shift {
                let d = disp.as_slice()[y * w + x];
                assert!(!(d - shift as f32).abs().lt(&0.5), "({x},{y}) {d}");
            }
        }
        // The same frame again gives the same bits (buffers are reset, not accumulated).
        let mut again = Image::default();
        sgm.compute(&left, &right, &mut again).unwrap();
        assert_eq!(
            disp.as_slice()
                .iter()
                .map(|d| d.to_bits())
                .collect::<Vec<_>>(),
            again
                .as_slice()
                .iter()
                .map(|d| d.to_bits())
                .collect::<Vec<_>>()
        );
    }

    #[test]
    fn rejects_bad_inputs() {
        assert!(SgmConfig::with_range(0, 1).is_err());
        let c = SgmConfig {
            p1: 10,
            p2: 5,
            ..SgmConfig::default()
        };
        assert!(c.validate().is_err());
        let c = SgmConfig {
            census_radius: 4,
            ..SgmConfig::default()
        };
        assert!(c.validate().is_err());
        let mut sgm = Sgm::new(SgmConfig::with_range(0, 8).unwrap(), 16, 8).unwrap();
        let a = Image::<u8>::new(16, 8, 1).unwrap();
        let b = Image::<u8>::new(15, 8, 1).unwrap();
        let mut d = Image::default();
        assert!(matches!(
            sgm.compute(&a, &b, &mut d),
            Err(TerrainError::SizeMismatch { .. })
        ));
        assert!(Sgm::new(SgmConfig::default(), 1, 8).is_err());
    }
}
