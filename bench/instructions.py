#!/usr/bin/python3
"""Instructions executed by frontmesh on the NACA case, by part of the pipeline, for one binary
or a binary against a baseline.

    bench/instructions.py [--sizes 1e5] [--frontmesh build/release/frontmesh]
                          [--baseline OTHER_FRONTMESH] [--func f5]

Wall-clock time on a shared machine scatters by 10-30 % from run to run, more than most single
changes; the instruction count does not scatter. For each target size N the script makes the case
of bench/compare.py (examples/make_naca0012.py --scale sqrt(980 / N)), runs the whole command
(`frontmesh case.geo --threads 1 -q -o m.msh --binary --report r.json`) under
`valgrind --tool=cachegrind --cache-sim=no`, and prints one Markdown table: the instructions of
each part (the functions of the part's source files, inlined code included) and, with
--baseline, the baseline's and the change. It also says whether both binaries wrote the same
mesh (byte for byte). Instructions are not time: memory-bound code (the smoothing at 1e7) gains
less time than instructions.

A binary's run under cachegrind costs about 20 to 40 times the plain run (1e5: about 8 s; 1e6:
about 3 minutes). Needs valgrind (Debian package valgrind).
"""
import argparse
import filecmp
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)  # naca_case, beside this script, also when loaded by path
from naca_case import BASE_TRIANGLES, make_case  # noqa: E402

# Parts of the pipeline by the function names cachegrind reports (first match wins; the names
# are those of the symbols, so inlined helpers count in the part that inlined them).
PARTS = [
    # "???" is code without a symbol: the expressions' machine code (src/sizing/expression_native.h).
    ("size evaluation", r"interpret|CompiledExpression|MathEvalField|SizeField|__ieee754_pow|square_pow|helper_of|"
                        r"NativeProgram|^\?\?\?$"),
    ("predicted count (its own code)", r"CountIntegral|triangle_count_integral|predicted_triangles"),
    ("exact predicates (all stages)", r"incircle|orient2d|segments_intersect"),
    ("smoothing (stage 4)", r"smooth|Passes|HalfEdgeMesh|Star::|Rings"),
    ("advancing front (stage 2)", r"place_interior_points|Advancer|FrontState|QuadIndex|SegmentHeap"),
    ("triangulation (stage 3)", r"triangulate_|Incremental|insertion_order|hilbert|sort_by_first_node"),
    ("quality and report", r"measure_quality|triangle_angles|atan2|report|EdgeBuckets|__tan"),
    ("writing", r"write_|msh|TextBuffer|Encoder"),
]


def cachegrind(binary, geo, workdir, tag):
    out = os.path.join(workdir, "cg_%s.out" % tag)
    msh = os.path.join(workdir, "m_%s.msh" % tag)
    command = ["valgrind", "--tool=cachegrind", "--cache-sim=no", "--cachegrind-out-file=" + out, binary, geo,
               "--threads", "1", "-q", "-o", msh, "--binary", "--report", os.path.join(workdir, "r_%s.json" % tag)]
    r = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        raise RuntimeError("%s failed:\n%s" % (" ".join(command), r.stderr[-2000:]))
    return read_counts(out), msh


def read_counts(path):
    """Instructions per function from a cachegrind output file (fn= lines, then per-line counts)."""
    per_function = {}
    function = None
    with open(path) as f:
        for line in f:
            if line.startswith("fn="):
                function = line[3:].strip()
            elif line[:1].isdigit() and function is not None:
                fields = line.split()
                if len(fields) >= 2:
                    per_function[function] = per_function.get(function, 0) + int(fields[1])
    return per_function


def bare_name(function):
    """The function's qualified name without template arguments, parameters or return type:
    "frontmesh::anon::Passes::run" for a lambda's instantiation of Passes::run<...>(...)."""
    text = function.replace("(anonymous namespace)", "anon")
    kept, angle = [], 0
    for ch in text:
        if ch == "<":
            angle += 1
        elif ch == ">":
            angle = max(angle - 1, 0)
        elif ch == "(" and angle == 0:
            break
        elif angle == 0:
            kept.append(ch)
    return "".join(kept).split(" ")[-1]


def by_part(per_function):
    totals = {name: 0 for name, _ in PARTS}
    totals["other"] = 0
    patterns = [(name, re.compile(pattern)) for name, pattern in PARTS]
    for function, count in per_function.items():
        bare = bare_name(function)
        for name, pattern in patterns:
            if pattern.search(bare):
                totals[name] += count
                break
        else:
            totals["other"] += count
    totals["total"] = sum(per_function.values())
    return totals


def giga(n):
    return "%.3f G" % (n / 1e9)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="1e5")
    ap.add_argument("--frontmesh", default=os.path.join(ROOT, "build/release/frontmesh"))
    ap.add_argument("--baseline", help="another frontmesh binary to compare with")
    ap.add_argument("--func", choices=sorted(BASE_TRIANGLES), default="f5")
    args = ap.parse_args()
    if subprocess.run(["which", "valgrind"], stdout=subprocess.DEVNULL).returncode != 0:
        sys.exit("instructions.py: valgrind not found; install it (apt-get install valgrind)")
    with tempfile.TemporaryDirectory() as workdir:
        for n in [float(s) for s in args.sizes.split(",")]:
            geo = os.path.join(workdir, "case.geo")
            make_case(geo, n, args.func)
            counts, msh = cachegrind(args.frontmesh, geo, workdir, "new")
            parts = by_part(counts)
            print("\nN = %g (%s), instructions:\n" % (n, args.func))
            if args.baseline:
                base_counts, base_msh = cachegrind(args.baseline, geo, workdir, "base")
                base = by_part(base_counts)
                print("| part | baseline | this | change |")
                print("|---|---:|---:|---:|")
                for name in list(parts):
                    change = (parts[name] - base[name]) / base[name] * 100 if base[name] else 0.0
                    print("| %s | %s | %s | %+.1f %% |" % (name, giga(base[name]), giga(parts[name]), change))
                same = filecmp.cmp(msh, base_msh, shallow=False)
                print("\nthe meshes are %s" % ("the same, byte for byte" if same else "DIFFERENT"))
            else:
                print("| part | instructions | share |")
                print("|---|---:|---:|")
                for name in list(parts):
                    print("| %s | %s | %.1f %% |" % (name, giga(parts[name]), 100.0 * parts[name] / parts["total"]))


if __name__ == "__main__":
    main()
