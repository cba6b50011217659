// the analytic time loop error gradient against central differences of E_lambda, xi held fixed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "playful/control/homeokinesis.hpp"

namespace pc = playful::control;

namespace {

// E_lambda = xi^T (L L^T + lambda I)^{-1} xi, written out independently of the controller's code
double e_lambda(const Eigen::MatrixXd& C, const Eigen::VectorXd& h, const Eigen::MatrixXd& A,
                const Eigen::MatrixXd& S, const Eigen::VectorXd& x, const Eigen::VectorXd& xi,
                double lambda) {
  const Eigen::VectorXd y = (C * x + h).array().tanh();
  const Eigen::VectorXd gp = 1.0 - y.array().square();
  const Eigen::MatrixXd L = A * gp.asDiagonal() * C + S;
  const Eigen::MatrixXd M =
      L * L.transpose() + lambda * Eigen::MatrixXd::Identity(L.rows(), L.rows());
  return xi.dot(M.fullPivLu().solve(xi));
}

Eigen::MatrixXd uniform(std::mt19937_64& rng, Eigen::Index rows, Eigen::Index cols, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::MatrixXd a(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) a(i, j) = u(rng);
  return a;
}

struct Point {
  Eigen::MatrixXd C, A, S;
  Eigen::VectorXd h, x, xi;
};

Point random_point(std::uint64_t seed, Eigen::Index n, Eigen::Index m) {
  std::mt19937_64 rng(seed);
  Point p;
  p.C = uniform(rng, m, n, 1.2);
  p.h = uniform(rng, m, 1, 0.5);
  p.A = uniform(rng, n, m, 1.0);
  p.S = uniform(rng, n, n, 0.3);
  p.x = uniform(rng, n, 1, 1.0);
  p.xi = uniform(rng, n, 1, 0.2);
  return p;
}

void check_gradient(Eigen::Index n, Eigen::Index m, double lambda, std::uint64_t seed) {
  Point p = random_point(seed, n, m);
  const pc::TleGradient g = pc::tle_gradient(p.C, p.h, p.A, p.S, p.x, p.xi, lambda);
  EXPECT_NEAR(g.E_lambda, e_lambda(p.C, p.h, p.A, p.S, p.x, p.xi, lambda),
              1e-12 * std::max(1.0, g.E_lambda));
  EXPECT_LE(g.E, g.E_lambda * (1 + 1e-12));

  // central differences of E_lambda in every entry of C and h
  const double step = 1e-5;
  Eigen::MatrixXd fdC(m, n);
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      Eigen::MatrixXd Cp = p.C, Cm = p.C;
      Cp(i, j) += step;
      Cm(i, j) -= step;
      fdC(i, j) = (e_lambda(Cp, p.h, p.A, p.S, p.x, p.xi, lambda) -
                   e_lambda(Cm, p.h, p.A, p.S, p.x, p.xi, lambda)) /
                  (2 * step);
    }
  Eigen::VectorXd fdh(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    Eigen::VectorXd hp = p.h, hm = p.h;
    hp(i) += step;
    hm(i) -= step;
    fdh(i) = (e_lambda(p.C, hp, p.A, p.S, p.x, p.xi, lambda) -
              e_lambda(p.C, hm, p.A, p.S, p.x, p.xi, lambda)) /
             (2 * step);
  }

  // relative to the largest entry of each gradient
  const double scaleC = fdC.cwiseAbs().maxCoeff();
  const double scaleh = fdh.cwiseAbs().maxCoeff();
  ASSERT_GT(scaleC, 1e-6);
  ASSERT_GT(scaleh, 1e-6);
  EXPECT_LE((g.dE_dC - fdC).cwiseAbs().maxCoeff(), 1e-6 * scaleC) << "analytic\n"
                                                                  << g.dE_dC << "\nfd\n"
                                                                  << fdC;
  EXPECT_LE((g.dE_dh - fdh).cwiseAbs().maxCoeff(), 1e-6 * scaleh) << "analytic\n"
                                                                  << g.dE_dh << "\nfd\n"
                                                                  << fdh;
}

}  // namespace

TEST(Gradient, SquareMatchesFiniteDifferences) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) check_gradient(4, 4, 1e-3, seed);
}

TEST(Gradient, MoreSensorsThanMotorsMatchesFiniteDifferences) {
  for (std::uint64_t seed = 11; seed <= 15; ++seed) check_gradient(6, 3, 1e-2, seed);
}

TEST(Gradient, FewerSensorsThanMotorsMatchesFiniteDifferences) {
  for (std::uint64_t seed = 21; seed <= 25; ++seed) check_gradient(2, 5, 1e-3, seed);
}

TEST(Gradient, OneDimensionalMatchesFiniteDifferences) { check_gradient(1, 1, 1e-4, 31); }

TEST(Gradient, TinyLambdaGivesInverseOfL) {
  // for lambda -> 0, v = L^{-1} xi: the virtual sensor shift
  Point p = random_point(41, 3, 3);
  const pc::TleGradient g = pc::tle_gradient(p.C, p.h, p.A, p.S, p.x, p.xi, 1e-12);
  const Eigen::VectorXd y = (p.C * p.x + p.h).array().tanh();
  const Eigen::MatrixXd L = p.A * (1.0 - y.array().square()).matrix().asDiagonal() * p.C + p.S;
  const Eigen::VectorXd v = L.fullPivLu().solve(p.xi);
  EXPECT_LE((g.v - v).cwiseAbs().maxCoeff(), 1e-6 * v.cwiseAbs().maxCoeff());
  EXPECT_NEAR(g.E, v.squaredNorm(), 1e-6 * v.squaredNorm());
}

TEST(Gradient, DocumentedUpdateDescendsE) {
  // dC = epsC (mu v^T - 2 rho x^T) = -epsC/2 dE/dC lowers E_lambda for a small epsC
  Point p = random_point(51, 5, 3);
  const double lambda = 1e-2;
  pc::TleWorkspace ws(5, 3);
  ws.evaluate(p.C, p.h, p.A, p.S, p.x, p.xi, lambda);
  const double eps = 1e-4;
  const Eigen::MatrixXd dC = eps * (ws.mu * ws.v.transpose() - 2.0 * ws.rho * p.x.transpose());
  const Eigen::VectorXd dh = -2.0 * eps * ws.rho;
  EXPECT_LE((dC + 0.5 * eps * ws.dE_dC).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((dh + 0.5 * eps * ws.dE_dh).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT(e_lambda(p.C + dC, p.h + dh, p.A, p.S, p.x, p.xi, lambda), ws.E_lambda);
}

TEST(Gradient, RejectsInconsistentShapes) {
  Point p = random_point(61, 3, 2);
  EXPECT_THROW(pc::tle_gradient(p.C.transpose(), p.h, p.A, p.S, p.x, p.xi, 1e-3),
               std::invalid_argument);
}

TEST(Gradient, WithoutSTheBiasStepPointsOutOfSaturation) {
  // with S = 0, v = C^T mu, so sum_i (dE/dh)_i / y_i = 4 mu^T C C^T mu = 4 E >= 0: the descent
  // step on h points, weighted by 1 / y, against the outputs, out of saturation, whatever A is
  for (std::uint64_t seed = 71; seed <= 76; ++seed) {
    Point p = random_point(seed, 3, 2);
    p.S.setZero();
    const pc::TleGradient g = pc::tle_gradient(p.C, p.h, p.A, p.S, p.x, p.xi, 1e-3);
    const Eigen::VectorXd y = (p.C * p.x + p.h).array().tanh();
    EXPECT_NEAR((g.dE_dh.array() / y.array()).sum(), 4 * g.E, 1e-9 * std::max(1.0, g.E));
  }
}

TEST(Gradient, TheModelsSCanTurnTheBiasStepIntoSaturation) {
  // the hurling snake's jam (docs/bodies.md): the motor seems to do nothing (a small), the output
  // is near saturation (y = -0.95) and the loop Jacobian is S's. With S = -0.2 the descent step on
  // h has the sign of y and drives it deeper; with S = 0 it leads out
  const auto one = [](double v) { return Eigen::MatrixXd::Constant(1, 1, v); };
  const auto vec = [](double v) { return Eigen::VectorXd::Constant(1, v); };
  const Eigen::VectorXd x = vec(0.05), xi = vec(0.01), h = vec(-2.0);
  const double y = std::tanh(3.5 * 0.05 - 2.0);
  const pc::TleGradient with_s = pc::tle_gradient(one(3.5), h, one(0.01), one(-0.2), x, xi, 1e-4);
  const pc::TleGradient plain = pc::tle_gradient(one(3.5), h, one(0.01), one(0.0), x, xi, 1e-4);
  ASSERT_LT(y, -0.9);
  EXPECT_GT(-with_s.dE_dh(0) * y, 0.0) << "the step on h deepens the saturation";
  EXPECT_LT(-plain.dE_dh(0) * y, 0.0) << "the step on h leaves the saturation";
}
