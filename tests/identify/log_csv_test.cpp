// Reading identification logs: both input conventions give the same F_M and M_tv, a team's
// column map renames and converts, and every bad log is an InputError naming the file, the
// line and the column at fault.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "identify/column_map.hpp"
#include "identify/fit_segments.hpp"
#include "identify/log_csv.hpp"
#include "support/temp_dir.hpp"

namespace codrive::identify {
namespace {

const char* kHeader =
    "t_s,t_est_s,vx_mps,vy_mps,r_radps,ax_mps2,ay_mps2,delta_rad,torque_fl_nm,torque_fr_nm,torque_rl_nm,torque_rr_nm,"
    "true_vx_mps\n";

/// A slalom while slowing down: steers and varies its speed; the estimate is stamped 5 ms
/// before the row. Row k is on line k + 2.
std::string goodLog(int rows = 400) {
  std::ostringstream s;
  s << kHeader;
  for (int k = 0; k < rows; ++k) {
    const double t = 0.005 * k;
    s << t << ',' << t - 0.005 << ',' << 20.0 - 2.0 * t << ",0.01," << 0.3 * std::sin(t) << ",-2,1,"
      << 0.05 * std::sin(2.0 * t) << ",10,30,10,30,nonsense\n";
  }
  return s.str();
}

/// The text with line `line` (1-based) replaced.
std::string withLine(const std::string& text, int line, const std::string& replacement) {
  std::size_t p = 0;
  for (int i = 1; i < line; ++i) p = text.find('\n', p) + 1;
  return text.substr(0, p) + replacement + text.substr(text.find('\n', p));
}

void expectError(const std::string& path, const std::string& needle, int line, const ColumnMap& map = {}) {
  try {
    checkExcitation(readDriveLogCsv(path, {}, map));
    FAIL() << "accepted a bad log, expected: " << needle;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
  }
}

TEST(LogCsv, TorquesBecomeMotorForceAndYawMoment) {
  const test::TempDir dir("log_csv_torques");
  const TorqueConversion c{0.25, 1.2};
  const std::vector<DriveLog> logs = readDriveLogCsv(dir.write("good.csv", goodLog()), c);
  ASSERT_EQ(logs.size(), 1u);
  const DriveLog& log = logs[0];
  ASSERT_EQ(log.rows.size(), 400u);
  EXPECT_EQ(log.rows[0].line, 2);
  EXPECT_DOUBLE_EQ(log.rows[3].clock_s, 0.015) << "t_s is the computer's clock";
  EXPECT_DOUBLE_EQ(log.rows[3].t_s, 0.010) << "the measurement's stamp";
  EXPECT_NEAR(log.rows[0].fm_n, 80.0 / (2.0 * 0.25), 1e-12) << "sum of the torques / (2 r)";
  EXPECT_NEAR(log.rows[0].mtv_nm, (60.0 - 20.0) * 0.6 / 0.25, 1e-12) << "right wheels pushing turn left";
  EXPECT_TRUE(log.channels.vy && log.channels.ay && log.channels.ax);
  EXPECT_NO_THROW(checkExcitation(logs));

  // the fm_n / mtv_nm convention, without a stamp, columns in another order, extras ignored
  std::ostringstream s;
  s << "lap,delta_rad,t_s,vx_mps,vy_mps,r_radps,ax_mps2,ay_mps2,fm_n,mtv_nm\n";
  for (int k = 0; k < 150; ++k) s << "1,0.1," << 0.01 * k << ",10,0,0,0,0,100,5\n";
  const DriveLog f = readDriveLogCsv(dir.write("fm.csv", s.str()), c).at(0);
  EXPECT_DOUBLE_EQ(f.rows[3].fm_n, 100.0);
  EXPECT_DOUBLE_EQ(f.rows[3].mtv_nm, 5.0);
  EXPECT_DOUBLE_EQ(f.rows[3].delta_rad, 0.1);
  EXPECT_DOUBLE_EQ(f.rows[3].t_s, f.rows[3].clock_s);
}

TEST(LogCsv, BadLogsNameFileLineAndColumn) {
  const test::TempDir dir("log_csv_bad");
  const std::string good = goodLog();
  expectError(dir.write("short.csv", goodLog(40)), "too short", 41);
  {
    std::string t = good;
    t.replace(t.find("delta_rad"), 9, "steer_rad");
    expectError(dir.write("missing.csv", t), "missing column 'delta_rad'", 1);
  }
  {
    std::string t = good;
    t.replace(t.find(",torque_rr_nm"), 13, ",other");
    expectError(dir.write("missing_torque.csv", t), "torque_rr_nm", 1);
  }
  {
    std::string t = good;
    t.replace(t.find(",vy_mps"), 7, ",v1");
    t.replace(t.find(",ay_mps2"), 8, ",a1");
    expectError(dir.write("no_lateral.csv", t), "at least one of them", 1);
  }
  expectError(dir.write("nan.csv", withLine(good, 10, "0.04,0.035,nan,0,0,0,0,0,0,0,0,0,0")), "not finite", 10);
  expectError(dir.write("text.csv", withLine(good, 10, "0.04,0.035,fast,0,0,0,0,0,0,0,0,0,0")), "not a number", 10);
  // degrees where radians are read: a yaw rate of 30 "rad/s" is beyond any car
  expectError(dir.write("degrees.csv", withLine(good, 12, "0.05,0.045,19,0,30,0,0,0,0,0,0,0,0")), "'r_radps'", 12);
  expectError(dir.write("repeat.csv", withLine(good, 5, "0.01,0.004,19,0,0,0,0,0,0,0,0,0,0")), "repeats", 5);
  expectError(dir.write("back.csv", withLine(good, 5, "0.002,0.001,19,0,0,0,0,0,0,0,0,0,0")), "time goes back", 5);
  expectError(dir.write("stamp.csv", withLine(good, 6, "0.02,0.001,19,0,0,0,0,0,0,0,0,0,0")), "'t_est_s'", 6);
  {
    std::ostringstream s;  // constant speed, no steering
    s << kHeader;
    for (int k = 0; k < 300; ++k) s << 0.005 * k << ',' << 0.005 * k << ",15,0,0,0,0,0,10,10,10,10,0\n";
    expectError(dir.write("straight.csv", s.str()), "never steers", 301);
  }
  {
    std::ostringstream s;  // steers at constant speed
    s << kHeader;
    for (int k = 0; k < 300; ++k)
      s << 0.005 * k << ',' << 0.005 * k << ",15,0,0.1,0,1," << 0.05 * std::sin(0.01 * k) << ",10,10,10,10,0\n";
    expectError(dir.write("constant.csv", s.str()), "speed never varies", 301);
  }
  const std::string gone = dir.path("gone.csv");
  try {
    readDriveLogCsv(gone, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), gone);
  }
}

/// A repeated estimate stamp holds no new measurement: the row is dropped, not an error.
TEST(LogCsv, RowsRepeatingTheEstimateAreDropped) {
  const test::TempDir dir("log_csv_repeat");
  std::string t = withLine(goodLog(), 6, "0.02,0.01,19,0,0,0,0,0,0,0,0,0,0");  // line 5's stamp again
  const DriveLog log = readDriveLogCsv(dir.write("log.csv", t), {}).at(0);
  EXPECT_EQ(log.rows.size(), 399u);
  EXPECT_EQ(log.rows[4].line, 7);
}

TEST(LogCsv, ColumnMapRenamesConvertsAndChecks) {
  const test::TempDir dir("log_csv_map");
  // a team's log: milliseconds, km/h, degrees, clockwise-positive yaw rate and steering
  std::ostringstream s;
  s << "time_ms,speed_kmh,beta_dot,yaw_cw_degps,acc_x_g,acc_y_g,steer_deg,fm\n";
  for (int k = 0; k < 200; ++k) s << 5 * k << ",72,0," << -10.0 << ",0,0.5," << -2.0 << ",100\n";
  const std::string log = dir.write("team.csv", s.str());
  const std::string common =
      "columns:\n"
      "  t_s: {column: time_ms, unit: ms}\n"
      "  vx_mps: {column: speed_kmh, unit: km/h}\n"
      "  r_radps: {column: yaw_cw_degps, unit: deg/s, sign: -1}\n"
      "  ax_mps2: {column: acc_x_g, unit: g}\n"
      "  ay_mps2: {column: acc_y_g, unit: g}\n"
      "  fm_n: fm\n";
  const std::string map = dir.write("map.yaml", common + "  delta_rad: {column: steer_deg, unit: deg, sign: -1}\n");
  const ColumnMap columns = readColumnMap(map);
  const DriveLog d = readDriveLogCsv(log, {}, columns).at(0);
  EXPECT_FALSE(d.channels.vy) << "no v_y column: the fit uses r and a_y";
  EXPECT_DOUBLE_EQ(d.rows[2].t_s, 0.010);
  EXPECT_NEAR(d.rows[2].vx_mps, 20.0, 1e-12);
  EXPECT_NEAR(d.rows[2].r_radps, 10.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(d.rows[2].delta_rad, 2.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(d.rows[2].ay_mps2, 0.5 * 9.80665, 1e-12);
  EXPECT_DOUBLE_EQ(d.rows[2].fm_n, 100.0);

  // a mapped column that is not there names the team's name, the signal and the map
  const ColumnMap wrong = readColumnMap(dir.write("wrong.yaml", common + "  delta_rad: {column: steering, unit: deg}\n"));
  expectError(log, "'steering' (delta_rad)", 1, wrong);
  // the map's own errors name the map file and line
  const auto mapError = [&](const std::string& text, const std::string& needle, int line) {
    const std::string path = dir.write("bad.yaml", text);
    try {
      readColumnMap(path);
      FAIL() << needle;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  mapError("columns:\n  t_s: time\n  yaw: r\n", "unknown signal 'yaw'", 3);
  mapError("columns:\n  r_radps: {column: r, unit: deg}\n", "not a rate unit", 2);
  mapError("columns:\n  vx_mps: {column: true_vx_mps}\n", "what the car measured", 2);
  mapError("columns:\n  r_radps: {column: r, sign: 2}\n", "sign must be 1 or -1", 2);
  mapError("columns:\n  t_s: time\ntime_restarts: maybe\n", "split", 3);
  mapError("colums:\n  t_s: time\n", "unknown key 'colums'", 1);
}

/// A recording restart is an error unless the map splits it; a gap splits the fit's segments.
TEST(LogCsv, RestartsAndGaps) {
  const test::TempDir dir("log_csv_restart");
  std::string two = goodLog(300);
  const std::string second = goodLog(200);
  two += second.substr(second.find('\n') + 1);  // the recording starts again at t = 0
  expectError(dir.write("restart.csv", two), "time goes back", 302);
  const ColumnMap split = readColumnMap(dir.write("split.yaml", "columns: {}\ntime_restarts: split\n"));
  const std::vector<DriveLog> logs = readDriveLogCsv(dir.path("restart.csv"), {}, split);
  ASSERT_EQ(logs.size(), 2u);
  EXPECT_EQ(logs[0].rows.size(), 300u);
  EXPECT_EQ(logs[1].rows.size(), 200u);
  EXPECT_EQ(logs[1].rows[0].line, 302);

  // 0.5 s with no row: the fit's segments stop there
  std::vector<DriveLog> gap = readDriveLogCsv(dir.write("gap.csv", goodLog(400)), {});
  for (std::size_t i = 200; i < gap[0].rows.size(); ++i) {
    gap[0].rows[i].t_s += 0.5;
    gap[0].rows[i].clock_s += 0.5;
  }
  const std::vector<Segment> segments = fitSegments(gap);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_EQ(segments[0].size(), 200);
  EXPECT_EQ(segments[1].size(), 200);
}

}  // namespace
}  // namespace codrive::identify
