# Environments: plain C++ (std, Eigen, Box2D), never torch.
add_library(game_envs STATIC
  environment.cpp mountain_car.cpp registry.cpp mdp_decision_process.cpp
  keepaway/keepaway_config.cpp keepaway/world.cpp keepaway/skills.cpp keepaway/state_features.cpp
  keepaway/referee.cpp keepaway/keepaway_smdp.cpp keepaway/keeper_policy.cpp
  keepaway/trace_writer.cpp keepaway/keepaway_decision_process.cpp)
target_include_directories(game_envs PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(game_envs PUBLIC game_util fmt::fmt box2d::box2d)
