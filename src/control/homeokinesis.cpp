#include "playful/control/homeokinesis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "inspect.hpp"

namespace playful::control {

namespace {

// elementwise clip of an update to [-limit, limit]
template <class Derived>
auto clipped(const Eigen::MatrixBase<Derived>& d, double limit) {
  return d.cwiseMax(-limit).cwiseMin(limit);
}

// the same answer as allFinite(): d - d is 0 for a finite entry and nan otherwise, and a sum
// vectorises where allFinite()'s elementwise comparison does not
template <class Derived>
bool finite(const Eigen::MatrixBase<Derived>& d) {
  return (d.array() - d.array()).sum() == 0;
}

}  // namespace

void HomeokinesisConfig::validate(const std::string& prefix) const {
  validate_bound(*this, prefix);
}

void HomeokinesisConfig::bind(ParamTable& t, const std::string& p) {
  const std::vector<std::pair<std::string, ErrorNorm>> norms = {
      {"plain", ErrorNorm::plain}, {"root", ErrorNorm::root}, {"log", ErrorNorm::log}};
  t.real(p + ".epsC", epsC, {0, 10}, "1/step", "controller learning rate (0 freezes C, h)");
  t.real(p + ".c0", c0, {-10, 10}, "-",
         "initial feedback strength, C = c0 I; below 1 the body rests at start");
  t.real(p + ".lambda", lambda, Range::positive(10), "-", "regulariser of (L L^T + lambda I)^-1");
  t.real(p + ".cmax", cmax, Range::positive(10), "-", "elementwise clip of one update of C");
  t.real(p + ".hmax", hmax, Range::positive(10), "-", "elementwise clip of one update of h");
  t.choice(p + ".ctrl_norm", ctrl_norm, norms, "controller step normalisation by |v|");
  t.real(p + ".creativity", creativity, {-1, 2}, "-",
         "act and learn at x + creativity v_avg (0: plain rule)");
  t.real(p + ".v_avg_rate", v_avg_rate, Range::positive(1), "1/step", "averaging rate of v_avg");
  t.real(p + ".harmony", harmony, {0, 10}, "-",
         "weight of C, h descending |xi|^2/2 through y (0: plain rule)");
  t.real(p + ".epsA", epsA, {0, 10}, "1/step", "model learning rate (0 freezes A, S, b)");
  t.real(p + ".amax", amax, Range::positive(10), "-", "elementwise clip of one update of A, S, b");
  t.real(p + ".damping", damping, {0, 1}, "1/step",
         "relaxation of A, S, b towards their initial values");
  t.real(p + ".factorS", factorS, {0, 10}, "-",
         "learning-rate factor of S (0: plain model without S)");
  t.real(p + ".factorb", factorb, {0, 10}, "-", "learning-rate factor of b (0: no model bias)");
  t.choice(p + ".model_norm", model_norm, norms, "model step normalisation by |xi|");
  t.real(p + ".root_scale", root_scale, Range::positive(100), "-",
         "root normalisation: step times root_scale / sqrt(e^2 + norm_eps)");
  t.real(p + ".log_scale", log_scale, Range::positive(100), "-",
         "log normalisation: step times log_scale / (e^2 + norm_eps)");
  t.real(p + ".norm_eps", norm_eps, Range::positive(1), "-",
         "floor under e^2 in the root and log normalisations");
  t.integer(p + ".steps4Delay", steps4Delay, {1, 100}, "steps",
            "delay d: learn at x_{t-d}, y_{t-d}");
  t.integer(p + ".steps4Averaging", steps4Averaging, {1, 100}, "steps",
            "act on the mean of this many sensor vectors");
  t.flag(p + ".learning", learning, "learn (false: frozen, step() does not change C, h, A, S, b)");
  t.integer(p + ".feedback_every", feedback_every, {1, 1000000}, "steps",
            "compute the spectral radius of L every this many steps");
  t.flag(p + ".inspect_all", inspect_all,
         "inspect every matrix entry (else diagonals and a leading block)");
  t.integer(p + ".inspect_block", inspect_block, {0, 1000}, "-",
            "size of the inspected leading block of each matrix");
}

TleWorkspace::TleWorkspace(std::size_t n_sensors, std::size_t m_motors) {
  const auto n = static_cast<Eigen::Index>(n_sensors);
  const auto m = static_cast<Eigen::Index>(m_motors);
  z.setZero(m);
  y.setZero(m);
  gp.setZero(m);
  AG.setZero(n, m);
  L.setZero(n, n);
  M.setZero(n, n);
  // computed once on the identity: sizes the factor and sets its status, which Eigen leaves
  // uninitialised (copying an uncomputed factor reads it)
  llt.compute(Eigen::MatrixXd::Identity(n, n));
  chi.setZero(n);
  v.setZero(n);
  mu.setZero(m);
  Cv.setZero(m);
  rho.setZero(m);
  dE_dC.setZero(m, n);
  dE_dh.setZero(m);
}

void TleWorkspace::evaluate(const Eigen::MatrixXd& C, const Eigen::VectorXd& h,
                            const Eigen::MatrixXd& A, const Eigen::MatrixXd& S,
                            const Eigen::VectorXd& x, const Eigen::VectorXd& xi, double lambda) {
  // controller at the learning point: z = C x + h, y = g(z), g' = 1 - y^2
  z.noalias() = C * x;
  z += h;
  y = z.array().tanh();
  gp = 1.0 - y.array().square();

  // loop jacobian L = A G' C + S
  AG.noalias() = A * gp.asDiagonal();
  L.noalias() = AG * C;
  L += S;

  // chi = (L L^T + lambda I)^{-1} xi, v = L^T chi
  M.noalias() = L * L.transpose();
  M.diagonal().array() += lambda;
  llt.compute(M);
  if (llt.info() != Eigen::Success) {
    // lambda too small for the scale of L: no direction to learn in
    chi.setZero();
    v.setZero();
    mu.setZero();
    Cv.setZero();
    rho.setZero();
    dE_dC.setZero();
    dE_dh.setZero();
    E = 0;
    E_lambda = 0;
    return;
  }
  chi = xi;
  llt.solveInPlace(chi);
  v.noalias() = L.transpose() * chi;

  // error: E = v^T v, E_lambda = xi^T chi
  E = v.squaredNorm();
  E_lambda = xi.dot(chi);

  // gradient: mu = G' A^T chi, rho = mu y (C v), dE/dC = -2 mu v^T + 4 rho x^T, dE/dh = 4 rho
  mu.noalias() = A.transpose() * chi;
  mu.array() *= gp.array();
  Cv.noalias() = C * v;
  rho = mu.cwiseProduct(y).cwiseProduct(Cv);
  dE_dC.noalias() = -2.0 * mu * v.transpose();
  dE_dC.noalias() += 4.0 * rho * x.transpose();
  dE_dh = 4.0 * rho;
}

TleGradient tle_gradient(const Eigen::MatrixXd& C, const Eigen::VectorXd& h,
                         const Eigen::MatrixXd& A, const Eigen::MatrixXd& S,
                         const Eigen::VectorXd& x, const Eigen::VectorXd& xi, double lambda) {
  const auto m = C.rows();
  const auto n = C.cols();
  if (h.size() != m || A.rows() != n || A.cols() != m || S.rows() != n || S.cols() != n ||
      x.size() != n || xi.size() != n)
    throw std::invalid_argument("tle_gradient: inconsistent shapes");
  TleWorkspace ws(static_cast<std::size_t>(n), static_cast<std::size_t>(m));
  ws.evaluate(C, h, A, S, x, xi, lambda);
  return {ws.E, ws.E_lambda, ws.dE_dC, ws.dE_dh, ws.v};
}

Homeokinesis::Homeokinesis(std::size_t n, std::size_t m, const HomeokinesisConfig& config)
    : Controller(n, m),
      cfg_(config),
      n_(static_cast<Eigen::Index>(n)),
      m_(static_cast<Eigen::Index>(m)),
      buffer_size_(0),
      ws_(n, m),
      eig_(static_cast<Eigen::Index>(n)) {
  cfg_.validate();
  buffer_size_ = static_cast<std::uint64_t>(std::max(cfg_.steps4Delay + 1, cfg_.steps4Averaging));

  // juvenile state: C = c0 I, h = 0, A = I, S = 0, b = 0
  C_ = cfg_.c0 * Eigen::MatrixXd::Identity(m_, n_);
  h_.setZero(m_);
  A_ = Eigen::MatrixXd::Identity(n_, m_);
  S_.setZero(n_, n_);
  b_.setZero(n_);
  A0_ = A_;
  S0_ = S_;
  b0_ = b_;
  v_avg_.setZero(n_);

  // history and step buffers
  const auto slots = static_cast<Eigen::Index>(buffer_size_);
  x_buf_.setZero(n_, slots);
  y_buf_.setZero(m_, slots);
  xi_.setZero(n_);
  x_learn_.setZero(n_);
  x_act_.setZero(n_);
  z_act_.setZero(m_);
  Atxi_.setZero(m_);
  dC_.setZero(m_, n_);
  dA_.setZero(n_, m_);
  dS_.setZero(n_, n_);
  dh_.setZero(m_);
  db_.setZero(n_);
  teach_y_.setZero(m_);
  teach_delta_.setZero(m_);
  teach_step_.setZero(m_);
  teach_rhs_.setZero(n_);
  teach_R_.setZero(m_, m_);
  teach_M_.setZero(m_, m_);
  teach_AtA_.setZero(m_, m_);
  // the teaching's solver factors once here, so that a copy of a brain never taught copies a
  // status that is set (as the feedback's solver below)
  teach_llt_.compute(Eigen::MatrixXd::Identity(m_, m_));

  // the loop as it stands at rest, its feedback solved once (a brain is copied on restore, and
  // an eigen solver that never ran has no status to copy)
  feedback_L_.setZero(n_, n_);
  ws_.evaluate(C_, h_, A_, S_, x_learn_, xi_, cfg_.lambda);
  sample_feedback();
  feedback();
  build_inspectables();
}

void Homeokinesis::build_inspectables() {
  names_ = {"E", "xi_norm", "feedback"};
  entries_.clear();
  const bool all = cfg_.inspect_all;
  const Eigen::Index k = cfg_.inspect_block;
  inspect::matrix(names_, entries_, 'C', "C", m_, n_, all, k);
  inspect::vector(names_, entries_, 'h', "h", m_);
  inspect::matrix(names_, entries_, 'A', "A", n_, m_, all, k);
  inspect::matrix(names_, entries_, 'S', "S", n_, n_, all, k);
  inspect::vector(names_, entries_, 'b', "b", n_);
}

const std::vector<std::string>& Homeokinesis::inspectable_names() const { return names_; }

void Homeokinesis::inspectables(std::span<double> out) const {
  if (out.size() != names_.size())
    throw std::invalid_argument("homeokinesis: " + std::to_string(out.size()) +
                                " inspectable slots, expected " + std::to_string(names_.size()));
  out[0] = E_;
  out[1] = xi_norm_;
  out[2] = feedback();
  for (std::size_t k = 0; k < entries_.size(); ++k) out[k + 3] = entry_value(k);
}

double Homeokinesis::inspectable(std::size_t index) const {
  if (index >= names_.size())
    throw std::out_of_range("homeokinesis: inspectable " + std::to_string(index) + " of " +
                            std::to_string(names_.size()));
  switch (index) {
    case 0:
      return E_;
    case 1:
      return xi_norm_;
    case 2:
      return feedback();
    default:
      return entry_value(index - 3);
  }
}

double Homeokinesis::entry_value(std::size_t k) const {
  const Entry& e = entries_[k];
  switch (e.what) {
    case 'C':
      return C_(e.i, e.j);
    case 'h':
      return h_(e.i);
    case 'A':
      return A_(e.i, e.j);
    case 'S':
      return S_(e.i, e.j);
    default:
      return b_(e.i);
  }
}

void Homeokinesis::set_controller(const Eigen::MatrixXd& C, const Eigen::VectorXd& h) {
  if (C.rows() != m_ || C.cols() != n_ || h.size() != m_)
    throw std::invalid_argument("homeokinesis: set_controller needs C of m x n and h of m");
  if (!C.allFinite() || !h.allFinite())
    throw std::invalid_argument("homeokinesis: set_controller with non-finite values");
  C_ = C;
  h_ = h;
}

void Homeokinesis::set_model(const Eigen::MatrixXd& A, const Eigen::MatrixXd& S,
                             const Eigen::VectorXd& b) {
  if (A.rows() != n_ || A.cols() != m_ || S.rows() != n_ || S.cols() != n_ || b.size() != n_)
    throw std::invalid_argument("homeokinesis: set_model needs A of n x m, S of n x n and b of n");
  if (!A.allFinite() || !S.allFinite() || !b.allFinite())
    throw std::invalid_argument("homeokinesis: set_model with non-finite values");
  A_ = A;
  S_ = S;
  b_ = b;
}

double Homeokinesis::norm_factor(ErrorNorm kind, double e2, const HomeokinesisConfig& cfg) {
  switch (kind) {
    case ErrorNorm::root:
      return cfg.root_scale / std::sqrt(e2 + cfg.norm_eps);
    case ErrorNorm::log:
      return cfg.log_scale / (e2 + cfg.norm_eps);
    default:
      return 1.0;
  }
}

void Homeokinesis::step(std::span<const double> x, std::span<double> y) {
  run(x, y, cfg_.learning);
}

void Homeokinesis::step_no_learning(std::span<const double> x, std::span<double> y) {
  run(x, y, false);
}

void Homeokinesis::run(std::span<const double> x, std::span<double> y, bool learn) {
  check_sizes(x, y);

  // reject a faulty body before anything is stored or learned
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw NumericalError("homeokinesis: sensor " + std::to_string(i) + " is " +
                           (std::isnan(x[i]) ? "nan" : (x[i] > 0 ? "inf" : "-inf")));

  // remember x_t
  const Eigen::Index now = slot(t_);
  x_buf_.col(now) = Eigen::Map<const Eigen::VectorXd>(x.data(), n_);

  const auto d = static_cast<std::uint64_t>(cfg_.steps4Delay);
  if (t_ >= d) {
    const Eigen::Index past = slot(t_ - d);

    // model error xi = x_t - (A y_{t-d} + S x_{t-d} + b), with the old model
    xi_ = x_buf_.col(now) - b_;
    xi_.noalias() -= A_ * y_buf_.col(past);
    xi_.noalias() -= S_ * x_buf_.col(past);
    xi_norm_ = xi_.norm();

    // time loop error and its gradient at the delayed point (shifted by creativity)
    x_learn_ = x_buf_.col(past) + cfg_.creativity * v_avg_;
    ws_.evaluate(C_, h_, A_, S_, x_learn_, xi_, cfg_.lambda);
    E_ = ws_.E;
    v_avg_ += cfg_.v_avg_rate * (ws_.v - v_avg_);

    if (learn) {
      learn_controller(norm_factor(cfg_.ctrl_norm, ws_.E, cfg_));
      learn_model(past, norm_factor(cfg_.model_norm, xi_norm_ * xi_norm_, cfg_));
    }
    if (t_ % static_cast<std::uint64_t>(cfg_.feedback_every) == 0) sample_feedback();
  }

  // act on the mean of the last steps4Averaging sensor vectors
  const std::uint64_t k =
      std::min<std::uint64_t>(static_cast<std::uint64_t>(cfg_.steps4Averaging), t_ + 1);
  x_act_.setZero();
  for (std::uint64_t i = 0; i < k; ++i) x_act_ += x_buf_.col(slot(t_ - i));
  x_act_ /= static_cast<double>(k);
  x_act_ += cfg_.creativity * v_avg_;
  z_act_.noalias() = C_ * x_act_;
  z_act_ += h_;
  for (Eigen::Index i = 0; i < m_; ++i) {
    const double yi = std::isnan(z_act_(i)) ? 0.0 : std::tanh(z_act_(i));
    y_buf_(i, now) = yi;
    y[static_cast<std::size_t>(i)] = yi;
  }
  // a teaching signal holds for one step, learned from or not
  teach_gain_ = 0;
  ++t_;
}

void Homeokinesis::set_learning_factor(double factor) {
  learning_factor_ = std::isfinite(factor) ? std::clamp(factor, 0.0, 10.0) : 1.0;
}

void Homeokinesis::set_motor_teaching(std::span<const double> target, double gain) {
  if (target.size() != static_cast<std::size_t>(m_))
    throw std::invalid_argument("homeokinesis: motor teaching of " + std::to_string(target.size()) +
                                " values for " + std::to_string(m_) + " motors");
  for (Eigen::Index i = 0; i < m_; ++i)
    teach_y_(i) = std::clamp(target[static_cast<std::size_t>(i)], -kTeachLimit, kTeachLimit);
  teach_gain_ = std::isfinite(gain) && gain > 0 && teach_y_.allFinite() ? gain : 0.0;
}

void Homeokinesis::set_sensor_teaching(std::span<const double> target, double gain) {
  if (target.size() != static_cast<std::size_t>(n_))
    throw std::invalid_argument("homeokinesis: sensor teaching of " +
                                std::to_string(target.size()) + " values for " +
                                std::to_string(n_) + " sensors");
  // the motor output that the self-model says gives `target` from the last sensors
  teach_rhs_ = Eigen::Map<const Eigen::VectorXd>(target.data(), n_) - b_;
  if (t_ >= 1) teach_rhs_.noalias() -= S_ * x_buf_.col(slot(t_ - 1));
  teach_AtA_.noalias() = A_.transpose() * A_;
  teach_AtA_.diagonal().array() += kTeachRegulariser;
  teach_llt_.compute(teach_AtA_);
  teach_step_.noalias() = A_.transpose() * teach_rhs_;
  teach_llt_.solveInPlace(teach_step_);
  set_motor_teaching(std::span<const double>(teach_step_.data(), teach_step_.size()), gain);
}

void Homeokinesis::add_teaching() {
  // the error of the last motor output, through g': delta = G' (y_G - y)
  const Eigen::Index last = slot(t_ - 1);
  const auto y = y_buf_.col(last);
  teach_delta_ = (1.0 - y.array().square()) * (teach_y_ - y).array();
  // the metric P = ((G' R)(G' R)^T + reg I)^{-1}, R = C A: the step in motor space that moves
  // the motor output the most for its size, as in lpzrobots' SeMoX and InvertMotorNStep
  teach_R_.noalias() = C_ * A_;
  for (Eigen::Index i = 0; i < m_; ++i) teach_R_.row(i) *= 1.0 - y(i) * y(i);
  teach_M_.noalias() = teach_R_ * teach_R_.transpose();
  teach_M_.diagonal().array() += kTeachRegulariser;
  teach_llt_.compute(teach_M_);
  teach_step_ = teach_delta_;
  teach_llt_.solveInPlace(teach_step_);
  // dC += gain epsC P delta x^T, dh += gain epsC P delta
  const double rate = teach_gain_ * cfg_.epsC;
  dC_.noalias() += rate * teach_step_ * x_buf_.col(last).transpose();
  dh_ += rate * teach_step_;
}

void Homeokinesis::learn_controller(double factor) {
  // descend the time loop error: dC = -epsC/2 dE/dC = epsC (mu v^T - 2 rho x^T), dh = -2 epsC rho
  const double rate = -0.5 * cfg_.epsC * factor * learning_factor_;
  dC_ = rate * ws_.dE_dC;
  dh_ = rate * ws_.dE_dh;

  // harmony: C and h also descend |xi|^2 / 2 through y = g(C x + h)
  if (cfg_.harmony != 0) {
    Atxi_.noalias() = A_.transpose() * xi_;
    Atxi_.array() *= ws_.gp.array();
    dC_.noalias() += (cfg_.epsC * cfg_.harmony) * Atxi_ * x_learn_.transpose();
    dh_ += (cfg_.epsC * cfg_.harmony) * Atxi_;
  }

  // a teaching signal joins the step, unscaled by the reward
  if (teach_gain_ > 0 && t_ >= 1) add_teaching();

  // clip elementwise and apply
  if (!finite(dC_) || !finite(dh_)) {
    ++skipped_;
    return;
  }
  C_ += clipped(dC_, cfg_.cmax);
  h_ += clipped(dh_, cfg_.hmax);
}

void Homeokinesis::learn_model(Eigen::Index past, double factor) {
  // delta rule on xi with damping towards the initial model
  const double rate = cfg_.epsA * factor;
  dA_.noalias() = rate * xi_ * y_buf_.col(past).transpose();
  dA_ -= cfg_.damping * (A_ - A0_);
  dS_.noalias() = (rate * cfg_.factorS) * xi_ * x_buf_.col(past).transpose();
  dS_ -= cfg_.damping * (S_ - S0_);
  db_ = (rate * cfg_.factorb) * xi_;
  db_ -= cfg_.damping * (b_ - b0_);

  // clip elementwise and apply
  if (!finite(dA_) || !finite(dS_) || !finite(db_)) {
    ++skipped_;
    return;
  }
  A_ += clipped(dA_, cfg_.amax);
  S_ += clipped(dS_, cfg_.amax);
  b_ += clipped(db_, cfg_.amax);
}

void Homeokinesis::sample_feedback() {
  // keep L for the solve when the value is read
  feedback_L_ = ws_.L;
  feedback_stale_ = true;
}

double Homeokinesis::feedback() const {
  // spectral radius of the sampled L (the eigen solver was sized at construction)
  if (feedback_stale_) {
    eig_.compute(feedback_L_, false);
    if (eig_.info() == Eigen::Success) {
      feedback_ = eig_.eigenvalues().cwiseAbs().maxCoeff();
      unstable_ = static_cast<int>((eig_.eigenvalues().cwiseAbs().array() > 1.0).count());
    }
    feedback_stale_ = false;
  }
  return feedback_;
}

std::optional<int> Homeokinesis::unstable_modes() const {
  feedback();
  return unstable_;
}

void OneDimConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void OneDimConfig::bind(ParamTable& t, const std::string& p) {
  t.real(p + ".step_time", step_time, Range::positive(10), "s",
         "the simulated time one step of the loop stands for");
  noise.bind(t, p + ".noise");
  // the length comes from the program (--simtime), not from a parameter
  t.check([this, p] {
    if (steps < 1 || steps > 1000000000)
      throw InputError(p + ": " + std::to_string(steps) + " steps is out of range [1, 1000000000]");
  });
}

HomeokinesisConfig one_dim_controller_config() {
  HomeokinesisConfig c;
  c.c0 = 0.1;
  c.epsC = 0.1;
  c.epsA = 0.1;
  c.cmax = 0.05;
  c.hmax = 0.05;
  c.amax = 0.05;
  c.factorS = 0;
  c.factorb = 0;
  return c;
}

std::vector<OneDimSample> run_one_dim(const OneDimConfig& config,
                                      const HomeokinesisConfig& controller, std::uint64_t seed,
                                      std::uint64_t record_every) {
  config.validate();
  if (record_every == 0) throw InputError("one_dim: record_every must be positive");
  Homeokinesis brain(1, 1, controller);
  Noise noise(1, config.noise, seed);
  std::vector<OneDimSample> samples;
  samples.reserve(static_cast<std::size_t>(config.steps / record_every));

  // start at rest, disturbed by one noise sample
  double x = 0;
  noise.add({&x, 1});
  double y = 0;
  double sum_x2 = 0;
  double sum_n2 = 0;
  double sum_e = 0;
  double sum_xi = 0;
  std::uint64_t count = 0;
  for (std::uint64_t s = 1; s <= config.steps; ++s) {
    // sense, control, and the body: x_{t+1} = y_t + noise
    brain.step({&x, 1}, {&y, 1});
    double u = 0;
    noise.add({&u, 1});
    x = y + u;

    // record the window's RMS amplitude and mean errors
    sum_x2 += x * x;
    sum_n2 += u * u;
    sum_e += brain.E();
    sum_xi += brain.xi_norm();
    ++count;
    if (s % record_every == 0) {
      const auto c = static_cast<double>(count);
      samples.push_back({s, brain.C()(0, 0), brain.h()(0), std::sqrt(sum_x2 / c),
                         std::sqrt(sum_n2 / c), brain.E(), brain.xi_norm(), sum_e / c, sum_xi / c});
      sum_x2 = sum_n2 = sum_e = sum_xi = 0;
      count = 0;
    }
  }
  return samples;
}

}  // namespace playful::control
