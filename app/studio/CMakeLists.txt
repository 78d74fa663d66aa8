# twh-studio: the Qt Widgets application. The panels live in a library so the tests can
# drive them; AUTOMOC only here (project-wide moc slows torch targets:
# docs/reference/build-stack.md).
# The annotation session (document, undo commands, sidecar autosave) needs no widgets, so a
# headless helper process can run the same code.
add_library(twh_annotation_session STATIC
  AnnotationCommands.cpp
  AnnotationSession.cpp
  AnnotationSession.h
)
set_target_properties(twh_annotation_session PROPERTIES AUTOMOC ON)
target_include_directories(twh_annotation_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_annotation_session PUBLIC twh_annotations Qt6::Gui PRIVATE twh_io)

add_library(twh_studio STATIC
  AboutText.cpp
  AnnotationEditor.cpp
  AnnotationPanel.cpp
  AnnotationTrack.cpp
  AudioClock.cpp
  BackgroundJob.cpp
  ClipExportDialog.cpp
  ClipExportJob.cpp
  FeatureCurveTrack.cpp
  FingerErrorTrack.cpp
  HeardTimeFilter.cpp
  InspectorPanel.cpp
  JointPicking.cpp
  LoadedTake.cpp
  MainWindow.cpp
  MainWindowExport.cpp
  MainWindowOpen.cpp
  ModelOverlay.cpp
  ModelsPanel.cpp
  PlaybackStatus.cpp
  ShortcutsDialog.cpp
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
  ClipExportDialog.h
  ClipExportJob.h
  InspectorPanel.h
  MainWindow.h
  ModelsPanel.h
  PlaybackStatus.h
  ShortcutsDialog.h
  TakeBrowser.h
  TimelineView.h
  Transport.h
  Viewport.h
)
set_target_properties(twh_studio PROPERTIES AUTOMOC ON)
# The demo models the Models dock lists at start.
target_compile_definitions(twh_studio PRIVATE
  TWH_STUDIO_MODEL_DIR="${PROJECT_SOURCE_DIR}/resources/models")
# Versions for the About box (FFmpeg's is asked at run time).
pkg_check_modules(TWH_STUDIO_AVUTIL REQUIRED IMPORTED_TARGET libavutil)
set_source_files_properties(AboutText.cpp PROPERTIES COMPILE_DEFINITIONS
  "TWH_TORCH_VERSION=\"${TWH_TORCH_VERSION}\";TWH_ASSIMP_VERSION=\"${assimp_VERSION}\"")
target_include_directories(twh_studio PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_studio PUBLIC
  twh_motion twh_audio twh_features twh_takes twh_render twh_models twh_annotation_session
  twh_export PkgConfig::TWH_STUDIO_AVUTIL
  Qt6::Widgets Qt6::OpenGLWidgets Qt6::Multimedia Qt6::Concurrent)

add_executable(twh-studio main.cpp)
target_link_libraries(twh-studio PRIVATE twh_studio)
