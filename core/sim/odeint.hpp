// The one place Boost.Odeint is included, so every file uses the same state type and algebra.
// Only the steppers the simulator uses (classical RK4, Dormand-Prince 5(4) under step-size
// control): the whole <boost/numeric/odeint.hpp> is several times larger to parse.
#pragma once

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "core/sim/ode_state.hpp"
