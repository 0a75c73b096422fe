#include "core/alert/alert_sentences.h"

#include "core/nav/nmea_sentence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lookout {
namespace {

char PriorityLetter(AlertPriority p) {
  switch (p) {
    case AlertPriority::kAlarm:
      return 'A';
    case AlertPriority::kWarning:
      return 'W';
    case AlertPriority::kCaution:
      return 'C';
  }
  return 'W';
}

// ALF's alert state: V active-unacknowledged, S silenced, A acknowledged, U rectified-
// unacknowledged, N normal.
char StateLetter(AlertState s) {
  switch (s) {
    case AlertState::kActiveUnacknowledged:
      return 'V';
    case AlertState::kActiveSilenced:
      return 'S';
    case AlertState::kActiveAcknowledged:
      return 'A';
    case AlertState::kRectifiedUnacknowledged:
      return 'U';
    case AlertState::kNormal:
      return 'N';
  }
  return 'N';
}

// Characters NMEA reserves ($ ! * , \ ^ ~ and control characters) become spaces.
std::string SafeText(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool reserved =
        c < 0x20 || c > 0x7E || std::string_view("$!*,\\^~").find(c) != std::string_view::npos;
    out += reserved ? ' ' : c;
  }
  return out;
}

std::string Framed(const std::string& body_without_text, const std::string& text) {
  // 82 characters: '$', body, '*hh', CR LF.
  const size_t room = static_cast<size_t>(kNmeaMaxChars) - 6 - body_without_text.size();
  return FrameNmeaSentence('$', body_without_text + SafeText(text).substr(0, room));
}

}  // namespace

std::string NmeaUtc(double utc_s) {
  double s = std::fmod(utc_s, 86400.0);
  if (s < 0) s += 86400.0;
  const int centis = static_cast<int>(std::lround(s * 100.0)) % 8640000;
  char text[16];
  std::snprintf(text, sizeof(text), "%02d%02d%02d.%02d", centis / 360000, centis / 6000 % 60,
                centis / 100 % 60, centis % 100);
  return text;
}

std::string AlfSentence(const Alert& a, double utc_s, const AlertSentenceOptions& o) {
  char body[96];
  std::snprintf(body, sizeof(body), "%sALF,1,1,0,%s,%c,%c,%c,%s,%d,%d,%d,0,", o.talker.c_str(),
                NmeaUtc(utc_s).c_str(), a.category == AlertCategory::kA ? 'A' : 'B',
                PriorityLetter(a.priority), StateLetter(a.state), o.manufacturer.c_str(),
                a.key.identifier, a.key.instance, std::max(1, a.revision));
  return Framed(body, a.text);
}

std::vector<std::string> AlcSentences(const std::vector<Alert>& alerts, int sequence,
                                      const AlertSentenceOptions& o) {
  constexpr size_t kPerSentence = 4;  // keeps each within 82 characters
  const size_t total = std::max<size_t>(1, (alerts.size() + kPerSentence - 1) / kPerSentence);
  std::vector<std::string> out;
  for (size_t n = 0; n < total; ++n) {
    const size_t first = n * kPerSentence;
    const size_t count = std::min(kPerSentence, alerts.size() - std::min(first, alerts.size()));
    std::string body = o.talker + "ALC," + std::to_string(total) + "," + std::to_string(n + 1) +
                       "," + std::to_string(sequence % 10) + "," + std::to_string(count);
    for (size_t i = first; i < first + count; ++i) {
      const Alert& a = alerts[i];
      body += "," + o.manufacturer + "," + std::to_string(a.key.identifier) + "," +
              std::to_string(a.key.instance) + "," + std::to_string(std::max(1, a.revision));
    }
    out.push_back(FrameNmeaSentence('$', body));
  }
  return out;
}

std::string HbtSentence(double interval_s, bool healthy, int sequence,
                        const AlertSentenceOptions& o) {
  char body[48];
  std::snprintf(body, sizeof(body), "%sHBT,%.0f,%c,%d", o.talker.c_str(), interval_s,
                healthy ? 'A' : 'V', sequence % 10);
  return FrameNmeaSentence('$', body);
}

std::string AlrSentence(const Alert& a, double utc_s, const AlertSentenceOptions& o) {
  const bool active = a.state == AlertState::kActiveUnacknowledged ||
                      a.state == AlertState::kActiveSilenced ||
                      a.state == AlertState::kActiveAcknowledged;
  const bool acknowledged =
      a.state == AlertState::kActiveAcknowledged || a.state == AlertState::kNormal;
  char body[64];
  std::snprintf(body, sizeof(body), "%sALR,%s,%03d,%c,%c,", o.talker.c_str(),
                NmeaUtc(utc_s).c_str(), a.key.instance % 1000, active ? 'A' : 'V',
                acknowledged ? 'A' : 'V');
  return Framed(body, a.text);
}

std::optional<AlertCommand> ParseAcn(std::string_view line, const AlertSentenceOptions& o,
                                     std::string* error) {
  const NmeaParseResult parsed = ParseNmeaSentence(line);
  const auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return std::nullopt;
  };
  if (!parsed.ok()) return fail(parsed.message);
  const NmeaSentence& s = parsed.sentence;
  if (s.formatter != "ACN") return fail(s.address() + ": not an alert command (ACN)");
  if (s.fields.size() != 6) {
    return fail(s.address() + ": " + std::to_string(s.fields.size()) + " fields, ACN has 6");
  }
  if (s.field(2) != o.manufacturer) {
    return fail(s.address() + ": manufacturer '" + std::string(s.field(2)) + "' is not ours");
  }
  char* end = nullptr;
  const std::string id_text(s.field(3)), instance_text(s.field(4));
  const long id = std::strtol(id_text.c_str(), &end, 10);
  if (id_text.empty() || *end != '\0')
    return fail(s.address() + ": alert identifier '" + id_text + "'");
  const long instance = instance_text.empty() ? 0 : std::strtol(instance_text.c_str(), &end, 10);
  if (!instance_text.empty() && *end != '\0') {
    return fail(s.address() + ": alert instance '" + instance_text + "'");
  }
  AlertCommand c;
  c.key = {static_cast<int>(id), static_cast<int>(instance)};
  c.from = AlertSource::kCentralDisplay;
  const std::string_view command = s.field(5);
  if (command == "A") {
    c.kind = AlertCommand::Kind::kAcknowledge;
  } else if (command == "S") {
    c.kind = AlertCommand::Kind::kSilence;
  } else {
    return fail(s.address() + ": command '" + std::string(command) +
                "' not handled (A acknowledge, S silence)");
  }
  return c;
}

}  // namespace lookout
