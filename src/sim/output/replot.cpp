// replot.cpp: a run's series read back and reduced as the run reduced it while recording.
#include "playful/sim/output/replot.hpp"

#include <charconv>
#include <nlohmann/json.hpp>
#include <string_view>

#include "playful/base/files.hpp"
#include "playful/params.hpp"
#include "sim/output/plots.hpp"

namespace playful::sim {

namespace {

// the program and the arena's walls, from summary.json when it is there
PlotContext context_of(const std::filesystem::path& dir) {
  PlotContext c;
  std::error_code ec;
  if (!std::filesystem::exists(dir / "summary.json", ec)) return c;
  const auto j = nlohmann::json::parse(base::read_file(dir / "summary.json"), nullptr, false);
  if (!j.is_object()) return c;
  c.program = j.value("program", std::string());
  if (j.contains("arena_rings") && j["arena_rings"].is_array())
    for (const auto& r : j["arena_rings"])
      if (r.is_object())
        c.rings.push_back({r.value("half_size", 1.0), r.value("thickness", 0.2),
                           r.value("height", 0.5), r.value("barrier", true)});
  return c;
}

// the fields of one line split at commas
std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

std::string remake_plots(const std::filesystem::path& dir) {
  // series.csv, or the series.csv.gz of a --series-format csv.gz run
  std::error_code ec;
  auto file = dir / "series.csv";
  if (!std::filesystem::exists(file, ec)) file += ".gz";
  if (!std::filesystem::exists(file, ec))
    throw InputError("'" + dir.string() +
                     "' holds no series.csv nor series.csv.gz: not the output folder of a run");
  try {
    // the header names the columns
    base::LineReader reader(file);
    std::string_view line;
    if (!reader.next(line)) throw InputError("'" + file.string() + "' has no header line");
    std::vector<std::string> header;
    for (auto f : split(line)) header.emplace_back(f);
    if (!PlotColumns::find(header).drawable()) {
      // not a body's series: its own plot.gp draws it
      if (!std::filesystem::exists(dir / "plot.gp", ec))
        throw InputError("'" + dir.string() + "' holds no plot.gp for its series");
      return write_plot_script(dir, {base::read_file(dir / "plot.gp")});
    }
    if (header[0] != "t")
      throw InputError("'" + file.string() + "' does not start with a time column t");

    // every row into the reduction, parsed as the recorder wrote it, read in blocks
    PlotData data(header);
    std::vector<double> row(header.size(), 0.0);
    while (reader.next(line)) {
      if (line.empty()) continue;
      const char* p = line.data();
      const char* stop = p + line.size();
      for (std::size_t c = 0; c < row.size(); ++c) {
        auto [q, err] = std::from_chars(p, stop, row[c]);
        if (err != std::errc() || (c + 1 < row.size() ? (q == stop || *q != ',') : q != stop))
          throw InputError("'" + file.string() + "' line " + std::to_string(reader.line_number()) +
                           ": not " + std::to_string(row.size()) + " numbers");
        p = q + 1;
      }
      data.add_row(row);
    }
    return write_plot_script(dir, plot_scripts(data, context_of(dir)));
  } catch (const base::ReadError& e) {
    throw InputError(e.what());
  }
}

}  // namespace playful::sim
