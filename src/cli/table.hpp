#pragma once
// Aligned plain-text tables for the human-readable output of every command.

#include <ostream>
#include <string>
#include <vector>

namespace armcap::cli {

class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void add_row(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void print(std::ostream& out) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

/// Number of characters as shown in a terminal (UTF-8 aware, for units like "N·m").
std::size_t display_width(const std::string& s);

}  // namespace armcap::cli
