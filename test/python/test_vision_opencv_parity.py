"""The detector against OpenCV's own cv2.aruco, on either API generation (4.6 / >= 4.7)."""
import math

import cv2
import numpy as np

from leader_follower import _vision
from leader_follower.marker_layout import course_layout


def opencv_detect(grey, window, dictionary=0):
    """cv2.aruco with its sub-pixel refinement (half-window `window` px, at most half a
    module), by what the module has: ArucoDetector from 4.7, detectMarkers before."""
    aruco = cv2.aruco
    dictionary = aruco.getPredefinedDictionary(dictionary)
    if hasattr(aruco, 'ArucoDetector'):
        parameters = aruco.DetectorParameters()
    else:
        parameters = aruco.DetectorParameters_create()
    parameters.cornerRefinementMethod = aruco.CORNER_REFINE_SUBPIX
    parameters.cornerRefinementWinSize = window
    if hasattr(aruco, 'ArucoDetector'):
        corners, ids, _ = aruco.ArucoDetector(dictionary, parameters).detectMarkers(grey)
    else:
        corners, ids, _ = aruco.detectMarkers(grey, dictionary, parameters=parameters)
    return {} if ids is None else {int(i): c.reshape(4, 2) for i, c in zip(ids.ravel(), corners)}


def marker_image(dictionary, marker_id, side):
    aruco = cv2.aruco
    d = aruco.getPredefinedDictionary(dictionary)
    if hasattr(aruco, 'generateImageMarker'):
        return aruco.generateImageMarker(d, marker_id, side)
    return aruco.drawMarker(d, marker_id, side)


def photo_with_distortion():
    """Two markers pasted by homographies, then lens distortion, blur and noise."""
    rng = np.random.default_rng(7)
    size = (480, 640)
    ideal = np.full(size, 120, np.uint8)
    for marker_id, quad in ((2, [[120, 140], [260, 130], [270, 280], [115, 270]]),
                            (9, [[380, 200], [520, 215], [505, 330], [372, 318]])):
        sheet = np.full((280, 280), 235, np.uint8)
        sheet[40:240, 40:240] = marker_image(0, marker_id, 200)
        src = np.float32([[-0.5, -0.5], [279.5, -0.5], [279.5, 279.5], [-0.5, 279.5]])
        warp = cv2.getPerspectiveTransform(src, np.float32(quad))
        mask = cv2.warpPerspective(np.full_like(sheet, 255), warp, size[::-1],
                                   flags=cv2.INTER_NEAREST)
        pasted = cv2.warpPerspective(sheet, warp, size[::-1], flags=cv2.INTER_AREA)
        ideal[mask > 0] = pasted[mask > 0]
    k = np.array([[402.3, 0, 321.0], [0, 402.3, 238.0], [0, 0, 1]])
    d = np.array([-0.25, 0.07, 0.001, -0.001, -0.01])
    grid = np.stack(np.meshgrid(np.arange(640), np.arange(480)), -1).reshape(-1, 1, 2)
    undistorted = cv2.undistortPoints(grid.astype(np.float32), k, d, P=k).reshape(480, 640, 2)
    photo = cv2.remap(ideal, undistorted.astype(np.float32), None, cv2.INTER_LINEAR)
    photo = cv2.GaussianBlur(photo, (0, 0), 0.7)
    noise = rng.normal(0, 2.0, photo.shape)
    return np.clip(photo + noise, 0, 255).astype(np.uint8), k, d


def test_corners_agree_with_opencv_within_a_pixel():
    photo, k, d = photo_with_distortion()
    camera = _vision.PinholeCamera.from_hfov(640, 480)
    camera.fx, camera.fy, camera.cx, camera.cy = k[0, 0], k[1, 1], k[0, 2], k[1, 2]
    camera.distortion = list(d)
    ours = {f.id: f.corners for f in _vision.Detector().detect(photo, camera)}
    theirs = opencv_detect(photo, 5)
    assert sorted(ours) == sorted(theirs) == [2, 9]
    for marker_id in ours:
        assert np.linalg.norm(ours[marker_id] - theirs[marker_id], axis=1).max() < 1.0


def test_rendered_frame_agrees_with_opencv():
    renderer = _vision.Renderer(
        _vision_fixture('room.yaml'), 'wall_colour: [200, 190, 170]', True)
    camera = _vision.PinholeCamera.from_hfov(640, 480)
    follower = np.eye(4)
    leader = np.eye(4)
    leader[:3, :3] = [[-1, 0, 0], [0, -1, 0], [0, 0, 1]]
    leader[0, 3], leader[1, 3] = 1.4, -0.4  # clear of the short wall at x = 1, y in [0, 2]
    front = course_layout().front
    plate = _vision.MarkerPlate('leader', _vision.upright_plate_offset(front.x, front.y, front.z,
                                                                       front.yaw))
    image = renderer.render([('follower', follower), ('leader', leader)], [plate],
                            follower @ _vision.waffle_camera_mount(), camera, 'follower')
    grey = cv2.cvtColor(image, cv2.COLOR_RGB2GRAY)
    ours = {f.id: f.corners for f in _vision.Detector().detect(image, camera)}
    theirs = opencv_detect(grey, 3)
    assert list(ours) == [0]
    assert list(theirs) == [0]
    assert np.linalg.norm(ours[0] - theirs[0], axis=1).max() < 1.0
    assert math.isclose(cv2.contourArea(ours[0].astype(np.float32)),
                        cv2.contourArea(theirs[0]), rel_tol=0.1)


def _vision_fixture(name):
    import os
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    return os.path.join(root, 'test', 'fixtures', 'vision', name)
