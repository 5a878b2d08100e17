// armcap sweep SPEC : every design of a sweep, one JSON line each, on every core.
// armcap pareto F.jsonl... : the designs no other beats in payload and actuator mass.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <thread>

#include "args.hpp"
#include "armcap/core/error.hpp"
#include "armcap/io/sweep_file.hpp"
#include "armcap/report/command_answers.hpp"
#include "armcap/report/pareto.hpp"
#include "armcap/report/plots.hpp"
#include "armcap/report/result_json.hpp"
#include "armcap/report/sweep_output.hpp"
#include "armcap/sizing/sweep_run.hpp"
#include "progress.hpp"
#include "table.hpp"

namespace armcap::cli {

namespace {

struct SweepOptions {
  std::string spec, shard = "1/1", out;
  int threads = 0;       // 0: every core
  long long budget = 0;  // 0: every design
  bool resume = false;   // continue --out in place
};

int run_sweep(const SweepOptions& o, const GlobalOptions&) {
  const SweepSpec spec = load_sweep(o.spec);
  const SweepEvaluator sweep = sweep_evaluator(spec);
  for (const std::string& w : sweep.warnings()) std::cerr << "warning: " << w << '\n';
  const ShardArgument shard = parse_shard_argument(o.shard, "--shard");
  if (o.resume && o.out.empty())
    throw InputError("", "--resume", "continues the file --out names: give --out");
  // The designs to run: every one, or a Latin hypercube sample of the budget's size; this
  // shard's are the k-th, (k + n)-th, ... of them.
  const SweepSelection selection(sweep, shard.index, shard.count,
                                 static_cast<std::size_t>(o.budget));
  const SweepResume resume =
      o.resume ? sweep_resume_point(o.out, selection, sweep, spec) : SweepResume{};
  SweepRunner runner(sweep, o.threads > 0 ? static_cast<unsigned>(o.threads)
                                          : std::max(1u, std::thread::hardware_concurrency()));
  // Written whole or not at all, or (--resume) in place a whole line at a time.
  std::unique_ptr<OutputFile> file;
  std::unique_ptr<LineAppender> appended;
  if (o.resume)
    appended = std::make_unique<LineAppender>(o.out, resume.bytes);
  else if (!o.out.empty())
    file = std::make_unique<OutputFile>(o.out);
  std::ostream* out = file ? &file->stream() : (appended ? nullptr : &std::cout);
  std::size_t done = resume.designs, feasible = 0;
  const std::size_t in_shard = selection.size();
  ProgressBar bar("sweep");
  runner.run(
      selection, resume.designs, selection.size(),
      [&](const DesignResult& r) { return json_text(design_json(r, spec), -1); },
      [&](const RenderedDesign& d) {
        if (appended)
          appended->append(d.line);
        else
          *out << d.line << '\n';
        feasible += d.feasible ? 1 : 0;
        ++done;
        if ((done & 0xFF) == 0 || done == in_shard)
          bar.update(static_cast<double>(done) / static_cast<double>(in_shard));
      });
  if (file) file->commit();
  // The summary goes to stdout beside a file, else to stderr, where it stays out of the lines.
  std::ostream& summary = o.out.empty() ? std::cerr : std::cout;
  summary << done << " designs of " << sweep.count();
  if (o.budget > 0)
    summary << " (" << selection.total() << " sampled by a Latin hypercube of " << o.budget << ")";
  summary << ", shard " << o.shard << ", ";
  if (resume.designs == 0)
    summary << feasible << " feasible";
  else if (done > resume.designs)
    summary << feasible << " feasible of the " << done - resume.designs << " run now";
  else
    summary << "none left to run";
  summary << ", on " << runner.threads() << " thread(s)";
  if (runner.threads() < runner.asked())
    summary << " (" << runner.asked() << " asked; the system gave no more)";
  if (o.resume)
    summary << "; resumed after " << resume.designs << " design(s) already in " << o.out
            << (resume.torn ? " (its torn last line redone)" : "");
  else if (file)
    summary << "; wrote " << o.out;
  summary << "\n";
  return 0;
}

struct ParetoArguments {
  std::vector<std::string> files;
  std::string objectives = "payload,mass", svg, where, group_by;
  bool all = false;  // infeasible designs too
};

// One front's rows: each design's servos by joint, its axes and its answers.
void print_front(std::ostream& out, const ParetoGroup& g, const ParetoResult& r) {
  const auto has = [&](const char* name) {
    return std::any_of(r.objectives.begin(), r.objectives.end(),
                       [&](const ParetoObjective& ob) { return ob.name == name; });
  };
  const bool with_duration = has("duration"), with_cost = has("cost");
  const std::size_t joints =
      g.rows.empty() ? 0 : g.rows.front().design["design"]["actuators"].size();
  std::vector<std::string> header = {"index"};
  for (std::size_t j = 0; j < joints; ++j) header.push_back("joint " + std::to_string(j + 1));
  header.insert(header.end(), {"links", "time scale"});
  if (with_duration) header.push_back("duration");
  header.insert(header.end(), {"design payload", "payload", "continuous", "servo mass"});
  if (with_cost) header.push_back("cost");
  header.insert(header.end(), {"feasible", "ties"});
  Table table(header);
  const auto kg = [](const nlohmann::json& v) {
    return v.is_number() ? fixed(v.get<double>(), 4) + " kg" : std::string("none");
  };
  for (const ParetoRow& row : g.rows) {
    const nlohmann::json& d = row.design;
    std::vector<std::string> cells = {std::to_string(d["index"].get<std::size_t>())};
    for (const auto& a : d["design"]["actuators"]) cells.push_back(a.get<std::string>());
    std::string links;
    if (d["design"].contains("links"))
      for (const auto& [joint, factor] : d["design"]["links"].items())
        links += (links.empty() ? "" : ", ") + joint + " ×" + fixed(factor.get<double>(), 2);
    std::string tied;
    for (const long long i : row.tied) tied += (tied.empty() ? "" : ", ") + std::to_string(i);
    cells.insert(cells.end(),
                 {links.empty() ? "—" : links, fixed(d["design"]["time_scale"].get<double>(), 3)});
    if (with_duration) cells.push_back(fixed(d["duration_s"].get<double>(), 3) + " s");
    const nlohmann::json& mass = d["actuator_mass_kg"];
    cells.insert(
        cells.end(),
        {kg(d["design"]["payload_kg"]), kg(d["payload_kg"]), kg(d["continuous_payload_kg"]),
         mass.is_number() ? fixed(mass.get<double>() * 1000.0, 1) + " g" : "unknown"});
    if (with_cost)
      cells.push_back(d["cost"].is_number() ? fixed(d["cost"].get<double>(), 2) : "unknown");
    cells.insert(cells.end(),
                 {d["feasible"].get<bool>() ? "yes" : "no", tied.empty() ? "—" : tied});
    table.add_row(cells);
  }
  table.print(out);
}

int run_pareto(const ParetoArguments& a, const GlobalOptions& g) {
  ParetoOptions options;
  options.objectives = parse_pareto_objectives(a.objectives);
  options.all = a.all;
  if (!a.where.empty()) options.where = parse_design_filters(a.where);
  options.group_by = a.group_by;
  const ParetoResult r = pareto_of_designs(a.files, options);
  if (!a.svg.empty()) write_file_atomically(a.svg, pareto_svg(r));
  if (g.json) {
    print_json(pareto_json(r, a.objectives));
    return 0;
  }
  std::size_t on_fronts = 0, rows = 0;
  for (const ParetoGroup& group : r.groups)
    on_fronts += group.front.size(), rows += group.rows.size();
  std::cout << r.read << " designs read";
  for (const auto& [text, removed] : r.removed) std::cout << "; " << text << " removed " << removed;
  if (r.feasible_only) std::cout << "; " << r.infeasible_left_out << " infeasible left out";
  std::cout << "\n"
            << on_fronts << " of the " << r.considered
            << (r.feasible_only ? " feasible designs" : " designs (infeasible ones too)")
            << " are on " << (r.groups.size() == 1 ? "the front" : "the fronts") << " (";
  for (std::size_t k = 0; k < r.objectives.size(); ++k)
    std::cout << (k ? ", " : "") << r.objectives[k].name
              << (r.objectives[k].maximize ? " up" : " down");
  std::cout << ")";
  if (rows < on_fronts)
    std::cout << ", in " << rows << " rows: designs equal in every objective share one";
  std::cout << "\n";
  for (const ParetoGroup& group : r.groups) {
    std::cout << "\n";
    if (!group.axis.empty())
      std::cout << group.axis << " = " << axis_value_text(group.axis, group.value) << ": "
                << group.front.size() << " of " << group.considered << " on its front\n";
    print_front(std::cout, group, r);
  }
  if (!a.svg.empty()) std::cout << "wrote " << a.svg << "\n";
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
  cmd->add_flag("--resume", o->resume,
                "Continue --out where a killed run of this sweep and shard stopped: its whole "
                "lines kept (checked against the spec), a torn last line redone, the file "
                "written in place a line at a time");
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

  auto p = std::make_shared<ParetoArguments>();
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
  pareto
      ->add_option("--where", p->where,
                   "Only designs with these axes fixed or in these ranges: AXIS=VALUE or "
                   "AXIS=LOW..HIGH, comma-separated (time_scale, payload with units, "
                   "links.JOINT, actuators.N for joint N from 1)")
      ->type_name("FILTERS");
  pareto
      ->add_option("--group-by", p->group_by,
                   "One front per value of this axis (time_scale, payload, links.JOINT, "
                   "actuators.N)")
      ->type_name("AXIS");
  pareto->footer(
      "A design is on the front when no other is as good in every objective and better in one.\n"
      "Designs equal in every objective (the same servos and timing at different design payloads)\n"
      "are ties: one row, the others under 'ties'; JSON front lists them all, ties groups them.\n"
      "The axes that are no objective are free unless --where fixes them: without it the front\n"
      "favours the slowest timing and the lightest arm. Each filter says how many it removed.\n\n"
      "Examples:\n"
      "  armcap pareto designs.jsonl\n"
      "  armcap pareto designs.jsonl --where 'time_scale=1,links.shoulder=1'\n"
      "  armcap pareto designs.jsonl --where 'payload=100 g' --group-by time_scale\n"
      "  armcap pareto designs.jsonl --objectives payload,mass,duration --svg front.svg");
  pareto->callback([&run, &global, p] { run = [&global, p] { return run_pareto(*p, global); }; });
}

}  // namespace armcap::cli
