#!/usr/bin/python3
"""Tagged Gmsh meshes as a solver's case has them, for the io tests
(tests/io/test_gmsh_reads_output.cpp) and the round trip through
`ralign align` (tests/e2e/test_tagged_mesh_output.cpp):

  tagged_channel.msh     MSH 4.1: a channel 2 x 1 with a cylinder hole of
                         radius 0.15 at (0.6, 0.5); physical curves inlet,
                         outlet, walls (top and bottom), cylinder, the
                         physical surface fluid (5 names) and an unnamed
                         physical point (tag 10) at the origin: boundary
                         line and point elements with their tags.
  tagged_channel_22.msh  the same mesh as MSH 2.2.
  tagged_cube.msh        MSH 4.1: the unit cube in tetrahedra; physical
                         surfaces bottom, top, sides (the four others), the
                         physical volume solid: boundary triangles.

Usage: make_tagged_meshes.py OUT_DIR (the repository keeps the files, made
with Gmsh 4.8 of Debian 12, so the tests need no Gmsh to read them; the
test that reads our output with Gmsh needs python3-gmsh).
"""
import os
import sys

import gmsh


def channel(out_dir):
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.add("tagged_channel")
    occ = gmsh.model.occ
    box = occ.addRectangle(0, 0, 0, 2, 1)
    hole = occ.addDisk(0.6, 0.5, 0, 0.15, 0.15)
    domain, _ = occ.cut([(2, box)], [(2, hole)])
    occ.synchronize()
    curves = [c for _, c in gmsh.model.getBoundary(domain, oriented=False)]
    groups = {"inlet": [], "outlet": [], "walls": [], "cylinder": []}
    for c in curves:
        x0, y0, _, x1, y1, _ = gmsh.model.getBoundingBox(1, c)
        if x1 < 1e-6:
            groups["inlet"].append(c)
        elif x0 > 2 - 1e-6:
            groups["outlet"].append(c)
        elif y1 < 1e-6 or y0 > 1 - 1e-6:
            groups["walls"].append(c)
        else:
            groups["cylinder"].append(c)
    for tag, (name, members) in enumerate(groups.items(), start=1):
        gmsh.model.setPhysicalName(1, gmsh.model.addPhysicalGroup(1, members, tag), name)
    gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, [domain[0][1]], 5), "fluid")
    origin = [p for _, p in gmsh.model.getEntities(0)
              if max(abs(v) for v in gmsh.model.getValue(0, p, [])) < 1e-9]
    gmsh.model.addPhysicalGroup(0, origin, 10)  # unnamed, as solvers' files often have
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.1)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    gmsh.model.mesh.generate(2)
    gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
    gmsh.write(os.path.join(out_dir, "tagged_channel.msh"))
    gmsh.option.setNumber("Mesh.MshFileVersion", 2.2)
    gmsh.write(os.path.join(out_dir, "tagged_channel_22.msh"))
    gmsh.finalize()


def cube(out_dir):
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.add("tagged_cube")
    occ = gmsh.model.occ
    volume = occ.addBox(0, 0, 0, 1, 1, 1)
    occ.synchronize()
    faces = {"bottom": [], "top": [], "sides": []}
    for _, s in gmsh.model.getBoundary([(3, volume)], oriented=False):
        _, _, z0, _, _, z1 = gmsh.model.getBoundingBox(2, s)
        faces["bottom" if z1 < 1e-6 else "top" if z0 > 1 - 1e-6 else "sides"].append(s)
    for tag, (name, members) in enumerate(faces.items(), start=1):
        gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, members, tag), name)
    gmsh.model.setPhysicalName(3, gmsh.model.addPhysicalGroup(3, [volume], 4), "solid")
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.3)
    gmsh.model.mesh.generate(3)
    gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
    gmsh.write(os.path.join(out_dir, "tagged_cube.msh"))
    gmsh.finalize()


if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    channel(out)
    cube(out)
