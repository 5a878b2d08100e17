#include "io/json_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "armcap/core/error.hpp"
#include "core/text_distance.hpp"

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

}  // namespace

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read file");
  try {
    return nlohmann::json::parse(text.str(), nullptr, true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::exception& e) {  // syntax errors and number overflow
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line L, column C: ..."
    std::string what = e.what();
    const auto at = what.find("parse error");
    throw InputError(path, "",
                     "not valid JSON: " + (at == std::string::npos ? what : what.substr(at)));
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
      JsonNode(item.value(), file_, path_ + "/" + escape_pointer_token(item.key()))
          .fail("unknown field \"" + item.key() + "\"" + did_you_mean(item.key(), names));
    }
  }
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
  if (value_->is_number()) return number();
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
  std::string text =
      value_->is_string() ? "\"" + value_->get<std::string>() + "\"" : value_->dump();
  if (text.size() > 60) text.replace(57, std::string::npos, "...");
  return text;
}

}  // namespace armcap::detail
