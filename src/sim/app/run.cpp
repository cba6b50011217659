// run.cpp: one run of a program, in three parts: restore and observers, the loop (run_loop.cpp),
// and the outputs (series, frames, summary, plots, the closing line).
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <optional>

#include "playful/base/files.hpp"
#include "playful/sim/app/program.hpp"
#include "playful/sim/output/recorder.hpp"
#include "sim/app/run_folder.hpp"
#include "sim/app/run_loop.hpp"
#include "sim/output/frames.hpp"
#include "sim/output/plots.hpp"
#include "sim/output/replay_writer.hpp"
#include "sim/output/summary.hpp"

namespace playful::sim {

namespace {

// the line a run ends with on stdout (unless --quiet): the whole run's wall time, what the user
// waited for, beside the loop's own; and its error on stderr
void print_closing(const std::string& program, const RunOptions& o, double simulated_s,
                   double wall_s, double loop_s, const Outcome& outcome) {
  auto factor = [simulated_s](double s) { return s > 0 ? simulated_s / s : 0.0; };
  if (!o.quiet)
    std::printf(
        "%s: %s simulated in %.2f s (%.0fx real time; the loop %.2f s, %.0fx), status %s, "
        "outputs in %s\n",
        program.c_str(), format_seconds(simulated_s).c_str(), wall_s, factor(wall_s), loop_s,
        factor(loop_s), outcome.status.c_str(), o.out.string().c_str());
  if (outcome.code != exit_code::ok) std::fprintf(stderr, "error: %s\n", outcome.message.c_str());
}

// wall-clock seconds since `start`
double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// the plots' state for the summary: ok, off, or failed and why (said on stderr too)
void report_plots(std::string& plots, bool asked) {
  // a run whose plots failed is still a run
  if (plots.empty()) plots = asked ? "ok" : "off";
  if (plots != "ok" && plots != "off") {
    std::fprintf(stderr, "warning: plots: %s\n", plots.c_str());
    plots = "failed: " + plots;
  }
}

// the bytes of disk a run keeps for its summary.json from its start (a summary is some 10 KB)
constexpr std::size_t kSummaryRoom = 256 * 1024;

// writes summary.json (into `file`, or a new file in `out`); its own failure is the run's,
// reported in the closing line
void write_summary(const Summary& summary, const std::filesystem::path& out, Outcome& outcome,
                   base::AtomicFile* file = nullptr) {
  try {
    if (file)
      summary.write(*file);
    else
      summary.write(out);
  } catch (const std::exception& x) {
    outcome.add_failure(x.what());
  }
}

}  // namespace

int Run::execute(Experiment& e) {
  // a stop signal ends the loop; from here to the summary no signal kills the program
  StopSignals signals;
  const double end_s = opts_.simtime.seconds(e.control_period());
  std::optional<double> every;
  if (opts_.checkpoint_every) every = opts_.checkpoint_every->seconds(e.control_period());
  // a resumed run restores everything before it writes anything
  if (resume_) {
    restore_checkpoint(*resume_, e, opts_.resume.string());
    if (end_s + 1e-9 < e.time())
      throw InputError("--simtime " + opts_.simtime.text() + ": below the checkpoint's time " +
                       format_seconds(e.time()) +
                       " (with --resume it is the total time, from the start of the first run)");
  }

  // the observers: the series, the standard metrics, the program's metrics, the frames
  SeriesRecorder series(e, opts_.out / "series.csv", opts_.record_interval, opts_.series_format);
  if (resume_) series.set_next_time(resume_->next_record);
  StandardMetrics standard(e, metrics_config_);
  e.add_observer(series);
  e.add_observer(standard);
  for (auto* m : metrics_) {
    m->attach(standard);
    e.add_observer(*m);
  }
  // the behaviour, window by window (docs/modes.md)
  std::optional<ModesObserver> modes;
  if (modes_config_.enabled) {
    modes.emplace(e, modes_config_, end_s - e.time(), mode_rules_);
    e.add_observer(*modes);
  }
  std::unique_ptr<FrameObserver> frames;
  if (opts_.frames || opts_.video) {
    frames = std::make_unique<FrameObserver>(e, opts_, render_, camera_, video_, overlay_,
                                             modes ? &*modes : nullptr);
    e.add_observer(*frames);
  }
  // the replay, its first frame now (docs/viewer.md)
  std::unique_ptr<ReplayWriter> replay;
  if (opts_.replay) {
    replay = std::make_unique<ReplayWriter>(e, opts_.out / "replay", opts_.replay_fps, program_);
    e.add_observer(*replay);
  }
  // the plots: the rows reduced as they are recorded, gnuplot started now so that its start-up
  // overlaps the run
  std::optional<PlotData> plot;
  std::optional<Gnuplot> gnuplot;
  if (opts_.plots) {
    plot.emplace(series.columns());
    series.set_listener([&plot](std::span<const double> row) { plot->add_row(row); });
    gnuplot.emplace(opts_.out);
  }
  // every output has started: what an earlier run wrote here goes, but for the checkpoint
  // being resumed and what this run has opened
  std::vector<std::filesystem::path> keep{series.part_path()};
  if (resume_) keep.push_back(opts_.resume);
  if (frames) keep.push_back(opts_.out / "frames");
  if (opts_.video) keep.push_back(opts_.out / "video.part.mp4");
  if (replay) {
    keep.push_back(opts_.out / "replay");
    keep.push_back(opts_.out / "replay" / "chunks");
  }
  clear_run_outputs(opts_.out, keep);
  // the summary's room on the disk, taken now, so that a disk that fills still takes it
  base::AtomicFile summary_file(opts_.out / "summary.json");
  summary_file.reserve(kSummaryRoom);
  if (replay) replay->record(e);
  // the first row; a resumed run writes it only where the saved run wrote one
  if (!resume_ || resume_->row_at_checkpoint) series.record(e);

  // the loop, checkpointing on its schedule
  auto write_checkpoint = [&] {
    const auto c = capture_checkpoint(e, program_, opts_.seed, params_, series.next_time(),
                                      series.last_row_time() == e.time());
    base::write_file_atomically(opts_.out / "checkpoint.json", checkpoint_json(c));
  };
  const bool progress = !opts_.quiet && isatty(STDERR_FILENO);
  RunLoop loop(e, program_, end_s, CheckpointSchedule(every, e.time()), write_checkpoint, progress);
  Outcome outcome = loop.run();
  e.clear_observers();

  // the outputs are closed whatever the outcome; a failure here is reported, not thrown
  auto close = [&outcome](auto&& finish) {
    try {
      finish();
    } catch (const std::exception& x) {
      outcome.add_failure(x.what());
    }
  };
  // a series that cannot be finished is abandoned first: its part file may be what fills the
  // disk, and the summary still has to be written
  try {
    series.finish();
  } catch (const std::exception& x) {
    series.abandon();
    outcome.add_failure(x.what());
    outcome.add_failure("series.csv not written");
  }
  if (modes) close([&] { modes->write_csv(opts_.out); });
  // the hooks' own files (memory.csv), with the modes' labels
  LabelAt label_at;
  if (modes) label_at = [&modes](double t) { return modes->label_at(t); };
  for (const auto& h : e.hooks()) close([&] { h->write_files(opts_.out, label_at); });
  if (frames) close([&] { frames->finish(); });
  if (replay)
    close([&] { replay->finish(modes ? opts_.out / "modes.csv" : std::filesystem::path()); });
  PlotContext context{program_, {}};
  if (e.arena()) context.rings.assign(e.arena()->rings().begin(), e.arena()->rings().end());
  std::string plots;
  if (plot)
    close([&] {
      plots =
          write_plot_script(opts_.out, plot_scripts(*plot, context), &*gnuplot, opts_.plot_timeout);
    });
  report_plots(plots, opts_.plots);
  // the summary last, so that its wall time is the whole run's
  Summary summary(program_, opts_, params_);
  summary.outcome(outcome);
  const double wall_s = since(started_);
  summary.times(e.time(), end_s, wall_s, loop.wall_s(), e.control_steps(), e.world().steps());
  summary.robot(e.robot());
  summary.arena(e.arena());
  if (resume_) summary.resumed(opts_.resume.string(), resume_->world.time);
  standard.report(summary.metrics());
  for (auto* m : metrics_) m->report(summary.metrics());
  if (modes) modes->report(summary.metrics());
  for (const auto& h : e.hooks()) h->report(summary.metrics());
  for (auto& f : metric_functions_) f(summary.metrics());
  summary.plots(plots);
  write_summary(summary, opts_.out, outcome, &summary_file);
  print_closing(program_, opts_, e.time(), wall_s, loop.wall_s(), outcome);
  return outcome.code;
}

std::string Run::series_source() const {
  return opts_.series_format == SeriesFormat::csv_gz ? "'< gzip -dc series.csv.gz'"
                                                     : "'series.csv'";
}

int Run::write_outputs(const std::vector<std::string>& columns,
                       const std::vector<std::vector<double>>& rows, double simulated_s,
                       std::uint64_t steps, double wall_s,
                       const std::function<void(MetricsSink&)>& metrics,
                       const std::string& plot_script) {
  // the table, nine significant digits as the recorder writes them
  std::string csv;
  for (std::size_t i = 0; i < columns.size(); ++i) csv += (i ? "," : "") + columns[i];
  csv += '\n';
  char buf[32];
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) csv += ',';
      csv.append(buf, format_number(buf, row[i]));
    }
    csv += '\n';
  }
  // what an earlier run wrote here goes, then the table
  clear_run_outputs(opts_.out, {});
  write_series_file(opts_.out / "series.csv", opts_.series_format, csv);

  // the plot, then the summary, as for a run with a world
  std::string plots;
  if (opts_.plots) plots = write_plot_script(opts_.out, {plot_script}, nullptr, opts_.plot_timeout);
  report_plots(plots, opts_.plots);
  Outcome outcome;
  Summary summary(program_, opts_, params_);
  summary.plots(plots);
  const double whole_s = since(started_);
  summary.times(simulated_s, simulated_s, whole_s, wall_s, steps, 0);
  summary.arena(nullptr);
  if (metrics) metrics(summary.metrics());
  for (auto& f : metric_functions_) f(summary.metrics());
  summary.outcome(outcome);
  write_summary(summary, opts_.out, outcome);
  print_closing(program_, opts_, simulated_s, whole_s, wall_s, outcome);
  return outcome.code;
}

}  // namespace playful::sim
