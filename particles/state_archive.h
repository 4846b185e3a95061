// The state of a run as named arrays, for checkpoints (issue 8;
// simulation/checkpoint.h writes them to HDF5). Every class that owns state
// between steps saves and restores its own members through these two
// interfaces, so particles/, contact/ and structure/ need no HDF5. The calls
// are virtual and the helpers allocate: checkpoints are written and read
// between steps, never inside one.
//
// Paths are "group/name" (groups nest); a Vec3 array is stored as n x 3.
#pragma once

#include "particles/particle_storage.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace floe::particles
{
  /// A stored array does not fit the scene it is restored into (another
  /// case, or a damaged file); the message names the entry.
  class StateError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  class StateWriter
  {
  public:
    virtual ~StateWriter() = default;
    /// rows x cols doubles (cols = 1: a 1-D array).
    virtual void put_doubles(const std::string &path, const double *v, std::size_t rows,
                             std::size_t cols) = 0;
    virtual void put_integers(const std::string &path, const std::int64_t *v, std::size_t n) = 0;
    virtual void put_text(const std::string &path, const std::string &text) = 0;

    void put(const std::string &path, double x) { put_doubles(path, &x, 1, 1); }
    void put(const std::string &path, const std::vector<double> &v)
    {
      put_doubles(path, v.data(), v.size(), 1);
    }
    /// Eigen's 3-vector is three packed doubles, so the array is n x 3.
    void put(const std::string &path, const std::vector<Vec3> &v)
    {
      put_doubles(path, v.empty() ? nullptr : v[0].data(), v.size(), 3);
    }
    template <class Int, class = std::enable_if_t<std::is_integral_v<Int>>>
    void put(const std::string &path, const std::vector<Int> &v)
    {
      const std::vector<std::int64_t> w(v.begin(), v.end());
      put_integers(path, w.data(), w.size());
    }
    void put_count(const std::string &path, std::size_t n)
    {
      const std::int64_t w = std::int64_t(n);
      put_integers(path, &w, 1);
    }
  };

  class StateReader
  {
  public:
    virtual ~StateReader() = default;
    /// Rows and columns of a stored array; throws StateError if it is absent.
    virtual std::size_t rows(const std::string &path) const = 0;
    virtual std::size_t cols(const std::string &path) const = 0;
    /// Read exactly rows(path) x cols doubles into v; throws on another shape.
    virtual void get_doubles(const std::string &path, double *v, std::size_t rows,
                             std::size_t cols) const = 0;
    virtual void get_integers(const std::string &path, std::int64_t *v, std::size_t n) const = 0;
    virtual std::string get_text(const std::string &path) const = 0;

    double get_double(const std::string &path) const
    {
      double x = 0.0;
      get_doubles(path, &x, 1, 1);
      return x;
    }
    std::size_t get_count(const std::string &path) const
    {
      std::int64_t n = 0;
      get_integers(path, &n, 1);
      return std::size_t(n);
    }
    /// Into v, resized to what is stored; with expected != npos the stored
    /// length must be that (the scene's particle, bond or node count).
    static constexpr std::size_t any = std::size_t(-1);
    void get(const std::string &path, std::vector<double> &v, std::size_t expected = any) const
    {
      v.resize(checked_rows(path, expected));
      get_doubles(path, v.data(), v.size(), 1);
    }
    void get(const std::string &path, std::vector<Vec3> &v, std::size_t expected = any) const
    {
      v.resize(checked_rows(path, expected));
      get_doubles(path, v.empty() ? nullptr : v[0].data(), v.size(), 3);
    }
    template <class Int, class = std::enable_if_t<std::is_integral_v<Int>>>
    void get(const std::string &path, std::vector<Int> &v, std::size_t expected = any) const
    {
      std::vector<std::int64_t> w(checked_rows(path, expected));
      get_integers(path, w.data(), w.size());
      v.assign(w.begin(), w.end());
    }

  private:
    std::size_t checked_rows(const std::string &path, std::size_t expected) const
    {
      const std::size_t n = rows(path);
      if (expected != any && n != expected)
        throw StateError("'" + path + "' holds " + std::to_string(n) + " entries, the scene has " +
                         std::to_string(expected));
      return n;
    }
  };
} // namespace floe::particles
