#pragma once
// The feedback laws of the reactive planner on the linearised plant (4): the prescribed-time law
// (7), its discrete form with the integrated gain, and the CLF law (9) (the extension for t >= T
// and the baseline). Pure functions of (r, delta) and the time since the target was set.
//
// Notation (core/DESIGN.md D3): c = k + (1+m)/T, mu(tau) = (T/(T - tau))^(1+m) and
// Phi(tau) = int_0^tau mu = (T/m)((T/(T - tau))^m - 1). On (4), (7) gives r(tau) = r0 exp(-c_r Phi(tau))
// (the same for delta with c_delta), so r(T) = 0 and |v_r| peaks at tau = 0 with (k_r + (1+m)/T) r0.
#include "core/control/polar_model.hpp"
#include "core/control/reactive_params.hpp"

namespace ptnav {

// c = k + (1+m)/T of the PT law [1/s] for gain k [1/s]; m < 1 is treated as 1.
double pt_rate_constant(double k, int m, double T);

// The continuous PT law (7) at tau in [0, T): v = -c mu(tau) x. The gain c mu is capped at 1e12 1/s
// (reached only in the last ~1e-6 T before T) and the result kept finite, so tau >= T or huge mu
// never give inf/NaN. Used as the reference and the naive zero-order-hold negative control; the
// controller applies pt_law_step instead.
PolarRates pt_law(const PtLawParams& p, double T, const PolarState& s, double tau);

// Phi(tau + h) - Phi(tau) for tau clamped to >= 0; +inf when tau + h reaches T (or h, T <= 0).
double pt_phi_increment(int m, double T, double tau, double h);

// Fraction of the state that the exact solution of (4) under (7) removes over [tau, tau + h]:
// 1 - exp(-c (Phi(tau + h) - Phi(tau))), in [0, 1]; exactly 1 when tau + h reaches T.
double pt_step_fraction(double c, int m, double T, double tau, double h);

// The PT law discretised exactly over one control step (core/DESIGN.md D4): the
// constant (v_r, v_delta) that moves the linearised plant (4) from its state at tau to the exact
// solution of (4)+(7) at tau + h, i.e. v = -(x/h) * pt_step_fraction(...). It never passes the
// target (the fraction is <= 1), needs no cap near T, is the average of (7) over the step on (4)
// (so |v_r| <= (k_r + (1+m)/T) r0 holds exactly), and lands on the target at the step that reaches T.
// A naive zero-order hold of (7) instead overshoots once h c mu > 1 and diverges once > 2.
PolarRates pt_law_step(const PtLawParams& p, double T, const PolarState& s, double tau, double h);

// The CLF law (9): v_r = -k_r1 r / (k_r2 + r), v_delta = -k_delta1 delta / (k_delta2 + r).
PolarRates clf_law(const ClfLawParams& p, const PolarState& s);

// (9) for one step of h seconds, with each gain capped at 1/h so that one step never passes the
// target (identical to (9) for the paper's gains: the gains are <= 1 1/s and h = 2 ms).
PolarRates clf_law_step(const ClfLawParams& p, const PolarState& s, double h);

}  // namespace ptnav
