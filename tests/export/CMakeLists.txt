# Video export: settings and sampling without a display; encoding and the CLI under Xvfb,
# checked with ffprobe and frames decoded by ffmpeg.
twh_add_test(test_export_settings SOURCES test_export_settings.cpp LIBS twh_export twh_takes)
twh_add_test(test_export XVFB SOURCES test_export.cpp
  LIBS twh_export twh_takes nlohmann_json::nlohmann_json)
twh_add_test(test_export_cli XVFB SOURCES test_export_cli.cpp LIBS Qt6::Gui nlohmann_json::nlohmann_json)
add_dependencies(test_export_cli twh twh-ml)
