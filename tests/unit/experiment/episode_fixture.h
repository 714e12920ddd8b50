#pragma once
/// An episode of one policy in the paper's room with geometric sensors, for the protocol tests.

#include <memory>
#include <string>

#include "engine/config/config.h"
#include "engine/experiment/agent_factory.h"
#include "engine/experiment/episode_runner.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/world/world_loader.h"
#include "tests/support/paper_room.h"

namespace sar::experiment::test {

/// The paper's room, loaded once.
using ::sar::test::paper_room;

/// The agent `policy` (built by name) acting in the paper's room; the runner is not reset yet.
struct Episode {
  explicit Episode(const std::string& policy, std::uint64_t seed = 1, const Config& c = {})
      : config(c),
        agent(make_agent(policy, paper_room(), config, seed, true)),
        sensors(paper_room(), sensors::CameraModel::from_config(config.kinect), config, seed),
        runner(paper_room(), config, sensors, *agent.policy, seed) {}

  Config config;  // the runner keeps a reference: it lives here
  Agent agent;
  sensors::GeometricSensors sensors;
  EpisodeRunner runner;
};

}  // namespace sar::experiment::test
