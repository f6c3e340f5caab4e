#include "csv_sink.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "liftsim/rt_core/box_hull.h"

namespace liftsim::app {
namespace {

Model TwoEntityModel() {
  Model m;
  BoxVesselSpec v;
  v.id = "osv";
  v.hull = {80, 20, 6, 8};
  v.radii_of_gyration_m = Vec3(7, 20, 20);
  m.vessels.push_back(MakeBoxVessel(v, 1025, 9.81));
  CraneModel c;
  c.id = "main";
  m.cranes.push_back(c);
  m.payloads.push_back(MakeBoxPayload("box", Vec3(1, 1, 1), 10));
  return m;
}

TEST(Csv, ColumnsAreNamedAfterEntitiesWithUnits) {
  const std::vector<std::string> c = CsvColumns(TwoEntityModel());
  ASSERT_GE(c.size(), 2u);
  EXPECT_EQ(c[0], "step");
  EXPECT_EQ(c[1], "t_s");
  for (const char* name : {"osv.x_m", "osv.yaw_rad", "main.slew_rad", "main.luff_rad",
                           "main.paid_out_m", "main.tension_N", "box.z_m", "box.roll_rad"}) {
    EXPECT_NE(std::find(c.begin(), c.end(), name), c.end()) << name;
  }
}

TEST(Csv, AGantryCraneHasTravelAndTrolleyColumns) {
  Model m = TwoEntityModel();
  m.cranes[0].kind = CraneKind::kGantry;
  const std::vector<std::string> c = CsvColumns(m);
  for (const char* name :
       {"main.travel_m", "main.trolley_m", "main.travel_cmd", "main.trolley_cmd"})
    EXPECT_NE(std::find(c.begin(), c.end(), name), c.end()) << name;
  EXPECT_EQ(std::find(c.begin(), c.end(), "main.slew_rad"), c.end());
  Outputs o;
  o.cranes[0].travel_m = 12.5;
  o.cranes[0].trolley_m = -3.25;
  o.cranes[0].slew_rad = 99.0;
  std::string line;
  FormatCsvRow(m, o, &line);
  EXPECT_EQ(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',') + 1), c.size());
  EXPECT_NE(line.find(",12.5,-3.25,"), std::string::npos) << line;
  EXPECT_EQ(line.find("99"), std::string::npos) << line;
}

TEST(Csv, RowsHaveOneFieldPerColumnAndExactDoubles) {
  const Model m = TwoEntityModel();
  Outputs o;
  o.step = 7;
  o.time_s = 0.007;
  o.cranes[0].tension_N = 0.1;
  std::string line;
  FormatCsvRow(m, o, &line);
  ASSERT_EQ(line.back(), '\n');
  const auto fields = std::count(line.begin(), line.end(), ',') + 1;
  EXPECT_EQ(static_cast<std::size_t>(fields), CsvColumns(m).size());
  EXPECT_EQ(line.rfind("7,0.0070000000000000001,", 0), 0u) << line;
  EXPECT_NE(line.find(",0.10000000000000001,"), std::string::npos) << line;
}

TEST(Csv, WriterWritesHeaderAndRowsAndReportsUnwritablePaths) {
  const Model m = TwoEntityModel();
  const std::string path = ::testing::TempDir() + "/liftsim_csv_test.csv";
  {
    CsvWriter w(m, path);
    ASSERT_TRUE(w.ok()) << w.error();
    Outputs o;
    w.Write(o);
    o.step = 1;
    w.Write(o);
    EXPECT_TRUE(w.Close());
    EXPECT_EQ(w.rows(), 2u);
  }
  std::ifstream f(path);
  std::string header, r1, r2, extra;
  std::getline(f, header);
  std::getline(f, r1);
  std::getline(f, r2);
  EXPECT_EQ(header.rfind("step,t_s,osv.x_m", 0), 0u);
  EXPECT_EQ(r1.rfind("0,0,", 0), 0u);
  EXPECT_EQ(r2.rfind("1,0,", 0), 0u);
  EXPECT_FALSE(std::getline(f, extra));
  std::remove(path.c_str());

  CsvWriter bad(m, "/nonexistent-dir/x.csv");
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("/nonexistent-dir/x.csv"), std::string::npos);
}

}  // namespace
}  // namespace liftsim::app
