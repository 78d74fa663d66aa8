# tests for app/studio. The window tests need a display: each runs under its own Xvfb.
twh_add_test(test_studio_logic
  SOURCES test_waveform_pyramid.cpp test_timeline_scale.cpp test_transport.cpp
  LIBS twh_studio)
twh_add_test(test_main_window XVFB SOURCES test_main_window.cpp LIBS twh_studio Qt6::Test)
