// One step's learning: QLearner::update, the online update plus learning.replay replayed ones.
#include <random>

#include <benchmark/benchmark.h>

#include "engine/config/config.h"
#include "engine/learning/q_learner.h"

namespace sar::bench {
namespace {

void BM_QLearnerUpdate(benchmark::State& state) {
  LearningConfig config;
  config.replay = static_cast<int>(state.range(0));
  learning::QLearner q(config, 1);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::VectorXd> states(64, Eigen::VectorXd(state_inputs(config)));
  for (auto& s : states)
    for (Eigen::Index k = 0; k < s.size(); ++k) s[k] = u(rng);
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& s = states[i % states.size()];
    const Eigen::VectorXd& next = states[(i + 1) % states.size()];
    benchmark::DoNotOptimize(q.update(s, static_cast<int>(i % 7), 0.1, next, std::nullopt));
    ++i;
  }
}
// 8 is the paper.yaml default (learning.replay), 0 the paper's online-only update.
BENCHMARK(BM_QLearnerUpdate)->Arg(0)->Arg(8)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sar::bench
