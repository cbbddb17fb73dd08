//! From x-corner candidates to the board's grid: neighbours that share a chessboard edge, a
//! grid grown from a seed by consistent step vectors, and the `cols x rows` window (ordered by
//! the `order` module).

use super::gray::Gray;
use super::order;
use std::collections::{HashMap, VecDeque};

/// A candidate x-corner (pixel centres at integers).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Candidate {
    pub p: [f32; 2],
    pub response: f32,
}

/// The gates of grid building (from [`super::ChessboardConfig`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct GridParams {
    /// Nearest candidates examined as neighbours of each candidate.
    pub nearest: usize,
    /// Smallest grey-level step across a shared edge and between adjacent squares.
    pub min_edge_contrast: f32,
    /// Candidates closer than this are not neighbours, pixels.
    pub min_spacing_px: f32,
    /// Cosine of the largest angle between a step and the predicted grid direction.
    pub min_step_cos: f32,
    /// Largest ratio between a step's length and the predicted step's (and its inverse).
    pub max_step_ratio: f32,
    /// Seeds tried before giving up.
    pub max_seeds: usize,
}

/// Reused buffers of grid building.
#[derive(Debug, Default)]
pub(super) struct GridScratch {
    near: Vec<(f32, u32)>,
    nbrs: Vec<[u32; 4]>,
    n_nbrs: Vec<u8>,
    label: Vec<Option<(i32, i32)>>,
    steps: Vec<[[f32; 2]; 2]>,
    tried: Vec<bool>,
    queue: VecDeque<u32>,
    by_label: HashMap<(i32, i32), u32>,
    members: Vec<u32>,
    dense: Vec<Option<u32>>,
    order: Vec<u32>,
    window: Vec<[f32; 2]>,
    cells: Vec<f32>,
    windows: Vec<Window>,
}

/// A complete window of the labelled grid: its summed response and its offset.
#[derive(Debug, Clone, Copy)]
struct Window {
    score: f32,
    oi: usize,
    oj: usize,
    transposed: bool,
}

/// Complete windows checked per component, strongest first.
const MAX_WINDOWS: usize = 8;

const NONE: u32 = u32::MAX;

fn sub(a: [f32; 2], b: [f32; 2]) -> [f32; 2] {
    [a[0] - b[0], a[1] - b[1]]
}
fn dot(a: [f32; 2], b: [f32; 2]) -> f32 {
    a[0] * b[0] + a[1] * b[1]
}
fn cross(a: [f32; 2], b: [f32; 2]) -> f32 {
    a[0] * b[1] - a[1] * b[0]
}
fn norm(a: [f32; 2]) -> f32 {
    dot(a, a).sqrt()
}

/// Whether the segment `a`-`b` runs along one chessboard edge: at a quarter, half and three
/// quarters of the way, the two points a fifth of its length to either side differ by at least
/// `min_contrast` with the same sign, and the weakest step is at least half the strongest. A
/// diagonal (through a square) reads equal sides; two steps along an edge line flip the sign at
/// the corner between.
pub(super) fn shares_edge(img: &Gray<'_>, a: [f32; 2], b: [f32; 2], min_contrast: f32) -> bool {
    let d = sub(b, a);
    let len = norm(d);
    if len.is_nan() || len <= 1.0 {
        return false;
    }
    let off = (0.2 * len).clamp(1.5, 8.0) / len;
    let n = [-d[1] * off, d[0] * off];
    let mut lo = f32::INFINITY;
    let mut hi = 0.0f32;
    let mut sign = 0.0f32;
    for f in [0.25f32, 0.5, 0.75] {
        let p = [a[0] + f * d[0], a[1] + f * d[1]];
        let s = img.bilinear(p[0] + n[0], p[1] + n[1]) - img.bilinear(p[0] - n[0], p[1] - n[1]);
        if sign == 0.0 {
            sign = s.signum();
        }
        if s * sign <= 0.0 {
            return false;
        }
        lo = lo.min(s.abs());
        hi = hi.max(s.abs());
    }
    lo >= min_contrast && lo >= 0.5 * hi
}

/// Up to four neighbours of every candidate that share an edge with it, kept only where both
/// ends chose each other.
fn link_neighbours(
    img: &Gray<'_>,
    cands: &[Candidate],
    params: &GridParams,
    scratch: &mut GridScratch,
) {
    let n = cands.len();
    scratch.nbrs.clear();
    scratch.nbrs.resize(n, [NONE; 4]);
    scratch.n_nbrs.clear();
    scratch.n_nbrs.resize(n, 0);
    let min_d2 = params.min_spacing_px * params.min_spacing_px;
    let cos_same = 25.0f32.to_radians().cos();
    for (i, ci) in cands.iter().enumerate() {
        scratch.near.clear();
        for (j, cj) in cands.iter().enumerate() {
            let d = sub(cj.p, ci.p);
            let d2 = dot(d, d);
            if j != i && d2 >= min_d2 {
                scratch.near.push((d2, j as u32));
            }
        }
        let k = params.nearest.min(scratch.near.len());
        if k == 0 {
            continue;
        }
        if k < scratch.near.len() {
            scratch
                .near
                .select_nth_unstable_by(k - 1, |a, b| a.0.total_cmp(&b.0));
            scratch.near.truncate(k);
        }
        scratch.near.sort_by(|a, b| a.0.total_cmp(&b.0));
        // One neighbour per direction (a cone of 25 deg): the nearest candidate in it that shares
        // an edge with this one, unless a farther one that also does responds more than twice
        // as strongly. On noisy images a noise saddle near the edge line (a few times weaker
        // than a corner) can be nearer than the true neighbour; two corners of one board differ
        // by far less, and a farther corner in the cone (two steps away on a skewed grid) can
        // pass the edge test, so only a clearly stronger one takes the place.
        let mut chosen = [NONE; 4];
        let mut count = 0usize;
        for &(d2, j) in &scratch.near {
            let Some(cj) = cands.get(j as usize) else {
                continue;
            };
            let d = sub(cj.p, ci.p);
            let len = d2.sqrt();
            let same_cone = chosen[..count].iter().position(|&c| {
                cands.get(c as usize).is_some_and(|cc| {
                    let e = sub(cc.p, ci.p);
                    dot(e, d) > cos_same * norm(e) * len
                })
            });
            let stronger = |k: usize| {
                cands
                    .get(chosen[k] as usize)
                    .is_some_and(|cc| cj.response > 2.0 * cc.response)
            };
            match same_cone {
                Some(k)
                    if stronger(k) && shares_edge(img, ci.p, cj.p, params.min_edge_contrast) =>
                {
                    chosen[k] = j;
                }
                None if count < 4 && shares_edge(img, ci.p, cj.p, params.min_edge_contrast) => {
                    chosen[count] = j;
                    count += 1;
                }
                _ => {}
            }
        }
        scratch.nbrs[i] = chosen;
    }
    // Mutual links only.
    for i in 0..n {
        let mut kept = [NONE; 4];
        let mut count = 0;
        for &j in &scratch.nbrs[i] {
            if j != NONE
                && scratch
                    .nbrs
                    .get(j as usize)
                    .is_some_and(|nb| nb.contains(&(i as u32)))
            {
                kept[count] = j;
                count += 1;
            }
        }
        scratch.n_nbrs[i] = count as u8;
        scratch.nbrs[i] = kept;
    }
}

/// Labels the connected grid around `seed` with integer coordinates; the labelled candidates
/// go to `scratch.members`. Returns false if the seed has no usable pair of directions.
fn grow(cands: &[Candidate], seed: usize, params: &GridParams, scratch: &mut GridScratch) -> bool {
    scratch.members.clear();
    scratch.by_label.clear();
    scratch.queue.clear();
    let Some(sc) = cands.get(seed) else {
        return false;
    };
    let nb = scratch.nbrs[seed];
    let Some(first) = cands.get(nb[0] as usize) else {
        return false;
    };
    let eu = sub(first.p, sc.p);
    // The other direction: the neighbour most nearly perpendicular to the first.
    let mut ev = [-eu[1], eu[0]];
    let mut best = 0.7f32;
    for &j in &nb[1..] {
        if let Some(c) = cands.get(j as usize) {
            let d = sub(c.p, sc.p);
            let cos = (dot(d, eu) / (norm(d) * norm(eu))).abs();
            if cos < best {
                best = cos;
                ev = if cross(eu, d) > 0.0 {
                    d
                } else {
                    [-d[0], -d[1]]
                };
            }
        }
    }
    scratch.label[seed] = Some((0, 0));
    scratch.steps[seed] = [eu, ev];
    scratch.by_label.insert((0, 0), seed as u32);
    scratch.members.push(seed as u32);
    scratch.queue.push_back(seed as u32);
    while let Some(a) = scratch.queue.pop_front() {
        let a = a as usize;
        let (Some(la), Some(ca)) = (scratch.label[a], cands.get(a)) else {
            continue;
        };
        let [eu, ev] = scratch.steps[a];
        for &b in &scratch.nbrs[a] {
            let Some(cb) = cands.get(b as usize) else {
                continue;
            };
            let d = sub(cb.p, ca.p);
            let ld = norm(d);
            let (nu, nv) = (norm(eu), norm(ev));
            if !(ld > 0.0 && nu > 0.0 && nv > 0.0) {
                continue;
            }
            let (cu, cv) = (dot(d, eu) / (ld * nu), dot(d, ev) / (ld * nv));
            let (along_u, c, ratio) = if cu.abs() >= cv.abs() {
                (true, cu, ld / nu)
            } else {
                (false, cv, ld / nv)
            };
            if c.abs() < params.min_step_cos
                || ratio > params.max_step_ratio
                || ratio * params.max_step_ratio < 1.0
            {
                continue;
            }
            let s = if c > 0.0 { 1 } else { -1 };
            let lb = if along_u {
                (la.0 + s, la.1)
            } else {
                (la.0, la.1 + s)
            };
            let bi = b as usize;
            if scratch.label[bi].is_some() {
                continue;
            }
            if scratch.by_label.contains_key(&lb) {
                continue;
            }
            let sd = if s > 0 { d } else { [-d[0], -d[1]] };
            scratch.label[bi] = Some(lb);
            scratch.steps[bi] = if along_u { [sd, ev] } else { [eu, sd] };
            scratch.by_label.insert(lb, b);
            scratch.members.push(b);
            scratch.queue.push_back(b);
        }
    }
    true
}

/// Finds a complete `cols x rows` grid of candidates and writes its corners to `out` in
/// OpenCV's order; false (and `out` empty) when no seed grows one.
pub(super) fn find_board(
    img: &Gray<'_>,
    cands: &[Candidate],
    cols: usize,
    rows: usize,
    params: &GridParams,
    scratch: &mut GridScratch,
    out: &mut Vec<[f32; 2]>,
) -> bool {
    out.clear();
    let n = cands.len();
    if n < cols * rows {
        return false;
    }
    link_neighbours(img, cands, params, scratch);
    scratch.label.clear();
    scratch.label.resize(n, None);
    scratch.steps.clear();
    scratch.steps.resize(n, [[0.0; 2]; 2]);
    scratch.tried.clear();
    scratch.tried.resize(n, false);
    // Seeds: candidates with three or more links, strongest first (the candidates come sorted).
    scratch.order.clear();
    scratch
        .order
        .extend((0..n as u32).filter(|&i| scratch.n_nbrs[i as usize] >= 3));
    let mut seeds_tried = 0;
    for oi in 0..scratch.order.len() {
        let seed = scratch.order[oi] as usize;
        if scratch.tried[seed] {
            continue;
        }
        if seeds_tried == params.max_seeds {
            break;
        }
        seeds_tried += 1;
        if !grow(cands, seed, params, scratch) {
            continue;
        }
        for &m in &scratch.members {
            scratch.tried[m as usize] = true;
        }
        if scratch.members.len() >= cols * rows
            && select_window(img, cands, cols, rows, params, scratch, out)
        {
            return true;
        }
        // Labels are per component: clear this one's before the next seed.
        for &m in &scratch.members {
            scratch.label[m as usize] = None;
        }
    }
    out.clear();
    false
}

/// Lays the labelled component out as a dense grid in `scratch.dense`; its size `(gw, gh)`, or
/// `None` for an empty or implausibly sparse component.
fn densify(cands: &[Candidate], scratch: &mut GridScratch) -> Option<(usize, usize, i32, i32)> {
    let labels = || {
        scratch
            .members
            .iter()
            .filter_map(|&m| scratch.label[m as usize])
    };
    let i0 = labels().map(|l| l.0).min()?;
    let i1 = labels().map(|l| l.0).max()?;
    let j0 = labels().map(|l| l.1).min()?;
    let j1 = labels().map(|l| l.1).max()?;
    let (gw, gh) = ((i1 - i0 + 1) as usize, (j1 - j0 + 1) as usize);
    if gw.saturating_mul(gh) > 16 * cands.len().max(64) {
        return None;
    }
    scratch.dense.clear();
    scratch.dense.resize(gw * gh, None);
    for &m in &scratch.members {
        if let Some((i, j)) = scratch.label[m as usize] {
            scratch.dense[(j - j0) as usize * gw + (i - i0) as usize] = Some(m);
        }
    }
    Some((gw, gh, i0, j0))
}

/// Every complete `cols x rows` window of the dense grid (rows of the pattern along i, or
/// along j when transposed) with its summed response into `scratch.windows`, strongest first.
fn complete_windows(
    cands: &[Candidate],
    cols: usize,
    rows: usize,
    gw: usize,
    gh: usize,
    scratch: &mut GridScratch,
) {
    let dense = &scratch.dense;
    let at = |i: usize, j: usize| dense.get(j * gw + i).copied().flatten();
    scratch.windows.clear();
    for transposed in [false, true] {
        let (wi, wj) = if transposed {
            (rows, cols)
        } else {
            (cols, rows)
        };
        if wi > gw || wj > gh {
            continue;
        }
        for oj in 0..=gh - wj {
            'off: for oi in 0..=gw - wi {
                let mut score = 0.0;
                for j in oj..oj + wj {
                    for i in oi..oi + wi {
                        match at(i, j).and_then(|m| cands.get(m as usize)) {
                            Some(c) => score += c.response,
                            None => continue 'off,
                        }
                    }
                }
                scratch.windows.push(Window {
                    score,
                    oi,
                    oj,
                    transposed,
                });
            }
        }
        // A square pattern's transposed windows are the same windows; the order may transpose.
        if cols == rows {
            break;
        }
    }
    scratch.windows.sort_by(|a, b| b.score.total_cmp(&a.score));
}

/// The strongest complete `cols x rows` window of the labelled component that passes the cell
/// check, ordered as OpenCV orders it, into `out`. The grown grid is often larger than the
/// pattern (on the real photos, up to nine extra corners: T-junctions where the squares meet
/// the white margin, which pass the edge test), hence the choice by summed response.
fn select_window(
    img: &Gray<'_>,
    cands: &[Candidate],
    cols: usize,
    rows: usize,
    params: &GridParams,
    scratch: &mut GridScratch,
    out: &mut Vec<[f32; 2]>,
) -> bool {
    let Some((gw, gh, _, _)) = densify(cands, scratch) else {
        return false;
    };
    complete_windows(cands, cols, rows, gw, gh, scratch);
    let dense = &scratch.dense;
    let at = |i: usize, j: usize| dense.get(j * gw + i).copied().flatten();
    for wk in 0..scratch.windows.len().min(MAX_WINDOWS) {
        let Window {
            oi, oj, transposed, ..
        } = scratch.windows[wk];
        // window[r * cols + c]: row r, column c of the pattern (before choosing among the
        // flips).
        scratch.window.clear();
        for r in 0..rows {
            for c in 0..cols {
                let (i, j) = if transposed {
                    (oi + r, oj + c)
                } else {
                    (oi + c, oj + r)
                };
                if let Some(cand) = at(i, j).and_then(|m| cands.get(m as usize)) {
                    scratch.window.push(cand.p);
                }
            }
        }
        if scratch.window.len() == cols * rows
            && order::order_board(
                img,
                &scratch.window,
                cols,
                rows,
                params.min_edge_contrast,
                &mut scratch.cells,
                out,
            )
        {
            return true;
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edge_test_links_grid_neighbours_only() {
        // 10 px squares from (20, 20), top-left dark; inner corners at 29.5 + 10 k.
        let (w, h) = (100usize, 90usize);
        let mut data = vec![200u8; w * h];
        for y in 20..70 {
            for x in 20..80 {
                if ((x - 20) / 10 + (y - 20) / 10) % 2 == 0 {
                    data[y * w + x] = 30;
                }
            }
        }
        let img = Gray {
            data: &data,
            width: w,
            height: h,
        };
        let c = |i: f32, j: f32| [29.5 + 10.0 * i, 29.5 + 10.0 * j];
        assert!(shares_edge(&img, c(1.0, 1.0), c(2.0, 1.0), 8.0), "right");
        assert!(shares_edge(&img, c(1.0, 1.0), c(1.0, 2.0), 8.0), "down");
        assert!(
            !shares_edge(&img, c(1.0, 1.0), c(2.0, 2.0), 8.0),
            "diagonal"
        );
        assert!(
            !shares_edge(&img, c(0.0, 1.0), c(2.0, 1.0), 8.0),
            "two steps"
        );
        assert!(!shares_edge(&img, c(1.0, 1.0), c(1.0, 1.0), 8.0), "itself");
        // Contrast below the gate.
        assert!(!shares_edge(&img, c(1.0, 1.0), c(2.0, 1.0), 200.0));
    }
}
