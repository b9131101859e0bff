#!/usr/bin/python3
"""What Gmsh's own reader finds in a mesh file, as JSON, for the tests that
check ralign's MSH output with it (python3-gmsh):

  gmsh_dump.py MESH.msh OUT.json

OUT.json: {"groups": [{"dim", "tag", "name", "entities"}],
           "elements": [{"dim", "entity", "type", "tags", "nodes"}],
           "nodes": {"tag": [x, y, z]}}
(elements by entity and type as Gmsh holds them; node tags in each
element's order). Exit 77 when the gmsh module is missing (a skip).
"""
import json
import sys

try:
    import gmsh
except ImportError:
    print("skipped: no gmsh module (Debian: python3-gmsh; run with /usr/bin/python3)")
    sys.exit(77)


def dump(path):
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    groups = []
    for dim, tag in gmsh.model.getPhysicalGroups():
        groups.append({"dim": dim, "tag": tag, "name": gmsh.model.getPhysicalName(dim, tag),
                       "entities": sorted(int(e) for e in
                                          gmsh.model.getEntitiesForPhysicalGroup(dim, tag))})
    elements = []
    for dim, entity in gmsh.model.getEntities():
        types, tags, nodes = gmsh.model.mesh.getElements(dim, entity)
        for t, e, n in zip(types, tags, nodes):
            elements.append({"dim": dim, "entity": entity, "type": int(t),
                             "tags": [int(x) for x in e], "nodes": [int(x) for x in n]})
    tags, coords, _ = gmsh.model.mesh.getNodes()
    nodes = {str(int(t)): [float(c) for c in coords[3 * i:3 * i + 3]] for i, t in enumerate(tags)}
    gmsh.finalize()
    return {"groups": groups, "elements": elements, "nodes": nodes}


if __name__ == "__main__":
    with open(sys.argv[2], "w") as out:
        json.dump(dump(sys.argv[1]), out)
