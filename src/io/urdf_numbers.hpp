#pragma once
// Every number a URDF gives armcap, checked as robot JSON checks its numbers: urdfdom reads
// "abc", "nan" or "0.16 kg" as 0 or drops the element without a word.

#include <string>

class TiXmlElement;

namespace armcap::detail {

/// Throws InputError naming the file and "line L: <element attribute>" for a number that is not
/// one plain decimal number (nan, inf, "", "1.0.0", "0x10", a unit after it, a value beyond a
/// double), a vector without exactly 3 of them, a value outside its quantity's accepted range
/// (docs/file-formats.md, "Accepted ranges"), a negative mass, effort, velocity, damping or
/// friction, and an empty link or joint name. `robot` is the document's <robot> element.
void check_urdf_numbers(const std::string& path, const TiXmlElement& robot);

}  // namespace armcap::detail
