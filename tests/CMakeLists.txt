include(GoogleTest)

# Every tests/**/*.cpp is one unit's test file; they share one executable so a
# build compiles GoogleTest's machinery once.
file(GLOB_RECURSE HEXRAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HEXRAY_TEST_SOURCES EXCLUDE REGEX ".*/tests/fuzz/.*")
if(HEXRAY_EXCLUDE_SOURCES)
  list(FILTER HEXRAY_TEST_SOURCES EXCLUDE REGEX "${HEXRAY_EXCLUDE_SOURCES}")
endif()
add_executable(hexray_tests ${HEXRAY_TEST_SOURCES})
target_include_directories(hexray_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexray_tests PRIVATE hexray_lib hexray_warnings GTest::gtest GTest::gtest_main GTest::gmock)
target_compile_definitions(hexray_tests PRIVATE
  HEXRAY_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
  HEXRAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HEXRAY_EXECUTABLE="$<TARGET_FILE:hexray>")
add_dependencies(hexray_tests hexray)
gtest_discover_tests(hexray_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
