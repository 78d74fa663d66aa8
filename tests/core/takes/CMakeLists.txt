# tests for core/takes
twh_add_test(test_scanner SOURCES test_scanner.cpp LIBS twh_takes)
twh_add_test(test_demo SOURCES test_demo.cpp LIBS twh_takes)
twh_add_test(test_transcript SOURCES test_transcript.cpp LIBS twh_takes)
