"""visnav.camera: files that cv2.FileStorage and `visnav camera` agree on, projection and
undistortion equal to OpenCV's."""

import json

import cv2
import numpy as np
import pytest

import visnav

CAMERA = "opencv_contrib_aruco_tutorial/samples/tutorial_camera_params.yml"
K = np.array([[612.0, 0.0, 321.5], [0.0, 611.0, 239.25], [0.0, 0.0, 1.0]])
DIST = np.array([-0.21, 0.07, 0.0012, -0.0008, -0.011])


@pytest.fixture
def cam():
    return visnav.camera.Camera.from_matrix(K, DIST, width=640, height=480)


def test_read_equals_cli_and_filestorage(cli, realdata):
    path = realdata / CAMERA
    cam = visnav.camera.read(path, fallback_size=(640, 480))
    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
    np.testing.assert_array_equal(cam.camera_matrix, fs.getNode("camera_matrix").mat())
    np.testing.assert_array_equal(cam.dist_coeffs,
                                  fs.getNode("distortion_coefficients").mat().ravel())
    # A file with its size: what `visnav camera show` prints.
    sized = realdata / "opencv_contrib_aruco_tutorial/samples/tutorial_camera_charuco.yml"
    shown = json.loads(cli("camera", "show", sized).stdout)
    c = visnav.camera.read(sized)
    assert (c.width, c.height) == (shown["width"], shown["height"])
    np.testing.assert_array_equal(c.camera_matrix, shown["camera_matrix"])
    np.testing.assert_array_equal(c.dist_coeffs, shown["distortion_coefficients"])


@pytest.mark.parametrize("name, fmt", [("cam.yml", None), ("cam.xml", None),
                                       ("cam10.yml", "yaml1.0")])
def test_write_reads_back_in_opencv(cam, tmp_path, name, fmt):
    path = tmp_path / name
    visnav.camera.write(path, cam, format=fmt)
    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
    np.testing.assert_array_equal(fs.getNode("camera_matrix").mat(), K)
    np.testing.assert_array_equal(fs.getNode("distortion_coefficients").mat().ravel(), DIST)
    assert int(fs.getNode("image_width").real()) == 640
    assert visnav.camera.read(path) == cam


def test_ros_round_trip_equals_cli(cli, cam, tmp_path):
    yml = tmp_path / "left.yml"
    visnav.camera.write(yml, cam)
    cli("camera", "convert", yml, tmp_path / "cli_ros.yaml", "--to", "ros")
    visnav.camera.write_ros(tmp_path / "py_ros.yaml", cam, camera_name="left")
    # The same writer: the same bytes.
    assert (tmp_path / "py_ros.yaml").read_bytes() == (tmp_path / "cli_ros.yaml").read_bytes()
    back, name = visnav.camera.read_ros(tmp_path / "py_ros.yaml")
    assert back == cam and name == "left"
    assert visnav.camera.read(tmp_path / "py_ros.yaml") == cam


def test_stereo_files(tmp_path, cam):
    right = visnav.camera.Camera(600.0, 600.0, 320.0, 240.0, 640, 480)
    r = cv2.Rodrigues(np.array([0.01, -0.02, 0.003]))[0]
    stereo = visnav.camera.StereoCalibration(cam, right, r, [-0.4, 0.001, 0.002])
    visnav.camera.write_stereo(tmp_path / "stereo.yml", stereo)
    fs = cv2.FileStorage(str(tmp_path / "stereo.yml"), cv2.FILE_STORAGE_READ)
    np.testing.assert_array_equal(fs.getNode("R").mat(), r)
    np.testing.assert_array_equal(fs.getNode("T").mat().ravel(), [-0.4, 0.001, 0.002])
    back = visnav.camera.read_stereo(tmp_path / "stereo.yml")
    np.testing.assert_array_equal(back.R, r)
    assert back.left == cam and back.right == right
    assert abs(back.baseline_m - np.linalg.norm([-0.4, 0.001, 0.002])) < 1e-15
    with pytest.raises(ValueError):
        visnav.camera.StereoCalibration(cam, right, np.eye(3), [0.0, 0.0, 0.0])


def test_project_equals_opencv(cam):
    rng = np.random.default_rng(3)
    pts = np.column_stack([rng.uniform(-1, 1, 200), rng.uniform(-0.8, 0.8, 200),
                           rng.uniform(0.5, 15, 200)])
    ours = cam.project(pts)
    ref, _ = cv2.projectPoints(pts, np.zeros(3), np.zeros(3), K, DIST)
    # Measured 1.1e-13 px apart.
    np.testing.assert_allclose(ours, ref.reshape(-1, 2), rtol=0, atol=1e-12)
    rvec, tvec = np.array([0.1, -0.2, 0.05]), np.array([0.02, -0.01, 3.0])
    ref, _ = cv2.projectPoints(pts - [0, 0, 8], rvec, tvec, K, DIST)
    mask = ((cv2.Rodrigues(rvec)[0] @ (pts - [0, 0, 8]).T).T + tvec)[:, 2] > 0
    np.testing.assert_allclose(cam.project_points((pts - [0, 0, 8])[mask], rvec, tvec),
                               ref.reshape(-1, 2)[mask], atol=1e-9)
    with pytest.raises(ValueError, match="not in front"):
        cam.project(np.array([[0.0, 0.0, -1.0]]))
    with pytest.raises(ValueError, match="shape"):
        cam.project(np.zeros((3, 2)))


def test_undistort_points_equals_opencv(cam):
    rng = np.random.default_rng(5)
    px = np.column_stack([rng.uniform(20, 620, 300), rng.uniform(20, 460, 300)])
    ours = cam.undistort_points(px)
    # OpenCV's fixed-point iteration stops short of convergence at its default 5 iterations
    # (2.4e-6 off); given 20 it converges to ours (measured 9.4e-16 apart).
    ref = cv2.undistortPoints(px.reshape(-1, 1, 2), K, DIST, None, None, None,
                              (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-15))
    np.testing.assert_allclose(ours, ref.reshape(-1, 2), rtol=0, atol=1e-12)
    # With P: pixels of the new camera; and the round trip through project is exact.
    back = cam.undistort_points(px, P=K)
    again = cam.project(np.column_stack([ours, np.ones(len(ours))]))
    np.testing.assert_allclose(again, px, rtol=0, atol=1e-11)  # measured 5e-13 px
    assert back.shape == (300, 2)


def test_undistort_image_equals_opencv(cam):
    rng = np.random.default_rng(8)
    img = cv2.GaussianBlur(rng.integers(0, 256, (480, 640), dtype=np.uint8), (0, 0), 2.0)
    ours = cam.undistort_image(img)
    ref = cv2.undistort(img, K, DIST)
    diff = np.abs(ours.astype(int) - ref.astype(int))
    # Bilinear remaps of the same maps: within 1 grey level (OpenCV's fixed-point weights);
    # measured 3.6 % of the pixels one level apart, none more.
    assert diff.max() <= 1, diff.max()
    assert (diff > 0).mean() < 0.05
    with pytest.raises(ValueError, match="camera"):
        cam.undistort_image(np.zeros((10, 10), np.uint8))


def test_bad_camera_arguments():
    with pytest.raises(ValueError):
        visnav.camera.Camera.from_matrix(np.eye(3) * -1, None, 640, 480)
    with pytest.raises(ValueError, match="must be a 3x3"):
        visnav.camera.Camera.from_matrix(np.eye(2), None, 640, 480)
    with pytest.raises(ValueError):
        visnav.camera.Camera(500, 500, 320, 240, 640, 480, dist_coeffs=[0.1, 0.2, 0.3])
    with pytest.raises(ValueError):
        visnav.camera.Camera(500, 500, 320, 240, 0, 480)
    with pytest.raises(visnav.VisnavError, match="nowhere.yml"):
        visnav.camera.read("/nonexistent/nowhere.yml")
    with pytest.raises(ValueError, match="format"):
        visnav.camera.write("x.yml", visnav.camera.Camera(1, 1, 0, 0, 2, 2), format="json")
