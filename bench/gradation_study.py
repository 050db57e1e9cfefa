#!/usr/bin/python3
"""How --gradation G changes the mesh of the shared NACA0012 cases (docs/sizing.md).

    bench/gradation_study.py [--frontmesh build/release/frontmesh] [--g 0,0.1,0.2,0.3,0.5,1]
                             [--markdown] CASE.geo ...

Runs `frontmesh CASE --gradation G --report r.json -q` for every case and G and prints, per run,
alpha_min, alpha_mean, the fraction of edges with length / rho in [1/sqrt 2, sqrt 2] (against
the field the mesher saw: the corrected one when G > 0), triangles and seconds (the report's
total, which includes building the graded field in "validate"). Default cases: the shared ones.
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile

REPO = pathlib.Path(__file__).resolve().parents[1]
CASES = [pathlib.Path("/work/shared/cases/naca0012_f5.geo"), pathlib.Path("/work/shared/cases/naca0012_f6.geo")]


def find_cli(given):
    for candidate in [given, os.environ.get("FRONTMESH_CLI"), REPO / "build" / "release" / "frontmesh"]:
        if candidate and pathlib.Path(candidate).is_file():
            return str(candidate)
    raise SystemExit("no frontmesh executable: pass --frontmesh or set FRONTMESH_CLI")


def run(cli, case, g):
    with tempfile.TemporaryDirectory() as tmp:
        report = pathlib.Path(tmp) / "r.json"
        command = [cli, str(case), "--gradation", repr(g), "--report", str(report), "-q"]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            raise SystemExit("%s failed (%d): %s" % (" ".join(command), done.returncode, done.stderr))
        r = json.loads(report.read_text())
    return {
        "case": case.name,
        "g": g,
        "alpha_min": r["quality"]["alpha"]["min"],
        "alpha_mean": r["quality"]["alpha"]["mean"],
        "conformity": r["size_conformity"]["fraction_in_range"],
        "triangles": r["counts"]["triangles"],
        "seconds": r["timings_seconds"]["total"],
        "seconds_size": r["timings_seconds"]["validate"],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("cases", nargs="*", type=pathlib.Path, default=CASES)
    parser.add_argument("--frontmesh")
    parser.add_argument("--g", default="0,0.1,0.2,0.3,0.5,1", help="comma-separated gradations")
    parser.add_argument("--markdown", action="store_true", help="a Markdown table instead of columns")
    args = parser.parse_args()
    cli = find_cli(args.frontmesh)
    gs = [float(g) for g in args.g.split(",")]
    if args.markdown:
        print("| case | G | alpha_min | alpha_mean | conformity | triangles | seconds (size field) |")
        print("|---|---:|---:|---:|---:|---:|---:|")
    for case in args.cases:
        for g in gs:
            row = run(cli, case, g)
            if args.markdown:
                print("| %s | %g | %.4f | %.4f | %.2f %% | %d | %.2f (%.2f) |" % (
                    row["case"], g, row["alpha_min"], row["alpha_mean"], 100 * row["conformity"],
                    row["triangles"], row["seconds"], row["seconds_size"]))
            else:
                print("%-18s G=%-4g alpha_min %.4f alpha_mean %.4f conformity %.4f triangles %7d "
                      "seconds %.2f (size %.2f)" % (row["case"], g, row["alpha_min"], row["alpha_mean"],
                                                    row["conformity"], row["triangles"], row["seconds"],
                                                    row["seconds_size"]))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
