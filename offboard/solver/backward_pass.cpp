// offboard/solver/backward_pass.cpp — the Riccati sweep (Eigen on views).
#include "offboard/solver/backward_pass.h"

#include <Eigen/Core>
#include <algorithm>

namespace hrp2::solver {
namespace {

using MatR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using MapM = Eigen::Map<MatR>;
using MapCM = Eigen::Map<const MatR>;
using MapV = Eigen::Map<Eigen::VectorXd>;
using MapCV = Eigen::Map<const Eigen::VectorXd>;

std::vector<double> zeros(int n) { return std::vector<double>(static_cast<std::size_t>(n), 0.0); }

}  // namespace

BackwardPass::BackwardPass(int ndx, int nu, int knots)
    : ndx_(ndx),
      nu_(nu),
      knots_(knots),
      k_(zeros(knots * nu)),
      K_(zeros(knots * nu * ndx)),
      Vx_(zeros((knots + 1) * ndx)),
      Vxx_(zeros((knots + 1) * ndx * ndx)),
      clamped_(static_cast<std::size_t>(knots * nu), 0),
      Qx_(zeros(ndx)),
      Qu_(zeros(nu)),
      Qxx_(zeros(ndx * ndx)),
      Quu_(zeros(nu * nu)),
      Qux_(zeros(nu * ndx)),
      Quu_reg_(zeros(nu * nu)),
      AtV_(zeros(ndx * ndx)),
      BtV_(zeros(nu * ndx)),
      QuuK_(zeros(nu * ndx)),
      KtQux_(zeros(ndx * ndx)),
      lo_(zeros(nu)),
      hi_(zeros(nu)),
      rhs_(zeros(nu)),
      qp_(nu) {}

bool BackwardPass::run(const DerivativeStore& D, const double* U, const double* lower, const double* upper,
                       double lambda, const BoxQPSettings& qp_settings) {
  const int n = ndx_, m = nu_;
  dV_[0] = dV_[1] = 0;
  failed_knot_ = -1;
  clamped_total_ = 0;

  MapV(Vx_.data() + static_cast<std::ptrdiff_t>(knots_) * n, n) = MapCV(D.lxAt(knots_), n);
  MapM(Vxx_.data() + static_cast<std::ptrdiff_t>(knots_) * n * n, n, n) = MapCM(D.lxxAt(knots_), n, n);

  MapV Qx(Qx_.data(), n), Qu(Qu_.data(), m);
  MapM Qxx(Qxx_.data(), n, n), Quu(Quu_.data(), m, m), Qux(Qux_.data(), m, n), Quu_reg(Quu_reg_.data(), m, m);
  MapM AtV(AtV_.data(), n, n), BtV(BtV_.data(), m, n), QuuK(QuuK_.data(), m, n), KtQux(KtQux_.data(), n, n);

  for (int t = knots_ - 1; t >= 0; --t) {
    MapCV Vx1(Vx_.data() + static_cast<std::ptrdiff_t>(t + 1) * n, n);
    MapCM Vxx1(Vxx_.data() + static_cast<std::ptrdiff_t>(t + 1) * n * n, n, n);
    MapCM A(D.Aat(t), n, n), B(D.Bat(t), n, m);

    Qx.noalias() = A.transpose() * Vx1;
    Qx += MapCV(D.lxAt(t), n);
    Qu.noalias() = B.transpose() * Vx1;
    Qu += MapCV(D.luAt(t), m);
    AtV.noalias() = A.transpose() * Vxx1;
    Qxx.noalias() = AtV * A;
    Qxx += MapCM(D.lxxAt(t), n, n);
    BtV.noalias() = B.transpose() * Vxx1;
    Quu.noalias() = BtV * B;
    Quu += MapCM(D.luuAt(t), m, m);
    Qux.noalias() = BtV * A;
    Qux += MapCM(D.luxAt(t), m, n);

    Quu_reg = Quu;
    Quu_reg.diagonal().array() += lambda;

    // Feedforward: the box QP, warm-started from the previous solve's k.
    const double* u = U + static_cast<std::ptrdiff_t>(t) * m;
    for (int i = 0; i < m; ++i) {
      lo_[static_cast<std::size_t>(i)] = lower[i] - u[i];
      hi_[static_cast<std::size_t>(i)] = upper[i] - u[i];
    }
    double* kt = k_.data() + static_cast<std::ptrdiff_t>(t) * m;
    const BoxQPStatus st = qp_.solve(Quu_reg_.data(), Qu_.data(), lo_.data(), hi_.data(), m, kt, qp_settings);
    if (st == BoxQPStatus::kNotPositiveDefinite) {
      failed_knot_ = t;
      return false;
    }
    clamped_total_ += m - qp_.numFree();
    for (int i = 0; i < m; ++i) clamped_[static_cast<std::size_t>(t * m + i)] = qp_.isClamped(i) ? 1 : 0;

    // Feedback on the free rows: K_f = -(Quu_reg)_ff⁻¹ Qux_f, column by column.
    MapM K(K_.data() + static_cast<std::ptrdiff_t>(t) * m * n, m, n);
    K.setZero();
    const int nf = qp_.numFree();
    const int* fi = qp_.freeIndex();
    for (int j = 0; j < n; ++j) {
      for (int a = 0; a < nf; ++a) rhs_[static_cast<std::size_t>(a)] = Qux(fi[a], j);
      qp_.solveFree(rhs_.data());
      for (int a = 0; a < nf; ++a) K(fi[a], j) = -rhs_[static_cast<std::size_t>(a)];
    }

    // Value update with the unregularised Q.
    MapCV k(kt, m);
    MapV Vx(Vx_.data() + static_cast<std::ptrdiff_t>(t) * n, n);
    MapM Vxx(Vxx_.data() + static_cast<std::ptrdiff_t>(t) * n * n, n, n);
    const double kQu = k.dot(Qu);
    MapV Quuk(rhs_.data(), m);
    Quuk.noalias() = Quu * k;
    const double kQuuk = k.dot(Quuk);
    dV_[0] += kQu;
    dV_[1] += 0.5 * kQuuk;
    QuuK.noalias() = Quu * K;
    Vx = Qx;
    Vx.noalias() += QuuK.transpose() * k;
    Vx.noalias() += K.transpose() * Qu;
    Vx.noalias() += Qux.transpose() * k;
    KtQux.noalias() = K.transpose() * Qux;
    Vxx = Qxx;
    Vxx.noalias() += K.transpose() * QuuK;
    Vxx += KtQux;
    Vxx += KtQux.transpose();
    // Symmetrise: V_xx = ½ (V_xx + V_xxᵀ), in place over the triangle.
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const double s = 0.5 * (Vxx(i, j) + Vxx(j, i));
        Vxx(i, j) = s;
        Vxx(j, i) = s;
      }
  }
  return true;
}

}  // namespace hrp2::solver
