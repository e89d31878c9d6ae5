find_package(benchmark REQUIRED)
# What the programs share: the command line run as a measured child process (accuracy and scaling tables), the
# simulated cases of the diagnosis programs, the real pairs of ../shared/data.
add_library(raves_bench_support STATIC support/child_process.cpp support/random_mounting_case.cpp
            support/real_pairs.cpp)
target_include_directories(raves_bench_support PUBLIC support)
target_link_libraries(raves_bench_support PUBLIC raves nlohmann_json::nlohmann_json)
target_compile_definitions(raves_bench_support PRIVATE RAVES_CLI_PATH="$<TARGET_FILE:raves-calib>")

# Google Benchmark programs (bench_*.cpp) and programs that run the command line and print tables.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE raves raves_bench_support benchmark::benchmark ${OpenCV_LIBS}
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE RAVES_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                             RAVES_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(${name} raves-calib)
endforeach()

# CI runs every program once in a short mode (release build only; labelled slow for the sanitizer run).
foreach(name bench_calibration_steps bench_features bench_render bench_simulate)
  add_test(NAME ${name}_short COMMAND ${name} --benchmark_min_time=0.01)
endforeach()
add_test(NAME accuracy_short COMMAND accuracy --short)
add_test(NAME scaling_short COMMAND scaling --short)
set_tests_properties(bench_calibration_steps_short bench_features_short bench_render_short bench_simulate_short
                     accuracy_short scaling_short PROPERTIES LABELS "slow;bench")
# The extraction benchmark writes its bag with the test suite's writers and runs the command line.
target_include_directories(bench_bag_extract PRIVATE ${PROJECT_SOURCE_DIR}/tests/bag)
target_compile_definitions(bench_bag_extract PRIVATE RAVES_CLI_PATH="$<TARGET_FILE:raves-calib>")
target_link_libraries(bench_bag_extract PRIVATE SQLite::SQLite3 BZip2::BZip2 PkgConfig::LZ4 PkgConfig::ZSTD)
add_dependencies(bench_bag_extract raves-calib)
