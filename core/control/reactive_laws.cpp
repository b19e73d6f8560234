#include "core/control/reactive_laws.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ptnav {
namespace {

constexpr double kMaxGain = 1e12;   // cap on c mu in the continuous law [1/s]
constexpr double kMaxRate = 1e300;  // |v| never exceeds this (keeps products finite)

// -gain * x, finite for every finite gain and x.
double decay(double gain, double x) {
  const double v = -gain * x;
  if (std::isnan(v)) return 0.0;  // NaN gain, or inf * 0
  return std::clamp(v, -kMaxRate, kMaxRate);
}

}  // namespace

double pt_rate_constant(double k, int m, double T) {
  const int mm = std::max(m, 1);
  return k + (1.0 + mm) / T;
}

PolarRates pt_law(const PtLawParams& p, double T, const PolarState& s, double tau) {
  const int m = std::max(p.m, 1);
  double mu = kMaxGain;
  if (T > 0.0 && tau < T) {
    // mu = (T/(T - tau))^(1+m), in the log domain so that it cannot overflow before the cap.
    const double log_mu = (1.0 + m) * std::log(T / (T - std::max(tau, 0.0)));
    mu = std::exp(std::min(log_mu, std::log(kMaxGain)));
  }
  const double gain_r = std::min(pt_rate_constant(p.k_r, m, T) * mu, kMaxGain);
  const double gain_d = std::min(pt_rate_constant(p.k_delta, m, T) * mu, kMaxGain);
  return {decay(gain_r, s.r), decay(gain_d, s.delta)};
}

double pt_phi_increment(int m, double T, double tau, double h) {
  const int mm = std::max(m, 1);
  tau = std::max(tau, 0.0);
  if (!(h > 0.0) || !(T > 0.0)) return std::numeric_limits<double>::infinity();
  // The step reaches T (within rounding of the tick clock): Phi(T) = inf.
  if (tau + h >= T * (1.0 - 1e-12)) return std::numeric_limits<double>::infinity();
  // Phi(tau + h) - Phi(tau) = (T/m) s0^m ((s1/s0)^m - 1), s = T/(T - tau), s1/s0 = 1 + h/(T - tau - h);
  // expm1/log1p keep full precision when h << T - tau.
  const double rest = T - tau - h;  // > 0 here
  const double s0 = T / (T - tau);
  const double growth = std::expm1(mm * std::log1p(h / rest));
  const double dphi = (T / mm) * std::pow(s0, mm) * growth;
  return std::isnan(dphi) ? std::numeric_limits<double>::infinity() : dphi;
}

namespace {
// 1 - exp(-c dphi), exactly 1 for c dphi >= 700 or infinite.
double fraction_of(double c, double dphi) {
  const double x = c * dphi;
  if (!(x < 700.0)) return 1.0;  // also catches inf and NaN
  return -std::expm1(-x);
}
}  // namespace

double pt_step_fraction(double c, int m, double T, double tau, double h) {
  return fraction_of(c, pt_phi_increment(m, T, tau, h));
}

PolarRates pt_law_step(const PtLawParams& p, double T, const PolarState& s, double tau, double h) {
  const int m = std::max(p.m, 1);
  // Phi is shared by r and delta; only the rate constants differ.
  const double dphi = pt_phi_increment(m, T, tau, h);
  const double f_r = fraction_of(pt_rate_constant(p.k_r, m, T), dphi);
  const double f_d = fraction_of(pt_rate_constant(p.k_delta, m, T), dphi);
  const double inv_h = h > 0.0 ? 1.0 / h : 0.0;
  return {decay(f_r * inv_h, s.r), decay(f_d * inv_h, s.delta)};
}

PolarRates clf_law(const ClfLawParams& p, const PolarState& s) {
  const double g_r = p.k_r1 / (p.k_r2 + s.r);
  const double g_d = p.k_delta1 / (p.k_delta2 + s.r);
  return {decay(g_r, s.r), decay(g_d, s.delta)};
}

PolarRates clf_law_step(const ClfLawParams& p, const PolarState& s, double h) {
  const double cap = h > 0.0 ? 1.0 / h : kMaxGain;
  const double g_r = std::min(p.k_r1 / (p.k_r2 + s.r), cap);
  const double g_d = std::min(p.k_delta1 / (p.k_delta2 + s.r), cap);
  return {decay(g_r, s.r), decay(g_d, s.delta)};
}

}  // namespace ptnav
