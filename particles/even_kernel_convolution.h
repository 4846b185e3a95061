// Products with a translation-invariant, even kernel on a grid of cells, by
// fast Fourier transforms (FFTW).
//
// Why: the plate added mass (particles/plate_added_mass.h) couples every
// cell under the sheet to every other through the mean inverse distance
// <1/R> between them, which depends only on the cells' offset (|di|, |dj|).
// A product with that matrix over n cells costs n^2 as a dense product and
// its factor n^3; on the grid it is a discrete convolution, which costs
// O(N log N) on the grid's N cells by the FFT of the grid zero-padded to at
// least 2 nx - 1 by 2 ny - 1 cells (so that the circular convolution of the
// padded grid is the linear one on the grid: no offset wraps onto another).
//
// The kernel's values beyond the grid's offsets fill the padded grid's far
// half, which the product on the grid never reads; they do matter for the
// circulant that the padded grid defines, whose eigenvalues (the kernel's
// symbol, real for an even kernel) a preconditioner can use: there the
// kernel continues smoothly.
//
// Deterministic: serial FFTW plans made once (FFTW_ESTIMATE, aligned
// arrays), so a product is the same bit for bit on any thread count and
// every run. No allocation after construction.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace floe::particles
{
  class EvenKernelConvolution
  {
  public:
    /// The grid of nx x ny cells, cell (i, j) at index i + nx j; kernel(di,
    /// dj) the coupling of two cells di and dj apart, for any di, dj >= 0
    /// (those beyond the grid fill the padded grid's far half).
    EvenKernelConvolution(std::size_t nx, std::size_t ny,
                          const std::function<double(std::size_t, std::size_t)> &kernel);
    ~EvenKernelConvolution();
    EvenKernelConvolution(const EvenKernelConvolution &) = delete;
    EvenKernelConvolution &operator=(const EvenKernelConvolution &) = delete;

    std::size_t nx() const { return nx_; }
    std::size_t ny() const { return ny_; }
    /// The padded grid (px >= 2 nx - 1, py >= 2 ny - 1, of small primes).
    std::size_t px() const { return px_; }
    std::size_t py() const { return py_; }
    /// The modes of the half spectrum: py (px/2 + 1).
    std::size_t n_modes() const { return symbol_.size(); }
    /// The kernel's symbol: the eigenvalues of the padded grid's circulant,
    /// one per mode.
    const std::vector<double> &symbol() const { return symbol_; }

    /// y_c = sum_d K(|i_c - i_d|, |j_c - j_d|) x_d over the grid's cells
    /// (arrays of nx ny).
    void apply(const double *x, double *y);
    /// The padded grid's circulant with the eigenvalue multiplier[m] on mode
    /// m applied to x (zero beyond the grid), cut back to the grid. With the
    /// symbol as the multiplier it is apply().
    void apply_multiplier(const std::vector<double> &multiplier, const double *x, double *y);

    /// The smallest n' >= n whose prime factors are 2, 3 and 5 (FFTW's
    /// fastest sizes).
    static std::size_t smooth_size(std::size_t n);

  private:
    /// smooth_size(2 n - 1); refuses an empty grid.
    static std::size_t padded_size(std::size_t n);
    struct Plans;
    std::size_t nx_, ny_, px_, py_;
    std::vector<double> symbol_;
    std::unique_ptr<Plans> plans_;
  };
} // namespace floe::particles
