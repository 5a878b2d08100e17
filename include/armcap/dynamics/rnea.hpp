#pragma once
// Inverse dynamics by the recursive Newton-Euler algorithm, and what is built on it: gravity,
// friction, forward dynamics, energy (Craig ch. 6; Featherstone, Rigid Body Dynamics Algorithms,
// ch. 5).

#include "armcap/dynamics/model.hpp"

namespace armcap {

/// τ = M(q) q̈ + C(q, q̇) q̇ + g(q) + friction(q̇) [+ N² J_m q̈] by the recursive Newton-Euler
/// algorithm (Luh, Walker and Paul 1980; Craig eq. 6.45-6.53). Corke: rne.
JointVector rnea(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                 const JointVector& qd, const JointVector& qdd, const Payload* payload = nullptr,
                 const DynamicsTerms& terms = {});

/// Gravity vector g(q) = ∂P/∂q (Corke: gravload).
JointVector gravity_torque(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                           const Payload* payload = nullptr);

/// Friction torques for the joint rates: viscous plus Coulomb (sign or tanh).
JointVector friction_torque(const DynamicsModel& model, const JointVector& qd,
                            const DynamicsTerms& terms = {});

/// The reflected rotor inertias' torques N² J_m q̈, the part of rnea that DynamicsTerms
/// rotor_inertia adds.
JointVector rotor_inertia_torque(const DynamicsModel& model, const JointVector& qdd);

/// Forward dynamics q̈ = M⁻¹ (τ − C q̇ − g − friction) with a Cholesky (LLT) solve (Corke: accel),
/// τ the motor torques: a servo's gearbox friction (BAM's) is gearbox_friction_torques'.
/// Throws InputError when M is not positive definite (a massless chain).
JointVector forward_dynamics(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                             const JointVector& qd, const JointVector& tau,
                             const Payload* payload = nullptr, const DynamicsTerms& terms = {});

/// Kinetic and potential energy of the arm (and payload), for checks and for simulations.
double kinetic_energy(const DynamicsModel& model, DynamicsData& data, const JointVector& q,
                      const JointVector& qd, const Payload* payload = nullptr,
                      const DynamicsTerms& terms = {});
double potential_energy(const DynamicsModel& model, const JointVector& q,
                        const Payload* payload = nullptr);

}  // namespace armcap
