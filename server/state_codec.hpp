// The byte encodings of what ralign-server stores (session_db.hpp): a
// session's committed AlignmentState, its reference Mesh and its
// AlignOptions.
//
// Every number is copied as its bytes (doubles bit for bit, so a restored
// state continues exactly as the lost one would have), in the machine's
// byte order, after a tag naming the record and its format version. Every
// field is written by name (structured bindings): a field added to one of
// these structs stops this file from compiling until it is encoded too,
// and tests/server/test_state_codec.cpp compares a round trip bit for bit.
// Decoding checks sizes and enum values and throws CodecError naming the
// record and the field.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "ralign/alignment_state.hpp"
#include "ralign/mesh.hpp"
#include "ralign/options.hpp"

namespace ralign::server {

// A stored record cannot be read (truncated, another format version, a
// value out of range).
struct CodecError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string encode_state(const AlignmentState& state);
AlignmentState decode_state(std::string_view bytes);

// What changed from one state to the next, so that a commit stores what it
// moved rather than the whole mesh: the nodes whose position, role or
// place differ, the triangles whose quality differs, and the state's small
// parts (curves, summary) whole. Applied to `from`, it gives `to` bit for
// bit. Only between states of the same sizes (can_encode_change).
bool can_encode_change(const AlignmentState& from, const AlignmentState& to);
std::string encode_state_change(const AlignmentState& from, const AlignmentState& to);
// Throws CodecError, leaving `state` as it was, when the change is damaged
// or made for a state of other sizes.
void apply_state_change(AlignmentState& state, std::string_view change);

std::string encode_mesh(const Mesh& mesh);
Mesh decode_mesh(std::string_view bytes);

std::string encode_options(const AlignOptions& options);
AlignOptions decode_options(std::string_view bytes);

}  // namespace ralign::server
