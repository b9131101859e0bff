// Counts taken from ratios of lengths (samples per element size, rings per
// move) made ints safely.
#pragma once

namespace ralign {

// x as an int within [lo, hi]; NaN gives lo. A plain cast of a ratio is
// undefined behaviour once it passes INT_MAX, and a curve ten billion
// element sizes long (a valid document on a unit mesh) makes one that large.
inline int clamped_int(double x, int lo, int hi) {
  if (!(x > lo)) return lo;
  if (x >= hi) return hi;
  return static_cast<int>(x);
}

}  // namespace ralign
