#include "io/urdf_numbers.hpp"

#include <tinyxml.h>

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "armcap/core/error.hpp"
#include "armcap/core/units.hpp"
#include "io/json_reader.hpp"
#include "io/value_checks.hpp"

namespace armcap::detail {

namespace {

class UrdfNumbers {
 public:
  explicit UrdfNumbers(const std::string& path) : path_(path) {}

  void robot(const TiXmlElement& r) { name(r, "robot"); }

  void link(const TiXmlElement& l) {
    name(l, "link");
    owner_ = "link " + std::string(l.Attribute("name") ? l.Attribute("name") : "");
    const TiXmlElement* inertial = l.FirstChildElement("inertial");
    if (!inertial) return;
    pose(inertial->FirstChildElement("origin"));
    if (const TiXmlElement* m = inertial->FirstChildElement("mass"))
      scalar(*m, "value", Dimension::Mass, Sign::NonNegative);
    if (const TiXmlElement* i = inertial->FirstChildElement("inertia"))
      for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"})
        scalar(*i, a, Dimension::Inertia, Sign::Any);
  }

  void joint(const TiXmlElement& j) {
    name(j, "joint");
    owner_ = "joint " + std::string(j.Attribute("name") ? j.Attribute("name") : "");
    const char* type = j.Attribute("type");
    const bool prismatic = type && std::string_view(type) == "prismatic";
    const Dimension position = prismatic ? Dimension::Length : Dimension::Angle;
    pose(j.FirstChildElement("origin"));
    if (const TiXmlElement* axis = j.FirstChildElement("axis"))
      vector3(*axis, "xyz", Dimension::Dimensionless);
    if (const TiXmlElement* l = j.FirstChildElement("limit")) {
      scalar(*l, "lower", position, Sign::Any);
      scalar(*l, "upper", position, Sign::Any);
      scalar(*l, "effort", prismatic ? Dimension::Force : Dimension::Torque, Sign::NonNegative);
      scalar(*l, "velocity", prismatic ? Dimension::LinearVelocity : Dimension::AngularVelocity,
             Sign::NonNegative);
    }
    if (const TiXmlElement* d = j.FirstChildElement("dynamics")) {
      scalar(*d, "damping", prismatic ? Dimension::LinearDamping : Dimension::RotaryDamping,
             Sign::NonNegative);
      scalar(*d, "friction", prismatic ? Dimension::Force : Dimension::Torque, Sign::NonNegative);
    }
    if (const TiXmlElement* m = j.FirstChildElement("mimic")) {
      scalar(*m, "multiplier", Dimension::Dimensionless, Sign::Any);
      scalar(*m, "offset", position, Sign::Any);
    }
    if (const TiXmlElement* c = j.FirstChildElement("calibration"))
      for (const char* a : {"rising", "falling", "reference_position"})
        scalar(*c, a, position, Sign::Any);
    if (const TiXmlElement* s = j.FirstChildElement("safety_controller")) {
      scalar(*s, "soft_lower_limit", position, Sign::Any);
      scalar(*s, "soft_upper_limit", position, Sign::Any);
      scalar(*s, "k_position", Dimension::Dimensionless, Sign::Any);
      scalar(*s, "k_velocity", Dimension::Dimensionless, Sign::Any);
    }
  }

 private:
  [[noreturn]] void fail(const TiXmlElement& e, const char* attribute,
                         const std::string& why) const {
    throw InputError(path_,
                     "line " + std::to_string(e.Row()) + ": " + owner_ + ": <" + e.Value() + " " +
                         attribute + ">",
                     why);
  }

  void name(const TiXmlElement& e, const char* what) {
    const char* n = e.Attribute("name");
    owner_ = what;
    if (!n) return;  // urdfdom names what is required and missing
    if (*n == '\0') fail(e, "name", std::string("a ") + what + " needs a name, got \"\"");
    if (const std::string problem = name_problem(n); !problem.empty()) fail(e, "name", problem);
  }

  // One plain decimal number (a leading + allowed), as urdfdom's own reader would take it, but
  // whole: nothing before or after it.
  double number(const TiXmlElement& e, const char* attribute, std::string_view text) const {
    const char* begin = text.data() + (!text.empty() && text.front() == '+');
    const char* end = text.data() + text.size();
    double v = 0.0;
    const auto [stop, ec] = std::from_chars(begin, end, v, std::chars_format::general);
    if (ec == std::errc::result_out_of_range)
      fail(e, attribute, "must be a number within a double's range, got " + quoted_value(text));
    if (ec != std::errc{} || stop != end || begin == end)
      fail(e, attribute,
           "must be a plain number in SI units (URDF has no unit strings), got " +
               quoted_value(text));
    if (!std::isfinite(v)) fail(e, attribute, "must be a finite number, got " + quoted_value(text));
    return v;
  }

  void in_range(const TiXmlElement& e, const char* attribute, double v, Dimension d,
                Sign sign) const {
    if (const std::string problem = value_problem(v, d, sign, quoted_value(e.Attribute(attribute)));
        !problem.empty())
      fail(e, attribute, problem);
  }

  void scalar(const TiXmlElement& e, const char* attribute, Dimension d, Sign sign) const {
    const char* text = e.Attribute(attribute);
    if (!text) return;  // urdfdom names what is required and missing
    in_range(e, attribute, number(e, attribute, text), d, sign);
  }

  void vector3(const TiXmlElement& e, const char* attribute, Dimension d) const {
    const char* text = e.Attribute(attribute);
    if (!text) return;
    std::vector<std::string_view> parts;
    const std::string_view all(text);
    for (std::size_t i = all.find_first_not_of(" \t\r\n"); i != std::string_view::npos;) {
      const std::size_t end = std::min(all.find_first_of(" \t\r\n", i), all.size());
      parts.push_back(all.substr(i, end - i));
      i = all.find_first_not_of(" \t\r\n", end);
    }
    if (parts.size() != 3)
      fail(e, attribute,
           "must be 3 numbers, got " + std::to_string(parts.size()) + ": " + quoted_value(all));
    for (const std::string_view p : parts)
      in_range(e, attribute, number(e, attribute, p), d, Sign::Any);
  }

  void pose(const TiXmlElement* origin) const {
    if (!origin) return;
    vector3(*origin, "xyz", Dimension::Length);
    vector3(*origin, "rpy", Dimension::Angle);
  }

  const std::string& path_;
  std::string owner_;  // "link NAME" or "joint NAME", for the error's place
};

}  // namespace

void check_urdf_numbers(const std::string& path, const TiXmlElement& robot) {
  UrdfNumbers check(path);
  check.robot(robot);
  for (const TiXmlElement* l = robot.FirstChildElement("link"); l;
       l = l->NextSiblingElement("link"))
    check.link(*l);
  for (const TiXmlElement* j = robot.FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint"))
    check.joint(*j);
}

}  // namespace armcap::detail
