"""The adaptive remeshing example (issue 6 item 5), small: examples/adapt/adapt.py with a coarse
first mesh, three cycles; the estimated error must fall at each cycle. Also the pieces on their
own: the Zienkiewicz-Zhu indicator, the equidistribution rule, the size file (read by gmsh and,
when the command line has it, by frontmesh --size-from) and the numpy interpolator that stands in
for --size-from."""

import json
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "adapt"
sys.path.insert(0, str(EXAMPLE))
import adapt  # noqa: E402

try:
    import frontmesh
except ImportError:
    sys.path.insert(0, str(REPO / "build" / "release" / "python"))
    try:
        import frontmesh
    except ImportError as error:
        pytest.fail(f"cannot import frontmesh ({error}): make python, PYTHONPATH=build/release/python", pytrace=False)

H0, THETA, CYCLES = 0.3, 0.5, 3


@pytest.fixture(scope="module")
def dolfinx_available():
    try:
        import dolfinx  # noqa: F401
        import dolfinx.fem.petsc  # noqa: F401
        import dolfinx.io.gmshio  # noqa: F401
    except ImportError as error:
        pytest.fail(
            f"dolfinx is not importable ({error}): install Debian's python3-dolfinx "
            "(sudo apt-get install python3-dolfinx; scripts/deps.sh test lists it)",
            pytrace=False,
        )


@pytest.fixture(scope="module")
def run(dolfinx_available, cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("adapt")
    rows_path = out / "rows.json"
    result = subprocess.run(
        [sys.executable, str(EXAMPLE / "adapt.py"), "--out", str(out), "--h0", str(H0), "--theta", str(THETA),
         "--cycles", str(CYCLES), "--frontmesh", cli, "--json", str(rows_path)],
        capture_output=True, text=True, timeout=300,
    )
    assert result.returncode == 0, f"adapt.py exited with {result.returncode}:\n{result.stdout}\n{result.stderr}"
    return json.loads(rows_path.read_text()), out, result.stdout


def square_mesh(n):
    """The unit square split into 2 n^2 right triangles (counter-clockwise), by numpy."""
    x, y = np.meshgrid(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1))
    points = np.stack([x.ravel(), y.ravel()], axis=1)
    v = np.arange((n + 1) * (n + 1)).reshape(n + 1, n + 1)
    a, b, c, d = v[:-1, :-1].ravel(), v[:-1, 1:].ravel(), v[1:, 1:].ravel(), v[1:, :-1].ravel()
    return points, np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])


# --- the example, small ---------------------------------------------------------------------------

def test_estimated_error_falls_at_each_cycle(run):
    rows, _, stdout = run
    assert [r["cycle"] for r in rows] == list(range(CYCLES + 1))
    etas = [r["eta"] for r in rows]
    assert all(math.isfinite(e) and e > 0 for e in etas)
    for before, after in zip(etas, etas[1:]):
        assert after < before, etas
    relative = [r["relative_eta"] for r in rows]
    for before, after in zip(relative, relative[1:]):
        assert after < before, relative
    assert all(r["psi_finite"] for r in rows)
    assert "estimated error falls at every cycle: yes" in stdout


def test_meshes_follow_the_size_files(run):
    rows, out, _ = run
    assert rows[0]["mesh"].startswith("frontmesh --size")
    for row in rows[1:]:
        assert "size%d.msh" % (row["cycle"] - 1) in row["mesh"]
    for row in rows[:-1]:
        assert (out / row["size_file"]).exists()
        assert 0 < row["size_min"] < row["size_max"] <= 0.5
    # The final mesh refines near the airfoil: its smallest size is well below the first mesh's.
    assert rows[-2]["size_min"] < H0 / 4


def test_lift_is_plausible(run):
    """Thin-airfoil theory gives c_l = 2 pi sin(5 deg) = 0.55 in free flight; thickness and the
    tunnel walls raise it a little. A wrong circulation (no Kutta condition) is far off."""
    rows, _, _ = run
    assert 0.5 < rows[-1]["lift_coefficient"] < 0.8
    assert rows[-1]["kutta_constant"] < 0


def test_results_table_is_written(run):
    rows, out, _ = run
    text = (out / "results.md").read_text()
    table = [line for line in text.splitlines() if line.startswith("| ") and not line.startswith("| cycle")]
    assert len(table) == len(rows)
    for line, row in zip(table, rows):
        cells = [c.strip() for c in line.strip("|").split("|")]
        assert int(cells[0]) == row["cycle"] and int(cells[1]) == row["elements"] and int(cells[2]) == row["nodes"]
        assert float(cells[3]) == pytest.approx(row["eta"], rel=1e-4)


def test_gmsh_reads_the_size_file(run):
    import gmsh

    rows, out, _ = run
    path = out / rows[0]["size_file"]
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(str(path))
        node_tags, _, _ = gmsh.model.mesh.getNodes()
        views = gmsh.view.getTags()
        assert len(views) == 1
        assert gmsh.option.getString("View[0].Name") == "size"
        kind, tags, data, _, components = gmsh.view.getModelData(views[0], 0)
    finally:
        gmsh.finalize()
    assert kind == "NodeData" and components == 1
    assert len(node_tags) == rows[0]["nodes"]
    assert sorted(int(t) for t in tags) == list(range(1, rows[0]["nodes"] + 1))
    values = np.array([d[0] for d in data])
    assert (values > 0).all()
    assert values.min() == pytest.approx(rows[0]["size_min"]) and values.max() == pytest.approx(rows[0]["size_max"])


def test_frontmesh_size_from_reads_the_size_file(run, cli):
    """With --size-from, the command line meshes from the file: its edges conform to the file's
    sizes as the numpy interpolator (independent code) evaluates them. (The Python module, which
    samples the interpolating callable on its own quadtree, makes about 35 % more triangles of
    the same data: its sampling is conservative, so counts are not compared.)"""
    rows, out, _ = run
    size_path = out / rows[1]["size_file"]
    msh = out / "from_cli.msh"
    triangles_cli, _ = adapt.poisson.run_frontmesh(cli, EXAMPLE / "naca0012.geo", msh, "--size-from", size_path)
    points, triangles, sizes = read_size_msh(size_path)
    interpolate = adapt.SizeInterpolator(points, triangles, sizes)
    mesh_points, mesh_triangles = read_mesh_triangles(msh)
    assert len(mesh_triangles) == triangles_cli
    edges = np.unique(np.sort(np.concatenate(
        [mesh_triangles[:, [0, 1]], mesh_triangles[:, [1, 2]], mesh_triangles[:, [2, 0]]]), axis=1), axis=0)
    a, b = mesh_points[edges[:, 0]], mesh_points[edges[:, 1]]
    middle = 0.5 * (a + b)
    ratio = np.linalg.norm(a - b, axis=1) / np.asarray(interpolate(middle[:, 0], middle[:, 1]))
    in_range = np.mean((ratio >= 1 / math.sqrt(2)) & (ratio <= math.sqrt(2)))
    assert in_range >= 0.95, in_range
    assert 0.9 < ratio.mean() < 1.1, ratio.mean()
    # A missing size file is an input error (exit 2) naming the file.
    missing = subprocess.run([cli, str(EXAMPLE / "naca0012.geo"), "--size-from", str(out / "absent.msh"),
                              "-o", str(out / "never.msh")], capture_output=True, text=True)
    assert missing.returncode == 2 and "absent.msh" in missing.stderr, missing.stderr


def read_mesh_triangles(path):
    """Points (x, y) and triangles (0-based) of an MSH file, read by meshio."""
    import meshio

    mesh = meshio.read(str(path))
    triangles = np.concatenate([c.data for c in mesh.cells if c.type == "triangle"])
    return mesh.points[:, :2], triangles


def read_size_msh(path):
    """Our own small reader of the file write_size_msh writes (one node block, one triangle block)."""
    lines = pathlib.Path(path).read_text().splitlines()
    at = lines.index("$Nodes")
    n = int(lines[at + 1].split()[1])
    points = np.array([[float(v) for v in line.split()[:2]] for line in lines[at + 3 + n: at + 3 + 2 * n]])
    at = lines.index("$Elements")
    m = int(lines[at + 1].split()[1])
    triangles = np.array([[int(v) - 1 for v in line.split()[1:]] for line in lines[at + 3: at + 3 + m]])
    at = lines.index("$NodeData")
    sizes = np.array([float(line.split()[1]) for line in lines[at + 9: at + 9 + n]])
    return points, triangles, sizes


# --- the pieces -----------------------------------------------------------------------------------

def test_zz_indicator_is_zero_for_linear_functions_and_falls_for_quadratics():
    points, triangles = square_mesh(8)
    eta_k, energy = adapt.zz_indicator(points, triangles, 3.0 * points[:, 0] - 2.0 * points[:, 1] + 1.0)
    assert np.abs(eta_k).max() < 1e-12
    assert energy == pytest.approx(math.sqrt(13.0))
    etas = []
    for n in (8, 16, 32):
        points, triangles = square_mesh(n)
        eta_k, _ = adapt.zz_indicator(points, triangles, points[:, 0] ** 2 + 3.0 * points[:, 0] * points[:, 1])
        etas.append(math.sqrt((eta_k ** 2).sum()))
    # The estimate of |u - u_h|_1 for P1 falls like h (boundary nodes recover to first order too).
    for coarse, fine in zip(etas, etas[1:]):
        assert 1.7 < coarse / fine < 2.3, etas


def test_recovery_defect_integral_is_exact():
    """defect_product integrates products of linear fields exactly: compare with a 3-point rule
    at the edge midpoints (exact for quadratics)."""
    rng = np.random.default_rng(7)
    points, triangles = square_mesh(3)
    u = rng.normal(size=(len(triangles), 3, 2))
    v = rng.normal(size=(len(triangles), 3, 2))
    area = np.full(len(triangles), 1.0 / 18.0)
    mid = lambda w: np.stack([(w[:, 0] + w[:, 1]) / 2, (w[:, 1] + w[:, 2]) / 2, (w[:, 2] + w[:, 0]) / 2], 1)
    expected = area / 3.0 * (mid(u) * mid(v)).sum(axis=(1, 2))
    assert np.allclose(adapt.defect_product(u, v, area), expected, rtol=1e-13, atol=1e-15)


def test_equidistributed_error_refines_by_theta_everywhere():
    """When every triangle has the same error, halving the total error (theta = 0.5) asks for
    h * 0.5 everywhere: eta_t = theta^2 eta_K, ratio = (eta_t / eta_K)^(1/2) = theta."""
    points, triangles = square_mesh(10)
    eta_k = np.full(len(triangles), 0.01)
    sizes, eta_t = adapt.new_node_sizes(points, triangles, eta_k, 0.5, 1e-6, 10.0)
    assert eta_t == pytest.approx(0.25 * 0.01)
    h = adapt.mean_edge_length(points, triangles)[0]
    assert np.allclose(sizes, 0.5 * h)


def test_size_rule_refines_where_the_error_is_and_is_clamped():
    points, triangles = square_mesh(10)
    eta_k = np.full(len(triangles), 1e-3)
    eta_k[0] = 1.0  # one triangle with a large error
    sizes, _ = adapt.new_node_sizes(points, triangles, eta_k, 0.5, 1e-6, 10.0)
    h = adapt.mean_edge_length(points, triangles)[0]
    corner = triangles[0]
    assert sizes[corner].max() < sizes.max()
    assert sizes.min() >= h / adapt.MAX_REFINE * (1 - 1e-12)
    assert sizes.max() <= h * adapt.MAX_COARSEN * (1 + 1e-12)
    sizes, _ = adapt.new_node_sizes(points, triangles, eta_k, 0.5, 0.05, 0.11)
    assert sizes.min() >= 0.05 * (1 - 1e-12) and sizes.max() <= 0.11 * (1 + 1e-12)


def test_interpolator_is_exact_for_linear_data_and_keeps_shapes():
    mesh = frontmesh.mesh(str(EXAMPLE / "naca0012.geo"), size="0.02 + 0.2*sqrt((x-1)^2 + y^2)")
    points, triangles = np.asarray(mesh.points), np.asarray(mesh.triangles).astype(np.int64)
    values = 1.0 + 0.25 * points[:, 0] - 0.5 * points[:, 1]
    f = adapt.SizeInterpolator(points, triangles, values)
    rng = np.random.default_rng(3)
    # Centroids and random barycentric points of every triangle: inside the mesh.
    lam = rng.dirichlet([1.0, 1.0, 1.0], size=len(triangles))
    inside = (lam[:, :, None] * points[triangles]).sum(axis=1)
    got = f(inside[:, 0], inside[:, 1])
    assert np.allclose(got, 1.0 + 0.25 * inside[:, 0] - 0.5 * inside[:, 1], rtol=0, atol=1e-12)
    # Nodes, shapes (2-D arrays, scalars broadcast).
    assert np.allclose(f(points[:, 0], points[:, 1]), values, atol=1e-12)
    grid = f(np.linspace(-1, 2, 12).reshape(3, 4), 1.5)
    assert grid.shape == (3, 4)
    # Inside the airfoil (no triangle): the nearest boundary node's value.
    hole = np.array([[0.3, 0.0], [0.5, 0.01], [0.05, 0.0]])
    boundary = np.unique(np.asarray(mesh.boundary_edges))
    nearest = boundary[((points[boundary][None, :, :] - hole[:, None, :]) ** 2).sum(axis=2).argmin(axis=1)]
    assert np.array_equal(f(hole[:, 0], hole[:, 1]), values[nearest])


def test_size_file_round_trip(tmp_path):
    points, triangles = square_mesh(4)
    sizes = 0.1 + points[:, 0] * 0.01
    path = tmp_path / "size.msh"
    adapt.write_size_msh(path, points, triangles, sizes)
    p, t, s = read_size_msh(path)
    assert np.array_equal(p, points) and np.array_equal(t, triangles) and np.array_equal(s, sizes)
    assert not list(tmp_path.glob("*.tmp"))


def test_the_example_geo_is_what_make_geo_writes(tmp_path):
    out = tmp_path / "naca0012.geo"
    subprocess.run([sys.executable, str(EXAMPLE / "make_geo.py"), "--out", str(out)], check=True, capture_output=True)
    assert out.read_text() == (EXAMPLE / "naca0012.geo").read_text()
    assert "lc" not in out.read_text() and "Field" not in out.read_text()
