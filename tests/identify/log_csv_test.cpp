// Reading identification logs: both input conventions give the same F_M and M_tv, and every
// bad log is an InputError naming the file and the line at fault.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "identify/log_csv.hpp"
#include "report/summary_writer.hpp"

namespace codrive::identify {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "codrive_identify_log_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

const char* kHeader = "t_s,vx_mps,vy_mps,r_radps,ax_mps2,ay_mps2,delta_rad,torque_fl_nm,torque_fr_nm,torque_rl_nm,torque_rr_nm\n";

/// A slalom while slowing down: steers and varies its speed. Row k is on line k + 2.
std::string goodLog(int rows = 400) {
  std::ostringstream s;
  s << kHeader;
  for (int k = 0; k < rows; ++k) {
    const double t = 0.005 * k;
    s << t << ',' << 20.0 - 2.0 * t << ",0.01," << 0.3 * std::sin(t) << ",-2,1," << 0.05 * std::sin(2.0 * t)
      << ",10,30,10,30\n";
  }
  return s.str();
}

void expectError(const std::string& path, const std::string& needle, int line) {
  try {
    checkExcitation({readDriveLogCsv(path, {})});
    FAIL() << "accepted a bad log, expected: " << needle;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
  }
}

TEST(LogCsv, TorquesBecomeMotorForceAndYawMoment) {
  const TorqueConversion c{0.25, 1.2};
  const DriveLog log = readDriveLogCsv(writeTemp("good.csv", goodLog()), c);
  ASSERT_EQ(log.rows.size(), 400u);
  EXPECT_EQ(log.rows[0].line, 2);
  EXPECT_NEAR(log.rows[0].fm_n, 80.0 / (2.0 * 0.25), 1e-12) << "sum of the torques / (2 r)";
  EXPECT_NEAR(log.rows[0].mtv_nm, (60.0 - 20.0) * 0.6 / 0.25, 1e-12) << "right wheels pushing turn left";
  EXPECT_NO_THROW(checkExcitation({log}));

  // the fm_n / mtv_nm convention, columns in another order and extra columns ignored
  std::ostringstream s;
  s << "lap,delta_rad,t_s,vx_mps,vy_mps,r_radps,ax_mps2,ay_mps2,fm_n,mtv_nm\n";
  for (int k = 0; k < 150; ++k) s << "1,0.1," << 0.01 * k << ",10,0,0,0,0,100,5\n";
  const DriveLog f = readDriveLogCsv(writeTemp("fm.csv", s.str()), c);
  EXPECT_DOUBLE_EQ(f.rows[3].fm_n, 100.0);
  EXPECT_DOUBLE_EQ(f.rows[3].mtv_nm, 5.0);
  EXPECT_DOUBLE_EQ(f.rows[3].delta_rad, 0.1);
}

TEST(LogCsv, BadLogsNameFileAndLine) {
  expectError(writeTemp("short.csv", goodLog(40)), "too short", 41);
  {
    std::string t = goodLog();
    t.replace(0, std::string(kHeader).find("vy_mps"), "t_s,vx_mps,");
    t.replace(t.find("vy_mps"), 6, "vy_kmh");
    expectError(writeTemp("missing.csv", t), "missing column 'vy_mps'", 1);
  }
  {
    std::string t = goodLog();
    t.replace(t.find(",torque_rr_nm"), 13, ",other");
    expectError(writeTemp("missing_torque.csv", t), "torque_rr_nm", 1);
  }
  {
    std::string t = goodLog();
    const std::size_t line10 = [&] {
      std::size_t p = 0;
      for (int i = 0; i < 9; ++i) p = t.find('\n', p) + 1;
      return p;
    }();
    std::string nan_log = t;
    nan_log.replace(nan_log.find(',', line10), 1, ",nan,");
    expectError(writeTemp("nan.csv", nan_log), "not finite", 10);
    std::string text_log = t;
    text_log.replace(text_log.find(',', line10), 1, ",fast,");
    expectError(writeTemp("text.csv", text_log), "not a number", 10);
  }
  {
    std::ostringstream s;  // constant speed, no steering
    s << kHeader;
    for (int k = 0; k < 300; ++k) s << 0.005 * k << ",15,0,0,0,0,0,10,10,10,10\n";
    expectError(writeTemp("straight.csv", s.str()), "never steers", 301);
  }
  {
    std::ostringstream s;  // steers at constant speed
    s << kHeader;
    for (int k = 0; k < 300; ++k) s << 0.005 * k << ",15,0,0.1,0,1," << 0.05 * std::sin(0.01 * k) << ",10,10,10,10\n";
    expectError(writeTemp("constant.csv", s.str()), "speed never varies", 301);
  }
  {
    std::string t = goodLog();
    t.replace(t.find("\n0.01,") + 1, 4, "0.00");  // time stands still on line 4
    expectError(writeTemp("time.csv", t), "t_s must increase", 4);
  }
  {
    const std::string path = writeTemp("gone.csv", "");
    std::filesystem::remove(path);
    try {
      readDriveLogCsv(path, {});
      FAIL();
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
    }
  }
}

}  // namespace
}  // namespace codrive::identify

namespace codrive::identify {
namespace {

/// The log codrive simulate writes is one identify reads: same rows, torques converted.
TEST(LogCsv, ReadsCodriveSimulateLog) {
  sim::RunSummary run;
  for (int k = 0; k < 150; ++k) {
    sim::LogRow r{};
    r.t_s = 0.005 * (k + 1);
    r.vx_mps = 10.0 + 0.01 * k;
    r.vy_mps = 0.1;
    r.r_radps = 0.5;
    r.ay_mps2 = 5.0;
    r.delta_rad = 0.05;
    r.torque_fl_nm = r.torque_rl_nm = 50.0;
    r.torque_fr_nm = r.torque_rr_nm = 70.0;
    run.log.push_back(r);
  }
  const std::string path = (std::filesystem::temp_directory_path() / "codrive_identify_simulate_log.csv").string();
  report::writeLogCsv(run, path);
  const TorqueConversion c{0.231, 1.2};
  const DriveLog log = readDriveLogCsv(path, c);
  ASSERT_EQ(log.rows.size(), 150u);
  EXPECT_DOUBLE_EQ(log.rows[10].vx_mps, 10.1);
  EXPECT_DOUBLE_EQ(log.rows[10].delta_rad, 0.05);
  EXPECT_NEAR(log.rows[10].fm_n, 240.0 / (2.0 * 0.231), 1e-9);
  EXPECT_NEAR(log.rows[10].mtv_nm, 40.0 * 0.6 / 0.231, 1e-9);
}

}  // namespace
}  // namespace codrive::identify
