// Every robot through every format armcap writes and back: the bundled arms and random arms
// (tests/round_trip.hpp), the same fk, dynamics and payload to 1e-9. armcap-round-trip runs the
// same generator for as long as it is given (scripts/test: a minute).

#include <doctest/doctest.h>

#include "round_trip.hpp"
#include "support.hpp"

using namespace armcap;
using armcap::test::ScratchDir;

namespace {

void check_round_trip(const Robot& robot, std::mt19937& rng,
                      const ActuatorCatalog* catalog = nullptr) {
  ScratchDir dir;
  const std::vector<std::string> failures =
      test::round_trip::failures(robot, dir.path(""), rng, catalog);
  std::string all;
  for (const std::string& f : failures) all += f + "\n";
  CHECK_MESSAGE(failures.empty(), all);
}

}  // namespace

TEST_CASE("every bundled robot converted to each format and read back is the same arm") {
  std::mt19937 rng(7);
  const ActuatorCatalog catalog = load_catalog(test::source_path("robots/actuators.json"));
  for (const std::string name :
       {"sainsmart_s5", "ipn_anthropomorphic_4dof", "puma560", "open_manipulator_x", "so101",
        "so101_12v", "so_arm100", "sts3215_bench"}) {
    CAPTURE(name);
    check_round_trip(load_robot(test::source_path("robots/" + name + ".json")), rng, &catalog);
  }
  // Tree files, whole and from a base link partway up (the base pose then in the world).
  struct Chain {
    std::string file, tip, base;
  };
  for (const Chain& c : std::vector<Chain>{
           {"robots/mjcf/so_arm100.xml", "Moving_Jaw", ""},
           {"tests/data/awkward_arm.urdf", "tool_link", ""},
           {"tests/data/awkward_arm.urdf", "tool_link", "link1"},
           {"tests/data/awkward_arm.xml", "pinch", ""},
           {"tests/data/awkward_arm.xml", "pinch", "shoulder"},
           {"tests/data/menagerie/franka_emika_panda/panda_nohand.xml", "link7", "link2"}}) {
    CAPTURE(c.file);
    CAPTURE(c.base);
    check_round_trip(load_robot(test::source_path(c.file), nullptr, nullptr, {c.tip, c.base, {}}),
                     rng);
  }
}

TEST_CASE("random arms converted to each format and read back are the same arms") {
  const ActuatorCatalog catalog = load_catalog(test::source_path("robots/actuators.json"));
  for (unsigned seed = 1; seed <= 40; ++seed) {
    CAPTURE(seed);
    std::mt19937 rng(seed);
    const Robot robot(test::round_trip::random_arm(rng, catalog));
    check_round_trip(robot, rng);
    ScratchDir dir;
    check_round_trip(test::round_trip::with_frozen_joint(robot, dir.path(""), rng), rng);
  }
}
