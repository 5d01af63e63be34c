// SPDX-License-Identifier: MIT
// Base64 (RFC 4648, standard alphabet, '=' padding) for images embedded in JSON labels
// (LabelMe imageData and mask).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace graspkit::formats {

std::string EncodeBase64(std::string_view bytes);
// Nullopt when `text` is not base64; whitespace and missing padding are accepted.
std::optional<std::string> DecodeBase64(std::string_view text);

}  // namespace graspkit::formats
