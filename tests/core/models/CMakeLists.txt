# tests for core/models (links libtorch through twh_models)
twh_add_test(test_models
  SOURCES test_architectures.cpp test_model_corpus.cpp test_model_file.cpp test_training.cpp
    test_fingertip_loss.cpp test_retargeted_synthesis.cpp test_compute_threads.cpp test_embedding.cpp
  LIBS twh_models twh_takes twh_features nlohmann_json::nlohmann_json)
# against libtorch's own LSTM, the one test that includes torch headers
find_package(Torch REQUIRED)
twh_add_test(test_lstm_training SOURCES test_lstm_training.cpp LIBS twh_models torch)
twh_add_test(test_checkpoint SOURCES test_checkpoint.cpp
  LIBS twh_models twh_takes nlohmann_json::nlohmann_json)
# the model file format without libtorch (also in the sanitizer build)
twh_add_test(test_model_file_format SOURCES test_model_file_format.cpp LIBS twh_model_file)
# oneDNN's products against double-precision ones
twh_add_test(test_matmul SOURCES test_matmul.cpp LIBS twh_models)
