#include "io/json_reader.hpp"

#include "armcap/io/json_values.hpp"
#include "io/input_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "armcap/core/error.hpp"
#include "armcap/core/text_distance.hpp"

namespace armcap::detail {

namespace {

// RFC 6901: "~" and "/" in a key are escaped.
std::string escape_pointer_token(std::string_view key) {
  std::string out;
  for (const char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string type_name(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::object:
      return "an object";
    default:
      return "a number";
  }
}

// Refuses duplicate keys while parsing, naming the key's JSON Pointer (the parsed document
// would silently keep the last value). The parser reports each container's start and end, each
// key and each primitive value, so a stack of frames knows the path at every key.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(std::string path) : path_(std::move(path)) {}

  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        count_element();
        frames_.push_back({event == Event::array_start, -1, "", {}});
        break;
      case Event::object_end:
      case Event::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case Event::key: {
        Frame& top = frames_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second)
          throw InputError(path_, pointer(), "the key " + quoted_value(top.key) + " appears twice");
        break;
      }
      case Event::value:
        count_element();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array;
    long long index;  // the current element, arrays
    std::string key;  // the current key, objects
    std::set<std::string> keys;
  };

  void count_element() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }

  std::string pointer() const {
    std::string out;
    for (const Frame& f : frames_)
      out += "/" + (f.array ? std::to_string(f.index) : escape_pointer_token(f.key));
    return out;
  }

  std::string path_;
  std::vector<Frame> frames_;
};

// The offset of the first number token of `text` that a double cannot hold (nlohmann reports
// the overflow without a position); strings and comments are skipped.
std::size_t overflowing_number(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '"') {  // a string, escapes included
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
      ++i;
    } else if (c == '/' && i + 1 < text.size() && (text[i + 1] == '/' || text[i + 1] == '*')) {
      const bool line = text[i + 1] == '/';
      const auto end = text.find(line ? "\n" : "*/", i + 2);
      i = end == std::string::npos ? text.size() : end + (line ? 1 : 2);
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      const std::size_t start = i;
      while (i < text.size() &&
             std::string_view("+-.eE0123456789").find(text[i]) != std::string_view::npos)
        ++i;
      if (!std::isfinite(std::strtod(text.substr(start, i - start).c_str(), nullptr))) return start;
    } else {
      ++i;
    }
  }
  return text.size();
}

// nlohmann's message without its exception tag, its parser state and the raw bytes it last read
// (which may be invalid UTF-8): "[json.exception.parse_error.101] parse error at line 3, column
// 12: syntax error while parsing value - invalid string: ill-formed UTF-8 byte; last read: '..'"
// becomes "at line 3, column 12: invalid string: ill-formed UTF-8 byte".
std::string parse_error_text(const std::string& what) {
  std::string out = what;
  if (const auto at = out.find("parse error at "); at != std::string::npos)
    out = "at " + out.substr(at + 15);
  for (const char* state :
       {"syntax error while parsing value - ", "syntax error while parsing object key - ",
        "syntax error while parsing object separator - ", "syntax error while parsing object - ",
        "syntax error while parsing array - "})
    if (const auto at = out.find(state); at != std::string::npos)
      out.erase(at, std::string_view(state).size());
  if (const auto at = out.find("; last read: "); at != std::string::npos) out.erase(at);
  return out;
}

}  // namespace

nlohmann::json read_json_file(const std::string& path) {
  return parse_json_text(read_input_file(path, "JSON"), path);
}

nlohmann::json parse_json_text(const std::string& text, const std::string& path) {
  try {
    return nlohmann::json::parse(text, DuplicateKeyCheck(path), true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::out_of_range&) {  // a number beyond a double
    const std::size_t at = overflowing_number(text);
    const std::string token = text.substr(at, text.find_first_of(",]} \t\r\n", at) - at);
    throw InputError(path, "",
                     "not valid JSON: at " + line_column(text, at) + ": the number " +
                         quoted_value(token) + " is beyond the range of a double");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, "", "not valid JSON: " + parse_error_text(e.what()));
  }
}

InputError JsonNode::error(const std::string& message) const {
  return InputError(file_, path_.empty() ? "/" : path_, message);
}

void JsonNode::expect_object(std::initializer_list<std::string_view> known) const {
  if (!value_->is_object()) fail("must be an object, got " + type_name(*value_));
  std::vector<std::string> names(known.begin(), known.end());
  for (const auto& item : value_->items()) {
    bool found = false;
    for (const auto& k : known) found = found || item.key() == k;
    if (!found) {
      // A likely typo is named; otherwise every field the object takes, so none is guessed.
      std::string hint = did_you_mean(item.key(), names);
      if (hint.empty()) {
        hint = "; the fields here are ";
        for (std::size_t i = 0; i < names.size(); ++i)
          hint += (i == 0 ? "" : ", ") + quoted_value(names[i]);
      }
      JsonNode(item.value(), file_, path_ + "/" + escape_pointer_token(item.key()))
          .fail("unknown field " + quoted_value(item.key()) + hint);
    }
  }
}

void JsonNode::require(std::initializer_list<std::string_view> fields) const {
  if (!value_->is_object()) fail("must be an object, got " + type_name(*value_));
  std::vector<std::string> missing;
  for (const auto& f : fields)
    if (!has(f)) missing.push_back(quoted_value(f));
  if (missing.size() == 1)
    at(*std::find_if(fields.begin(), fields.end(), [&](auto f) { return !has(f); }));
  if (missing.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < missing.size(); ++i)
    list += (i == 0 ? "" : i + 1 == missing.size() ? " and " : ", ") + missing[i];
  fail("missing required fields " + list);
}

bool JsonNode::has(std::string_view key) const {
  return value_->is_object() && value_->contains(key);
}

JsonNode JsonNode::at(std::string_view key) const {
  const std::string child = path_ + "/" + escape_pointer_token(key);
  if (!has(key))
    throw InputError(file_, child, "missing required field \"" + std::string(key) + "\"");
  return JsonNode((*value_)[std::string(key)], file_, child);
}

std::optional<JsonNode> JsonNode::find(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return at(key);
}

std::size_t JsonNode::expect_array(std::size_t min, std::size_t max) const {
  if (!value_->is_array()) fail("must be an array, got " + type_name(*value_));
  const std::size_t n = value_->size();
  if (n < min || n > max) {
    const std::string range =
        min == max ? std::to_string(min) : std::to_string(min) + " to " + std::to_string(max);
    fail("must have " + range + " elements, got " + std::to_string(n));
  }
  return n;
}

JsonNode JsonNode::at(std::size_t index) const {
  return JsonNode((*value_)[index], file_, path_ + "/" + std::to_string(index));
}

std::string JsonNode::string() const {
  if (!value_->is_string()) fail("must be a string, got " + type_name(*value_));
  return value_->get<std::string>();
}

std::string name_problem(std::string_view name) {
  // A tab or a line break in a name would break the line of every table and message quoting it.
  for (const char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F)
      return "must be a name without control characters (tabs, line breaks), got " +
             quoted_value(name);
  const auto characters =
      static_cast<std::size_t>(std::count_if(name.begin(), name.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
      }));
  if (characters <= kMaxNameLength) return "";
  return "must be a name of at most " + std::to_string(kMaxNameLength) + " characters, got " +
         std::to_string(characters) + ": " + quoted_value(name);
}

std::string JsonNode::name() const {
  std::string text = string();
  if (const std::string problem = name_problem(text); !problem.empty()) fail(problem);
  return text;
}

bool JsonNode::boolean() const {
  if (!value_->is_boolean()) fail("must be true or false, got " + type_name(*value_));
  return value_->get<bool>();
}

double JsonNode::number() const {
  if (!value_->is_number()) fail("must be a number, got " + type_name(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("must be a finite number, got " + shown());
  return v;
}

long long JsonNode::integer(long long min, long long max) const {
  if (!value_->is_number_integer()) {
    if (value_->is_number_float()) fail("must be a whole number, got " + shown());
    fail("must be a whole number, got " + type_name(*value_));
  }
  const long long v = value_->get<long long>();
  if (v < min || v > max)
    fail("must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " +
         std::to_string(v));
  return v;
}

namespace {
std::string expected_text(std::initializer_list<Dimension> dims) {
  std::string out;
  for (const Dimension d : dims) {
    out += (out.empty() ? "" : " or ") + dimension_phrase(d);
    const auto si = si_unit(d);
    if (!si.empty()) out += " (SI number in " + std::string(si) + ", or \"VALUE UNIT\")";
  }
  return out;
}
}  // namespace

double JsonNode::quantity(std::initializer_list<Dimension> dims) const {
  if (value_->is_number()) {
    // A plain number may be any of the dimensions (a joint value before the joint's type is
    // known): it must fit one of their ranges.
    const double v = number();
    std::string first_error;
    for (const Dimension d : dims) try {
        check_quantity_range(v, d);
        return v;
      } catch (const std::invalid_argument& e) {
        if (first_error.empty()) first_error = e.what();
      }
    fail(first_error);
  }
  if (!value_->is_string()) fail("must be " + expected_text(dims) + ", got " + type_name(*value_));
  try {
    return parse_quantity_text(value_->get<std::string>(), dims).si_value;
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
}

Eigen::Vector3d JsonNode::vector3(Dimension dim) const {
  expect_array(3, 3);
  return {at(std::size_t{0}).quantity(dim), at(std::size_t{1}).quantity(dim),
          at(std::size_t{2}).quantity(dim)};
}

std::string JsonNode::shown() const {
  if (value_->is_string()) return quoted_value(value_->get<std::string>());
  std::string text = json_text(*value_, -1);
  if (text.size() > kQuotedLength) text.replace(kQuotedLength - 3, std::string::npos, "...");
  return text;
}

}  // namespace armcap::detail
