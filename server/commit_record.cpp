#include "commit_record.hpp"

#include "state_codec.hpp"

namespace ralign::server {

namespace {

// The changes stored over a state add up to at most this share of its size.
constexpr std::size_t kChangeShare = 2;  // one half

}  // namespace

CommitWrite encode_commit(const StoredRecord& now, const AlignmentState* committed,
                          const std::vector<const StateChange*>& changes, long stored_commit) {
  CommitWrite w;
  if (committed && !changes.empty() && now.has_state && now.commit == stored_commit) {
    StateChange change = *changes.front();
    for (std::size_t i = 1; i < changes.size(); ++i)
      change = combine(std::move(change), *changes[i]);
    const std::size_t nv = committed->positions.size(), nt = committed->triangle_quality.size();
    if (can_encode_change(change, nv, nt)) {
      w.bytes = encode_state_change(change, nv, nt);
      if (now.change_bytes + w.bytes.size() <= now.state_bytes / kChangeShare) {
        w.as_change = w.has_state = true;
        return w;
      }
    }
  }
  w.has_state = committed != nullptr;
  w.bytes = committed ? encode_state(*committed) : std::string();
  return w;
}

void record_commit(StoredRecord& record, const CommitWrite& write, long commit) {
  if (write.as_change) {
    record.commit = commit;
    ++record.next_change;
    record.change_bytes += write.bytes.size();
  } else {
    record = StoredRecord{write.has_state, commit, 0, write.bytes.size(), 0};
  }
}

}  // namespace ralign::server
