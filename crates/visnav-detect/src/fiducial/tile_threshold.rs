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
    /// Per tile row: the first and last tile in the mask (first > last: none).
    spans: Vec<(usize, usize)>,
}

impl TileRoi {
    /// Empties the mask for a `w x h` image.
    pub(crate) fn reset(&mut self, w: usize, h: usize) {
        (self.tw, self.th) = (w.div_ceil(TILE), h.div_ceil(TILE));
        self.mask.clear();
        self.mask.resize(self.tw * self.th, 0);
        self.spans.clear();
        self.spans.resize(self.th, (usize::MAX, 0));
    }

    /// Whether no tile is in the mask.
    pub(crate) fn is_empty(&self) -> bool {
        !self.spans.iter().any(|&(a, b)| a <= b)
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
            let s = &mut self.spans[ty];
            *s = (s.0.min(x0), s.1.max(x1));
        }
    }
}

/// Buffers reused between frames.
#[derive(Debug, Default)]
pub(crate) struct TileScratch {
    /// Per tile: minimum and maximum, then the same over the tile and its left and right
    /// neighbours.
    lo: Vec<u8>,
    hi: Vec<u8>,
    /// Per tile: the 3x3 neighbourhood's minimum and maximum.
    lo3: Vec<u8>,
    hi3: Vec<u8>,
    /// Extremes of column pairs.
    pair: Vec<u8>,
    /// Spreading buffers, one tile row (and a tile either side) each.
    lo_row: Vec<u8>,
    hi_row: Vec<u8>,
    /// Column minima and maxima over one tile row's pixel rows.
    col_lo: Vec<u8>,
    col_hi: Vec<u8>,
    /// Per pixel of a tile row: one more than the dark limit (0: undecided, never dark).
    limit: Vec<u8>,
    /// Per tile of a tile row: the same.
    tile_limit: Vec<u8>,
    /// Per tile row: the tiles thresholded (first > last: none).
    spans: Vec<(usize, usize)>,
    /// Per tile row: the tiles whose extremes are computed (first > last: none).
    need: Vec<(usize, usize)>,
    /// Per pixel row of the last call: the columns `[x0, x1)` outside which it is all 0.
    pixel_spans: Vec<(u32, u32)>,
}

impl TileScratch {
    /// Per pixel row of the last [`tile_threshold`]: the columns `[x0, x1)` outside which the
    /// binary image is 0.
    pub(crate) fn pixel_spans(&self) -> &[(u32, u32)] {
        &self.pixel_spans
    }
}

/// Writes the tile threshold of `src` (`w x h`, row-major, tightly packed) into `binary`
/// (1 = dark: at most the midpoint of the 3x3-tile neighbourhood's minimum and maximum, where
/// those differ by at least `min_range` grey levels), in the tiles of `roi` (reset for this
/// size) or everywhere.
///
/// Only the tiles between the first and the last of the mask's tiles in each tile row are
/// thresholded, and only their neighbourhoods' extremes computed: the pass's cost follows the
/// region's size, not the frame's.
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
    s.pixel_spans.clear();
    s.pixel_spans.resize(h, (0, 0));
    if w == 0 || h == 0 || src.len() < w * h {
        binary.fill(0);
        return;
    }
    let (tw, th) = (w.div_ceil(TILE), h.div_ceil(TILE));
    let roi = roi.filter(|r| r.tw == tw && r.th == th);
    s.spans.clear();
    match roi {
        Some(r) => s.spans.extend_from_slice(&r.spans),
        None => s.spans.resize(th, (0, tw - 1)),
    }
    // A tile row's extremes are needed over its own span and its neighbour rows' spans, grown
    // by one tile (the horizontal spread reads one tile either side).
    s.need.clear();
    s.need.resize(th, (usize::MAX, 0));
    for ty in 0..th {
        let (a, b) = s.spans[ty];
        if a > b {
            continue;
        }
        let (a, b) = (a.saturating_sub(1), (b + 1).min(tw - 1));
        for r in ty.saturating_sub(1)..(ty + 2).min(th) {
            let n = &mut s.need[r];
            *n = (n.0.min(a), n.1.max(b));
        }
    }
    s.lo.resize(tw * th, 0);
    s.hi.resize(tw * th, 0);
    s.col_lo.resize(tw * TILE, 0);
    s.col_hi.resize(tw * TILE, 0);
    // Tile extremes over the needed span: the column extremes over the tile row's pixel rows
    // (element-wise over the span, which the compiler vectorizes), then over each tile's four
    // columns. A partial last tile is padded with its last column (which changes neither
    // extreme).
    s.pair.resize(tw * TILE, 0);
    for ty in 0..th {
        let (a, b) = s.need[ty];
        if a > b {
            continue;
        }
        let (x0, x1) = (a * TILE, ((b + 1) * TILE).min(w));
        let y0 = ty * TILE;
        let y1 = (y0 + TILE).min(h);
        let (col_lo, col_hi) = (&mut s.col_lo[x0..x1], &mut s.col_hi[x0..x1]);
        col_lo.copy_from_slice(&src[y0 * w + x0..y0 * w + x1]);
        col_hi.copy_from_slice(&src[y0 * w + x0..y0 * w + x1]);
        for y in y0 + 1..y1 {
            let row = &src[y * w + x0..y * w + x1];
            for ((l, u), &v) in col_lo.iter_mut().zip(col_hi.iter_mut()).zip(row) {
                *l = (*l).min(v);
                *u = (*u).max(v);
            }
        }
        let xp = (b + 1) * TILE;
        let (last_lo, last_hi) = (s.col_lo[x1 - 1], s.col_hi[x1 - 1]);
        s.col_lo[x1..xp].fill(last_lo);
        s.col_hi[x1..xp].fill(last_hi);
        // Over four columns by two shifted element-wise passes (pairs, then pairs of pairs),
        // then every fourth element.
        let n = xp - x0;
        for (col, f) in [
            (&mut s.col_lo[x0..xp], u8::min as fn(u8, u8) -> u8),
            (&mut s.col_hi[x0..xp], u8::max),
        ] {
            let pair = &mut s.pair[..n];
            for ((p, &u), &v) in pair[..n - 1].iter_mut().zip(&col[..n - 1]).zip(&col[1..]) {
                *p = f(u, v);
            }
            for ((c, &u), &v) in col[..n - 3].iter_mut().zip(&pair[..n - 3]).zip(&pair[2..]) {
                *c = f(u, v);
            }
        }
        let lo = &mut s.lo[ty * tw + a..=ty * tw + b];
        let hi = &mut s.hi[ty * tw + a..=ty * tw + b];
        for ((l, u), (&cl, &ch)) in lo
            .iter_mut()
            .zip(hi.iter_mut())
            .zip(s.col_lo[x0..xp].iter().zip(&s.col_hi[x0..xp]).step_by(TILE))
        {
            (*l, *u) = (cl, ch);
        }
    }
    // Spread over the tile and its left and right neighbours (the image's edge tile stands in
    // for the missing neighbour): from a copy of the needed span padded by one tile each side,
    // three shifted slices. The outermost needed tiles are only read (every wanted span was
    // grown by one tile into `need`), except at the image's edges.
    s.lo3.resize(tw * th, 0);
    s.hi3.resize(tw * th, 0);
    s.lo_row.resize(tw + 2, 0);
    s.hi_row.resize(tw + 2, 0);
    for ty in 0..th {
        let (a, b) = s.need[ty];
        if a > b {
            continue;
        }
        let n = b + 1 - a;
        let row = ty * tw;
        let (lo, hi) = (&mut s.lo[row + a..=row + b], &mut s.hi[row + a..=row + b]);
        for (buf, cur) in [(&mut s.lo_row, &*lo), (&mut s.hi_row, &*hi)] {
            buf[1..=n].copy_from_slice(cur);
            buf[0] = cur[0];
            buf[n + 1] = cur[n - 1];
        }
        for (((l, &p), &q), &r) in lo
            .iter_mut()
            .zip(&s.lo_row[..n])
            .zip(&s.lo_row[1..=n])
            .zip(&s.lo_row[2..n + 2])
        {
            *l = p.min(q).min(r);
        }
        for (((u, &p), &q), &r) in hi
            .iter_mut()
            .zip(&s.hi_row[..n])
            .zip(&s.hi_row[1..=n])
            .zip(&s.hi_row[2..n + 2])
        {
            *u = p.max(q).max(r);
        }
    }
    // Spread along columns, over each wanted row's span.
    for ty in 0..th {
        let (a, b) = s.spans[ty];
        if a > b {
            continue;
        }
        let (r0, r1) = (ty.saturating_sub(1), (ty + 2).min(th));
        let (lo3, hi3) = (
            &mut s.lo3[ty * tw + a..=ty * tw + b],
            &mut s.hi3[ty * tw + a..=ty * tw + b],
        );
        lo3.copy_from_slice(&s.lo[r0 * tw + a..=r0 * tw + b]);
        hi3.copy_from_slice(&s.hi[r0 * tw + a..=r0 * tw + b]);
        for r in r0 + 1..r1 {
            let (lo, hi) = (
                &s.lo[r * tw + a..=r * tw + b],
                &s.hi[r * tw + a..=r * tw + b],
            );
            for (((l3, u3), &l), &u) in lo3.iter_mut().zip(hi3.iter_mut()).zip(lo).zip(hi) {
                *l3 = (*l3).min(l);
                *u3 = (*u3).max(u);
            }
        }
    }
    // Compare: one limit per pixel column of the span, then every pixel row of the tile row.
    s.limit.resize(tw * TILE, 0);
    s.tile_limit.resize(tw, 0);
    let min_range = min_range.max(1);
    for ty in 0..th {
        let y0 = ty * TILE;
        let y1 = (y0 + TILE).min(h);
        let (a, b) = s.spans[ty];
        if a > b {
            binary[y0 * w..y1 * w].fill(0);
            continue;
        }
        let (lo, hi) = (
            &s.lo3[ty * tw + a..=ty * tw + b],
            &s.hi3[ty * tw + a..=ty * tw + b],
        );
        // Dark when v <= l + (u - l) / 2, i.e. v < that + 1 (at most 255: u > l here).
        let tile_limit = &mut s.tile_limit[a..=b];
        for ((t, &l), &u) in tile_limit.iter_mut().zip(lo).zip(hi) {
            let decided =
                u.wrapping_sub(l) >= min_range && u16::from(l) * DARK_RATIO <= u16::from(u);
            *t = if decided { l + (u - l) / 2 + 1 } else { 0 };
        }
        if let Some(r) = roi {
            let mask = &r.mask[ty * tw + a..=ty * tw + b];
            for (t, &m) in tile_limit.iter_mut().zip(mask) {
                *t = if m != 0 { *t } else { 0 };
            }
        }
        for (lim, &t) in s.limit[a * TILE..(b + 1) * TILE]
            .chunks_exact_mut(TILE)
            .zip(&*tile_limit)
        {
            lim.copy_from_slice(&[t; TILE]);
        }
        let (x0, x1) = (a * TILE, ((b + 1) * TILE).min(w));
        for y in y0..y1 {
            let row = &src[y * w + x0..y * w + x1];
            let out = &mut binary[y * w..(y + 1) * w];
            out[..x0].fill(0);
            out[x1..].fill(0);
            for ((o, &v), &lim) in out[x0..x1].iter_mut().zip(row).zip(&s.limit[x0..x1]) {
                *o = u8::from(v < lim);
            }
            s.pixel_spans[y] = (x0 as u32, x1 as u32);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// With a region: the whole-image threshold inside the region's tiles, 0 elsewhere, and
    /// nothing set outside the reported pixel spans (boxes at the edges, overlapping, apart).
    #[test]
    fn roi_matches_whole_image_inside_its_tiles() {
        let mut seed = 4242u32;
        let mut rnd = || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 24) as u8
        };
        for (w, h) in [(64usize, 48usize), (37, 23), (9, 41)] {
            let src: Vec<u8> = (0..w * h).map(|_| rnd() / 2 + rnd() / 2).collect();
            let (mut s, mut whole) = (TileScratch::default(), Vec::new());
            tile_threshold(&src, w, h, 20, None, &mut s, &mut whole);
            let boxes = [
                [0u32, 0, 5, 3],
                [(w - 3) as u32, 10, (w - 1) as u32, (h - 1) as u32],
                [12, 8, 20, 15],
                [18, 13, 25, 20],
                [2, 30, 4, 31],
            ];
            let mut roi = TileRoi::default();
            roi.reset(w, h);
            for b in boxes {
                roi.add_box(b.map(|v| v.min(w.max(h) as u32)), 1);
            }
            let mut bin = vec![7u8; w * h];
            tile_threshold(&src, w, h, 20, Some(&roi), &mut s, &mut bin);
            let tw = w.div_ceil(TILE);
            for y in 0..h {
                let (x0, x1) = s.pixel_spans()[y];
                for x in 0..w {
                    let inside = roi.mask[(y / TILE) * tw + x / TILE] != 0;
                    let want = if inside { whole[y * w + x] } else { 0 };
                    assert_eq!(bin[y * w + x], want, "{w}x{h} at ({x}, {y})");
                    if bin[y * w + x] != 0 {
                        assert!(
                            (x0 as usize..x1 as usize).contains(&x),
                            "span at ({x}, {y})"
                        );
                    }
                }
            }
        }
    }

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
