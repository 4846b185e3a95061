#include "simulation/rubble_clearing.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <stdexcept>

namespace floe::simulation
{
  namespace
  {
    constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  }

  RubbleClearing::RubbleClearing(const RubbleClearingParameters &par, const Vec3 &drift,
                                 const particles::ParticleStorage &p, std::size_t n_ice,
                                 const std::vector<const contact::TriangleSurface *> &surfaces)
    : par_(par)
  {
    const Vec3 horizontal(drift.x(), drift.y(), 0.0);
    if (horizontal.norm() == 0.0)
      throw std::invalid_argument("rubble clearing lays its parking lot out along the ice's "
                                  "drift, and the drift has no horizontal part");
    if (n_ice == 0 || surfaces.empty())
      throw std::invalid_argument("rubble clearing needs ice and a structure's contact surface");
    along_  = horizontal.normalized();
    across_ = Vec3(-along_.y(), along_.x(), 0.0);

    // The lot: downstream of both the structure's rear and the ice's front,
    // beside the sheet's side beyond the reach, so that neither the sheet
    // nor the next rubble meets a parked piece.
    double ice_front = -std::numeric_limits<double>::max(), ice_side = ice_front;
    double ice_back  = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < n_ice; ++i)
      {
        const double r = p.radius[i], a = along_.dot(p.position[i]), c = across_.dot(p.position[i]);
        ice_front      = std::max(ice_front, a + r);
        ice_back       = std::min(ice_back, a - r);
        ice_side       = std::max(ice_side, c + r);
        r_max_         = std::max(r_max_, r);
      }
    double rear = -std::numeric_limits<double>::max();
    for (const contact::TriangleSurface *s : surfaces)
      for (const Vec3 &x : s->position)
        rear = std::max(rear, along_.dot(x));
    gap_          = std::max(2.0 * r_max_, 0.05);
    lot_start_    = std::max(rear, ice_front) + par_.reach + gap_;
    lot_length_   = std::max(ice_front - ice_back, 1.0);
    lot_side_     = ice_side + par_.reach + gap_;
    cursor_along_ = lot_start_;
    row_across_   = lot_side_;
    row_depth_    = 0.0;
    next_search_  = par_.interval;

    cleared_.assign(n_ice, 0);
    parent_.resize(n_ice);
    size_.resize(n_ice);
    piece_near_.resize(n_ice);
    label_.assign(n_ice, 0);
  }

  std::size_t RubbleClearing::root(std::size_t i)
  {
    // Path halving: every other node on the way points to its grandparent.
    while (parent_[i] != i)
      {
        parent_[i] = parent_[parent_[i]];
        i          = parent_[i];
      }
    return i;
  }

  bool RubbleClearing::near_structure(const Vec3 &x, double radius,
                                      const std::vector<const contact::TriangleSurface *> &surfaces) const
  {
    const double within = par_.reach + radius;
    for (const contact::TriangleSurface *s : surfaces)
      for (const auto &t : s->triangles)
        {
          const contact::ClosestPoint c =
            contact::closest_point_on_triangle(x, s->position[t[0]], s->position[t[1]], s->position[t[2]]);
          if ((c.point - x).squaredNorm() < within * within)
            return true;
        }
    return false;
  }

  const std::vector<std::size_t> &
  RubbleClearing::find_rubble(const particles::ParticleStorage &p, const particles::BondList &bonds,
                              std::size_t n_ice,
                              const std::vector<const contact::TriangleSurface *> &surfaces, double t)
  {
    // The next search one interval on from this one's due time (not from
    // t, so that the searches keep their times whatever the step).
    while (next_search_ <= t)
      next_search_ += par_.interval;
    found_.clear();
    piece_start_.assign(1, 0);

    // Pieces: the connected components of the intact bonds.
    for (std::size_t i = 0; i < n_ice; ++i)
      parent_[i] = i;
    for (std::size_t b = 0; b < bonds.n_bonds(); ++b)
      if (bonds.intact(b) && bonds.first(b) < n_ice && bonds.second(b) < n_ice)
        {
          const std::size_t ri = root(bonds.first(b)), rj = root(bonds.second(b));
          if (ri != rj)
            parent_[std::max(ri, rj)] = std::min(ri, rj); // the smaller index is the root
        }
    std::fill(size_.begin(), size_.begin() + n_ice, 0);
    for (std::size_t i = 0; i < n_ice; ++i)
      ++size_[root(i)];

    // The structure's box grown by the reach and the largest radius: only
    // spheres inside it are measured against the triangles.
    Vec3   lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for (const contact::TriangleSurface *s : surfaces)
      for (const Vec3 &x : s->position)
        lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
    lo -= Vec3::Constant(par_.reach + r_max_);
    hi += Vec3::Constant(par_.reach + r_max_);

    std::fill(piece_near_.begin(), piece_near_.begin() + n_ice, 0);
    for (std::size_t i = 0; i < n_ice; ++i)
      {
        const std::size_t r = root(i);
        if (cleared_[i] || size_[r] >= par_.piece_size || piece_near_[r])
          continue;
        const Vec3 &x = p.position[i];
        if ((x.array() < lo.array()).any() || (x.array() > hi.array()).any())
          continue;
        if (near_structure(x, p.radius[i], surfaces))
          piece_near_[r] = 1;
      }

    // The found spheres piece by piece, the pieces in the order of their
    // lowest sphere (size_ is reused as each root's slot, none: not found).
    std::size_t n_pieces = 0;
    for (std::size_t i = 0; i < n_ice; ++i)
      {
        const std::size_t r = root(i);
        if (piece_near_[r] && i == r)
          size_[r] = n_pieces++;
        else if (i == r)
          size_[r] = none;
      }
    piece_start_.assign(n_pieces + 1, 0);
    for (std::size_t i = 0; i < n_ice; ++i)
      if (const std::size_t k = size_[root(i)]; k != none)
        ++piece_start_[k + 1];
    for (std::size_t k = 0; k < n_pieces; ++k)
      piece_start_[k + 1] += piece_start_[k];
    found_.resize(piece_start_[n_pieces]);
    std::vector<std::size_t> fill(piece_start_.begin(), piece_start_.end() - 1);
    for (std::size_t i = 0; i < n_ice; ++i)
      {
        const std::size_t k = size_[root(i)];
        label_[i]           = k == none ? 0 : k + 1;
        if (k != none)
          found_[fill[k]++] = i;
      }
    return found_;
  }

  void RubbleClearing::park_rubble(particles::ParticleStorage &p, double t)
  {
    const std::size_t n_pieces = piece_start_.size() - 1;
    if (n_pieces == 0)
      return;
    ClearingEvent e;
    e.time   = t;
    e.pieces = n_pieces;
    for (std::size_t k = 0; k < n_pieces; ++k)
      {
        // The piece's box in the lot's coordinates (along, across).
        double a_lo = std::numeric_limits<double>::max(), a_hi = -a_lo, c_lo = a_lo, c_hi = -a_lo;
        for (std::size_t q = piece_start_[k]; q < piece_start_[k + 1]; ++q)
          {
            const std::size_t i = found_[q];
            const double      r = p.radius[i];
            const double a = along_.dot(p.position[i]), c = across_.dot(p.position[i]);
            a_lo = std::min(a_lo, a - r), a_hi = std::max(a_hi, a + r);
            c_lo = std::min(c_lo, c - r), c_hi = std::max(c_hi, c + r);
          }
        // A new row when this piece would run past the lot's end.
        if (cursor_along_ > lot_start_ && cursor_along_ + (a_hi - a_lo) > lot_start_ + lot_length_)
          {
            row_across_ += row_depth_ + gap_;
            cursor_along_ = lot_start_;
            row_depth_    = 0.0;
          }
        const Vec3 shift = (cursor_along_ - a_lo) * along_ + (row_across_ - c_lo) * across_;
        cursor_along_ += (a_hi - a_lo) + gap_;
        row_depth_ = std::max(row_depth_, c_hi - c_lo);
        for (std::size_t q = piece_start_[k]; q < piece_start_[k + 1]; ++q)
          {
            const std::size_t i = found_[q];
            e.mass += p.mass(i);
            e.momentum += p.mass(i) * p.velocity[i];
            p.position[i] += shift;
            p.velocity[i].setZero();
            p.angular_velocity[i].setZero();
            p.inv_mass[i]    = 0.0;
            p.inv_inertia[i] = 0.0;
            cleared_[i]      = 1;
          }
      }
    e.spheres = found_.size();
    n_cleared_ += found_.size();
    events_.push_back(e);
    found_.clear();
    piece_start_.assign(1, 0);
  }

  void RubbleClearing::write_csv(const std::string &file) const
  {
    std::ofstream out(file);
    if (!out)
      throw std::runtime_error("cannot write " + file);
    out << "time_s,pieces,spheres,mass_kg,momentum_x,momentum_y,momentum_z,cleared_spheres\n";
    std::size_t total = 0;
    for (const ClearingEvent &e : events_)
      {
        total += e.spheres;
        out << std::setprecision(10) << e.time << ',' << e.pieces << ',' << e.spheres << ','
            << e.mass << ',' << e.momentum.x() << ',' << e.momentum.y() << ',' << e.momentum.z()
            << ',' << total << '\n';
      }
    if (!out)
      throw std::runtime_error("cannot write " + file);
  }

  void RubbleClearing::save(particles::StateWriter &w, const std::string &prefix) const
  {
    w.put(prefix + "/cleared", cleared_);
    w.put(prefix + "/lot", std::vector<double>{cursor_along_, row_across_, row_depth_, next_search_});
    std::vector<double> log;
    for (const ClearingEvent &e : events_)
      log.insert(log.end(), {e.time, double(e.pieces), double(e.spheres), e.mass, e.momentum.x(),
                             e.momentum.y(), e.momentum.z()});
    w.put_count(prefix + "/n_events", events_.size());
    w.put(prefix + "/events", log);
  }

  void RubbleClearing::restore(const particles::StateReader &r, const std::string &prefix)
  {
    r.get(prefix + "/cleared", cleared_, cleared_.size());
    n_cleared_ = std::size_t(std::count(cleared_.begin(), cleared_.end(), 1));
    std::vector<double> lot;
    r.get(prefix + "/lot", lot, 4);
    cursor_along_ = lot[0], row_across_ = lot[1], row_depth_ = lot[2], next_search_ = lot[3];
    const std::size_t   n = r.get_count(prefix + "/n_events");
    std::vector<double> log;
    r.get(prefix + "/events", log, 7 * n);
    events_.clear();
    for (std::size_t k = 0; k < n; ++k)
      {
        const double *v = &log[7 * k];
        ClearingEvent e;
        e.time     = v[0];
        e.pieces   = std::size_t(v[1]);
        e.spheres  = std::size_t(v[2]);
        e.mass     = v[3];
        e.momentum = Vec3(v[4], v[5], v[6]);
        events_.push_back(e);
      }
  }
} // namespace floe::simulation
