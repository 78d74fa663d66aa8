include(Catch)

# Catch2's main, compiled once for every test executable.
add_library(twh_test_main OBJECT test_main.cpp)
target_link_libraries(twh_test_main PUBLIC Catch2::Catch2)

set(TWH_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

# twh_add_test(NAME [XVFB] [OPENGL] [LOCK RESOURCE] SOURCES ... LIBS ...): one Catch2
# executable, its cases registered in CTest. XVFB: each case runs under its own Xvfb
# (tests/xvfb-test), one at a time (parallel xvfb-run -a instances pick the same display), for
# tests that need a display or OpenGL. OPENGL (implied by XVFB): the test, or a twh it starts,
# renders with Mesa; labelled `opengl` for scripts/test --sanitize. LOCK: the cases never run
# at the same time as other cases holding RESOURCE.
function(twh_add_test name)
  cmake_parse_arguments(ARG "XVFB;OPENGL" "LOCK" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set(locks)
  if(ARG_XVFB)
    set_target_properties(${name} PROPERTIES
      CROSSCOMPILING_EMULATOR ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/xvfb-test)
    list(APPEND locks xvfb)
  endif()
  if(ARG_LOCK)
    list(APPEND locks ${ARG_LOCK})
  endif()
  set(properties)
  if(locks)
    list(APPEND properties RESOURCE_LOCK "${locks}")
  endif()
  if(ARG_XVFB OR ARG_OPENGL)
    list(APPEND properties LABELS opengl)
  endif()
  set(discover_options)
  if(properties)
    set(discover_options PROPERTIES ${properties})
  endif()
  target_link_libraries(${name} PRIVATE twh_test_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TWH_TEST_DATA="${TWH_TEST_DATA}" TWH_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    TWH_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  catch_discover_tests(${name} TEST_PREFIX "${name}:" ${discover_options})
endfunction()

add_subdirectory(core/motion)
add_subdirectory(core/audio)
add_subdirectory(core/io)
add_subdirectory(core/features)
add_subdirectory(core/takes)
add_subdirectory(core/annotations)
add_subdirectory(core/synthesis)
add_subdirectory(core/models)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(export)
add_subdirectory(studio)
add_subdirectory(hardening)
