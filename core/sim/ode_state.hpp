// The state vector the simulator integrates: a std::vector<double> with odeint's default range
// algebra, so no Eigen operators are injected into odeint; views into it are Eigen::Map. Kept
// apart from core/sim/odeint.hpp so that headers naming the state do not pull in Boost.Odeint.
#pragma once

#include <vector>

namespace ctrlbench {

using OdeState = std::vector<double>;

}  // namespace ctrlbench
