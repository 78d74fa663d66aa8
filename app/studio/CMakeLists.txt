# twh-studio: the Qt Widgets application. The panels live in a library so the tests can
# drive them; AUTOMOC only here (build-stack.md: project-wide moc slows torch targets).
# The annotation session (document, undo commands, sidecar autosave) needs no widgets, so a
# headless helper process can run the same code.
add_library(twh_annotation_session STATIC
  AnnotationCommands.cpp
  AnnotationSession.cpp
  AnnotationSession.h
)
set_target_properties(twh_annotation_session PROPERTIES AUTOMOC ON)
target_include_directories(twh_annotation_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_annotation_session PUBLIC twh_annotations Qt6::Gui)

add_library(twh_studio STATIC
  AnnotationEditor.cpp
  AnnotationPanel.cpp
  AnnotationTrack.cpp
  AudioClock.cpp
  BackgroundJob.cpp
  FeatureCurveTrack.cpp
  FingerErrorTrack.cpp
  InspectorPanel.cpp
  LoadedTake.cpp
  MainWindow.cpp
  MainWindowOpen.cpp
  ModelOverlay.cpp
  ModelsPanel.cpp
  PlaybackStatus.cpp
  StudioStyle.cpp
  SynthesisJob.cpp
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
  AnnotationEditor.h
  AnnotationPanel.h
  BackgroundJob.h
  InspectorPanel.h
  MainWindow.h
  ModelsPanel.h
  PlaybackStatus.h
  TakeBrowser.h
  TimelineView.h
  Transport.h
  Viewport.h
)
set_target_properties(twh_studio PROPERTIES AUTOMOC ON)
# The demo models the Models dock lists at start.
target_compile_definitions(twh_studio PRIVATE
  TWH_STUDIO_MODEL_DIR="${PROJECT_SOURCE_DIR}/resources/models")
target_include_directories(twh_studio PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_studio PUBLIC
  twh_motion twh_audio twh_features twh_takes twh_render twh_models twh_annotation_session
  Qt6::Widgets Qt6::OpenGLWidgets Qt6::Multimedia Qt6::Concurrent)

add_executable(twh-studio main.cpp)
target_link_libraries(twh-studio PRIVATE twh_studio)
