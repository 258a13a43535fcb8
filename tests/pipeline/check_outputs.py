#!/usr/bin/python3
"""Reads a filosim output folder with tifffile (an independent TIFF reader) and checks it
against docs/outputs.md and the expectations given as JSON on the command line:

  check_outputs.py OUT '{"sequence": "01", "frames": 3, "size_xyz": [24, 16, 8],
                         "voxel_um": [0.5, 0.5, 1.0], "frame_interval_s": 120,
                         "bit_depth": 16, "cells": 2, "filopodia": 4, "images": true}'

Prints one line per failed check and exits 1 if any failed.
"""
import json
import math
import pathlib
import sys

import numpy as np
import tifffile

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def frame_name(prefix, frame, frames):
    return f"{prefix}{frame:04d}.tif" if frames > 1000 else f"{prefix}{frame:03d}.tif"


def read_stack(path, expect, dtype):
    """The stack as a (Z, Y, X) array, after checking its layout and calibration."""
    with tifffile.TiffFile(path) as tif:
        x, y, z = expect["size_xyz"]
        vx, vy, vz = expect["voxel_um"]
        check(not tif.is_bigtiff, f"{path}: BigTIFF")
        check(tif.is_imagej, f"{path}: no ImageJ metadata")
        check(len(tif.pages) == z, f"{path}: {len(tif.pages)} pages, expected {z}")
        data = tif.asarray()
        check(data.dtype == np.dtype(dtype), f"{path}: dtype {data.dtype}, expected {dtype}")
        check(data.shape == (z, y, x), f"{path}: shape {data.shape}, expected {(z, y, x)}")
        ij = tif.imagej_metadata or {}
        check(ij.get("unit") == "um", f"{path}: unit {ij.get('unit')!r}, expected 'um'")
        check(math.isclose(float(ij.get("spacing", -1)), vz, rel_tol=1e-6),
              f"{path}: spacing {ij.get('spacing')}, expected {vz}")
        check(int(ij.get("slices", -1)) == z and int(ij.get("images", -1)) == z,
              f"{path}: ImageJ images/slices {ij.get('images')}/{ij.get('slices')}, expected {z}")
        check(math.isclose(float(ij.get("finterval", -1)), expect["frame_interval_s"],
                           rel_tol=1e-6),
              f"{path}: finterval {ij.get('finterval')}, expected {expect['frame_interval_s']}")
        page = tif.pages[0]
        check(page.compression == 1, f"{path}: compressed ({page.compression})")
        for tag, voxel in (("XResolution", vx), ("YResolution", vy)):
            num, den = page.tags[tag].value
            check(math.isclose(num / den, 1.0 / voxel, rel_tol=1e-6),
                  f"{path}: {tag} {num}/{den}, expected 1/{voxel}")
        return data


def check_tracks_against_masks(text, masks):
    """The Cell Tracking Challenge's consistency rules, written out again here."""
    tracks = {}
    for line in text.splitlines():
        if not line.strip():
            continue
        l, b, e, p = (int(v) for v in line.split())
        check(l not in tracks, f"man_track.txt: label {l} twice")
        tracks[l] = (b, e, p)
    for l, (b, e, p) in tracks.items():
        if p:
            check(p in tracks and tracks[p][1] < b, f"man_track.txt: bad parent {p} of {l}")
        for f, present in enumerate(masks):
            check((b <= f <= e) == (l in present),
                  f"man_track.txt: label {l} [{b}, {e}] vs frame {f}: present={l in present}")
    for f, present in enumerate(masks):
        for l in present:
            check(l in tracks, f"label {l} in frame {f} is not in man_track.txt")
    return tracks


def check_filopodia_json(path, expect):
    doc = json.loads(path.read_text())
    fils = doc["filopodia"]
    check([f["label"] for f in fils] == list(range(1, expect["filopodia"] + 1)),
          f"filopodia.json: labels {[f['label'] for f in fils]}")
    for f in fils:
        check(1 <= f["cell"] <= expect["cells"], f"filopodium {f['label']}: cell {f['cell']}")
        check(f["radius_um"] > 0, f"filopodium {f['label']}: radius {f['radius_um']}")
        check([fr["frame"] for fr in f["frames"]] == list(range(expect["frames"])),
              f"filopodium {f['label']}: frames")
        for fr in f["frames"]:
            line = np.asarray(fr["centerline_um"], dtype=float)
            check(line.ndim == 2 and line.shape[1] == 3 and len(line) >= 2,
                  f"filopodium {f['label']}: centerline shape {line.shape}")
            check(np.allclose(fr["base_um"], line[0]) and np.allclose(fr["tip_um"], line[-1]),
                  f"filopodium {f['label']} frame {fr['frame']}: base/tip off the centerline")
            length = float(np.linalg.norm(np.diff(line, axis=0), axis=1).sum())
            check(math.isclose(fr["length_um"], length, rel_tol=1e-9),
                  f"filopodium {f['label']}: length {fr['length_um']} vs polyline {length}")
            check(len(fr["tip_force_pN"]) == 3, f"filopodium {f['label']}: tip_force_pN")
    return {f["label"]: f["cell"] for f in fils}


def read_tracks_csv(path, expect):
    lines = path.read_text().splitlines()
    check(lines[0] == "frame,cell,core_x_um,core_y_um,core_z_um,centroid_x_um,centroid_y_um,"
          "centroid_z_um", f"tracks.csv: header {lines[0]}")
    rows = [line.split(",") for line in lines[1:]]
    check(len(rows) == expect["frames"] * expect["cells"], f"tracks.csv: {len(rows)} rows")
    return {(int(r[0]), int(r[1])): [float(v) for v in r[2:]] for r in rows}


def main():
    out = pathlib.Path(sys.argv[1])
    expect = json.loads(sys.argv[2])
    seq, frames = expect["sequence"], expect["frames"]
    gt = out / f"{seq}_GT"
    origin = np.zeros(3)
    voxel = np.asarray(expect["voxel_um"])
    fil_cell = check_filopodia_json(gt / "FIL" / "filopodia.json", expect)
    tracks = read_tracks_csv(out / "tracks.csv", expect)
    present = []
    for f in range(frames):
        seg = read_stack(gt / "SEG" / frame_name("man_seg", f, frames), expect, "uint16")
        tra = read_stack(gt / "TRA" / frame_name("man_track", f, frames), expect, "uint16")
        fil = read_stack(gt / "FIL" / frame_name("fil", f, frames), expect, "uint16")
        check(np.array_equal(seg, tra), f"frame {f}: man_seg and man_track differ")
        present.append(set(int(v) for v in np.unique(seg) if v))
        for label in (int(v) for v in np.unique(fil) if v):
            check(label in fil_cell, f"frame {f}: fil label {label} not in filopodia.json")
            owners = set(int(v) for v in np.unique(seg[fil == label]))
            check(owners == {fil_cell.get(label)},
                  f"frame {f}: filopodium {label} of cell {fil_cell.get(label)} lies in {owners}")
        for cell in present[-1]:
            # Voxel (i, j, k) covers origin + [i, j, k] * voxel ... + 1: its centre is + 0.5.
            zyx = np.argwhere(seg == cell)
            centre = origin + (zyx[:, ::-1] + 0.5) * voxel
            mean = centre.mean(axis=0)
            centroid = np.asarray(tracks[(f, cell)][3:6])
            check(np.all(np.abs(mean - centroid) <= np.asarray([0.25, 0.25, 0.5])),
                  f"frame {f}: cell {cell} mask centroid {mean} vs tracks.csv {centroid}")
        if expect["images"]:
            dtype = "uint8" if expect["bit_depth"] == 8 else "uint16"
            img = read_stack(out / seq / frame_name("t", f, frames), expect, dtype)
            check(img[seg > 0].mean() > img[seg == 0].mean(),
                  f"frame {f}: the cells are not brighter than the background")
    tracks_text = (gt / "TRA" / "man_track.txt").read_text()
    check_tracks_against_masks(tracks_text, present)
    for message in failures:
        print(message)
    print(f"check_outputs.py: {len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
