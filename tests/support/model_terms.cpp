#include "support/model_terms.hpp"

namespace ctrlbench::test {

Matrix mass_matrix_at(const RigidBodyModel& model, const Vector& q) {
  Matrix mass(model.dof(), model.dof());
  model.mass_matrix(q, mass);
  return mass;
}

}  // namespace ctrlbench::test
