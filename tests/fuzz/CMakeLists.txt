# libFuzzer harnesses (clang only: configure with CC=clang CXX=clang++ -DTWH_FUZZ=ON).
# Each reader of untrusted input gets one; seed corpora come from tests/data.
function(twh_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

twh_add_fuzzer(fuzz_bvh SOURCES fuzz_bvh.cpp LIBS twh_motion)
