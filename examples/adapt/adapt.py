#!/usr/bin/python3
"""Adaptive remeshing with frontmesh and dolfinx: potential flow around the NACA0012.

    examples/adapt/adapt.py [--out out/adapt] [--cycles 3] [--h0 0.15] [--theta 0.5] [--plot]

Problem. Incompressible, irrotational flow past the NACA0012 (chord 1, from (0, 0) to (1, 0)) in the
square [-1, 2]^2, uniform flow U = (cos a, sin a) with angle of attack a = 5 degrees. With the stream
function psi (velocity u = (d psi/dy, -d psi/dx)) the flow is the Laplace problem

    -laplace(psi) = 0 in the fluid,  psi = U x X = y cos a - x sin a on the square,  psi = C on the airfoil.

The square's data say that the flow there is the uniform stream (a wind tunnel of three chords,
not free flight). The airfoil is a streamline, so psi is constant on it, but the constant C is
not given: every C is a valid flow, with circulation Gamma(C). The physical one obeys the Kutta
condition: the flow leaves the sharp trailing edge smoothly, with a finite velocity there. Every
other C puts a singular velocity at the trailing edge (|u| ~ r^(pi/omega - 1), omega = 2 pi minus
the trailing-edge angle, about -0.48). The problem is linear in C, psi = psi0 + C psi1:

    psi0: psi0 = y cos a - x sin a on the square, 0 on the airfoil;   psi1: 0 on the square, 1 on the airfoil.

Two Dirichlet problems, each well posed (symmetric positive definite), solved by dolfinx (P1
Lagrange elements, PETSc LU). The discrete Kutta condition picks the C whose flow is smoothest at
the trailing edge. A wrong C adds the singular term r^0.52 to psi there, which gradient recovery
(below) sees as error. So C minimises the estimated error eta^2 on the triangles around the
trailing-edge node and those whose centroid lies within 0.1 chord of it. eta^2 is quadratic in C
(the recovery is linear), so C = -B(psi0, psi1) / B(psi1, psi1), where B is that error's bilinear
form. C converges with the mesh. Minimising |grad psi|^2 on the node's triangles instead would
force the velocity to zero there. The true velocity near a trailing-edge angle of 16 degrees
falls only like r^0.05, so that variant is biased on every practical mesh: c_l 0.649 at 158,000
triangles, still drifting, against 0.637 at 135,000 with this rule. The circulation is
Gamma = integral of grad psi . grad psi1 over the fluid (Green's formula; psi1 is 1 on the airfoil and
0 on the square), the lift coefficient c_l = -2 Gamma / (|U| chord).

Error indicator (Zienkiewicz-Zhu gradient recovery). grad psi_h is constant on each triangle; the
recovered gradient G is continuous and piecewise linear, its value at a node the area-weighted mean
of the gradients of the triangles around it. eta_K^2 = integral over K of |G - grad psi_h|^2
(exact: for w linear on K with nodal values w_i, that integral is |K|/12 (sum |w_i|^2 + |sum w_i|^2)),
eta = sqrt(sum eta_K^2) estimates the energy-norm error |psi - psi_h|_1.

Size rule (equidistribution). For P1 in 2D, eta_K ~ c_K h_K^p with p = 2 (the gradient error is
O(h) and the triangle's area is O(h^2)). A new mesh of size h(x) has eta_K' = eta_K (h'/h_K)^2 per
new triangle and about (h_K/h')^2 triangles where old triangle K was. Asking for the total error
E = theta * eta (theta < 1) with the same error eta_t in every new triangle gives
E^2 = (number of new triangles) * eta_t^2 = sum_K (eta_K / eta_t) * eta_t^2, so

    eta_t = E^2 / sum_K eta_K,    h_K' = h_K * clamp((eta_t / eta_K)^(1/p), 1/8, 2),  then clamped to [h_min, h_max],

with h_K the mean edge length of K. The clamp keeps one cycle from refining more than 8 times or
coarsening more than 2 times. The size at a node is the geometric mean of h' over the triangles
around it. frontmesh interpolates these node values linearly.

Remeshing. The node sizes go to size<N>.msh, MSH 4.1 with the mesh and a $NodeData view named
"size", and the next mesh is `frontmesh naca0012.geo --size-from size<N>.msh` (the command line
reads the view and interpolates it linearly). With --module (or a frontmesh built before
--size-from existed), the Python module meshes with a size callable instead. The callable
interpolates the same node values: it locates the point in a triangle of the previous
mesh (a grid per triangle-size level, barycentric coordinates), and outside the previous mesh
(inside the airfoil) it takes the nearest boundary node's value. The first mesh is uniform
(--size h0).

Prints a table (cycle, elements, nodes, eta, eta / |psi_h|_1, C, c_l) and writes it to
<out>/results.md. With --plot, each mesh is drawn by frontmesh (--plot, 600x600) to
<out>/cycle<N>.png.
"""
import argparse
import json
import math
import os
import pathlib
import subprocess
import sys
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(HERE.parent / "poisson"))
import poisson  # noqa: E402  (the MSH reader, the Dirichlet solver and the frontmesh runner)

ANGLE_OF_ATTACK = 5.0  # degrees
TRAILING_EDGE = (1.0, 0.0)
CHORD = 1.0
KUTTA_RADIUS = 0.1  # chords: the region around the trailing edge where the Kutta condition looks
P_ORDER = 2  # eta_K ~ h_K^P_ORDER for P1 elements in 2D
MAX_REFINE, MAX_COARSEN = 8.0, 2.0  # per cycle, on h


# --- the mesh as arrays -------------------------------------------------------------------------

def mesh_arrays(mesh):
    """Geometry nodes (N, 2) and triangles (M, 3) of a dolfinx P1 mesh, triangles made CCW."""
    points = np.array(mesh.geometry.x[:, :2], dtype=np.float64)
    triangles = np.array(mesh.geometry.dofmap.array, dtype=np.int64).reshape(-1, 3)
    e1 = points[triangles[:, 1]] - points[triangles[:, 0]]
    e2 = points[triangles[:, 2]] - points[triangles[:, 0]]
    clockwise = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0] < 0
    triangles[clockwise] = triangles[clockwise][:, [0, 2, 1]]
    return points, triangles


def node_values(function, mesh):
    """A P1 function's values at the geometry nodes (the dof and node numberings differ)."""
    dofs = np.asarray(function.function_space.dofmap.list.array).reshape(-1, 3)
    nodes = np.asarray(mesh.geometry.dofmap.array).reshape(-1, 3)
    values = np.empty(mesh.geometry.x.shape[0])
    values[nodes.ravel()] = function.x.array.real[dofs.ravel()]
    return values


def gradients(points, triangles, values):
    """Per triangle: the gradient of the P1 interpolant (M, 2) and the area (M,)."""
    p0, p1, p2 = (points[triangles[:, k]] for k in range(3))
    e1, e2 = p1 - p0, p2 - p0
    det = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    d1 = values[triangles[:, 1]] - values[triangles[:, 0]]
    d2 = values[triangles[:, 2]] - values[triangles[:, 0]]
    # Solve [e1; e2] g = [d1; d2].
    gx = (d1 * e2[:, 1] - d2 * e1[:, 1]) / det
    gy = (e1[:, 0] * d2 - e2[:, 0] * d1) / det
    return np.stack([gx, gy], axis=1), 0.5 * det


def recovered_gradient(triangles, area, grad, node_count):
    """G at the nodes: the area-weighted mean of the gradients of the triangles around each node."""
    weight = np.zeros(node_count)
    total = np.zeros((node_count, 2))
    for k in range(3):
        np.add.at(weight, triangles[:, k], area)
        np.add.at(total, triangles[:, k], area[:, None] * grad)
    return total / weight[:, None]


def recovery_defect(points, triangles, values):
    """(w, area): w (M, 3, 2) = G - grad u_h at the three corners of each triangle (linear in u_h)."""
    grad, area = gradients(points, triangles, values)
    recovered = recovered_gradient(triangles, area, grad, len(points))
    return recovered[triangles] - grad[:, None, :], area


def defect_product(u, v, area):
    """Per triangle, the integral of the product of the linear fields with corner values u and v:
    |K|/12 (sum_i u_i . v_i + (sum_i u_i) . (sum_i v_i))."""
    return area / 12.0 * ((u * v).sum(axis=(1, 2)) + (u.sum(axis=1) * v.sum(axis=1)).sum(axis=1))


def zz_indicator(points, triangles, values):
    """eta_K (M,) of the Zienkiewicz-Zhu estimator, and |u_h|_1."""
    w, area = recovery_defect(points, triangles, values)
    grad, _ = gradients(points, triangles, values)
    eta_k = np.sqrt(np.maximum(defect_product(w, w, area), 0.0))
    return eta_k, math.sqrt(float((area * (grad ** 2).sum(axis=1)).sum()))


def mean_edge_length(points, triangles):
    p = points[triangles]
    return (np.linalg.norm(p[:, 1] - p[:, 0], axis=1) + np.linalg.norm(p[:, 2] - p[:, 1], axis=1)
            + np.linalg.norm(p[:, 0] - p[:, 2], axis=1)) / 3.0


def new_node_sizes(points, triangles, eta_k, theta, h_min, h_max):
    """The equidistribution rule of the module docstring: sizes at the nodes (N,), and eta_t."""
    eta = math.sqrt(float((eta_k ** 2).sum()))
    target_total = theta * eta
    eta_t = target_total ** 2 / float(eta_k.sum())
    ratio = (eta_t / np.maximum(eta_k, 1e-300)) ** (1.0 / P_ORDER)
    ratio = np.clip(ratio, 1.0 / MAX_REFINE, MAX_COARSEN)
    h_new = np.clip(mean_edge_length(points, triangles) * ratio, h_min, h_max)
    log_sum = np.zeros(len(points))
    count = np.zeros(len(points))
    for k in range(3):
        np.add.at(log_sum, triangles[:, k], np.log(h_new))
        np.add.at(count, triangles[:, k], 1.0)
    return np.exp(log_sum / count), eta_t


# --- the size file and its interpolation ---------------------------------------------------------

def write_size_msh(path, points, triangles, sizes, name="size"):
    """MSH 4.1 ASCII: one surface entity with the nodes (1..N) and triangles, and a $NodeData view."""
    n, m = len(points), len(triangles)
    lo, hi = points.min(axis=0), points.max(axis=0)
    lines = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat",
             "$Entities", "0 0 1 0",
             "1 %.17g %.17g 0 %.17g %.17g 0 0 0" % (lo[0], lo[1], hi[0], hi[1]),
             "$EndEntities",
             "$Nodes", "1 %d 1 %d" % (n, n), "2 1 0 %d" % n]
    lines += [str(k) for k in range(1, n + 1)]
    lines += ["%.17g %.17g 0" % (x, y) for x, y in points]
    lines += ["$EndNodes", "$Elements", "1 %d 1 %d" % (m, m), "2 1 2 %d" % m]
    lines += ["%d %d %d %d" % (k + 1, a + 1, b + 1, c + 1) for k, (a, b, c) in enumerate(triangles)]
    lines += ["$EndElements", "$NodeData", "1", '"%s"' % name, "1", "0", "3", "0", "1", str(n)]
    lines += ["%d %.17g" % (k + 1, s) for k, s in enumerate(sizes)]
    lines += ["$EndNodeData"]
    tmp = pathlib.Path(str(path) + ".tmp")
    tmp.write_text("\n".join(lines) + "\n")
    os.replace(tmp, path)


class SizeInterpolator:
    """Linear interpolation of node values on a triangle mesh, vectorised: f(x, y) on arrays.

    Point location by a multi-level grid: a triangle goes to the level whose square cells are at
    least as large as its bounding box (so it touches at most 2 x 2 cells there); a query looks
    at its cell on every level, which has a few triangles each on a mesh of good quality. Points
    in no triangle take the value of the nearest boundary node."""

    def __init__(self, points, triangles, values):
        self.points, self.triangles, self.values = points, triangles, np.asarray(values, dtype=np.float64)
        self.origin = points.min(axis=0)
        self.extent = float((points.max(axis=0) - self.origin).max()) * (1 + 1e-9)
        corners = points[triangles]
        low, high = corners.min(axis=1), corners.max(axis=1)
        width = np.maximum((high - low).max(axis=1), self.extent * 2.0 ** -40)
        level = np.clip(np.floor(np.log2(self.extent / width)).astype(np.int64), 0, 40)
        self.levels = []
        for lv in np.unique(level):
            ids = np.nonzero(level == lv)[0]
            cells = 2 ** int(lv)
            i0, i1 = self._cell(low[ids], cells), self._cell(high[ids], cells)
            keys, tris = [], []
            for dx in (0, 1):
                for dy in (0, 1):
                    cx, cy = i0[:, 0] + dx, i0[:, 1] + dy
                    use = (cx <= i1[:, 0]) & (cy <= i1[:, 1])
                    keys.append(cy[use] * cells + cx[use])
                    tris.append(ids[use])
            keys, tris = np.concatenate(keys), np.concatenate(tris)
            order = np.argsort(keys, kind="stable")
            self.levels.append((cells, keys[order], tris[order]))
        a = corners[:, 0]
        e1, e2 = corners[:, 1] - a, corners[:, 2] - a
        det = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
        # Inverse of the columns [e1 e2]: barycentric (l1, l2) = inverse @ (p - a).
        self.inverse = np.stack([np.stack([e2[:, 1], -e2[:, 0]], 1), np.stack([-e1[:, 1], e1[:, 0]], 1)], 1) / det[:, None, None]
        edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
        unique, counts = np.unique(edges, axis=0, return_counts=True)
        self.boundary_nodes = np.unique(unique[counts == 1])

    def _cell(self, xy, cells):
        index = np.floor((xy - self.origin) / self.extent * cells).astype(np.int64)
        return np.clip(index, 0, cells - 1)

    def __call__(self, x, y):
        x, y = np.broadcast_arrays(np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64))
        query = np.stack([x.ravel(), y.ravel()], axis=1)
        out = np.empty(len(query))
        for start in range(0, len(query), 65536):
            out[start:start + 65536] = self._evaluate(query[start:start + 65536])
        return out.reshape(x.shape)

    def _evaluate(self, query):
        n = len(query)
        best = np.full(n, -np.inf)
        best_triangle = np.zeros(n, dtype=np.int64)
        for cells, keys, tris in self.levels:
            c = self._cell(query, cells)
            key = c[:, 1] * cells + c[:, 0]
            first, last = np.searchsorted(keys, key, "left"), np.searchsorted(keys, key, "right")
            count = last - first
            if count.sum() == 0:
                continue
            owner = np.repeat(np.arange(n), count)
            offset = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
            candidate = tris[np.repeat(first, count) + offset]
            lam = self._barycentric(query[owner], candidate)
            inside = lam.min(axis=1)
            # Keep, per query point, the candidate it is deepest inside.
            order = np.lexsort((-inside, owner))
            owner, candidate, inside = owner[order], candidate[order], inside[order]
            head = np.ones(len(owner), dtype=bool)
            head[1:] = owner[1:] != owner[:-1]
            owner, candidate, inside = owner[head], candidate[head], inside[head]
            better = inside > best[owner]
            best[owner[better]] = inside[better]
            best_triangle[owner[better]] = candidate[better]
        found = best >= -1e-9
        out = np.empty(n)
        if found.any():
            lam = np.clip(self._barycentric(query[found], best_triangle[found]), 0.0, 1.0)
            lam /= lam.sum(axis=1, keepdims=True)
            out[found] = (lam * self.values[self.triangles[best_triangle[found]]]).sum(axis=1)
        lost = np.nonzero(~found)[0]
        for start in range(0, len(lost), 2048):
            part = lost[start:start + 2048]
            d = ((query[part, None, :] - self.points[None, self.boundary_nodes, :]) ** 2).sum(axis=2)
            out[part] = self.values[self.boundary_nodes[d.argmin(axis=1)]]
        return out

    def _barycentric(self, p, t):
        d = p - self.points[self.triangles[t, 0]]
        l1 = self.inverse[t, 0, 0] * d[:, 0] + self.inverse[t, 0, 1] * d[:, 1]
        l2 = self.inverse[t, 1, 0] * d[:, 0] + self.inverse[t, 1, 1] * d[:, 1]
        return np.stack([1.0 - l1 - l2, l1, l2], axis=1)


# --- one cycle -------------------------------------------------------------------------------------

def has_size_from(cli):
    result = subprocess.run([cli, "--help"], capture_output=True, text=True)
    return "--size-from" in result.stdout


def solve_flow(msh):
    """Reads msh into dolfinx and solves the flow; returns a dict of arrays and figures."""
    mesh, _, facet_tags, names = poisson.read_msh(msh)
    airfoil, farfield = names[poisson.AIRFOIL][1], names[poisson.FARFIELD][1]
    a = math.radians(ANGLE_OF_ATTACK)

    def free_stream(x):
        return math.cos(a) * x[1] - math.sin(a) * x[0]

    psi0, _ = poisson.solve_dirichlet(mesh, facet_tags, [(airfoil, 0.0), (farfield, free_stream)])
    psi1, _ = poisson.solve_dirichlet(mesh, facet_tags, [(airfoil, 1.0), (farfield, 0.0)])
    points, triangles = mesh_arrays(mesh)
    v0, v1 = node_values(psi0, mesh), node_values(psi1, mesh)
    g0, area = gradients(points, triangles, v0)
    g1, _ = gradients(points, triangles, v1)

    distance = np.hypot(points[:, 0] - TRAILING_EDGE[0], points[:, 1] - TRAILING_EDGE[1])
    te = int(distance.argmin())
    if distance[te] > 1e-12:
        raise SystemExit("%s: no node at the trailing edge %s" % (msh, TRAILING_EDGE))
    # Kutta condition: the C for which gradient recovery sees the least error near the trailing
    # edge (the triangles at its node and those centred within KUTTA_RADIUS of it).
    centroid = points[triangles].mean(axis=1)
    patch = (triangles == te).any(axis=1) | (
        np.hypot(centroid[:, 0] - TRAILING_EDGE[0], centroid[:, 1] - TRAILING_EDGE[1]) < KUTTA_RADIUS)
    w0, _ = recovery_defect(points, triangles, v0)
    w1, _ = recovery_defect(points, triangles, v1)
    c = -float(defect_product(w0[patch], w1[patch], area[patch]).sum()
               / defect_product(w1[patch], w1[patch], area[patch]).sum())
    psi = v0 + c * v1
    grad = g0 + c * g1
    circulation = float((area * (grad * g1).sum(axis=1)).sum())
    eta_k, energy = zz_indicator(points, triangles, psi)
    return {
        "points": points, "triangles": triangles, "psi": psi, "eta_k": eta_k,
        "eta": math.sqrt(float((eta_k ** 2).sum())), "energy": energy,
        "kutta_constant": c, "circulation": circulation,
        "lift_coefficient": -2.0 * circulation / CHORD,
        "psi_finite": bool(np.isfinite(psi).all()),
    }


def make_mesh(cycle, args, cli, use_cli, previous_size):
    """Meshes cycle `cycle` into <out>/cycle<N>.msh; returns (triangles, nodes, how)."""
    out = pathlib.Path(args.out)
    msh = out / ("cycle%d.msh" % cycle)
    plot = ["--plot", str(out / ("cycle%d.png" % cycle)), "--plot-size", "600x600"] if args.plot else []
    if cycle == 0:
        triangles, nodes = poisson.run_frontmesh(cli, args.geo, msh, "--size", repr(args.h0), *plot)
        return msh, triangles, nodes, "frontmesh --size %g" % args.h0
    size_path, points, triangles_prev, sizes = previous_size
    if use_cli:
        triangles, nodes = poisson.run_frontmesh(cli, args.geo, msh, "--size-from", size_path, *plot)
        return msh, triangles, nodes, "frontmesh --size-from %s" % size_path.name
    import frontmesh  # the Python module: PYTHONPATH=build/release/python

    result = frontmesh.mesh(str(args.geo), size=SizeInterpolator(points, triangles_prev, sizes))
    result.write(str(msh))
    return msh, result.triangle_count, result.node_count, "frontmesh.mesh(size=callable on %s)" % size_path.name


def run(args):
    cli = poisson.find_frontmesh(args.frontmesh)
    poisson.import_dolfinx()
    use_cli = has_size_from(cli) and not args.module
    if not use_cli:
        try:
            import frontmesh  # noqa: F401
        except ImportError:
            sys.path.insert(0, str(REPO / "build" / "release" / "python"))
            import frontmesh  # noqa: F401
        if args.plot:
            print("note: pictures need the command line's --size-from; only cycle0.png is drawn", file=sys.stderr)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows, previous = [], None
    for cycle in range(args.cycles + 1):
        started = time.monotonic()
        msh, triangle_count, node_count, how = make_mesh(cycle, args, cli, use_cli, previous)
        flow = solve_flow(msh)
        if len(flow["triangles"]) != triangle_count:
            raise SystemExit("%s: dolfinx read %d cells, frontmesh made %d" % (msh, len(flow["triangles"]), triangle_count))
        row = {
            "cycle": cycle, "elements": triangle_count, "nodes": node_count, "eta": flow["eta"],
            "relative_eta": flow["eta"] / flow["energy"], "kutta_constant": flow["kutta_constant"],
            "lift_coefficient": flow["lift_coefficient"], "psi_finite": flow["psi_finite"], "mesh": how,
        }
        if cycle < args.cycles:
            sizes, eta_t = new_node_sizes(flow["points"], flow["triangles"], flow["eta_k"], args.theta,
                                          args.h_min, args.h_max)
            size_path = out / ("size%d.msh" % cycle)
            write_size_msh(size_path, flow["points"], flow["triangles"], sizes)
            previous = (size_path, flow["points"], flow["triangles"], sizes)
            row.update({"eta_target_per_element": eta_t, "size_min": float(sizes.min()),
                        "size_max": float(sizes.max()), "size_file": size_path.name})
        row["seconds"] = time.monotonic() - started
        rows.append(row)
        print_row(row, header=(cycle == 0))
    return rows


COLUMNS = ("cycle", "elements", "nodes", "estimated error eta", "eta / norm", "Kutta C", "c_l")


def row_cells(row):
    return ("%d" % row["cycle"], "%d" % row["elements"], "%d" % row["nodes"], "%.4e" % row["eta"],
            "%.4f" % row["relative_eta"], "%.5f" % row["kutta_constant"], "%.4f" % row["lift_coefficient"])


def print_row(row, header):
    if header:
        print("%5s %9s %7s %20s %16s %9s %8s" % COLUMNS)
    print("%5s %9s %7s %20s %16s %9s %8s" % row_cells(row), flush=True)


def display_path(path):
    """`path` relative to the checkout when it is inside it."""
    try:
        return str(pathlib.Path(path).resolve().relative_to(REPO))
    except ValueError:
        return str(path)


def write_results(rows, args, path):
    lines = ["# Adaptive remeshing: potential flow around the NACA0012",
             "",
             "Written by `examples/adapt/adapt.py` (`make adapt-example`): stream function, angle of attack "
             "%g degrees, P1 elements in dolfinx, Zienkiewicz-Zhu estimator, target error theta = %g of "
             "the previous estimate per cycle, first mesh uniform with size %g. See README.md for the method."
             % (ANGLE_OF_ATTACK, args.theta, args.h0),
             "",
             "| " + " | ".join(COLUMNS) + " | mesh made by |",
             "|" + "---:|" * len(COLUMNS) + "---|"]
    for row in rows:
        lines.append("| " + " | ".join(row_cells(row)) + " | `%s` |" % row["mesh"])
    lines += ["", "eta: the Zienkiewicz-Zhu estimate of the error |psi - psi_h|_1; norm: |psi_h|_1 = (integral of "
              "|grad psi_h|^2)^(1/2); C: the stream function on the airfoil (Kutta condition); c_l: lift "
              "coefficient from the circulation.", ""]
    if args.plot:
        pictures = [p for p in ("cycle%d.png" % r["cycle"] for r in rows) if (pathlib.Path(args.out) / p).exists()]
        lines.append("Pictures (frontmesh `--plot`, 600x600) in `%s/`: " % display_path(args.out)
                     + ", ".join("`%s`" % p for p in pictures))
        lines.append("")
    pathlib.Path(path).write_text("\n".join(lines))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--geo", default=str(HERE / "naca0012.geo"))
    parser.add_argument("--out", default=str(REPO / "out" / "adapt"), help="folder of the meshes, sizes and pictures")
    parser.add_argument("--cycles", type=int, default=3, help="remeshing cycles after the first mesh (default 3)")
    parser.add_argument("--h0", type=float, default=0.15, help="size of the first, uniform mesh (default 0.15)")
    parser.add_argument("--theta", type=float, default=0.5, help="target error / current estimate per cycle (default 0.5)")
    parser.add_argument("--h-min", type=float, default=1e-4)
    parser.add_argument("--h-max", type=float, default=0.5)
    parser.add_argument("--plot", action="store_true", help="draw each mesh with frontmesh --plot (600x600)")
    parser.add_argument("--module", action="store_true", help="mesh with the Python module even if --size-from exists")
    parser.add_argument("--frontmesh", help="the frontmesh executable (default: $FRONTMESH_CLI, build/release, PATH)")
    parser.add_argument("--results", help="the table in Markdown (default <out>/results.md)")
    parser.add_argument("--json", help="also write the rows as JSON")
    args = parser.parse_args()
    if not 0 < args.theta < 1:
        parser.error("--theta must be in (0, 1)")
    rows = run(args)
    write_results(rows, args, args.results or pathlib.Path(args.out) / "results.md")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(rows, indent=1) + "\n")
    falling = all(b["eta"] < a["eta"] for a, b in zip(rows, rows[1:]))
    print("estimated error falls at every cycle: %s" % ("yes" if falling else "NO"))
    if not falling or not all(r["psi_finite"] for r in rows):
        sys.exit(1)


if __name__ == "__main__":
    main()
