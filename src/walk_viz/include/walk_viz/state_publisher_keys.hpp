#pragma once
// The state publisher's number keys (beside `urdf`): read by its main, rendered in docs/parameters.md.
#include "walk_config/param_table.hpp"

namespace walk_viz {

struct StatePublisherKeys {
  double rate_hz = 50.0;

  static const walk::config::ParamTable<StatePublisherKeys>& describe() {
    static const walk::config::ParamTable<StatePublisherKeys> table{
        {"rate_hz", "Hz", &StatePublisherKeys::rate_hz, 1.0, 1000.0, false,
         "each frame tree is published at this rate of sensor time (a viewer needs no more)"},
    };
    return table;
  }
};

}  // namespace walk_viz
