// armcap sweep SPEC : every design of a sweep, one JSON line each, on every core.
// armcap pareto F.jsonl... : the designs no other beats in payload and actuator mass.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <system_error>
#include <thread>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/catalog_file.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/io/sweep_file.hpp"
#include "armcap/io/task_file.hpp"
#include "armcap/report/plots.hpp"
#include "armcap/report/result_json.hpp"
#include "progress.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct SweepOptions {
  std::string spec, shard = "1/1", out;
  int threads = 0;       // 0: every core
  long long budget = 0;  // 0: every design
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
  for (const std::string& w : sweep.warnings()) std::cerr << "warning: " << w << '\n';
  const Shard shard = parse_shard(o.shard);
  const unsigned threads = o.threads > 0 ? static_cast<unsigned>(o.threads)
                                         : std::max(1u, std::thread::hardware_concurrency());

  // The designs to run: every one, or a Latin hypercube sample of the budget's size; this shard's
  // are the k-th, (k + n)-th, ... of them.
  std::vector<std::size_t> sampled;
  if (o.budget > 0) sampled = latin_hypercube_designs(sweep, static_cast<std::size_t>(o.budget));
  const std::size_t total = o.budget > 0 ? sampled.size() : sweep.count();
  const auto design_at = [&](std::size_t j) { return o.budget > 0 ? sampled[j] : j; };
  const std::size_t in_shard = total > shard.k ? (total - shard.k + shard.n - 1) / shard.n : 0;

  std::unique_ptr<OutputFile> file;
  if (!o.out.empty()) file = std::make_unique<OutputFile>(o.out);
  std::ostream& out = file ? file->stream() : std::cout;
  // Blocks of the shard's designs are evaluated on every thread and written in order, so the
  // bytes never depend on the thread count and the memory never on the design count.
  const std::size_t block = 256 * threads;
  std::vector<std::string> lines(block);
  std::size_t done = 0, feasible = 0;
  ProgressBar bar("sweep");
  unsigned started = threads;  // the threads the system gave at the last block
  while (done < in_shard) {
    const std::size_t in_block = std::min(block, in_shard - done);
    // Each worker takes the block's next design until none is left, so however many threads
    // the system grants (this one always works too) every design is evaluated once.
    std::atomic<std::size_t> next{0};
    std::vector<std::size_t> feasible_by(threads, 0);
    std::vector<std::string> errors(threads);
    const auto work = [&](unsigned t) {
      try {
        for (std::size_t i = next++; i < in_block; i = next++) {
          const DesignResult r = sweep.evaluate(design_at(shard.k + (done + i) * shard.n));
          feasible_by[t] += r.feasible ? 1 : 0;
          lines[i] = json_text(design_json(r, spec), -1);
        }
      } catch (const std::exception& e) {
        errors[t] = e.what();
      }
    };
    std::vector<std::thread> workers;
    for (unsigned t = 1; t < threads; ++t) {
      try {
        workers.emplace_back(work, t);
      } catch (const std::system_error&) {
        break;  // no more threads (a process or memory limit): fewer do the work
      }
    }
    started = static_cast<unsigned>(workers.size()) + 1;
    work(0);
    for (std::thread& w : workers) w.join();
    for (const std::string& e : errors)
      if (!e.empty()) throw NoAnswerError(e);
    for (std::size_t i = 0; i < in_block; ++i) out << lines[i] << '\n';
    done += in_block;
    for (const std::size_t f : feasible_by) feasible += f;
    bar.update(static_cast<double>(done) / static_cast<double>(in_shard));
  }
  if (file) file->commit();
  // The summary goes to stdout beside a file, else to stderr, where it stays out of the lines.
  std::ostream& summary = file ? std::cout : std::cerr;
  summary << done << " designs of " << sweep.count();
  if (o.budget > 0)
    summary << " (" << total << " sampled by a Latin hypercube of " << o.budget << ")";
  summary << ", shard " << o.shard << ", " << feasible << " feasible, on " << started
          << " thread(s)";
  if (started < threads) summary << " (" << threads << " asked; the system gave no more)";
  summary << (file ? "; wrote " + o.out : std::string()) << "\n";
  return 0;
}

struct ParetoOptions {
  std::vector<std::string> files;
  std::string objectives = "payload,mass", svg;
  bool all = false;  // infeasible designs too
};

// An objective of the front: the design line's key, whether more is better, and its axis in a
// plot (in the unit the table prints it in).
struct Objective {
  std::string name, key;
  bool maximize;
  std::string label;
  double plot_scale = 1.0;  // the line's SI value times this is the axis's unit

  double of(const nlohmann::json& design) const {
    return design.contains(key) && design[key].is_number()
               ? design[key].get<double>()
               : std::numeric_limits<double>::quiet_NaN();
  }
};

std::vector<Objective> parse_objectives(const std::string& text) {
  const std::vector<Objective> known = {
      {"payload", "payload_kg", true, "payload limit (kg)"},
      {"continuous", "continuous_payload_kg", true, "continuous payload limit (kg)"},
      {"mass", "actuator_mass_kg", false, "servo mass (g)", 1000.0},
      {"cost", "cost", false, "cost"},
      {"duration", "duration_s", false, "motion duration (s)"}};
  std::vector<Objective> out;
  std::stringstream in(text);
  for (std::string name; std::getline(in, name, ',');) {
    const auto it = std::find_if(known.begin(), known.end(),
                                 [&](const Objective& o) { return o.name == name; });
    if (it == known.end())
      throw InputError(
          "", "--objectives",
          quoted_value(name) + " is not one of payload, continuous, mass, cost, duration");
    out.push_back(*it);
  }
  if (out.size() < 2) throw InputError("", "--objectives", "needs two objectives or more");
  return out;
}

int run_pareto(const ParetoOptions& o, const GlobalOptions& g) {
  const std::vector<Objective> objectives = parse_objectives(o.objectives);
  // Each design's line as read (parsed again only for the front's rows: a million parsed
  // objects would take gigabytes), its index and its objectives.
  std::vector<std::string> designs;
  std::vector<long long> indices;
  std::vector<std::vector<double>> points;
  std::vector<bool> feasible;
  // The designs the front leaves out (infeasible ones, without --all), kept only as the plot's
  // points: the first objective against the second.
  ChartSeries left_out{{}, {}, "infeasible design", "#e8a0a0", false, true};
  const auto plotted = [&](const nlohmann::json& d, std::size_t k) {
    return objectives[k].of(d) * objectives[k].plot_scale;
  };
  std::size_t read = 0;
  read_sweep_designs(o.files, [&](const nlohmann::json& d, const std::string& line, std::size_t) {
    ++read;
    const bool ok = d["feasible"].get<bool>();
    if (!o.all && !ok) {
      left_out.x.push_back(plotted(d, 1));
      left_out.y.push_back(plotted(d, 0));
      return;
    }
    std::vector<double> point;
    for (const Objective& ob : objectives)
      point.push_back(ob.maximize ? ob.of(d) : -ob.of(d));  // the front maximizes every objective
    points.push_back(point);
    feasible.push_back(ok);
    designs.push_back(line);
    indices.push_back(d["index"].get<long long>());
  });
  const std::vector<std::size_t> front = pareto_front(points);
  // Designs of the front with the same objectives (the same servos and timing at different
  // design payloads, for one) are ties: one row each, the first index standing for the others.
  std::vector<std::vector<std::size_t>> ties;
  for (const std::size_t i : front) {
    const auto same = std::find_if(ties.begin(), ties.end(), [&](const auto& group) {
      return points[group.front()] == points[i];
    });
    if (same == ties.end())
      ties.push_back({i});
    else
      same->push_back(i);
  }
  if (!o.svg.empty()) {
    ChartPanel panel{"designs and their front", objectives[1].label, objectives[0].label, {}};
    ChartSeries ok{{}, {}, "feasible design", "#c7c7c7", false, true},
        best{{}, {}, "front", "#1f77b4", false, true};
    const auto value = [&](std::size_t i, std::size_t k) {
      return (objectives[k].maximize ? points[i][k] : -points[i][k]) * objectives[k].plot_scale;
    };
    for (std::size_t i = 0; i < points.size(); ++i) {
      ChartSeries& series = feasible[i] ? ok : left_out;
      series.x.push_back(value(i, 1));
      series.y.push_back(value(i, 0));
    }
    for (const std::size_t i : front) {
      best.x.push_back(value(i, 1));
      best.y.push_back(value(i, 0));
    }
    panel.series = {left_out, ok, best};
    const std::string title =
        "Pareto front: " + std::to_string(front.size()) + " of " +
        (o.all ? std::to_string(read) + " designs"
               : "the " + std::to_string(designs.size()) + " feasible designs (" +
                     std::to_string(read) + " in all)");
    write_file_atomically(o.svg, charts_svg(title, {panel}));
  }
  if (g.json) {
    nlohmann::json front_indices = nlohmann::json::array(), tie_groups = nlohmann::json::array();
    for (const std::size_t i : front) front_indices.push_back(indices[i]);
    for (const auto& group : ties)
      if (group.size() > 1) {
        nlohmann::json members = nlohmann::json::array();
        for (const std::size_t i : group) members.push_back(indices[i]);
        tie_groups.push_back(members);
      }
    print_json({{"front", front_indices},
                {"ties", tie_groups},
                {"designs", read},
                {"considered", designs.size()},
                {"feasible_only", !o.all},
                {"objectives", o.objectives}});
    return 0;
  }
  std::cout << front.size() << " of " << designs.size()
            << (o.all ? " designs (infeasible ones too)"
                      : " feasible designs (" + std::to_string(read) + " in all)")
            << " are on the front (";
  for (std::size_t k = 0; k < objectives.size(); ++k)
    std::cout << (k ? ", " : "") << objectives[k].name
              << (objectives[k].maximize ? " up" : " down");
  std::cout << ")";
  if (ties.size() < front.size())
    std::cout << ", in " << ties.size() << " rows: designs equal in every objective share one";
  std::cout << "\n\n";
  const auto has = [&](const char* name) {
    return std::any_of(objectives.begin(), objectives.end(),
                       [&](const Objective& ob) { return ob.name == name; });
  };
  const bool with_duration = has("duration"), with_cost = has("cost");
  std::vector<std::string> header = {"index", "actuators", "links", "time scale"};
  if (with_duration) header.push_back("duration");
  header.insert(header.end(), {"design payload", "payload", "continuous", "servo mass"});
  if (with_cost) header.push_back("cost");
  header.insert(header.end(), {"feasible", "ties"});
  Table table(header);
  const auto kg = [](const nlohmann::json& v) {
    return v.is_number() ? fixed(v.get<double>(), 4) + " kg" : std::string("none");
  };
  for (const auto& group : ties) {
    const nlohmann::json d = nlohmann::json::parse(designs[group.front()]);
    std::string names;
    for (const auto& a : d["design"]["actuators"])
      names += (names.empty() ? "" : ", ") + a.get<std::string>();
    const nlohmann::json& mass = d["actuator_mass_kg"];
    std::string links;
    if (d["design"].contains("links"))
      for (const auto& [joint, factor] : d["design"]["links"].items())
        links += (links.empty() ? "" : ", ") + joint + " ×" + fixed(factor.get<double>(), 2);
    std::string tied;
    for (std::size_t k = 1; k < group.size(); ++k)
      tied += (tied.empty() ? "" : ", ") + std::to_string(indices[group[k]]);
    std::vector<std::string> row = {std::to_string(d["index"].get<std::size_t>()), names,
                                    links.empty() ? "—" : links,
                                    fixed(d["design"]["time_scale"].get<double>(), 3)};
    if (with_duration) row.push_back(fixed(d["duration_s"].get<double>(), 3) + " s");
    row.insert(row.end(),
               {kg(d["design"]["payload_kg"]), kg(d["payload_kg"]), kg(d["continuous_payload_kg"]),
                mass.is_number() ? fixed(mass.get<double>() * 1000.0, 1) + " g" : "unknown"});
    if (with_cost)
      row.push_back(d["cost"].is_number() ? fixed(d["cost"].get<double>(), 2) : "unknown");
    row.insert(row.end(), {d["feasible"].get<bool>() ? "yes" : "no", tied.empty() ? "—" : tied});
    table.add_row(row);
  }
  table.print(std::cout);
  if (!o.svg.empty()) std::cout << "wrote " << o.svg << "\n";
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
  cmd->add_option(
         "--budget", o->budget,
         "Sample this many designs by a Latin hypercube over the axes instead of every one")
      ->check(CLI::Range(1LL, 1'000'000LL))
      ->type_name("N");
  cmd->footer(
      "Each line: {index, design: {actuators, time_scale, payload_kg}, payload_kg (the exact peak\n"
      "limit for that design's servos and timing), continuous_payload_kg, actuator_mass_kg, cost,\n"
      "feasible (the design's payload within the peak limit, and the continuous one where the\n"
      "task checks RMS), reason (why, where infeasible), utilization per joint}.\n\n"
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
  pareto
      ->add_option("--objectives", p->objectives,
                   "Two or more of payload, continuous (up), mass, cost, duration (down); "
                   "default payload,mass")
      ->type_name("LIST");
  pareto->add_option("--svg", p->svg, "Plot the first objective against the second")
      ->type_name("F.svg");
  pareto->add_flag("--all", p->all,
                   "Infeasible designs too (by default the front is of the feasible designs: "
                   "those whose payload the task's checks let them carry)");
  pareto->footer(
      "A design is on the front when no other is as good in every objective and better in one.\n"
      "Designs equal in every objective (the same servos and timing at different design payloads)\n"
      "are ties: one row, the others under 'ties'; JSON front lists them all, ties groups them.\n\n"
      "Examples:\n"
      "  armcap pareto designs.jsonl\n"
      "  armcap pareto designs.jsonl --objectives payload,mass,duration --svg front.svg");
  pareto->callback([&run, &global, p] { run = [&global, p] { return run_pareto(*p, global); }; });
}

}  // namespace armcap::cli
