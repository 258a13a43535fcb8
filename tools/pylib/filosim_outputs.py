"""Readers of a `filosim run` output folder (docs/outputs.md) for the tools in tools/.

Pure Python (no numpy): the node positions of meshes/cells_NNN.vtu and filopodia_NNN.vtp,
run.json, steps.csv, and the distances between two runs of the same scene.
"""
import base64
import csv
import json
import math
import pathlib
import re
import struct

# VTK XML data types as struct codes.
_TYPES = {"Float64": "d", "Float32": "f", "Int64": "q", "Int32": "i", "UInt8": "B"}


def data_array(path, name):
    """The values of the DataArray `name` of a VTK XML file filosim wrote (inline binary with
    a UInt64 byte count, or ascii), as a flat list."""
    text = pathlib.Path(path).read_text()
    for m in re.finditer(r"<DataArray([^>]*)>(.*?)</DataArray>", text, re.S):
        attributes, body = m.group(1), m.group(2).strip()
        if f'Name="{name}"' not in attributes:
            continue
        kind = re.search(r'type="(\w+)"', attributes).group(1)
        fmt = re.search(r'format="(\w+)"', attributes).group(1)
        code = _TYPES[kind]
        if fmt == "ascii":
            cast = float if code in "df" else int
            return [cast(v) for v in body.split()]
        raw = base64.b64decode(body)
        (size,) = struct.unpack_from("<Q", raw, 0)
        return list(struct.unpack_from(f"<{size // struct.calcsize(code)}{code}", raw, 8))
    raise ValueError(f"{path}: no {name} array")


def points(path):
    """The Points of a VTK XML file, as [x, y, z] lists."""
    values = data_array(path, "Points")
    return [values[i:i + 3] for i in range(0, len(values), 3)]


def line_ends(path):
    """The last point of each line of a PolyData file (a filopodium's tip)."""
    pts = points(path)
    return [pts[end - 1] for end in data_array(path, "offsets")]


def frames(run):
    """The frame numbers (as the zero-padded strings of the file names) of a run's meshes."""
    found = sorted(p.name[len("cells_"):-len(".vtu")]
                   for p in (pathlib.Path(run) / "meshes").glob("cells_*.vtu"))
    if not found:
        raise ValueError(f"{run}: no meshes/cells_*.vtu (run the scene with [output] meshes = true)")
    return found


def distances(a, b):
    if len(a) != len(b):
        raise ValueError(f"node counts differ: {len(a)} and {len(b)}")
    return [math.dist(p, q) for p, q in zip(a, b)]


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else 0.0


class NodeDistances:
    """Distances between the nodes of two runs of one scene over every frame: bodies,
    filopodium nodes and filopodium tips [um]. Runs whose meshes differ (another body mesh
    size, another filopodium segment length) compare only what still corresponds: bodies=False
    skips the body nodes, filopodium_nodes=False the filopodia's nodes but not their tips."""

    def __init__(self, run_a, run_b, bodies=True, filopodium_nodes=True):
        with_bodies = bodies
        self.bodies, self.filopodia, self.tips = [], [], []
        self.per_frame = []
        meshes_a, meshes_b = pathlib.Path(run_a) / "meshes", pathlib.Path(run_b) / "meshes"
        names_a, names_b = frames(run_a), frames(run_b)
        if names_a != names_b:
            raise ValueError(f"{run_a} and {run_b} have different frames")
        for frame in names_a:
            bodies = (distances(points(meshes_a / f"cells_{frame}.vtu"),
                                points(meshes_b / f"cells_{frame}.vtu")) if with_bodies else [])
            fil_a, fil_b = meshes_a / f"filopodia_{frame}.vtp", meshes_b / f"filopodia_{frame}.vtp"
            filopodia = (distances(points(fil_a), points(fil_b))
                         if fil_a.exists() and filopodium_nodes else [])
            tips = distances(line_ends(fil_a), line_ends(fil_b)) if fil_a.exists() else []
            self.bodies += bodies
            self.filopodia += filopodia
            self.tips += tips
            self.per_frame.append((frame, bodies, filopodia))

    def nodes_rms(self):
        """RMS over every body and filopodium node of every frame."""
        return rms(self.bodies + self.filopodia)


def run_json(run):
    return json.loads((pathlib.Path(run) / "run.json").read_text())


def mechanics_seconds(run):
    """The mechanics stages' seconds of a run (dynamics + detection + response)."""
    stages = run_json(run)["stages"]
    return sum(v["seconds"] for k, v in stages.items() if k.startswith("mechanics."))


def image_seconds(run):
    """The image stages' seconds of a run (texture, phantom, optics and the frames' output)."""
    stages = run_json(run)["stages"]
    return sum(v["seconds"] for k, v in stages.items()
               if k.split(".")[0] in ("texture", "phantom", "optics") or k == "output.images")


def mean_contact_force_pn(run):
    """The total normal contact force averaged over the steps [pN] (steps.csv)."""
    with open(pathlib.Path(run) / "steps.csv", newline="") as f:
        forces = [float(r["total_normal_force_pN"]) for r in csv.DictReader(f)]
    return sum(forces) / len(forces) if forces else 0.0
