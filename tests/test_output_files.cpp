// Every output writer: never through a link or a file someone placed at a temporary name, never
// over one of the command's own inputs, and a report folder whole or not at all.

#include <doctest/doctest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "support.hpp"

namespace armcap::test {

namespace {

namespace fs = std::filesystem;

const std::string kRobots = source_path("robots");

std::set<std::string> entries(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

std::map<std::string, std::string> contents(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    files[e.path().filename().string()] = read_file(e.path().string());
  return files;
}

// A scratch folder with copies of the SainSmart robot, its catalog, a task and the sweep over
// its servos, so that a command can be pointed at its own inputs.
struct Workplace {
  ScratchDir dir;
  std::string robot = dir.path("s5.json"), task = dir.path("pick_place.json"),
              sweep = dir.path("sweep.json");
  Workplace() {
    fs::copy_file(kRobots + "/sainsmart_s5.json", robot);
    fs::copy_file(kRobots + "/actuators.json", dir.path("actuators.json"));
    fs::copy(kRobots + "/bam", dir.path("bam"), fs::copy_options::recursive);  // the catalog's
    const std::string text = read_file(kRobots + "/tasks/sainsmart_pick_place.json");
    nlohmann::json t = nlohmann::json::parse(text);
    t["robot"] = "s5.json";
    dir.write_json("pick_place.json", t);
    dir.write_json("sweep.json", nlohmann::json::parse(R"({"schema": "armcap.sweep/1",
      "robot": "s5.json", "task": "pick_place.json",
      "axes": {"actuators": [["MG996R"], ["DS3218", "MG996R"], ["MG996R"], ["MG996R"]]}})"));
  }
};

}  // namespace

TEST_CASE("no writer follows a link or opens a file at a temporary-looking name") {
  Workplace w;
  const std::string out = w.dir.path("out"), elsewhere = w.dir.path("elsewhere");
  fs::create_directory(out);
  fs::create_directory(elsewhere);
  const std::string victim = w.dir.write("elsewhere/victim.txt", "VICTIM\n");
  REQUIRE(run_cli("sweep " + w.sweep + " --out " + w.dir.path("designs.jsonl")).exit_code == 0);
  struct Writer {
    std::string command;
    std::vector<std::string> files;  // what it writes under out/
  };
  const std::vector<Writer> writers = {
      {"trajectory " + w.task + " --robot " + w.robot + " --out " + out + "/t.csv", {"t.csv"}},
      {"workspace " + w.robot + " --samples 4 --out " + out + "/w.csv --out " + out + "/w.svg",
       {"w.csv", "w.svg"}},
      {"simulate " + w.robot + " --torque 0,0,0,0 --duration 0.1 --out " + out + "/s.csv",
       {"s.csv"}},
      {"timing " + w.robot + " " + w.task + " --grid 60 --out " + out + "/f.csv", {"f.csv"}},
      {"sweep " + w.sweep + " --out " + out + "/d.jsonl", {"d.jsonl"}},
      {"convert " + w.robot + " --to urdf --out " + out + "/s5.urdf", {"s5.urdf"}},
      {"pareto " + w.dir.path("designs.jsonl") + " --svg " + out + "/front.svg", {"front.svg"}},
      {"report " + w.robot + " " + w.task + " --out " + out + "/report",
       {"report/report.md", "report/report.json", "report/torques.svg"}},
  };
  for (const Writer& writer : writers) {
    CAPTURE(writer.command);
    fs::create_directories(out + "/report");
    // The old temporary name of every output, a link to the victim; the output itself a link
    // to the victim too (a link at the target is replaced, never written through).
    for (const std::string& f : writer.files) {
      fs::create_symlink(victim, out + "/" + f + ".partial");
      fs::create_symlink(victim, out + "/" + f);
    }
    const CommandResult r = run_cli(writer.command);
    CHECK_MESSAGE(r.exit_code == 0, r.output);
    CHECK(read_file(victim) == "VICTIM\n");
    for (const std::string& f : writer.files) {
      CAPTURE(f);
      CHECK(fs::is_symlink(out + "/" + f + ".partial"));
      CHECK(!fs::is_symlink(out + "/" + f));
      CHECK(fs::is_regular_file(out + "/" + f));
      CHECK(fs::file_size(out + "/" + f) > 0);
    }
    fs::remove_all(out);
    fs::create_directory(out);
  }
  // A regular file that happens to have the old temporary's name is kept as it was.
  const std::string kept = w.dir.write("out/t.csv.partial", "KEEP\n");
  REQUIRE(run_cli("trajectory " + w.task + " --robot " + w.robot + " --out " + out + "/t.csv")
              .exit_code == 0);
  CHECK(read_file(kept) == "KEEP\n");
  CHECK(entries(out) == std::set<std::string>{"t.csv", "t.csv.partial"});
}

TEST_CASE(
    "an output over a device, a FIFO or the standard output is written through, never replaced") {
  Workplace w;
  const std::string node = w.dir.path("node");
  // Every writer of a file (report writes a folder, tried below).
  const std::vector<std::string> writers = {
      "trajectory " + w.task + " --robot " + w.robot + " --out " + node,
      "workspace " + w.robot + " --samples 4 --out " + node + ".svg",
      "simulate " + w.robot + " --torque 0,0,0,0 --duration 0.1 --out " + node,
      "timing " + w.robot + " " + w.task + " --grid 60 --out " + node,
      "sweep " + w.sweep + " --out " + node,
      "convert " + w.robot + " --to urdf --out " + node,
      "thermal " + kRobots + "/so101_12v.json " + kRobots +
          "/tasks/so101_12v_lift_hold_lower.json --out " + node,
  };
  const auto kind = [](const std::string& path) {
    struct stat st {};
    REQUIRE(::lstat(path.c_str(), &st) == 0);
    return st.st_mode & S_IFMT;
  };
  // A FIFO with a reader gets every byte; the FIFO stays a FIFO.
  for (const std::string& command : writers) {
    CAPTURE(command);
    const std::string fifo = command.find(".svg") != std::string::npos ? node + ".svg" : node;
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const std::string captured = w.dir.path("captured");
    const CommandResult r = run_cli(command + "; status=$?; wait; exit $status",
                                    "cat " + fifo + " > " + captured + " & true");
    CHECK_MESSAGE(r.exit_code == 0, r.output);
    CHECK(kind(fifo) == S_IFIFO);
    CHECK(fs::file_size(captured) > 100);
    fs::remove(fifo);
    fs::remove(captured);
  }
  // A FIFO nobody reads: refused at once (a hang would be stopped by timeout, exit 124).
  REQUIRE(::mkfifo(node.c_str(), 0600) == 0);
  for (const std::string& command : writers) {
    if (command.find(".svg") != std::string::npos) continue;
    CAPTURE(command);
    const CommandResult r = run_cli(command, "", 20);
    CHECK(r.exit_code == 2);
    CHECK_MESSAGE(r.output.find("is a FIFO (named pipe) with no reader") != std::string::npos,
                  r.output);
    CHECK(kind(node) == S_IFIFO);
  }
  fs::remove(node);
  // The standard output, through /dev/stdout, wherever it goes (here a pipe to the test).
  const CommandResult piped =
      run_cli("trajectory " + w.task + " --robot " + w.robot + " --json --out /dev/stdout");
  CHECK(piped.exit_code == 0);
  CHECK(piped.output.find("t_s,q1,q2,q3,q4") != std::string::npos);
  CHECK(kind("/dev/stdout") == S_IFLNK);
  // A socket another process listens on cannot be opened as a file: refused, left in place.
  const int listener = ::socket(AF_UNIX, SOCK_STREAM, 0);
  REQUIRE(listener >= 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, node.c_str(), sizeof address.sun_path - 1);
  if (node.size() < sizeof address.sun_path &&
      ::bind(listener, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0) {
    const CommandResult r = run_cli(writers.front());
    CHECK(r.exit_code == 2);
    CHECK(r.output.find("is a socket") != std::string::npos);
    CHECK(kind(node) == S_IFSOCK);
    fs::remove(node);
  }
  ::close(listener);
  // Device nodes of the test's own (as root: a copy of /dev/null, and of the first loop device).
  if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
    for (const std::string& command : writers) {
      CAPTURE(command);
      const std::string device = command.find(".svg") != std::string::npos ? node + ".svg" : node;
      if (device != node) REQUIRE(::mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0);
      const CommandResult r = run_cli(command);
      CHECK_MESSAGE(r.exit_code == 0, r.output);
      CHECK(kind(device) == S_IFCHR);
      if (device != node) fs::remove(device);
    }
    // A report is a folder: a device where it goes is refused and stays.
    const CommandResult report = run_cli("report " + w.robot + " " + w.task + " --out " + node);
    CHECK(report.exit_code == 2);
    CHECK(kind(node) == S_IFCHR);
    fs::remove(node);
    REQUIRE(::mknod(node.c_str(), S_IFBLK | 0600, makedev(7, 0)) == 0);
    const CommandResult block = run_cli(writers.front());
    CHECK(block.exit_code == 2);
    CHECK(block.output.find("is a block device") != std::string::npos);
    CHECK(kind(node) == S_IFBLK);
    fs::remove(node);
  } else {
    MESSAGE("mknod is not allowed here (not root): the device nodes are not tried");
  }
  // Two outputs at one path: refused before either is written.
  const std::string thermal =
      "thermal " + kRobots + "/so101_12v.json " + kRobots + "/tasks/so101_12v_lift_hold_lower.json";
  for (const std::string& second : {node, w.dir.path(".") + "/node"}) {
    const CommandResult twice = run_cli(thermal + " --out " + node + " --svg " + second);
    CHECK(twice.exit_code == 2);
    CHECK(twice.output.find("is given for two outputs of this command") != std::string::npos);
    CHECK(!fs::exists(node));
  }
  // An empty name is a mistake, not the standard output.
  for (const std::string option : {"--out", "--svg"}) {
    const CommandResult r = run_cli("thermal " + kRobots + "/so101_12v.json " + kRobots +
                                    "/tasks/so101_12v_lift_hold_lower.json " + option + " ''");
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(option + std::string(": an empty file name")) != std::string::npos);
  }
}

TEST_CASE("an output that names one of the command's inputs is refused, the input unchanged") {
  Workplace w;
  const std::string robot_text = read_file(w.robot), task_text = read_file(w.task),
                    sweep_text = read_file(w.sweep);
  REQUIRE(run_cli("sweep " + w.sweep + " --out " + w.dir.path("designs.jsonl")).exit_code == 0);
  const std::string designs = w.dir.path("designs.jsonl"), designs_text = read_file(designs);
  for (const std::string& command : {
           "trajectory " + w.task + " --robot " + w.robot + " --out " + w.robot,
           "trajectory " + w.task + " --robot " + w.robot + " --out " +
               w.dir.path("actuators.json"),
           "simulate " + w.robot + " --torque 0,0,0,0 --duration 0.1 --out " + w.robot,
           "timing " + w.robot + " " + w.task + " --grid 60 --out " + w.task,
           "sweep " + w.sweep + " --out " + w.sweep,
           "sweep " + w.sweep + " --out " + w.task,
           "convert " + w.robot + " --to json --out " + w.robot,
           // The same file by another name.
           "convert " + w.robot + " --to json --out " + w.dir.path(".") + "/s5.json",
           "pareto " + designs + " --svg " + designs,
       }) {
    CAPTURE(command);
    const CommandResult r = run_cli(command);
    CHECK(r.exit_code == 2);
    CHECK_MESSAGE(r.output.find("is one of this command's input files") != std::string::npos,
                  r.output);
  }
  CHECK(read_file(w.robot) == robot_text);
  CHECK(read_file(w.task) == task_text);
  CHECK(read_file(w.sweep) == sweep_text);
  CHECK(read_file(designs) == designs_text);
}

TEST_CASE("a report folder is written whole or not at all") {
  Workplace w;
  // A file-size limit of 100 KiB (its signal ignored, so a write past it fails with EFBIG):
  // some of the report's files fit, others (the torque plot, report.json) do not.
  const std::string limit = "trap '' XFSZ; ulimit -f 100";
  const std::string fresh = w.dir.path("fresh/report");
  const CommandResult failed =
      run_cli("report " + w.robot + " " + w.task + " --out " + fresh, limit);
  CHECK(failed.exit_code == 2);
  CHECK(failed.output.find("nothing was written") != std::string::npos);
  CHECK(!fs::exists(w.dir.path("fresh")));  // the folders it created are gone too

  const std::string kept = w.dir.path("kept");
  REQUIRE(run_cli("report " + w.robot + " " + w.task + " --out " + kept).exit_code == 0);
  const auto before = contents(kept);
  REQUIRE(before.size() == 8);
  // Another report into the same folder (the fastest timing changes every file), which fails
  // part way: every file of the first stays as it was, and nothing else is left.
  const CommandResult again =
      run_cli("report " + w.robot + " " + w.task + " --timing optimal --out " + kept, limit);
  CHECK(again.exit_code == 2);
  CHECK(contents(kept) == before);
  // An immutable report.md (chattr +i, where the file system and the user allow it): refused
  // before any other file is replaced.
  if (std::system(("chattr +i " + kept + "/report.md 2>/dev/null").c_str()) == 0) {
    const CommandResult immutable =
        run_cli("report " + w.robot + " " + w.task + " --timing optimal --out " + kept);
    const int unlocked = std::system(("chattr -i " + kept + "/report.md").c_str());
    CHECK(unlocked == 0);
    CHECK(immutable.exit_code == 2);
    CHECK(immutable.output.find("report.md: cannot replace file") != std::string::npos);
    CHECK(contents(kept) == before);
  } else {
    MESSAGE("chattr +i is not available here: the immutable report.md is not tried");
  }
}

}  // namespace armcap::test
