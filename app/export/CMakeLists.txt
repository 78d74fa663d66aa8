# app/export: clips of takes as MP4 (H.264 or MPEG-4 + AAC, FFmpeg's libraries) or PNG
# sequences, rendered offscreen by render/; used by `twh export` and twh-studio.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET
  libavcodec libavformat libavutil libswresample)
# libyuv (Debian's libyuv-dev has no pkg-config file): RGB to YUV 4:2:0 for the encoder.
find_path(LIBYUV_INCLUDE_DIR libyuv/convert.h REQUIRED)
find_library(LIBYUV_LIBRARY yuv REQUIRED)

add_library(twh_export STATIC
  BurnIn.cpp
  ClipExporter.cpp
  ClipScenes.cpp
  EncodeWorker.cpp
  ExportSettings.cpp
  Mp4Writer.cpp
  PngSequenceWriter.cpp
)
target_include_directories(twh_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_export
  PUBLIC twh_render twh_motion twh_audio twh_annotations Qt6::Gui
  PRIVATE twh_io twh_takes twh_synthesis PkgConfig::FFMPEG ${LIBYUV_LIBRARY} Threads::Threads)
target_include_directories(twh_export PRIVATE ${LIBYUV_INCLUDE_DIR})
