#pragma once
// What every feedback law's core shares: its Params, checked against their ParamTable rows when the law is
// built (std::invalid_argument naming the law) and on every edit, and pushed into the law's integrators by
// Derived::apply_params() after each accepted edit. A live edit (the default) refuses rows without the
// live flag; Edit::kConfigure, for a layer that is not running, takes every row.
#include <stdexcept>
#include <string>
#include <string_view>

#include "walk_control/param_table.hpp"

namespace walk_control {

template <class Derived, class Params>
class ParameterisedLaw {
 public:
  ErrorMessage set_param(std::string_view name, double value, Edit edit = Edit::kLive) {
    if (auto error = set_param_in(params_, Params::describe(), name, value, edit)) return error;
    static_cast<Derived*>(this)->apply_params();
    return std::nullopt;
  }
  const Params& params() const { return params_; }

 protected:
  ParameterisedLaw(const Params& params, const char* law_name) : params_(params) {
    if (auto error = validate_in(params_, Params::describe()))
      throw std::invalid_argument(std::string(law_name) + ": " + *error);
  }

  Params params_;
};

}  // namespace walk_control
