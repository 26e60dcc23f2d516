// The terms of a rigid-body model as values, for tests that compare them: the model's
// interface writes into caller-sized buffers (it runs inside the right-hand side), a test wants
// the matrix.
#pragma once

#include "core/model/rigid_body_model.hpp"

namespace ctrlbench::test {

/// M(q), dof x dof.
Matrix mass_matrix_at(const RigidBodyModel& model, const Vector& q);

}  // namespace ctrlbench::test
