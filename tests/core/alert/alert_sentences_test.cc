// ALF, ALC, HBT and ALR out, ACN in: fields parsed back one by one, checksums, 82 characters.
#include "core/alert/alert_sentences.h"

#include "core/nav/nmea_sentence.h"

#include <gtest/gtest.h>

namespace lookout {
namespace {

Alert CpaAlert() {
  Alert a;
  a.key = {static_cast<int>(AlertKind::kCpaTcpa), 7};
  a.priority = AlertPriority::kAlarm;
  a.category = AlertCategory::kA;
  a.state = AlertState::kActiveUnacknowledged;
  a.text = "Target 7 CPA 0.12 NM in 4.5 min";
  a.revision = 1;
  return a;
}

NmeaSentence Parsed(const std::string& line) {
  EXPECT_LE(line.size() + 2, 82u) << line;  // with CR LF
  const NmeaParseResult r = ParseNmeaSentence(line);
  EXPECT_TRUE(r.ok()) << line << ": " << r.message;
  return r.sentence;
}

TEST(AlfSentence, EveryFieldAsIec61162) {
  const std::string line = AlfSentence(CpaAlert(), 12 * 3600 + 35 * 60 + 19.5, {});
  const NmeaSentence s = Parsed(line);
  EXPECT_EQ(s.address(), "RAALF");
  ASSERT_EQ(s.fields.size(), 13u) << line;
  const char* expected[] = {"1",
                            "1",
                            "0",
                            "123519.50",
                            "A",
                            "A",
                            "V",
                            "LKO",
                            "10001",
                            "7",
                            "1",
                            "0",
                            "Target 7 CPA 0.12 NM in 4.5 min"};
  for (int i = 0; i < 13; ++i) EXPECT_EQ(s.field(i + 1), expected[i]) << "field " << i + 1;
}

TEST(AlfSentence, StatesAndPrioritiesAsLetters) {
  Alert a = CpaAlert();
  a.priority = AlertPriority::kWarning;
  a.category = AlertCategory::kB;
  const std::pair<AlertState, const char*> states[] = {{AlertState::kActiveSilenced, "S"},
                                                       {AlertState::kActiveAcknowledged, "A"},
                                                       {AlertState::kRectifiedUnacknowledged, "U"},
                                                       {AlertState::kNormal, "N"}};
  for (const auto& [state, letter] : states) {
    a.state = state;
    const NmeaSentence s = Parsed(AlfSentence(a, 0.0, {}));
    EXPECT_EQ(s.field(5), "B");
    EXPECT_EQ(s.field(6), "W");
    EXPECT_EQ(s.field(7), letter);
  }
}

TEST(AlfSentence, LongTextWithReservedCharactersIsCutToFit) {
  Alert a = CpaAlert();
  a.text = "A*very,long$text " + std::string(100, 'x');
  const std::string line = AlfSentence(a, 0.0, {});
  EXPECT_EQ(line.size() + 2, 82u);
  const NmeaSentence s = Parsed(line);
  ASSERT_EQ(s.fields.size(), 13u);
  EXPECT_EQ(s.field(13).substr(0, 17), "A very long text ");
}

TEST(AlcSentences, ListsActiveAlertsFourPerSentence) {
  std::vector<Alert> alerts;
  for (int i = 1; i <= 5; ++i) {
    Alert a = CpaAlert();
    a.key.instance = i;
    a.revision = i + 1;
    alerts.push_back(a);
  }
  const std::vector<std::string> lines = AlcSentences(alerts, 3, {});
  ASSERT_EQ(lines.size(), 2u);
  const NmeaSentence first = Parsed(lines[0]), second = Parsed(lines[1]);
  EXPECT_EQ(first.field(1), "2");
  EXPECT_EQ(first.field(2), "1");
  EXPECT_EQ(first.field(3), "3");
  EXPECT_EQ(first.field(4), "4");
  EXPECT_EQ(first.fields.size(), 4u + 4 * 4);
  EXPECT_EQ(first.field(5), "LKO");
  EXPECT_EQ(first.field(6), "10001");
  EXPECT_EQ(first.field(7), "1");
  EXPECT_EQ(first.field(8), "2");
  EXPECT_EQ(second.field(4), "1");
  EXPECT_EQ(second.field(7), "5");
  const std::vector<std::string> none = AlcSentences({}, 0, {});
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(Parsed(none[0]).field(4), "0");
}

TEST(HbtSentence, IntervalStatusSequence) {
  const NmeaSentence s = Parsed(HbtSentence(60.0, true, 12, {}));
  EXPECT_EQ(s.address(), "RAHBT");
  EXPECT_EQ(s.field(1), "60");
  EXPECT_EQ(s.field(2), "A");
  EXPECT_EQ(s.field(3), "2");
}

TEST(AlrSentence, ConditionAndAcknowledgement) {
  Alert a = CpaAlert();
  NmeaSentence s = Parsed(AlrSentence(a, 3600.0, {}));
  EXPECT_EQ(s.field(1), "010000.00");
  EXPECT_EQ(s.field(2), "007");
  EXPECT_EQ(s.field(3), "A");
  EXPECT_EQ(s.field(4), "V");
  a.state = AlertState::kRectifiedUnacknowledged;
  s = Parsed(AlrSentence(a, 0.0, {}));
  EXPECT_EQ(s.field(3), "V");
  EXPECT_EQ(s.field(4), "V");
}

TEST(ParseAcn, AcknowledgeAndSilenceFromACentralDisplay) {
  std::string error;
  const auto ack = ParseAcn(FrameNmeaSentence('$', "CAACN,123519.00,LKO,10001,7,A,C"), {}, &error);
  ASSERT_TRUE(ack.has_value()) << error;
  EXPECT_EQ(ack->kind, AlertCommand::Kind::kAcknowledge);
  EXPECT_EQ(ack->key.identifier, 10001);
  EXPECT_EQ(ack->key.instance, 7);
  EXPECT_EQ(ack->from, AlertSource::kCentralDisplay);
  const auto silence =
      ParseAcn(FrameNmeaSentence('$', "CAACN,123519.00,LKO,10011,1,S,C"), {}, &error);
  ASSERT_TRUE(silence.has_value()) << error;
  EXPECT_EQ(silence->kind, AlertCommand::Kind::kSilence);
}

TEST(ParseAcn, BadCommandsAreNamed) {
  const std::pair<std::string, std::string> bad[] = {
      {"$CAACN,123519.00,LKO,10001,7,A,C*00", "checksum"},
      {FrameNmeaSentence('$', "CAACN,123519.00,XYZ,10001,7,A,C"), "manufacturer"},
      {FrameNmeaSentence('$', "CAACN,123519.00,LKO,abc,7,A,C"), "identifier"},
      {FrameNmeaSentence('$', "CAACN,123519.00,LKO,10001,7,Q,C"), "command"},
      {FrameNmeaSentence('$', "CAACN,123519.00,LKO,10001"), "fields"},
      {FrameNmeaSentence('$', "GPRMC,1,2,3"), "ACN"}};
  for (const auto& [line, word] : bad) {
    std::string error;
    EXPECT_FALSE(ParseAcn(line, {}, &error).has_value()) << line;
    EXPECT_NE(error.find(word), std::string::npos) << line << ": " << error;
  }
}

}  // namespace
}  // namespace lookout
