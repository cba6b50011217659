// dep.cpp: the DEP brain. One step: smooth the sensors, correlate the velocity now (through the
// inverse model) with the velocity theta steps back into the low-passed C_upd, normalise it into
// C, let the bias drift back towards zero output, act, and (if epsM > 0) learn the inverse model.
#include "playful/control/dep.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "base/json_reader.hpp"
#include "inspect.hpp"
#include "state_json.hpp"

namespace playful::control {

void DepConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void DepConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.real(p + "urate", urate, {0, 1}, "1/step", "rate of the low-pass filter of C_upd; 0 freezes C");
  t.integer(p + "timedist", timedist, {1, 100}, "steps", "lag between the correlated velocities");
  t.real(p + "kappa", kappa, {0, 1000}, "-", "loop gain after normalisation (synboost)");
  t.choice(
      p + "norm", norm,
      {{"individual", DepNorm::individual}, {"global", DepNorm::global}, {"none", DepNorm::none}},
      "normalisation of C: rows of C M^T at 0.3 kappa, |C M^T| = kappa, or none");
  t.real(p + "epsh", epsh, {0, 10}, "1/step", "rate of the bias homeostasis");
  t.real(p + "epsM", epsM, {0, 10}, "1/step", "inverse model learning rate; 0 keeps M");
  t.integer(p + "s4avg", s4avg, {1, 1000}, "steps", "sensor smoothing; 1 is off");
  t.real(p + "regularization", regularization, {0, 30}, "-",
         "the normalisation's regulariser is 10^-this");
  t.real(p + "init_feedback", init_feedback, {-10, 10}, "-", "C_upd starts as this times I");
  t.flag(p + "learning", learning, "false: C_upd, h and M are frozen");
  t.flag(p + "inspect_all", inspect_all, "inspect every entry of C, C_upd and M");
  t.integer(p + "inspect_block", inspect_block, {0, 1000}, "-",
            "leading block of each matrix inspected besides the diagonal");
}

Dep::Dep(std::size_t n, std::size_t m, const DepConfig& config)
    : Controller(n, m),
      cfg_(config),
      n_(static_cast<Eigen::Index>(n)),
      m_(static_cast<Eigen::Index>(m)),
      slots_(static_cast<std::uint64_t>(config.timedist) + 2),
      reg_(std::pow(10.0, -config.regularization)),
      eig_(static_cast<Eigen::Index>(n)) {
  cfg_.validate();

  // the inverse model: the identity, or two stacked ones for sensors that come twice
  M_.setZero(m_, n_);
  for (Eigen::Index i = 0; i < m_; ++i) {
    if (i < n_) M_(i, i) = 1;
    if (n_ >= 2 * m_) M_(i, i + m_) = 1;
  }
  C_upd_ = Eigen::MatrixXd::Identity(m_, n_) * cfg_.init_feedback;
  C_.setZero(m_, n_);
  h_.setZero(m_);
  x_smooth_.setZero(n_);
  const auto slots = static_cast<Eigen::Index>(slots_);
  x_buf_.setZero(n_, slots);
  y_buf_.setZero(m_, slots);
  chi_.setZero(n_);
  v_.setZero(n_);
  mu_.setZero(m_);
  z_.setZero(m_);
  ydot_.setZero(m_);
  xi_.setZero(m_);
  R_.setZero(m_, m_);
  dM_.setZero(m_, n_);
  L_.setZero(n_, n_);
  normalise();
  build_inspectables();
  // the eigen solver runs once, so that a copied brain copies a solver with a status
  (void)unstable_modes();
}

void Dep::normalise() {
  // R = C_upd M^T (m x m) is the loop's gain through the model; C is C_upd scaled to a fixed one
  R_.noalias() = C_upd_ * M_.transpose();
  switch (cfg_.norm) {
    case DepNorm::individual:
      for (Eigen::Index i = 0; i < m_; ++i)
        C_.row(i) = C_upd_.row(i) * (0.3 * cfg_.kappa / (R_.row(i).norm() + reg_));
      break;
    case DepNorm::global:
      norming_ = R_.norm();
      C_ = (C_upd_ * (cfg_.kappa / (norming_ + reg_))).cwiseMax(-5.0).cwiseMin(5.0);
      break;
    case DepNorm::none:
      C_ = C_upd_ * cfg_.kappa;
      break;
  }
  if (cfg_.norm != DepNorm::global) norming_ = R_.norm();
}

void Dep::step(std::span<const double> x, std::span<double> y) { run(x, y, cfg_.learning); }

void Dep::step_no_learning(std::span<const double> x, std::span<double> y) { run(x, y, false); }

void Dep::run(std::span<const double> x, std::span<double> y, bool learn) {
  check_sizes(x, y);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw NumericalError("dep: sensor " + std::to_string(i) + " is " +
                           (std::isnan(x[i]) ? "nan" : (x[i] > 0 ? "inf" : "-inf")));

  // the smoothed sensors into the history
  const Eigen::Map<const Eigen::VectorXd> xt(x.data(), n_);
  if (t_ == 0)
    x_smooth_ = xt;
  else
    x_smooth_ += (xt - x_smooth_) / static_cast<double>(cfg_.s4avg);
  const Eigen::Index now = slot(t_);
  x_buf_.col(now) = x_smooth_;

  // the rule: C_upd <- C_upd + u (M x'(t) x'(t - theta)^T - C_upd), then normalised into C
  const auto theta = static_cast<std::uint64_t>(cfg_.timedist);
  if (learn && t_ >= theta + 1) {
    chi_ = x_buf_.col(now) - x_buf_.col(slot(t_ - 1));
    v_ = x_buf_.col(slot(t_ - theta)) - x_buf_.col(slot(t_ - theta - 1));
    mu_.noalias() = M_ * chi_;
    C_upd_ *= 1 - cfg_.urate;
    C_upd_.noalias() += cfg_.urate * mu_ * v_.transpose();
    normalise();
  }

  // the bias drifts so that the mean output goes back to zero
  if (learn && t_ >= 1) {
    const auto last = y_buf_.col(slot(t_ - 1));
    for (Eigen::Index i = 0; i < m_; ++i)
      h_(i) -= std::clamp(cfg_.epsh * last(i), -0.05, 0.05) + 0.001 * h_(i);
  }

  // act
  z_.noalias() = C_ * x_smooth_;
  z_ += h_;
  for (Eigen::Index i = 0; i < m_; ++i) {
    const double yi = std::tanh(z_(i));
    y[static_cast<std::size_t>(i)] = yi;
    y_buf_(i, now) = yi;
  }

  // the inverse model's delta rule on velocities: y'(t - theta) ~ M x'(t)
  if (learn && cfg_.epsM > 0 && t_ >= theta + 1) {
    chi_ = x_buf_.col(now) - x_buf_.col(slot(t_ - 1));
    ydot_ = y_buf_.col(slot(t_ - theta)) - y_buf_.col(slot(t_ - theta - 1));
    xi_ = ydot_;
    xi_.noalias() -= M_ * chi_;
    dM_.noalias() = cfg_.epsM * xi_ * chi_.transpose();
    M_ += dM_.cwiseMax(-0.05).cwiseMin(0.05);
  }
  ++t_;
}

void Dep::build_inspectables() {
  names_ = {"norming"};
  entries_.clear();
  const bool all = cfg_.inspect_all;
  const Eigen::Index k = cfg_.inspect_block;
  inspect::matrix(names_, entries_, 'C', "C", m_, n_, all, k);
  inspect::matrix(names_, entries_, 'U', "Cupd", m_, n_, all, k);
  inspect::vector(names_, entries_, 'h', "h", m_);
  inspect::matrix(names_, entries_, 'M', "M", m_, n_, all, k);
}

const std::vector<std::string>& Dep::inspectable_names() const { return names_; }

void Dep::inspectables(std::span<double> out) const {
  if (out.size() != names_.size())
    throw std::invalid_argument("dep: " + std::to_string(out.size()) +
                                " inspectable slots, expected " + std::to_string(names_.size()));
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = entry_value(k);
}

double Dep::inspectable(std::size_t index) const {
  if (index >= names_.size())
    throw std::out_of_range("dep: inspectable " + std::to_string(index) + " of " +
                            std::to_string(names_.size()));
  return entry_value(index);
}

double Dep::entry_value(std::size_t k) const {
  // "norming" first, then the matrix and vector entries
  if (k == 0) return norming_;
  const Entry& e = entries_[k - 1];
  switch (e.what) {
    case 'C':
      return C_(e.i, e.j);
    case 'U':
      return C_upd_(e.i, e.j);
    case 'h':
      return h_(e.i);
    default:
      return M_(e.i, e.j);
  }
}

std::optional<int> Dep::unstable_modes() const {
  // the loop linearised at the last output: x' ~ M^T g'(z) C x
  L_.noalias() = M_.transpose() * (1 - z_.array().tanh().square()).matrix().asDiagonal() * C_;
  eig_.compute(L_, false);
  if (eig_.info() != Eigen::Success) return std::nullopt;
  return static_cast<int>((eig_.eigenvalues().cwiseAbs().array() > 1.0).count());
}

void Dep::set_filtered(const Eigen::MatrixXd& C_upd) {
  if (C_upd.rows() != m_ || C_upd.cols() != n_ || !C_upd.allFinite())
    throw std::invalid_argument("dep: set_filtered needs a finite m x n matrix");
  C_upd_ = C_upd;
  normalise();
}

void Dep::set_model(const Eigen::MatrixXd& M) {
  if (M.rows() != m_ || M.cols() != n_ || !M.allFinite())
    throw std::invalid_argument("dep: set_model needs a finite m x n matrix");
  M_ = M;
  normalise();
}

namespace {

constexpr const char* kFormat = "playful.dep.state";
constexpr int kVersion = 1;

}  // namespace

std::string Dep::state_json() const {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["n"] = n_;
  j["m"] = m_;
  j["config"] = state::config_json(cfg_, "dep");
  j["t"] = t_;
  j["C_upd"] = state::to_json_matrix(C_upd_);
  j["C"] = state::to_json_matrix(C_);
  j["h"] = state::to_json_vector(h_);
  j["M"] = state::to_json_matrix(M_);
  j["x_smooth"] = state::to_json_vector(x_smooth_);
  j["x_buffer"] = state::to_json_matrix(x_buf_);
  j["y_buffer"] = state::to_json_matrix(y_buf_);
  j["norming"] = norming_;
  return j.dump(1);
}

void Dep::restore_state_json(const std::string& text) {
  const std::string prefix = "dep state checkpoint: ";
  const nlohmann::json root = base::JsonReader::parse(text, prefix);
  const base::JsonReader r(root, prefix);
  r.check_header(kFormat, kVersion, "dep state");
  if (r.count("n") != static_cast<std::uint64_t>(n_) ||
      r.count("m") != static_cast<std::uint64_t>(m_))
    r.fail_plain(std::to_string(r.count("n")) + " sensors and " + std::to_string(r.count("m")) +
                 " motors, this brain has " + std::to_string(n_) + " and " + std::to_string(m_));
  Dep brain(static_cast<std::size_t>(n_), static_cast<std::size_t>(m_),
            state::read_config<DepConfig>(r, "dep"));
  const auto slots = static_cast<Eigen::Index>(brain.slots_);
  brain.t_ = r.count("t");
  brain.C_upd_ = state::matrix(r, "C_upd", m_, n_);
  brain.C_ = state::matrix(r, "C", m_, n_);
  brain.h_ = state::vector(r, "h", m_);
  brain.M_ = state::matrix(r, "M", m_, n_);
  brain.x_smooth_ = state::vector(r, "x_smooth", n_);
  brain.x_buf_ = state::matrix(r, "x_buffer", n_, slots);
  brain.y_buf_ = state::matrix(r, "y_buffer", m_, slots);
  brain.norming_ = r.real("norming");
  *this = std::move(brain);
}

}  // namespace playful::control
