# End-to-end tests of the twh command line: they run build/bin/twh.
twh_add_test(test_cli SOURCES test_cli.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli twh)
twh_add_test(test_annotations_cli SOURCES test_annotations_cli.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_annotations_cli twh)
twh_add_test(test_ml_cli SOURCES test_ml_cli.cpp LIBS twh_motion nlohmann_json::nlohmann_json)
add_dependencies(test_ml_cli twh twh-ml)
