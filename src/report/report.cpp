// Collecting the design report, and writing its files.

#include "armcap/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <future>
#include <limits>
#include <nlohmann/json.hpp>
#include <system_error>

#include "armcap/capacity/payload_optimize.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/json_values.hpp"
#include "armcap/io/output_file.hpp"
#include "armcap/kinematics/kinematics.hpp"

namespace armcap {

namespace {

// One analysis, or the reason it has no answer.
template <typename T, typename Run>
Outcome<T> attempt(Run run) {
  Outcome<T> out;
  try {
    out.value = run();
  } catch (const NoAnswerError& e) {
    out.error = e.what();
  } catch (const InputError& e) {  // a question this arm cannot be asked (prismatic joints)
    out.error = e.what();
  }
  return out;
}

// The largest payload the arm holds still at every pose of the task's path, against its peak
// limits: the payload beyond which no timing follows the path.
double holding_limit(const PayloadProblem& p) {
  DynamicsData data;
  double least = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < p.samples.t.size(); ++k)
    least =
        std::min(least, static_payload_limit(p.model, data, p.samples.q.col(k), p.unit, p.limits));
  return least;
}

}  // namespace

Report build_report(const Robot& robot, const Task& task, const ActuatorCatalog& catalog,
                    const ReportSettings& settings, const std::function<void(double)>& progress) {
  const auto step = [&](double f) {
    if (progress) progress(f);
  };
  Report r;
  // The arm at its operating point, as every command sees it: the fastest timing on the
  // voltages its own motion leaves the servos, and the payload analyses on the voltages the
  // payload limit leaves them along the motion analysed.
  r.fastest = attempt<TimeOptimalTiming>([&] {
    return fastest_motion_on_wiring(robot, task, catalog, task.payload.body.mass, settings.timing)
        .timing;
  });
  r.fastest_timing = settings.fastest_timing;
  if (settings.fastest_timing && !r.fastest.value) throw NoAnswerError(r.fastest.error);
  const TrajectorySamples motion =
      settings.fastest_timing
          ? r.fastest.value->motion
          : in_file(task.file, [&] { return sample_trajectory(task.trajectory, &robot); });
  r.problem = payload_problem_at_operating_point(robot, task, catalog, motion).problem;
  r.catalog = std::make_shared<const ActuatorCatalog>(catalog);
  const PayloadProblem& p = *r.problem;
  // The datasheet reads nothing the other analyses write: it runs beside them on another core
  // (on the 64-joint chain of scripts/largest-inputs, 3.7 s of the report's 8), or here where
  // the system gives no thread.
  const auto sheet_of = [&] {
    return attempt<Datasheet>([&] {
      DatasheetOptions sheet;
      sheet.task = &task;
      return datasheet(robot, catalog, sheet);
    });
  };
  std::future<Outcome<Datasheet>> sheet;
  try {
    sheet = std::async(std::launch::async, sheet_of);
  } catch (const std::system_error&) {
    sheet = std::async(std::launch::deferred, sheet_of);
  }
  const Payload* payload = task.payload.carried();
  r.requirements = task_requirements(p.model, p.samples, payload);
  step(0.1);
  r.sizing = attempt<TaskSizing>(
      [&] { return size_task(p.robot, p.task, p.samples, *r.catalog, settings.objective); });
  step(0.3);
  const int n = p.robot.dof();
  r.peak_limit.resize(n, p.samples.t.size());
  for (int j = 0; j < n; ++j)
    for (Eigen::Index k = 0; k < p.samples.t.size(); ++k)
      r.peak_limit(j, k) = p.limits.peak(j, p.samples.qd(j, k));
  r.exact = attempt<ExactPayload>([&] { return exact_method(p); });
  r.increment = attempt<IncrementPayload>([&] { return increment_method(p); });
  r.paper = attempt<PaperPayload>([&] { return paper_method(p); });
  step(0.5);
  r.optimize = attempt<OptimizePayload>([&] { return optimize_method(p); });
  r.power =
      attempt<PowerResult>([&] { return power_analysis(p.robot, p.task, p.samples, catalog); });
  r.thermal = attempt<ThermalResult>([&] {
    ThermalOptions options;
    options.trace = true;
    return thermal_analysis(p.robot, p.task, p.samples, catalog, options);
  });
  r.holding_limit_kg = holding_limit(p);
  if (std::isfinite(r.holding_limit_kg) && r.holding_limit_kg > 0.0) {
    std::vector<double> payloads;
    for (const double f : kCycleTimeFractions) payloads.push_back(f * r.holding_limit_kg);
    r.cycle_times = cycle_time_vs_payload(p.robot, task, payloads, settings.timing);
  }
  step(0.8);
  WorkspaceOptions ws;
  ws.random = settings.workspace_poses;
  r.workspace = sample_workspace(p.robot, ws);
  const Eigen::Index stride = std::max<Eigen::Index>(1, p.samples.t.size() / 1000);
  for (Eigen::Index k = 0; k < p.samples.t.size(); k += stride)
    r.tool_path.push_back(fkine(p.robot, p.samples.q.col(k)).translation());
  r.datasheet = sheet.get();
  step(1.0);
  return r;
}

std::map<std::string, std::string> report_files(const Report& report) {
  std::map<std::string, std::string> files = report_plots(report);
  files["report.md"] = report_markdown(report);
  files["report.json"] = json_text(report_json(report), -1) + "\n";
  return files;
}

namespace {

// Creates the missing folders of `directory`, returning those it created, deepest last.
std::vector<std::filesystem::path> create_missing_directories(const std::string& directory) {
  std::vector<std::filesystem::path> missing;
  std::error_code ec;
  for (std::filesystem::path p = std::filesystem::path(directory).lexically_normal();
       !p.empty() && !std::filesystem::exists(p, ec); p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;
  }
  std::vector<std::filesystem::path> created;
  for (const auto& p : missing) {
    if (!std::filesystem::create_directory(p, ec) || ec) break;
    created.push_back(p);
  }
  return created;
}

}  // namespace

std::vector<std::string> write_report(const Report& report, const std::string& directory) {
  // Everything is rendered before anything is written, then every file is written or none
  // (write_files_atomically), and folders created for a report that failed are removed.
  const std::map<std::string, std::string> files = report_files(report);
  const std::vector<std::filesystem::path> created = create_missing_directories(directory);
  const auto remove_created = [&] {
    std::error_code ec;
    for (auto it = created.rbegin(); it != created.rend(); ++it)
      std::filesystem::remove(*it, ec);  // only an empty folder goes
  };
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) {
    remove_created();
    throw InputError(directory, "", "cannot create the directory");
  }
  std::vector<std::pair<std::string, std::string>> paths;
  std::vector<std::string> written;
  for (const auto& [name, content] : files) {
    paths.emplace_back((std::filesystem::path(directory) / name).string(), content);
    written.push_back(name);
  }
  try {
    write_files_atomically(paths);
  } catch (...) {
    remove_created();
    throw;
  }
  return written;
}

}  // namespace armcap
