"""Tests of the Python module frontmesh (python/): meshing from files and from the Model builder,
the numpy arrays and their invariants, sizes (expressions, constants, vectorised callables),
writers read back by meshio, to_meshio(), the exception classes and their messages, docstrings,
determinism and thread safety.

The module is imported from PYTHONPATH (e.g. PYTHONPATH=build/release/python), else from the
release build of this checkout."""

import gc
import json
import math
import os
import pathlib
import pydoc
import subprocess
import sys
import threading
import warnings

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]

try:
    import frontmesh
except ImportError:
    sys.path.insert(0, str(REPO / "build" / "release" / "python"))
    try:
        import frontmesh
    except ImportError as error:
        pytest.fail(
            f"cannot import frontmesh ({error}): build it (make python, or cmake --build <build> --target "
            "python with -DFRONTMESH_PYTHON=ON) and set PYTHONPATH=<build>/python",
            pytrace=False,
        )


def naca_path():
    shared = REPO.parent / "shared" / "cases" / "naca0012_f5.geo"
    return shared if shared.is_file() else REPO / "examples" / "naca0012.geo"


NACA_GROUPS = [(1, 10, "airfoil", [5, 6]), (1, 11, "farfield", [1, 2, 3, 4]), (2, 1, "fluid", [1])]


@pytest.fixture(scope="module")
def naca():
    return frontmesh.mesh(naca_path())


@pytest.fixture(scope="module")
def naca_grouped_path(tmp_path_factory):
    text = naca_path().read_text()
    for dim, tag, name, entities in NACA_GROUPS:
        kind = {1: "Curve", 2: "Surface"}[dim]
        text += f'Physical {kind}("{name}", {tag}) = {{{", ".join(map(str, entities))}}};\n'
    path = tmp_path_factory.mktemp("naca") / "naca_groups.geo"
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def naca_grouped(naca_grouped_path):
    return frontmesh.mesh(naca_grouped_path)


def square_with_hole(radius=0.2):
    """The unit square with a circular hole of `radius` around (0.5, 0.5), made of four arcs;
    physical groups: surface "plate" and curves "hole" (the arcs)."""
    m = frontmesh.Model()
    corners = [m.add_point(x, y) for x, y in [(0, 0), (1, 0), (1, 1), (0, 1)]]
    sides = [m.add_line(corners[k], corners[(k + 1) % 4]) for k in range(4)]
    outer = m.add_loop(sides)
    centre = m.add_point(0.5, 0.5)
    ring = [m.add_point(0.5 + radius * dx, 0.5 + radius * dy) for dx, dy in [(1, 0), (0, 1), (-1, 0), (0, -1)]]
    arcs = [m.add_circle_arc(ring[k], centre, ring[(k + 1) % 4]) for k in range(4)]
    hole = m.add_loop(arcs)
    surface = m.add_surface([outer, hole])
    m.add_physical(2, [surface], "plate")
    m.add_physical(1, arcs, "hole")
    return m, {"sides": sides, "arcs": arcs, "surface": surface}


def unit_square(lc=0.1):
    m = frontmesh.Model()
    p = [m.add_point(x, y, lc) for x, y in [(0, 0), (1, 0), (1, 1), (0, 1)]]
    m.add_surface([m.add_loop([m.add_line(p[k], p[(k + 1) % 4]) for k in range(4)])])
    return m


def signed_areas(mesh):
    p, t = mesh.points, mesh.triangles.astype(np.int64)
    a, b, c = p[t[:, 0]], p[t[:, 1]], p[t[:, 2]]
    return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))


def check_invariants(mesh):
    """Shapes, dtypes, orientation, neighbour symmetry, boundary = edges without a neighbour."""
    n, m, k = len(mesh.points), len(mesh.triangles), len(mesh.boundary_edges)
    assert mesh.points.shape == (n, 2) and mesh.points.dtype == np.float64
    assert mesh.triangles.shape == (m, 3) and mesh.triangles.dtype == np.int32
    assert mesh.neighbours.shape == (m, 3) and mesh.neighbours.dtype == np.int32
    assert mesh.boundary_edges.shape == (k, 2) and mesh.boundary_edges.dtype == np.int32
    assert mesh.edge_curve.shape == (k,) and mesh.triangle_surface.shape == (m,)
    for name in ["node_entity_dim", "node_entity_tag", "node_entity_u"]:
        assert getattr(mesh, name).shape == (n,)
    assert mesh.triangles.min() >= 0 and mesh.triangles.max() < n
    assert len(np.unique(mesh.triangles)) == n, "every node is used by a triangle"
    assert (signed_areas(mesh) > 0).all(), "triangles are counter-clockwise"
    # neighbours[t, k] is across the edge opposite to corner k, and the relation is symmetric.
    t = mesh.triangles
    for tri in range(m):
        for corner in range(3):
            other = mesh.neighbours[tri, corner]
            edge = {t[tri, (corner + 1) % 3], t[tri, (corner + 2) % 3]}
            if other < 0:
                continue
            assert tri in mesh.neighbours[other]
            assert edge <= set(t[other])
    # The boundary edges are exactly the triangle edges without a neighbour.
    free = set()
    for tri, corner in zip(*np.nonzero(mesh.neighbours < 0)):
        free.add(frozenset((t[tri, (corner + 1) % 3], t[tri, (corner + 2) % 3])))
    assert free == {frozenset(e) for e in mesh.boundary_edges.tolist()}
    assert (mesh.neighbours < 0).sum() == k


def alpha_numpy(mesh):
    """The paper's alpha from the coordinates (independent of the C++ code)."""
    p, t = mesh.points, mesh.triangles.astype(np.int64)
    a, b, c = p[t[:, 0]], p[t[:, 1]], p[t[:, 2]]
    ab, bc, ca = b - a, c - b, a - c
    cross = ab[:, 0] * (-ca[:, 1]) - ab[:, 1] * (-ca[:, 0])
    return 2 * math.sqrt(3) * np.abs(cross) / ((ab**2).sum(1) + (bc**2).sum(1) + (ca**2).sum(1))


# --- meshing a file ---------------------------------------------------------------------------


def test_naca_arrays_and_invariants(naca):
    check_invariants(naca)
    assert len(naca.triangles) > 500
    assert set(np.unique(naca.edge_curve)) == {1, 2, 3, 4, 5, 6}
    assert set(np.unique(naca.triangle_surface)) == {1}
    assert naca.node_count == len(naca.points) and naca.triangle_count == len(naca.triangles)


def test_naca_boundary_edges_lie_on_their_curves(naca):
    dim, tag = naca.node_entity_dim, naca.node_entity_tag
    point_of_node = {node: point for point, node in naca.point_nodes.tolist()}
    model = frontmesh.Model.from_geo(naca_path())
    for (p, q), curve in zip(naca.boundary_edges.tolist(), naca.edge_curve.tolist()):
        ends = set(model.curves[curve][1][:: len(model.curves[curve][1]) - 1])
        for v in (p, q):
            if dim[v] == 1:
                assert tag[v] == curve
            else:
                assert dim[v] == 0 and point_of_node[v] in ends
    # Interior nodes are on the surface; nodes on curves carry a parameter in [0, 1].
    assert set(np.unique(dim)) == {0, 1, 2}
    u = naca.node_entity_u[dim == 1]
    assert ((u > 0) & (u < 1)).all()
    on_square = np.isin(naca.edge_curve, [1, 2, 3, 4])
    square_nodes = np.unique(naca.boundary_edges[on_square])
    x, y = naca.points[square_nodes].T
    assert np.all(np.isclose(x, -1) | np.isclose(x, 2) | np.isclose(y, -1) | np.isclose(y, 2))


def test_quality_arrays_match_the_summary(naca):
    alpha, beta = naca.quality()
    m = len(naca.triangles)
    assert alpha.shape == (m,) and beta.shape == (m,) and alpha.dtype == np.float64
    assert ((alpha > 0) & (alpha <= 1 + 1e-12)).all() and ((beta > 0) & (beta <= 1 + 1e-12)).all()
    np.testing.assert_allclose(alpha, alpha_numpy(naca), rtol=1e-12)
    s = naca.summary()
    assert s["triangles"] == m and s["nodes"] == len(naca.points)
    assert s["alpha_min"] == pytest.approx(alpha.min(), rel=1e-12)
    assert s["alpha_mean"] == pytest.approx(alpha.mean(), rel=1e-9)
    assert s["beta_min"] == pytest.approx(beta.min(), rel=1e-12)
    assert s["beta_mean"] == pytest.approx(beta.mean(), rel=1e-9)
    assert sum(s["alpha_histogram"]) == m and sum(s["beta_histogram"]) == m
    assert s["has_conformity"] and 0 < s["conformity_in_range"] <= 1
    assert s["conformity_min"] <= s["conformity_mean"] <= s["conformity_max"]


def command_line():
    """The frontmesh executable of the same build (FRONTMESH_CLI, as make test-python sets it)."""
    cli = os.environ.get("FRONTMESH_CLI")
    if not cli or not os.access(cli, os.X_OK):
        pytest.skip("FRONTMESH_CLI does not name the frontmesh executable of this build")
    return cli


def test_summary_matches_the_command_line(naca):
    cli = command_line()
    stderr = subprocess.run([cli, str(naca_path())], capture_output=True, text=True, check=True).stderr
    s = naca.summary()
    assert f"tri={s['triangles']} nod={s['nodes']} " in stderr
    assert f"alpha min/mean {s['alpha_min']:.4f}/{s['alpha_mean']:.4f}" in stderr


def test_stats_and_report(naca, tmp_path):
    stats = naca.stats
    for key in ["seconds_validate", "seconds_boundary", "seconds_front", "seconds_triangulate",
                "seconds_smooth", "seconds_total"]:
        assert stats[key] >= 0
    assert stats["boundary_nodes"] + stats["interior_points"] == len(naca.points)
    assert stats["smoothing_sweeps"] == 5
    path = tmp_path / "report.json"
    for report in [json.loads(naca.report()), json.loads(naca.report(path)), json.loads(path.read_text())]:
        assert report["counts"]["triangles"] == len(naca.triangles)
        assert report["counts"]["nodes"] == len(naca.points)
        assert report["counts"]["boundary_edges"] == len(naca.boundary_edges)
        assert report["input"]["path"] == str(naca_path()) and len(report["input"]["sha256"]) == 64
        assert report["frontmesh_version"] == frontmesh.__version__


def test_arrays_are_read_only_views_that_outlive_the_mesh():
    mesh = frontmesh.mesh(naca_path())
    points, triangles, neighbours = mesh.points, mesh.triangles, mesh.neighbours
    expected = (points.copy(), triangles.copy())
    with pytest.raises(ValueError):
        points[0, 0] = 5.0
    with pytest.raises(ValueError):
        triangles[0, 0] = 1
    del mesh
    gc.collect()
    _ = [np.ones(10000) for _ in range(50)]  # reuse freed memory, if any had been freed
    np.testing.assert_array_equal(points, expected[0])
    np.testing.assert_array_equal(triangles, expected[1])
    assert neighbours.min() == -1


def test_determinism():
    a = frontmesh.mesh(naca_path())
    b = frontmesh.mesh(naca_path())
    np.testing.assert_array_equal(a.points, b.points)
    np.testing.assert_array_equal(a.triangles, b.triangles)
    np.testing.assert_array_equal(a.boundary_edges, b.boundary_edges)
    r1 = frontmesh.mesh(naca_path(), strategy="random", seed=7)
    r2 = frontmesh.mesh(naca_path(), strategy="random", seed=7)
    np.testing.assert_array_equal(r1.points, r2.points)
    np.testing.assert_array_equal(r1.triangles, r2.triangles)


def test_options_reach_the_mesher():
    for options in [dict(strategy="fifo"), dict(strategy="random", seed=3), dict(triangulator="frontal"),
                    dict(smooth=0), dict(size_factor=2.0)]:
        check_invariants(frontmesh.mesh(naca_path(), **options))
    assert frontmesh.mesh(naca_path(), smooth=0).stats["smoothing_sweeps"] == 0
    coarse = frontmesh.mesh(naca_path(), size_factor=2.0)
    fine = frontmesh.mesh(naca_path())
    assert len(coarse.triangles) < 0.5 * len(fine.triangles)


def test_boundary_only(naca):
    b = frontmesh.mesh(naca_path(), boundary_only=True)
    assert b.triangles.shape == (0, 3) and b.neighbours.shape == (0, 3)
    np.testing.assert_array_equal(b.boundary_edges, naca.boundary_edges)
    assert len(b.points) == naca.stats["boundary_nodes"]


def test_concurrent_meshing_gives_the_same_meshes():
    """The mesher runs without the GIL: two threads at once must not disturb each other."""
    model, _ = square_with_hole()
    expected = frontmesh.mesh_model(model, size=0.02)
    results = [None, None]

    def work(slot):
        results[slot] = frontmesh.mesh_model(model, size=0.02)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(r.points, expected.points)
        np.testing.assert_array_equal(r.triangles, expected.triangles)


# --- writing -------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "name, options",
    [("m41.msh", {}), ("m41b.msh", {"binary": True}), ("m22.msh", {"format": "msh22"}),
     ("m22b.msh", {"format": "msh22", "binary": True}), ("m.vtu", {}), ("mb.vtu", {"binary": True})],
)
def test_write_and_read_back_with_meshio(naca_grouped, tmp_path, capfd, name, options):
    meshio = pytest.importorskip("meshio")
    path = tmp_path / name
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert naca_grouped.write(path, **options) == [str(path)]
    read = meshio.read(path)
    assert "Warning" not in capfd.readouterr().err
    np.testing.assert_allclose(read.points[:, :2], naca_grouped.points, rtol=0, atol=1e-15)
    triangles = np.concatenate([c.data for c in read.cells if c.type == "triangle"])
    np.testing.assert_array_equal(triangles, naca_grouped.triangles)
    if path.suffix == ".msh":
        lines = np.concatenate([c.data for c in read.cells if c.type == "line"])
        assert {frozenset(e) for e in lines.tolist()} == {frozenset(e) for e in naca_grouped.boundary_edges.tolist()}
        physical = np.concatenate(
            [d for c, d in zip(read.cells, read.cell_data["gmsh:physical"]) if c.type == "triangle"])
        assert (physical == 1).all()
        assert read.field_data["airfoil"].tolist() == [10, 1]


def test_write_triangle_files(naca, tmp_path):
    files = naca.write(tmp_path / "naca.node")
    assert [pathlib.Path(f).suffix for f in files] == [".node", ".ele", ".poly"]
    nodes, elements = triangle_records(files[0]), triangle_records(files[1])
    assert nodes[0][0] == len(naca.points) == len(nodes) - 1
    assert elements[0][0] == len(naca.triangles) == len(elements) - 1
    np.testing.assert_array_equal(np.array([r[1:3] for r in nodes[1:]], dtype=float), naca.points)
    np.testing.assert_array_equal(np.array([r[1:4] for r in elements[1:]], dtype=int) - 1, naca.triangles)
    zero = naca.write(tmp_path / "zero.node", first_index=0)
    assert triangle_records(zero[0])[1][0] == 0


def triangle_records(path):
    """The number records of a Triangle file (comments after # and blank lines dropped)."""
    records = []
    for line in pathlib.Path(path).read_text().splitlines():
        fields = line.split("#", 1)[0].split()
        if fields:
            records.append([float(f) if any(c in f for c in ".eE") else int(f) for f in fields])
    return records


def test_to_meshio_round_trip(naca_grouped, tmp_path, capfd):
    meshio = pytest.importorskip("meshio")
    mio = naca_grouped.to_meshio()
    assert isinstance(mio, meshio.Mesh)
    types = [c.type for c in mio.cells]
    assert set(types) == {"line", "triangle"}
    assert sum(len(c.data) for c in mio.cells if c.type == "line") == len(naca_grouped.boundary_edges)
    # One block per entity: the geometrical tag is constant per block.
    for block, geometrical in zip(mio.cells, mio.cell_data["gmsh:geometrical"]):
        assert len(np.unique(geometrical)) == 1
    assert {k: v.tolist() for k, v in mio.field_data.items()} == {
        "airfoil": [10, 1], "farfield": [11, 1], "fluid": [1, 2]}
    assert mio.points.shape == (len(naca_grouped.points), 2)
    mio3 = naca_grouped.to_meshio(dim=3)
    np.testing.assert_array_equal(mio3.points, np.column_stack([naca_grouped.points, np.zeros(len(mio3.points))]))
    for file_format, name, dim in [("gmsh22", "a.msh", 2), ("gmsh", "b.msh", 2), ("vtu", "c.vtu", 3)]:
        path = tmp_path / name
        meshio.write(path, mio if dim == 2 else mio3, file_format=file_format)
        back = meshio.read(path)
        np.testing.assert_allclose(back.points[:, :2], naca_grouped.points, atol=1e-15)
        triangles = np.concatenate([c.data for c in back.cells if c.type == "triangle"])
        np.testing.assert_array_equal(triangles, naca_grouped.triangles)
        if file_format != "vtu":
            physical = {}
            for block, tags in zip(back.cells, back.cell_data["gmsh:physical"]):
                for edge, tag in zip(block.data.tolist(), tags.tolist()):
                    if block.type == "line":
                        physical[frozenset(edge)] = tag
            for edge, tag in zip(naca_grouped.boundary_edges.tolist(), naca_grouped.edge_physical.tolist()):
                assert physical[frozenset(edge)] == tag
    assert "Warning" not in capfd.readouterr().err


def test_physical_groups_of_a_file(naca_grouped):
    assert naca_grouped.physical == {
        (1, 10): {"dim": 1, "tag": 10, "name": "airfoil", "entities": [5, 6]},
        (1, 11): {"dim": 1, "tag": 11, "name": "farfield", "entities": [1, 2, 3, 4]},
        (2, 1): {"dim": 2, "tag": 1, "name": "fluid", "entities": [1]},
    }
    assert naca_grouped.physical_names == {"airfoil": (1, 10), "farfield": (1, 11), "fluid": (2, 1)}
    expected = np.where(np.isin(naca_grouped.edge_curve, [5, 6]), 10, 11)
    np.testing.assert_array_equal(naca_grouped.edge_physical, expected)
    assert (naca_grouped.triangle_physical == 1).all()


# --- the Model builder -----------------------------------------------------------------------------


def test_builder_square_with_hole():
    model, ids = square_with_hole(radius=0.2)
    assert model.bbox == (0.0, 0.0, 1.0, 1.0)
    assert model.curves[ids["arcs"][0]][0] == "Circle"
    assert model.loops[2] == ids["arcs"]
    assert model.surfaces[ids["surface"]] == [1, 2]
    mesh = frontmesh.mesh_model(model, size=0.04)
    check_invariants(mesh)
    # The hole is empty and its boundary is on the circle.
    r = np.hypot(mesh.points[:, 0] - 0.5, mesh.points[:, 1] - 0.5)
    assert r.min() == pytest.approx(0.2, abs=1e-12)
    on_arcs = np.unique(mesh.boundary_edges[np.isin(mesh.edge_curve, ids["arcs"])])
    np.testing.assert_allclose(r[on_arcs], 0.2, atol=1e-12)
    # Area: the square minus the polygon inscribed in the circle (within the chord error).
    area = signed_areas(mesh).sum()
    assert 1 - math.pi * 0.2**2 < area < 1 - math.pi * 0.2**2 * 0.98
    # Physical groups carry over (auto tags: 1 for the surface, 2 for the arcs).
    assert mesh.physical_names == {"plate": (2, 1), "hole": (1, 2)}
    assert (mesh.triangle_physical == 1).all()
    np.testing.assert_array_equal(mesh.edge_physical, np.where(np.isin(mesh.edge_curve, ids["arcs"]), 2, 0))


def test_builder_tags_and_accessors():
    m = frontmesh.Model()
    assert m.add_point(0, 0) == 1
    assert m.add_point(1, 0, tag=10) == 10
    assert m.add_point(1, 1) == 11  # like Gmsh's newp: the largest tag + 1
    assert m.add_point(0, 1, lc=0.3) == 12
    assert m.points[12] == (0.0, 1.0, 0.3)
    line = m.add_line(1, 10, tag=5)
    assert m.add_line(10, 11) == 6
    spline = m.add_spline([11, 12])
    bspline = m.add_bspline([12, 1])
    assert m.curves[spline] == ("Spline", [11, 12]) and m.curves[bspline] == ("BSpline", [12, 1])
    loop = m.add_curve_loop([line, 6, spline, bspline])
    surface = m.add_plane_surface([loop])
    assert m.add_physical(1, [line, 6], "bottom-right") == 1
    assert m.add_physical(2, [surface]) == 2  # the largest physical tag of any dimension + 1
    assert m.physical[(1, 1)] == {"dim": 1, "tag": 1, "name": "bottom-right", "entities": [5, 6]}
    xy = m.eval_curve(line, np.linspace(0, 1, 5))
    np.testing.assert_allclose(xy, [[0, 0], [0.25, 0], [0.5, 0], [0.75, 0], [1, 0]])
    m.validate()
    copy = m.copy()
    copy.add_point(5, 5)
    assert len(copy.points) == len(m.points) + 1
    assert "4 curves" in repr(m)
    check_invariants(frontmesh.mesh_model(m, size=0.1))


def test_model_from_geo_path_text_and_poly(tmp_path):
    text = naca_path().read_text()
    from_path = frontmesh.Model.from_geo(naca_path())
    from_str_path = frontmesh.Model.from_geo(str(naca_path()))
    from_text = frontmesh.Model.from_geo(text)
    from_text2 = frontmesh.Model.from_geo_string(text, "naca.geo")
    for m in [from_str_path, from_text, from_text2]:
        assert m.points == from_path.points and m.curves == from_path.curves
    a = frontmesh.mesh_model(from_path)
    b = frontmesh.mesh(from_text)
    np.testing.assert_array_equal(a.points, b.points)
    poly = tmp_path / "square.poly"
    poly.write_text("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 1\n1 1 2 7\n2 2 3 7\n3 3 4 7\n4 4 1 7\n0\n")
    pm = frontmesh.mesh(poly, size=0.1)
    check_invariants(pm)
    assert pm.physical[(1, 7)]["entities"] == [1, 2, 3, 4]


def test_geo_warnings_are_python_warnings():
    text = "Mesh.Algorithm = 6;\n" + naca_path().read_text()
    with pytest.warns(frontmesh.GeoWarning, match="Mesh.Algorithm"):
        model = frontmesh.Model.from_geo(text)
    assert any("Mesh.Algorithm" in w for w in model.warnings)


def test_model_size_options():
    m = unit_square(lc=0.1)
    base = len(frontmesh.mesh_model(m).triangles)
    m.size_factor = 0.5
    assert m.size_factor == 0.5
    assert len(frontmesh.mesh_model(m).triangles) > 3 * base
    m.size_factor = 1.0
    m.set_size("0.05")
    assert len(frontmesh.mesh_model(m).triangles) > 3 * base
    m.smoothing = 0
    assert frontmesh.mesh_model(m).stats["smoothing_sweeps"] == 0
    with pytest.raises(frontmesh.InvalidSizeField):
        m.set_size("x +* 2")


# --- sizes -------------------------------------------------------------------------------------------


def expected_triangles(area, h):
    return area / (math.sqrt(3) / 4 * h * h)


def test_size_scalar_and_expression():
    model, _ = square_with_hole()
    area = 1 - math.pi * 0.04
    constant = frontmesh.mesh_model(model, size=0.03)
    assert 0.7 < len(constant.triangles) / expected_triangles(area, 0.03) < 1.3
    np.testing.assert_allclose(constant.size_at([0.1, 0.9], [0.1, 0.2]), 0.03)
    expression = frontmesh.mesh_model(model, size="0.03")
    np.testing.assert_array_equal(expression.points, constant.points)
    graded = frontmesh.mesh_model(model, size="0.01 + 0.1*x")
    assert graded.summary()["conformity_in_range"] > 0.9
    left = graded.points[:, 0] < 0.5
    assert left.sum() > 2 * (~left).sum()
    np.testing.assert_allclose(frontmesh.mesh_model(model, size=np.float32(0.05)).size_at(0.3, 0.3), 0.05, rtol=1e-7)


def test_size_callable_is_vectorised_and_sampled():
    model, _ = square_with_hole()
    calls = []

    def size(x, y):
        calls.append((type(x), type(y), x.dtype, y.dtype, x.shape, y.shape))
        return 0.01 + 0.1 * ((x - 0.5) ** 2 + (y - 0.5) ** 2)

    mesh = frontmesh.mesh_model(model, size=size)
    check_invariants(mesh)
    assert 1 <= len(calls) <= 12, f"{len(calls)} calls"
    for tx, ty, dx, dy, sx, sy in calls:
        assert tx is np.ndarray and ty is np.ndarray and dx == np.float64 and dy == np.float64 and sx == sy
    assert sum(c[4][0] for c in calls) == mesh.stats["size_samples"]
    assert mesh.stats["size_calls"] == len(calls)
    # Not per point: far fewer calls than points sampled, and the first call has the whole base grid.
    assert calls[0][4][0] > 1000
    # The interpolated size is within the documented accuracy of the callable inside the domain.
    rng = np.random.default_rng(1)
    x, y = rng.uniform(0, 1, 2000), rng.uniform(0, 1, 2000)
    inside = np.hypot(x - 0.5, y - 0.5) > 0.2
    exact = 0.01 + 0.1 * ((x - 0.5) ** 2 + (y - 0.5) ** 2)
    relative = np.abs(mesh.size_at(x[inside], y[inside]) - exact[inside]) / exact[inside]
    assert relative.max() < 0.01, relative.max()
    # The same size as an expression gives nearly the same mesh.
    same = frontmesh.mesh_model(model, size="0.01 + 0.1*((x-0.5)^2 + (y-0.5)^2)")
    assert abs(len(same.triangles) - len(mesh.triangles)) < 0.05 * len(same.triangles)
    # Deterministic.
    again = frontmesh.mesh_model(model, size=lambda x, y: 0.01 + 0.1 * ((x - 0.5) ** 2 + (y - 0.5) ** 2))
    np.testing.assert_array_equal(again.points, mesh.points)


def test_size_callable_refines_at_a_kink():
    """A size with a sharp minimum between base samples is found by the refinement."""
    m = unit_square()
    calls = []

    def size(x, y):
        calls.append(len(x))
        return 0.004 + np.abs(x - 0.3001)

    mesh = frontmesh.mesh_model(m, size=size, max_elements=1e6)
    at_kink = mesh.size_at(np.full(5, 0.3001), np.linspace(0.1, 0.9, 5))
    assert (at_kink < 0.004 * 1.25).all(), at_kink
    assert mesh.stats["size_levels"] >= 4 and len(calls) == mesh.stats["size_calls"] <= 12
    near = np.abs(mesh.points[:, 0] - 0.3) < 0.02
    assert near.sum() > 0.2 * len(mesh.points)


def test_size_callable_scalar_return_and_errors():
    m = unit_square()
    check_invariants(frontmesh.mesh_model(m, size=lambda x, y: 0.1))

    class Boom(Exception):
        pass

    def boom(x, y):
        raise Boom("from the size callable")

    with pytest.raises(Boom, match="from the size callable"):
        frontmesh.mesh_model(m, size=boom)
    with pytest.raises(frontmesh.InvalidSizeField, match=r"one size per point.*shape \(3,\)"):
        frontmesh.mesh_model(m, size=lambda x, y: np.ones(3))
    with pytest.raises(frontmesh.InvalidSizeField, match=r"the size callable returned -0?\.?\d* at \("):
        frontmesh.mesh_model(m, size=lambda x, y: x - 0.5)
    with pytest.raises(frontmesh.InvalidSizeField, match="returned nan"):
        frontmesh.mesh_model(m, size=lambda x, y: np.full_like(x, np.nan))
    with pytest.raises(TypeError):
        frontmesh.mesh_model(m, size=[0.1])
    with pytest.raises(TypeError):
        frontmesh.mesh_model(m, size=True)


def test_size_callable_not_called_for_invalid_geometry():
    m = frontmesh.Model()
    p = [m.add_point(x, y) for x, y in [(0, 0), (1, 0), (1, 1)]]
    m.add_surface([m.add_loop([m.add_line(p[0], p[1]), m.add_line(p[1], p[2])])])
    calls = []
    with pytest.raises(frontmesh.InvalidGeometry, match="not closed"):
        frontmesh.mesh_model(m, size=lambda x, y: calls.append(1) or np.full_like(x, 0.1))
    assert calls == []


# --- errors --------------------------------------------------------------------------------------------


def test_exception_hierarchy():
    f = frontmesh
    for cls in [f.ParseError, f.InvalidGeometry, f.InvalidSizeField, f.UsageError, f.LimitExceeded, f.IoError]:
        assert issubclass(cls, f.InputError) and issubclass(cls, ValueError) and issubclass(cls, f.Error)
    assert issubclass(f.IoError, OSError)
    assert issubclass(f.MeshingError, RuntimeError) and issubclass(f.MeshingError, f.Error)
    assert issubclass(f.TimeLimitExceeded, f.MeshingError)
    assert issubclass(f.InternalError, RuntimeError) and issubclass(f.InternalError, f.Error)
    assert not issubclass(f.MeshingError, ValueError) and not issubclass(f.InputError, RuntimeError)
    assert issubclass(f.GeoWarning, UserWarning) and issubclass(f.OutputWarning, UserWarning)
    for cls in [f.Error, f.InputError, f.MeshingError, f.TimeLimitExceeded, f.InternalError]:
        assert cls.__module__ == "frontmesh" and cls.__doc__


def test_parse_error_has_the_place(tmp_path):
    path = tmp_path / "bad.geo"
    path.write_text("Point(1) = {0, 0, 0, 1};\nPoint(2) = {1, 0, 0;\n")
    with pytest.raises(frontmesh.ParseError) as info:
        frontmesh.mesh(path)
    e = info.value
    assert str(e).startswith(f"{path}:2:")
    assert ": error: " in str(e) and e.message in str(e)
    assert e.file == str(path) and e.line == 2 and e.column > 0
    with pytest.raises(frontmesh.ParseError, match=r"<string>:1:\d+: error: "):
        frontmesh.Model.from_geo("Line(1) = {1, 2;\n")
    with pytest.raises(frontmesh.ParseError, match=r"^t\.geo:1:"):
        frontmesh.Model.from_geo_string("Sphere(1) = {0};", "t.geo")


def test_messages_match_the_command_line(tmp_path):
    cli = command_line()
    bad = tmp_path / "bad.geo"
    bad.write_text("Point(1) = {0, 0, 0, 1};\nPoint(2) = {1, 0, 0;\n")
    cases = [(bad, frontmesh.ParseError), (tmp_path / "missing.geo", frontmesh.IoError)]
    for path, cls in cases:
        with pytest.raises(cls) as info:
            frontmesh.mesh(path)
        stderr = subprocess.run([cli, str(path)], capture_output=True, text=True).stderr
        assert str(info.value) in stderr


def test_invalid_geometry_open_loop_names_the_python_line():
    m = frontmesh.Model()
    p = [m.add_point(x, y) for x, y in [(0, 0), (1, 0), (1, 1), (0, 1)]]
    lines = [m.add_line(p[0], p[1]), m.add_line(p[1], p[2]), m.add_line(p[2], p[3])]
    m.add_surface([m.add_loop(lines)])
    with pytest.raises(frontmesh.InvalidGeometry) as info:
        frontmesh.mesh_model(m)
    e = info.value
    assert "curve loop 1 is not closed" in e.message
    assert e.file == __file__ and str(e).startswith(f"{__file__}:{e.line}: error: ")
    with pytest.raises(frontmesh.InvalidGeometry, match="point 1 is defined twice"):
        m.add_point(3, 3, tag=1)
    with pytest.raises(frontmesh.InvalidGeometry, match="point 99 does not exist"):
        m.add_line(1, 99)
    with pytest.raises(frontmesh.InvalidGeometry, match="curve loop 42 does not exist"):
        m.add_surface([42])
    with pytest.raises(frontmesh.InvalidGeometry, match="curve 77 does not exist"):
        m.add_physical(1, [77])
    with pytest.raises(frontmesh.InvalidGeometry, match="dimension 3"):
        m.add_physical(3, [1])
    with pytest.raises(frontmesh.InvalidGeometry):
        m.add_circle_arc(1, 2, 4)  # from (0, 0) around (1, 0): (0, 1) is not on that circle


def test_usage_size_limit_and_io_errors(tmp_path):
    m = unit_square()
    with pytest.raises(frontmesh.UsageError, match='unknown strategy "best"'):
        frontmesh.mesh_model(m, strategy="best")
    with pytest.raises(frontmesh.UsageError, match='unknown triangulator "lo"'):
        frontmesh.mesh_model(m, triangulator="lo")
    with pytest.raises(frontmesh.UsageError, match="smooth must be between 0 and 1000"):
        frontmesh.mesh_model(m, smooth=-1)
    with pytest.raises(frontmesh.InvalidSizeField, match="a constant mesh size must be positive and finite, got -1"):
        frontmesh.mesh_model(m, size=-1)
    with pytest.raises(frontmesh.InvalidSizeField, match=r"is -0.1 at \("):
        frontmesh.mesh_model(m, size="-0.1")
    with pytest.raises(frontmesh.InvalidSizeField, match="size factor must be positive"):
        frontmesh.mesh_model(m, size_factor=0)
    with pytest.raises(frontmesh.LimitExceeded, match="more than --max-elements 10"):
        frontmesh.mesh_model(m, max_elements=10)
    with pytest.raises(frontmesh.UsageError, match="time_limit must be a positive number"):
        frontmesh.mesh_model(m, time_limit=0)
    for size in [0.002, lambda x, y: np.full_like(x, 0.002)]:
        with pytest.raises(frontmesh.TimeLimitExceeded, match="time limit of 0.001 s was reached"):
            frontmesh.mesh_model(m, size=size, time_limit=0.001)
    missing = tmp_path / "missing.geo"
    with pytest.raises(frontmesh.IoError) as info:
        frontmesh.mesh(missing)
    assert isinstance(info.value, OSError) and isinstance(info.value, ValueError)
    assert str(info.value).startswith(str(missing)) and "cannot read" in str(info.value)
    mesh = frontmesh.mesh_model(m)
    with pytest.raises(frontmesh.IoError, match="does not exist"):
        mesh.write(tmp_path / "no" / "such" / "folder.msh")
    with pytest.raises(frontmesh.UsageError, match="extension"):
        mesh.write(tmp_path / "mesh.xyz")
    with pytest.raises(frontmesh.UsageError, match="unknown mesh format 'abc'"):
        mesh.write(tmp_path / "mesh.msh", format="abc")
    with pytest.raises(frontmesh.UsageError, match="text only"):
        mesh.write(tmp_path / "mesh.node", binary=True)
    assert not list(tmp_path.iterdir()), "a failed write leaves nothing behind"


def test_output_warnings(tmp_path):
    m = unit_square()
    m.add_physical(1, [1], "bottom")
    mesh = frontmesh.mesh_model(m)
    assert mesh.output_warnings()
    with pytest.warns(frontmesh.OutputWarning):
        mesh.write(tmp_path / "m.msh")


# --- documentation -------------------------------------------------------------------------------------


def test_help_is_useful():
    text = pydoc.render_doc(frontmesh.mesh, renderer=pydoc.plaintext)
    for word in ["strategy", "smooth", "size_factor", "size", "seed", "triangulator", "boundary_only",
                 "max_elements", "Returns", "Raises", "Example", "ParseError", "callable", "heap"]:
        assert word in text, word
    assert "mesh_model" in pydoc.render_doc(frontmesh.mesh_model, renderer=pydoc.plaintext)
    for cls in [frontmesh.Model, frontmesh.Mesh]:
        assert len(pydoc.render_doc(cls, renderer=pydoc.plaintext)) > 1000
        for name, member in vars(cls).items():
            if not name.startswith("_"):
                assert getattr(member, "__doc__", None), f"{cls.__name__}.{name} has no docstring"
    assert frontmesh.__doc__ and frontmesh.__version__


def test_threads_gradation_and_size_from_keywords(tmp_path):
    three = str(REPO / "examples" / "three_surfaces.geo")
    one = frontmesh.mesh(three, threads=1)
    two = frontmesh.mesh(three, threads=2)
    assert np.array_equal(one.points, two.points) and np.array_equal(one.triangles, two.triangles)
    with pytest.raises(frontmesh.UsageError, match="threads must be >= 0"):
        frontmesh.mesh(three, threads=-1)

    naca = naca_path()
    plain = frontmesh.mesh(naca, gradation=0)
    graded = frontmesh.mesh(naca, gradation=0.3)
    # The grading only lowers the size (f5 jumps from 0.02 to 0.1): more triangles, and a better
    # mean alpha (docs/sizing.md: 979 -> 1035 triangles, 0.969 -> 0.973).
    assert len(graded.triangles) > 1.02 * len(plain.triangles)
    assert graded.quality()[0].mean() > plain.quality()[0].mean()
    with pytest.raises(frontmesh.UsageError, match="gradation"):
        frontmesh.mesh(naca, gradation=-1)

    # A background mesh asking for half the size everywhere: about four times the triangles.
    coarse = frontmesh.mesh(three, size=0.1)
    path = tmp_path / "size.msh"
    lines = ["$MeshFormat", "2.2 0 8", "$EndMeshFormat", "$Nodes", str(len(coarse.points))]
    lines += ["%d %.17g %.17g 0" % (i + 1, x, y) for i, (x, y) in enumerate(coarse.points)]
    lines += ["$EndNodes", "$Elements", str(len(coarse.triangles))]
    lines += ["%d 2 2 0 1 %d %d %d" % (i + 1, a + 1, b + 1, c + 1) for i, (a, b, c) in enumerate(coarse.triangles)]
    lines += ["$EndElements", "$NodeData", "1", '"size"', "1", "0.0", "3", "0", "1", str(len(coarse.points))]
    lines += ["%d 0.05" % (i + 1) for i in range(len(coarse.points))]
    lines += ["$EndNodeData"]
    path.write_text("\n".join(lines) + "\n")
    fine = frontmesh.mesh(three, size="0.1", size_from=path)
    assert 3.0 < len(fine.triangles) / len(coarse.triangles) < 5.0
    with pytest.raises(frontmesh.InputError):
        frontmesh.mesh(three, size_from=tmp_path / "missing.msh")


def test_piece_triangles_keyword():
    naca = naca_path()
    # About 930 triangles: pieces of at least 200 make four; the same mesh on one and two threads.
    one = frontmesh.mesh(naca, piece_triangles=200, threads=1)
    two = frontmesh.mesh(naca, piece_triangles=200, threads=2)
    assert np.array_equal(one.points, two.points) and np.array_equal(one.triangles, two.triangles)
    single = frontmesh.mesh(naca, piece_triangles=0)
    assert not np.array_equal(one.points, single.points)
    assert one.quality()[0].min() > 0.8
    # Below twice the default (200,000) the default is one front.
    assert np.array_equal(frontmesh.mesh(naca).points, single.points)
    with pytest.raises(frontmesh.UsageError, match="piece_triangles"):
        frontmesh.mesh(naca, piece_triangles=-1)


def test_triangulator_keyword():
    naca = naca_path()
    # The default is the front's own triangles; every triangulator gives the same mesh here.
    default = frontmesh.mesh(naca)
    assert np.array_equal(frontmesh.mesh(naca, triangulator="front").triangles, default.triangles)
    in_pieces = frontmesh.mesh(naca, triangulator="front", piece_triangles=200)
    for name in ["incremental", "frontal"]:
        other = frontmesh.mesh(naca, triangulator=name, piece_triangles=200)
        assert np.array_equal(other.points, in_pieces.points), name
        assert np.array_equal(other.triangles, in_pieces.triangles), name
        m = frontmesh.mesh(naca, triangulator=name)
        assert np.array_equal(m.points, default.points) and np.array_equal(m.triangles, default.triangles), name
    with pytest.raises(frontmesh.UsageError, match='use incremental, frontal or front'):
        frontmesh.mesh(naca, triangulator="lo")
