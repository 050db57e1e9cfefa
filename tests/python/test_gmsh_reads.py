"""Debian's gmsh (python3-gmsh) opens every MSH variant we write; its node and element counts
and physical groups match ours (the command line's summary and our Triangle files)."""

import gmsh
import numpy as np
import pytest

import helpers


def gmsh_read(path):
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.logger.start()
        gmsh.open(str(path))
        tags, coordinates, _ = gmsh.model.mesh.getNodes()
        types, element_tags, element_nodes = gmsh.model.mesh.getElements()
        groups = gmsh.model.getPhysicalGroups()
        names = {g: gmsh.model.getPhysicalName(*g) for g in groups}
        members = {g: sorted(int(e) for e in gmsh.model.getEntitiesForPhysicalGroup(*g)) for g in groups}
        group_lines = {}
        for dim, tag in groups:
            if dim == 1:
                total = 0
                for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
                    _, entity_elements, _ = gmsh.model.mesh.getElements(1, int(entity))
                    total += sum(len(t) for t in entity_elements)
                group_lines[int(tag)] = total
        log = gmsh.logger.get()
        gmsh.logger.stop()
    finally:
        gmsh.finalize()
    return {
        "tags": np.asarray(tags, dtype=np.int64),
        "xyz": np.asarray(coordinates).reshape(-1, 3),
        "elements": {
            int(t): (np.asarray(e, dtype=np.int64), np.asarray(n, dtype=np.int64))
            for t, e, n in zip(types, element_tags, element_nodes)
        },
        "groups": sorted((int(d), int(t)) for d, t in groups),
        "names": names,
        "members": members,
        "group_lines": group_lines,
        "log": log,
    }


@pytest.mark.parametrize("case", ["plain", "groups"])
@pytest.mark.parametrize("variant", [helpers.variant_param(v) for v in helpers.MSH_VARIANTS])
def test_gmsh_opens_and_counts_match(outputs, case, variant):
    path, counts = outputs.get(case, variant)
    ours = helpers.read_triangle(outputs.get(case, "triangle")[0])
    g = gmsh_read(path)
    assert not [line for line in g["log"] if line.startswith(("Warning", "Error"))], g["log"]

    # Nodes: tags exactly 1..N with our coordinates.
    order = np.argsort(g["tags"])
    assert (g["tags"][order] == np.arange(1, counts["nodes"] + 1)).all()
    assert np.array_equal(g["xyz"][order][:, :2], ours["points"])
    assert (g["xyz"][:, 2] == 0).all()

    # Elements: our triangles, our boundary lines, geometry points only without groups.
    triangles_tags, triangle_nodes = g["elements"][2]
    assert len(triangles_tags) == counts["triangles"] == len(ours["triangles"])
    assert np.array_equal(triangle_nodes.reshape(-1, 3), ours["triangles"] + 1)
    line_tags, line_nodes = g["elements"][1]
    assert len(line_tags) == len(ours["segments"])
    assert {tuple(p) for p in line_nodes.reshape(-1, 2)} == {tuple(s + 1) for s in ours["segments"]}
    if case == "plain":
        assert len(g["elements"][15][0]) == 6  # the curve end points of the NACA model
    else:
        assert 15 not in g["elements"]  # no Physical Point: Gmsh's convention writes none
    all_tags = np.sort(np.concatenate([e for e, _ in g["elements"].values()]))
    assert np.array_equal(all_tags, np.arange(1, len(all_tags) + 1)), "element tags are not 1..E"

    # Physical groups with their names, entities and line counts.
    if case == "plain":
        assert g["groups"] == []
    else:
        assert g["groups"] == sorted((d, t) for d, t, _, _ in helpers.NACA_GROUPS)
        for dim, tag, name, entities in helpers.NACA_GROUPS:
            assert g["names"][(dim, tag)] == name
            assert g["members"][(dim, tag)] == entities
        for tag in (10, 11):
            assert g["group_lines"][tag] == int((ours["segment_markers"] == tag).sum())


def test_threshold_example_has_about_gmshs_triangle_count(cli, tmp_path):
    """examples/threshold.geo (Distance + Threshold fields): frontmesh's triangle count is within
    10% of the count Debian's Gmsh makes of the same file in this run (docs/sizing.md)."""
    geo = helpers.REPO / "examples" / "threshold.geo"
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(str(geo))
        gmsh.model.mesh.generate(2)
        _, tags, _ = gmsh.model.mesh.getElements(2)
        gmsh_triangles = sum(len(t) for t in tags)
    finally:
        gmsh.finalize()
    result = helpers.run_cli(cli, geo, "-o", tmp_path / "threshold.msh")
    ours, _ = helpers.summary_counts(result.stderr)
    assert gmsh_triangles > 1000
    assert 0.9 * gmsh_triangles < ours < 1.1 * gmsh_triangles, (ours, gmsh_triangles)
