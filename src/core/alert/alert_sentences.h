#pragma once

#include "core/alert/alert.h"
#include "core/alert/bridge_alerts.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lookout {

// How Lookout names itself on the bridge network (IEC 61162-1).
struct AlertSentenceOptions {
  std::string talker = "RA";  // the talker of the target sentences too
  // Manufacturer mnemonic sent with proprietary alert identifiers (10000 and up).
  std::string manufacturer = "LKO";
};

// $--ALF, one alert's state (IEC 61162-1, alert sentence of bridge alert management): sent at
// every change. `utc_s` is the time of the change as seconds of the UTC day. Text shortened to
// keep the sentence within 82 characters.
std::string AlfSentence(const Alert& alert, double utc_s, const AlertSentenceOptions& options);
// $--ALC, the cyclic list of active alerts (identifier, instance, revision), one or more
// sentences of up to 4 entries each. `sequence` is the sequential message id 0..9.
std::vector<std::string> AlcSentences(const std::vector<Alert>& alerts, int sequence,
                                      const AlertSentenceOptions& options);
// $--HBT, the heartbeat: interval, status A (normal) or V, sequence 0..9.
std::string HbtSentence(double interval_s, bool healthy, int sequence,
                        const AlertSentenceOptions& options);
// $--ALR for receivers older than bridge alert management: the alert's number (its instance
// for target alerts), threshold exceeded A/V, acknowledged A/V.
std::string AlrSentence(const Alert& alert, double utc_s, const AlertSentenceOptions& options);

// A received $--ACN (alert command) as a command for the alerts, from a central display; empty
// with `error` set when the line is not a valid ACN for us (another manufacturer's alert, an
// unknown command, a bad checksum), naming what was wrong.
std::optional<AlertCommand> ParseAcn(std::string_view line, const AlertSentenceOptions& options,
                                     std::string* error);

// "hhmmss.ss" of a second of the UTC day.
std::string NmeaUtc(double utc_s);

}  // namespace lookout
