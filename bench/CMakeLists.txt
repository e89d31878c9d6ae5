find_package(benchmark REQUIRED)
# Google Benchmark programs (bench_*.cpp) and accuracy programs that print tables (accuracy_*.cpp).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE raves benchmark::benchmark ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE RAVES_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
endforeach()

# The extraction benchmark writes its bag with the test suite's writers and runs the command line.
target_include_directories(bench_bag_extract PRIVATE ${PROJECT_SOURCE_DIR}/tests/bag)
target_compile_definitions(bench_bag_extract PRIVATE RAVES_CLI_PATH="$<TARGET_FILE:raves-calib>")
target_link_libraries(bench_bag_extract PRIVATE SQLite::SQLite3 BZip2::BZip2 PkgConfig::LZ4 PkgConfig::ZSTD)
add_dependencies(bench_bag_extract raves-calib)
