// Cancellation of a solve: the caller's check, polled between sweeps.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace ralign {

// Returns true when the caller no longer wants the answer (a deadline has
// passed, the request was cancelled). An empty check never stops.
using StopCheck = std::function<bool()>;

// Thrown by a solve whose StopCheck returned true; nothing was committed.
// Not an InputError: the input was fine, the caller went away.
struct Cancelled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws Cancelled, saying `where`, when stop is set and returns true.
inline void poll_stop(const StopCheck* stop, const char* where) {
  if (stop && *stop && (*stop)()) throw Cancelled(std::string("cancelled ") + where);
}

}  // namespace ralign
