#include "armcap/core/units.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "armcap/core/error.hpp"
#include "armcap/core/text_distance.hpp"

namespace armcap {

namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kKgfCm = kStandardGravity * 0.01;

enum class Scale { Linear, SecondsPer60Degrees };

struct UnitSpec {
  std::string_view name;
  Dimension dimension;
  double factor;  // SI value of one unit
  Scale scale = Scale::Linear;
  double offset = 0.0;  // added after the factor: temperature scales whose zero is not 0 °C
};

// Every accepted spelling. Variants with "·", "⋅", "²" and "°" are folded into these by
// normalize_unit() before the look-up.
constexpr UnitSpec kUnits[] = {
    {"m", Dimension::Length, 1.0},
    {"cm", Dimension::Length, 1e-2},
    {"mm", Dimension::Length, 1e-3},
    {"rad", Dimension::Angle, 1.0},
    {"deg", Dimension::Angle, kDeg},
    {"kg", Dimension::Mass, 1.0},
    {"g", Dimension::Mass, 1e-3},
    {"s", Dimension::Time, 1.0},
    {"ms", Dimension::Time, 1e-3},
    {"min", Dimension::Time, 60.0},
    {"h", Dimension::Time, 3600.0},
    {"N*m", Dimension::Torque, 1.0},
    {"Nm", Dimension::Torque, 1.0},
    {"N*cm", Dimension::Torque, 1e-2},
    {"N*mm", Dimension::Torque, 1e-3},
    {"kgf*cm", Dimension::Torque, kKgfCm},
    {"kg*cm", Dimension::Torque, kKgfCm},
    {"kgcm", Dimension::Torque, kKgfCm},
    {"N", Dimension::Force, 1.0},
    {"kgf", Dimension::Force, kStandardGravity},
    {"rad/s", Dimension::AngularVelocity, 1.0},
    {"deg/s", Dimension::AngularVelocity, kDeg},
    {"rpm", Dimension::AngularVelocity, 2.0 * kPi / 60.0},
    {"s/60deg", Dimension::AngularVelocity, kPi / 3.0, Scale::SecondsPer60Degrees},
    {"m/s", Dimension::LinearVelocity, 1.0},
    {"cm/s", Dimension::LinearVelocity, 1e-2},
    {"mm/s", Dimension::LinearVelocity, 1e-3},
    {"rad/s^2", Dimension::AngularAcceleration, 1.0},
    {"deg/s^2", Dimension::AngularAcceleration, kDeg},
    {"m/s^2", Dimension::LinearAcceleration, 1.0},
    {"mm/s^2", Dimension::LinearAcceleration, 1e-3},
    {"kg*m^2", Dimension::Inertia, 1.0},
    {"kg*cm^2", Dimension::Inertia, 1e-4},
    {"kg*mm^2", Dimension::Inertia, 1e-6},
    {"g*cm^2", Dimension::Inertia, 1e-7},
    {"g*mm^2", Dimension::Inertia, 1e-9},
    {"V", Dimension::Voltage, 1.0},
    {"N*m*s/rad", Dimension::RotaryDamping, 1.0},
    {"N*m*s", Dimension::RotaryDamping, 1.0},
    {"kg*m^2/s", Dimension::RotaryDamping, 1.0},
    {"N*m/rad", Dimension::RotaryStiffness, 1.0},
    {"N*m/deg", Dimension::RotaryStiffness, 180.0 / kPi},
    {"N*s/m", Dimension::LinearDamping, 1.0},
    {"W", Dimension::Power, 1.0},
    {"A", Dimension::Current, 1.0},
    {"mA", Dimension::Current, 1e-3},
    {"C", Dimension::Charge, 1.0},
    {"Ah", Dimension::Charge, 3600.0},
    {"mAh", Dimension::Charge, 3.6},
    {"degC", Dimension::Temperature, 1.0},
    {"K", Dimension::Temperature, 1.0, Scale::Linear, kAbsoluteZeroCelsius},
    {"degF", Dimension::Temperature, 5.0 / 9.0, Scale::Linear, -32.0 * 5.0 / 9.0},
    {"K/W", Dimension::ThermalResistance, 1.0},
    {"degC/W", Dimension::ThermalResistance, 1.0},
    {"ohm", Dimension::Resistance, 1.0},
    {"mohm", Dimension::Resistance, 1e-3},
};

std::string normalize_unit(std::string_view raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const auto rest = raw.substr(i);
    if (rest.starts_with("\xC2\xB7")) {  // U+00B7 middle dot
      out += '*';
      ++i;
    } else if (rest.starts_with("\xE2\x8B\x85")) {  // U+22C5 dot operator
      out += '*';
      i += 2;
    } else if (rest.starts_with("\xC2\xB2")) {  // U+00B2 superscript two
      out += "^2";
      ++i;
    } else if (rest.starts_with("\xC2\xB0")) {  // U+00B0 degree sign
      out += "deg";
      ++i;
    } else if (rest.starts_with("\xCE\xA9")) {  // U+03A9 capital omega
      out += "ohm";
      ++i;
    } else if (rest.starts_with("\xE2\x84\xA6")) {  // U+2126 ohm sign
      out += "ohm";
      i += 2;

    } else {
      out += raw[i];
    }
  }
  return out;
}

const UnitSpec* find_unit(std::string_view name) {
  for (const auto& u : kUnits)
    if (u.name == name) return &u;
  return nullptr;
}

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::vector<std::string> all_unit_names() {
  std::vector<std::string> names;
  for (const auto& u : kUnits) names.emplace_back(u.name);
  return names;
}

}  // namespace

std::string_view dimension_name(Dimension d) {
  switch (d) {
    case Dimension::Dimensionless:
      return "plain number";
    case Dimension::Length:
      return "length";
    case Dimension::Angle:
      return "angle";
    case Dimension::Mass:
      return "mass";
    case Dimension::Time:
      return "time";
    case Dimension::Torque:
      return "torque";
    case Dimension::Force:
      return "force";
    case Dimension::AngularVelocity:
      return "angular velocity";
    case Dimension::LinearVelocity:
      return "linear velocity";
    case Dimension::AngularAcceleration:
      return "angular acceleration";
    case Dimension::LinearAcceleration:
      return "linear acceleration";
    case Dimension::Inertia:
      return "moment of inertia";
    case Dimension::Voltage:
      return "voltage";
    case Dimension::RotaryDamping:
      return "rotary viscous friction";
    case Dimension::RotaryStiffness:
      return "rotary stiffness";
    case Dimension::LinearDamping:
      return "linear viscous friction";
    case Dimension::Power:
      return "power";
    case Dimension::Current:
      return "current";
    case Dimension::Charge:
      return "charge";
    case Dimension::Temperature:
      return "temperature";
    case Dimension::ThermalResistance:
      return "thermal resistance";
    case Dimension::Resistance:
      return "resistance";
  }
  return "quantity";
}

std::string dimension_phrase(Dimension d) {
  const std::string_view name = dimension_name(d);
  const bool vowel = std::string_view("aeiou").find(name.front()) != std::string_view::npos;
  return (vowel ? "an " : "a ") + std::string(name);
}

std::string_view si_unit(Dimension d) {
  switch (d) {
    case Dimension::Dimensionless:
      return "";
    case Dimension::Length:
      return "m";
    case Dimension::Angle:
      return "rad";
    case Dimension::Mass:
      return "kg";
    case Dimension::Time:
      return "s";
    case Dimension::Torque:
      return "N·m";
    case Dimension::Force:
      return "N";
    case Dimension::AngularVelocity:
      return "rad/s";
    case Dimension::LinearVelocity:
      return "m/s";
    case Dimension::AngularAcceleration:
      return "rad/s²";
    case Dimension::LinearAcceleration:
      return "m/s²";
    case Dimension::Inertia:
      return "kg·m²";
    case Dimension::Voltage:
      return "V";
    case Dimension::RotaryDamping:
      return "N·m·s/rad";
    case Dimension::RotaryStiffness:
      return "N·m/rad";
    case Dimension::LinearDamping:
      return "N·s/m";
    case Dimension::Power:
      return "W";
    case Dimension::Current:
      return "A";
    case Dimension::Charge:
      return "C";
    case Dimension::Temperature:
      return "°C";
    case Dimension::ThermalResistance:
      return "K/W";
    case Dimension::Resistance:
      return "ohm";
  }
  return "";
}

std::vector<std::string> accepted_units(Dimension d) {
  std::vector<std::string> names;
  for (const auto& u : kUnits)
    if (u.dimension == d) names.emplace_back(u.name);
  return names;
}

QuantityRange quantity_range(Dimension d) {
  // Generous for any arm a person builds, far inside what a double holds: the largest products
  // of them (a 10 t payload at 100 m swung at 10⁴ rad/s) stay below 10²⁰. Only times have a
  // smallest magnitude, as motions are divided by their durations; any other small value is
  // taken (URDF files hold round-off such as 1.7e-16 m), and a quotient that overflows
  // anyway is caught where it is formed.
  constexpr double kTiny = 0.0;
  switch (d) {
    case Dimension::Dimensionless:
      return {kTiny, 1e6};
    case Dimension::Length:
      return {kTiny, 100.0};
    case Dimension::Angle:
      return {kTiny, 1e3};
    case Dimension::Mass:
      return {kTiny, 1e4};
    case Dimension::Time:
      return {1e-6, 1e6};
    case Dimension::Torque:
      return {kTiny, 1e5};
    case Dimension::Force:
      return {kTiny, 1e6};
    case Dimension::AngularVelocity:
      return {kTiny, 1e4};
    case Dimension::LinearVelocity:
      return {kTiny, 1e3};
    case Dimension::AngularAcceleration:
      return {kTiny, 1e7};
    case Dimension::LinearAcceleration:
      return {kTiny, 1e5};
    case Dimension::Inertia:
      return {kTiny, 1e7};
    case Dimension::Voltage:
      return {kTiny, 1e3};
    case Dimension::RotaryDamping:
      return {kTiny, 1e5};
    case Dimension::RotaryStiffness:
      return {kTiny, 1e8};
    case Dimension::LinearDamping:
      return {kTiny, 1e6};
    case Dimension::Power:
      return {kTiny, 1e7};
    case Dimension::Current:
      return {kTiny, 1e4};
    case Dimension::Charge:
      return {kTiny, 1e9};
    case Dimension::Temperature:
      return {kTiny, 1e4};
    case Dimension::ThermalResistance:
      return {kTiny, 1e4};
    case Dimension::Resistance:
      return {kTiny, 1e6};
  }
  return {kTiny, 1e6};
}

void check_quantity_range(double v, Dimension d) {
  const QuantityRange r = quantity_range(d);
  const double m = std::abs(v);
  if (m <= r.largest && (m == 0.0 || m >= r.smallest)) return;
  std::string unit(si_unit(d));
  if (!unit.empty()) unit.insert(0, " ");
  const auto g = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return std::string(buf);
  };
  const std::string range = r.smallest > 0.0 ? "0 or " + g(r.smallest) + unit + " to " : "up to ";
  throw std::invalid_argument(
      g(v) + unit + " is outside the accepted range of " + dimension_phrase(d) + ": " + range +
      g(r.largest) + unit +
      " in magnitude (see \"Accepted ranges\" in docs/file-formats.md); check the "
      "unit");
}

ParsedQuantity parse_quantity_text(std::string_view text) {
  const std::string s = trim(text);
  double value = 0.0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  const char* number_begin = (begin != end && *begin == '+') ? begin + 1 : begin;
  const auto [stop, ec] = std::from_chars(number_begin, end, value);
  if (ec == std::errc::result_out_of_range)
    throw std::invalid_argument(quoted_value(s) + " holds a number beyond a double's range");
  if (ec != std::errc{} || stop == number_begin)
    throw std::invalid_argument(quoted_value(s) + " does not start with a number");
  if (!std::isfinite(value))
    throw std::invalid_argument(quoted_value(s) + " is not a finite number");
  const std::string unit = normalize_unit(trim(std::string_view(stop, end - stop)));
  if (unit.empty())
    throw std::invalid_argument(quoted_value(s) +
                                " has no unit; write \"VALUE UNIT\" or give a plain SI number");
  const UnitSpec* spec = find_unit(unit);
  if (!spec)
    throw std::invalid_argument("unknown unit " + quoted_value(unit) + " in " + quoted_value(s) +
                                did_you_mean(unit, all_unit_names()));
  if (spec->scale == Scale::SecondsPer60Degrees) {
    if (!(value > 0.0))
      throw std::invalid_argument(quoted_value(s) + ": seconds per 60° must be positive");
    const ParsedQuantity q{spec->factor / value, spec->dimension};
    check_quantity_range(q.si_value, q.dimension);
    return q;
  }
  const ParsedQuantity q{value * spec->factor + spec->offset, spec->dimension};
  // A finite number whose conversion overflows ("1e308 mAh" is 3.6e308 C) is named as written.
  if (!std::isfinite(q.si_value)) {
    char most[32];
    std::snprintf(most, sizeof most, "%g", quantity_range(q.dimension).largest);
    throw std::invalid_argument(
        quoted_value(s) + " is outside the accepted range of " + dimension_phrase(q.dimension) +
        ": up to " + most + " " + std::string(si_unit(q.dimension)) +
        " in magnitude (see \"Accepted ranges\" in docs/file-formats.md); check "
        "the unit");
  }
  check_quantity_range(q.si_value, q.dimension);
  if (q.dimension == Dimension::Temperature && q.si_value < kAbsoluteZeroCelsius)
    throw std::invalid_argument(quoted_value(s) + " is below absolute zero");
  return q;
}

ParsedQuantity parse_quantity_text(std::string_view text,
                                   std::initializer_list<Dimension> allowed) {
  const ParsedQuantity q = parse_quantity_text(text);
  for (const Dimension d : allowed)
    if (q.dimension == d) return q;
  std::string expected;
  std::vector<std::string> units;
  for (const Dimension d : allowed) {
    expected += (expected.empty() ? "" : " or ") + dimension_phrase(d);
    for (auto& u : accepted_units(d)) units.push_back(std::move(u));
  }
  throw std::invalid_argument(quoted_value(trim(text)) + " is " + dimension_phrase(q.dimension) +
                              ", expected " + expected + " (" + join(units) + ")");
}

}  // namespace armcap
