# Bad input gives a Python exception with the library's message, never a crash: ValueError
# (grabcut3d.Error) for bad arrays, values and prompts, TypeError for unknown parameters.
import copy
import json
import os

import numpy as np
import pytest

import grabcut3d
from conftest import DEMO

SCENE = os.path.join(DEMO, "scene.ply")
PROMPT = os.path.join(DEMO, "object_1.prompt.json")


@pytest.fixture(scope="module")
def mesh():
    return grabcut3d.load_mesh(SCENE)


@pytest.fixture(scope="module")
def prompt():
    with open(PROMPT) as f:
        return json.load(f)


def expect_value_error(phrase, call, *args, **kwargs):
    with pytest.raises(grabcut3d.Error) as error:  # a ValueError
        call(*args, **kwargs)
    assert phrase in str(error.value), str(error.value)


def test_vertices_of_the_wrong_shape(mesh):
    v, f = mesh
    expect_value_error("vertices: expected an (N, 3) array", grabcut3d.segment, v[:, :2], f, PROMPT)
    expect_value_error("vertices: expected an (N, 3) array", grabcut3d.segment, v.ravel(), f, PROMPT)


def test_vertices_of_the_wrong_dtype(mesh):
    v, f = mesh
    expect_value_error("float32 or float64", grabcut3d.segment, v.astype(np.int32), f, PROMPT)
    expect_value_error("float32 or float64", grabcut3d.segment, v.astype(np.float16), f, PROMPT)


def test_faces_of_the_wrong_shape(mesh):
    v, f = mesh
    expect_value_error("faces: expected", grabcut3d.segment, v, f[:, :2], PROMPT)
    expect_value_error("faces: expected", grabcut3d.segment, v, f.ravel(), PROMPT)


def test_faces_of_the_wrong_dtype(mesh):
    v, f = mesh
    expect_value_error("int32 or int64", grabcut3d.segment, v, f.astype(np.float32), PROMPT)
    expect_value_error("polygon 1", grabcut3d.segment, v, [[0, 1, 2], [0, 1]], PROMPT)
    expect_value_error("polygon 0", grabcut3d.segment, v, [[0.5, 1, 2]], PROMPT)


def test_nan_vertex(mesh):
    v, f = mesh
    v = v.copy()
    v[f[0, 0]] = np.nan
    expect_value_error("non-finite coordinate", grabcut3d.segment, v, f, PROMPT)


def test_out_of_range_indices(mesh):
    v, f = mesh
    for bad in (len(v), -1, 2**40):
        faces = f.astype(np.int64)
        faces[5, 1] = bad
        expect_value_error("face 5", grabcut3d.segment, v, faces, PROMPT)


def test_no_faces(mesh):
    v, _ = mesh
    expect_value_error("no faces", grabcut3d.segment, v, np.zeros((0, 3), np.int32), PROMPT)


def test_prompt_missing_keys(mesh, prompt):
    v, f = mesh
    expect_value_error("boxes", grabcut3d.segment, v, f, {})
    for key in ("camera", "rect"):
        bad = copy.deepcopy(prompt)
        del bad["boxes"][0][key]
        expect_value_error(f'boxes[0]: missing field "{key}"', grabcut3d.segment, v, f, bad)
    bad = copy.deepcopy(prompt)
    del bad["boxes"][0]["camera"]["fx"]
    expect_value_error('boxes[0].camera: missing field "fx"', grabcut3d.segment, v, f, bad)


def test_prompt_with_bad_values(mesh, prompt):
    v, f = mesh
    bad = copy.deepcopy(prompt)
    bad["boxes"][0]["rect"] = [100, 100, 50, 50]  # inverted
    expect_value_error("box 0: rect", grabcut3d.segment, v, f, bad)
    bad["boxes"][0]["rect"] = [float("nan"), 0, 10, 10]
    expect_value_error("prompt", grabcut3d.segment, v, f, bad)
    expect_value_error("no face of the mesh lies inside", grabcut3d.segment, v, f, {
        "boxes": [dict(prompt["boxes"][0], depth=[1000.0, 1001.0])]})


def test_prompt_file_missing_or_malformed(mesh, tmp_path):
    v, f = mesh
    expect_value_error("missing.json", grabcut3d.segment, v, f, str(tmp_path / "missing.json"))
    broken = tmp_path / "broken.json"
    broken.write_text("{\"boxes\": [")
    expect_value_error("broken.json", grabcut3d.segment, v, f, broken)
    expect_value_error("broken.json", grabcut3d.read_prompt, broken)
    with pytest.raises(TypeError, match="prompt"):
        grabcut3d.segment(v, f, 42)


def test_unknown_parameter_is_a_type_error_naming_it(mesh):
    v, f = mesh
    with pytest.raises(TypeError, match="'gama'"):
        grabcut3d.segment(v, f, PROMPT, gama=1.0)
    with pytest.raises(TypeError, match="'sigma'"):
        grabcut3d.GrabCut3DMesh(sigma=1.0)


def test_parameter_of_the_wrong_type_or_range(mesh):
    v, f = mesh
    with pytest.raises(TypeError, match="gamma"):
        grabcut3d.segment(v, f, PROMPT, gamma="high")
    with pytest.raises(TypeError, match="max_iterations"):
        grabcut3d.segment(v, f, PROMPT, max_iterations=2.5)
    with pytest.raises(TypeError, match="component_filter_enabled"):
        grabcut3d.segment(v, f, PROMPT, component_filter_enabled=1)
    expect_value_error("energy.gamma", grabcut3d.segment, v, f, PROMPT, gamma=-1.0)
    expect_value_error("max_iterations", grabcut3d.segment, v, f, PROMPT, max_iterations=0)
    # numpy scalars are numbers
    grabcut3d.segment(v, f, PROMPT, gamma=np.float32(150), max_iterations=np.int64(3))


def test_bad_cameras_boxes_and_clicks():
    expect_value_error("fx", grabcut3d.Camera, fx=-1.0)
    expect_value_error("world_to_camera", grabcut3d.Camera, world_to_camera=np.zeros((4, 4)))
    camera = grabcut3d.Camera()
    expect_value_error("rect", grabcut3d.Box, camera, (700, 0, 800, 10))
    expect_value_error("depth", grabcut3d.Box, camera, (0, 0, 10, 10), depth=(2.0, 1.0))
    expect_value_error("pixel", grabcut3d.Click, camera, (-5.0, 1.0))


def test_click_that_hits_nothing(mesh):
    v, f = mesh
    prompt = grabcut3d.to_prompt(PROMPT)
    camera = prompt.boxes[0].camera
    away = grabcut3d.Camera(world_to_camera=np.diag([1.0, 1.0, -1.0, 1.0]) @ camera.world_to_camera)
    grabcut = grabcut3d.GrabCut3DMesh()
    grabcut.set_input_mesh(v, f)
    grabcut.set_boxes(prompt.boxes)
    grabcut.set_clicks([grabcut3d.Click(away, (1.0, 1.0))])
    expect_value_error("click 0", grabcut.segment)


def test_class_without_input():
    grabcut = grabcut3d.GrabCut3DMesh()
    expect_value_error("no input", grabcut.segment)


def test_missing_and_unreadable_mesh_files(tmp_path):
    expect_value_error("missing.ply", grabcut3d.load_mesh, str(tmp_path / "missing.ply"))
    junk = tmp_path / "junk.ply"
    junk.write_bytes(b"not a ply file")
    expect_value_error("junk.ply", grabcut3d.load_mesh, junk)  # a Path
    expect_value_error("missing.pcd", grabcut3d.load_frame, str(tmp_path / "missing.pcd"))


def test_bad_clouds_and_frames():
    box = grabcut3d.Box(grabcut3d.Camera(), (0, 0, 639, 479))
    expect_value_error("points", grabcut3d.segment_cloud, np.zeros((10, 2)), box)
    expect_value_error("colours", grabcut3d.segment_cloud, np.zeros((10, 3)), box,
                       colours=np.zeros((9, 3)))
    expect_value_error("colours", grabcut3d.segment_cloud, np.zeros((10, 3)), box,
                       colours=np.full((10, 3), 2.0))
    expect_value_error("normals", grabcut3d.segment_cloud, np.zeros((10, 3)), box,
                       normals=np.zeros((9, 3)))
    expect_value_error("frame", grabcut3d.segment_frame, np.zeros((4, 4, 2)), (0, 0, 3, 3))
    expect_value_error("camera's image", grabcut3d.segment_frame, np.ones((48, 64)), (0, 0, 3, 3),
                       camera=grabcut3d.Camera())
    expect_value_error("rect", grabcut3d.segment_frame, np.ones((48, 64)), (100, 100, 200, 200))


def test_an_interpreter_without_numpy_is_told_which_one_the_module_is_for():
    import subprocess
    import sys
    # numpy made unimportable, as in an interpreter that has none (pyenv's, say).
    run = subprocess.run([sys.executable, "-c", "import sys; sys.modules['numpy'] = None; "
                          "import grabcut3d"], capture_output=True, text=True)
    assert run.returncode != 0
    assert "grabcut3d needs numpy" in run.stderr and "the module was built for /" in run.stderr, \
        run.stderr
