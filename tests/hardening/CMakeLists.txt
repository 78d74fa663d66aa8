# Hardening checks that span modules (data safety of what the studio and the CLI open).
twh_add_test(test_take_folder_cleanup SOURCES test_take_folder_cleanup.cpp
  LIBS twh_annotation_session)
twh_add_test(test_model_summary_cli SOURCES test_model_summary_cli.cpp
  LIBS twh_model_file nlohmann_json::nlohmann_json)
add_dependencies(test_model_summary_cli twh-ml)
twh_add_test(test_settings_corruption XVFB SOURCES test_settings_corruption.cpp
  LIBS twh_studio Qt6::Test)
