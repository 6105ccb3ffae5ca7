/* -*- c++ -*- ----------------------------------------------------------
   sdpd-melt: counter-based random numbers (Philox4x32-10, Salmon et al., SC'11).

   The random numbers of a pair are a pure function of (seed, timestep, smaller tag,
   larger tag, block): the same on any number of MPI ranks or threads and with newton on
   or off, and nothing needs to be stored in restart files.
------------------------------------------------------------------------- */

#ifndef SDPD_MELT_RANDOM_H
#define SDPD_MELT_RANDOM_H

#include <cmath>
#include <cstdint>

namespace SDPDMelt {

struct Philox4x32 {
  uint32_t v[4];
};

inline void philox_round(uint32_t ctr[4], const uint32_t key[2])
{
  const uint64_t p0 = uint64_t(0xD2511F53u) * ctr[0];
  const uint64_t p1 = uint64_t(0xCD9E8D57u) * ctr[2];
  const uint32_t hi0 = uint32_t(p0 >> 32), lo0 = uint32_t(p0);
  const uint32_t hi1 = uint32_t(p1 >> 32), lo1 = uint32_t(p1);
  const uint32_t c1 = ctr[1], c3 = ctr[3];
  ctr[0] = hi1 ^ c1 ^ key[0];
  ctr[1] = lo1;
  ctr[2] = hi0 ^ c3 ^ key[1];
  ctr[3] = lo0;
}

// Philox4x32 with 10 rounds.
inline Philox4x32 philox4x32_10(const uint32_t counter[4], const uint32_t key_in[2])
{
  uint32_t ctr[4] = {counter[0], counter[1], counter[2], counter[3]};
  uint32_t key[2] = {key_in[0], key_in[1]};
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      key[0] += 0x9E3779B9u;
      key[1] += 0xBB67AE85u;
    }
    philox_round(ctr, key);
  }
  return {{ctr[0], ctr[1], ctr[2], ctr[3]}};
}

// Uniform in the open interval (0, 1).
inline double uint32_to_open_unit(uint32_t x) { return (double(x) + 0.5) * 2.3283064365386963e-10; }

// Four standard normal numbers from one Philox block (Box-Muller).
inline void philox_gaussian4(const uint32_t counter[4], const uint32_t key[2], double g[4])
{
  const Philox4x32 r = philox4x32_10(counter, key);
  for (int k = 0; k < 2; ++k) {
    const double rad = std::sqrt(-2.0 * std::log(uint32_to_open_unit(r.v[2 * k])));
    const double phi = 2.0 * 3.14159265358979323846 * uint32_to_open_unit(r.v[2 * k + 1]);
    g[2 * k] = rad * std::cos(phi);
    g[2 * k + 1] = rad * std::sin(phi);
  }
}

// 4 * nblock standard normal numbers for the pair (tag_a, tag_b) at this timestep; symmetric in
// the two tags.  64-bit tags and timesteps keep all their bits.
inline void pair_gaussians(uint32_t seed, int64_t step, int64_t tag_a, int64_t tag_b, int nblock,
                           double *g)
{
  const uint64_t lo = uint64_t(tag_a < tag_b ? tag_a : tag_b);
  const uint64_t hi = uint64_t(tag_a < tag_b ? tag_b : tag_a);
  const uint64_t ustep = uint64_t(step);
  const uint32_t counter[4] = {uint32_t(lo), uint32_t(hi), uint32_t(ustep), uint32_t(ustep >> 32)};
  // The high tag bits (zero unless tags exceed 2^32) go into the key beside the block number.
  const uint32_t tag_hi_bits = uint32_t(lo >> 32) * 0x9E3779B9u ^ uint32_t(hi >> 32);
  for (int b = 0; b < nblock; ++b) {
    const uint32_t key[2] = {seed, (tag_hi_bits << 4) ^ uint32_t(b)};
    philox_gaussian4(counter, key, g + 4 * b);
  }
}

}    // namespace SDPDMelt

#endif
