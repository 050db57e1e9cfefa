"""bench/instructions.py: its reading of cachegrind's output and its split by part of the pipeline
(the valgrind runs themselves are a benchmark, not a test)."""

import importlib.util

import helpers

spec = importlib.util.spec_from_file_location("instructions", helpers.REPO / "bench" / "instructions.py")
instructions = importlib.util.module_from_spec(spec)
spec.loader.exec_module(instructions)


def test_bare_names_drop_templates_parameters_and_return_types():
    lam = ("frontmesh::(anonymous namespace)::Tally frontmesh::(anonymous namespace)::Passes::run<frontmesh::"
           "smooth(frontmesh::HalfEdgeMesh&, frontmesh::SmoothOptions const&)::{lambda(unsigned int, "
           "frontmesh::SizeField const*)#5}>(std::vector<unsigned int> const&, unsigned long)")
    assert instructions.bare_name(lam) == "frontmesh::anon::Passes::run"
    assert (instructions.bare_name("frontmesh::place_interior_points(std::vector<frontmesh::Vec2> const&, "
                                   "frontmesh::SizeField const&)") == "frontmesh::place_interior_points")
    assert instructions.bare_name("__ieee754_pow_fma") == "__ieee754_pow_fma"


def test_counts_are_summed_per_function_and_split_by_part(tmp_path):
    out = tmp_path / "cg.out"
    out.write_text(
        "desc: I1 cache:\ncmd: frontmesh case.geo\nevents: Ir\n"
        "fl=/src/smooth.cpp\nfn=frontmesh::smooth(frontmesh::HalfEdgeMesh&, frontmesh::SmoothOptions const&)\n"
        "10 100\n11 50\n"
        "fi=/include/core.h\n3 7\n"
        "fl=/src/expression.cpp\nfn=frontmesh::(anonymous namespace)::interpret(frontmesh::Instruction const*, double*)\n"
        "5 1000\n"
        "fl=/src/advancing_front.cpp\n"
        "fn=frontmesh::place_interior_points(std::vector<frontmesh::Vec2> const&, frontmesh::SizeField const&)\n"
        "8 300\n"
        "fl=???\nfn=main\n1 2\n"
        "summary: 1459\n")
    counts = instructions.read_counts(str(out))
    assert counts["frontmesh::smooth(frontmesh::HalfEdgeMesh&, frontmesh::SmoothOptions const&)"] == 157
    parts = instructions.by_part(counts)
    assert parts["smoothing (stage 4)"] == 157
    assert parts["size evaluation"] == 1000
    # The front takes a SizeField as a parameter: that does not make it size evaluation.
    assert parts["advancing front (stage 2)"] == 300
    assert parts["other"] == 2
    assert parts["total"] == 1459
