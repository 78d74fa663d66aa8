add_library(twh_io STATIC AtomicFile.cpp)
target_include_directories(twh_io PUBLIC ${PROJECT_SOURCE_DIR})
