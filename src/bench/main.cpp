// armcap-bench: per-call and per-analysis times of the library's kernels.
//
//   armcap-bench                       every kernel on the bundled arms, and the analyses
//   armcap-bench KERNEL ROBOT N        one kernel N times; last line "KERNEL ROBOT N ns_per_call=X"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "armcap/core/error.hpp"
#include "armcap/io/robot_file.hpp"
#include "armcap/kinematics/workspace.hpp"
#include "kdl_peer.hpp"
#include "kernels.hpp"

namespace {

using namespace armcap;

// A robot by file path, or by the name of a bundled one ("sainsmart_s5").
std::string robot_path(const std::string& name) {
  if (std::filesystem::exists(name)) return name;
  return std::string(ARMCAP_ROBOTS_DIR) + "/" + name + ".json";
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double time_kernel(const bench::Kernel& kernel, const Robot& robot, long long calls,
                   double* checksum) {
  const bench::Runner run = kernel.prepare(robot);
  run(std::min(calls, kernel.table_calls / 1000 + 1));  // warm caches
  const auto start = std::chrono::steady_clock::now();
  *checksum = run(calls);
  return seconds_since(start) * 1e9 / static_cast<double>(calls);
}

// Runs the kernel through KDL instead, after checking KDL gives the same answers.
double time_peer(const std::string& kernel, const Robot& robot, long long calls,
                 double* difference) {
  const bench::Runner run = bench::kdl_runner(kernel, robot, difference);
  run(std::min<long long>(calls, 1000));
  const auto start = std::chrono::steady_clock::now();
  run(calls);
  return seconds_since(start) * 1e9 / static_cast<double>(calls);
}

int run_one(const std::string& kernel_name, const std::string& robot_name, long long calls,
            bool peer) {
  const bench::Kernel* kernel = bench::find_kernel(kernel_name);
  if (!kernel) {
    std::cerr << "unknown kernel \"" << kernel_name << "\"; kernels:";
    for (const auto& k : bench::kernels()) std::cerr << ' ' << k.name;
    std::cerr << '\n';
    return 2;
  }
  if (calls < 1 || calls > 1'000'000'000) {
    std::cerr << "N must be between 1 and 10^9\n";
    return 2;
  }
  const Robot robot = load_robot(robot_path(robot_name));
  double ns = 0.0;
  if (peer) {
    double difference = 0.0;
    ns = time_peer(kernel_name, robot, calls, &difference);
    std::printf("kdl agrees with armcap on %zu states: largest difference %.3g\n", bench::kStates,
                difference);
    if (difference > 1e-9) {
      std::fprintf(stderr, "error: KDL and armcap disagree by %.3g\n", difference);
      return 1;
    }
  } else {
    double checksum = 0.0;
    ns = time_kernel(*kernel, robot, calls, &checksum);
    std::printf("checksum %.6g\n", checksum);
  }
  std::printf("%s %s %lld ns_per_call=%.1f\n", kernel_name.c_str(), robot_name.c_str(), calls, ns);
  return 0;
}

int run_all() {
  const char* robots[] = {"sainsmart_s5", "ipn_anthropomorphic_4dof", "puma560"};
  std::printf("%-12s %-26s %10s %14s   %s\n", "kernel", "robot", "calls", "ns/call", "one call");
  for (const auto& kernel : bench::kernels()) {
    for (const char* name : robots) {
      const Robot robot = load_robot(robot_path(name));
      const long long calls = kernel.table_calls;
      double checksum = 0.0;
      const double ns = time_kernel(kernel, robot, calls, &checksum);
      std::printf("%-12s %-26s %10lld %14.1f   %s\n", kernel.name.c_str(), name, calls, ns,
                  kernel.unit_of_work.c_str());
    }
  }
  if (bench::have_kdl()) {
    std::printf("\n%-12s %-26s %14s %14s %8s\n", "kernel", "robot", "armcap ns", "kdl ns", "ratio");
    for (const char* kernel : {"rnea", "mass_matrix"})
      for (const char* name : robots) {
        const Robot robot = load_robot(robot_path(name));
        double checksum = 0.0, difference = 0.0;
        const double ours = time_kernel(*bench::find_kernel(kernel), robot, 1'000'000, &checksum);
        const double theirs = time_peer(kernel, robot, 1'000'000, &difference);
        std::printf("%-12s %-26s %14.1f %14.1f %8.2f   (answers differ by %.2g)\n", kernel, name,
                    ours, theirs, theirs / ours, difference);
      }
  }
  std::printf("\n%-48s %12s\n", "analysis", "ms");
  for (const char* name : {"sainsmart_s5", "ipn_anthropomorphic_4dof"}) {
    const Robot robot = load_robot(robot_path(name));
    const auto start = std::chrono::steady_clock::now();
    const WorkspaceResult ws = sample_workspace(robot, WorkspaceOptions{});
    std::printf("%-48s %12.1f\n",
                ("workspace 50^4 grid (" + std::to_string(ws.poses) + " poses), " + name).c_str(),
                seconds_since(start) * 1e3);
  }
  // Loading robot files, each the mean of 20 loads: an MJCF file is edited, compiled by MuJoCo
  // twice (with two mesh sizes) and its tree read; a URDF is checked and parsed by urdfdom.
  for (const char* file :
       {"mjcf/so_arm100.xml", "so_arm100.json", "urdf/so101_new_calib.urdf", "so101.json"}) {
    const std::string path = std::string(ARMCAP_ROBOTS_DIR) + "/" + file;
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < 20; ++k) load_robot(path);
    std::printf("%-48s %12.2f\n", ("load robots/" + std::string(file)).c_str(),
                seconds_since(start) * 1e3 / 20);
  }
  {
    // 10^6 samples of a quintic (in trajectories of the most samples a task may have): the
    // first call allocates and touches the buffers, the second reuses them.
    const Robot robot = load_robot(robot_path("sainsmart_s5"));
    const bench::Runner run = bench::find_kernel("trajectory")->prepare(robot);
    for (const char* pass : {"first call", "buffers reused"}) {
      const auto start = std::chrono::steady_clock::now();
      run(1'000'000);
      std::printf("%-48s %12.1f\n",
                  (std::string("quintic trajectory, 10^6 samples x 4 joints, ") + pass).c_str(),
                  seconds_since(start) * 1e3);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 1) return run_all();
    const bool peer =
        argc == 6 && std::string(argv[4]) == "--peer" && std::string(argv[5]) == "kdl";
    if (argc == 4 || peer) return run_one(argv[1], argv[2], std::stoll(argv[3]), peer);
    std::cerr << "usage: armcap-bench [KERNEL ROBOT N [--peer kdl]]\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
}
