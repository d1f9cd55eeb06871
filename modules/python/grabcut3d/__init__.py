"""3D GrabCut: one object out of a 3D scene (a mesh, a point cloud, a depth frame) from a 2D box.

    import grabcut3d
    vertices, faces = grabcut3d.load_mesh("datasets/demo/scene.ply")
    labels = grabcut3d.segment(vertices, faces, "datasets/demo/object_1.prompt.json")

A prompt is the dict of the prompt file ({"boxes": [...], "clicks": [...]}, see the README), a
path to one, a Box, a list of Boxes or a Prompt. Parameters are keyword arguments
(parameter_defaults() lists them). Bad input raises grabcut3d.Error, a ValueError, with the
library's message; an unknown parameter raises TypeError. The segmentations release the GIL
and may run on several threads at once, one GrabCut3DMesh per thread (README.md, Python).
"""

import json
import os
import sys

try:
    import numpy as _np
except ImportError as _error:  # another interpreter than the one it was built for, say
    from ._build import BUILT_FOR

    raise ImportError(
        f"grabcut3d needs numpy, which {sys.executable} cannot import; the module was built for "
        f"{BUILT_FOR} (Debian: python3-numpy)") from _error

from ._grabcut3d import (
    Box,
    Camera,
    Click,
    Error,
    GrabCut3DMesh,
    Prompt,
    Result,
    parameter_defaults,
    parameter_fields,
)
from . import _grabcut3d

Error.__doc__ = """Bad input (an array's shape or dtype, a NaN, an index out of range, a prompt missing a
key, a file that cannot be read): a ValueError with the library's message, naming the problem."""

__all__ = [
    "Box", "Camera", "Click", "Error", "GrabCut3DMesh", "Prompt", "Result", "load_frame",
    "load_mesh", "parameter_defaults", "parameter_fields", "read_prompt", "segment",
    "segment_cloud", "segment_frame", "to_prompt",
]


def _json_value(value):
    # numpy arrays and scalars in a prompt dict, as JSON lists and numbers.
    if isinstance(value, (_np.ndarray, _np.generic)):
        return value.tolist()
    raise TypeError(f"prompt: {type(value).__name__} is not a JSON value")


def to_prompt(prompt):
    """The Prompt (boxes and clicks) of a prompt dict, a path to a prompt file, a Box, a list of
    Boxes or a Prompt. The dict and the file are read by the library's own parser, so both give
    the same errors (ValueError naming the JSON path: "boxes[0].camera.fx: expected a number")."""
    if isinstance(prompt, Prompt):
        return prompt
    if isinstance(prompt, Box):
        return Prompt([prompt])
    if isinstance(prompt, (str, os.PathLike)):
        return _grabcut3d._read_prompt_file(os.fspath(prompt))
    if isinstance(prompt, dict):
        return _grabcut3d._parse_prompt(json.dumps(prompt, default=_json_value), "prompt")
    if isinstance(prompt, (list, tuple)) and all(isinstance(box, Box) for box in prompt):
        return Prompt(list(prompt))
    raise TypeError(
        "prompt: expected a prompt dict, a path, a Box or a list of Boxes, got "
        f"{type(prompt).__name__}")


def read_prompt(path):
    """The prompt file at path as a dict in the file's format, checked by the library's parser."""
    return json.loads(to_prompt(os.fspath(path)).to_json())


def load_mesh(path):
    """Reads a mesh file (PLY, OBJ, STL, VTK, VTP) as (vertices (N, 3) float32, faces): an
    (M, k) int32 array when every face has k corners, else a list of int32 arrays. The library's
    reader, so the arrays are the CLI's mesh; ValueError naming the file when it cannot be read."""
    return _grabcut3d._load_mesh(os.fspath(path))


def load_frame(path):
    """Reads an organized depth frame (.pcd) as (points (H, W, 3) float32, NaN where there is no
    return; colours (H, W, 3) uint8), as `grabcut3d capture` reads it."""
    return _grabcut3d._load_frame(os.fspath(path))


def segment(vertices, faces, prompt, **parameters):
    """The object of a mesh in the prompt's box(es): one uint8 per face, 1 for the object.

    vertices: (N, 3) float32 or float64, read in place (no copy for any positive strides).
    faces: (M, 3) int32 or int64 triangles (or (M, k) polygons), read in place when
    C-contiguous, or a list of polygons of any sizes.
    prompt: see to_prompt; clicks, when given, correct the box's result.
    parameters: keyword arguments (parameter_defaults()); unknown names raise TypeError.
    The same labels as `grabcut3d segment` on the same mesh and prompt."""
    request = to_prompt(prompt)
    return _grabcut3d._segment(vertices, faces, request.boxes, request.clicks, parameters)


def segment_cloud(points, prompt, colours=None, normals=None, **parameters):
    """The object of a point cloud in the prompt's box(es): the indices (int64, increasing) of
    its points. points (N, 3); NaN points are skipped. colours (N, 3): uint8, or floats in
    [0, 1] as Open3D's; they matter with colour_weight > 0. normals (N, 3): used as given
    (pointing outwards), else estimated from the neighbours and turned towards the first box's
    camera, the side the user saw (so a closed surface's far side gets inward normals: give
    normals, or the points that camera sees). Point clouds take no clicks."""
    request = to_prompt(prompt)
    if request.clicks:
        raise Error("segment_cloud: point clouds take no clicks (clicks pick mesh faces)")
    return _grabcut3d._segment_cloud(points, request.boxes, colours, normals, parameters)


def segment_frame(frame, rect, camera=None, **parameters):
    """The object of an organized depth frame in a pixel rectangle, as `grabcut3d capture`
    extracts it: an (H, W) uint8 mask, 1 for the object's pixels.

    frame: (H, W, 3) points in the camera's coordinates (metres; NaN where there is none), or
    (H, W) depths (metres, camera z; 0 or NaN for no return), back-projected through camera.
    rect: (u_min, v_min, u_max, v_max) in the frame's pixels, clipped to the image.
    camera: the frame's Camera (its intrinsics; identity pose); default Camera.kinect(W, H)."""
    return _grabcut3d._segment_frame(frame, tuple(rect), camera, parameters)


def _camera_from_open3d(parameters):
    """The Camera of Open3D's PinholeCameraParameters: its intrinsic (width, height, K) and its
    extrinsic (world to camera, the OpenCV convention both use)."""
    k = _np.asarray(parameters.intrinsic.intrinsic_matrix, dtype=float)
    return Camera(
        width=parameters.intrinsic.width, height=parameters.intrinsic.height,
        fx=k[0, 0], fy=k[1, 1], cx=k[0, 2], cy=k[1, 2],
        world_to_camera=_np.asarray(parameters.extrinsic, dtype=float))


def _camera_to_open3d(camera):
    """Open3D's PinholeCameraParameters of this camera (needs the open3d module)."""
    import open3d

    parameters = open3d.camera.PinholeCameraParameters()
    parameters.intrinsic = open3d.camera.PinholeCameraIntrinsic(
        camera.width, camera.height, camera.fx, camera.fy, camera.cx, camera.cy)
    parameters.extrinsic = camera.world_to_camera
    return parameters


Camera.from_open3d = staticmethod(_camera_from_open3d)
Camera.to_open3d = _camera_to_open3d
