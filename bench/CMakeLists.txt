find_package(benchmark REQUIRED)
# Google Benchmark programs (bench_*.cpp) and accuracy programs that print tables (accuracy_*.cpp).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE raves benchmark::benchmark ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE RAVES_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
endforeach()
