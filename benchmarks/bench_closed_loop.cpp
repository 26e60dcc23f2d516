// The closed loop: one right-hand-side evaluation, one RK4 step, one full 10 s paper run in
// continuous and in sampled-data mode, and the whole six-run paper suite.
#include <benchmark/benchmark.h>

#include <functional>

#include "core/execute/parallel_runs.hpp"
#include "core/sim/odeint.hpp"
#include "core/sim/simulator.hpp"
#include "paper_fixture.hpp"

namespace {

using namespace ctrlbench;

const bench::PaperFixture& fixture() {
  static const bench::PaperFixture f;
  return f;
}

/// The closed loop and its buffers, built once so that the allocation-counting pass of the memory
/// manager sees only the timed body.
struct Loop {
  const bench::PaperFixture& f = fixture();
  ClosedLoopSystem system{*f.plant, *f.controller, *f.reference, *f.disturbance};
  std::vector<OdeState> states;
  OdeState dxdt = OdeState(system.state_size());
  OdeState x0 = f.state_at(0);
  OdeState x = x0;
  boost::numeric::odeint::runge_kutta4<OdeState> stepper;

  Loop() {
    for (std::size_t k = 0; k < f.recorded.log->size(); k += 7) states.push_back(f.state_at(k));
    stepper.do_step(std::ref(system), x, 0.0, 1e-4);  // sizes odeint's stage buffers
    x = x0;
  }
};

Loop& loop() {
  static Loop l;
  return l;
}

void BM_Rhs_Aptbc_TwoLink(benchmark::State& state) {
  Loop& l = loop();
  auto& system = l.system;
  const auto& states = l.states;
  auto& dxdt = l.dxdt;
  std::size_t k = 0;
  for (auto _ : state) {
    system(states[k], dxdt, 1e-3 * static_cast<double>(k));
    benchmark::DoNotOptimize(dxdt.data());
    benchmark::ClobberMemory();
    k = k + 1 == states.size() ? 0 : k + 1;
  }
}
BENCHMARK(BM_Rhs_Aptbc_TwoLink);

void BM_Rk4Step_Aptbc_TwoLink(benchmark::State& state) {
  Loop& l = loop();
  auto& x = l.x;
  double t = 0.0;
  for (auto _ : state) {
    l.stepper.do_step(std::ref(l.system), x, t, 1e-4);
    t += 1e-4;
    if (t > 10.0) {  // restart from the recorded initial state: stays on the paper's trajectory
      std::copy(l.x0.begin(), l.x0.end(), x.begin());
      t = 0.0;
    }
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_Rk4Step_Aptbc_TwoLink);

void run_paper(benchmark::State& state, const std::string& suite_name) {
  const bench::PaperFixture f(suite_name);
  for (auto _ : state) {
    const RunResult r = execute_run(*f.spec);
    if (r.status != RunStatus::kOk) state.SkipWithError("run did not finish");
    benchmark::DoNotOptimize(r.metrics);
  }
}

void BM_PaperRun_Continuous_10s(benchmark::State& state) { run_paper(state, "paper"); }
BENCHMARK(BM_PaperRun_Continuous_10s)->Unit(benchmark::kMillisecond);

void BM_PaperRun_Sampled1kHz_10s(benchmark::State& state) { run_paper(state, "paper-sampled"); }
BENCHMARK(BM_PaperRun_Sampled1kHz_10s)->Unit(benchmark::kMillisecond);

/// The six runs of the paper suite on `jobs` threads (execute_runs, as `ctrlbench run --jobs`).
/// Wall-clock time: the CPU time of the calling thread says nothing about the workers.
void BM_PaperSuite_SixRuns(benchmark::State& state) {
  const auto& suite = fixture().suite;
  std::vector<const RunSpec*> specs;
  for (const auto& spec : suite.runs) specs.push_back(&spec);
  const auto jobs = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    const std::vector<RunResult> results = execute_runs(specs, jobs);
    benchmark::DoNotOptimize(results.data());
  }
  state.counters["runs_per_s"] = benchmark::Counter(
      static_cast<double>(specs.size()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PaperSuite_SixRuns)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
