"""visnav.sim: the frames and truth that `visnav sim render` writes, deterministically, and
truth a detector can be scored against."""

import json

import cv2
import numpy as np
import pytest

import visnav


def test_render_equals_cli(cli, tmp_path):
    cli("sim", "render", "follow", "--frames", "3", "--out", tmp_path)
    truth = json.loads((tmp_path / "truth.json").read_text())
    frames = list(visnav.sim.Simulation("follow", frames=3))
    assert len(frames) == len(truth["frames"]) == 3
    for f, t in zip(frames, truth["frames"]):
        assert f.index == t["index"] and f.time_s == t["time_s"]
        assert f.vehicles == t["vehicles"]
        for name, view in f.views.items():
            want = dict(t["views"][name])
            png = cv2.imread(str(tmp_path / want.pop("file")), cv2.IMREAD_UNCHANGED)
            np.testing.assert_array_equal(view.image, png)
            assert view.image.dtype == np.uint8 and view.image.shape == (480, 640)
            assert view.truth == want
    assert visnav.sim.Simulation("follow", frames=3).scenario == truth["scenario"]


def test_deterministic_and_overrides():
    a = [f.views["camera"].image for f in visnav.sim.Simulation("dock", frames=2, seed=5)]
    b = [f.views["camera"].image for f in visnav.sim.Simulation("dock", frames=2, seed=5)]
    c = [f.views["camera"].image for f in visnav.sim.Simulation("dock", frames=2, seed=6)]
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)
    assert any((x != y).any() for x, y in zip(a, c))
    s = visnav.sim.scenario("follow")
    s["frames"] = 2
    assert len(list(visnav.sim.Simulation(s))) == 2
    assert len(list(visnav.sim.Simulation(json.dumps(s)))) == 2


def test_detector_against_truth():
    sim = visnav.sim.Simulation("follow", frames=4)
    errors = []
    for frame in sim:
        view = frame.views["camera"]
        quads = [q for q in view.truth["quads"] if q["marker_id"] is not None]
        corners, ids = visnav.aruco.detect(view.image)
        assert ids.tolist() == [q["marker_id"] for q in quads]
        for c, q in zip(corners, quads):
            errors.append(np.linalg.norm(c[0] - np.array(q["keypoints_px"][:4]), axis=1))
    errors = np.concatenate(errors)
    # Measured corner RMS 0.026 px over these 4 frames (BENCHMARKS.md: 0.043 px over 287
    # scenes).
    assert np.sqrt(np.mean(errors ** 2)) < 0.035
    cam = sim.cameras["camera"]
    assert (cam.width, cam.height) == (640, 480)


def test_sim_errors(tmp_path):
    with pytest.raises(ValueError, match="neither a built-in"):
        visnav.sim.Simulation("mars")
    with pytest.raises(ValueError):
        visnav.sim.scenario("mars")
    with pytest.raises(TypeError):
        visnav.sim.Simulation(12)
    bad = visnav.sim.scenario("follow")
    bad["frame_rate_hz"] = -1
    with pytest.raises(ValueError):
        visnav.sim.Simulation(bad)
