#include "walk_control/param_doc.hpp"

#include <cstdio>

#include "walk_control/ankle_orientation_controller.hpp"
#include "walk_control/bump_foot_length_controller.hpp"
#include "walk_control/foot_force_controller.hpp"
#include "walk_control/zmp_com_admittance.hpp"

namespace walk_control {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

/// A table cell: a '|' in the text would end it.
std::string cell(const char* text) {
  std::string out;
  for (const char* c = text; *c != '\0'; ++c) out += *c == '|' ? std::string("\\|") : std::string(1, *c);
  return out;
}

template <typename Params>
std::string table(const char* process, const char* config_file) {
  std::string out = std::string("## ") + process + "\n\nConfig: `" + config_file + "`; set live with `walkctl set " +
                    process + " NAME VALUE` (rows not live: after `walkctl disable " + process + "`).\n\n" +
                    "| name | unit | default | range | live | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& spec : Params::describe()) {
    out += std::string("| `") + spec.name + "` | " + spec.unit + " | " + number(spec.default_value()) + " | [" +
           number(spec.min) + ", " + number(spec.max) + "] | " + (spec.live_tunable ? "yes" : "no") + " | " +
           cell(spec.description) + " |\n";
  }
  return out + "\n";
}

}  // namespace

std::string parameter_tables_markdown() {
  return "# Layer parameters\n\n"
         "Generated from each layer's `ParamTable` (`walk_control/*_controller.hpp`, `zmp_com_admittance.hpp`) by\n"
         "`walk_param_doc > docs/parameters.md`; the `param_doc` test fails when this file is stale. The default\n"
         "is the Params struct's own; the files under `config/control/` may set other values within the range.\n\n" +
         table<FootForceParams>("force_layer", "config/control/force_layer.yaml") +
         table<BumpFootLengthParams>("bump_layer", "config/control/bump_layer.yaml") +
         table<AnkleOrientationParams>("ankle_orientation", "config/control/ankle_orientation.yaml") +
         table<ZmpComParams>("zmp_admittance", "config/control/zmp_admittance.yaml");
}

}  // namespace walk_control
