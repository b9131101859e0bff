// Exceptions of the core. Each message says what is wrong and where.
#pragma once

#include <stdexcept>
#include <string>

namespace ralign {

// Bad input: a malformed mesh or curve document (CLI exit code 2, gRPC INVALID_ARGUMENT).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct MeshError : InputError {
  using InputError::InputError;
};

struct CurveError : InputError {
  using InputError::InputError;
};

}  // namespace ralign
