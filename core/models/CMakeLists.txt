# Finger-synthesis models. The only module that includes libtorch, and only in the
# architecture files and TorchModel.cpp (each such file costs ~20 s and 1.25 GB to compile);
# everything else here, and every user of the module, sees the torch-free FingerModel.h.
find_package(Torch REQUIRED)

add_library(twh_models STATIC
  FingerModel.cpp
  ModelFile.cpp
  ModelSpec.cpp
  Synthesize.cpp
  Trainer.cpp
  TorchModel.cpp
  TcnModel.cpp
  LstmModel.cpp
  VrnnModel.cpp
)
target_include_directories(twh_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_models PUBLIC twh_synthesis PRIVATE twh_io nlohmann_json::nlohmann_json torch ${CMAKE_DL_LIBS})
