// Set bits of the 16-bit masks that SSE2 byte comparisons give (_mm_movemask_epi8). On the
// x86-64 baseline, which has no popcnt instruction, __builtin_popcount is a library call; this
// is a few shifts and adds, inlined in the scanning loops (fields.cpp, long_attributes.cpp).
#pragma once

namespace x3d::detail {

inline unsigned countBits16(unsigned x) {
  x = x - ((x >> 1) & 0x5555u);
  x = (x & 0x3333u) + ((x >> 2) & 0x3333u);
  x = (x + (x >> 4)) & 0x0F0Fu;
  return (x + (x >> 8)) & 0x1Fu;
}

}  // namespace x3d::detail
