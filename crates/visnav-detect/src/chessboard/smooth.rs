//! The 5x5 binomial prefilter of the response: `[1 4 6 4 1] / 16` along each axis (a Gaussian
//! of sigma 1 px), with the border replicated.
//!
//! ChESS compares single pixels on its ring, so pixel noise reaches the response undamped: on
//! the real photos with added noise of 12 grey levels the 7x7 maxima above the threshold grow
//! from 140 to 625, most of them in the squares, which crowd the true neighbours out of each
//! corner's nearest candidates. The binomial brings them back to 146 and moves a sharp corner's
//! response by a few per cent; only the response reads the smoothed image (the edge test, the
//! cell check and the refiners read the original).

use super::gray::Gray;

/// Horizontal taps into `row` (u16: at most 16 x 255).
fn horizontal(src: &[u8], row: &mut [u16]) {
    let w = src.len();
    if w == 0 || row.len() != w {
        return;
    }
    let at = |x: isize| u16::from(src[x.clamp(0, w as isize - 1) as usize]);
    let edge = |x: usize| {
        let x = x as isize;
        at(x - 2) + 4 * at(x - 1) + 6 * at(x) + 4 * at(x + 1) + at(x + 2)
    };
    if w < 5 {
        for (x, o) in row.iter_mut().enumerate() {
            *o = edge(x);
        }
        return;
    }
    let n = w - 4;
    let it = row[2..w - 2]
        .iter_mut()
        .zip(src[..n].iter().zip(&src[1..n + 1]))
        .zip(src[2..n + 2].iter().zip(&src[3..n + 3]))
        .zip(&src[4..n + 4]);
    for (((o, (&a, &b)), (&c, &d)), &e) in it {
        *o = u16::from(a) + 4 * u16::from(b) + 6 * u16::from(c) + 4 * u16::from(d) + u16::from(e);
    }
    for x in [0, 1, w - 2, w - 1] {
        row[x] = edge(x);
    }
}

/// `img` smoothed into `out` (same size, u8, rounded); `rows` is scratch.
pub(super) fn binomial5(img: &Gray<'_>, rows: &mut Vec<u16>, out: &mut Vec<u8>) {
    let (w, h) = (img.width, img.height);
    out.clear();
    out.resize(w * h, 0);
    if w == 0 || h == 0 || img.data.len() < w * h {
        return;
    }
    // Five horizontally filtered rows, a ring buffer over y.
    rows.clear();
    rows.resize(5 * w, 0);
    let fill = |y: usize, rows: &mut Vec<u16>| {
        let slot = y % 5;
        horizontal(
            &img.data[y * w..(y + 1) * w],
            &mut rows[slot * w..(slot + 1) * w],
        );
    };
    for y in 0..h.min(3) {
        fill(y, rows);
    }
    for y in 0..h {
        if y + 2 < h && y >= 1 {
            fill(y + 2, rows);
        }
        let slot = |dy: isize| ((y as isize + dy).clamp(0, h as isize - 1) as usize) % 5;
        let (r0, r1, r2, r3, r4) = (slot(-2), slot(-1), slot(0), slot(1), slot(2));
        let row = |s: usize| &rows[s * w..(s + 1) * w];
        let it = out[y * w..(y + 1) * w]
            .iter_mut()
            .zip(row(r0).iter().zip(row(r1)))
            .zip(row(r2).iter().zip(row(r3)))
            .zip(row(r4));
        for (((o, (&a, &b)), (&c, &d)), &e) in it {
            // At most 16 x 4080 = 65280: u16 holds it; +128 >> 8 rounds the division by 256.
            let v = u32::from(a)
                + 4 * u32::from(b)
                + 6 * u32::from(c)
                + 4 * u32::from(d)
                + u32::from(e);
            *o = ((v + 128) >> 8) as u8;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 5x5 filter taken pixel by pixel with clamped reads, the plain version of
    /// [`binomial5`].
    fn plain(data: &[u8], w: usize, h: usize) -> Vec<u8> {
        let k = [1u32, 4, 6, 4, 1];
        let at = |x: isize, y: isize| {
            u32::from(
                data[y.clamp(0, h as isize - 1) as usize * w + x.clamp(0, w as isize - 1) as usize],
            )
        };
        (0..w * h)
            .map(|i| {
                let (x, y) = ((i % w) as isize, (i / w) as isize);
                let mut s = 0;
                for (dy, ky) in k.iter().enumerate() {
                    for (dx, kx) in k.iter().enumerate() {
                        s += ky * kx * at(x + dx as isize - 2, y + dy as isize - 2);
                    }
                }
                ((s + 128) >> 8) as u8
            })
            .collect()
    }

    #[test]
    fn binomial_matches_plain_version() {
        let mut s = 3u32;
        for (w, h) in [
            (1usize, 1usize),
            (2, 7),
            (4, 4),
            (5, 3),
            (6, 9),
            (33, 17),
            (64, 48),
        ] {
            let data: Vec<u8> = (0..w * h)
                .map(|_| {
                    s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                    (s >> 24) as u8
                })
                .collect();
            let img = Gray {
                data: &data,
                width: w,
                height: h,
            };
            let mut out = Vec::new();
            binomial5(&img, &mut Vec::new(), &mut out);
            assert_eq!(out, plain(&data, w, h), "{w}x{h}");
        }
        // Saturated input stays in range.
        let data = vec![255u8; 40];
        let mut out = Vec::new();
        binomial5(
            &Gray {
                data: &data,
                width: 8,
                height: 5,
            },
            &mut Vec::new(),
            &mut out,
        );
        assert!(out.iter().all(|&v| v == 255));
    }
}
