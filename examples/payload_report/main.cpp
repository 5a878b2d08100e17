// payload_report ROBOT TASK OUT_DIR: the largest payload ROBOT carries along TASK (the exact
// method), and the design report written into OUT_DIR, computed by the armcap library alone.

#include <armcap/armcap.hpp>
#include <filesystem>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: payload_report ROBOT TASK OUT_DIR\n";
    return 2;
  }
  try {
    const armcap::Robot robot = armcap::load_robot(argv[1]);
    const armcap::Task task = armcap::load_task(argv[2], &robot);

    const armcap::PayloadProblem problem(robot, task);
    const armcap::ExactPayload exact = armcap::exact_method(problem);
    std::cout << "payload limit: " << armcap::fixed(exact.limit.payload_kg, 4) << " kg";
    if (exact.limit.bounded())
      std::cout << ", set by joint " << exact.limit.joint + 1 << " ("
                << robot.joint(exact.limit.joint).name << ")";
    std::cout << "\n";

    const armcap::ActuatorCatalog catalog = armcap::load_catalog(
        (std::filesystem::path(argv[1]).parent_path() / "actuators.json").string());
    const armcap::Report report = armcap::build_report(robot, task, catalog);
    for (const std::string& file : armcap::write_report(report, argv[3]))
      std::cout << "wrote " << argv[3] << "/" << file << "\n";
  } catch (const armcap::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const armcap::NoAnswerError& e) {
    std::cerr << "no answer: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
