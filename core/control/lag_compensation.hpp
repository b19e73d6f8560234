#pragma once
// Lead compensation of the body's velocity lag (issue 14: "identify the locomotion's velocity
// response and compensate it in the command allocation"). Applied to the twist a law has already
// allocated through (6) and limited; the laws themselves are unchanged, and the PT law and the CLF
// baseline get the same treatment.
//
// A body that tracks its command c with a first-order lag tau (v' = (c - v) / tau) follows u
// exactly when commanded c = u + tau u' (the lag's inverse, a lead). The law's output u is
// smooth within one target's window (for the PT law with m = 1 its nominal speed falls linearly to
// zero at T, so u' stays bounded up to T), so u' is taken as the backward difference of two ticks.
// Near T the law's gain grows like (1 + m) / (T - t); a lagging body cannot follow it there and
// stops short of the target — on the ideal body with a 0.15 s lag, r(T) 0.011 m instead of the
// stop band's 0.03 m → 0 (measured in the notes of issue 14). The lead closes that gap.
// At a new target the law's output jumps; the first tick after compensate_lag_reset() passes u
// through (a difference across the jump would be an impulse the limits clip anyway).
// The result is scaled by one common factor into `limits` (as the law's own limits are).
#include "core/control/polar_model.hpp"
#include "core/control/reactive_params.hpp"

namespace ptnav {

struct LagCompensationState {
  bool has_prev{false};
  BodyTwist prev;      // the law's output at the previous tick
  double prev_t{0.0};  // its time [s]
};

// Forget the previous tick (a new target: the law's output jumps).
inline void compensate_lag_reset(LagCompensationState* state) { state->has_prev = false; }

// c = u + tau_s (u - u_prev) / (t - t_prev), scaled into `limits`; u itself when tau_s <= 0, on
// the first tick after a reset or when t does not advance. Remembers u and t.
BodyTwist compensate_lag(double tau_s, const VelocityLimits& limits, const BodyTwist& u, double t,
                         LagCompensationState* state);

}  // namespace ptnav
