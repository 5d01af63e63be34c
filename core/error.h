// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>

#include <tl/expected.hpp>

namespace graspkit {

// An expected failure of data or files: what went wrong, in which file, and where in it
// (a line, an XML element path, a JSON path). Printed as "path:where: message".
struct Error {
  std::string message;
  std::string path;   // file or folder the problem is in; empty when none
  std::string where;  // place inside it: "line 12", "annotation/object[3]/bndbox", "$.shapes[2]"

  std::string ToString() const;
  // Returns a copy whose message is prefixed with `context` ("reading VOC: ...").
  Error WithContext(const std::string& context) const;
};

template <typename T>
using Result = tl::expected<T, Error>;
using Status = tl::expected<void, Error>;

inline tl::unexpected<Error> Fail(std::string message, std::string path = {}, std::string where = {}) {
  return tl::unexpected<Error>(Error{std::move(message), std::move(path), std::move(where)});
}
inline tl::unexpected<Error> Fail(std::string message, const std::filesystem::path& path,
                                  std::string where = {}) {
  return Fail(std::move(message), path.string(), std::move(where));
}
inline tl::unexpected<Error> Fail(Error error) { return tl::unexpected<Error>(std::move(error)); }

// `text` as a message can show it: control characters (NUL included) as \xNN.
std::string Printable(const std::string& text);

// Thrown for broken preconditions inside the code (a caller's bug), never for bad data.
class InvalidArgument : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace graspkit

// GRASPKIT_CHECK(cond, "message"): throws graspkit::InvalidArgument naming file and line.
#define GRASPKIT_CHECK(cond, message)                                                     \
  do {                                                                                    \
    if (!(cond)) {                                                                        \
      throw ::graspkit::InvalidArgument(std::string(__FILE__) + ":" +                     \
                                        std::to_string(__LINE__) + ": check failed: " #cond \
                                        ": " + std::string(message));                     \
    }                                                                                     \
  } while (false)

// GRASPKIT_TRY(var, expr): evaluates a Result expression, returns its error on failure.
#define GRASPKIT_CONCAT_INNER(a, b) a##b
#define GRASPKIT_CONCAT(a, b) GRASPKIT_CONCAT_INNER(a, b)
#define GRASPKIT_TRY(var, expr)                                        \
  auto GRASPKIT_CONCAT(graspkit_try_, __LINE__) = (expr);              \
  if (!GRASPKIT_CONCAT(graspkit_try_, __LINE__))                       \
    return ::tl::unexpected(std::move(GRASPKIT_CONCAT(graspkit_try_, __LINE__)).error()); \
  var = std::move(*GRASPKIT_CONCAT(graspkit_try_, __LINE__))
// GRASPKIT_RETURN_IF_ERROR(status_expr): returns the error of a Status on failure.
#define GRASPKIT_RETURN_IF_ERROR(expr)                                 \
  do {                                                                 \
    auto graspkit_status = (expr);                                     \
    if (!graspkit_status) return ::tl::unexpected(std::move(graspkit_status).error()); \
  } while (false)
