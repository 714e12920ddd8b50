# The application: app/report (figures), app/common (what the CLI and the GUI share), app/gui
# (the Dear ImGui trainer) as libraries, and the `sar` executable (app/main.cpp and the CLI
# subcommands of app/cli). cmake/check_layering.cmake holds who may include whom.

# sar_report: CPU figures (line plots with quartile bands) written as PNG by sar_image; no GL
# (its headers are refused and a test checks the binary links none), no window.
# Text comes from stb_truetype (header-only use of Debian's libstb-dev) and DejaVu Sans.
set(SAR_REPORT_SOURCES
    report/axis_ticks.cpp
    report/canvas.cpp
    report/costmap_image.cpp
    report/font.cpp
    report/line_plot.cpp
)
find_path(SAR_STB_INCLUDE_DIR stb/stb_truetype.h REQUIRED)
add_library(sar_report STATIC ${SAR_REPORT_SOURCES})
add_library(sar::report ALIAS sar_report)
target_include_directories(sar_report SYSTEM PRIVATE "${SAR_STB_INCLUDE_DIR}")
target_link_libraries(sar_report PUBLIC sar::engine sar::image)
sar_warnings(sar_report)
sar_forbid_graphics_headers(sar_report)

# sar_app_common: the scene (world + config) a run loads, its sensor stack and the headless
# render session, and the checks of a run's outputs.
set(SAR_APP_COMMON_SOURCES
    common/render_session.cpp
    common/scene.cpp
    common/sensor_stack.cpp
)
add_library(sar_app_common STATIC ${SAR_APP_COMMON_SOURCES})
add_library(sar::app_common ALIAS sar_app_common)
target_link_libraries(sar_app_common PUBLIC sar::render sar::image sar::engine)
sar_warnings(sar_app_common)

# sar_gui: the trainer — its simulation worker, command queue, snapshots, panels and the two
# hosts (a GLFW window, a headless EGL framebuffer). Debian's libimgui-dev ships the core and its
# GLFW / OpenGL3 backends in one static library; the OpenGL3 backend loads libGL.so.1 itself at
# run time (docs/architecture.md §14).
set(SAR_GUI_SOURCES
    gui/agent_set.cpp
    gui/app.cpp
    gui/command.cpp
    gui/controls_panel.cpp
    gui/costmap_panel.cpp
    gui/detections_panel.cpp
    gui/exploration_panel.cpp
    gui/frame_profile.cpp
    gui/headless_host.cpp
    gui/kinect_panel.cpp
    gui/layout.cpp
    gui/line_plot.cpp
    gui/modes.cpp
    gui/plots_panel.cpp
    gui/qvalues_panel.cpp
    gui/scan_panel.cpp
    gui/sim_worker.cpp
    gui/simulation.cpp
    gui/simulation_settings.cpp
    gui/status_bar.cpp
    gui/step_history.cpp
    gui/ui_target.cpp
    gui/view3d_panel.cpp
    gui/window_host.cpp
)
add_library(sar_gui STATIC ${SAR_GUI_SOURCES})
add_library(sar::gui ALIAS sar_gui)
target_link_libraries(sar_gui PUBLIC sar::app_common PkgConfig::IMGUI glfw OpenGL::OpenGL
                                     Threads::Threads ${CMAKE_DL_LIBS})
sar_warnings(sar_gui)

set(SAR_CLI_SOURCES
    cli/bench_command.cpp
    cli/bench_run.cpp
    cli/calibrate_command.cpp
    cli/calibrate_physics.cpp
    cli/cli.cpp
    cli/common.cpp
    cli/demo_command.cpp
    cli/drive_command.cpp
    cli/eval_command.cpp
    cli/experiment_command.cpp
    cli/generalise_command.cpp
    cli/gui_command.cpp
    cli/interrupt.cpp
    cli/json_output.cpp
    cli/mpi_link.cpp
    cli/noise_command.cpp
    cli/progress.cpp
    cli/render_command.cpp
    cli/sense_command.cpp
    cli/spec_command.cpp
    cli/sweep.cpp
    cli/train_command.cpp
    cli/worker_pool.cpp
    cli/world_command.cpp
)
add_executable(sar "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp" ${SAR_CLI_SOURCES})
target_link_libraries(sar PRIVATE sar::gui sar::report sar::app_common CLI11::CLI11
                                  nlohmann_json::nlohmann_json)
sar_warnings(sar)
if(SAR_WITH_MPI)
  target_link_libraries(sar PRIVATE MPI::MPI_C)
  # The C API only: Open MPI's mpi.h pulls in its deprecated C++ bindings otherwise.
  target_compile_definitions(sar PRIVATE SAR_HAVE_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
# `sar bench` reports the build it measured.
target_compile_definitions(sar PRIVATE SAR_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set_target_properties(sar PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
