find_package(GTest REQUIRED)
include(GoogleTest)

add_library(raves_test_support STATIC support/test_support.cpp support/simulated_scenes.cpp support/simulated_truth.cpp)
target_include_directories(raves_test_support PUBLIC support)
target_link_libraries(raves_test_support PUBLIC GTest::gtest raves)
target_compile_definitions(raves_test_support PRIVATE RAVES_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                           RAVES_CLI_PATH="$<TARGET_FILE:raves-calib>")

# One test program per module folder: tests/<module>/*.cpp.
file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND NOT dir STREQUAL "support")
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    if(sources)
      add_executable(test_${dir} ${sources})
      target_link_libraries(test_${dir} PRIVATE raves raves_test_support GTest::gtest_main ${OpenCV_LIBS}
                            nlohmann_json::nlohmann_json)
      add_dependencies(test_${dir} raves-calib)
      # Whole-pipeline and full-length mapping tests take minutes under the sanitizers, which skip the "slow" label.
      if(dir STREQUAL "pipeline" OR dir STREQUAL "mapping_slow")
        gtest_discover_tests(test_${dir} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)
      else()
        gtest_discover_tests(test_${dir} DISCOVERY_TIMEOUT 60)
      endif()
    endif()
  endif()
endforeach()
