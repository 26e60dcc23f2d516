// The terms of a rigid-body model as values, for tests that compare them: the model's
// interface writes into caller-sized buffers (it runs inside the right-hand side), a test wants
// the matrix.
#pragma once

#include <algorithm>

#include "core/model/rigid_body_model.hpp"

namespace ctrlbench::test {

/// M(q), dof x dof.
Matrix mass_matrix_at(const RigidBodyModel& model, const Vector& q);

/// The largest |a - b| relative to the largest |b|, or absolute where |b| stays under 1: how
/// far one implementation's term is from a reference's.
template <typename A, typename B>
double relative_gap(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace ctrlbench::test
