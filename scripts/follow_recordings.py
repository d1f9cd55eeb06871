#!/usr/bin/env python3
"""Following an object through generated recordings: per-frame IoU against the per-pixel truth.

usage: follow_recordings.py --cli BUILD/apps/cli/grabcut3d --work DIR [--seeds 1,2,3]
                            [--frames 100] [--variant 'NAME: FLAGS']... [--csv OUT.csv]

For each seed, `grabcut3d generate --frames N --seed S` writes a recording (cached in
DIR/seedS), `grabcut3d capture --all` follows object 1 from the generated box, and each frame's
labels are scored against its truth (IoU; a frame where the object is wholly hidden scores 1 when
nothing is returned, 0 otherwise). Each --variant adds a run with extra capture flags (the
default run is named "defaults"). Prints per seed and variant: mean IoU, the worst frame, frames
below 0.9, frames hidden by truth and by the follower, and the median seconds per frame of the
capture's own report; --csv writes one line per frame. --strip OUT.png --strip-frames A,B,...
puts those frames' pictures (the first seed, the defaults) side by side at half size (needs
VTK's Python module, Debian's python3-vtk9).
"""
import argparse
import csv
import json
import os
import shlex
import statistics
import subprocess
import sys


def run(command):
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        sys.exit(f"{' '.join(shlex.quote(c) for c in command)} failed:\n{result.stdout}")


def recording(cli, work, seed, frames):
    folder = os.path.join(work, f"seed{seed}")
    rect_file = os.path.join(folder, "frames", "rect.txt")
    if not os.path.exists(rect_file):
        run([cli, "generate", "--out", folder, "--frames", str(frames), "--seed", str(seed)])
    return os.path.join(folder, "frames"), open(rect_file).read().strip()


def follow(cli, frames_folder, rect, out, flags):
    run([cli, "capture", "--input", frames_folder, "--rect", rect, "--all", "--output", out] + flags)
    report = json.load(open(os.path.join(out, "report.json")))
    rows = []
    for entry in report["frames"]:
        k = entry["frame"]
        truth = [t == b"1" for t in open(os.path.join(frames_folder, f"frame_{k:03d}.truth.txt"), "rb").read().split()]
        labels = [t == b"1" for t in open(os.path.join(out, f"frame_{k}.labels.txt"), "rb").read().split()]
        if len(truth) != len(labels):
            sys.exit(f"frame {k}: {len(labels)} labels for {len(truth)} truth pixels")
        both = sum(t and l for t, l in zip(truth, labels))
        union = sum(t or l for t, l in zip(truth, labels))
        iou = both / union if union else 1.0
        rows.append({"frame": k, "iou": iou, "truth_pixels": sum(truth),
                     "object_pixels": sum(labels), "hidden": entry["hidden"],
                     "seconds": entry["seconds"]})
    return rows


def strip(out, pictures):
    import vtk

    append = vtk.vtkImageAppend()
    append.SetAppendAxis(0)
    for picture in pictures:
        reader = vtk.vtkPNGReader()
        reader.SetFileName(picture)
        rgb = vtk.vtkImageExtractComponents()
        rgb.SetInputConnection(reader.GetOutputPort())
        rgb.SetComponents(0, 1, 2)
        rgb.Update()
        width, height, _ = rgb.GetOutput().GetDimensions()
        half = vtk.vtkImageResize()
        half.SetInputConnection(rgb.GetOutputPort())
        half.SetOutputDimensions(width // 2, height // 2, 1)
        half.Update()
        append.AddInputConnection(half.GetOutputPort())
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(out)
    writer.SetInputConnection(append.GetOutputPort())
    writer.Write()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cli", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--seeds", default="1,2,3,4,5")
    parser.add_argument("--frames", type=int, default=100)
    parser.add_argument("--variant", action="append", default=[])
    parser.add_argument("--csv")
    parser.add_argument("--strip")
    parser.add_argument("--strip-frames", default="30,45,56,84")
    args = parser.parse_args()
    variants = [("defaults", [])]
    for text in args.variant:
        name, _, flags = text.partition(":")
        variants.append((name.strip(), shlex.split(flags)))
    os.makedirs(args.work, exist_ok=True)
    lines = []
    print("| variant | seed | mean IoU | worst (frame) | frames < 0.9 | hidden (truth / ours) | s/frame |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for name, flags in variants:
        all_ious = []
        for seed in [int(s) for s in args.seeds.split(",")]:
            frames_folder, rect = recording(args.cli, args.work, seed, args.frames)
            out = os.path.join(args.work, f"out_{name}_seed{seed}")
            rows = follow(args.cli, frames_folder, rect, out, flags)
            ious = [r["iou"] for r in rows]
            all_ious += ious
            worst = min(range(len(ious)), key=ious.__getitem__)
            hidden_truth = sum(r["truth_pixels"] == 0 for r in rows)
            hidden_ours = sum(r["hidden"] for r in rows)
            seconds = statistics.median(r["seconds"] for r in rows)
            print(f"| {name} | {seed} | {statistics.mean(ious):.3f} | {ious[worst]:.3f} ({rows[worst]['frame']}) "
                  f"| {sum(i < 0.9 for i in ious)} | {hidden_truth} / {hidden_ours} | {seconds:.3f} |")
            lines += [dict(variant=name, seed=seed, **r) for r in rows]
        print(f"| {name} | all | {statistics.mean(all_ious):.3f} | {min(all_ious):.3f} | "
              f"{sum(i < 0.9 for i in all_ious)} | | |")
    if args.strip:
        first = args.seeds.split(",")[0]
        strip(args.strip, [os.path.join(args.work, f"out_defaults_seed{first}", f"frame_{k}.png")
                           for k in args.strip_frames.split(",")])
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(lines[0].keys()))
            writer.writeheader()
            writer.writerows(lines)


if __name__ == "__main__":
    main()
