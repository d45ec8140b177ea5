# The Python package gamerl: two extension modules (pybind11) and the pure-Python wrappers,
# assembled in ${PROJECT_BINARY_DIR}/gamerl so that PYTHONPATH=build finds it. Built for
# Debian's /usr/bin/python3 (where python3-torch lives), not whichever python3 is first on PATH.
set(GAMERL_DIR ${PROJECT_BINARY_DIR}/gamerl)

pybind11_add_module(gamerl_envs MODULE envs_module.cpp keepaway_binding.cpp)
target_link_libraries(gamerl_envs PRIVATE game_envs game_rl game_util fmt::fmt)
set_target_properties(gamerl_envs PROPERTIES OUTPUT_NAME _envs LIBRARY_OUTPUT_DIRECTORY ${GAMERL_DIR})

pybind11_add_module(gamerl_mapping MODULE mapping_module.cpp dataset_bindings.cpp models_bindings.cpp)
# game_cli_core: the CLI's --threads rule and its training progress line, shared with `game models train`.
target_link_libraries(gamerl_mapping PRIVATE game_fitness game_search game_mapping game_models game_data_torch game_cli_core game_util
                      fmt::fmt nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
set_target_properties(gamerl_mapping PROPERTIES OUTPUT_NAME _mapping LIBRARY_OUTPUT_DIRECTORY ${GAMERL_DIR})

file(GLOB GAMERL_PY CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gamerl/*.py)
game_copy_files(gamerl ${GAMERL_DIR} ${GAMERL_PY})
add_dependencies(gamerl gamerl_envs gamerl_mapping)
