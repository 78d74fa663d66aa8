twh_add_test(test_audio SOURCES test_audio.cpp LIBS twh_audio PkgConfig::SNDFILE)
