// What each fuzz target does with one input, apart from libFuzzer, so that
// the regular test suite can replay the corpora (test_replay.cpp) and a
// crash found by fuzzing stays a test.
//
// A body returns normally for an input that is refused the way bad input
// must be (InputError, or a gRPC INVALID_ARGUMENT / RESOURCE_EXHAUSTED
// status) and for one that is accepted and behaves. Anything else escapes
// as an exception or stops the program (a sanitizer finding, or require()
// below): a bug.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "ralign/io/mesh_io.hpp"

namespace ralign::fuzz {

// A property an accepted input broke.
struct PropertyFailure : std::logic_error {
  using std::logic_error::logic_error;
};

// The mesh readers: parse; when accepted, the text written back in the same
// format reads back as the same mesh, with its extras as the same mesh,
// the same re-oriented triangles and other elements, and a small circle
// inside the mesh is aligned (see align_check).
void mesh_input(io::MeshFormat format, std::string_view bytes);
// The tetrahedral MSH reader (4.1 and 2.2): parse; when accepted, written
// back (with its extras and without) it reads back bit-identical, with the
// same re-oriented tetrahedra and other elements, and stays valid.
void volume_msh_input(std::string_view bytes);
// STL (ASCII or binary): parse; when accepted, the surface passes
// check_surface, is oriented (orient_surface changes nothing), and written
// as OBJ reads back bit-identical.
void stl_input(std::string_view bytes);
// The surface document and its stream: parse (documents naming a file are
// not followed: the fuzzer must not read the disk); when accepted, to_json
// (and to_json_frame on the declaration) reads back equal.
void surface_document_input(std::string_view bytes);
void surface_stream_input(std::string_view bytes);
// The curve document: parse; when accepted, to_json reads back equal, and
// the curves are aligned on a grid that covers them.
void curve_document_input(std::string_view bytes);
// The .jsonl stream: parse; when accepted, each frame reads back equal, and
// the first frames are tracked (warm-started) on a grid that covers them.
void curve_stream_input(std::string_view bytes);
// The server's handlers (tests/fuzz/server_body.cpp): a CreateSessionRequest
// and Align requests decoded from the bytes.
void server_request_input(std::string_view bytes);

// The bodies by name: msh41, msh22, vtk, vtu, obj, off, curve_json,
// curve_stream, volume_msh, stl, surface_json, surface_stream,
// server_request (the corpus folders are named so). Throws
// std::invalid_argument for an unknown name.
void run_body(const std::string& name, std::string_view bytes);

}  // namespace ralign::fuzz
