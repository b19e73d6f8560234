#include "core/planning/minco.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ptnav {

// ---------------------------------------------------------------------------------------------
// BandMatrix

void BandMatrix::resize(int n, int lower, int upper) {
  n_ = n;
  lower_ = lower;
  upper_ = upper;
  data_.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(lower + upper + 1), 0.0);
}

void BandMatrix::set_zero() { std::fill(data_.begin(), data_.end(), 0.0); }

int BandMatrix::index(int i, int j) const {
  assert(i >= 0 && i < n_ && j >= 0 && j < n_ && j - i <= upper_ && i - j <= lower_);
  return i * (lower_ + upper_ + 1) + (j - i + lower_);
}

void BandMatrix::factorize_lu() {
  // Band Gaussian elimination without pivoting; fill-in stays inside the band. Raw row-wise
  // storage: entry (i, j) is at i * w + (j - i + lower).
  const int w = lower_ + upper_ + 1;
  double* a = data_.data();
  for (int k = 0; k < n_; ++k) {
    const double* row_k = a + static_cast<std::ptrdiff_t>(k) * w + lower_;  // row_k[j - k] = (k, j)
    const double inv_pivot = 1.0 / row_k[0];
    const int i_end = std::min(k + lower_, n_ - 1);
    const int j_count = std::min(k + upper_, n_ - 1) - k;
    for (int i = k + 1; i <= i_end; ++i) {
      double* row_i = a + static_cast<std::ptrdiff_t>(i) * w + lower_ - i;  // row_i[j] = (i, j)
      double& lik = row_i[k];
      if (lik == 0.0) continue;
      lik *= inv_pivot;
      const double l = lik;
      for (int j = 1; j <= j_count; ++j) row_i[k + j] -= l * row_k[j];
    }
  }
}

void BandMatrix::solve(Eigen::MatrixX2d* b) const {
  const int w = lower_ + upper_ + 1;
  const double* a = data_.data();
  double* x0 = b->col(0).data();
  double* x1 = b->col(1).data();
  // L y = b (unit lower).
  for (int i = 0; i < n_; ++i) {
    const double* row = a + static_cast<std::ptrdiff_t>(i) * w + lower_ - i;  // row[j] = (i, j)
    double s0 = x0[i], s1 = x1[i];
    for (int j = std::max(0, i - lower_); j < i; ++j) {
      s0 -= row[j] * x0[j];
      s1 -= row[j] * x1[j];
    }
    x0[i] = s0;
    x1[i] = s1;
  }
  // U x = y.
  for (int i = n_ - 1; i >= 0; --i) {
    const double* row = a + static_cast<std::ptrdiff_t>(i) * w + lower_ - i;
    double s0 = x0[i], s1 = x1[i];
    const int j1 = std::min(i + upper_, n_ - 1);
    for (int j = i + 1; j <= j1; ++j) {
      s0 -= row[j] * x0[j];
      s1 -= row[j] * x1[j];
    }
    const double inv = 1.0 / row[i];
    x0[i] = s0 * inv;
    x1[i] = s1 * inv;
  }
}

void BandMatrix::solve_transposed(Eigen::MatrixX2d* b) const {
  const int w = lower_ + upper_ + 1;
  const double* a = data_.data();
  double* x0 = b->col(0).data();
  double* x1 = b->col(1).data();
  const auto at = [&](int i, int j) { return a[static_cast<std::ptrdiff_t>(i) * w + (j - i + lower_)]; };
  // U^T z = b (lower): column-oriented, so each solved z_i updates the rows below it.
  for (int i = 0; i < n_; ++i) {
    const double inv = 1.0 / at(i, i);
    const double z0 = x0[i] * inv, z1 = x1[i] * inv;
    x0[i] = z0;
    x1[i] = z1;
    const double* row = a + static_cast<std::ptrdiff_t>(i) * w + lower_ - i;  // row[j] = U(i, j)
    const int j1 = std::min(i + upper_, n_ - 1);
    for (int j = i + 1; j <= j1; ++j) {
      x0[j] -= row[j] * z0;
      x1[j] -= row[j] * z1;
    }
  }
  // L^T x = z (unit upper): column-oriented again, from the bottom.
  for (int i = n_ - 1; i >= 0; --i) {
    const double xi0 = x0[i], xi1 = x1[i];
    const double* row = a + static_cast<std::ptrdiff_t>(i) * w + lower_ - i;  // row[j] = L(i, j), j < i
    for (int j = std::max(0, i - lower_); j < i; ++j) {
      x0[j] -= row[j] * xi0;
      x1[j] -= row[j] * xi1;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// MincoS3

MincoS3::MincoS3(const Eigen::Matrix<double, 2, 3>& head_pva, const Eigen::Matrix<double, 2, 3>& tail_pva,
                 int pieces) {
  if (pieces < 1) throw std::invalid_argument("MincoS3: pieces must be >= 1, got " + std::to_string(pieces));
  n_ = pieces;
  head_ = head_pva;
  tail_ = tail_pva;
  durations_ = Eigen::VectorXd::Ones(n_);
  a_.resize(6 * n_, 6, 6);
  coeffs_ = Eigen::MatrixX2d::Zero(6 * n_, 2);
}

void MincoS3::set_boundary(const Eigen::Matrix<double, 2, 3>& head_pva, const Eigen::Matrix<double, 2, 3>& tail_pva) {
  head_ = head_pva;
  tail_ = tail_pva;
}

void MincoS3::set_parameters(const Eigen::Matrix2Xd& q, const Eigen::VectorXd& durations) {
  if (q.cols() != n_ - 1 || durations.size() != n_) {
    throw std::invalid_argument("MincoS3::set_parameters: expected q 2x" + std::to_string(n_ - 1) + " and " +
                                std::to_string(n_) + " durations, got 2x" + std::to_string(q.cols()) + " and " +
                                std::to_string(durations.size()));
  }
  durations_ = durations;
  a_.set_zero();
  Eigen::MatrixX2d& b = coeffs_;
  b.setZero();

  // Head p, v, a.
  a_(0, 0) = 1.0;
  a_(1, 1) = 1.0;
  a_(2, 2) = 2.0;
  b.row(0) = head_.col(0).transpose();
  b.row(1) = head_.col(1).transpose();
  b.row(2) = head_.col(2).transpose();

  for (int i = 0; i < n_; ++i) {
    const double t1 = durations(i), t2 = t1 * t1, t3 = t2 * t1, t4 = t3 * t1, t5 = t4 * t1;
    const int c = 6 * i;      // first column of piece i
    const int r = 6 * i + 3;  // first row of junction i (or of the tail)
    const double pos[6] = {1.0, t1, t2, t3, t4, t5};
    const double vel[6] = {0.0, 1.0, 2.0 * t1, 3.0 * t2, 4.0 * t3, 5.0 * t4};
    const double acc[6] = {0.0, 0.0, 2.0, 6.0 * t1, 12.0 * t2, 20.0 * t3};
    if (i + 1 < n_) {
      // Jerk and snap continuity.
      a_(r, c + 3) = 6.0;
      a_(r, c + 4) = 24.0 * t1;
      a_(r, c + 5) = 60.0 * t2;
      a_(r, c + 9) = -6.0;
      a_(r + 1, c + 4) = 24.0;
      a_(r + 1, c + 5) = 120.0 * t1;
      a_(r + 1, c + 10) = -24.0;
      // Waypoint, then p, v, a continuity.
      for (int k = 0; k < 6; ++k) {
        a_(r + 2, c + k) = pos[k];
        a_(r + 3, c + k) = pos[k];
        if (k >= 1) a_(r + 4, c + k) = vel[k];
        if (k >= 2) a_(r + 5, c + k) = acc[k];
      }
      a_(r + 3, c + 6) = -1.0;
      a_(r + 4, c + 7) = -1.0;
      a_(r + 5, c + 8) = -2.0;
      b.row(r + 2) = q.col(i).transpose();
    } else {
      // Tail p, v, a.
      for (int k = 0; k < 6; ++k) {
        a_(r, c + k) = pos[k];
        if (k >= 1) a_(r + 1, c + k) = vel[k];
        if (k >= 2) a_(r + 2, c + k) = acc[k];
      }
      b.row(r) = tail_.col(0).transpose();
      b.row(r + 1) = tail_.col(1).transpose();
      b.row(r + 2) = tail_.col(2).transpose();
    }
  }
  a_.factorize_lu();
  a_.solve(&b);
}

double MincoS3::energy() const {
  double e = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double t1 = durations_(i), t2 = t1 * t1, t3 = t2 * t1, t4 = t3 * t1, t5 = t4 * t1;
    const auto c3 = coeffs_.row(6 * i + 3), c4 = coeffs_.row(6 * i + 4), c5 = coeffs_.row(6 * i + 5);
    e += 36.0 * c3.squaredNorm() * t1 + 144.0 * c3.dot(c4) * t2 + 192.0 * c4.squaredNorm() * t3 +
         240.0 * c3.dot(c5) * t3 + 720.0 * c4.dot(c5) * t4 + 720.0 * c5.squaredNorm() * t5;
  }
  return e;
}

void MincoS3::add_energy_gradient(Eigen::MatrixX2d* grad_c, Eigen::VectorXd* grad_t) const {
  for (int i = 0; i < n_; ++i) {
    const double t1 = durations_(i), t2 = t1 * t1, t3 = t2 * t1, t4 = t3 * t1, t5 = t4 * t1;
    const Eigen::RowVector2d c3 = coeffs_.row(6 * i + 3), c4 = coeffs_.row(6 * i + 4), c5 = coeffs_.row(6 * i + 5);
    grad_c->row(6 * i + 3) += 72.0 * c3 * t1 + 144.0 * c4 * t2 + 240.0 * c5 * t3;
    grad_c->row(6 * i + 4) += 144.0 * c3 * t2 + 384.0 * c4 * t3 + 720.0 * c5 * t4;
    grad_c->row(6 * i + 5) += 240.0 * c3 * t3 + 720.0 * c4 * t4 + 1440.0 * c5 * t5;
    // d/dT of the integral is the integrand at T: ||jerk(T)||^2.
    (*grad_t)(i) += (6.0 * c3 + 24.0 * c4 * t1 + 60.0 * c5 * t2).squaredNorm();
  }
}

void MincoS3::propagate_gradient(Eigen::MatrixX2d* grad_c, Eigen::VectorXd* grad_t, Eigen::Matrix2Xd* grad_q) const {
  assert(grad_c->rows() == 6 * n_ && grad_t->size() == n_);
  // Adjoint: A^T lambda = dK/dc.
  a_.solve_transposed(grad_c);
  const Eigen::MatrixX2d& lambda = *grad_c;
  grad_q->resize(2, n_ - 1);
  for (int i = 0; i + 1 < n_; ++i) grad_q->col(i) = lambda.row(6 * i + 5).transpose();
  // dK/dT_i -= lambda^T (dA/dT_i) c; only the rows of junction i (or the tail) depend on T_i.
  for (int i = 0; i < n_; ++i) {
    const double t1 = durations_(i), t2 = t1 * t1, t3 = t2 * t1, t4 = t3 * t1;
    const Eigen::Matrix<double, 6, 2> c = coeffs_.block<6, 2>(6 * i, 0);
    const Eigen::RowVector2d vel = c.row(1) + 2.0 * t1 * c.row(2) + 3.0 * t2 * c.row(3) + 4.0 * t3 * c.row(4) +
                                   5.0 * t4 * c.row(5);
    const Eigen::RowVector2d acc = 2.0 * c.row(2) + 6.0 * t1 * c.row(3) + 12.0 * t2 * c.row(4) + 20.0 * t3 * c.row(5);
    const Eigen::RowVector2d jerk = 6.0 * c.row(3) + 24.0 * t1 * c.row(4) + 60.0 * t2 * c.row(5);
    const int r = 6 * i + 3;
    double d = 0.0;
    if (i + 1 < n_) {
      const Eigen::RowVector2d snap = 24.0 * c.row(4) + 120.0 * t1 * c.row(5);
      const Eigen::RowVector2d crackle = 120.0 * c.row(5);
      d = lambda.row(r).dot(snap) + lambda.row(r + 1).dot(crackle) + lambda.row(r + 2).dot(vel) +
          lambda.row(r + 3).dot(vel) + lambda.row(r + 4).dot(acc) + lambda.row(r + 5).dot(jerk);
    } else {
      d = lambda.row(r).dot(vel) + lambda.row(r + 1).dot(acc) + lambda.row(r + 2).dot(jerk);
    }
    (*grad_t)(i) -= d;
  }
}

Trajectory MincoS3::trajectory(double start_time) const {
  Trajectory traj;
  traj.start_time = start_time;
  traj.pieces.resize(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i) {
    PolyPiece& piece = traj.pieces[static_cast<std::size_t>(i)];
    piece.duration = durations_(i);
    piece.coeffs = coeffs_.block<6, 2>(6 * i, 0).transpose();
  }
  return traj;
}

// ---------------------------------------------------------------------------------------------
// Time map

double duration_from_tau(double tau) {
  return tau > 0.0 ? (0.5 * tau + 1.0) * tau + 1.0 : 1.0 / ((0.5 * tau - 1.0) * tau + 1.0);
}

double tau_from_duration(double duration) {
  return duration > 1.0 ? std::sqrt(2.0 * duration - 1.0) - 1.0 : 1.0 - std::sqrt(2.0 / duration - 1.0);
}

double duration_from_tau_derivative(double tau) {
  if (tau > 0.0) return tau + 1.0;
  const double den = (0.5 * tau - 1.0) * tau + 1.0;
  return (1.0 - tau) / (den * den);
}

}  // namespace ptnav
