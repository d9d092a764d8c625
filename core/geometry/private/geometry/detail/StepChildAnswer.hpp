#pragma once
/// @file
/// @brief What the STEP reader's child process (common/IsolatedCall.hpp) answers its parent:
/// OpenCASCADE's messages of the read and the translated shape, or the error, as bytes.

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/Diagnostics.hpp"
#include "common/Result.hpp"

namespace weldcell::geometry::detail {

/// @brief The shape OCCT's translation gave, serialised (BinTools), and the session length unit it
/// is in [m per unit].
struct ShapeBytes {
  double metresPerUnit = 1.0;
  std::string brep;
};

struct StepChildAnswer {
  /// OCCT's messages of the read, for the parent's diagnostics sink (source "occt").
  std::vector<Diagnostic> messages;
  /// The shape, or the read's error (the code and the message as in-process).
  Result<ShapeBytes> shape = Error::failed("no answer");
};

namespace child_answer {

inline void put(std::string& out, const void* data, std::size_t size) {
  out.append(static_cast<const char*>(data), size);
}
inline void putU64(std::string& out, std::uint64_t v) { put(out, &v, sizeof v); }
inline void putText(std::string& out, std::string_view s) {
  putU64(out, s.size());
  out.append(s);
}

/// Reads from the front of `in`; false (and `in` left as it is) when it is too short.
inline bool getU64(std::string_view& in, std::uint64_t& v) {
  if (in.size() < sizeof v) return false;
  std::memcpy(&v, in.data(), sizeof v);
  in.remove_prefix(sizeof v);
  return true;
}
inline bool getText(std::string_view& in, std::string& s) {
  std::uint64_t n = 0;
  std::string_view rest = in;
  if (!getU64(rest, n) || n > rest.size()) return false;
  s.assign(rest.substr(0, static_cast<std::size_t>(n)));
  in = rest.substr(static_cast<std::size_t>(n));
  return true;
}

}  // namespace child_answer

/// @brief The answer as bytes: the messages (severity, text), then 0 and the error's code and
/// message, or 1, the unit and the shape's bytes.
inline std::string encode(const StepChildAnswer& answer) {
  using namespace child_answer;
  std::string out;
  putU64(out, answer.messages.size());
  for (const Diagnostic& d : answer.messages) {
    putU64(out, static_cast<std::uint64_t>(d.severity));
    putText(out, d.message);
  }
  if (!answer.shape.ok()) {
    putU64(out, 0);
    putU64(out, static_cast<std::uint64_t>(answer.shape.error().code));
    putText(out, answer.shape.error().message);
    return out;
  }
  putU64(out, 1);
  put(out, &answer.shape->metresPerUnit, sizeof(double));
  out.append(answer.shape->brep);  // the rest
  return out;
}

/// @brief encode's bytes read back; nullopt when they are not an answer.
inline std::optional<StepChildAnswer> decode(std::string_view in) {
  using namespace child_answer;
  StepChildAnswer answer;
  std::uint64_t count = 0;
  if (!getU64(in, count) || count > in.size()) return std::nullopt;
  for (std::uint64_t i = 0; i < count; ++i) {
    std::uint64_t severity = 0;
    Diagnostic d;
    d.source = "occt";
    if (!getU64(in, severity) || severity > static_cast<std::uint64_t>(Severity::Error) || !getText(in, d.message))
      return std::nullopt;
    d.severity = static_cast<Severity>(severity);
    answer.messages.push_back(std::move(d));
  }
  std::uint64_t ok = 0;
  if (!getU64(in, ok) || ok > 1) return std::nullopt;
  if (ok == 0) {
    std::uint64_t code = 0;
    std::string message;
    if (!getU64(in, code) || code > static_cast<std::uint64_t>(Error::Code::Failed) || !getText(in, message) ||
        !in.empty())
      return std::nullopt;
    answer.shape = Error{static_cast<Error::Code>(code), std::move(message)};
    return answer;
  }
  ShapeBytes shape;
  if (in.size() < sizeof(double)) return std::nullopt;
  std::memcpy(&shape.metresPerUnit, in.data(), sizeof(double));
  in.remove_prefix(sizeof(double));
  shape.brep.assign(in);
  answer.shape = std::move(shape);
  return answer;
}

}  // namespace weldcell::geometry::detail
