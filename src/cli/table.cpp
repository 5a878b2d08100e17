#include "table.hpp"

#include <algorithm>

namespace armcap::cli {

std::size_t display_width(const std::string& s) {
  // Count code points: every byte that is not a UTF-8 continuation byte starts one.
  return static_cast<std::size_t>(std::count_if(
      s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

void Table::print(std::ostream& out) const {
  std::vector<std::size_t> width(header_.size(), 0);
  const auto widen = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < row.size() && c < width.size(); ++c)
      width[c] = std::max(width[c], display_width(row[c]));
  };
  widen(header_);
  for (const auto& r : rows_) widen(r);
  const auto line = [&](const std::vector<std::string>& row) {
    std::string text;
    for (std::size_t c = 0; c < row.size() && c < width.size(); ++c) {
      text += row[c];
      if (c + 1 < row.size()) text += std::string(width[c] - display_width(row[c]) + 2, ' ');
    }
    out << text << '\n';
  };
  line(header_);
  for (const auto& r : rows_) line(r);
}

}  // namespace armcap::cli
