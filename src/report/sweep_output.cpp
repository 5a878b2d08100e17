// Finding where a shard's output stopped.

#include "armcap/report/sweep_output.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "armcap/core/error.hpp"
#include "armcap/report/result_json.hpp"

namespace armcap {

namespace {

// The bytes [at, at + count) of the file, fewer at its end.
std::string bytes_at(std::ifstream& in, unsigned long long at, std::size_t count) {
  std::string out(count, '\0');
  in.clear();
  in.seekg(static_cast<std::streamoff>(at));
  in.read(out.data(), static_cast<std::streamsize>(count));
  out.resize(static_cast<std::size_t>(in.gcount()));
  return out;
}

// The shard's position of design `index`, if the shard holds it.
std::optional<std::size_t> position_of(const SweepSelection& selection, std::size_t index) {
  // Positions are in increasing index order: a binary search over them.
  std::size_t low = 0, high = selection.size();
  while (low < high) {
    const std::size_t mid = low + (high - low) / 2;
    if (selection.design(mid) < index)
      low = mid + 1;
    else
      high = mid;
  }
  if (low < selection.size() && selection.design(low) == index) return low;
  return std::nullopt;
}

}  // namespace

SweepResume sweep_resume_point(const std::string& path, const SweepSelection& selection,
                               const SweepEvaluator& sweep, const SweepSpec& spec) {
  SweepResume out;
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return out;  // nothing yet: from the start
  if (!S_ISREG(st.st_mode))
    throw InputError(path, "", "is not a regular file; --resume continues a file it wrote");
  const auto size = static_cast<unsigned long long>(st.st_size);
  if (size == 0) return out;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot be read to resume it");
  // The tail: back from the end until it holds a whole line before the last line break.
  std::string tail;
  unsigned long long tail_start = size;
  for (std::size_t chunk = 1 << 16;; chunk *= 4) {
    tail_start = size > chunk ? size - chunk : 0;
    tail = bytes_at(in, tail_start, static_cast<std::size_t>(size - tail_start));
    const std::size_t last_break = tail.rfind('\n');
    if (tail_start == 0 || (last_break != std::string::npos && last_break > 0 &&
                            tail.rfind('\n', last_break - 1) != std::string::npos))
      break;
  }
  const std::size_t last_break = tail.rfind('\n');
  out.torn = last_break == std::string::npos || last_break + 1 < tail.size();
  if (last_break == std::string::npos) return out;  // one torn line, nothing whole
  out.bytes = tail_start + last_break + 1;
  const std::size_t before = last_break == 0 ? std::string::npos : tail.rfind('\n', last_break - 1);
  const std::size_t line_start = before == std::string::npos ? 0 : before + 1;
  // Each kept line, checked against the design the sweep gives where it stands.
  const auto check = [&](const std::string& line, const std::string& which,
                         std::optional<std::size_t> position) -> std::size_t {
    const auto wrong = [&](const std::string& why) {
      return InputError(path, which + " line",
                        why + ": this is not the output of this sweep's shard (" + spec.file +
                            "); give --out another file, or remove this one");
    };
    nlohmann::json doc;
    try {
      doc = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {
      throw wrong("is not a design line");
    }
    if (!doc.is_object() || !doc.contains("index") || !doc["index"].is_number_unsigned())
      throw wrong("has no design index");
    const auto index = doc["index"].get<std::size_t>();
    if (!position) position = position_of(selection, index);
    if (!position || selection.design(*position) != index)
      throw wrong("holds design " + std::to_string(index) + ", which the shard does not have " +
                  (position ? "there" : "at all"));
    const nlohmann::json expected = design_json(sweep.describe(index), spec);
    if (doc["design"] != expected["design"])
      throw wrong("holds design " + std::to_string(index) + " with other axes than the spec's");
    return *position;
  };
  // A design line is a few hundred bytes: the first is within the file's first 64 KiB.
  const std::string head =
      bytes_at(in, 0, static_cast<std::size_t>(std::min(out.bytes, 1ULL << 16)));
  const std::size_t first_break = head.find('\n');
  if (first_break == std::string::npos)
    throw InputError(path, "first line",
                     "is longer than any design line; this is not a sweep's output");
  check(head.substr(0, first_break), "first", std::size_t{0});
  out.designs = check(tail.substr(line_start, last_break - line_start), "last", std::nullopt) + 1;
  return out;
}

}  // namespace armcap
