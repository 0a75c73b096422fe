#include "core/pipeline/bridge_link.h"

#include "core/alert/alert_sentences.h"
#include "core/io/nav_log.h"
#include "core/util/check.h"

#include <sstream>

namespace lookout {

BridgeOutput::BridgeOutput(const std::string& destination, BridgeReportOptions options)
    : destination_(destination), reporter_(std::move(options)) {
  if (destination.empty()) return;
  if (destination.find("://") != std::string::npos) {
    output_ = OpenNmeaOutput(ParseEndpoint(destination));
    return;
  }
  const std::string path = destination.rfind("file:", 0) == 0 ? destination.substr(5) : destination;
  file_.open(path);
  LOOKOUT_CHECK(file_) << path << ": cannot write the NMEA output";
}

OwnShipFix BridgeFix(const OwnShipInput& own) {
  OwnShipFix fix;
  fix.heading_deg = own.heading_deg;
  fix.position = own.position;
  fix.utc_s = own.utc_s;
  return fix;
}

void BridgeOutput::Send(const FrameResult& r) {
  if (!enabled()) return;
  for (const std::string& s : reporter_.Update(r.time_s, r.targets, r.alert_changes, r.alerts,
                                               BridgeFix(r.own_ship), r.identities)) {
    if (output_) output_->Send(s);
    if (file_.is_open()) file_ << FormatNavLogLine(r.time_s, s) << "\n";
    ++sentences_;
  }
}

void BridgeOutput::Finish() {
  if (file_.is_open() && !file_.flush()) throw Error(destination_ + ": write failed (disk full?)");
}

std::string BridgeOutput::Summary() const {
  std::ostringstream text;
  text << "NMEA out: " << sentences_ << " sentences (TTM, TLL, ALF, ALC, HBT) -> " << destination_;
  if (output_) {
    const NmeaOutputStatus s = output_->status();
    if (s.failed > 0) text << " (" << s.failed << " not delivered: " << s.error << ")";
  }
  return text.str();
}

BridgeInputs::BridgeInputs(const std::vector<std::string>& urls, std::shared_ptr<NavFeed> feed)
    : feed_(std::move(feed)) {
  for (const std::string& url : urls) {
    inputs_.push_back(std::make_unique<NavInput>(
        ParseEndpoint(url), [this](const NavLine& line, const std::string& text, double time_s) {
          Received(line, text, time_s);
        }));
  }
  for (auto& input : inputs_) input->Start();
}

BridgeInputs::~BridgeInputs() {
  for (auto& input : inputs_) input->Stop();
}

void BridgeInputs::SetRecorder(Recorder recorder) {
  std::lock_guard<std::mutex> lock(mutex_);
  recorder_ = std::move(recorder);
}

void BridgeInputs::Received(const NavLine& line, const std::string& text, double time_s) {
  if (feed_) feed_->Add(line, time_s);
  std::lock_guard<std::mutex> lock(mutex_);
  if (recorder_) recorder_(time_s, text);
  // "$..ACN,": the formatter after the talker; anything else is not for the alerts.
  if (text.size() > 7 && text.compare(3, 4, "ACN,") == 0) {
    std::string error;
    if (auto command = ParseAcn(text, AlertSentenceOptions{}, &error))
      commands_.push_back(*command);
  }
}

std::vector<AlertCommand> BridgeInputs::TakeCommands() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<AlertCommand> taken;
  taken.swap(commands_);
  return taken;
}

std::string BridgeInputs::StatusLine() const {
  std::ostringstream text;
  for (const auto& input : inputs_) {
    const NavInputSnapshot s = input->status();
    text << (text.tellp() > 0 ? " | " : "") << "nav " << s.url << " "
         << (s.connected  ? "connected"
             : s.finished ? "finished"
                          : "not connected")
         << ", " << s.lines << " lines";
    if (s.decoded.rejected() > 0)
      text << " (" << s.decoded.rejected() << " rejected: " << s.decoded.last_error << ")";
    if (!s.connected && !s.finished && !s.error.empty()) text << ": " << s.error;
  }
  return text.str();
}

}  // namespace lookout
