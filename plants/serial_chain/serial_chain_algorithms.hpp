// The recursive algorithms over a SerialChain (Featherstone, "Rigid Body Dynamics Algorithms",
// 2008), with the chain length N a template parameter (Eigen::Dynamic for any length): the
// workspace's arrays are then fixed-size, and nothing allocates after the workspace is made.
//   rnea               tau = M(q) a + C(q,dq) dq + G(q) (+ armature a), one pass (Table 5.1)
//   rnea_with_reference_velocity
//                      tau = M(q) a + C(q,dq) u + G(q) for any u, C Christoffel-consistent, one
//                      pass (below); with a = 0 and no gravity, C(q,dq) u
//   crba               M(q), composite rigid bodies (Table 6.2)
//   aba                ddq = M(q)^-1 (tau - C dq - G), articulated bodies (Table 7.1)
//   potential_energy   P(q) = -sum_i m_i g . c_i
// The model is const; each caller owns a workspace (SerialChainWorkspace<N>).
//
// C(q,dq) u: the Coriolis force c(w) = C(q,w) w is the quadratic form that RNEA computes with
// velocity w, zero acceleration and no gravity. Its polar form B(dq, u) = [c(dq+u) - c(dq-u)]/4
// is the Christoffel C(q,dq) u (C_kj = sum_i Gamma_ijk dq_i, Gamma symmetric in i, j), for which
// dM/dt - 2C is skew-symmetric. Polarising each step of the pass gives it in one pass with two
// velocity chains v (from dq) and w (from u):
//   a_i = X_i a_(i-1) + (v_i x S_i u_i + w_i x S_i dq_i) / 2
//   f_i = I_i a_i + (v_i x* I_i w_i + w_i x* I_i v_i) / 2
// which is RNEA's pass for u = dq.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "core/math/vector_math.hpp"
#include "plants/serial_chain/serial_chain.hpp"

namespace ctrlbench {

/// One entry per joint: a fixed array for a fixed N, a vector sized once otherwise.
template <typename T, int N>
struct PerJointStorage {
  using type = std::array<T, static_cast<std::size_t>(N)>;
};
template <typename T>
struct PerJointStorage<T, Eigen::Dynamic> {
  using type = std::vector<T>;
};
template <typename T, int N>
using PerJoint = typename PerJointStorage<T, N>::type;

template <int N>
struct SerialChainWorkspace {
  using JointVector = Eigen::Matrix<double, N, 1>;

  explicit SerialChainWorkspace(Eigen::Index joints) : dof(joints) {
    if constexpr (N == Eigen::Dynamic) {
      const auto n = static_cast<std::size_t>(dof);
      for (auto* v : {&velocity, &other_velocity, &acceleration, &force, &bias, &projection,
                      &articulated_bias}) {
        v->resize(n);
      }
      transform.resize(n);
      articulated.resize(n);
      inverse_pivot.resize(n);
      pivot_force.resize(n);
      sines.resize(dof);
      cosines.resize(dof);
    }
  }

  Eigen::Index dof;
  PerJoint<spatial::Transform, N> transform;  ///< parent to joint i at the last q
  PerJoint<spatial::Vector6, N> velocity, other_velocity, acceleration, force;
  PerJoint<spatial::Vector6, N> bias;              ///< ABA's c_i
  PerJoint<spatial::Vector6, N> projection;        ///< ABA's U_i = I^A_i S_i
  PerJoint<spatial::Vector6, N> articulated_bias;  ///< ABA's p^A_i
  PerJoint<spatial::Matrix6, N> articulated;       ///< ABA's I^A_i (then I^a_i), CRBA's I^c_i
  PerJoint<double, N> inverse_pivot, pivot_force;  ///< ABA's 1 / D_i and u_i
  JointVector sines, cosines;
};

namespace serial_chain_detail {

/// X_i(q) of every joint: E = Rot_z(q_i)^T R_i^T (two rows of R_i^T combined), r fixed.
template <int N>
void update_transforms(const SerialChain& chain, SerialChainWorkspace<N>& ws, const double* q) {
  const Eigen::Index n = ws.dof;
  vector_math::sin_each(q, ws.sines.data(), n);
  vector_math::cos_each(q, ws.cosines.data(), n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const SerialChainJoint& joint = chain.joint(i);
    const spatial::Matrix3& p = joint.parent_rotation_transpose;
    const double s = ws.sines[i], c = ws.cosines[i];
    spatial::Matrix3& e = ws.transform[i].rotation;
    e.row(0) = c * p.row(0) + s * p.row(1);
    e.row(1) = c * p.row(1) - s * p.row(0);
    e.row(2) = p.row(2);
    ws.transform[i].translation = joint.parent_origin;
  }
}

/// m x (S u) with S = [e_z; 0]: [w x e_z u; v x e_z u] = u [w_y, -w_x, 0, v_y, -v_x, 0].
inline spatial::Vector6 cross_joint_motion(const spatial::Vector6& m, double rate) {
  spatial::Vector6 out;
  out << m[1] * rate, -m[0] * rate, 0.0, m[4] * rate, -m[3] * rate, 0.0;
  return out;
}

/// The backward pass shared by RNEA and the Coriolis product: tau_i = S_i^T f_i (the z moment),
/// the force carried to the parent.
template <int N>
void project_forces(SerialChainWorkspace<N>& ws, double* tau) {
  for (Eigen::Index i = ws.dof - 1; i >= 0; --i) {
    tau[i] = ws.force[i][2];
    if (i > 0) ws.force[i - 1] += ws.transform[i].force_to_parent(ws.force[i]);
  }
}

}  // namespace serial_chain_detail

/// tau = M(q) a + C(q,dq) dq + G(q) + armature a; with `with_gravity` false, G is left out.
template <int N>
CTRLBENCH_SPATIAL_FLATTEN void rnea(const SerialChain& chain, SerialChainWorkspace<N>& ws,
                                    const double* q, const double* dq, const double* a, double* tau,
                                    bool with_gravity = true) {
  serial_chain_detail::update_transforms(chain, ws, q);
  const spatial::Vector6 base = with_gravity ? chain.base_acceleration() : spatial::Vector6::Zero();
  for (Eigen::Index i = 0; i < ws.dof; ++i) {
    const SerialChainJoint& joint = chain.joint(i);
    const spatial::Transform& x = ws.transform[i];
    spatial::Vector6 v = i > 0 ? x.motion(ws.velocity[i - 1]) : spatial::Vector6::Zero();
    v[2] += dq[i];
    spatial::Vector6 acc = x.motion(i > 0 ? ws.acceleration[i - 1] : base);
    acc[2] += a[i];
    acc += serial_chain_detail::cross_joint_motion(v, dq[i]);
    ws.velocity[i] = v;
    ws.acceleration[i] = acc;
    ws.force[i] = joint.body * acc + spatial::cross_force(v, joint.body * v);
  }
  serial_chain_detail::project_forces(ws, tau);
  for (Eigen::Index i = 0; i < ws.dof; ++i) tau[i] += chain.joint(i).armature * a[i];
}

/// tau = M(q) a + C(q,dq) u + G(q) + armature a in one pass, C in the Christoffel form (see the
/// top of this file): the modified RNEA, for laws that multiply C by a reference velocity. With
/// a = 0 and `with_gravity` false it is C(q,dq) u alone.
template <int N>
CTRLBENCH_SPATIAL_FLATTEN void rnea_with_reference_velocity(const SerialChain& chain,
                                                            SerialChainWorkspace<N>& ws,
                                                            const double* q, const double* dq,
                                                            const double* u, const double* a,
                                                            double* tau, bool with_gravity = true) {
  serial_chain_detail::update_transforms(chain, ws, q);
  const spatial::Vector6 base = with_gravity ? chain.base_acceleration() : spatial::Vector6::Zero();
  for (Eigen::Index i = 0; i < ws.dof; ++i) {
    const SerialChainJoint& joint = chain.joint(i);
    const spatial::Transform& x = ws.transform[i];
    spatial::Vector6 v = spatial::Vector6::Zero(), w = spatial::Vector6::Zero();
    if (i > 0) {
      v = x.motion(ws.velocity[i - 1]);
      w = x.motion(ws.other_velocity[i - 1]);
    }
    v[2] += dq[i];
    w[2] += u[i];
    spatial::Vector6 acc = x.motion(i > 0 ? ws.acceleration[i - 1] : base);
    acc[2] += a[i];
    acc += 0.5 * (serial_chain_detail::cross_joint_motion(v, u[i]) +
                  serial_chain_detail::cross_joint_motion(w, dq[i]));
    ws.velocity[i] = v;
    ws.other_velocity[i] = w;
    ws.acceleration[i] = acc;
    ws.force[i] = joint.body * acc + 0.5 * (spatial::cross_force(v, joint.body * w) +
                                            spatial::cross_force(w, joint.body * v));
  }
  serial_chain_detail::project_forces(ws, tau);
  for (Eigen::Index i = 0; i < ws.dof; ++i) tau[i] += chain.joint(i).armature * a[i];
}

/// M(q) by composite rigid bodies, armature on the diagonal; `mass` is n x n.
template <int N, typename MassMatrix>
CTRLBENCH_SPATIAL_FLATTEN void crba(const SerialChain& chain, SerialChainWorkspace<N>& ws,
                                    const double* q, MassMatrix& mass) {
  serial_chain_detail::update_transforms(chain, ws, q);
  const Eigen::Index n = ws.dof;
  for (Eigen::Index i = 0; i < n; ++i) ws.articulated[i] = chain.joint(i).body_matrix;
  for (Eigen::Index i = n - 1; i > 0; --i) {  // I^c_(i-1) += X_i^T I^c_i X_i
    spatial::add_inertia_to_parent(ws.transform[i], ws.articulated[i], ws.articulated[i - 1]);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    spatial::Vector6 f = ws.articulated[i].col(2);  // I^c_i S_i
    mass(i, i) = f[2] + chain.joint(i).armature;
    for (Eigen::Index j = i; j > 0; --j) {
      f = ws.transform[j].force_to_parent(f);
      mass(i, j - 1) = f[2];
      mass(j - 1, i) = f[2];
    }
  }
}

/// ddq = M(q)^-1 (tau - C(q,dq) dq - G(q)) by articulated bodies, armature included.
template <int N>
CTRLBENCH_SPATIAL_FLATTEN void aba(const SerialChain& chain, SerialChainWorkspace<N>& ws,
                                   const double* q, const double* dq, const double* tau,
                                   double* ddq) {
  using spatial::Matrix6;
  using spatial::Vector6;
  serial_chain_detail::update_transforms(chain, ws, q);
  const Eigen::Index n = ws.dof;
  for (Eigen::Index i = 0; i < n; ++i) {  // velocities, bias accelerations, isolated inertias
    const SerialChainJoint& joint = chain.joint(i);
    Vector6 v = i > 0 ? ws.transform[i].motion(ws.velocity[i - 1]) : Vector6::Zero();
    v[2] += dq[i];
    ws.velocity[i] = v;
    ws.bias[i] = serial_chain_detail::cross_joint_motion(v, dq[i]);
    ws.articulated[i] = joint.body_matrix;
    ws.articulated_bias[i] = spatial::cross_force(v, joint.body * v);
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {             // articulated inertias, tip to root
    const Vector6 projection = ws.articulated[i].col(2);  // U_i = I^A_i S_i
    // 1 / D_i, formed here: the last pass then multiplies, and no division waits in its chain.
    const double inverse_pivot = 1.0 / (projection[2] + chain.joint(i).armature);
    const double pivot_force = tau[i] - ws.articulated_bias[i][2];
    ws.projection[i] = projection;
    ws.inverse_pivot[i] = inverse_pivot;
    ws.pivot_force[i] = pivot_force;
    if (i > 0) {
      // I^a = I^A - U U^T / D in place: pass 3 needs only U_i, D_i and u_i of this joint.
      const Vector6 scaled = projection * inverse_pivot;
      Matrix6& reduced = ws.articulated[i];
      reduced.noalias() -= scaled * projection.transpose();
      const Vector6 reduced_bias =
          ws.articulated_bias[i] + reduced * ws.bias[i] + scaled * pivot_force;
      spatial::add_inertia_to_parent(ws.transform[i], reduced, ws.articulated[i - 1]);
      ws.articulated_bias[i - 1] += ws.transform[i].force_to_parent(reduced_bias);
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {  // accelerations, root to tip
    Vector6 acc =
        ws.transform[i].motion(i > 0 ? ws.acceleration[i - 1] : chain.base_acceleration()) +
        ws.bias[i];
    ddq[i] = (ws.pivot_force[i] - ws.projection[i].dot(acc)) * ws.inverse_pivot[i];
    acc[2] += ddq[i];
    ws.acceleration[i] = acc;
  }
}

/// P(q) = -g . sum_i (m_i p_i + R_i h_i), p_i and R_i joint i's frame in the root frame.
template <int N>
CTRLBENCH_SPATIAL_FLATTEN double potential_energy(const SerialChain& chain,
                                                  SerialChainWorkspace<N>& ws, const double* q) {
  serial_chain_detail::update_transforms(chain, ws, q);
  spatial::Matrix3 rotation = spatial::Matrix3::Identity();
  spatial::Vector3 origin = spatial::Vector3::Zero();
  spatial::Vector3 moment = spatial::Vector3::Zero();
  for (Eigen::Index i = 0; i < ws.dof; ++i) {
    const spatial::Transform& x = ws.transform[i];
    origin += rotation * x.translation;
    rotation = rotation * x.rotation.transpose();  // E = R^T: the joint frame's orientation
    const spatial::Inertia& body = chain.joint(i).body;
    moment += body.mass * origin + rotation * body.first_moment;
  }
  return -chain.gravity().dot(moment);
}

}  // namespace ctrlbench
