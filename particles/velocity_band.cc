#include "particles/velocity_band.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <limits>

namespace floe::particles
{
  void VelocityBand::select(const ParticleStorage &p, std::size_t first, std::size_t last,
                            const Vec3 &drift, const Vec3 &vertical, double depth,
                            double strip_width, bool sides)
  {
    index_.clear();
    strip_start_.clear();
    reaction_ = displacement_ = Vec3::Zero();
    work_     = 0.0;
    vertical_ = vertical.norm() > 0.0 ? Vec3(vertical.normalized()) : Vec3(Vec3::Zero());
    const Vec3 n = drift.normalized();
    // Across the drift, in the horizontal plane (any perpendicular without gravity).
    Vec3 lateral = vertical_.cross(n);
    if (lateral.norm() < 1e-12)
      lateral = n.unitOrthogonal();
    lateral.normalize();
    constexpr double big = std::numeric_limits<double>::max();
    double far = big, left = big, right = -big;
    for (std::size_t i = first; i < last; ++i)
      {
        far   = std::min(far, p.position[i].dot(n));
        left  = std::min(left, p.position[i].dot(lateral));
        right = std::max(right, p.position[i].dot(lateral));
      }
    // A strip is keyed by (edge, position along that edge): 0 the far edge,
    // strips across the drift; 1 and 2 the lateral edges, strips along it.
    // A corner node belongs to the far edge's strip.
    std::vector<std::tuple<int, long, std::size_t>> strip_of;
    for (std::size_t i = first; i < last; ++i)
      {
        if (!(p.inv_mass[i] > 0.0))
          continue;
        const double along = p.position[i].dot(n), across = p.position[i].dot(lateral);
        if (along <= far + depth)
          strip_of.emplace_back(0, long(std::floor((across - left) / strip_width)), i);
        else if (sides && (across <= left + depth || across >= right - depth))
          strip_of.emplace_back(across <= left + depth ? 1 : 2,
                                long(std::floor((along - far) / strip_width)), i);
      }
    std::sort(strip_of.begin(), strip_of.end());
    for (std::size_t k = 0; k < strip_of.size(); ++k)
      {
        const bool new_strip = k == 0 || std::get<0>(strip_of[k]) != std::get<0>(strip_of[k - 1]) ||
                               std::get<1>(strip_of[k]) != std::get<1>(strip_of[k - 1]);
        if (new_strip)
          strip_start_.push_back(index_.size());
        index_.push_back(std::get<2>(strip_of[k]));
      }
    strip_start_.push_back(index_.size());
  }

  void VelocityBand::constrain(ParticleStorage &p, const Vec3 &velocity, double dt)
  {
    // Horizontal projector P = I - e e^T (e: the free vertical; none without
    // gravity, then the whole velocity is prescribed). With eq 6,
    // v_{n+1} = v_n + (F/m + g) dt and P g = 0, a strip of mass M and
    // momentum P_s reaches the mean horizontal velocity P v when its
    // horizontal force is M P v/dt - P P_s/dt; adding m_i/M of the missing
    // force to every node keeps the nodes' relative accelerations.
    const auto horizontal = [this](const Vec3 &a) { return Vec3(a - vertical_ * vertical_.dot(a)); };
    const Vec3 target = horizontal(velocity);
    Vec3   total = Vec3::Zero();
    double power = 0.0;
    for (std::size_t s = 0; s + 1 < strip_start_.size(); ++s)
      {
        double M = 0.0;
        Vec3   momentum = Vec3::Zero(), force = Vec3::Zero();
        for (std::size_t k = strip_start_[s]; k < strip_start_[s + 1]; ++k)
          {
            const std::size_t i = index_[k];
            const double      m = 1.0 / p.inv_mass[i];
            M += m;
            momentum += m * p.velocity[i];
            force += p.force[i];
          }
        const Vec3 missing = horizontal((M * target - momentum) / dt - force);
        for (std::size_t k = strip_start_[s]; k < strip_start_[s + 1]; ++k)
          {
            const std::size_t i      = index_[k];
            const double      m      = 1.0 / p.inv_mass[i];
            const Vec3        driver = (m / M) * missing;
            p.force[i] += driver;
            total += driver;
            // The node's velocity at the end of the step (eq 6; gravity is
            // vertical and does no work against a horizontal force).
            power += driver.dot(p.velocity[i] + p.force[i] * (p.inv_mass[i] * dt));
          }
      }
    reaction_ = total;
    work_ += power * dt;
    displacement_ += target * dt;
  }

  void VelocityBand::save(StateWriter &w, const std::string &group) const
  {
    w.put(group + "/indices", index_);
    w.put(group + "/kinematics", std::vector<Vec3>{reaction_, displacement_});
    w.put(group + "/work", work_);
  }

  void VelocityBand::restore(const StateReader &r, const std::string &group)
  {
    std::vector<std::size_t> stored;
    r.get(group + "/indices", stored);
    if (stored != index_)
      throw StateError("'" + group + "/indices' is not this scene's velocity band");
    std::vector<Vec3> k;
    r.get(group + "/kinematics", k, 2);
    reaction_     = k[0];
    displacement_ = k[1];
    work_         = r.get_double(group + "/work");
  }
} // namespace floe::particles
