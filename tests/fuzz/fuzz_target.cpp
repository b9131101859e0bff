// A libFuzzer entry point; RALIGN_FUZZ_BODY names the body (fuzz_bodies.hpp).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "fuzz_bodies.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ralign::fuzz::run_body(RALIGN_FUZZ_BODY,
                           std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const std::exception& e) {
    // An exception other than a refusal of bad input, or a broken property:
    // abort, so that libFuzzer keeps the input as a crash.
    std::fprintf(stderr, "fuzz body %s: %s\n", RALIGN_FUZZ_BODY, e.what());
    std::abort();
  }
  return 0;
}
