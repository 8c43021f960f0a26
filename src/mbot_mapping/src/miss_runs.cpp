#include "miss_runs.h"

namespace mbot_mapping {
namespace detail {

namespace {
// *c = lut[*c]: lut[(uint8_t) v] is the saturated update of the value v (one table load per
// cell, no clamp).
inline void applyLut(int8_t* c, const int8_t* lut) { *c = lut[static_cast<uint8_t>(*c)]; }

// All ones when `use` is non-zero, else zero.
inline uintptr_t maskIf(long use) { return static_cast<uintptr_t>(0) - static_cast<uintptr_t>(use != 0); }

// `cell` when the mask is all ones, else the scratch byte: selected by a mask, not a branch
// (the beam lengths, hence their remainders, are random).
inline int8_t* cellOrScratch(uintptr_t cell, uintptr_t mask, int8_t* scratch) {
  const uintptr_t s = reinterpret_cast<uintptr_t>(scratch);
  return reinterpret_cast<int8_t*>(s + ((cell - s) & mask));
}

// The misses of `count` consecutive steps of a line, every cell inside the grid, four cells
// per iteration; the last count % 4 as two and one more, each pointed at the scratch byte
// when absent. `at(d)` is the address of the cell d steps after the current one; `advance(d)`
// moves the current cell by d steps. Distinct cells: their order within a beam is free.
template <typename At, typename Advance>
inline void missCells(long count, const int8_t* lut, int8_t* scratch, At at, Advance advance) {
  for (long k = count >> 2; k != 0; --k) {
    applyLut(reinterpret_cast<int8_t*>(at(0)), lut);
    applyLut(reinterpret_cast<int8_t*>(at(1)), lut);
    applyLut(reinterpret_cast<int8_t*>(at(2)), lut);
    applyLut(reinterpret_cast<int8_t*>(at(3)), lut);
    advance(4);
  }
  const uintptr_t two = maskIf(count & 2), one = maskIf(count & 1);
  applyLut(cellOrScratch(at(0), two, scratch), lut);
  applyLut(cellOrScratch(at(1), two, scratch), lut);
  const uintptr_t c = at(0), c2 = at(2);
  applyLut(cellOrScratch(c + ((c2 - c) & two), one, scratch), lut);
}

}  // namespace

void missYMajor(int8_t* cells, uint64_t z, uint64_t step, long count, const int8_t* lut, int8_t* scratch,
                bool portable) {
  const uintptr_t base = reinterpret_cast<uintptr_t>(cells);
#if defined(__x86_64__) && defined(__GNUC__) && !defined(MBOT_MAPPING_NO_ASM)
  // The same four-cell loop as missCells, written out: a compiler tuned for generic x86-64
  // spends an extra add per cell on the address instead of [base + index] addressing.
  long k = portable ? 0 : count >> 2;
  if (k != 0) {
    const uint64_t s2 = 2 * step, s3 = 3 * step, s4 = 4 * step;
    uint64_t t0, t1, v0, v1;
    asm volatile(
        "1:\n\t"
        "mov %[z], %[t0]\n\t"
        "lea (%[z],%[s1]), %[t1]\n\t"
        "shr $32, %[t0]\n\t"
        "shr $32, %[t1]\n\t"
        "movzbl (%[base],%[t0]), %k[v0]\n\t"
        "movzbl (%[base],%[t1]), %k[v1]\n\t"
        "movzbl (%[lut],%[v0]), %k[v0]\n\t"
        "movb %b[v0], (%[base],%[t0])\n\t"
        "movzbl (%[lut],%[v1]), %k[v1]\n\t"
        "movb %b[v1], (%[base],%[t1])\n\t"
        "lea (%[z],%[s2]), %[t0]\n\t"
        "lea (%[z],%[s3]), %[t1]\n\t"
        "shr $32, %[t0]\n\t"
        "shr $32, %[t1]\n\t"
        "movzbl (%[base],%[t0]), %k[v0]\n\t"
        "movzbl (%[base],%[t1]), %k[v1]\n\t"
        "movzbl (%[lut],%[v0]), %k[v0]\n\t"
        "movb %b[v0], (%[base],%[t0])\n\t"
        "movzbl (%[lut],%[v1]), %k[v1]\n\t"
        "movb %b[v1], (%[base],%[t1])\n\t"
        "add %[s4], %[z]\n\t"
        "dec %[k]\n\t"
        "jnz 1b\n\t"
        : [z] "+r"(z), [k] "+r"(k), [t0] "=&r"(t0), [t1] "=&r"(t1), [v0] "=&r"(v0), [v1] "=&r"(v1)
        : [s1] "r"(step), [s2] "r"(s2), [s3] "r"(s3), [s4] "r"(s4), [base] "r"(base), [lut] "r"(lut)
        : "cc", "memory");
  }
  if (!portable) count &= 3;
#else
  (void)portable;
#endif
  const uint64_t steps[4] = {0, step, 2 * step, 3 * step};
  missCells(
      count, lut, scratch, [&](int d) { return base + static_cast<uintptr_t>((z + steps[d]) >> 32); },
      [&](int d) { z += d == 4 ? 4 * step : steps[d]; });
}

namespace {
template <long kMajor>
inline void missXMajorDir(int8_t* cells, long first, uint64_t acc, uint64_t slope, long minor, long count,
                          const int8_t* lut, int8_t* scratch, bool portable) {
  // Addresses as integers (wrapping): the minor-offset-0 cell may be outside the grid.
  uintptr_t q = reinterpret_cast<uintptr_t>(cells) + static_cast<uintptr_t>(first);
#if defined(__x86_64__) && defined(__GNUC__) && !defined(MBOT_MAPPING_NO_ASM)
  // As in missYMajor: [q + offset + d] addressing written out, four cells per iteration.
  long k = portable ? 0 : count >> 2;
  if (k != 0) {
    const uint64_t s2 = 2 * slope, s3 = 3 * slope, s4 = 4 * slope;
    uint64_t t0, t1, v0, v1;
    asm volatile(
        "1:\n\t"
        "mov %[acc], %[t0]\n\t"
        "lea (%[acc],%[s1]), %[t1]\n\t"
        "shr $32, %[t0]\n\t"
        "shr $32, %[t1]\n\t"
        "imul %[minor], %[t0]\n\t"
        "imul %[minor], %[t1]\n\t"
        "movzbl (%[q],%[t0]), %k[v0]\n\t"
        "movzbl %c[d1](%[q],%[t1]), %k[v1]\n\t"
        "movzbl (%[lut],%[v0]), %k[v0]\n\t"
        "movb %b[v0], (%[q],%[t0])\n\t"
        "movzbl (%[lut],%[v1]), %k[v1]\n\t"
        "movb %b[v1], %c[d1](%[q],%[t1])\n\t"
        "lea (%[acc],%[s2]), %[t0]\n\t"
        "lea (%[acc],%[s3]), %[t1]\n\t"
        "shr $32, %[t0]\n\t"
        "shr $32, %[t1]\n\t"
        "imul %[minor], %[t0]\n\t"
        "imul %[minor], %[t1]\n\t"
        "movzbl %c[d2](%[q],%[t0]), %k[v0]\n\t"
        "movzbl %c[d3](%[q],%[t1]), %k[v1]\n\t"
        "movzbl (%[lut],%[v0]), %k[v0]\n\t"
        "movb %b[v0], %c[d2](%[q],%[t0])\n\t"
        "movzbl (%[lut],%[v1]), %k[v1]\n\t"
        "movb %b[v1], %c[d3](%[q],%[t1])\n\t"
        "add %[s4], %[acc]\n\t"
        "add %[d4], %[q]\n\t"
        "dec %[k]\n\t"
        "jnz 1b\n\t"
        : [acc] "+r"(acc), [q] "+r"(q), [k] "+r"(k), [t0] "=&r"(t0), [t1] "=&r"(t1), [v0] "=&r"(v0), [v1] "=&r"(v1)
        : [s1] "r"(slope), [s2] "r"(s2), [s3] "r"(s3), [s4] "r"(s4), [minor] "r"(minor), [lut] "r"(lut),
          [d1] "i"(kMajor), [d2] "i"(2 * kMajor), [d3] "i"(3 * kMajor), [d4] "i"(4 * kMajor)
        : "cc", "memory");
  }
  if (!portable) count &= 3;
#else
  (void)portable;
#endif
  const uint64_t slopes[4] = {0, slope, 2 * slope, 3 * slope};
  missCells(
      count, lut, scratch,
      [&](int d) {
        return q + static_cast<uintptr_t>(d * kMajor) +
               static_cast<uintptr_t>(static_cast<long>((acc + slopes[d]) >> 32) * minor);
      },
      [&](int d) {
        acc += d == 4 ? 4 * slope : slopes[d];
        q += static_cast<uintptr_t>(d * kMajor);
      });
}
}  // namespace

void missXMajor(int direction, int8_t* cells, long first, uint64_t acc, uint64_t slope, long minor, long count,
                const int8_t* lut, int8_t* scratch, bool portable) {
  if (direction > 0) {
    missXMajorDir<1>(cells, first, acc, slope, minor, count, lut, scratch, portable);
  } else {
    missXMajorDir<-1>(cells, first, acc, slope, minor, count, lut, scratch, portable);
  }
}

bool haveAsmMissLoops() {
#if defined(__x86_64__) && defined(__GNUC__) && !defined(MBOT_MAPPING_NO_ASM)
  return true;
#else
  return false;
#endif
}

}  // namespace detail
}  // namespace mbot_mapping
