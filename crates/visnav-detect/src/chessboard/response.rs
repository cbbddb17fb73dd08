//! The ChESS x-corner response (Bennett and Lasenby 2014) and its local maxima.
//!
//! Sixteen samples `s_0 .. s_15` on a circle of radius `r` around the pixel (angles `2 pi n / 16`,
//! rounded to whole pixels) and the five-pixel cross at its centre give
//!
//! ```text
//! SR = sum_{n<4} |(s_n + s_{n+8}) - (s_{n+4} + s_{n+12})|   sum response: opposite quadrants alike
//! DR = sum_{n<8} |s_n - s_{n+8}|                            diff response: an edge's two halves differ
//! MR = |mean(s) - mean(cross)|                              mean response: a blob or a spot
//! R  = SR - DR - 16 MR
//! ```
//!
//! At an x-corner (two dark and two bright sectors meeting, whatever their angles) the ring's
//! opposite samples are equal, so `DR` is near 0 while `SR` is up to eight times the contrast; on
//! an edge `DR` cancels `SR`, and on a blob or a line end `MR` does. `R` is in grey levels.

use super::gray::Gray;

/// Samples on the ring.
pub(super) const RING: usize = 16;

/// The ring's pixel offsets `(dx, dy)` for `radius` (angle 0 along +x, then toward +y).
pub(super) fn ring_offsets(radius: u32) -> [(isize, isize); RING] {
    let r = f64::from(radius);
    std::array::from_fn(|n| {
        let a = std::f64::consts::TAU * n as f64 / RING as f64;
        (
            (r * a.cos()).round() as isize,
            (r * a.sin()).round() as isize,
        )
    })
}

/// Five times the response of every pixel into `out` (`width * height`, row-major; `5 R` is a
/// whole number): 0 within `radius` of the border, where the ring leaves the image. `ring` must come from [`ring_offsets`] with
/// the same `radius`; `rows` is scratch.
///
/// Each term of `R` is computed for a whole row at once (one pass per ring pair over aligned
/// row slices, which the compiler vectorises), rather than pixel by pixel, in 16-bit integers:
/// `SR, DR <= 2040`, the ring's sum `<= 4080`, and `5 R = 5 (SR - DR) - |5 sum - 16 cross|`
/// lies in `[-30600, 10200]`, so no intermediate leaves `i16` (eight lanes per SSE2 register).
pub(super) fn chess_response(
    img: &Gray<'_>,
    ring: &[(isize, isize); RING],
    radius: usize,
    rows: &mut Vec<i16>,
    out: &mut Vec<i16>,
) {
    let (w, h) = (img.width, img.height);
    out.clear();
    out.resize(w * h, 0);
    let r = radius.max(1);
    if w <= 2 * r || h <= 2 * r || img.data.len() < w * h {
        return;
    }
    let n = w - 2 * r;
    rows.clear();
    rows.resize(3 * n, 0);
    let (sr, rest) = rows.split_at_mut(n);
    let (dr, sum) = rest.split_at_mut(n);
    let empty: &[u8] = &[];
    for y in r..h - r {
        // Row slices aligned so that element i of each is pixel (r + i + dx, y + dy).
        let at = |dx: isize, dy: isize| -> &[u8] {
            let row = (y as isize + dy) as usize;
            let start = row * w + (r as isize + dx) as usize;
            img.data.get(start..start + n).unwrap_or(empty)
        };
        let s: [&[u8]; RING] = std::array::from_fn(|k| at(ring[k].0, ring[k].1));
        let (c, up, down, left, right) = (at(0, 0), at(0, -1), at(0, 1), at(-1, 0), at(1, 0));
        let Some(o) = out.get_mut(y * w + r..y * w + r + n) else {
            continue;
        };
        if s.iter().any(|v| v.len() != n) || [c, up, down, left, right].iter().any(|v| v.len() != n)
        {
            continue;
        }
        sr.fill(0);
        dr.fill(0);
        sum.fill(0);
        // SR and the ring's sum: |(s_k + s_k+8) - (s_k+4 + s_k+12)| for k < 4.
        for k in 0..4 {
            let it = sr
                .iter_mut()
                .zip(sum.iter_mut())
                .zip(s[k].iter().zip(s[k + 8]))
                .zip(s[k + 4].iter().zip(s[k + 12]));
            for (((o, t), (&a, &b)), (&c, &d)) in it {
                let p = i16::from(a) + i16::from(b);
                let q = i16::from(c) + i16::from(d);
                *o += (p - q).abs();
                *t += p + q;
            }
        }
        // DR: |s_k - s_k+8| for k < 8.
        for k in 0..8 {
            for (o, (&a, &b)) in dr.iter_mut().zip(s[k].iter().zip(s[k + 8])) {
                *o += (i16::from(a) - i16::from(b)).abs();
            }
        }
        // R = SR - DR - |16 ring mean - 16 cross mean|, times 5 to keep the cross mean whole.
        let cross = c.iter().zip(up).zip(down).zip(left.iter().zip(right)).map(
            |(((&c, &u), &d), (&l, &r))| {
                i16::from(c) + i16::from(u) + i16::from(d) + i16::from(l) + i16::from(r)
            },
        );
        for ((((o, &a), &b), &t), x) in o
            .iter_mut()
            .zip(sr.iter())
            .zip(dr.iter())
            .zip(sum.iter())
            .zip(cross)
        {
            *o = 5 * (a - b) - (5 * t - 16 * x).abs();
        }
    }
}

/// A local maximum of the response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Peak {
    /// Pixel column.
    pub x: u32,
    /// Pixel row.
    pub y: u32,
    /// ChESS response, grey levels.
    pub response: f32,
}

/// Pixels whose response exceeds `min_response` and is the largest in the
/// `(2 nms_radius + 1)^2` window around them (ties go to the first in raster order), strongest
/// first, at most `max_peaks`. `resp` holds `5 R` as [`chess_response`] writes it.
pub(super) fn local_maxima(
    resp: &[i16],
    width: usize,
    height: usize,
    nms_radius: usize,
    min_response: f32,
    max_peaks: usize,
    out: &mut Vec<Peak>,
) {
    out.clear();
    if resp.len() < width * height || width == 0 {
        return;
    }
    // R > min_response  <=>  5 R > floor(5 min_response) for whole 5 R.
    let thr = (5.0 * f64::from(min_response))
        .floor()
        .min(f64::from(i16::MAX)) as i16;
    let k = nms_radius as isize;
    const CHUNK: usize = 32;
    for y in 0..height {
        let row = &resp[y * width..(y + 1) * width];
        for (ci, chunk) in row.chunks(CHUNK).enumerate() {
            // Most of the image is below the threshold: skip it a chunk at a time (a max
            // reduction, which vectorises).
            if chunk.iter().fold(i16::MIN, |a, &b| a.max(b)) <= thr {
                continue;
            }
            for (xi, &v) in chunk.iter().enumerate() {
                if v <= thr {
                    continue;
                }
                let x = ci * CHUNK + xi;
                if is_window_max(resp, width, height, x, y, k, v) {
                    out.push(Peak {
                        x: x as u32,
                        y: y as u32,
                        response: f32::from(v) * 0.2,
                    });
                }
            }
        }
    }
    out.sort_by(|a, b| b.response.total_cmp(&a.response));
    out.truncate(max_peaks);
}

/// Whether `v`, the response at `(x, y)`, beats every other in the window of radius `k`
/// (strictly those before it in raster order).
fn is_window_max(
    resp: &[i16],
    width: usize,
    height: usize,
    x: usize,
    y: usize,
    k: isize,
    v: i16,
) -> bool {
    for dy in -k..=k {
        let yy = y as isize + dy;
        if yy < 0 || yy >= height as isize {
            continue;
        }
        for dx in -k..=k {
            let xx = x as isize + dx;
            if xx < 0 || xx >= width as isize || (dx == 0 && dy == 0) {
                continue;
            }
            let u = resp[yy as usize * width + xx as usize];
            let earlier = dy < 0 || (dy == 0 && dx < 0);
            if u > v || (earlier && u == v) {
                return false;
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The response computed pixel by pixel with bounds-checked reads, the plain version of
    /// [`chess_response`].
    fn plain_response(img: &Gray<'_>, radius: usize) -> Vec<f32> {
        let ring = ring_offsets(radius as u32);
        let (w, h) = (img.width, img.height);
        let mut out = vec![0.0f32; w * h];
        let px = |x: isize, y: isize| i32::from(img.data[y as usize * w + x as usize]);
        for y in radius..h.saturating_sub(radius) {
            for x in radius..w.saturating_sub(radius) {
                let (x, y) = (x as isize, y as isize);
                let s: [i32; RING] = std::array::from_fn(|k| px(x + ring[k].0, y + ring[k].1));
                let sr: i32 = (0..4)
                    .map(|n| (s[n] + s[n + 8] - s[n + 4] - s[n + 12]).abs())
                    .sum();
                let dr: i32 = (0..8).map(|n| (s[n] - s[n + 8]).abs()).sum();
                let ring_mean = s.iter().sum::<i32>() as f64 / 16.0;
                let cross = (px(x, y) + px(x - 1, y) + px(x + 1, y) + px(x, y - 1) + px(x, y + 1))
                    as f64
                    / 5.0;
                let r = f64::from(sr - dr) - 16.0 * (ring_mean - cross).abs();
                out[y as usize * w + x as usize] = r as f32;
            }
        }
        out
    }

    fn noise_image(w: usize, h: usize, seed: u32) -> Vec<u8> {
        let mut s = seed;
        (0..w * h)
            .map(|_| {
                s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                (s >> 24) as u8
            })
            .collect()
    }

    #[test]
    fn ring_has_sixteen_distinct_offsets_at_the_radius() {
        for r in 3..=10u32 {
            let ring = ring_offsets(r);
            for (i, a) in ring.iter().enumerate() {
                for b in &ring[i + 1..] {
                    assert_ne!(a, b, "radius {r}");
                }
                let d = ((a.0 * a.0 + a.1 * a.1) as f64).sqrt();
                assert!((d - f64::from(r)).abs() < 0.75, "radius {r}: {a:?}");
            }
        }
    }

    #[test]
    fn response_matches_plain_version() {
        for (w, h, r) in [
            (40usize, 30usize, 5usize),
            (11, 11, 5),
            (12, 9, 3),
            (64, 48, 7),
        ] {
            let data = noise_image(w, h, (w * h + r) as u32);
            let img = Gray {
                data: &data,
                width: w,
                height: h,
            };
            let mut fast = Vec::new();
            chess_response(&img, &ring_offsets(r as u32), r, &mut Vec::new(), &mut fast);
            let plain = plain_response(&img, r);
            for (i, (a, b)) in fast.iter().zip(&plain).enumerate() {
                let a = f32::from(*a) / 5.0;
                assert!((a - b).abs() < 1e-3, "{w}x{h} r {r} at {i}: {a} vs {b}");
            }
        }
    }

    /// The extremes of every term (a full-contrast x-corner, a lone white pixel on black, a
    /// black pixel on white, one-pixel stripes) against the plain version: no 16-bit overflow.
    #[test]
    fn extreme_images_match_plain_version() {
        let (w, h) = (23usize, 23usize);
        let patterns: [&dyn Fn(usize, usize) -> u8; 5] = [
            &|x, y| if (x < 11) == (y < 11) { 255 } else { 0 },
            &|x, y| if x == 11 && y == 11 { 255 } else { 0 },
            &|x, y| {
                if (x as i32 - 11).abs() <= 1 && (y as i32 - 11).abs() <= 1 {
                    0
                } else {
                    255
                }
            },
            &|x, _| if x % 2 == 0 { 255 } else { 0 },
            &|x, y| if (x + y) % 2 == 0 { 255 } else { 0 },
        ];
        for (p, f) in patterns.iter().enumerate() {
            let data: Vec<u8> = (0..w * h).map(|i| f(i % w, i / w)).collect();
            let img = Gray {
                data: &data,
                width: w,
                height: h,
            };
            let mut fast = Vec::new();
            chess_response(&img, &ring_offsets(5), 5, &mut Vec::new(), &mut fast);
            let plain = plain_response(&img, 5);
            for (i, (a, b)) in fast.iter().zip(&plain).enumerate() {
                let a = f32::from(*a) / 5.0;
                assert!((a - b).abs() < 1e-3, "pattern {p} at {i}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn tiny_images_give_zero_response() {
        let data = vec![7u8; 6];
        let img = Gray {
            data: &data,
            width: 3,
            height: 2,
        };
        let mut out = Vec::new();
        chess_response(&img, &ring_offsets(5), 5, &mut Vec::new(), &mut out);
        assert_eq!(out, vec![0; 6]);
    }

    #[test]
    fn x_corner_responds_and_edge_does_not() {
        let (w, h) = (31usize, 31usize);
        let mut x = vec![0u8; w * h];
        let mut e = vec![0u8; w * h];
        for y in 0..h {
            for i in 0..w {
                let (dx, dy) = (i as f64 - 15.3, y as f64 - 14.8);
                x[y * w + i] = if (dx * dy) > 0.0 { 220 } else { 30 };
                e[y * w + i] = if dx > 0.0 { 220 } else { 30 };
            }
        }
        let mut rx = Vec::new();
        let mut re = Vec::new();
        let ring = ring_offsets(5);
        chess_response(
            &Gray {
                data: &x,
                width: w,
                height: h,
            },
            &ring,
            5,
            &mut Vec::new(),
            &mut rx,
        );
        chess_response(
            &Gray {
                data: &e,
                width: w,
                height: h,
            },
            &ring,
            5,
            &mut Vec::new(),
            &mut re,
        );
        let mut peaks = Vec::new();
        local_maxima(&rx, w, h, 3, 100.0, 10, &mut peaks);
        assert_eq!(peaks.len(), 1, "{peaks:?}");
        assert!((peaks[0].x as i32 - 15).abs() <= 1 && (peaks[0].y as i32 - 15).abs() <= 1);
        assert!(re.iter().all(|&v| v <= 0), "edge max {:?}", re.iter().max());
    }

    /// The chunked scan against a scan of every pixel (the plain version).
    #[test]
    fn maxima_match_a_scan_of_every_pixel() {
        let (w, h) = (77usize, 41usize);
        let mut s = 7u32;
        let resp: Vec<i16> = (0..w * h)
            .map(|_| {
                s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                // Mostly below the threshold, a few peaks and plateaus.
                let r = (s >> 20) as i16;
                if r > 3900 { r - 3800 } else { (r % 7) - 3 }
            })
            .collect();
        for thr in [0.0f32, 3.0, 20.0] {
            let mut got = Vec::new();
            local_maxima(&resp, w, h, 2, thr, 10_000, &mut got);
            let mut want = Vec::new();
            for y in 0..h {
                for x in 0..w {
                    let v = resp[y * w + x];
                    if f32::from(v) * 0.2 > thr && is_window_max(&resp, w, h, x, y, 2, v) {
                        want.push(Peak {
                            x: x as u32,
                            y: y as u32,
                            response: f32::from(v) * 0.2,
                        });
                    }
                }
            }
            want.sort_by(|a, b| b.response.total_cmp(&a.response));
            assert_eq!(got, want, "threshold {thr}");
            assert!(!got.is_empty());
        }
    }

    #[test]
    fn maxima_keep_one_of_a_plateau() {
        let (w, h) = (9usize, 7usize);
        let mut resp = vec![0i16; w * h];
        for i in [3 * w + 3, 3 * w + 4, 4 * w + 3] {
            resp[i] = 25;
        }
        let mut peaks = Vec::new();
        local_maxima(&resp, w, h, 2, 1.0, 10, &mut peaks);
        assert_eq!(
            peaks,
            vec![Peak {
                x: 3,
                y: 3,
                response: 5.0
            }]
        );
    }
}
