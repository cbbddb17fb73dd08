//! Shared by the Rust halves of the peer harnesses (`crates/*/examples/peer_*.rs`, each includes
//! this file with `#[path]`, and each uses part of it): reading the JSON inputs the Python
//! half wrote, and timing.

use serde_json::Value;
use std::hint::black_box;
use std::time::Instant;
use visnav_geom::{CameraModel, Distortion, Intrinsics};

/// A driver's result: any error, printed by `main`.
pub type Res<T> = Result<T, Box<dyn std::error::Error>>;

/// A JSON array of numbers.
pub fn f64s(v: &Value) -> Res<Vec<f64>> {
    v.as_array()
        .ok_or("expected an array")?
        .iter()
        .map(|x| x.as_f64().ok_or_else(|| "expected a number".into()))
        .collect()
}

/// A camera `{"width", "height", "K": 9 numbers row-major, "D": OpenCV's coefficients}`.
pub fn camera(c: &Value) -> Res<CameraModel> {
    let k: [f64; 9] = f64s(&c["K"])?
        .try_into()
        .map_err(|_| "K must have 9 entries")?;
    let size = |key: &str| -> Res<u32> { Ok(u32::try_from(c[key].as_u64().ok_or("size")?)?) };
    Ok(CameraModel::new(
        size("width")?,
        size("height")?,
        Intrinsics::from_matrix_rows(&k)?,
        Distortion::from_opencv(&f64s(&c["D"])?)?,
    )?)
}

/// Median time of single calls after `warmup` calls, sampled for at least 0.5 s and 101 calls,
/// nanoseconds.
pub fn median_ns(warmup: usize, mut f: impl FnMut()) -> u64 {
    for _ in 0..warmup {
        f();
    }
    let mut samples = Vec::new();
    let start = Instant::now();
    while start.elapsed().as_secs_f64() < 0.5 || samples.len() < 101 {
        let t = Instant::now();
        f();
        samples.push(t.elapsed().as_nanos() as u64);
    }
    samples.sort_unstable();
    samples[samples.len() / 2]
}

/// Best time per call over `repeats` rounds of `calls` calls, nanoseconds.
pub fn time<T>(repeats: usize, calls: usize, mut f: impl FnMut() -> T) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        let t0 = Instant::now();
        for _ in 0..calls {
            black_box(f());
        }
        best = best.min(t0.elapsed().as_nanos() as f64 / calls as f64);
    }
    best
}
