//! Semi-global matching on a 480 x 640 (portrait, the lander head's size) pair: a smoothed
//! random texture shifted by a disparity that grows down the image like the lander's view of
//! the ground (30 to 210 px), matched over 208 disparities with 8 paths.
#![allow(clippy::unwrap_used, reason = "bench setup")]

use criterion::{Criterion, criterion_group, criterion_main};
use visnav_image::Image;
use visnav_terrain::{Sgm, SgmConfig};

fn pair(w: usize, h: usize) -> (Image<u8>, Image<u8>) {
    let span = w + 256;
    let mut s = 7u64;
    let mut base = vec![0u8; span * h];
    for p in &mut base {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        *p = (s >> 56) as u8;
    }
    let mut left = vec![0u8; w * h];
    let mut right = vec![0u8; w * h];
    for y in 0..h {
        let d = 30 + 180 * y / h;
        for x in 0..w {
            left[y * w + x] = base[y * span + x + 230];
            right[y * w + x] = base[y * span + x + 230 - d];
        }
    }
    (
        Image::from_vec(w as u32, h as u32, 1, left).unwrap(),
        Image::from_vec(w as u32, h as u32, 1, right).unwrap(),
    )
}

fn bench(c: &mut Criterion) {
    let (w, h) = (480u32, 640u32);
    let (left, right) = pair(w as usize, h as usize);
    let mut group = c.benchmark_group("sgm");
    group.sample_size(10);
    for (name, config) in [
        (
            "480x640_d208_dense7x7",
            SgmConfig::with_range(16, 208).unwrap(),
        ),
        (
            "480x640_d208_sparse7x7_box3",
            SgmConfig::sparse_census(16, 208).unwrap(),
        ),
    ] {
        let mut sgm = Sgm::new(config, w, h).unwrap();
        let mut disparity = Image::default();
        group.bench_function(name, |b| {
            b.iter(|| sgm.compute(&left, &right, &mut disparity).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
