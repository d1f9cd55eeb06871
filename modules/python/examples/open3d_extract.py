#!/usr/bin/env python3
"""Extracts one object of a mesh with Open3D around grabcut3d: Open3D reads the mesh, its arrays
go to grabcut3d.segment (read in place, without a copy), and the object comes back as an Open3D
TriangleMesh, colours and all, written where you say.

    PYTHONPATH=build/python python3 modules/python/examples/open3d_extract.py \\
        datasets/demo/scene.ply datasets/demo/object_1.prompt.json out/object_1.ply

The boxes' cameras pass through Open3D's PinholeCameraParameters, as the camera of an Open3D
view would (ViewControl.convert_to_pinhole_camera_parameters()): Camera.from_open3d reads one.
"""
import argparse
import copy
import sys

import numpy as np
import open3d as o3d

import grabcut3d


def extract(mesh, prompt, **parameters):
    """The object of an Open3D TriangleMesh in the prompt's box(es), as a new TriangleMesh, and
    the labels per triangle (1: object)."""
    vertices = np.asarray(mesh.vertices)  # (N, 3) float64, a view of Open3D's memory
    triangles = np.asarray(mesh.triangles)  # (M, 3) int32, likewise
    labels = grabcut3d.segment(vertices, triangles, prompt, **parameters)
    selected = copy.deepcopy(mesh)
    selected.remove_triangles_by_mask(labels == 0)
    selected.remove_unreferenced_vertices()
    return selected, labels


def boxes_through_open3d(prompt):
    """The prompt's boxes, each camera taken to Open3D's PinholeCameraParameters and back."""
    return [grabcut3d.Box(grabcut3d.Camera.from_open3d(box.camera.to_open3d()), box.rect, box.depth)
            for box in grabcut3d.to_prompt(prompt).boxes]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scene", help="a mesh file Open3D reads (PLY, OBJ, STL, OFF, GLTF)")
    parser.add_argument("prompt", help="a prompt file (its boxes; see the README)")
    parser.add_argument("out", help="where the object goes (a mesh file Open3D writes)")
    args = parser.parse_args()
    mesh = o3d.io.read_triangle_mesh(args.scene)
    if not mesh.has_triangles():
        sys.exit(f"{args.scene}: no triangles (Open3D could not read a mesh from it)")
    selected, labels = extract(mesh, boxes_through_open3d(args.prompt))
    if not o3d.io.write_triangle_mesh(args.out, selected):
        sys.exit(f"{args.out}: Open3D could not write it")
    print(f"{args.out}: the object, {len(selected.triangles)} of {len(labels)} triangles")


if __name__ == "__main__":
    main()
