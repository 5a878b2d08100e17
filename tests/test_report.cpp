// The size and report commands end to end: the contract's keys, a JSON round trip, plots that are
// well-formed XML, and Markdown that shows the JSON's own numbers.

#include <doctest/doctest.h>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "armcap/report/plots.hpp"
#include "support.hpp"
#include "xml_check.hpp"

using armcap::test::run_cli;
using armcap::test::source_path;
using nlohmann::json;

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

TEST_CASE("size command: the contract's keys for every joint") {
  const auto r = run_cli("--json size " + source_path("robots/sainsmart_s5.json") + " " +
                         source_path("robots/tasks/sainsmart_pick_place.json"));
  REQUIRE(r.exit_code == 0);
  const json out = json::parse(r.output);
  REQUIRE(out["joints"].size() == 4);
  for (const json& j : out["joints"])
    for (const char* key : {"name", "peak_torque_Nm", "rms_torque_Nm", "peak_speed_rad_s",
                            "peak_power_W", "actuator", "utilization"})
      CHECK_MESSAGE(j.contains(key), key);
  CHECK(out["passes"] == 1);  // the SainSmart link masses include the servos
  // An impossible requirement: no catalog actuator fits, exit 3 naming the closest.
  armcap::test::ScratchDir dir;
  json heavy = json::parse(std::ifstream(source_path("robots/tasks/sainsmart_pick_place.json")));
  heavy["robot"] = source_path("robots/sainsmart_s5.json");
  heavy["payload"]["mass"] = "20 kg";
  const auto none = run_cli("size " + source_path("robots/sainsmart_s5.json") + " " +
                            dir.write_json("heavy.json", heavy));
  CHECK(none.exit_code == 3);
  CHECK(none.output.find("closest") != std::string::npos);
  CHECK(run_cli("size " + source_path("robots/sainsmart_s5.json") + " " +
                source_path("robots/tasks/sainsmart_pick_place.json") + " --objective cheap")
            .exit_code == 2);
}

TEST_CASE("report command: report.json, report.md and plots from one set of results") {
  armcap::test::ScratchDir dir;
  const std::string out = dir.path("report");
  const auto r = run_cli("report " + source_path("robots/sainsmart_s5.json") + " " +
                         source_path("robots/tasks/sainsmart_pick_place.json") + " --out " + out);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("[#") == std::string::npos);  // no progress bar when stderr is no terminal

  const std::string text = armcap::test::read_file(out + "/report.json");
  const json report = json::parse(text);
  CHECK(json::parse(report.dump()) == report);
  CHECK(report["schema"] == "armcap.report/1");
  for (const json& j : report["sizing"]["joints"])
    for (const char* key : {"name", "peak_torque_Nm", "rms_torque_Nm", "peak_speed_rad_s",
                            "peak_power_W", "actuator", "utilization"})
      CHECK_MESSAGE(j.contains(key), key);
  for (const char* method : {"exact", "increment", "paper", "optimize"}) {
    const json& m = report["payload"][method];
    CAPTURE(method);
    REQUIRE_FALSE(m.contains("error"));
    for (const char* key : {"method", "payload_kg", "limiting_joint", "limiting_time_s"})
      CHECK_MESSAGE(m.contains(key), key);
  }
  CHECK(report["payload"]["paper"].contains("m_lim_kg"));
  // Both limits beside every method's answer, and the power analysis with its plot.
  for (const char* method : {"exact", "increment", "paper", "optimize"})
    for (const char* limit : {"peak", "continuous"})
      CHECK(report["payload"][method][limit].contains("payload_kg"));
  REQUIRE_FALSE(report["power"].contains("error"));
  CHECK(report["power"]["bus"]["all_stalled_A"].get<double>() ==
        doctest::Approx(3 * 2.0 + 1.8));  // three MG996R at 4.8 V and a DS3218 at 5 V
  CHECK(std::find(report["plots"].begin(), report["plots"].end(), "bus_current.svg") !=
        report["plots"].end());
  CHECK(armcap::test::read_file(out + "/report.md").find("## Power") != std::string::npos);

  for (const json& name : report["plots"]) {
    const std::string svg = armcap::test::read_file(out + "/" + name.get<std::string>());
    CAPTURE(name);
    CHECK(svg.find("<svg") != std::string::npos);
    CHECK(armcap::test::xml_problem(svg) == "");
  }

  // The Markdown shows the JSON's numbers, with their units.
  const std::string md = armcap::test::read_file(out + "/report.md");
  for (const json& j : report["sizing"]["joints"]) {
    CHECK(md.find(fixed(j["peak_torque_Nm"].get<double>(), 4) + " N·m") != std::string::npos);
    CHECK(md.find(fixed(j["rms_torque_Nm"].get<double>(), 4) + " N·m") != std::string::npos);
    CHECK(md.find(j["actuator"].get<std::string>()) != std::string::npos);
  }
  CHECK(md.find("| exact | " + fixed(report["payload"]["exact"]["payload_kg"].get<double>(), 4) +
                " kg |") != std::string::npos);
  CHECK(md.find(fixed(report["payload"]["paper"]["m_lim_kg"].get<double>(), 4) + " kg") !=
        std::string::npos);

  // Bad input writes nothing.
  const std::string bad_out = dir.path("bad");
  const auto bad =
      run_cli("report " + source_path("robots/sainsmart_s5.json") + " " +
              dir.write("bad.json", "{\"schema\": \"armcap.task/1\"") + " --out " + bad_out);
  CHECK(bad.exit_code == 2);
  CHECK_FALSE(std::ifstream(bad_out + "/report.md").good());
}

TEST_CASE("the XML check itself rejects what a browser would") {
  CHECK(armcap::test::xml_problem("<svg><g></g></svg>") == "");
  CHECK(armcap::test::xml_problem("<svg><g></svg>") != "");
  CHECK(armcap::test::xml_problem("<svg a=1/>") != "");
  CHECK(armcap::test::xml_problem("<svg>a & b</svg>") != "");
  CHECK(armcap::test::xml_problem("<svg/><svg/>") != "");
}

TEST_CASE("report: the fastest motion and the cycle time against the payload") {
  const armcap::test::ScratchDir dir;
  const std::string robots = source_path("robots");
  const auto r =
      run_cli("--json report " + robots + "/sainsmart_s5.json " + robots +
              "/tasks/sainsmart_pick_place.json --timing optimal --out " + dir.path("r"));
  REQUIRE(r.exit_code == 0);
  const json report = json::parse(armcap::test::read_file(dir.path("r") + "/report.json"));
  CHECK(report["timing"] == "optimal");
  const json& fastest = report["fastest"];
  // The report's motion is the fastest timing's.
  CHECK(report["task"]["duration_s"].get<double>() ==
        doctest::Approx(fastest["duration_s"].get<double>()).epsilon(1e-12));
  const json& cycle = fastest["cycle_time_vs_payload"];
  REQUIRE(cycle.size() >= 10);
  double previous = 0.0;
  for (const json& c : cycle) {
    REQUIRE(c["optimal_cycle_s"].is_number());
    const double fast = c["optimal_cycle_s"].get<double>(), uniform = c["uniform_cycle_s"];
    CHECK(fast <= uniform);
    CHECK(fast >= previous);  // a heavier payload is never carried faster
    previous = fast;
  }
  const std::string md = armcap::test::read_file(dir.path("r") + "/report.md");
  CHECK(md.find("## Fastest motion") != std::string::npos);
  CHECK(md.find("cycle_time.svg") != std::string::npos);
  CHECK(std::ifstream(dir.path("r") + "/cycle_time.svg").good());
}

namespace {

// Every number of an SVG attribute `name` (cx="12.5" ...), in document order.
std::vector<double> attribute_values(const std::string& svg, const std::string& name) {
  std::vector<double> out;
  const std::string key = " " + name + "=\"";
  for (auto at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1))
    out.push_back(std::stod(svg.substr(at + key.size())));
  return out;
}

// The texts of the <text> elements anchored "middle" under the panel (the x axis's ticks).
std::vector<std::string> x_tick_texts(const std::string& svg, double below_y) {
  std::vector<std::string> out;
  for (auto at = svg.find("<text "); at != std::string::npos; at = svg.find("<text ", at + 1)) {
    const std::string element = svg.substr(at, svg.find("</text>", at) - at);
    if (element.find("text-anchor=\"middle\"") == std::string::npos ||
        element.find("rotate") != std::string::npos)
      continue;
    const double y = std::stod(element.substr(element.find(" y=\"") + 4));
    if (y > below_y && y < below_y + 20) out.push_back(element.substr(element.find('>') + 1));
  }
  return out;
}

}  // namespace

TEST_CASE("charts: every point inside the frame, no negative axis for masses, a vertical y label") {
  // The issue's Pareto plot: every design of one servo mass gave a mass axis from -0.4 to 0.6,
  // and a front point at the payload axis's top sat on the frame.
  armcap::ChartPanel panel{"designs", "servo mass (g)", "payload limit (kg)", {}};
  panel.series.push_back({{132.6, 132.6, 132.6}, {0.5, 1.0, 2.0}, "design", "#000", false, true});
  const std::string svg = armcap::charts_svg("t", {panel});
  CHECK(armcap::test::xml_problem(svg) == "");
  // The panel's frame: the second <rect> (the first is the background).
  const auto second_rect = svg.find("<rect", svg.find("<rect") + 1);
  const std::string frame = svg.substr(second_rect, svg.find('>', second_rect) - second_rect);
  const double left = attribute_values(frame, "x")[0], top = attribute_values(frame, "y")[0];
  const double right = left + attribute_values(frame, "width")[0],
               bottom = top + attribute_values(frame, "height")[0];
  int points = 0;
  for (auto at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) {
    const std::string c = svg.substr(at, svg.find('>', at) - at);
    const double cx = attribute_values(c, "cx")[0], cy = attribute_values(c, "cy")[0];
    if (cx > right) continue;  // the legend's mark
    ++points;
    CHECK(cx > left + 2);
    CHECK(cx < right - 2);
    CHECK(cy > top + 2);
    CHECK(cy < bottom - 2);
  }
  CHECK(points == 3);
  const std::vector<std::string> ticks = x_tick_texts(svg, bottom);
  REQUIRE(ticks.size() >= 2);
  for (const std::string& t : ticks) CHECK(std::stod(t) >= 0.0);
  // The y label whole, read along its axis.
  CHECK(svg.find("transform=\"rotate(-90") != std::string::npos);
  CHECK(svg.find(">payload limit (kg)</text>") != std::string::npos);
}
