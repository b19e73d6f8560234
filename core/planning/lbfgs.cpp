#include "core/planning/lbfgs.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ptnav {
namespace {

bool finite(double f, const Eigen::VectorXd& g) { return std::isfinite(f) && g.allFinite(); }

// Lewis–Overton line search: bisection for weak Wolfe points, doubling until bracketed.
// On entry *x = xp, *f = f(xp), *g = g(xp); *step is the first trial. Returns the number of
// trials (> 0) or a negative status. Non-finite trial values count as an Armijo failure.
int line_search(const LbfgsParams& p, const LbfgsCost& cost, const Eigen::VectorXd& d, const Eigen::VectorXd& xp,
                const Eigen::VectorXd& gp, double* step, Eigen::VectorXd* x, double* f, Eigen::VectorXd* g,
                int* evaluations) {
  if (!(*step > 0.0)) return static_cast<int>(LbfgsStatus::kInvalidParameters);
  const double dg_init = gp.dot(d);
  if (dg_init > 0.0) return static_cast<int>(LbfgsStatus::kIncreaseGradient);
  const double f_init = *f;
  const double armijo = p.f_dec_coeff * dg_init;
  const double curvature = p.s_curv_coeff * dg_init;
  double mu = 0.0, nu = p.max_step;
  bool bracketed = false, touched = false;
  for (int count = 1;; ++count) {
    *x = xp + *step * d;
    *f = cost(*x, g);
    ++*evaluations;
    if (!finite(*f, *g) || *f > f_init + *step * armijo) {
      nu = *step;
      bracketed = true;
    } else if (g->dot(d) < curvature) {
      mu = *step;
    } else {
      return count;
    }
    if (count >= p.max_linesearch) return static_cast<int>(LbfgsStatus::kMaxLinesearch);
    if (bracketed && (nu - mu) < p.machine_prec * nu) return static_cast<int>(LbfgsStatus::kWidthTooSmall);
    *step = bracketed ? 0.5 * (mu + nu) : 2.0 * *step;
    if (*step < p.min_step) return static_cast<int>(LbfgsStatus::kMinStep);
    if (*step > p.max_step) {
      if (touched) return static_cast<int>(LbfgsStatus::kMaxStep);
      touched = true;
      *step = p.max_step;
    }
  }
}

}  // namespace

const char* lbfgs_strerror(LbfgsStatus status) {
  switch (status) {
    case LbfgsStatus::kConvergence: return "converged (gradient test)";
    case LbfgsStatus::kStop: return "stopped: relative cost decrease below delta";
    case LbfgsStatus::kMaxIterations: return "stopped: maximum number of iterations";
    case LbfgsStatus::kCanceled: return "canceled by the progress callback";
    case LbfgsStatus::kInvalidParameters: return "invalid parameters";
    case LbfgsStatus::kNonFiniteStart: return "the cost or gradient at the start is not finite";
    case LbfgsStatus::kIncreaseGradient: return "the search direction is not a descent direction";
    case LbfgsStatus::kMaxLinesearch: return "the line search reached its maximum number of trials";
    case LbfgsStatus::kMinStep: return "the line search step became smaller than min_step";
    case LbfgsStatus::kMaxStep: return "the line search step became larger than max_step";
    case LbfgsStatus::kWidthTooSmall: return "the line search bracket shrank to machine precision";
  }
  return "unknown status";
}

LbfgsResult lbfgs_minimize(const LbfgsParams& p, const LbfgsCost& cost, Eigen::VectorXd* x_io,
                           const LbfgsProgress& progress) {
  if (x_io == nullptr || x_io->size() == 0) throw std::invalid_argument("lbfgs_minimize: x must be non-empty");
  LbfgsResult result;
  if (p.mem_size <= 0 || p.g_epsilon < 0.0 || p.past < 0 || p.delta < 0.0 || p.max_iterations < 0 ||
      p.max_linesearch <= 0 || !(p.min_step > 0.0) || !(p.max_step > p.min_step) || !(p.f_dec_coeff > 0.0) ||
      !(p.f_dec_coeff < 0.5) || !(p.s_curv_coeff > p.f_dec_coeff) || !(p.s_curv_coeff < 1.0) ||
      p.cautious_factor < 0.0 || !(p.machine_prec > 0.0)) {
    result.status = LbfgsStatus::kInvalidParameters;
    return result;
  }
  const Eigen::Index n = x_io->size();
  const int m = p.mem_size;
  Eigen::VectorXd& x = *x_io;
  Eigen::VectorXd g(n), xp(n), gp(n), d(n);
  Eigen::MatrixXd s_hist(n, m), y_hist(n, m);
  std::vector<double> rho(static_cast<std::size_t>(m)), alpha(static_cast<std::size_t>(m));
  std::vector<double> past_f(static_cast<std::size_t>(std::max(p.past, 1)));

  // Start.
  double f = cost(x, &g);
  result.evaluations = 1;
  result.f = f;
  if (!finite(f, g)) {
    result.status = LbfgsStatus::kNonFiniteStart;
    return result;
  }
  if (p.past > 0) past_f[0] = f;
  const auto gradient_test = [&] {
    return p.g_epsilon > 0.0 &&
           g.lpNorm<Eigen::Infinity>() / std::max(1.0, x.lpNorm<Eigen::Infinity>()) < p.g_epsilon;
  };
  if (gradient_test()) {
    result.status = LbfgsStatus::kConvergence;
    return result;
  }
  d = -g;
  double step = 1.0 / d.norm();
  if (!std::isfinite(step)) {  // zero gradient with the gradient test off: nothing to do
    result.status = LbfgsStatus::kConvergence;
    return result;
  }

  int k = 1;        // iteration counter (1-based, as the past test expects)
  int stored = 0;   // pairs in the history
  int newest = -1;  // slot of the newest pair
  for (;;) {
    xp = x;
    gp = g;
    const double fp = f;
    const int ls = line_search(p, cost, d, xp, gp, &step, &x, &f, &g, &result.evaluations);
    if (ls < 0) {
      x = xp;
      g = gp;
      f = fp;
      result.status = static_cast<LbfgsStatus>(ls);
      break;
    }
    result.iterations = k;
    result.f = f;
    if (progress && progress(x, f, k)) {
      result.status = LbfgsStatus::kCanceled;
      break;
    }
    if (gradient_test()) {
      result.status = LbfgsStatus::kConvergence;
      break;
    }
    if (p.past > 0) {
      if (k >= p.past) {
        const double rate = (past_f[static_cast<std::size_t>(k % p.past)] - f) / std::max(1.0, std::abs(f));
        if (rate < p.delta) {
          result.status = LbfgsStatus::kStop;
          break;
        }
      }
      past_f[static_cast<std::size_t>(k % p.past)] = f;
    }
    if (p.max_iterations != 0 && k >= p.max_iterations) {
      result.status = LbfgsStatus::kMaxIterations;
      break;
    }
    ++k;

    // Cautious update of the history (Li & Fukushima 2001).
    const Eigen::VectorXd s = x - xp;
    const Eigen::VectorXd y = g - gp;
    const double ys = y.dot(s);
    if (ys > p.cautious_factor * s.squaredNorm() * gp.norm()) {
      newest = (newest + 1) % m;
      s_hist.col(newest) = s;
      y_hist.col(newest) = y;
      rho[static_cast<std::size_t>(newest)] = 1.0 / ys;
      stored = std::min(stored + 1, m);
    }

    // Two-loop recursion: d = -H g, with H0 = (y's / y'y) I from the newest pair.
    d = -g;
    int j = newest;
    for (int c = 0; c < stored; ++c) {
      const std::size_t js = static_cast<std::size_t>(j);
      alpha[js] = rho[js] * s_hist.col(j).dot(d);
      d -= alpha[js] * y_hist.col(j);
      j = (j - 1 + m) % m;
    }
    if (stored > 0) {
      const double yy = y_hist.col(newest).squaredNorm();
      d *= 1.0 / (rho[static_cast<std::size_t>(newest)] * yy);
    }
    for (int c = 0; c < stored; ++c) {
      j = (j + 1) % m;
      const std::size_t js = static_cast<std::size_t>(j);
      const double beta = rho[js] * y_hist.col(j).dot(d);
      d += (alpha[js] - beta) * s_hist.col(j);
    }
    if (!(d.squaredNorm() > 0.0)) {  // g = 0 exactly: a stationary point
      result.status = LbfgsStatus::kConvergence;
      break;
    }
    step = stored > 0 ? 1.0 : 1.0 / d.norm();
  }
  result.f = f;
  return result;
}

}  // namespace ptnav
