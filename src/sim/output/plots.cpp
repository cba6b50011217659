// plots.cpp: the reduced table of a run and the gnuplot script that draws it. Each figure has one
// job: the sensors and the motors as channel-by-time heat maps (the bin mean, and the range
// within each bin, which shows activity), the learning quantities each on a panel of its own
// (the envelope shaded, a running median over it, log scales where values span decades), and
// the track coloured by time over the arena's walls.
#include "sim/output/plots.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "playful/base/files.hpp"
#include "playful/base/process.hpp"
#include "playful/params.hpp"
#include "playful/sim/output/recorder.hpp"

namespace playful::sim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// the time unit of the axes, by the run's length
struct TimeUnit {
  double seconds;
  const char* name;
};

TimeUnit time_unit(double span_s) {
  if (span_s >= 5 * 3600) return {3600, "h"};
  if (span_s >= 300) return {60, "min"};
  return {1, "s"};
}

// a number for gnuplot: six significant digits, NaN for a missing value
void number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "NaN";
    return;
  }
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
  (void)ec;
  out.append(buf, p);
}

// the same as text
std::string text(double v) {
  std::string s;
  number(s, v);
  return s;
}

// a gnuplot string literal in single quotes
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

// the time axis over the bins: from the first bin's start to the last one's end; a run of no
// time (--simtime 0: one row) gets an axis a unit wide, as gnuplot takes no empty range
std::string time_range(const Envelope& env, const TimeUnit& u) {
  const double start = env.start() / u.seconds;
  double end = (env.start() + env.width() * static_cast<double>(env.bins())) / u.seconds;
  if (!(end > start)) end = start + 1;
  return "set xrange [" + text(start) + ":" + text(end) + "]\n";
}

// the smallest positive value of a learning channel: the floor of its log-scaled panel
double positive_floor(const Envelope& env, std::size_t c) {
  double floor = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < env.bins(); ++b)
    for (double v : {env.min(b, c), env.max(b, c)})
      if (v > 0) floor = std::min(floor, v);
  return std::isfinite(floor) ? floor : 1e-12;
}

// the heat maps of one group of channels: its bin means and the ranges within the bins
void heat_maps(std::string& gp, const Envelope& env, std::size_t first,
               const std::vector<std::string>& names, const std::string& what,
               const std::string& file, const TimeUnit& u) {
  const std::size_t n = names.size();
  if (n == 0) return;
  // the two matrices, a row per channel, a column per bin
  for (const char* kind : {"mean", "range"}) {
    gp += "$" + what + "_" + kind + " << EOD\n";
    for (std::size_t c = first; c < first + n; ++c) {
      for (std::size_t b = 0; b < env.bins(); ++b) {
        if (b) gp += ' ';
        number(gp, kind[0] == 'm' ? env.mean(b, c) : env.max(b, c) - env.min(b, c));
      }
      gp += '\n';
    }
    gp += "EOD\n";
  }
  // a panel for each, the channels named from the top
  const int height = static_cast<int>(std::max<std::size_t>(560, 170 + 2 * (60 + 16 * n)));
  std::string tics;
  for (std::size_t c = 0; c < n; ++c)
    tics += (c ? ", " : "") + quoted(names[c]) + " " + std::to_string(c);
  gp += "reset\nset terminal pngcairo size 1100," + std::to_string(height) +
        " noenhanced font ',9'\nset output '" + file + "'\n";
  gp += "set multiplot layout 2,1 title " +
        quoted(what + ": each channel over time, one column per time bin") + "\n";
  gp += "set lmargin 16\nset rmargin 12\nset ytics (" + tics + ")\nset yrange [" +
        std::to_string(n) + "-0.5:-0.5]\nset xlabel 't [" + u.name + "]'\n";
  // the matrices' column indices on the hidden x2 axis, spanning exactly the time axis below: no
  // expression evaluated per pixel
  gp += time_range(env, u);
  gp += "set x2range [-0.5:" + text(static_cast<double>(env.bins()) - 0.5) + "]\nunset x2tics\n";
  gp +=
      "set title 'mean within each bin'\nset cbrange [-1:1]\n"
      "set palette defined (-1 '#2166ac', -0.5 '#92c5de', 0 '#f7f7f7', 0.5 '#f4a582', "
      "1 '#b2182b')\n";
  gp += "plot $" + what + "_mean matrix using 1:2:3 axes x2y1 with image notitle\n";
  gp +=
      "set title 'range (max - min) within each bin: how much it moves'\nset cbrange [0:2]\n"
      "set palette defined (0 '#ffffff', 0.5 '#6baed6', 2 '#08306b')\n";
  gp += "plot $" + what + "_range matrix using 1:2:3 axes x2y1 with image notitle\n";
  gp += "unset multiplot\n";
}

// one learning panel: the envelope shaded, the running median over it
struct LearningPanel {
  long channel;
  std::string title, colour, shade;
  bool log;
};

void learning(std::string& gp, const Envelope& env, const std::vector<LearningPanel>& panels,
              const TimeUnit& u) {
  if (panels.empty()) return;
  // the table: time, then low, high and median of each panel
  const std::size_t half = std::max<std::size_t>(2, env.bins() / 100);
  std::vector<std::vector<double>> medians;
  std::vector<double> floors;
  for (const auto& p : panels) {
    const auto c = static_cast<std::size_t>(p.channel);
    medians.push_back(env.running_median(c, half));
    floors.push_back(p.log ? positive_floor(env, c) : -std::numeric_limits<double>::infinity());
  }
  gp += "$learning << EOD\n";
  for (std::size_t b = 0; b < env.bins(); ++b) {
    if (!env.rows(b)) continue;
    number(gp, env.time(b) / u.seconds);
    for (std::size_t k = 0; k < panels.size(); ++k) {
      const auto c = static_cast<std::size_t>(panels[k].channel);
      for (double v : {env.min(b, c), env.max(b, c), medians[k][b]}) {
        gp += ' ';
        number(gp, std::isfinite(v) ? std::max(v, floors[k]) : kNaN);
      }
    }
    gp += '\n';
  }
  gp += "EOD\n";
  const int height = 140 + 260 * static_cast<int>(panels.size());
  gp += "reset\nset terminal pngcairo size 1100," + std::to_string(height) +
        " noenhanced font ',9'\nset output 'learning.png'\n";
  gp += "set multiplot layout " + std::to_string(panels.size()) +
        ",1 title 'learning: the range within each time bin shaded, its running median drawn'\n";
  gp += "set lmargin 12\nset rmargin 4\nset grid\nset key top left\n";
  // a run of no time (one row) gets a second-wide axis; others scale to their rows
  if (!(env.width() > 0)) gp += time_range(env, u);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const auto& p = panels[k];
    const std::string lo = std::to_string(2 + 3 * k), hi = std::to_string(3 + 3 * k),
                      mid = std::to_string(4 + 3 * k);
    gp += "set title " + quoted(p.title) + "\n";
    gp += p.log ? "set logscale y\nset format y '%.0e'\n" : "unset logscale y\nset format y '%g'\n";
    gp += k + 1 == panels.size() ? "set xlabel 't [" + std::string(u.name) + "]'\n"
                                 : "unset xlabel\n";
    gp += "unset arrow\n";
    if (p.channel >= 0 && p.title.rfind("feedback", 0) == 0)
      gp += "set arrow from graph 0, first 1 to graph 1, first 1 nohead dt 2 lc 'grey40'\n";
    gp += "plot $learning using 1:" + lo + ":" + hi + " with filledcurves fc '" + p.shade +
          "' title 'range in the bin', '' using 1:" + mid + " with lines lw 1.5 lc '" + p.colour +
          "' title 'running median'\n";
  }
  gp += "unset multiplot\n";
}

// the track seen from above, coloured by time, over the arena's walls
void track(std::string& gp, const Envelope& env, std::size_t cx, std::size_t cy,
           const PlotContext& context, const TimeUnit& u) {
  gp += "$track << EOD\n";
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
  std::string first, last;
  for (std::size_t b = 0; b < env.bins(); ++b) {
    const double x = env.mean(b, cx), y = env.mean(b, cy);
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    std::string row;
    number(row, x);
    row += ' ';
    number(row, y);
    row += ' ';
    number(row, env.time(b) / u.seconds);
    row += '\n';
    gp += row;
    if (first.empty()) first = row;
    last = row;
    lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
    lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
  }
  gp += "EOD\n$ends << EOD\n" + first + last + "EOD\n";
  gp += "reset\nset terminal pngcairo size 900,820 noenhanced font ',9'\nset output 'track.png'\n";
  gp += "set title " + quoted(context.program + ": the main body's track seen from above") + "\n";
  gp +=
      "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\nset grid\n"
      "set key top left opaque box\nset cblabel 't [" +
      std::string(u.name) +
      "]'\nset palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 "
      "'#fde725')\n";
  // the window: the arena's walls, or the track with a margin
  double extent = 0;
  int k = 1;
  for (const auto& r : context.rings) {
    const std::string h = text(r.half_size);
    gp += "set object " + std::to_string(k++) + " rect from -" + h + ",-" + h + " to " + h + "," +
          h + " fillstyle empty border lc '" + (r.barrier ? "#b05030" : "#808088") +
          "' lw 2 back\n";
    extent = std::max(extent, r.half_size + r.thickness + 0.3);
  }
  if (extent > 0) {
    gp += "set xrange [" + text(-extent) + ":" + text(extent) + "]\nset yrange [" + text(-extent) +
          ":" + text(extent) + "]\n";
  } else if (lo_x <= hi_x) {
    const double half = std::max(0.5, 0.55 * std::max(hi_x - lo_x, hi_y - lo_y));
    const double mx = 0.5 * (lo_x + hi_x), my = 0.5 * (lo_y + hi_y);
    gp += "set xrange [" + text(mx - half) + ":" + text(mx + half) + "]\nset yrange [" +
          text(my - half) + ":" + text(my + half) + "]\n";
  }
  gp +=
      "plot $track using 1:2:3 with lines lw 1.5 lc palette notitle, "
      "$ends every ::0::0 using 1:2 with points pt 7 ps 1.6 lc 'black' title 'start', "
      "$ends every ::1::1 using 1:2 with points pt 9 ps 1.8 lc 'black' title 'end'";
  if (!context.rings.empty())
    gp +=
        ", NaN with lines lw 2 lc '#b05030' title 'barriers', NaN with lines lw 2 lc '#808088' "
        "title 'walls'";
  gp += "\n";
}

}  // namespace

PlotColumns PlotColumns::find(const std::vector<std::string>& header) {
  PlotColumns c;
  for (std::size_t i = 1; i < header.size(); ++i) {
    const std::string& h = header[i];
    if (h.rfind("x_", 0) == 0) {
      c.sensors.push_back(i);
      c.sensor_names.push_back(h.substr(2));
    } else if (h.rfind("y_", 0) == 0) {
      c.motors.push_back(i);
      c.motor_names.push_back(h.substr(2));
    } else if (h == "feedback") {
      c.feedback = static_cast<long>(i);
    } else if (h == "E") {
      c.tle = static_cast<long>(i);
    } else if (h == "xi_norm") {
      c.model_error = static_cast<long>(i);
    } else if (h == "body_x") {
      c.body_x = static_cast<long>(i);
    } else if (h == "body_y") {
      c.body_y = static_cast<long>(i);
    }
  }
  return c;
}

bool PlotColumns::drawable() const {
  return !sensors.empty() && !motors.empty() && body_x >= 0 && body_y >= 0;
}

namespace {
// the series columns an envelope keeps, in its channel order
std::vector<std::size_t> picked_columns(const PlotColumns& c) {
  std::vector<std::size_t> p(c.sensors);
  p.insert(p.end(), c.motors.begin(), c.motors.end());
  for (long i : {c.feedback, c.tle, c.model_error, c.body_x, c.body_y})
    if (i >= 0) p.push_back(static_cast<std::size_t>(i));
  if (p.empty()) throw std::invalid_argument("plots: the series has no column to draw");
  return p;
}
}  // namespace

PlotData::PlotData(const std::vector<std::string>& header, std::size_t max_bins)
    : cols_(PlotColumns::find(header)),
      picked_(picked_columns(cols_)),
      values_(picked_.size(), 0.0),
      env_(picked_.size(), max_bins) {}

namespace {
// `v` as series.csv holds it: written with the recorder's digits and read back
double as_recorded(double v) {
  char text[32];
  char* end = format_number(text, v);
  double back = v;
  std::from_chars(text, end, back);
  return back;
}
}  // namespace

void PlotData::add_row(std::span<const double> row) {
  // the values as series.csv holds them, so that the plots remade from it are these, bit for bit
  for (std::size_t k = 0; k < picked_.size(); ++k) values_[k] = as_recorded(row[picked_[k]]);
  env_.add(as_recorded(row[0]), values_);
}

long PlotData::channel(long column) const {
  for (std::size_t k = 0; k < picked_.size(); ++k)
    if (static_cast<long>(picked_[k]) == column) return static_cast<long>(k);
  return -1;
}

std::vector<std::string> plot_scripts(const PlotData& data, const PlotContext& context) {
  const Envelope& env = data.envelope();
  const PlotColumns& c = data.columns();
  const double span = env.width() * static_cast<double>(env.bins());
  const TimeUnit u = time_unit(span);
  // the parts in the order two processes share them, so that each draws a heat map and a
  // figure of curves
  std::vector<std::string> parts(4);
  parts[0] = "# the plots of this run, drawn from its series reduced to " +
             std::to_string(env.bins()) + " time bins of " + text(env.width()) +
             " s (the data blocks below).\n# Remake them in this folder with: gnuplot plot.gp; or "
             "from series.csv with scripts/plot.sh RUN_DIR.\n";
  heat_maps(parts[0], env, 0, c.sensor_names, "sensors", "sensors.png", u);
  std::vector<LearningPanel> panels;
  if (c.feedback >= 0)
    panels.push_back({data.channel(c.feedback),
                      "feedback strength: the spectral radius of the loop's Jacobian L (1: "
                      "critical)",
                      "#08519c", "#c6dbef", false});
  if (c.tle >= 0)
    panels.push_back(
        {data.channel(c.tle), "time loop error E (log scale)", "#a63603", "#fdd0a2", true});
  if (c.model_error >= 0)
    panels.push_back(
        {data.channel(c.model_error), "model error |xi| (log scale)", "#006d2c", "#c7e9c0", true});
  heat_maps(parts[1], env, c.sensors.size(), c.motor_names, "motors", "motors.png", u);
  if (c.body_x >= 0 && c.body_y >= 0)
    track(parts[2], env, static_cast<std::size_t>(data.channel(c.body_x)),
          static_cast<std::size_t>(data.channel(c.body_y)), context, u);
  learning(parts[3], env, panels, u);
  return parts;
}

Gnuplot::Gnuplot(const std::filesystem::path& dir, std::size_t count) {
  base::ProcessOptions options;
  options.working_dir = dir;
  options.input = base::Input::pipe;
  try {
    for (std::size_t i = 0; i < count; ++i) {
      // its standard error into a file in memory, read when it fails
      const int err = memfd_create("gnuplot-stderr", MFD_CLOEXEC);
      if (err >= 0) errors_.push_back(err);
      options.error = err >= 0 ? base::Output::to(err) : base::Output::null();
      processes_.push_back(
          std::make_unique<base::Process>(std::vector<std::string>{"gnuplot"}, options));
    }
  } catch (const base::ProgramNotFound&) {
    missing_ = "gnuplot not found (install it, or pass --no-plots)";
  } catch (const std::runtime_error& e) {
    missing_ = std::string("gnuplot could not be started: ") + e.what();
  }
  if (!missing_.empty()) processes_.clear();
}

Gnuplot::~Gnuplot() {
  for (int fd : errors_) ::close(fd);
}

namespace {

// the last line gnuplot wrote to its standard error that names a line of its script, else its
// last line: gnuplot's own words for what failed
std::string last_error_line(int fd) {
  std::string text(8192, '\0');
  const off_t size = ::lseek(fd, 0, SEEK_END);
  const off_t from = size > static_cast<off_t>(text.size()) ? size - text.size() : 0;
  const ssize_t n = ::pread(fd, text.data(), text.size(), from);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  std::string last, named;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.find_first_not_of(" \t^") == std::string::npos) continue;
    last = line;
    if (line.find("line ") != std::string::npos) named = line;
  }
  const std::string& pick = named.empty() ? last : named;
  const auto first = pick.find_first_not_of(' ');
  return first == std::string::npos ? "" : pick.substr(first);
}

}  // namespace

std::string Gnuplot::draw(const std::vector<std::string>& parts, double timeout_s) {
  if (processes_.empty()) return missing_.empty() ? "gnuplot was started already" : missing_;
  const auto processes = std::move(processes_);
  // every part to its process, then each input closed so that they all draw at once. gnuplot
  // reads commands from a pipe one byte per read call, which for a data block of some hundred
  // kilobytes costs more than drawing it; its first command therefore loads the rest of the
  // pipe as a script, which it reads buffered (it has read nothing ahead of that line)
  std::string why;
  static constexpr std::string_view load = "load '/dev/stdin'\n";
  for (const auto& p : processes) p->write_input(load.data(), load.size());
  for (std::size_t k = 0; k < parts.size(); ++k)
    processes[k % processes.size()]->write_input(parts[k].data(), parts[k].size());
  for (const auto& p : processes) p->close_input();
  // each within what is left of the time
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (std::size_t i = 0; i < processes.size(); ++i) {
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    base::ExitStatus s;
    try {
      s = processes[i]->wait_for(std::max(left, 0.0));
    } catch (const std::runtime_error& e) {
      if (why.empty()) why = e.what();
      continue;
    }
    if (s.ok() || !why.empty()) continue;
    if (s.timed_out) {
      why = "gnuplot took more than " + format_real(timeout_s) + " s and was stopped";
      continue;
    }
    why = "gnuplot ended with " + s.text();
    const std::string line = i < errors_.size() ? last_error_line(errors_[i]) : "";
    if (!line.empty()) why += ": " + line;
  }
  return why;
}

std::string write_plot_script(const std::filesystem::path& dir,
                              const std::vector<std::string>& parts, Gnuplot* gnuplot,
                              double timeout_s) {
  std::string whole;
  for (const auto& p : parts) whole += p;
  base::write_file_atomically(dir / "plot.gp", whole);
  if (gnuplot) return gnuplot->draw(parts, timeout_s);
  Gnuplot fresh(dir, 1);
  return fresh.draw(parts, timeout_s);
}

}  // namespace playful::sim
