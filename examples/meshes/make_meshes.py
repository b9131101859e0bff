#!/usr/bin/python3
"""The meshes of ralign's own cases, made with Gmsh (python3-gmsh):

  turek_hron.msh  the Turek-Hron FSI benchmark's channel (below);
  square.msh      the unit square, unstructured (Frontal-Delaunay, h = 0.025),
                  for the curve-junction cases (T, X, Y).

The Turek-Hron channel:
Turek & Hron (2006): a channel 2.5 x 0.41, a rigid cylinder of radius 0.05
at (0.2, 0.2) -- a hole in the mesh -- and an elastic flag 0.35 x 0.02
attached to the cylinder's downstream side (root at x = 0.2 + sqrt(0.05^2 -
0.01^2), tip at x = 0.6, y from 0.19 to 0.21). The mesh covers the channel
and the flag: the flag's outline is an interior curve that ralign aligns the
mesh to at every step. Frontal-Delaunay, graded: finest on the cylinder and
over the band the flag sweeps as it bends (tip deflection up to +-0.1),
coarser downstream.

Usage: make_meshes.py OUT_DIR   (writes both; the repository keeps them, so
tests and the demo need no Gmsh; Gmsh 4.8 of Debian 12 made the ones here)
"""
import os
import argparse

import gmsh


def turek_hron(out, scale=1.0):
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.add("turek_hron")
    occ = gmsh.model.occ
    channel = occ.addRectangle(0, 0, 0, 2.5, 0.41)
    cylinder = occ.addDisk(0.2, 0.2, 0, 0.05, 0.05)
    domain, _ = occ.cut([(2, channel)], [(2, cylinder)])
    occ.synchronize()

    # Fine (h_min) on the cylinder and in the box the flag sweeps, growing
    # to h_max a distance away.
    h_min, h_max = 0.005 * scale, 0.036 * scale
    field = gmsh.model.mesh.field
    box = field.add("Box")
    field.setNumber(box, "VIn", h_min)
    field.setNumber(box, "VOut", h_max)
    field.setNumber(box, "XMin", 0.2)
    field.setNumber(box, "XMax", 0.66)
    field.setNumber(box, "YMin", 0.08)
    field.setNumber(box, "YMax", 0.32)
    field.setNumber(box, "Thickness", 0.25)
    circle_curves = [c for _, c in gmsh.model.getBoundary(domain, oriented=False)
                     if gmsh.model.getType(1, c) == "Circle"]
    dist = field.add("Distance")
    field.setNumbers(dist, "CurvesList", circle_curves)
    field.setNumber(dist, "NumPointsPerCurve", 200)
    near = field.add("Threshold")
    field.setNumber(near, "InField", dist)
    field.setNumber(near, "SizeMin", h_min)
    field.setNumber(near, "SizeMax", h_max)
    field.setNumber(near, "DistMin", 0.01)
    field.setNumber(near, "DistMax", 0.3)
    both = field.add("Min")
    field.setNumbers(both, "FieldsList", [box, near])
    field.setAsBackgroundMesh(both)
    gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
    gmsh.option.setNumber("Mesh.Algorithm", 6)  # Frontal-Delaunay
    gmsh.option.setNumber("Mesh.RandomSeed", 1)
    gmsh.model.mesh.generate(2)
    gmsh.model.mesh.optimize("Laplace2D")
    gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
    gmsh.option.setNumber("Mesh.SaveAll", 0)
    gmsh.model.addPhysicalGroup(2, [d for _, d in domain], 1)
    gmsh.write(out)
    gmsh.finalize()


def square(out, h=0.025):
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.add("square")
    s = gmsh.model.occ.addRectangle(0, 0, 0, 1, 1)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMin", h)
    gmsh.option.setNumber("Mesh.MeshSizeMax", h)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    gmsh.option.setNumber("Mesh.RandomSeed", 1)
    gmsh.model.mesh.generate(2)
    gmsh.model.mesh.optimize("Laplace2D")
    gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
    gmsh.model.addPhysicalGroup(2, [s], 1)
    gmsh.write(out)
    gmsh.finalize()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out_dir")
    args = ap.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    turek_hron(os.path.join(args.out_dir, "turek_hron.msh"))
    square(os.path.join(args.out_dir, "square.msh"))


if __name__ == "__main__":
    main()
