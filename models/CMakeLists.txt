# The transition networks: stacked MLPs, batched Adam and fitting, grid-search training,
# the TransitionBank and its TorchScript bundle.
add_library(game_models STATIC
  activation.cpp stacked_mlp.cpp batched_adam.cpp batched_fit.cpp grid.cpp
  transition_bank.cpp transition_trainer.cpp bank_file.cpp)
target_include_directories(game_models PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(game_models PUBLIC game_data_torch game_distributed game_util ${TORCH_LIBRARIES} fmt::fmt nlohmann_json::nlohmann_json)
