# The `game` command line, in two binaries (front.h says why):
# - game: the front, torch-free; runs env, agent and stats, and execs game-torch for the rest.
# - game-torch: every command. Only the commands that handle tensors include torch.
add_library(game_cli_core STATIC cli.cpp progress.cpp training_progress.cpp env_commands.cpp agent_commands.cpp train_options.cpp file_options.cpp decider_commands.cpp agent_transfer_command.cpp stats_commands.cpp
  thread_count.cpp)
target_link_libraries(game_cli_core PUBLIC game_stats game_transfer game_mapping game_rl game_envs game_cluster CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
target_include_directories(game_cli_core PUBLIC ${PROJECT_SOURCE_DIR}/tools)

add_library(game_cli STATIC full_cli.cpp data_commands.cpp models_commands.cpp search_commands.cpp experiment_command.cpp threads.cpp)
target_link_libraries(game_cli PUBLIC game_cli_core game_experiments game_fitness game_search game_models game_data_torch game_data game_distributed ${TORCH_LIBRARIES})

add_executable(game-torch main.cpp)
target_link_libraries(game-torch PRIVATE game_cli)

add_executable(game front_main.cpp front.cpp)
target_link_libraries(game PRIVATE game_cli_core)
add_dependencies(game game-torch)  # the front execs it: building (or testing) game builds both
set_target_properties(game game-torch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The report scripts travel with the binaries (experiments/runner/report_script.h): copied to
# BUILD/share/game/experiments here, and installed to PREFIX/share/game/experiments.
set(GAME_SCRIPTS_DIR ${PROJECT_BINARY_DIR}/share/game/experiments)
file(GLOB GAME_REPORT_SCRIPTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/experiments/*.py)
game_copy_files(game_report_scripts ${GAME_SCRIPTS_DIR} ${GAME_REPORT_SCRIPTS})
add_dependencies(game-torch game_report_scripts)

include(GNUInstallDirs)
install(TARGETS game game-torch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${GAME_REPORT_SCRIPTS} DESTINATION ${CMAKE_INSTALL_DATADIR}/game/experiments)
