# grabcut3d.segment and GrabCut3DMesh: the CLI's labels on the demo scene and generated scenes,
# every input form, the parameters, and the graph kept between clicks.
import json
import os

import numpy as np
import pytest

import grabcut3d
from conftest import DEMO, cli_labels

SCENE = os.path.join(DEMO, "scene.ply")


def demo_prompt(k=1, tight=False):
    return os.path.join(DEMO, f"object_{k}{'.tight' if tight else ''}.prompt.json")


@pytest.mark.parametrize("k", [1, 2, 3, 4])
def test_demo_scene_gives_the_cli_labels(cli, tmp_path, k):
    vertices, faces = grabcut3d.load_mesh(SCENE)
    labels = grabcut3d.segment(vertices, faces, demo_prompt(k))
    assert labels.dtype == np.uint8 and labels.shape == (len(faces),)
    assert 0 < labels.sum() < len(faces)
    np.testing.assert_array_equal(labels, cli_labels(cli, SCENE, demo_prompt(k), tmp_path))


def test_generated_scenes_give_the_cli_labels(cli, generated, tmp_path):
    for folder, objects in generated:
        mesh = os.path.join(folder, "scene.ply")
        vertices, faces = grabcut3d.load_mesh(mesh)
        truth = np.loadtxt(os.path.join(folder, "scene.truth.txt"), dtype=np.int32)
        for k in range(1, objects + 1):
            for name in (f"object_{k}.prompt.json", f"object_{k}.tight.prompt.json"):
                prompt = os.path.join(folder, name)
                labels = grabcut3d.segment(vertices, faces, prompt)
                np.testing.assert_array_equal(labels, cli_labels(cli, mesh, prompt, tmp_path),
                                              err_msg=prompt)
            loose = grabcut3d.segment(vertices, faces, os.path.join(folder, f"object_{k}.prompt.json"))
            iou = np.sum((loose == 1) & (truth == k)) / np.sum((loose == 1) | (truth == k))
            assert iou > 0.9, (folder, k, iou)


def test_parameters_are_the_cli_flags(cli, tmp_path):
    vertices, faces = grabcut3d.load_mesh(SCENE)
    prompt = demo_prompt(2)
    # The paper's method: the ideas beyond it off.
    paper = grabcut3d.segment(vertices, faces, prompt, component_filter_enabled=False,
                              normal_filter_iterations=0, box_edge_max_distance=0.0, gamma=60)
    default = grabcut3d.segment(vertices, faces, prompt)
    assert not np.array_equal(paper, default)
    np.testing.assert_array_equal(paper, cli_labels(
        cli, SCENE, prompt, tmp_path, "--component-filter", "false", "--normal-filter", "0",
        "--box-edge", "0", "--gamma", "60"))


def test_every_parameter_has_a_keyword():
    defaults = grabcut3d.parameter_defaults()
    fields = grabcut3d.parameter_fields()
    assert list(defaults) == list(fields)
    assert len(defaults) == 32
    assert defaults["guard_collapse_ratio"] == 0.7
    assert fields["gamma"] == "energy.gamma" and defaults["gamma"] == 150.0
    assert fields["normal_filter_iterations"] == "normal_filter.iterations"
    assert defaults["component_filter_enabled"] is True
    assert defaults["max_iterations"] == 10


def test_prompt_forms_agree():
    vertices, faces = grabcut3d.load_mesh(SCENE)
    path = demo_prompt(3)
    with open(path) as f:
        as_dict = json.load(f)
    reference = grabcut3d.segment(vertices, faces, path)
    np.testing.assert_array_equal(grabcut3d.segment(vertices, faces, as_dict), reference)
    # numpy values inside the dict, as code that builds prompts has them
    box = as_dict["boxes"][0]
    box["camera"]["world_to_camera"] = np.array(box["camera"]["world_to_camera"])
    box["rect"] = np.array(box["rect"])
    np.testing.assert_array_equal(grabcut3d.segment(vertices, faces, as_dict), reference)
    boxes = grabcut3d.to_prompt(path).boxes
    np.testing.assert_array_equal(grabcut3d.segment(vertices, faces, boxes[0]), reference)
    np.testing.assert_array_equal(grabcut3d.segment(vertices, faces, boxes), reference)
    assert grabcut3d.read_prompt(path)["boxes"][0]["rect"] == pytest.approx(
        json.load(open(path))["boxes"][0]["rect"])


def test_array_forms_agree():
    vertices, faces = grabcut3d.load_mesh(SCENE)
    assert vertices.dtype == np.float32 and faces.dtype == np.int32 and faces.shape[1] == 3
    prompt = demo_prompt(1)
    reference = grabcut3d.segment(vertices, faces, prompt)
    forms = [
        (vertices.astype(np.float64), faces),
        (vertices, faces.astype(np.int64)),
        (vertices, [list(f) for f in faces]),  # a list of polygons
        (np.asfortranarray(vertices), np.asfortranarray(faces)),  # other strides
        (np.hstack([vertices, vertices])[:, :3], faces),  # a view with a row stride of 6
        (vertices[::-1][::-1], faces),
    ]
    for v, f in forms:
        np.testing.assert_array_equal(grabcut3d.segment(v, f, prompt), reference)


def test_polygons_of_mixed_sizes():
    # Two quads of a unit square strip seen from above, and a triangle.
    vertices = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0], [2, 1, 0],
                         [3, 0.5, 0]], dtype=np.float64)
    faces = [[0, 1, 2, 3], [1, 4, 5, 2], [4, 6, 5]]
    camera = grabcut3d.Camera(width=640, height=480, fx=100, fy=100, cx=320, cy=240,
                              world_to_camera=[[1, 0, 0, -1.5], [0, -1, 0, 0.5], [0, 0, -1, 5],
                                               [0, 0, 0, 1]])
    box = grabcut3d.Box(camera, (0, 0, 639, 479))
    labels = grabcut3d.segment(vertices, faces, box)
    assert labels.shape == (3,)


def test_the_class_keeps_its_graph_between_clicks():
    vertices, faces = grabcut3d.load_mesh(SCENE)
    prompt = grabcut3d.to_prompt(demo_prompt(1))
    grabcut = grabcut3d.GrabCut3DMesh()
    grabcut.set_input_mesh(vertices, faces)
    grabcut.set_boxes(prompt.boxes)
    labels = grabcut.segment()
    np.testing.assert_array_equal(labels, grabcut3d.segment(vertices, faces, prompt))
    result = grabcut.result
    assert result.iterations >= 1 and result.object_faces == labels.sum()
    assert result.initial_foreground > result.object_faces
    assert "max_flow" in result.timings and np.isfinite(result.energy)
    assert not grabcut.graph_reused
    # A background click on an object face: the graph is reused, the face leaves the object.
    camera = prompt.boxes[0].camera
    centroid = vertices[faces[np.flatnonzero(labels)[0]]].mean(axis=0)
    pixel = camera.project(centroid[None])[0]
    grabcut.set_clicks([grabcut3d.Click(camera, pixel, object=False)])
    corrected = grabcut.segment()
    assert grabcut.graph_reused
    assert len(grabcut.clicked_faces) == 1 and corrected[grabcut.clicked_faces[0]] == 0
    # The same as the function with the click in the prompt.
    np.testing.assert_array_equal(
        corrected, grabcut3d.segment(vertices, faces, grabcut3d.Prompt(
            prompt.boxes, [grabcut3d.Click(camera, pixel, object=False)])))


def test_a_box_on_bare_floor_falls_back_and_says_why():
    vertices, faces = grabcut3d.load_mesh(SCENE)
    prompt = grabcut3d.read_prompt(demo_prompt(1))
    u0, v0, u1, v1 = prompt["boxes"][0]["rect"]
    prompt["boxes"][0]["rect"] = [u0, v1 + 5, u1, v1 + 60]  # under object 1: the floor
    grabcut = grabcut3d.GrabCut3DMesh()
    grabcut.set_input_mesh(vertices, faces)
    grabcut.set_boxes(grabcut3d.to_prompt(prompt).boxes)
    labels = grabcut.segment()
    assert grabcut.result.fallback.startswith("empty: ") and labels.sum() > 0
    assert grabcut.result.refused_iteration == 0
    grabcut.set_parameters(guard_fallback_span=0.0)
    assert grabcut.segment().sum() == 0 and grabcut.result.fallback == ""


def test_class_parameters():
    vertices, faces = grabcut3d.load_mesh(SCENE)
    boxes = grabcut3d.to_prompt(demo_prompt(2)).boxes
    grabcut = grabcut3d.GrabCut3DMesh(max_iterations=1)
    grabcut.set_input_mesh(vertices, faces)
    grabcut.set_boxes(boxes)
    grabcut.segment()
    assert grabcut.result.iterations == 1
    grabcut.set_parameters()
    grabcut.segment()
    assert grabcut.result.iterations > 1
    # gamma scales with the box's faces (energy.gamma_reference_faces), and the result says so
    scaled = 150.0 * (grabcut.result.initial_foreground / 20000.0) ** 0.5
    assert grabcut.result.gamma == pytest.approx(scaled)
    grabcut.set_parameters(gamma_reference_faces=0.0)
    grabcut.segment()
    assert grabcut.result.gamma == 150.0


def test_box_and_camera():
    camera = grabcut3d.Camera(width=64, height=48, fx=50, fy=60, cx=32, cy=24)
    np.testing.assert_allclose(camera.intrinsic_matrix, [[50, 0, 32], [0, 60, 24], [0, 0, 1]])
    np.testing.assert_allclose(camera.project([[0.1, 0.2, 2.0]]), [[32 + 2.5, 24 + 6.0]])
    box = grabcut3d.Box(camera, (30, 20, 40, 30), depth=(1.0, 3.0))
    assert box.rect == (30, 20, 40, 30) and box.depth == (1.0, 3.0)
    assert list(box.contains([[0.1, 0.2, 2.0], [0.1, 0.2, 4.0], [-1, 0, 2]])) == [True, False, False]
    kinect = grabcut3d.Camera.kinect(320, 240)
    assert kinect.fx == 262.5 and kinect.cx == 159.5


@pytest.mark.parametrize("form", ["float32", "float64", "strided", "fortran"])
def test_vertices_are_read_in_place(form):
    # The class reads the arrays set when it segments: an array changed in between (which the
    # docstring says not to do) shows whether it was copied. Moved out of the box, no face is in
    # it.
    vertices, faces = grabcut3d.load_mesh(SCENE)
    vertices = {"float32": vertices, "float64": vertices.astype(np.float64),
                "strided": np.hstack([vertices, vertices])[:, :3],
                "fortran": np.asfortranarray(vertices)}[form]
    grabcut = grabcut3d.GrabCut3DMesh()
    grabcut.set_input_mesh(vertices, faces)
    grabcut.set_boxes(grabcut3d.to_prompt(demo_prompt(1)).boxes)
    vertices[:, 0] += 100.0
    grabcut.segment()
    assert grabcut.result.initial_foreground == 0


def test_faces_are_read_in_place():
    vertices, faces = grabcut3d.load_mesh(SCENE)
    for dtype in (np.int32, np.int64):
        faces_of_dtype = faces.astype(dtype)
        grabcut = grabcut3d.GrabCut3DMesh()
        grabcut.set_input_mesh(vertices, faces_of_dtype)
        grabcut.set_boxes(grabcut3d.to_prompt(demo_prompt(1)).boxes)
        reference = grabcut3d.segment(vertices, faces, demo_prompt(1))
        faces_of_dtype[:] = faces_of_dtype[::-1]  # the same faces, in reverse order
        np.testing.assert_array_equal(grabcut.segment(), reference[::-1])


def test_every_public_name_has_a_docstring_and_a_type_hint():
    import ast
    stub = os.path.join(os.path.dirname(grabcut3d.__file__), "__init__.pyi")
    with open(stub) as f:
        tree = ast.parse(f.read())
    declared = {node.name for node in tree.body
                if isinstance(node, (ast.FunctionDef, ast.ClassDef))}
    for name in grabcut3d.__all__:
        assert name in declared, f"{name} is missing from __init__.pyi"
        assert getattr(grabcut3d, name).__doc__, f"{name} has no docstring"
    for name in ("set_input_mesh", "set_boxes", "set_clicks", "segment", "set_parameters"):
        assert getattr(grabcut3d.GrabCut3DMesh, name).__doc__, name
