# The transition networks: stacked MLPs, batched Adam and fitting, the training kernel, grid-search training,
# the TransitionBank and its TorchScript bundle.
add_library(game_models STATIC
  activation.cpp stacked_mlp.cpp batched_adam.cpp batched_fit.cpp train_kernel.cpp simd_target.cpp grid.cpp
  transition_bank.cpp transition_trainer.cpp bank_file.cpp)
# The training kernel's multiply-adds may fuse (FMA on the AVX2 and AVX-512 paths) and its
# sqrt vectorise (errno is never read); -Wno-psabi: its vector values stay inside the file.
set_source_files_properties(train_kernel.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast;-fno-math-errno;-Wno-psabi")
target_include_directories(game_models PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(game_models PUBLIC game_data_torch game_distributed game_util ${TORCH_LIBRARIES} fmt::fmt nlohmann_json::nlohmann_json)
