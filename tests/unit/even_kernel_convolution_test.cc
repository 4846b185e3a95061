// Products with an even kernel on a grid by FFT
// (particles/even_kernel_convolution.h), against the direct double sum
// sum_d K(|i_c - i_d|, |j_c - j_d|) x_d they stand for. The zero-padded
// FFT is exact arithmetic up to round-off: on a few hundred cells its error
// is a few 1e-16 of the result's scale, so 1e-12 is a bound no wrapped
// offset (an error of order one) could pass.
#include "particles/even_kernel_convolution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using floe::particles::EvenKernelConvolution;

namespace
{
  double kernel(std::size_t di, std::size_t dj)
  {
    return 1.0 / (0.3 + std::hypot(double(di), 1.7 * double(dj)));
  }

  std::vector<double> random_field(std::size_t n, unsigned seed)
  {
    std::mt19937                           gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double>                    x(n);
    for (double &v : x)
      v = u(gen);
    return x;
  }

  double largest(const std::vector<double> &v)
  {
    double m = 0.0;
    for (double x : v)
      m = std::max(m, std::abs(x));
    return m;
  }
} // namespace

TEST(EvenKernelConvolution, EqualsTheDirectSumOnTheGrid)
{
  for (const auto &[nx, ny] : std::vector<std::pair<std::size_t, std::size_t>>{{7, 5}, {1, 9}, {16, 1}, {13, 11}})
    {
      EvenKernelConvolution conv(nx, ny, kernel);
      EXPECT_GE(conv.px(), 2 * nx - 1);
      EXPECT_GE(conv.py(), 2 * ny - 1);
      const auto x = random_field(nx * ny, unsigned(nx * 31 + ny));
      std::vector<double> y(nx * ny), direct(nx * ny, 0.0);
      conv.apply(x.data(), y.data());
      for (std::size_t c = 0; c < nx * ny; ++c)
        for (std::size_t d = 0; d < nx * ny; ++d)
          {
            const long di = long(c % nx) - long(d % nx), dj = long(c / nx) - long(d / nx);
            direct[c] += kernel(std::size_t(std::labs(di)), std::size_t(std::labs(dj))) * x[d];
          }
      double err = 0.0;
      for (std::size_t c = 0; c < nx * ny; ++c)
        err = std::max(err, std::abs(y[c] - direct[c]));
      EXPECT_LT(err, 1e-12 * largest(direct)) << nx << " x " << ny;
    }
}

// The multiplier path is the circulant's eigen-decomposition: all
// eigenvalues 1 give the identity (FFTW's unnormalised round trip scaled
// back), and twice the symbol twice the product.
TEST(EvenKernelConvolution, MultiplierOfOnesIsTheIdentity)
{
  EvenKernelConvolution conv(6, 4, kernel);
  const auto x = random_field(24, 7);
  std::vector<double> y(24), y2(24), k(24);
  conv.apply_multiplier(std::vector<double>(conv.n_modes(), 1.0), x.data(), y.data());
  for (std::size_t c = 0; c < 24; ++c)
    EXPECT_NEAR(y[c], x[c], 1e-14);
  std::vector<double> twice = conv.symbol();
  for (double &v : twice)
    v *= 2.0;
  conv.apply(x.data(), k.data());
  conv.apply_multiplier(twice, x.data(), y2.data());
  for (std::size_t c = 0; c < 24; ++c)
    EXPECT_NEAR(y2[c], 2.0 * k[c], 1e-12 * largest(k));
  EXPECT_THROW(conv.apply_multiplier(std::vector<double>(3, 1.0), x.data(), y.data()),
               std::invalid_argument);
  EXPECT_THROW(EvenKernelConvolution(0, 3, kernel), std::invalid_argument);
}

TEST(EvenKernelConvolution, PadsToSizesOfTwoThreeAndFive)
{
  EXPECT_EQ(EvenKernelConvolution::smooth_size(1), 1u);
  EXPECT_EQ(EvenKernelConvolution::smooth_size(7), 8u);
  EXPECT_EQ(EvenKernelConvolution::smooth_size(131), 135u);
  EXPECT_EQ(EvenKernelConvolution::smooth_size(250), 250u);
  EXPECT_EQ(EvenKernelConvolution::smooth_size(251), 256u);
}
