#include "walk_planner/polynomial2d.hpp"

namespace walk_planner {

Polynomial2d Polynomial2d::constant(const Eigen::Vector2d& value) {
  Coefficients c = Coefficients::Zero();
  c.col(0) = value;
  return Polynomial2d(c);
}

Eigen::Vector2d Polynomial2d::value(double tau) const {
  Eigen::Vector2d result = coefficients_.col(kCoefficientCount - 1);
  for (int j = kCoefficientCount - 2; j >= 0; --j) {
    result = result * tau + coefficients_.col(j);  // Horner
  }
  return result;
}

Eigen::Vector2d Polynomial2d::derivative(double tau, int order) const {
  Eigen::Vector2d result = Eigen::Vector2d::Zero();
  for (int j = order; j < kCoefficientCount; ++j) {
    result += monomial_derivative(j, order, tau) * coefficients_.col(j);
  }
  return result;
}

Polynomial2d Polynomial2d::derivative() const {
  Coefficients d = Coefficients::Zero();
  for (int j = 1; j < kCoefficientCount; ++j) {
    d.col(j - 1) = static_cast<double>(j) * coefficients_.col(j);
  }
  return Polynomial2d(d);
}

double monomial_derivative(int power, int order, double tau) {
  if (order > power) {
    return 0.0;
  }
  double factor = 1.0;
  for (int k = 0; k < order; ++k) {
    factor *= static_cast<double>(power - k);
  }
  double tau_power = 1.0;
  for (int k = 0; k < power - order; ++k) {
    tau_power *= tau;
  }
  return factor * tau_power;
}

}  // namespace walk_planner
