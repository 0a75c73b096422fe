// A navigation input on its own thread: lines decoded and counted, garbage named, and a
// connection that fails tried again with back-off until the other end is there.
#include "core/bridge/nav_input.h"

#include "core/bridge/nmea_output.h"
#include "core/nav/nmea_sentence.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace lookout {
namespace {

int PortFor(int offset) { return 20000 + (getpid() * 11 + offset) % 20000; }

struct Received {
  std::mutex mutex;
  std::vector<std::string> lines;
  size_t Count() {
    std::lock_guard<std::mutex> lock(mutex);
    return lines.size();
  }
};

// Waits (polling, no wall-clock assertion) until `done` or about `limit_s` passed.
template <typename F>
bool WaitFor(F done, double limit_s = 10.0) {
  for (int i = 0; i < limit_s * 100 && !done(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return done();
}

TEST(NavInput, DecodesAndCountsWhatArrivesOnUdp) {
  const std::string url = "udp://127.0.0.1:" + std::to_string(PortFor(1));
  Received got;
  NavInput input(ParseEndpoint(url), [&](const NavLine&, const std::string& text, double) {
    std::lock_guard<std::mutex> lock(got.mutex);
    got.lines.push_back(text);
  });
  input.Start();
  ASSERT_TRUE(WaitFor([&] { return input.status().connected; }));
  auto out = OpenNmeaOutput(ParseEndpoint(url));
  out->Send("$HEHDT,274.07,T*19");
  out->Send("$HEHDT,274.07,T*18");  // bad checksum
  out->Send(std::string(10000, 'x'));
  out->Send("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A");
  ASSERT_TRUE(WaitFor([&] { return got.Count() == 4; }));
  const NavInputSnapshot s = input.status();
  EXPECT_EQ(s.lines, 4);
  EXPECT_EQ(s.decoded.sentences_ok, 2);
  EXPECT_EQ(s.decoded.bad_checksum, 1);
  EXPECT_EQ(s.decoded.too_long, 1);
  EXPECT_FALSE(s.decoded.last_error.empty());
}

TEST(NavInput, AFloodOfGarbageIsCountedAndTheGoodLinesStillArrive) {
  // Issue 25, fault injection: 10,000 lines of garbage in about a second, a good heading every
  // 100th line, then a last heading that must arrive. What UDP delivers is counted line by line.
  const std::string url = "udp://127.0.0.1:" + std::to_string(PortFor(4));
  std::atomic<long> good{0};
  std::atomic<bool> last_arrived{false};
  const std::string last = FrameNmeaSentence('$', "HEHDT,123.4,T");
  NavInput input(ParseEndpoint(url), [&](const NavLine& line, const std::string& text, double) {
    good += line.sentence.ok();
    if (text == last) last_arrived = true;
  });
  input.Start();
  ASSERT_TRUE(WaitFor([&] { return input.status().connected; }));
  auto out = OpenNmeaOutput(ParseEndpoint(url));
  std::mt19937 random(10000);
  constexpr int kLines = 10000;
  for (int i = 0; i < kLines; ++i) {
    if (i % 100 == 0) {
      out->Send(FrameNmeaSentence('$', "HEHDT," + std::to_string(100 + i / 100) + ".0,T"));
    } else {
      std::string garbage(1 + random() % 120, ' ');
      for (char& c : garbage) {  // printable or high bytes: no line ends, never blank
        const unsigned byte = 0x21 + random() % 0xDE;
        c = static_cast<char>(byte < 0x7F ? byte : byte + 1);
      }
      out->Send(garbage);
    }
    if (i % 10 == 9) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  out->Send(last);
  ASSERT_TRUE(WaitFor([&] { return last_arrived.load(); }, 30.0));
  const NavInputSnapshot s = input.status();
  std::printf("%ld of %d lines arrived: %ld good, %ld rejected, %ld unknown\n", s.lines, kLines + 1,
              s.decoded.sentences_ok, s.decoded.rejected(), s.decoded.unknown);
  EXPECT_EQ(s.decoded.sentences_ok + s.decoded.rejected() + s.decoded.unknown, s.lines);
  EXPECT_EQ(good.load(), s.decoded.sentences_ok);
  EXPECT_GE(s.decoded.rejected(), 1);
  EXPECT_FALSE(s.decoded.last_error.empty());
}

TEST(NavInput, RetriesUntilTheServerIsThere) {
  const int port = PortFor(2);
  NavInputOptions fast;
  fast.first_retry_s = 0.05;
  fast.max_retry_s = 0.2;
  fast.poll_s = 0.02;
  Received got;
  NavInput input(
      ParseEndpoint("tcp://127.0.0.1:" + std::to_string(port)),
      [&](const NavLine&, const std::string& text, double) {
        std::lock_guard<std::mutex> lock(got.mutex);
        got.lines.push_back(text);
      },
      fast);
  input.Start();
  ASSERT_TRUE(WaitFor([&] { return !input.status().error.empty(); }));
  EXPECT_NE(input.status().error.find("cannot connect"), std::string::npos) << input.status().error;
  auto server = OpenNmeaOutput(ParseEndpoint("tcp-server://127.0.0.1:" + std::to_string(port)));
  ASSERT_TRUE(WaitFor([&] {
    server->Send("$HEHDT,274.07,T*19");
    return got.Count() > 0;
  }));
  EXPECT_TRUE(input.status().connected);
  server.reset();  // the server goes away: the input notices and tries again
  ASSERT_TRUE(WaitFor([&] { return !input.status().connected; }));
  EXPECT_GE(input.status().reconnects, 1);
}

// A real gpsd, started by gpsfake on a log of our own, read through libgps.
TEST(NavInput, ReadsARealGpsdThroughLibgps) {
  if (std::system("command -v gpsfake >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "gpsfake (Debian gpsd-clients) is not installed";
  }
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() / ("gpsd_" + std::to_string(getpid()) + ".nmea");
  {
    std::ofstream out(log, std::ios::binary);
    for (int i = 0; i < 200; ++i) {
      out << "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A\r\n";
    }
  }
  const int port = PortFor(3);
  const pid_t child = fork();
  if (child == 0) {
    setpgid(0, 0);  // gpsfake and the gpsd it starts, stopped together below
    const std::string p = std::to_string(port);
    execlp("gpsfake", "gpsfake", "-q", "-1", "-c", "0.05", "-P", p.c_str(), log.c_str(),
           static_cast<char*>(nullptr));
    _exit(127);
  }
  NavInputOptions fast;
  fast.first_retry_s = 0.2;
  fast.max_retry_s = 0.5;
  Received got;
  {
    NavInput input(
        ParseEndpoint("gpsd://127.0.0.1:" + std::to_string(port)),
        [&](const NavLine&, const std::string& text, double) {
          std::lock_guard<std::mutex> lock(got.mutex);
          got.lines.push_back(text);
        },
        fast);
    input.Start();
    EXPECT_TRUE(WaitFor([&] { return got.Count() >= 3; }, 20.0)) << input.status().error;
    EXPECT_EQ(input.status().decoded.rejected(), 0);
  }
  kill(-child, SIGTERM);
  waitpid(child, nullptr, 0);
  std::filesystem::remove(log);
  std::lock_guard<std::mutex> lock(got.mutex);
  ASSERT_FALSE(got.lines.empty());
  EXPECT_EQ(got.lines.front(),
            "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A");
}

}  // namespace
}  // namespace lookout
