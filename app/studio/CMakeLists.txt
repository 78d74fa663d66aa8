# twh-studio: the Qt Widgets application. The panels live in a library so the tests can
# drive them; AUTOMOC only here (build-stack.md: project-wide moc slows torch targets).
add_library(twh_studio STATIC
  AudioClock.cpp
  BackgroundJob.cpp
  FeatureCurveTrack.cpp
  InspectorPanel.cpp
  LoadedTake.cpp
  MainWindow.cpp
  MainWindowOpen.cpp
  PlaybackStatus.cpp
  StudioStyle.cpp
  TakeBrowser.cpp
  TakeSummary.cpp
  TimeFormat.cpp
  TimelineScale.cpp
  TimelineTracks.cpp
  TimelineView.cpp
  TranscriptTrack.cpp
  Transport.cpp
  Viewport.cpp
  WaveformPyramid.cpp
  WaveformTrack.cpp
  # headers with Q_OBJECT, for AUTOMOC
  BackgroundJob.h
  InspectorPanel.h
  MainWindow.h
  PlaybackStatus.h
  TakeBrowser.h
  TimelineView.h
  Transport.h
  Viewport.h
)
set_target_properties(twh_studio PROPERTIES AUTOMOC ON)
target_include_directories(twh_studio PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_studio PUBLIC
  twh_motion twh_audio twh_features twh_takes twh_render
  Qt6::Widgets Qt6::OpenGLWidgets Qt6::Multimedia Qt6::Concurrent)

add_executable(twh-studio main.cpp)
target_link_libraries(twh-studio PRIVATE twh_studio)
