// SPDX-License-Identifier: MIT
#include "core/error.h"

namespace graspkit {

std::string Error::ToString() const {
  std::string out;
  if (!path.empty()) out += path + ":";
  if (!where.empty()) out += where + ":";
  if (!out.empty()) out += " ";
  return out + message;
}

Error Error::WithContext(const std::string& context) const {
  Error copy = *this;
  copy.message = context + ": " + message;
  return copy;
}

}  // namespace graspkit
