#include "core/io/nav_log.h"

#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace lookout {
namespace {

std::string Quoted(const std::string& text) {
  constexpr size_t kShown = 40;
  return "'" + (text.size() > kShown ? text.substr(0, kShown) + "..." : text) + "'";
}

}  // namespace

std::string FormatNavLogLine(double time_s, const std::string& sentence) {
  LOOKOUT_CHECK(std::isfinite(time_s)) << "nav.nmea: receive time " << time_s << " is not finite";
  LOOKOUT_CHECK(sentence.find_first_of("\r\n") == std::string::npos)
      << "nav.nmea: a sentence must not hold a line end: " << Quoted(sentence);
  char time[32];
  std::snprintf(time, sizeof(time), "%.3f", time_s);
  return std::string(time) + " " + sentence;
}

NavLog ReadNavLog(const std::string& path) {
  NavLog log;
  std::ifstream in(path, std::ios::binary);
  LOOKOUT_CHECK(in.is_open()) << path << ": the navigation log cannot be read";
  const auto bad = [&](int number, const std::string& what) {
    ++log.bad_lines;
    if (static_cast<int>(log.problems.size()) < NavLog::kMaxProblems) {
      log.problems.push_back(path + ": line " + std::to_string(number) + ": " + what);
    }
  };
  std::string line;
  double last_time_s = -INFINITY;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    const size_t space = line.find_first_of(" \t", start);
    const std::string time_text = line.substr(start, space - start);
    char* end = nullptr;
    const double time_s = std::strtod(time_text.c_str(), &end);
    if (end == time_text.c_str() || *end != '\0' || !std::isfinite(time_s)) {
      bad(number, "the time " + Quoted(time_text) +
                      " is not a number (expected \"<time_s> "
                      "<sentence>\")");
      continue;
    }
    const size_t sentence_start =
        space == std::string::npos ? std::string::npos : line.find_first_not_of(" \t", space);
    if (sentence_start == std::string::npos) {
      bad(number, "no sentence after the time " + time_text);
      continue;
    }
    if (time_s < last_time_s) ++log.out_of_order;
    last_time_s = std::max(last_time_s, time_s);
    log.sentences.push_back({time_s, line.substr(sentence_start)});
  }
  LOOKOUT_CHECK(!in.bad()) << path << ": reading the navigation log failed";
  if (log.out_of_order > 0) {
    std::stable_sort(
        log.sentences.begin(), log.sentences.end(),
        [](const TimedSentence& a, const TimedSentence& b) { return a.time_s < b.time_s; });
  }
  return log;
}

}  // namespace lookout
