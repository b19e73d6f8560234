#pragma once
// MINCO with s = 3 (minimum jerk, quintic pieces), planar, non-uniform durations: the
// trajectory class of Wang et al., "Geometrically Constrained Trajectory Optimization for
// Multicopters", T-RO 38(5), 2022 (Theorem 2), used by Section III-C-2 of the paper.
//
// Given head and tail (p, v, a), N - 1 inner waypoints q and N durations T, the 6N coefficients
// per axis solve one 6N x 6N linear system A(T) c = b(q) with lower = upper bandwidth 6. Rows:
//   0..2                 head p, v, a of piece 0
//   6i+3 .. 6i+8         junction i (i = 0..N-2): jerk, snap continuity; p_i(T_i) = q_i;
//                        p, v, a continuity
//   6N-3 .. 6N-1         tail p, v, a of piece N-1
// (the row layout of GCOPTER's minco.hpp; facts only, the code is ours). The band LU is done
// without pivoting ("Matrix Computations", Golub & Van Loan, Alg. 4.3.1): O(N).
// The gradient of any cost K(c, T) is propagated to q and T with one adjoint solve
// A^T lambda = dK/dc:  dK/dq_i = lambda row 6i+5,  dK/dT_i = dK/dT_i|explicit - lambda^T (dA/dT_i) c.
#include <vector>

#include <Eigen/Core>

#include "core/planning/trajectory.hpp"

namespace ptnav {

// A square banded matrix with `lower` sub- and `upper` super-diagonals, factorised in place
// by LU without pivoting. Storage is row-wise, (lower + upper + 1) entries per row.
class BandMatrix final {
 public:
  // n x n, all zero.
  void resize(int n, int lower, int upper);
  void set_zero();
  int size() const { return n_; }
  // Entry (i, j), |i - j| within the band (asserted).
  double& operator()(int i, int j) { return data_[index(i, j)]; }
  double operator()(int i, int j) const { return data_[index(i, j)]; }
  // Replaces the matrix by its LU factors (unit lower L). Precondition: no zero pivot arises.
  void factorize_lu();
  // After factorize_lu(): solves A x = b in place, each column of b (n x k) separately.
  void solve(Eigen::MatrixX2d* b) const;
  // After factorize_lu(): solves A^T x = b in place.
  void solve_transposed(Eigen::MatrixX2d* b) const;

 private:
  int index(int i, int j) const;
  int n_{0};
  int lower_{0};
  int upper_{0};
  std::vector<double> data_;
};

// The MINCO s = 3 trajectory in 2-D. Construct with the boundary conditions and piece count,
// then call set_parameters() for each (q, T); the accessors refer to the last parameters.
// Holds preallocated work buffers: no allocation in set_parameters() or propagate_gradient().
class MincoS3 final {
 public:
  MincoS3() = default;
  // head_pva / tail_pva: columns p [m], v [m/s], a [m/s^2]. pieces >= 1 (throws otherwise).
  MincoS3(const Eigen::Matrix<double, 2, 3>& head_pva, const Eigen::Matrix<double, 2, 3>& tail_pva,
          int pieces);
  // Replaces the boundary conditions (same piece count).
  void set_boundary(const Eigen::Matrix<double, 2, 3>& head_pva, const Eigen::Matrix<double, 2, 3>& tail_pva);
  // Sets the inner waypoints q (2 x (N-1)) [m] and durations T (N, all > 0) [s]; factorises and
  // solves. Throws std::invalid_argument on wrong sizes.
  void set_parameters(const Eigen::Matrix2Xd& q, const Eigen::VectorXd& durations);

  int pieces() const { return n_; }
  // Coefficients, 6N x 2: rows 6i..6i+5 are c_0..c_5 of piece i (p_i(s) = sum_k c_k s^k).
  const Eigen::MatrixX2d& coeffs() const { return coeffs_; }
  const Eigen::VectorXd& durations() const { return durations_; }

  // Energy sum_i int_0^{T_i} ||jerk||^2 dt in closed form [m^2/s^5].
  double energy() const;
  // Adds d energy / d c (6N x 2) to *grad_c and d energy / d T (explicit, N) to *grad_t.
  void add_energy_gradient(Eigen::MatrixX2d* grad_c, Eigen::VectorXd* grad_t) const;
  // Turns the partial gradients of a cost K(c, T) into total gradients in q and T. grad_c is
  // consumed (overwritten with the adjoint lambda); grad_t holds dK/dT|explicit on entry and the
  // total dK/dT on exit; *grad_q (2 x (N-1)) receives dK/dq.
  void propagate_gradient(Eigen::MatrixX2d* grad_c, Eigen::VectorXd* grad_t, Eigen::Matrix2Xd* grad_q) const;

  // The pieces as a Trajectory starting at start_time.
  Trajectory trajectory(double start_time = 0.0) const;

 private:
  int n_{0};
  Eigen::Matrix<double, 2, 3> head_{Eigen::Matrix<double, 2, 3>::Zero()};
  Eigen::Matrix<double, 2, 3> tail_{Eigen::Matrix<double, 2, 3>::Zero()};
  Eigen::VectorXd durations_;
  BandMatrix a_;
  Eigen::MatrixX2d coeffs_;
};

// Time diffeomorphism T(tau) > 0 of GCOPTER (C2 rational map, gcopter.hpp forwardT):
// T = tau^2/2 + tau + 1 for tau > 0, T = 1 / (tau^2/2 - tau + 1) otherwise.
double duration_from_tau(double tau);
// Its inverse (T > 0).
double tau_from_duration(double duration);
// dT/dtau at tau.
double duration_from_tau_derivative(double tau);

}  // namespace ptnav
