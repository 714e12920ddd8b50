# Tests mirror the tree: tests/unit/<module>/<type>_test.cpp. Engine-only tests link sar_engine;
# tests that need OpenGL (unit/render, screenshot, integration) use the headless EGL context.
include(GoogleTest)

# Labels: `ctest -L quick` is the edit-build-test loop; `slow` holds the soaks, the calibrations,
# the generator and frontier sweeps over many worlds, whole training runs and the end-to-end
# experiment and signal scripts (each of them 3 s or more of the 2-core machine, most 10-100 s).
# The README's test command runs both. A test is slow when its name matches one of these.
set(SAR_SLOW_GTESTS
    "Soak.*"
    "FrontierCompleteness.*"
    "FrontierSearch.FindsEveryVictimTagThatExplorationAt5MetresPassesBy"
    "TagRegionDetection.EqualsTheWholeFrameAlongRealTrajectories"
    "TagDecisionCalibration.*"
    "TrainingRun.RlAgentTrainedFor1000StepsCoversMoreBy300StepsThanTheRandomWalk"
    "TrainingRun.TabularLearnerBumpsLessAtTheEndThanAtTheStart"
    "BackendAgreement.SameTagsAndPairsAtThePosesOfRealEpisodes"
    "PaperProtocolOutcome.*"
    "WorldGenerator.FiveHundredSeeds*")
set(SAR_SLOW_TESTS
    Build.SourcesAreFormatted
    Cli.ExperimentRunIsResumableAndEqualsThePaperCommand
    Cli.ExperimentRunOnThreeMpiRanksEqualsOneProcess
    Cli.SearchExperimentRunsEveryArmAndWritesTheSearchColumns
    Cli.KilledOrInterruptedTrainingLosesNothing
    Cli.AFailedOrInterruptedRunReplacesNoUserFile
    Cli.ExperimentNoiseRunsEndToEnd
    Cli.ExperimentPaperRunsEndToEnd
    Cli.CalibratePhysicsComparesSettingsWithTheReference
    Cli.CalibrateDetectorMeasuresRatesTheGeometricBackendDrawsOn)

# gtest_discover_tests for target, twice: its slow tests labelled "slow", the rest "quick"; the
# arguments after the target (PROPERTIES ENVIRONMENT ...) go to both.
function(sar_discover_tests target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "PROPERTIES")
  list(JOIN SAR_SLOW_GTESTS ":" slow)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "${slow}"
                       PROPERTIES LABELS slow ${arg_PROPERTIES})
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${slow}"
                       PROPERTIES LABELS quick ${arg_PROPERTIES})
endfunction()

set(SAR_ENGINE_TEST_SOURCES
    unit/agents/frontier_completeness_test.cpp
    unit/agents/frontier_policy_test.cpp
    unit/agents/rl_policy_test.cpp
    unit/agents/searcher_policy_test.cpp
    unit/agents/tabular_policy_test.cpp
    unit/config/config_fields_test.cpp
    unit/config/config_hash_test.cpp
    unit/config/config_loader_test.cpp
    unit/core/aggregate_fields_test.cpp
    unit/core/atomic_file_test.cpp
    unit/core/bounded_read_test.cpp
    unit/core/csv_test.cpp
    unit/core/error_test.cpp
    unit/core/resource_limits_test.cpp
    unit/core/stage_clock_test.cpp
    unit/core/unfinished_outputs_test.cpp
    unit/core/yaml_reader_test.cpp
    unit/experiment/agent_checkpoint_test.cpp
    unit/experiment/agent_factory_test.cpp
    unit/experiment/episode_resume_test.cpp
    unit/experiment/episode_runner_test.cpp
    unit/experiment/episode_snapshot_test.cpp
    unit/experiment/evaluation_episode_test.cpp
    unit/experiment/experiment_spec_test.cpp
    unit/experiment/frontier_cue_test.cpp
    unit/experiment/paper_protocol_test.cpp
    unit/experiment/physics_reset_test.cpp
    unit/experiment/reward_model_test.cpp
    unit/experiment/run_footprint_test.cpp
    unit/experiment/run_statistics_test.cpp
    unit/experiment/state_encoder_test.cpp
    unit/experiment/step_csv_test.cpp
    unit/experiment/step_sensing_test.cpp
    unit/experiment/training_run_test.cpp
    unit/experiment/victim_tally_test.cpp
    unit/learning/boltzmann_test.cpp
    unit/learning/checkpoint_test.cpp
    unit/learning/crc32_test.cpp
    unit/learning/mlp_test.cpp
    unit/learning/q_learner_test.cpp
    unit/learning/replay_buffer_test.cpp
    unit/learning/tabular_q_test.cpp
    unit/mapping/costmap_test.cpp
    unit/mapping/coverage_test.cpp
    unit/mapping/exploration_grid_test.cpp
    unit/mapping/exploration_tracker_test.cpp
    unit/mapping/frontier_test.cpp
    unit/mapping/ground_truth_test.cpp
    unit/mapping/path_planner_test.cpp
    unit/sensors/camera_effects_test.cpp
    unit/sensors/camera_model_test.cpp
    unit/sensors/detection_faults_test.cpp
    unit/sensors/detection_rates_test.cpp
    unit/sensors/geometric_sensors_test.cpp
    unit/sensors/kinect_noise_test.cpp
    unit/sensors/laser_scan_test.cpp
    unit/sensors/tag_detector_test.cpp
    unit/sensors/tag_pose_test.cpp
    unit/sensors/tag_regions_test.cpp
    unit/sensors/tag_visibility_test.cpp
    unit/sim/action_test.cpp
    unit/sim/contact_geometry_test.cpp
    unit/sim/drive_force_test.cpp
    unit/sim/obstacle_contact_test.cpp
    unit/sim/robot_contact_test.cpp
    unit/sim/robot_divergence_test.cpp
    unit/sim/robot_state_test.cpp
    unit/sim/robot_test.cpp
    unit/sim/simbody_smoke_test.cpp
    unit/world/ray_cast_test.cpp
    unit/world/tag_bitmap_test.cpp
    unit/world/world_generator_test.cpp
    unit/world/world_loader_test.cpp
    unit/world/world_test.cpp
)
set(SAR_GL_TEST_SOURCES
    integration/backend_agreement_test.cpp
    integration/cli_bench_test.cpp
    integration/cli_hostile_inputs_test.cpp
    integration/cli_sense_drive_test.cpp
    integration/imperfect_detection_test.cpp
    integration/rendered_depth_test.cpp
    integration/rendered_sensors_test.cpp
    integration/rendered_tag_detection_test.cpp
    integration/sensor_backends_test.cpp
    integration/soak_test.cpp
    integration/tag_decision_calibration_test.cpp
    integration/tag_regions_test.cpp
    screenshot/generated_world_golden_test.cpp
    screenshot/gui_golden_test.cpp
    screenshot/render_golden_test.cpp
    unit/render/depth_colormap_test.cpp
    unit/render/framebuffer_test.cpp
    unit/render/kinect_renderer_test.cpp
    unit/render/mesh_builder_test.cpp
    unit/render/orbit_camera_test.cpp
)
set(SAR_TEST_SUPPORT_SOURCES
    support/gl_scene.cpp
    support/golden.cpp
    support/poses.cpp
)

add_library(sar_test_support STATIC ${SAR_TEST_SUPPORT_SOURCES})
target_link_libraries(sar_test_support PUBLIC sar::render GTest::gtest)
target_compile_definitions(sar_test_support PUBLIC
  SAR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SAR_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output")
sar_warnings(sar_test_support)

# The Simbody sources (compiled as C++17, SarTargets.cmake): those under unit/sim/.
set(SAR_SIMBODY_TEST_SOURCES ${SAR_ENGINE_TEST_SOURCES})
list(FILTER SAR_SIMBODY_TEST_SOURCES INCLUDE REGEX "^unit/sim/")
sar_simbody_sources(${SAR_SIMBODY_TEST_SOURCES})
add_executable(sar_engine_tests ${SAR_ENGINE_TEST_SOURCES})
target_link_libraries(sar_engine_tests PRIVATE sar::engine GTest::gtest_main
                      SimTKsimbody SimTKmath SimTKcommon apriltag::apriltag apriltag::apriltag-utils
                      yaml-cpp opencv_core opencv_imgproc)
sar_warnings(sar_engine_tests)
sar_no_ndebug(sar_engine_tests)
sar_forbid_graphics_headers(sar_engine_tests)
sar_discover_tests(sar_engine_tests)

add_executable(sar_gl_tests ${SAR_GL_TEST_SOURCES})
target_link_libraries(sar_gl_tests PRIVATE sar_test_support sar::render GTest::gtest_main
                      apriltag::apriltag apriltag::apriltag-utils nlohmann_json::nlohmann_json
                      opencv_core opencv_imgproc)
# CLI tests run the real executable and parse what it prints.
target_compile_definitions(sar_gl_tests PRIVATE SAR_BINARY="$<TARGET_FILE:sar>")
add_dependencies(sar_gl_tests sar)
sar_warnings(sar_gl_tests)
sar_no_ndebug(sar_gl_tests)
sar_discover_tests(sar_gl_tests PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")

# The GUI's worker, command queue and simulation run (app/gui, sar_gui), in process: geometric
# sensors need no GL, rendered ones the same headless EGL context as the CLI.
set(SAR_GUI_TEST_SOURCES
    unit/gui/command_queue_test.cpp
    unit/gui/row_tracker_test.cpp
    unit/gui/sim_worker_test.cpp
    unit/gui/simulation_test.cpp
)
add_executable(sar_gui_tests ${SAR_GUI_TEST_SOURCES})
target_link_libraries(sar_gui_tests PRIVATE sar::gui GTest::gtest_main)
sar_warnings(sar_gui_tests)
sar_discover_tests(sar_gui_tests PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")

# The figure library (app/report) renders on the CPU; its tests need neither GL nor Simbody.
set(SAR_REPORT_TEST_SOURCES
    unit/report/axis_ticks_test.cpp
    unit/report/canvas_test.cpp
    unit/report/line_plot_test.cpp
)
add_executable(sar_report_tests ${SAR_REPORT_TEST_SOURCES})
target_link_libraries(sar_report_tests PRIVATE sar::report GTest::gtest_main)
target_compile_definitions(sar_report_tests PRIVATE SAR_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output")
sar_warnings(sar_report_tests)
sar_no_ndebug(sar_report_tests)
sar_discover_tests(sar_report_tests)

# PNG I/O (image/) needs no GL either.
set(SAR_IMAGE_TEST_SOURCES
    unit/image/png_io_test.cpp
)
add_executable(sar_image_tests ${SAR_IMAGE_TEST_SOURCES})
target_link_libraries(sar_image_tests PRIVATE sar::image sar::engine GTest::gtest_main)
target_compile_definitions(sar_image_tests PRIVATE
                           SAR_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output")
sar_warnings(sar_image_tests)
sar_forbid_graphics_headers(sar_image_tests)
sar_discover_tests(sar_image_tests)

# "No GL" holds for the linked binaries too, not only for their headers: a GL library that comes in
# through a link dependency (as sar_render once brought it into sar_report) fails these.
set(SAR_LINKS_NO_GL "${CMAKE_CURRENT_SOURCE_DIR}/build/links_no_gl.sh")
add_test(NAME Build.ReportTestsLinkNoGl COMMAND ${SAR_LINKS_NO_GL} $<TARGET_FILE:sar_report_tests>)
add_test(NAME Build.ImageTestsLinkNoGl COMMAND ${SAR_LINKS_NO_GL} $<TARGET_FILE:sar_image_tests>)
# The check itself: on `sar`, which does link GL, it must fail and name the library.
add_test(NAME Build.LinksNoGlCheckFires COMMAND ${SAR_LINKS_NO_GL} $<TARGET_FILE:sar>)
set_tests_properties(Build.LinksNoGlCheckFires PROPERTIES
                     PASS_REGULAR_EXPRESSION "error: .* links GL")

# The layering guard itself: a file that includes a GL header must not compile with engine's flags.
add_test(NAME Build.EngineRefusesGraphicsHeaders
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
                 -I "${PROJECT_SOURCE_DIR}/cmake/engine_guard" -I "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_CURRENT_SOURCE_DIR}/build/includes_gl.cpp")
set_tests_properties(Build.EngineRefusesGraphicsHeaders PROPERTIES
                     PASS_REGULAR_EXPRESSION "engine/ must not include <GL/gl.h>")
# Simbody code refuses NDEBUG at compile time (docs/architecture.md §14), rather than crashing at
# run time.
add_test(NAME Build.SimbodyRefusesNdebug
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -DNDEBUG -fsyntax-only -I "${PROJECT_SOURCE_DIR}"
                 -I "${Simbody_INCLUDE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/build/includes_simbody_ndebug.cpp")
set_tests_properties(Build.SimbodyRefusesNdebug PROPERTIES
                     PASS_REGULAR_EXPRESSION "Simbody must not be compiled with NDEBUG")
# And no engine source names a graphics header at all (catches an include the guard lacks).
add_test(NAME Build.EngineSourcesNameNoGraphicsHeaders
         COMMAND sh -c "! grep -rnE '#include *[<\"](GL|EGL|GLES[0-9]*|GLFW|KHR|epoxy)/|#include *[<\"](imgui|backends/imgui)' '${PROJECT_SOURCE_DIR}/engine'")

# The module graph (cmake/check_layering.cmake): no #include runs against the allowed dependencies.
set(SAR_CHECK_LAYERING "${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake")
add_test(NAME Build.LayeringHolds
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${SAR_CHECK_LAYERING})
# The check itself, on a fixture tree with one bad include in engine/ and one in app/: it must fail
# and name exactly those two lines (the allowed includes next to them are not reported).
add_test(NAME Build.LayeringCheckFires
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/build/layering
                 -P ${SAR_CHECK_LAYERING})
set_tests_properties(Build.LayeringCheckFires PROPERTIES PASS_REGULAR_EXPRESSION
  "^app/gui/panel.cpp:3: app/gui must not include app/cli/z.h \\(app/cli\\)
engine/world/x.h:4: engine/world must not include engine/experiment/y.h \\(engine/experiment\\)
CMake Error.*2 include\\(s\\) run")

# Formatting: every C++ source as .clang-format says (Debian's clang-format 14), and the check
# itself fails on a misformatted file.
add_test(NAME Build.SourcesAreFormatted
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build/check_format.sh engine image render app tests cmake
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME Build.FormatCheckFires COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build/check_format_fires.sh)

# The CLI's contract (docs/architecture.md §12): bad input is one "error: ..." line and exit
# status 2.
set(SAR_EXPECT "${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh")
set(SAR_CLI_OUT "${PROJECT_BINARY_DIR}/test-output/cli")
function(sar_cli_test name rc pattern)
  add_test(NAME Cli.${name} COMMAND ${SAR_EXPECT} ${rc} "${pattern}" $<TARGET_FILE:sar> ${ARGN})
endfunction()
sar_cli_test(UnknownSubcommandIsAnError 2 "^error: unknown subcommand 'frobnicate'" frobnicate)
sar_cli_test(UnknownFlagIsAnError 2 "^error: .*--bogus" render --out ${SAR_CLI_OUT}/x.png --bogus)
sar_cli_test(MissingOutIsAnError 2 "^error: --out is required" render)
sar_cli_test(PoseWithTwoNumbersIsAnError 2 "^error: --pose: '1,2' is not X,Y,YAW" render --pose 1,2 --out ${SAR_CLI_OUT}/x.png)
sar_cli_test(PoseWithNaNIsAnError 2 "^error: --pose: .* is not X,Y,YAW" render --pose nan,0,0 --out ${SAR_CLI_OUT}/x.png)
sar_cli_test(PoseInsideTheBoxIsAnError 2 "^error: --pose: \\(0, 0\\) puts the robot inside an obstacle" render --pose 0,0,0 --out ${SAR_CLI_OUT}/x.png)
sar_cli_test(PoseOutsideTheWorldIsAnError 2 "^error: --pose: .* is outside the world" render --pose 20,0,0 --out ${SAR_CLI_OUT}/x.png)
sar_cli_test(UnknownViewIsAnError 2 "^error: --view: foo not in" render --view foo --out ${SAR_CLI_OUT}/x.png)
sar_cli_test(RawRgbIsAnError 2 "^error: --raw: only applies to --view depth" render --raw --out ${SAR_CLI_OUT}/x.png)
sar_cli_test(MissingWorldFileIsAnError 2 "^error: .*nonexistent.yaml" render --world ${SAR_CLI_OUT}/nonexistent.yaml --out ${SAR_CLI_OUT}/x.png)
# An endless file (/dev/zero) is refused after the readers' cap instead of filling memory.
sar_cli_test(EndlessWorldFileIsAnError 2 "^error: .*/dev/zero"
             render --world /dev/zero --out ${SAR_CLI_OUT}/x.png)
sar_cli_test(EndlessConfigFileIsAnError 2 "^error: .*/dev/zero"
             render --config /dev/zero --out ${SAR_CLI_OUT}/x.png)
sar_cli_test(RenderRgbWritesAPng 0 "wrote .*rgb.png" render --pose -4,-4,0.785 --view rgb --out ${SAR_CLI_OUT}/rgb.png)
sar_cli_test(RenderRawDepthWritesAPng 0 "wrote .*depth16.png" render --view depth --raw --out ${SAR_CLI_OUT}/depth16.png)
sar_cli_test(RenderOverviewWritesAPng 0 "wrote .*overview.png" render --view overview --width 320 --height 240 --out ${SAR_CLI_OUT}/overview.png)
sar_cli_test(DriveUnknownActionIsAnError 2 "^error: --actions: 'X' is not an action" drive --actions F,X --sensors geometric)
sar_cli_test(SenseUnknownBackendIsAnError 2 "^error: --sensors: fast not in" sense --sensors fast)
sar_cli_test(SensePoseInsideTheBoxIsAnError 2 "^error: --pose: .* inside an obstacle" sense --pose 0.5,0.5,0 --sensors geometric)
add_test(NAME Cli.TrainSavesResumesAndEvalLoads
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/train_eval_roundtrip.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/roundtrip)
sar_cli_test(EvalRejectsAGarbageCheckpoint 2 "^error: .*garbage.ckpt: not a sar checkpoint" eval --load ${CMAKE_CURRENT_SOURCE_DIR}/cli/garbage.ckpt --sensors geometric)
sar_cli_test(EvalRejectsAnEndlessCheckpoint 2 "^error: .*/dev/zero"
             eval --load /dev/zero --sensors geometric)
sar_cli_test(EvalRejectsATabularCheckpointForRl 2 "^error: .*a checkpoint of a 'tabular' learner" eval --policy rl --load ${SAR_CLI_OUT}/roundtrip/t.ckpt --sensors geometric)
set_tests_properties(Cli.EvalRejectsATabularCheckpointForRl PROPERTIES DEPENDS Cli.TrainSavesResumesAndEvalLoads)
add_test(NAME Cli.FrontierEvalExploresAndWritesTheCsv
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/frontier_eval.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/frontier)
sar_cli_test(FrontierEvalTakesNoCheckpoint 2 "^error: --load: the frontier agent takes no checkpoint" eval --policy frontier --load ${CMAKE_CURRENT_SOURCE_DIR}/cli/garbage.ckpt --sensors geometric)
add_test(NAME Cli.ExperimentPaperRunsEndToEnd
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/experiment_paper.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/experiment)
sar_cli_test(ExperimentNeedsOut 2 "^error: .*--out is required" experiment paper --seeds 1)
sar_cli_test(ExperimentRejectsZeroSeeds 2 "^error: --seeds: .*0" experiment paper --seeds 0 --out ${SAR_CLI_OUT}/x)
sar_cli_test(ExperimentRejectsAnUnknownSensor 2 "^error: --sensors: fast not in" experiment paper --sensors fast --out ${SAR_CLI_OUT}/x)
sar_cli_test(ExperimentWorkerRejectsAnUnknownArm 2 "^error: unknown arm 'rl-7'" experiment worker --arm rl-7 --sensors geometric --out ${SAR_CLI_OUT}/x.json)
add_test(NAME Cli.ExperimentGeneraliseRunsEndToEnd
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/generalise.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/generalise)
sar_cli_test(ExperimentGeneraliseNeedsASet 2 "^error: --set is required" experiment generalise --out ${SAR_CLI_OUT}/x)
sar_cli_test(ExperimentGeneraliseRejectsAMissingSet 2 "^error: .*nosuch.yaml" experiment generalise --set ${SAR_CLI_OUT}/nosuch.yaml --out ${SAR_CLI_OUT}/x)
sar_cli_test(ExperimentGeneraliseNeedsTestSeeds 2 "^error: --set .*set_without_test_seeds.yaml: the set needs train_seeds and test_seeds" experiment generalise --set ${CMAKE_CURRENT_SOURCE_DIR}/cli/set_without_test_seeds.yaml --out ${SAR_CLI_OUT}/noseeds)
sar_cli_test(ExperimentGeneraliseRejectsTwoSetsOfOneName 2 "^error: --set: two sets are called 'small'" experiment generalise --set small --set ${CMAKE_CURRENT_SOURCE_DIR}/../assets/worlds/sets/small.yaml --worlds 1 --out ${SAR_CLI_OUT}/twosets)
add_test(NAME Cli.ExperimentNoiseRunsEndToEnd
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/noise.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/noise)
add_test(NAME Cli.SearchExperimentRunsEveryArmAndWritesTheSearchColumns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/search_spec.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/search)
add_test(NAME Cli.ExperimentRunIsResumableAndEqualsThePaperCommand
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/experiment_spec.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/spec)
if(SAR_WITH_MPI)
  add_test(NAME Cli.ExperimentRunOnThreeMpiRanksEqualsOneProcess
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/experiment_mpi.sh $<TARGET_FILE:sar>
                   ${MPIEXEC_EXECUTABLE} ${SAR_CLI_OUT}/mpi)
endif()
sar_cli_test(ExperimentRunNeedsASpecFile 2 "^error: .*nosuch.yaml" experiment run ${SAR_CLI_OUT}/nosuch.yaml --out ${SAR_CLI_OUT}/x)
sar_cli_test(ExperimentRunLocatesASpecError 2 "^error: .*bad_spec.yaml:5: arms\\[0\\].policy: 'greedy' is not one of rl, random, tabular, frontier, frontier-search, searcher, frontier-features" experiment run ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_spec.yaml --out ${SAR_CLI_OUT}/x)
sar_cli_test(ExperimentNoiseRejectsAnUnknownRemedy 2 "^error: --remedy: 'luck' is not one of none, confirm, train-noisy" experiment noise --remedy luck --out ${SAR_CLI_OUT}/x)
sar_cli_test(ExperimentNoiseRejectsARateAboveOne 2 "^error: --misses: '1.5' is not a rate in \\(0, 1\\]" experiment noise --misses 1.5 --out ${SAR_CLI_OUT}/noise_bad)
sar_cli_test(ExperimentNoiseRejectsAnUnknownLevel 2 "^error: --levels: 'dark' is not one of clean, low, medium, high" experiment noise --levels clean,dark --out ${SAR_CLI_OUT}/noise_bad)
sar_cli_test(ExperimentNoiseNeedsTheRateTableOfItsLevels 2 "^error: .*nosuch.csv: no such file" experiment noise --config ${CMAKE_CURRENT_SOURCE_DIR}/cli/missing_rate_table.yaml --out ${SAR_CLI_OUT}/noise_bad)
sar_cli_test(ExperimentWorkerEvalConfigNeedsEvalWorlds 2 "^error: --eval-config needs --eval-world" experiment worker --arm random --sensors geometric --eval-config ${CMAKE_CURRENT_SOURCE_DIR}/../assets/config/paper.yaml --out ${SAR_CLI_OUT}/x.json)
add_test(NAME Cli.CalibrateDetectorMeasuresRatesTheGeometricBackendDrawsOn
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/calibrate.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/calibrate)
add_test(NAME Cli.CalibratePhysicsComparesSettingsWithTheReference
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/calibrate_physics.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/calibrate_physics)
sar_cli_test(CalibratePhysicsRejectsAnAccuracyOfZero 2 "^error: --accuracies: '0' is not a number in" calibrate physics --accuracies 1e-3,0 --out ${SAR_CLI_OUT}/x)
sar_cli_test(CalibratePhysicsRejectsAnUnknownIntegrator 2 "^error: --integrators: 'rk4' is not one of rk3, rkm, rkf, rk2, euler2" calibrate physics --integrators rk3,rk4 --out ${SAR_CLI_OUT}/x)
sar_cli_test(CalibrateRejectsAnUnknownLevel 2 "^error: --levels: 'dim' is not one of clean, low, medium, high" calibrate detector --levels dim --out ${SAR_CLI_OUT}/x)
sar_cli_test(CalibrateRejectsADistanceOutOfRange 2 "^error: --distances: '9' is not a number in \\[0.3, 6\\]" calibrate detector --distances 1,9 --out ${SAR_CLI_OUT}/x)
sar_cli_test(GeometricSensorsAtACameraLevelNeedTheRateTable 2 "^error: .*nosuch.csv: no such file" eval --policy random --sensors geometric --max-steps 2 --config ${CMAKE_CURRENT_SOURCE_DIR}/cli/missing_rate_table.yaml)
sar_cli_test(RenderRejectsAMalformedMotion 2 "^error: --motion: expected FORWARD,YAW_RATE \\(m/s, rad/s\\), got '1'" render --motion 1 --out ${SAR_CLI_OUT}/x.png)
sar_cli_test(ExperimentWorkerAcrossWorldsNeedsATrainingWorld 2 "^error: --eval-world: arm 'rl-mix' trains: give --train-world" experiment worker --arm rl-mix --eval-world ${CMAKE_CURRENT_SOURCE_DIR}/../assets/worlds/office.yaml --out ${SAR_CLI_OUT}/x.json)
# Training, evaluation and the experiment give the CSV rows, JSON and checkpoints recorded before
# the episode protocol got one owner (engine/experiment), byte for byte.
add_test(NAME Cli.ProtocolOutputsEqualTheRecordedReference
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/protocol_reference.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/protocol)
# Every output is checked before the first step: a run that could only fail at its end fails at
# once (the step counts are far beyond the tests' timeout, so a late check shows as a timeout).
sar_cli_test(TrainChecksItsCheckpointPathFirst 2 "^error: --save: cannot write /proc/x.ckpt"
             train --steps 100000000 --sensors geometric --save /proc/x.ckpt)
sar_cli_test(TrainChecksItsLogPathFirst 2 "^error: --log: cannot create directory /proc/x"
             train --steps 100000000 --sensors geometric --log /proc/x/y.csv)
sar_cli_test(TrainRefusesADirectoryAsItsCheckpoint 2 "^error: --save: .* is a directory, not a file"
             train --steps 100000000 --sensors geometric --save ${CMAKE_CURRENT_SOURCE_DIR})
sar_cli_test(EvalChecksItsCsvPathFirst 2 "^error: --out: cannot write /proc/x.csv"
             eval --policy random --max-steps 100000000 --sensors geometric --out /proc/x.csv)
sar_cli_test(ExperimentChecksItsDirectoryFirst 2 "^error: --out: cannot create directory /proc/xdir"
             experiment paper --sensors geometric --seeds 10000 --out /proc/xdir)
sar_cli_test(RenderChecksItsPngPathFirst 2 "^error: --out: cannot write /proc/x.png" render --out /proc/x.png)
sar_cli_test(GuiChecksItsScreenshotPathFirst 2 "^error: --screenshot: cannot write /proc/x.png"
             gui --headless --steps 100000000 --sensors geometric --screenshot /proc/x.png)
sar_cli_test(UnknownExperimentNamesTheKnownOnes 2 "^error: unknown experiment 'bogus' \\(expected one of: paper, generalise, noise, run\\)"
             experiment bogus)
set_tests_properties(Cli.TrainChecksItsCheckpointPathFirst Cli.TrainChecksItsLogPathFirst
                     Cli.TrainRefusesADirectoryAsItsCheckpoint Cli.EvalChecksItsCsvPathFirst
                     Cli.ExperimentChecksItsDirectoryFirst Cli.GuiChecksItsScreenshotPathFirst
                     PROPERTIES TIMEOUT 60)
add_test(NAME Cli.KilledOrInterruptedTrainingLosesNothing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/interrupt_resume.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/interrupt)
# Every output flag of every subcommand: a run that fails part-way or is interrupted replaces
# none of the user's files, keeps what it wrote as NAME.partial and names it.
add_test(NAME Cli.AFailedOrInterruptedRunReplacesNoUserFile
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/failed_runs_keep_files.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/keep_files)
sar_cli_test(CheckpointEveryNeedsSave 2 "^error: --checkpoint-every: needs --save" train --steps 5 --checkpoint-every 2 --sensors geometric)
sar_cli_test(FramesNeedRenderedSensors 2 "^error: --frames: needs --sensors rendered" train --steps 2 --frames ${SAR_CLI_OUT}/f --sensors geometric)
sar_cli_test(BenchStepsOutOfRangeIsAnError 2 "^error: --steps: " bench --steps 0)
sar_cli_test(BenchUnknownFlagIsAnError 2 "^error: .*--bogus" bench --bogus)

# sar world generate (engine/world/world_generator.h): a world file from a set and a seed.
sar_cli_test(WorldGenerateWritesAWorld 0
             "^wrote .*gen_small.yaml \\(small_5, [1-3] rooms, 10 pairs, 5 valid\\)$"
             world generate --seed 5 --out ${SAR_CLI_OUT}/gen_small.yaml)
sar_cli_test(WorldGenerateWithOverrides 0
             "^wrote .*gen_custom.yaml \\(lab_3, 2 rooms, 4 pairs, 1 valid\\)$"
             world generate --set large --seed 3 --size 12x8 --rooms 2 --boxes 0-1 --pairs 4
             --valid 1 --name lab --out ${SAR_CLI_OUT}/gen_custom.yaml)
sar_cli_test(WorldGenerateNeedsASeed 2 "^error: --seed is required"
             world generate --out ${SAR_CLI_OUT}/gen.yaml)
sar_cli_test(WorldGenerateValidAbovePairsIsAnError 2 "^error: --valid: 6 is more than the 4 pairs"
             world generate --seed 1 --pairs 4 --valid 6 --out ${SAR_CLI_OUT}/gen.yaml)
sar_cli_test(WorldGenerateTooManyRoomsIsAnError 2 "^error: sar world generate: rooms: 20 rooms .* do not fit in 6x6 m"
             world generate --seed 1 --size 6x6 --rooms 20 --out ${SAR_CLI_OUT}/gen.yaml)
sar_cli_test(WorldGenerateTinySizeIsAnError 2 "^error: sar world generate: size 2x2: each side must be in \\[3, 200\\] m"
             world generate --seed 1 --size 2x2 --out ${SAR_CLI_OUT}/gen.yaml)
sar_cli_test(WorldGenerateBadSizeIsAnError 2 "^error: --size: '10by10' is not WxH"
             world generate --seed 1 --size 10by10 --out ${SAR_CLI_OUT}/gen.yaml)
sar_cli_test(WorldGenerateBadRoomsIsAnError 2 "^error: --rooms: '3-1': MAX is below MIN"
             world generate --seed 1 --rooms 3-1 --out ${SAR_CLI_OUT}/gen.yaml)
sar_cli_test(WorldGenerateMissingSetIsAnError 2 "^error: .*nosuch.yaml"
             world generate --seed 1 --set ${SAR_CLI_OUT}/nosuch.yaml --out ${SAR_CLI_OUT}/gen.yaml)
sar_cli_test(WorldGenerateChecksItsOutPath 2 "^error: --out: cannot write /proc/x.yaml"
             world generate --seed 1 --out /proc/x.yaml)
sar_cli_test(UnknownWorldCommandNamesTheKnownOnes 2 "^error: unknown world 'bogus' \\(expected one of: generate\\)"
             world bogus)
add_test(NAME Cli.WorldGenerateIsDeterministicAndNeverClobbers
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/world_generate.sh $<TARGET_FILE:sar> ${SAR_CLI_OUT}/world)

# sar gui: flag errors and the missing display are one "error: ..." line and exit 2.
function(sar_gui_cli_test name rc pattern)
  add_test(NAME Cli.${name} COMMAND ${SAR_EXPECT} ${rc} "${pattern}" env -u DISPLAY $<TARGET_FILE:sar> gui ${ARGN})
endfunction()
sar_gui_cli_test(GuiWithoutADisplayIsAnError 2 "^error: no display: DISPLAY is not set")
sar_gui_cli_test(GuiStepsNeedHeadless 2 "^error: --steps: only applies with --headless" --steps 5)
sar_gui_cli_test(GuiHeadlessNeedsAScreenshot 2 "^error: --headless: needs --screenshot" --headless --steps 5)
sar_gui_cli_test(GuiUnknownModeIsAnError 2 "^error: --mode: fly not in" --mode fly)
sar_gui_cli_test(GuiUnknownFlagIsAnError 2 "^error: .*--bogus" --bogus)
sar_gui_cli_test(GuiBadSpeedIsAnError 2 "^error: --speed: " --speed 3)
sar_gui_cli_test(GuiFramesNeedHeadless 2 "^error: --frames: only applies with --headless" --frames 10)
sar_gui_cli_test(GuiQuitAfterIsForTheWindow 2 "^error: --quit-after: only applies to the window" --headless --steps 1 --screenshot x.png --quit-after 5)
sar_gui_cli_test(GuiFrameSyncIsForTheWindow 2 "^error: --frame-sync: only applies to the window" --headless --steps 1 --screenshot x.png --frame-sync)
sar_gui_cli_test(GuiHeadlessRejectsAGarbageCheckpoint 2 "^error: .*garbage.ckpt: not a sar checkpoint"
                 --headless --screenshot ${SAR_CLI_OUT}/gui.png --sensors geometric
                 --load ${CMAKE_CURRENT_SOURCE_DIR}/cli/garbage.ckpt)
sar_gui_cli_test(GuiHeadlessWritesAPng 0 "wrote .*gui.png \\(960x600\\) after 2 steps"
                 --headless --steps 2 --sensors geometric --width 960 --height 600
                 --screenshot ${SAR_CLI_OUT}/gui.png)
sar_gui_cli_test(GuiHeadlessFrontierMode 0 "wrote .*gui_frontier.png \\(1280x800\\) after 30 steps"
                 --headless --mode frontier --steps 30 --sensors geometric
                 --screenshot ${SAR_CLI_OUT}/gui_frontier.png)

# The windowed GUI on Xvfb, driven by real X input (xdotool); skipped only without Xvfb/xdotool.
add_test(NAME Gui.WindowedInputUnderXvfb
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/xvfb_input.sh $<TARGET_FILE:sar> ${PROJECT_BINARY_DIR}/test-output/gui-xvfb)
set_tests_properties(Gui.WindowedInputUnderXvfb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240)

# Benchmarks (Google Benchmark) of the hot pieces and of whole steps; `sar bench` gives the
# per-stage breakdown. CTest only runs them briefly so they cannot rot: no timing is asserted.
set(SAR_BENCH_SOURCES
    bench/learning_bench.cpp
    bench/mapping_bench.cpp
    bench/sensors_bench.cpp
    bench/sim_bench.cpp
    bench/step_bench.cpp
)
add_executable(sar_bench ${SAR_BENCH_SOURCES})
target_link_libraries(sar_bench PRIVATE sar_test_support sar::render benchmark::benchmark_main)
sar_warnings(sar_bench)
set_target_properties(sar_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
add_test(NAME Bench.EveryBenchmarkRuns COMMAND sar_bench --benchmark_min_time=0.01)
set_tests_properties(Bench.EveryBenchmarkRuns PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2")

# Every test added here (not the discovered gtests, labelled above) is quick unless listed slow.
get_property(sar_tests DIRECTORY PROPERTY TESTS)
foreach(t IN LISTS sar_tests)
  if(t IN_LIST SAR_SLOW_TESTS)
    set_property(TEST ${t} APPEND PROPERTY LABELS slow)
  else()
    set_property(TEST ${t} APPEND PROPERTY LABELS quick)
  endif()
endforeach()
foreach(t IN LISTS SAR_SLOW_TESTS)
  if(NOT t IN_LIST sar_tests)
    message(FATAL_ERROR "SAR_SLOW_TESTS names ${t}, which is no test")
  endif()
endforeach()
