#pragma once
// A distinct endpoint key per small number, for the writer binding and presence tests.
#include <cstdint>

#include "walk_runtime/writer_binding.hpp"

inline walk::runtime::EndpointKey key(std::uint8_t n) {
  walk::runtime::EndpointKey k{};
  k[15] = n;
  return k;
}
