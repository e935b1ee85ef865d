// Space-filling samples on the unit cube for the sampling designs: Sobol
// points (Gray-code order, direction numbers of Joe & Kuo 2008) with a random
// digital shift, and Latin hypercube samples. Both depend only on their
// arguments: the same seed gives the same points on any machine (no
// implementation-defined <random> distributions are used).
#pragma once

#include <cstdint>
#include <vector>

namespace sssp::sweep {

/// SplitMix64 (Steele, Lea & Flood 2014): a small portable generator whose
/// stream is fixed by its seed.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next();
  /// The state: SplitMix64(state()) continues this stream from here, and
  /// SplitMix64(state() + k * kGamma) skips its next k outputs.
  std::uint64_t state() const { return state_; }
  static constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ull;
  /// Uniform on [0, 1) with 53 random bits.
  double NextUnit() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// Uniform on {0, ..., n-1} (n >= 1), without modulo bias.
  std::uint64_t NextBelow(std::uint64_t n);

 private:
  std::uint64_t state_;
};

/// The Sobol sequence in up to kMaxDimensions dimensions.
///
/// Dimension 1 is the van der Corput sequence in base 2; dimensions 2-16 use
/// the primitive polynomials and initial direction numbers m_k of Joe & Kuo,
/// "Constructing Sobol sequences with better two-dimensional projections",
/// SIAM J. Sci. Comput. 30 (2008) 2635-2654 (file new-joe-kuo-6.21201). The
/// direction numbers v_k = m_k / 2^k follow the recurrence
///   m_k = 2 a_1 m_{k-1} ^ 4 a_2 m_{k-2} ^ ... ^ 2^s m_{k-s} ^ m_{k-s},
/// and point i is the XOR of v_k over the set bits k of the Gray code
/// i ^ (i >> 1), in 32-bit fixed point (Antonov & Saleev 1979).
class SobolSequence {
 public:
  static constexpr int kMaxDimensions = 16;
  static constexpr int kBits = 32;

  /// dimensions in [1, kMaxDimensions].
  explicit SobolSequence(int dimensions);
  int dimensions() const { return static_cast<int>(directions_.size()); }

  /// The 32-bit fixed-point coordinates of point `index` (point 0 is the origin).
  std::vector<std::uint32_t> PointBits(std::uint32_t index) const;
  /// Point `index` on [0, 1)^d, each coordinate XOR-ed with `shift[d]` first
  /// (a random digital shift keeps the net properties; empty: no shift).
  std::vector<double> Point(std::uint32_t index,
                            const std::vector<std::uint32_t>& shift = {}) const;

 private:
  std::vector<std::vector<std::uint32_t>> directions_;  ///< [dimension][bit]
};

/// The digital shift of every dimension for a seed: 0 for seed 0 (the plain
/// sequence), else SplitMix64(seed) draws.
std::vector<std::uint32_t> SobolShift(int dimensions, std::uint64_t seed);

/// The rows of a Saltelli design (Saltelli et al. 2010, section 3): two
/// independent samples A and B of N points, and for every variable i the
/// matrix A_B^i, A with its column i taken from B. Both A and B come from one
/// Sobol sequence of 2d dimensions, point j+1 for row j (the origin, point 0,
/// is skipped): A_j is coordinates 1..d, B_j is coordinates d+1..2d, after a
/// digital shift drawn from SplitMix64(seed) for every seed, 0 included (the
/// unshifted sequence has points whose coordinates are all equal, e.g. point
/// 1 is (1/2, ..., 1/2), which would make A_j = B_j). Rows are grouped by j: A_j, B_j, A_B^1_j, ...,
/// A_B^d_j, so N (d + 2) rows in all. dimensions in [1, kMaxDimensions / 2].
struct SaltelliRow {
  enum class Matrix { kA, kB, kAB };
  Matrix matrix = Matrix::kA;
  int sample = 0;                ///< j, in [0, N)
  int variable = -1;             ///< i for kAB
  std::vector<double> unit;      ///< the point on [0, 1)^d
};

/// The rows of a Saltelli design one at a time: row r is computed when asked
/// for, from one Sobol point, so a design of millions of rows holds nothing
/// per row. Row r of SaltelliDesign(N, d, seed) is SaltelliRows(N, d, seed)[r].
class SaltelliDesign {
 public:
  /// dimensions in [1, kMaxDimensions / 2]; throws std::invalid_argument otherwise.
  SaltelliDesign(int samples, int dimensions, std::uint64_t seed);
  std::int64_t size() const { return static_cast<std::int64_t>(samples_) * (dimensions_ + 2); }
  SaltelliRow Row(std::int64_t index) const;

 private:
  int samples_ = 0;
  int dimensions_ = 0;
  SobolSequence sobol_;
  std::vector<std::uint32_t> shift_;
};
std::vector<SaltelliRow> SaltelliRows(int samples, int dimensions, std::uint64_t seed);

/// A Latin hypercube of `samples` points in `dimensions` dimensions: in each
/// dimension every stratum [k/n, (k+1)/n) holds exactly one point, placed
/// uniformly inside it; strata are paired by independent Fisher-Yates
/// permutations. Only the permutations are kept (4 bytes per sample and
/// dimension); a coordinate's place inside its stratum is drawn again when
/// asked for, from where the generator stood after that dimension's
/// permutation (SplitMix64 can jump: its k-th output is a function of k).
class LatinHypercubeDesign {
 public:
  /// The most samples x dimensions a design may have: its permutations take
  /// 4 bytes each, so this bounds them at 100 MB (docs/sweep.md, "Limits").
  static constexpr std::uint64_t kMaxStrata = 25'000'000;

  /// samples x dimensions <= kMaxStrata; throws std::invalid_argument otherwise.
  LatinHypercubeDesign(int samples, int dimensions, std::uint64_t seed);
  int samples() const { return samples_; }
  /// Coordinate `dimension` of point `sample`, on [0, 1).
  double Unit(int sample, int dimension) const;

 private:
  int samples_ = 0;
  std::vector<std::uint32_t> strata_;        ///< [dimension * samples + sample]
  std::vector<std::uint64_t> jitter_state_;  ///< per dimension: the generator before its jitters
};

/// Every point of LatinHypercubeDesign(samples, dimensions, seed), as
/// result[i][d] (for tests and small designs).
std::vector<std::vector<double>> LatinHypercube(int samples, int dimensions, std::uint64_t seed);

}  // namespace sssp::sweep
