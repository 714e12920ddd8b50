# sar_engine: simulation, sensing, mapping, learning. No OpenGL, EGL, GLFW or ImGui (enforced).
# Sources are listed; a .cpp file no target builds stops the configuration (SarTargets.cmake).
set(SAR_ENGINE_SOURCES
    agents/frontier_policy.cpp
    agents/goal_driver.cpp
    agents/rl_policy.cpp
    agents/searcher_policy.cpp
    agents/tabular_policy.cpp
    config/config_fields.cpp
    config/config_hash.cpp
    config/config_loader.cpp
    core/atomic_file.cpp
    core/bounded_read.cpp
    core/csv.cpp
    core/resource_limits.cpp
    core/stage_clock.cpp
    core/unfinished_outputs.cpp
    core/yaml_reader.cpp
    experiment/agent_checkpoint.cpp
    experiment/agent_factory.cpp
    experiment/episode_runner.cpp
    experiment/episode_snapshot.cpp
    experiment/evaluation_episode.cpp
    experiment/experiment_spec.cpp
    experiment/frontier_cue.cpp
    experiment/paper_protocol.cpp
    experiment/reward_model.cpp
    experiment/run_footprint.cpp
    experiment/run_statistics.cpp
    experiment/state_encoder.cpp
    experiment/step_csv.cpp
    experiment/step_sensing.cpp
    experiment/training_run.cpp
    experiment/victim_tally.cpp
    learning/boltzmann.cpp
    learning/checkpoint.cpp
    learning/crc32.cpp
    learning/goal_learner.cpp
    learning/mlp.cpp
    learning/q_learner.cpp
    learning/replay_buffer.cpp
    learning/tabular_q.cpp
    mapping/costmap.cpp
    mapping/exploration_grid.cpp
    mapping/exploration_tracker.cpp
    mapping/frontier.cpp
    mapping/ground_truth.cpp
    mapping/path_planner.cpp
    sensors/camera_effects.cpp
    sensors/camera_model.cpp
    sensors/detection_faults.cpp
    sensors/detection_rates.cpp
    sensors/geometric_sensors.cpp
    sensors/kinect_noise.cpp
    sensors/laser_scan.cpp
    sensors/rendered_sensors.cpp
    sensors/tag_detector.cpp
    sensors/tag_pose.cpp
    sensors/tag_regions.cpp
    sensors/tag_visibility.cpp
    sim/action.cpp
    sim/contact_geometry.cpp
    sim/drive_force.cpp
    sim/obstacle_contact.cpp
    sim/robot.cpp
    world/ray_cast.cpp
    world/tag_bitmap.cpp
    world/world.cpp
    world/world_generator.cpp
    world/world_loader.cpp
)

# The Simbody sources (compiled as C++17, SarTargets.cmake): those under sim/.
set(SAR_SIMBODY_SOURCES ${SAR_ENGINE_SOURCES})
list(FILTER SAR_SIMBODY_SOURCES INCLUDE REGEX "^sim/")
sar_simbody_sources(${SAR_SIMBODY_SOURCES})

add_library(sar_engine STATIC ${SAR_ENGINE_SOURCES})
add_library(sar::engine ALIAS sar_engine)
target_include_directories(sar_engine PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sar_engine
  PUBLIC Eigen3::Eigen
  PRIVATE SimTKsimbody SimTKmath SimTKcommon apriltag::apriltag apriltag::apriltag-utils
          yaml-cpp opencv_core opencv_imgproc ZLIB::ZLIB Threads::Threads)
target_compile_definitions(sar_engine PUBLIC SAR_SOURCE_DIR="${SAR_SOURCE_DIR}")
sar_warnings(sar_engine)
sar_no_ndebug(sar_engine)
sar_forbid_graphics_headers(sar_engine)
