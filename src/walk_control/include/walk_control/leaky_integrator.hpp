#pragma once

#include "walk_control/param_table.hpp"

namespace walk_control {

/// Leaky integrator du/dt = kp*e - kr*u: the common form of every feedback layer of the paper
/// (eq. 2 force layer, eq. 6 bump layer, eq. 11 ankle orientation; eq. 15 with a leak added).
/// The kr term pulls u back to neutral, which is what makes a live switch-off smooth: a disabled layer
/// keeps stepping with e = 0 and u decays as exp(-kr t) instead of jumping (design-brief §1).
///
/// Discretised exactly for e held constant over the step (zero-order hold), so the result does not
/// depend on the tick rate for piecewise-constant errors:
///   u[k+1] = a*u[k] + b*e[k],   a = exp(-kr*dt),   b = kp*(1 - a)/kr   (b = kp*dt when kr = 0),
/// then clamped to [lower, upper]. Because the state is the output, the clamp is also the anti-wind-up.
class LeakyIntegrator {
 public:
  struct Gains {
    double kp = 0.0;  ///< [output unit / s per error unit]
    double kr = 0.0;  ///< [1/s]
  };
  /// Hard maxima: a gain above these (or negative, or not finite) is refused.
  struct GainMaxima {
    double kp_max = 0.0;
    double kr_max = 0.0;
  };
  struct OutputRange {
    double lower = 0.0;
    double upper = 0.0;
  };
  enum class StepStatus { kOk, kRejectedInput };
  /// kHold integrates without the kr term for this step (a layer holding its correction).
  enum class Leak { kOn, kHold };

  /// Inert integrator (zero gains and range); assign a configured one before use.
  LeakyIntegrator() = default;
  /// Throws std::invalid_argument naming the bad value (configuration time only).
  LeakyIntegrator(GainMaxima maxima, Gains gains, OutputRange range);

  ErrorMessage set_gains(Gains gains);
  ErrorMessage set_output_range(OutputRange range);

  /// One step of length dt_s with error e. A non-finite e or a dt_s that is not finite and > 0 leaves the
  /// output unchanged and returns kRejectedInput.
  StepStatus step(double error, double dt_s, Leak leak = Leak::kOn);

  double output() const { return output_; }
  /// Sets the state (clamped to the output range), e.g. 0 on activation.
  void reset(double value = 0.0);

  const Gains& gains() const { return gains_; }
  const OutputRange& output_range() const { return range_; }

 private:
  GainMaxima maxima_{};
  Gains gains_{};
  OutputRange range_{};
  double output_ = 0.0;
};

}  // namespace walk_control
