// What a store holds of a session's committed state C, and what the next
// commit writes: C as the change from the stored C (the nodes that moved,
// state_codec.hpp), until the changes add up to half a state, then C whole.
// Both stores (session_db.hpp, pg_store.hpp) write what this decides, so a
// commit costs about what it changes and a load reads at most 1.5 states.
//
// encode_commit is the one place that turns a commit into bytes: from the
// changes the core's steps made (StateChange), so a commit costs what it
// moved, not a scan of the mesh.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "ralign/alignment_state.hpp"

namespace ralign::server {

// A session's stored C: a state or the reference (none), and the changes
// stored over it.
struct StoredRecord {
  bool has_state = false;
  long commit = -1;              // the last commit saved, whole or as a change
  long next_change = 0;          // the next change's sequence number
  std::size_t state_bytes = 0;   // of the stored state
  std::size_t change_bytes = 0;  // of its changes, summed
};

// One commit's write.
struct CommitWrite {
  bool as_change = false;  // bytes is a state change over the stored C, else C whole
  bool has_state = false;  // whole: false when C is the reference state (no bytes)
  std::string bytes;
};

// `committed` is the new C (nullptr: the reference); `changes` lead from
// the C the store holds (commit `stored_commit`) to it. A change only when
// the record holds that very commit and the changes stay under half a state.
CommitWrite encode_commit(const StoredRecord& now, const AlignmentState* committed,
                          const std::vector<const StateChange*>& changes, long stored_commit);
// The record once `write` is stored as commit `commit`.
void record_commit(StoredRecord& record, const CommitWrite& write, long commit);

}  // namespace ralign::server
