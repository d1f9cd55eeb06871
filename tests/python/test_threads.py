# Segmentations on 8 Python threads at once, each on its own mesh, give the labels they give
# one after another: the library keeps no shared mutable state and the GIL is released while
# segmenting (so the threads do run at once).
import threading

import numpy as np
import pytest

import grabcut3d
from conftest import run

THREADS = 8


@pytest.fixture(scope="module")
def scenes(cli, tmp_path_factory):
    """THREADS generated scenes: (vertices, faces, prompt path) each."""
    out = []
    for k in range(THREADS):
        folder = tmp_path_factory.mktemp(f"scene_{k}")
        run(cli, "generate", "--out", str(folder), "--faces", "8000", "--objects", "2", "--seed",
            str(20 + k), "--noise", "0.05")
        vertices, faces = grabcut3d.load_mesh(str(folder / "scene.ply"))
        out.append((vertices, faces, str(folder / "object_1.prompt.json")))
    return out


def test_eight_threads_give_the_sequential_labels(scenes):
    sequential = [grabcut3d.segment(v, f, p) for v, f, p in scenes]
    for labels in sequential:
        assert 0 < labels.sum() < len(labels)
    concurrent = [None] * THREADS
    errors = []
    start = threading.Barrier(THREADS)

    def work(k):
        try:
            start.wait()
            v, f, p = scenes[k]
            # The function and the class, twice each, to overlap the threads' work.
            results = [grabcut3d.segment(v, f, p)]
            grabcut = grabcut3d.GrabCut3DMesh()
            grabcut.set_input_mesh(v, f)
            grabcut.set_boxes(grabcut3d.to_prompt(p).boxes)
            results += [grabcut.segment(), grabcut.segment(), grabcut3d.segment(v, f, p)]
            concurrent[k] = results
        except Exception as error:  # reported by the main thread
            errors.append(error)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(THREADS)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors
    for k in range(THREADS):
        for labels in concurrent[k]:
            np.testing.assert_array_equal(labels, sequential[k], err_msg=f"scene {k}")


def test_one_object_refuses_a_second_thread(scenes):
    # While one thread segments (without the GIL), another thread's call on the same object is
    # refused with a RuntimeError, not raced.
    v, f, p = scenes[0]
    boxes = grabcut3d.to_prompt(p).boxes
    grabcut = grabcut3d.GrabCut3DMesh()
    grabcut.set_input_mesh(v, f)
    grabcut.set_boxes(boxes)
    refused = []
    stop = threading.Event()

    def other():
        while not stop.is_set():
            try:
                grabcut.set_boxes(boxes)
            except RuntimeError as error:
                refused.append(str(error))
                return

    thread = threading.Thread(target=other)
    thread.start()
    try:
        for _ in range(200):  # the other thread takes the GIL as soon as segment() lets it go
            labels = grabcut.segment()
            if refused:
                break
    finally:
        stop.set()
        thread.join()
    assert refused and "another thread" in refused[0], refused
    # The object is still whole: its labels are the function's.
    np.testing.assert_array_equal(labels, grabcut3d.segment(v, f, p))
