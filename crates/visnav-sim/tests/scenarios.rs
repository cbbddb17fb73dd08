//! Every default scenario builds, steps and renders deterministically, and its truth makes sense.
#![allow(clippy::unwrap_used, reason = "test helpers outside #[test] functions")]

use visnav_sim::scenario::{MISSIONS, Scenario, Simulation};

fn run(mission: &str, frames: u32) -> Vec<(Vec<Vec<u8>>, String)> {
    let mut scenario = Scenario::default_for(mission).unwrap();
    scenario.frames = frames;
    let mut sim = Simulation::new(&scenario).unwrap();
    let mut out = Vec::new();
    while let Some(frame) = sim.step().unwrap() {
        let images = frame
            .views
            .iter()
            .map(|v| v.image.as_slice().to_vec())
            .collect();
        let truth: Vec<_> = frame.views.iter().map(|v| &v.truth).collect();
        let json = serde_json::to_string(&(truth, &frame.vehicles, frame.time_s)).unwrap();
        out.push((images, json));
    }
    out
}

#[test]
fn same_scenario_same_bytes() {
    for mission in MISSIONS {
        let a = run(mission, 3);
        let b = run(mission, 3);
        assert_eq!(a.len(), 3, "{mission}");
        assert!(a == b, "{mission}: two runs differ");
        // Noise differs from frame to frame (the seed is forked per frame, not reused).
        assert_ne!(a[0].0[0], a[1].0[0], "{mission}: frames 0 and 1 identical");
    }
}

#[test]
fn different_seed_different_noise() {
    let mut s = Scenario::default_for("dock").unwrap();
    s.frames = 1;
    let a = Simulation::new(&s).unwrap().step().unwrap().unwrap();
    s.seed = 2;
    let b = Simulation::new(&s).unwrap().step().unwrap().unwrap();
    assert_ne!(a.views[0].image.as_slice(), b.views[0].image.as_slice());
    assert_eq!(a.views[0].truth, b.views[0].truth);
}

fn inside(px: [f64; 2], w: f64, h: f64) -> bool {
    px[0] > 0.0 && px[1] > 0.0 && px[0] < w - 1.0 && px[1] < h - 1.0
}

#[test]
fn default_scenarios_show_what_their_mission_needs() {
    // Lander: all three LEDs in both images, lit on even frames only, and the image is bright
    // at the LEDs only when lit.
    let mut s = Scenario::default_for("lander").unwrap();
    s.frames = 2;
    let mut sim = Simulation::new(&s).unwrap();
    let on = sim.step().unwrap().unwrap();
    let off = sim.step().unwrap().unwrap();
    for (view_on, view_off) in on.views.iter().zip(&off.views) {
        assert_eq!(view_on.truth.leds.len(), 3);
        for (led_on, led_off) in view_on.truth.leds.iter().zip(&view_off.truth.leds) {
            let px = led_on.px.unwrap();
            assert!(inside(px, 480.0, 640.0), "{px:?}");
            assert!(led_on.on && !led_off.on);
            let at = |img: &visnav_image::Image<u8>, p: [f64; 2]| {
                img.get(p[0].round() as u32, p[1].round() as u32, 0)
                    .unwrap()
            };
            let lit = at(&view_on.image, px);
            let dark = at(&view_off.image, led_off.px.unwrap());
            assert!(
                lit as i32 - dark as i32 > 40,
                "LED contrast {lit} vs {dark}"
            );
        }
    }
    // Dock: three LEDs in the image, the IR filter leaves the background dark.
    let mut s = Scenario::default_for("dock").unwrap();
    s.frames = 1;
    let f = Simulation::new(&s).unwrap().step().unwrap().unwrap();
    let v = &f.views[0];
    assert!(
        v.truth
            .leds
            .iter()
            .all(|l| inside(l.px.unwrap(), 640.0, 480.0))
    );
    let mean = v
        .image
        .as_slice()
        .iter()
        .map(|&p| f64::from(p))
        .sum::<f64>()
        / v.image.as_slice().len() as f64;
    assert!(mean < 10.0, "IR background mean {mean}");
    // Follow: the marker's four corners in the image, a side of tens of pixels.
    let mut s = Scenario::default_for("follow").unwrap();
    s.frames = 1;
    let f = Simulation::new(&s).unwrap().step().unwrap().unwrap();
    let q = &f.views[0].truth.quads[0];
    let c: Vec<[f64; 2]> = q.keypoints_px.iter().map(|p| p.unwrap()).collect();
    assert!(c.iter().all(|&p| inside(p, 640.0, 480.0)));
    let side = (c[1][0] - c[0][0]).hypot(c[1][1] - c[0][1]);
    assert!((20.0..200.0).contains(&side), "marker side {side} px");
    // Approach: the mast points at the target, so it is near the image centre in both navcams.
    let mut s = Scenario::default_for("approach").unwrap();
    s.frames = 1;
    let f = Simulation::new(&s).unwrap().step().unwrap().unwrap();
    for v in &f.views {
        let p = v.truth.ground_points[0].1.unwrap();
        assert!(
            (p[0] - 319.5).abs() < 40.0 && (p[1] - 239.5).abs() < 5.0,
            "{p:?}"
        );
    }
}

#[test]
fn scenario_files_parse_with_defaults_and_reject_nonsense() {
    let s = Scenario::from_json(
        r#"{"mission": "approach", "frames": 4, "step_fraction": 0.25, "extra": 1}"#,
    )
    .unwrap();
    assert_eq!(s.frames, 4);
    match &s.mission {
        visnav_sim::scenario::Mission::Approach(a) => assert_eq!(a.step_fraction, 0.25),
        other => panic!("{other:?}"),
    }
    assert!(Scenario::from_json(r#"{"mission": "warp"}"#).is_err());
    assert!(Scenario::from_json(r#"{"mission": "dock", "frame_rate_hz": -1}"#).is_err());
    assert!(Scenario::from_json("not json").is_err());
    assert!(Scenario::default_for("nope").is_err());
}

#[test]
fn sixteen_bit_sensor_gives_a_wide_image_whose_top_byte_is_the_narrow_one() {
    let mut s = Scenario::default_for("dock").unwrap();
    s.frames = 1;
    s.sensor.bits = 16;
    let f = Simulation::new(&s).unwrap().step().unwrap().unwrap();
    let v = &f.views[0];
    let wide = v.image_u16.as_ref().unwrap();
    assert_eq!(wide.size(), (640, 480));
    assert!(
        wide.as_slice()
            .iter()
            .zip(v.image.as_slice())
            .all(|(&w, &n)| (w >> 8) as u8 == n)
    );
    // The LEDs use the extra range: the peak is far above 255.
    assert!(wide.as_slice().iter().copied().max().unwrap() > 10_000);
}

#[test]
fn illumination_changes_between_frames_when_asked() {
    // The lander's head is fixed, so only the light changes the ground it sees.
    let mut s = Scenario::default_for("lander").unwrap();
    s.frames = 6;
    s.sensor = visnav_sim::sensor::SensorConfig::default(); // noise-free, so only light changes
    s.illumination_amplitude = 0.3;
    s.illumination_period_s = 2.0; // 10 Hz frames: a quarter period is 5 frames
    let mut sim = Simulation::new(&s).unwrap();
    let mean = |f: &visnav_sim::scenario::SimFrame| {
        let px = f.views[0].image.as_slice();
        // Lower half: ground only, far from the rover's LEDs.
        let half = &px[px.len() / 2..];
        half.iter().map(|&p| f64::from(p)).sum::<f64>() / half.len() as f64
    };
    let f0 = sim.step().unwrap().unwrap();
    let mut frames = vec![];
    while let Some(f) = sim.step().unwrap() {
        frames.push(f);
    }
    // At t = 0.5 s (frame 5) the light is 1.3x; the ground brightens by about that.
    let ratio = mean(&frames[4]) / mean(&f0);
    // Tolerance: 8-bit rounding and clipping of the brightest rocks.
    assert!((ratio - 1.3).abs() < 0.02, "brightness ratio {ratio}");
}

#[test]
fn dock_valve_commands_move_the_chaser_for_one_period_only() {
    let mut s = Scenario::default_for("dock").unwrap();
    s.frames = 4;
    s.frame_rate_hz = 10.0;
    let visnav_sim::scenario::Mission::Dock(m) = &mut s.mission else {
        unreachable!()
    };
    m.start = Default::default();
    let mut sim = visnav_sim::scenario::Simulation::new(&s).unwrap();
    sim.step().unwrap().unwrap();
    // Pairs 2 and 3 push +z together (no torque) for 50 ms of the 100 ms after frame 0.
    let mut on = [0.0; 8];
    on[4] = 0.05;
    on[6] = 0.05;
    sim.command_valves(on).unwrap();
    assert_eq!(sim.chaser().unwrap().total_valve_open_s(), 0.0);
    sim.step().unwrap().unwrap();
    let c = sim.chaser().unwrap();
    let v = 2.0 * 0.45 / 54.0 * 0.05;
    assert!((c.state().vz_m_s - v).abs() < 1e-12, "{:?}", c.state());
    assert_eq!((c.state().vx_m_s, c.state().yaw_rate), (0.0, 0.0));
    assert!((c.total_valve_open_s() - 0.1).abs() < 1e-9);
    // No new command: the jets stay off.
    sim.step().unwrap().unwrap();
    assert!((sim.chaser().unwrap().total_valve_open_s() - 0.1).abs() < 1e-9);
    assert!(sim.command_valves([f64::NAN; 8]).is_err());
    let lander = visnav_sim::scenario::Simulation::new(&Scenario::default_for("lander").unwrap());
    assert!(lander.unwrap().command_valves([0.0; 8]).is_err());
}
