# Environments: plain C++ (std, Eigen, Box2D), never torch.

# The task families, each with its make_NAME_family() (envs/task_family.h), registered in this order.
set(GAME_TASK_FAMILIES mountain_car keepaway)
set(GAME_TASK_FAMILY_DECLARATIONS "")
set(GAME_TASK_FAMILY_CALLS "")
foreach(family IN LISTS GAME_TASK_FAMILIES)
  string(APPEND GAME_TASK_FAMILY_DECLARATIONS "std::unique_ptr<TaskFamily> make_${family}_family();\n")
  string(APPEND GAME_TASK_FAMILY_CALLS "  families.push_back(make_${family}_family());\n")
endforeach()
configure_file(task_families.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/task_families.cpp @ONLY)

add_library(game_envs STATIC
  environment.cpp mountain_car.cpp mountain_car_family.cpp registry.cpp task_family.cpp decision_process.cpp mdp_decision_process.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/task_families.cpp
  keepaway/keepaway_config.cpp keepaway/world.cpp keepaway/visual_sensor.cpp keepaway/world_model.cpp keepaway/skills.cpp keepaway/state_features.cpp
  keepaway/referee.cpp keepaway/keepaway_smdp.cpp keepaway/keeper_policy.cpp
  keepaway/trace_writer.cpp keepaway/keepaway_decision_process.cpp keepaway/keepaway_rollout.cpp keepaway/keepaway_family.cpp)
target_include_directories(game_envs PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(game_envs PUBLIC game_util fmt::fmt box2d::box2d)
