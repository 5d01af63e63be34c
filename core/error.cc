// SPDX-License-Identifier: MIT
#include "core/error.h"

#include <fmt/format.h>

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

std::string Printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (byte < 0x20 || byte == 0x7f) out += fmt::format("\\x{:02x}", byte);
    else out += ch;
  }
  return out;
}

}  // namespace graspkit
