// The surface document (docs/formats.md), the sibling of the curve
// document (curve_json.hpp) for tetrahedral meshes, and streams of them
// (.jsonl, one document a line):
//
//   {"surfaces": [{"id": "body", "file": "sphere.stl",
//                  "feature_angle": 40, "feature_edges": [[i, j]], "prescribed": [i]},
//                 {"id": "sheet", "vertices": [[x, y, z], ...], "triangles": [[i, j, k], ...]}],
//    "step": 0, "time": 0.0}
//
// A surface is a file (any format read_surface reads; a relative path is
// resolved against the document's folder; id defaults to the file's stem)
// or inline vertices and triangles (id required). feature_angle (degrees,
// 0..180, default 40), feature_edges (pairs of vertex indices joined by an
// edge of the triangulation), prescribed (vertex indices in a triangle),
// step and time are optional; unknown keys are ignored. Vertex indices are
// the file's (STL: merged vertices by first appearance). Every
// triangulation passes check_surface and is oriented by orient_surface.
//
// In a stream, the first frame declares the surfaces (or the caller gives
// the declaration); every later frame gives each declared surface's
// vertices only, by id, with as many vertices as declared:
//
//   {"surfaces": [{"id": "body", "vertices": [[x, y, z], ...]}], "step": 3, "time": 0.3}
//
// and takes its triangles and options from the declaration (a frame that
// repeats them must repeat them unchanged, orientation aside).
#pragma once

#include <string>
#include <vector>

#include "ralign/surface_spec.hpp"

namespace ralign::io {

// Parses and checks a surface document. `base_dir` resolves relative file
// paths (empty: the current folder); `warnings`, when given, receives the
// surface readers' warnings (merged STL corners, reversed triangles, ...)
// and the document's. Throws InputError naming the source, the surface id
// or index, the field and the element index, e.g.
// "bodies.json: surface 'body' vertices[7]: z is not a number"; a JSON
// syntax error gives nlohmann's byte position; a surface file's own errors
// come with their file and line after the surface's name.
SurfaceDocument parse_surface_document(const std::string& json_text, const std::string& source,
                                       const std::string& base_dir = "",
                                       std::vector<std::string>* warnings = nullptr);
// A .json document (files resolved against its folder), or a single
// surface file (.stl, .obj, .off, .msh, .vtk, .vtu) as a document of one
// surface whose id is the file's stem.
SurfaceDocument read_surface_document(const std::string& path,
                                      std::vector<std::string>* warnings = nullptr);

// One document a line, blank lines skipped; errors name "source:line". With
// `declared` null the first frame declares the surfaces.
std::vector<SurfaceDocument> parse_surface_stream(const std::string& text,
                                                  const std::string& source,
                                                  const SurfaceDocument* declared = nullptr,
                                                  const std::string& base_dir = "",
                                                  std::vector<std::string>* warnings = nullptr);
std::vector<SurfaceDocument> read_surface_stream(const std::string& path,
                                                 const SurfaceDocument* declared = nullptr,
                                                 std::vector<std::string>* warnings = nullptr);

// One line of JSON with every field written (surfaces inline), numbers in
// the shortest form that reads back bit-identical, so that
// parse_surface_document(to_json(d)) equals d for every valid document d.
std::string to_json(const SurfaceDocument& doc);
// A stream frame: each surface's id and vertices, step and time.
std::string to_json_frame(const SurfaceDocument& doc);

}  // namespace ralign::io
