//! Criterion benchmarks of general PnP (`cargo bench -p visnav-pose --bench pnp`): EPnP alone
//! and EPnP/IPPE + Levenberg-Marquardt, on 20 non-planar points and a 7x5 chessboard seen by a
//! distorted 640x480 camera, with 0.5 px corner noise. Single-threaded.
#![allow(clippy::unwrap_used, reason = "benchmark setup on fixed, valid inputs")]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};
use visnav_geom::{CameraModel, Distortion, Intrinsics};
use visnav_pose::pnp::{PnpConfig, epnp, solve_pnp};

/// A fixed pseudo-random sequence in [-1, 1) (a linear congruential generator).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

fn bench(c: &mut Criterion) {
    let k = Intrinsics {
        fx: 535.9,
        fy: 535.9,
        cx: 342.3,
        cy: 235.6,
        skew: 0.0,
    };
    let d = Distortion::from_opencv(&[-0.266, -0.0386, 0.00178, -0.00028, 0.238]).unwrap();
    let cam = CameraModel::new(640, 480, k, d).unwrap();
    let pose = Isometry3::from_parts(
        Translation3::new(0.05, -0.03, 1.6),
        UnitQuaternion::from_euler_angles(2.7, 0.3, -0.2),
    );
    let mut rng = Lcg(3);
    let box20: Vec<[f64; 3]> = (0..20)
        .map(|_| [0.3 * rng.next(), 0.3 * rng.next(), 0.3 * rng.next()])
        .collect();
    let board: Vec<[f64; 3]> = (0..35)
        .map(|i| {
            [
                (i % 7) as f64 * 0.04 - 0.12,
                (i / 7) as f64 * 0.04 - 0.08,
                0.0,
            ]
        })
        .collect();
    let cfg = PnpConfig::default();
    for (name, obj) in [("box20", box20), ("chessboard7x5", board)] {
        let img: Vec<[f64; 2]> = obj
            .iter()
            .map(|p| {
                let q = cam.project(&(pose * Point3::from(*p))).unwrap();
                [q.x + 0.5 * rng.next(), q.y + 0.5 * rng.next()]
            })
            .collect();
        c.bench_function(&format!("epnp_{name}"), |b| {
            b.iter(|| epnp(&cam, black_box(&obj), black_box(&img)).unwrap())
        });
        c.bench_function(&format!("solve_pnp_{name}"), |b| {
            b.iter(|| solve_pnp(&cam, black_box(&obj), black_box(&img), &cfg).unwrap())
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
