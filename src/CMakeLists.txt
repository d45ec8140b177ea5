# Utilities shared by every layer: errors, atomic files, the seeded RNG.
add_library(game_util STATIC util/atomic_file.cpp util/file_identity.cpp util/allocator.cpp util/parallel_jobs.cpp util/zip_structure.cpp util/fault_injection.cpp util/interrupt_cleanup.cpp util/memory_budget.cpp util/config_reader.cpp util/child_process.cpp util/json_text.cpp)
find_package(Threads REQUIRED)
target_link_libraries(game_util PUBLIC Threads::Threads fmt::fmt nlohmann_json::nlohmann_json)
target_include_directories(game_util PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)

# The ranks a command runs on: one process, or an MPI job's (GAME_WITH_MPI); only
# mpi_cluster.cpp sees MPI, so nothing else recompiles with it.
# game_cluster is the one-process world alone, for the torch-free `game` front, which hands
# MPI jobs to the full binary.
add_library(game_cluster STATIC distributed/cluster.cpp)
target_link_libraries(game_cluster PUBLIC game_util fmt::fmt)
if(GAME_WITH_MPI)
  add_library(game_distributed STATIC distributed/mpi_cluster.cpp)
  target_link_libraries(game_distributed PRIVATE MPI::MPI_CXX)
else()
  add_library(game_distributed STATIC distributed/no_mpi_session.cpp)
endif()
target_link_libraries(game_distributed PUBLIC game_cluster)

# The RL substrate: tile coding, Sarsa(lambda), agent files. Plain C++, never torch.
add_library(game_rl STATIC
  rl/tile_coder.cpp rl/joint_tile_coder.cpp rl/per_variable_tile_coder.cpp
  rl/sarsa_lambda.cpp rl/episode_runner.cpp rl/agent_file.cpp rl/learning_defaults.cpp rl/task_json.cpp rl/learning_curve.cpp
  rl/sarsa_deciders.cpp)
target_link_libraries(game_rl PUBLIC game_envs game_util fmt::fmt nlohmann_json::nlohmann_json)

# Transition datasets: collecting and splitting are plain C++; the file format and the
# tensor view are the torch side.
add_library(game_data STATIC data/transition_dataset.cpp data/collect.cpp data/dataset_bytes.cpp data/split.cpp data/dataset_arrays.cpp data/npy_file.cpp data/npz_dataset.cpp)
target_link_libraries(game_data PUBLIC game_rl game_envs game_util fmt::fmt)
add_library(game_data_torch STATIC data/dataset_file.cpp data/dataset_tensors.cpp data/plain_pickle.cpp data/pickle_scan.cpp)
target_link_libraries(game_data_torch PUBLIC game_data ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)

# Intertask mappings: genes, names, parsing. Plain C++.
add_library(game_mapping STATIC mapping/intertask_mapping.cpp)
target_link_libraries(game_mapping PUBLIC game_envs game_util fmt::fmt nlohmann_json::nlohmann_json)

# Mapping searches against the MappingFitness interface: GAME (and island GAME), GAME-RMHC, MASTER,
# exact-actions and MAP-Elites (the registry: search/searcher_factory.cpp). Plain C++.
add_library(game_search STATIC
  search/search_log.cpp search/genetic_operators.cpp search/game_population.cpp search/game_search.cpp search/island_game.cpp search/rmhc_search.cpp search/master_search.cpp search/searcher_factory.cpp
  search/exact_actions_search.cpp search/map_elites_search.cpp)
target_link_libraries(game_search PUBLIC game_mapping game_distributed game_util fmt::fmt nlohmann_json::nlohmann_json)

# The offline fitness on tensors: the target's transition networks on mapped source tuples.
find_package(Threads REQUIRED)
add_library(game_fitness STATIC fitness/mapped_fitness.cpp fitness/network_kernel.cpp fitness/search_trials.cpp fitness/mapping_problem.cpp)
target_link_libraries(game_fitness PUBLIC game_search game_models game_data_torch ${TORCH_LIBRARIES} Threads::Threads)
# The kernel's multiply-adds may fuse (FMA on the AVX2 and AVX-512 paths); the rest of the
# project keeps ISO C++'s no-contraction default. (-Wno-psabi: the 64-byte vector values stay inside
# the file, so the ABI note GCC gives for them does not apply.)
set_source_files_properties(fitness/network_kernel.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast;-Wno-psabi")

# Statistics: the rank-sum test and summaries. Plain C++.
add_library(game_stats STATIC stats/rank_sum.cpp stats/summary.cpp stats/curve_shape.cpp stats/bootstrap.cpp)
target_link_libraries(game_stats PUBLIC game_util fmt::fmt)

# Transfer: Q-value reuse (Mountain Car) and CMAC weight transfer (Keepaway). Plain C++.
add_library(game_transfer STATIC transfer/q_value_reuse.cpp transfer/blended_q_value_reuse.cpp transfer/target_learning.cpp
  transfer/cmac_weight_transfer.cpp transfer/decider_learning.cpp transfer/random_weight_control.cpp transfer/sarsa_tuning.cpp transfer/transfer_method.cpp transfer/transferred_values.cpp)
target_link_libraries(game_transfer PUBLIC game_rl game_mapping fmt::fmt nlohmann_json::nlohmann_json)

# Offline scores of mappings beside the paper's fitness (the H5 study), each a MappingFitness.
# Only bank_step_model.cpp includes torch.
add_library(game_objectives STATIC objectives/mapping_objective.cpp objectives/transferred_value_score.cpp objectives/model_rollout_score.cpp
  objectives/rollout_task.cpp objectives/bank_step_model.cpp objectives/discriminative_fitness.cpp objectives/objective_factory.cpp)
target_link_libraries(game_objectives PUBLIC game_fitness game_transfer game_data fmt::fmt)
