// The nominal inverse dynamics the model-based laws call (controllers/nominal_dynamics.hpp),
// tau = M0 a + C0(q,dq) v + G0 and tau = M0 a + C0 dq + G0: by the model's one-pass direct
// methods (the recursive arms) and by its separate terms (KDL's arms, which have no one-pass
// reference-velocity method), against M a + C v + G formed here from the model's own terms, on
// every shipped arm, with a, v and dq all different so that no argument can stand for another.
#include <catch2/catch.hpp>

#include <random>

#include "controllers/nominal_dynamics.hpp"
#include "support/model_terms.hpp"
#include "support/shipped_arms.hpp"

using namespace ctrlbench;

TEST_CASE("nominal dynamics: M a + C v + G and the inverse dynamics, by direct methods or terms",
          "[nominal][arms]") {
  for (const auto& arm : test::shipped_arms()) {
    for (const char* dynamics : {"recursive", "kdl"}) {
      INFO(arm.name << ", " << dynamics);
      const auto model = test::urdf_model(arm, {{"dynamics", dynamics}});
      const Eigen::Index n = model->dof();
      NominalDynamics nominal;
      nominal.configure(*model);
      const NominalDynamics copy = nominal;  // a controller's clone holds a copy
      std::mt19937 rng(31);
      for (unsigned k = 0; k < 10; ++k) {
        const Vector q = test::random_configuration(arm, 40 + k);
        const Vector dq = test::uniform_vector(rng, n, 1.5), v = test::uniform_vector(rng, n, 1.5),
                     a = test::uniform_vector(rng, n, 5.0);
        Vector c(n), g(n);
        model->coriolis_product(q, dq, v, c);
        model->gravity(q, g);
        const Vector expected = test::mass_matrix_at(*model, q) * a + c + g;
        const double scale = 1.0 + expected.cwiseAbs().maxCoeff();
        Vector tau(n);
        nominal.inverse_dynamics_with_reference_velocity(q, dq, a, v, tau);
        CHECK((tau - expected).cwiseAbs().maxCoeff() < 1e-10 * scale);
        copy.inverse_dynamics_with_reference_velocity(q, dq, a, v, tau);
        CHECK((tau - expected).cwiseAbs().maxCoeff() < 1e-10 * scale);

        model->coriolis_product(q, dq, dq, c);
        const Vector expected_id = test::mass_matrix_at(*model, q) * a + c + g;
        nominal.inverse_dynamics(q, dq, a, tau);
        CHECK((tau - expected_id).cwiseAbs().maxCoeff() <
              1e-10 * (1.0 + expected_id.cwiseAbs().maxCoeff()));
      }
    }
  }
}
