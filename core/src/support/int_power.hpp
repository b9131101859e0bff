// f^k for the objective's small integer exponent n: by multiplication, as
// std::pow was an eighth of the global phase's time and of a local phase
// with n > 1.
#pragma once

namespace ralign {

inline double int_power(double f, int k) {
  double r = 1.0;
  for (int i = 0; i < k; ++i) r *= f;
  return r;
}

}  // namespace ralign
