//! AprilTag 3's threshold (Olson, Wang, "AprilTag 2: Efficient and robust fiducial detection",
//! IROS 2016, section III-A; `apriltag_quad_thresh.c`, `threshold()`): the image is cut into
//! 4x4-pixel tiles, each tile's minimum and maximum are spread over its 3x3 tile neighbourhood,
//! and a pixel is dark when it is at most the midpoint of its neighbourhood's extremes; tiles
//! whose extremes differ by less than a minimum range are left undecided (not dark).
//!
//! The box-mean threshold of the main pass calls everything below the local mean dark, so a
//! grey shadow or surface next to a small marker (under a 15 px window) joins the marker's
//! black ring, and a blurred ring pixel that sits between black and the mean breaks it. The
//! midpoint of the extremes sits halfway between the ring's black and the paper's white
//! wherever both are within 6 to 10 px: grey surfaces well above black read light and the
//! blurred ring still reads dark. On AprilTag 3's test photos this recovers the two tags,
//! 10 px across and seen nearly edge-on, that the main pass misses (one merged with a grey
//! patch at its corner and broken on one side, one merged with the shadowed surface above it).

/// The tile side, pixels (AprilTag's `tilesz`).
const TILE: usize = 4;

/// A tile is decided only where its neighbourhood's darkest pixel is at most a quarter of its
/// brightest: black ink against white paper under one light (the ink reflects a tenth or less,
/// a quarter or less after the camera's gamma), not a shadow or a grey surface, whose texture
/// would only add components to trace (the pass is a rescue for high-contrast markers; the
/// box-mean pass handles low contrast).
const DARK_RATIO: u16 = 4;

/// The tiles to threshold (the rest of the image reads undecided): a mask over the
/// `ceil(w / 4) x ceil(h / 4)` tiles, filled from pixel boxes.
#[derive(Debug, Default)]
pub(crate) struct TileRoi {
    tw: usize,
    th: usize,
    mask: Vec<u8>,
    /// Per tile row: whether any of its tiles is in the mask.
    rows: Vec<bool>,
}

impl TileRoi {
    /// Empties the mask for a `w x h` image.
    pub(crate) fn reset(&mut self, w: usize, h: usize) {
        (self.tw, self.th) = (w.div_ceil(TILE), h.div_ceil(TILE));
        self.mask.clear();
        self.mask.resize(self.tw * self.th, 0);
        self.rows.clear();
        self.rows.resize(self.th, false);
    }

    /// Whether no tile is in the mask.
    pub(crate) fn is_empty(&self) -> bool {
        !self.rows.iter().any(|&r| r)
    }

    /// Adds the tiles meeting the pixel box `[min_x, min_y, max_x, max_y]` (inclusive) grown by
    /// `margin` pixels on every side.
    pub(crate) fn add_box(&mut self, b: [u32; 4], margin: u32) {
        if self.tw == 0 || self.th == 0 {
            return;
        }
        let tile = |v: u32, grow: i64, n: usize| -> usize {
            ((i64::from(v) + grow).max(0) as usize / TILE).min(n - 1)
        };
        let m = i64::from(margin);
        let (x0, x1) = (tile(b[0], -m, self.tw), tile(b[2], m, self.tw));
        let (y0, y1) = (tile(b[1], -m, self.th), tile(b[3], m, self.th));
        for ty in y0..=y1 {
            self.mask[ty * self.tw + x0..=ty * self.tw + x1].fill(1);
            self.rows[ty] = true;
        }
    }
}

/// Buffers reused between frames.
#[derive(Debug, Default)]
pub(crate) struct TileScratch {
    /// Per tile: minimum, then the minimum over the tile and its left and right neighbours.
    lo: Vec<u8>,
    /// Per tile: maximum, likewise.
    hi: Vec<u8>,
    /// Per tile: the 3x3 neighbourhood's minimum and maximum.
    lo3: Vec<u8>,
    hi3: Vec<u8>,
    /// Spreading buffers, one tile row each.
    lo_row: Vec<u8>,
    hi_row: Vec<u8>,
    /// Column minima and maxima over one tile row's pixel rows.
    col_lo: Vec<u8>,
    col_hi: Vec<u8>,
    /// Per pixel of a tile row: one more than the dark limit (0: undecided, never dark).
    limit: Vec<u8>,
    /// Per tile of a tile row: the same.
    tile_limit: Vec<u8>,
    /// Extremes of column pairs.
    pair: Vec<u8>,
}

/// Writes the tile threshold of `src` (`w x h`, row-major, tightly packed) into `binary`
/// (1 = dark: at most the midpoint of the 3x3-tile neighbourhood's minimum and maximum, where
/// those differ by at least `min_range` grey levels), in the tiles of `roi` (reset for this
/// size) or everywhere.
pub(crate) fn tile_threshold(
    src: &[u8],
    w: usize,
    h: usize,
    min_range: u8,
    roi: Option<&TileRoi>,
    s: &mut TileScratch,
    binary: &mut Vec<u8>,
) {
    if binary.len() != w * h {
        binary.resize(w * h, 0);
    }
    if w == 0 || h == 0 || src.len() < w * h {
        binary.fill(0);
        return;
    }
    let (tw, th) = (w.div_ceil(TILE), h.div_ceil(TILE));
    let roi = roi.filter(|r| r.tw == tw && r.th == th);
    let wanted = |ty: usize| roi.is_none_or(|r| r.rows[ty]);
    // A tile row's extremes are needed when it or a neighbouring row is wanted.
    let needed =
        |ty: usize| wanted(ty) || (ty > 0 && wanted(ty - 1)) || (ty + 1 < th && wanted(ty + 1));
    // Rows of whole tiles: a partial last tile is padded with its last column (which changes
    // neither extreme).
    let wp = tw * TILE;
    s.lo.resize(tw * th, 0);
    s.hi.resize(tw * th, 0);
    s.col_lo.resize(wp, 0);
    s.col_hi.resize(wp, 0);
    // Tile extremes: the column extremes over the tile row's pixel rows (element-wise over
    // whole rows, which the compiler vectorizes), then over each tile's four columns.
    for ty in (0..th).filter(|&ty| needed(ty)) {
        let y0 = ty * TILE;
        let y1 = (y0 + TILE).min(h);
        s.col_lo[..w].copy_from_slice(&src[y0 * w..(y0 + 1) * w]);
        s.col_hi[..w].copy_from_slice(&src[y0 * w..(y0 + 1) * w]);
        for y in y0 + 1..y1 {
            let row = &src[y * w..(y + 1) * w];
            for ((l, u), &v) in s.col_lo[..w]
                .iter_mut()
                .zip(s.col_hi[..w].iter_mut())
                .zip(row)
            {
                *l = (*l).min(v);
                *u = (*u).max(v);
            }
        }
        let (last_lo, last_hi) = (s.col_lo[w - 1], s.col_hi[w - 1]);
        s.col_lo[w..].fill(last_lo);
        s.col_hi[w..].fill(last_hi);
        // Over four columns by two shifted element-wise passes (pairs, then pairs of pairs),
        // then every fourth element.
        s.pair.resize(wp, 0);
        for (col, f) in [
            (&mut s.col_lo, u8::min as fn(u8, u8) -> u8),
            (&mut s.col_hi, u8::max),
        ] {
            for ((p, &a), &b) in s.pair[..wp - 1]
                .iter_mut()
                .zip(&col[..wp - 1])
                .zip(&col[1..])
            {
                *p = f(a, b);
            }
            for ((c, &a), &b) in col[..wp - 3]
                .iter_mut()
                .zip(&s.pair[..wp - 3])
                .zip(&s.pair[2..])
            {
                *c = f(a, b);
            }
        }
        let lo = &mut s.lo[ty * tw..(ty + 1) * tw];
        let hi = &mut s.hi[ty * tw..(ty + 1) * tw];
        for ((l, u), (&cl, &ch)) in lo
            .iter_mut()
            .zip(hi.iter_mut())
            .zip(s.col_lo.iter().zip(&s.col_hi).step_by(TILE))
        {
            (*l, *u) = (cl, ch);
        }
    }
    // Spread over the 3x3 tile neighbourhood: along rows (from a copy of the row padded by
    // one replicated tile each side, three shifted slices), then along columns.
    s.lo_row.resize(tw + 2, 0);
    s.hi_row.resize(tw + 2, 0);
    for ty in (0..th).filter(|&ty| needed(ty)) {
        let lo = &mut s.lo[ty * tw..(ty + 1) * tw];
        let hi = &mut s.hi[ty * tw..(ty + 1) * tw];
        for (row, cur) in [(&mut s.lo_row, &*lo), (&mut s.hi_row, &*hi)] {
            row[1..=tw].copy_from_slice(cur);
            row[0] = cur[0];
            row[tw + 1] = cur[tw - 1];
        }
        for (((l, &a), &b), &c) in lo
            .iter_mut()
            .zip(&s.lo_row[..tw])
            .zip(&s.lo_row[1..=tw])
            .zip(&s.lo_row[2..])
        {
            *l = a.min(b).min(c);
        }
        for (((u, &a), &b), &c) in hi
            .iter_mut()
            .zip(&s.hi_row[..tw])
            .zip(&s.hi_row[1..=tw])
            .zip(&s.hi_row[2..])
        {
            *u = a.max(b).max(c);
        }
    }
    s.lo3.resize(tw * th, 0);
    s.hi3.resize(tw * th, 0);
    for ty in (0..th).filter(|&ty| wanted(ty)) {
        let (a, b) = (ty.saturating_sub(1), (ty + 2).min(th));
        let (lo3, hi3) = (
            &mut s.lo3[ty * tw..(ty + 1) * tw],
            &mut s.hi3[ty * tw..(ty + 1) * tw],
        );
        lo3.copy_from_slice(&s.lo[a * tw..(a + 1) * tw]);
        hi3.copy_from_slice(&s.hi[a * tw..(a + 1) * tw]);
        for r in a + 1..b {
            let (lo, hi) = (&s.lo[r * tw..(r + 1) * tw], &s.hi[r * tw..(r + 1) * tw]);
            for (((l3, u3), &l), &u) in lo3.iter_mut().zip(hi3.iter_mut()).zip(lo).zip(hi) {
                *l3 = (*l3).min(l);
                *u3 = (*u3).max(u);
            }
        }
    }
    // Compare: one limit per pixel column of the tile row, then every pixel row of it.
    s.limit.resize(tw * TILE, 0);
    let min_range = min_range.max(1);
    for ty in 0..th {
        if !wanted(ty) {
            binary[ty * TILE * w..((ty + 1) * TILE).min(h) * w].fill(0);
            continue;
        }
        let lo = &s.lo3[ty * tw..(ty + 1) * tw];
        let hi = &s.hi3[ty * tw..(ty + 1) * tw];
        // Dark when v <= l + (u - l) / 2, i.e. v < that + 1 (at most 255: u > l here).
        s.tile_limit.resize(tw, 0);
        for ((t, &l), &u) in s.tile_limit.iter_mut().zip(lo).zip(hi) {
            let decided =
                u.wrapping_sub(l) >= min_range && u16::from(l) * DARK_RATIO <= u16::from(u);
            *t = if decided { l + (u - l) / 2 + 1 } else { 0 };
        }
        if let Some(r) = roi {
            for (t, &m) in s.tile_limit.iter_mut().zip(&r.mask[ty * tw..(ty + 1) * tw]) {
                *t = if m != 0 { *t } else { 0 };
            }
        }
        for (lim, &t) in s.limit.chunks_exact_mut(TILE).zip(&s.tile_limit) {
            lim.copy_from_slice(&[t; TILE]);
        }
        let y0 = ty * TILE;
        let y1 = (y0 + TILE).min(h);
        for y in y0..y1 {
            let row = &src[y * w..(y + 1) * w];
            let out = &mut binary[y * w..(y + 1) * w];
            for ((o, &v), &lim) in out.iter_mut().zip(row).zip(&s.limit) {
                *o = u8::from(v < lim);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the definition: the extremes of the 3x3 tile neighbourhood, computed directly.
    #[test]
    fn matches_naive_tile_extremes() {
        let mut seed = 777u32;
        let mut rnd = || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 24) as u8
        };
        for (w, h, min_range) in [
            (37usize, 23usize, 20u8),
            (16, 9, 0),
            (9, 41, 200),
            (4, 4, 5),
        ] {
            let src: Vec<u8> = (0..w * h).map(|_| rnd() / 2 + rnd() / 2).collect();
            let mut s = TileScratch::default();
            let mut bin = Vec::new();
            tile_threshold(&src, w, h, min_range, None, &mut s, &mut bin);
            let (tw, th) = (w.div_ceil(TILE), h.div_ceil(TILE));
            for y in 0..h {
                for x in 0..w {
                    let (tx, ty) = ((x / TILE) as isize, (y / TILE) as isize);
                    let (mut l, mut u) = (255u8, 0u8);
                    for yy in 0..h {
                        for xx in 0..w {
                            let (ux, uy) = ((xx / TILE) as isize, (yy / TILE) as isize);
                            if (ux - tx).abs() <= 1 && (uy - ty).abs() <= 1 {
                                l = l.min(src[yy * w + xx]);
                                u = u.max(src[yy * w + xx]);
                            }
                        }
                    }
                    let v = src[y * w + x];
                    let dark = u - l >= min_range.max(1)
                        && u32::from(v) <= (u32::from(l) + u32::from(u)) / 2;
                    assert_eq!(
                        bin[y * w + x],
                        u8::from(dark),
                        "{w}x{h} at ({x}, {y}), tiles {tw}x{th}"
                    );
                }
            }
        }
    }
}
