//! Writes the seed corpus, `corpus/<target>/seed-*`: a few small valid inputs per target for
//! the fuzzer to mutate. Run from anywhere: `cargo run -p visnav-fuzz --example seeds`.
//! (The fuzzer adds the inputs it finds interesting beside them only in its own output folder;
//! what is committed is what this writes.)

use std::path::{Path, PathBuf};

use visnav_bus::HEADER_LEN;
use visnav_image::Image;
use visnav_io::recording::{Recorder, RecorderOptions};

fn write(dir: &Path, name: &str, bytes: &[u8]) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir)?;
    std::fs::write(dir.join(format!("seed-{name}")), bytes)?;
    Ok(())
}

fn gradient(width: u32, height: u32) -> anyhow::Result<Image<u8>> {
    let data = (0..width * height)
        .map(|i| ((i % width) * 255 / width.max(1)) as u8 ^ ((i / width) as u8))
        .collect();
    Ok(Image::from_vec(width, height, 1, data)?)
}

fn image(dir: &Path, scratch: &Path) -> anyhow::Result<()> {
    let img = gradient(8, 6)?;
    write(
        dir,
        "gray8x6.png",
        &visnav_image::encode_png_u8(&img.view())?,
    )?;
    for ext in ["jpg", "pgm"] {
        let path = scratch.join(format!("seed.{ext}"));
        visnav_image::save_u8(&path, &img.view())?;
        write(dir, &format!("gray8x6.{ext}"), &std::fs::read(&path)?)?;
    }
    let wide: Vec<u16> = (0..48u16).map(|i| i * 1000).collect();
    let img16 = Image::from_vec(8, 6, 1, wide)?;
    let path = scratch.join("seed16.png");
    visnav_image::save_u16(&path, &img16.view())?;
    write(dir, "gray16-8x6.png", &std::fs::read(&path)?)?;
    // A YUYV buffer: format 1, 4x2, stride 8 (u16 little-endian), then the bytes.
    let mut yuyv = vec![1, 4, 2, 8, 0];
    yuyv.extend((0..16).map(|i| i * 16));
    write(dir, "yuyv4x2.buf", &yuyv)
}

fn calibration(dir: &Path) -> anyhow::Result<()> {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../visnav-io/tests/data/opencv");
    for name in ["mono.yml", "stereo.xml", "mixed.yml"] {
        write(dir, name, &std::fs::read(data.join(name))?)?;
    }
    let ros = "image_width: 640\nimage_height: 480\ncamera_name: cam\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [600, 0, 320, 0, 600, 240, 0, 0, 1]\ndistortion_model: plumb_bob\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [0, 0, 0, 0, 0]\n";
    write(dir, "ros.yaml", ros.as_bytes())
}

fn manifests(dir: &Path) -> anyhow::Result<()> {
    let sets = r#"{"frames": [{"left_on": "l1.png", "left_off": "l0.png", "right_on": "r1.png", "right_off": "r0.png"}], "constellation": {"kind": "line", "lbm_m": 0.1, "lmf_m": 0.3}}"#;
    write(dir, "sets.json", sets.as_bytes())?;
    let sequence = r#"{"camera": {"fx": 600, "fy": 600, "cx": 320, "cy": 240, "width": 640, "height": 480}, "frames": [{"file": "a.png", "range_m": 10.0}, {"file": "b.png", "range_m": null}], "targets": [{"id": 1, "xy": [320, 240], "box": [300, 220, 40, 40]}]}"#;
    write(dir, "sequence.json", sequence.as_bytes())?;
    for mission in ["dock", "follow"] {
        let scenario = visnav_sim::scenario::Scenario::default_for(mission)?;
        write(
            dir,
            &format!("scenario-{mission}.json"),
            serde_json::to_string(&scenario)?.as_bytes(),
        )?;
    }
    Ok(())
}

fn markerboard(dir: &Path) -> anyhow::Result<()> {
    write(
        dir,
        "blink.bin",
        &[0x80 | 63, 0xc0 | 40, 0b0001_0101, 0, 0b0010_1010],
    )?;
    write(
        dir,
        "every-kind.bin",
        &[0x00, 0x3f, 0x40, 0x7f, 0x80, 0xbf, 0xc0, 0xff],
    )?;
    write(dir, "one.bin", &[0x15])
}

fn bus_packet(dir: &Path) -> anyhow::Result<()> {
    let golden =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../visnav-bus/tests/golden/messages.txt");
    let text = std::fs::read_to_string(golden)?;
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let fields: Vec<&str> = line.split_whitespace().collect();
        let (Some(kind), Some(hex)) = (fields.first(), fields.get(2)) else {
            continue;
        };
        let bytes: Vec<u8> = (0..hex.len() / 2)
            .filter_map(|i| u8::from_str_radix(hex.get(2 * i..2 * i + 2)?, 16).ok())
            .collect();
        write(dir, &format!("{kind}.packet"), &bytes)?;
        // The body's second reading: the kind byte, then the payload.
        if let (Some(&k), Some(payload)) = (bytes.get(3), bytes.get(HEADER_LEN..bytes.len() - 4)) {
            let mut framed = vec![k];
            framed.extend_from_slice(payload);
            write(dir, &format!("{kind}.payload"), &framed)?;
        }
    }
    Ok(())
}

fn recording(dir: &Path, scratch: &Path) -> anyhow::Result<()> {
    let path = scratch.join("seed.mcap");
    let mut recorder = Recorder::create(&path, RecorderOptions::default())?;
    let fix = recorder.channel("/lander/fix", "visnav.PoseFix", "visnav-bus")?;
    let goal = recorder.channel("/ground/goal", "visnav.Goal", "visnav-bus")?;
    recorder.write(fix, 1_000, 1_000, b"fix one")?;
    recorder.write(goal, 2_000, 1_900, b"goal")?;
    recorder.write(fix, 3_000, 3_000, b"fix two")?;
    recorder.finish()?;
    let bytes = std::fs::read(&path)?;
    write(dir, "three-messages.mcap", &bytes)?;
    // Cut short, as by a crash.
    write(
        dir,
        "cut.mcap",
        bytes.get(..bytes.len() * 2 / 3).unwrap_or(&bytes),
    )?;
    let empty = scratch.join("empty.mcap");
    Recorder::create(&empty, RecorderOptions::default())?.finish()?;
    write(dir, "empty.mcap", &std::fs::read(&empty)?)
}

fn mavlink(dir: &Path) -> anyhow::Result<()> {
    use mavlink::dialects::common::{
        ATTITUDE_DATA, HEARTBEAT_DATA, LOCAL_POSITION_NED_DATA, MavAutopilot, MavMessage,
        MavModeFlag, MavState, MavType,
    };
    let header = mavlink::MavHeader {
        system_id: 1,
        component_id: 1,
        sequence: 0,
    };
    let heartbeat = MavMessage::HEARTBEAT(HEARTBEAT_DATA {
        custom_mode: 0,
        mavtype: MavType::MAV_TYPE_GROUND_ROVER,
        autopilot: MavAutopilot::MAV_AUTOPILOT_ARDUPILOTMEGA,
        base_mode: MavModeFlag::MAV_MODE_FLAG_CUSTOM_MODE_ENABLED,
        system_status: MavState::MAV_STATE_ACTIVE,
        mavlink_version: 3,
    });
    let position = MavMessage::LOCAL_POSITION_NED(LOCAL_POSITION_NED_DATA {
        time_boot_ms: 1000,
        x: 1.0,
        y: 2.0,
        z: 0.0,
        vx: 0.5,
        vy: 0.0,
        vz: 0.0,
    });
    let attitude = MavMessage::ATTITUDE(ATTITUDE_DATA {
        time_boot_ms: 1000,
        roll: 0.0,
        pitch: 0.0,
        yaw: 0.3,
        rollspeed: 0.0,
        pitchspeed: 0.0,
        yawspeed: 0.1,
    });
    let mut v2 = Vec::new();
    for m in [&heartbeat, &position, &attitude] {
        mavlink::write_versioned_msg(&mut v2, mavlink::MavlinkVersion::V2, header, m)?;
    }
    write(dir, "v2-heartbeat-position-attitude.bin", &v2)?;
    let mut v1 = Vec::new();
    mavlink::write_versioned_msg(&mut v1, mavlink::MavlinkVersion::V1, header, &heartbeat)?;
    write(dir, "v1-heartbeat.bin", &v1)?;
    let mut noisy = b"garbage".to_vec();
    noisy.extend_from_slice(&v2);
    write(dir, "garbage-then-v2.bin", &noisy)
}

fn fiducial(dir: &Path) -> anyhow::Result<()> {
    let names = visnav_detect::fiducial::Dictionary::predefined_names();
    for name in ["DICT_4X4_50", "DICT_6X6_250", "DICT_APRILTAG_36h11"] {
        let index = names.iter().position(|n| *n == name).unwrap_or(0) as u8;
        let dictionary = visnav_detect::fiducial::Dictionary::predefined(name)?;
        let side = 48u32;
        let quiet = 8u32;
        let width = side + 2 * quiet;
        let marker = dictionary.render(3, side, 1)?;
        let mut pixels = vec![255u8; (width * width) as usize];
        for y in 0..side {
            for x in 0..side {
                pixels[((y + quiet) * width + x + quiet) as usize] =
                    marker[(y * side + x) as usize];
            }
        }
        let mut input = vec![index, width as u8];
        input.extend_from_slice(&pixels);
        write(dir, &format!("{name}-id3.bin"), &input)?;
    }
    Ok(())
}

fn led(dir: &Path) -> anyhow::Result<()> {
    let (w, h) = (48usize, 32usize);
    for (name, spots) in [
        ("three", vec![(10, 10), (24, 16), (38, 22)]),
        ("one", vec![(20, 12)]),
        ("touching", vec![(10, 10), (13, 10), (30, 20)]),
    ] {
        let mut on = vec![20u8; w * h];
        for (cx, cy) in &spots {
            for y in cy - 2..=cy + 2 {
                for x in cx - 2..=cx + 2 {
                    on[y * w + x] = 250;
                }
            }
        }
        let off = vec![20u8; w * h];
        let mut input = vec![spots.len() as u8, 25, w as u8];
        input.extend_from_slice(&on);
        input.extend_from_slice(&off);
        write(dir, &format!("{name}.bin"), &input)?;
    }
    Ok(())
}

fn chessboard(dir: &Path) -> anyhow::Result<()> {
    for (cols, rows, square) in [(3u32, 3u32, 10u32), (5, 4, 8), (6, 5, 7)] {
        // Inner corners cols x rows: squares (cols + 1) x (rows + 1), and a white margin.
        let margin = square;
        let width = (cols + 1) * square + 2 * margin;
        let height = (rows + 1) * square + 2 * margin;
        let mut pixels = vec![255u8; (width * height) as usize];
        for y in 0..height {
            for x in 0..width {
                let (bx, by) = (x.wrapping_sub(margin), y.wrapping_sub(margin));
                if bx < (cols + 1) * square
                    && by < (rows + 1) * square
                    && (bx / square + by / square) % 2 == 0
                {
                    pixels[(y * width + x) as usize] = 0;
                }
            }
        }
        let mut input = vec![(cols - 3) as u8, (rows - 3) as u8, width as u8];
        input.extend_from_slice(&pixels);
        write(dir, &format!("{cols}x{rows}.bin"), &input)?;
    }
    Ok(())
}

fn main() -> anyhow::Result<()> {
    let corpus = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("corpus");
    let scratch = std::env::temp_dir().join(format!("visnav-fuzz-seeds-{}", std::process::id()));
    std::fs::create_dir_all(&scratch)?;
    image(&corpus.join("image"), &scratch)?;
    calibration(&corpus.join("calibration"))?;
    manifests(&corpus.join("manifests"))?;
    markerboard(&corpus.join("markerboard"))?;
    bus_packet(&corpus.join("bus_packet"))?;
    recording(&corpus.join("recording"), &scratch)?;
    mavlink(&corpus.join("mavlink"))?;
    fiducial(&corpus.join("fiducial"))?;
    led(&corpus.join("led"))?;
    chessboard(&corpus.join("chessboard"))?;
    std::fs::remove_dir_all(&scratch)?;
    Ok(())
}
