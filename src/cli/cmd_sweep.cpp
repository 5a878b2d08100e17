// armcap sweep SPEC : every design of a sweep, one JSON line each, on every core.
// armcap pareto F.jsonl... : the designs no other beats in payload and actuator mass.

#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/sweep_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/report/result_json.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct SweepOptions {
  std::string spec, shard = "1/1", out;
  int threads = 0;  // 0: every core
};

struct Shard {
  std::size_t k = 0, n = 1;  // 0-based
};

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  std::size_t k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    k = std::stoul(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("junk");
    n = std::stoul(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw InputError("", "--shard", "must be K/N with 1 ≤ K ≤ N, got " + quoted_value(text));
  }
  if (k < 1 || k > n || n > 1'000'000)
    throw InputError("", "--shard", "must be K/N with 1 ≤ K ≤ N ≤ 10^6, got " + quoted_value(text));
  return {k - 1, n};
}

int run_sweep(const SweepOptions& o, const GlobalOptions&) {
  const SweepSpec spec = load_sweep(o.spec);
  const ActuatorCatalog catalog = load_catalog(spec.catalog_file);
  const Robot robot = load_robot(spec.robot_file, &catalog);
  const Task task = load_task(spec.task_file, &robot);
  const SweepEvaluator sweep(spec, robot, task, catalog);
  const Shard shard = parse_shard(o.shard);
  const unsigned threads = o.threads > 0 ? static_cast<unsigned>(o.threads)
                                         : std::max(1u, std::thread::hardware_concurrency());

  std::unique_ptr<OutputFile> file;
  if (!o.out.empty()) file = std::make_unique<OutputFile>(o.out);
  std::ostream& out = file ? file->stream() : std::cout;
  // The shard's designs are indices k, k + n, k + 2n, ...: blocks of them are evaluated on every
  // thread and written in index order, so the bytes never depend on the thread count and the
  // memory never on the design count.
  const std::size_t block = 256 * threads;
  std::vector<std::string> lines(block);
  std::size_t designs = 0, feasible = 0;
  for (std::size_t first = shard.k; first < sweep.count(); first += block * shard.n) {
    const std::size_t in_block = std::min(block, (sweep.count() - first + shard.n - 1) / shard.n);
    std::vector<std::thread> workers;
    std::vector<std::size_t> feasible_by(threads, 0);
    std::vector<std::string> errors(threads);
    for (unsigned t = 0; t < threads; ++t)
      workers.emplace_back([&, t] {
        try {
          for (std::size_t i = t; i < in_block; i += threads) {
            const DesignResult r = sweep.evaluate(first + i * shard.n);
            feasible_by[t] += r.feasible ? 1 : 0;
            lines[i] = json_text(design_json(r), -1);
          }
        } catch (const std::exception& e) {
          errors[t] = e.what();
        }
      });
    for (std::thread& w : workers) w.join();
    for (const std::string& e : errors)
      if (!e.empty()) throw NoAnswerError(e);
    for (std::size_t i = 0; i < in_block; ++i) out << lines[i] << '\n';
    designs += in_block;
    for (const std::size_t f : feasible_by) feasible += f;
  }
  if (file) {
    file->commit();
    std::cout << designs << " designs of " << sweep.count() << " (shard " << o.shard << "), "
              << feasible << " feasible, on " << threads << " thread(s); wrote " << o.out << "\n";
  }
  return 0;
}

struct ParetoOptions {
  std::vector<std::string> files;
};

int run_pareto(const ParetoOptions& o, const GlobalOptions& g) {
  std::vector<nlohmann::json> designs;
  std::vector<std::vector<double>> points;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::string& f : o.files) {
    std::ifstream in(f);
    if (!in) throw InputError(f, "", "cannot open file");
    std::string line;
    std::size_t number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (line.empty()) continue;
      nlohmann::json d;
      try {
        d = nlohmann::json::parse(line);
      } catch (const nlohmann::json::exception&) {
        throw InputError(f, "", "line " + std::to_string(number) + " is not a JSON object");
      }
      if (!d.is_object() || !d.contains("index") || !d.contains("payload_kg") ||
          !d.contains("actuator_mass_kg"))
        throw InputError(f, "",
                         "line " + std::to_string(number) +
                             " is not a design of armcap sweep (index, payload_kg, "
                             "actuator_mass_kg)");
      const auto number_or_nan = [&](const char* key) {
        return d[key].is_number() ? d[key].get<double>() : nan;
      };
      // Payload up, actuator mass down: the mass enters negated.
      points.push_back({number_or_nan("payload_kg"), -number_or_nan("actuator_mass_kg")});
      designs.push_back(std::move(d));
    }
  }
  const std::vector<std::size_t> front = pareto_front(points);
  if (g.json) {
    nlohmann::json indices = nlohmann::json::array();
    for (const std::size_t i : front) indices.push_back(designs[i]["index"]);
    print_json({{"front", indices}, {"designs", designs.size()}});
    return 0;
  }
  std::cout << front.size() << " of " << designs.size()
            << " designs are on the front (payload up, actuator mass down)\n\n";
  Table table({"index", "actuators", "time scale", "payload", "actuator mass", "feasible"});
  for (const std::size_t i : front) {
    const nlohmann::json& d = designs[i];
    std::string names;
    for (const auto& a : d["design"]["actuators"])
      names += (names.empty() ? "" : ", ") + a.get<std::string>();
    table.add_row({std::to_string(d["index"].get<std::size_t>()), names,
                   fixed(d["design"]["time_scale"].get<double>(), 3),
                   fixed(d["payload_kg"].get<double>(), 4) + " kg",
                   fixed(d["actuator_mass_kg"].get<double>() * 1000.0, 1) + " g",
                   d["feasible"].get<bool>() ? "yes" : "no"});
  }
  table.print(std::cout);
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app, const GlobalOptions& global, Action& run) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Every combination of candidate servos, time scales and payloads: one JSON line a design");
  cmd->add_option("spec", o->spec, "Sweep file (\"schema\": \"armcap.sweep/1\")")
      ->required()
      ->type_name("SPEC.json");
  cmd->add_option("--threads", o->threads, "Threads (default: every core); the output is the same")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--shard", o->shard,
                  "Only the designs K, K + N, K + 2N, ... (of indices from 1): N processes with K "
                  "= 1..N hold every design once")
      ->type_name("K/N");
  cmd->add_option("--out", o->out, "Write the lines to a file (whole or not at all)")
      ->type_name("F.jsonl");
  cmd->footer(
      "Each line: {index, design: {actuators, time_scale, payload_kg}, payload_kg (the exact peak\n"
      "limit for that design's servos and timing), continuous_payload_kg, actuator_mass_kg, cost,\n"
      "feasible (the design's payload within both), utilization per joint}.\n\n"
      "Example:\n"
      "  armcap sweep robots/sweeps/sainsmart_servos.json --out designs.jsonl\n"
      "  armcap pareto designs.jsonl");
  cmd->callback([&run, &global, o] { run = [&global, o] { return run_sweep(*o, global); }; });

  auto p = std::make_shared<ParetoOptions>();
  CLI::App* pareto = app.add_subcommand(
      "pareto", "The designs of armcap sweep's output no other beats in payload and actuator mass");
  pareto->add_option("files", p->files, "Output of armcap sweep, any number of shards")
      ->required()
      ->type_name("F.jsonl");
  pareto->callback([&run, &global, p] { run = [&global, p] { return run_pareto(*p, global); }; });
}

}  // namespace armcap::cli
