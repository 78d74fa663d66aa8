# GeMAPS Loudness and alphaRatio (eGeMAPS v02, as openSMILE 3.0.2 computes them), track
# smoothing and resampling, streaming extraction from audio files.
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)

add_library(twh_features STATIC
  ExtractFeatures.cpp
  FeatureCsv.cpp
  FeatureTrack.cpp
  GemapsFraming.cpp
  LoudnessAlpha.cpp
  LoudnessAlphaExtractor.cpp
  RealFft.cpp
)
target_include_directories(twh_features PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_features PUBLIC twh_audio PRIVATE twh_io PkgConfig::FFTW3F)
