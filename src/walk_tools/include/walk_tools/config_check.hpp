#pragma once
// walk_launch --check: a process of a launch file run with its command line and --check-config
// (walk_runtime/node.hpp), so it reads and checks its own configuration and overrides, then exits
// (0 valid, 2 refused) without joining DDS. Only the process knows which keys and ranges it accepts.
#include <string>

#include "walk_tools/launch_file.hpp"

namespace walk::tools {

struct ConfigCheck {
  bool ok = false;
  std::string output;  // what the process printed, stdout and stderr
  std::string reason;  // when not ok: its error line, or why it did not answer
};

// Runs the process to its end; one that has not ended after `timeout_s` is killed and fails.
ConfigCheck check_config(const ProcessSpec& spec, double timeout_s = 60.0);

}  // namespace walk::tools
