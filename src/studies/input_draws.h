// Drawing the uncertain inputs of a study sample (docs/measured-data.md "Uncertainty",
// docs/reconstruction.md): each input's marginal is uniform within its range or a normal truncated
// to it; correlated inputs share a Gaussian copula (z = L n with L the Cholesky factor of the
// correlation matrix, u = Phi(z), each input the inverse of its marginal CDF at u). Uniforms come
// from the top 53 bits of std::mt19937_64, normals from Box-Muller on two such uniforms, so a draw
// is the same on every standard library; with no normal and no correlation the draws are the
// uniform draws the reconstruction always made (bit-identical results).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "core/scenario.h"
#include "studies/uncertain_inputs.h"

namespace sideswipe::studies {

/// Most samples one study draws (docs/input-bounds.md): a million spring runs take about ten
/// minutes on two cores; a larger study goes to Dask (examples/monte_carlo_dask.py).
inline constexpr int kMaxStudySamples = 1000000;

/// Throws InputError naming --samples unless 1 <= `samples` <= kMaxStudySamples.
void RequireSampleCount(long long samples);

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix.
std::uint64_t SplitMix64(std::uint64_t x);

/// The stream of sample `index` of a study seeded with `seed` (the same for any thread count).
std::mt19937_64 SampleStream(std::uint64_t seed, std::uint64_t index);

/// Uniform in [0, 1) from the top 53 bits.
double Uniform01(std::mt19937_64& rng);

/// Standard normal from two uniforms (Box-Muller, the cosine branch).
double StandardNormal(std::mt19937_64& rng);

/// Standard normal CDF Phi and its inverse (Acklam's rational start and one Halley step on erfc:
/// Phi^-1(Phi(z)) within 1e-9 (1 + |z|) of z for z from -8 to 4; above that the rounding of p
/// near 1 limits it).
double NormalCdf(double z);
double NormalQuantile(double p);

/// Draws the inputs of one sample.
class InputSampler {
 public:
  /// `inputs` and the scene's `values` [SI] in order; `correlations` by input path. Throws
  /// InputError naming the correlation when one of its inputs is not among `inputs` (a model that
  /// does not have it) or the matrix over the drawn inputs is not positive definite.
  InputSampler(const std::vector<StudyInput>& inputs, const std::vector<double>& values,
               const std::vector<core::UncertainCorrelation>& correlations,
               const std::string& model_name);

  /// One draw of every input [SI], in order.
  std::vector<double> Draw(std::mt19937_64& rng) const;

  /// The lowest and highest value input `i` may take [SI].
  double Low(std::size_t i) const;
  double High(std::size_t i) const;

 private:
  /// Input `i` at marginal CDF value `u` in [0, 1).
  double Quantile(std::size_t i, double u) const;

  std::vector<StudyInput> inputs_;
  std::vector<double> values_;
  std::vector<std::size_t> correlated_;  ///< Inputs in the copula, in order.
  std::vector<double> cholesky_;         ///< Lower factor, row-major, correlated_ squared.
};

}  // namespace sideswipe::studies
