#include "contact/surface_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace floe::contact
{
  namespace
  {
    constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
    // Candidates one sphere may collect from its grid cell (triangles of a
    // structure mesh are larger than the particles, so a handful is usual).
    constexpr int candidate_capacity = 64;
    // Largest broad-phase grid (cells); the cell grows beyond 2(r + skin) if needed.
    constexpr double max_cells = 4.0e6;
    // A contact keeps its tangential spring when its normal turns by less
    // than this (cos 37 deg) between steps: rolling over a triangle edge of
    // a gently curved surface turns it by far less.
    constexpr double same_contact_cosine = 0.8;
    // Faces that share a node and whose contact normals are closer than
    // 20 degrees are one gently concave surface (cos 20 deg).
    constexpr double same_fold_cosine = 0.9397;
  } // namespace

  SurfaceContact::SurfaceContact(const TriangleSurface &surface, double skin)
    : surface_(surface)
    , skin_(skin)
  {}

  double SurfaceContact::elastic_energy_of(std::size_t i, double radius,
                                           const particles::DesContactLaw &law) const
  {
    if (i >= n_contacts_of_.size())
      return 0.0;
    double e = 0.0;
    for (int k = 0; k < n_contacts_of_[i]; ++k)
      e += 0.5 * law.normal_stiffness(radius) * contacts_[i][k].overlap * contacts_[i][k].overlap;
    for (const History &h : history_[i])
      if (h.used)
        e += 0.5 * law.tangential_stiffness(radius) * h.xi.squaredNorm();
    return e;
  }

  bool SurfaceContact::needs_rebuild(double r_max) const
  {
    if (built_position_.size() != surface_.n_nodes() || r_max > built_r_max_)
      return true;
    const double limit2 = 0.25 * skin_ * skin_;
    for (std::size_t v = 0; v < surface_.n_nodes(); ++v)
      if ((surface_.position[v] - built_position_[v]).squaredNorm() > limit2)
        return true;
    return false;
  }

  void SurfaceContact::build_grid(double r_max, const std::vector<Vec3> &position)
  {
    const double grow = r_max + skin_;
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for (const Vec3 &x : position)
      {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
      }
    lo.array() -= grow;
    hi.array() += grow;
    cell_ = 2.0 * grow;
    const Vec3 extent = hi - lo;
    while ((extent / cell_).array().ceil().prod() > max_cells)
      cell_ *= 1.5;
    origin_ = lo;
    for (int d = 0; d < 3; ++d)
      dims_[d] = std::max<std::size_t>(1, std::size_t(std::ceil(extent[d] / cell_)));
    const std::size_t n_cells = dims_[0] * dims_[1] * dims_[2];

    // Two passes (count, fill) over the cells each grown triangle box touches.
    const auto for_cells = [&](std::size_t t, auto &&visit) {
      const auto &tri = surface_.triangles[t];
      Vec3 a = position[tri[0]], b = a;
      for (int k = 1; k < 3; ++k)
        {
          a = a.cwiseMin(position[tri[k]]);
          b = b.cwiseMax(position[tri[k]]);
        }
      a.array() -= grow;
      b.array() += grow;
      std::array<std::size_t, 3> c0, c1;
      for (int d = 0; d < 3; ++d)
        {
          c0[d] = std::size_t(std::clamp((a[d] - origin_[d]) / cell_, 0.0, double(dims_[d] - 1)));
          c1[d] = std::size_t(std::clamp((b[d] - origin_[d]) / cell_, 0.0, double(dims_[d] - 1)));
        }
      for (std::size_t z = c0[2]; z <= c1[2]; ++z)
        for (std::size_t y = c0[1]; y <= c1[1]; ++y)
          for (std::size_t x = c0[0]; x <= c1[0]; ++x)
            visit((z * dims_[1] + y) * dims_[0] + x);
    };
    cell_start_.assign(n_cells + 1, 0);
    for (std::size_t t = 0; t < surface_.n_triangles(); ++t)
      for_cells(t, [&](std::size_t c) { ++cell_start_[c + 1]; });
    for (std::size_t c = 0; c < n_cells; ++c)
      cell_start_[c + 1] += cell_start_[c];
    cell_triangles_.resize(cell_start_[n_cells]);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t t = 0; t < surface_.n_triangles(); ++t)
      for_cells(t, [&](std::size_t c) { cell_triangles_[fill[c]++] = std::uint32_t(t); });

    if (&position != &built_position_)
      built_position_ = position;
    built_r_max_    = r_max;
    ++n_builds_;
  }

  std::size_t SurfaceContact::cell_of(const Vec3 &x) const
  {
    std::size_t idx[3];
    for (int d = 0; d < 3; ++d)
      {
        const double s = (x[d] - origin_[d]) / cell_;
        if (s < 0.0 || s >= double(dims_[d]))
          return npos;
        idx[d] = std::size_t(s);
      }
    return (idx[2] * dims_[1] + idx[1]) * dims_[0] + idx[0];
  }

  int SurfaceContact::gather_candidates(const Vec3 &x, double r, Candidate *out,
                                        int capacity) const
  {
    const std::size_t c = cell_of(x);
    if (c == npos)
      return 0;
    int n = 0;
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
      {
        const std::uint32_t t   = cell_triangles_[k];
        const auto         &tri = surface_.triangles[t];
        const ClosestPoint cp   = closest_point_on_triangle(
          x, surface_.position[tri[0]], surface_.position[tri[1]], surface_.position[tri[2]]);
        const double d2 = (x - cp.point).squaredNorm();
        if (d2 >= r * r || n == capacity)
          continue;
        std::uint32_t id = t;
        if (cp.feature == Feature::edge)
          id = surface_.triangle_edges(t)[cp.local];
        else if (cp.feature == Feature::vertex)
          id = tri[cp.local];
        out[n++] = {cp, t, id, std::sqrt(d2)};
      }
    return n;
  }

  int SurfaceContact::cull(const Vec3 &x, Candidate *c, int n) const
  {
    // Nearest first (insertion sort: a handful of candidates).
    for (int a = 1; a < n; ++a)
      for (int b = a; b > 0 && c[b].distance < c[b - 1].distance; --b)
        std::swap(c[b], c[b - 1]);
    const auto triangle_has_node = [&](std::uint32_t t, std::uint32_t v) {
      const auto &tri = surface_.triangles[t];
      return tri[0] == v || tri[1] == v || tri[2] == v;
    };
    const auto shares_node = [&](std::uint32_t s, std::uint32_t t) {
      const auto &a = surface_.triangles[s];
      return triangle_has_node(t, a[0]) || triangle_has_node(t, a[1]) || triangle_has_node(t, a[2]);
    };
    // Nodes of a candidate's feature: a face's three, an edge's two, a vertex.
    const auto touches = [&](const Candidate &f, std::uint32_t t) {
      if (f.cp.feature == Feature::vertex)
        return triangle_has_node(t, f.feature_id);
      if (f.cp.feature == Feature::edge)
        {
          const auto &en = surface_.edge_nodes(f.feature_id);
          return triangle_has_node(t, en[0]) || triangle_has_node(t, en[1]);
        }
      return false;
    };
    int m = 0; // c[0..m) accepted
    for (int a = 0; a < n; ++a)
      {
        bool keep = true;
        for (int b = 0; b < m && keep; ++b)
          {
            // A shared edge or vertex reached from several triangles is one contact.
            if (c[b].cp.feature == c[a].cp.feature && c[b].feature_id == c[a].feature_id)
              keep = false;
            // An edge or vertex touching the other contact's triangle is the
            // same piece of surface, which the nearer contact already carries
            // (a sphere over a flat or convex mesh touches one face, edge or
            // vertex).
            else if (touches(c[a], c[b].triangle) || touches(c[b], c[a].triangle))
              keep = false;
            // Two faces sharing a node whose contact normals differ by less
            // than fold_angle are one gently concave piece of surface (the
            // dimple a point load presses into an FE surface): the nearer
            // carries the contact. Faces of a real corner (the cone meeting
            // the leg, 30 degrees) stay separate contacts.
            else if (shares_node(c[a].triangle, c[b].triangle) &&
                     (x - c[a].cp.point).dot(x - c[b].cp.point) >
                       same_fold_cosine * c[a].distance * c[b].distance)
              keep = false;
          }
        if (keep)
          c[m++] = c[a];
      }
    return m;
  }

  void SurfaceContact::compute(particles::ParticleStorage &p,
                               const particles::DesContactLaw &law, double dt,
                               WallEnergy *energy)
  {
    const std::size_t n = p.n_particles();
    double r_max = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      r_max = std::max(r_max, p.radius[i]);
    if (needs_rebuild(r_max))
      build_grid(r_max, surface_.position);
    if (history_.size() != n)
      {
        history_.assign(n, {});
        contacts_.resize(n);
        n_contacts_of_.assign(n, 0);
      }

    double      e_el = 0.0, e_diss = 0.0;
    std::size_t dropped = 0, total = 0;
#pragma omp parallel
    {
      Candidate cand[candidate_capacity];
#pragma omp for schedule(static) reduction(+ : e_el, e_diss, dropped, total)
      for (std::size_t i = 0; i < n; ++i)
        {
          const Vec3  &x = p.position[i];
          const double r = p.radius[i];
          int          m = cull(x, cand, gather_candidates(x, r, cand, candidate_capacity));
          auto        &hist = history_[i];
          bool         claimed[max_contacts] = {};
          int          k = 0;
          for (int a = 0; a < m; ++a)
            {
              if (k == max_contacts)
                {
                  ++dropped;
                  continue;
                }
              const Candidate &c = cand[a];
              Vec3 nrm = c.distance > 0.0 ? Vec3((x - c.cp.point) / c.distance)
                                          : surface_.normal(c.triangle);
              const double delta = r - c.distance;
              // the history slot whose normal is closest to this contact's
              int slot = -1;
              double best = same_contact_cosine;
              for (int s = 0; s < max_contacts; ++s)
                if (hist[s].used && !claimed[s] && hist[s].normal.dot(nrm) > best)
                  {
                    best = hist[s].normal.dot(nrm);
                    slot = s;
                  }
              if (slot < 0)
                for (int s = 0; s < max_contacts && slot < 0; ++s)
                  if (!hist[s].used && !claimed[s])
                    {
                      slot = s;
                      hist[s].xi.setZero();
                    }
              if (slot < 0) // every slot claimed this step: cannot happen, k < max_contacts
                slot = k;
              claimed[slot] = true;

              const auto &tri = surface_.triangles[c.triangle];
              const Vec3  v_surface = c.cp.weights[0] * surface_.velocity[tri[0]] +
                                     c.cp.weights[1] * surface_.velocity[tri[1]] +
                                     c.cp.weights[2] * surface_.velocity[tri[2]];
              // The contact point is the surface point: the structure gets
              // the force there, so the torque on the particle uses the same
              // point and angular momentum balances exactly.
              const Vec3 lever = c.cp.point - x;
              const Vec3 v_rel = p.velocity[i] + p.angular_velocity[i].cross(lever) - v_surface;
              const particles::ContactResult res =
                law.evaluate(delta, nrm, v_rel, p.mass(i), r, dt, hist[slot].xi);
              hist[slot].normal = nrm;
              p.force[i] += res.force_on_j;
              p.torque[i] += lever.cross(res.force_on_j);
              p.viscous_force[i] += res.viscous_on_j;
              p.viscous_torque[i] += lever.cross(res.viscous_on_j);
              contacts_[i][k] = {res.force_on_j, c.cp.point, c.cp.weights, c.triangle,
                                 res.force_on_j.dot(nrm), delta};
              ++k;
              e_el += res.elastic_energy;
              // The surface moves at v_surface through the step (as a wall):
              // the other half of the dashpot's work on it (contact/walls.cc).
              e_diss += res.dissipated + 0.5 * dt * res.viscous_on_j.dot(v_surface);
            }
          for (int s = 0; s < max_contacts; ++s)
            {
              hist[s].used = claimed[s];
              if (!claimed[s])
                hist[s].xi.setZero();
            }
          n_contacts_of_[i] = std::uint8_t(k);
          total += std::size_t(k);
        }
    }

    // Equal and opposite on the nodes, in particle order (deterministic).
    node_force_.assign(surface_.n_nodes(), Vec3::Zero());
    resultant_.setZero();
    moment_origin_.setZero();
    max_overlap_ = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < n_contacts_of_[i]; ++k)
        {
          const Contact &c   = contacts_[i][k];
          if (c.overlap > max_overlap_)
            {
              max_overlap_ = c.overlap;
              deepest_     = i;
            }
          const auto    &tri = surface_.triangles[c.triangle];
          for (int v = 0; v < 3; ++v)
            node_force_[tri[v]] -= c.weights[v] * c.force;
          resultant_ -= c.force;
          moment_origin_ -= c.point.cross(c.force);
        }
    n_contacts_ = total;
    n_dropped_  = dropped;
    if (energy)
      {
        energy->elastic += e_el;
        energy->dissipated += e_diss;
      }
  }

  std::vector<double> SurfaceContact::triangle_pressure() const
  {
    std::vector<double> p(surface_.n_triangles(), 0.0);
    for (std::size_t i = 0; i < n_contacts_of_.size(); ++i)
      for (int k = 0; k < n_contacts_of_[i]; ++k)
        p[contacts_[i][k].triangle] += contacts_[i][k].normal_force;
    for (std::size_t t = 0; t < p.size(); ++t)
      p[t] /= surface_.area(t);
    return p;
  }

  void SurfaceContact::save(particles::StateWriter &w, const std::string &prefix) const
  {
    // The tangential springs: n particles x max_contacts slots.
    const std::size_t n = history_.size(), m = max_contacts;
    std::vector<double>       normal(3 * n * m), xi(3 * n * m);
    std::vector<std::uint8_t> used(n * m);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t s = 0; s < m; ++s)
        {
          for (int d = 0; d < 3; ++d)
            {
              normal[3 * (i * m + s) + d] = history_[i][s].normal[d];
              xi[3 * (i * m + s) + d]     = history_[i][s].xi[d];
            }
          used[i * m + s] = history_[i][s].used;
        }
    w.put_doubles(prefix + "/history_normal", normal.data(), n * m, 3);
    w.put_doubles(prefix + "/history_xi", xi.data(), n * m, 3);
    w.put(prefix + "/history_used", used);
    // The broad-phase grid is rebuilt from the positions it was built at, so
    // that it is rebuilt again on the same steps and holds the same cells.
    w.put(prefix + "/grid_position", built_position_);
    w.put(prefix + "/grid_r_max", built_r_max_);
    w.put_count(prefix + "/n_grid_builds", n_builds_);
    // Results of the last compute() that record() reads (the ice load).
    w.put(prefix + "/resultant", std::vector<Vec3>{resultant_, moment_origin_});
    w.put(prefix + "/max_overlap", max_overlap_);
    w.put_count(prefix + "/deepest", deepest_);
    w.put_count(prefix + "/n_contacts", n_contacts_);
    w.put_count(prefix + "/n_dropped", n_dropped_);
  }

  void SurfaceContact::restore(const particles::StateReader &r, const std::string &prefix,
                               std::size_t n_particles)
  {
    const std::size_t n = n_particles, m = max_contacts;
    std::vector<double> normal(3 * n * m), xi(3 * n * m);
    std::vector<std::uint8_t> used;
    r.get(prefix + "/history_used", used, n * m);
    r.get_doubles(prefix + "/history_normal", normal.data(), n * m, 3);
    r.get_doubles(prefix + "/history_xi", xi.data(), n * m, 3);
    history_.assign(n, {});
    contacts_.resize(n);
    n_contacts_of_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t s = 0; s < m; ++s)
        {
          for (int d = 0; d < 3; ++d)
            {
              history_[i][s].normal[d] = normal[3 * (i * m + s) + d];
              history_[i][s].xi[d]     = xi[3 * (i * m + s) + d];
            }
          history_[i][s].used = used[i * m + s] != 0;
        }
    std::vector<Vec3> grid_position;
    r.get(prefix + "/grid_position", grid_position);
    if (!grid_position.empty())
      {
        if (grid_position.size() != surface_.n_nodes())
          throw particles::StateError("'" + prefix + "/grid_position' holds " +
                                      std::to_string(grid_position.size()) +
                                      " nodes, the surface has " +
                                      std::to_string(surface_.n_nodes()));
        built_position_.swap(grid_position);
        build_grid(r.get_double(prefix + "/grid_r_max"), built_position_);
      }
    n_builds_ = r.get_count(prefix + "/n_grid_builds");
    std::vector<Vec3> res;
    r.get(prefix + "/resultant", res, 2);
    resultant_     = res[0];
    moment_origin_ = res[1];
    max_overlap_   = r.get_double(prefix + "/max_overlap");
    deepest_       = r.get_count(prefix + "/deepest");
    n_contacts_    = r.get_count(prefix + "/n_contacts");
    n_dropped_     = r.get_count(prefix + "/n_dropped");
  }
} // namespace floe::contact
