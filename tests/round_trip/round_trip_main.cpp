// armcap-round-trip SECONDS [FIRST_SEED]: random arms through every format and back
// (tests/round_trip.hpp) for SECONDS, each also seen through a URDF overlay holding a joint.
// Prints each failing seed with what differed; exit 1 when any failed.

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "../round_trip.hpp"

int main(int argc, char** argv) {
  using namespace armcap;
  if (argc < 2) {
    std::cerr << "usage: armcap-round-trip SECONDS [FIRST_SEED]\n";
    return 2;
  }
  const double seconds = std::atof(argv[1]);
  unsigned seed = argc > 2 ? static_cast<unsigned>(std::atol(argv[2])) : 1000;
  const ActuatorCatalog catalog = load_catalog(ARMCAP_ROBOTS_DIR "/actuators.json");
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("armcap-round-trip-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto start = std::chrono::steady_clock::now();
  int arms = 0, failed = 0;
  for (; std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds;
       ++seed) {
    std::mt19937 rng(seed);
    const Robot robot(test::round_trip::random_arm(rng, catalog));
    std::vector<std::string> found = test::round_trip::failures(robot, dir, rng);
    try {
      for (const std::string& f : test::round_trip::failures(
               test::round_trip::with_frozen_joint(robot, dir, rng), dir, rng))
        found.push_back("joint held: " + f);
    } catch (const std::exception& e) {
      found.push_back(std::string("joint held: not read: ") + e.what());
    }
    ++arms;
    if (found.empty()) continue;
    ++failed;
    for (const std::string& f : found) std::cout << "seed " << seed << ": " << f << "\n";
  }
  std::filesystem::remove_all(dir);
  std::cout << "armcap-round-trip: " << arms << " random arms (each also with a joint held), "
            << failed << " failed, seeds from " << (seed - arms) << "\n";
  return failed == 0 ? 0 : 1;
}
