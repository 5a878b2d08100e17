// Reading a servo's logged heat test (CSV).

#include "armcap/io/thermal_log.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

#include "armcap/core/error.hpp"
#include "io/input_file.hpp"

namespace armcap {

namespace {

std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::size_t begin = 0;;) {
    const std::size_t comma = line.find(',', begin);
    std::string_view f =
        line.substr(begin, comma == std::string_view::npos ? comma : comma - begin);
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
    while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r'))
      f.remove_suffix(1);
    out.push_back(f);
    if (comma == std::string_view::npos) return out;
    begin = comma + 1;
  }
}

}  // namespace

ThermalLog read_thermal_log(const std::string& path) {
  const std::string text = detail::read_input_file(path, "CSV");
  ThermalLog log;
  log.file = path;
  std::optional<std::size_t> t_col, temp_col, load_col;
  std::size_t columns = 0, line_number = 0, begin = 0;
  const auto fail = [&](const std::string& message) -> InputError {
    return InputError(path, "line " + std::to_string(line_number), message);
  };
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + begin, end - begin);
    begin = end + 1;
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    const std::vector<std::string_view> f = fields(line);
    if (!t_col) {  // the header
      columns = f.size();
      for (std::size_t i = 0; i < f.size(); ++i) {
        if (f[i] == "t") t_col = i;
        if (f[i] == "temperature") temp_col = i;
        if (f[i] == "current" || f[i] == "torque") {
          if (load_col) throw fail("gives both current and torque: keep one of them");
          load_col = i;
          log.logged_torque = f[i] == "torque";
        }
      }
      if (!t_col || !temp_col || !load_col)
        throw fail(
            "the header must name the columns t (s), temperature (°C) and current (A) or "
            "torque (N·m)");
      continue;
    }
    // One field more than the header is a number written with a decimal comma ("1,44"), which
    // would read as 1 and shift every field after it.
    if (f.size() != columns)
      throw fail("has " + std::to_string(f.size()) + " fields, the header " +
                 std::to_string(columns) +
                 (f.size() > columns ? " (a decimal comma? write numbers with a point)" : ""));
    if (log.t.size() == kMaxThermalLogRows)
      throw fail("is past the most rows a log may have, " + std::to_string(kMaxThermalLogRows));
    const auto number = [&](std::size_t column, const char* name) {
      const std::string_view s = f[column];
      double v = 0.0;
      const char* first = s.data() + (!s.empty() && s.front() == '+' ? 1 : 0);
      const auto [stop, ec] = std::from_chars(first, s.data() + s.size(), v);
      if (ec != std::errc{} || stop != s.data() + s.size() || s.empty() || !std::isfinite(v))
        throw fail(std::string(name) + " " + quoted_value(s) + " is not a finite number");
      return v;
    };
    const double t = number(*t_col, "t"), temperature = number(*temp_col, "temperature");
    const double load = number(*load_col, log.logged_torque ? "torque" : "current");
    if (!log.t.empty() && !(t > log.t.back()))
      throw fail("t must increase from row to row, got " + std::to_string(t) + " s after " +
                 std::to_string(log.t.back()) + " s");
    if (std::abs(t) > 1e7) throw fail("t beyond 10^7 s");
    if (temperature < -50.0 || temperature > 300.0)
      throw fail("temperature " + std::to_string(temperature) + " °C is outside -50..300 °C");
    if (std::abs(load) > 1e4) throw fail("current or torque beyond 10^4");
    log.t.push_back(t);
    log.temperature.push_back(temperature);
    log.load.push_back(load);
  }
  if (!t_col) throw InputError(path, "", "is empty: a header and rows are expected");
  if (log.t.size() < kMinThermalLogRows)
    throw InputError(path, "",
                     "has " + std::to_string(log.t.size()) + " rows; a fit needs at least " +
                         std::to_string(kMinThermalLogRows));
  return log;
}

}  // namespace armcap
