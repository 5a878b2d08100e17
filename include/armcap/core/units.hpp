#pragma once
// Units at the edge: a quantity is an SI number or a "VALUE UNIT" string. Nothing past the
// loaders ever sees a unit string or degrees.

#include <string>
#include <string_view>
#include <vector>

namespace armcap {

enum class Dimension {
  Dimensionless,
  Length,
  Angle,
  Mass,
  Time,
  Torque,
  Force,
  AngularVelocity,
  LinearVelocity,
  AngularAcceleration,
  LinearAcceleration,
  Inertia,
  Voltage,
  RotaryDamping,    // N·m·s/rad, viscous friction of a revolute joint
  LinearDamping,    // N·s/m, viscous friction of a prismatic joint
  RotaryStiffness,  // N·m/rad, a gear train's compliance
  Power,
  Current,  // A
  Charge,   // C (a battery's capacity; 1 mAh = 3.6 C)
  /// °C, not kelvin: a temperature is read as degrees Celsius (a plain number too), the unit
  /// every temperature armcap prints is in; "K" and "degF" are converted with their offsets.
  Temperature,
  ThermalResistance,  // K/W
  Resistance,         // ohm
};

/// Absolute zero in °C: no temperature is below it.
inline constexpr double kAbsoluteZeroCelsius = -273.15;

/// Standard gravity, used by kgf (ISO 80000-4).
inline constexpr double kStandardGravity = 9.80665;
inline constexpr double kPi = 3.14159265358979323846;

/// A human name for the dimension ("torque"), used in error messages.
std::string_view dimension_name(Dimension d);
/// The name with its article, for sentences ("an angle", "a torque").
std::string dimension_phrase(Dimension d);
/// The SI unit of the dimension as printed next to numbers ("N·m").
std::string_view si_unit(Dimension d);
/// The unit spellings accepted for a dimension, for messages ("N*m, N*cm, kgf*cm, ...").
std::vector<std::string> accepted_units(Dimension d);

/// The magnitudes a quantity may have where it enters armcap (files and the command line): at
/// most `largest`, and either zero or at least `smallest` (SI units). Outside them a number is a
/// unit mistake or a typo; inside them every analysis stays finite, however the values combine
/// (docs/file-formats.md, "Accepted ranges").
struct QuantityRange {
  double smallest;
  double largest;
};
QuantityRange quantity_range(Dimension d);
/// Throws std::invalid_argument, stating the accepted range in the dimension's SI unit, when |v|
/// is above the largest magnitude or non-zero and below the smallest.
void check_quantity_range(double v, Dimension d);

struct ParsedQuantity {
  double si_value;
  Dimension dimension;
};

/// Parses "VALUE UNIT" (e.g. "15 kgf*cm", "0.17 s/60deg", "90 deg") into SI. Throws
/// std::invalid_argument with a message for people when the text is not a finite number
/// followed by a known unit, or the value is outside quantity_range.
ParsedQuantity parse_quantity_text(std::string_view text);

/// Parses "VALUE UNIT" and checks it has one of the allowed dimensions; the message of the
/// std::invalid_argument it throws says which units would have been accepted.
ParsedQuantity parse_quantity_text(std::string_view text, std::initializer_list<Dimension> allowed);

}  // namespace armcap
