#!/usr/bin/env python3
"""Simplify the default head's master with MeshLab's quadric edge collapse and with
fast-simplification, for the comparison of issue 15. Run on demand, not in CI.

Usage:  compare-simplifiers.py DIR [--level 922,552,304,193,137]

Steps (from the repository root; BENCHMARKS.md gives the whole run):

  1. Install the tools (PyPI), e.g. in a virtual environment:
       python3 -m venv /tmp/simpvenv && /tmp/simpvenv/bin/pip install pymeshlab fast-simplification numpy
  2. Write the master's neutral (positions and triangles, every part in one mesh, coincident
     vertices welded) as DIR/master.obj:
       java -cp ... org.mobiface.bench.ExternalSimplifierErrors --export DIR
     (--unwelded keeps our split seam vertices instead: the input the issue's figures came from)
  3. Run:  /tmp/simpvenv/bin/python tools/compare-simplifiers.py DIR
  4. Measure (every pose carried by the nearest master vertex, worst-pose Hausdorff):
       java -cp ... org.mobiface.bench.ExternalSimplifierErrors --external DIR

For each level this writes DIR/meshlab-qec-<level>.obj and DIR/fast-simplification-<level>.obj
(positions and triangles, unreferenced vertices dropped), each to a temporary file renamed when
complete, and prints one Markdown row per tool and level: triangles reached and seconds.

MeshLab (pymeshlab): meshing_decimation_quadric_edge_collapse with targetfacenum = level and every
other parameter at MeshLab's default, passed explicitly so the run is pinned: qualitythr 0.3,
preserveboundary False (boundaryweight 1), preservenormal False, preservetopology False,
optimalplacement True (collapsed vertices move to the quadric's minimum, so no vertex map to the
input exists), planarquadric False, qualityweight False, autoclean True (duplicate and
unreferenced vertices removed afterwards).

fast-simplification: simplify(points, faces, target_count=level) with its defaults (agg 7,
preserve_border False). That is target_reduction = 1 - level/faces without the float round trip:
the library turns target_reduction back into int((1 - r) * faces), which floors 193 of 18,612 to
192. It also moves vertices; return_collapses=True would give the collapse history, which
replay_simplification turns into a map from input vertices to output ones, but the output
positions are still the solver's, so the measurement carries poses by the nearest master vertex for
both tools alike.

Bad input (no DIR/master.obj, a malformed line, a level that is not a positive integer below the
master's triangle count) is one line on stderr and exit code 2; a tool that cannot be imported is
one line and exit code 1.
"""
import os
import sys
import tempfile
import time

PAPER_LEVELS = [922, 552, 304, 193, 137]


def fail(message, code=2):
    print(message, file=sys.stderr)
    sys.exit(code)


def read_obj(path):
    """Positions (n x 3 float64) and triangles (m x 3 int32) of an OBJ with v and f lines only."""
    import numpy as np

    if not os.path.isfile(path):
        fail(f"{path}: not found (write it with ExternalSimplifierErrors --export first)")
    points, faces = [], []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            t = line.split()
            if not t or t[0].startswith("#"):
                continue
            try:
                if t[0] == "v" and len(t) >= 4:
                    points.append([float(x) for x in t[1:4]])
                    continue
                if t[0] == "f" and len(t) == 4:
                    corner = [int(x.split("/")[0]) for x in t[1:]]
                    if all(1 <= c <= len(points) for c in corner):
                        faces.append([c - 1 for c in corner])
                        continue
            except ValueError:
                pass
            fail(f"{path}:{number}: expected 'v x y z' or a triangle 'f a b c' of earlier vertices")
    if not faces:
        fail(f"{path}: no triangles")
    return np.array(points, dtype=np.float64), np.array(faces, dtype=np.int32)


def write_obj(path, points, faces, comment):
    """Writes the referenced vertices and the triangles to a temporary file, then renames it."""
    import numpy as np

    used, inverse = np.unique(faces, return_inverse=True)
    faces = inverse.reshape(-1, 3)
    points = points[used]
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(path)), suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(f"# {comment}\n")
            for x, y, z in points:
                f.write(f"v {x:.9g} {y:.9g} {z:.9g}\n")
            for a, b, c in faces:
                f.write(f"f {a + 1} {b + 1} {c + 1}\n")
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
    return len(faces)


def meshlab(points, faces, level):
    import pymeshlab

    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(vertex_matrix=points, face_matrix=faces))
    ms.meshing_decimation_quadric_edge_collapse(
        targetfacenum=level,
        qualitythr=0.3,
        preserveboundary=False,
        boundaryweight=1.0,
        preservenormal=False,
        preservetopology=False,
        optimalplacement=True,
        planarquadric=False,
        qualityweight=False,
        autoclean=True,
    )
    m = ms.current_mesh()
    return m.vertex_matrix(), m.face_matrix()


def fast(points, faces, level):
    import fast_simplification

    return fast_simplification.simplify(points, faces, target_count=level)


TOOLS = [("meshlab-qec", "pymeshlab", meshlab), ("fast-simplification", "fast_simplification", fast)]


def levels_of(text, faces):
    levels = []
    for s in text.split(","):
        try:
            n = int(s)
        except ValueError:
            n = 0
        if not 0 < n < faces:
            fail(f"--level: '{s}' is not a positive integer below the master's {faces} triangles")
        levels.append(n)
    return levels


def main():
    args = sys.argv[1:]
    if len(args) not in (1, 3) or (len(args) == 3 and args[1] != "--level"):
        fail(__doc__.split("\n\n")[1])
    directory = args[0]
    if not os.path.isdir(directory):
        fail(f"{directory}: not a directory")
    points, faces = read_obj(os.path.join(directory, "master.obj"))
    levels = levels_of(args[2], len(faces)) if len(args) == 3 else PAPER_LEVELS
    from importlib import metadata

    for _, module, _ in TOOLS:
        try:
            __import__(module)
        except ImportError as e:
            fail(f"{module}: cannot import ({e}); pip install pymeshlab fast-simplification numpy", 1)
    versions = ", ".join(
        f"{p} {metadata.version(p)}" for p in ("pymeshlab", "fast-simplification", "numpy"))
    print(f"{len(points)} vertices, {len(faces)} triangles; {versions}")
    print("| tool | level | triangles | s |")
    print("|---|---|---|---|")
    for level in levels:
        for name, _, simplify in TOOLS:
            start = time.perf_counter()
            p, f = simplify(points, faces, level)
            seconds = time.perf_counter() - start
            out = os.path.join(directory, f"{name}-{level}.obj")
            n = write_obj(out, p, f, f"{name} to {level} triangles; {versions}")
            print(f"| {name} | {level} | {n} | {seconds:.3f} |")


if __name__ == "__main__":
    main()
