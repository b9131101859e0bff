// f^k for the objective's small integer exponent n: by multiplication,
// because std::pow in the objective's innermost loop is a sizeable share of
// a solve with n > 1 (bench/README.md, "The tuning constants").
#pragma once

namespace ralign {

inline double int_power(double f, int k) {
  double r = 1.0;
  for (int i = 0; i < k; ++i) r *= f;
  return r;
}

}  // namespace ralign
