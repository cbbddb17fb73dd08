//! Optical blur of the radiance image: defocus and linear motion during the exposure.

use crate::SimError;
use visnav_image::{
    Border, GaussianConfig, ImageView, ImageViewMut, gaussian_blur_f32, sample_bilinear,
};

/// Gaussian defocus of `sigma_px`, through `visnav-image`'s separable blur.
pub fn gaussian_in_place(
    radiance: &mut [f32],
    scratch: &mut Vec<f32>,
    width: usize,
    height: usize,
    sigma_px: f64,
) -> Result<(), SimError> {
    let err = SimError::Image;
    scratch.clear();
    scratch.extend_from_slice(radiance);
    let src = ImageView::new(scratch, width as u32, height as u32, 1).map_err(err)?;
    let mut dst = ImageViewMut::new(radiance, width as u32, height as u32, 1).map_err(err)?;
    let config = GaussianConfig::new(0, sigma_px).map_err(err)?;
    gaussian_blur_f32(&src, &mut dst, config).map_err(err)
}

/// Linear motion blur: the mean of the image shifted along the segment from `-m/2` to `+m/2`
/// (pixels), sampled every 0.25 px with bilinear interpolation and clamped borders.
pub fn motion_in_place(
    radiance: &mut [f32],
    scratch: &mut Vec<f32>,
    width: usize,
    height: usize,
    mx: f64,
    my: f64,
) {
    scratch.clear();
    scratch.extend_from_slice(radiance);
    let length = mx.hypot(my);
    let taps = ((length * 4.0).ceil() as usize).max(1) + 1;
    let offsets: Vec<(f64, f64)> = (0..taps)
        .map(|k| {
            let t = k as f64 / (taps - 1).max(1) as f64 - 0.5;
            (t * mx, t * my)
        })
        .collect();
    // Clamped borders: `Border::Replicate` of visnav-image's bilinear sampler.
    let Ok(src) = ImageView::new(scratch, width as u32, height as u32, 1) else {
        return; // a buffer that does not match its size: leave the image as it is
    };
    let sample = |x: f64, y: f64| -> f32 {
        sample_bilinear(&src, x as f32, y as f32, 0, Border::Replicate).unwrap_or(0.0)
    };
    let inv = 1.0 / offsets.len() as f32;
    for j in 0..height {
        for i in 0..width {
            let sum: f32 = offsets
                .iter()
                .map(|(dx, dy)| sample(i as f64 + dx, j as f64 + dy))
                .sum();
            radiance[j * width + i] = sum * inv;
        }
    }
}
