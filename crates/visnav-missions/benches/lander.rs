//! End-to-end lander fix on one core: LED detection in both cameras' on/off pairs (480x640)
//! and the stereo line fit. Issue 4's target: at least 500 fixes per second. Issue 11's: a
//! set with merged LEDs (the merged-LED fit) at most 3x the time of an unmerged one.
#![allow(clippy::expect_used, reason = "a benchmark; failing loudly is right")]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use visnav_missions::lander::{
    FixMode, LanderLocalizer, MergedLeds, SensorNoise, SimulatedLander, paper_placements,
};
use visnav_pose::constellation::LineConstellation;

fn bench(c: &mut Criterion) {
    let mut sim = SimulatedLander::new(SensorNoise::On).expect("simulated lander");
    let rig = *sim.true_rig();
    let mut loc = LanderLocalizer::new(&rig, LineConstellation::micro_rosa_2()).expect("localizer");
    let p = paper_placements()[6]; // 7.5 m
    sim.place(&p);
    sim.set_brightness_for_range(p.range_m).expect("board");
    let [lon, loff, ron, roff] = sim.capture_set([true; 3], 1).expect("render");
    c.bench_function("lander_fix_pair_480x640_stereo", |b| {
        b.iter(|| {
            black_box(
                loc.fix_pair(&lon.view(), &loff.view(), &ron.view(), &roff.view())
                    .expect("fix"),
            )
        })
    });
}

fn bench_merged(c: &mut Criterion) {
    let mut sim = SimulatedLander::new(SensorNoise::On).expect("simulated lander");
    let rig = *sim.true_rig();
    let mut loc = LanderLocalizer::new(&rig, LineConstellation::micro_rosa_2()).expect("localizer");
    // The paper's overlapping placement (all three LEDs on one left pixel, two merged in the
    // right image) and the 8 m one (two LEDs merged in the right image).
    for (name, index) in [("overlap_4_4m", 2), ("merged_8m", 7)] {
        let p = paper_placements()[index];
        sim.place(&p);
        sim.set_brightness_for_range(p.range_m).expect("board");
        let [lon, loff, ron, roff] = sim.capture_set([true; 3], 1).expect("render");
        let fix = loc
            .fix_set(
                &lon.view(),
                &loff.view(),
                &ron.view(),
                &roff.view(),
                MergedLeds::Fit,
            )
            .expect("fix");
        assert_eq!(fix.mode, FixMode::Merged, "{name}");
        c.bench_function(&format!("lander_fix_merged_{name}_480x640_stereo"), |b| {
            b.iter(|| {
                black_box(
                    loc.fix_set(
                        &lon.view(),
                        &loff.view(),
                        &ron.view(),
                        &roff.view(),
                        MergedLeds::Fit,
                    )
                    .expect("fix"),
                )
            })
        });
    }
}

criterion_group!(benches, bench, bench_merged);
criterion_main!(benches);
