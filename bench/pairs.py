#!/usr/bin/python3
"""Wall-clock time of two frontmesh binaries on the same NACA case, in alternating pairs.

    bench/pairs.py OLD_FRONTMESH NEW_FRONTMESH [--size 1e6] [--pairs 8] [--func f5] [--threads 1]

On a shared machine one run scatters by 10-30 %, more than most single changes. Alternating the
two binaries (OLD then NEW, then NEW then OLD, ...) exposes both to the same moments of the
machine, and the fastest of each binary's runs is the figure least disturbed by it. For the size
N the script makes the case of bench/compare.py (examples/make_naca0012.py --scale sqrt(980 / N)),
runs `BINARY case.geo --threads T -q -o m.msh --binary --report r.json` 2 x pairs times, and prints
each binary's fastest seconds per stage (from the report), the ratio OLD / NEW of each, and
whether the two wrote the same mesh, byte for byte.
"""
import argparse
import filecmp
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # naca_case, beside this script
from naca_case import BASE_TRIANGLES, make_case  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--size", type=float, default=1e6)
    ap.add_argument("--pairs", type=int, default=8)
    ap.add_argument("--func", default="f5", choices=sorted(BASE_TRIANGLES))
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as workdir:
        geo = os.path.join(workdir, "case.geo")
        make_case(geo, args.size, args.func)
        runs = {"old": [], "new": []}
        for i in range(args.pairs):
            for tag in ("old", "new") if i % 2 == 0 else ("new", "old"):
                report = os.path.join(workdir, "r.json")
                subprocess.run([getattr(args, tag), geo, "--threads", str(args.threads), "-q", "-o",
                                os.path.join(workdir, tag + ".msh"), "--binary", "--report", report], check=True)
                with open(report) as f:
                    runs[tag].append(json.load(f)["timings_seconds"])
        same = filecmp.cmp(os.path.join(workdir, "old.msh"), os.path.join(workdir, "new.msh"), shallow=False)
    stages = [k for k in runs["old"][0] if k != "validate"]
    fastest = {tag: {k: min(r[k] for r in runs[tag]) for k in stages} for tag in runs}
    print("N = %g (%s), %d thread(s), fastest of %d runs each, seconds:\n" % (args.size, args.func, args.threads, args.pairs))
    print("| binary | " + " | ".join(stages) + " |")
    print("|---|" + "---:|" * len(stages))
    for tag in ("old", "new"):
        print("| %s | " % tag + " | ".join("%.3f" % fastest[tag][k] for k in stages) + " |")
    print("| old / new | " + " | ".join("%.3f" % (fastest["old"][k] / fastest["new"][k]) if fastest["new"][k] else "-"
                                         for k in stages) + " |")
    print("\nthe meshes are %s" % ("the same, byte for byte" if same else "DIFFERENT"))


if __name__ == "__main__":
    main()
