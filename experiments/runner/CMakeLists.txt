# Experiment drivers that run the whole chain in one process.
add_library(game_experiments STATIC mountain_car_config.cpp mountain_car_experiment.cpp parallel_jobs.cpp)
target_include_directories(game_experiments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(game_experiments PUBLIC game_fitness game_transfer game_stats game_search game_models game_data_torch game_data game_rl)
find_package(Threads REQUIRED)
target_link_libraries(game_experiments PUBLIC Threads::Threads)
