#include "walk_planner/dcm_segment.hpp"

#include <cmath>

namespace walk_planner {

Polynomial2d com_particular_solution(const Polynomial2d& dcm, double omega) {
  Polynomial2d::Coefficients sum = dcm.coefficients();
  Polynomial2d term = dcm;
  double weight = 1.0;
  for (int order = 1; order < Polynomial2d::kCoefficientCount; ++order) {
    term = term.derivative();
    weight *= -1.0 / omega;
    sum += weight * term.coefficients();
  }
  return Polynomial2d(sum);
}

namespace {

DcmSegment make_segment(double begin_s, double end_s, const Polynomial2d& dcm, const Eigen::Vector2d& exponential,
                        const Eigen::Vector2d& com_begin_xy, double omega, SegmentTag tag) {
  DcmSegment segment;
  segment.begin_s = begin_s;
  segment.end_s = end_s;
  segment.tag = tag;
  segment.dcm_polynomial = dcm;
  segment.com_polynomial = com_particular_solution(dcm, omega);
  segment.zmp_polynomial = Polynomial2d(dcm.coefficients() - dcm.derivative().coefficients() / omega);
  segment.dcm_exponential = exponential;
  // x(0) = Q(0) + E/2 + H must equal the CoM handed over by the previous segment.
  segment.com_decay = com_begin_xy - segment.com_polynomial.value(0.0) - 0.5 * exponential;
  return segment;
}

}  // namespace

DcmSegment make_exponential_segment(double begin_s, double end_s, const Eigen::Vector2d& vrp_xy,
                                    const Eigen::Vector2d& dcm_begin_xy, const Eigen::Vector2d& com_begin_xy,
                                    double omega, SegmentTag tag) {
  return make_segment(begin_s, end_s, Polynomial2d::constant(vrp_xy), dcm_begin_xy - vrp_xy, com_begin_xy, omega, tag);
}

DcmSegment make_polynomial_segment(double begin_s, double end_s, const Polynomial2d& dcm,
                                   const Eigen::Vector2d& com_begin_xy, double omega, SegmentTag tag) {
  return make_segment(begin_s, end_s, dcm, Eigen::Vector2d::Zero(), com_begin_xy, omega, tag);
}

DcmState evaluate_segment(const DcmSegment& segment, double t_s, double omega) {
  const double tau = t_s - segment.begin_s;
  // Standing segments end at +infinity and have E = 0: skip exp(omega tau) there (inf * 0 = NaN).
  const bool has_growth = (segment.dcm_exponential.array() != 0.0).any();
  const double growth = has_growth ? std::exp(omega * tau) : 0.0;
  const double decay = std::exp(-omega * tau);
  const Eigen::Vector2d& e = segment.dcm_exponential;
  const Eigen::Vector2d& h = segment.com_decay;
  DcmState state;
  state.dcm_xy = segment.dcm_polynomial.value(tau) + growth * e;
  state.dcm_velocity_xy = segment.dcm_polynomial.derivative(tau, 1) + omega * growth * e;
  state.dcm_acceleration_xy = segment.dcm_polynomial.derivative(tau, 2) + omega * omega * growth * e;
  state.zmp_xy = segment.zmp_polynomial.value(tau);
  state.com_xy = segment.com_polynomial.value(tau) + 0.5 * growth * e + decay * h;
  state.com_velocity_xy = segment.com_polynomial.derivative(tau, 1) + 0.5 * omega * growth * e - omega * decay * h;
  return state;
}

}  // namespace walk_planner
