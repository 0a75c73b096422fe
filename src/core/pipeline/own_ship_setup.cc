#include "core/pipeline/own_ship_setup.h"

#include "core/io/recording.h"
#include "core/io/truth_file.h"
#include "core/nav/ais_targets.h"
#include "core/nav/nav_decoder.h"
#include "core/pipeline/nav_feed.h"
#include "core/util/check.h"
#include "core/util/units.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <utility>

namespace lookout {
namespace {

// Own ship per frame index (from a truth file), and for frames beyond it.
class PerFrameOwnShip : public OwnShipSource {
 public:
  PerFrameOwnShip(std::vector<OwnShipInput> per_frame, OwnShipInput fallback,
                  std::string description)
      : per_frame_(std::move(per_frame)),
        fallback_(std::move(fallback)),
        description_(std::move(description)) {}

  OwnShipInput At(const StereoFrame& frame) const override {
    const auto i = static_cast<size_t>(frame.index);
    return frame.index >= 0 && i < per_frame_.size() ? per_frame_[i] : fallback_;
  }
  std::string Describe() const override { return description_; }

 private:
  std::vector<OwnShipInput> per_frame_;
  OwnShipInput fallback_;
  std::string description_;
};

std::string DescribeAttitude(AttitudeFrom attitude) {
  return std::string("attitude ") + (attitude == AttitudeFrom::kLevel ? "level (no roll or pitch)"
                                     : attitude == AttitudeFrom::kTruth
                                         ? "from truth.jsonl"
                                         : "from the sea-sky line and hull points (ch. 7)");
}

std::string Describe(const OwnShipSetup& setup, bool has_truth) {
  std::ostringstream d;
  d << DescribeAttitude(setup.attitude) << ", own motion ";
  if (setup.speed_kn) {
    d << *setup.speed_kn << " kn along the heading (given)";
  } else {
    d << (has_truth ? "from truth.jsonl (heading, COG/SOG, position)"
                    : "unknown (no nav.nmea, no truth; give the speed): relative motion only");
  }
  return d.str();
}

// Speed along the heading, as the user gives it.
OwnShipInput Given(double speed_kn) {
  OwnShipInput in;
  in.velocity_mps = Eigen::Vector2d(0.0, speed_kn * kKnotMps);
  in.sog_kn = speed_kn;
  in.heading_source = "given";
  return in;
}

// The frame's capture time: the left camera's, or the right's when the left is missing.
double CaptureTime(const StereoFrame& frame) {
  return frame.left.empty() && !frame.right.empty() ? frame.right_time_s : frame.left_time_s;
}

// The addresses ("HEHDT") of the sentences that give each quantity.
struct NavContents {
  std::set<std::string> heading, velocity, position;
  long ais_messages = 0;
  NavInputStatus status;
  double first_s = 0.0, last_s = 0.0;
};

NavContents Survey(const NavLog& log) {
  NavContents c;
  NavDecoder decoder;
  for (const TimedSentence& s : log.sentences) {
    const NavLine line = decoder.Decode(s.sentence, s.time_s);
    if (line.ais) ++c.ais_messages;
    if (!line.sentence.ok()) continue;
    const NmeaData& d = line.sentence.data;
    const std::string& source = line.sentence.source;
    if (std::holds_alternative<HdtData>(d) || std::holds_alternative<ThsData>(d) ||
        std::holds_alternative<HdgData>(d) || std::holds_alternative<OsdData>(d)) {
      c.heading.insert(source);
    }
    if (std::holds_alternative<RmcData>(d) || std::holds_alternative<VtgData>(d) ||
        std::holds_alternative<OsdData>(d)) {
      c.velocity.insert(source);
    }
    if (std::holds_alternative<RmcData>(d) || std::holds_alternative<GgaData>(d) ||
        std::holds_alternative<GllData>(d)) {
      c.position.insert(source);
    }
  }
  c.status = decoder.status();
  if (!log.sentences.empty()) {
    c.first_s = log.sentences.front().time_s;
    c.last_s = log.sentences.back().time_s;
  }
  return c;
}

// How far back a rewind replays the log for the AIS picture.
constexpr double kAisReplayS = 200.0;

std::string Joined(const std::set<std::string>& names) {
  if (names.empty()) return "none";
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : " ") + n;
  return text;
}

class NavLogOwnShip : public OwnShipSource {
 public:
  NavLogOwnShip(const NavLog& log, const std::string& log_name,
                std::unique_ptr<OwnShipSource> attitude, const OwnShipOptions& options)
      : sentences_(log.sentences),
        attitude_(std::move(attitude)),
        options_(options),
        state_(options) {
    LOOKOUT_CHECK(attitude_ != nullptr) << "NavOwnShip: no attitude source";
    // A rewind replays this much before the frame: every quantity is stale beyond it.
    replay_s_ = 1.0 + std::max({options.heading_stale_s, options.position_stale_s,
                                options.velocity_stale_s, options.rot_stale_s});
    // ... and AIS stations report every 2 s to 3 min: after a seek the picture is whole again
    // once every moving station's report is replayed (class B moving: lost after 180 s).
    replay_s_ = std::max(replay_s_, kAisReplayS);
    const NavContents c = Survey(log);
    std::ostringstream d;
    // The attitude part of the attitude source's line ("attitude from truth.jsonl").
    const std::string attitude_text = attitude_->Describe();
    d << attitude_text.substr(0, attitude_text.find(", own motion")) << ", own motion from "
      << log_name << " (" << log.sentences.size() << " sentences over " << c.last_s - c.first_s
      << " s: heading " << Joined(c.heading) << ", COG/SOG " << Joined(c.velocity) << ", position "
      << Joined(c.position) << "; AIS messages " << c.ais_messages << "; rejected "
      << c.status.rejected() << ", unknown " << c.status.unknown;
    if (log.bad_lines > 0)
      d << "; " << log.bad_lines << " unreadable lines, first: " << log.problems.front();
    if (c.status.rejected() > 0) d << "; last rejected: " << c.status.last_error;
    d << ")";
    description_ = d.str();
  }

  OwnShipInput At(const StereoFrame& frame) const override {
    OwnShipInput out;
    out.attitude = attitude_->At(frame).attitude;
    const double t = CaptureTime(frame);
    std::lock_guard<std::mutex> lock(mutex_);
    if (t < fed_until_s_) {
      // Back in time (a seek, a loop): start over a little before the frame.
      state_.Reset();
      decoder_.Reset();
      ais_.Reset();
      next_ = static_cast<size_t>(
          std::lower_bound(sentences_.begin(), sentences_.end(), t - replay_s_,
                           [](const TimedSentence& s, double time) { return s.time_s < time; }) -
          sentences_.begin());
    }
    for (; next_ < sentences_.size() && sentences_[next_].time_s <= t; ++next_) {
      const TimedSentence& s = sentences_[next_];
      const NavLine line = decoder_.Decode(s.sentence, s.time_s);
      state_.Add(line.sentence, s.time_s);
      if (line.ais) ais_.Add(*line.ais, s.time_s);  // one replay feeds own ship and AIS
    }
    fed_until_s_ = t;
    AddNavigation(state_, t, &out);
    out.ais_targets = ais_.At(t);
    return out;
  }
  std::string Describe() const override { return description_; }

 private:
  std::vector<TimedSentence> sentences_;
  std::unique_ptr<OwnShipSource> attitude_;
  OwnShipOptions options_;
  double replay_s_ = 0.0;
  std::string description_;
  mutable std::mutex mutex_;
  mutable OwnShipState state_;
  mutable NavDecoder decoder_;
  mutable AisTargetTable ais_;
  mutable size_t next_ = 0;
  mutable double fed_until_s_ = -INFINITY;
};

// Own ship from live navigation inputs, through the feed their threads fill.
class FeedOwnShip : public OwnShipSource {
 public:
  FeedOwnShip(std::shared_ptr<const NavFeed> feed, std::unique_ptr<OwnShipSource> attitude)
      : feed_(std::move(feed)), attitude_(std::move(attitude)) {}

  OwnShipInput At(const StereoFrame& frame) const override {
    OwnShipInput out;
    out.attitude = attitude_->At(frame).attitude;
    feed_->AddNavigation(CaptureTime(frame), &out);
    return out;
  }
  std::string Describe() const override {
    const std::string attitude_text = attitude_->Describe();
    return attitude_text.substr(0, attitude_text.find(", own motion")) +
           ", own motion from the navigation inputs (heading, COG/SOG, position as they arrive)";
  }

 private:
  std::shared_ptr<const NavFeed> feed_;
  std::unique_ptr<OwnShipSource> attitude_;
};

}  // namespace

std::unique_ptr<OwnShipSource> TruthOwnShip(const std::vector<TruthFrame>& truth,
                                            const std::vector<Attitude>& attitudes,
                                            const OwnShipSetup& setup) {
  OwnShipInput fallback;
  if (setup.speed_kn) fallback = Given(*setup.speed_kn);
  if (setup.attitude == AttitudeFrom::kLevel) fallback.attitude = Attitude{};
  std::vector<OwnShipInput> per_frame(std::max(truth.size(), attitudes.size()), fallback);
  for (size_t i = 0; i < per_frame.size(); ++i) {
    OwnShipInput& in = per_frame[i];
    if (!setup.speed_kn && i < truth.size()) {
      const TruthFrame& f = truth[i];
      in.velocity_mps = f.OwnVelocityMps();
      in.sog_kn = f.own_speed_kn;
      in.heading_deg = f.own_heading_deg;
      in.cog_deg = f.own_cog_deg;
      in.rot_deg_per_min = f.own_rot_deg_per_min;
      if (f.own_lat_deg && f.own_lon_deg) in.position = LatLon{*f.own_lat_deg, *f.own_lon_deg};
      in.heading_source = "truth";
    }
    if (setup.attitude == AttitudeFrom::kTruth && i < attitudes.size()) {
      in.attitude = attitudes[i];
    }
  }
  return std::make_unique<PerFrameOwnShip>(std::move(per_frame), fallback,
                                           Describe(setup, !truth.empty()));
}

std::unique_ptr<OwnShipSource> NavOwnShip(const NavLog& log, const std::string& log_name,
                                          std::unique_ptr<OwnShipSource> attitude,
                                          const OwnShipOptions& options) {
  return std::make_unique<NavLogOwnShip>(log, log_name, std::move(attitude), options);
}

std::unique_ptr<OwnShipSource> RecordingOwnShip(const RecordingReader& recording,
                                                const OwnShipSetup& setup) {
  LOOKOUT_CHECK(recording.HasTruth() || setup.attitude != AttitudeFrom::kTruth)
      << recording.dir() << ": attitude from the truth needs truth.jsonl, which this "
      << "recording lacks";
  const bool nav = !setup.speed_kn && recording.HasNav();
  std::vector<TruthFrame> truth;
  std::vector<Attitude> attitudes;
  // With nav.nmea the truth gives the attitude at most (and only when asked to).
  if (recording.HasTruth() && (!nav || setup.attitude == AttitudeFrom::kTruth)) {
    if (!nav) truth = ReadTruthFrames(recording.TruthPath());
    if (setup.attitude == AttitudeFrom::kTruth) {
      attitudes = ReadTruthAttitudes(recording.TruthPath());
    }
  }
  std::unique_ptr<OwnShipSource> from_truth = TruthOwnShip(truth, attitudes, setup);
  if (!nav) return from_truth;
  return NavOwnShip(ReadNavLog(recording.NavPath()), recording_files::kNav, std::move(from_truth),
                    setup.nav);
}

std::unique_ptr<OwnShipSource> LiveOwnShip(const OwnShipSetup& setup,
                                           std::shared_ptr<const NavFeed> feed) {
  OwnShipSetup live = setup;
  if (live.attitude == AttitudeFrom::kTruth) live.attitude = AttitudeFrom::kImages;
  std::unique_ptr<OwnShipSource> attitude = TruthOwnShip({}, {}, live);
  if (!feed || setup.speed_kn) return attitude;
  return std::make_unique<FeedOwnShip>(std::move(feed), std::move(attitude));
}

}  // namespace lookout
