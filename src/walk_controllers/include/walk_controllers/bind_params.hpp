#pragma once
// A controller's Params rows (walk_control::ParamTable: name, unit, range, live flag) are both its config
// schema and its live parameters: read each from the config (range-checked), then expose each over
// DDS, routed through the controller's own set_param so its validation is the one that applies. The
// node's table has already refused a row without the live flag while the layer is active, so what reaches
// the controller is an edit of a layer at rest or a live row: it is applied as a configure-time edit.
#include <type_traits>

#include "walk_config/param_table.hpp"
#include "walk_runtime/parameters.hpp"

namespace walk_controllers {

template <class Params>
Params params_from_config(const walk::config::ConfigReader& cfg) {
  Params params;
  walk::config::read_params(cfg, Params::describe(), params);
  if (auto error = params.validate()) throw walk::config::ConfigError(cfg.file() + ": " + *error);
  return params;
}

template <class Controller>
void declare_params(walk::runtime::ParameterTable& table, Controller& controller) {
  using Params = std::decay_t<decltype(controller.params())>;
  for (const auto& spec : Params::describe()) {
    table.declare(
        {spec.name, spec.unit, spec.min, spec.max, spec.live_tunable, spec.description},
        [&controller, spec] { return spec.get(controller.params()); },
        [&controller, spec](double value) {
          const auto error = controller.set_param(spec.name, value, walk_control::Edit::kConfigure);
          return error ? *error : std::string();
        });
  }
}

/// A layer's configure step for its controller: `controller` made anew from its Params rows in `cfg`, and
/// those rows declared as the node's parameters.
template <class Controller>
void configure_controller(Controller& controller, const walk::config::ConfigReader& cfg,
                          walk::runtime::ParameterTable& table) {
  using Params = std::decay_t<decltype(controller.params())>;
  controller = Controller(params_from_config<Params>(cfg));
  declare_params(table, controller);
}

}  // namespace walk_controllers
