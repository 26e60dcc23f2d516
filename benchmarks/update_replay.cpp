// ctrlbench_update_replay CONTROLLER [ARM] [COUNT]: COUNT control updates of CONTROLLER over a
// recorded run on ARM (TwoLink, Planar3, Puma560, Panda; control_replay.hpp), in one function that
// callgrind can isolate, so instructions per update are counted without load noise:
//   benchmarks/instructions_per_update.sh aptbc
#include <cstdio>
#include <cstdlib>
#include <string>

#include "control_replay.hpp"

namespace ctrlbench::bench {

// Not inlined: callgrind collects inside this function only (--toggle-collect).
[[gnu::noinline]] void replay_updates(ReplayedController& c, const ControlReplay& replay,
                                      long count) {
  std::size_t k = 0;
  for (long i = 0; i < count; ++i) {
    c.update(k);
    k = k + 1 == replay.size() ? 0 : k + 1;
  }
}

}  // namespace ctrlbench::bench

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CONTROLLER [ARM] [COUNT]\n", argv[0]);
    return 2;
  }
  const std::string name = argv[1];
  const std::string arm = argc > 2 ? argv[2] : "TwoLink";
  const long count = argc > 3 ? std::atol(argv[3]) : 10000;
  try {
    const auto& replay = ctrlbench::bench::ControlReplay::of(arm);
    ctrlbench::bench::ReplayedController controller(replay, name);
    ctrlbench::bench::replay_updates(controller, replay, count);
    std::printf("%s %s %ld updates, torque[0] = %.17g\n", name.c_str(), arm.c_str(), count,
                controller.torque()[0]);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  }
  return 0;
}
