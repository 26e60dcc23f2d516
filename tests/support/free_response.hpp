// The unforced motion of a plant (u = 0, d = 0) by the simulator's RK4 at 1e-4 s, and its total
// energy along the log: what energy-conservation and dissipation tests need.
#pragma once

#include <vector>

#include "core/model/plant.hpp"
#include "core/sim/ode_state.hpp"

namespace ctrlbench::test {

/// Total energy dq^T M dq / 2 + P(q) at every logged sample of the free response from x0 =
/// [q0; dq0], logged every 10 ms over `horizon` seconds. Fails the test if the run diverges.
std::vector<double> free_response_energy(const Plant& plant, const OdeState& x0, double horizon);

}  // namespace ctrlbench::test
