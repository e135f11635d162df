#include "walk_planner/dcm_transition.hpp"

#include <cmath>

#include <Eigen/LU>

namespace walk_planner {

namespace {

constexpr int kN = Polynomial2d::kCoefficientCount;
using Matrix7 = Eigen::Matrix<double, kN, kN>;
using Rhs7 = Eigen::Matrix<double, kN, 2>;

// The system is built in normalised time s = tau / T (so all entries are O(1) whatever T is) and
// the coefficients are scaled back: c_j = b_j / T^j.

/// Rows 0..5: position, velocity, acceleration at s = 0 and s = 1 (derivatives scaled by T^k).
void fill_boundary_rows(const DcmBoundary& begin, const DcmBoundary& end, double duration_s, Matrix7& a, Rhs7& rhs) {
  const DcmBoundary* ends[2] = {&begin, &end};
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 0.0 : 1.0;
    const Eigen::Vector2d values[3] = {ends[side]->position, ends[side]->velocity * duration_s,
                                       ends[side]->acceleration * duration_s * duration_s};
    for (int order = 0; order < 3; ++order) {
      const int row = 3 * side + order;
      for (int j = 0; j < kN; ++j) {
        a(row, j) = monomial_derivative(j, order, s);
      }
      rhs.row(row) = values[order].transpose();
    }
  }
}

Polynomial2d unscale(const Rhs7& normalised, double duration_s) {
  Polynomial2d::Coefficients c;
  double scale = 1.0;
  for (int j = 0; j < kN; ++j) {
    c.col(j) = normalised.row(j).transpose() * scale;
    scale /= duration_s;
  }
  return Polynomial2d(c);
}

double factorial_ratio(int power, int order) { return monomial_derivative(power, order, 1.0); }

}  // namespace

DcmBoundary exponential_boundary(const Eigen::Vector2d& dcm_xy, const Eigen::Vector2d& vrp_xy, double omega) {
  DcmBoundary b;
  b.position = dcm_xy;
  b.velocity = omega * (dcm_xy - vrp_xy);
  b.acceleration = omega * b.velocity;
  return b;
}

Polynomial2d plan_dcm_transition(const DcmBoundary& begin, const DcmBoundary& end, double duration_s) {
  Matrix7 a = Matrix7::Zero();
  Rhs7 rhs = Rhs7::Zero();
  fill_boundary_rows(begin, end, duration_s, a, rhs);
  // Quintic: six conditions on the first six coefficients, the sixth-order one stays zero.
  Rhs7 normalised = Rhs7::Zero();
  normalised.topRows<6>() = a.topLeftCorner<6, 6>().fullPivLu().solve(rhs.topRows<6>());
  return unscale(normalised, duration_s);
}

Polynomial2d plan_dcm_stop(const DcmBoundary& begin, const Eigen::Vector2d& com_begin_xy,
                           const Eigen::Vector2d& rest_xy, double duration_s, double omega) {
  DcmBoundary end;
  end.position = rest_xy;
  Matrix7 a = Matrix7::Zero();
  Rhs7 rhs = Rhs7::Zero();
  fill_boundary_rows(begin, end, duration_s, a, rhs);
  // CoM at the end: x(T) = Q(T) + (x0 - Q(0)) e^{-omega T}, Q = sum_k (-1/omega)^k P^(k).
  // For the normalised monomial s^j: T^-j Q_j(T) = sum_k (-lambda)^k j!/(j-k)!, T^-j Q_j(0) = (-lambda)^j j!,
  // lambda = 1 / (omega T).
  const double lambda = 1.0 / (omega * duration_s);
  const double decay = std::exp(-omega * duration_s);
  for (int j = 0; j < kN; ++j) {
    double at_end = 0.0;
    double weight = 1.0;
    for (int k = 0; k <= j; ++k) {
      at_end += weight * factorial_ratio(j, k);
      weight *= -lambda;
    }
    const double at_begin = std::pow(-lambda, j) * factorial_ratio(j, j);
    a(6, j) = at_end - decay * at_begin;
  }
  rhs.row(6) = (rest_xy - decay * com_begin_xy).transpose();
  return unscale(a.fullPivLu().solve(rhs), duration_s);
}

}  // namespace walk_planner
