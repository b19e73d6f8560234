#pragma once
// Limited-memory BFGS (Nocedal, "Updating quasi-Newton matrices with limited storage", 1980;
// two-loop recursion) with the Lewis–Overton weak-Wolfe bisection line search (Lewis & Overton,
// "Nonsmooth optimization via quasi-Newton methods", Math. Prog. 141, 2013) and the Li–Fukushima
// cautious update. Defaults follow LBFGS-Lite's lbfgs.hpp as recorded in
// the published LBFGS-Lite defaults (facts only; the code is ours).
#include <functional>

#include <Eigen/Core>

namespace ptnav {

// Tunables of lbfgs_minimize(). Defaults: LBFGS-Lite lbfgs_parameter_t (core/DESIGN.md D15).
struct LbfgsParams {
  int mem_size{8};               // number of (s, y) correction pairs kept
  double g_epsilon{1e-5};        // stop when ||g||_inf / max(1, ||x||_inf) < g_epsilon (0 = off)
  int past{3};                   // distance (iterations) of the relative-decrease test (0 = off)
  double delta{1e-6};            // stop when (f_past - f) / max(1, |f|) < delta
  int max_iterations{0};         // 0 = unlimited
  int max_linesearch{64};        // trials per line search
  double min_step{1e-20};        // smallest step of the line search
  double max_step{1e20};         // largest step of the line search
  double f_dec_coeff{1e-4};      // Armijo (sufficient decrease) coefficient c1, in (0, 0.5)
  double s_curv_coeff{0.9};      // weak Wolfe curvature coefficient c2, in (c1, 1)
  double cautious_factor{1e-6};  // keep (s, y) only if y's > eps ||s||^2 ||g||
  double machine_prec{1e-16};    // relative bracket width at which the line search gives up
  bool operator==(const LbfgsParams&) const = default;
};

// Outcome of lbfgs_minimize(). Non-negative values are normal stops, negative ones errors.
enum class LbfgsStatus {
  kConvergence = 0,         // gradient test met
  kStop = 1,                // relative-decrease test (past, delta) met
  kMaxIterations = 2,       // max_iterations reached (x is the last iterate)
  kCanceled = 3,            // the progress callback asked to stop
  kInvalidParameters = -1,  // a parameter is out of range
  kNonFiniteStart = -2,     // f or g at the start is NaN/inf
  kIncreaseGradient = -3,   // the search direction is not a descent direction
  kMaxLinesearch = -4,      // the line search used max_linesearch trials
  kMinStep = -5,            // the line search step fell below min_step
  kMaxStep = -6,            // the line search step exceeded max_step twice
  kWidthTooSmall = -7,      // the bracket shrank to machine precision
};

// A readable sentence for a status.
const char* lbfgs_strerror(LbfgsStatus status);

struct [[nodiscard]] LbfgsResult {
  LbfgsStatus status{LbfgsStatus::kInvalidParameters};
  double f{0.0};        // cost at the returned x
  int iterations{0};    // accepted steps
  int evaluations{0};   // calls of the cost function
  bool ok() const { return static_cast<int>(status) >= 0; }
};

// Cost: returns f(x) and writes the gradient into *g (same size as x, preallocated).
using LbfgsCost = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd* g)>;
// Optional progress callback after each accepted step: (x, f, iteration) -> true to stop.
using LbfgsProgress = std::function<bool(const Eigen::VectorXd& x, double f, int iteration)>;

// Minimises cost from *x (in place). On a line-search error *x is the best point found.
// Throws std::invalid_argument for an empty x.
LbfgsResult lbfgs_minimize(const LbfgsParams& params, const LbfgsCost& cost, Eigen::VectorXd* x,
                           const LbfgsProgress& progress = {});

}  // namespace ptnav
