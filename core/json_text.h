// SPDX-License-Identifier: MIT
// JSON values as text for messages and outputs, without nlohmann's throw on strings that
// are not UTF-8 (yaml-cpp passes any bytes through: a YAML file read into JSON can carry
// them). Such bytes become U+FFFD.
#pragma once

#include <string>

namespace graspkit {

template <typename Json>
std::string JsonText(const Json& value, int indent = -1) {
  return value.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace graspkit
