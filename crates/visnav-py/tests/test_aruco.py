"""visnav.aruco: detection equal to `visnav detect`, outputs in OpenCV's shapes that cv2
takes, poses equal to the CLI's and close to OpenCV's IPPE, and clear errors on bad input."""

import json
import threading

import cv2
import numpy as np
import pytest

import visnav
from conftest import json_lines

IMAGES = "opencv_contrib_aruco_tutorial/images"
CAMERA = "opencv_contrib_aruco_tutorial/samples/tutorial_camera_params.yml"


@pytest.fixture(scope="module")
def photo(realdata):
    return realdata / IMAGES / "singlemarkersoriginal.jpg"


def cli_markers(cli, *args):
    out = cli("detect", "--dict", "DICT_6X6_250", "--json", *args)
    return json_lines(out.stdout)


def test_detect_equals_cli(cli, photo):
    [ref] = cli_markers(cli, photo)
    # The CLI's decoder, so the pixels are the CLI's.
    grey = visnav.image.load_gray(photo)
    markers = visnav.aruco.Detector("DICT_6X6_250").detect_markers(grey)
    assert [m.id for m in markers] == [m["id"] for m in ref["markers"]]
    assert len(markers) == 6
    for ours, theirs in zip(markers, ref["markers"]):
        # The same code on the same pixels: bit for bit.
        np.testing.assert_array_equal(ours.corners, np.array(theirs["corners"]))
        assert ours.hamming == theirs["hamming"]
        assert ours.confidence == theirs["confidence"]
    corners, ids = visnav.aruco.detect(grey, "DICT_6X6_250")
    np.testing.assert_array_equal(ids, [m["id"] for m in ref["markers"]])
    for c, theirs in zip(corners, ref["markers"]):
        np.testing.assert_array_equal(c[0], np.array(theirs["corners"], dtype=np.float32))


def test_bgr_equals_grey_and_png_equals_cli(cli, photo, tmp_path):
    # A lossless file read by cv2 (BGR) gives what the CLI finds in the same file.
    bgr = cv2.imread(str(photo))
    png = tmp_path / "markers.png"
    cv2.imwrite(str(png), bgr)
    [ref] = cli_markers(cli, png)
    corners, ids = visnav.aruco.detect(cv2.imread(str(png)))
    np.testing.assert_array_equal(ids, [m["id"] for m in ref["markers"]])
    for c, theirs in zip(corners, ref["markers"]):
        np.testing.assert_array_equal(c[0], np.array(theirs["corners"], dtype=np.float32))
    # BGR in is COLOR_BGR2GRAY (bit-identical to OpenCV's) then grey detection.
    c2, ids2 = visnav.aruco.detect(cv2.cvtColor(bgr, cv2.COLOR_BGR2GRAY))
    c1, ids1 = visnav.aruco.detect(bgr)
    np.testing.assert_array_equal(ids1, ids2)
    for a, b in zip(c1, c2):
        np.testing.assert_array_equal(a, b)


def test_opencv_shapes_and_cv2_accepts_them(photo):
    bgr = cv2.imread(str(photo))
    ocv = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_6X6_250))
    ocv_corners, ocv_ids, _ = ocv.detectMarkers(bgr)
    corners, ids = visnav.aruco.detect(bgr)
    assert isinstance(corners, tuple) and type(corners) is type(ocv_corners)
    assert len(corners) == len(ocv_corners) == 6
    for c, o in zip(corners, ocv_corners):
        assert c.shape == o.shape == (1, 4, 2)
        assert c.dtype == o.dtype == np.float32
    assert ids.shape == ocv_ids.shape and ids.dtype == ocv_ids.dtype
    # The same markers; OpenCV's unrefined corners within a pixel of ours (measured 0.97 px
    # worst).
    order = np.argsort(ocv_ids.ravel())
    np.testing.assert_array_equal(np.sort(ocv_ids.ravel()), ids.ravel())
    diff = np.concatenate([np.abs(corners[k] - ocv_corners[j]).ravel()
                           for k, j in enumerate(order)])
    assert diff.max() < 1.0, diff.max()
    # cv2 takes them as its own.
    out = bgr.copy()
    cv2.aruco.drawDetectedMarkers(out, corners, ids)
    assert (out != bgr).any()
    # Nothing found: OpenCV's empty outputs, still accepted by cv2.
    blank = np.full((120, 160), 255, np.uint8)
    c0, i0 = visnav.aruco.detect(blank)
    oc0, oi0, _ = ocv.detectMarkers(blank)
    assert c0 == () == oc0
    assert i0.shape == oi0.shape and i0.dtype == oi0.dtype
    cv2.aruco.drawDetectedMarkers(cv2.cvtColor(blank, cv2.COLOR_GRAY2BGR), c0, i0)


def test_corners_against_opencv_gold(realdata, photo):
    # OpenCV's own test asserts these corners (OpenCV's unrefined output, rounded to whole
    # pixels).
    gold = json.loads((realdata / "opencv_contrib_aruco_tutorial" /
                       "ground_truth_marker_corners.json").read_text())
    gold = {m["id"]: np.array(m["corners_xy"], float)
            for m in gold["singlemarkersoriginal.jpg"]["markers"]}
    markers = visnav.aruco.Detector().detect_markers(cv2.imread(str(photo)))
    assert sorted(m.id for m in markers) == sorted(gold)
    err = np.concatenate([np.linalg.norm(m.corners - gold[m.id], axis=1) for m in markers])
    # Measured 0.659 px RMS, 0.969 px worst.
    assert np.sqrt(np.mean(err ** 2)) < 0.7
    assert err.max() < 1.0


def test_render_equals_opencv():
    d = visnav.aruco.Dictionary("DICT_6X6_250")
    ocv = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_6X6_250)
    assert len(d) == 250 and d.marker_size == ocv.markerSize == 6
    for marker_id, side in [(0, 80), (23, 100), (249, 57)]:
        np.testing.assert_array_equal(d.render(marker_id, side),
                                      cv2.aruco.generateImageMarker(ocv, marker_id, side))
    assert "DICT_APRILTAG_36h11" in visnav.aruco.Dictionary.names()


def test_custom_dictionary_from_yaml(realdata):
    text = (realdata / "opencv_contrib_aruco_tutorial/samples/tutorial_dict.yml").read_text()
    d = visnav.aruco.Dictionary.from_opencv_yaml(text)
    assert len(d) == 35 and d.marker_size == 6
    board = cv2.imread(str(realdata / IMAGES / "gboriginal.png"))
    corners, ids = visnav.aruco.Detector(d).detect(board)
    # The grid board photo shows its 35 markers.
    assert len(ids) >= 30, len(ids)


def test_pose_equals_cli_and_opencv(cli, realdata, photo):
    cam_file = realdata / CAMERA
    [ref] = json_lines(cli("detect", "--dict", "DICT_6X6_250", "--camera", cam_file,
                           "--marker-length", "0.05", "--json", photo).stdout)
    cam = visnav.camera.read(cam_file, fallback_size=(640, 480))
    corners, ids = visnav.aruco.detect(visnav.image.load_gray(photo))
    assert len(ids) == len(ref["markers"]) == 6
    for c, theirs in zip(corners, ref["markers"]):
        pose = visnav.aruco.estimate_pose(c.astype(np.float64), 0.05, cam)
        # The CLI computes from float64 corners; float32 rounding moves a pose by < 1e-6.
        p = theirs["pose"]
        np.testing.assert_allclose(pose.best.R, p["R"], atol=2e-5)
        np.testing.assert_allclose(pose.best.t_m, p["t_m"], atol=2e-6)
        np.testing.assert_allclose(pose.alternative.t_m, p["alternative"]["t_m"], atol=2e-6)
        assert pose.ambiguous == p["ambiguous"]
        assert pose.best.reprojection_error_px <= pose.alternative.reprojection_error_px
        # From the float64 corners the CLI used: the same numbers exactly.
        exact = visnav.aruco.estimate_pose(np.array(theirs["corners"]), 0.05, cam)
        np.testing.assert_array_equal(exact.best.R, p["R"])
        np.testing.assert_array_equal(exact.best.t_m, p["t_m"])
        np.testing.assert_array_equal(exact.best.rvec.ravel(), p["rvec"])
        assert exact.best.reprojection_error_px == p["reprojection_error_px"]
        np.testing.assert_array_equal(exact.alternative.t_m, p["alternative"]["t_m"])
        # OpenCV's IPPE_SQUARE on the same corners: the same solution, up to its lack of
        # refinement (measured differences 0.18 to 0.52 mm at 0.67 to 0.87 m).
        h = 0.025
        obj = np.array([[-h, h, 0], [h, h, 0], [h, -h, 0], [-h, -h, 0]])
        n, rvecs, tvecs, _ = cv2.solvePnPGeneric(obj, c.reshape(4, 2).astype(np.float64),
                                                 cam.camera_matrix, cam.dist_coeffs,
                                                 flags=cv2.SOLVEPNP_IPPE_SQUARE)
        assert n == 2
        best_ocv = min(np.linalg.norm(t.ravel() - pose.best.t_m) for t in tvecs)
        assert best_ocv < 1e-3, best_ocv


def test_pose_accepts_shapes_and_rejects_bad(realdata, photo):
    cam = visnav.camera.read(realdata / CAMERA, fallback_size=(640, 480))
    corners, _ = visnav.aruco.detect(cv2.imread(str(photo)))
    a = visnav.aruco.estimate_pose(corners[0], 0.05, cam)
    b = visnav.aruco.estimate_pose(corners[0].reshape(4, 2), 0.05, cam)
    c = visnav.aruco.estimate_pose(corners[0].reshape(4, 2).tolist(), 0.05, cam)
    np.testing.assert_array_equal(a.best.t_m, b.best.t_m)
    np.testing.assert_array_equal(a.best.t_m, c.best.t_m)
    assert a.best.rvec.shape == (3, 1) and a.best.tvec.shape == (3, 1) and a.best.R.shape == (3, 3)
    with pytest.raises(ValueError, match="4 corners"):
        visnav.aruco.estimate_pose(corners[0][:, :3], 0.05, cam)
    with pytest.raises(ValueError, match="marker_length_m"):
        visnav.aruco.estimate_pose(corners[0], -1.0, cam)
    with pytest.raises(ValueError, match="NaN"):
        visnav.aruco.estimate_pose(np.full((4, 2), np.nan), 0.05, cam)
    with pytest.raises(ValueError, match="shape"):
        visnav.aruco.estimate_pose(np.zeros((4, 3)), 0.05, cam)
    with pytest.raises(TypeError):
        visnav.aruco.estimate_pose(corners[0], 0.05, "camera.yml")
    # Coincident corners: the algorithm's failure, as VisnavError with the Rust message.
    with pytest.raises(visnav.VisnavError, match="degenerate"):
        visnav.aruco.estimate_pose(np.full((4, 2), 300.0), 0.05, cam)


@pytest.mark.parametrize("bad, exc, message", [
    (np.zeros((48, 64), np.float32), TypeError, "dtype uint8"),
    (np.zeros((48, 64), np.uint16), TypeError, "dtype uint8"),
    ([[0, 1], [2, 3]], TypeError, "numpy.ndarray"),
    (None, TypeError, "numpy.ndarray"),
    (np.zeros((48, 64, 4), np.uint8), ValueError, "HxW"),
    (np.zeros((48,), np.uint8), ValueError, "HxW"),
    (np.zeros((0, 64), np.uint8), ValueError, "empty"),
    (np.zeros((48, 0, 3), np.uint8), ValueError, "empty"),
    (np.zeros((48, 128), np.uint8)[:, ::2], ValueError, "C-contiguous"),
    (np.zeros((64, 48), np.uint8).T, ValueError, "C-contiguous"),
    (np.asfortranarray(np.zeros((48, 64), np.uint8)), ValueError, "C-contiguous"),
])
def test_bad_images_raise(bad, exc, message):
    with pytest.raises(exc, match=message):
        visnav.aruco.detect(bad)
    with pytest.raises(exc, match=message):
        visnav.aruco.Detector().detect(bad)


def test_bad_arguments_raise():
    with pytest.raises(ValueError, match="unknown dictionary"):
        visnav.aruco.Dictionary("DICT_7X7_9999")
    with pytest.raises(ValueError, match="unknown dictionary"):
        visnav.aruco.detect(np.zeros((8, 8), np.uint8), "nope")
    with pytest.raises(TypeError, match="dictionary"):
        visnav.aruco.Detector(42)
    with pytest.raises(ValueError, match="threshold_window_px"):
        visnav.aruco.Detector(threshold_window_px=1)
    with pytest.raises(ValueError, match="not in the dictionary"):
        visnav.aruco.Dictionary("DICT_4X4_50").render(50, 60)
    # A read-only array (a view of bytes) is borrowed as well as a writable one.
    ro = np.frombuffer(bytes(64 * 48), np.uint8).reshape(48, 64)
    assert len(visnav.aruco.detect(ro)[1]) == 0


def test_threads_share_one_detector(photo):
    # The GIL is released during detection; calls on one detector take turns, results equal.
    grey = cv2.imread(str(photo), cv2.IMREAD_GRAYSCALE)
    det = visnav.aruco.Detector()
    want = det.detect(grey)[1].tolist()
    got = []

    def work():
        for _ in range(20):
            got.append(det.detect(grey)[1].tolist())
            got.append(visnav.aruco.detect(grey)[1].tolist())

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(got) == 160 and all(g == want for g in got)
