// lookout nav URL: what a navigation input delivers, decoded: own ship once a second and each
// AIS report as it arrives, then the input's counts.
#include "cli/command.h"
#include "core/bridge/nav_input.h"
#include "core/nav/own_ship_state.h"
#include "core/util/check.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <thread>

namespace lookout::cli {
namespace {

struct NavArgs {
  std::string url;
  double seconds = 0.0;  // 0: until Ctrl-C (a file: until its end)
};

std::atomic<bool> g_interrupted{false};

nlohmann::json Optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

std::string OwnShipLine(const OwnShipSnapshot& s) {
  char line[256];
  const auto text = [](const NavValue<double>& v, const char* format) {
    if (!v.valid()) return std::string("-");
    char out[32];
    std::snprintf(out, sizeof(out), format, *v.value);
    return std::string(out);
  };
  std::string position = "-";
  if (s.position.valid()) {
    char p[64];
    std::snprintf(p, sizeof(p), "%.5f %.5f", s.position.value->lat_deg, s.position.value->lon_deg);
    position = p;
  }
  std::snprintf(line, sizeof(line),
                "own ship  position %s (%s)  heading %s (%s)  COG %s  SOG %s kn  ROT %s/min\n",
                position.c_str(), s.position.source.c_str(), text(s.heading_deg, "%.1f").c_str(),
                s.heading_deg.source.c_str(), text(s.cog_deg, "%.1f").c_str(),
                text(s.sog_kn, "%.1f").c_str(), text(s.rot_deg_per_min, "%.1f").c_str());
  return line;
}

nlohmann::json OwnShipJson(const OwnShipSnapshot& s) {
  nlohmann::json j{{"type", "own_ship"},
                   {"heading_deg", s.heading_deg.valid() ? Optional(s.heading_deg.value) : nullptr},
                   {"heading_source", s.heading_deg.source},
                   {"cog_deg", s.cog_deg.valid() ? Optional(s.cog_deg.value) : nullptr},
                   {"sog_kn", s.sog_kn.valid() ? Optional(s.sog_kn.value) : nullptr}};
  if (s.position.valid()) {
    j["lat_deg"] = s.position.value->lat_deg;
    j["lon_deg"] = s.position.value->lon_deg;
  }
  return j;
}

void Report(const AisMessage& m, const GlobalOptions& global) {
  if (global.json) {
    nlohmann::json j{{"type", "ais"}, {"message", m.type}, {"mmsi", m.mmsi}};
    if (m.position) {
      if (m.position->position) {
        j["lat_deg"] = m.position->position->lat_deg;
        j["lon_deg"] = m.position->position->lon_deg;
      }
      j["sog_kn"] = Optional(m.position->sog_kn);
      j["cog_deg"] = Optional(m.position->cog_deg);
      j["heading_deg"] = Optional(m.position->heading_deg);
    }
    if (m.static_data && m.static_data->name) j["name"] = *m.static_data->name;
    std::cout << j.dump() << std::endl;
    return;
  }
  std::printf("AIS %d  MMSI %09u", m.type, m.mmsi);
  if (m.position && m.position->position) {
    std::printf("  %.5f %.5f", m.position->position->lat_deg, m.position->position->lon_deg);
  }
  if (m.position && m.position->sog_kn) std::printf("  SOG %.1f kn", *m.position->sog_kn);
  if (m.position && m.position->cog_deg) std::printf("  COG %.1f", *m.position->cog_deg);
  if (m.static_data && m.static_data->name) std::printf("  \"%s\"", m.static_data->name->c_str());
  std::printf("\n");
  std::fflush(stdout);
}

void RunNav(const NavArgs& args, const GlobalOptions& global) {
  const Endpoint endpoint = ParseEndpoint(args.url);
  std::mutex mutex;
  OwnShipState own;
  NavInput input(endpoint, [&](const NavLine& line, const std::string&, double time_s) {
    std::lock_guard<std::mutex> lock(mutex);
    own.Add(line.sentence, time_s);
    if (line.ais && line.ais->decoded()) Report(*line.ais, global);
  });
  g_interrupted = false;
  std::signal(SIGINT, [](int) { g_interrupted = true; });
  input.Start();
  const double start = SteadyNowS();
  double next_report = start + 1.0;
  while (!g_interrupted) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const double now = SteadyNowS();
    const NavInputSnapshot status = input.status();
    const bool file_done = status.finished;
    if (now >= next_report || file_done) {
      std::lock_guard<std::mutex> lock(mutex);
      const OwnShipSnapshot s = own.At(now);
      if (global.json) {
        std::cout << OwnShipJson(s).dump() << std::endl;
      } else {
        std::cout << OwnShipLine(s);
        if (!status.connected && !status.error.empty())
          std::cout << "  input: " << status.error << "\n";
      }
      next_report = now + 1.0;
    }
    if (file_done || (args.seconds > 0.0 && now - start >= args.seconds)) break;
  }
  input.Stop();
  std::signal(SIGINT, SIG_DFL);
  const NavInputSnapshot s = input.status();
  const NavInputStatus& d = s.decoded;
  std::ostringstream text;
  text << args.url << ": " << s.lines << " lines, " << d.sentences_ok << " decoded, "
       << d.bad_checksum << " bad checksum, " << d.too_long << " too long, " << d.malformed
       << " malformed, " << d.unknown << " unknown; AIS " << d.ais_messages << " messages, "
       << d.ais_fragments_lost << " fragments lost";
  if (!d.last_error.empty()) text << "\n  last error: " << d.last_error;
  if (s.lines == 0 && !s.error.empty()) text << "\n  " << s.error;
  text << "\n";
  Emit(global,
       {{"type", "summary"},
        {"url", args.url},
        {"lines", s.lines},
        {"decoded", d.sentences_ok},
        {"bad_checksum", d.bad_checksum},
        {"too_long", d.too_long},
        {"malformed", d.malformed},
        {"unknown", d.unknown},
        {"ais_messages", d.ais_messages},
        {"ais_fragments_lost", d.ais_fragments_lost},
        {"last_error", d.last_error},
        {"input_error", s.error}},
       text.str());
  LOOKOUT_CHECK(s.lines > 0 || s.error.empty()) << s.error;
}

}  // namespace

void AddNavCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<NavArgs>();
  CLI::App* sub = app.add_subcommand(
      "nav", "Print what a navigation input delivers: own ship each second, AIS as it arrives");
  sub->add_option("url", args->url,
                  "udp://:10110, tcp://HOST:PORT, serial:///dev/ttyUSB0?baud=38400, "
                  "gpsd://localhost:2947, file:PATH")
      ->required();
  sub->add_option("--seconds", args->seconds, "Stop after this long (default: Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  sub->callback([args, &global] { RunNav(*args, global); });
}

}  // namespace lookout::cli
