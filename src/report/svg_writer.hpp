#pragma once
// A minimal SVG builder: enough for the report's plots, always well-formed XML.

#include <sstream>
#include <string>
#include <string_view>

#include "core/xml_text.hpp"

namespace armcap::detail {

/// The characters of UTF-8 text, not its bytes ("—" and "°" are one each): its width in a font.
std::size_t characters(std::string_view text);

class SvgWriter {
 public:
  SvgWriter(double width, double height);
  void rect(double x, double y, double w, double h, std::string_view fill,
            std::string_view stroke = "none");
  void line(double x1, double y1, double x2, double y2, std::string_view stroke, double width = 1.0,
            std::string_view dash = "");
  void text(double x, double y, std::string_view content, double size = 12,
            std::string_view anchor = "start", std::string_view weight = "normal");
  /// A bold title from (x, y) that ends within `room` (px): at `size`, or smaller where the
  /// text is long (its width taken as DejaVu Sans Bold's, 0.62 of the size a character).
  void title(double x, double y, std::string_view content, double room, double size = 16);
  /// Text read bottom to top, centered on (x, y): an axis label along a vertical axis.
  void vertical_text(double x, double y, std::string_view content, double size = 12);
  /// A polyline through the points "x1,y1 x2,y2 ...".
  void polyline(const std::string& points, std::string_view stroke, double width = 1.5,
                std::string_view dash = "");
  void circle(double cx, double cy, double r, std::string_view fill);
  /// A ring: the circle's outline only, which leaves what lies under it visible.
  void ring(double cx, double cy, double r, std::string_view stroke);
  std::string finish();

 private:
  std::ostringstream out_;
};

}  // namespace armcap::detail
