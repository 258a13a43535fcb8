"""Image and mask measures of a `filosim run` output folder against a reference run of the same
scene (docs/outputs.md, the Cell Tracking Challenge layout), for tools/accuracy_vs_time.

relative_l2: ||I − I_ref|| / ||I_ref|| over every microscope frame (01/t*.tif) together.
seg: the Cell Tracking Challenge's SEG measure of the cell masks (01_GT/SEG/man_seg*.tif): each
reference object R is matched to the object S of the run with |R ∩ S| > |R| / 2 (at most one
can be), J = |R ∩ S| / |R ∪ S|, 0 when none matches; SEG is the mean J over every reference
object of every frame.
"""
import pathlib

import numpy
import tifffile


def _stacks(run, folder, prefix):
    files = sorted((pathlib.Path(run) / folder).glob(f"{prefix}*.tif"))
    if not files:
        raise ValueError(f"{run}: no {folder}/{prefix}*.tif")
    return files


def _pairs(run, reference, folder, prefix):
    mine, theirs = _stacks(run, folder, prefix), _stacks(reference, folder, prefix)
    if [f.name for f in mine] != [f.name for f in theirs]:
        raise ValueError(f"{run} and {reference} have different {folder} frames")
    return zip(mine, theirs)


def relative_l2(run, reference, folder="01", prefix="t"):
    """||I − I_ref|| / ||I_ref|| over all frames (grey levels as floats)."""
    difference, norm = 0.0, 0.0
    for a, b in _pairs(run, reference, folder, prefix):
        x = tifffile.imread(a).astype(numpy.float64)
        y = tifffile.imread(b).astype(numpy.float64)
        if x.shape != y.shape:
            raise ValueError(f"{a} and {b} differ in shape: {x.shape} and {y.shape}")
        difference += float(numpy.sum((x - y) ** 2))
        norm += float(numpy.sum(y ** 2))
    return (difference / norm) ** 0.5 if norm > 0 else 0.0


def seg_of_frame(mask, reference_mask):
    """Σ J over the reference objects of one frame, and their number."""
    total, count = 0.0, 0
    for label in numpy.unique(reference_mask):
        if label == 0:
            continue
        r = reference_mask == label
        size = int(r.sum())
        overlap_labels, overlaps = numpy.unique(mask[r], return_counts=True)
        j = 0.0
        for s, both in zip(overlap_labels, overlaps):
            if s != 0 and 2 * int(both) > size:  # the one object covering more than half of R
                union = size + int((mask == s).sum()) - int(both)
                j = int(both) / union
        total += j
        count += 1
    return total, count


def seg(run, reference, folder="01_GT/SEG", prefix="man_seg"):
    """The SEG measure of run's cell masks against the reference's, in [0, 1]; 1 if equal."""
    total, count = 0.0, 0
    for a, b in _pairs(run, reference, folder, prefix):
        t, c = seg_of_frame(tifffile.imread(a), tifffile.imread(b))
        total += t
        count += c
    return total / count if count else 1.0
