"""visnav.track: NCC equal to cv2.matchTemplate, the tracker equal to `visnav track`."""

import json

import cv2
from numpy.lib.stride_tricks import sliding_window_view
import numpy as np
import pytest

import visnav
from conftest import json_lines


def test_match_template_equals_opencv(realdata):
    frames = sorted((realdata / "otb2013_crossing" / "img").glob("*.jpg"))
    img = cv2.imread(str(frames[10]), cv2.IMREAD_GRAYSCALE)
    tpl = np.ascontiguousarray(img[100:131, 150:171])
    ours = visnav.track.match_template(img, tpl)
    ref = cv2.matchTemplate(img, tpl, cv2.TM_CCOEFF_NORMED)
    assert ours.shape == ref.shape and ours.dtype == ref.dtype == np.float32
    # The exact zero-mean NCC in float64: ours within 1e-6 of it (measured 9.0e-7), OpenCV's
    # DFT route within 1e-4 (measured 9.2e-5 on this frame).
    win = sliding_window_view(img.astype(np.float64), tpl.shape)
    win = win - win.mean(axis=(2, 3), keepdims=True)
    t = tpl - tpl.mean()
    exact = (win * t).sum(axis=(2, 3)) / np.sqrt((win ** 2).sum(axis=(2, 3)) * (t ** 2).sum())
    assert np.abs(ours - exact).max() < 2e-6
    assert np.abs(ours - ref).max() < 2e-4
    assert np.unravel_index(ours.argmax(), ours.shape) == (100, 150)
    with pytest.raises(ValueError, match="larger"):
        visnav.track.match_template(tpl, img)
    with pytest.raises(visnav.VisnavError, match="contrast|flat"):
        visnav.track.match_template(img, np.full((9, 9), 7, np.uint8))


@pytest.fixture(scope="module")
def sequence(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("approach")
    cli("sim", "approach", "--out", out, "--steps", "6")
    return out, json.loads((out / "sequence.json").read_text())


# Targets still tracked at the last frame, measured: pure NCC (no template magnification)
# loses most as the rocks grow 5 % a step; the recommended method keeps 19 of 20.
@pytest.mark.parametrize("method, tracked_at_end", [("ncc", 5), ("best", 19)])
def test_tracker_equals_cli(cli, sequence, method, tracked_at_end):
    out, seq = sequence
    [ref] = json_lines(cli("track", "--sequence", out, "--method", method, "--no-pose",
                           "--json").stdout)
    tracker = visnav.track.Tracker(method, search_size=141)
    frames = seq["frames"]
    first = visnav.image.load_gray(out / frames[0]["file"])
    tracker.designate(first, seq["targets"], frames[0]["range_m"])
    tracks = {t["id"]: [tuple(t["xy"])] for t in seq["targets"]}
    for f in frames[1:]:
        for s in tracker.track(visnav.image.load_gray(out / f["file"]), f["range_m"]):
            tracks[s.id].append(s.position)
    assert ref["frames_used"] == list(range(len(frames)))
    tracked = 0
    for t in ref["targets"]:
        want = [None if p is None else tuple(p) for p in t["track"]]
        # The same tracker on the same pixels: bit for bit.
        assert tracks[t["id"]] == want
        tracked += want[-1] is not None
    assert len(ref["targets"]) == 20
    assert tracked >= tracked_at_end, tracked


def test_tracker_errors():
    with pytest.raises(ValueError, match="unknown method"):
        visnav.track.Tracker("kcf")
    tr = visnav.track.Tracker("ncc")
    frame = np.zeros((120, 160), np.uint8)
    with pytest.raises(TypeError, match="target"):
        tr.designate(frame, ["x"])
    with pytest.raises(visnav.VisnavError):
        tr.designate(frame, [(1, (80.0, 60.0))])  # a flat template
