#pragma once
// A cursor over a parsed JSON document that knows its JSON Pointer, so every check can
// report exactly where the bad value is.

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "armcap/core/error.hpp"
#include "armcap/core/units.hpp"

namespace armcap::detail {

/// Reads (read_input_file) and parses a JSON file (comments allowed). Throws InputError naming
/// the file when it is not a regular file, is larger than kMaxInputFileBytes, holds a NUL byte,
/// is not valid JSON
/// (with the line and column of a syntax error) or repeats a key in an object (with the key's
/// JSON Pointer).
nlohmann::json read_json_file(const std::string& path);

/// Parses `text` as read_json_file does its file's (comments allowed, a key twice refused);
/// errors name `path`.
nlohmann::json parse_json_text(const std::string& text, const std::string& path);

/// The longest name taken, in characters (UTF-8).
inline constexpr std::size_t kMaxNameLength = 200;

/// Why `name` is not a name armcap takes (more than kMaxNameLength characters, or a control
/// character: a tab, a line break), or "".
std::string name_problem(std::string_view name);

class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string file, std::string path = "")
      : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

  const nlohmann::json& json() const { return *value_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  /// The error for this value; `throw node.error(...)` where a return path must be visible.
  InputError error(const std::string& message) const;
  [[noreturn]] void fail(const std::string& message) const { throw error(message); }

  /// Checks this is an object whose keys are all in `known` (typos get a did-you-mean).
  void expect_object(std::initializer_list<std::string_view> known) const;
  /// Checks every one of `fields` is there, naming all that are missing at once (one missing is
  /// at's error, at its own pointer).
  void require(std::initializer_list<std::string_view> fields) const;
  bool has(std::string_view key) const;
  JsonNode at(std::string_view key) const;  // required member
  std::optional<JsonNode> find(std::string_view key) const;

  /// Checks this is an array of min..max elements; returns its size.
  std::size_t expect_array(std::size_t min, std::size_t max) const;
  JsonNode at(std::size_t index) const;

  std::string string() const;
  /// A name (of a robot, joint, actuator, task or sweep): a string of at most kMaxNameLength
  /// characters, so that every message quoting it stays one short line.
  std::string name() const;
  bool boolean() const;
  double number() const;  // finite JSON number
  long long integer(long long min, long long max) const;
  /// An SI number or a "VALUE UNIT" string of one of the dimensions; returns SI.
  double quantity(std::initializer_list<Dimension> dims) const;
  double quantity(Dimension dim) const { return quantity({dim}); }
  Eigen::Vector3d vector3(Dimension dim) const;

  /// Short rendering of the value for messages: "-1 kg", 3, [..].
  std::string shown() const;

 private:
  const nlohmann::json* value_;
  std::string file_;
  std::string path_;
};

}  // namespace armcap::detail
