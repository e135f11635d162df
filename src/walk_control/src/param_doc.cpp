#include "walk_control/param_doc.hpp"

#include <cstdio>

#include "walk_control/ankle_orientation_controller.hpp"
#include "walk_control/bump_foot_length_controller.hpp"
#include "walk_control/foot_force_controller.hpp"
#include "walk_control/foothold_keeper.hpp"
#include "walk_control/step_adjuster.hpp"
#include "walk_control/zmp_com_admittance.hpp"

namespace walk_control {
namespace detail {

std::string doc_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string doc_flag(double value) { return value != 0.0 ? "on" : "off"; }

std::string doc_cell(const char* text) {
  std::string out;
  for (const char* c = text; *c != '\0'; ++c) out += *c == '|' ? std::string("\\|") : std::string(1, *c);
  return out;
}

std::string doc_table_head(const char* process, const char* config_file, bool settable_over_dds) {
  const std::string how = settable_over_dds
                              ? std::string("; set live with `walkctl set ") + process +
                                    " NAME VALUE` (rows not live: after `walkctl disable " + process + "`).\n\n"
                              : std::string("; read when the process is configured.\n\n");
  return std::string("## ") + process + "\n\nConfig: `" + config_file + "`" + how +
         "| name | unit | default | range | live | meaning |\n|---|---|---|---|---|---|\n";
}

}  // namespace detail

std::string layer_parameter_tables_markdown() {
  const std::string geometry_head =
      "Its bump corners' geometry (`walk_control/bump_geometry.hpp`; read when the process is configured, not "
      "over DDS):\n\n| name | unit | default | range | live | meaning |\n|---|---|---|---|---|---|\n";
  return parameter_table_markdown<FootForceParams>("force_layer", "config/control/force_layer.yaml") +
         parameter_table_markdown<BumpFootLengthParams>("bump_layer", "config/control/bump_layer.yaml") +
         geometry_head + parameter_rows_markdown<BumpGeometryConfig>() +
         parameter_table_markdown<AnkleOrientationParams>("ankle_orientation",
                                                          "config/control/ankle_orientation.yaml") +
         geometry_head + parameter_rows_markdown<BumpGeometryConfig>() +
         parameter_table_markdown<ZmpComParams>("zmp_admittance", "config/control/zmp_admittance.yaml") +
         "The same process's step adjuster (`walk_control/step_adjuster.hpp`, off at `step_gain` 0):\n\n"
         "| name | unit | default | range | live | meaning |\n|---|---|---|---|---|---|\n" +
         parameter_rows_markdown<StepAdjusterParams>() +
         "\nIts foothold keeper (`walk_control/foothold_keeper.hpp`, off at `keep_gain` 0):\n\n"
         "| name | unit | default | range | live | meaning |\n|---|---|---|---|---|---|\n" +
         parameter_rows_markdown<FootholdKeeperParams>();
}

}  // namespace walk_control
