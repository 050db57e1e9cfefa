#!/usr/bin/python3
"""frontmesh against its peers, in one run, on the same inputs.

    bench/compare.py [--sizes 1e4,1e5,1e6] [--gmsh-max 1e6] [--frontmesh build/release/frontmesh]
                     [--cgal build/release/bench/cgal_points] [--func f5] [--threads 1] [--repeat 1]

For each target size N (triangles), the NACA0012 case with the paper's size function scaled so the
mesh has about N triangles (examples/make_naca0012.py --scale s, s = sqrt(980 / N) for f5) is
meshed by:
  - frontmesh (the whole run: read .geo -> binary MSH 4.1 written), wall-clock seconds and peak
    resident memory (from /usr/bin/time), and its per-stage seconds (from --report);
  - `gmsh -2 -nt 1` with Frontal-Delaunay (Mesh.Algorithm 6) and with Delaunay (Mesh.Algorithm 5),
    the same .geo, up to --gmsh-max triangles (Gmsh's cost grows faster than linearly);
  - CGAL's Delaunay_triangulation_2 (spatial sort) on frontmesh's final point set (written as a
    Triangle .node file), the physical-limit proxy: no mesher producing these points can be faster
    than triangulating them.
It prints one Markdown table with triangles/s, seconds, bytes per triangle, both quality summaries
(alpha min/mean) and the ratios peer time / frontmesh time.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile

import meshio
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)  # naca_case, beside this script, also when loaded by path
from naca_case import BASE_TRIANGLES, make_case  # noqa: E402


def timed(command, cwd=None, repeat=1):
    """Runs command under /usr/bin/time -v `repeat` times; returns the fastest run's (seconds,
    peak RSS bytes, stderr)."""
    return min(timed_once(command, cwd) for _ in range(repeat))


def timed_once(command, cwd=None):
    full = ["/usr/bin/time", "-v"] + command
    r = subprocess.run(full, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        raise RuntimeError("%s failed:\n%s" % (" ".join(command), r.stderr[-2000:]))
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", r.stderr).group(1)
    parts = [float(p) for p in wall.split(":")]
    seconds = parts[-1] + 60 * parts[-2] + (3600 * parts[-3] if len(parts) > 2 else 0)
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", r.stderr).group(1)) * 1024
    return seconds, rss, r.stderr


def quality(path):
    m = meshio.read(path)
    p = m.points[:, :2]
    tri = np.vstack([c.data for c in m.cells if c.type == "triangle"])
    a, b, c = p[tri[:, 0]], p[tri[:, 1]], p[tri[:, 2]]
    area2 = np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
    s = ((b - a) ** 2).sum(1) + ((c - b) ** 2).sum(1) + ((a - c) ** 2).sum(1)
    alpha = 2 * math.sqrt(3) * area2 / s
    return len(tri), alpha.min(), alpha.mean()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="1e4,1e5,1e6")
    ap.add_argument("--gmsh-max", type=float, default=1.2e6)
    ap.add_argument("--frontmesh", default=os.path.join(ROOT, "build/release/frontmesh"))
    ap.add_argument("--cgal", default=os.path.join(ROOT, "build/release/bench/cgal_points"))
    ap.add_argument("--func", default="f5", choices=sorted(BASE_TRIANGLES))
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--repeat", type=int, default=1,
                    help="run every timed tool this many times and keep its fastest run (the machine is shared)")
    args = ap.parse_args()
    sizes = [float(s) for s in args.sizes.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            geo = os.path.join(tmp, "case.geo")
            make_case(geo, n, args.func)
            msh, report, node = (os.path.join(tmp, x) for x in ("fm.msh", "fm.json", "fm.node"))
            # Always the thread count asked for: frontmesh's own default is every core.
            command = [args.frontmesh, geo, "-q", "-o", msh, "--binary", "--report", report,
                       "--threads", str(args.threads)]
            best = None
            for _ in range(args.repeat):  # the fastest run, with its own report
                seconds, rss, _ = timed(command)
                with open(report) as fh:
                    run = (seconds, rss, json.load(fh))
                if best is None or run[0] < best[0]:
                    best = run
            seconds, rss, rep = best
            tri = rep["counts"]["triangles"]
            stages = rep.get("timings_seconds", {})
            row = {"N": n, "tri": tri, "fm_s": seconds, "fm_bpt": rss / tri,
                   "fm_alpha": (rep["quality"]["alpha"]["min"], rep["quality"]["alpha"]["mean"]),
                   "stages": stages}
            # CGAL on the same final points.
            if os.path.exists(args.cgal):
                subprocess.run([args.frontmesh, geo, "-q", "-o", node], check=True)
                out = subprocess.run([args.cgal, node, str(max(3, args.repeat))], check=True, capture_output=True,
                                     text=True).stdout.split()
                row["cgal_s"] = float(out[1])
            for name, algorithm in (("gmsh_fd", 6), ("gmsh_d", 5)):
                if tri > args.gmsh_max:
                    continue
                gm = os.path.join(tmp, name + ".msh")
                s_g, rss_g, _ = timed(["gmsh", "-2", "-nt", "1", "-algo", "frontal" if algorithm == 6 else "del2d",
                                       geo, "-format", "msh41", "-bin", "-o", gm], repeat=args.repeat)
                t_g, amin, amean = quality(gm)
                row[name] = (s_g, rss_g / t_g, t_g, amin, amean)
            rows.append(row)
            print("done N=%g" % n, file=sys.stderr)
    print("| target | frontmesh triangles | frontmesh s | triangles/s | bytes/triangle | alpha min/mean | "
          "Gmsh Frontal-Delaunay s (ratio) | Gmsh Delaunay s (ratio) | CGAL Delaunay of our points s (ratio) |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        def peer(key):
            if key not in r:
                return "–"
            s_g, bpt, t_g, amin, amean = r[key]
            return "%.2f (%.1f×; %d tri, alpha %.3f/%.3f, %.0f B/tri)" % (s_g, s_g / r["fm_s"], t_g, amin, amean, bpt)
        cgal = "%.3f (%.2f×)" % (r["cgal_s"], r["cgal_s"] / r["fm_s"]) if "cgal_s" in r else "–"
        print("| %.0e | %d | %.2f | %.0f | %.0f | %.3f/%.3f | %s | %s | %s |"
              % (r["N"], r["tri"], r["fm_s"], r["tri"] / r["fm_s"], r["fm_bpt"], r["fm_alpha"][0], r["fm_alpha"][1],
                 peer("gmsh_fd"), peer("gmsh_d"), cgal))
    print()
    print("frontmesh seconds per stage (from --report):")
    for r in rows:
        print("  %.0e: %s" % (r["N"], ", ".join("%s %.3f" % kv for kv in r["stages"].items())))


if __name__ == "__main__":
    main()
