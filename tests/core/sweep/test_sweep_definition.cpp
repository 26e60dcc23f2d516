// Sweep expansion: parameter paths, the random streams against SplitMix64's published outputs
// and the distributions' moments, ids, seeds, and what each axis sets in a run.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <set>

#include "core/error.hpp"
#include "core/suite/suite.hpp"
#include "core/sweep/parameter_path.hpp"
#include "core/sweep/random_stream.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

TEST_CASE("parameter path: members and elements, found and set", "[sweep]") {
  const auto path = ParameterPath::parse("initial_state.q[1]", "grid[0]");
  REQUIRE(path.steps().size() == 3);
  Json run = {{"initial_state", {{"q", {0.5, 0.7}}}}};
  REQUIRE(path.find(run) != nullptr);
  CHECK(*path.find(run) == 0.7);
  path.assign(run, 2.5, Json(), "grid[0]");
  CHECK(run["initial_state"]["q"] == Json({0.5, 2.5}));

  // A member that is not there is created; an array the run gives as one number is taken from
  // the resolved run first.
  Json sparse = {{"initial_state", {{"q", 1.0}}}};
  const Json resolved = {{"initial_state", {{"q", {1.0, 1.0}}}}};
  path.assign(sparse, -3.0, resolved, "random.axes[0]");
  CHECK(sparse["initial_state"]["q"] == Json({1.0, -3.0}));
  ParameterPath::parse("controller.params.kappa", "p").assign(sparse, 0.6, Json(), "p");
  CHECK(sparse["controller"]["params"]["kappa"] == 0.6);

  CHECK(ParameterPath::parse("plant.true.m9", "p").find(run) == nullptr);
  CHECK_THROWS_WITH(
      ParameterPath::parse("a..b", "sweeps[0].grid[1]"),
      Catch::Contains("sweeps[0].grid[1]") && Catch::Contains("not a parameter path"));
  CHECK_THROWS_AS(ParameterPath::parse("q[x]", "p"), InputError);
  CHECK_THROWS_AS(ParameterPath::parse("", "p"), InputError);
  CHECK_THROWS_WITH(path.assign(run = Json{{"initial_state", {{"q", {1.0}}}}}, 1.0, Json(), "p"),
                    Catch::Contains("no element [1]"));
}

TEST_CASE("random stream: SplitMix64's reference outputs", "[sweep][random]") {
  // The first outputs of SplitMix64 from seed 0 and from seed 1234567, as given by the
  // reference implementation (Vigna, prng.di.unimi.it/splitmix64.c).
  RandomStream zero(0);
  CHECK(zero.next() == 0xe220a8397b1dcdafULL);
  CHECK(zero.next() == 0x6e789e6aa1b965f4ULL);
  CHECK(zero.next() == 0x06c45d188009454fULL);
  RandomStream other(1234567);
  CHECK(other.next() == 6457827717110365317ULL);
  CHECK(other.next() == 3203168211198807973ULL);
}

TEST_CASE("random stream: moments of uniform, normal and log-uniform draws", "[sweep][random]") {
  constexpr int kDraws = 200000;
  const double n = kDraws;
  RandomStream stream(42);
  double sum = 0, squares = 0, normal_sum = 0, normal_squares = 0, within_one = 0, log_sum = 0,
         log_squares = 0;
  double lowest = 1e9, highest = -1e9;
  for (int k = 0; k < kDraws; ++k) {
    const double u = stream.uniform(-2.0, 2.0);
    lowest = std::min(lowest, u);
    highest = std::max(highest, u);
    sum += u;
    squares += u * u;
    const double z = stream.normal(1.0, 2.0);
    normal_sum += z;
    normal_squares += (z - 1.0) * (z - 1.0);
    within_one += std::abs(z - 1.0) < 2.0 ? 1.0 : 0.0;
    const double l = std::log(stream.log_uniform(0.1, 10.0));
    log_sum += l;
    log_squares += l * l;
  }
  // Tolerances: 5 standard errors of each estimate.
  CHECK(lowest >= -2.0);
  CHECK(highest < 2.0);
  CHECK(std::abs(sum / n) < 5.0 * std::sqrt(16.0 / 12.0 / n));
  CHECK(squares / n == Approx(16.0 / 12.0).margin(5.0 * std::sqrt(16.0 * 16.0 / 180.0 / n)));
  CHECK(std::abs(normal_sum / n - 1.0) < 5.0 * 2.0 / std::sqrt(n));
  CHECK(normal_squares / n == Approx(4.0).margin(5.0 * 4.0 * std::sqrt(2.0 / n)));
  CHECK(within_one / n == Approx(std::erf(1.0 / std::numbers::sqrt2)).margin(0.005));
  const double log_range = std::log(100.0);
  CHECK(std::abs(log_sum / n) < 5.0 * log_range / std::sqrt(12.0 * n));
  CHECK(log_squares / n == Approx(log_range * log_range / 12.0).margin(0.02));
}

TEST_CASE("sweep: runs, ids and common random numbers", "[sweep]") {
  const Suite suite = load_suite(test::data_path("sweep_small.json"));
  REQUIRE(suite.runs.size() == 41);  // one plain run, 2 controllers x 20 samples
  REQUIRE(suite.sweeps.size() == 1);
  CHECK(suite.sweeps[0].run_count() == 40);
  CHECK(suite.runs[0].id == "plain");
  CHECK(suite.runs[0].sweep.is_null());
  CHECK(suite.runs[1].id == "mc.aptbc.s00");
  CHECK(suite.runs[21].id == "mc.pd.s00");
  CHECK(suite.runs[40].id == "mc.pd.s19");
  std::set<std::string> q_values;
  for (std::size_t k = 0; k < 20; ++k) {
    const RunSpec& aptbc = suite.runs[1 + k];
    const RunSpec& pd = suite.runs[21 + k];
    INFO(aptbc.id);
    CHECK(aptbc.controller.type == "aptbc");
    CHECK(pd.controller.type == "pd");
    CHECK(aptbc.write_timeseries == false);
    // The seed of sample k, the same for both controllers: they meet the same cases.
    CHECK(aptbc.sweep.at("seed").get<std::uint64_t>() == sample_seed(7, k));
    CHECK(pd.sweep.at("seed") == aptbc.sweep.at("seed"));
    CHECK(pd.q0 == aptbc.q0);
    CHECK(pd.plant.truth == aptbc.plant.truth);
    // The draws, from the axis's own stream: q = qd(0) + U(-1, 1) per joint, m1 = 1.5 U(0.8, 1.2).
    RandomStream q_stream = RandomStream::for_axis(sample_seed(7, k), "initial_state.q");
    const double q1 = 0.2 + q_stream.uniform(-1.0, 1.0);
    const double q2 = 2.0 + q_stream.uniform(-1.0, 1.0);
    CHECK(aptbc.q0[0] == q1);
    CHECK(aptbc.q0[1] == q2);
    RandomStream m_stream = RandomStream::for_axis(sample_seed(7, k), "plant.true.m1");
    CHECK(aptbc.plant.truth.at("m1").get<double>() == 1.5 * m_stream.uniform(0.8, 1.2));
    CHECK(aptbc.plant.truth.at("m2").get<double>() == 0.5);
    CHECK(aptbc.plant.nominal.at("m1").get<double>() == 1.5);
    CHECK(aptbc.sweep.at("values").at("plant.true.m1") == aptbc.plant.truth.at("m1"));
    q_values.insert(std::to_string(q1));
  }
  CHECK(q_values.size() == 20);  // twenty different cases
  CHECK(suite.run_hash.size() == 64);
}

namespace {

Json small_sweep(const Json& random_axes) {
  return {{"defaults",
           {{"controller", {{"type", "pd"}}},
            {"initial_state", {{"q", {1.0, 1.0}}}},
            {"horizon", 1.0},
            {"log_period", 0.01},
            {"integrator", {{"dt", 0.001}}}}},
          {"sweeps",
           {{{"id", "s"},
             {"grid", {{"controller.params.kp", {50, 100}}}},
             {"random", {{"count", 3}, {"seed", 11}, {"axes", random_axes}}}}}}};
}

}  // namespace

TEST_CASE("sweep: an added axis leaves the other axes' draws, and object grids", "[sweep]") {
  const Json q_axis = {{"path", "initial_state.q"},
                       {"distribution", "normal"},
                       {"mean", 0.0},
                       {"std", 0.1},
                       {"apply", "add"}};
  const Json seed_axis = {{"path", "disturbance.params.seed"}, {"distribution", "seed"}};
  const Suite one = parse_suite(small_sweep(Json::array({q_axis})), "one.json");
  Json both = small_sweep(Json::array({seed_axis, q_axis}));
  both["defaults"]["disturbance"] = {{"type", "band-limited-noise"}};
  const Suite two = parse_suite(both, "two.json");
  REQUIRE(one.runs.size() == 6);
  REQUIRE(two.runs.size() == 6);
  CHECK(one.runs[0].id == "s.50.s0");
  CHECK(one.runs[3].id == "s.100.s0");
  for (std::size_t i = 0; i < 6; ++i) {
    CHECK(one.runs[i].q0 == two.runs[i].q0);
    CHECK(one.runs[i].controller.params.at("kp") ==
          Json({i < 3 ? 50.0 : 100.0, i < 3 ? 50.0 : 100.0}));
  }
  CHECK(two.runs[0].disturbance.params.at("seed") != two.runs[1].disturbance.params.at("seed"));
  CHECK(one.run_hash != two.run_hash);
}

TEST_CASE("sweep: errors name the sweep's JSON path", "[sweep][errors]") {
  const auto error_of = [](const Json& document) {
    try {
      parse_suite(document, "bad.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Json bad_distribution = small_sweep(
      Json::array({{{"path", "initial_state.q"}, {"distribution", "gauss"}, {"mean", 0}}}));
  CHECK_THAT(error_of(bad_distribution),
             Catch::Contains("sweeps[0].random.axes[0].distribution") && Catch::Contains("normal"));
  Json reversed = small_sweep(Json::array(
      {{{"path", "plant.true.m1"}, {"distribution", "uniform"}, {"low", 2}, {"high", 1}}}));
  CHECK_THAT(error_of(reversed), Catch::Contains("sweeps[0].random.axes[0].high"));
  Json negative_mass = small_sweep(Json::array(
      {{{"path", "plant.true.m1"}, {"distribution", "uniform"}, {"low", -2}, {"high", -1}}}));
  CHECK_THAT(error_of(negative_mass), Catch::Contains("m1") && Catch::Contains("(run s.50.s0)"));
  Json same_labels = small_sweep(Json::array(
      {{{"path", "plant.true.m1"}, {"distribution", "uniform"}, {"low", 1}, {"high", 2}}}));
  same_labels["sweeps"][0]["grid"] = {{"controller", {{{"type", "pd"}}, {{"type", "pd"}}}}};
  CHECK_THAT(error_of(same_labels), Catch::Contains("give the axis \"labels\""));
  Json no_axes = small_sweep(Json::array());
  CHECK_THAT(error_of(no_axes), Catch::Contains("sweeps[0].random.axes"));
  Json empty_values = small_sweep(Json::array(
      {{{"path", "plant.true.m1"}, {"distribution", "uniform"}, {"low", 1}, {"high", 2}}}));
  empty_values["sweeps"][0]["grid"] = {{"controller.params.kp", Json::array()}};
  CHECK_THAT(error_of(empty_values), Catch::Contains("non-empty array"));
}
