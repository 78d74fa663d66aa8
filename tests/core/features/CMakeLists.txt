twh_add_test(test_features
  SOURCES
    test_errors.cpp
    test_feature_csv.cpp
    test_framing.cpp
    test_input_formats.cpp
    test_reference.cpp
    test_resample.cpp
    test_streaming.cpp
    TestAudioFiles.cpp
  LIBS twh_features twh_audio twh_takes PkgConfig::SNDFILE)
