#pragma once
// Christoffel symbols and the Coriolis matrix, from the exact derivatives of the mass matrix
// (Spong, Hutchinson, Vidyasagar ch. 7).

#include <vector>

#include "armcap/dynamics/model.hpp"

namespace armcap {

/// Christoffel symbols of the first kind, Γ[k](i, j) = ½(∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k),
/// from the exact derivatives of the mass matrix (Jacobian derivatives of every body).
std::vector<JointMatrix> christoffel_symbols(const DynamicsModel& model, const JointVector& q,
                                             const Payload* payload = nullptr);

/// Coriolis and centrifugal matrix C(q, q̇), C_kj = Σ_i Γ[k](i, j) q̇_i, so that Ṁ − 2C is
/// skew-symmetric and C q̇ is the velocity term of rnea.
JointMatrix coriolis_matrix(const DynamicsModel& model, const JointVector& q, const JointVector& qd,
                            const Payload* payload = nullptr);

}  // namespace armcap
