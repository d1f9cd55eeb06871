# Open3D beside grabcut3d: the example (modules/python/examples/open3d_extract.py) run as a user
# runs it, an Open3D TriangleMesh segmented through its arrays, and cameras from Open3D's
# PinholeCameraParameters checked against Open3D's own back-projection.
import os
import subprocess
import sys

import numpy as np
import pytest

import grabcut3d
from conftest import DEMO, SOURCE_DIR, cli_labels

o3d = pytest.importorskip("open3d", reason="Open3D is not installed (Debian: python3-open3d)")

EXAMPLE = os.path.join(SOURCE_DIR, "modules", "python", "examples", "open3d_extract.py")
SCENE = os.path.join(DEMO, "scene.ply")
sys.path.insert(0, os.path.dirname(EXAMPLE))
import open3d_extract  # noqa: E402


def prompt_path(k):
    return os.path.join(DEMO, f"object_{k}.prompt.json")


def triangle_corners(mesh, triangles=None):
    """Each triangle's three corners (rows of coordinates), in triangle order."""
    vertices = np.asarray(mesh.vertices)
    triangles = np.asarray(mesh.triangles) if triangles is None else triangles
    return vertices[triangles].reshape(len(triangles), 9)


def test_the_example_writes_the_object(cli, tmp_path):
    out = tmp_path / "object.ply"
    run = subprocess.run([sys.executable, EXAMPLE, SCENE, prompt_path(1), str(out)],
                         capture_output=True, text=True, cwd=SOURCE_DIR)
    assert run.returncode == 0, run.stderr
    labels = cli_labels(cli, SCENE, prompt_path(1), tmp_path)
    assert f"the object, {labels.sum()} of {len(labels)} triangles" in run.stdout, run.stdout
    scene = o3d.io.read_triangle_mesh(SCENE)
    written = o3d.io.read_triangle_mesh(str(out))
    # The object's triangles, in the scene's order, and only the vertices they use.
    np.testing.assert_allclose(
        triangle_corners(written),
        triangle_corners(scene, np.asarray(scene.triangles)[labels == 1]), rtol=0, atol=1e-6)
    assert len(written.vertices) == len(np.unique(np.asarray(scene.triangles)[labels == 1]))


def test_the_example_says_what_it_could_not_read(tmp_path):
    missing = tmp_path / "missing.ply"
    run = subprocess.run([sys.executable, EXAMPLE, str(missing), prompt_path(1),
                          str(tmp_path / "out.ply")], capture_output=True, text=True)
    assert run.returncode != 0 and "missing.ply: no triangles" in run.stderr, run.stderr


@pytest.mark.parametrize("k", [1, 2, 3, 4])
def test_an_open3d_mesh_gives_the_cli_labels(cli, tmp_path, k):
    mesh = o3d.io.read_triangle_mesh(SCENE)
    assert np.asarray(mesh.vertices).dtype == np.float64  # Open3D's layout, read in place
    selected, labels = open3d_extract.extract(mesh, open3d_extract.boxes_through_open3d(
        prompt_path(k)))
    np.testing.assert_array_equal(labels, cli_labels(cli, SCENE, prompt_path(k), tmp_path))
    assert isinstance(selected, o3d.geometry.TriangleMesh)
    assert len(selected.triangles) == labels.sum() > 0
    # The input mesh is left as it was.
    assert len(mesh.triangles) == len(labels)


def open3d_parameters(width=64, height=48):
    parameters = o3d.camera.PinholeCameraParameters()
    parameters.intrinsic = o3d.camera.PinholeCameraIntrinsic(width, height, 50.0, 55.0, 30.5, 25.0)
    # A camera 3 units from the origin, turned 30 degrees about y and 10 about x.
    a, b = np.radians(30.0), np.radians(10.0)
    turn_y = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
    turn_x = np.array([[1, 0, 0], [0, np.cos(b), -np.sin(b)], [0, np.sin(b), np.cos(b)]])
    extrinsic = np.eye(4)
    extrinsic[:3, :3] = turn_x @ turn_y
    extrinsic[:3, 3] = [0.2, -0.1, 3.0]
    parameters.extrinsic = extrinsic
    return parameters


def test_a_camera_from_open3d_projects_as_open3d_back_projects():
    parameters = open3d_parameters()
    camera = grabcut3d.Camera.from_open3d(parameters)
    assert (camera.width, camera.height) == (64, 48)
    np.testing.assert_allclose(camera.intrinsic_matrix, parameters.intrinsic.intrinsic_matrix)
    np.testing.assert_allclose(camera.world_to_camera, parameters.extrinsic)
    # Open3D back-projects every pixel of a depth image (camera z, here 2 to 4) into the world
    # through the same parameters; our projection must bring each point back to its pixel.
    rows, columns = np.mgrid[0:48, 0:64]
    depth = (2.0 + (rows + columns) / 55.0).astype(np.float32)
    points = np.asarray(o3d.geometry.PointCloud.create_from_depth_image(
        o3d.geometry.Image(depth), parameters.intrinsic, parameters.extrinsic, depth_scale=1.0,
        depth_trunc=10.0).points)
    assert points.shape == (48 * 64, 3)
    pixels = np.stack([columns.ravel(), rows.ravel()], axis=1).astype(float)
    np.testing.assert_allclose(camera.project(points), pixels, atol=1e-4)
    np.testing.assert_allclose(camera.to_camera(points)[:, 2], depth.ravel(), rtol=1e-5)
    # A box with its edges half-way between pixels holds exactly the points of the pixels in it.
    box = grabcut3d.Box(camera, (0.5, 10.5, 31.5, 40.5))
    u, v = pixels[:, 0], pixels[:, 1]
    inside = (u >= 1) & (u <= 31) & (v >= 11) & (v <= 40)
    np.testing.assert_array_equal(box.contains(points), inside)


def test_a_camera_goes_to_open3d_and_back():
    camera = grabcut3d.Camera.from_open3d(open3d_parameters(80, 60))
    parameters = camera.to_open3d()
    assert isinstance(parameters, o3d.camera.PinholeCameraParameters)
    assert (parameters.intrinsic.width, parameters.intrinsic.height) == (80, 60)
    np.testing.assert_allclose(parameters.intrinsic.intrinsic_matrix, camera.intrinsic_matrix)
    np.testing.assert_allclose(parameters.extrinsic, camera.world_to_camera)
    again = grabcut3d.Camera.from_open3d(parameters)
    assert (again.fx, again.fy, again.cx, again.cy) == (camera.fx, camera.fy, camera.cx, camera.cy)


def test_an_invalid_open3d_camera_is_a_value_error():
    # Open3D's default parameters: no image size, zero intrinsics.
    with pytest.raises(grabcut3d.Error, match="camera"):
        grabcut3d.Camera.from_open3d(o3d.camera.PinholeCameraParameters())
