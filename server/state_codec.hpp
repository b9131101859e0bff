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

// A step's change (the core's StateChange, made over a state of
// num_nodes nodes and num_triangles triangle qualities), so that a commit
// stores what it moved rather than the whole mesh: its nodes, triangles
// and the state's small parts (curves, summary). Applied to the state it
// was made over, it gives the new state bit for bit. Not for a change that
// replaces every quality (can_encode_change): that state is stored whole.
bool can_encode_change(const StateChange& change, std::size_t num_nodes, std::size_t num_triangles);
std::string encode_state_change(const StateChange& change, std::size_t num_nodes,
                                std::size_t num_triangles);
// Throws CodecError, leaving `state` as it was, when the change is damaged
// or made for a state of other sizes.
void apply_state_change(AlignmentState& state, std::string_view change);

std::string encode_mesh(const Mesh& mesh);
Mesh decode_mesh(std::string_view bytes);

std::string encode_options(const AlignOptions& options);
AlignOptions decode_options(std::string_view bytes);

}  // namespace ralign::server
