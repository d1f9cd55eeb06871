# grabcut3d.segment_cloud and grabcut3d.segment_frame: a generated scene's vertices as a point
# cloud (normals given or estimated), colours in each form on a flat cloud, and a generated depth
# frame segmented as `grabcut3d capture` segments it (the same mask), from its points or from its
# depths alone.
import os

import numpy as np
import pytest

import grabcut3d
from conftest import run


@pytest.fixture(scope="module")
def capture(cli, tmp_path_factory):
    """A generated scene with one rendered depth frame: (folder, frame file, rect text)."""
    out = tmp_path_factory.mktemp("capture")
    run(cli, "generate", "--out", str(out), "--faces", "20000", "--objects", "3", "--seed", "3",
        "--frames", "1")
    frames = out / "frames"
    return str(out), str(frames / "frame_000.pcd"), (frames / "rect.txt").read_text().strip()


@pytest.fixture(scope="module")
def dense_scene(cli, tmp_path_factory):
    """A generated scene fine enough for normals estimated on its vertices (as tests/cloud's):
    (vertices, vertex normals of the mesh, per-vertex truth, folder)."""
    out = tmp_path_factory.mktemp("dense")
    run(cli, "generate", "--out", str(out), "--faces", "60000", "--seed", "2")
    vertices, faces = grabcut3d.load_mesh(str(out / "scene.ply"))
    corners = vertices[faces].astype(np.float64)
    face_normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    normals = np.zeros((len(vertices), 3))
    np.add.at(normals, faces.ravel(), np.repeat(face_normals, 3, axis=0))  # area-weighted
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    face_truth = np.loadtxt(out / "scene.truth.txt", dtype=np.int32)
    truth = np.zeros(len(vertices), np.int32)  # a vertex of any face of object k is object k
    for k in np.unique(face_truth[face_truth > 0]):
        truth[faces[face_truth == k].ravel()] = k
    return vertices, normals, truth, str(out)


def iou(a, b):
    return np.sum(a & b) / np.sum(a | b)


def mask_of(indices, size):
    mask = np.zeros(size, bool)
    mask[indices] = True
    return mask


def test_a_cloud_with_normals_gives_each_object(dense_scene):
    vertices, normals, truth, folder = dense_scene
    for k in (1, 2, 3):
        prompt = os.path.join(folder, f"object_{k}.prompt.json")
        indices = grabcut3d.segment_cloud(vertices, prompt, normals=normals)
        assert indices.dtype == np.int64 and np.all(np.diff(indices) > 0)
        score = iou(mask_of(indices, len(vertices)), truth == k)
        assert score > 0.95, (k, score)
        # Only points inside the box's frustum can be the object.
        assert grabcut3d.to_prompt(prompt).boxes[0].contains(vertices)[indices].all()
        # The normals given are the ones used: estimated ones, turned towards the camera, point
        # inwards on the far side of each closed object and give another result.
        estimated = grabcut3d.segment_cloud(vertices, prompt)
        assert not np.array_equal(estimated, indices), k


def test_estimated_normals_face_the_box_camera(dense_scene):
    # Without normals they are estimated and turned towards the box's camera: given the points
    # that camera sees (as a depth camera would), the object comes out.
    vertices, normals, truth, folder = dense_scene
    for k in (1, 2, 3):
        prompt = os.path.join(folder, f"object_{k}.prompt.json")
        camera = grabcut3d.to_prompt(prompt).boxes[0].camera
        rotation, translation = camera.world_to_camera[:3, :3], camera.world_to_camera[:3, 3]
        eye = -rotation.T @ translation
        seen = np.einsum("ij,ij->i", normals, eye - vertices) > 0
        indices = grabcut3d.segment_cloud(vertices[seen], prompt)
        score = iou(mask_of(indices, seen.sum()), truth[seen] == k)
        assert score > 0.85, (k, score)


def flat_cloud():
    """A flat 61 x 61 lattice of [0, 30]^2 (z = 0) whose points differ only in colour: a red
    patch (11, 19)^2 in green; the box [5, 25]^2 seen from 10 above (tests/cloud's scene)."""
    y, x = np.mgrid[0:61, 0:61] * 0.5
    points = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    red = (points[:, 0] > 11) & (points[:, 0] < 19) & (points[:, 1] > 11) & (points[:, 1] < 19)
    colours = np.where(red[:, None], [204, 26, 26], [77, 128, 77]).astype(np.uint8)
    camera = grabcut3d.Camera(width=30, height=30, fx=10, fy=10, cx=15, cy=15,
                              world_to_camera=[[1, 0, 0, -15], [0, 1, 0, -15], [0, 0, 1, 10],
                                               [0, 0, 0, 1]])
    return points, colours, red, grabcut3d.Box(camera, (5, 5, 25, 25))


def test_cloud_colours_in_each_form():
    points, colours, red, box = flat_cloud()
    # gamma 10: at the default the cheapest cut of a flat patch is no object.
    without = grabcut3d.segment_cloud(points, box, gamma=10.0)
    assert iou(mask_of(without, len(points)), red) < 0.5
    ignored = grabcut3d.segment_cloud(points, box, colours=colours, gamma=10.0)
    np.testing.assert_array_equal(ignored, without)  # colour_weight 0: the colour term is off
    with_bytes = grabcut3d.segment_cloud(points, box, colours=colours, gamma=10.0,
                                         colour_weight=10.0)
    assert iou(mask_of(with_bytes, len(points)), red) > 0.9
    # Open3D's colours are floats in [0, 1]: the same bytes, the same object.
    with_floats = grabcut3d.segment_cloud(points, box, colours=colours / 255.0, gamma=10.0,
                                          colour_weight=10.0)
    np.testing.assert_array_equal(with_floats, with_bytes)
    # Colours and normals together (PointXYZRGBNormal).
    normals = np.tile([0.0, 0.0, -1.0], (len(points), 1))  # towards the camera, above
    both = grabcut3d.segment_cloud(points, box, colours=colours, normals=normals, gamma=10.0,
                                   colour_weight=10.0)
    assert iou(mask_of(both, len(points)), red) > 0.9


def test_nan_points_are_skipped(dense_scene):
    vertices, normals, truth, folder = dense_scene
    holes = vertices.astype(np.float64)
    holes[::50] = np.nan
    indices = grabcut3d.segment_cloud(holes, os.path.join(folder, "object_1.prompt.json"),
                                      normals=normals)
    assert len(indices) > 0 and not np.any(indices % 50 == 0)
    assert iou(mask_of(indices, len(holes)), (truth == 1) & ~np.isnan(holes[:, 0])) > 0.9


def capture_mask(cli, frame, rect, out):
    run(cli, "capture", "--input", frame, "--rect", rect, "--output", str(out))
    return np.loadtxt(out / "frame_0.labels.txt", dtype=np.uint8)


def test_a_frame_gives_the_capture_labels(cli, capture, tmp_path):
    folder, frame, rect = capture
    points, colours = grabcut3d.load_frame(frame)
    assert points.shape == (480, 640, 3) and points.dtype == np.float32
    assert colours.shape == (480, 640, 3) and colours.dtype == np.uint8
    assert np.isnan(points[..., 2]).any()  # pixels without a return
    box = [float(x) for x in rect.split(",")]
    mask = grabcut3d.segment_frame(points, box)
    assert mask.shape == (480, 640) and mask.dtype == np.uint8
    np.testing.assert_array_equal(mask.ravel(), capture_mask(cli, frame, rect, tmp_path))
    truth = np.loadtxt(os.path.join(folder, "frames", "frame_000.truth.txt"), dtype=np.int32)
    assert iou(mask.ravel() == 1, truth == 1) > 0.9


def test_a_depth_image_back_projected_gives_the_same_object(capture):
    folder, frame, rect = capture
    points, _ = grabcut3d.load_frame(frame)
    box = [float(x) for x in rect.split(",")]
    from_points = grabcut3d.segment_frame(points, box)
    depth = np.nan_to_num(points[..., 2], nan=0.0)  # 0: no return
    camera = grabcut3d.Camera.kinect(640, 480)
    # The frame's points are the back-projections of its depths through the Kinect camera.
    rows, columns = np.mgrid[0:480, 0:640]
    valid = depth > 0
    np.testing.assert_allclose(points[valid][:, 0],
                               ((columns - camera.cx) * depth / camera.fx)[valid], atol=1e-3)
    from_depth = grabcut3d.segment_frame(depth, box, camera=camera)
    assert iou(from_depth == 1, from_points == 1) > 0.98
    truth = np.loadtxt(os.path.join(folder, "frames", "frame_000.truth.txt"), dtype=np.int32)
    assert iou(from_depth.ravel() == 1, truth == 1) > 0.9
