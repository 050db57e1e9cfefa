"""The NACA0012 case of the benchmarks scaled to about n triangles, shared by bench/compare.py,
bench/instructions.py and bench/pairs.py: examples/make_naca0012.py with the paper's size function
scaled by sqrt(BASE_TRIANGLES[func] / n) (the unscaled case has about that many triangles)."""
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BASE_TRIANGLES = {"f5": 980.0, "f6": 1980.0}


def make_case(path, n, func="f5"):
    """Writes the case of about n triangles to path."""
    scale = math.sqrt(BASE_TRIANGLES[func] / n)
    subprocess.run([sys.executable, os.path.join(ROOT, "examples/make_naca0012.py"), "--func", func,
                    "--scale", repr(scale), "--out", path], check=True, stdout=subprocess.DEVNULL)
