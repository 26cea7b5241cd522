// predict_pair (pair_events.hpp) for a block of pairs at once, in GCC vector form: the same
// expressions, each lane taking the branch predict_pair would take for it, one square root and
// one division per lane; and the SIMD helpers it and the neighbour-list search use.
#pragma once

#include <immintrin.h>

#include <cstring>

#include "particles/pair_events.hpp"

namespace freecool::particles {

// Pairs per block (neighbour-list searches filter and predict their candidates in blocks).
inline constexpr int pair_lanes = 8;
static_assert(pair_lanes >= 1 && pair_lanes < 32);  // a lane mask in one unsigned
using LaneDoubles = double __attribute__((vector_size(8 * pair_lanes)));
using LaneMask = long long __attribute__((vector_size(8 * pair_lanes)));  // all ones or zero

// Square roots of a GCC vector of doubles, in the widest instructions the build has (each
// lane correctly rounded, as std::sqrt).
template <class V>
inline void vector_sqrt(V& x) {  // in place: a 64-byte vector passed by value changes the ABI
  static_assert(sizeof(V) % 16 == 0);
#if defined(__AVX512F__)
  if constexpr (sizeof(V) % 64 == 0) {
    __m512d part[sizeof(V) / 64];
    std::memcpy(part, &x, sizeof(V));
    // (The masked form: GCC 12 warns about the unmasked one's undefined pass-through.)
    for (auto& v : part) v = _mm512_mask_sqrt_pd(v, __mmask8(0xff), v);
    std::memcpy(&x, part, sizeof(V));
    return;
  }
#endif
#if defined(__AVX__)
  if constexpr (sizeof(V) % 32 == 0) {
    __m256d part[sizeof(V) / 32];
    std::memcpy(part, &x, sizeof(V));
    for (auto& v : part) v = _mm256_sqrt_pd(v);
    std::memcpy(&x, part, sizeof(V));
    return;
  }
#endif
  __m128d part[sizeof(V) / 16];
  std::memcpy(part, &x, sizeof(V));
  for (auto& v : part) v = _mm_sqrt_pd(v);
  std::memcpy(&x, part, sizeof(V));
}

// Bit l set for each lane l of a vector compare's result (lanes of 64 bits, all ones or all
// zeros) in one or two instructions: GCC 12 turns a lane-by-lane loop into an extraction and a
// shift per lane.
template <class M>
inline unsigned lane_bits(const M& m) {
  static_assert(sizeof(M) % 16 == 0 && sizeof(M) <= 64);
  unsigned bits = 0;
#if defined(__AVX512F__)
  if constexpr (sizeof(M) == 64) {
    __m512i v;
    std::memcpy(&v, &m, sizeof v);
    return unsigned(_mm512_test_epi64_mask(v, v));
  }
#endif
#if defined(__AVX__)
  if constexpr (sizeof(M) % 32 == 0) {
    __m256d part[sizeof(M) / 32];
    std::memcpy(part, &m, sizeof(M));
    for (std::size_t k = 0; k < sizeof(M) / 32; ++k)
      bits |= unsigned(_mm256_movemask_pd(part[k])) << (4 * k);
    return bits;
  }
#endif
  __m128d part[sizeof(M) / 16];
  std::memcpy(part, &m, sizeof(M));
  for (std::size_t k = 0; k < sizeof(M) / 16; ++k)
    bits |= unsigned(_mm_movemask_pd(part[k])) << (2 * k);
  return bits;
}

// The predictions of a block: per lane the branch of predict_pair it takes (masks) and, for
// the core, inward and outward branches, the delay predict_pair gives. `scalar` marks the one
// branch left to predict_pair itself: a separating pair that round-off put a hair past the rim.
struct LanePredictions {
  LaneMask core, outward, inward, scalar;
  LaneDoubles delay;
  // Lane l's event (for a lane not marked `scalar`).
  PairPrediction lane(int l) const {
    PairPrediction next;
    if ((core[l] | outward[l] | inward[l]) & 1) {
      next.delay = delay[l];
      next.kind = (core[l] & 1) ? PairEventKind::core
                                : ((outward[l] & 1) ? PairEventKind::step_outward
                                                    : PairEventKind::step_inward);
    }
    return next;
  }
};

// predict_pair(r2[l], approach[l], speed2[l], inside[l] & 1, has_step, width2) for every lane l.
[[gnu::always_inline]] inline LanePredictions predict_pair_lanes(
    const LaneDoubles& r2, const LaneDoubles& approach, const LaneDoubles& speed2,
    const LaneMask& inside, bool has_step, double width2) {
  const LaneDoubles zero{};
  const LaneMask approaching = approach < 0.0;
  const LaneMask moving = speed2 > 0.0;
  const LaneDoubles gap_core = r2 - 1.0;
  const LaneDoubles disc_core = approach * approach - speed2 * gap_core;
  LanePredictions out;
  out.core = moving & (has_step ? inside : ~LaneMask{}) & approaching & (disc_core > 0.0);
  out.outward = out.inward = out.scalar = LaneMask{};
  LaneDoubles argument = disc_core, numerator = gap_core;
  if (has_step) {
    const LaneDoubles room = width2 - r2;
    const LaneDoubles disc_out = approach * approach + speed2 * room;
    const LaneDoubles gap_step = r2 - width2;
    const LaneDoubles disc_in = approach * approach - speed2 * gap_step;
    out.outward = moving & inside & ~out.core;
    out.inward = moving & ~inside & approaching & (disc_in > 0.0);
    out.scalar = out.outward & ~approaching & (room <= 0.0);
    argument = out.core ? disc_core : (out.outward ? (disc_out > 0.0 ? disc_out : zero) : disc_in);
    numerator = out.core ? gap_core : (out.outward ? (approaching ? zero : room) : gap_step);
  }
  argument = argument > 0.0 ? argument : zero;
  LaneDoubles root = argument;
  vector_sqrt(root);
  // core / inward: gap / (-b + root); outward, b >= 0: room / (b + root); outward, b < 0:
  // (-b + root) / v^2.
  const LaneDoubles forward = -approach + root;
  numerator = out.outward & approaching ? forward : numerator;
  const LaneDoubles denominator =
      out.outward ? (approaching ? speed2 : approach + root) : forward;
  LaneDoubles delay = numerator / denominator;
  out.delay = (out.core | out.inward) & (numerator <= 0.0) ? zero : delay;
  return out;
}

}  // namespace freecool::particles
