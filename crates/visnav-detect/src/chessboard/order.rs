//! The found window's check (adjacent cells alternate dark and light) and OpenCV's corner
//! order among its flips (see the module docs of [`super`] for the rule and where it was
//! checked).

use super::gray::Gray;

fn sub(a: [f32; 2], b: [f32; 2]) -> [f32; 2] {
    [a[0] - b[0], a[1] - b[1]]
}
fn cross(a: [f32; 2], b: [f32; 2]) -> f32 {
    a[0] * b[1] - a[1] * b[0]
}

/// Mean grey level of the cell spanned by four corners: its centre and the four points halfway
/// from the centre to each corner.
fn cell_value(img: &Gray<'_>, q: [[f32; 2]; 4]) -> f32 {
    let c = [
        (q[0][0] + q[1][0] + q[2][0] + q[3][0]) / 4.0,
        (q[0][1] + q[1][1] + q[2][1] + q[3][1]) / 4.0,
    ];
    let mut s = img.bilinear(c[0], c[1]);
    for p in q {
        s += img.bilinear(0.5 * (c[0] + p[0]), 0.5 * (c[1] + p[1]));
    }
    s / 5.0
}

/// The parity `(r + c) % 2` of the dark cells of the `cols x rows` corners `g` (row-major), or
/// `None` unless every cell differs from each of its four neighbours by at least `min_contrast`
/// in the alternating sense. `cells` is scratch.
fn dark_parity(
    img: &Gray<'_>,
    g: &[[f32; 2]],
    cols: usize,
    rows: usize,
    min_contrast: f32,
    cells: &mut Vec<f32>,
) -> Option<usize> {
    let (cw, ch) = (cols - 1, rows - 1);
    let p = |r: usize, c: usize| g.get(r * cols + c).copied().unwrap_or([0.0; 2]);
    cells.clear();
    for r in 0..ch {
        for c in 0..cw {
            cells.push(cell_value(
                img,
                [p(r, c), p(r, c + 1), p(r + 1, c + 1), p(r + 1, c)],
            ));
        }
    }
    // The parity whose cells are darker on average.
    let mut sums = [0.0f32; 2];
    let mut counts = [0.0f32; 2];
    for r in 0..ch {
        for c in 0..cw {
            sums[(r + c) % 2] += cells[r * cw + c];
            counts[(r + c) % 2] += 1.0;
        }
    }
    let parity = usize::from(sums[1] * counts[0] < sums[0] * counts[1]);
    for r in 0..ch {
        for c in 0..cw {
            let v = cells[r * cw + c];
            for (rr, cc) in [(r + 1, c), (r, c + 1)] {
                if rr < ch && cc < cw {
                    let u = cells[rr * cw + cc];
                    let step = if (r + c) % 2 == parity { u - v } else { v - u };
                    if step < min_contrast {
                        return None;
                    }
                }
            }
        }
    }
    Some(parity)
}

/// One of the grid's orders: rows flipped, columns flipped, transposed (square patterns only).
type Orientation = [bool; 3];

/// The grid position `(row, column)` of corner `(r, c)` of the order `o`.
fn source(o: Orientation, cols: usize, rows: usize, r: usize, c: usize) -> (usize, usize) {
    let (r, c) = if o[2] { (c, r) } else { (r, c) };
    (
        if o[0] { rows - 1 - r } else { r },
        if o[1] { cols - 1 - c } else { c },
    )
}

/// OpenCV's order among the grid's flips (and transpositions, for a square pattern):
/// `(p[cols-1] - p[0]) x (p[cols] - p[cols-1]) > 0` (rows run clockwise to the next row in image
/// coordinates, y down), then the first corner's cell dark (the corner of a black corner square,
/// as OpenCV starts from a corner quad), then the first row above the last, then the topmost
/// first corner.
fn choose_order(g: &[[f32; 2]], cols: usize, rows: usize, dark: usize) -> Option<Orientation> {
    let p = |r: usize, c: usize| g.get(r * cols + c).copied().unwrap_or([0.0; 2]);
    let mut best: Option<((bool, bool, f32), Orientation)> = None;
    for t in [false, true] {
        if t && cols != rows {
            break;
        }
        for f in [[false, false], [false, true], [true, false], [true, true]] {
            let o = [f[0], f[1], t];
            let q = |r: usize, c: usize| {
                let (gr, gc) = source(o, cols, rows, r, c);
                p(gr, gc)
            };
            let (p0, p1, p2) = (q(0, 0), q(0, cols - 1), q(1, 0));
            if cross(sub(p1, p0), sub(p2, p1)) <= 0.0 {
                continue;
            }
            // The cell between corners (0, 0) and (1, 1) of the order, in grid cells.
            let (a, b) = (source(o, cols, rows, 0, 0), source(o, cols, rows, 1, 1));
            let first_dark = (a.0.min(b.0) + a.1.min(b.1)) % 2 == dark;
            let top_first = q(rows - 1, 0)[1] >= p0[1];
            // Decides for square patterns only: OpenCV 5.1 then starts at the topmost of the
            // remaining first corners (on the three 6x6 boards of the golden file; its choice
            // there comes from its quad traversal, so this matches it rather than derives it).
            let key = (first_dark, top_first, -p0[1]);
            if best.is_none_or(|(k, _)| key > k) {
                best = Some((key, o));
            }
        }
    }
    best.map(|(_, o)| o)
}

/// Checks the `cols x rows` corners `g` (row-major in the grid's own labelling) and writes them
/// to `out` in OpenCV's order; false (and `out` empty) if the cells do not alternate.
pub(super) fn order_board(
    img: &Gray<'_>,
    g: &[[f32; 2]],
    cols: usize,
    rows: usize,
    min_contrast: f32,
    cells: &mut Vec<f32>,
    out: &mut Vec<[f32; 2]>,
) -> bool {
    out.clear();
    if cols < 2 || rows < 2 || g.len() != cols * rows {
        return false;
    }
    let Some(o) = dark_parity(img, g, cols, rows, min_contrast, cells)
        .and_then(|dark| choose_order(g, cols, rows, dark))
    else {
        return false;
    };
    for r in 0..rows {
        for c in 0..cols {
            let (gr, gc) = source(o, cols, rows, r, c);
            if let Some(&q) = g.get(gr * cols + gc) {
                out.push(q);
            }
        }
    }
    out.len() == cols * rows
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 6 x 5 squares board of 10 px squares from (20, 20), top-left dark (5 x 4 inner
    /// corners, odd x even as OpenCV's 9x6), and its inner corners row-major from the top-left.
    fn board() -> (Vec<u8>, Vec<[f32; 2]>) {
        let (w, h) = (100usize, 90usize);
        let mut img = vec![200u8; w * h];
        for y in 20..70 {
            for x in 20..80 {
                if ((x - 20) / 10 + (y - 20) / 10) % 2 == 0 {
                    img[y * w + x] = 30;
                }
            }
        }
        let corners = (0..4)
            .flat_map(|r| (0..5).map(move |c| [29.5 + 10.0 * c as f32, 29.5 + 10.0 * r as f32]))
            .collect();
        (img, corners)
    }

    #[test]
    fn order_does_not_depend_on_the_grids_labelling() {
        let (data, truth) = board();
        let img = Gray {
            data: &data,
            width: 100,
            height: 90,
        };
        let (cols, rows) = (5usize, 4usize);
        let mut cells = Vec::new();
        for o in [
            [false, false, false],
            [true, false, false],
            [false, true, false],
            [true, true, false],
        ] {
            let g: Vec<[f32; 2]> = (0..rows)
                .flat_map(|r| (0..cols).map(move |c| (r, c)))
                .map(|(r, c)| {
                    let (gr, gc) = source(o, cols, rows, r, c);
                    truth[gr * cols + gc]
                })
                .collect();
            let mut out = Vec::new();
            assert!(order_board(&img, &g, cols, rows, 8.0, &mut cells, &mut out));
            assert_eq!(out, truth, "labelling {o:?}");
        }
    }

    #[test]
    fn cells_that_do_not_alternate_are_rejected() {
        let (_, truth) = board();
        let flat = vec![120u8; 100 * 90];
        let img = Gray {
            data: &flat,
            width: 100,
            height: 90,
        };
        let mut out = Vec::new();
        assert!(!order_board(
            &img,
            &truth,
            5,
            4,
            8.0,
            &mut Vec::new(),
            &mut out
        ));
        assert!(out.is_empty());
    }
}
