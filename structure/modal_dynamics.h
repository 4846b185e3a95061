// The reduced (modal) structure: with mass-normalised modes phi_i,
// u = Phi q and each modal coordinate obeys the uncoupled equation
//   q_i'' + 2 zeta_i w_i q_i' + w_i^2 q_i = phi_i^T f.
// Stepped with the same Newmark average-acceleration scheme as the full
// model, so that `modal` and `elastic` differ only by the modes left out.
// Eigen holds the small dense algebra (DESIGN.md: "the reduced modal
// system"); the mode matrix Phi (n_dofs x N) maps between the two.
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace floe::structure
{
  class ModalDynamics
  {
  public:
    /// Circular frequencies w_i (rad/s) and damping ratios zeta_i.
    void setup(const std::vector<double> &omega, const std::vector<double> &zeta)
    {
      const Eigen::Index n = Eigen::Index(omega.size());
      omega2_.resize(n);
      damping_.resize(n);
      for (Eigen::Index i = 0; i < n; ++i)
        {
          omega2_[i]  = omega[i] * omega[i];
          damping_[i] = 2.0 * zeta[i] * omega[i];
        }
      q = Eigen::VectorXd::Zero(n);
      qd = qdd = rhs_ = previous_ = q;
      dt_         = 0.0;
    }

    Eigen::Index n_modes() const { return omega2_.size(); }

    /// Kinetic and strain energy, exact in modal space for mass-normalised
    /// modes: q'^T q'/2 and sum w_i^2 q_i^2/2 (no sparse product needed).
    double kinetic_energy() const { return 0.5 * qd.squaredNorm(); }
    double strain_energy() const { return 0.5 * (omega2_.array() * q.array().square()).sum(); }

    void set_time_step(double dt)
    {
      dt_ = dt;
      a0_ = 4.0 / (dt * dt);
      a1_ = 2.0 / dt;
      a2_ = 4.0 / dt;
      effective_ = omega2_.array() + a0_ + a1_ * damping_.array();
    }

    /// Acceleration from equilibrium for the given modal force p.
    void set_state(const Eigen::VectorXd &q0, const Eigen::VectorXd &qd0, const Eigen::VectorXd &p)
    {
      q   = q0;
      qd  = qd0;
      qdd = p.array() - damping_.array() * qd.array() - omega2_.array() * q.array();
    }

    /// One step with the modal force p = Phi^T f_{n+1}. No allocation.
    void advance(const Eigen::VectorXd &p)
    {
      // Newmark (gamma = 1/2, beta = 1/4): a3 = a4 = 1, a5 = 0.
      rhs_ = p.array() + (a0_ * q + a2_ * qd + qdd).array() +
             damping_.array() * (a1_ * q + qd).array();
      rhs_.array() /= effective_.array();       // q_{n+1}
      previous_ = qdd;
      qdd       = a0_ * (rhs_ - q) - a2_ * qd - previous_; // a_{n+1}
      qd += 0.5 * dt_ * (previous_ + qdd);
      q = rhs_;
    }

    /// One step with p = Phi^T f_bar, the mean modal force over the step,
    /// in the implicit midpoint form (Structure::advance_with_mean_load):
    ///   (4/dt^2 + 2 c/dt + w^2) dq = 2 p + 4/dt q' - 2 w^2 q,
    /// c = 2 zeta w; q' becomes 2 dq/dt - q', q'' the step's mean. Returns
    /// the damping's take of the step, sum c dq^2/dt. No allocation.
    double advance_with_mean_load(const Eigen::VectorXd &p)
    {
      rhs_ = (2.0 * p.array() + a2_ * qd.array() - 2.0 * omega2_.array() * q.array()) /
             effective_.array(); // dq
      const double damped = (damping_.array() * rhs_.array().square()).sum() / dt_;
      q += rhs_;
      previous_ = qd;
      qd        = a1_ * rhs_ - previous_;
      qdd       = (qd - previous_) / dt_;
      return damped;
    }

    Eigen::VectorXd q, qd, qdd;

  private:
    Eigen::VectorXd omega2_, damping_, effective_, rhs_, previous_;
    double          dt_ = 0.0, a0_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  };
} // namespace floe::structure
