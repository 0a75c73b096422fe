#include "core/sim/nav_stream.h"

#include "core/nav/geodesy.h"
#include "core/nav/nav_decoder.h"
#include "core/nav/own_ship_state.h"
#include "core/sim/scenario.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace lookout {
namespace {

// Own ship turning and slowing; a class A ferry, a class B yacht and a dinghy without AIS.
Scenario Encounter() {
  return ParseScenario(
      "duration_s: 120\n"
      "own_ship: {speed_kn: 10, lat_deg: 54.3, lon_deg: 10.2, heading_deg: 350,\n"
      "  yaw: {amplitude_deg: 1, period_s: 9},\n"
      "  manoeuvres: [{start_s: 20, end_s: 50, turn_rate_deg_s: 3},\n"
      "               {start_s: 60, end_s: 80, speed_kn: 6}]}\n"
      "targets:\n"
      "  - {name: ferry, type: ferry, length_m: 120, start: {x_m: -500, z_m: 1500},\n"
      "     course_deg: 90, speed_kn: 14, ais: {mmsi: 235012345, callsign: MQPK9}}\n"
      "  - {name: yacht, type: speedboat, start: {x_m: 300, z_m: 800}, course_deg: 200,\n"
      "     speed_kn: 6, ais: {mmsi: 244123456, class: B, name: SEA SPRAY}}\n"
      "  - {name: dinghy, type: speedboat, start: {x_m: 50, z_m: 500}, speed_kn: 3}\n",
      "encounter.yaml");
}

TEST(SimulateNavSentences, OwnShipDecodesToTheScenariosMotion) {
  const SceneModel scene(Encounter());
  const std::vector<TimedSentence> stream = SimulateNavSentences(scene, 0.0, 120.0);
  NavDecoder decoder;
  OwnShipState state;
  std::map<std::string, int> count;
  double last_s = -1.0;
  for (const TimedSentence& s : stream) {
    EXPECT_GE(s.time_s, last_s);
    last_s = s.time_s;
    EXPECT_LE(s.sentence.size() + 2, 82u) << s.sentence;
    const NavLine line = decoder.Decode(s.sentence, s.time_s);
    ++count[line.sentence.source];
    state.Add(line.sentence, s.time_s);
    if (s.time_s < 5.0 || line.sentence.source != "HEHDT") continue;
    // Right after each heading sentence the state agrees with the scene at that time.
    const OwnShipSnapshot snap = state.At(s.time_s);
    const OwnShipPose own = scene.OwnShipAt(s.time_s);
    ASSERT_TRUE(snap.heading_deg.valid());
    EXPECT_NEAR(std::remainder(*snap.heading_deg.value - own.heading_deg, 360.0), 0.0, 0.35)
        << s.time_s;
    ASSERT_TRUE(snap.sog_kn.valid() && snap.cog_deg.valid() && snap.position.valid());
    // SOG, COG and position lag by up to the GNSS interval (1 s): 0.2 kn while slowing down at
    // 0.2 kn/s, 3 deg on a turn at 3 deg/s; the sensor errors come on top.
    EXPECT_NEAR(*snap.sog_kn.value, own.speed_kn, 0.45) << s.time_s;
    EXPECT_NEAR(std::remainder(*snap.cog_deg.value - own.cog_deg, 360.0), 0.0, 4.0) << s.time_s;
    EXPECT_LT(RangeBearingTo(*snap.position.value, scene.OwnPositionAt(s.time_s)).range_m, 10.0)
        << s.time_s;
  }
  const NavInputStatus& status = decoder.status();
  EXPECT_EQ(status.rejected(), 0) << status.last_error;
  EXPECT_EQ(status.unknown, 0);
  EXPECT_EQ(status.ais_fragments_lost, 0);
  EXPECT_NEAR(count["GPRMC"], 120, 1);
  EXPECT_NEAR(count["GPVTG"], 120, 1);
  EXPECT_NEAR(count["GPGGA"], 120, 1);
  EXPECT_NEAR(count["HEHDT"], 1200, 1);
  EXPECT_NEAR(count["HEROT"], 1200, 1);
}

TEST(SimulateNavSentences, AisOfTheTargetsThatCarryIt) {
  const Scenario scenario = Encounter();
  const SceneModel scene(scenario);
  const std::vector<TimedSentence> stream = SimulateNavSentences(scene, 0.0, 120.0);
  NavDecoder decoder;
  std::map<uint32_t, std::vector<double>> reports;  // receive times of position reports
  std::map<uint32_t, std::set<int>> types;
  std::map<uint32_t, std::string> names;
  for (const TimedSentence& s : stream) {
    const NavLine line = decoder.Decode(s.sentence, s.time_s);
    if (!line.ais) continue;
    const AisMessage& m = *line.ais;
    types[m.mmsi].insert(m.type);
    if (m.static_data && m.static_data->name) names[m.mmsi] = *m.static_data->name;
    if (!m.position) continue;
    reports[m.mmsi].push_back(s.time_s);
    const size_t index = m.mmsi == 235012345u ? 0 : 1;
    const VesselTrack truth = scene.VesselTrackAt(index, s.time_s);
    // Reported 0.2-1 s before reception, a few metres off.
    const double off_m =
        RangeBearingTo(*m.position->position, scene.VesselPositionAt(index, s.time_s)).range_m;
    EXPECT_LT(off_m, 12.0 + truth.speed_kn * 0.5144 * 1.0) << m.mmsi << " at " << s.time_s;
    EXPECT_NEAR(*m.position->sog_kn, truth.speed_kn, 0.051);
    EXPECT_NEAR(std::remainder(*m.position->cog_deg - truth.course_deg, 360.0), 0.0, 0.051);
  }
  EXPECT_EQ(reports.size(), 2u);  // the dinghy sends nothing
  EXPECT_EQ(types[235012345u], (std::set<int>{1, 5}));
  EXPECT_EQ(types[244123456u], (std::set<int>{18, 24}));
  EXPECT_EQ(names[235012345u], "FERRY");
  EXPECT_EQ(names[244123456u], "SEA SPRAY");
  // Class A every 10 s, class B every 30 s.
  EXPECT_NEAR(static_cast<double>(reports[235012345u].size()), 12.0, 1.0);
  EXPECT_NEAR(static_cast<double>(reports[244123456u].size()), 4.0, 1.0);
  EXPECT_EQ(decoder.status().rejected(), 0) << decoder.status().last_error;
}

TEST(SimulateNavSentences, WindowsCutTheSameStream) {
  const SceneModel scene(Encounter());
  const std::vector<TimedSentence> whole = SimulateNavSentences(scene, 0.0, 40.0);
  std::vector<TimedSentence> parts;
  for (double from = 0.0; from < 40.0; from += 0.1) {
    for (const TimedSentence& s : SimulateNavSentences(scene, from, std::min(40.0, from + 0.1))) {
      parts.push_back(s);
    }
  }
  ASSERT_EQ(parts.size(), whole.size());
  for (size_t i = 0; i < whole.size(); ++i) EXPECT_EQ(parts[i].sentence, whole[i].sentence) << i;
}

// gpsd's decoder reads the simulator's AIS independently of ours: each ship as the scenario
// has it.
TEST(SimulateNavSentences, GpsdecodeReadsTheSimulatedAis) {
  if (std::system("command -v gpsdecode > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "gpsdecode (Debian package gpsd-clients) is not installed";
  }
  const Scenario scenario = Encounter();
  const SceneModel scene(scenario);
  const std::filesystem::path input = std::filesystem::temp_directory_path() /
                                      ("lookout_sim_ais_" + std::to_string(::getpid()) + ".nmea");
  {
    std::ofstream out(input);
    for (const TimedSentence& s : SimulateNavSentences(scene, 0.0, 120.0)) {
      if (s.sentence[0] == '!') out << s.sentence << "\r\n";
    }
  }
  const std::string command = "gpsdecode -j < '" + input.string() + "'";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string text;
  char buffer[4096];
  while (size_t n = std::fread(buffer, 1, sizeof(buffer), pipe)) text.append(buffer, n);
  ASSERT_EQ(::pclose(pipe), 0) << command;
  std::filesystem::remove(input);
  int positions = 0, statics = 0;
  size_t begin = 0;
  while (begin < text.size()) {
    const size_t end = text.find('\n', begin);
    const std::string line = text.substr(begin, end - begin);
    begin = end == std::string::npos ? text.size() : end + 1;
    if (line.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(line);
    const uint32_t mmsi = j.at("mmsi").get<uint32_t>();
    ASSERT_TRUE(mmsi == 235012345u || mmsi == 244123456u) << line;
    const TargetSpec& target = scenario.targets[mmsi == 235012345u ? 0 : 1];
    const int type = j.at("type").get<int>();
    if (type == 1 || type == 18) {
      ++positions;
      EXPECT_EQ(type == 18, target.ais->class_b);
      EXPECT_NEAR(j.at("speed").get<double>(), target.speed_kn, 1e-9);
      EXPECT_NEAR(j.at("course").get<double>(),
                  std::fmod(target.course_deg + scenario.own_ship.heading_deg, 360.0), 1e-9);
    } else {
      ++statics;
      EXPECT_EQ(j.at("shipname").get<std::string>(), target.ais->name);
      if (type == 5) {
        EXPECT_EQ(j.at("callsign").get<std::string>(), "MQPK9");
        EXPECT_EQ(j.at("shiptype").get<int>(), 60);  // passenger
        EXPECT_EQ(j.at("to_bow").get<int>() + j.at("to_stern").get<int>(), 120);
      } else {
        EXPECT_EQ(type, 24);
        EXPECT_EQ(j.at("shiptype").get<int>(), 37);  // pleasure craft
      }
    }
  }
  EXPECT_GE(positions, 14);
  EXPECT_GE(statics, 3);
}

}  // namespace
}  // namespace lookout
