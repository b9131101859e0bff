// Where a session is in its time windows (ralign.proto, "Time windows and
// iterations"), apart from the states themselves: what session_db stores
// beside the committed state, and what StepResult and GetMesh report.
#pragma once

#include <optional>

namespace ralign::server {

struct WindowState {
  std::optional<long> window;  // W: the greatest window of an accepted step; none when new or reset
  bool closed = false;         // W was closed by a converged iteration
  long committed_window = -1;  // the window of the iteration C came from; -1: the reference mesh
  long commit = 0;             // C's commit number: 0 when new, +1 every time C changes
};

}  // namespace ralign::server
