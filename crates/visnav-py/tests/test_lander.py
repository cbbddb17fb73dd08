"""visnav.lander: LED detection and the stereo line fix on simulated on/off sets, equal to
`visnav localize stereo` on the same files, and close to the simulator's truth."""

import json

import cv2
import numpy as np
import pytest

import visnav
from conftest import json_lines


def right_from_left(left_truth, right_truth):
    """R, T (right_from_left) from the two cameras' world_from_camera poses."""
    rl, tl = np.array(left_truth["world_from_camera_r"]), np.array(left_truth["world_from_camera_t_m"])
    rr, tr = np.array(right_truth["world_from_camera_r"]), np.array(right_truth["world_from_camera_t_m"])
    return rr.T @ rl, rr.T @ (tl - tr)


@pytest.fixture(scope="module")
def lander_sets(tmp_path_factory):
    """Two on/off sets rendered by the simulator (LEDs lit on even frames), as files and a
    sets.json, with the true stereo calibration."""
    out = tmp_path_factory.mktemp("lander")
    sim = visnav.sim.Simulation("lander", frames=4, seed=7)
    frames = list(sim)
    assert [f.vehicles["leds_on"] for f in frames] == [True, False, True, False]
    r, t = right_from_left(frames[0].views["left"].truth, frames[0].views["right"].truth)
    stereo = visnav.camera.StereoCalibration(sim.cameras["left"], sim.cameras["right"], r, t)
    visnav.camera.write_stereo(out / "stereo.yml", stereo)
    sets = []
    for k in (0, 2):
        names = {}
        for key, f, cam in [("left_on", k, "left"), ("left_off", k + 1, "left"),
                            ("right_on", k, "right"), ("right_off", k + 1, "right")]:
            names[key] = f"{key}_{k}.png"
            cv2.imwrite(str(out / names[key]), frames[f].views[cam].image)
        sets.append(names)
    (out / "sets.json").write_text(json.dumps({"frames": sets}))
    return out, frames, sets


def load_set(out, names):
    return [cv2.imread(str(out / names[k]), cv2.IMREAD_GRAYSCALE)
            for k in ("left_on", "left_off", "right_on", "right_off")]


def test_fix_equals_cli(cli, lander_sets):
    out, frames, sets = lander_sets
    lines = json_lines(cli("localize", "stereo", "--calib", out / "stereo.yml",
                           "--sets", out / "sets.json", "--jsonl").stdout)
    assert len(lines) == 2
    loc = visnav.lander.Localizer(str(out / "stereo.yml"))
    for names, ref in zip(sets, lines):
        assert "error" not in ref, ref
        fix = loc.fix(*load_set(out, names))
        # The same localizer on the same pixels: bit for bit.
        np.testing.assert_array_equal(fix.position_m, ref["position_m"])
        np.testing.assert_array_equal(fix.heading, ref["heading"])
        np.testing.assert_array_equal(fix.leds_m, ref["leds_m"])
        np.testing.assert_array_equal(fix.segment_lengths_m, ref["segment_lengths_m"])
        np.testing.assert_array_equal(fix.covariance, ref["covariance"])
        assert fix.residual_m == ref["residual_m"]
        assert fix.mode == "pair"


def test_fix_against_truth(lander_sets):
    out, frames, sets = lander_sets
    stereo = visnav.camera.read_stereo(out / "stereo.yml")
    loc = visnav.lander.Localizer(stereo)
    for names, k in zip(sets, (0, 2)):
        fix = loc.fix(*load_set(out, names))
        truth = {led["name"]: led for led in frames[k].views["left"].truth["leds"]}
        ranges = np.linalg.norm(fix.leds_m, axis=1)
        want = [truth[n]["range_m"] for n in ("back", "middle", "front")]
        # Measured range errors under 0.9 mm (noise on, exact calibration).
        assert np.abs(ranges - want).max() < 0.0015, ranges - want
        px = stereo.left.project(fix.leds_m)
        want_px = np.array([truth[n]["px"] for n in ("back", "middle", "front")])
        assert np.abs(px - want_px).max() < 0.06, px - want_px  # measured 0.042 px
        assert abs(np.linalg.norm(fix.heading) - 1) < 1e-12
        # Measured within 0.8 mm of the plate's 0.10 and 0.30 m.
        np.testing.assert_allclose(fix.segment_lengths_m, [0.10, 0.30], rtol=0, atol=0.0015)


def test_led_detection(lander_sets):
    out, frames, sets = lander_sets
    left_on, left_off, _, _ = load_set(out, sets[0])
    blobs = visnav.lander.detect_leds(left_on, left_off)
    assert len(blobs) == 3
    truth = np.array([led["px"] for led in frames[0].views["left"].truth["leds"]])
    for b in blobs:
        err = np.min(np.linalg.norm(truth - np.array(b.centroid_px), axis=1))
        # Measured centroid errors under 0.04 px.
        assert err < 0.06, err
        assert b.pixel_count > 0 and b.peak > 0
    # Nothing lit: nothing found.
    assert visnav.lander.LedDetector().detect_pair(left_off, left_off) == []


def test_lander_errors(lander_sets, tmp_path):
    out, _, sets = lander_sets
    imgs = load_set(out, sets[0])
    loc = visnav.lander.Localizer(str(out / "stereo.yml"))
    dark = imgs[1]
    # No LED lit: a set it cannot solve is the algorithm's error, with the Rust message.
    with pytest.raises(visnav.VisnavError, match="LED"):
        loc.fix(dark, dark, imgs[3], imgs[3])
    with pytest.raises(ValueError, match="left_on is"):
        loc.fix(imgs[0][:100].copy(), imgs[1], imgs[2], imgs[3])
    with pytest.raises(ValueError, match="calibration"):
        loc.fix(*[np.ascontiguousarray(i[:200, :200]) for i in imgs])
    with pytest.raises(TypeError, match="dtype uint8"):
        visnav.lander.detect_leds(imgs[0].astype(np.float64), imgs[1])
    with pytest.raises(ValueError, match="lbm_m|differ|positive"):
        visnav.lander.Localizer(str(out / "stereo.yml"), lbm_m=0.2, lmf_m=0.2)
    with pytest.raises(visnav.VisnavError):
        visnav.lander.Localizer(str(tmp_path / "missing.yml"))
    with pytest.raises(TypeError):
        visnav.lander.Localizer(3)
