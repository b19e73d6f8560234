#pragma once
// The optimal boundary value problem of the planar double integrator (10) used as the A*
// heuristic (Pontryagin minimum principle; core/DESIGN.md D10):
//   min over a(t), T of  g_e = w_t·T + w_e·∫_0^T ‖a‖² dt,  p(0)=p0, v(0)=v0, p(T)=p1, v(T)=v1.
// For fixed T the optimum is a cubic with cost
//   J(T) = 12‖d‖²/T³ − 12 d·Δv/T² + 4‖Δv‖²/T,  d = p1 − p0 − v0·T, Δv = v1 − v0,
// i.e. J(T) = 12‖Δp‖²/T³ − 12(v0+v1)·Δp/T² + 4(‖v0‖² + v0·v1 + ‖v1‖²)/T with Δp = p1 − p0.
// dg_e/dT = 0 is the quartic  w_t·T⁴ − 4w_e(‖v0‖²+v0·v1+‖v1‖²)·T² + 24w_e(v0+v1)·Δp·T − 36w_e‖Δp‖² = 0
// (no cubic term), solved here in closed form (Ferrari's resolvent cubic, then two quadratics).
#include <Eigen/Core>

#include "core/planning/trajectory.hpp"

namespace ptnav {

// T and the weighted cost g_e(T) at it.
struct ObvpSolution {
  double T{0.0};     // duration [s]
  double cost{0.0};  // w_t·T + w_e·J(T)
  bool operator==(const ObvpSolution&) const = default;
};

// J(T) = ∫‖a‖² of the fixed-time optimum [m²/s³]; T > 0.
double obvp_energy(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, const Eigen::Vector2d& p1,
                   const Eigen::Vector2d& v1, double T);
// g_e(T) = w_t·T + w_e·J(T).
double obvp_cost(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, const Eigen::Vector2d& p1,
                 const Eigen::Vector2d& v1, double T, double w_t, double w_e);
// argmin over T >= t_min of g_e: the positive real roots of the quartic that are >= t_min, plus
// t_min itself when t_min > 0; the candidate of least cost. w_t > 0, w_e > 0.
ObvpSolution obvp_optimal(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, const Eigen::Vector2d& p1,
                          const Eigen::Vector2d& v1, double w_t, double w_e, double t_min = 0.0);
// The fixed-time optimum as one cubic piece of duration T.
PolyPiece obvp_piece(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, const Eigen::Vector2d& p1,
                     const Eigen::Vector2d& v1, double T);
// Real roots of x⁴ + p·x² + q·x + r = 0 (closed form); returns their count, roots in `roots`.
int solve_depressed_quartic(double p, double q, double r, double roots[4]);

}  // namespace ptnav
