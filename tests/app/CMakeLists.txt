# End-to-end tests of the twh command line: they run build/bin/twh.
twh_add_test(test_cli SOURCES test_cli.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli twh)
