//! A tightly packed grey image borrowed as one slice, and bilinear sampling on it.

/// `width x height` grey pixels, row-major, no padding (`data.len() == width * height`).
#[derive(Debug, Clone, Copy)]
pub(super) struct Gray<'a> {
    pub data: &'a [u8],
    pub width: usize,
    pub height: usize,
}

impl Gray<'_> {
    /// Pixel `(x, y)` with coordinates clamped into the image (OpenCV's replicated border);
    /// 0 for an empty image.
    #[inline]
    pub fn clamped(&self, x: isize, y: isize) -> f32 {
        let xi = x.clamp(0, self.width as isize - 1).max(0) as usize;
        let yi = y.clamp(0, self.height as isize - 1).max(0) as usize;
        self.data
            .get(yi * self.width + xi)
            .map_or(0.0, |&v| f32::from(v))
    }

    /// Bilinear interpolation at `(x, y)` (pixel centres at integers), replicated border.
    /// Non-finite coordinates read pixel (0, 0).
    #[inline]
    pub fn bilinear(&self, x: f32, y: f32) -> f32 {
        let (x, y) = if x.is_finite() && y.is_finite() {
            (x.clamp(-1.0e6, 1.0e6), y.clamp(-1.0e6, 1.0e6))
        } else {
            (0.0, 0.0)
        };
        let (x0, y0) = (x.floor(), y.floor());
        let (ax, ay) = (x - x0, y - y0);
        let (xi, yi) = (x0 as isize, y0 as isize);
        let p00 = self.clamped(xi, yi);
        let p01 = self.clamped(xi + 1, yi);
        let p10 = self.clamped(xi, yi + 1);
        let p11 = self.clamped(xi + 1, yi + 1);
        let top = p00 + ax * (p01 - p00);
        let bottom = p10 + ax * (p11 - p10);
        top + ay * (bottom - top)
    }
}
