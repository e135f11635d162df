#pragma once
// The laws' parameter schema is the one every process shares (walk_config/param_table.hpp); these are its
// names as the laws use them.
#include "walk_config/param_table.hpp"

namespace walk_control {

using walk::config::Edit;
using walk::config::ErrorMessage;
using walk::config::get_param_in;
using walk::config::ParamSpec;
using walk::config::ParamTable;
using walk::config::set_param_in;
using walk::config::validate_in;

}  // namespace walk_control
