#include "report/svg_writer.hpp"

#include <algorithm>
#include <cmath>

namespace armcap::detail {

std::size_t characters(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;  // not a continuation byte
  }));
}

SvgWriter::SvgWriter(double width, double height) {
  out_.precision(6);
  out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
       << "\" viewBox=\"0 0 " << width << ' ' << height
       << "\" font-family=\"sans-serif\" shape-rendering=\"crispEdges\">\n"
       << "<rect x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << height
       << "\" fill=\"white\"/>\n";
}

void SvgWriter::rect(double x, double y, double w, double h, std::string_view fill,
                     std::string_view stroke) {
  out_ << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h
       << "\" fill=\"" << xml_escape(fill) << "\" stroke=\"" << xml_escape(stroke) << "\"/>\n";
}

void SvgWriter::line(double x1, double y1, double x2, double y2, std::string_view stroke,
                     double width, std::string_view dash) {
  out_ << "<line x1=\"" << x1 << "\" y1=\"" << y1 << "\" x2=\"" << x2 << "\" y2=\"" << y2
       << "\" stroke=\"" << xml_escape(stroke) << "\" stroke-width=\"" << width << '"';
  if (!dash.empty()) out_ << " stroke-dasharray=\"" << xml_escape(dash) << '"';
  out_ << "/>\n";
}

void SvgWriter::text(double x, double y, std::string_view content, double size,
                     std::string_view anchor, std::string_view weight) {
  out_ << "<text x=\"" << x << "\" y=\"" << y << "\" font-size=\"" << size << "\" text-anchor=\""
       << xml_escape(anchor) << "\" font-weight=\"" << xml_escape(weight) << "\">"
       << xml_escape(content) << "</text>\n";
}

void SvgWriter::title(double x, double y, std::string_view content, double room, double size) {
  const auto n = static_cast<double>(characters(content));
  const double fitted = std::min(size, room / (0.62 * std::max(n, 1.0)));
  text(x, y, content, std::floor(fitted * 10.0) / 10.0, "start", "bold");
}

void SvgWriter::vertical_text(double x, double y, std::string_view content, double size) {
  out_ << "<text x=\"" << x << "\" y=\"" << y << "\" font-size=\"" << size
       << "\" text-anchor=\"middle\" transform=\"rotate(-90 " << x << ' ' << y << ")\">"
       << xml_escape(content) << "</text>\n";
}

void SvgWriter::polyline(const std::string& points, std::string_view stroke, double width,
                         std::string_view dash) {
  out_ << "<polyline points=\"" << xml_escape(points) << "\" fill=\"none\" stroke=\""
       << xml_escape(stroke) << "\" stroke-width=\"" << width << '"';
  if (!dash.empty()) out_ << " stroke-dasharray=\"" << xml_escape(dash) << '"';
  out_ << "/>\n";
}

void SvgWriter::circle(double cx, double cy, double r, std::string_view fill) {
  out_ << "<circle cx=\"" << cx << "\" cy=\"" << cy << "\" r=\"" << r << "\" fill=\""
       << xml_escape(fill) << "\"/>\n";
}

void SvgWriter::ring(double cx, double cy, double r, std::string_view stroke) {
  out_ << "<circle cx=\"" << cx << "\" cy=\"" << cy << "\" r=\"" << r
       << "\" fill=\"none\" stroke=\"" << xml_escape(stroke) << "\" stroke-width=\"1\"/>\n";
}

std::string SvgWriter::finish() {
  out_ << "</svg>\n";
  return out_.str();
}

}  // namespace armcap::detail
