#include "sweep/study/sampling.h"

#include <algorithm>
#include <numeric>
#include <span>
#include <stdexcept>

namespace sssp::sweep {
namespace {

// One row of new-joe-kuo-6.21201: degree s of the primitive polynomial, its
// coefficients a (inner bits), and the initial direction numbers m_1..m_s.
struct DirectionRow {
  int s;
  std::uint32_t a;
  std::uint32_t m[6];
};

constexpr DirectionRow kJoeKuo[SobolSequence::kMaxDimensions - 1] = {
    {1, 0, {1}},                     // dimension 2
    {2, 1, {1, 3}},                  // 3
    {3, 1, {1, 3, 1}},               // 4
    {3, 2, {1, 1, 1}},               // 5
    {4, 1, {1, 1, 3, 3}},            // 6
    {4, 4, {1, 3, 5, 13}},           // 7
    {5, 2, {1, 1, 5, 5, 17}},        // 8
    {5, 4, {1, 1, 5, 5, 5}},         // 9
    {5, 7, {1, 1, 7, 11, 19}},       // 10
    {5, 11, {1, 1, 5, 1, 1}},        // 11
    {5, 13, {1, 1, 1, 3, 11}},       // 12
    {5, 14, {1, 3, 5, 5, 31}},       // 13
    {6, 1, {1, 3, 3, 9, 7, 49}},     // 14
    {6, 13, {1, 1, 1, 15, 21, 21}},  // 15
    {6, 16, {1, 3, 1, 13, 27, 49}},  // 16
};

}  // namespace

std::uint64_t SplitMix64::Next() {
  std::uint64_t z = (state_ += kGamma);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64::NextBelow(std::uint64_t n) {
  // Rejects the top partial block of 2^64 so that every residue is equally likely.
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n + 1) % n;
  std::uint64_t x = Next();
  while (x > limit) x = Next();
  return x % n;
}

SobolSequence::SobolSequence(int dimensions) {
  if (dimensions < 1 || dimensions > kMaxDimensions) {
    throw std::invalid_argument("SobolSequence: 1 to 16 dimensions");
  }
  directions_.assign(dimensions, std::vector<std::uint32_t>(kBits));
  for (int k = 0; k < kBits; ++k) directions_[0][k] = std::uint32_t{1} << (kBits - 1 - k);
  for (int d = 1; d < dimensions; ++d) {
    const DirectionRow& row = kJoeKuo[d - 1];
    std::vector<std::uint32_t>& v = directions_[d];
    for (int k = 0; k < row.s; ++k) v[k] = row.m[k] << (kBits - 1 - k);
    for (int k = row.s; k < kBits; ++k) {
      v[k] = v[k - row.s] ^ (v[k - row.s] >> row.s);
      for (int j = 1; j < row.s; ++j) {
        if ((row.a >> (row.s - 1 - j)) & 1u) v[k] ^= v[k - j];
      }
    }
  }
}

std::vector<std::uint32_t> SobolSequence::PointBits(std::uint32_t index) const {
  const std::uint32_t gray = index ^ (index >> 1);
  std::vector<std::uint32_t> x(directions_.size(), 0);
  for (int k = 0; k < kBits; ++k) {
    if (!((gray >> k) & 1u)) continue;
    for (size_t d = 0; d < directions_.size(); ++d) x[d] ^= directions_[d][k];
  }
  return x;
}

std::vector<double> SobolSequence::Point(std::uint32_t index,
                                         const std::vector<std::uint32_t>& shift) const {
  std::vector<std::uint32_t> bits = PointBits(index);
  std::vector<double> u(bits.size());
  for (size_t d = 0; d < bits.size(); ++d) {
    const std::uint32_t x = shift.empty() ? bits[d] : bits[d] ^ shift[d];
    u[d] = static_cast<double>(x) * 0x1.0p-32;
  }
  return u;
}

std::vector<std::uint32_t> SobolShift(int dimensions, std::uint64_t seed) {
  std::vector<std::uint32_t> shift(dimensions, 0);
  if (seed == 0) return shift;
  SplitMix64 rng(seed);
  for (std::uint32_t& s : shift) s = static_cast<std::uint32_t>(rng.Next() >> 32);
  return shift;
}

SaltelliDesign::SaltelliDesign(int samples, int dimensions, std::uint64_t seed)
    : samples_(samples),
      dimensions_(dimensions),
      sobol_(dimensions >= 1 && 2 * dimensions <= SobolSequence::kMaxDimensions
                 ? 2 * dimensions
                 : throw std::invalid_argument("SaltelliDesign: 1 to 8 variables")),
      shift_(2 * dimensions) {
  SplitMix64 rng(seed);
  for (std::uint32_t& s : shift_) s = static_cast<std::uint32_t>(rng.Next() >> 32);
}

SaltelliRow SaltelliDesign::Row(std::int64_t index) const {
  const int group = dimensions_ + 2;
  const int j = static_cast<int>(index / group);
  const int within = static_cast<int>(index % group);
  const std::vector<double> u = sobol_.Point(static_cast<std::uint32_t>(j) + 1, shift_);
  SaltelliRow row;
  row.sample = j;
  if (within == 1) {
    row.matrix = SaltelliRow::Matrix::kB;
    row.unit.assign(u.begin() + dimensions_, u.end());
    return row;
  }
  row.unit.assign(u.begin(), u.begin() + dimensions_);
  if (within >= 2) {
    row.matrix = SaltelliRow::Matrix::kAB;
    row.variable = within - 2;
    row.unit[row.variable] = u[dimensions_ + row.variable];
  }
  return row;
}

std::vector<SaltelliRow> SaltelliRows(int samples, int dimensions, std::uint64_t seed) {
  const SaltelliDesign design(samples, dimensions, seed);
  std::vector<SaltelliRow> rows;
  rows.reserve(static_cast<size_t>(design.size()));
  for (std::int64_t r = 0; r < design.size(); ++r) rows.push_back(design.Row(r));
  return rows;
}

LatinHypercubeDesign::LatinHypercubeDesign(int samples, int dimensions, std::uint64_t seed)
    : samples_(samples) {
  if (samples < 0 || dimensions < 0 ||
      static_cast<std::uint64_t>(samples) * static_cast<std::uint64_t>(dimensions) > kMaxStrata) {
    throw std::invalid_argument("LatinHypercubeDesign: more than kMaxStrata samples x dimensions");
  }
  strata_.resize(static_cast<size_t>(samples) * static_cast<size_t>(dimensions));
  jitter_state_.resize(static_cast<size_t>(dimensions));
  // The same draws, in the same order, as the design has always made: per
  // dimension its Fisher-Yates shuffle, then one jitter per sample (skipped
  // here, drawn again by Unit).
  SplitMix64 rng(seed);
  for (int d = 0; d < dimensions; ++d) {
    const auto strata = std::span(strata_).subspan(static_cast<size_t>(d) * samples, samples);
    std::iota(strata.begin(), strata.end(), std::uint32_t{0});
    for (int i = samples - 1; i > 0; --i) {
      std::swap(strata[i], strata[rng.NextBelow(static_cast<std::uint64_t>(i) + 1)]);
    }
    jitter_state_[d] = rng.state();
    rng = SplitMix64(rng.state() + static_cast<std::uint64_t>(samples) * SplitMix64::kGamma);
  }
}

double LatinHypercubeDesign::Unit(int sample, int dimension) const {
  SplitMix64 jitter(jitter_state_[dimension] +
                    static_cast<std::uint64_t>(sample) * SplitMix64::kGamma);
  const std::uint32_t stratum = strata_[static_cast<size_t>(dimension) * samples_ + sample];
  return (static_cast<int>(stratum) + jitter.NextUnit()) / samples_;
}

std::vector<std::vector<double>> LatinHypercube(int samples, int dimensions, std::uint64_t seed) {
  const LatinHypercubeDesign design(samples, dimensions, seed);
  std::vector<std::vector<double>> points(samples, std::vector<double>(dimensions));
  for (int i = 0; i < samples; ++i) {
    for (int d = 0; d < dimensions; ++d) points[i][d] = design.Unit(i, d);
  }
  return points;
}

}  // namespace sssp::sweep
