// features.cpp: the robot-independent features of a window of sensor samples (spectrum,
// participation ratio, Gaussian predictive information).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/FFT>

#include "playful/sim/analysis/modes.hpp"

namespace playful::sim {

struct FeatureWorkspace::Impl {
  std::size_t n, window, pi_span;
  Eigen::FFT<double> fft;
  std::vector<double> series;                  // one channel, demeaned
  std::vector<std::complex<double>> spectrum;  // its half spectrum
  Eigen::MatrixXcd spectra;                    // bins x n
  Eigen::VectorXd total;                       // power summed over channels, per bin
  std::vector<std::size_t> peak;               // per channel, its own top bin
  Eigen::MatrixXd centred;                     // window x n
  Eigen::MatrixXd cov;                         // n x n
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig;
  Eigen::MatrixXd past, future;  // (pi_span - 1) x n
  Eigen::MatrixXd sxx, syy, sxy, solved, residual;
  Eigen::LLT<Eigen::MatrixXd> llt;

  Impl(std::size_t n_, std::size_t w, std::size_t p)
      : n(n_),
        window(w),
        pi_span(p),
        series(w),
        spectrum(w / 2 + 1),
        spectra(static_cast<Eigen::Index>(w / 2 + 1), static_cast<Eigen::Index>(n_)),
        total(static_cast<Eigen::Index>(w / 2 + 1)),
        peak(n_),
        centred(static_cast<Eigen::Index>(w), static_cast<Eigen::Index>(n_)),
        cov(static_cast<Eigen::Index>(n_), static_cast<Eigen::Index>(n_)),
        eig(static_cast<Eigen::Index>(n_)),
        past(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(n_)),
        future(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(n_)),
        sxx(cov),
        syy(cov),
        sxy(cov),
        solved(cov),
        residual(cov),
        llt(static_cast<Eigen::Index>(n_)) {
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  }

  // log det of a symmetric positive definite matrix (its Cholesky factor); nullopt if it is not
  std::optional<double> log_det(const Eigen::MatrixXd& m) {
    llt.compute(m);
    if (llt.info() != Eigen::Success) return std::nullopt;
    return 2 * llt.matrixLLT().diagonal().array().log().sum();
  }
};

FeatureWorkspace::FeatureWorkspace(std::size_t n, std::size_t window, std::size_t pi_span)
    : impl_(std::make_unique<Impl>(n, std::max<std::size_t>(window, 4),
                                   std::max<std::size_t>(pi_span, 4))) {}

FeatureWorkspace::~FeatureWorkspace() = default;

GenericFeatures FeatureWorkspace::window(std::span<const double> samples, std::size_t k, double dt,
                                         std::span<double> phase) {
  Impl& w = *impl_;
  GenericFeatures g;
  const std::size_t n = w.n;
  if (k < 4 || k > w.window || samples.size() < k * n) return g;
  const auto rows = static_cast<Eigen::Index>(k);
  const auto bins = static_cast<Eigen::Index>(k / 2 + 1);
  Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> x(
      samples.data(), rows, static_cast<Eigen::Index>(n));

  // each channel demeaned; the activity is the RMS of the deviations over the channels
  auto c = w.centred.topRows(rows);
  c = x.rowwise() - x.colwise().mean();
  g.activity = std::sqrt(c.squaredNorm() / static_cast<double>(k * n));

  // each channel's spectrum, and the power summed over channels
  w.series.resize(k);
  w.spectrum.resize(static_cast<std::size_t>(bins));
  w.total.head(bins).setZero();
  for (std::size_t ch = 0; ch < n; ++ch) {
    for (std::size_t i = 0; i < k; ++i) w.series[i] = c(static_cast<Eigen::Index>(i), ch);
    w.fft.fwd(w.spectrum, w.series);
    std::size_t top = 1;
    for (Eigen::Index b = 0; b < bins; ++b) {
      const auto z = w.spectrum[static_cast<std::size_t>(b)];
      w.spectra(b, static_cast<Eigen::Index>(ch)) = z;
      w.total(b) += std::norm(z);
      if (b >= 1 && std::norm(z) > std::norm(w.spectrum[top])) top = static_cast<std::size_t>(b);
    }
    w.peak[ch] = std::norm(w.spectrum[top]) > 1e-20 ? top : 0;
  }

  // the dominant frequency (DC left out), its amplitude, and the channels that peak there
  Eigen::Index top = 1;
  for (Eigen::Index b = 1; b < bins; ++b)
    if (w.total(b) > w.total(top)) top = b;
  const double seconds = static_cast<double>(k) * dt;
  g.dominant_hz = static_cast<double>(top) / seconds;
  double amp_sq = 0;
  int synced = 0;
  for (std::size_t ch = 0; ch < n; ++ch) {
    const auto z = w.spectra(top, static_cast<Eigen::Index>(ch));
    const double amp = 2 * std::abs(z) / static_cast<double>(k);
    amp_sq += amp * amp;
    const auto p = static_cast<Eigen::Index>(w.peak[ch]);
    if (p != 0 && std::abs(p - top) <= 1) ++synced;
    if (ch < phase.size()) phase[ch] = std::arg(z);
  }
  g.dominant_amp = std::sqrt(amp_sq / static_cast<double>(n));
  g.sync = static_cast<double>(synced) / static_cast<double>(n);

  // effective dimensionality: the participation ratio of the covariance's eigenvalues
  w.cov.noalias() = c.transpose() * c / static_cast<double>(k);
  w.eig.compute(w.cov, Eigen::EigenvaluesOnly);
  if (w.eig.info() == Eigen::Success) {
    const auto l = w.eig.eigenvalues().cwiseMax(0.0);
    const double sq = l.squaredNorm();
    g.participation = sq > 1e-24 ? l.sum() * l.sum() / sq : 0.0;
  }
  return g;
}

double FeatureWorkspace::predictive_information(std::span<const double> samples, std::size_t k) {
  Impl& w = *impl_;
  const std::size_t n = w.n;
  if (k > w.pi_span || samples.size() < k * n || k < n + 3) return 0;
  const auto pairs = static_cast<Eigen::Index>(k - 1);
  Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> x(
      samples.data(), static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(n));

  // x_t and x_{t+1}, each centred
  auto a = w.past.topRows(pairs);
  auto b = w.future.topRows(pairs);
  a = x.topRows(pairs);
  b = x.bottomRows(pairs);
  a.rowwise() -= a.colwise().mean().eval();
  b.rowwise() -= b.colwise().mean().eval();

  // covariances with a small ridge, and the residual of the linear regression of x_{t+1} on x_t
  const double scale = 1.0 / static_cast<double>(pairs);
  constexpr double kRidge = 1e-6;
  const auto id =
      Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  w.sxx.noalias() = a.transpose() * a * scale;
  w.sxx += kRidge * id;
  w.syy.noalias() = b.transpose() * b * scale;
  w.syy += kRidge * id;
  w.sxy.noalias() = a.transpose() * b * scale;
  w.llt.compute(w.sxx);
  if (w.llt.info() != Eigen::Success) return 0;
  w.solved = w.llt.solve(w.sxy);
  w.residual = w.syy;
  w.residual.noalias() -= w.sxy.transpose() * w.solved;
  w.residual += kRidge * id;
  const auto det_y = w.log_det(w.syy);
  const auto det_r = w.log_det(w.residual);
  if (!det_y || !det_r) return 0;
  return std::max(0.0, 0.5 * (*det_y - *det_r));
}

}  // namespace playful::sim
