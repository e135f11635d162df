#pragma once
// The planner process's own keys (the top level of its config, beside `urdf` and the `gait:` section,
// whose rows are GaitConfig's): read by walk_planner's main, rendered in docs/parameters.md.
#include "walk_config/param_table.hpp"

namespace walk_planner {

struct PlannerKeys {
  double auto_start_s = -1.0;  ///< start the walk by itself at this sensor time; -1 = wait for walkctl

  static const walk::config::ParamTable<PlannerKeys>& describe() {
    static const walk::config::ParamTable<PlannerKeys> table{
        {"auto_start_s", "s", &PlannerKeys::auto_start_s, -1.0, 1e6, false,
         "start the walk by itself at this sensor time (scripted experiments); -1 = wait for `walkctl walk start`"},
    };
    return table;
  }
};

}  // namespace walk_planner
