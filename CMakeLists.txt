cmake_minimum_required(VERSION 3.25)
project(armcap VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Reach, torque, payload and actuator sizing for serial robot arms")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Before any target: the installed package's include path is set from CMAKE_INSTALL_INCLUDEDIR.
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ARMCAP_BUILD_TESTS "Build the doctest suite" ON)
option(ARMCAP_BUILD_BENCH "Build armcap-bench" ON)
option(ARMCAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARMCAP_FUZZ "Build the libFuzzer target over the file loaders (clang only)" OFF)
option(ARMCAP_PYTHON "Build the Python module armcap (pybind11) in build/python" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(NLopt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.70 REQUIRED)  # header-only: Boost.Odeint for the simulator
# URDF robots. urdfdom_model brings TinyXML, its XML parser, which armcap also calls to report
# the line of a syntax error (urdfdom does not).
find_package(urdfdom REQUIRED)
# MJCF robots, compiled by MuJoCo itself (Debian libmujoco-dev 2.2). Found by its header and
# library rather than its CMake package: Debian's package names /usr/include/libqhull_r/, which
# no package installs, and CMake refuses an imported target whose include folder is absent.
find_path(ARMCAP_MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(ARMCAP_MUJOCO_LIBRARY mujoco REQUIRED)

set(ARMCAP_WARNINGS -Wall -Wextra -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string` at -O2
  # (GCC bug 105329, fixed in GCC 13). Where the precompiled headers change what is inlined, the
  # same memcpy inside std::string also draws false -Wstringop-overflow, -Wstringop-overread and
  # -Warray-bounds reports (bounds of 2^63 and more on a string's length). None says anything
  # about this code.
  list(APPEND ARMCAP_WARNINGS -Wno-restrict -Wno-stringop-overflow -Wno-stringop-overread
                               -Wno-array-bounds)
endif()
if(ARMCAP_SANITIZE)
  # -O1 and line tables only (-g1): the instrumented build compiles in half the time of -O2 -g
  # (45 s against 23 s for tests/test_payload.cpp), and a sanitizer's report still names the
  # file and line of every frame.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# Compiler cache when the machine has one (rebuilds of unchanged files then cost nothing).
find_program(ARMCAP_CCACHE ccache)
if(ARMCAP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ARMCAP_CCACHE})
endif()

# The third-party headers most files include, parsed once per target instead of once per file
# (reports/BENCHMARKS.md, "Build time").
set(ARMCAP_COMMON_HEADERS <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp>)

configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/armcap/version.hpp @ONLY)

# ---- library -------------------------------------------------------------
# One folder a layer (docs/code-map.md); src/cli and src/bench are programs, not library.
# Each pair of neighbouring layers compiles as one unity translation unit: the same Eigen,
# nlohmann-json and standard-library templates are then instantiated and optimized once a group
# instead of once a file (which halved the layers' compile time) or once a layer (10 CPU-s more
# than in five groups; reports/BENCHMARKS.md, "Build time").
set(ARMCAP_LAYERS core model io kinematics dynamics trajectory capacity sizing report)
set(ARMCAP_LIB_SOURCES)
# The groups, in the layers' order.
set(ARMCAP_UNITY_GROUP_core base)
set(ARMCAP_UNITY_GROUP_model base)
set(ARMCAP_UNITY_GROUP_io io)
set(ARMCAP_UNITY_GROUP_kinematics motion)
set(ARMCAP_UNITY_GROUP_dynamics motion)
set(ARMCAP_UNITY_GROUP_trajectory analyses)
set(ARMCAP_UNITY_GROUP_capacity analyses)
set(ARMCAP_UNITY_GROUP_sizing output)
set(ARMCAP_UNITY_GROUP_report output)
foreach(layer ${ARMCAP_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp)
  list(APPEND ARMCAP_LIB_SOURCES ${layer_sources})
  set_source_files_properties(${layer_sources} PROPERTIES UNITY_GROUP ${ARMCAP_UNITY_GROUP_${layer}})
endforeach()
add_library(armcap ${ARMCAP_LIB_SOURCES})
add_library(armcap::armcap ALIAS armcap)
target_include_directories(armcap PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The layers' internal headers (src/<layer>/*.hpp), never installed.
target_include_directories(armcap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)  # the report's analyses run beside each other; sweeps on every core
target_link_libraries(armcap PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
                             PRIVATE NLopt::nlopt Boost::headers urdfdom::urdfdom_model
                                     ${ARMCAP_MUJOCO_LIBRARY})
target_include_directories(armcap SYSTEM PRIVATE ${ARMCAP_MUJOCO_INCLUDE_DIR})
target_compile_options(armcap PRIVATE ${ARMCAP_WARNINGS})
target_precompile_headers(armcap PRIVATE ${ARMCAP_COMMON_HEADERS})
set_target_properties(armcap PROPERTIES POSITION_INDEPENDENT_CODE ON UNITY_BUILD ON
                                        UNITY_BUILD_MODE GROUP)
# The dynamics recursions are chains of dependent 3-vector operations; GCC's straight-line
# vectorizer packs them into two-wide registers at the cost of shuffles on the critical path,
# which made rnea 12% slower in wall time (reports/BENCHMARKS.md, 2026-12-15).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/dynamics/rnea.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/src/dynamics/crba.cpp
                              PROPERTIES COMPILE_OPTIONS -fno-tree-slp-vectorize
                                         SKIP_PRECOMPILE_HEADERS ON)
endif()

# ---- command-line program ------------------------------------------------
file(GLOB ARMCAP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(armcap_cli ${ARMCAP_CLI_SOURCES})
set_target_properties(armcap_cli PROPERTIES OUTPUT_NAME armcap
                                            RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(armcap_cli PRIVATE armcap CLI11::CLI11)
target_compile_options(armcap_cli PRIVATE ${ARMCAP_WARNINGS})
# The program parses options and prints what the library computed: its time is in the library,
# and -O1 compiles its CLI11 templates in 12 CPU-s a batch instead of 20 (reports/BENCHMARKS.md,
# "Build time"). The last -O given wins.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(armcap_cli PRIVATE -O1)
endif()
# Every command registers its options through CLI11's header-only templates, which are compiled
# again in each translation unit that uses them: the commands are compiled as one (6 CPU-s less
# than in two batches, reports/BENCHMARKS.md, "Build time").
set_target_properties(armcap_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)

# ---- benchmark program ---------------------------------------------------
if(ARMCAP_BUILD_BENCH)
  file(GLOB ARMCAP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/bench/*.cpp)
  add_executable(armcap-bench ${ARMCAP_BENCH_SOURCES})
  set_target_properties(armcap-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_link_libraries(armcap-bench PRIVATE armcap)
  target_include_directories(armcap-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(armcap-bench PRIVATE ARMCAP_ROBOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/robots")
  target_compile_options(armcap-bench PRIVATE ${ARMCAP_WARNINGS})
  find_package(orocos_kdl QUIET)
  if(orocos_kdl_FOUND)
    target_compile_definitions(armcap-bench PRIVATE ARMCAP_HAVE_KDL=1)
    target_include_directories(armcap-bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(armcap-bench PRIVATE ${orocos_kdl_LIBRARIES})
  endif()
endif()

# ---- tests ---------------------------------------------------------------
if(ARMCAP_BUILD_TESTS OR ARMCAP_BUILD_BENCH OR ARMCAP_PYTHON)
  enable_testing()
endif()
if(ARMCAP_BUILD_BENCH AND orocos_kdl_FOUND)
  # A second, independent engine: armcap-bench --peer kdl fails unless Orocos KDL's torques and
  # mass matrices equal armcap's on 1024 random states (to 1e-9). Registered with the benchmark
  # program, so a Release build without the doctest suite still runs them.
  foreach(kernel rnea mass_matrix)
    foreach(robot sainsmart_s5 ipn_anthropomorphic_4dof puma560)
      add_test(NAME "kdl agrees: ${kernel} ${robot}" COMMAND armcap-bench ${kernel} ${robot} 100 --peer kdl)
    endforeach()
  endforeach()
endif()
if(ARMCAP_BUILD_BENCH)
  # Every `$ armcap ...` example of the README and of the manual (docs/), run and compared with
  # the output it shows, with the Release programs (as the engine agreements are).
  add_test(NAME "README and manual examples"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check-readme $<TARGET_FILE:armcap_cli>)
  # A sweep asked for more threads than a 4 GiB address space holds (each reserves an 8 MiB
  # stack) runs on those it gets, with the bytes of one thread's run. Here, not in the suite: a
  # sanitizer's shadow memory does not fit such a limit.
  set(ARMCAP_SWEEP_SPEC ${CMAKE_CURRENT_SOURCE_DIR}/robots/sweeps/sainsmart_servos.json)
  add_test(NAME "sweep: threads the system refuses"
           COMMAND sh -c "ulimit -v 4194304 && $<TARGET_FILE:armcap_cli> sweep ${ARMCAP_SWEEP_SPEC} --threads 1024 --budget 300 --out many.jsonl > many.txt && grep -q 'the system gave no more' many.txt && $<TARGET_FILE:armcap_cli> sweep ${ARMCAP_SWEEP_SPEC} --threads 1 --budget 300 --out one.jsonl && cmp many.jsonl one.jsonl"
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
if(ARMCAP_BUILD_BENCH)
  # Random arms through every format and back for a time budget (scripts/test gives it a
  # minute); the doctest suite runs the same generator on fixed seeds.
  add_executable(armcap-round-trip tests/round_trip/round_trip_main.cpp)
  set_target_properties(armcap-round-trip PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_link_libraries(armcap-round-trip PRIVATE armcap)
  target_compile_definitions(armcap-round-trip PRIVATE ARMCAP_ROBOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/robots")
  target_compile_options(armcap-round-trip PRIVATE ${ARMCAP_WARNINGS})
endif()
if(ARMCAP_BUILD_BENCH)
  # A second engine for URDF robots: DART reads the same files by its own parser. Built with
  # the Release programs when DART is installed (Debian libdart-dev, libdart-utils-urdf-dev).
  find_package(DART 6.10 QUIET COMPONENTS utils-urdf)
  if(DART_FOUND)
    add_executable(armcap-dart-check tests/dart/dart_agreement.cpp)
    set_target_properties(armcap-dart-check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
    target_link_libraries(armcap-dart-check PRIVATE armcap dart dart-utils-urdf)
    target_compile_options(armcap-dart-check PRIVATE ${ARMCAP_WARNINGS})
    set(ARMCAP_URDF_DIR ${CMAKE_CURRENT_SOURCE_DIR}/robots/urdf)
    add_test(NAME "dart agrees: SO-101" COMMAND armcap-dart-check
             ${ARMCAP_URDF_DIR}/so101_new_calib.urdf gripper_frame_link)
    add_test(NAME "dart agrees: OpenManipulator-X" COMMAND armcap-dart-check
             ${ARMCAP_URDF_DIR}/open_manipulator_x.urdf end_effector_link)
    add_test(NAME "dart agrees: awkward arm with a payload" COMMAND armcap-dart-check
             ${CMAKE_CURRENT_SOURCE_DIR}/tests/data/awkward_arm.urdf tool_link 0.2)
    # DH robots through `armcap convert --to urdf`, which DART then reads.
    foreach(robot sainsmart_s5 puma560)
      add_test(NAME "dart agrees: ${robot} as URDF"
               COMMAND sh -c "$<TARGET_FILE:armcap_cli> convert ${CMAKE_CURRENT_SOURCE_DIR}/robots/${robot}.json --to urdf --out ${robot}.urdf && $<TARGET_FILE:armcap-dart-check> ${robot}.urdf tool_link 0.3"
               WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    endforeach()
  endif()
endif()
if(ARMCAP_BUILD_BENCH)
  # A third engine: MuJoCo compiles the same MJCF (and URDF) files by itself and gives its own
  # poses, rigid-body torques (mj_rne) and mass matrix with the armature (mj_crb).
  add_executable(armcap-mujoco-check tests/mujoco/mujoco_agreement.cpp)
  set_target_properties(armcap-mujoco-check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_link_libraries(armcap-mujoco-check PRIVATE armcap ${ARMCAP_MUJOCO_LIBRARY})
  target_include_directories(armcap-mujoco-check SYSTEM PRIVATE ${ARMCAP_MUJOCO_INCLUDE_DIR})
  target_compile_options(armcap-mujoco-check PRIVATE ${ARMCAP_WARNINGS})
  set(ARMCAP_MJCF_DIR ${CMAKE_CURRENT_SOURCE_DIR}/robots/mjcf)
  add_test(NAME "mujoco agrees: SO-ARM100 (Menagerie MJCF)"
           COMMAND armcap-mujoco-check ${ARMCAP_MJCF_DIR}/so_arm100.xml Fixed_Jaw)
  add_test(NAME "mujoco agrees: SO-ARM100 with its jaw"
           COMMAND armcap-mujoco-check ${ARMCAP_MJCF_DIR}/so_arm100.xml Moving_Jaw)
  add_test(NAME "mujoco agrees: awkward MJCF arm"
           COMMAND armcap-mujoco-check ${CMAKE_CURRENT_SOURCE_DIR}/tests/data/awkward_arm.xml pinch)
  # Menagerie's arms as published (their mesh assets nameless, named after their files, and
  # MuJoCo 3's attributes), tests/data/menagerie/README.md.
  set(ARMCAP_MENAGERIE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/tests/data/menagerie)
  add_test(NAME "mujoco agrees: Franka Panda (Menagerie)" COMMAND armcap-mujoco-check
           ${ARMCAP_MENAGERIE_DIR}/franka_emika_panda/panda_nohand.xml link7)
  add_test(NAME "mujoco agrees: Kinova Gen3 (Menagerie)" COMMAND armcap-mujoco-check
           ${ARMCAP_MENAGERIE_DIR}/kinova_gen3/gen3.xml bracelet_link)
  add_test(NAME "mujoco agrees: Koch low-cost arm (Menagerie)" COMMAND armcap-mujoco-check
           ${ARMCAP_MENAGERIE_DIR}/low_cost_robot_arm/low_cost_robot_arm.xml gripper_moving_finger)
  # URDF files as MuJoCo's own URDF reader takes them.
  add_test(NAME "mujoco agrees: SO-101 URDF"
           COMMAND armcap-mujoco-check ${CMAKE_CURRENT_SOURCE_DIR}/robots/urdf/so101_new_calib.urdf
                   gripper_frame_link)
  add_test(NAME "mujoco agrees: OpenManipulator-X URDF"
           COMMAND armcap-mujoco-check
                   ${CMAKE_CURRENT_SOURCE_DIR}/robots/urdf/open_manipulator_x.urdf end_effector_link)
  # Robot files through `armcap convert --to mjcf`, which MuJoCo then reads.
  foreach(robot sainsmart_s5 ipn_anthropomorphic_4dof so101_12v open_manipulator_x)
    add_test(NAME "mujoco agrees: ${robot} as MJCF"
             COMMAND sh -c "$<TARGET_FILE:armcap_cli> convert ${CMAKE_CURRENT_SOURCE_DIR}/robots/${robot}.json --to mjcf --out ${robot}.xml && $<TARGET_FILE:armcap-mujoco-check> ${robot}.xml tool"
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  endforeach()
  # The Puma 560's published link 1 breaks the triangle inequality: MuJoCo simulates it balanced,
  # and the file's overlay keeps the published moments for armcap. Without the overlay both read
  # MuJoCo's compile, which must agree.
  add_test(NAME "mujoco agrees: puma560 as MJCF, its overlay left out"
           COMMAND sh -c "$<TARGET_FILE:armcap_cli> convert ${CMAKE_CURRENT_SOURCE_DIR}/robots/puma560.json --to mjcf | sed '/armcap overlay/,/-->/d' > puma560.xml && $<TARGET_FILE:armcap-mujoco-check> puma560.xml tool"
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
if(ARMCAP_BUILD_TESTS)
  find_package(doctest REQUIRED)
  file(GLOB ARMCAP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(armcap-tests ${ARMCAP_TEST_SOURCES})
  target_link_libraries(armcap-tests PRIVATE armcap doctest::doctest)
  # Internal headers a few tests check directly (the fast sincos of the dynamics).
  target_include_directories(armcap-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(armcap-tests PRIVATE ${ARMCAP_WARNINGS})
  target_precompile_headers(armcap-tests PRIVATE ${ARMCAP_COMMON_HEADERS} <doctest/doctest.h>)
  # main.cpp asks doctest for its implementation, which a header parsed in advance cannot give.
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/tests/main.cpp
                              PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  target_compile_definitions(armcap-tests PRIVATE
    ARMCAP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    ARMCAP_CLI_PATH="$<TARGET_FILE:armcap_cli>")
  add_dependencies(armcap-tests armcap_cli)
  # One ctest per test file. (Registering each doctest case by name does not work: doctest
  # reads commas in a test-case filter as separators, so a case named with a comma would match
  # nothing and pass without running.)
  foreach(test_source ${ARMCAP_TEST_SOURCES})
    get_filename_component(test_name ${test_source} NAME_WE)
    if(test_name MATCHES "^test_")
      add_test(NAME "${test_name}" COMMAND armcap-tests --source-file=*/${test_name}.cpp
               WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    endif()
  endforeach()
endif()

# ---- Python module ----------------------------------------------------------
if(ARMCAP_PYTHON)
  # Debian's interpreter, whose dist-packages hold NumPy, pytest and matplotlib: a python3 earlier
  # on PATH (pyenv, a virtual environment) cannot see them. -DPython_EXECUTABLE=... chooses another.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG REQUIRED)
  file(GLOB ARMCAP_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/python/*.cpp)
  # NO_EXTRAS: no link-time optimization, whose serial link costs more than it gains where the
  # time is in the library (reports/BENCHMARKS.md, "Python").
  pybind11_add_module(armcap_python MODULE NO_EXTRAS ${ARMCAP_PYTHON_SOURCES})
  set(ARMCAP_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
  set_target_properties(armcap_python PROPERTIES OUTPUT_NAME armcap
                                                 LIBRARY_OUTPUT_DIRECTORY ${ARMCAP_PYTHON_DIR})
  target_link_libraries(armcap_python PRIVATE armcap)
  target_compile_options(armcap_python PRIVATE ${ARMCAP_WARNINGS})
  # The bindings' pybind11 templates compile as one translation unit, as the program's CLI11 ones.
  set_target_properties(armcap_python PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  # The type stubs editors read, beside the module.
  add_custom_command(TARGET armcap_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/src/python/armcap.pyi
            ${ARMCAP_PYTHON_DIR}/armcap.pyi)
  # Debian's python3 reads PREFIX/lib/python3/dist-packages for the prefixes /usr/local and /usr.
  set(ARMCAP_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
      "Where cmake --install puts the Python module, under the prefix")
  install(TARGETS armcap_python LIBRARY DESTINATION ${ARMCAP_PYTHON_INSTALL_DIR})
  install(FILES src/python/armcap.pyi DESTINATION ${ARMCAP_PYTHON_INSTALL_DIR})
  install(CODE "message(STATUS \"armcap's Python module: \${CMAKE_INSTALL_PREFIX}/${ARMCAP_PYTHON_INSTALL_DIR} (Debian's python3 reads it for the prefixes /usr/local and /usr; elsewhere add it to PYTHONPATH)\")")
  # The pytest suite, against the module and the program built here.
  add_test(NAME "python: pytest"
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${ARMCAP_PYTHON_DIR}
                   ARMCAP_CLI=$<TARGET_FILE:armcap_cli>
                   ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endif()

# ---- fuzzing ---------------------------------------------------------------
if(ARMCAP_FUZZ)
  # The loaders and the layers below them, compiled again with the fuzzer's coverage
  # instrumentation and the sanitizers: build only this target (armcap-fuzz-loaders).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ARMCAP_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  file(GLOB ARMCAP_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/src/model/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp)
  add_executable(armcap-fuzz-loaders tests/fuzz/fuzz_loaders.cpp ${ARMCAP_FUZZ_SOURCES})
  set_target_properties(armcap-fuzz-loaders PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_include_directories(armcap-fuzz-loaders PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                             ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_link_libraries(armcap-fuzz-loaders PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json
                                                    urdfdom::urdfdom_model ${ARMCAP_MUJOCO_LIBRARY})
  target_include_directories(armcap-fuzz-loaders SYSTEM PRIVATE ${ARMCAP_MUJOCO_INCLUDE_DIR})
  target_compile_options(armcap-fuzz-loaders PRIVATE ${ARMCAP_WARNINGS} -O1 -g1
                         -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(armcap-fuzz-loaders PRIVATE -fsanitize=fuzzer,address,undefined)
endif()

# ---- install and CMake package -------------------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS armcap EXPORT armcapTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS armcap_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/armcap DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/armcap/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/armcap)
install(EXPORT armcapTargets NAMESPACE armcap:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armcap)
configure_package_config_file(cmake/armcapConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/armcapConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armcap)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/armcapConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/armcapConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/armcapConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armcap)
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/armcap/robots)
