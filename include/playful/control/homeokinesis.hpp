// homeokinesis.hpp: the homeokinetic brain. A controller y = tanh(C x + h) and a self-model
// x' = A y + S x + b, both learned at every control step: the model by the delta rule on its
// prediction error xi, the controller by descending the time loop error E = v^T v, where v is the
// virtual sensor shift that would explain xi through the modelled loop (docs/controller.md).
// Also: the analytic TLE gradient as a public building block, saved state, and the
// one-dimensional test loop x' = y + noise shared by the one_dim program and the tests.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "playful/control/controller.hpp"
#include "playful/control/noise.hpp"
#include "playful/params.hpp"

namespace playful::control {

/// How a learning step is scaled by the size of its error (docs/controller.md, "Controller
/// learning": ctrl_norm).
enum class ErrorNorm {
  plain,  ///< descend E itself: the step grows with the error
  root,   ///< descend sqrt(E): step times root_scale / sqrt(e^2 + norm_eps)
  log,    ///< descend log E: step times log_scale / (e^2 + norm_eps)
};

/// Parameters of the homeokinetic controller and its self-model. Shapes: n sensors, m motors;
/// "step" means one control step. bind() declares each member's range and unit (--params).
struct HomeokinesisConfig {
  // controller learning
  /// controller learning rate, 1/step; 0 freezes C and h
  double epsC = 0.1;
  /// initial feedback strength: C = c0 I (m x n); subcritical (< 1): the body rests at start
  double c0 = 0.2;
  /// regulariser of (L L^T + lambda I)^{-1}; keeps a singular L finite
  double lambda = 1e-4;
  /// elementwise clip of one update of C
  double cmax = 0.05;
  /// elementwise clip of one update of h
  double hmax = 0.05;
  /// normalisation of the controller step by |v|
  ErrorNorm ctrl_norm = ErrorNorm::plain;
  /// Sox creativity: the controller acts and learns at x + creativity v_avg; 0 is the plain rule
  double creativity = 0;
  /// v_avg += v_avg_rate (v - v_avg) every learning step, 1/step
  double v_avg_rate = 0.1;
  /// weight of the harmony term: C, h also descend |xi|^2 / 2 through y; 0 is the plain rule
  double harmony = 0;

  // model learning
  /// model learning rate, 1/step; 0 freezes A, S, b
  double epsA = 0.1;
  /// elementwise clip of one update of A, S and b
  double amax = 0.05;
  /// model damping: A, S, b relax towards their initial values at this rate, 1/step
  double damping = 1e-5;
  /// learning-rate factor of S (x' = A y + S x + b); 0 keeps S = 0 (plain model)
  double factorS = 1;
  /// learning-rate factor of the bias b; 0 keeps b = 0
  double factorb = 1;
  /// normalisation of the model step by |xi|
  ErrorNorm model_norm = ErrorNorm::plain;

  // normalisation constants
  /// "root" normalisation: step times root_scale / sqrt(e^2 + norm_eps)
  double root_scale = 0.1;
  /// "log" normalisation: step times log_scale / (e^2 + norm_eps)
  double log_scale = 0.01;
  /// floor under e^2 in the root and log normalisations
  double norm_eps = 1e-6;

  // timing
  /// d: the model predicts x_t from x_{t-d}, y_{t-d}; the controller learns at x_{t-d}, steps
  int steps4Delay = 1;
  /// the controller acts on the mean of the last steps4Averaging sensor vectors, steps
  int steps4Averaging = 1;

  // switches and monitoring
  /// false: step() behaves like step_no_learning() (frozen)
  bool learning = true;
  /// the "feedback" inspectable (spectral radius of L) is sampled every this many steps and
  /// computed when read, steps
  int feedback_every = 50;
  /// inspect every entry of C, h, A, S, b (else the diagonals and a leading block)
  bool inspect_all = false;
  /// size of the leading block of each matrix that is inspected besides the diagonal
  int inspect_block = 2;

  /// throws InputError naming the first bad member (its full key under `prefix`) and its value
  void validate(const std::string& prefix = "brain.homeokinesis") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "brain.homeokinesis");
};

/// The time loop error and its gradient with respect to C and h at one point, computed without
/// allocation once constructed. With L = A G' C + S (n x n), G' = diag(1 - tanh(z)^2), z = C x + h:
/// chi = (L L^T + lambda I)^{-1} xi, v = L^T chi, E = v^T v, E_lambda = xi^T (L L^T + lambda
/// I)^{-1} xi
/// (= E + lambda chi^T chi), mu = G' A^T chi, rho = mu * y * (C v) (elementwise), and exactly for
/// E_lambda with xi held fixed: dE/dC = -2 mu v^T + 4 rho x^T, dE/dh = 4 rho.
struct TleWorkspace {
  /// buffers for n sensors and m motors
  TleWorkspace(std::size_t n, std::size_t m);
  /// evaluates everything below at (C, h, A, S, x, xi, lambda); shapes m x n, m, n x m, n x n, n, n
  void evaluate(const Eigen::MatrixXd& C, const Eigen::VectorXd& h, const Eigen::MatrixXd& A,
                const Eigen::MatrixXd& S, const Eigen::VectorXd& x, const Eigen::VectorXd& xi,
                double lambda);

  Eigen::VectorXd z;                ///< C x + h (m)
  Eigen::VectorXd y;                ///< tanh(z) (m)
  Eigen::VectorXd gp;               ///< g'(z) = 1 - y^2 (m)
  Eigen::MatrixXd AG;               ///< A G' (n x m)
  Eigen::MatrixXd L;                ///< the loop Jacobian A G' C + S (n x n)
  Eigen::MatrixXd M;                ///< L L^T + lambda I (n x n)
  Eigen::LLT<Eigen::MatrixXd> llt;  ///< Cholesky factor of M
  Eigen::VectorXd chi;              ///< M^{-1} xi (n)
  Eigen::VectorXd v;                ///< L^T chi (n): the virtual sensor shift
  Eigen::VectorXd mu;               ///< G' A^T chi (m)
  Eigen::VectorXd Cv;               ///< C v (m)
  Eigen::VectorXd rho;              ///< mu * y * C v (m)
  Eigen::MatrixXd dE_dC;            ///< dE_lambda/dC (m x n)
  Eigen::VectorXd dE_dh;            ///< dE_lambda/dh (m)
  double E = 0;                     ///< v^T v
  double E_lambda = 0;              ///< xi^T M^{-1} xi
};

/// The gradient of the time loop error, as a value (allocates; for tests and tools).
struct TleGradient {
  double E = 0;           ///< v^T v
  double E_lambda = 0;    ///< xi^T (L L^T + lambda I)^{-1} xi, the function differentiated
  Eigen::MatrixXd dE_dC;  ///< dE_lambda/dC (m x n)
  Eigen::VectorXd dE_dh;  ///< dE_lambda/dh (m)
  Eigen::VectorXd v;      ///< the virtual sensor shift (n)
};

/// dE_lambda/dC and dE_lambda/dh at one point (xi held fixed); the same code the controller runs.
TleGradient tle_gradient(const Eigen::MatrixXd& C, const Eigen::VectorXd& h,
                         const Eigen::MatrixXd& A, const Eigen::MatrixXd& S,
                         const Eigen::VectorXd& x, const Eigen::VectorXd& xi, double lambda);

/// The homeokinetic controller (n sensors, m motors, n != m allowed). One step on receiving x_t:
/// model error xi = x_t - (A y_{t-d} + S x_{t-d} + b); controller learning at x_{t-d} by the TLE
/// gradient; model learning by the delta rule; act y_t = tanh(C x_smooth + h). Learning starts
/// once x_{t-d} and y_{t-d} exist. Deterministic: the same inputs give bit-identical results.
/// The step allocates nothing after construction.
class Homeokinesis : public Controller,
                     public Inspectable,
                     public Teachable,
                     public LearningModulated,
                     public Savable,
                     public TanhPolicy {
 public:
  /// a "juvenile" brain: C = c0 I, h = 0, A = I, S = 0, b = 0; validates the config (InputError)
  Homeokinesis(std::size_t n, std::size_t m, const HomeokinesisConfig& config = {});

  /// one step with learning (unless config.learning is false); a non-finite x throws
  /// NumericalError
  void step(std::span<const double> x, std::span<double> y) override;
  /// the same step with C, h, A, S, b held fixed (E and xi are still evaluated)
  void step_no_learning(std::span<const double> x, std::span<double> y) override;

  /// "E", "xi_norm", "feedback", then entries "C[i][j]", "h[i]", "A[i][j]", "S[i][j]", "b[i]"
  const std::vector<std::string>& inspectable_names() const override;
  /// the current values, in the order of inspectable_names()
  void inspectables(std::span<double> out) const override;
  /// one current value; only "feedback" costs an eigenvalue solve (see feedback())
  double inspectable(std::size_t index) const override;
  /// C and A
  BrainMatrices matrices() const override { return {{&C_, &A_}, {"C", "A"}}; }

  /// the parameters
  const HomeokinesisConfig& config() const { return cfg_; }
  /// controller matrix (m x n)
  const Eigen::MatrixXd& C() const override { return C_; }
  /// controller bias (m)
  const Eigen::VectorXd& h() const override { return h_; }
  /// model response to motors (n x m)
  const Eigen::MatrixXd& A() const { return A_; }
  /// model response to sensors (n x n)
  const Eigen::MatrixXd& S() const { return S_; }
  /// model bias (n)
  const Eigen::VectorXd& b() const { return b_; }
  /// sets C and h; throws std::invalid_argument on wrong shapes or non-finite entries
  void set_controller(const Eigen::MatrixXd& C, const Eigen::VectorXd& h);
  /// sets A, S and b; throws std::invalid_argument on wrong shapes or non-finite entries
  void set_model(const Eigen::MatrixXd& A, const Eigen::MatrixXd& S, const Eigen::VectorXd& b);

  /// control steps taken so far
  std::uint64_t steps() const { return t_; }
  /// time loop error v^T v of the last evaluated step
  double E() const { return E_; }
  /// |xi| of the last evaluated step
  double xi_norm() const { return xi_norm_; }
  /// spectral radius of the loop Jacobian L as sampled at the last multiple of feedback_every
  /// steps. The eigenvalue solve runs at the first read after a sample, so a sample nobody reads
  /// costs nothing; the result is cached inside this const call (concurrent readers of one brain
  /// need a lock). A solve that fails keeps the last value computed.
  double feedback() const;
  /// the number of eigenvalues of L with modulus above 1, from the same sample and solve as
  /// feedback()
  std::optional<int> unstable_modes() const override;
  /// scales the gradient part of the coming controller steps (C and h) by `factor` (clipped to
  /// [0, 10]); the model's learning and the harmony term stay as they are. It holds until it is
  /// set again and is not part of the saved state: the caller sets it before each step.
  void set_learning_factor(double factor) override;
  /// the factor set last (1 by default)
  double learning_factor() const { return learning_factor_; }
  /// motor teaching for the coming learning step (then dropped): with y the last motor output,
  /// x the sensors it came from and G' = diag(1 - y^2), the error delta = G' (target - y) is
  /// sent through the metric P = ((G' R)(G' R)^T + kTeachRegulariser I)^{-1}, R = C A, and
  /// dC += gain epsC P delta x^T, dh += gain epsC P delta are added to the step before its clip.
  /// Not scaled by the learning factor. Throws std::invalid_argument on a wrong size.
  void set_motor_teaching(std::span<const double> target, double gain) override;
  /// distal teaching: the motor target y_G = A^+ (target - S x - b), A^+ = (A^T A +
  /// kTeachRegulariser I)^{-1} A^T, x the last sensors, then as set_motor_teaching
  void set_sensor_teaching(std::span<const double> target, double gain) override;
  /// the motor target of the pending teaching, clipped (valid while teaching_gain() > 0)
  const Eigen::VectorXd& teaching_target() const { return teach_y_; }
  /// the gain of the pending teaching (0: none)
  double teaching_gain() const { return teach_gain_; }
  /// the regulariser of the teaching metric and of A^+
  static constexpr double kTeachRegulariser = 1e-3;
  /// motor targets are clipped to [-kTeachLimit, kTeachLimit]
  static constexpr double kTeachLimit = 0.95;
  /// the loop Jacobian L = A G' C + S of the last evaluated step (n x n)
  const Eigen::MatrixXd& loop_jacobian() const { return ws_.L; }
  /// learning steps skipped because an update came out non-finite (never expected)
  std::uint64_t skipped_updates() const { return skipped_; }

  /// the learned state, buffers, step count and parameters as JSON text (doubles round-trip
  /// exactly)
  std::string state_json() const override;
  /// continues from state_json() text of a brain with the same n and m (config included);
  /// throws InputError on malformed text or other sizes
  void restore_state_json(const std::string& text) override;
  /// writes state_json() to a file atomically (under "<file>.part", then renamed); throws
  /// InputError naming the file and strerror when it cannot be written
  void save_state(const std::filesystem::path& file) const;
  /// rebuilds a controller from state_json() text; throws InputError on malformed or wrong-shape
  /// input
  static Homeokinesis from_state_json(const std::string& text, const std::string& source = "state");
  /// reads a file written by save_state(); throws InputError on an unreadable, truncated or bad
  /// file
  static Homeokinesis load_state(const std::filesystem::path& file);

 private:
  void run(std::span<const double> x, std::span<double> y, bool learn);
  void learn_controller(double factor);
  void add_teaching();
  void learn_model(Eigen::Index past, double factor);
  void sample_feedback();
  void build_inspectables();
  double entry_value(std::size_t k) const;
  static double norm_factor(ErrorNorm kind, double e2, const HomeokinesisConfig& cfg);
  Eigen::Index slot(std::uint64_t t) const { return static_cast<Eigen::Index>(t % buffer_size_); }

  // parameters and sizes
  HomeokinesisConfig cfg_;
  Eigen::Index n_;
  Eigen::Index m_;
  std::uint64_t buffer_size_;

  // learned state
  Eigen::MatrixXd C_, A_, S_, A0_, S0_;
  Eigen::VectorXd h_, b_, b0_;
  Eigen::VectorXd v_avg_;

  // history: column t % buffer_size_ holds x_t and y_t
  Eigen::MatrixXd x_buf_, y_buf_;
  std::uint64_t t_ = 0;

  // step workspace, sized once
  TleWorkspace ws_;
  Eigen::VectorXd xi_, x_learn_, x_act_, z_act_, Atxi_;
  Eigen::MatrixXd dC_, dA_, dS_;
  Eigen::VectorXd dh_, db_;
  Eigen::MatrixXd feedback_L_;  // L at the last feedback sample

  // teaching: the pending target and gain, and the metric's workspace (m x m, n x n)
  Eigen::VectorXd teach_y_, teach_delta_, teach_step_, teach_rhs_;
  double teach_gain_ = 0;
  Eigen::MatrixXd teach_R_, teach_M_, teach_AtA_;
  Eigen::LLT<Eigen::MatrixXd> teach_llt_;
  mutable Eigen::EigenSolver<Eigen::MatrixXd>
      eig_;  // the solve, run by feedback() when the sample is new

  // monitoring
  double E_ = 0;
  double learning_factor_ = 1;  // scales the gradient part of dC and dh (set_learning_factor)
  double xi_norm_ = 0;
  mutable double feedback_ = 0;
  mutable int unstable_ = 0;             // eigenvalues of the sampled L with modulus above 1
  mutable bool feedback_stale_ = false;  // feedback_L_ is newer than feedback_
  std::uint64_t skipped_ = 0;
  struct Entry {
    char what;  // 'C', 'h', 'A', 'S', 'b'
    Eigen::Index i, j;
  };
  std::vector<std::string> names_;
  std::vector<Entry> entries_;
};

/// The one-dimensional loop x_{t+1} = y_t + noise with a 1 x 1 homeokinetic controller.
struct OneDimConfig {
  /// steps to run (the one_dim program sets it from --simtime; not a parameter)
  std::uint64_t steps = 10000;
  /// the simulated time one step of the loop stands for, s: the loop's control period
  double step_time = 0.01;
  /// sensor noise (white: uniform in [-strength, strength])
  NoiseConfig noise{NoiseKind::white, 0.05, 0.05};
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "one_dim") const;
  /// declares the step time under "<prefix>.step_time" and the noise under "<prefix>.noise"
  void bind(ParamTable& table, const std::string& prefix = "one_dim");
};

/// One record of the one-dimensional loop.
struct OneDimSample {
  std::uint64_t step = 0;    ///< steps taken when recorded
  double c = 0;              ///< C[0][0]
  double h = 0;              ///< h[0]
  double amplitude_rms = 0;  ///< RMS of x over the steps since the previous record
  double noise_rms = 0;      ///< RMS of the noise over the same steps
  double E = 0;              ///< time loop error at the record
  double xi = 0;             ///< |xi| at the record
  double E_mean = 0;         ///< mean time loop error over the steps since the previous record
  double xi_mean = 0;        ///< mean |xi| over the same steps
};

/// The controller settings of the one_dim program's check (docs/controller.md): c0 = 0.1,
/// epsC = epsA = 0.1, clips 0.05, plain model (factorS = factorb = 0).
HomeokinesisConfig one_dim_controller_config();

/// Runs the one-dimensional loop from x_0 = noise, recording every `record_every` steps (> 0);
/// deterministic for a seed. Throws InputError on bad configs.
std::vector<OneDimSample> run_one_dim(const OneDimConfig& config,
                                      const HomeokinesisConfig& controller, std::uint64_t seed,
                                      std::uint64_t record_every);

}  // namespace playful::control
