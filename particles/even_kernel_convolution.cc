#include "particles/even_kernel_convolution.h"

#include <fftw3.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace floe::particles
{
  struct EvenKernelConvolution::Plans
  {
    double       *real     = nullptr; ///< the padded grid, py rows of px
    fftw_complex *spectrum = nullptr; ///< its half spectrum, py rows of px/2 + 1
    fftw_plan     forward  = nullptr, backward = nullptr;
    ~Plans()
    {
      if (forward)
        fftw_destroy_plan(forward);
      if (backward)
        fftw_destroy_plan(backward);
      fftw_free(real);
      fftw_free(spectrum);
    }
  };

  std::size_t EvenKernelConvolution::smooth_size(std::size_t n)
  {
    for (std::size_t m = std::max<std::size_t>(n, 1);; ++m)
      {
        std::size_t r = m;
        for (const std::size_t p : {2, 3, 5})
          while (r % p == 0)
            r /= p;
        if (r == 1)
          return m;
      }
  }

  std::size_t EvenKernelConvolution::padded_size(std::size_t n)
  {
    if (n == 0)
      throw std::invalid_argument("EvenKernelConvolution: an empty grid");
    return smooth_size(2 * n - 1);
  }

  EvenKernelConvolution::EvenKernelConvolution(
    std::size_t nx, std::size_t ny, const std::function<double(std::size_t, std::size_t)> &kernel)
    : nx_(nx), ny_(ny), px_(padded_size(nx)), py_(padded_size(ny)),
      plans_(std::make_unique<Plans>())
  {
    const std::size_t nh = px_ / 2 + 1, nr = px_ * py_, nc = py_ * nh;
    plans_->real     = fftw_alloc_real(nr);
    plans_->spectrum = fftw_alloc_complex(nc);
    if (!plans_->real || !plans_->spectrum)
      throw std::bad_alloc();
    // Planning is not thread-safe in FFTW: it happens here, once, before any
    // product; the products themselves only execute the plans.
#pragma omp critical(floe_fftw_planner)
    {
      plans_->forward = fftw_plan_dft_r2c_2d(int(py_), int(px_), plans_->real, plans_->spectrum,
                                             FFTW_ESTIMATE);
      plans_->backward = fftw_plan_dft_c2r_2d(int(py_), int(px_), plans_->spectrum, plans_->real,
                                              FFTW_ESTIMATE);
    }
    if (!plans_->forward || !plans_->backward)
      throw std::runtime_error("EvenKernelConvolution: FFTW could not plan a " +
                               std::to_string(px_) + " x " + std::to_string(py_) + " transform");
    // The kernel laid out circularly: offset p on the padded grid stands for
    // min(p, px - p) cells, so that the circulant is symmetric.
    for (std::size_t q = 0; q < py_; ++q)
      for (std::size_t p = 0; p < px_; ++p)
        plans_->real[p + px_ * q] = kernel(std::min(p, px_ - p), std::min(q, py_ - q));
    fftw_execute(plans_->forward);
    symbol_.resize(nc);
    for (std::size_t m = 0; m < nc; ++m)
      symbol_[m] = plans_->spectrum[m][0]; // even kernel: the imaginary part is round-off
  }

  EvenKernelConvolution::~EvenKernelConvolution() = default;

  void EvenKernelConvolution::apply(const double *x, double *y)
  {
    apply_multiplier(symbol_, x, y);
  }

  void EvenKernelConvolution::apply_multiplier(const std::vector<double> &multiplier,
                                               const double *x, double *y)
  {
    if (multiplier.size() != symbol_.size())
      throw std::invalid_argument("EvenKernelConvolution: one multiplier per mode");
    double *real = plans_->real;
    std::fill(real, real + px_ * py_, 0.0);
    for (std::size_t j = 0; j < ny_; ++j)
      std::copy(x + nx_ * j, x + nx_ * (j + 1), real + px_ * j);
    fftw_execute(plans_->forward);
    // FFTW's transforms are unnormalised: the round trip multiplies by px py.
    const double scale = 1.0 / double(px_ * py_);
    fftw_complex *s = plans_->spectrum;
    for (std::size_t m = 0; m < symbol_.size(); ++m)
      {
        const double f = scale * multiplier[m];
        s[m][0] *= f;
        s[m][1] *= f;
      }
    fftw_execute(plans_->backward);
    for (std::size_t j = 0; j < ny_; ++j)
      std::copy(real + px_ * j, real + px_ * j + nx_, y + nx_ * j);
  }
} // namespace floe::particles
