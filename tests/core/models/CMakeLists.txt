# tests for core/models (links libtorch through twh_models)
twh_add_test(test_models
  SOURCES test_architectures.cpp test_model_corpus.cpp test_model_file.cpp test_training.cpp
  LIBS twh_models twh_takes twh_features nlohmann_json::nlohmann_json)
