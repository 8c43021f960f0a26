// The inner loops of scan insertion (internal to mbot_mapping_core): the misses along one
// beam's raster line, every cell inside the grid. Each cell c becomes lut[(uint8_t) *c].
// Four cells per iteration; the last count % 4 without a branch (absent cells are pointed at
// `scratch`). On x86-64 with GCC-compatible compilers the four-cell loop is inline assembly
// (baseline x86-64 instructions only; -DMBOT_MAPPING_NO_ASM turns it off); `portable` forces the
// C++ loop everywhere (tests).
#pragma once

#include <cstdint>

namespace mbot_mapping {
namespace detail {

/// A y-major line (minor step +-1): `z` holds the first cell's index * 2^32 + its 32.32
/// minor-offset accumulator (for minor step -1: (index + 1) * 2^32 + ~accumulator, since
/// -floor(a / 2^32) = floor(~a / 2^32) + 1), so the high word of z is the cell index; `step`
/// advances both axes by one cell. Updates `count` cells.
void missYMajor(int8_t* cells, uint64_t z, uint64_t step, long count, const int8_t* lut, int8_t* scratch,
                bool portable = false);

/// An x-major line going +x (`direction` 1) or -x (-1): cell k is
/// cells + first + k * direction + (acc_k >> 32) * minor with acc_k = acc + k * slope.
void missXMajor(int direction, int8_t* cells, long first, uint64_t acc, uint64_t slope, long minor, long count,
                const int8_t* lut, int8_t* scratch, bool portable = false);

/// True when the assembly loops are compiled in.
bool haveAsmMissLoops();

}  // namespace detail
}  // namespace mbot_mapping
