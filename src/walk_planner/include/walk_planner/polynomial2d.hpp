#pragma once

#include <Eigen/Core>

namespace walk_planner {

/// Planar polynomial p(tau) = sum_j c_j tau^j, j = 0..6, c_j in R^2 (tau = time since segment start).
/// Degree 6 covers the quintic double-support transitions and the final stop, which has one more
/// condition (the CoM at rest).
class Polynomial2d {
 public:
  static constexpr int kCoefficientCount = 7;
  using Coefficients = Eigen::Matrix<double, 2, kCoefficientCount>;

  Polynomial2d() : coefficients_(Coefficients::Zero()) {}
  explicit Polynomial2d(const Coefficients& coefficients) : coefficients_(coefficients) {}
  static Polynomial2d constant(const Eigen::Vector2d& value);

  const Coefficients& coefficients() const { return coefficients_; }

  Eigen::Vector2d value(double tau) const;
  /// Derivative of the given order (0 = value) at tau.
  Eigen::Vector2d derivative(double tau, int order) const;
  /// The derivative as a polynomial.
  Polynomial2d derivative() const;

 private:
  Coefficients coefficients_;
};

/// d^order/dtau^order of tau^power at tau (0 when order > power).
double monomial_derivative(int power, int order, double tau);

}  // namespace walk_planner
