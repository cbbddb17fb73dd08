"""visnav.calib: chessboard corners in OpenCV's shape close to OpenCV's, and calibration
equal to `visnav calibrate mono` and close to cv2.calibrateCamera."""

import json

import cv2
import numpy as np
import pytest

import visnav

BOARD = "opencv_stereo_chessboard_9x6"


@pytest.fixture(scope="module")
def lefts(realdata):
    # OpenCV's stereo_calib.xml list (it leaves out pair 10).
    files = sorted(p for p in (realdata / BOARD).glob("left*.jpg") if p.name != "left10.jpg")
    assert len(files) == 13
    return files


def test_chessboard_corners_like_opencv(lefts):
    img = cv2.imread(str(lefts[0]), cv2.IMREAD_GRAYSCALE)
    found, corners = visnav.calib.find_chessboard_corners(img, (9, 6))
    ok, ref = cv2.findChessboardCorners(img, (9, 6))
    assert found and ok
    ref = cv2.cornerSubPix(img, ref, (11, 11), (-1, -1),
                           (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_COUNT, 30, 0.001))
    # OpenCV 5.1's shape, (N, 2) float32.
    assert corners.shape == ref.shape == (54, 2) and corners.dtype == ref.dtype
    # The same order, saddle points within a few tenths of cornerSubPix's (measured 0.195 px
    # worst on left01).
    assert np.abs(corners - ref).max() < 0.25
    out = cv2.cvtColor(img, cv2.COLOR_GRAY2BGR)
    cv2.drawChessboardCorners(out, (9, 6), corners, found)
    found, none = visnav.calib.find_chessboard_corners(np.full((480, 640), 128, np.uint8), (9, 6))
    assert not found and none is None
    with pytest.raises(ValueError):
        visnav.calib.find_chessboard_corners(img, (2, 6))


def test_calibrate_images_equals_cli(cli, lefts, tmp_path):
    out = tmp_path / "left.yml"
    report = json.loads(cli("calibrate", "mono", "--board", "chessboard:9x6:0.025",
                            "--out", out, "--json", *lefts).stdout)
    cal = visnav.calib.calibrate_images([str(p) for p in lefts], "chessboard:9x6:0.025")
    # The same board search and solver on the same pixels: the same numbers.
    assert cal.rms_px == report["rms_px"]
    np.testing.assert_array_equal(cal.camera_matrix, report["camera_matrix"])
    np.testing.assert_array_equal(cal.dist_coeffs, report["distortion_coefficients"])
    assert cal.per_view_rms_px == report["per_view_rms_px"]
    assert cal.corners_used == report["corners_used"]
    assert cal.std_dev == report["std_dev"]
    written = visnav.camera.read(out)
    assert written == cal.camera
    # OpenCV 5.1's calibrateCamera on these images: RMS 0.409 px, fx 536.07 (realdata
    # README). The saddle-point corners fit better (measured RMS 0.164 px, 12 views kept) and
    # fx lands 2.6 px from OpenCV's.
    assert cal.rms_px < 0.2
    assert len(cal.views_used) >= 12
    assert abs(cal.camera_matrix[0, 0] - 536.07) < 3.0


def test_calibrate_camera_from_points_like_opencv(lefts):
    objp = np.zeros((54, 3))
    objp[:, :2] = np.mgrid[0:9, 0:6].T.reshape(-1, 2) * 0.025
    obj, img_pts = [], []
    for f in lefts:
        grey = cv2.imread(str(f), cv2.IMREAD_GRAYSCALE)
        found, corners = visnav.calib.find_chessboard_corners(grey, (9, 6))
        if found:
            obj.append(objp)
            img_pts.append(corners)
    assert len(obj) >= 12
    cal = visnav.calib.calibrate_camera(obj, img_pts, (640, 480), keep_outliers=True)
    rms, k, d, _, _ = cv2.calibrateCamera([o.astype(np.float32) for o in obj], img_pts,
                                          (640, 480), None, None)
    # Both minimise the same reprojection error over the same corners: the same optimum
    # (measured: RMS 4e-8 px apart, K entries within 2.2e-5 px).
    assert abs(cal.rms_px - rms) < 1e-6, (cal.rms_px, rms)
    np.testing.assert_allclose(cal.camera_matrix, k, rtol=0, atol=1e-4)
    assert len(cal.poses) == len(obj) and all(p is not None for p in cal.poses)
    with pytest.raises(ValueError, match="views"):
        visnav.calib.calibrate_camera(obj, img_pts[:-1], (640, 480))
    with pytest.raises(ValueError, match="model"):
        visnav.calib.calibrate_camera(obj, img_pts, (640, 480), model="fisheye")
    with pytest.raises(ValueError, match="board"):
        visnav.calib.calibrate_images([str(lefts[0])], "chessboard:9x9:0.025")
