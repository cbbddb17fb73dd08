//! What the missions' fault injection shares: windows of the node's clock in which a fault is
//! on, and the marks a fault leaves in an image (a glint, an occluder).

use visnav_image::Image;

/// A fault during `[from_ns, to_ns)` of the node's clock.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaultWindow<F> {
    /// The fault.
    pub fault: F,
    /// When it starts, ns.
    pub from_ns: u64,
    /// When it clears, ns.
    pub to_ns: u64,
}

impl<F: Copy> FaultWindow<F> {
    /// `fault` from `from_s` to `to_s` seconds of the node's clock; none for `None` (a
    /// fault-free run of the same code).
    pub fn seconds(fault: Option<F>, from_s: f64, to_s: f64) -> Vec<Self> {
        fault
            .map(|fault| Self {
                fault,
                from_ns: (from_s * 1e9) as u64,
                to_ns: (to_s * 1e9) as u64,
            })
            .into_iter()
            .collect()
    }

    /// The faults of `windows` on at `now_ns`.
    pub fn active(windows: &[Self], now_ns: u64) -> impl Iterator<Item = F> + '_ {
        windows
            .iter()
            .filter(move |w| (w.from_ns..w.to_ns).contains(&now_ns))
            .map(|w| w.fault)
    }
}

/// Paints a disc of `value` into `image` (a saturated glint, a dark occluder).
pub fn paint_disc(image: &mut Image<u8>, centre: [f64; 2], radius: f64, value: u8) {
    let (w, h) = image.size();
    let mut view = image.view_mut();
    let y0 = (centre[1] - radius).floor().max(0.0) as u32;
    let y1 = ((centre[1] + radius).ceil().max(0.0) as u32).min(h.saturating_sub(1));
    for y in y0..=y1 {
        let Some(row) = view.row_mut(y) else { continue };
        for (x, p) in row.iter_mut().enumerate().take(w as usize) {
            let (dx, dy) = (x as f64 - centre[0], f64::from(y) - centre[1]);
            if dx * dx + dy * dy <= radius * radius {
                *p = value;
            }
        }
    }
}
