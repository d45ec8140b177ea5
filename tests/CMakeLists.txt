include(GoogleTest)

# One test binary per unit keeps rebuilds small; all run under ctest. Every test carries a
# label, `unit` (in-process) or `e2e` (drives the `game` binary or Python), and a TIMEOUT in
# seconds: `ctest -L unit` is the quick run. game_test(name label timeout libraries...)
# The tests of the torch-free libraries (envs, rl, search, stats, transfer, data's array readers) are labelled
# `unit-torch-free` (so `ctest -L unit` still runs them) and build as the target
# `torch_free_tests`: the sanitizer run CI affords (tools/test --sanitize, `ctest -L torch-free`).
set(GAME_TORCH_FREE_LIBRARIES game_envs game_rl game_search game_stats game_transfer game_mapping game_data)
add_custom_target(torch_free_tests)
# Sets `out` TRUE when every library named after it is torch-free (nlohmann_json, header-only, is).
function(game_is_torch_free out)
  set(torch_free TRUE)
  foreach(library IN LISTS ARGN)
    if(NOT library IN_LIST GAME_TORCH_FREE_LIBRARIES AND NOT library MATCHES "^nlohmann_json")
      set(torch_free FALSE)
    endif()
  endforeach()
  set(${out} ${torch_free} PARENT_SCOPE)
endfunction()
function(game_test name label timeout)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  game_is_torch_free(torch_free ${ARGN})
  if(torch_free)
    set(label ${label}-torch-free)
    add_dependencies(torch_free_tests ${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label} TIMEOUT ${timeout})
endfunction()

game_test(mountain_car_test unit 120 game_envs)
game_test(keepaway_test unit 300 game_rl)
game_test(keepaway_server_rules_test unit 120 game_rl)
game_test(keepaway_perception_test unit 120 game_rl)
game_test(tile_coder_test unit 120 game_rl)
game_test(sarsa_lambda_test unit 120 game_rl)
game_test(agent_file_test unit 120 game_rl game_transfer)
game_test(learning_test unit 300 game_rl)
game_test(dataset_test unit 120 game_data_torch)
game_test(npy_file_test unit 60 game_data)
game_test(dataset_arrays_test unit 60 game_data)
game_test(decision_process_test unit 120 game_data_torch)
game_test(parallel_jobs_test unit 60 game_util)
game_test(search_test unit 120 game_search)
game_test(island_game_test unit 120 game_search)
game_test(rank_sum_test unit 120 game_stats nlohmann_json::nlohmann_json)
game_test(curve_shape_test unit 120 game_stats)
game_test(transfer_test unit 300 game_transfer)
game_test(sarsa_tuning_test unit 300 game_transfer)
game_test(cmac_weight_transfer_test unit 120 game_transfer)
game_test(transfer_method_test unit 120 game_transfer game_mapping)
game_test(conformance_test unit 300 game_transfer game_search)
target_sources(conformance_test PRIVATE relay_family.cpp)  # the third family, registered from outside
game_test(decider_learning_test unit 120 game_transfer)
game_test(h5_benefits_test unit 60 game_experiments)
game_test(mapped_fitness_test unit 120 game_fitness game_data)
game_test(pipeline_test unit 300 game_experiments)
game_test(fitness_kernel_test unit 120 game_fitness)
game_test(objectives_test unit 120 game_objectives game_stats)
game_test(batched_fit_test unit 120 game_models)
game_test(train_kernel_test unit 120 game_models)
game_test(transition_trainer_test unit 300 game_models)
game_test(transition_trainer_threads_test unit 300 game_models)
target_compile_definitions(transition_trainer_test PRIVATE GAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# End to end: drives the real `game` binary.
game_test(cli_test e2e 600 game_util nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE GAME_BINARY="$<TARGET_FILE:game>" GAME_FULL_BINARY="$<TARGET_FILE:game-torch>" GAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_test game)

game_test(experiment_config_test unit 120 game_experiments)
target_compile_definitions(experiment_config_test PRIVATE GAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
game_test(conformance_models_test unit 300 game_experiments)
target_compile_definitions(conformance_models_test PRIVATE GAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The command line in-process through run_cli(): argument and error cases without a process
# (and LibTorch's start-up) per case.
game_test(cli_args_test unit 120 game_cli)
# A third task family (tests/relay_family.cpp) through the command line, with no edit elsewhere.
game_test(third_family_test unit 300 game_cli)
target_sources(third_family_test PRIVATE relay_family.cpp)
game_test(third_family_experiment_test unit 300 game_experiments)
target_sources(third_family_experiment_test PRIVATE relay_family.cpp)
game_test(fuzz_scratch_test unit 60 game_util)

# Reliability under hostile input and faults (issue 15): output files, file clashes, run-folder
# locks, leftovers of interrupted runs, flag ranges; commands in-process through run_cli().
game_test(reliability_test unit 120 game_cli)

# The searchers beyond GAME (exact action genes, MAP-Elites), with `game evolve` in-process.
game_test(search_beyond_game_test unit 120 game_cli)

# The experiment end to end. One tiny run is the fixture the others compare against, so each
# test is its own ctest entry with the fixture properties (gtest_discover_tests cannot set them).
add_executable(experiment_test experiment_test.cpp)
target_link_libraries(experiment_test PRIVATE game_util game_stats nlohmann_json::nlohmann_json fmt::fmt GTest::gtest GTest::gtest_main)
target_include_directories(experiment_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(experiment_test PRIVATE GAME_BINARY="$<TARGET_FILE:game>" GAME_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/fixtures"
                                                  GAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(experiment_test game)
add_test(NAME Experiment.TinyRunProducesACompleteReport COMMAND experiment_test --gtest_filter=Experiment.TinyRunProducesACompleteReport)
set_tests_properties(Experiment.TinyRunProducesACompleteReport PROPERTIES FIXTURES_SETUP tiny_experiment LABELS e2e TIMEOUT 300)
foreach(case RefusesTheFolderWithoutResumeAndAnotherConfig ResumeAfterKillsInTheModelsSearchAndTransferStagesGivesTheSameResults
             ForceReplacesAnotherRunAndOneThreadGivesTheSameResults ASecondRunBesideARunningOneRefusesNamingItsPid
             KilledAtEachOfTwentyOutputsAndResumedGivesTheSameResults SigintStopsCleanlyAndTheRunResumes
             AnOutFolderWithQuotesAndACommandInItsNameIsOnlyAName AnEditedSearchFileIsRefusedOnResumeNamingItAndTheField
             AnEditedTrialOrTuningFileIsRunAgainAndASwappedDatasetRefused)
  add_test(NAME Experiment.${case} COMMAND experiment_test --gtest_filter=Experiment.${case})
  set_tests_properties(Experiment.${case} PROPERTIES FIXTURES_REQUIRED tiny_experiment LABELS e2e TIMEOUT 300)
endforeach()
# The same experiment over 2 MPI ranks (label mpi as well; absent without GAME_WITH_MPI).
if(GAME_WITH_MPI)
  target_compile_definitions(experiment_test PRIVATE GAME_MPIRUN="${MPIEXEC_EXECUTABLE}")
  foreach(case MpiTwoRanksGiveTheSameFilesAndResumeOneProcessRuns MpiFailingRankStopsTheRunWithOneErrorAndItsTrialsResume
               MpiIslandGameIsTheSameOnTwoRanksMigratesAndKeepsTheTotalBudget MpiModelsTrainSpreadsTheRefitAndGivesTheOneProcessBundle)
    add_test(NAME Experiment.${case} COMMAND experiment_test --gtest_filter=Experiment.${case})
    set_tests_properties(Experiment.${case} PROPERTIES FIXTURES_REQUIRED tiny_experiment LABELS "e2e;mpi" TIMEOUT 300 RUN_SERIAL TRUE)
  endforeach()
endif()

# The README's Slurm batch script on a one-node Slurm cluster that the test starts and stops
# (tests/slurm; label slurm): the one-process files over 2 ranks, and again after scancel and a
# resubmission. Skipped with the reason where the machine cannot run a cluster (not root, or
# tools/setup's Slurm packages missing).
if(GAME_WITH_MPI)
  add_test(NAME Slurm.BatchScriptOnAOneNodeClusterGivesTheOneProcessFilesAlsoAfterScancel
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_cluster_test.sh $<TARGET_FILE:game> ${CMAKE_CURRENT_BINARY_DIR}/fixtures/tiny
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(Slurm.BatchScriptOnAOneNodeClusterGivesTheOneProcessFilesAlsoAfterScancel PROPERTIES
                       FIXTURES_REQUIRED tiny_experiment LABELS "e2e;mpi;slurm" TIMEOUT 600 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endif()

# The H5 study end to end, from the tiny experiment's run folder; its first test is the
# fixture of the resume test.
add_executable(h5_experiment_test h5_experiment_test.cpp)
target_link_libraries(h5_experiment_test PRIVATE game_util nlohmann_json::nlohmann_json fmt::fmt GTest::gtest GTest::gtest_main)
target_include_directories(h5_experiment_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(h5_experiment_test PRIVATE GAME_BINARY="$<TARGET_FILE:game>" GAME_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/fixtures")
add_dependencies(h5_experiment_test game)
add_test(NAME H5Experiment.TinyStudyHasEveryScoreBenefitCorrelationAndFigure
         COMMAND h5_experiment_test --gtest_filter=H5Experiment.TinyStudyHasEveryScoreBenefitCorrelationAndFigure)
set_tests_properties(H5Experiment.TinyStudyHasEveryScoreBenefitCorrelationAndFigure PROPERTIES
                     FIXTURES_REQUIRED tiny_experiment FIXTURES_SETUP tiny_h5 LABELS e2e TIMEOUT 300)
add_test(NAME H5Experiment.ResumesAfterKillsInTheSearchAndTransferStagesWithIdenticalFiles
         COMMAND h5_experiment_test --gtest_filter=H5Experiment.ResumesAfterKillsInTheSearchAndTransferStagesWithIdenticalFiles)
set_tests_properties(H5Experiment.ResumesAfterKillsInTheSearchAndTransferStagesWithIdenticalFiles PROPERTIES
                     FIXTURES_REQUIRED "tiny_experiment;tiny_h5" LABELS e2e TIMEOUT 300)
foreach(case RefusesBadConfigsAndFoldersWithOneLine EvolveSearchesAnotherObjective)
  add_test(NAME H5Experiment.${case} COMMAND h5_experiment_test --gtest_filter=H5Experiment.${case})
  set_tests_properties(H5Experiment.${case} PROPERTIES FIXTURES_REQUIRED tiny_experiment LABELS e2e TIMEOUT 300)
endforeach()
if(GAME_WITH_MPI)
  target_compile_definitions(h5_experiment_test PRIVATE GAME_MPIRUN="${MPIEXEC_EXECUTABLE}")
  add_test(NAME H5Experiment.MpiTwoRanksGiveTheOneProcessFiles COMMAND h5_experiment_test --gtest_filter=H5Experiment.MpiTwoRanksGiveTheOneProcessFiles)
  set_tests_properties(H5Experiment.MpiTwoRanksGiveTheOneProcessFiles PROPERTIES
                       FIXTURES_REQUIRED "tiny_experiment;tiny_h5" LABELS "e2e;mpi" TIMEOUT 300 RUN_SERIAL TRUE)
endif()
# The Keepaway experiment end to end on a tiny config (its own runs; no fixture).
add_executable(keepaway_experiment_test keepaway_experiment_test.cpp)
target_link_libraries(keepaway_experiment_test PRIVATE game_util nlohmann_json::nlohmann_json fmt::fmt GTest::gtest GTest::gtest_main)
target_include_directories(keepaway_experiment_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(keepaway_experiment_test PRIVATE GAME_BINARY="$<TARGET_FILE:game>")
add_dependencies(keepaway_experiment_test game)
foreach(case TinyRunHasEveryStageTableTwoBothFiguresAndAllHypothesesAndResumesAfterAKill MasterIsRefusedWithItsCountBeforeAnyWork
             ConfigValuesAreCheckedInTheirTypeAndRange)
  add_test(NAME KeepawayExperiment.${case} COMMAND keepaway_experiment_test --gtest_filter=KeepawayExperiment.${case})
  set_tests_properties(KeepawayExperiment.${case} PROPERTIES LABELS e2e TIMEOUT 400)
endforeach()

# The gamerl Python package, through Debian's /usr/bin/python3: one ctest gamerl.<Class> per test
# class (test_ecosystems: Gymnasium's and PettingZoo's own checkers, from ../shared/realclients
# where they are not installed; test_user_tasks: GAME on any pair of tasks, and `game data import`).
if(GAME_BUILD_PYTHON)
  set(GAMERL_TEST_CLASSES
      test_gamerl.GymnasiumStyle test_gamerl.SameAsTheCli test_gamerl.KeepawayAec test_gamerl.MappingTools test_gamerl.EnvRobustness
      test_gamerl.ScriptFileRules test_gamerl.KeepawayViewerPage
      test_ecosystems.GymnasiumChecker test_ecosystems.PettingZooChecker test_ecosystems.Pickling test_ecosystems.OwnBases
      test_user_tasks.DatasetsFromArrays test_user_tasks.CollectFromGymnasium test_user_tasks.TrainAndSearch test_user_tasks.Interrupts
      test_user_tasks.BadInput test_user_tasks.DataImportFiles)
  foreach(module_class ${GAMERL_TEST_CLASSES})
    string(REGEX REPLACE "^[a-z_]+\\." "" case ${module_class})
    add_test(NAME gamerl.${case} COMMAND /usr/bin/python3 -m unittest -v ${module_class}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(gamerl.${case} PROPERTIES TIMEOUT 300 LABELS e2e
                         ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR};GAME_BINARY=$<TARGET_FILE:game>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()

# The reports' Markdown escaping (experiments/markdown_text.py).
add_test(NAME reports.MarkdownText COMMAND /usr/bin/python3 -m unittest -v test_report_text WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(reports.MarkdownText PROPERTIES TIMEOUT 60 LABELS unit ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# The scaling benchmark's work units and K-rank projection (experiments/bench/scaling.py).
add_test(NAME bench.ScalingProjection COMMAND /usr/bin/python3 -m unittest -v test_scaling_projection WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(bench.ScalingProjection PROPERTIES TIMEOUT 60 LABELS unit ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# tools/check-safety over the repository (no shell, no code from a file), and the check's own
# test that it finds each planted kind of call.
add_test(NAME safety.CheckSafety COMMAND /usr/bin/python3 -m unittest -v test_check_safety WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(safety.CheckSafety PROPERTIES TIMEOUT 60 LABELS unit ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# Fuzz targets of the readers (tests/fuzz/): replayed on their corpora here, fuzzed by tools/fuzz.
add_subdirectory(fuzz)
