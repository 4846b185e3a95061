#include "particles/pair_contacts.h"

#include <algorithm>

namespace floe::particles
{
  void PairContacts::rebuild(const NeighborList &list, const BondList &bonds,
                             std::size_t n)
  {
    old_row_start_.swap(row_start_);
    old_neighbor_.swap(neighbor_);
    old_xi_.swap(xi_);
    const bool have_old = old_row_start_.size() == n + 1;

    row_start_.assign(list.row_starts().begin(), list.row_starts().end());
    neighbor_.assign(list.neighbors().begin(), list.neighbors().end());
    const std::size_t np = neighbor_.size();
    bond_of_pair_.assign(np, -1);
    xi_.assign(np, Vec3::Zero());
    active_.assign(np, 0);
    force_j_.assign(np, Vec3::Zero());
    torque_i_.assign(np, Vec3::Zero());
    torque_j_.assign(np, Vec3::Zero());
    viscous_j_.assign(np, Eigen::Vector3f::Zero());
    viscous_torque_i_.assign(np, Eigen::Vector3f::Zero());
    viscous_torque_j_.assign(np, Eigen::Vector3f::Zero());

#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        // Bonded partner lookup (at most 12 bonds per particle).
        for (std::uint32_t k = row_start_[i]; k < row_start_[i + 1]; ++k)
          {
            const std::uint32_t j = neighbor_[k];
            if (bonds.n_bonds() > 0)
              for (std::uint32_t q = bonds.incident_begin(i); q < bonds.incident_begin(i + 1); ++q)
                {
                  const std::uint32_t b = bonds.incident(q);
                  if (bonds.first(b) == i && bonds.second(b) == j)
                    {
                      bond_of_pair_[k] = std::int32_t(b);
                      break;
                    }
                }
          }
        // Merge the sorted old and new rows to carry the histories.
        if (have_old)
          {
            std::uint32_t ko = old_row_start_[i];
            const std::uint32_t ke = old_row_start_[i + 1];
            for (std::uint32_t k = row_start_[i]; k < row_start_[i + 1] && ko < ke; ++k)
              {
                while (ko < ke && old_neighbor_[ko] < neighbor_[k])
                  ++ko;
                if (ko < ke && old_neighbor_[ko] == neighbor_[k])
                  {
                    xi_[k] = old_xi_[ko];
                    // A carried history means the pair may still touch;
                    // compute() decides and clears it if not.
                    active_[k] = old_xi_[ko].squaredNorm() > 0.0;
                  }
              }
          }
      }

    as_second_start_.assign(n + 1, 0);
    for (std::size_t k = 0; k < np; ++k)
      ++as_second_start_[neighbor_[k] + 1];
    for (std::size_t i = 0; i < n; ++i)
      as_second_start_[i + 1] += as_second_start_[i];
    as_second_.resize(np);
    // Fill in increasing pair order so the gather order is fixed.
    std::vector<std::uint32_t> fill(as_second_start_.begin(), as_second_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = row_start_[i]; k < row_start_[i + 1]; ++k)
        as_second_[fill[neighbor_[k]]++] = k;
  }

  const Vec3 *PairContacts::history(std::uint32_t i, std::uint32_t j) const
  {
    if (i > j)
      std::swap(i, j);
    if (i + 1 >= row_start_.size())
      return nullptr;
    auto first = neighbor_.begin() + row_start_[i];
    auto last  = neighbor_.begin() + row_start_[i + 1];
    auto it    = std::lower_bound(first, last, j);
    if (it == last || *it != j)
      return nullptr;
    return &xi_[it - neighbor_.begin()];
  }

  void PairContacts::save(StateWriter &w, const std::string &prefix) const
  {
    w.put(prefix + "/neighbor", neighbor_);
    w.put(prefix + "/xi", xi_);
    w.put(prefix + "/active", active_);
  }

  void PairContacts::restore(const StateReader &r, const std::string &prefix,
                             const NeighborList &list, const BondList &bonds, std::size_t n)
  {
    rebuild(list, bonds, n);
    std::vector<std::uint32_t> stored;
    r.get(prefix + "/neighbor", stored, neighbor_.size());
    if (stored != neighbor_)
      throw StateError("'" + prefix + "/neighbor': the stored contact pairs are not those of the "
                       "stored neighbour list");
    r.get(prefix + "/xi", xi_, neighbor_.size());
    r.get(prefix + "/active", active_, neighbor_.size());
  }
} // namespace floe::particles
