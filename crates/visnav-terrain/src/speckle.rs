//! Speckle removal for disparity maps: small connected regions of similar disparity are almost
//! always mismatches (the idea of OpenCV's `filterSpeckles`; Hirschmüller 2008, section 4.1,
//! removes "peaks" the same way).

use visnav_image::Image;

/// Invalidates (sets to NaN) every 4-connected region of valid disparities, where neighbours
/// differ by at most `max_diff_px`, that has fewer than `min_region_px` pixels. Returns the
/// number of pixels invalidated. `labels` and `stack` are scratch buffers, kept by the caller
/// to avoid allocating per frame.
pub fn filter_speckles(
    disparity: &mut Image<f32>,
    max_diff_px: f32,
    min_region_px: usize,
    labels: &mut Vec<u32>,
    stack: &mut Vec<usize>,
) -> usize {
    let (w, h) = (disparity.width() as usize, disparity.height() as usize);
    let d = disparity.as_mut_slice();
    labels.clear();
    labels.resize(w * h, 0);
    let mut region = Vec::new();
    let mut removed = 0;
    let mut next = 1u32;
    for start in 0..w * h {
        if labels[start] != 0 || !d[start].is_finite() {
            continue;
        }
        region.clear();
        stack.clear();
        stack.push(start);
        labels[start] = next;
        while let Some(i) = stack.pop() {
            region.push(i);
            let (x, y) = (i % w, i / w);
            let di = d[i];
            let mut visit = |j: usize| {
                if labels[j] == 0 && d[j].is_finite() && (d[j] - di).abs() <= max_diff_px {
                    labels[j] = next;
                    stack.push(j);
                }
            };
            if x > 0 {
                visit(i - 1);
            }
            if x + 1 < w {
                visit(i + 1);
            }
            if y > 0 {
                visit(i - w);
            }
            if y + 1 < h {
                visit(i + w);
            }
        }
        if region.len() < min_region_px {
            for &i in &region {
                d[i] = f32::NAN;
            }
            removed += region.len();
        }
        next = next.wrapping_add(1).max(1);
    }
    removed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_islands_go_large_regions_stay() {
        let mut img = Image::<f32>::new(20, 10, 1).unwrap();
        img.as_mut_slice().fill(30.0);
        // A 2x2 island of a different disparity and a NaN hole.
        for (x, y) in [(5, 5), (6, 5), (5, 6), (6, 6)] {
            img.as_mut_slice()[y * 20 + x] = 80.0;
        }
        img.as_mut_slice()[3] = f32::NAN;
        let removed = filter_speckles(&mut img, 1.0, 10, &mut Vec::new(), &mut Vec::new());
        assert_eq!(removed, 4);
        assert!(img.as_slice()[5 * 20 + 5].is_nan());
        assert_eq!(img.as_slice()[0], 30.0);
        assert_eq!(
            img.as_slice().iter().filter(|v| v.is_finite()).count(),
            200 - 5
        );
    }
}
