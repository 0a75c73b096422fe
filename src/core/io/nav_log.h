#pragma once

#include <string>
#include <vector>

namespace lookout {

// A recording's navigation stream, nav.nmea (docs/ARCHITECTURE.md "Recording format"): one
// received NMEA 0183 sentence per line with its receive time on the recording's clock (the clock
// of frames.csv), "<time_s> <sentence>", e.g.
//   12.050 $GPRMC,120012.00,A,5419.20000,N,01009.00000,E,10.0,045.0,210624,,,A*6B
// The sentence is kept as received, unchecked: the navigation layer decodes it (NavDecoder),
// counting what it cannot read. Blank lines and lines starting with '#' are comments.

// One received sentence.
struct TimedSentence {
  double time_s = 0.0;
  std::string sentence;  // without line end
};

// The sentences of a nav.nmea, sorted by time (stably: lines of one time keep their order), and
// what was wrong with the lines that could not be read, which are left out.
struct NavLog {
  std::vector<TimedSentence> sentences;
  int bad_lines = 0;
  // "nav.nmea: line 7: the time 'x1.5' is not a number", the first kMaxProblems of them.
  std::vector<std::string> problems;
  int out_of_order = 0;  // lines whose time was before the line above (sorted back in place)
  static constexpr int kMaxProblems = 10;
};

// The line for one sentence: time with millisecond resolution, a space, the sentence. Throws
// lookout::Error for a time that is not finite or a sentence holding a line end.
std::string FormatNavLogLine(double time_s, const std::string& sentence);

// Reads a nav.nmea. A line without a time, with a time that is not a finite number, or with no
// sentence after it is counted and named in `problems`, never fatal; a trailing '\r' is dropped.
// Throws lookout::Error naming the file only when it exists but cannot be read.
NavLog ReadNavLog(const std::string& path);

}  // namespace lookout
