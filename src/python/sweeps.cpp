// Sweeps from Python: sweep(spec) an iterator of the designs' dicts, evaluated a block at a time
// on every core (the program's SweepRunner) and handed over in order, and pareto over the JSON
// Lines files sweeps wrote.

#include <deque>
#include <memory>
#include <string>
#include <thread>

#include "analyses.hpp"
#include "armcap/io/argument_values.hpp"
#include "armcap/io/json_values.hpp"
#include "armcap/io/output_file.hpp"
#include "armcap/io/sweep_file.hpp"
#include "armcap/report/command_answers.hpp"
#include "armcap/report/pareto.hpp"
#include "armcap/report/result_json.hpp"
#include "armcap/sizing/sweep_run.hpp"
#include "python_values.hpp"

namespace armcap::python {

namespace {

/// armcap.Sweep: the designs of one shard of a sweep, as `armcap sweep SPEC --shard K/N
/// [--budget B]` prints them, one dict a design.
class SweepIterator {
 public:
  SweepIterator(const std::string& file, const ShardArgument& shard, std::size_t budget,
                unsigned threads)
      : spec_(load_sweep(file)),
        sweep_(sweep_evaluator(spec_)),
        selection_(sweep_, shard.index, shard.count, budget),
        runner_(sweep_, threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency())) {
  }

  const std::vector<std::string>& warnings() const { return sweep_.warnings(); }
  std::size_t size() const { return selection_.size(); }
  std::size_t designs() const { return sweep_.count(); }

  py::object next() {
    if (lines_.empty()) {
      if (next_ >= selection_.size()) throw py::stop_iteration();
      py::gil_scoped_release unlocked;
      const std::size_t to = next_ + runner_.block();
      runner_.run(
          selection_, next_, to,
          [this](const DesignResult& r) { return json_text(design_json(r, spec_), -1); },
          [this](const RenderedDesign& d) { lines_.push_back(d.line); });
      next_ = std::min(to, selection_.size());
    }
    // The line as Python's json module reads it: the dict of the program's line, and no JSON
    // parser compiled into the module.
    const py::object design = py::module_::import("json").attr("loads")(py::bytes(lines_.front()));
    lines_.pop_front();
    return design;
  }

 private:
  SweepSpec spec_;
  SweepEvaluator sweep_;
  SweepSelection selection_;
  SweepRunner runner_;
  std::size_t next_ = 0;  // the first position not yet evaluated
  std::deque<std::string> lines_;
};

}  // namespace

void add_sweeps(py::module_& m) {
  using py::arg;
  py::class_<SweepIterator>(m, "Sweep",
                            "The designs of a sweep's shard, one dict a design, in the order\n"
                            "armcap sweep prints its JSON lines (sweep returns one).")
      .def("__iter__", [](SweepIterator& s) -> SweepIterator& { return s; })
      .def("__next__", &SweepIterator::next)
      .def("__len__", &SweepIterator::size, "The shard's designs.")
      .def_property_readonly("designs", &SweepIterator::designs,
                             "The sweep's designs, every shard's, before any budget.")
      .def("__repr__", [](const SweepIterator& s) {
        return "<armcap.Sweep: " + std::to_string(s.size()) + " design(s) of " +
               std::to_string(s.designs()) + ">";
      });

  m.def(
      "sweep",
      [](const py::object& spec, const py::object& shard, const py::object& threads,
         const py::object& budget) {
        const std::string file = path_text(spec, "spec");
        const ShardArgument part = parse_shard_argument(option_text(shard, "shard"), "shard");
        const auto b =
            static_cast<std::size_t>(integer_option(budget, "budget", 0, 1'000'000'000LL));
        const auto t = static_cast<unsigned>(integer_option(threads, "threads", 0, 1024));
        std::unique_ptr<SweepIterator> s;
        {
          py::gil_scoped_release unlocked;
          s = std::make_unique<SweepIterator>(file, part, b, t);
        }
        for (const std::string& w : s->warnings())
          if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
        return s;
      },
      arg("spec"), py::kw_only(), arg("shard") = "1/1", arg("threads") = 0, arg("budget") = 0,
      "Every design of a sweep (robots/sweeps/*.json), evaluated on every core a block at a\n"
      "time and yielded in order as the dicts of armcap sweep SPEC's JSON lines. shard: \"K/N\",\n"
      "the K-th of N shards (designs K, K + N, ...); threads: 0 for every core; budget: a Latin\n"
      "hypercube sample of that many designs (0: every one).");

  m.def(
      "pareto",
      [](const py::object& files, const py::object& objectives, const py::object& where,
         const py::object& group_by, bool all, const py::object& svg) {
        const std::vector<std::string> paths = path_list(files, "files");
        const std::string names = option_text(objectives, "objectives");
        ParetoOptions options;
        options.objectives = parse_pareto_objectives(names);
        options.all = all;
        if (const auto text = optional_text(where, "where"))
          options.where = parse_design_filters(*text);
        if (!group_by.is_none()) options.group_by = py::str(group_by).cast<std::string>();
        const std::string plot = svg.is_none() ? "" : path_text(svg, "svg");
        nlohmann::json doc;
        {
          py::gil_scoped_release unlocked;
          const ParetoResult r = pareto_of_designs(paths, options);
          if (!plot.empty()) write_file_atomically(plot, pareto_svg(r));
          doc = pareto_json(r, names);
        }
        return to_python(doc);
      },
      arg("files"), py::kw_only(), arg("objectives") = "payload,mass", arg("where") = py::none(),
      arg("group_by") = py::none(), arg("all") = false, arg("svg") = py::none(),
      "The designs of sweep outputs (JSON Lines files, one path or a list) that no other beats:\n"
      "armcap pareto FILE... --json, as a dict. objectives: \"payload,mass\" (default), with\n"
      "continuous, duration, cost; where: \"AXIS=VALUE,...\" keeps designs with those axes;\n"
      "group_by: one front per value of that axis; all: infeasible designs too; svg: the plot.");
}

}  // namespace armcap::python
