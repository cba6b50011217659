// dep.hpp: the DEP brain (differential extrinsic plasticity, Der and Martius, PNAS 2015). A
// controller y = tanh(C x + h) whose matrix is a low-passed, time-lagged cross-correlation of
// sensor velocities mapped through an inverse model M (y' ~ M x'), normalised to a fixed loop
// gain every step: C_upd <- C_upd + u (M x'(t) x'(t - theta)^T - C_upd), then each row of C is
// C_upd's scaled so that the rows of C M^T have norm 0.3 kappa (docs/controller.md, "DEP").
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "playful/control/controller.hpp"
#include "playful/params.hpp"

namespace playful::control {

/// How DEP scales its filtered matrix into the acting one.
enum class DepNorm {
  individual,  ///< each motor's row: the rows of C M^T get norm 0.3 kappa
  global,      ///< the whole: |C M^T|_F = kappa, entries clipped to [-5, 5]
  none         ///< C = kappa C_upd
};

/// Parameters of DEP. Shapes: n sensors, m motors; "step" means one control step. The defaults
/// are the reference implementation's (docs/controller.md gives where each comes from).
struct DepConfig {
  /// u: rate of the low-pass filter of C_upd (its time constant is 1 / u steps), 1/step; 0
  /// freezes C
  double urate = 0.1;
  /// theta: the lag between the two velocities that are correlated, steps
  int timedist = 1;
  /// kappa: the loop gain after normalisation (lpzrobots' synboost), -
  double kappa = 5.0;
  /// the normalisation of C
  DepNorm norm = DepNorm::individual;
  /// rate of the bias homeostasis h <- h - clip(epsh y_{t-1}, 0.05) - 0.001 h, 1/step
  double epsh = 0.1;
  /// rate of the inverse model's delta rule on velocities; 0 keeps M at its start, 1/step
  double epsM = 0.0;
  /// the sensors are smoothed x <- x + (x_t - x) / s4avg before use; 1 is off, steps
  int s4avg = 1;
  /// the normalisation's regulariser is 10^-regularization, -
  double regularization = 12;
  /// C_upd starts as this times the identity, -
  double init_feedback = 0.0;
  /// false: step() behaves like step_no_learning() (C_upd, h and M frozen)
  bool learning = true;
  /// inspect every entry of C, C_upd and M (else the diagonals and a leading block)
  bool inspect_all = false;
  /// size of the leading block of each matrix that is inspected besides the diagonal
  int inspect_block = 2;

  /// throws InputError naming the first bad member (its full key under `prefix`) and its value
  void validate(const std::string& prefix = "brain.dep") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "brain.dep");
};

/// The DEP brain. Starts with C_upd = init_feedback I, h = 0 and the inverse model M = I (m x n,
/// or [I I] when n >= 2m, for sensors that come twice); C is C_upd normalised. The step allocates
/// nothing after construction; the same inputs give bit-identical results.
class Dep : public Controller, public Inspectable, public Savable, public TanhPolicy {
 public:
  /// a brain for n sensors and m motors; validates the config (InputError)
  Dep(std::size_t n, std::size_t m, const DepConfig& config = {});

  /// one step with learning (unless config.learning is false); a non-finite x throws
  /// NumericalError
  void step(std::span<const double> x, std::span<double> y) override;
  /// the same step with C_upd, h and M held fixed
  void step_no_learning(std::span<const double> x, std::span<double> y) override;

  /// "norming" (|C_upd M^T|_F), then entries "C[i][j]", "Cupd[i][j]", "h[i]", "M[i][j]"
  const std::vector<std::string>& inspectable_names() const override;
  /// the current values, in the order of inspectable_names()
  void inspectables(std::span<double> out) const override;
  /// one current value
  double inspectable(std::size_t index) const override;
  /// C and M
  BrainMatrices matrices() const override { return {{&C_, &M_}, {"C", "M"}}; }
  /// eigenvalues of the loop's linearisation M^T g' C (n x n) with modulus above 1, solved
  /// when asked (cached inside this const call: not for concurrent callers)
  std::optional<int> unstable_modes() const override;

  /// the parameters
  const DepConfig& config() const { return cfg_; }
  /// the acting controller matrix (m x n)
  const Eigen::MatrixXd& C() const override { return C_; }
  /// the filtered, not normalised matrix (m x n)
  const Eigen::MatrixXd& C_upd() const { return C_upd_; }
  /// the bias (m)
  const Eigen::VectorXd& h() const override { return h_; }
  /// the inverse model (m x n): motor velocities from sensor velocities
  const Eigen::MatrixXd& M() const { return M_; }
  /// sets C_upd (m x n) and renormalises C; throws std::invalid_argument on a wrong shape or a
  /// non-finite entry
  void set_filtered(const Eigen::MatrixXd& C_upd);
  /// sets the inverse model (m x n) and renormalises C; throws as set_filtered
  void set_model(const Eigen::MatrixXd& M);
  /// control steps taken so far
  std::uint64_t steps() const { return t_; }

  /// the learned state, buffers, step count and parameters as JSON text (doubles round-trip
  /// exactly)
  std::string state_json() const override;
  /// continues from state_json() text of a brain with the same n and m; throws InputError on
  /// malformed text or other sizes
  void restore_state_json(const std::string& text) override;

 private:
  void run(std::span<const double> x, std::span<double> y, bool learn);
  void normalise();
  void build_inspectables();
  double entry_value(std::size_t k) const;
  Eigen::Index slot(std::uint64_t t) const { return static_cast<Eigen::Index>(t % slots_); }

  DepConfig cfg_;
  Eigen::Index n_, m_;
  std::uint64_t slots_;
  double reg_;

  // learned state
  Eigen::MatrixXd C_upd_, C_, M_;
  Eigen::VectorXd h_;
  Eigen::VectorXd x_smooth_;
  double norming_ = 0;

  // history: column t % slots_ holds the smoothed x_t and y_t
  Eigen::MatrixXd x_buf_, y_buf_;
  std::uint64_t t_ = 0;

  // step workspace, sized once
  Eigen::VectorXd chi_, v_, mu_, z_, ydot_, xi_;
  Eigen::MatrixXd R_, dM_;
  mutable Eigen::MatrixXd L_;
  mutable Eigen::EigenSolver<Eigen::MatrixXd> eig_;

  // inspectables: names, and which entry each stands for
  struct Entry {
    char what;  // 'C', 'U' (C_upd), 'h', 'M'
    Eigen::Index i, j;
  };
  std::vector<std::string> names_;
  std::vector<Entry> entries_;
};

}  // namespace playful::control
