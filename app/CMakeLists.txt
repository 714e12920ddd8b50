# The `sar` executable: CLI subcommands (app/cli) and, later, the ImGui trainer (app/gui).
file(GLOB_RECURSE SAR_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

add_executable(sar ${SAR_APP_SOURCES})
target_link_libraries(sar PRIVATE sar::render sar::engine CLI11::CLI11 nlohmann_json::nlohmann_json)
sar_warnings(sar)
set_target_properties(sar PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
