# Finger-synthesis models and the motion-embedding network. The only module that includes
# libtorch, and only in the architecture files, EmbeddingModel.cpp and TorchModel.cpp (each such
# file costs ~20 s and 1.25 GB to compile); everything else here, and every user of the module,
# sees the torch-free FingerModel.h, EmbeddingNetwork.h and FingerEmbedding.h.
find_package(Torch REQUIRED)
# oneDNN's matmul for the training steps' products (Matmul.cpp, the only file including it).
# Found by hand: Debian's dnnl CMake package requires OpenCL (its GPU runtime), which the
# CPU products do not use and libdnnl-dev only recommends.
find_path(DNNL_INCLUDE_DIR oneapi/dnnl/dnnl.hpp REQUIRED)
find_library(DNNL_LIBRARY dnnl REQUIRED)
# For twh-studio's About box, which must not include torch headers to know it.
set(TWH_TORCH_VERSION "${Torch_VERSION}" CACHE INTERNAL "the libtorch version built against")

# The model file formats and model specs without libtorch (the model-file fuzzer links it).
add_library(twh_model_file STATIC
  EmbeddingFileFormat.cpp ModelContainer.cpp ModelFileFormat.cpp ModelSpec.cpp)
target_include_directories(twh_model_file PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_model_file PUBLIC twh_synthesis PRIVATE nlohmann_json::nlohmann_json)

add_library(twh_models STATIC
  CheckpointFile.cpp
  DataParallel.cpp
  EmbeddingModel.cpp
  EmbeddingTrainer.cpp
  FingerEmbedding.cpp
  FingerModel.cpp
  FingertipTraining.cpp
  Matmul.cpp
  ModelFile.cpp
  Synthesize.cpp
  Trainer.cpp
  TrainingCheckpoint.cpp
  TorchModel.cpp
  TcnModel.cpp
  LstmModel.cpp
  VrnnModel.cpp
)
target_include_directories(twh_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_models PUBLIC twh_model_file twh_synthesis PRIVATE twh_io nlohmann_json::nlohmann_json torch ${DNNL_LIBRARY} ${CMAKE_DL_LIBS})
target_include_directories(twh_models PRIVATE ${DNNL_INCLUDE_DIR})
# c10d's Gloo process group (libtorch's, headers from libgloo-dev) for data-parallel training.
set_source_files_properties(DataParallel.cpp PROPERTIES COMPILE_DEFINITIONS USE_C10D_GLOO)
