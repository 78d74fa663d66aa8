include(Catch)

# Catch2's main, compiled once for every test executable.
add_library(twh_test_main OBJECT test_main.cpp)
target_link_libraries(twh_test_main PUBLIC Catch2::Catch2)

set(TWH_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

# twh_add_test(NAME SOURCES ... LIBS ...): one Catch2 executable, its cases registered in CTest.
function(twh_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE twh_test_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TWH_TEST_DATA="${TWH_TEST_DATA}" TWH_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    TWH_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  catch_discover_tests(${name} TEST_PREFIX "${name}:")
endfunction()

add_subdirectory(core/motion)
add_subdirectory(core/audio)
add_subdirectory(core/features)
add_subdirectory(core/takes)
add_subdirectory(app)
