use visnav_detect::led::{Config, LedDetector};
use visnav_missions::lander::{LanderLocalizer, SensorNoise, SimulatedLander, paper_placements};
use visnav_pose::constellation::LineConstellation;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    if a.len() > 1 {
        let aim = if a[2] == "L" {
            visnav_missions::lander::AimAt::LeftCamera
        } else {
            visnav_missions::lander::AimAt::RightCamera
        };
        dbg_case(
            a[1].parse().unwrap(),
            aim,
            a[3].parse().unwrap(),
            a[4].parse().unwrap(),
        );
        return;
    }
    let mut sim = SimulatedLander::new(SensorNoise::On).unwrap();
    let rig = *sim.true_rig();
    let mut loc = LanderLocalizer::new(&rig, LineConstellation::micro_rosa_2()).unwrap();
    for p in paper_placements() {
        if !(p.overlap || p.range_m > 7.9) {
            continue;
        }
        sim.place(&p);
        sim.set_brightness_for_range(p.range_m).unwrap();
        let truth = sim.truth_leds_in_left();
        for k in 0..3 {
            let leds_l: Vec<_> = truth.iter().map(|t| rig.left.project(t).unwrap()).collect();
            let leds_r: Vec<_> = truth
                .iter()
                .map(|t| rig.right.project(&(rig.right_from_left * t)).unwrap())
                .collect();
            if k == 0 {
                println!(
                    "range {} truth L {:?}\n R {:?}",
                    p.range_m,
                    leds_l.iter().map(|p| (p.x, p.y)).collect::<Vec<_>>(),
                    leds_r.iter().map(|p| (p.x, p.y)).collect::<Vec<_>>()
                );
            }
            let [lon, loff, ron, roff] = sim.capture_set([true; 3], 5 + k).unwrap();
            let mut d = LedDetector::new(Config::default()).unwrap();
            let l = d
                .detect_differential(&lon.view(), &loff.view())
                .unwrap()
                .clone();
            let r = d
                .detect_differential(&ron.view(), &roff.view())
                .unwrap()
                .clone();
            for (name, x) in [("L", &l), ("R", &r)] {
                println!(
                    " {name}: blobs {:?}",
                    x.blobs
                        .iter()
                        .map(|b| (
                            b.centroid_px,
                            b.sum,
                            b.elongation,
                            b.split_from,
                            b.moments_px2
                        ))
                        .collect::<Vec<_>>()
                );
                println!(
                    "    merged {:?}",
                    x.merged
                        .iter()
                        .map(|b| (
                            b.centroid_px,
                            b.sum,
                            b.elongation,
                            b.split,
                            b.moments_px2,
                            b.bbox
                        ))
                        .collect::<Vec<_>>()
                );
            }
            match loc.fix_set(&lon.view(), &loff.view(), &ron.view(), &roff.view()) {
                Ok(f) => println!(
                    " fix {:?} P {:?} err {:.1} mm h {:?} leds {:?}",
                    f.mode,
                    f.fix.position_in_left_m,
                    (nalgebra::Vector3::from(f.fix.position_in_left_m) - truth[1].coords).norm()
                        * 1e3,
                    f.fix.heading_in_left,
                    f.fix.centroids
                ),
                Err(e) => println!(" err {e:#}"),
            }
        }
        println!(
            " true P {:?} h {:?}",
            truth[1],
            (truth[2] - truth[0]).normalize()
        );
    }
}
#[allow(dead_code)]
pub fn dbg_case(range_m: f64, aim: visnav_missions::lander::AimAt, sep_px: f64, seed: u64) {
    use visnav_missions::lander::Placement;
    let mut sim = SimulatedLander::new(SensorNoise::On).unwrap();
    let rig = *sim.true_rig();
    let mut loc = LanderLocalizer::new(&rig, LineConstellation::micro_rosa_2()).unwrap();
    let p = Placement {
        range_m,
        bearing: 3f64.to_radians(),
        heading: 0.0,
        overlap: false,
    };
    let turn = (sep_px * range_m / (686.0 * 0.10)).clamp(-0.9, 0.9).asin();
    sim.place_aimed(&p, aim, turn);
    sim.set_brightness_for_range(range_m).unwrap();
    let truth = sim.truth_leds_in_left();
    let leds_l: Vec<_> = truth.iter().map(|t| rig.left.project(t).unwrap()).collect();
    let leds_r: Vec<_> = truth
        .iter()
        .map(|t| rig.right.project(&(rig.right_from_left * t)).unwrap())
        .collect();
    println!(
        "== {range_m} {aim:?} {sep_px} truth L {:?}\n R {:?}",
        leds_l.iter().map(|p| (p.x, p.y)).collect::<Vec<_>>(),
        leds_r.iter().map(|p| (p.x, p.y)).collect::<Vec<_>>()
    );
    let [lon, loff, ron, roff] = sim.capture_set([true; 3], seed).unwrap();
    let mut d = LedDetector::new(Config::default()).unwrap();
    let l = d
        .detect_differential(&lon.view(), &loff.view())
        .unwrap()
        .clone();
    let r = d
        .detect_differential(&ron.view(), &roff.view())
        .unwrap()
        .clone();
    for (name, x) in [("L", &l), ("R", &r)] {
        println!(
            " {name}: blobs {:?}",
            x.blobs
                .iter()
                .map(|b| (
                    b.centroid_px,
                    b.sum,
                    b.elongation,
                    b.split_from,
                    b.moments_px2
                ))
                .collect::<Vec<_>>()
        );
        println!(
            "    merged {:?}",
            x.merged
                .iter()
                .map(|b| (b.centroid_px, b.sum, b.elongation, b.split, b.moments_px2))
                .collect::<Vec<_>>()
        );
    }
    match loc.fix_set(&lon.view(), &loff.view(), &ron.view(), &roff.view()) {
        Ok(f) => println!(
            " fix {:?} err {:.1} mm centroids {:?} trip {}",
            f.mode,
            (nalgebra::Vector3::from(f.fix.position_in_left_m) - truth[1].coords).norm() * 1e3,
            f.fix.centroids,
            f.fix.triples_fitted
        ),
        Err(e) => println!(" err {e:#}"),
    }
}
