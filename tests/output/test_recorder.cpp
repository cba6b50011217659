// the series recorder: the header and the rows at the interval, csv.gz, the formats' names
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "../core/experiment_rig.hpp"
#include "playful/base/files.hpp"
#include "playful/params.hpp"
#include "playful/physics/arena.hpp"
#include "playful/robots/crawler/crawler.hpp"
#include "playful/robots/dog/dog.hpp"
#include "playful/sim/analysis/barrier_metrics.hpp"
#include "playful/sim/analysis/legged.hpp"
#include "playful/sim/analysis/metrics.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/output/recorder.hpp"

using namespace playful;

using playful::test::Rig;

TEST(Recorder, WritesHeaderAndRowsAtTheInterval) {
  const auto dir = std::filesystem::temp_directory_path() / "playful_test_recorder";
  std::filesystem::create_directories(dir);
  const auto path = dir / "series.csv";
  std::filesystem::remove(path);
  {
    Rig rig(1);
    sim::SeriesRecorder rec(*rig.experiment, path, 0.1);
    rig.experiment->add_observer(rec);
    for (int i = 0; i < 100; ++i) rig.experiment->step();  // 2 s
    EXPECT_TRUE(std::filesystem::exists(path.string() + ".part"));
    EXPECT_FALSE(std::filesystem::exists(path));
    rec.finish();
    EXPECT_EQ(rec.rows(), 20u);
  }
  std::ifstream is(path);
  std::string header, line;
  std::getline(is, header);
  EXPECT_EQ(header.rfind("t,x_crawler.hinge0,x_crawler.hinge1,y_crawler.hinge0,y_crawler.hinge1,E,"
                         "xi_norm,feedback",
                         0),
            0u)
      << header;
  EXPECT_NE(header.find("C[0][0]"), std::string::npos);
  EXPECT_NE(header.find(",body_x,body_y,body_z,body_up_z,ring"), std::string::npos);
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  int rows = 0;
  while (std::getline(is, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ',') + 1, columns);
    ++rows;
  }
  EXPECT_EQ(rows, 20);
}

TEST(Recorder, CsvGzIsTheSameTextCompressed) {
  // the same run recorded both ways: series.csv.gz (under its part name until finished)
  // decompresses to series.csv, byte for byte
  const auto dir = std::filesystem::temp_directory_path() / "playful_test_recorder_gz";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "csv");
  std::filesystem::create_directories(dir / "gz");
  for (auto format : {sim::SeriesFormat::csv, sim::SeriesFormat::csv_gz}) {
    const bool gz = format == sim::SeriesFormat::csv_gz;
    const auto path = dir / (gz ? "gz" : "csv") / "series.csv";
    Rig rig(1);
    sim::SeriesRecorder rec(*rig.experiment, path, 0, format);
    rig.experiment->add_observer(rec);
    for (int i = 0; i < 2000; ++i) rig.experiment->step();  // 40 s, a row every step
    EXPECT_TRUE(std::filesystem::exists(sim::series_path(path, format).string() + ".part"));
    rec.finish();
    EXPECT_EQ(rec.rows(), 2000u);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "gz" / "series.csv"));
  const std::string csv = base::read_file(dir / "csv" / "series.csv");
  const std::string gz = base::read_file(dir / "gz" / "series.csv.gz");
  EXPECT_GT(csv.size(), 1u << 17);  // more than a block
  EXPECT_EQ(gz.substr(0, 2), "\x1f\x8b");
  EXPECT_LT(gz.size(), csv.size() / 2);
  EXPECT_EQ(base::read_text(dir / "gz" / "series.csv.gz"), csv);
  std::filesystem::remove_all(dir);
}

TEST(Recorder, SeriesFormatNames) {
  EXPECT_EQ(sim::series_format_name(sim::SeriesFormat::csv), "csv");
  EXPECT_EQ(sim::series_format_name(sim::SeriesFormat::csv_gz), "csv.gz");
  EXPECT_EQ(sim::parse_series_format("csv.gz"), sim::SeriesFormat::csv_gz);
  EXPECT_EQ(sim::parse_series_format("csv"), sim::SeriesFormat::csv);
  EXPECT_EQ(sim::parse_series_format("gz"), std::nullopt);
  EXPECT_EQ(sim::series_path("out/series.csv", sim::SeriesFormat::csv_gz), "out/series.csv.gz");
  EXPECT_EQ(sim::series_path("out/series.csv", sim::SeriesFormat::csv), "out/series.csv");
}
