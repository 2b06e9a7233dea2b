#pragma once
// The constant rotation of an appendage whose slew axes are all held (kinematics.hpp's
// appendageFrame): C = C_i0 S(alpha_0)^T from the held angles and the nominal orientation
// (docs/model.md section 1). It depends on the description alone, so each thread keeps the
// last few: a right-hand side then compares twelve numbers instead of taking three sines,
// three cosines and two matrix products (the same values, bit for bit).
#include <array>

#include "dynamics/vec3.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::dynamics {

/// C = C_i0 S(alpha_0)^T for appendage `a`, every slew axis held.
inline M3<double> heldFrameRotation(const model::Appendage& a) {
  struct Entry {
    std::array<double, 12> key;  ///< the three held angles, then C_i0 column-major
    M3<double> C;
  };
  constexpr int kEntries = 16;
  thread_local std::array<Entry, kEntries> cache;
  thread_local int used = 0, next = 0;
  std::array<double, 12> key;
  for (int k = 0; k < 3; ++k) key[static_cast<size_t>(k)] = a.slew[k].profile.value0;
  for (int k = 0; k < 9; ++k) key[static_cast<size_t>(3 + k)] = a.nominal_orientation.data()[k];
  for (int e = 0; e < used; ++e)
    if (cache[static_cast<size_t>(e)].key == key) return cache[static_cast<size_t>(e)].C;
  const M3<double> S_alpha = bryantMatrix(key[0], key[1], key[2]);
  const M3<double> C = constTimes(a.nominal_orientation, transpose(S_alpha));
  Entry& slot = cache[static_cast<size_t>(next)];
  slot.key = key;
  slot.C = C;
  next = (next + 1) % kEntries;
  if (used < kEntries) ++used;
  return C;
}

}  // namespace dsdsa::dynamics
