# A program that uses an installed armcap: the payload limit of a robot on a task, and the design
# report, through the library alone. Build it against an install prefix:
#   cmake -S examples/payload_report -B build-example -DCMAKE_PREFIX_PATH=/where/armcap/is
cmake_minimum_required(VERSION 3.25)
project(armcap_payload_report LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(armcap REQUIRED)
add_executable(payload_report main.cpp)
target_link_libraries(payload_report PRIVATE armcap::armcap)
target_compile_options(payload_report PRIVATE -Wall -Wextra -Werror)
